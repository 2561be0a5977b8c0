//! Several axes moved together so that they arrive at the same time.

use nalgebra::SVector;

use crate::ConfigError;
use crate::{MotionLimits, Profile, Reversals, Sample, Scalar, Trajectory};
use stiction_core::validate::positive;

/// `N` axes, each a [`Profile`] within its own [`MotionLimits`], all starting at `t = 0` and arriving
/// together: the slowest axis moves time-optimally and the faster ones are slowed down uniformly
/// in time ([`Profile::stretched`]) to its duration, so every axis stays within its limits.
///
/// Slowing down in time keeps each axis's phase pattern, so the axes switch phases at the same
/// instants (and the path is a straight line) only when their fastest profiles have the same
/// proportions of jerk, acceleration and cruise time; otherwise the path bends a little. For an
/// exactly straight line use a [`Sequence`](crate::Sequence) move, whose limits apply along the
/// path.
///
/// ```
/// use nalgebra::Vector2;
/// use stiction_trajectories::{MotionLimits, Synchronized, Trajectory};
/// let limits = [MotionLimits::new(0.1, 1.0); 2];
/// let mv = Synchronized::new(Vector2::zeros(), Vector2::new(0.02, -0.005), limits)?;
/// let end = mv.duration().unwrap();
/// assert_eq!(mv.sample(end).position, Vector2::new(0.02, -0.005));
/// # Ok::<(), stiction_trajectories::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Synchronized<T, const N: usize> {
    axes: [Profile<T>; N],
    duration: T,
}

impl<T: Scalar, const N: usize> Synchronized<T, N> {
    /// The fastest synchronised move from rest at `start` (m) to rest at `end`, axis `i` within
    /// `limits[i]`.
    ///
    /// # Errors
    ///
    /// A non-finite position or a limit that is not positive and finite, or an axis that cannot
    /// make its move (as [`Profile::new`]); and [`ErrorKind::Overflow`](crate::ErrorKind::Overflow)
    /// naming `end` when the axes' durations are so far apart that a fast axis slowed down to
    /// the slowest would lose its precision (see [`Profile::stretched`]).
    pub fn new(
        start: SVector<T, N>,
        end: SVector<T, N>,
        limits: [MotionLimits<T>; N],
    ) -> Result<Self, ConfigError> {
        Self::fastest(start, end, limits).map_err(|(_, e)| e)
    }

    /// As [`new`](Self::new), an axis's own error paired with the axis.
    fn fastest(
        start: SVector<T, N>,
        end: SVector<T, N>,
        limits: [MotionLimits<T>; N],
    ) -> Result<Self, (Option<usize>, ConfigError)> {
        let rest = Profile::new(T::zero(), T::zero(), MotionLimits::new(T::one(), T::one()));
        let mut axes = [rest.map_err(|e| (None, e))?; N];
        let mut duration = T::zero();
        for (i, axis) in axes.iter_mut().enumerate() {
            *axis = Profile::new(start[i], end[i], limits[i]).map_err(|e| (Some(i), e))?;
            duration = duration.max(axis.duration().unwrap_or(duration));
        }
        // No duration was given: a stretch that fails is the doing of the moves' ends.
        Self::with_axes(axes, duration).map_err(|e| (None, e.renamed("end")))
    }

    /// The synchronised move that takes exactly `duration` (s).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new), and [`ErrorKind::Infeasible`](crate::ErrorKind::Infeasible) when
    /// an axis cannot make its move within `duration`.
    pub fn with_duration(
        start: SVector<T, N>,
        end: SVector<T, N>,
        limits: [MotionLimits<T>; N],
        duration: T,
    ) -> Result<Self, ConfigError> {
        Self::stretched_to(start, end, limits, duration).map_err(|(_, e)| e)
    }

    /// As [`with_duration`](Self::with_duration), an axis's own error paired with the axis.
    fn stretched_to(
        start: SVector<T, N>,
        end: SVector<T, N>,
        limits: [MotionLimits<T>; N],
        duration: T,
    ) -> Result<Self, (Option<usize>, ConfigError)> {
        let fastest = Self::fastest(start, end, limits)?;
        let duration = positive("duration", duration).map_err(|e| (None, e))?;
        Self::with_axes(fastest.axes, duration).map_err(|e| (None, e))
    }

    fn with_axes(mut axes: [Profile<T>; N], duration: T) -> Result<Self, ConfigError> {
        for axis in &mut axes {
            *axis = axis.stretched(duration)?;
        }
        Ok(Self { axes, duration })
    }

    /// The profile of axis `i`, or `None` if `i >= N`.
    #[must_use]
    pub fn axis(&self, i: usize) -> Option<&Profile<T>> {
        self.axes.get(i)
    }
}

impl<T: Scalar, const N: usize> Trajectory for Synchronized<T, N> {
    type Scalar = T;
    type Point = SVector<T, N>;

