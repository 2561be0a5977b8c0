//! The reference generators (a sine, a circle, a point-to-point profile), built from their
//! configurations and sampled over numpy arrays of times.

use nalgebra::Vector3;
use numpy::ndarray::{ArrayD, ArrayViewD, Axis};
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLikeDyn};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use serde::{Deserialize, Serialize};
use stiction::controllers::{ConfigError, ErrorKind};
use stiction::trajectories::{
    Circle, CircleBuilder, MotionLimits, Profile, Sample, Sine, SineBuilder, Trajectory,
};

use crate::convert::{from_args, to_py};
use crate::errors::from_config;

/// The times of `t`, checked finite (a `ConfigError` naming `t`).
fn times(t: &ArrayViewD<'_, f64>) -> PyResult<()> {
    if t.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(from_config(ConfigError::new("t", ErrorKind::NotFinite)))
    }
}

/// `position`, `velocity` and `acceleration` of a scalar trajectory at the times `t`: arrays of
/// `t`'s shape.
fn sample_scalar<'py, P: Trajectory<Scalar = f64, Point = f64>>(
    py: Python<'py>,
    path: &P,
    t: &ArrayViewD<'_, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    times(t)?;
    let samples = t.mapv(|t| path.sample(t));
    let column = |f: fn(&Sample<f64>) -> f64| samples.map(f).into_pyarray(py);
    let dict = PyDict::new(py);
    dict.set_item("position", column(|s| s.position))?;
    dict.set_item("velocity", column(|s| s.velocity))?;
    dict.set_item("acceleration", column(|s| s.acceleration))?;
    Ok(dict)
}

/// As `sample_scalar` for a path in space: arrays of `t`'s shape plus a last axis of 3 (x, y, z).
fn sample_vector<'py, P: Trajectory<Scalar = f64, Point = Vector3<f64>>>(
    py: Python<'py>,
    path: &P,
    t: &ArrayViewD<'_, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    times(t)?;
    let samples = t.mapv(|t| path.sample(t));
    let column = |f: fn(&Sample<Vector3<f64>>) -> Vector3<f64>| {
        let mut shape = t.shape().to_vec();
        shape.push(3);
        let mut out = ArrayD::zeros(shape);
        let last = Axis(out.ndim() - 1);
        for (mut lane, s) in out.lanes_mut(last).into_iter().zip(samples.iter()) {
            let v = f(s);
            lane.iter_mut().zip(v.iter()).for_each(|(out, &x)| *out = x);
        }
        out.into_pyarray(py)
    };
    let dict = PyDict::new(py);
    dict.set_item("position", column(|s| s.position))?;
    dict.set_item("velocity", column(|s| s.velocity))?;
    dict.set_item("acceleration", column(|s| s.acceleration))?;
    Ok(dict)
}

/// A sine `offset + A sin(2 pi t / T + phase)` with a smooth ramp-in, from its configuration:
/// `amplitude_m` (m), `period_s` (s), `offset_m` (m), `phase_rad` (rad), `ramp_time_s` (s),
/// `accept_velocity_step` (a zero ramp time only if true).
#[pyclass(module = "stiction", name = "Sine", frozen)]
pub struct PySine {
    builder: SineBuilder<f64>,
    sine: Sine<f64>,
}

/// A circle in space with a smooth ramp-in, from its configuration: `centre_m` (x, y, z in m),
/// `radius_m` (m), `period_s` (s), `start_angle_rad` (rad), `ramp_time_s` (s), `plane_u` and
/// `plane_v` (the plane's unit axes), `clockwise`, `accept_velocity_step`.
#[pyclass(module = "stiction", name = "Circle", frozen)]
pub struct PyCircle {
    builder: CircleBuilder<f64>,
    circle: Circle<f64>,
}

/// The file form of a profile: its ends and limits, and optionally its duration.
#[derive(Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ProfileFile {
    start_m: f64,
    end_m: f64,
    limits: MotionLimits<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    duration_s: Option<f64>,
}

/// The fastest move from rest at `start_m` to rest at `end_m` (m) within `limits`
/// (`velocity_m_s`, `acceleration_m_s2`, optional `jerk_m_s3`: trapezoidal, or an S-curve with
/// a jerk limit), or, given `duration_s` (s), that move slowed down to last exactly that long.
#[pyclass(module = "stiction", name = "Profile", frozen)]
pub struct PyProfile {
    file: ProfileFile,
    profile: Profile<f64>,
}

/// The methods every generator class shares, from its `build` and `path`: construction from its
/// configuration, `to_dict`, pickling, `duration` and `sample`.
macro_rules! generator_methods {
    ($class:ident, $config:ty, $field:ident, $sample:ident, $shape:literal) => {
        #[pymethods]
        impl $class {
            /// Builds the generator from a dict or keywords (the configuration file's keys); an
            /// invalid value raises `ConfigError` naming it.
            #[new]
            #[pyo3(signature = (config = None, **kwargs))]
            fn new(
                config: Option<&Bound<'_, PyAny>>,
                kwargs: Option<&Bound<'_, PyDict>>,
            ) -> PyResult<Self> {
                let config: $config = from_args(config, kwargs)?;
                Self::build(config)
            }

            /// The configuration as a dict, as in a configuration file.
            fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                to_py(py, &self.$field)
            }

            /// Pickles as the class called with its dict.
            fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
                let dict = slf.get().to_dict(slf.py())?;
                (slf.get_type(), (dict,)).into_pyobject(slf.py())
            }

            /// How long it lasts (s), `None` if it never ends.
            #[getter]
            fn duration(&self) -> Option<f64> {
                self.path().duration()
            }

            #[doc = concat!(
                "The samples at the times `t` (s, an array of any shape, finite: else a ",
                "`ConfigError` naming `t`): a dict of `position` (m), `velocity` (m/s) and ",
                "`acceleration` (m/s²), each ",
                $shape,
                "."
            )]
            fn sample<'py>(
                &self,
                py: Python<'py>,
                t: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
            ) -> PyResult<Bound<'py, PyDict>> {
                $sample(py, self.path(), &t.as_array())
            }
        }
    };
}

impl PySine {
    fn build(builder: SineBuilder<f64>) -> PyResult<Self> {
        let sine = builder.build().map_err(from_config)?;
        Ok(Self { builder, sine })
    }

    fn path(&self) -> &Sine<f64> {
        &self.sine
    }
}

impl PyCircle {
    fn build(builder: CircleBuilder<f64>) -> PyResult<Self> {
        let circle = builder.build().map_err(from_config)?;
        Ok(Self { builder, circle })
    }

    fn path(&self) -> &Circle<f64> {
        &self.circle
    }
}

impl PyProfile {
    fn build(file: ProfileFile) -> PyResult<Self> {
        let profile = match file.duration_s {
            None => Profile::new(file.start_m, file.end_m, file.limits),
            Some(d) => Profile::with_duration(file.start_m, file.end_m, file.limits, d),
        };
        Ok(Self { file, profile: profile.map_err(from_config)? })
    }

    fn path(&self) -> &Profile<f64> {
        &self.profile
    }
}

generator_methods!(PySine, SineBuilder<f64>, builder, sample_scalar, "of `t`'s shape");
generator_methods!(
    PyCircle,
    CircleBuilder<f64>,
    builder,
    sample_vector,
    "of `t`'s shape plus a last axis of 3 (x, y, z)"
);
generator_methods!(PyProfile, ProfileFile, file, sample_scalar, "of `t`'s shape");
