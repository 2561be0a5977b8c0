//! The circle on the coupled rigid body: the coupled loop against the decoupled one, and
//! gravity on the vertical joints.

use stiction::controllers::{Period, Pid, PidConfig};
use stiction::dynamics::{Dynamics, PrpsBody};
use stiction::paper::{Case, Condition, PathKind};
use stiction::plants::{
    Actuator, CoupledConfig, CoupledPlant, DriveConfig, IndependentMasses, JointConfig,
    PositionSensorConfig, RigidBody, StribeckConfig, VelocityEstimatorConfig, VelocityFilter,
};
use stiction::simulation::{Axis, ClosedLoop, CoupledLoop, Drive, Record, SensingConfig, Servo};
use stiction::{CircleScenario, FrictionKind, Method, MethodComparison, paper};

fn coupled() -> CircleScenario {
    CircleScenario { dynamics: Dynamics::Coupled, ..CircleScenario::paper() }
}

fn column(series: &[[f64; 6]], joint: usize) -> Vec<f64> {
    Record::joint(series, joint).collect()
}

fn sensing() -> SensingConfig {
    SensingConfig {
        position: PositionSensorConfig::ideal(),
        velocity: VelocityEstimatorConfig { filter: VelocityFilter::Difference },
    }
}

fn pid(period: Period<f64>) -> Pid<f64> {
    Pid::new(PidConfig::new(2606.0, 1.09e5, 20.7), period).unwrap()
}

/// The coupled loop on six independent masses is the decoupled loop: the same host, sensing
/// and controllers, and a plant that is six actuators up to the plant's documented
/// differences (rounding, and Heun splits: a joint's stop splits the sub-step of the joints
/// still moving, a local error of Heun's order each; `plants/tests/coupled.rs` bounds them).
/// Measured over 500 ms (the ramp-in, carriages reversing): 1.0e-11 m. The tolerance 1e-9 m is
/// a hundred times that and far below what an error of the loop's assembly would give (a
/// tick of delay on a carriage at 9 mm/s: 9 um).
#[test]
fn the_coupled_loop_on_independent_masses_is_the_decoupled_loop() {
    let mechanism = CircleScenario::mechanism().unwrap();
    let scenario = CircleScenario::paper();
    let circle = || scenario.circle(&mechanism).unwrap();
    let friction = StribeckConfig::paper(0.4).build().unwrap();
    let actuator = paper::actuator();
    let mut decoupled = ClosedLoop::new(mechanism, circle(), paper::rates(), |_, start, period| {
        Drive::new(pid(period), Actuator::new(actuator, friction)?, &sensing(), start)
    })
    .unwrap();
    let joint = JointConfig::paper();
    let config = CoupledConfig { joints: [joint; 6], ..CoupledConfig::paper() };
    let body = IndependentMasses::new([actuator.mass; 6]).unwrap();
    let plant = CoupledPlant::new(config, body, [friction; 6]).unwrap();
    let mut coupled =
        CoupledLoop::new(mechanism, circle(), paper::rates(), plant, |_, start, period| {
            Servo::new(pid(period), &sensing(), period, start)
        })
        .unwrap();
    let (a, b) = (decoupled.run(0.5).unwrap(), coupled.run(0.5).unwrap());
    assert_eq!(a.time, b.time);
    assert_eq!(a.joint_reference, b.joint_reference);
    let mut worst: f64 = 0.0;
    for (x, y) in a.joint_measured.iter().zip(&b.joint_measured) {
        for j in 0..6 {
            worst = worst.max((x[j] - y[j]).abs());
        }
    }
    let travel = a.joint_measured.iter().map(|x| x[0].abs()).fold(0.0, f64::max);
    assert!(travel > 1e-3, "the carriages moved: {travel} m");
    assert!(worst < 1e-9, "joints differ by {worst:e} m");
    assert_eq!(coupled.plant().faults(), 0);
}

/// At the paper's friction the plate's weight on a vertical stage, with the stage's own (0.475 N
/// at home), is below the breakaway force (0.6 N): stiction carries it, the vertical joints never
/// move and their controllers never act.
#[test]
fn stiction_holds_the_vertical_joints_at_the_papers_friction() {
    let body = PrpsBody::paper();
    let weight = body.gravity(&nalgebra::SVector::zeros());
    for j in 3..6 {
        // The body's masses: 40 g of plate in thirds and 35.1 g of stage, at 9.81 m/s^2.
        approx::assert_abs_diff_eq!(weight[j], (0.04 / 3.0 + 0.0351) * 9.81, epsilon = 1e-3);
    }
    let run = coupled().run(Method::Pid).unwrap();
    for j in 3..6 {
        assert!(column(&run.record.joint_measured, j).iter().all(|&w| w == 0.0));
        assert!(column(&run.record.joint_command, j).iter().all(|&i| i == 0.0));
    }
}

