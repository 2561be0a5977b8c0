//! The reference generators (a sine, a circle, point-to-point profiles and polynomials, sequences
//! of moves and dwells, synchronised axes), built from their configurations and sampled over
//! numpy arrays of times.

use std::fmt;

use nalgebra::{SVector, Vector3};
use numpy::ndarray::{ArrayD, ArrayViewD, Axis};
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLikeDyn};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use serde::de::value::{MapAccessDeserializer, SeqAccessDeserializer};
use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use stiction::controllers::{ConfigError, ErrorKind};
use stiction::trajectories::{
    Circle, CircleBuilder, MotionLimits, Polynomial, Profile, Sample, Sequence, Shape, Sine,
    SineBuilder, Synchronized, Trajectory,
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

/// `path_duration` and `sample_at` (what [`generator_methods`] calls) for a class that holds
/// one generator in `$field`, sampled by `$sampler` (`sample_scalar` or `sample_vector`).
macro_rules! sampled_by {
    ($class:ident, $field:ident, $sampler:ident) => {
        impl $class {
            fn path_duration(&self) -> Option<f64> {
                self.$field.duration()
            }

            fn sample_at<'py>(
                &self,
                py: Python<'py>,
                t: &ArrayViewD<'_, f64>,
            ) -> PyResult<Bound<'py, PyDict>> {
                $sampler(py, &self.$field, t)
            }
        }
    };
}

sampled_by!(PySine, sine, sample_scalar);
sampled_by!(PyCircle, circle, sample_vector);
sampled_by!(PyProfile, profile, sample_scalar);
sampled_by!(PyPolynomial, polynomial, sample_scalar);

impl PySine {
    fn build(builder: SineBuilder<f64>) -> PyResult<Self> {
        let sine = builder.build().map_err(from_config)?;
        Ok(Self { builder, sine })
    }
}

impl PyCircle {
    fn build(builder: CircleBuilder<f64>) -> PyResult<Self> {
        let circle = builder.build().map_err(from_config)?;
        Ok(Self { builder, circle })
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

/// Motion limits as in a file (`velocity_m_s`, `acceleration_m_s2`, optional `jerk_m_s3`), read
/// without their check so that the generator's own check names the list entry at fault.
#[derive(Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct LimitsFile {
    velocity_m_s: f64,
    acceleration_m_s2: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    jerk_m_s3: Option<f64>,
}

impl LimitsFile {
    fn limits(self) -> MotionLimits<f64> {
        MotionLimits {
            velocity: self.velocity_m_s,
            acceleration: self.acceleration_m_s2,
            jerk: self.jerk_m_s3,
        }
    }
}

/// A point of a sequence in a file: a number (m) for one axis, or three (x, y, z in m) for a
/// point in space.
#[derive(Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
enum Point {
    Scalar(f64),
    Space([f64; 3]),
}

impl<'de> Deserialize<'de> for Point {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct PointVisitor;

        impl<'de> Visitor<'de> for PointVisitor {
            type Value = Point;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number or a list of 3 numbers")
            }

            fn visit_f64<E: de::Error>(self, x: f64) -> Result<Point, E> {
                Ok(Point::Scalar(x))
            }

            fn visit_i64<E: de::Error>(self, x: i64) -> Result<Point, E> {
                Ok(Point::Scalar(x as f64))
            }

            fn visit_u64<E: de::Error>(self, x: u64) -> Result<Point, E> {
                Ok(Point::Scalar(x as f64))
            }

            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Point, A::Error> {
                <[f64; 3]>::deserialize(SeqAccessDeserializer::new(seq)).map(Point::Space)
            }
        }

        deserializer.deserialize_any(PointVisitor)
    }
}

/// How a sequence's move travels, in a file: exactly one of `cubic_s` (the rest-to-rest cubic in
/// that many seconds), `minimum_jerk_s` (the minimum-jerk quintic) or `limits` (the time-optimal
/// profile within them, along the line).
#[derive(Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ShapeFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    cubic_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    minimum_jerk_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    limits: Option<LimitsFile>,
}

/// A segment of a sequence in a file: a move, `move_to_m` with a `shape`, or a rest, `dwell_s`.
#[derive(Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    move_to_m: Option<Point>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    shape: Option<ShapeFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    dwell_s: Option<f64>,
}

