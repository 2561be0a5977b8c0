//! The coupled rigid-body plant: the test body's model, energy, the contact problem of coupled
//! stick-slip, and the reduction to independent actuators.

use approx::assert_relative_eq;
use nalgebra::{Matrix2, SMatrix, SVector, Vector2};
use proptest::prelude::*;
use stiction_plants::*;

/// A planar two-link arm (two uniform rods, revolute joints, angles from the horizontal, the
/// elbow angle relative to the first link) in a vertical plane: the textbook model with a
/// genuinely configuration-dependent `M(q)`, so that `C` matters.
#[derive(Clone, Copy, Debug)]
struct Arm {
    /// `I_1 + I_2 + m_1 l_c1^2 + m_2 (l_1^2 + l_c2^2)` (kg m^2).
    a: f64,
    /// `m_2 l_1 l_c2` (kg m^2).
    b: f64,
    /// `I_2 + m_2 l_c2^2` (kg m^2).
    d: f64,
    /// `(m_1 l_c1 + m_2 l_1) g` (N m).
    g1: f64,
    /// `m_2 l_c2 g` (N m).
    g2: f64,
}

impl Arm {
    /// Two 1 kg, 1 m rods under gravity `g` (m/s^2).
    fn rods(g: f64) -> Self {
        let (m, l) = (1.0, 1.0);
        let (lc, inertia) = (l / 2.0, m * l * l / 12.0);
        Self {
            a: 2.0 * inertia + m * lc * lc + m * (l * l + lc * lc),
            b: m * l * lc,
            d: inertia + m * lc * lc,
            g1: (m * lc + m * l) * g,
            g2: m * lc * g,
        }
    }
}

impl RigidBody<f64, 2> for Arm {
    fn mass_matrix(&self, q: &Vector2<f64>) -> Matrix2<f64> {
        let c = q[1].cos();
        let off = self.d + self.b * c;
        Matrix2::new(self.a + 2.0 * self.b * c, off, off, self.d)
    }

    fn coriolis_matrix(&self, q: &Vector2<f64>, qd: &Vector2<f64>) -> Matrix2<f64> {
        let h = self.b * q[1].sin();
        Matrix2::new(-h * qd[1], -h * (qd[0] + qd[1]), h * qd[0], 0.0)
    }

    fn gravity(&self, q: &Vector2<f64>) -> Vector2<f64> {
        let outer = self.g2 * (q[0] + q[1]).cos();
        Vector2::new(self.g1 * q[0].cos() + outer, outer)
    }

    fn potential(&self, q: &Vector2<f64>) -> f64 {
        self.g1 * q[0].sin() + self.g2 * (q[0] + q[1]).sin()
    }
}

fn coulomb(level: f64) -> Friction<f64> {
    CoulombConfig::new(level).build().unwrap().into()
}

fn stribeck(coulomb: f64, stiction: f64) -> Friction<f64> {
    let config = StribeckConfig { coulomb, stiction, ..StribeckConfig::paper(coulomb) };
    config.build().unwrap().into()
}

/// A two-joint arm plant with one sub-step per `period` (s), so that every step is a sub-step.
fn arm_plant(
    arm: Arm,
    friction: [Friction<f64>; 2],
    period: f64,
    substeps: u32,
) -> CoupledPlant<f64, Arm, Friction<f64>, 2> {
    let joint = JointConfig { force_constant: 1.0, current_limit: f64::INFINITY };
    let config =
        CoupledConfig { joints: [joint; 2], period: Period::new(period).unwrap(), substeps };
    CoupledPlant::new(config, arm, friction).unwrap()
}

/// The largest energy error `|E(t) - E(0)|` (J) of the frictionless, undriven arm released at
/// rest from `(0.3, 0.8)` rad, over 1 s in periods of 1 ms with `substeps` sub-steps.
fn drift(substeps: u32) -> f64 {
    let mut plant = arm_plant(Arm::rods(9.81), [coulomb(0.0), coulomb(0.0)], 1e-3, substeps);
    plant.reset(&Vector2::new(0.3, 0.8), &Vector2::zeros());
    let start = plant.energy();
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        plant.step(&[0.0; 2]);
        worst = worst.max((plant.energy() - start).abs());
    }
    worst
}

/// Halving the sub-step divides the drift by 4: Heun's method is second order.
///
/// Measured (1 to 16 sub-steps of 1 ms): drifts 3.6e-4, 9.1e-5, 2.3e-5, 5.7e-6, 1.4e-6 J of
/// about 14 J swinging; ratios 3.9897, 3.9946, 3.9973, 3.9987. The drift is `c_2 h^2 + c_3 h^3`,
/// so the ratio is `4 + 2 (c_3 / c_2) h + O(h^2)`: its deviation from 4 halves with `h` (0.010
/// at 1 ms). The tolerance 0.05 is five times the largest deviation, and excludes orders 1 and
/// 3 (ratios 2 and 8) by far.
#[test]
fn frictionless_energy_is_conserved_at_second_order() {
    let drifts: Vec<f64> = [1, 2, 4, 8, 16].iter().map(|&n| drift(n)).collect();
    for pair in drifts.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!((ratio - 4.0).abs() < 0.05, "drifts {drifts:?}: ratio {ratio}");
    }
}

/// The arm with friction on both joints, undriven, released at rest from `q0`: the energy
/// after each sub-step (one per period).
fn energies(q0: Vector2<f64>, friction: [Friction<f64>; 2], h: f64) -> Vec<f64> {
    let mut plant = arm_plant(Arm::rods(9.81), friction, h, 1);
    plant.reset(&q0, &Vector2::zeros());
    let mut e = vec![plant.energy()];
    for _ in 0..(2.0 / h) as usize {
        plant.step(&[0.0; 2]);
        e.push(plant.energy());
    }
    assert_eq!(plant.unresolved(), 0);
    e
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// With friction the energy never increases, sub-step by sub-step, not even by rounding:
    /// friction from 1 mN m (far below the 15 N m of gravity) to 5 N m, through swings,
    /// stops, coupled sticking and breakaway. A stop takes out its joint's residual velocity by
    /// an impulse on that joint, which can only remove kinetic energy (see the plant's docs);
    /// held phases keep the state, and so the energy, bit for bit.
    #[test]
    fn friction_never_adds_energy(
        q1 in -1.5..1.5f64,
        q2 in -2.5..2.5f64,
        fc1 in 0.001..5.0f64,
        fc2 in 0.001..5.0f64,
        ratio in 1.0..1.5f64,
    ) {
        let friction = [stribeck(fc1, ratio * fc1), coulomb(fc2)];
        let e = energies(Vector2::new(q1, q2), friction, 1e-4);
        let worst = e.windows(2).map(|w| w[1] - w[0]).fold(f64::NEG_INFINITY, f64::max);
        prop_assert!(worst <= 0.0, "worst increase {worst:e}");
    }
}
