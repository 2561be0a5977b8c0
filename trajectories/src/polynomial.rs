//! Polynomial point-to-point moves: cubic, quintic and minimum-jerk.

use stiction_core::sign;

use crate::error::finite;
use crate::roots::{MAX_COEFFICIENTS, horner, roots_in};
use crate::scalar::lit;
use crate::{ConfigError, ErrorKind};
use crate::{Reversals, Sample, Scalar, Trajectory};
use stiction_core::validate::{derived, positive};

/// A move of prescribed duration `T` whose position is a polynomial in `tau = t / T`, matching
/// boundary states at both ends:
///
/// - [`cubic`](Self::cubic): position and velocity (the acceleration jumps at the ends);
/// - [`quintic`](Self::quintic): position, velocity and acceleration;
/// - [`minimum_jerk`](Self::minimum_jerk): the rest-to-rest quintic
///   `x0 + (x1 - x0)(10 tau^3 - 15 tau^4 + 6 tau^5)`, which minimises the integral of the squared
///   jerk (Flash and Hogan). Its peak velocity is `1.875 D / T`, its peak acceleration
///   `10 / sqrt(3) D / T^2` and its peak jerk `60 D / T^3` for a distance `D`.
///
/// Outside `[0, T]` the move continues with its boundary velocity and zero acceleration, so a
/// rest-to-rest move rests at its end points.
///
/// ```
/// use stiction_trajectories::{Polynomial, Trajectory};
/// let mv = Polynomial::minimum_jerk(0.0, 2e-3, 0.5)?;
/// assert_eq!(mv.sample(0.5).position, 2e-3);
/// assert_eq!(mv.sample(9.0).velocity, 0.0);
/// # Ok::<(), stiction_trajectories::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polynomial<T> {
    /// Coefficients in `tau`, lowest degree first.
    coefficients: [T; MAX_COEFFICIENTS],
    /// Coefficients in `1 - tau`: the same polynomial anchored at the end, so that the end
    /// position is exact.
    mirrored: [T; MAX_COEFFICIENTS],
    duration: T,
    start: Sample<T>,
    end: Sample<T>,
}

impl<T: Scalar> Polynomial<T> {
    /// The cubic from position `x0` (m) with velocity `v0` (m/s) to `x1` with `v1` in `duration`
    /// (s, positive).
    ///
    /// # Errors
    ///
    /// A non-finite value or a duration that is not positive; and [`ErrorKind::Overflow`] when
    /// a sample would not be finite, naming `duration` if the same move over one second would be
    /// finite, else the input of largest share.
    pub fn cubic(x0: T, v0: T, x1: T, v1: T, duration: T) -> Result<Self, ConfigError> {
        let start = Sample {
            position: finite("x0", x0)?,
            velocity: finite("v0", v0)?,
            acceleration: T::zero(),
        };
        let end = Sample {
            position: finite("x1", x1)?,
            velocity: finite("v1", v1)?,
            acceleration: T::zero(),
        };
        let t = positive("duration", duration)?;
        let coefficients = |[x0, v0, x1, v1]: [T; 4], t: T| {
            let (d, w0, w1) = (x1 - x0, v0 * t, v1 * t);
            let c2 = lit::<T>(3.0) * d - lit::<T>(2.0) * w0 - w1;
            let c3 = w0 + w1 - lit::<T>(2.0) * d;
            [x0, w0, c2, c3, T::zero(), T::zero()]
        };
        let inputs = [("x0", x0), ("v0", v0), ("x1", x1), ("v1", v1)];
        let mut move_ = Self::new(coefficients, inputs, t, start, end)?;
        // The cubic cannot match accelerations: report the ones it has at its ends.
        move_.start.acceleration = move_.sample(T::zero()).acceleration;
        move_.end.acceleration = move_.sample(t).acceleration;
        Ok(move_)
    }

