//! Point-to-point moves and dwells, one after another.

use crate::error::finite;
use crate::scalar::{lit, one, zero};
use crate::{ConfigError, ErrorKind};
use crate::{MotionLimits, Polynomial, Profile, Reversals, Sample, Scalar, Trajectory, Value};
use stiction_core::sign;
use stiction_core::validate::largest;
use stiction_core::validate::{derived, non_negative};

/// How a [`Sequence`] move travels its straight line from rest to rest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape<T> {
    /// The rest-to-rest cubic `3 s^2 - 2 s^3` in `duration` (s, positive): the acceleration
    /// jumps at both ends.
    Cubic {
        /// The duration of the move (s).
        duration: T,
    },
    /// The minimum-jerk quintic `10 s^3 - 15 s^4 + 6 s^5` in `duration` (s, positive): smooth
    /// acceleration.
    MinimumJerk {
        /// The duration of the move (s).
        duration: T,
    },
    /// The time-optimal [`Profile`] within these limits on the path: speed, magnitude of the
    /// acceleration and of the jerk along the line (m/s, m/s², m/s³; for a scalar, the axis).
    Limited(MotionLimits<T>),
}

/// The motion of one segment along its line, as the path parameter `s` from 0 to 1.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Motion<T> {
    Dwell(T),
    Polynomial(Polynomial<T>),
    /// A profile over the physical length of the line (so that the limits are those given),
    /// divided by that length when sampled.
    Profile(Profile<T>),
}

impl<T: Scalar> Motion<T> {
    fn duration(&self) -> T {
        match self {
            Self::Dwell(duration) => *duration,
            Self::Polynomial(p) => p.duration().unwrap_or_else(T::zero),
            Self::Profile(p) => p.duration().unwrap_or_else(T::zero),
        }
    }

    fn sample(&self, t: T) -> Sample<T> {
        match self {
            Self::Dwell(_) => Sample::rest(T::zero()),
            Self::Polynomial(p) => p.sample(t),
            Self::Profile(p) => {
                let s = p.sample(t);
                let length = p.end();
                if length > T::zero() {
                    Sample {
                        position: s.position / length,
                        velocity: s.velocity / length,
                        acceleration: s.acceleration / length,
                    }
                } else {
                    Sample::rest(T::zero())
                }
            }
        }
    }
}

/// A segment as it was asked for: what it was built from, and what a file writes back.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Step<P: Value> {
    /// [`Sequence::move_to`] the target with the shape.
    Move(P, Shape<P::Scalar>),
    /// [`Sequence::dwell`] for the duration (s).
    Dwell(P::Scalar),
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Segment<P: Value> {
    /// Start time (s).
    start: P::Scalar,
    from: P,
    /// `to - from`.
    delta: P,
    motion: Motion<P::Scalar>,
    step: Step<P>,
}

/// Moves along straight lines and dwells, joined end to start: at most `N` segments, stored
/// inline (no allocation, so it can live in a real-time task).
///
/// Each move starts where the previous segment ended and goes from rest to rest, so position and
/// velocity are continuous at every join (the acceleration too with
/// [`Shape::MinimumJerk`] and jerk-limited [`Shape::Limited`]). The point can be a scalar axis, a
/// Cartesian point or a pose as a 6-vector. Before `t = 0` the point rests at the start, after the
/// last segment at the last target.
///
/// The total duration is finite: a segment that would end beyond the largest finite time is
/// refused ([`ErrorKind::Overflow`] naming its `duration`, or for a [`Shape::Limited`] move its
/// `target`).
///
/// In files (feature `serde`): `start_m` (a number for a scalar, a list for a vector) and
/// `segments` (left out for none), each a move `{move_to_m = target, shape = shape}` with
/// `shape` one of `{cubic_s = T}`, `{minimum_jerk_s = T}` or `{limits = limits}` (a table of
/// [`MotionLimits`]), or a rest `{dwell_s = T}`. A sequence writes the segments it was given
/// (it keeps each target and shape) and reads them through [`move_to`](Self::move_to) and
/// [`dwell`](Self::dwell), so an error names the segment: `segments[2].duration`.
///
/// ```
/// use stiction_trajectories::{Sequence, Shape, Trajectory};
/// // Out 2 mm, rest 0.2 s, back: a scalar axis, up to 4 segments.
/// let seq: Sequence<f64, 4> = Sequence::new(0.0)?
///     .move_to(2e-3, Shape::MinimumJerk { duration: 0.5 })?
///     .dwell(0.2)?
///     .move_to(0.0, Shape::MinimumJerk { duration: 0.5 })?;
/// assert_eq!(seq.duration(), Some(1.2));
/// assert_eq!(seq.sample(0.6).position, 2e-3);
/// # #[cfg(feature = "serde")] {
/// // The same in a file.
/// let file = "start_m = 0.0\nsegments = [\
///             { move_to_m = 2e-3, shape = { minimum_jerk_s = 0.5 } }, { dwell_s = 0.2 },\
///             { move_to_m = 0.0, shape = { minimum_jerk_s = 0.5 } }]\n";
/// assert_eq!(toml::from_str::<Sequence<f64, 4>>(file).unwrap(), seq);
/// let bad = toml::from_str::<Sequence<f64, 4>>(&file.replace("0.2", "-0.2"));
/// assert!(bad.unwrap_err().to_string().contains("invalid `segments[1].duration`"));
/// # }
/// # Ok::<(), stiction_trajectories::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sequence<P: Value, const N: usize> {
    start: P,
    segments: [Segment<P>; N],
    len: usize,
}

