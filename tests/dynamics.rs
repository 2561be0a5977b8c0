//! The 3-PRPS rigid-body model: the default masses, `M` over the workspace, the skew-symmetry
//! of `M' - 2C`, gravity, the reduction to six independent axes, and energy on the plant.

use approx::assert_abs_diff_eq;
use nalgebra::{Isometry3, SVector};
use proptest::prelude::*;
use stiction::controllers::{Regressor, RegressorSignals};
use stiction::dynamics::{Disc, JointMatrix, PrpsBody, PrpsBodyConfig, PrpsRegressor};
use stiction::kinematics::{ParallelMechanism, ThreePrps, apply_twist};
use stiction::plants::{
    Actuator, ActuatorConfig, Axes, Coulomb, CoulombConfig, CoupledConfig, CoupledPlant,
    IndependentMasses, RigidBody,
};

type Joints = SVector<f64, 6>;

fn mechanism() -> ThreePrps<f64> {
    ThreePrps::new(Default::default()).unwrap()
}

/// A body with a massless plate and the paper's body's joint masses, under `gravity`.
fn massless(gravity: f64) -> PrpsBody {
    let joint_masses = PrpsBody::paper().config().joint_masses;
    let config = PrpsBodyConfig { plate: Disc::massless(), joint_masses, gravity };
    PrpsBody::new(mechanism(), config).unwrap()
}

/// A pose about home within the strokes: up to 1.5 mm and 20 mrad each way (`None` if the
/// combination leaves a stroke).
fn reachable(offsets: [f64; 6]) -> Option<(Isometry3<f64>, Joints)> {
    let robot = mechanism();
    let [x, y, z, roll, pitch, yaw] = offsets;
    let pose = robot.pose_from_home(
        x * 1.5e-3,
        y * 1.5e-3,
        z * 1.5e-3,
        roll * 0.02,
        pitch * 0.02,
        yaw * 0.02,
    );
    robot.inverse(&pose).ok().map(|q| (pose, q))
}

fn unit() -> impl Strategy<Value = [f64; 6]> {
    proptest::array::uniform6(-1.0..1.0f64)
}

