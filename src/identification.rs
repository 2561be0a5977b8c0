//! Friction identification: the `stiction-identification` crate (the experiment, logs in and
//! out, the fits), with the paper's preset of the recording axis, which needs the paper's gains
//! and therefore lives here, above the paper layer.

pub use stiction_identification::*;

use stiction_plants::{ActuatorConfig, Friction, PositionSensorConfig};

use crate::tuning::paper_design;

/// The paper's actuator ([`ActuatorConfig::paper`]: 0.044 kg, 0.8 N/A, 3 A, 1 ms, 10 sub-steps,
/// more if the friction model needs them) with `friction` and the position sensor `sensor`, a
/// velocity estimate filtered over 1 ms, and the 20 Hz pole-placement PID
/// ([`paper_design`](crate::tuning::paper_design)): [`AxisSimulation::new`] with the paper's
/// design.
#[must_use]
pub fn paper_simulation(
    friction: Friction<f64>,
    sensor: PositionSensorConfig<f64>,
) -> AxisSimulation {
    AxisSimulation::new(ActuatorConfig::paper(), friction, sensor, &paper_design())
}
