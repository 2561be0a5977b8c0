//! Friction compensators from the literature, the baselines the reversed integral is compared
//! against, and the wrapper that adds any of them to any feedback law.
//!
//! A [`Compensator`] produces, each sample, a command (in the command unit `U`) that cancels some
//! of the friction or disturbance the feedback would otherwise have to fight:
//!
//! | compensator | what it adds | needs |
//! | --- | --- | --- |
//! | [`FrictionFeedforward`] | `(m̂ x_d'' + F̂(v)) / K_t` from a [`FrictionMap`] | a friction model |
//! | [`DisturbanceObserver`] | `d̂ / K_t`, `d̂ = Q(s)(K_t u - M_n x'')`, `Q = g/(s+g)` (Ohnishi) | mass, `K_t` |
//! | [`LuGreObserver`] | `F̂ / K_t` from an observed LuGre bristle state (Canudas de Wit et al. 1995) | a LuGre model |
//! | [`Dither`] | `A sin(2π f t)` | amplitude, frequency |
//!
//! [`Compensated`] adds a compensator to any [`Controller`] and is itself a controller, so
//! compensators stack (`Compensated<T, Compensated<T, Pid<T>, DisturbanceObserver<T>>,
//! Dither<T>>`). A compensator is not a controller on its own: [`Compensated::alone`] (over
//! [`NoFeedback`]) makes one whose command is the compensation alone (pure feed-forward, or an
//! observer closing its own loop).
//!
//! Forces are in N, masses in kg and the force constant `K_t` in N/U (N/A for a current-driven
//! voice coil): the compensators convert to command units themselves, so their parameters are
//! the ones a datasheet or an identification experiment gives.
//!
//! ```
//! use stiction_controllers::*;
//!
//! // A PID with Coulomb-friction feed-forward for the paper's coil (0.8 N/A, 0.4 N of friction).
//! let h = Period::new(1e-3)?;
//! let pid = Pid::new(PidConfig::new(2600.0, 1.1e5, 20.7), h)?;     // A/m, A/(m s), A s/m
//! let feedforward = FrictionFeedforward::new(FeedforwardConfig::new(
//!     FrictionMap::coulomb(0.4, 0.0), // F_c in N, F_v in N s/m
//!     0.8,                            // K_t, N/A
//! ))?;
//! let mut law = Compensated::new(pid, feedforward, Limits::symmetric(3.0)?); // ±3 A
//! // On target and moving forward: the feed-forward alone drives 0.4 N / 0.8 N/A = 0.5 A.
//! let out = law.step(&Reference::new(0.0, 1e-3, 0.0), &Measurement::new(0.0, 1e-3));
//! assert_eq!(out.command, 0.5);
//! assert_eq!(out.terms.feedforward, 0.5);
//! # Ok::<(), ConfigError>(())
//! ```

mod any;
mod dither;
mod feedforward;
mod lugre;
mod map;
mod observed;
mod observer;

pub use any::AnyCompensator;
pub use dither::{Dither, DitherConfig};
pub use feedforward::{FeedforwardConfig, FrictionFeedforward};
pub use lugre::{LuGreObserver, LuGreObserverConfig};
pub use map::FrictionMap;
pub use observer::{DisturbanceObserver, DisturbanceObserverConfig};

use crate::{
    ConfigError, Controller, Law, Limits, Measurement, Output, Real, Reference, Terms,
    signal::skipped, validate::finite_rate,
};

/// Checks a force constant `K_t` (N/U): positive, and with a finite reciprocal, since every
/// compensator divides its force by it to get a command.
fn force_constant<T: Real>(value: T) -> Result<T, ConfigError> {
    finite_rate("force_constant", value)
}

