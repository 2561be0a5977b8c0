//! The method comparison's scenarios:
//! - the matrix holds every (path, friction, condition, method) once;
//! - on the nominal circle every friction-compensating method beats the plain PID, for every
//!   friction model;
//! - on the point-to-point path, the reversed integral the comparison builds (its direction rule
//!   with the command band) reverses exactly when the exact joint motion does, fed the
//!   interpolated command velocities the run recorded; a latch without the band does not, which
//!   is why the band is there;
//! - the real drive's condition: its own table, and what each of its elements costs on the
//!   circle (the README's numbers).

use std::collections::HashSet;

use nalgebra::{Isometry3, Translation3, Vector6};
use stiction::controllers::{
    AnyLaw, Controller, DirectionLatch, Measurement, Period, Reference, VelocitySource,
};
use stiction::kinematics::ParallelMechanism;
use stiction::paper::{Case, Condition, MethodDesign, PathKind};
use stiction::plants::{DriveConfig, FrictionKind};
use stiction::simulation::Axis;
use stiction::simulation::Record;
use stiction::trajectories::Trajectory;
use stiction::{CircleScenario, Method, MethodComparison};

#[test]
fn the_matrix_holds_every_case_once() {
    let cases = MethodComparison::paper().cases();
    let distinct: HashSet<String> = cases.iter().map(|c| format!("{c:?}")).collect();
    assert_eq!(cases.len(), 2 * 4 * 4 * 8); // paths x frictions x conditions x methods
    assert_eq!(distinct.len(), cases.len());
}

#[test]
fn the_circles_own_gains_are_the_comparisons_pid() {
    // A configuration's `controller.gains` (a tuned PID) reach every case's PID and reversed
    // integral, as they reach the circle's; before, the comparison kept the pole placement's.
    let gains = stiction::controllers::Gains { kp: 468.0, ki: 9339.0, kd: 5.86 };
    let comparison = MethodComparison {
        circle: CircleScenario { gains: Some(gains), ..CircleScenario::paper() },
        ..MethodComparison::paper()
    };
    for case in comparison.cases() {
        assert_eq!(comparison.design(&case).unwrap().pid.gains, gains, "{case:?}");
    }
    let paper = MethodComparison::paper();
    let case = paper.cases()[0];
    assert_ne!(paper.design(&case).unwrap().pid.gains, gains);
}

/// Max errors of `method` and of `than` on `case`'s path, friction and condition, m.
fn max_errors(comparison: &MethodComparison, case: Case, than: Method) -> (f64, f64) {
    let of = |method| comparison.run(&Case { method, ..case }).unwrap().error.max;
    (of(case.method), of(than))
}

#[test]
fn the_dwell_aware_column_beats_the_pid_on_the_point_to_point_path() {
    let comparison = MethodComparison::paper();
    // The goals where the law reaches them: 5x on Coulomb, 3x with stiction (Karnopp's sensor
    // case reaches 2x, the README says why), nominal and with the sensor.
    let goals = [
        (FrictionKind::Coulomb, Condition::Nominal, 5.0),
        (FrictionKind::Coulomb, Condition::Sensor, 5.0),
        (FrictionKind::Karnopp, Condition::Nominal, 3.0),
        (FrictionKind::Karnopp, Condition::Sensor, 2.0),
        (FrictionKind::LuGre, Condition::Nominal, 3.0),
        (FrictionKind::LuGre, Condition::Sensor, 3.0),
    ];
    for (friction, condition, factor) in goals {
        let case = Case {
            path: PathKind::PointToPoint,
            friction,
            condition,
            method: Method::ReversedDwell,
        };
        let (dwell, pid) = max_errors(&comparison, case, Method::Pid);
        assert!(dwell * factor < pid, "{friction:?}, {condition:?}: {dwell:e} against {pid:e} m");
    }
}

#[test]
fn on_the_nominal_circle_the_dwell_aware_column_is_the_reversed_integral() {
    let comparison = MethodComparison::paper();
    for friction in [FrictionKind::Coulomb, FrictionKind::LuGre] {
        let case = Case {
            path: PathKind::Circle,
            friction,
            condition: Condition::Nominal,
            method: Method::ReversedDwell,
        };
        let (dwell, reversed) = max_errors(&comparison, case, Method::ReversedIntegral);
        // 1 %: the goal. At a reversal the circle's command velocity spends at most a sample in
        // the band, where the law bleeds one sample and restores what it learnt.
        approx::assert_relative_eq!(dwell, reversed, max_relative = 0.01);
    }
}

#[test]
fn every_method_beats_the_pid_on_the_nominal_circle() {
    let comparison = MethodComparison::paper();
    for friction in MethodComparison::FRICTIONS {
        let case = |method| Case {
            path: PathKind::Circle,
            friction,
            condition: Condition::Nominal,
            method,
        };
        let pid = comparison.run(&case(Method::Pid)).unwrap();
        for method in &Method::ALL[1..] {
            let run = comparison.run(&case(*method)).unwrap();
            assert_eq!(run.forward_failures, 0);
            assert!(
                run.error.max < pid.error.max && run.error.rms < pid.error.rms,
                "{friction:?}, {method:?}: {:.1} / {:.1} um against the PID's {:.1} / {:.1} um",
                run.error.max * 1e6,
                run.error.rms * 1e6,
                pid.error.max * 1e6,
                pid.error.rms * 1e6
            );
        }
    }
}