/// The default masses give every joint the paper's 0.044 kg at home, and are as documented.
#[test]
fn the_effective_mass_per_joint_at_home_is_the_papers() {
    let body = PrpsBody::paper();
    let m = body.mass_matrix(&Joints::zeros());
    for j in 0..6 {
        // A few roundings of sums of 0.044-sized terms.
        assert_abs_diff_eq!(m[(j, j)], ActuatorConfig::<f64>::paper().mass, epsilon = 1e-16);
    }
    let masses = body.config().joint_masses;
    for j in 0..3 {
        // The documented values, to the digits the docs give.
        assert_abs_diff_eq!(masses[j], 0.024, epsilon = 5e-5);
        assert_abs_diff_eq!(masses[3 + j], 0.0351, epsilon = 5e-5);
    }
    // The plate couples the joints at home: a carriage's neighbour feels -6.7 g of it.
    assert_abs_diff_eq!(m[(0, 1)], -0.04 / 6.0, epsilon = 1e-6);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// `M = J^-T Lambda J^-1 + M_joints` with `Lambda` positive semi-definite: symmetric (by
    /// construction, exactly) and at least `M_joints`, so its smallest eigenvalue is at least
    /// the smallest joint mass (up to the eigen solver's rounding, a relative 1e-12).
    #[test]
    fn mass_matrix_is_symmetric_positive_definite(offsets in unit()) {
        let Some((_, q)) = reachable(offsets) else { return Ok(()) };
        let body = PrpsBody::paper();
        let m = body.mass_matrix(&q);
        prop_assert_eq!(m, m.transpose());
        let floor = body.config().joint_masses.iter().copied().fold(f64::INFINITY, f64::min);
        let eigen = m.symmetric_eigenvalues();
        prop_assert!(eigen.min() >= floor * (1.0 - 1e-12), "{eigen:?}");
        prop_assert!(m.cholesky().is_some());
    }

    /// `M' - 2C` is skew-symmetric. `M'` is the central difference of `M` along the motion
    /// with joint velocities `q'` (the plate displaced by `+-h xi`, `xi = J^-1 q'`).
    ///
    /// Tolerance: `M` varies on the arm's length `l = 20 mm`; the displacement `h |xi|` is at
    /// most about 2e-5 m, so the truncation error `(h |xi|)^2 / l^2 / 6 |M'|` is a relative
    /// 2e-7 of `|M'|`, and rounding `eps |M| / h` is 1e-13 kg/s. The bound 1e-6 |M'| covers
    /// both fivefold; `|M'|` itself is asserted to be far from zero, so that the test has
    /// something to find.
    #[test]
    fn m_dot_minus_two_c_is_skew_symmetric(
        offsets in unit(),
        velocity in proptest::array::uniform6(-0.1..0.1f64),
    ) {
        let Some((pose, _)) = reachable(offsets) else { return Ok(()) };
        let body = PrpsBody::paper();
        let qd = Joints::from(velocity);
        let robot = body.mechanism();
        let xi = robot.jacobian(&pose).unwrap().try_inverse().unwrap() * qd;
        let h = 1e-4;
        let ahead = body.mass_matrix_at(&apply_twist(&pose, &(xi * h))).unwrap();
        let behind = body.mass_matrix_at(&apply_twist(&pose, &(xi * -h))).unwrap();
        let m_dot: JointMatrix = (ahead - behind) / (2.0 * h);
        let c = body.coriolis_matrix_at(&pose, &qd).unwrap();
        let n = m_dot - 2.0 * c;
        let size = m_dot.amax();
        prop_assert!(size > 1e-3 * qd.amax(), "M' = {m_dot}");
        prop_assert!((n + n.transpose()).amax() <= 1e-6 * size, "{}", n + n.transpose());
    }

    /// `g = dU/dq`: along the same motion, `dU/dt = g . q'` (central difference of the
    /// potential from the joints, through forward kinematics). The truncation error is a
    /// relative 2e-7 as above; forward kinematics' tolerance (1e-14 m) puts at most
    /// `0.15 kg * 9.81 * 1e-13 m / 2h`, 1e-10 W, into the difference: the bound 1e-6 of the
    /// largest term `|g| |q'|` covers both.
    #[test]
    fn gravity_is_the_gradient_of_the_potential(
        offsets in unit(),
        velocity in proptest::array::uniform6(-0.1..0.1f64),
    ) {
        let Some((pose, q)) = reachable(offsets) else { return Ok(()) };
        let body = PrpsBody::paper();
        let qd = Joints::from(velocity);
        let robot = body.mechanism();
        let xi = robot.jacobian(&pose).unwrap().try_inverse().unwrap() * qd;
        let h = 1e-4;
        let at = |s: f64| body.potential(&robot.inverse_geometric(&apply_twist(&pose, &(xi * s))).unwrap());
        let rate = (at(h) - at(-h)) / (2.0 * h);
        let g = body.gravity(&q);
        prop_assert!((rate - g.dot(&qd)).abs() <= 1e-6 * g.amax() * qd.amax(), "{rate} vs {}", g.dot(&qd));
    }

    /// With a massless plate the model is `M_joints`: diagonal, no Coriolis force, no gravity
    /// but the vertical stages' own weight, exactly (the plate's terms are products with zero).
    #[test]
    fn a_massless_plate_decouples_the_joints(
        offsets in unit(),
        velocity in proptest::array::uniform6(-0.1..0.1f64),
    ) {
        let Some((_, q)) = reachable(offsets) else { return Ok(()) };
        let body = massless(9.81);
        let masses = body.config().joint_masses;
        let qd = Joints::from(velocity);
        prop_assert_eq!(body.mass_matrix(&q), JointMatrix::from_diagonal(&Joints::from(masses)));
        prop_assert_eq!(body.coriolis_matrix(&q, &qd), JointMatrix::zeros());
        let weight = Joints::from([0.0, 0.0, 0.0, masses[3] * 9.81, masses[4] * 9.81, masses[5] * 9.81]);
        prop_assert_eq!(body.gravity(&q), weight);
    }
}

/// The paper's Coulomb friction level on every joint (N).
const COULOMB: f64 = 0.2;

