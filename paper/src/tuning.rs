//! Choosing PID gains for the paper's voice-coil axis, and why the paper's own gains are not used.
//!
//! The loop and its gain design for any axis are in [`stiction_simulation::design`]; this module is about the
//! paper's axis.
//!
//! # The paper's gains
//!
//! Section 6 states `K_P = 7`, `K_I = 0.5`, `K_D = 4` without units. [`paper_gain_readings`]
//! evaluates every plausible reading — position in m or mm, continuous gains or per-sample gains
//! of a 1 ms loop — and none gives a usable loop:
//!
//! - read in SI units (A/m, A/(m·s), A·s/m) the loop is stable but so soft that 0.4 N of friction
//!   deflects it by about 71 mm, twenty times the ±3 mm stroke;
//! - read per millimetre, the derivative pole lies near `-K_t K_D / m ≈ -7·10⁴ rad/s`, far beyond
//!   what a 1 kHz loop can realise (`|p| h ≈ 73 ≫ 2`): unstable once sampled;
//! - read as per-sample gains per millimetre, the loop is stiff enough but its dominant poles are
//!   almost undamped (ζ ≈ 0.1) and the Routh margin of the integral gain is under 2 %.
//!
//! (The table is computed, not quoted: see the unit tests of this module.)
//!
//! # The gains used here
//!
//! [`PolePlacement`] puts all three closed-loop poles at `-ω` (critical damping):
//! `K_D = 3 m ω / K_t`, `K_P = 3 m ω² / K_t`, `K_I = m ω³ / K_t`. The reproduction uses
//! `ω = 2π · 20 Hz` ([`paper_design`]): `ω h ≈ 0.13` keeps the sampled loop close to
//! the continuous design, and the resulting PD stiffness (≈ 2.1 kN/m) lets 0.4 N of Coulomb
//! friction deflect the axis by ≈ 0.19 mm, the size of the errors the paper reports (0.223 mm).
//! Since the paper's claims are ratios between two controllers sharing these gains, the examples
//! also show how the ratios move with the bandwidth.

use stiction_controllers::Gains;

use stiction_simulation::design::PolePlacement;

/// The reproduction's bandwidth: a 20 Hz triple pole, rad/s.
pub const PAPER_BANDWIDTH: f64 = 2.0 * core::f64::consts::PI * 20.0;

/// The design of the paper's voice-coil axis ([`actuator`](super::actuator): 0.044 kg,
/// 0.8 N/A, 1 ms) at [`PAPER_BANDWIDTH`].
#[must_use]
pub fn paper_design() -> PolePlacement {
    PolePlacement::of(&super::actuator(), PAPER_BANDWIDTH).expect("the paper's axis is valid")
}

/// One reading of the paper's unitless gains, and what it implies for the loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GainReading {
    /// How the numbers are read.
    pub reading: &'static str,
    /// The gains in SI units (A/m, A/(m·s), A·s/m).
    pub gains: Gains<f64>,
    /// Static deflection under 0.4 N of friction with the integrator not yet charged, m.
    pub friction_deflection: f64,
    /// Routh-Hurwitz ratio `a₂ a₁ / (a₃ a₀) = K_t K_D K_P / (m K_I)` of the cubic: above 1 the
    /// continuous loop is stable.
    pub routh_ratio: f64,
    /// `|K_t K_D / m| h`: the fast pole's size against the 1 ms sample; beyond about 2 the
    /// sampled loop cannot realise it.
    pub fast_pole_per_sample: f64,
}

/// Every plausible reading of `K_P = 7, K_I = 0.5, K_D = 4` on the paper's axis at 1 ms.
#[must_use]
pub fn paper_gain_readings() -> [GainReading; 4] {
    let (kp, ki, kd) = super::constants::STATED_GAINS;
    let h = super::actuator().period.seconds();
    let readings = [
        ("SI units (A/m, A/(m s), A s/m)", Gains { kp, ki, kd }),
        (
            "per millimetre (A/mm, A/(mm s), A s/mm)",
            Gains { kp: kp * 1e3, ki: ki * 1e3, kd: kd * 1e3 },
        ),
        ("per-sample gains, per metre", Gains { kp, ki: ki / h, kd: kd * h }),
        (
            "per-sample gains, per millimetre",
            Gains { kp: kp * 1e3, ki: ki * 1e3 / h, kd: kd * 1e3 * h },
        ),
    ];
    readings.map(|(reading, gains)| evaluate(reading, gains))
}

fn evaluate(reading: &'static str, gains: Gains<f64>) -> GainReading {
    let axis = super::actuator();
    let (m, kt, h) = (axis.mass, axis.force_constant, axis.period.seconds());
    GainReading {
        reading,
        gains,
        friction_deflection: 0.4 / (kt * gains.kp),
        routh_ratio: (kt * gains.kd) * (kt * gains.kp) / (m * kt * gains.ki),
        fast_pole_per_sample: kt * gains.kd / m * h,
    }
}

/// Damping ratio of the least damped pole of `m s³ + K_t K_D s² + K_t K_P s + K_t K_I`
/// (1 for real poles; negative when unstable).
#[must_use]
pub fn least_damping_ratio(mass: f64, force_constant: f64, gains: &Gains<f64>) -> f64 {
    let (a2, a1, a0) = (
        force_constant * gains.kd / mass,
        force_constant * gains.kp / mass,
        force_constant * gains.ki / mass,
    );
    let companion = nalgebra::Matrix3::new(-a2, -a1, -a0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    companion
        .complex_eigenvalues()
        .iter()
        .map(|p| if p.norm() == 0.0 { 1.0 } else { -p.re / p.norm() })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn pole_placement_gives_a_critically_damped_triple_pole() {
        let g = paper_design().gains();
        // Closed forms of (s + ω)³ scaled by m / K_t; rounding only.
        let w = PAPER_BANDWIDTH;
        assert_relative_eq!(g.kd * 0.8 / 0.044, 3.0 * w, max_relative = 1e-12);
        assert_relative_eq!(g.kp * 0.8 / 0.044, 3.0 * w * w, max_relative = 1e-12);
        assert_relative_eq!(g.ki * 0.8 / 0.044, w * w * w, max_relative = 1e-12);
        // A triple root: the eigen solver splits it by about eps^(1/3) ≈ 6e-6 relative, which
        // shows up as a damping ratio within 1e-4 of 1.
        assert_relative_eq!(least_damping_ratio(0.044, 0.8, &g), 1.0, epsilon = 1e-4);
        // The friction deflection that sets the scale of the paper's errors: ≈ 0.19 mm.
        assert_relative_eq!(0.4 / (0.8 * g.kp), 0.19e-3, max_relative = 0.02);
    }

    #[test]
    fn no_reading_of_the_paper_gains_is_workable() {
        let [si, mm, per_sample_m, per_sample_mm] = paper_gain_readings();
        // Too soft: deflection far beyond the ±3 mm stroke.
        assert!(si.friction_deflection > 10.0 * crate::STROKE);
        assert!(per_sample_m.friction_deflection > 10.0 * crate::STROKE);
        // Too fast for a 1 ms loop.
        assert!(mm.fast_pole_per_sample > 2.0);
        // Stiff enough, but barely stable and almost undamped.
        assert!(per_sample_mm.routh_ratio > 1.0 && per_sample_mm.routh_ratio < 1.05);
        let zeta = least_damping_ratio(0.044, 0.8, &per_sample_mm.gains);
        assert!(zeta > 0.0 && zeta < 0.15, "ζ = {zeta}");
    }
}
