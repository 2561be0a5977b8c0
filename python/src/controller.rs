//! The PID and the reversed-integral PID: built from their configuration, stepped one sample at
//! a time from Python, or handed whole to `simulate`.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};
use serde::Serialize;
use stiction::controllers::{
    Controller, Measurement, Output, Pid, PidConfig, Reference, ReversedPid, VelocitySource,
};
use stiction::plants::Period;

use crate::convert::{from_args, from_py, to_py};
use crate::errors::from_config;

/// One step's output as a dict: `command` and its terms (A).
fn output_dict<'py>(py: Python<'py>, output: &Output<f64>) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    let t = output.terms;
    dict.set_item("command", output.command)?;
    dict.set_item("proportional", t.proportional)?;
    dict.set_item("integral", t.integral)?;
    dict.set_item("derivative", t.derivative)?;
    dict.set_item("feedforward", t.feedforward)?;
    Ok(dict)
}

/// One step of any controller, the period validated (`ConfigError` naming `period`).
#[allow(clippy::too_many_arguments)] // the signals of one sample, as Python passes them
fn step<'py, C: Controller<f64>>(
    py: Python<'py>,
    controller: &mut C,
    reference_position: f64,
    reference_velocity: f64,
    position: f64,
    velocity: f64,
    period: f64,
    reference_acceleration: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let period = Period::named("period", period).map_err(from_config)?;
    let reference = Reference::new(reference_position, reference_velocity, reference_acceleration);
    let output = controller.step(&reference, &Measurement::new(position, velocity), period);
    output_dict(py, &output)
}

/// A default configuration's dict: `PidConfig::new(kp, ki, kd)`, a parallel PID on the error with
/// no feed-forward, filter or limits, to change and pass to `Pid` or `ReversedPid`.
#[pyfunction]
pub fn pid_config<'py>(py: Python<'py>, kp: f64, ki: f64, kd: f64) -> PyResult<Bound<'py, PyAny>> {
    to_py(py, &PidConfig::new(kp, ki, kd))
}

/// The conventional PID. Its configuration is the files' (`gains` with `kp_a_per_m`,
/// `ki_a_per_m_s`, `kd_a_s_per_m`, the weights, limits and anti-windup); see `pid_config`.
#[pyclass(module = "stiction", name = "Pid")]
#[derive(Clone)]
pub struct PyPid(pub Pid<f64>);

#[pymethods]
impl PyPid {
    /// Builds the PID from a configuration dict or keywords.
    #[new]
    #[pyo3(signature = (config = None, **kwargs))]
    fn new(
        config: Option<&Bound<'_, PyAny>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        Pid::new(from_args(config, kwargs)?).map(Self).map_err(from_config)
    }

    /// The configuration as a dict, as in a configuration file.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, self.0.config())
    }

    /// Pickles as a fresh PID of the same configuration (the state is not kept).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let dict = slf.borrow().to_dict(slf.py())?;
        (slf.get_type(), (dict,)).into_pyobject(slf.py())
    }

    /// One control period: the references (m, m/s, m/s²), the measured position (m) and
    /// velocity (m/s) and the period (s); returns `command` and its terms (A).
    #[pyo3(signature = (reference_position, reference_velocity, position, velocity, period, reference_acceleration = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        reference_position: f64,
        reference_velocity: f64,
        position: f64,
        velocity: f64,
        period: f64,
        reference_acceleration: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        step(
            py,
            &mut self.0,
            reference_position,
            reference_velocity,
            position,
            velocity,
            period,
            reference_acceleration,
        )
    }

    /// The integrator's state (A).
    #[getter]
    fn integral(&self) -> f64 {
        self.0.integral()
    }

    /// Back to the initial state.
    fn reset(&mut self) {
        self.0.reset();
    }
}

/// A reversed-integral PID's configuration as a dict: the PID's, and its direction latch.
#[derive(Serialize)]
struct ReversedPidFile {
    config: PidConfig<f64>,
    velocity: VelocitySource,
    hysteresis_m_s: f64,
}

/// The reversed-integral PID (the paper's Eqs. 11-14): the integrator's output changes sign at
/// every reversal of the direction of motion. Built from `config` (a PID configuration dict),
/// `velocity`, the velocity whose sign is the direction (`"command"`, the default and the
/// paper's, or `"measured"`), and `hysteresis_m_s`, the half-width of the direction latch's
/// hysteresis band (m/s, default 0).
#[pyclass(module = "stiction", name = "ReversedPid")]
#[derive(Clone)]
pub struct PyReversedPid {
    /// The controller.
    pub pid: ReversedPid<f64>,
    velocity: VelocitySource,
    hysteresis: f64,
}

#[pymethods]
impl PyReversedPid {
    /// Builds the controller from the PID's configuration dict, the velocity source's name and
    /// the hysteresis (m/s); `ReversedPid(**controller.to_dict())` rebuilds one.
    #[new]
    #[pyo3(signature = (config, velocity = "command", hysteresis_m_s = 0.0))]
    fn new(config: &Bound<'_, PyAny>, velocity: &str, hysteresis_m_s: f64) -> PyResult<Self> {
        let velocity: VelocitySource = from_py(&PyString::new(config.py(), velocity).into_any())?;
        let pid = ReversedPid::reversed(from_py(config)?, velocity, hysteresis_m_s)
            .map_err(from_config)?;
        Ok(Self { pid, velocity, hysteresis: hysteresis_m_s })
    }

    /// The configuration as a dict: `config`, `velocity`, `hysteresis_m_s`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let file = ReversedPidFile {
            config: *self.pid.config(),
            velocity: self.velocity,
            hysteresis_m_s: self.hysteresis,
        };
        to_py(py, &file)
    }

    /// Pickles as a fresh controller of the same configuration (the state is not kept).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let this = slf.borrow();
        let config = to_py(py, this.pid.config())?;
        let velocity = to_py(py, &this.velocity)?;
        (slf.get_type(), (config, velocity, this.hysteresis)).into_pyobject(py)
    }

    /// One control period, as `Pid.step`.
    #[pyo3(signature = (reference_position, reference_velocity, position, velocity, period, reference_acceleration = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        reference_position: f64,
        reference_velocity: f64,
        position: f64,
        velocity: f64,
        period: f64,
        reference_acceleration: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        step(
            py,
            &mut self.pid,
            reference_position,
            reference_velocity,
            position,
            velocity,
            period,
            reference_acceleration,
        )
    }

    /// The integrator's state (A).
    #[getter]
    fn integral(&self) -> f64 {
        self.pid.integral()
    }

    /// Back to the initial state.
    fn reset(&mut self) {
        self.pid.reset();
    }
}
