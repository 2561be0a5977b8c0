//! The PID and the reversed-integral PID: built from their configuration for a period, stepped
//! one sample at a time from Python, or handed whole to `simulate` (which builds them again for
//! its loop's period).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};
use serde::Serialize;
use stiction::controllers::{
    Controller, Limits, Measurement, Output, Pid, PidConfig, Reference, ReversedPid, VelocitySource,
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

/// One control period of any law from Python, the output as a dict.
pub fn step<'py, C: Controller<f64>>(
    py: Python<'py>,
    law: &mut C,
    reference: &Reference<f64>,
    measurement: &Measurement<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    output_dict(py, &law.step(reference, measurement))
}

/// A period given in seconds from Python, checked (`ConfigError` naming `period_s`).
pub fn period(seconds: f64) -> PyResult<Period<f64>> {
    Period::named("period_s", seconds).map_err(from_config)
}

/// `(functools.partial(cls, period_s=...), args)`: what `__reduce__` returns for a law built
/// for a period, since the period is a keyword-only argument.
pub fn reduce<'py>(
    cls: &Bound<'py, PyAny>,
    period: Period<f64>,
    args: impl IntoPyObject<'py>,
) -> PyResult<Bound<'py, PyTuple>> {
    let py = cls.py();
    let keywords = PyDict::new(py);
    keywords.set_item("period_s", period.seconds())?;
    let partial = py.import("functools")?.getattr("partial")?.call((cls,), Some(&keywords))?;
    (partial, args).into_pyobject(py)
}

/// The Python methods every stand-alone law class built for a period shares (`SlotineLi`,
/// `DwellReversedPid`): construction from a configuration dict or keywords for `period_s`,
/// `to_dict`, pickling through the dict and the period, `period_s`, `step` (documented by
/// `$step_doc`) and `reset`; `$extra` adds the class's own getters. One `#[pymethods]` block
/// per class is all PyO3 allows without its `multiple-pymethods` feature, hence one macro for
/// the whole block.
macro_rules! law_methods {
    ($class:ident, $law:ident, $config:ident, $step_doc:literal, { $($extra:tt)* }) => {
        #[pymethods]
        impl $class {
            /// Builds the law from a configuration dict or keywords, for the period `period_s` (s).
            #[new]
            #[pyo3(signature = (config = None, *, period_s, **kwargs))]
            fn new(
                config: Option<&Bound<'_, PyAny>>,
                period_s: f64,
                kwargs: Option<&Bound<'_, pyo3::types::PyDict>>,
            ) -> PyResult<Self> {
                let config: $config<f64> = $crate::convert::from_args(config, kwargs)?;
                let period = $crate::controller::period(period_s)?;
                $law::new(config, period).map(Self).map_err($crate::errors::from_config)
            }

            /// The configuration as a dict, as in a configuration file (infinite entries left out).
            fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                $crate::convert::to_py(py, self.0.config())
            }

            /// Pickles as a fresh law of the same configuration and period (the state is not kept).
            fn __reduce__<'py>(
                slf: &Bound<'py, Self>,
            ) -> PyResult<Bound<'py, pyo3::types::PyTuple>> {
                let dict = slf.borrow().to_dict(slf.py())?;
                $crate::controller::reduce(slf.get_type().as_any(), slf.borrow().0.period(), (dict,))
            }

            /// The period the law is built for (s).
            #[getter]
            fn period_s(&self) -> f64 {
                self.0.period().seconds()
            }

            #[doc = $step_doc]
            #[pyo3(signature = (reference_position, reference_velocity, position, velocity, reference_acceleration = 0.0))]
            fn step<'py>(
                &mut self,
                py: Python<'py>,
                reference_position: f64,
                reference_velocity: f64,
                position: f64,
                velocity: f64,
                reference_acceleration: f64,
            ) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
                use stiction::controllers::{Measurement, Reference};
                let reference =
                    Reference::new(reference_position, reference_velocity, reference_acceleration);
                let measurement = Measurement::new(position, velocity);
                $crate::controller::step(py, &mut self.0, &reference, &measurement)
            }

            /// Back to the initial state.
            fn reset(&mut self) {
                stiction::controllers::Controller::reset(&mut self.0);
            }

            $($extra)*
        }
    };
}
pub(crate) use law_methods;