    fn sample(&self, t: T) -> Sample<SVector<T, N>> {
        let mut out = Sample::rest(SVector::zeros());
        for (i, axis) in self.axes.iter().enumerate() {
            let s = axis.sample(t);
            out.position[i] = s.position;
            out.velocity[i] = s.velocity;
            out.acceleration[i] = s.acceleration;
        }
        out
    }

    fn duration(&self) -> Option<T> {
        Some(self.duration)
    }
}

impl<T: Scalar, const N: usize> Reversals for Synchronized<T, N> {
    /// None: every axis moves in one direction.
    fn reversals(&self, _component: usize, _t0: T, _t1: T) -> impl Iterator<Item = T> {
        core::iter::empty()
    }
}

/// The limits of a [`Synchronized`] move's `N` axes: the same for every axis, or one per axis.
///
/// ```
/// use stiction_trajectories::{AxisLimits, MotionLimits};
/// let limits = MotionLimits::new(0.1, 1.0);
/// assert_eq!(AxisLimits::<f64, 2>::All(limits).per_axis(), [limits; 2]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AxisLimits<T, const N: usize> {
    /// These limits for every axis.
    All(MotionLimits<T>),
    /// Axis `i` within entry `i`.
    PerAxis([MotionLimits<T>; N]),
}

impl<T: Scalar, const N: usize> AxisLimits<T, N> {
    /// The limits of each axis.
    #[must_use]
    pub fn per_axis(&self) -> [MotionLimits<T>; N] {
        match *self {
            Self::All(limits) => [limits; N],
            Self::PerAxis(limits) => limits,
        }
    }
}

/// What a [`Synchronized`] move is built from: the ends of its `N` axes, their limits, and
/// optionally its duration ([`Synchronized::with_duration`]; without one,
/// [`Synchronized::new`]'s fastest move).
///
/// In files (feature `serde`): `start_m` and `end_m` (lists of `N` positions), `limits` (one
/// table of [`MotionLimits`] for every axis, or a list of `N`, one per axis) and `duration_s`
/// (left out for the fastest move); read through [`build`](Self::build), an error naming the
/// axis at fault as in `end[1]`, `limits[1].velocity` or, for the one table,
/// `limits.velocity`.
///
/// ```
/// use nalgebra::Vector2;
/// use stiction_trajectories::{AxisLimits, MotionLimits, SynchronizedConfig, Trajectory};
/// let config = SynchronizedConfig {
///     start: Vector2::zeros(),
///     end: Vector2::new(0.02, -0.005),
///     limits: AxisLimits::All(MotionLimits::new(0.1, 1.0)),
///     duration: Some(1.0),
/// };
/// assert_eq!(config.build()?.duration(), Some(1.0));
/// # #[cfg(feature = "serde")] {
/// let file = "start_m = [0.0, 0.0]\nend_m = [0.02, -0.005]\nduration_s = 1.0\n\
///             limits = { velocity_m_s = 0.1, acceleration_m_s2 = 1.0 }\n";
/// assert_eq!(toml::from_str::<SynchronizedConfig<f64, 2>>(file).unwrap(), config);
/// let bad = toml::from_str::<SynchronizedConfig<f64, 2>>(&file.replace("-0.005", "nan"));
/// assert!(bad.unwrap_err().to_string().contains("invalid `end[1]`: must be a finite number"));
/// # }
/// # Ok::<(), stiction_trajectories::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SynchronizedConfig<T, const N: usize> {
    /// Where each axis starts, at rest (m).
    pub start: SVector<T, N>,
    /// Where each axis ends, at rest (m).
    pub end: SVector<T, N>,
    /// The limits of the axes.
    pub limits: AxisLimits<T, N>,
    /// How long the move takes (s), or `None` for the fastest.
    pub duration: Option<T>,
}

impl<T: Scalar, const N: usize> SynchronizedConfig<T, N> {
    /// The move.
    ///
    /// # Errors
    ///
    /// As [`Synchronized::new`], or [`Synchronized::with_duration`] when a duration is given.
    pub fn build(self) -> Result<Synchronized<T, N>, ConfigError> {
        self.build_naming_axis().map_err(|(_, e)| e)
    }

    /// As [`build`](Self::build), an axis's own error paired with the axis.
    fn build_naming_axis(self) -> Result<Synchronized<T, N>, (Option<usize>, ConfigError)> {
        let (start, end, limits) = (self.start, self.end, self.limits.per_axis());
        match self.duration {
            None => Synchronized::fastest(start, end, limits),
            Some(duration) => Synchronized::stretched_to(start, end, limits, duration),
        }
    }
}

/// The file form of [`SynchronizedConfig`] (feature `serde`).
#[cfg(feature = "serde")]
mod file {
    use core::fmt;

    use nalgebra::SVector;
    use serde::de::value::MapAccessDeserializer;
    use serde::de::{Error as _, MapAccess, SeqAccess, Visitor};
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use super::{AxisLimits, SynchronizedConfig};
    use crate::files::{At, Exactly};
    use crate::profile::UncheckedLimits;
    use crate::{ConfigError, MotionLimits, Scalar};

