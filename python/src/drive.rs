//! The drive train of an axis (`stiction::plants::DriveConfig`) as `simulate`,
//! `frequency_response` and `autotune` take it: a dict of the optional tables `coil`,
//! `transmission` and `cogging`, in the keys of the TOML file's `[drive]`.

use pyo3::prelude::*;
use stiction::plants::DriveConfig;

use crate::convert::{from_py, to_py};

/// The comparison's `real drive` (`DriveConfig::real`) as the dict `simulate`,
/// `frequency_response` and `autotune` take as `drive`: `coil` (3.5 ohm, 1 mH, 0.8 V s/m, 24 V,
/// a 1.5 kHz current loop sampled at 20 kHz), `transmission` (0.03 kg load on the sensor's side,
/// a 400 Hz resonance with 2 % damping) and `cogging` (0.12 N at a 2 mm pitch). Leave a table out
/// for none of that element; `{}` (or no `drive`) is the paper's ideal drive.
#[pyfunction]
pub fn real_drive(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    to_py(py, &DriveConfig::<f64>::real())
}

/// The drive of an optional dict: the paper's ideal drive without one; each table checked as it
/// is read (its checks against the actuator are made when the axis is built).
pub fn extract(drive: Option<&Bound<'_, PyAny>>) -> PyResult<DriveConfig<f64>> {
    drive.map_or_else(|| Ok(DriveConfig::paper()), from_py)
}
