//! End to end: the identification experiment recorded on the built-in plant with
//! known parameters, written to CSV and read back, identified; a sum of sines under the PID
//! likewise; and the circle's ratios with gains from the identified plant.
//!
//! Print the errors: `cargo test --test identification_end_to_end -- --nocapture`.

use stiction::design::PolePlacement;
use stiction::identification::{
    AxisSimulation, Direction, Estimate, Experiment, ExperimentConfig, IdentifyConfig, Log, Report,
    STIFF_BANDWIDTH, STIFF_PERIOD, SumOfSines, WarningKind, identify, parameter_name,
};
use stiction::paper::paper_simulation;
use stiction::plants::{ActuatorConfig, Friction, PositionSensorConfig, StribeckConfig};
use stiction::trajectories::{MotionLimits, Sequence, Shape};
use stiction::{CircleScenario, MeasuredLog, simulation::Axis};

const FORCE_CONSTANT: f64 = 0.8;
const MASS: f64 = 0.044;

/// The true plant: F_c = 0.4 N, F_s = 0.6 N, v_s = 1 mm/s, exponent 2, viscous 2 N s/m.
fn truth() -> StribeckConfig<f64> {
    stiction::identification::simulated_friction()
}

fn friction() -> Friction<f64> {
    truth().build().unwrap().into()
}

/// The experiment shortened for the suite and the 10 kHz record (21 s simulated, 2e5 rows).
fn short() -> ExperimentConfig {
    ExperimentConfig::stiff_axis()
}

/// `log` written to CSV and read back.
fn through_csv(log: &MeasuredLog) -> MeasuredLog {
    let mut text = Vec::new();
    log.write_csv(&mut text).unwrap();
    let read = MeasuredLog::read(text.as_slice(), 2).unwrap();
    assert_eq!(&read, log);
    read
}

/// The identification of `log` (positions and currents only: what a real axis logs) with the
/// defaults for its sample rate.
fn identified(log: &MeasuredLog) -> Report {
    let c = log.columns();
    let log_view =
        Log { time: &c.time, position: &c.position, current: &c.current, velocity: None };
    identify(&log_view, &IdentifyConfig::for_period(FORCE_CONSTANT, log.median_period())).unwrap()
}

fn relative(estimate: Option<Estimate>, truth: f64) -> f64 {
    estimate.map_or(f64::NAN, |e| e.relative_error_to(truth))
}

/// Every estimate's relative error, by name (printed for the record).
fn errors(report: &Report) -> Vec<(&'static str, f64)> {
    let f = truth();
    let mut out = vec![("mass", relative(Some(report.mass), MASS))];
    for d in Direction::BOTH {
        out.push((parameter_name("coulomb", d), relative(report.coulomb.get(d), f.coulomb)));
        out.push((parameter_name("viscous", d), relative(report.viscous.get(d), f.viscous)));
        out.push((parameter_name("stiction", d), relative(report.stiction.get(d), f.stiction)));
    }
    out.push(("stribeck_velocity", relative(report.stribeck_velocity, f.stribeck_velocity)));
    out.push(("exponent", relative(report.exponent, f.exponent)));
    out
}

/// The linear fit's parameters: mass, and Coulomb and viscous per direction.
const LINEAR: [&str; 5] =
    ["mass", "coulomb_positive", "coulomb_negative", "viscous_positive", "viscous_negative"];

/// Asserts the `checked` parameters are within `tolerance`, printing every error.
fn check(label: &str, report: &Report, tolerance: f64, checked: &[&str]) {
    for (name, e) in errors(report) {
        println!("{label}: {name}: {:.3} %", 100.0 * e);
        if checked.contains(&name) {
            assert!(
                e <= tolerance,
                "{label}: {name}: {:.3} % > {} %",
                100.0 * e,
                100.0 * tolerance
            );
        }
    }
}