    #[derive(Serialize, Deserialize)]
    #[serde(
        deny_unknown_fields,
        bound(serialize = "T: Scalar + Serialize", deserialize = "T: Scalar + Deserialize<'de>")
    )]
    struct SynchronizedFile<T: Scalar, const N: usize> {
        #[serde(deserialize_with = "start")]
        start_m: SVector<T, N>,
        #[serde(deserialize_with = "end")]
        end_m: SVector<T, N>,
        limits: LimitsFile<T, N>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        duration_s: Option<T>,
    }

    /// The limits as in the file, read without their check so that the move's own check names
    /// the axis.
    struct LimitsFile<T, const N: usize>(AxisLimits<T, N>);

    /// The `N` positions of `name`, another number of them an error naming it.
    fn axes<'de, D: Deserializer<'de>, T: Scalar + Deserialize<'de>, const N: usize>(
        deserializer: D,
        name: &'static str,
    ) -> Result<SVector<T, N>, D::Error> {
        deserializer.deserialize_seq(Exactly { name, fill: T::zero() }).map(SVector::from)
    }

    fn start<'de, D: Deserializer<'de>, T: Scalar + Deserialize<'de>, const N: usize>(
        deserializer: D,
    ) -> Result<SVector<T, N>, D::Error> {
        axes(deserializer, "start")
    }

    fn end<'de, D: Deserializer<'de>, T: Scalar + Deserialize<'de>, const N: usize>(
        deserializer: D,
    ) -> Result<SVector<T, N>, D::Error> {
        axes(deserializer, "end")
    }

    impl<T: Scalar + Serialize, const N: usize> Serialize for LimitsFile<T, N> {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            match &self.0 {
                AxisLimits::All(limits) => limits.serialize(serializer),
                AxisLimits::PerAxis(limits) => serializer.collect_seq(limits),
            }
        }
    }

    impl<'de, T: Scalar + Deserialize<'de>, const N: usize> Deserialize<'de> for LimitsFile<T, N> {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            deserializer.deserialize_any(LimitsVisitor::<T, N>(core::marker::PhantomData))
        }
    }

    /// One table of limits, or a list of `N`.
    struct LimitsVisitor<T, const N: usize>(core::marker::PhantomData<T>);

    impl<'de, T: Scalar + Deserialize<'de>, const N: usize> Visitor<'de> for LimitsVisitor<T, N> {
        type Value = LimitsFile<T, N>;

        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            write!(f, "a table of limits, or a list of {N} of them, one per axis")
        }

        fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
            let limits = UncheckedLimits::deserialize(MapAccessDeserializer::new(map))?;
            Ok(LimitsFile(AxisLimits::All(limits.0)))
        }

        fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Self::Value, A::Error> {
            let fill = UncheckedLimits(MotionLimits::new(T::one(), T::one()));
            let limits: [UncheckedLimits<T>; N] =
                Exactly { name: "limits", fill }.visit_seq(seq)?;
            Ok(LimitsFile(AxisLimits::PerAxis(limits.map(|l| l.0))))
        }
    }

    impl<T: Scalar + Serialize, const N: usize> Serialize for SynchronizedConfig<T, N> {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            let Self { start, end, limits, duration } = *self;
            let limits = LimitsFile(limits);
            SynchronizedFile { start_m: start, end_m: end, limits, duration_s: duration }
                .serialize(serializer)
        }
    }

    impl<'de, T: Scalar + Deserialize<'de>, const N: usize> Deserialize<'de>
        for SynchronizedConfig<T, N>
    {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let file = SynchronizedFile::<T, N>::deserialize(deserializer)?;
            let config = Self {
                start: file.start_m,
                end: file.end_m,
                limits: file.limits.0,
                duration: file.duration_s,
            };
            match config.build_naming_axis() {
                Ok(_) => Ok(config),
                Err((None, error)) => Err(D::Error::custom(error)),
                Err((Some(axis), error)) => {
                    Err(D::Error::custom(at_axis(&config.limits, axis, error)))
                }
            }
        }
    }

    /// An axis's `error` named by its place in the file: its position as `end[1]`, its limits
    /// as `limits[1].velocity` (`limits.velocity` for the one table of all axes).
    fn at_axis<T, const N: usize>(
        limits: &AxisLimits<T, N>,
        axis: usize,
        error: ConfigError,
    ) -> At<crate::ErrorKind> {
        let reason = error.kind;
        match (error.parameter, limits) {
            (name @ ("start" | "end"), _) => At { name, index: Some(axis), field: None, reason },
            (field, AxisLimits::All(_)) => {
                At { name: "limits", index: None, field: Some(field), reason }
            }
            (field, AxisLimits::PerAxis(_)) => {
                At { name: "limits", index: Some(axis), field: Some(field), reason }
            }
        }
    }
}
