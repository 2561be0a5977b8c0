//! The paper's axis as an identification recording runs it.

use stiction_identification::AxisSimulation;
use stiction_plants::{ActuatorConfig, Friction, PositionSensorConfig};

use crate::tuning::paper_design;

/// The paper's actuator ([`ActuatorConfig::paper`]: 0.044 kg, 0.8 N/A, 3 A, 1 ms, 10 sub-steps,
/// more if the friction model needs them) with `friction` and the position sensor `sensor`, a
/// velocity estimate filtered over 1 ms, and the 20 Hz pole-placement PID ([`paper_design`]):
/// [`AxisSimulation::new`] with the paper's design, on which an identification experiment can be
/// recorded as the paper's axis would give it.
///
/// ```
/// use stiction_plants::{PositionSensorConfig, StribeckConfig};
///
/// let friction = StribeckConfig::paper(0.4).build()?.into();
/// let simulation = stiction_paper::paper_simulation(friction, PositionSensorConfig::ideal());
/// assert_eq!(simulation.axis.actuator.mass, 0.044);
/// # Ok::<(), stiction_paper::ConfigError>(())
/// ```
#[must_use]
pub fn paper_simulation(
    friction: Friction<f64>,
    sensor: PositionSensorConfig<f64>,
) -> AxisSimulation {
    AxisSimulation::new(ActuatorConfig::paper(), friction, sensor, &paper_design())
}
