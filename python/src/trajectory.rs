//! The reference generators (a sine, a circle, point-to-point profiles and polynomials, sequences
//! of moves and dwells, synchronised axes), built from their configurations and sampled over
//! numpy arrays of times. Every dict is the trajectories crate's file form of the configuration
//! (or of the sequence itself): this module only binds them.

use nalgebra::{SVector, Vector3};
use numpy::ndarray::{ArrayD, ArrayViewD, Axis};
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLikeDyn};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use stiction::controllers::{ConfigError, ErrorKind};
use stiction::trajectories::{
    Circle, CircleBuilder, Polynomial, PolynomialConfig, Profile, ProfileConfig, Sample, Sequence,
    Sine, SineBuilder, Synchronized, SynchronizedConfig, Trajectory,
};

use crate::convert::{from_args, from_py, to_py};
use crate::errors::{from_config, invalid};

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
    config: SineBuilder<f64>,
    path: Sine<f64>,
}

/// A circle in space with a smooth ramp-in, from its configuration: `centre_m` (x, y, z in m),
/// `radius_m` (m), `period_s` (s), `start_angle_rad` (rad), `ramp_time_s` (s), `plane_u` and
/// `plane_v` (the plane's unit axes), `clockwise`, `accept_velocity_step`.
#[pyclass(module = "stiction", name = "Circle", frozen)]
pub struct PyCircle {
    config: CircleBuilder<f64>,
    path: Circle<f64>,
}

/// The fastest move from rest at `start_m` to rest at `end_m` (m) within `limits`
/// (`velocity_m_s`, `acceleration_m_s2`, optional `jerk_m_s3`: trapezoidal, or an S-curve with
/// a jerk limit), or, given `duration_s` (s), that move slowed down to last exactly that long.
#[pyclass(module = "stiction", name = "Profile", frozen)]
pub struct PyProfile {
    config: ProfileConfig<f64>,
    path: Profile<f64>,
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
    config: PolynomialConfig<f64>,
    path: Polynomial<f64>,
}

/// The methods every generator class shares, from its `read`, `write`, `path_duration` and
/// `sample_at`: construction from its configuration, `to_dict`, pickling, `duration` and
/// `sample`; then the class's own methods, if any, in braces.
macro_rules! generator_methods {
    ($class:ident, $shape:literal) => {
        generator_methods!($class, $shape, {});
    };
    ($class:ident, $shape:literal, { $($extra:tt)* }) => {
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
                Self::read(config, kwargs)
            }

            /// The configuration as a dict, as in a configuration file.
            fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                self.write(py)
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

/// What [`generator_methods`] calls, for a class that holds its configuration in `config` (a
/// crate type with `build` and a file form) and the generator built from it in `path`, sampled
/// by `$sampler` (`sample_scalar` or `sample_vector`).
macro_rules! configured {
    ($class:ident, $config:ty, $sampler:ident) => {
        impl $class {
            fn of(config: $config) -> PyResult<Self> {
                Ok(Self { config, path: config.build().map_err(from_config)? })
            }

            fn read(
                config: Option<&Bound<'_, PyAny>>,
                kwargs: Option<&Bound<'_, PyDict>>,
            ) -> PyResult<Self> {
                Self::of(from_args(config, kwargs)?)
            }

            fn write<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                to_py(py, &self.config)
            }

            fn path_duration(&self) -> Option<f64> {
                self.path.duration()
            }

            fn sample_at<'py>(
                &self,
                py: Python<'py>,
                t: &ArrayViewD<'_, f64>,
            ) -> PyResult<Bound<'py, PyDict>> {
                $sampler(py, &self.path, t)
            }
        }
    };
}

configured!(PySine, SineBuilder<f64>, sample_scalar);
configured!(PyCircle, CircleBuilder<f64>, sample_vector);
configured!(PyProfile, ProfileConfig<f64>, sample_scalar);
configured!(PyPolynomial, PolynomialConfig<f64>, sample_scalar);

generator_methods!(PySine, "of `t`'s shape");
generator_methods!(PyCircle, "of `t`'s shape plus a last axis of 3 (x, y, z)");
generator_methods!(PyProfile, "of `t`'s shape");