/// A friction or disturbance compensator: per sample, a command (U) to add to a feedback law's.
///
/// Contract, as for controllers: `compensate` never panics or allocates, turns finite inputs into
/// a finite compensation, and ignores a sample with a non-finite input, `applied` included,
/// whether it uses that input or not: it returns the last compensation and keeps its state, as a
/// [`Controller`] skips such a sample, so the next finite sample continues as if it had never
/// come (a dither does not advance its phase on it either).
///
/// A compensator is not a [`Controller`]: it is told the applied command, which only the loop it
/// is added to knows, and a feedback law's `step` has no such input. [`Compensated`] is the
/// controller; [`Compensated::alone`] runs a compensator without feedback.
pub trait Compensator<T: Real> {
    /// Runs one sample, one period (the one the compensator was built for) after the previous
    /// one, and returns the compensation, U.
    ///
    /// `applied` is the total command (U) applied over the previous period, after the output
    /// limits: what the actuator actually received, which an observer needs to attribute the
    /// measured motion to the command or to a disturbance.
    fn compensate(
        &mut self,
        reference: &Reference<T>,
        measurement: &Measurement<T>,
        applied: T,
    ) -> T;

    /// The compensation returned by the latest [`compensate`](Self::compensate), U (zero after
    /// construction and reset).
    fn compensation(&self) -> T;

    /// Clears all dynamic state back to how it was built.
    fn reset(&mut self);

    /// Whether the latest [`compensate`](Self::compensate) recovered from an overflow: it reset
    /// a state that would have become non-finite, as [`Output::recovered`] describes. `false`
    /// for compensators without state.
    fn recovered(&self) -> bool {
        false
    }
}

pub(crate) use sampled::Sampled;

/// The compensators of this crate as [`Compensator`] runs them: each one provides its sample,
/// its latest compensation and its reset, and the rule every `compensate` applies (a sample with
/// a non-finite input is skipped) has one home, the [`Compensator`] implementation for every
/// [`Sampled`], as [`Law`] is the one for the controllers. Not nameable outside the crate.
mod sampled {
    use crate::{Measurement, Real, Reference};

    /// A compensator of this crate: what [`Compensator`](super::Compensator) needs of it (the
    /// scalar an associated type, for the reason [`Law`](crate::Law) gives).
    pub trait Sampled {
        /// The scalar the compensator computes in.
        type Scalar: Real;

        /// The compensation of the latest sample (zero after a reset), U: what a skipped sample
        /// returns again.
        fn last(&self) -> Self::Scalar;

        /// One sample whose inputs, `applied` included, are all finite (the arguments of
        /// [`compensate`](super::Compensator::compensate)): advances the state, returns the
        /// compensation.
        fn sample(
            &mut self,
            r: &Reference<Self::Scalar>,
            m: &Measurement<Self::Scalar>,
            applied: Self::Scalar,
        ) -> Self::Scalar;

        /// Back to the state after construction.
        fn clear(&mut self);

        /// Whether the latest sample restarted the state after an overflow (see
        /// [`Compensator::recovered`](super::Compensator::recovered)); `false` by default.
        fn restarted(&self) -> bool {
            false
        }
    }
}

impl<T: Real, K: Sampled<Scalar = T>> Compensator<T> for K {
    #[inline]
    fn compensate(
        &mut self,
        reference: &Reference<T>,
        measurement: &Measurement<T>,
        applied: T,
    ) -> T {
        if skipped(reference, measurement) || !applied.is_finite() {
            self.last()
        } else {
            self.sample(reference, measurement, applied)
        }
    }

    fn compensation(&self) -> T {
        self.last()
    }

    fn reset(&mut self) {
        self.clear();
    }

    fn recovered(&self) -> bool {
        self.restarted()
    }
}

