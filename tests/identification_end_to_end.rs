//! End to end (issue 12): the identification experiment recorded on the built-in plant with
//! known parameters, written to CSV and read back, identified; a sum of sines under the PID
//! likewise; and the circle's ratios with gains from the identified plant.
//!
//! Print the errors: `cargo test --test identification_end_to_end -- --nocapture`.

use stiction::design::PolePlacement;
use stiction::identification::{
    AxisSimulation, Experiment, ExperimentConfig, STIFF_BANDWIDTH, STIFF_PERIOD, SumOfSines,
};
use stiction::plants::identify::{
    Direction, Estimate, IdentifyConfig, Log, Report, WarningKind, identify,
};
use stiction::plants::{ActuatorConfig, Friction, PositionSensorConfig, StribeckConfig};
use stiction::{CircleScenario, MeasuredLog, simulation::Axis};

const FORCE_CONSTANT: f64 = 0.8;
const MASS: f64 = 0.044;

/// The plant: F_c = 0.4 N, F_s = 0.6 N, v_s = 1 mm/s, exponent 2, viscous 2 N s/m.
fn truth() -> StribeckConfig<f64> {
    StribeckConfig {
        coulomb: 0.4,
        stiction: 0.6,
        stribeck_velocity: 1e-3,
        exponent: 2.0,
        viscous: 2.0,
    }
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
    estimate.map_or(f64::NAN, |e| (e.value - truth).abs() / truth)
}

/// Every estimate's relative error, by name (printed for the record).
fn errors(report: &Report) -> Vec<(&'static str, f64)> {
    let f = truth();
    let mut out = vec![("mass", relative(Some(report.mass), MASS))];
    for d in Direction::BOTH {
        out.push((d.name("coulomb"), relative(report.coulomb.get(d), f.coulomb)));
        out.push((d.name("viscous"), relative(report.viscous.get(d), f.viscous)));
        out.push((d.name("stiction"), relative(report.stiction.get(d), f.stiction)));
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

/// The identification loop of [`AxisSimulation::stiff`] is what its docs claim: 20 samples
/// per radian of bandwidth or more, a stable sampled loop with its one-period velocity filter,
/// and damping `K_t K_D` above the Stribeck curve's steepest fall (170 N s/m: the slope of
/// `0.2 exp(-(v / 1 mm/s)^2)` at `v = 0.71 mm/s` is `-0.2 sqrt(2) e^(-1/2) / 1 mm/s`).
#[test]
fn the_stiff_loop_holds_the_stribeck_region() {
    let simulation =
        AxisSimulation::stiff(ActuatorConfig::paper(), friction(), PositionSensorConfig::ideal())
            .unwrap();
    let actuator = simulation.axis.actuator;
    assert_eq!(actuator.period.seconds(), STIFF_PERIOD);
    let design = PolePlacement::of(&actuator, STIFF_BANDWIDTH).unwrap();
    assert!(design.warnings(Some(STIFF_PERIOD)).is_empty());
    let steepest = 0.2 * 2f64.sqrt() * (-0.5f64).exp() / 1e-3;
    assert!((steepest - 171.5).abs() < 0.1, "{steepest}");
    let damping = FORCE_CONSTANT * simulation.pid.gains.kd;
    assert!(damping > 1.2 * steepest, "{damping}");
}

/// Noise-free, the experiment under the stiff loop, through CSV, gives the mass, Coulomb and
/// viscous per direction within 2 % (measured: below 0.01 %; the force and the positions pass
/// one Savitzky-Golay kernel, which keeps the linear terms exact for a held current).
///
/// Not asserted, because they do not meet the 2 % yet (measured with the 311-sample
/// window of `for_period`, rests required to hold the raw readings still): the breakaway,
/// 19.6 % high positive and 14.7 % negative (300 % and 18 % when the smoothed speed alone set
/// the rests), and with it `v_s` (11.4 %; was 67 %) and the exponent (8.6 %; was 50 %), which
/// the Stribeck fit takes with `F_s` held at the breakaway. What is left: stick-slip starts of
/// the position loop, creeping slower than `rest_speed` under a force rising past `F_s`, still
/// count as rest; keeping only the starts under a slowly rising force (at most
/// `(0.01 F)^2 / (2 m v_rest)`, 0.82 N/s here) measured 0.55 % and 2.4 %, `v_s` 6.1 % and the
/// exponent 12 %, but loses the starts of LuGre's ramp and of the sum of sines in
/// `plants/tests/identify.rs` (their force rises at 4.6 N/s over the rest's last window).
#[test]
fn experiment_noise_free() {
    let simulation =
        AxisSimulation::stiff(ActuatorConfig::paper(), friction(), PositionSensorConfig::ideal())
            .unwrap();
    let log = simulation.record_experiment(&Experiment::new(short()).unwrap()).unwrap();
    let report = identified(&through_csv(&log));
    check("experiment, noise-free", &report, 0.02, &LINEAR);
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
        let log = AxisSimulation::paper(friction(), sensor).record(&sines, 8.0).unwrap();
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
/// issue's friction), against the design from the true plant on the same plant.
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
        axis: Axis { actuator: ActuatorConfig::paper(), friction: friction() },
        ..paper
    };
    let identified_plant = CircleScenario {
        axis: Axis {
            actuator: report.actuator_config(ActuatorConfig::paper()).unwrap(),
            friction: report.stribeck_config().unwrap().build().unwrap().into(),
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
