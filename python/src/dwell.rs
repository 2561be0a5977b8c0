//! The dwell-aware reversed integral (`DwellReversedPid`): the paper's reversed integral while
//! the reference moves, the integral bled and not integrated while it stands still, restarted
//! from the learnt friction in the next move's direction; built for a period, stepped from Python
//! or handed to `simulate` and `hunting`.

use pyo3::prelude::*;
use stiction::controllers::{DwellConfig, DwellReversedPid};
use stiction::plants::Period;

use crate::controller::law_methods;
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

law_methods!(
    PyDwellReversedPid,
    DwellReversedPid,
    DwellConfig,
    "One control period (`period_s` after the previous one): the references (m, m/s, m/s²)
and the measured position (m) and velocity (m/s); returns `command` and its terms (A). The
reference velocity tells it whether the axis is meant to stand still.",
    {
        /// The integral term (A).
        #[getter]
        fn integral(&self) -> f64 {
            self.0.integral()
        }

        /// The friction the last move learnt (its integral at the stop, signed by its
        /// direction), A.
        #[getter]
        fn learnt_a(&self) -> f64 {
            self.0.learnt()
        }

        /// Whether the reference moved at the last sample.
        #[getter]
        fn moving(&self) -> bool {
            self.0.moving()
        }
    }
);
