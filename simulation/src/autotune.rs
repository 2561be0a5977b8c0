//! The relay autotuner of `stiction-controllers` run on a simulated axis, and the true ultimate
//! point of the linear loop it measures, for comparison.

use nalgebra::Complex;
use stiction_controllers::Reference;
use stiction_controllers::autotune::{AutotuneConfig, Autotuner, Phase, Ultimate};
use stiction_plants::{ActuatorConfig, Drive as Plant, FrictionModel};

use crate::frequency_response::sampled_axis;
use crate::{Drive, Error, SensingConfig};

/// How a tuning run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutotuneRun {
    /// The tuner's last phase: [`Phase::Done`] with the result, or [`Phase::Failed`].
    pub phase: Phase<f64>,
    /// The control periods it ran.
    pub ticks: usize,
}

/// Runs a tuner built from `config` on `actuator` (an actuator or a drive train as
/// [`Axis::build`](crate::Axis::build) gives it, any friction model) sensed by `sensing`,
/// from rest at `setpoint` (m), until it is done or fails; at most its timeout's periods (the
/// tuner fails with a timeout by then).
///
/// # Errors
/// An invalid tuner configuration (for the actuator's period) or an invalid sensor.
pub fn run_autotune<F: FrictionModel<f64>>(
    config: AutotuneConfig<f64>,
    actuator: impl Into<Plant<f64, F>>,
    sensing: &SensingConfig,
    setpoint: f64,
) -> Result<AutotuneRun, Error> {
    let actuator = actuator.into();
    let period = actuator.config().period;
    let tuner = Autotuner::new(config, period)?;
    let mut drive = Drive::new(tuner, actuator, sensing, setpoint)?;
    let reference = Reference::setpoint(setpoint);
    // The tuner fails with a timeout after this many periods; one more is a safe bound.
    let limit = (config.timeout / period.seconds()).ceil() as usize + 1;
    let mut ticks = 0;
    while drive.controller().running() && ticks < limit {
        drive.tick(&reference);
        ticks += 1;
    }
    Ok(AutotuneRun { phase: *drive.controller().phase(), ticks })
}

/// The true ultimate gain and period of the loop `tuner` closes on the frictionless `actuator`:
/// where the probe filter times the exact sampled response of the mass crosses -180 degrees
/// (above the probe's centre, the requested crossover), by bisection; `None` if it does not
/// cross there.
#[must_use]
pub fn linear_ultimate(
    tuner: &Autotuner<f64>,
    actuator: &ActuatorConfig<f64>,
) -> Option<Ultimate<f64>> {
    let h = actuator.period.seconds();
    let open = |w: f64| {
        let (re, im) = tuner.probe_response(w);
        Complex::new(re, im) * sampled_axis(actuator, w)
    };
    // The phase above -180 degrees.
    let phase = |w: f64| (-open(w)).arg();
    let (mut low, mut high) = (tuner.config().crossover, 0.999 * core::f64::consts::PI / h);
    if !(phase(low) > 0.0 && phase(high) < 0.0) {
        return None;
    }
    for _ in 0..100 {
        let middle = 0.5 * (low + high);
        if phase(middle) > 0.0 { low = middle } else { high = middle }
    }
    Some(Ultimate { gain: 1.0 / open(low).norm(), period: core::f64::consts::TAU / low })
}