    /// The quintic from the state `start` to the state `end` (m, m/s, m/s²) in `duration` (s,
    /// positive).
    ///
    /// # Errors
    ///
    /// As [`cubic`](Self::cubic), the inputs named `start.position`, `start.velocity`, ...,
    /// `end.acceleration`.
    pub fn quintic(start: Sample<T>, end: Sample<T>, duration: T) -> Result<Self, ConfigError> {
        let inputs = [
            ("start.position", start.position),
            ("start.velocity", start.velocity),
            ("start.acceleration", start.acceleration),
            ("end.position", end.position),
            ("end.velocity", end.velocity),
            ("end.acceleration", end.acceleration),
        ];
        for (name, value) in inputs {
            finite(name, value)?;
        }
        let t = positive("duration", duration)?;
        let coefficients = |[x0, v0, a0, x1, v1, a1]: [T; 6], t: T| {
            let d = x1 - x0;
            let (w0, w1) = (v0 * t, v1 * t);
            let half = lit::<T>(0.5);
            let (b0, b1) = (a0 * t * t * half, a1 * t * t * half);
            let k = |x: f64| lit::<T>(x);
            let c3 = k(10.0) * d - k(6.0) * w0 - k(4.0) * w1 - k(3.0) * b0 + b1;
            let c4 = k(-15.0) * d + k(8.0) * w0 + k(7.0) * w1 + k(3.0) * b0 - k(2.0) * b1;
            let c5 = k(6.0) * d - k(3.0) * (w0 + w1) - b0 + b1;
            [x0, w0, b0, c3, c4, c5]
        };
        Self::new(coefficients, inputs, t, start, end)
    }

    /// The minimum-jerk move from rest at `x0` (m) to rest at `x1` in `duration` (s, positive).
    ///
    /// # Errors
    ///
    /// As [`cubic`](Self::cubic).
    pub fn minimum_jerk(x0: T, x1: T, duration: T) -> Result<Self, ConfigError> {
        finite("x0", x0)?;
        finite("x1", x1)?;
        Self::quintic(Sample::rest(x0), Sample::rest(x1), duration).map_err(|e| match e.parameter {
            "start.position" => e.renamed("x0"),
            "end.position" => e.renamed("x1"),
            _ => e,
        })
    }

