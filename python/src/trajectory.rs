//! The reference generators (a sine, a circle, point-to-point profiles and polynomials), built
//! from their configurations and sampled over numpy arrays of times.

use nalgebra::SVector;
use numpy::ndarray::{ArrayD, ArrayViewD, Axis};
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLikeDyn};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use serde::{Deserialize, Serialize};
use stiction::controllers::{ConfigError, ErrorKind};
use stiction::trajectories::{
    Circle, CircleBuilder, MotionLimits, Polynomial, Profile, Sample, Sine, SineBuilder, Trajectory,
};

use crate::convert::{from_args, from_py, to_py};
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

/// As `sample_scalar` for a path in space or several axes: arrays of `t`'s shape plus a last axis
/// of `N` (x, y, z for a point in space).
fn sample_vector<'py, const N: usize, P: Trajectory<Scalar = f64, Point = SVector<f64, N>>>(
    py: Python<'py>,
    path: &P,
    t: &ArrayViewD<'_, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    times(t)?;
    let samples = t.mapv(|t| path.sample(t));
    let column = |f: fn(&Sample<SVector<f64, N>>) -> SVector<f64, N>| {
        let mut shape = t.shape().to_vec();
        shape.push(N);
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

/// The methods every generator class shares, from its `build`, `path_duration` and `sample_at`:
/// construction from its configuration, `to_dict`, pickling, `duration` and `sample`; then the
/// class's own methods, if any, in braces.
macro_rules! generator_methods {
    ($class:ident, $config:ty, $field:ident, $shape:literal) => {
        generator_methods!($class, $config, $field, $shape, {});
    };
    ($class:ident, $config:ty, $field:ident, $shape:literal, { $($extra:tt)* }) => {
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
                self.path_duration()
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
                self.sample_at(py, &t.as_array())
            }

            $($extra)*
        }
    };
}

impl PySine {
    fn build(builder: SineBuilder<f64>) -> PyResult<Self> {
        let sine = builder.build().map_err(from_config)?;
        Ok(Self { builder, sine })
    }

    fn path_duration(&self) -> Option<f64> {
        self.sine.duration()
    }

    fn sample_at<'py>(
        &self,
        py: Python<'py>,
        t: &ArrayViewD<'_, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        sample_scalar(py, &self.sine, t)
    }
}

impl PyCircle {
    fn build(builder: CircleBuilder<f64>) -> PyResult<Self> {
        let circle = builder.build().map_err(from_config)?;
        Ok(Self { builder, circle })
    }

    fn path_duration(&self) -> Option<f64> {
        self.circle.duration()
    }

    fn sample_at<'py>(
        &self,
        py: Python<'py>,
        t: &ArrayViewD<'_, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        sample_vector(py, &self.circle, t)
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

    fn path_duration(&self) -> Option<f64> {
        self.profile.duration()
    }

    fn sample_at<'py>(
        &self,
        py: Python<'py>,
        t: &ArrayViewD<'_, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        sample_scalar(py, &self.profile, t)
    }
}

generator_methods!(PySine, SineBuilder<f64>, builder, "of `t`'s shape");
generator_methods!(
    PyCircle,
    CircleBuilder<f64>,
    builder,
    "of `t`'s shape plus a last axis of 3 (x, y, z)"
);
generator_methods!(PyProfile, ProfileFile, file, "of `t`'s shape");

/// A boundary state in a file: `position_m` (m), `velocity_m_s` (m/s) and `acceleration_m_s2`
/// (m/s²), the rates zero when left out.
#[derive(Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct StateFile {
    position_m: f64,
    #[serde(default)]
    velocity_m_s: f64,
    #[serde(default)]
    acceleration_m_s2: f64,
}

impl StateFile {
    fn sample(self) -> Sample<f64> {
        Sample {
            position: self.position_m,
            velocity: self.velocity_m_s,
            acceleration: self.acceleration_m_s2,
        }
    }
}

