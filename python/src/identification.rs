//! Friction identification from numpy arrays (`stiction::identification`), reported with the
//! keys of the `identify` example's JSON, and the identification experiment recorded on the
//! built-in plant.

use numpy::{AllowTypeChange, PyArray1, PyArrayLike1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use stiction::identification::{
    AxisSimulation, Directions, Estimate, Experiment, ExperimentConfig, IdentifyConfig,
    IdentifyError, Report, identify, simulated_friction,
};
use stiction::plants::{ActuatorConfig, PositionSensorConfig};
use stiction::{LogColumns, MeasuredLog};

use crate::convert::from_py;
use crate::errors::{StictionError, from_config, to_py};
use crate::friction;

/// Each parameter of a report under its key in the `identify` example's JSON, in its order.
fn estimates(r: &Report) -> Vec<(&'static str, Option<Estimate>)> {
    let mut rows = vec![("mass_kg", Some(r.mass))];
    let per_direction: [([&'static str; 3], &Directions); 4] = [
        (["coulomb_n", "coulomb_positive_n", "coulomb_negative_n"], &r.coulomb),
        (
            ["viscous_n_s_per_m", "viscous_positive_n_s_per_m", "viscous_negative_n_s_per_m"],
            &r.viscous,
        ),
        (["stiction_n", "stiction_positive_n", "stiction_negative_n"], &r.stiction),
        (["breakaway_n", "breakaway_positive_n", "breakaway_negative_n"], &r.breakaway),
    ];
    for ([mean, positive, negative], d) in per_direction {
        rows.extend([(mean, d.mean()), (positive, d.positive), (negative, d.negative)]);
    }
    rows.push(("stribeck_velocity_m_s", r.stribeck_velocity));
    rows.push(("exponent", r.exponent));
    rows.push(("stiffness_n_per_m", r.stiffness));
    rows
}

/// The report as the example's JSON object (without its `files`).
fn report_dict<'py>(py: Python<'py>, r: &Report) -> PyResult<Bound<'py, PyDict>> {
    let values = PyDict::new(py);
    let errors = PyDict::new(py);
    for (key, estimate) in estimates(r) {
        values.set_item(key, estimate.map(|e| e.value))?;
        errors.set_item(key, estimate.map(|e| e.std_error))?;
    }
    values.set_item("damping_n_s_per_m", r.damping)?;
    values.set_item("rms_residual_n", r.rms_residual)?;
    values.set_item("force_constant_n_per_a", r.force_constant)?;
    values.set_item("std_errors", errors)?;
    let warnings: Vec<String> = r.warnings.iter().map(ToString::to_string).collect();
    values.set_item("warnings", warnings)?;
    Ok(values)
}

/// Identifies an axis from its log, as the `identify` example does: `time_s` (s, evenly
/// spaced), `position_m` (m) and `current_a` (A, held from each sample to the next), one
/// sample each, with the force constant `force_constant_n_per_a` (N/A) and the defaults for
/// the log's sample rate (`IdentifyConfig::for_period`). Returns the example's JSON fields:
/// `mass_kg`, `coulomb_n`, `coulomb_positive_n`, `coulomb_negative_n`, `viscous_n_s_per_m`
/// (and per direction), `stiction_n` (and per direction), `breakaway_n` (and per direction),
/// `stribeck_velocity_m_s`, `exponent`, `stiffness_n_per_m`, `damping_n_s_per_m`,
/// `rms_residual_n`, `force_constant_n_per_a`, `std_errors` (the same keys, each estimate's
/// standard error; `inf` where the data cannot bound it) and `warnings` (messages); `None`
/// for what the data do not determine. A bad log (lengths, non-finite values, uneven times)
/// raises `StictionError`; a bad force constant `ConfigError`; a log without the motion the
/// fit needs `StictionError` naming what is missing.
#[pyfunction(name = "identify")]
pub fn identify_log<'py>(
    py: Python<'py>,
    time_s: PyArrayLike1<'py, f64, AllowTypeChange>,
    position_m: PyArrayLike1<'py, f64, AllowTypeChange>,
    current_a: PyArrayLike1<'py, f64, AllowTypeChange>,
    force_constant_n_per_a: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let columns = LogColumns {
        time: time_s.as_array().to_vec(),
        position: position_m.as_array().to_vec(),
        current: current_a.as_array().to_vec(),
        velocity: None,
        force: None,
    };
    let log = MeasuredLog::new(columns, 2).map_err(|e| StictionError::new_err(e.to_string()))?;
    let view = log.view();
    let config = IdentifyConfig::for_period(force_constant_n_per_a, log.median_period());
    let report = py.detach(|| identify(&view, &config)).map_err(|e| match e {
        IdentifyError::Config(e) => from_config(e),
        other => StictionError::new_err(other.to_string()),
    })?;
    report_dict(py, &report)
}

/// The identification experiment (`ExperimentConfig::stiff_axis`: slow force ramps to
/// breakaway, then constant-speed moves from 0.3 mm/s to 20 mm/s both ways, 21 s) recorded on
/// the built-in plant under its stiff 20 kHz loop, as `identify --simulate` records it: the
/// paper's actuator (0.044 kg, 0.8 N/A) with `friction` (a model; by default the example's
/// Stribeck map `simulated_friction`: F_c 0.4 N, F_s 0.6 N, v_s 1 mm/s, exponent 2, viscous
/// 2 N s/m) read by
/// `sensor` (a position-sensor dict: `resolution_m`, `noise_std_m`, `delayed`, `seed`; ideal by
/// default). Returns the log's columns as numpy arrays: `time_s`, `position_m` (the readings),
/// `current_a`, and the plant's truth `velocity_m_s` and `force_n` (the mean friction force
/// over each sample).
#[pyfunction]
#[pyo3(signature = (friction = None, sensor = None))]
pub fn identification_experiment<'py>(
    py: Python<'py>,
    friction: Option<&Bound<'py, PyAny>>,
    sensor: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let friction = match friction {
        Some(model) => friction::extract(model)?,
        None => simulated_friction().build().map_err(from_config)?.into(),
    };
    let sensor: PositionSensorConfig<f64> = match sensor {
        Some(sensor) => from_py(sensor)?,
        None => PositionSensorConfig::ideal(),
    };
    let record = || {
        let axis = AxisSimulation::stiff(ActuatorConfig::paper(), friction, sensor)?;
        let experiment = Experiment::new(ExperimentConfig::stiff_axis())?;
        axis.record_experiment(&experiment)
    };
    let log = py.detach(record).map_err(to_py)?;
    let c = log.columns();
    let dict = PyDict::new(py);
    dict.set_item("time_s", PyArray1::from_slice(py, &c.time))?;
    dict.set_item("position_m", PyArray1::from_slice(py, &c.position))?;
    dict.set_item("current_a", PyArray1::from_slice(py, &c.current))?;
    for (key, column) in [("velocity_m_s", &c.velocity), ("force_n", &c.force)] {
        if let Some(values) = column {
            dict.set_item(key, PyArray1::from_slice(py, values))?;
        }
    }
    Ok(dict)
}