    /// The move whose coefficients in normalised time are `coefficients(values, duration)` of
    /// the `inputs` (name, value), checked to sample finitely: an
    /// [`ErrorKind::Overflow`] names the [`culprit`].
    fn new<const K: usize>(
        coefficients: impl Fn([T; K], T) -> [T; MAX_COEFFICIENTS],
        inputs: [(&'static str, T); K],
        duration: T,
        start: Sample<T>,
        end: Sample<T>,
    ) -> Result<Self, ConfigError> {
        let direct = coefficients(inputs.map(|(_, value)| value), duration);
        let mut mirrored = mirror(&direct);
        mirrored[0] = end.position;
        let inv = T::one() / duration;
        derived("duration", duration, inv)?;
        // Positions first: a move whose positions overflow is not merely too fast.
        for (order, scale) in [(0, T::one()), (1, inv), (2, inv * inv)] {
            for c in [&direct, &mirrored] {
                if !(bounds(c)[order] * scale).is_finite() {
                    let parameter = culprit(&coefficients, inputs, duration, order);
                    return Err(ConfigError::new(parameter, ErrorKind::Overflow));
                }
            }
        }
        Ok(Self { coefficients: direct, mirrored, duration, start, end })
    }

    /// The state at `t = 0`.
    #[must_use]
    pub fn start(&self) -> Sample<T> {
        self.start
    }

    /// The state at the end, `t = duration`.
    #[must_use]
    pub fn end(&self) -> Sample<T> {
        self.end
    }

    /// `(p, dp/dtau, d²p/dtau²)` at `tau`, from the nearer end.
    fn evaluate(&self, tau: T) -> (T, T, T) {
        if tau <= lit(0.5) {
            horner_derivatives(&self.coefficients, tau)
        } else {
            let (p, dp, ddp) = horner_derivatives(&self.mirrored, T::one() - tau);
            (p, -dp, ddp)
        }
    }
}

/// The polynomial `c` in `x` rewritten in `1 - x` (a Taylor shift):
/// `q_j = (-1)^j sum_{k >= j} binomial(k, j) c_k`.
fn mirror<T: Scalar>(c: &[T; MAX_COEFFICIENTS]) -> [T; MAX_COEFFICIENTS] {
    let mut mirrored = [T::zero(); MAX_COEFFICIENTS];
    for (j, q) in mirrored.iter_mut().enumerate() {
        let mut binomial = 1.0;
        for (k, &ck) in c.iter().enumerate().skip(j) {
            *q += ck * lit(binomial);
            binomial = binomial * (k + 1) as f64 / (k + 1 - j) as f64;
        }
        if j % 2 == 1 {
            *q = -*q;
        }
    }
    mirrored
}

/// The input to name when the bound of `order` (0 positions, 1 velocities, 2 accelerations) of
/// the move of `inputs` over `duration` overflows: `duration` when the same inputs over one
/// second give a finite bound (the move is too short, or for positions too long), else the
/// input whose share of the bound is largest alone (the later one on a tie, so that of a start
/// and an end position equally extreme the end is named).
fn culprit<T: Scalar, const K: usize>(
    coefficients: &impl Fn([T; K], T) -> [T; MAX_COEFFICIENTS],
    inputs: [(&'static str, T); K],
    duration: T,
    order: usize,
) -> &'static str {
    let values = inputs.map(|(_, value)| value);
    // Both forms, as checked: a NaN (inf - inf in the shift) counts as an overflow.
    let unit = coefficients(values, T::one());
    if (bounds(&unit)[order] + bounds(&mirror(&unit))[order]).is_finite() {
        return "duration";
    }
    // One input's coefficients are multiples of it: their absolute sum is never NaN.
    let alone = |i: usize| {
        let mut only = [T::zero(); K];
        only[i] = values[i];
        bounds(&coefficients(only, duration))[order]
    };
    let dominant = (1..K).fold(0, |best, i| if alone(i) >= alone(best) { i } else { best });
    inputs[dominant].0
}

/// Twice the bounds `sum |c_k|`, `sum k |c_k|` and `sum k (k - 1) |c_k|` on the polynomial and
/// its first two derivatives over `|x| <= 1`: finite bounds (with the factor 2 covering Horner's
/// rounding) mean every sample is finite.
fn bounds<T: Scalar>(c: &[T]) -> [T; 3] {
    let mut sums = [T::zero(); 3];
    for (k, &ck) in c.iter().enumerate() {
        let k = lit::<T>(k as f64);
        let a = ck.abs();
        sums[0] += a;
        sums[1] += k * a;
        sums[2] += k * (k - T::one()) * a;
    }
    sums.map(|s| s * lit(2.0))
}

/// The polynomial `sum c[k] x^k` and its first two derivatives at `x`.
fn horner_derivatives<T: Scalar>(c: &[T], x: T) -> (T, T, T) {
    let (mut p, mut dp, mut half_ddp) = (T::zero(), T::zero(), T::zero());
    for &ck in c.iter().rev() {
        half_ddp = half_ddp * x + dp;
        dp = dp * x + p;
        p = p * x + ck;
    }
    (p, dp, half_ddp * lit(2.0))
}

/// Continues `state` with its velocity for `dt` (s).
fn coast<T: Scalar>(state: Sample<T>, dt: T) -> Sample<T> {
    Sample {
        position: state.position + state.velocity * dt,
        velocity: state.velocity,
        acceleration: T::zero(),
    }
}

impl<T: Scalar> Trajectory for Polynomial<T> {
    type Scalar = T;
    type Point = T;

    fn sample(&self, t: T) -> Sample<T> {
        if t < T::zero() {
            return coast(self.start, t);
        }
        if t > self.duration {
            return coast(self.end, t - self.duration);
        }
        let inv = T::one() / self.duration;
        // Divide (rather than multiply by `inv`) so that t = duration gives tau = 1 exactly.
        let (p, dp, ddp) = self.evaluate(t / self.duration);
        Sample { position: p, velocity: dp * inv, acceleration: ddp * inv * inv }
    }

    fn duration(&self) -> Option<T> {
        Some(self.duration)
    }
}

impl<T: Scalar> Reversals for Polynomial<T> {
    /// The sign changes of the velocity polynomial inside the move (a rest-to-rest move has
    /// none); outside it the velocity is constant.
    fn reversals(&self, component: usize, t0: T, t1: T) -> impl Iterator<Item = T> {
        let mut velocity = [T::zero(); MAX_COEFFICIENTS];
        for (k, (v, &c)) in velocity.iter_mut().zip(&self.coefficients[1..]).enumerate() {
            *v = c * lit((k + 1) as f64);
        }
        let mut roots = [T::zero(); MAX_COEFFICIENTS];
        let n = if component == 0 {
            roots_in(&velocity[..MAX_COEFFICIENTS - 1], T::zero(), T::one(), &mut roots)
        } else {
            0
        };
        let mut events = [T::zero(); MAX_COEFFICIENTS];
        let mut count = 0;
        // The sign before the move is that of the start velocity (none when at rest).
        let mut last = sign(self.start.velocity);
        let inner = roots[..n].iter().copied().filter(|&r| r > T::zero() && r < T::one());
        let mut left = T::zero();
        for right in inner.chain(core::iter::once(T::one())) {
            let s = sign(horner(&velocity, (left + right) * lit(0.5)));
            if s != T::zero() {
                if last == -s {
                    events[count] = left * self.duration;
                    count += 1;
                }
                last = s;
            }
            left = right;
        }
        events.into_iter().take(count).filter(move |&t| t >= t0 && t <= t1)
    }
}

/// What a [`Polynomial`] is built from: one of its constructors and that constructor's
/// arguments (m, m/s, m/s², s).
///
/// In files (feature `serde`): the constructor in `kind` and its arguments by their units:
/// `{kind = "cubic", x0_m, v0_m_s, x1_m, v1_m_s, duration_s}`,
/// `{kind = "quintic", start, end, duration_s}` with the states `start` and `end` as tables of
/// `position_m`, `velocity_m_s` and `acceleration_m_s2` (the rates zero when left out), or
/// `{kind = "minimum_jerk", x0_m, x1_m, duration_s}`. Read through [`build`](Self::build), so a
/// file that does not build is rejected; a key of another constructor is an unknown key.
///
/// ```
/// use stiction_trajectories::{Polynomial, PolynomialConfig};
/// let config = PolynomialConfig::MinimumJerk { x0: 0.0, x1: 2e-3, duration: 0.5 };
/// assert_eq!(config.build()?, Polynomial::minimum_jerk(0.0, 2e-3, 0.5)?);
/// # #[cfg(feature = "serde")] {
/// let file = "kind = \"minimum_jerk\"\nx0_m = 0.0\nx1_m = 2e-3\nduration_s = 0.5\n";
/// assert_eq!(toml::from_str::<PolynomialConfig<f64>>(file).unwrap(), config);
/// let bad = toml::from_str::<PolynomialConfig<f64>>(&file.replace("0.5", "0.0"));
/// assert!(bad.unwrap_err().to_string().contains("invalid `duration`"));
/// # }
/// # Ok::<(), stiction_trajectories::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PolynomialConfig<T> {
    /// [`Polynomial::cubic`]`(x0, v0, x1, v1, duration)`.
    Cubic {
        /// The start position (m).
        x0: T,
        /// The start velocity (m/s).
        v0: T,
        /// The end position (m).
        x1: T,
        /// The end velocity (m/s).
        v1: T,
        /// The duration (s).
        duration: T,
    },
    /// [`Polynomial::quintic`]`(start, end, duration)`.
    Quintic {
        /// The start state (m, m/s, m/s²).
        start: Sample<T>,
        /// The end state.
        end: Sample<T>,
        /// The duration (s).
        duration: T,
    },
    /// [`Polynomial::minimum_jerk`]`(x0, x1, duration)`.
    MinimumJerk {
        /// The start position (m).
        x0: T,
        /// The end position (m).
        x1: T,
        /// The duration (s).
        duration: T,
    },
}

impl<T: Scalar> PolynomialConfig<T> {
    /// The move, from its constructor.
    ///
    /// # Errors
    ///
    /// The constructor's.
    pub fn build(self) -> Result<Polynomial<T>, ConfigError> {
        match self {
            Self::Cubic { x0, v0, x1, v1, duration } => Polynomial::cubic(x0, v0, x1, v1, duration),
            Self::Quintic { start, end, duration } => Polynomial::quintic(start, end, duration),
            Self::MinimumJerk { x0, x1, duration } => Polynomial::minimum_jerk(x0, x1, duration),
        }
    }
}

/// The file form of [`PolynomialConfig`] (feature `serde`): one table with every constructor's
/// keys, each but `kind` and `duration_s` optional, checked against `kind` once read (serde's
/// internally tagged enums buffer the table, which needs `alloc`).
#[cfg(feature = "serde")]
mod file {
    use serde::de::Error as _;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use super::PolynomialConfig;
    use crate::{Sample, Scalar};

    #[derive(Clone, Copy, Serialize, Deserialize)]
    #[serde(rename_all = "snake_case")]
    enum Kind {
        Cubic,
        Quintic,
        MinimumJerk,
    }

    /// A boundary state; the rates zero when left out.
    #[derive(Serialize, Deserialize)]
    #[serde(
        deny_unknown_fields,
        bound(serialize = "T: Scalar + Serialize", deserialize = "T: Scalar + Deserialize<'de>")
    )]
    struct StateFile<T> {
        position_m: T,
        #[serde(default = "T::zero")]
        velocity_m_s: T,
        #[serde(default = "T::zero")]
        acceleration_m_s2: T,
    }