impl<P: Value, const N: usize> Sequence<P, N> {
    /// An empty sequence resting at `start`.
    ///
    /// # Errors
    ///
    /// A non-finite start.
    pub fn new(start: P) -> Result<Self, ConfigError> {
        let start = finite("start", start)?;
        let idle = Segment {
            start: zero::<P::Scalar>(),
            from: start,
            delta: P::zeros(),
            motion: Motion::Dwell(zero::<P::Scalar>()),
            step: Step::Dwell(zero::<P::Scalar>()),
        };
        Ok(Self { start, segments: [idle; N], len: 0 })
    }

    /// Append a move from the current end to `target` with `shape`.
    ///
    /// # Errors
    ///
    /// A non-finite target, an invalid shape (duration or limit not positive and finite), or no
    /// room left; and [`ErrorKind::Overflow`] when the move could not be sampled finitely or
    /// would end beyond the largest finite time, naming the parameter of larger magnitude among
    /// those that set it (`target` for the displacement, `duration` or a limit).
    pub fn move_to(self, target: P, shape: Shape<P::Scalar>) -> Result<Self, ConfigError> {
        let target = finite("target", target)?;
        let from = self.end();
        let delta = target - from;
        let (zero, one) = (zero::<P::Scalar>(), one::<P::Scalar>());
        // The unit move's end is the target's doing.
        let unit = |e: ConfigError| if e.parameter == "x1" { e.renamed("target") } else { e };
        let (motion, sets_duration) = match shape {
            Shape::Cubic { duration } => {
                let cubic = Polynomial::cubic(zero, zero, one, zero, duration).map_err(unit)?;
                (scaled(delta, cubic)?, "duration")
            }
            Shape::MinimumJerk { duration } => {
                let quintic = Polynomial::minimum_jerk(zero, one, duration).map_err(unit)?;
                (scaled(delta, quintic)?, "duration")
            }
            Shape::Limited(limits) => (limited(delta.euclidean_norm(), limits)?, "target"),
        };
        self.push(from, delta, motion, sets_duration, Step::Move(target, shape))
    }

    /// Append a rest of `duration` (s, not negative) at the current end.
    ///
    /// # Errors
    ///
    /// A negative or non-finite duration, or no room left.
    pub fn dwell(self, duration: P::Scalar) -> Result<Self, ConfigError> {
        let duration = non_negative("duration", duration)?;
        let from = self.end();
        self.push(from, P::zeros(), Motion::Dwell(duration), "duration", Step::Dwell(duration))
    }

    /// Appends the segment made by `step`, if there is room and it ends at a finite time (else
    /// an overflow of `sets_duration`, the parameter that sets its duration).
    fn push(
        mut self,
        from: P,
        delta: P,
        motion: Motion<P::Scalar>,
        sets_duration: &'static str,
        step: Step<P>,
    ) -> Result<Self, ConfigError> {
        let start = self.total_duration();
        let Some(slot) = self.segments.get_mut(self.len) else {
            return Err(ConfigError::new("segments", ErrorKind::CapacityExceeded { capacity: N }));
        };
        derived(sets_duration, start, start + motion.duration())?;
        *slot = Segment { start, from, delta, motion, step };
        self.len += 1;
        Ok(self)
    }

