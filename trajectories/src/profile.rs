//! Time-optimal rest-to-rest moves under velocity and acceleration limits (trapezoidal velocity)
//! and, with a jerk limit, jerk-limited S-curves.

use crate::error::finite;
use crate::scalar::lit;
use crate::{ConfigError, ErrorKind};
use crate::{Reversals, Sample, Scalar, Trajectory};
use stiction_core::validate::largest;
use stiction_core::validate::{derived, finite_rate, positive};

/// Kinematic limits of a move; all positive and finite. Without a jerk limit a move has a
/// trapezoidal velocity profile (the acceleration jumps), with one an S-curve.
///
/// A move divides by its limits and by the times `velocity / acceleration` and
/// `acceleration / jerk`: each of these must be finite with a finite reciprocal (so not
/// subnormal), or the move is refused with [`ErrorKind::Overflow`] naming the extreme limit.
///
/// In files: `velocity_m_s`, `acceleration_m_s2`, `jerk_m_s3` (left out for unlimited jerk).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionLimits<T> {
    /// The largest speed (m/s).
    pub velocity: T,
    /// The largest magnitude of the acceleration (m/s²).
    pub acceleration: T,
    /// The largest magnitude of the jerk (m/s³), or `None` for unlimited jerk.
    pub jerk: Option<T>,
}

impl<T: Scalar> MotionLimits<T> {
    /// Velocity (m/s) and acceleration (m/s²) limits, jerk unlimited.
    #[must_use]
    pub fn new(velocity: T, acceleration: T) -> Self {
        Self { velocity, acceleration, jerk: None }
    }

    /// The same limits with a jerk limit (m/s³).
    #[must_use]
    pub fn with_jerk(self, jerk: T) -> Self {
        Self { jerk: Some(jerk), ..self }
    }

    fn validated(self) -> Result<Self, ConfigError> {
        let v = finite_rate("velocity", positive("velocity", self.velocity)?)?;
        let a = finite_rate("acceleration", positive("acceleration", self.acceleration)?)?;
        phase_time(("velocity", v), ("acceleration", a))?;
        if let Some(jerk) = self.jerk {
            let j = finite_rate("jerk", positive("jerk", jerk)?)?;
            phase_time(("acceleration", a), ("jerk", j))?;
        }
        Ok(self)
    }
}

/// Checks that the phase time `x / y` (s) of two limits is finite with a finite reciprocal:
/// the move multiplies by it and divides by it (a jerk of `T::MAX` made `a / j` subnormal and
/// the jerk of the move, `a` over that, infinite). An overflow names the extreme limit.
fn phase_time<T: Scalar>(x: (&'static str, T), y: (&'static str, T)) -> Result<(), ConfigError> {
    let time = x.1 / y.1;
    derived(largest([x, (y.0, y.1.recip())]), time, time)?;
    derived(largest([y, (x.0, x.1.recip())]), time, time.recip())?;
    Ok(())
}

/// A rest-to-rest move that is time-optimal for its [`MotionLimits`]: bang-bang in the highest limited
/// derivative, so at every instant one limit is active.
///
/// The acceleration half of the move has up to three phases (jerk up, constant acceleration,
/// jerk down; without a jerk limit only the constant acceleration), followed by a cruise at the
/// velocity limit; the deceleration half mirrors it. Short moves do not reach the velocity limit
/// (triangular velocity, no cruise) and, with a jerk limit, possibly not the acceleration limit
/// either. With the distance `D`, velocity limit `V`, acceleration limit `A`, jerk limit `J`:
///
/// ```text
/// trapezoid   D >= V^2/A:         cruise at V;          else peak velocity sqrt(A D)
/// S-curve     D >= V t_a(V):      cruise at V;          else peak velocity v with D = v t_a(v):
///             D >= 2 A^3 / J^2:   v = 2 A D / (A^2/J + sqrt(A^4/J^2 + 4 A D))
///             otherwise:          v = (J D^2 / 4)^(1/3) (the acceleration limit is not reached)
/// t_a(v) = v/A + A/J if v >= A^2/J, else 2 sqrt(v/J)  (duration of the acceleration half)
/// ```
///
/// Before `t = 0` the move rests at its start, after its duration at its end. The second half is
/// evaluated as the mirror image of the first, so both end points are exact.
///
/// ```
/// use stiction_trajectories::{MotionLimits, Profile, Trajectory};
/// let mv = Profile::new(0.0, 1.0, MotionLimits::new(1.0, 1.0))?;
/// assert_eq!(mv.duration(), Some(2.0)); // triangular: 1 s up to 1 m/s, 1 s down
/// let s_curve = Profile::new(0.0, 1.0, MotionLimits::new(1.0, 1.0).with_jerk(10.0))?;
/// assert!(s_curve.duration().unwrap() > 2.0);
/// # Ok::<(), stiction_trajectories::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Profile<T> {
    start: T,
    end: T,
    /// +1 or -1.
    direction: T,
    /// Durations of each jerk phase, of the constant-acceleration phase and of the cruise (s).
    jerk_time: T,
    acceleration_time: T,
    cruise_time: T,
    /// Peak magnitudes reached.
    velocity: T,
    acceleration: T,
    jerk: T,
    /// Distance and speed at the end of the first and second phase.
    distance_1: T,
    speed_1: T,
    distance_2: T,
    speed_2: T,
    /// Distance at the start of the cruise.
    distance_3: T,
    duration: T,
}

