//! One vocabulary across the crates: glob imports of all four leaf crates compile together, the
//! shared items are the same items (no ambiguity), and one error type flows through `?` from
//! every crate.

use stiction_controllers::*;
use stiction_kinematics::*;
use stiction_plants::*;
use stiction_trajectories::*;

/// Builds one thing from each crate, every error through the same `?`.
fn assemble(period: f64, coulomb: f64, radius: f64) -> Result<(), ConfigError> {
    let period = Period::new(period)?; // core, through any crate
    Pid::new(PidConfig::new(2606.0, 1.09e5, 20.7), period)?; // controllers
    let friction = StribeckConfig::paper(coulomb).build()?; // plants
    Actuator::new(ActuatorConfig { period, ..ActuatorConfig::paper() }, friction)?;
    ThreePrps::new(ThreePrpsParams::<f64>::default())?; // kinematics
    Circle::builder(nalgebra::Vector3::zeros(), radius, 1.0).build()?; // trajectories
    Limits::symmetric(3.0)?; // the controllers' output limits; the trajectories' are MotionLimits
    Profile::new(0.0, 1e-3, MotionLimits::new(1.0, 1.0))?;
    Ok(())
}

fn generic_over_the_one_scalar<T: Real>(x: T) -> T {
    stiction_core::sign(x)
}

#[test]
fn every_crate_speaks_the_same_error() {
    assert!(assemble(1e-3, 0.4, 1.5e-3).is_ok());
    let errors = [
        assemble(-1.0, 0.4, 1.5e-3).unwrap_err(),
        assemble(1e-3, -0.4, 1.5e-3).unwrap_err(),
        assemble(1e-3, 0.4, -1.0).unwrap_err(),
    ];
    let named: Vec<_> = errors.iter().map(|e| (e.parameter, e.kind)).collect();
    assert_eq!(
        named,
        [
            ("period", ErrorKind::NotPositive),
            ("coulomb", ErrorKind::Negative),
            ("radius", ErrorKind::NotPositive),
        ]
    );
    assert_eq!(generic_over_the_one_scalar(-2.0_f32), -1.0);
}