    /// The position at the end of the last segment (the start if there is none).
    #[must_use]
    pub fn end(&self) -> P {
        self.segments().last().map_or(self.start, |s| s.from + s.delta)
    }

    /// The number of segments (moves and dwells).
    #[must_use]
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there is no segment yet.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The start time (s) of every segment, in order.
    pub fn segment_starts(&self) -> impl Iterator<Item = P::Scalar> {
        self.segments().iter().map(|s| s.start)
    }

    fn segments(&self) -> &[Segment<P>] {
        &self.segments[..self.len]
    }

    fn total_duration(&self) -> P::Scalar {
        self.segments().last().map_or(zero::<P::Scalar>(), |s| s.start + s.motion.duration())
    }
}

impl<P: Value, const N: usize> Trajectory for Sequence<P, N> {
    type Scalar = P::Scalar;
    type Point = P;

    fn sample(&self, t: P::Scalar) -> Sample<P> {
        // The last segment that has started; zero-length ones give way to their successor.
        let started = self.segments().partition_point(|s| s.start <= t);
        match started.checked_sub(1).map(|i| &self.segments[i]) {
            None => Sample::rest(self.start),
            Some(segment) => {
                let s = segment.motion.sample(t - segment.start);
                Sample::along(segment.from, segment.delta, s)
            }
        }
    }

    fn duration(&self) -> Option<P::Scalar> {
        Some(self.total_duration())
    }
}

impl<P: Value, const N: usize> Reversals for Sequence<P, N> {
    /// The start of every move whose direction along `component` is opposite to that of the
    /// last move that changed it (the velocity rests at zero in between).
    fn reversals(
        &self,
        component: usize,
        t0: P::Scalar,
        t1: P::Scalar,
    ) -> impl Iterator<Item = P::Scalar> {
        let mut last = zero::<P::Scalar>();
        self.segments()
            .iter()
            .filter(|s| s.motion.duration() > zero::<P::Scalar>())
            .filter_map(move |s| {
                let direction = sign(s.delta.component(component));
                let reversed = direction != zero::<P::Scalar>() && last == -direction;
                if direction != zero::<P::Scalar>() {
                    last = direction;
                }
                reversed.then_some(s.start)
            })
            .filter(move |&t| t >= t0 && t <= t1)
    }
}

/// The unit move `unit` (0 to 1) as the motion over `delta`, if the scaled samples are finite:
/// the unit rest-to-rest cubic and quintic stay below 2 / T in velocity and 6 / T^2 in
/// acceleration, so `|delta| (1 + 2 / T + 6 / T^2)` bounds every sample's magnitude.
fn scaled<P: Value>(
    delta: P,
    unit: Polynomial<P::Scalar>,
) -> Result<Motion<P::Scalar>, ConfigError> {
    let one = one::<P::Scalar>();
    let t = unit.duration().unwrap_or(one);
    let rates = one + lit::<P::Scalar>(2.0) / t + lit::<P::Scalar>(6.0) / (t * t);
    let length = delta.euclidean_norm();
    derived(largest([("target", length), ("duration", rates)]), length, length * rates)?;
    Ok(Motion::Polynomial(unit))
}

/// The fastest profile over `length` (m) within `limits`, if its samples divided by the length
/// are finite: a length so short that the peak velocity or acceleration over it overflows is
/// refused (naming the extreme one of `target` and the limit). The profile's own errors about
/// its `end` are about the `target`.
fn limited<T: Scalar>(length: T, limits: MotionLimits<T>) -> Result<Motion<T>, ConfigError> {
    let profile = Profile::new(T::zero(), length, limits)
        .map_err(|e| if e.parameter == "end" { e.renamed("target") } else { e })?;
    if length > T::zero() {
        let per_length = length.recip();
        for (name, rate) in
            [("velocity", profile.peak_velocity()), ("acceleration", profile.peak_acceleration())]
        {
            derived(largest([("target", per_length), (name, rate)]), length, rate / length)?;
        }
    }
    Ok(Motion::Profile(profile))
}

/// The file form of [`Sequence`] (feature `serde`): `start_m` and the list `segments`, each a
/// move `{move_to_m, shape}` with `shape` one of `{cubic_s}`, `{minimum_jerk_s}` or `{limits}`,
/// or a rest `{dwell_s}`.
///
/// Read without `alloc`: the segments go into an inline list of `N` until the start is known
/// (a table's keys come in any order), then the sequence is built from them in order.
#[cfg(feature = "serde")]
mod file {
    use core::fmt;
    use core::marker::PhantomData;