/// The file form of a sequence (the crate has none): its start and its segments in order.
#[derive(Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SequenceFile {
    start_m: Point,
    #[serde(default)]
    segments: Vec<SegmentFile>,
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
/// segments a `ConfigError` naming `segments`.
#[pyclass(module = "stiction", name = "Sequence", frozen)]
pub struct PySequence {
    file: SequenceFile,
    path: SequencePath,
}

/// A Rust error about segment `i`, named `segments[i].parameter` (the target for an overflow the
/// crate reports on its internal unit move).
fn segment_error(i: usize, error: ConfigError) -> PyErr {
    let parameter = match error.parameter {
        "end" | "x1" | "end.position" => "target",
        other => other,
    };
    invalid(&format!("segments[{i}].{parameter}"), error.kind)
}

/// The Rust shape of segment `i`'s `shape`.
fn shape(i: usize, shape: Option<ShapeFile>) -> PyResult<Shape<f64>> {
    let one_of = || {
        PyTypeError::new_err(format!(
            "segments[{i}].shape: give exactly one of `cubic_s`, `minimum_jerk_s`, `limits`"
        ))
    };
    let Some(shape) = shape else {
        return Err(PyTypeError::new_err(format!("segments[{i}]: a move needs a `shape`")));
    };
    match (shape.cubic_s, shape.minimum_jerk_s, shape.limits) {
        (Some(duration), None, None) => Ok(Shape::Cubic { duration }),
        (None, Some(duration), None) => Ok(Shape::MinimumJerk { duration }),
        (None, None, Some(limits)) => Ok(Shape::Limited(limits.limits())),
        _ => Err(one_of()),
    }
}

/// The sequence of `file` over points `P`, each read from a file's point by `point`.
fn build_sequence<P: stiction::trajectories::Value<Scalar = f64>>(
    file: &SequenceFile,
    start: P,
    point: impl Fn(Point) -> Option<P>,
) -> PyResult<Sequence<P, SEQUENCE_CAPACITY>> {
    if file.segments.len() > SEQUENCE_CAPACITY {
        let kind = ErrorKind::CapacityExceeded { capacity: SEQUENCE_CAPACITY };
        return Err(from_config(ConfigError::new("segments", kind)));
    }
    let mut sequence = Sequence::new(start).map_err(from_config)?;
    for (i, segment) in file.segments.iter().enumerate() {
        sequence = match (segment.move_to_m, segment.dwell_s) {
            (Some(target), None) => {
                let target = point(target).ok_or_else(|| {
                    invalid(
                        &format!("segments[{i}].target"),
                        "must have the form of `start` (a number, or 3 of them)",
                    )
                })?;
                let shape = shape(i, segment.shape)?;
                sequence.move_to(target, shape).map_err(|e| segment_error(i, e))?
            }
            (None, Some(duration)) if segment.shape.is_none() => {
                sequence.dwell(duration).map_err(|e| segment_error(i, e))?
            }
            _ => {
                return Err(PyTypeError::new_err(format!(
                    "segments[{i}]: give `move_to_m` with a `shape`, or `dwell_s` alone"
                )));
            }
        };
    }
    Ok(sequence)
}

impl PySequence {
    fn build(file: SequenceFile) -> PyResult<Self> {
        let path = match file.start_m {
            Point::Scalar(start) => {
                let point = |p| match p {
                    Point::Scalar(x) => Some(x),
                    Point::Space(_) => None,
                };
                SequencePath::Scalar(Box::new(build_sequence(&file, start, point)?))
            }
            Point::Space(start) => {
                let point = |p| match p {
                    Point::Space(x) => Some(Vector3::from(x)),
                    Point::Scalar(_) => None,
                };
                let start = Vector3::from(start);
                SequencePath::Space(Box::new(build_sequence(&file, start, point)?))
            }
        };
        Ok(Self { file, path })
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
    SequenceFile,
    file,
    "of `t`'s shape, plus a last axis of 3 (x, y, z) for points in space"
);

/// The limits of a synchronised move in a file: one dict for every axis, or a list of one per
/// axis.
#[derive(Clone, Serialize)]
#[serde(untagged)]
enum AxisLimits {
    All(LimitsFile),
    PerAxis(Vec<LimitsFile>),
}

impl<'de> Deserialize<'de> for AxisLimits {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct LimitsVisitor;

