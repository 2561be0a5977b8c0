//! The gain design API: the laws' gains from one axis, and the sampled-loop check against the
//! crates' own closed loop.

use approx::assert_relative_eq;
use nalgebra::Vector5;
use stiction::controllers::{Gains, Pid, Reference, SlotineLi};
use stiction::design::{DesignWarning, MAX_BANDWIDTH_PER_SAMPLE, PolePlacement};
use stiction::plants::{
    Actuator, ActuatorConfig, CoulombConfig, Period, PositionSensorConfig, VelocityEstimatorConfig,
    VelocityFilter,
};
use stiction::tuning::{PAPER_BANDWIDTH, least_damping_ratio, paper_design};
use stiction::{Drive, SensingConfig};

fn axis_at(period: f64, hz: f64) -> PolePlacement {
    let period = Period::new(period).unwrap();
    PolePlacement::new(0.044, 0.8, period, 2.0 * core::f64::consts::PI * hz).unwrap()
}

#[test]
fn slotine_li_and_the_reversed_integral_share_the_pid_loop() {
    for hz in [10.0, 20.0, 40.0] {
        let pole = axis_at(1e-3, hz);
        let pid = pole.gains();
        let c = pole.slotine_li();
        // Eq. 10's mapping, and the derivative gain including m̂ Λ; rounding only.
        assert_relative_eq!(c.kd * c.lambda + c.gamma, pid.kp, max_relative = 1e-12);
        assert_relative_eq!(c.gamma * c.lambda, pid.ki, max_relative = 1e-12);
        assert_relative_eq!(c.kd + c.mass * c.lambda, pid.kd, max_relative = 1e-12);
        assert_relative_eq!(c.mass, pole.mass() / pole.force_constant(), max_relative = 1e-15);
        // Eq. 16's gains from those parameters are the PID's (rounding only).
        let reversed = pole.reversed_gains();
        assert_relative_eq!(reversed.kp, pid.kp, max_relative = 1e-12);
        assert_relative_eq!(reversed.ki, pid.ki, max_relative = 1e-12);
        assert_relative_eq!(reversed.kd, pid.kd, max_relative = 1e-12);
        // So the linear closed loop is the PID's critically damped triple pole (the eigen
        // solver splits a triple root by about eps^(1/3): damping within 1e-4 of 1).
        let zeta = least_damping_ratio(pole.mass(), pole.force_constant(), &pid);
        assert_relative_eq!(zeta, 1.0, epsilon = 1e-4);
        assert!(SlotineLi::new(c).is_ok());
    }
}

#[test]
fn the_pid_derivative_gain_alone_leaves_no_real_solution() {
    // Why K_D is not taken equal to the PID's: K_D Λ² - K_P Λ + K_I = 0 has a negative
    // discriminant for the pole-placement gains (9 - 12 in units of (m ω² / K_t)²).
    let g: Gains<f64> = paper_design().gains();
    assert!(g.kp * g.kp - 4.0 * g.kd * g.ki < 0.0);
}

#[test]
fn a_bad_axis_is_named() {
    let period = Period::new(1e-3).unwrap();
    for (mass, kt, w, parameter) in [
        (0.0, 0.8, 100.0, "mass"),
        (f64::NAN, 0.8, 100.0, "mass"),
        (0.044, -1.0, 100.0, "force_constant"),
        (0.044, 0.8, 0.0, "bandwidth"),
        (0.044, 0.8, f64::INFINITY, "bandwidth"),
    ] {
        let e = PolePlacement::new(mass, kt, period, w).unwrap_err();
        assert_eq!(e.parameter, parameter);
    }
    assert_eq!(paper_design().with_bandwidth(-1.0).unwrap_err().parameter, "bandwidth");
}

/// The sampled model is the crates' loop: a frictionless axis under the PID from an initial
/// offset, with the 1 ms velocity filter, follows `z⁺ = A z` sample for sample.
#[test]
fn the_sampled_model_is_the_simulated_loop() {
    let design = paper_design();
    let actuator = ActuatorConfig { current_limit: f64::INFINITY, ..ActuatorConfig::paper() };
    let frictionless = CoulombConfig::new(0.0).build().unwrap();
    let sensing = SensingConfig {
        position: PositionSensorConfig::ideal(),
        velocity: VelocityEstimatorConfig {
            period: 1e-3,
            filter: VelocityFilter::FirstOrder { time_constant: 1e-3 },
        },
    };
    let pid = Pid::new(design.pid_config(f64::INFINITY)).unwrap();
    let start = 1e-4;
    let plant = Actuator::new(actuator, frictionless).unwrap();
    let mut drive = Drive::new(pid, plant, &sensing, start).unwrap();
    let model = design.sampled(Some(1e-3));
    // The estimator's first sample has no previous reading: as if the previous one were equal.
    let mut z = Vector5::new(start, 0.0, start, 0.0, 0.0);
    let at_rest = Reference::new(0.0, 0.0, 0.0);
    for k in 0..300 {
        let tick = drive.tick(&at_rest);
        z = model.transition() * z;
        // Heun's method is exact for the constant force of a period, so the two differ by
        // rounding only: 1e-12 of the 0.1 mm offset leaves room for 300 samples of it.
        assert!((tick.state.position - z[0]).abs() < 1e-16 + 1e-12 * start, "sample {k}");
        assert!((tick.state.velocity - z[1]).abs() < 1e-12, "sample {k}");
    }
    assert!(drive.controller().integral().is_finite());
}

#[test]
fn the_paper_design_is_stable_and_within_the_sample_rate() {
    let design = paper_design();
    assert_relative_eq!(design.bandwidth(), PAPER_BANDWIDTH);
    assert!(design.sampled(Some(1e-3)).is_stable());
    assert!(design.warnings(Some(1e-3)).is_empty());
    assert!(design.bandwidth() * 1e-3 < MAX_BANDWIDTH_PER_SAMPLE);
}

#[test]
fn too_much_bandwidth_is_warned_and_instability_found() {
    // 60 Hz on 1 kHz: beyond the 50 Hz the rule allows, still stable.
    let fast = axis_at(1e-3, 60.0);
    assert!(fast.sampled(None).is_stable());
    assert!(matches!(
        fast.warnings(None)[..],
        [DesignWarning::BandwidthBeyondSampleRate { supported, .. }]
            if (supported - 100.0 * core::f64::consts::PI).abs() < 1e-9
    ));
    // 100 Hz: the continuous design is stable, the sampled loop is not.
    let unstable = axis_at(1e-3, 100.0);
    assert!(!unstable.sampled(None).is_stable());
    assert!(matches!(unstable.warnings(None).last(), Some(DesignWarning::Unstable { .. })));
}

#[test]
fn the_sampled_poles_approach_the_design_as_the_period_shrinks() {
    // Without a velocity filter the continuous design is the limit: the sum of the three
    // dominant poles tends to -3ω, with an error of first order in h (the backward difference
    // and the hold each delay by about h/2).
    let error = |h: f64| {
        let design = axis_at(h, 20.0);
        let mut poles = design.sampled(None).continuous_poles();
        poles.sort_by(|a, b| b.re.total_cmp(&a.re));
        let sum: f64 = poles.iter().take(3).map(|p| p.re).sum();
        sum / (-3.0 * design.bandwidth()) - 1.0
    };
    let (coarse, fine) = (error(1e-4), error(5e-5));
    assert!(coarse.abs() < 0.05, "{coarse}");
    // First order: halving h halves the error, to within 10 % (the next order's share at
    // ω h = 0.0126).
    assert_relative_eq!(fine / coarse, 0.5, max_relative = 0.1);
}
