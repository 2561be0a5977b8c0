//! One servo axis in simulation: its controller, its actuator, and the sensors it reads.

use crate::Error;
use stiction_controllers::{
    ConfigError, Controller, ErrorKind, Measurement, Output, Period, Reference,
};
use stiction_plants::{
    Actuator, FrictionModel, PositionSensor, PositionSensorConfig, State, VelocityEstimator,
    VelocityEstimatorConfig,
};

/// How a drive measures its axis: a position sensor and a velocity estimate from its readings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensingConfig {
    /// The position sensor (resolution, noise, delay, seed).
    pub position: PositionSensorConfig<f64>,
    /// The velocity estimate from successive readings.
    pub velocity: VelocityEstimatorConfig<f64>,
}

/// What one control tick of a drive did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tick {
    /// What the controller measured.
    pub measurement: Measurement<f64>,
    /// What the controller commanded (current, A) and each term's part.
    pub output: Output<f64>,
    /// The true state at the end of the tick.
    pub state: State<f64>,
}

/// A controller closed around an actuator through sensors, stepped once per control period.
#[derive(Debug, Clone)]
pub struct Drive<C, F> {
    controller: C,
    actuator: Actuator<f64, F>,
    sensor: PositionSensor<f64>,
    velocity: VelocityEstimator<f64>,
    period: Period<f64>,
}

impl<C: Controller<f64>, F: FrictionModel<f64>> Drive<C, F> {
    /// A drive whose actuator starts at rest at `position` (m).
    ///
    /// # Errors
    /// An invalid sensor configuration, or a velocity estimate whose sample period is not the
    /// actuator's control period (a [`ConfigError`] naming `period`).
    pub fn new(
        controller: C,
        mut actuator: Actuator<f64, F>,
        sensing: &SensingConfig,
        position: f64,
    ) -> Result<Self, Error> {
        actuator.reset(State { position, velocity: 0.0 });
        let period = actuator.config().period;
        if sensing.velocity.period != period.seconds() {
            let other = "control_period";
            return Err(ConfigError::new("period", ErrorKind::Mismatch { other }).into());
        }
        let mut drive = Self {
            controller,
            actuator,
            sensor: sensing.position.build()?,
            velocity: sensing.velocity.build()?,
            period,
        };
        // Prime the velocity estimate so that the first difference starts from rest here.
        let first = drive.sensor.measure(position);
        drive.velocity.update(first);
        Ok(drive)
    }

    /// Measures, controls, and advances the actuator one period.
    pub fn tick(&mut self, reference: &Reference<f64>) -> Tick {
        let state = self.actuator.state();
        let position = self.sensor.measure(state.position);
        let measurement = Measurement::new(position, self.velocity.update(position));
        let output = self.controller.step(reference, &measurement, self.period);
        let state = self.actuator.step(output.command);
        Tick { measurement, output, state }
    }

    /// The controller.
    pub fn controller(&self) -> &C {
        &self.controller
    }

    /// The actuator.
    pub fn actuator(&self) -> &Actuator<f64, F> {
        &self.actuator
    }
}
