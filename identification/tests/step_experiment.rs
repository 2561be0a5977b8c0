//! The step experiment and its output-error fit (`tests/step_suite/mod.rs`) on the paper's
//! 0.044 kg axis at 1 kHz: a few seeds here, the 20-seed table from
//! `cargo run --release -p stiction-identification --example step_accuracy`.

#[path = "step_suite/mod.rs"]
mod steps;

use approx::assert_relative_eq;
use stiction_identification::{
    IdentifyError, Log, Source, StepExperiment, StepExperimentConfig, StepFitConfig, fit_steps,
};

/// Through the paper's 5 um sensor with 1 um of noise, `v_s` and the exponent within 10 % (the
/// goal), and within 3 of their reported standard errors, which are not flagged; the report
/// says the steps determined them and the ramps the breakaway.
#[test]
fn five_micrometre_sensor_gives_the_stribeck_shape_within_ten_percent() {
    for seed in [0, 1] {
        let outcome = steps::run(seed, 5e-6, 1e-6);
        let (v_s, a) = steps::errors(&outcome);
        assert!(v_s.abs() < 0.1 && a.abs() < 0.1, "seed {seed}: v_s {v_s:+.3}, exponent {a:+.3}");
        let fit = &outcome.fit;
        let truth = steps::truth();
        let z_v = (fit.stribeck_velocity.value - truth.stribeck_velocity)
            / fit.stribeck_velocity.std_error;
        let z_a = (fit.exponent.value - truth.exponent) / fit.exponent.std_error;
        assert!(z_v.abs() < 3.0 && z_a.abs() < 3.0, "seed {seed}: {z_v:.1}, {z_a:.1} se");
        let report = &outcome.report;
        assert!(!report.warns("stribeck_velocity") && !report.warns("exponent"));
        assert_eq!(report.source("stribeck_velocity"), Source::Steps);
        assert_eq!(report.source("coulomb_negative"), Source::Steps);
        assert_eq!(report.source("breakaway_positive"), Source::Ramps);
        assert_eq!(outcome.start.source("exponent"), Source::SteadySpeeds);
    }
}

/// Through a 1 um sensor with 1 um of noise, within 5 %.
#[test]
fn one_micrometre_sensor_gives_the_stribeck_shape_within_five_percent() {
    let outcome = steps::run(0, 1e-6, 1e-6);
    let (v_s, a) = steps::errors(&outcome);
    assert!(v_s.abs() < 0.05 && a.abs() < 0.05, "v_s {v_s:+.3}, exponent {a:+.3}");
}

/// The preset's timeline: twelve steps alternating, at 1, 2 and 4 times the excess, under 1 s.
#[test]
fn the_preset_alternates_twelve_steps_at_three_levels() {
    let steps = StepExperiment::new(StepExperimentConfig::paper_axis(0.75)).unwrap();
    let currents: Vec<f64> = (0..12).map(|k| steps.step_current(k)).collect();
    // 1e-15 A: the rounding of the sums.
    for (k, &i) in currents.iter().enumerate() {
        let level = 0.75 + [1.0, 2.0, 4.0][(k / 2) % 3] * 2.5e-3;
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        assert_relative_eq!(i, sign * level, epsilon = 1e-15);
    }
    assert!(steps.duration() < 1.0);
    assert_eq!(steps.current(-1.0), 0.0);
    assert_eq!(steps.current(f64::NAN), 0.0);
    assert_eq!(steps.current(steps.duration()), 0.0);
}

/// Bad configurations name their parameter.
#[test]
fn bad_configurations_name_their_parameter() {
    let good = StepExperimentConfig::paper_axis(0.75);
    let cases: [(StepExperimentConfig, &str); 7] = [
        (StepExperimentConfig { breakaway_current: 0.0, ..good }, "breakaway_current"),
        (StepExperimentConfig { excess_current: -1e-3, ..good }, "excess_current"),
        (StepExperimentConfig { excess_current: f64::MAX, ..good }, "excess_current"),
        (StepExperimentConfig { rest: f64::NAN, ..good }, "rest"),
        (StepExperimentConfig { on: 0.0, ..good }, "on"),
        (StepExperimentConfig { coast: f64::INFINITY, ..good }, "coast"),
        (StepExperimentConfig { steps: 1, ..good }, "steps"),
    ];
    for (config, parameter) in cases {
        assert_eq!(StepExperiment::new(config).unwrap_err().parameter, parameter);
    }
    let too_many = StepExperimentConfig { steps: stiction_identification::MAX_STEPS + 1, ..good };
    assert_eq!(StepExperiment::new(too_many).unwrap_err().parameter, "steps");
    let config = StepFitConfig { substeps: 0, ..StepFitConfig::new(0.8) };
    let time = [0.0; 1];
    let log = Log { time: &time, position: &time, current: &time, velocity: None };
    let start = steps::run_start_for_errors();
    let err = fit_steps(&[log], &config, &start).unwrap_err();
    assert!(matches!(err, IdentifyError::Config(e) if e.parameter == "substeps"));
    let err = fit_steps(&[], &StepFitConfig::new(0.8), &start).unwrap_err();
    assert!(matches!(err, IdentifyError::Config(e) if e.parameter == "logs"));
    let err = fit_steps(&[log], &StepFitConfig::new(0.8), &start).unwrap_err();
    assert!(matches!(err, IdentifyError::TooFewSamples { got: 1, needed: 16 }));
}
