//! Streaming fine interpolation of a coarsely sampled trajectory.
//!
//! In the paper's experiments (Section 6) the trajectory and the kinematics are computed every
//! 8 ms and the control runs every 1 ms, each joint's command interpolated in between. An interpolator here is
//! fed one coarse sample per coarse period `h` ([`push`](LinearInterpolator::push)) and asked,
//! at each fine tick, for the state at a `fraction` in `[0, 1]` of the current coarse interval
//! ([`FineInterpolator::sample`]): position, and the interpolant's own velocity and
//! acceleration. Pushing and sampling never allocate and never panic; the point can be a scalar
//! or an `SVector` (for instance six joints at once).
//!
//! The interpolant spans samples already pushed, so it lags the newest one by
//! [`delay`](FineInterpolator::delay): at fraction `u` the output stands for the time
//! `t_newest - delay + u h`. A reference known in advance cancels the lag by pushing the sample
//! for `t + delay` at time `t`.
//!
//! | scheme | delay | continuity | position error | velocity error |
//! |---|---|---|---|---|
//! | [`LinearInterpolator`] | `h` | C0 | `h^2/8 M2` | `h/2 M2` |
//! | [`CatmullRomInterpolator`] | `2 h` | C1 | `h^3/24 M3 + h^4/384 M4` | |
//! | [`HermiteInterpolator`] | `h` | C1 | `h^4/384 M4` | |
//!
//! `Mk` is the largest magnitude of the k-th derivative of the sampled trajectory over the
//! samples involved. The Hermite bound is the classical one for cubic Hermite interpolation with
//! exact slopes. Catmull-Rom is the same cubic with the central-difference slopes
//! `(x_{k+1} - x_{k-1}) / 2h`, whose error is at most `h^2/6 M3`; weighted by the Hermite slope
//! basis, whose magnitudes add up to `s (1 - s) <= 1/4` times `h`, that adds `h^3/24 M3`. The
//! linear interpolant's acceleration is zero inside an interval (the velocity jumps at the
//! coarse samples); the cubic ones have a continuous velocity, and an acceleration that is linear
//! inside an interval and jumps at the coarse samples.
//!
//! For the paper's numbers (1.5 mm circle, h = 8 ms) at 1 revolution per second the bounds are
//! 0.47 um (linear), 8 nm (Catmull-Rom) and 0.025 nm (Hermite), all below the 5 um sensor
//! resolution.

use crate::ConfigError;
use crate::error::finite;
use nalgebra::RealField;
use stiction_core::Period;
use stiction_core::validate::derived;

use crate::scalar::{lit, one, zero};
use crate::{Sample, Value};

/// A streaming interpolator between coarse samples; see the [module documentation](self).
pub trait FineInterpolator {
    /// The interpolated value (a scalar or an `SVector`).
    type Point: Value;

    /// The interpolant at `fraction` (clamped to `[0, 1]`; NaN counts as 0) of the current
    /// coarse interval: position, velocity (per second) and acceleration (per second squared).
    fn sample(&self, fraction: <Self::Point as Value>::Scalar) -> Sample<Self::Point>;

    /// The coarse period `h` (s).
    fn coarse_period(&self) -> <Self::Point as Value>::Scalar;

    /// How far the interpolated output lags the newest pushed sample (s).
    fn delay(&self) -> <Self::Point as Value>::Scalar;
}

/// The cubic `a + b u + c u^2 + d u^3` in the fraction `u` of a coarse interval of length `h`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Cubic<P: Value> {
    coefficients: [P; 4],
    period: P::Scalar,
    inverse_period: P::Scalar,
}

impl<P: Value> Cubic<P> {
    fn new(period: P::Scalar, initial: P) -> Result<Self, ConfigError> {
        let period = Period::named("coarse_period", period)?.seconds();
        let inverse_period = one::<P::Scalar>() / period;
        // The acceleration scales by the squared rate, which overflows for periods below about
        // 1e-154 s (f64): even at rest it would be 0 * inf = NaN.
        derived("coarse_period", period, inverse_period * inverse_period)?;
        let initial = finite("initial", initial)?;
        Ok(Self {
            coefficients: [initial, P::zeros(), P::zeros(), P::zeros()],
            period,
            inverse_period,
        })
    }

    fn sample(&self, fraction: P::Scalar) -> Sample<P> {
        let (zero, one) = (zero::<P::Scalar>(), one::<P::Scalar>());
        let u = if fraction >= zero { fraction.min(one) } else { zero };
        let [a, b, c, d] = self.coefficients;
        let (two, three) = (lit::<P::Scalar>(2.0), lit::<P::Scalar>(3.0));
        let k = self.inverse_period;
        Sample {
            position: a + (b + (c + d.scale(u)).scale(u)).scale(u),
            velocity: (b + (c.scale(two) + d.scale(three * u)).scale(u)).scale(k),
            acceleration: (c.scale(two) + d.scale(lit::<P::Scalar>(6.0) * u)).scale(k * k),
        }
    }
}

macro_rules! impl_fine_interpolator {
    ($type:ident, $delay_periods:expr) => {
        impl<P: Value> FineInterpolator for $type<P> {
            type Point = P;

            fn sample(&self, fraction: P::Scalar) -> Sample<P> {
                self.cubic.sample(fraction)
            }

            fn coarse_period(&self) -> P::Scalar {
                self.cubic.period
            }

            fn delay(&self) -> P::Scalar {
                self.cubic.period * lit($delay_periods)
            }
        }
    };
}