/// A feedback law `C` plus a compensator `K`, usable as one [`Controller`].
///
/// Each sample the feedback runs first, then the compensator (given the total command applied
/// over the previous period); the command is their sum clamped to `output_limits`. The
/// compensation is reported in [`Terms::feedforward`] (added to the feedback's own feed-forward),
/// so the terms still add up to the unlimited command.
///
/// Limits: the sum is clamped to this wrapper's `output_limits` (the actuator's range). The inner
/// controller keeps its own limits and anti-windup, which only see the feedback part; give it the
/// same limits so that its integrator cannot wind up beyond the actuator's range on its own. When
/// only the sum saturates, [`Output::saturated`] reports it but the inner integrator keeps
/// integrating: with compensation small against the range (friction of 0.4 N on a 2.4 N coil)
/// that window is short.
///
/// ```
/// use stiction_controllers::*;
/// let h = Period::new(1e-3)?;
/// let pid = Pid::new(PidConfig::new(1000.0, 0.0, 0.0), h)?; // A/m
/// let dither = Dither::new(DitherConfig::new(0.2, 250.0), h)?; // 0.2 A at 250 Hz
/// let mut law = Compensated::new(pid, dither, Limits::symmetric(1.0)?);
/// let at_rest = Measurement::new(0.0, 0.0);
/// // 1 mm of error asks for 1 A; the dither's quarter-period sample adds 0.2 A, clipped at 1 A.
/// law.step(&Reference::setpoint(1e-3), &at_rest); // dither phase 0: adds 0
/// let out = law.step(&Reference::setpoint(1e-3), &at_rest);
/// assert!(out.saturated && out.command == 1.0);
/// # Ok::<(), ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compensated<T, C, K> {
    controller: C,
    compensator: K,
    output_limits: Limits<T>,
    last: Output<T>,
}

impl<T: Real, K: Compensator<T>> Compensated<T, NoFeedback, K> {
    /// `compensator` without feedback: its compensation is the command, unlimited, and the
    /// applied command it is told is its own previous compensation.
    #[must_use]
    pub fn alone(compensator: K) -> Self {
        Self::new(NoFeedback, compensator, Limits::unbounded())
    }
}

impl<T: Real, C: Controller<T>, K: Compensator<T>> Compensated<T, C, K> {
    /// `controller` plus `compensator`, their sum clamped to `output_limits` (U).
    #[must_use]
    pub fn new(controller: C, compensator: K, output_limits: Limits<T>) -> Self {
        Self { controller, compensator, output_limits, last: Output::default() }
    }

    /// The feedback law.
    #[must_use]
    pub fn controller(&self) -> &C {
        &self.controller
    }

    /// The compensator.
    #[must_use]
    pub fn compensator(&self) -> &K {
        &self.compensator
    }

    /// The limits of the summed command, U.
    #[must_use]
    pub fn output_limits(&self) -> Limits<T> {
        self.output_limits
    }

    /// The feedback law and the compensator, taken apart.
    #[must_use]
    pub fn into_parts(self) -> (C, K) {
        (self.controller, self.compensator)
    }
}

impl<T: Real, C: Controller<T>, K: Compensator<T>> Law for Compensated<T, C, K> {
    type Scalar = T;

    fn last(&self) -> Output<T> {
        self.last
    }

    fn sample(&mut self, r: &Reference<T>, m: &Measurement<T>) -> Output<T> {
        let feedback = self.controller.step(r, m);
        let compensation = self.compensator.compensate(r, m, self.last.command);
        let terms =
            Terms { feedforward: feedback.terms.feedforward + compensation, ..feedback.terms };
        let unlimited = feedback.command + compensation;
        // Finite parts can still overflow when added: `limited` never hands out an infinite one.
        let recovered = feedback.recovered || self.compensator.recovered();
        let output =
            Output::limited(terms, unlimited, &self.output_limits, self.last.command, recovered);
        self.last = Output { saturated: output.saturated || feedback.saturated, ..output };
        self.last
    }

    fn clear(&mut self) {
        self.controller.reset();
        self.compensator.reset();
        self.last = Output::default();
    }
}

/// The feedback law that commands nothing (every term zero), for [`Compensated::alone`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct NoFeedback;

impl<T: Real> Controller<T> for NoFeedback {
    fn step(&mut self, _: &Reference<T>, _: &Measurement<T>) -> Output<T> {
        Output::default()
    }

    fn reset(&mut self) {}
}
