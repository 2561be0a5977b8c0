//! The sampled loop at a standstill: the library's controller (through the simulator's
//! [`Servo`], so the same PID, velocity estimate and sensor) holding its command over each
//! period (zero-order hold) on the exact plant. With Coulomb friction the period's map is
//! piecewise affine; its stick-to-stick return map is iterated until the sequence of sticking
//! points repeats, which finds the attracting orbits, of one or several returns per period.

use stiction_controllers::{Controller, Reference};
use stiction_plants::State;

use super::orbit::{Outcome, Trace};
use super::plant::{HuntingError, StandstillPlant};
use crate::{Axis, Drive, SensingConfig, Servo};

/// A controller closed around a plant at a fixed setpoint, sampled every `period`.
#[derive(Debug, Clone)]
pub struct SampledLoop<C> {
    servo: Servo<C>,
    state: State<f64>,
    reference: Reference<f64>,
}

impl<C: Controller<f64>> SampledLoop<C> {
    /// `controller` reading the axis through `sensing` every `period`, holding `setpoint` (m),
    /// the axis at rest at `start` (m) with the controller as built.
    ///
    /// # Errors
    /// An invalid sensing configuration or one at another period ([`Servo::new`]'s).
    pub fn new(
        controller: C,
        sensing: &SensingConfig,
        period: stiction_core::Period<f64>,
        setpoint: f64,
        start: f64,
    ) -> Result<Self, HuntingError> {
        let servo = Servo::new(controller, sensing, period, start)?;
        let state = State { position: start, velocity: 0.0 };
        Ok(Self { servo, state, reference: Reference::setpoint(setpoint) })
    }

    /// The plant's state at the current sample.
    #[must_use]
    pub fn state(&self) -> State<f64> {
        self.state
    }

    /// Places the plant at `state` (the controller keeps its own): for handing a predicted
    /// orbit to another plant.
    pub fn set_state(&mut self, state: State<f64>) {
        self.state = state;
    }

    /// One period: the controller samples the state, `plant` holds its command (A) over the
    /// period and returns the state at the next sample; `None` if the plant could not.
    pub fn tick(
        &mut self,
        plant: impl FnOnce(State<f64>, f64) -> Option<State<f64>>,
    ) -> Option<State<f64>> {
        let (_, output) = self.servo.control(self.state.position, &self.reference);
        self.state = plant(self.state, output.command)?;
        Some(self.state)
    }
}

/// Runs `controller` on the exact `plant` from rest at `start` (m) for at most `ticks` periods
/// of `period` (s), holding `setpoint` (m), and decides whether it hunts.
///
/// # Errors
/// [`SampledLoop::new`]'s.
pub fn analyse_sampled<C: Controller<f64>>(
    plant: &StandstillPlant,
    controller: C,
    sensing: &SensingConfig,
    period: stiction_core::Period<f64>,
    setpoint: f64,
    start: f64,
    ticks: usize,
) -> Result<Outcome, HuntingError> {
    let lp = SampledLoop::new(controller, sensing, period, setpoint, start)?;
    Ok(run_sampled(plant, lp, period.seconds(), ticks).0)
}

/// Runs `lp` on the exact `plant` for at most `ticks` periods of `period` (s) and decides
/// whether it hunts; the loop as it is at the decision (on a hunting orbit: at the stick that
/// closed it, from which the orbit's next period starts).
pub fn run_sampled<C: Controller<f64>>(
    plant: &StandstillPlant,
    mut lp: SampledLoop<C>,
    period: f64,
    ticks: usize,
) -> (Outcome, SampledLoop<C>) {
    let mut trace = Trace::new(period, lp.reference.position, lp.state());
    for _ in 0..ticks {
        let Some(state) = lp.tick(|s, i| plant.hold(s, plant.applied(i), period, |_, _| {})) else {
            return (Outcome::Undecided, lp);
        };
        if let Some(outcome) = trace.push(state) {
            return (outcome, lp);
        }
    }
    (trace.finish(), lp)
}

/// The simulator's verdict: `controller` on [`Axis::build`]'s actuator through a [`Drive`],
/// from rest at `start` (m), for at most `ticks` periods, judged as [`analyse_sampled`] judges.
///
/// # Errors
/// An invalid axis or sensing.
pub fn simulate_standstill<C: Controller<f64>>(
    axis: &Axis,
    controller: C,
    sensing: &SensingConfig,
    setpoint: f64,
    start: f64,
    ticks: usize,
) -> Result<Outcome, HuntingError> {
    let mut drive = Drive::new(controller, axis.build()?, sensing, start)?;
    let reference = Reference::setpoint(setpoint);
    let mut trace = Trace::new(axis.actuator.period.seconds(), setpoint, drive.actuator().state());
    for _ in 0..ticks {
        if let Some(outcome) = trace.push(drive.tick(&reference).state) {
            return Ok(outcome);
        }
    }
    Ok(trace.finish())
}
