//! The step experiment's accuracy on the paper's axis (0.044 kg, 0.8 N/A, Stribeck preset at
//! `F_c = 0.4 N`) at 1 kHz: per noise seed, the steady-speed experiment under the paper's 20 Hz
//! loop identified for the start and the breakaway, then the step experiment at that breakaway
//! recorded open loop through the same sensor (another seed) and fitted by simulation. Shared
//! by `tests/step_experiment.rs` and `examples/step_accuracy.rs`.

#![allow(dead_code)] // each user takes what it needs

use stiction_identification::{
    AxisSimulation, Experiment, ExperimentConfig, IdentifyConfig, Log, Report, StepExperiment,
    StepExperimentConfig, StepFit, StepFitConfig, identify, step_runs,
};
use stiction_plants::{ActuatorConfig, PositionSensorConfig, StribeckConfig};
use stiction_simulation::design::PolePlacement;

/// The paper's loop bandwidth, rad/s: 20 Hz.
const BANDWIDTH: f64 = 2.0 * std::f64::consts::PI * 20.0;

/// Step runs, each from the previous one's fitted breakaway (the first from the ramps').
pub const RUNS: usize = 3;

/// The plant's friction: the preset at 0.4 N (F_s 0.6 N, v_s 1 mm/s, exponent 2, F_v 0.16).
pub fn truth() -> StribeckConfig<f64> {
    StribeckConfig::paper(0.4)
}

/// One seed's outcome.
pub struct Outcome {
    /// The steady-speed report (the start).
    pub start: Report,
    /// The step fit.
    pub fit: StepFit,
    /// The combined report.
    pub report: Report,
}

/// The two experiments through a sensor of `resolution` (m) with `noise` (m) for `seed`.
pub fn run(seed: u64, resolution: f64, noise: f64) -> Outcome {
    let actuator = ActuatorConfig::<f64>::paper();
    let friction = truth().build().expect("valid").into();
    let sensor = |seed| PositionSensorConfig { resolution, noise_std: noise, delayed: false, seed };
    let design = PolePlacement::of(&actuator, BANDWIDTH).expect("valid");
    let kt = actuator.force_constant;
    let steady = AxisSimulation::new(actuator, friction, sensor(2 * seed), &design);
    let experiment = Experiment::new(ExperimentConfig::paper_axis()).expect("preset");
    let log = steady.record_experiment(&experiment).expect("records");
    let view = Log { velocity: None, ..log.view() };
    let start =
        identify(&view, &IdentifyConfig::for_period(kt, log.median_period())).expect("identifies");
    let bound = StepExperimentConfig::breakaway_bound(&start).expect("the ramps break away");
    let first = StepExperimentConfig::paper_axis(bound / kt);
    let mut run = 0;
    let record = |steps: &StepExperiment| {
        let position = sensor(2 * seed + 1 + (run << 32));
        run += 1;
        let sensing = stiction_simulation::SensingConfig { position, ..steady.sensing };
        AxisSimulation { sensing, ..steady }
            .record_steps(steps)
            .map_err(Box::<dyn std::error::Error>::from)
    };
    let (_, fit) = step_runs(first, RUNS, &start, &StepFitConfig::new(kt), record).expect("fits");
    let report = start.clone().with_steps(&fit);
    Outcome { start, fit, report }
}

/// Relative errors of `v_s` and the exponent of `outcome`, against the truth.
pub fn errors(outcome: &Outcome) -> (f64, f64) {
    let t = truth();
    let v_s = outcome.fit.stribeck_velocity.value / t.stribeck_velocity - 1.0;
    let a = outcome.fit.exponent.value / t.exponent - 1.0;
    (v_s, a)
}

/// Mean, rms and worst (largest magnitude, signed) of `x`.
pub fn summary(x: &[f64]) -> (f64, f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let rms = (x.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
    let worst = x.iter().copied().fold(0.0, |w: f64, e| if e.abs() > w.abs() { e } else { w });
    (mean, rms, worst)
}

/// A report to start a fit from, quickly: a Coulomb axis under a sine of current (for the
/// tests of the errors, which fail before any start is used).
pub fn run_start_for_errors() -> Report {
    use stiction_plants::{Actuator, CoulombConfig};
    let mut coil =
        Actuator::new(ActuatorConfig::paper(), CoulombConfig::paper(0.4).build().unwrap()).unwrap();
    let (mut time, mut position, mut current) = (vec![], vec![], vec![]);
    for k in 0..2000 {
        let t = f64::from(k) * 1e-3;
        let i = 1.5 * (2.0 * std::f64::consts::PI * t).sin();
        time.push(t);
        position.push(coil.state().position);
        current.push(i);
        coil.step(i);
    }
    let log = Log { time: &time, position: &position, current: &current, velocity: None };
    identify(&log, &IdentifyConfig::new(0.8)).unwrap()
}