/// A default configuration's dict: `PidConfig::new(kp, ki, kd)`, a parallel PID on the error with
/// no feed-forward, filter or limits, to change and pass to `Pid` or `ReversedPid`.
#[pyfunction]
pub fn pid_config<'py>(py: Python<'py>, kp: f64, ki: f64, kd: f64) -> PyResult<Bound<'py, PyAny>> {
    to_py(py, &PidConfig::new(kp, ki, kd))
}

/// The law a `Pid` object runs: the conventional PID, or the reversed-integral PID of its
/// `ReversedPid` subclass.
///
/// Not `AnyLaw`: its compensated variant fixes the feedback to a `Pid`, while a Python
/// `Compensated` also wraps a `ReversedPid`, so the binding keeps this feedback of two laws.
#[derive(Clone, Copy, Debug)]
pub enum Law {
    /// The conventional PID.
    Plain(Pid<f64>),
    /// The reversed-integral PID.
    Reversed(ReversedPid<f64>),
}

impl Controller<f64> for Law {
    #[inline]
    fn step(&mut self, reference: &Reference<f64>, measurement: &Measurement<f64>) -> Output<f64> {
        match self {
            Self::Plain(pid) => pid.step(reference, measurement),
            Self::Reversed(pid) => pid.step(reference, measurement),
        }
    }

    fn reset(&mut self) {
        match self {
            Self::Plain(pid) => pid.reset(),
            Self::Reversed(pid) => pid.reset(),
        }
    }
}

impl Law {
    /// The limits of the PID's command (A).
    pub fn output_limits(&self) -> Limits<f64> {
        self.config().output_limits
    }

    fn config(&self) -> &PidConfig<f64> {
        match self {
            Self::Plain(pid) => pid.config(),
            Self::Reversed(pid) => pid.config(),
        }
    }

    /// The period the law is built for.
    pub fn period(&self) -> Period<f64> {
        match self {
            Self::Plain(pid) => pid.period(),
            Self::Reversed(pid) => pid.period(),
        }
    }
}

/// The conventional PID, and the base of `ReversedPid` (a PID with a reversal rule, as in
/// Rust's `Pid<T, R>`): stepping, the integrator and the reset are the same for both. Its
/// configuration is the files' (`gains` with `kp_a_per_m`, `ki_a_per_m_s`, `kd_a_s_per_m`, the
/// weights, limits and anti-windup); see `pid_config`. Built for the period it is stepped at,
/// `period_s` (s).
#[pyclass(module = "stiction", name = "Pid", subclass)]
#[derive(Clone)]
pub struct PyPid {
    /// The controller.
    pub law: Law,
    /// The reversed PID's direction latch (velocity source and hysteresis, m/s); `None` for the
    /// conventional PID.
    reversal: Option<(VelocitySource, f64)>,
}

impl PyPid {
    /// The PID's gains (A/m, A/(m s), A s/m).
    pub fn gains(&self) -> stiction::controllers::Gains<f64> {
        self.law.config().gains
    }

    /// The same controller built afresh for `period`.
    pub fn law_for(&self, period: Period<f64>) -> PyResult<Law> {
        let config = *self.law.config();
        Ok(match self.reversal {
            None => Law::Plain(Pid::new(config, period).map_err(from_config)?),
            Some((velocity, hysteresis)) => Law::Reversed(
                ReversedPid::reversed(config, velocity, hysteresis, period).map_err(from_config)?,
            ),
        })
    }
}

