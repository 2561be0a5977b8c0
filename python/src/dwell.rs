//! The dwell-aware reversed integral (`DwellReversedPid`): the paper's reversed integral while
//! the reference moves, the integral bled and not integrated while it stands still, restarted
//! from the learnt friction in the next move's direction; built for a period, stepped from Python
//! or handed to `simulate` and `hunting`.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use stiction::controllers::{DwellConfig, DwellReversedPid, Measurement, Reference};
use stiction::plants::Period;

use crate::controller::{period, reduce, step};
use crate::convert::{from_args, to_py};
use crate::errors::from_config;

/// The dwell-aware reversed integral. Its configuration is the files' (`pid`, a PID
/// configuration dict; `standstill_band_m_s`, the command-velocity band within which the
/// reference stands still, m/s; optional `bleed_time_constant_s`, s, and `in_position_band_m`,
/// m, infinite when left out; optional `initial_friction_a`, A, zero when left out); see
/// `method_design`'s `dwell`. Built for the period it is stepped at, `period_s` (s).
#[pyclass(module = "stiction", name = "DwellReversedPid")]
#[derive(Clone)]
pub struct PyDwellReversedPid(pub DwellReversedPid<f64>);

impl PyDwellReversedPid {
    /// The same law built afresh for `period`.
    pub fn law_for(&self, period: Period<f64>) -> PyResult<DwellReversedPid<f64>> {
        DwellReversedPid::new(*self.0.config(), period).map_err(from_config)
    }
}

#[pymethods]
impl PyDwellReversedPid {
    /// Builds the law from a configuration dict or keywords, for the period `period_s` (s).
    #[new]
    #[pyo3(signature = (config = None, *, period_s, **kwargs))]
    fn new(
        config: Option<&Bound<'_, PyAny>>,
        period_s: f64,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let config: DwellConfig<f64> = from_args(config, kwargs)?;
        Ok(Self(DwellReversedPid::new(config, period(period_s)?).map_err(from_config)?))
    }

    /// The configuration as a dict, as in a configuration file (infinite entries left out).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, self.0.config())
    }

    /// Pickles as a fresh law of the same configuration and period (the state is not kept).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let dict = slf.borrow().to_dict(slf.py())?;
        reduce(slf.get_type().as_any(), slf.borrow().0.period(), (dict,))
    }

    /// The period the law is built for (s).
    #[getter]
    fn period_s(&self) -> f64 {
        self.0.period().seconds()
    }

    /// One control period (`period_s` after the previous one): the references (m, m/s, m/s²)
    /// and the measured position (m) and velocity (m/s); returns `command` and its terms (A).
    /// The reference velocity tells it whether the axis is meant to stand still.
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
        step(py, &mut self.0, &reference, &Measurement::new(position, velocity))
    }

    /// The integral term (A).
    #[getter]
    fn integral(&self) -> f64 {
        self.0.integral()
    }

    /// The friction the last move learnt (its integral at the stop, signed by its direction), A.
    #[getter]
    fn learnt_a(&self) -> f64 {
        self.0.learnt()
    }

    /// Whether the reference moved at the last sample.
    #[getter]
    fn moving(&self) -> bool {
        self.0.moving()
    }

    /// Back to the initial state.
    fn reset(&mut self) {
        stiction::controllers::Controller::reset(&mut self.0);
    }
}
