//! The native module `stiction._native` of the Python package `stiction`: the crates' friction
//! models, controllers, single-axis simulation, the paper's circle and the 3-PRPS kinematics.

mod autotune;
mod compensation;
mod controller;
mod convert;
mod design;
mod drive;
mod dwell;
mod errors;
mod frequency_response;
mod friction;
mod hunting;
mod identification;
mod kinematics;
mod paper;
mod simulate;
mod trajectory;

use pyo3::prelude::*;

/// The native half of the `stiction` package.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("StictionError", py.get_type::<errors::StictionError>())?;
    m.add("ConfigError", py.get_type::<errors::ConfigError>())?;
    m.add("KinematicsError", py.get_type::<errors::KinematicsError>())?;
    m.add_class::<friction::PyCoulomb>()?;
    m.add_class::<friction::PyStribeck>()?;
    m.add_class::<friction::PyKarnopp>()?;
    m.add_class::<friction::PyDahl>()?;
    m.add_class::<friction::PyGms>()?;
    m.add_class::<friction::PyLuGre>()?;
    m.add_class::<controller::PyPid>()?;
    m.add_class::<controller::PyReversedPid>()?;
    m.add_class::<dwell::PyDwellReversedPid>()?;
    m.add_class::<compensation::PySlotineLi>()?;
    m.add_class::<compensation::PyFrictionFeedforward>()?;
    m.add_class::<compensation::PyDisturbanceObserver>()?;
    m.add_class::<compensation::PyLuGreObserver>()?;
    m.add_class::<compensation::PyDither>()?;
    m.add_class::<compensation::PyCompensated>()?;
    m.add_function(wrap_pyfunction!(controller::pid_config, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(frequency_response::frequency_response, m)?)?;
    m.add_function(wrap_pyfunction!(autotune::autotune, m)?)?;
    m.add_function(wrap_pyfunction!(hunting::hunting, m)?)?;
    m.add_function(wrap_pyfunction!(drive::real_drive, m)?)?;
    m.add_function(wrap_pyfunction!(design::design, m)?)?;
    m.add_function(wrap_pyfunction!(design::method_design, m)?)?;
    m.add_function(wrap_pyfunction!(paper::circle, m)?)?;
    m.add_function(wrap_pyfunction!(paper::compare, m)?)?;
    m.add_function(wrap_pyfunction!(paper::paper_actuator, m)?)?;
    m.add_function(wrap_pyfunction!(paper::estimate, m)?)?;
    m.add_function(wrap_pyfunction!(paper::comparison_cases, m)?)?;
    m.add_function(wrap_pyfunction!(paper::comparison_case, m)?)?;
    m.add_function(wrap_pyfunction!(paper::methods, m)?)?;
    m.add_class::<kinematics::PyThreePrps>()?;
    m.add_class::<kinematics::PyStewartGough>()?;
    m.add_class::<trajectory::PySine>()?;
    m.add_class::<trajectory::PyCircle>()?;
    m.add_class::<trajectory::PyProfile>()?;
    m.add_class::<trajectory::PyPolynomial>()?;
    m.add_class::<trajectory::PySequence>()?;
    m.add_class::<trajectory::PySynchronized>()?;
    m.add_function(wrap_pyfunction!(identification::identify_log, m)?)?;
    m.add_function(wrap_pyfunction!(identification::identification_experiment, m)?)?;
    Ok(())
}