generator_methods!(PyPolynomial, "of `t`'s shape", {
    /// The cubic from `x0_m` (m) with velocity `v0_m_s` (m/s) to `x1_m` with `v1_m_s` in
    /// `duration_s` (s, positive); its acceleration jumps at the ends.
    #[staticmethod]
    fn cubic(x0_m: f64, v0_m_s: f64, x1_m: f64, v1_m_s: f64, duration_s: f64) -> PyResult<Self> {
        let (x0, v0, x1, v1, duration) = (x0_m, v0_m_s, x1_m, v1_m_s, duration_s);
        Self::of(PolynomialConfig::Cubic { x0, v0, x1, v1, duration })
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
        // The states are read by the crate's form of the whole move.
        let dict = PyDict::new(start.py());
        dict.set_item("kind", "quintic")?;
        dict.set_item("start", start)?;
        dict.set_item("end", end)?;
        dict.set_item("duration_s", duration_s)?;
        Self::of(from_py(dict.as_any())?)
    }

    /// The minimum-jerk move from rest at `x0_m` (m) to rest at `x1_m` in `duration_s` (s,
    /// positive).
    #[staticmethod]
    fn minimum_jerk(x0_m: f64, x1_m: f64, duration_s: f64) -> PyResult<Self> {
        Self::of(PolynomialConfig::MinimumJerk { x0: x0_m, x1: x1_m, duration: duration_s })
    }
});

/// The value of `key` in the configuration as given (the dict, or the keywords), if any.
fn given<'py>(
    config: Option<&Bound<'py, PyAny>>,
    kwargs: Option<&Bound<'py, PyDict>>,
    key: &str,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    let table = config.or(kwargs.map(|k| k.as_any()));
    match table.and_then(|t| t.cast::<PyDict>().ok()) {
        Some(dict) => dict.get_item(key),
        None => Ok(None),
    }
}

/// The length of `value` if it is a list or a tuple (what a configuration reads as a list).
fn list_len(value: &Bound<'_, PyAny>) -> Option<usize> {
    let list = value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>();
    list.then(|| value.len().ok()).flatten()
}

/// The most segments a `Sequence` holds (the Rust sequence stores them inline).
const SEQUENCE_CAPACITY: usize = 64;

/// The Rust sequence of scalar or of spatial points (boxed: the segments are inline).
enum SequencePath {
    Scalar(Box<Sequence<f64, SEQUENCE_CAPACITY>>),
    Space(Box<Sequence<Vector3<f64>, SEQUENCE_CAPACITY>>),
}

/// Moves and dwells one after another from `start_m` (a number in m for one axis, or a list of
/// three, x, y, z in m, for a point in space: every target then has the same form), at most 64
/// `segments`, each a dict:
///
/// - a move along a straight line from rest to rest: `{"move_to_m": target, "shape": shape}` with
///   `shape` one of `{"cubic_s": T}` (the cubic `3 s^2 - 2 s^3` in `T` s),
///   `{"minimum_jerk_s": T}` (the minimum-jerk quintic in `T` s) or `{"limits": limits}` (the
///   fastest profile within `velocity_m_s`, `acceleration_m_s2` and optional `jerk_m_s3` along
///   the line);
/// - a rest: `{"dwell_s": T}` (s, not negative).
///
/// Before `t = 0` it rests at the start, after the last segment at the last target. An invalid
/// value raises `ConfigError` naming the segment, e.g. `segments[2].duration`; more than 64
/// segments a `ConfigError` naming `segments`; a target of another form than the start a
/// `TypeError`.
#[pyclass(module = "stiction", name = "Sequence", frozen)]
pub struct PySequence {
    path: SequencePath,
}

impl PySequence {
    /// The sequence of points of the start's form: in space if `start_m` is a list.
    fn read(
        config: Option<&Bound<'_, PyAny>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let in_space = given(config, kwargs, "start_m")?.is_some_and(|s| list_len(&s).is_some());
        let path = if in_space {
            SequencePath::Space(from_args(config, kwargs)?)
        } else {
            SequencePath::Scalar(from_args(config, kwargs)?)
        };
        Ok(Self { path })
    }

