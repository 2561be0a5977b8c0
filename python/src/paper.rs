//! The paper's circle on the 3-PRPS manipulator (`CircleScenario::paper()`), its runs and the
//! comparison of the PID with the reversed integral, as plain dicts.

use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde_json::{Value, json};
use stiction::paper::reported;
use stiction::paper::{Case, CircleRun, EstimateScenario, UnknownMethod};
use stiction::{CircleScenario, Method, MethodComparison};

use crate::convert::{json_to_py, to_py as to_py_value};
use crate::errors::to_py;

/// The method named `name` (its key), one of the comparison's eight; a bad name raises
/// `ValueError` listing the keys.
fn method(name: &str) -> PyResult<Method> {
    name.parse().map_err(|e: UnknownMethod| PyValueError::new_err(e.to_string()))
}

/// The keys of the method comparison's eight single-axis methods (`Method::ALL`), in the order
/// of its tables: the names `circle`, `comparison_case` and `stiction.sweep` take.
#[pyfunction]
pub fn methods() -> Vec<&'static str> {
    Method::ALL.iter().map(|method| method.key()).collect()
}

/// A run's figures of merit ([`CircleRun::summary`]), with the keys of the `circle` example's
/// JSON.
fn run_json(run: &CircleRun) -> Value {
    json!(run.summary())
}

/// The paper's circle (1 s, one warm-up and one measured revolution, Stribeck friction at
/// 0.4 N) under one of the eight methods: `pid`, `reversed-integral`, `reversed-dwell`,
/// `slotine-li`, `friction-feedforward`, `disturbance-observer`, `lugre-observer`, `dither`
/// (`methods()`).
/// Returns its radial and tracking errors (m), the peak angles (degrees), forward-kinematics
/// failures and travel.
#[pyfunction]
#[pyo3(signature = (method = "reversed-integral"))]
pub fn circle<'py>(py: Python<'py>, method: &str) -> PyResult<Bound<'py, PyAny>> {
    let method = self::method(method)?;
    let run = py.detach(|| CircleScenario::paper().run(method)).map_err(to_py)?;
    json_to_py(py, &run_json(&run))
}

/// The paper's voice-coil axis (`stiction::paper::actuator`, the plants crate's
/// `ActuatorConfig::paper`) as the actuator dict `simulate` and `design` take: 0.044 kg,
/// 0.8 N/A, no damping, a 3 A current limit, no load, a 1 ms period and 10 sub-steps.
#[pyfunction]
pub fn paper_actuator(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    to_py_value(py, &stiction::paper::actuator())
}

/// The paper's comparison on its circle: `pid` and `reversed_integral` (as `circle` returns
/// them), `ratio` (PID over reversed, `max` and `rms` radial error) and `paper_ratio` (the
/// paper's reported 2.86 and 2.53).
#[pyfunction]
pub fn compare(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    let comparison = py.detach(|| CircleScenario::paper().compare()).map_err(to_py)?;
    let summary = json!({
        "pid": run_json(&comparison.pid),
        "reversed_integral": run_json(&comparison.reversed),
        "ratio": { "max": comparison.max_ratio(), "rms": comparison.rms_ratio() },
        "paper_ratio": { "max": reported::MAX_RATIO, "rms": reported::RMS_RATIO },
    });
    json_to_py(py, &summary)
}

/// The paper's Fig. 2: the PID's integrator times the force constant estimates the Coulomb
/// level `coulomb_n` (N) just before each reversal of a 1 Hz sine. Returns `time_s`,
/// `command_m` and `estimate_n` (numpy arrays, one per control period), `before_reversals` (a
/// list of (time in s, estimate in N)) and `worst_relative_error` after the 1 s ramp-in.
#[pyfunction]
#[pyo3(signature = (coulomb_n = 0.4))]
pub fn estimate(py: Python<'_>, coulomb_n: f64) -> PyResult<Bound<'_, PyDict>> {
    let run = py.detach(|| EstimateScenario::paper(coulomb_n).run()).map_err(to_py)?;
    let dict = PyDict::new(py);
    dict.set_item("coulomb_n", run.coulomb)?;
    dict.set_item("time_s", PyArray1::from_slice(py, &run.time))?;
    dict.set_item("command_m", PyArray1::from_slice(py, &run.command))?;
    dict.set_item("estimate_n", PyArray1::from_slice(py, &run.estimate))?;
    dict.set_item("before_reversals", run.before_reversals.clone())?;
    dict.set_item("worst_relative_error", run.worst_relative_error(1.0))?;
    Ok(dict)
}

/// The method comparison's cases (`MethodComparison::paper`: every method against every friction
/// model under every condition, on the circle and on the point-to-point path), each a dict of
/// the names of its `path`, `friction`, `condition` and `method`: a sweep's work list, its
/// items the keywords of `comparison_case`.
#[pyfunction]
pub fn comparison_cases(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    let cases = MethodComparison::paper().cases();
    to_py_value(py, &cases)
}

/// Runs one case of the method comparison, named as `comparison_cases` lists it: returns `case`
/// (its names), `error` (`max` and `rms`, m: the radial error on the circle, the tracking error
/// on the point-to-point path) and `forward_failures`. A name not in the list raises
/// `ValueError` listing the valid ones.
#[pyfunction]
pub fn comparison_case<'py>(
    py: Python<'py>,
    path: &str,
    friction: &str,
    condition: &str,
    method: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let comparison = MethodComparison::paper();
    let cases = comparison.cases();
    // The method by its key, so that an older spelling the key's parser reads finds it too; an
    // unknown one is an unknown case, named whole.
    let method = method.parse::<Method>().map_or(method, |m| m.key());
    let wanted =
        json!({ "path": path, "friction": friction, "condition": condition, "method": method });
    let named = |case: &Case| serde_json::to_value(case).ok();
    let Some(case) = cases.iter().find(|&case| named(case).as_ref() == Some(&wanted)) else {
        return Err(PyValueError::new_err(format!(
            "no comparison case {wanted}; see comparison_cases()"
        )));
    };
    let result = py.detach(|| comparison.run(case)).map_err(to_py)?;
    to_py_value(py, &result)
}