/// The file form of a polynomial move (the crate has none): its constructor in `kind` and that
/// constructor's arguments.
#[derive(Clone, Copy, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
enum PolynomialFile {
    Cubic { x0_m: f64, v0_m_s: f64, x1_m: f64, v1_m_s: f64, duration_s: f64 },
    Quintic { start: StateFile, end: StateFile, duration_s: f64 },
    MinimumJerk { x0_m: f64, x1_m: f64, duration_s: f64 },
}

/// A polynomial move of prescribed duration, built by `Polynomial.cubic(x0_m, v0_m_s, x1_m,
/// v1_m_s, duration_s)` (positions and velocities at both ends), `Polynomial.quintic(start, end,
/// duration_s)` (states at both ends: dicts of `position_m`, `velocity_m_s`, `acceleration_m_s2`,
/// the rates zero when left out) or `Polynomial.minimum_jerk(x0_m, x1_m, duration_s)` (rest to
/// rest, `x0 + (x1 - x0)(10 s^3 - 15 s^4 + 6 s^5)` with `s = t / duration`); m, m/s, m/s², s.
/// Outside `[0, duration]` it continues with its end velocity and no acceleration.
///
/// Its dict names the constructor in `kind` and holds its arguments:
/// `{"kind": "cubic", "x0_m", "v0_m_s", "x1_m", "v1_m_s", "duration_s"}`,
/// `{"kind": "quintic", "start": {...}, "end": {...}, "duration_s"}` or
/// `{"kind": "minimum_jerk", "x0_m", "x1_m", "duration_s"}`; `Polynomial(dict)` rebuilds it.
#[pyclass(module = "stiction", name = "Polynomial", frozen)]
pub struct PyPolynomial {
    file: PolynomialFile,
    polynomial: Polynomial<f64>,
}

impl PyPolynomial {
    fn build(file: PolynomialFile) -> PyResult<Self> {
        let polynomial = match file {
            PolynomialFile::Cubic { x0_m, v0_m_s, x1_m, v1_m_s, duration_s } => {
                Polynomial::cubic(x0_m, v0_m_s, x1_m, v1_m_s, duration_s)
            }
            PolynomialFile::Quintic { start, end, duration_s } => {
                Polynomial::quintic(start.sample(), end.sample(), duration_s)
            }
            PolynomialFile::MinimumJerk { x0_m, x1_m, duration_s } => {
                Polynomial::minimum_jerk(x0_m, x1_m, duration_s)
            }
        };
        Ok(Self { file, polynomial: polynomial.map_err(from_config)? })
    }

    fn path_duration(&self) -> Option<f64> {
        self.polynomial.duration()
    }

    fn sample_at<'py>(
        &self,
        py: Python<'py>,
        t: &ArrayViewD<'_, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        sample_scalar(py, &self.polynomial, t)
    }
}

generator_methods!(PyPolynomial, PolynomialFile, file, "of `t`'s shape", {
    /// The cubic from `x0_m` (m) with velocity `v0_m_s` (m/s) to `x1_m` with `v1_m_s` in
    /// `duration_s` (s, positive); its acceleration jumps at the ends.
    #[staticmethod]
    fn cubic(x0_m: f64, v0_m_s: f64, x1_m: f64, v1_m_s: f64, duration_s: f64) -> PyResult<Self> {
        Self::build(PolynomialFile::Cubic { x0_m, v0_m_s, x1_m, v1_m_s, duration_s })
    }

    /// The quintic from the state `start` to the state `end` (dicts of `position_m`,
    /// `velocity_m_s`, `acceleration_m_s2`; the rates zero when left out) in `duration_s` (s,
    /// positive).
    #[staticmethod]
    fn quintic(
        start: &Bound<'_, PyAny>,
        end: &Bound<'_, PyAny>,
        duration_s: f64,
    ) -> PyResult<Self> {
        let (start, end) = (from_py(start)?, from_py(end)?);
        Self::build(PolynomialFile::Quintic { start, end, duration_s })
    }

    /// The minimum-jerk move from rest at `x0_m` (m) to rest at `x1_m` in `duration_s` (s,
    /// positive).
    #[staticmethod]
    fn minimum_jerk(x0_m: f64, x1_m: f64, duration_s: f64) -> PyResult<Self> {
        Self::build(PolynomialFile::MinimumJerk { x0_m, x1_m, duration_s })
    }
});
