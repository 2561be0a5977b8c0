//! One axis under one controller along a reference given as arrays, the whole loop in Rust.

use numpy::{AllowTypeChange, PyArray1, PyArrayLike1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::Deserialize;
use stiction::controllers::{Controller, ErrorKind, Period, SlotineLi};
use stiction::plants::{
    ActuatorConfig, ConfigError, PositionSensorConfig, VelocityEstimatorConfig, VelocityFilter,
};
use stiction::simulation::{AXIS_CSV_HEADER, Axis, AxisRecord, SensingConfig, simulate_axis};
use stiction::trajectories::{Sample, Tabulated, Trajectory};

use crate::compensation::{PyCompensated, PySlotineLi};
use crate::controller::{Law, PyPid};
use crate::convert::from_py;
use crate::dwell::PyDwellReversedPid;
use crate::errors::{from_config, to_py};
use crate::friction;

/// The file form of a drive's sensing: `position` (a position sensor) and `velocity` (the
/// velocity estimate, at the actuator's period).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SensingFile {
    position: PositionSensorConfig<f64>,
    velocity: VelocityEstimatorConfig<f64>,
}

/// `sensing` (a dict of `position` and `velocity`) as the drive's sensing; by default an ideal
/// sensor and the backward difference (at the period the drive is built for).
pub(crate) fn sensing_of(sensing: Option<&Bound<'_, PyAny>>) -> PyResult<SensingConfig> {
    Ok(match sensing {
        Some(sensing) => {
            let file: SensingFile = from_py(sensing)?;
            SensingConfig { position: file.position, velocity: file.velocity }
        }
        None => SensingConfig {
            position: PositionSensorConfig::ideal(),
            velocity: VelocityEstimatorConfig { filter: VelocityFilter::Difference },
        },
    })
}

/// What to do with the Rust law a Python controller holds: one monomorphic run per law.
pub(crate) trait LawVisitor {
    /// What the run gives.
    type Output;
    /// Runs `law`.
    fn visit<C: Controller<f64> + Clone + Send>(self, law: C) -> PyResult<Self::Output>;
}

/// `visitor` on the law of `controller` (a `Pid`, `ReversedPid`, `DwellReversedPid`, `SlotineLi`
/// or `Compensated`),
/// built for the loop's `period`.
pub(crate) fn with_law<V: LawVisitor>(
    controller: &Bound<'_, PyAny>,
    period: Period<f64>,
    visitor: V,
) -> PyResult<V::Output> {
    if let Ok(pid) = controller.cast::<PyPid>() {
        match pid.borrow().law_for(period)? {
            Law::Plain(pid) => visitor.visit(pid),
            Law::Reversed(pid) => visitor.visit(pid),
        }
    } else if let Ok(law) = controller.cast::<PySlotineLi>() {
        let config = *law.borrow().0.config();
        visitor.visit(SlotineLi::new(config, period).map_err(from_config)?)
    } else if let Ok(law) = controller.cast::<PyCompensated>() {
        visitor.visit(law.borrow().law_for(controller.py(), period)?)
    } else if let Ok(law) = controller.cast::<PyDwellReversedPid>() {
        visitor.visit(law.borrow().law_for(period)?)
    } else {
        Err(PyTypeError::new_err(
            "controller must be a Pid, ReversedPid, DwellReversedPid, SlotineLi or Compensated",
        ))
    }
}

/// The reference arrays as samples, checked: equal lengths, at least one, all finite.
fn reference(
    position: &PyArrayLike1<'_, f64, AllowTypeChange>,
    velocity: Option<&PyArrayLike1<'_, f64, AllowTypeChange>>,
    acceleration: Option<&PyArrayLike1<'_, f64, AllowTypeChange>>,
) -> PyResult<Vec<Sample<f64>>> {
    let position = position.as_array();
    let n = position.len();
    if n == 0 {
        return Err(PyValueError::new_err("reference_position is empty"));
    }
    let column = |name: &'static str, array: Option<&PyArrayLike1<'_, f64, AllowTypeChange>>| {
        let Some(array) = array else { return Ok(vec![0.0; n]) };
        let array = array.as_array();
        if array.len() == n {
            Ok(array.to_vec())
        } else {
            Err(PyValueError::new_err(format!(
                "{name} has {} samples, reference_position {n}",
                array.len()
            )))
        }
    };
    let velocity = column("reference_velocity", velocity)?;
    let acceleration = column("reference_acceleration", acceleration)?;
    let mut samples = Vec::with_capacity(n);
    for (k, &p) in position.iter().enumerate() {
        let sample = Sample { position: p, velocity: velocity[k], acceleration: acceleration[k] };
        for (name, x) in [
            ("reference_position", sample.position),
            ("reference_velocity", sample.velocity),
            ("reference_acceleration", sample.acceleration),
        ] {
            if !x.is_finite() {
                return Err(from_config(ConfigError::new(name, ErrorKind::NotFinite)));
            }
        }
        samples.push(sample);
    }
    Ok(samples)
}