    use serde::de::{self, DeserializeSeed, Error as _, MapAccess, SeqAccess, Unexpected, Visitor};
    use serde::ser::SerializeStruct;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use super::{Segment, Sequence, Shape, Step};
    use crate::error::finite;
    use crate::files::At;
    use crate::profile::UncheckedLimits;
    use crate::{ConfigError, ErrorKind, Scalar, Value};

    /// How a move travels, in a file: a table of one key (an externally tagged enum).
    #[derive(Serialize, Deserialize)]
    #[serde(bound(
        serialize = "T: Scalar + Serialize",
        deserialize = "T: Scalar + Deserialize<'de>"
    ))]
    enum ShapeFile<T> {
        #[serde(rename = "cubic_s")]
        Cubic(T),
        #[serde(rename = "minimum_jerk_s")]
        MinimumJerk(T),
        /// Read unchecked: the move checks them, naming the segment.
        #[serde(rename = "limits")]
        Limited(UncheckedLimits<T>),
    }

    /// A segment in a file: `move_to_m` with a `shape`, or `dwell_s` alone.
    #[derive(Serialize, Deserialize)]
    #[serde(
        deny_unknown_fields,
        bound(
            serialize = "P: Value + Serialize, P::Scalar: Serialize",
            deserialize = "P: Value + Deserialize<'de>, P::Scalar: Deserialize<'de>"
        )
    )]
    struct SegmentFile<P: Value> {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        move_to_m: Option<P>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        shape: Option<ShapeFile<P::Scalar>>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        dwell_s: Option<P::Scalar>,
    }

    const SEGMENT: &str = "a move (`move_to_m` with a `shape`) or a rest (`dwell_s` alone)";

    impl<P: Value> SegmentFile<P> {
        fn of(step: Step<P>) -> Self {
            let none = Self { move_to_m: None, shape: None, dwell_s: None };
            match step {
                Step::Move(target, shape) => {
                    let shape = match shape {
                        Shape::Cubic { duration } => ShapeFile::Cubic(duration),
                        Shape::MinimumJerk { duration } => ShapeFile::MinimumJerk(duration),
                        Shape::Limited(limits) => ShapeFile::Limited(UncheckedLimits(limits)),
                    };
                    Self { move_to_m: Some(target), shape: Some(shape), ..none }
                }
                Step::Dwell(duration) => Self { dwell_s: Some(duration), ..none },
            }
        }

        fn step<E: de::Error>(self) -> Result<Step<P>, E> {
            match (self.move_to_m, self.shape, self.dwell_s) {
                (Some(target), Some(shape), None) => Ok(Step::Move(
                    target,
                    match shape {
                        ShapeFile::Cubic(duration) => Shape::Cubic { duration },
                        ShapeFile::MinimumJerk(duration) => Shape::MinimumJerk { duration },
                        ShapeFile::Limited(limits) => Shape::Limited(limits.0),
                    },
                )),
                (None, None, Some(duration)) => Ok(Step::Dwell(duration)),
                _ => Err(E::invalid_type(Unexpected::Map, &SEGMENT)),
            }
        }
    }

    /// The segments, written as their steps.
    struct Segments<'a, P: Value>(&'a [Segment<P>]);

    impl<P: Value + Serialize> Serialize for Segments<'_, P>
    where
        P::Scalar: Serialize,
    {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            serializer.collect_seq(self.0.iter().map(|s| SegmentFile::of(s.step)))
        }
    }

    impl<P: Value + Serialize, const N: usize> Serialize for Sequence<P, N>
    where
        P::Scalar: Serialize,
    {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            let mut file = serializer.serialize_struct("Sequence", 2)?;
            file.serialize_field("start_m", &self.start)?;
            file.serialize_field("segments", &Segments(self.segments()))?;
            file.end()
        }
    }

    impl<P: Value, const N: usize> Sequence<P, N> {
        /// The sequence from `start` through `steps`; an error about a segment names it.
        fn of_steps(start: P, steps: &[Step<P>]) -> Result<Self, SequenceError> {
            let mut sequence = Self::new(start).map_err(SequenceError::Whole)?;
            for (i, &step) in steps.iter().enumerate() {
                let next = match step {
                    Step::Move(target, shape) => sequence.move_to(target, shape),
                    Step::Dwell(duration) => sequence.dwell(duration),
                };
                sequence = next.map_err(|e| SequenceError::Segment(i, e))?;
            }
            Ok(sequence)
        }
    }

    /// An error of the sequence's start or its length, or of segment `i`.
    enum SequenceError {
        Whole(ConfigError),
        Segment(usize, ConfigError),
    }

    impl fmt::Display for SequenceError {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            match *self {
                Self::Whole(error) => error.fmt(f),
                Self::Segment(i, error) => {
                    let field = Some(error.parameter);
                    At { name: "segments", index: Some(i), field, reason: error.kind }.fmt(f)
                }
            }
        }
    }

    const FIELDS: &[&str] = &["start_m", "segments"];

    /// A key of a sequence's table.
    enum Key {
        Start,
        Segments,
    }

    impl<'de> Deserialize<'de> for Key {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            struct KeyVisitor;

            impl Visitor<'_> for KeyVisitor {
                type Value = Key;

                fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                    f.write_str("`start_m` or `segments`")
                }

                fn visit_str<E: de::Error>(self, key: &str) -> Result<Key, E> {
                    match key {
                        "start_m" => Ok(Key::Start),
                        "segments" => Ok(Key::Segments),
                        other => Err(E::unknown_field(other, FIELDS)),
                    }
                }
            }

            deserializer.deserialize_identifier(KeyVisitor)
        }
    }

    /// Reads the list of segments into `steps`, giving how many there were; more than `N` is
    /// the error `Sequence::move_to` and `dwell` give.
    struct Steps<'a, P: Value, const N: usize>(&'a mut [Step<P>; N]);

    impl<'de, P: Value + Deserialize<'de>, const N: usize> DeserializeSeed<'de> for Steps<'_, P, N>
    where
        P::Scalar: Deserialize<'de>,
    {
        type Value = usize;

        fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<usize, D::Error> {
            deserializer.deserialize_seq(self)
        }
    }

    impl<'de, P: Value + Deserialize<'de>, const N: usize> Visitor<'de> for Steps<'_, P, N>
    where
        P::Scalar: Deserialize<'de>,
    {
        type Value = usize;

        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            write!(f, "a list of at most {N} segments")
        }

        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<usize, A::Error> {
            let mut len = 0;
            while let Some(segment) = seq.next_element::<SegmentFile<P>>()? {
                let Some(slot) = self.0.get_mut(len) else {
                    let full = ErrorKind::CapacityExceeded { capacity: N };
                    return Err(A::Error::custom(ConfigError::new("segments", full)));
                };
                *slot = segment.step()?;
                len += 1;
            }
            Ok(len)
        }
    }

    /// A sequence's table.
    struct SequenceVisitor<P, const N: usize>(PhantomData<P>);

    impl<'de, P: Value + Deserialize<'de>, const N: usize> Visitor<'de> for SequenceVisitor<P, N>
    where
        P::Scalar: Deserialize<'de>,
    {
        type Value = Sequence<P, N>;

        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str("a table of `start_m` and `segments`")
        }

        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
            let mut steps = [Step::Dwell(crate::scalar::zero::<P::Scalar>()); N];
            let (mut start, mut len) = (None, None);
            while let Some(key) = map.next_key::<Key>()? {
                match key {
                    Key::Start if start.is_some() => {
                        return Err(A::Error::duplicate_field("start_m"));
                    }
                    Key::Segments if len.is_some() => {
                        return Err(A::Error::duplicate_field("segments"));
                    }
                    // Checked as read: in a reader that keeps the file's order (JSON, a Python
                    // dict) a bad start is reported before the segments that follow it.
                    Key::Start => {
                        let point = finite("start", map.next_value::<P>()?);
                        start = Some(point.map_err(A::Error::custom)?);
                    }
                    Key::Segments => len = Some(map.next_value_seed(Steps(&mut steps))?),
                }
            }
            let start = start.ok_or_else(|| A::Error::missing_field("start_m"))?;
            let steps = &steps[..len.unwrap_or(0)];
            Sequence::of_steps(start, steps).map_err(A::Error::custom)
        }
    }

    impl<'de, P: Value + Deserialize<'de>, const N: usize> Deserialize<'de> for Sequence<P, N>
    where
        P::Scalar: Deserialize<'de>,
    {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let visitor = SequenceVisitor::<P, N>(PhantomData);
            deserializer.deserialize_struct("Sequence", FIELDS, visitor)
        }
    }
}