impl<T: Scalar> Profile<T> {
    /// The fastest move from rest at `start` (m) to rest at `end` within `limits`.
    ///
    /// # Errors
    ///
    /// A non-finite position, or a limit that is not positive and finite; and
    /// [`ErrorKind::Overflow`] for limits as described at [`MotionLimits`], or a move that could
    /// not be sampled finitely and precisely: a distance that overflows or takes longer than any
    /// finite time (naming the velocity limit if it is the extreme factor of `distance /
    /// velocity`, else the position of larger magnitude), so short for the limits that its
    /// rates vanish (naming the position), or whose phases do not add up to the move because a
    /// product in their computation overflowed (naming its largest factor).
    pub fn new(start: T, end: T, limits: MotionLimits<T>) -> Result<Self, ConfigError> {
        let limits = limits.validated()?;
        let distance = (finite("end", end)? - finite("start", start)?).abs();
        // The extreme position (the end on a tie) is the one that made the distance so.
        let position = largest([("end", end), ("start", start)]);
        derived(position, end, distance)?;
        if distance == T::zero() {
            return Ok(Self::stationary(start));
        }
        let (v, a) = (limits.velocity, limits.acceleration);
        let (jerk_time, acceleration_time, velocity) = match limits.jerk {
            None => {
                let peak = v.min((a * distance).sqrt());
                (T::zero(), peak / a, peak)
            }
            Some(j) => {
                let (tj, ta) = s_curve_phases(v, a, j);
                if distance >= v * (tj + tj + ta) {
                    (tj, ta, v)
                } else if distance >= lit::<T>(2.0) * a * a * a / (j * j) {
                    let a2j = a * a / j;
                    let peak = lit::<T>(2.0) * a * distance
                        / (a2j + (a2j * a2j + lit::<T>(4.0) * a * distance).sqrt());
                    let (tj, ta) = s_curve_phases(peak, a, j);
                    (tj, ta, peak)
                } else {
                    let tj = (distance / (lit::<T>(2.0) * j)).cbrt();
                    (tj, T::zero(), j * tj * tj)
                }
            }
        };
        let profile = Self::from_phases(start, end, jerk_time, acceleration_time, velocity);
        // A distance far too long for the limits takes longer than any finite time and the
        // samples would be NaN.
        let slow = largest([(position, distance), ("velocity", v.recip())]);
        derived(slow, end, profile.duration)?;
        if !profile.consistent(limits) {
            // An intermediate product overflowed: name its largest factor.
            let j = limits.jerk.unwrap_or_else(T::zero);
            let factors = [(position, distance), ("velocity", v), ("acceleration", a), ("jerk", j)];
            return Err(ConfigError::new(largest(factors), ErrorKind::Overflow));
        }
        profile.evaluable(position)
    }

