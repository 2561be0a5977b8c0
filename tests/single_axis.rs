//! A single axis under the paper's PID: a sine tracked and written as CSV with its units, and a
//! run too long to record refused (moved here from the simulation crate's unit tests, since
//! they run on the paper's friction presets and gains).

use stiction::FrictionKind;
use stiction::controllers::Pid;
use stiction::paper::tuning::paper_design;
use stiction::plants::{
    CoggingConfig, DriveConfig, PositionSensorConfig, VelocityEstimatorConfig, VelocityFilter,
};
use stiction::simulation::{
    AXIS_CSV_HEADER, AxisRecord, Error, SensingConfig, simulate_axis, simulate_axis_with_drive,
};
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

/// The single-axis run through a drive train: the paper's (ideal) drive gives the run of
/// `simulate_axis` bit for bit, for every friction model; the real drive (current loop,
/// resonance, cogging) runs the same PID to a finite, different record, the sensor on the load.
#[test]
fn the_paper_drive_runs_the_same_axis_bit_for_bit_and_the_real_drive_runs() {
    let period = stiction::paper::actuator().period;
    let pid = Pid::new(paper_design().pid_config(3.0), period).unwrap();
    let sine = Sine::builder(1.5e-3, 1.0).build().unwrap();
    let paper = DriveConfig::paper();
    for kind in FrictionKind::ALL {
        let axis = stiction::paper::axis(kind, 0.4).unwrap();
        let ideal = simulate_axis(&axis, &sensing(), pid, &sine, 1.0).unwrap();
        let drive = simulate_axis_with_drive(&axis, &paper, &sensing(), pid, &sine, 1.0).unwrap();
        // The records as bit patterns: `-0.0` and `0.0` differ.
        let bits = |r: &AxisRecord| -> Vec<u64> {
            r.samples.iter().flat_map(|s| s.row()).map(f64::to_bits).collect()
        };
        assert_eq!(bits(&ideal), bits(&drive), "{kind}");
    }
    let axis = stiction::paper::axis(FrictionKind::Stribeck, 0.4).unwrap();
    let ideal = simulate_axis(&axis, &sensing(), pid, &sine, 2.0).unwrap().tracking(1.0);
    let real = DriveConfig::real();
    let record = simulate_axis_with_drive(&axis, &real, &sensing(), pid, &sine, 2.0).unwrap();
    assert!(record.samples.iter().all(|s| s.row().iter().all(|x| x.is_finite())));
    let error = record.tracking(1.0);
    println!("max error: ideal {:.4} mm, real drive {:.4} mm", ideal.max * 1e3, error.max * 1e3);
    assert!(error.max > 1e-6 && error.max < 1e-3 && error.max != ideal.max, "{error:?}");
    // A bad drive is named.
    let bad = DriveConfig { cogging: Some(CoggingConfig { pitch: 0.0, amplitude: 0.1 }), ..paper };
    match simulate_axis_with_drive(&axis, &bad, &sensing(), pid, &sine, 1.0) {
        Err(Error::Config(e)) => assert_eq!(e.parameter, "pitch"),
        other => panic!("{:?}", other.map(|r| r.samples.len())),
    }
}