/// The identification loop of [`AxisSimulation::stiff`] is what its docs claim: a design
/// without warnings at its sample rate, and it holds a constant speed across the Stribeck
/// region (0.55, 0.7 and 1 mm/s, where the curve falls up to 171 N s/m steeply) without
/// stick-slip: over the middle half of a 0.2 mm move the true speed varies by less than 1 % of
/// its mean (measured: below 0.03 %; at the former 10 kHz it stick-slipped, 70 % rms).
#[test]
fn the_stiff_loop_holds_the_stribeck_region() {
    let simulation =
        AxisSimulation::stiff(ActuatorConfig::paper(), friction(), PositionSensorConfig::ideal())
            .unwrap();
    let actuator = simulation.axis.actuator;
    assert_eq!(actuator.period.seconds(), STIFF_PERIOD);
    let design = PolePlacement::of(&actuator, STIFF_BANDWIDTH).unwrap();
    assert!(design.warnings(Some(STIFF_PERIOD)).is_empty());
    for speed in [0.55e-3, 0.7e-3, 1e-3] {
        let shape = Shape::Limited(MotionLimits::new(speed, 5.0));
        let path = Sequence::<f64, 2>::new(0.0).unwrap().move_to(0.2e-3, shape).unwrap();
        let log = simulation.record(&path, 0.2e-3 / speed).unwrap();
        let v = log.columns().velocity.clone().expect("the true velocity");
        let middle = &v[v.len() / 4..3 * v.len() / 4];
        let mean = middle.iter().sum::<f64>() / middle.len() as f64;
        let rms =
            (middle.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / middle.len() as f64).sqrt();
        assert!((mean - speed).abs() < 0.01 * speed, "{speed}: mean {mean}");
        assert!(rms < 0.01 * speed, "{speed}: rms {rms}");
    }
}

/// Noise-free, the experiment under the stiff loop, through CSV, gives every parameter within
/// 2 % (measured: mass 0.004 %, Coulomb and viscous below 0.001 %, breakaway `F_s` 0.30 % high
/// both ways, `v_s` 0.51 %, the exponent 1.5 %). The force and the positions pass one
/// Savitzky-Golay kernel, which keeps the linear terms exact for a held current; `F_s` is the
/// slow ramp's breakaway, high by the force's rise before the rest is seen to end (50 um/s of
/// creep, 3 ms into the slide); the curve's fit holds it, so `v_s` and the exponent carry
/// its error.
#[test]
fn experiment_noise_free() {
    let simulation =
        AxisSimulation::stiff(ActuatorConfig::paper(), friction(), PositionSensorConfig::ideal())
            .unwrap();
    let log = simulation.record_experiment(&Experiment::new(short()).unwrap()).unwrap();
    let report = identified(&through_csv(&log));
    let all: Vec<&str> = errors(&report).into_iter().map(|(name, _)| name).collect();
    check("experiment, noise-free", &report, 0.02, &all);
    // The curve's standard errors carry the held breakaway's (measured: v_s 0.5 um/s off with
    // 11 um/s, the exponent 0.030 with 0.066): conditional on F_s alone they were a thousandth
    // of the error.
    let f = truth();
    for (name, estimate, truth) in [
        ("stribeck_velocity", report.stribeck_velocity, f.stribeck_velocity),
        ("exponent", report.exponent, f.exponent),
    ] {
        let e = estimate.expect(name);
        assert!((e.value - truth).abs() <= 2.0 * e.std_error, "{name}: {e:?}");
    }
}

/// With a sensor fit for identification, quantized to 0.1 um with 20 nm of noise, under the
/// stiff loop, through CSV: every parameter within 10 % (measured: mass 0.15 %, Coulomb and
/// viscous below 0.01 %, breakaway 0.46 % and 0.45 %, `v_s` 0.74 %, the exponent 0.89 %).
#[test]
fn experiment_with_a_fine_noisy_sensor() {
    let fine = PositionSensorConfig { resolution: 1e-7, noise_std: 2e-8, delayed: false, seed: 3 };
    let simulation = AxisSimulation::stiff(ActuatorConfig::paper(), friction(), fine).unwrap();
    let log = simulation.record_experiment(&Experiment::new(short()).unwrap()).unwrap();
    let report = identified(&through_csv(&log));
    let all: Vec<&str> = errors(&report).into_iter().map(|(name, _)| name).collect();
    check("experiment, 0.1 um sensor", &report, 0.1, &all);
}