    #[derive(Serialize, Deserialize)]
    #[serde(
        deny_unknown_fields,
        bound(serialize = "T: Scalar + Serialize", deserialize = "T: Scalar + Deserialize<'de>")
    )]
    struct PolynomialFile<T> {
        kind: Kind,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        x0_m: Option<T>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        v0_m_s: Option<T>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        x1_m: Option<T>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        v1_m_s: Option<T>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        start: Option<StateFile<T>>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        end: Option<StateFile<T>>,
        duration_s: T,
    }

    const CUBIC: &[&str] = &["kind", "x0_m", "v0_m_s", "x1_m", "v1_m_s", "duration_s"];
    const QUINTIC: &[&str] = &["kind", "start", "end", "duration_s"];
    const MINIMUM_JERK: &[&str] = &["kind", "x0_m", "x1_m", "duration_s"];

    impl<T: Scalar> StateFile<T> {
        fn sample(self) -> Sample<T> {
            let (position, velocity, acceleration) =
                (self.position_m, self.velocity_m_s, self.acceleration_m_s2);
            Sample { position, velocity, acceleration }
        }

        fn of(sample: Sample<T>) -> Self {
            let Sample { position, velocity, acceleration } = sample;
            Self { position_m: position, velocity_m_s: velocity, acceleration_m_s2: acceleration }
        }
    }

    impl<T: Scalar> PolynomialFile<T> {
        /// The configuration `kind` names, if the table has its keys and no other's.
        fn config<E: serde::de::Error>(self) -> Result<PolynomialConfig<T>, E> {
            let keys = match self.kind {
                Kind::Cubic => CUBIC,
                Kind::Quintic => QUINTIC,
                Kind::MinimumJerk => MINIMUM_JERK,
            };
            let given = [
                ("x0_m", self.x0_m.is_some()),
                ("v0_m_s", self.v0_m_s.is_some()),
                ("x1_m", self.x1_m.is_some()),
                ("v1_m_s", self.v1_m_s.is_some()),
                ("start", self.start.is_some()),
                ("end", self.end.is_some()),
            ];
            if let Some((key, _)) = given.iter().find(|(key, given)| *given && !keys.contains(key))
            {
                return Err(E::unknown_field(key, keys));
            }
            let duration = self.duration_s;
            Ok(match self.kind {
                Kind::Cubic => PolynomialConfig::Cubic {
                    x0: needed(self.x0_m, "x0_m")?,
                    v0: needed(self.v0_m_s, "v0_m_s")?,
                    x1: needed(self.x1_m, "x1_m")?,
                    v1: needed(self.v1_m_s, "v1_m_s")?,
                    duration,
                },
                Kind::Quintic => PolynomialConfig::Quintic {
                    start: needed(self.start, "start")?.sample(),
                    end: needed(self.end, "end")?.sample(),
                    duration,
                },
                Kind::MinimumJerk => PolynomialConfig::MinimumJerk {
                    x0: needed(self.x0_m, "x0_m")?,
                    x1: needed(self.x1_m, "x1_m")?,
                    duration,
                },
            })
        }

        fn of(config: PolynomialConfig<T>) -> Self {
            let none = Self {
                kind: Kind::Cubic,
                x0_m: None,
                v0_m_s: None,
                x1_m: None,
                v1_m_s: None,
                start: None,
                end: None,
                duration_s: T::zero(),
            };
            match config {
                PolynomialConfig::Cubic { x0, v0, x1, v1, duration } => Self {
                    x0_m: Some(x0),
                    v0_m_s: Some(v0),
                    x1_m: Some(x1),
                    v1_m_s: Some(v1),
                    duration_s: duration,
                    ..none
                },
                PolynomialConfig::Quintic { start, end, duration } => Self {
                    kind: Kind::Quintic,
                    start: Some(StateFile::of(start)),
                    end: Some(StateFile::of(end)),
                    duration_s: duration,
                    ..none
                },
                PolynomialConfig::MinimumJerk { x0, x1, duration } => Self {
                    kind: Kind::MinimumJerk,
                    x0_m: Some(x0),
                    x1_m: Some(x1),
                    duration_s: duration,
                    ..none
                },
            }
        }
    }

    /// The value of the key `key` of the constructor, which the table must give.
    fn needed<X, E: serde::de::Error>(value: Option<X>, key: &'static str) -> Result<X, E> {
        value.ok_or_else(|| E::missing_field(key))
    }

    impl<T: Scalar + Serialize> Serialize for PolynomialConfig<T> {
        fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
            PolynomialFile::of(*self).serialize(serializer)
        }
    }

    impl<'de, T: Scalar + Deserialize<'de>> Deserialize<'de> for PolynomialConfig<T> {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            let config = PolynomialFile::<T>::deserialize(deserializer)?.config()?;
            config.build().map(|_| config).map_err(D::Error::custom)
        }
    }
}