/// With lighter friction (F_c = 0.2 N, stiction 0.3 N) the vertical stages sag under their load
/// until the PID's integrator has learned the holding current (0.594 A at 0.8 N/A, a fifth of
/// the 3 A limit): they sag about 0.1 mm in the first 20 ms, the integral reaches the lower
/// edge of the stiction band, `(0.475 - 0.3) N / K_t = 0.22 A`, within 0.1 s, and from the
/// measured revolution on (after 2 s) the joints hunt within 50 um of the command, their
/// command inside the band `(0.475 +- 0.3) N / K_t` around the holding current, where friction
/// can hold them.
#[test]
fn the_pid_integrator_learns_the_holding_current() {
    let scenario = coupled().with_friction(FrictionKind::Stribeck, 0.2).unwrap();
    let run = scenario.run(Method::Pid).unwrap();
    let record = &run.record;
    let measured = scenario.measure_from();
    let start = record.time.iter().position(|&t| t >= measured).unwrap();
    let weight = PrpsBody::paper().gravity(&nalgebra::SVector::zeros());
    for j in 3..6 {
        let position = column(&record.joint_measured, j);
        let command = column(&record.joint_command, j);
        let integral = column(&record.joint_integral, j);
        let sag = position[..20].iter().copied().fold(0.0, f64::min);
        assert!(sag < -5e-5, "joint {j} sagged {sag} m");
        let learned = integral.iter().position(|&i| i >= (weight[j] - 0.3) / 0.8).unwrap();
        assert!(learned < 100, "joint {j}: {learned} ms to learn");
        let hunt = position[start..].iter().map(|w| w.abs()).fold(0.0, f64::max);
        assert!(hunt < 5e-5, "joint {j} hunts {hunt} m");
        let mean = command[start..].iter().sum::<f64>() / (command.len() - start) as f64;
        let band = 0.3 / 0.8;
        assert!((mean - weight[j] / 0.8).abs() < band, "joint {j}: mean command {mean} A");
    }
    assert!(run.travel.tracked());
}

/// The coupled circle's table: the reversed integral's advantage survives the coupling.
#[test]
fn the_reversed_integral_beats_the_pid_on_the_coupled_plant() {
    let comparison = coupled().compare().unwrap();
    println!(
        "coupled: PID {:.4} / {:.4} mm, reversed {:.4} / {:.4} mm, ratios {:.2} / {:.2}",
        comparison.pid.radial.max * 1e3,
        comparison.pid.radial.rms * 1e3,
        comparison.reversed.radial.max * 1e3,
        comparison.reversed.radial.rms * 1e3,
        comparison.max_ratio(),
        comparison.rms_ratio()
    );
    assert!(comparison.max_ratio() > 2.0 && comparison.rms_ratio() > 2.0);
}

/// The manipulator Slotine-Li (one law of all six joints, knowing the body and adapting the
/// Coulomb levels) on the coupled circle: a finite row, the plate on the circle, and errors of
/// the decoupled Slotine-Li's size, far below the PID's. Measured at the paper's friction
/// (max / rms radial error): manipulator 0.0273 / 0.0144 mm, decoupled Slotine-Li 0.0277 /
/// 0.0145 mm, reversed integral 0.0371 / 0.0148 mm, PID 0.1331 / 0.0524 mm: stiction holds
/// the vertical stages, so the model's gravity term changes little, and on the carriages both
/// laws adapt the same friction. The bounds: within 1.25 times the decoupled law's, below
/// half the PID's.
#[test]
fn the_manipulator_slotine_li_row_is_finite_and_of_the_decoupled_laws_size() {
    let scenario = coupled();
    let manipulator = scenario.run(Method::ManipulatorSlotineLi).unwrap();
    let decoupled = scenario.run(Method::SlotineLi).unwrap();
    let pid = scenario.run(Method::Pid).unwrap();
    let (m, d) = (&manipulator.radial, &decoupled.radial);
    println!(
        "manipulator {:.4} / {:.4} mm, decoupled Slotine-Li {:.4} / {:.4} mm",
        m.max * 1e3,
        m.rms * 1e3,
        d.max * 1e3,
        d.rms * 1e3
    );
    assert!(m.max.is_finite() && m.rms.is_finite() && m.rms > 0.0);
    assert!(manipulator.travel.tracked());
    assert_eq!(manipulator.record.forward_failures, 0);
    assert!(m.max < 1.25 * d.max && m.rms < 1.25 * d.rms, "{m:?} against {d:?}");
    assert!(m.max < 0.5 * pid.radial.max && m.rms < 0.5 * pid.radial.rms);
}