/// With the paper's 5 um sensor and 1 um noise, under the paper's 1 kHz, 20 Hz loop (the stiff
/// loop would turn every 5 um step into 1.6 N of command), through CSV: the mass, Coulomb and
/// viscous per direction and the breakaway within 10 % (measured: mass 0.30 %, Coulomb 0.06 %,
/// viscous 1.1 %, breakaway 0.60 % and 0.38 %). `v_s` and the exponent are not: the report says
/// they are poorly determined (measured 15 % and 26 % off, with standard errors of 2000 %).
/// Why no experiment can do better with this sensor: sliding in the falling part of the curve
/// is unstable with the time constant `m / |slope|` (0.26 ms here), and holding it needs
/// velocity feedback that fast, while at 1 mm/s a 5 um sensor reads a new count every 5 ms;
/// the axis stick-slips there, and the log shows the curve's tail only.
#[test]
fn experiment_with_the_papers_sensor() {
    let coarse =
        PositionSensorConfig { resolution: 5e-6, noise_std: 1e-6, delayed: false, seed: 3 };
    let simulation = paper_simulation(friction(), coarse);
    let log = simulation.record_experiment(&Experiment::new(short()).unwrap()).unwrap();
    let report = identified(&through_csv(&log));
    let mut checked = LINEAR.to_vec();
    checked.extend(["stiction_positive", "stiction_negative"]);
    check("experiment, 5 um sensor", &report, 0.1, &checked);
    for name in ["stribeck_velocity", "exponent"] {
        let poorly = report
            .warnings
            .iter()
            .any(|w| w.parameter == name && matches!(w.kind, WarningKind::PoorlyDetermined { .. }));
        assert!(poorly, "{name}: {:?}", report.warnings);
    }
}

/// A sum of sines (0.5 mm at 1 s, 0.4 mm at 0.37 s, 0.2 mm at 0.13 s: up to about 20 mm/s,
/// reversals, no dwells, no ramps) under the paper's 1 kHz, 20 Hz PID, through CSV: the mass,
/// Coulomb and viscous within 2 % noise-free and 10 % with 5 um steps and 1 um noise (the
/// sensor quantization averaged over thousands of fast samples through the 31 ms kernel), and
/// warnings for what it does not excite: no slow ramp for the breakaway, no presliding, and
/// the Stribeck region crossed too fast.
#[test]
fn sum_of_sines_gives_mass_coulomb_and_viscous_and_warns_of_the_rest() {
    let sines = SumOfSines::new(0.0, &[(0.5e-3, 1.0), (0.4e-3, 0.37), (0.2e-3, 0.13)]).unwrap();
    let coarse =
        PositionSensorConfig { resolution: 5e-6, noise_std: 1e-6, delayed: false, seed: 3 };
    for (label, sensor, tolerance) in
        [("sines, noise-free", PositionSensorConfig::ideal(), 0.02), ("sines, noisy", coarse, 0.1)]
    {
        let log = paper_simulation(friction(), sensor).record(&sines, 8.0).unwrap();
        let report = identified(&through_csv(&log));
        check(label, &report, tolerance, &LINEAR);
        println!("{label}: {:?}", report.warnings);
        let poorly_or_missing = |name: &str| {
            report.warnings.iter().any(|w| {
                w.parameter == name
                    && matches!(
                        w.kind,
                        WarningKind::PoorlyDetermined { .. }
                            | WarningKind::NoLowSpeedData { .. }
                            | WarningKind::NoRestPeriods
                            | WarningKind::NotConverged
                    )
            })
        };
        for name in ["breakaway_positive", "breakaway_negative", "stribeck_velocity", "exponent"] {
            assert!(poorly_or_missing(name), "{label}: {name}: {:?}", report.warnings);
        }
        assert!(report.warns("stiffness") && report.warns("damping"), "{label}");
    }
}