/// Runs `controller` (as built) along `path` with the GIL released.
fn run<C: Controller<f64> + Send>(
    py: Python<'_>,
    controller: C,
    axis: &Axis,
    sensing: &SensingConfig,
    path: &Tabulated<'_, f64>,
) -> PyResult<AxisRecord> {
    let duration = path.duration().unwrap_or(0.0);
    // The loop holds no Python object: other threads run meanwhile (a sweep on a thread pool).
    py.detach(|| simulate_axis(axis, sensing, controller, path, duration)).map_err(to_py)
}

/// Simulates one axis: `controller` (a `Pid`, `ReversedPid`, `SlotineLi` or `Compensated`, built
/// afresh from its configuration for the actuator's period, the loop's) on an actuator (`actuator`, its configuration dict: `mass_kg`,
/// `force_constant_n_per_a`, `damping_n_s_per_m`, optional `current_limit_a`, `load_n`,
/// `period_s`, `substeps`) with
/// `friction` (a model), sensed by `sensing` (a dict of `position` and `velocity`; by default an
/// ideal sensor and the backward difference), in the drive train `drive` (a dict as
/// `real_drive` returns; by default the ideal drive; with one the record's true position and
/// velocity are those of the side the sensor is on), along the reference sampled once per control
/// period: `reference_position` (m), optional `reference_velocity` (m/s) and
/// `reference_acceleration` (m/s²), zero when left out. Starts at rest on the first reference.
///
/// Returns a dict of numpy arrays, one entry per period, named with their units as the Rust
/// record's CSV columns: `time_s`, `reference_m`, `reference_velocity_m_s`,
/// `measured_position_m`, `velocity_estimate_m_s`, `true_position_m`, `true_velocity_m_s`,
/// `command_a`, `current_a`,
/// `proportional_a`, `integral_a`, `derivative_a`, `feedforward_a`, `friction_n`.
#[pyfunction]
#[pyo3(signature = (controller, friction, actuator, reference_position, reference_velocity = None, reference_acceleration = None, sensing = None, drive = None))]
#[allow(clippy::too_many_arguments)] // the keyword arguments of a Python function
pub fn simulate<'py>(
    py: Python<'py>,
    controller: &Bound<'py, PyAny>,
    friction: &Bound<'py, PyAny>,
    actuator: &Bound<'py, PyAny>,
    reference_position: PyArrayLike1<'py, f64, AllowTypeChange>,
    reference_velocity: Option<PyArrayLike1<'py, f64, AllowTypeChange>>,
    reference_acceleration: Option<PyArrayLike1<'py, f64, AllowTypeChange>>,
    sensing: Option<&Bound<'py, PyAny>>,
    drive: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let actuator: ActuatorConfig<f64> = from_py(actuator)?;
    let drive = crate::drive::extract(drive)?;
    let axis = Axis { actuator, friction: friction::extract(friction)?, drive };
    let sensing = sensing_of(sensing)?;
    let samples = reference(
        &reference_position,
        reference_velocity.as_ref(),
        reference_acceleration.as_ref(),
    )?;
    let path = Tabulated::new(actuator.period.seconds(), &samples).map_err(from_config)?;
    /// The run of one law along the path.
    struct Run<'a, 'py> {
        py: Python<'py>,
        axis: &'a Axis,
        sensing: &'a SensingConfig,
        path: &'a Tabulated<'a, f64>,
    }
    impl LawVisitor for Run<'_, '_> {
        type Output = AxisRecord;
        fn visit<C: Controller<f64> + Clone + Send>(self, law: C) -> PyResult<AxisRecord> {
            run(self.py, law, self.axis, self.sensing, self.path)
        }
    }
    let record = with_law(
        controller,
        actuator.period,
        Run { py, axis: &axis, sensing: &sensing, path: &path },
    )?;
    record_dict(py, &record)
}

/// The record's columns as numpy arrays, keyed by the CSV header: filled in one pass over the
/// samples (a pass per column cost a fifth of a short run).
fn record_dict<'py>(py: Python<'py>, record: &AxisRecord) -> PyResult<Bound<'py, PyDict>> {
    let n = record.samples.len();
    let mut columns: [Vec<f64>; 14] = std::array::from_fn(|_| Vec::with_capacity(n));
    for s in &record.samples {
        for (column, x) in columns.iter_mut().zip(s.row()) {
            column.push(x);
        }
    }
    let dict = PyDict::new(py);
    for (name, values) in AXIS_CSV_HEADER.iter().zip(columns) {
        dict.set_item(*name, PyArray1::from_vec(py, values))?;
    }
    Ok(dict)
}
