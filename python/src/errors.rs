//! The package's exceptions: `StictionError` (a `ValueError`) for anything the crates reject, and
//! its subclasses `ConfigError`, naming the parameter, and `KinematicsError`, for a pose.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use stiction::plants::ConfigError as RustConfigError;
use stiction::{Error, paper};

create_exception!(
    stiction,
    StictionError,
    PyValueError,
    "Anything the stiction crates reject (a ValueError)."
);
create_exception!(
    stiction,
    ConfigError,
    StictionError,
    "An invalid configuration parameter; `parameter` names it, as Rust's ConfigError does."
);
create_exception!(
    stiction,
    KinematicsError,
    StictionError,
    "A pose the mechanism cannot reach, or forward kinematics that did not converge."
);

/// A `ConfigError` from a serde error's message.
///
/// The message is the `ConfigError`'s display, ``invalid `parameter`: reason``: it is all a
/// serde error keeps of it, so the parameter is read back from it.
pub fn config_error(message: &str) -> PyErr {
    let parameter = message.strip_prefix("invalid `").and_then(|rest| rest.split_once('`'));
    with_parameter(message, parameter.map(|(parameter, _)| parameter))
}

/// A `ConfigError` with `message` whose `parameter` attribute is `parameter` (`None` if unknown).
fn with_parameter(message: &str, parameter: Option<&str>) -> PyErr {
    Python::attach(|py| {
        let error = ConfigError::new_err(message.to_owned());
        // Setting an attribute of a fresh exception instance fails only without memory, and
        // then the exception without it is still the right one to raise.
        let _ = error.value(py).setattr("parameter", parameter);
        error
    })
}

/// A `ConfigError` about `parameter`, a name known only at run time (`segments[2].duration`, an
/// entry of a list), worded as Rust's: ``invalid `parameter`: reason``.
pub fn invalid(parameter: &str, reason: impl std::fmt::Display) -> PyErr {
    with_parameter(&format!("invalid `{parameter}`: {reason}"), Some(parameter))
}

/// The Python exception of a facade error (or of a simulation error, which is one).
pub fn to_py(error: impl Into<Error>) -> PyErr {
    match error.into() {
        Error::Paper(paper::Error::Config(e)) => from_config(e),
        Error::Paper(paper::Error::Kinematics(e)) => KinematicsError::new_err(e.to_string()),
        other => StictionError::new_err(other.to_string()),
    }
}

/// The Python exception of a Rust `ConfigError`.
pub fn from_config(error: RustConfigError) -> PyErr {
    with_parameter(&error.to_string(), Some(error.parameter))
}