    /// The move within `limits` that takes exactly `duration` (s): the fastest one slowed down
    /// uniformly in time (velocity / k, acceleration / k², jerk / k³ for a stretch k), so its
    /// limits hold a fortiori.
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new); a duration that is not finite and positive; and
    /// [`ErrorKind::Infeasible`] when the duration is shorter than the fastest move.
    pub fn with_duration(
        start: T,
        end: T,
        limits: MotionLimits<T>,
        duration: T,
    ) -> Result<Self, ConfigError> {
        let fastest = Self::new(start, end, limits)?;
        fastest.stretched(positive("duration", duration)?)
    }

    /// This move slowed down uniformly in time to last `duration` (s).
    ///
    /// # Errors
    ///
    /// [`ErrorKind::Infeasible`] when `duration` is shorter than the move (beyond rounding), and
    /// [`ErrorKind::Overflow`] when it is so long that the stretched velocity, acceleration or
    /// jerk (divided by `k`, `k²`, `k³`) would not have a finite reciprocal: below that they lose
    /// precision, and a jerk that underflows to zero makes the move overshoot and run back.
    pub fn stretched(&self, duration: T) -> Result<Self, ConfigError> {
        let duration = finite("duration", duration)?;
        let slack = T::one() - lit::<T>(4.0) * T::default_epsilon();
        if duration < self.duration * slack {
            let minimum_duration = self.duration.to_f64();
            return Err(ConfigError::new("duration", ErrorKind::Infeasible { minimum_duration }));
        }
        if self.start == self.end {
            return Ok(Self { duration: duration.max(T::zero()), ..*self });
        }
        let k = (duration / self.duration).max(T::one());
        let stretched = Self::from_phases(
            self.start,
            self.end,
            self.jerk_time * k,
            self.acceleration_time * k,
            self.velocity / k,
        );
        stretched.evaluable("duration")
    }

    /// The move if it samples finitely and precisely, else an overflow of `parameter`: its
    /// times and distances finite, its peak velocity, acceleration and (with jerk phases) jerk
    /// finite with finite reciprocals.
    fn evaluable(self, parameter: &'static str) -> Result<Self, ConfigError> {
        let precise = |rate: T| rate.is_finite() && rate.recip().is_finite();
        let jerk = self.jerk_time == T::zero() || precise(self.jerk);
        if self.duration.is_finite()
            && self.distance_3.is_finite()
            && precise(self.velocity)
            && precise(self.acceleration)
            && jerk
        {
            Ok(self)
        } else {
            Err(ConfigError::new(parameter, ErrorKind::Overflow))
        }
    }

    /// Whether the phases add up to the move: the first half, evaluated from the start, covers
    /// half the distance, and no peak exceeds its limit, within `32 epsilon` (ordinary moves are
    /// within about 6) or, for a subnormal distance, a few of the smallest subnormals. A product
    /// in the phase computation that overflowed (the acceleration times the distance, the
    /// acceleration cubed) gives phases that do not: the halves would not meet, and the move
    /// would jump at its middle.
    fn consistent(&self, limits: MotionLimits<T>) -> bool {
        let slack = lit::<T>(32.0) * T::default_epsilon();
        let distance = (self.end - self.start).abs();
        // `1 / T::MAX`, a quarter of the smallest normal number: times the slack, 8 subnormals.
        let floor = T::max_value().unwrap_or_else(T::one).recip();
        let first_half = self.distance_3 + self.velocity * self.cruise_time * lit(0.5);
        let within = |peak: T, limit: T| peak <= limit * (T::one() + slack);
        (first_half * lit(2.0) - distance).abs() <= slack * distance.max(floor)
            && within(self.velocity, limits.velocity)
            && within(self.acceleration, limits.acceleration)
            && limits.jerk.is_none_or(|j| within(self.jerk, j))
    }

    /// At rest at `position` for no time.
    fn stationary(position: T) -> Self {
        let z = T::zero();
        Self {
            start: position,
            end: position,
            direction: T::one(),
            jerk_time: z,
            acceleration_time: z,
            cruise_time: z,
            velocity: z,
            acceleration: z,
            jerk: z,
            distance_1: z,
            speed_1: z,
            distance_2: z,
            speed_2: z,
            distance_3: z,
            duration: z,
        }
    }

    /// The move with these phase durations (s) and peak velocity (m/s, positive); the cruise
    /// takes the rest of the distance.
    fn from_phases(start: T, end: T, tj: T, ta: T, velocity: T) -> Self {
        let distance = (end - start).abs();
        let acceleration = velocity / (tj + ta);
        let jerk = if tj > T::zero() { acceleration / tj } else { T::zero() };
        let half = lit::<T>(0.5);
        let speed_1 = half * acceleration * tj;
        let distance_1 = acceleration * tj * tj / lit(6.0);
        let speed_2 = speed_1 + acceleration * ta;
        let distance_2 = distance_1 + speed_1 * ta + half * acceleration * ta * ta;
        let distance_3 = distance_2 + speed_2 * tj + acceleration * tj * tj / lit(3.0);
        let ramp = tj + tj + ta;
        // Zero up to rounding when the velocity limit is not reached.
        let cruise_time = (distance / velocity - ramp).max(T::zero());
        Self {
            start,
            end,
            direction: if end >= start { T::one() } else { -T::one() },
            jerk_time: tj,
            acceleration_time: ta,
            cruise_time,
            velocity,
            acceleration,
            jerk,
            distance_1,
            speed_1,
            distance_2,
            speed_2,
            distance_3,
            duration: ramp + ramp + cruise_time,
        }
    }

    /// The start position (m).
    #[must_use]
    pub fn start(&self) -> T {
        self.start
    }

    /// The end position (m).
    #[must_use]
    pub fn end(&self) -> T {
        self.end
    }

    /// The peak speed reached (m/s): the velocity limit if the move cruises.
    #[must_use]
    pub fn peak_velocity(&self) -> T {
        self.velocity
    }

    /// The peak magnitude of the acceleration (m/s²).
    #[must_use]
    pub fn peak_acceleration(&self) -> T {
        self.acceleration
    }

    /// The magnitude of the jerk during the jerk phases (m/s³); zero without a jerk limit (the
    /// acceleration then jumps).
    #[must_use]
    pub fn peak_jerk(&self) -> T {
        self.jerk
    }

    /// The duration of the cruise at [`peak_velocity`](Self::peak_velocity) (s); zero when the
    /// velocity limit is not reached.
    #[must_use]
    pub fn cruise_time(&self) -> T {
        self.cruise_time
    }

    /// Distance, speed and acceleration magnitudes at `s` (s) into the first half.
    fn first_half(&self, s: T) -> Sample<T> {
        let (tj, ta, a, j) = (self.jerk_time, self.acceleration_time, self.acceleration, self.jerk);
        let half = lit::<T>(0.5);
        let sixth = lit::<T>(1.0 / 6.0);
        if s < tj {
            Sample {
                position: sixth * j * s * s * s,
                velocity: half * j * s * s,
                acceleration: j * s,
            }
        } else if s < tj + ta {
            let r = s - tj;
            Sample {
                position: self.distance_1 + self.speed_1 * r + half * a * r * r,
                velocity: self.speed_1 + a * r,
                acceleration: a,
            }
        } else if s < tj + tj + ta {
            let r = s - tj - ta;
            Sample {
                position: self.distance_2 + r * (self.speed_2 + r * (half * a - sixth * j * r)),
                velocity: self.speed_2 + r * (a - half * j * r),
                acceleration: a - j * r,
            }
        } else {
            let r = s - tj - tj - ta;
            Sample {
                position: self.distance_3 + self.velocity * r,
                velocity: self.velocity,
                acceleration: T::zero(),
            }
        }
    }
}

