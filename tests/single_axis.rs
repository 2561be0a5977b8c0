//! A single axis under the paper's PID: a sine tracked and written as CSV with its units, and a
//! run too long to record refused (moved here from the simulation crate's unit tests, since
//! they run on the paper's friction presets and gains).

use stiction::FrictionKind;
use stiction::controllers::Pid;
use stiction::controllers::Reference;
use stiction::paper::tuning::paper_design;
use stiction::plants::{
    Actuator, CoggingConfig, DriveConfig, PositionSensorConfig, State, VelocityEstimatorConfig,
    VelocityFilter,
};
use stiction::simulation::{
    AXIS_CSV_HEADER, Axis, AxisRecord, Error, SensingConfig, Servo, simulate_axis,
};
use stiction::trajectories::{Sine, Trajectory};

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

/// The single-axis run through the axis's drive train: the paper's (ideal) drive gives the
/// actuator's run bit for bit, for every friction model; the real drive (current loop,
/// resonance, cogging) runs the same PID to a finite, different record, the sensor on the load.
#[test]
fn the_paper_drive_runs_the_same_axis_bit_for_bit_and_the_real_drive_runs() {
    let period = stiction::paper::actuator().period;
    let pid = Pid::new(paper_design().pid_config(3.0), period).unwrap();
    let sine = Sine::builder(1.5e-3, 1.0).build().unwrap();
    let paper = DriveConfig::paper();
    for kind in FrictionKind::ALL {
        let axis = stiction::paper::axis(kind, 0.4).unwrap();
        assert_eq!(axis.drive, paper, "{kind}");
        let record = simulate_axis(&axis, &sensing(), pid, &sine, 1.0).unwrap();
        // The same loop by hand on the bare actuator, compared as bit patterns (`-0.0` and
        // `0.0` differ): position before each tick and the command of each.
        let mut actuator = Actuator::new(axis.actuator_config(), axis.friction).unwrap();
        let start = sine.sample(0.0).position;
        actuator.reset(State { position: start, velocity: 0.0 });
        let mut servo = Servo::new(pid, &sensing(), period, start).unwrap();
        let by_hand: Vec<[u64; 2]> = (0..record.samples.len())
            .map(|k| {
                let wanted = sine.sample(k as f64 * period.seconds());
                let reference =
                    Reference::new(wanted.position, wanted.velocity, wanted.acceleration);
                let before = actuator.state().position;
                let (_, output) = servo.control(before, &reference);
                actuator.step(output.command);
                [before.to_bits(), output.command.to_bits()]
            })
            .collect();
        let bits = |r: &AxisRecord| -> Vec<[u64; 2]> {
            r.samples.iter().map(|s| [s.position.to_bits(), s.command.to_bits()]).collect()
        };
        assert_eq!(bits(&record), by_hand, "{kind}");
    }
    let axis = stiction::paper::axis(FrictionKind::Stribeck, 0.4).unwrap();
    let ideal = simulate_axis(&axis, &sensing(), pid, &sine, 2.0).unwrap().tracking(1.0);
    let real = Axis { drive: DriveConfig::real(), ..axis };
    let record = simulate_axis(&real, &sensing(), pid, &sine, 2.0).unwrap();
    assert!(record.samples.iter().all(|s| s.row().iter().all(|x| x.is_finite())));
    let error = record.tracking(1.0);
    println!("max error: ideal {:.4} mm, real drive {:.4} mm", ideal.max * 1e3, error.max * 1e3);
    assert!(error.max > 1e-6 && error.max < 1e-3 && error.max != ideal.max, "{error:?}");
    // A bad drive is named.
    let bad = DriveConfig { cogging: Some(CoggingConfig { pitch: 0.0, amplitude: 0.1 }), ..paper };
    match simulate_axis(&Axis { drive: bad, ..axis }, &sensing(), pid, &sine, 1.0) {
        Err(Error::Config(e)) => assert_eq!(e.parameter, "pitch"),
        other => panic!("{:?}", other.map(|r| r.samples.len())),
    }
}
