//! A single axis under the paper's PID: a sine tracked and written as CSV with its units, and a
//! run too long to record refused (moved here from the simulation crate's unit tests, since
//! they run on the paper's friction presets and gains).

use stiction::FrictionKind;
use stiction::controllers::Pid;
use stiction::paper::tuning::paper_design;
use stiction::plants::{PositionSensorConfig, VelocityEstimatorConfig, VelocityFilter};
use stiction::simulation::Error;
use stiction::simulation::{AXIS_CSV_HEADER, SensingConfig, simulate_axis};
use stiction::trajectories::Sine;

fn sensing() -> SensingConfig {
    SensingConfig {
        position: PositionSensorConfig::ideal(),
        velocity: VelocityEstimatorConfig {
            filter: VelocityFilter::FirstOrder { time_constant: 1e-3 },
        },
    }
}

#[test]
fn a_sine_is_tracked_and_written_with_units() {
    let axis = stiction::paper::axis(FrictionKind::Stribeck, 0.4).unwrap();
    let pid = Pid::new(paper_design().pid_config(3.0), axis.actuator.period).unwrap();
    let sine = Sine::builder(1.5e-3, 1.0).build().unwrap();
    let record = simulate_axis(&axis, &sensing(), pid, &sine, 2.0).unwrap();
    assert_eq!(record.samples.len(), 2001);
    // The PID's friction error on the paper's axis is a few tenths of a millimetre at most
    // (the circle's joints see the same: 0.13 mm of radial error).
    let error = record.tracking(1.0);
    assert!(error.max > 1e-6 && error.max < 0.5e-3, "{error:?}");
    let mut csv = Vec::new();
    record.write_csv(&mut csv).unwrap();
    let text = String::from_utf8(csv).unwrap();
    assert_eq!(text.lines().count(), 2002);
    assert_eq!(text.lines().next().unwrap(), AXIS_CSV_HEADER.join(","));
    let last: Vec<f64> =
        text.lines().last().unwrap().split(',').map(|x| x.parse().unwrap()).collect();
    let s = record.samples[2000];
    assert_eq!(last[..3], [s.time, s.reference, s.reference_velocity]);
    assert_eq!(last[13], s.friction);
}

#[test]
fn a_run_too_long_to_record_is_refused() {
    let axis = stiction::paper::axis(FrictionKind::Coulomb, 0.4).unwrap();
    let pid = Pid::new(paper_design().pid_config(3.0), axis.actuator.period).unwrap();
    let sine = Sine::builder(1.5e-3, 1.0).build().unwrap();
    for duration in [-1.0, f64::NAN, 1e9] {
        match simulate_axis(&axis, &sensing(), pid, &sine, duration) {
            Err(Error::Config(e)) => assert_eq!(e.parameter, "duration"),
            other => panic!("{duration}: {:?}", other.map(|r| r.samples.len())),
        }
    }
}