/// The jerk-phase and constant-acceleration durations (s) of an S-curve from rest to `v`.
fn s_curve_phases<T: Scalar>(v: T, a: T, j: T) -> (T, T) {
    if v * j >= a * a { (a / j, v / a - a / j) } else { ((v / j).sqrt(), T::zero()) }
}

impl<T: Scalar> Trajectory for Profile<T> {
    type Scalar = T;
    type Point = T;

    fn sample(&self, t: T) -> Sample<T> {
        let dir = self.direction;
        if t <= T::zero() {
            return Sample::rest(self.start);
        }
        if t >= self.duration {
            return Sample::rest(self.end);
        }
        let remaining = self.duration - t;
        if t <= remaining {
            let s = self.first_half(t);
            Sample {
                position: self.start + dir * s.position,
                velocity: dir * s.velocity,
                acceleration: dir * s.acceleration,
            }
        } else {
            // The velocity profile is symmetric: the second half is the first, mirrored.
            let s = self.first_half(remaining);
            Sample {
                position: self.end - dir * s.position,
                velocity: dir * s.velocity,
                acceleration: -dir * s.acceleration,
            }
        }
    }

    fn duration(&self) -> Option<T> {
        Some(self.duration)
    }
}

impl<T: Scalar> Reversals for Profile<T> {
    /// None: the velocity keeps the sign of the displacement throughout.
    fn reversals(&self, _component: usize, _t0: T, _t1: T) -> impl Iterator<Item = T> {
        core::iter::empty()
    }
}