/// Under lighter friction (F_c = 0.2 N, stiction 0.3 N) gravity (0.475 N per vertical stage)
/// exceeds stiction: the one-axis laws let the vertical stages sag until their integrators
/// or estimates carry the load, while the manipulator law's model carries it from the start.
/// Measured (rms of the full tracking error `|p - p_d|`, which sees the plate's height):
/// manipulator 0.0091 mm, decoupled Slotine-Li 0.0246 mm; the radial errors, in the plane,
/// alike (0.0089 and 0.0091 mm rms). The bound: less than half the decoupled law's.
#[test]
fn the_manipulator_slotine_li_carries_gravity_on_the_vertical_stages() {
    let scenario = coupled().with_friction(FrictionKind::Stribeck, 0.2).unwrap();
    let manipulator = scenario.run(Method::ManipulatorSlotineLi).unwrap();
    let decoupled = scenario.run(Method::SlotineLi).unwrap();
    let (m, d) = (manipulator.tracking.rms, decoupled.tracking.rms);
    println!("rms tracking: manipulator {:.4} mm, decoupled Slotine-Li {:.4} mm", m * 1e3, d * 1e3);
    assert!(manipulator.travel.tracked());
    assert!(m < 0.5 * d, "{m} against {d}");
}

/// The manipulator law controls all joints together: it has no per-joint controller, and on
/// six independent axes it is refused with a reason.
#[test]
fn the_manipulator_slotine_li_runs_on_the_coupled_plant_only() {
    let decoupled = CircleScenario::paper();
    assert!(matches!(
        decoupled.run(Method::ManipulatorSlotineLi),
        Err(stiction::paper::Error::CoupledOnly(Method::ManipulatorSlotineLi))
    ));
    let design = decoupled.design().unwrap();
    assert!(matches!(
        design.build(Method::ManipulatorSlotineLi, paper::actuator().period),
        Err(stiction::paper::Error::CoupledOnly(Method::ManipulatorSlotineLi))
    ));
}

/// `compare --dynamics coupled`: on the coupled plant the comparison takes the static friction
/// maps only, Coulomb and Stribeck (Karnopp's map with the plant's exact sticking in place of
/// its band); LuGre is left out, and a Karnopp case is refused by the plant, naming `friction`.
/// Every method still runs, and the manipulator Slotine-Li beside them. Measured on the circle
/// at nominal Stribeck friction (max / rms radial error): PID 133.1 / 52.4 um, reversed
/// integral 37.1 / 14.8 um, manipulator Slotine-Li 27.3 / 14.4 um: the coupled circle's own
/// rows.
#[test]
fn the_comparison_on_the_coupled_plant_takes_the_static_maps() {
    let comparison = MethodComparison { circle: coupled(), ..MethodComparison::paper() };
    let frictions = comparison.frictions();
    assert_eq!(frictions, [FrictionKind::Coulomb, FrictionKind::Stribeck]);
    let mut methods = Method::ALL.to_vec();
    methods.push(Method::ManipulatorSlotineLi);
    assert_eq!(comparison.methods(), methods);
    assert_eq!(comparison.cases().len(), 2 * 2 * 4 * methods.len());
    let case = |friction, method| Case {
        path: PathKind::Circle,
        friction,
        condition: Condition::Nominal,
        method,
    };
    let pid = comparison.run(&case(FrictionKind::Stribeck, Method::Pid)).unwrap();
    let reversed = comparison.run(&case(FrictionKind::Stribeck, Method::ReversedIntegral)).unwrap();
    let manipulator =
        comparison.run(&case(FrictionKind::Stribeck, Method::ManipulatorSlotineLi)).unwrap();
    println!(
        "PID {:?}, reversed {:?}, manipulator {:?}",
        pid.error, reversed.error, manipulator.error
    );
    assert_eq!(pid.forward_failures + reversed.forward_failures, 0);
    assert!(manipulator.error.max < 0.5 * pid.error.max);
    assert!(reversed.error.max < 0.5 * pid.error.max && reversed.error.rms < 0.5 * pid.error.rms);
    match comparison.run(&case(FrictionKind::Karnopp, Method::Pid)) {
        Err(stiction::paper::Error::Config(e)) => assert_eq!(e.parameter, "friction"),
        other => panic!("{other:?}"),
    }
}

/// The coupled plant's joints are ideal current sources on one rigid body: a scenario whose
/// axis has a drive train (a current loop, a resonance, cogging) is refused on it, naming
/// `drive`, not run as if ideal; the six independent axes run it.
#[test]
fn the_coupled_plant_refuses_a_real_drive_naming_it() {
    let real = Axis { drive: DriveConfig::real(), ..CircleScenario::paper().axis };
    let scenario = CircleScenario { axis: real, ..coupled() };
    match scenario.run(Method::Pid) {
        Err(stiction::paper::Error::Config(e)) => assert_eq!(e.parameter, "drive"),
        other => panic!("{:?}", other.map(|r| r.radial)),
    }
    let decoupled = CircleScenario { dynamics: Dynamics::Decoupled, ..scenario };
    let run = decoupled.run(Method::Pid).unwrap();
    let ideal = CircleScenario::paper().run(Method::Pid).unwrap();
    println!("PID max radial error: ideal {:?}, real drive {:?}", ideal.radial, run.radial);
    assert!(run.following.verdict().is_ok(), "{:?}", run.following);
    assert!(run.radial.max.is_finite() && run.radial.max != ideal.radial.max, "{:?}", run.radial);
}