/// Gains from the identified plant reproduce the circle's ratios within 5 % of those from the
/// true plant: the pole placement on the identified mass and the compensators' nominal
/// friction from the identified map, run on the TRUE plant (the paper's 1 ms actuator with the
/// friction of `truth`), against the design from the true plant on the same plant.
///
/// Why 5 % holds: the PID and the reversed integral share the pole-placement gains, which
/// depend on the mass alone (identified within 0.01 %, so the gains agree to that); the
/// identified map enters only the compensators, which `compare` does not run.
#[test]
fn gains_from_the_identified_plant_reproduce_the_circle_ratios() {
    let simulation =
        AxisSimulation::stiff(ActuatorConfig::paper(), friction(), PositionSensorConfig::ideal())
            .unwrap();
    let log = simulation.record_experiment(&Experiment::new(short()).unwrap()).unwrap();
    let report = identified(&through_csv(&log));
    let paper = CircleScenario::paper();
    let true_plant = CircleScenario {
        axis: Axis { actuator: ActuatorConfig::paper(), friction: friction(), ..paper.axis },
        ..paper
    };
    let identified_plant = CircleScenario {
        axis: Axis {
            actuator: report.actuator_config(ActuatorConfig::paper()).unwrap(),
            friction: report.stribeck_config().unwrap().build().unwrap().into(),
            ..paper.axis
        },
        ..paper
    };
    let reference = true_plant.compare().unwrap();
    let designed = true_plant.compare_with_design(&identified_plant.design().unwrap()).unwrap();
    for (name, want, got) in [
        ("max_ratio", reference.max_ratio(), designed.max_ratio()),
        ("rms_ratio", reference.rms_ratio(), designed.rms_ratio()),
    ] {
        println!("{name}: true plant {want:.4}, identified {got:.4}");
        assert!(want.is_finite() && want > 1.0, "{name}: {want}");
        assert!((got - want).abs() <= 0.05 * want, "{name}: {got} vs {want}");
    }
}

/// A Coulomb-only axis (Coulomb 0.4 N and viscous 2 N s/m, no stiction) under the stiff loop,
/// read with 1 um of noise, which jitters the loop so that no rest is seen: the static level
/// is fitted, and comes out far below the Coulomb level (measured: 0.38 N below, with a
/// standard error of 0.3 mN). That is a finding, not a failure (the Stribeck map was rejected
/// for `stiction < coulomb`, and the fit with it): the report says that no stiction above
/// Coulomb friction is seen, leaves the Stribeck curve undetermined, keeps the linear fit
/// (measured: mass 0.9 %, Coulomb 2.3 %, within 5 %; the viscous level 28 %, from the jitter),
/// and its map is Coulomb's.
#[test]
fn a_coulomb_only_axis_is_reported_without_stiction() {
    let coulomb = stiction::plants::CoulombConfig { coulomb: 0.4, viscous: 2.0 };
    let noisy = PositionSensorConfig { noise_std: 1e-6, seed: 3, ..PositionSensorConfig::ideal() };
    let simulation =
        AxisSimulation::stiff(ActuatorConfig::paper(), coulomb.build().unwrap().into(), noisy)
            .unwrap();
    let log = simulation.record_experiment(&Experiment::new(short()).unwrap()).unwrap();
    let report = identified(&through_csv(&log));
    for (name, estimate, truth) in
        [("mass", Some(report.mass), MASS), ("coulomb", report.coulomb.mean(), coulomb.coulomb)]
    {
        let e = relative(estimate, truth);
        println!("Coulomb-only: {name}: {:.3} %", 100.0 * e);
        assert!(e <= 0.05, "{name}: {estimate:?}");
    }
    let no_stiction = |name: &str| {
        report
            .warnings
            .iter()
            .any(|w| w.parameter == name && matches!(w.kind, WarningKind::NoStiction { .. }))
    };
    for name in ["stiction_positive", "stiction_negative", "stribeck_velocity", "exponent"] {
        assert!(no_stiction(name), "{name}: {:?}", report.warnings);
    }
    assert_eq!(report.stiction.mean().map(|e| e.value), report.coulomb.mean().map(|e| e.value));
    assert_eq!((report.stribeck_velocity, report.exponent), (None, None));
    let map = report.coulomb_config().unwrap().build().unwrap();
    assert_eq!(report.friction(), Ok(Friction::Coulomb(map)));
}
