//! The closed loop has one clock: a drive builds its velocity estimate for its actuator's period,
//! and every actuator must run at the loop's control period (a mismatch is a typed error naming
//! `period`, not a silently wrong simulation).

use stiction::controllers::{ConfigError, ErrorKind, Period, Pid, PidConfig, Reference};
use stiction::kinematics::ParallelMechanism;
use stiction::plants::{
    Actuator, ActuatorConfig, CoulombConfig, PositionSensorConfig, VelocityEstimatorConfig,
    VelocityFilter,
};
use stiction::simulation::Error;
use stiction::simulation::{ClosedLoop, Drive, SensingConfig};
use stiction::trajectories::Circle;
use stiction::{CircleScenario, paper};

fn sensing() -> SensingConfig {
    SensingConfig {
        position: PositionSensorConfig::ideal(),
        velocity: VelocityEstimatorConfig { filter: VelocityFilter::Difference },
    }
}

fn mismatch() -> Error {
    Error::Config(ConfigError::new("period", ErrorKind::Mismatch { other: "control_period" }))
}

fn pid(period: Period<f64>) -> Pid<f64> {
    Pid::new(PidConfig::new(2606.0, 1.09e5, 20.7), period).unwrap()
}

/// The velocity estimate differences over the actuator's period, whatever it is: the drive
/// builds it for that period (a configuration of its own used to carry a period, refused at
/// run time when it was another).
#[test]
fn a_drive_estimates_velocity_at_its_actuators_period() {
    for seconds in [1e-3, 2e-3] {
        let period = Period::new(seconds).unwrap();
        let config = ActuatorConfig { period, ..paper::actuator() };
        let actuator = Actuator::new(config, CoulombConfig::new(0.0).build().unwrap()).unwrap();
        let mut drive = Drive::new(pid(period), actuator, &sensing(), 0.0).unwrap();
        let reference = Reference::setpoint(1e-3);
        let first = drive.tick(&reference); // at rest where the estimate was primed: 0 m/s
        assert_eq!(first.measurement.velocity, 0.0);
        let second = drive.tick(&reference); // one period of motion later
        assert!(second.measurement.position > 0.0);
        assert_eq!(second.measurement.velocity, second.measurement.position / seconds);
    }
}

#[test]
fn the_loop_refuses_actuators_at_another_period() {
    let mechanism = CircleScenario::mechanism().unwrap();
    let centre = mechanism.home().translation.vector;
    let circle = Circle::builder(centre, 1.5e-3, 1.0).build().unwrap();
    let slow = ActuatorConfig { period: Period::new(2e-3).unwrap(), ..paper::actuator() };
    let result = ClosedLoop::new(mechanism, circle, paper::rates(), |_, start, period| {
        let actuator = Actuator::new(slow, CoulombConfig::new(0.4).build()?)?;
        Drive::new(pid(period), actuator, &sensing(), start)
    });
    assert_eq!(result.err(), Some(mismatch()));
}