#[pymethods]
impl PyPid {
    /// Builds the PID from a configuration dict or keywords, for the period `period_s` (s).
    #[new]
    #[pyo3(signature = (config = None, *, period_s, **kwargs))]
    fn new(
        config: Option<&Bound<'_, PyAny>>,
        period_s: f64,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let pid = Pid::new(from_args(config, kwargs)?, period(period_s)?).map_err(from_config)?;
        Ok(Self { law: Law::Plain(pid), reversal: None })
    }

    /// The configuration as a dict, as in a configuration file.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, self.law.config())
    }

    /// Pickles as a fresh PID of the same configuration and period (the state is not kept).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let dict = slf.borrow().to_dict(slf.py())?;
        reduce(slf.get_type().as_any(), slf.borrow().law.period(), (dict,))
    }

    /// The period the controller is built for (s).
    #[getter]
    fn period_s(&self) -> f64 {
        self.law.period().seconds()
    }

    /// One control period (`period_s` after the previous one): the references (m, m/s, m/s²)
    /// and the measured position (m) and velocity (m/s); returns `command` and its terms (A).
    #[pyo3(signature = (reference_position, reference_velocity, position, velocity, reference_acceleration = 0.0))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        reference_position: f64,
        reference_velocity: f64,
        position: f64,
        velocity: f64,
        reference_acceleration: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let reference =
            Reference::new(reference_position, reference_velocity, reference_acceleration);
        let measurement = Measurement::new(position, velocity);
        step(py, &mut self.law, &reference, &measurement)
    }

    /// The integrator's state (A).
    #[getter]
    fn integral(&self) -> f64 {
        match &self.law {
            Law::Plain(pid) => pid.integral(),
            Law::Reversed(pid) => pid.integral(),
        }
    }

    /// Back to the initial state.
    fn reset(&mut self) {
        self.law.reset();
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
/// hysteresis band (m/s, default 0), for the period `period_s` (s). A `Pid`: it steps, resets
/// and shows its integrator alike.
#[pyclass(module = "stiction", name = "ReversedPid", extends = PyPid)]
pub struct PyReversedPid {
    velocity: VelocitySource,
    hysteresis: f64,
}

#[pymethods]
impl PyReversedPid {
    /// Builds the controller from the PID's configuration dict, the velocity source's name and
    /// the hysteresis (m/s), for the period `period_s` (s);
    /// `ReversedPid(**controller.to_dict(), period_s=controller.period_s)` rebuilds one.
    #[new]
    #[pyo3(signature = (config, velocity = "command", hysteresis_m_s = 0.0, *, period_s))]
    fn new(
        config: &Bound<'_, PyAny>,
        velocity: &str,
        hysteresis_m_s: f64,
        period_s: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        let velocity: VelocitySource = from_py(&PyString::new(config.py(), velocity).into_any())?;
        let pid =
            ReversedPid::reversed(from_py(config)?, velocity, hysteresis_m_s, period(period_s)?)
                .map_err(from_config)?;
        let reversal = Some((velocity, hysteresis_m_s));
        let base = PyClassInitializer::from(PyPid { law: Law::Reversed(pid), reversal });
        Ok(base.add_subclass(Self { velocity, hysteresis: hysteresis_m_s }))
    }

    /// The configuration as a dict: `config`, `velocity`, `hysteresis_m_s`.
    fn to_dict<'py>(slf: PyRef<'py, Self>, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let file = ReversedPidFile {
            config: *slf.as_super().law.config(),
            velocity: slf.velocity,
            hysteresis_m_s: slf.hysteresis,
        };
        to_py(py, &file)
    }

    /// Pickles as a fresh controller of the same configuration and period (the state is not
    /// kept).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let this = slf.borrow();
        let config = to_py(py, this.as_super().law.config())?;
        let velocity = to_py(py, &this.velocity)?;
        let period = this.as_super().law.period();
        reduce(slf.get_type().as_any(), period, (config, velocity, this.hysteresis))
    }
}