fn paper_friction() -> [Coulomb<f64>; 6] {
    [CoulombConfig::paper(COULOMB).build().unwrap(); 6]
}

/// Currents driving joint `j` from `offset * j` s on for 0.1 s at 20 Hz through stick, slip
/// and reversals (up to about 0.5 mm), holding it (0.1 A, below breakaway) before and after.
fn currents(k: u32, offset: f64) -> [f64; 6] {
    let t = f64::from(k) * 1e-3;
    core::array::from_fn(|j| {
        let turn = t - offset * j as f64;
        if (0.0..0.1).contains(&turn) {
            0.45 * (2.0 * core::f64::consts::PI * 20.0 * turn).sin() + 0.05
        } else {
            0.1
        }
    })
}

/// The massless-plate body on the coupled plant against the same joints on
/// [`IndependentMasses`], bit for bit (the same `M`, zero `C` and `g`: the same arithmetic),
/// and against six [`Actuator`]s with the same masses, driven one joint at a time, to
/// rounding: the plants' documented difference (a Cholesky solve against a reciprocal, a few ulp
/// of 0.05 m/s per sub-step) over 8000 sub-steps, re-synchronized at every stop, is at most
/// `8000 * 1e-17`, 1e-13; the tolerance is that linear bound.
#[test]
fn a_massless_plate_is_six_independent_axes() {
    let body = massless(0.0);
    let masses = body.config().joint_masses;
    let config = CoupledConfig::paper();
    let mut coupled = CoupledPlant::new(config, body, paper_friction()).unwrap();
    let independent = IndependentMasses::new(masses).unwrap();
    let mut reference = CoupledPlant::new(config, independent, paper_friction()).unwrap();
    let mut axes = Axes::new(core::array::from_fn(|j| {
        let config = ActuatorConfig { mass: masses[j], ..ActuatorConfig::paper() };
        Actuator::new(config, paper_friction()[j]).unwrap()
    }));
    let (mut travel, mut position, mut velocity) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..800 {
        let i = currents(k, 0.12);
        let (a, b, c) = (coupled.step(&i), reference.step(&i), axes.step(&i));
        assert_eq!(a, b, "period {k}");
        for (a, c) in a.iter().zip(&c) {
            travel = travel.max(a.position.abs());
            position = position.max((a.position - c.position).abs());
            velocity = velocity.max((a.velocity - c.velocity).abs());
            assert_eq!(a.velocity == 0.0, c.velocity == 0.0, "period {k}: same stick decisions");
        }
    }
    assert_eq!(coupled.faults(), 0);
    assert!(travel > 2e-4 && travel < 3e-3, "travel {travel} m, within the strokes");
    assert!(position < 1e-13 && velocity < 1e-13, "{position:e} m, {velocity:e} m/s");
}

/// The largest energy error `|E(t) - E(0)|` (J) of the frictionless, undriven manipulator
/// thrown from home (carriages at up to 0.1 m/s, vertical stages up at 0.05 m/s) under gravity,
/// over 20 ms in periods of 1 ms with `substeps` sub-steps.
fn drift(substeps: u32) -> f64 {
    let config = CoupledConfig { substeps, ..CoupledConfig::paper() };
    let friction = [CoulombConfig::new(0.0).build().unwrap(); 6];
    let mut plant = CoupledPlant::new(config, PrpsBody::paper(), friction).unwrap();
    plant.reset(&Joints::zeros(), &Joints::from([0.1, -0.06, 0.08, 0.05, 0.03, 0.04]));
    let start = plant.energy();
    let mut worst: f64 = 0.0;
    for _ in 0..20 {
        plant.step(&[0.0; 6]);
        worst = worst.max((plant.energy() - start).abs());
    }
    assert_eq!(plant.faults(), 0);
    worst
}

