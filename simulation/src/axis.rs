//! One axis as simulated: its actuator, its friction, for any of the crate's models, and its
//! drive train.

use stiction_plants::{ActuatorConfig, Drive, DriveConfig, Friction, FrictionModel};

use crate::Error;

/// The plant of one axis: a voice-coil actuator, its friction model and its drive train. All
/// are the plants crate's types, so a configuration file or an identification result that
/// produces them produces an axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// The actuator: mass, force constant, damping, current limit, load, period, sub-steps.
    pub actuator: ActuatorConfig<f64>,
    /// The friction model (already validated: it is built).
    pub friction: Friction<f64>,
    /// The drive train around the actuator: [`DriveConfig::paper`] (ideal, the paper's) or one
    /// with a current loop, a compliant transmission or cogging ([`DriveConfig::real`]).
    pub drive: DriveConfig<f64>,
}

impl Axis {
    /// The actuator with at least its configured sub-steps: more when the friction model needs
    /// them on this mass (Karnopp's band needs 7 at 0.4 N on the paper's coil, 11 at 0.6 N).
    #[must_use]
    pub fn actuator_config(&self) -> ActuatorConfig<f64> {
        let config = self.actuator;
        let needed = self
            .friction
            .max_substep(config.mass, config.damping)
            .map_or(1.0, |limit| (config.period.seconds() / limit.seconds).ceil());
        // At most the bound, so that a model needing more is rejected by `Actuator::new` naming
        // its friction parameter, not the sub-steps the user never set.
        let needed = needed.min(f64::from(ActuatorConfig::<f64>::MAX_SUBSTEPS));
        ActuatorConfig { substeps: config.substeps.max(needed as u32), ..config }
    }

    /// A fresh plant of this axis, its actuator in its drive train, at rest at zero: with the
    /// ideal drive it steps as the [`Actuator`](stiction_plants::Actuator) does, bit for bit.
    ///
    /// # Errors
    /// An invalid actuator parameter, a friction model the actuator cannot integrate at any
    /// allowed sub-step, or an invalid drive train (see [`Drive::new`]).
    pub fn build(&self) -> Result<Drive<f64, Friction<f64>>, Error> {
        Ok(Drive::new(self.actuator_config(), self.drive, self.friction)?)
    }

    /// The friction's Coulomb (sliding) level `F_c`, N.
    #[must_use]
    pub fn coulomb(&self) -> f64 {
        self.friction.coulomb()
    }

    /// The friction model's name, for tables.
    #[must_use]
    pub fn friction_name(&self) -> &'static str {
        self.friction.name()
    }
}