        impl<'de> Visitor<'de> for LimitsVisitor {
            type Value = AxisLimits;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a dict of limits or a list of them, one per axis")
            }

            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<AxisLimits, A::Error> {
                LimitsFile::deserialize(MapAccessDeserializer::new(map)).map(AxisLimits::All)
            }

            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<AxisLimits, A::Error> {
                Vec::deserialize(SeqAccessDeserializer::new(seq)).map(AxisLimits::PerAxis)
            }
        }

        deserializer.deserialize_any(LimitsVisitor)
    }
}

/// The file form of a synchronised move (the crate has none).
#[derive(Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SynchronizedFile {
    start_m: Vec<f64>,
    end_m: Vec<f64>,
    limits: AxisLimits,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    duration_s: Option<f64>,
}

/// The most axes a `Synchronized` moves.
const MAX_AXES: usize = 6;

/// The Rust move of one to six axes, and its construction and dispatch for each.
macro_rules! synchronized_axes {
    ($($variant:ident => $n:literal),*) => {
        /// The Rust synchronised move of its number of axes.
        enum SynchronizedPath {
            $($variant(Synchronized<f64, $n>)),*
        }

        impl SynchronizedPath {
            /// The move of `file`, with `limits` one per axis (lengths already checked).
            fn build(file: &SynchronizedFile, limits: &[MotionLimits<f64>]) -> PyResult<Self> {
                let mismatch = || invalid("end", "must have as many axes as `start`");
                match file.start_m.len() {
                    $($n => {
                        let start: [f64; $n] = file.start_m.as_slice().try_into().map_err(|_| mismatch())?;
                        let end: [f64; $n] = file.end_m.as_slice().try_into().map_err(|_| mismatch())?;
                        let limits: [MotionLimits<f64>; $n] = limits.try_into().map_err(|_| invalid("limits", "must have as many entries as `start` has axes"))?;
                        let (start, end) = (SVector::from(start), SVector::from(end));
                        let path = match file.duration_s {
                            None => Synchronized::new(start, end, limits),
                            Some(d) => Synchronized::with_duration(start, end, limits, d),
                        };
                        Ok(Self::$variant(path.map_err(from_config)?))
                    })*
                    _ => Err(invalid("start", format!("must have 1 to {MAX_AXES} axes"))),
                }
            }

            fn duration(&self) -> Option<f64> {
                match self {
                    $(Self::$variant(p) => p.duration()),*
                }
            }

            fn sample<'py>(
                &self,
                py: Python<'py>,
                t: &ArrayViewD<'_, f64>,
            ) -> PyResult<Bound<'py, PyDict>> {
                match self {
                    $(Self::$variant(p) => sample_vector(py, p, t)),*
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
    file: SynchronizedFile,
    path: SynchronizedPath,
}

impl PySynchronized {
    fn build(file: SynchronizedFile) -> PyResult<Self> {
        let n = file.start_m.len();
        if n == 0 || n > MAX_AXES {
            return Err(invalid("start", format!("must have 1 to {MAX_AXES} axes, not {n}")));
        }
        if file.end_m.len() != n {
            return Err(invalid("end", format!("must have the {n} axes of `start`")));
        }
        let limits: Vec<MotionLimits<f64>> = match &file.limits {
            AxisLimits::All(limits) => vec![limits.limits(); n],
            AxisLimits::PerAxis(limits) if limits.len() == n => {
                limits.iter().map(|l| l.limits()).collect()
            }
            AxisLimits::PerAxis(_) => {
                return Err(invalid("limits", format!("must hold one entry per axis ({n})")));
            }
        };
        // Each axis alone first, so that an error names the axis.
        for (i, (&l, (&start, &end))) in
            limits.iter().zip(file.start_m.iter().zip(&file.end_m)).enumerate()
        {
            Profile::new(start, end, l).map_err(|e| {
                let name = match (e.parameter, &file.limits) {
                    ("start" | "end", _) => format!("{}[{i}]", e.parameter),
                    (p, AxisLimits::All(_)) => format!("limits.{p}"),
                    (p, AxisLimits::PerAxis(_)) => format!("limits[{i}].{p}"),
                };
                invalid(&name, e.kind)
            })?;
        }
        let path = SynchronizedPath::build(&file, &limits)?;
        Ok(Self { file, path })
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

generator_methods!(
    PySynchronized,
    SynchronizedFile,
    file,
    "of `t`'s shape plus a last axis of N, one per axis",
    {
        /// The number of axes N.
        #[getter]
        fn axes(&self) -> usize {
            self.file.start_m.len()
        }
    }
);
