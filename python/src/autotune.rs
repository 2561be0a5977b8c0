//! The relay autotuner of the controllers crate run on a simulated axis, from Python.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use stiction::controllers::autotune::{AutotuneConfig, Autotuner, Failure, Phase};
use stiction::plants::{ActuatorConfig, ConfigError};
use stiction::simulation::Axis;
use stiction::simulation::autotune::{linear_ultimate, run_autotune};

use crate::convert::{from_py, to_py};
use crate::errors::{StictionError, from_config, to_py as error_to_py};
use crate::friction;
use crate::simulate::sensing_of;

/// The tuner's parameters under the names of this function's arguments.
const ARGUMENTS: [(&str, &str); 7] = [
    ("relay_amplitude", "relay_amplitude_a"),
    ("crossover", "crossover_hz"),
    ("phase_margin", "phase_margin_deg"),
    ("hysteresis", "hysteresis_m"),
    ("bias", "bias_a"),
    ("derivative_filter", "derivative_filter_s"),
    ("timeout", "timeout_s"),
];

/// A tuner's configuration error under the argument's name.
fn named(error: ConfigError) -> PyErr {
    let argument = ARGUMENTS.iter().find(|(parameter, _)| *parameter == error.parameter);
    from_config(argument.map_or(error, |&(_, argument)| error.renamed(argument)))
}

/// Tunes a PID on a simulated axis (`actuator`, its configuration dict, with `friction`, sensed
/// by `sensing` in the drive train `drive` as in `simulate`) by a relay experiment at rest at zero: a relay of
/// `relay_amplitude_a` (A) plus `bias_a` (A) on the position error through a probe filter, with
/// hysteresis `hysteresis_m` (m), for `timeout_s` (s) at most. From its oscillation the tuner
/// identifies the Coulomb friction (by energy) and the plant, corrects the ultimate gain and
/// period for the friction, and designs a PID for a crossover of `crossover_hz` (Hz) and a phase
/// margin of `phase_margin_deg` (degrees), its derivative filtered by `derivative_filter_s` (s;
/// by default a tenth of the crossover's period over 2 pi).
///
/// Returns a dict: `ultimate_gain_a_per_m`, `ultimate_period_s` (corrected), the same for the
/// exact frictionless loop (`..._linear`), without the correction (`..._uncorrected`, `None`
/// where the friction's lead leaves no ultimate point) and the plain describing function's gain
/// (`ultimate_gain_a_per_m_describing_function`), `oscillation_period_s`,
/// `oscillation_amplitude_m`, `coulomb_friction_a`, `plant_gain_m_per_a_s2`, `delay_s` and `pid`
/// (the tuned PID's configuration, for `Pid`). A failed experiment (no oscillation, too large,
/// timeout, no design) raises `StictionError`.
#[pyfunction]
#[pyo3(signature = (friction, actuator, relay_amplitude_a, crossover_hz, phase_margin_deg = 45.0, hysteresis_m = 0.0, bias_a = 0.0, derivative_filter_s = None, timeout_s = 30.0, sensing = None, drive = None))]
#[allow(clippy::too_many_arguments)] // the keyword arguments of a Python function
pub fn autotune<'py>(
    py: Python<'py>,
    friction: &Bound<'py, PyAny>,
    actuator: &Bound<'py, PyAny>,
    relay_amplitude_a: f64,
    crossover_hz: f64,
    phase_margin_deg: f64,
    hysteresis_m: f64,
    bias_a: f64,
    derivative_filter_s: Option<f64>,
    timeout_s: f64,
    sensing: Option<&Bound<'py, PyAny>>,
    drive: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let actuator: ActuatorConfig<f64> = from_py(actuator)?;
    let drive = crate::drive::extract(drive)?;
    let axis = Axis { actuator, friction: friction::extract(friction)?, drive };
    let sensing = sensing_of(sensing)?;
    let base = AutotuneConfig::new(relay_amplitude_a, core::f64::consts::TAU * crossover_hz);
    let config = AutotuneConfig {
        phase_margin: phase_margin_deg.to_radians(),
        hysteresis: hysteresis_m,
        bias: bias_a,
        derivative_filter: derivative_filter_s.unwrap_or(base.derivative_filter),
        timeout: timeout_s,
        ..base
    }
    .validate(actuator.period)
    .map_err(named)?;
    let plant = axis.build().map_err(error_to_py)?;
    let run = py.detach(|| run_autotune(config, plant, &sensing, 0.0)).map_err(error_to_py)?;
    let tuning = match run.phase {
        Phase::Done(tuning) => tuning,
        Phase::Failed(failure) => {
            let why = match failure {
                Failure::NoOscillation => {
                    "no oscillation (the axis sticks, or the bias does not hold its load)"
                }
                Failure::TooLarge => "the oscillation grew beyond 10 mm",
                Failure::Timeout => "it did not finish within timeout_s",
                Failure::NoDesign => {
                    "no PID gives the margin at the crossover on the identified plant"
                }
            };
            return Err(StictionError::new_err(format!("the relay experiment failed: {why}")));
        }
        _ => unreachable!("run_autotune runs the experiment to its end"),
    };
    let linear =
        linear_ultimate(&Autotuner::new(config, actuator.period).map_err(named)?, &actuator);
    let dict = PyDict::new(py);
    dict.set_item("ultimate_gain_a_per_m", tuning.ultimate.gain)?;
    dict.set_item("ultimate_period_s", tuning.ultimate.period)?;
    dict.set_item("ultimate_gain_a_per_m_linear", linear.map(|u| u.gain))?;
    dict.set_item("ultimate_period_s_linear", linear.map(|u| u.period))?;
    dict.set_item("ultimate_gain_a_per_m_uncorrected", tuning.uncorrected.map(|u| u.gain))?;
    dict.set_item("ultimate_period_s_uncorrected", tuning.uncorrected.map(|u| u.period))?;
    let df = tuning.describing_function.gain;
    dict.set_item("ultimate_gain_a_per_m_describing_function", df)?;
    dict.set_item("oscillation_period_s", tuning.oscillation_period)?;
    dict.set_item("oscillation_amplitude_m", tuning.oscillation_amplitude)?;
    dict.set_item("coulomb_friction_a", tuning.friction)?;
    dict.set_item("plant_gain_m_per_a_s2", tuning.plant_gain)?;
    dict.set_item("delay_s", tuning.delay)?;
    dict.set_item("pid", to_py(py, &tuning.pid_config())?)?;
    Ok(dict)
}