/// Halving the sub-step divides the drift by 4: the plant's Heun method is second order on
/// the 3-PRPS too.
///
/// Measured (1 to 16 sub-steps of 1 ms): drifts 2.29e-10, 5.73e-11, 1.43e-11, 3.58e-12,
/// 8.96e-13 J; ratios 3.9951, 3.9975, 3.9988, 3.9994 (the deviation from 4 halves with `h`, the
/// `c_3 h^3` term of the drift). The tolerance 0.05 is ten times the largest deviation and
/// excludes orders 1 and 3 (ratios 2 and 8) by far; forward kinematics' noise (a relative
/// 1e-12 of `M`, 1e-16 J of the 1e-4 J of kinetic energy) is far below the smallest drift.
#[test]
fn frictionless_energy_is_conserved_at_second_order() {
    let drifts: Vec<f64> = [1, 2, 4, 8, 16].iter().map(|&n| drift(n)).collect();
    let ratios: Vec<f64> = drifts.windows(2).map(|p| p[0] / p[1]).collect();
    println!("drifts {drifts:?} J, ratios {ratios:?}");
    for ratio in ratios {
        assert!((ratio - 4.0).abs() < 0.05, "drifts {drifts:?}: ratio {ratio}");
    }
}

/// Bad masses are named.
#[test]
fn configuration_errors_name_the_parameter() {
    let robot = mechanism();
    let good = PrpsBodyConfig::paper(&robot).unwrap();
    let bad = |config| PrpsBody::new(robot, config).unwrap_err().parameter;
    assert_eq!(bad(PrpsBodyConfig { gravity: -1.0, ..good }), "gravity");
    assert_eq!(bad(PrpsBodyConfig { joint_masses: [0.0; 6], ..good }), "joint_masses");
    let plate = Disc { mass: f64::NAN, ..Disc::paper() };
    assert_eq!(bad(PrpsBodyConfig { plate, ..good }), "plate.mass");
    let heavy = Disc { mass: 0.1, ..Disc::paper() };
    let err = PrpsBodyConfig::matched(&robot, heavy, 0.044, 9.81).unwrap_err();
    assert_eq!(err.parameter, "effective_mass");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// The regressor is the model: `Y a = M q_r'' + C q_r' + g + F_c sgn(q') + F_v q'` for a
    /// random plate, joint masses and friction, at random signals. Both sides are sums of a few
    /// dozen products of the same terms, rounded differently: a relative 1e-12 of the largest
    /// term (about 1e3 times the unit roundoff) bounds the difference.
    #[test]
    fn the_regressor_is_linear_in_the_models_parameters(
        offsets in unit(),
        plate in (0.0..0.1f64, 0.02..0.08f64, 0.0..0.01f64),
        masses in proptest::array::uniform6(0.01..0.1f64),
        friction in proptest::array::uniform6(0.0..1.0f64),
        signals in proptest::array::uniform3(proptest::array::uniform6(-1.0..1.0f64)),
    ) {
        let Some((_, q)) = reachable(offsets) else { return Ok(()) };
        let (mass, radius, thickness) = plate;
        let config = PrpsBodyConfig { plate: Disc { mass, radius, thickness }, joint_masses: masses, gravity: 9.81 };
        let body = PrpsBody::new(mechanism(), config).unwrap();
        let [qd, qr_d, qr_dd] = signals.map(Joints::from);
        let (qd, qr_d, qr_dd) = (qd * 0.1, qr_d * 0.1, qr_dd * 20.0);
        let (coulomb, viscous) = (friction, friction.map(|f| 0.4 * f));
        let a = PrpsRegressor::parameters(&body, coulomb, viscous);
        let regressor = PrpsRegressor::new(body.clone());
        let y = regressor.regressor(&RegressorSignals {
            position: q,
            velocity: qd,
            command_velocity: qr_d,
            reference_velocity: qr_d,
            reference_acceleration: qr_dd,
        });
        let friction = Joints::from_fn(|j, _| coulomb[j] * qd[j].signum() + viscous[j] * qd[j]);
        let inertial = body.mass_matrix(&q) * qr_dd;
        let coriolis = body.coriolis_matrix(&q, &qd) * qr_d;
        let model = inertial + coriolis + body.gravity(&q) + friction;
        let scale = inertial.amax().max(coriolis.amax()).max(body.gravity(&q).amax()).max(friction.amax());
        prop_assert!((y * a - model).amax() <= 1e-12 * scale, "{} vs {}", y * a, model);
    }
}