/// Latched flips of a velocity series under the plain command-velocity sign (no band).
fn flips(velocities: impl Iterator<Item = f64>) -> usize {
    let mut latch = DirectionLatch::new(VelocitySource::Command, 0.0).unwrap();
    let at_rest = Measurement::new(0.0, 0.0);
    velocities.filter(|&v| latch.update(&Reference::new(0.0, v, 0.0), &at_rest)).count()
}

/// Direction changes of the design's own reversed-integral controller fed `velocities` as
/// command velocities (the axis held at the command, so only the direction rule acts).
fn reversals_of_the_method(design: &MethodDesign, velocities: &[f64]) -> usize {
    let period = Period::new(1e-3).unwrap();
    let Ok(AnyLaw::ReversedPid(mut law)) = design.build(Method::ReversedIntegral, period) else {
        panic!("the design builds a reversed integral");
    };
    let at_rest = Measurement::new(0.0, 0.0);
    let mut direction = law.direction();
    let mut count = 0;
    for &v in velocities {
        law.step(&Reference::new(0.0, v, 0.0), &at_rest);
        if law.direction() != direction {
            direction = law.direction();
            count += 1;
        }
    }
    count
}

/// The run's interpolated command velocity of `joint`, and the exact one at the same ticks
/// (inverse kinematics and Jacobian of the path itself).
fn joint_velocities(
    comparison: &MethodComparison,
    record: &Record,
    joint: usize,
) -> (Vec<f64>, Vec<f64>) {
    let mechanism = CircleScenario::mechanism().unwrap();
    let home = mechanism.home();
    let path = comparison.point_to_point.path(home.translation.vector).unwrap();
    let commanded = Record::joint(&record.joint_reference_velocity, joint).collect();
    let exact = record
        .time
        .iter()
        .map(|&t| {
            let sample = path.sample(t);
            let pose = Isometry3::from_parts(Translation3::from(sample.position), home.rotation);
            let (_, jacobian) = mechanism.inverse_with_jacobian(&pose).unwrap();
            let v = sample.velocity;
            (jacobian * Vector6::new(v.x, v.y, v.z, 0.0, 0.0, 0.0))[joint]
        })
        .collect();
    (commanded, exact)
}

#[test]
fn the_command_band_leaves_exactly_the_real_reversals() {
    let comparison = MethodComparison::paper();
    let case = Case {
        path: PathKind::PointToPoint,
        friction: stiction::FrictionKind::Coulomb,
        condition: Condition::Nominal,
        method: Method::Pid,
    };
    let design = comparison.design(&case).unwrap();
    let record = comparison.record(&case, &design).unwrap();
    let mut raw_spurious = 0;
    for joint in 0..3 {
        let (commanded, exact) = joint_velocities(&comparison, &record, joint);
        let real = flips(exact.into_iter());
        assert_eq!(reversals_of_the_method(&design, &commanded), real, "joint {joint}");
        raw_spurious += flips(commanded.into_iter()) - real;
    }
    // Without the band the interpolation's residue at the stops reads as reversals.
    assert!(raw_spurious > 0);
}

/// The real drive is a condition of its own: its cases are the table's at nominal friction with
/// the drive train in the plant, and the table's cases do not hold it.
#[test]
fn the_real_drive_has_its_own_cases() {
    let comparison = MethodComparison::paper();
    assert!(comparison.cases().iter().all(|c| c.condition != Condition::RealDrive));
    let real = comparison.cases_under(&[Condition::RealDrive]);
    assert_eq!(real.len(), 2 * 4 * 8); // paths x frictions x methods
    let scenario = comparison.scenario(&real[0]).unwrap();
    assert_eq!(scenario.axis.drive, DriveConfig::real());
    let nominal = Case { condition: Condition::Nominal, ..real[0] };
    let ideal = comparison.scenario(&nominal).unwrap();
    assert_eq!(
        CircleScenario { axis: Axis { drive: DriveConfig::paper(), ..scenario.axis }, ..scenario },
        ideal
    );
}

/// The README's account of the real drive on the circle with Coulomb friction, element by
/// element (PID / reversed max radial error, µm, as printed to 0.1 µm): the current loop changes
/// nothing, the resonance costs the reversed integral 20 µm, the cogging the rest.
#[test]
fn each_element_of_the_real_drive_costs_what_the_readme_says() {
    let real = DriveConfig::<f64>::real();
    let circle = CircleScenario::paper().with_friction(FrictionKind::Coulomb, 0.4).unwrap();
    let um = |x: f64| format!("{:.1}", x * 1e6);
    for (drive, pid, reversed) in [
        (DriveConfig { coil: real.coil, ..DriveConfig::paper() }, "107.6", "0.8"),
        (DriveConfig { transmission: real.transmission, ..DriveConfig::paper() }, "107.4", "20.0"),
        (DriveConfig { cogging: real.cogging, ..DriveConfig::paper() }, "121.1", "60.5"),
    ] {
        let scenario = CircleScenario { axis: Axis { drive, ..circle.axis }, ..circle };
        let runs = scenario.compare().unwrap();
        assert_eq!(
            (um(runs.pid.radial.max), um(runs.reversed.radial.max)),
            (pid.into(), reversed.into()),
            "{drive:?}"
        );
    }
}
