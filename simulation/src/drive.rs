//! One servo axis in simulation: its controller, its actuator, and the sensors it reads.

use crate::Error;
use stiction_controllers::{Controller, Measurement, Output, Period, Reference};
use stiction_plants::{
    FrictionModel, PositionSensor, PositionSensorConfig, State, VelocityEstimator,
    VelocityEstimatorConfig,
};

/// The plant a drive steps: an actuator, or a drive train around one.
type Plant<F> = stiction_plants::Drive<f64, F>;

/// How a drive measures its axis: a position sensor and a velocity estimate from its readings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensingConfig {
    /// The position sensor (resolution, noise, delay, seed).
    pub position: PositionSensorConfig<f64>,
    /// The velocity estimate from successive readings (built for the drive's period).
    pub velocity: VelocityEstimatorConfig<f64>,
}

/// What one control tick of a drive did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tick {
    /// What the controller measured.
    pub measurement: Measurement<f64>,
    /// What the controller commanded (current, A) and each term's part.
    pub output: Output<f64>,
    /// The true state at the end of the tick.
    pub state: State<f64>,
}

/// A joint's sensing: its position sensor and the velocity estimate from the readings, sampled
/// once per control period.
#[derive(Debug, Clone)]
pub(crate) struct JointSensing {
    sensor: PositionSensor<f64>,
    velocity: VelocityEstimator<f64>,
}

impl JointSensing {
    /// The sensing of a joint sampled every `period` (the velocity estimate built for it), at
    /// rest at `position` (m).
    ///
    /// # Errors
    /// An invalid sensor or velocity estimate configuration.
    pub(crate) fn new(
        sensing: &SensingConfig,
        period: Period<f64>,
        position: f64,
    ) -> Result<Self, Error> {
        let velocity = VelocityEstimator::new(sensing.velocity, period)?;
        let mut joint = Self { sensor: sensing.position.build()?, velocity };
        // Prime the velocity estimate so that the first difference starts from rest here.
        let first = joint.sensor.measure(position);
        joint.velocity.update(first);
        Ok(joint)
    }

    /// Reads the joint at its true `position` (m).
    #[inline]
    pub(crate) fn measure(&mut self, position: f64) -> Measurement<f64> {
        let position = self.sensor.measure(position);
        Measurement::new(position, self.velocity.update(position))
    }
}

/// A controller reading its joint through sensors: what a drive is without its actuator, so
/// that six of them can share one coupled plant
/// ([`CoupledLoop`](crate::CoupledLoop)).
#[derive(Debug, Clone)]
pub struct Servo<C> {
    controller: C,
    sensing: JointSensing,
}

impl<C: Controller<f64>> Servo<C> {
    /// A servo running every `period` (the controller built for it, the velocity estimate built
    /// here for it), its joint at rest at `position` (m).
    ///
    /// # Errors
    /// An invalid sensor or velocity estimate configuration.
    pub fn new(
        controller: C,
        sensing: &SensingConfig,
        period: Period<f64>,
        position: f64,
    ) -> Result<Self, Error> {
        Ok(Self { controller, sensing: JointSensing::new(sensing, period, position)? })
    }

    /// Measures the joint at its true `position` (m) and runs the controller: what it measured
    /// and what it commands for the next period.
    ///
    /// Always inlined: as a plain `#[inline]` it stays a call in `simulate_axis`'s loop (the
    /// controller's general law makes it large), whose frame and returned pair would go through
    /// memory every tick (`examples/axis_counts.rs` counts that loop's instructions).
    #[inline(always)]
    pub fn control(
        &mut self,
        position: f64,
        reference: &Reference<f64>,
    ) -> (Measurement<f64>, Output<f64>) {
        let measurement = self.sensing.measure(position);
        (measurement, self.controller.step(reference, &measurement))
    }

    /// The controller.
    pub fn controller(&self) -> &C {
        &self.controller
    }
}

/// A controller closed around an actuator or a drive train through sensors, stepped once per
/// control period.
#[derive(Debug, Clone)]
pub struct Drive<C, F> {
    servo: Servo<C>,
    actuator: Plant<F>,
}

impl<C: Controller<f64>, F: FrictionModel<f64>> Drive<C, F> {
    /// A drive whose plant, an [`Actuator`](stiction_plants::Actuator) or a drive train ([`stiction_plants::Drive`], as
    /// [`Axis::build`](crate::Axis::build) gives it), starts at rest at `position` (m), sampled
    /// at the actuator's period (the controller built for it, the velocity estimate built here
    /// for it); the controller reads the side the plant's sensor is on.
    ///
    /// # Errors
    /// An invalid sensor or velocity estimate configuration.
    pub fn new(
        controller: C,
        actuator: impl Into<Plant<F>>,
        sensing: &SensingConfig,
        position: f64,
    ) -> Result<Self, Error> {
        let mut actuator = actuator.into();
        actuator.reset(State { position, velocity: 0.0 });
        let servo = Servo::new(controller, sensing, actuator.config().period, position)?;
        Ok(Self { servo, actuator })
    }

    /// Measures, controls, and advances the actuator one period.
    #[inline]
    pub fn tick(&mut self, reference: &Reference<f64>) -> Tick {
        let (measurement, output) = self.servo.control(self.actuator.state().position, reference);
        let state = self.actuator.step(output.command);
        Tick { measurement, output, state }
    }

    /// The controller.
    pub fn controller(&self) -> &C {
        self.servo.controller()
    }

    /// The plant: the actuator, or the drive train around it.
    pub fn actuator(&self) -> &Plant<F> {
        &self.actuator
    }
}
