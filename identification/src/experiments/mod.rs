//! Recordings for friction identification: the experiment a user runs on a real axis
//! ([`Experiment`], exported as CSV for the drive to play), a second excitation
//! ([`SumOfSines`]), and both recorded on the built-in plant ([`AxisSimulation`]) as a
//! [`MeasuredLog`](crate::MeasuredLog), so that the workflow can be tried, and checked against
//! known parameters, without hardware.

mod excitation;
mod experiment;
mod recording;
mod step;

pub use excitation::SumOfSines;
pub use experiment::{Experiment, ExperimentConfig, ExperimentSample, MAX_SPEEDS, Segment};
pub use recording::{
    AxisSimulation, RecordError, STIFF_BANDWIDTH, STIFF_PERIOD, STIFF_SUBSTEPS, simulated_friction,
};
pub use step::{EXCESS_LEVELS, MAX_STEPS, StepExperiment, StepExperimentConfig};