/// Straight lines between the last two coarse samples: delay `h`, position error at most
/// `h^2/8 M2`, velocity constant in each interval (error at most `h/2 M2`), acceleration zero.
///
/// ```
/// use stiction_trajectories::{FineInterpolator, LinearInterpolator};
/// let mut joint = LinearInterpolator::new(0.008, 0.0_f64)?;
/// joint.push(8e-6); // the next coarse sample, 8 ms later
/// let mid = joint.sample(0.5);
/// assert_eq!(mid.position, 4e-6);
/// assert!((mid.velocity - 1e-3).abs() < 1e-15);
/// # Ok::<(), stiction_trajectories::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearInterpolator<P: Value> {
    last: P,
    cubic: Cubic<P>,
}

impl<P: Value> LinearInterpolator<P> {
    /// An interpolator for coarse samples every `coarse_period` (s, positive), resting at
    /// `initial` until samples arrive.
    ///
    /// # Errors
    ///
    /// A coarse period that is not positive and finite, or a non-finite initial value.
    pub fn new(coarse_period: P::Scalar, initial: P) -> Result<Self, ConfigError> {
        Ok(Self { last: initial, cubic: Cubic::new(coarse_period, initial)? })
    }

    /// Start the next coarse interval, which ends at `position`.
    pub fn push(&mut self, position: P) {
        self.cubic.coefficients = [self.last, position - self.last, P::zeros(), P::zeros()];
        self.last = position;
    }
}

impl_fine_interpolator!(LinearInterpolator, 1.0);

/// The Catmull-Rom cubic through the four newest coarse samples, interpolating between the
/// second- and third-newest: delay `2 h` (one coarse sample of look-ahead beyond linear),
/// continuous velocity, position error at most `h^3/24 M3 + h^4/384 M4`.
///
/// ```
/// use nalgebra::SVector;
/// use stiction_trajectories::{CatmullRomInterpolator, FineInterpolator};
/// // Six joints at once, coarse period 8 ms.
/// let mut joints = CatmullRomInterpolator::new(0.008, SVector::<f64, 6>::zeros())?;
/// joints.push(SVector::repeat(1e-6));
/// let command = joints.sample(0.125); // 1 ms into the interval
/// assert!(command.position.iter().all(|q| q.is_finite()));
/// # Ok::<(), stiction_trajectories::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CatmullRomInterpolator<P: Value> {
    /// The four newest samples, oldest first.
    history: [P; 4],
    cubic: Cubic<P>,
}

impl<P: Value> CatmullRomInterpolator<P> {
    /// An interpolator for coarse samples every `coarse_period` (s, positive), resting at
    /// `initial` until samples arrive (the history is filled with it).
    ///
    /// # Errors
    ///
    /// A coarse period that is not positive and finite, or a non-finite initial value.
    pub fn new(coarse_period: P::Scalar, initial: P) -> Result<Self, ConfigError> {
        Ok(Self { history: [initial; 4], cubic: Cubic::new(coarse_period, initial)? })
    }

    /// Push the newest coarse sample; the interval between the previous two becomes current.
    pub fn push(&mut self, position: P) {
        let [_, x0, x1, x2] = self.history;
        self.history = [x0, x1, x2, position];
        let [x0, x1, x2, x3] = self.history;
        let k = lit::<P::Scalar>;
        self.cubic.coefficients = [
            x1,
            (x2 - x0).scale(k(0.5)),
            x0 - x1.scale(k(2.5)) + x2.scale(k(2.0)) - x3.scale(k(0.5)),
            (x1 - x2).scale(k(1.5)) + (x3 - x0).scale(k(0.5)),
        ];
    }
}

impl_fine_interpolator!(CatmullRomInterpolator, 2.0);

/// The cubic Hermite interpolant between the last two coarse samples with their velocities:
/// delay `h`, continuous velocity, position error at most `h^4/384 M4`. Use it when the coarse
/// computation provides velocities (for joints, from the Jacobian).
///
/// ```
/// use stiction_trajectories::{FineInterpolator, HermiteInterpolator};
/// let mut joint = HermiteInterpolator::new(0.008, 0.0_f64)?;
/// joint.push(8e-6, 1e-3); // position (m) and velocity (m/s) of the next coarse sample
/// assert!((joint.sample(1.0).position - 8e-6).abs() < 1e-18);
/// # Ok::<(), stiction_trajectories::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HermiteInterpolator<P: Value> {
    last: (P, P),
    cubic: Cubic<P>,
}

impl<P: Value> HermiteInterpolator<P> {
    /// An interpolator for coarse samples every `coarse_period` (s, positive), resting at
    /// `initial` until samples arrive.
    ///
    /// # Errors
    ///
    /// A coarse period that is not positive and finite, or a non-finite initial value.
    pub fn new(coarse_period: P::Scalar, initial: P) -> Result<Self, ConfigError> {
        Ok(Self { last: (initial, P::zeros()), cubic: Cubic::new(coarse_period, initial)? })
    }

    /// Start the next coarse interval, which ends at `position` with `velocity` (per second).
    pub fn push(&mut self, position: P, velocity: P) {
        let (x0, v0) = self.last;
        let h = self.cubic.period;
        let (m0, m1) = (v0.scale(h), velocity.scale(h));
        let k = lit::<P::Scalar>;
        let d = position - x0;
        self.cubic.coefficients =
            [x0, m0, d.scale(k(3.0)) - m0.scale(k(2.0)) - m1, m0 + m1 - d.scale(k(2.0))];
        self.last = (position, velocity);
    }
}

impl_fine_interpolator!(HermiteInterpolator, 1.0);