    fn write<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        match &self.path {
            SequencePath::Scalar(s) => to_py(py, s.as_ref()),
            SequencePath::Space(s) => to_py(py, s.as_ref()),
        }
    }

    fn path_duration(&self) -> Option<f64> {
        match &self.path {
            SequencePath::Scalar(s) => s.duration(),
            SequencePath::Space(s) => s.duration(),
        }
    }

    fn sample_at<'py>(
        &self,
        py: Python<'py>,
        t: &ArrayViewD<'_, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        match &self.path {
            SequencePath::Scalar(s) => sample_scalar(py, s.as_ref(), t),
            SequencePath::Space(s) => sample_vector(py, s.as_ref(), t),
        }
    }
}

generator_methods!(
    PySequence,
    "of `t`'s shape, plus a last axis of 3 (x, y, z) for points in space"
);

/// The most axes a `Synchronized` moves.
const MAX_AXES: usize = 6;

/// The Rust move of one to six axes, with its configuration, and the dispatch for each.
macro_rules! synchronized_axes {
    ($($variant:ident => $n:literal),*) => {
        /// The Rust synchronised move of its number of axes, and what it was built from.
        enum SynchronizedPath {
            $($variant(SynchronizedConfig<f64, $n>, Synchronized<f64, $n>)),*
        }

        impl SynchronizedPath {
            /// The move of `axes` axes read from the configuration.
            fn read(
                axes: usize,
                config: Option<&Bound<'_, PyAny>>,
                kwargs: Option<&Bound<'_, PyDict>>,
            ) -> PyResult<Self> {
                match axes {
                    $($n => {
                        let config: SynchronizedConfig<f64, $n> = from_args(config, kwargs)?;
                        Ok(Self::$variant(config, config.build().map_err(from_config)?))
                    })*
                    _ => Err(invalid("start", format!("must have 1 to {MAX_AXES} axes, not {axes}"))),
                }
            }

            fn write<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                match self {
                    $(Self::$variant(config, _) => to_py(py, config)),*
                }
            }

            fn axes(&self) -> usize {
                match self {
                    $(Self::$variant(..) => $n),*
                }
            }

            fn duration(&self) -> Option<f64> {
                match self {
                    $(Self::$variant(_, p) => p.duration()),*
                }
            }

            fn sample<'py>(
                &self,
                py: Python<'py>,
                t: &ArrayViewD<'_, f64>,
            ) -> PyResult<Bound<'py, PyDict>> {
                match self {
                    $(Self::$variant(_, p) => sample_vector(py, p, t)),*
                }
            }
        }
    };
}

synchronized_axes!(One => 1, Two => 2, Three => 3, Four => 4, Five => 5, Six => 6);

/// One to six axes moved together from rest at `start_m` to rest at `end_m` (lists of N
/// positions, m), axis by axis within `limits` (one dict of `velocity_m_s`, `acceleration_m_s2`,
/// optional `jerk_m_s3` for every axis, or a list of N of them, one per axis): the slowest axis
/// moves time-optimally and the others are slowed down uniformly in time to arrive with it, or
/// all are stretched to `duration_s` (s) if given.
///
/// An invalid value raises `ConfigError` naming it: `start`, `end` or `limits` for a wrong
/// number of axes (none, more than six, or lengths that differ), an axis's entry as in
/// `end[1]` or `limits[1].velocity` (`limits.velocity` for the one dict), `duration` for a
/// duration shorter than the limits allow.
#[pyclass(module = "stiction", name = "Synchronized", frozen)]
pub struct PySynchronized {
    path: SynchronizedPath,
}

impl PySynchronized {
    /// The move of as many axes as `start_m` has (one if it is no list, for the crate to refuse).
    fn read(
        config: Option<&Bound<'_, PyAny>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let axes = given(config, kwargs, "start_m")?.and_then(|s| list_len(&s)).unwrap_or(1);
        Ok(Self { path: SynchronizedPath::read(axes, config, kwargs)? })
    }

    fn write<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.path.write(py)
    }

    fn path_duration(&self) -> Option<f64> {
        self.path.duration()
    }

    fn sample_at<'py>(
        &self,
        py: Python<'py>,
        t: &ArrayViewD<'_, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.path.sample(py, t)
    }
}

generator_methods!(PySynchronized, "of `t`'s shape plus a last axis of N, one per axis", {
    /// The number of axes N.
    #[getter]
    fn axes(&self) -> usize {
        self.path.axes()
    }
});
