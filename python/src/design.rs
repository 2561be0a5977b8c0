//! Gain design for a current-driven axis (`stiction::design::PolePlacement`): the gains of a
//! bandwidth, so that a sweep can vary the bandwidth rather than three gains.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use stiction::design::PolePlacement;
use stiction::paper::MethodDesign;
use stiction::plants::ActuatorConfig;

use crate::convert::{from_py, to_py};
use crate::errors::from_config;
use crate::friction;

/// The pole-placement design of the axis `actuator` (its configuration dict, as `simulate`
/// takes it) at `bandwidth_rad_s` (rad/s, the three closed-loop poles at `-bandwidth`): a dict
/// of `pid` (the PID configuration of `PolePlacement::pid_config`: the gains, the derivative
/// from the velocities, output limits of `±current_limit_a` (A; unlimited by default) and
/// clamping anti-windup; for `Pid` or `ReversedPid`), `slotine_li` (the Slotine-Li parameters
/// with the same closed-loop poles) and `warnings` (what the sampled loop does not deliver,
/// as messages: a bandwidth beyond the sample rate, an unstable loop; empty for a sound
/// design). A bad bandwidth raises `ConfigError` naming `bandwidth`.
#[pyfunction]
#[pyo3(signature = (actuator, bandwidth_rad_s, current_limit_a = f64::INFINITY))]
pub fn design<'py>(
    py: Python<'py>,
    actuator: &Bound<'py, PyAny>,
    bandwidth_rad_s: f64,
    current_limit_a: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let actuator: ActuatorConfig<f64> = from_py(actuator)?;
    let design = PolePlacement::of(&actuator, bandwidth_rad_s).map_err(from_config)?;
    let dict = PyDict::new(py);
    dict.set_item("pid", to_py(py, &design.pid_config(current_limit_a))?)?;
    dict.set_item("slotine_li", to_py(py, &design.slotine_li())?)?;
    let warnings: Vec<String> = design.warnings(None).iter().map(ToString::to_string).collect();
    dict.set_item("warnings", warnings)?;
    Ok(dict)
}

/// The method comparison's design (`MethodDesign::paper`) for the axis `actuator` at
/// `bandwidth_rad_s` (rad/s) within `current_limit_a` (A), nominally with the friction model
/// `friction`: a dict of the configurations every method is built from, each for its class:
/// `pid` (`Pid`, and `ReversedPid` with `velocity="command"` and `hysteresis_m_s` =
/// `reversal_hysteresis_m_s`), `dwell` (`DwellReversedPid`), `slotine_li` (`SlotineLi`), `feedforward`
/// (`FrictionFeedforward`), `observer` (`DisturbanceObserver`), `lugre` (`LuGreObserver`) and
/// `dither` (`Dither`); a compensator is added to `Pid(pid)` with `Compensated`, within the
/// PID's output limits.
#[pyfunction]
#[pyo3(signature = (actuator, bandwidth_rad_s, current_limit_a, friction))]
pub fn method_design<'py>(
    py: Python<'py>,
    actuator: &Bound<'py, PyAny>,
    bandwidth_rad_s: f64,
    current_limit_a: f64,
    friction: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let actuator: ActuatorConfig<f64> = from_py(actuator)?;
    let pole = PolePlacement::of(&actuator, bandwidth_rad_s).map_err(from_config)?;
    let design = MethodDesign::paper(&pole, current_limit_a, &friction::extract(friction)?);
    let dict = PyDict::new(py);
    dict.set_item("pid", to_py(py, &design.pid)?)?;
    dict.set_item("reversal_hysteresis_m_s", design.reversal_hysteresis)?;
    dict.set_item("dwell", to_py(py, &design.dwell_config())?)?;
    dict.set_item("slotine_li", to_py(py, &design.slotine_li)?)?;
    dict.set_item("feedforward", to_py(py, &design.feedforward)?)?;
    dict.set_item("observer", to_py(py, &design.observer)?)?;
    dict.set_item("lugre", to_py(py, &design.lugre)?)?;
    dict.set_item("dither", to_py(py, &design.dither)?)?;
    Ok(dict)
}