/// What a [`Profile`] is built from: the ends of the move and its limits, and optionally its
/// duration ([`Profile::with_duration`]; without one, [`Profile::new`]'s fastest move).
///
/// In files (feature `serde`): `start_m`, `end_m`, `limits` (a table of [`MotionLimits`]) and
/// `duration_s` (left out for the fastest move); read through [`build`](Self::build), so a
/// file that does not build is rejected.
///
/// ```
/// use stiction_trajectories::{MotionLimits, ProfileConfig, Trajectory};
/// let config = ProfileConfig {
///     start: 0.0,
///     end: 1.0,
///     limits: MotionLimits::new(1.0, 1.0),
///     duration: Some(3.0),
/// };
/// assert_eq!(config.build()?.duration(), Some(3.0));
/// # #[cfg(feature = "serde")] {
/// let file = "start_m = 0.0\nend_m = 1.0\nduration_s = 3.0\n\
///             limits = { velocity_m_s = 1.0, acceleration_m_s2 = 1.0 }\n";
/// assert_eq!(toml::from_str::<ProfileConfig<f64>>(file).unwrap(), config);
/// # }
/// # Ok::<(), stiction_trajectories::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfileConfig<T> {
    /// Where the move starts, at rest (m).
    pub start: T,
    /// Where it ends, at rest (m).
    pub end: T,
    /// Its kinematic limits.
    pub limits: MotionLimits<T>,
    /// How long it takes (s), or `None` for the fastest move within the limits.
    pub duration: Option<T>,
}

impl<T: Scalar> ProfileConfig<T> {
    /// The move.
    ///
    /// # Errors
    ///
    /// As [`Profile::new`], or [`Profile::with_duration`] when a duration is given.
    pub fn build(self) -> Result<Profile<T>, ConfigError> {
        match self.duration {
            None => Profile::new(self.start, self.end, self.limits),
            Some(duration) => Profile::with_duration(self.start, self.end, self.limits, duration),
        }
    }
}

#[cfg(feature = "serde")]
pub(crate) use file::UncheckedLimits;

/// The file forms of [`MotionLimits`] and [`ProfileConfig`] (feature `serde`).
#[cfg(feature = "serde")]
mod file {
    use serde::{Deserialize, Deserializer, Serialize, Serializer, de::Error as _};

    use super::{MotionLimits, ProfileConfig};
    use crate::Scalar;

    stiction_core::file_form! {
        MotionLimitsFile for MotionLimits<T: Scalar>, checked by |limits| limits.validated();
        velocity: T => "velocity_m_s",
        acceleration: T => "acceleration_m_s2",
        #[serde(default, skip_serializing_if = "Option::is_none")]
        jerk: Option<T> => "jerk_m_s3",
    }

    /// Motion limits read from a file without their check, for a reader that checks them where
    /// it can name their place in the file (`limits[1].velocity`, `segments[0].velocity`).
    #[derive(Clone, Copy)]
    pub(crate) struct UncheckedLimits<T>(pub(crate) MotionLimits<T>);

    impl<T: Scalar + Serialize> Serialize for UncheckedLimits<T> {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            self.0.serialize(serializer)
        }
    }

    impl<'de, T: Scalar + Deserialize<'de>> Deserialize<'de> for UncheckedLimits<T> {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let file = MotionLimitsFile::<T>::deserialize(deserializer)?;
            let (velocity, acceleration, jerk) = (file.velocity, file.acceleration, file.jerk);
            Ok(Self(MotionLimits { velocity, acceleration, jerk }))
        }
    }

    #[derive(Serialize, Deserialize)]
    #[serde(
        deny_unknown_fields,
        bound(serialize = "T: Scalar + Serialize", deserialize = "T: Scalar + Deserialize<'de>")
    )]
    struct ProfileFile<T> {
        start_m: T,
        end_m: T,
        limits: MotionLimits<T>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        duration_s: Option<T>,
    }

    impl<T: Scalar + Serialize> Serialize for ProfileConfig<T> {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            let Self { start, end, limits, duration } = *self;
            ProfileFile { start_m: start, end_m: end, limits, duration_s: duration }
                .serialize(serializer)
        }
    }

    impl<'de, T: Scalar + Deserialize<'de>> Deserialize<'de> for ProfileConfig<T> {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let file = ProfileFile::<T>::deserialize(deserializer)?;
            let config = Self {
                start: file.start_m,
                end: file.end_m,
                limits: file.limits,
                duration: file.duration_s,
            };
            config.build().map(|_| config).map_err(D::Error::custom)
        }
    }
}
