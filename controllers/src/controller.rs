//! The interface every single-axis law implements.

use crate::{Measurement, Output, Real, Reference, signal::skipped};

/// A single-axis feedback law, sampled at the one period it was built for.
///
/// The period is not an argument of the step: each law takes it once, when it is built
/// (`Pid::new(config, period)`), and computes what depends on it then, so that the loop that
/// samples the law is the one owner of its period.
///
/// Implemented by [`Pid`](crate::Pid), [`ReversedPid`](crate::ReversedPid),
/// [`DwellReversedPid`](crate::DwellReversedPid),
/// [`SlotineLi`](crate::SlotineLi), [`Compensated`](crate::Compensated) and
/// [`AnyLaw`](crate::AnyLaw) (any of them, chosen at run time), and by the relay
/// [`Autotuner`](crate::autotune::Autotuner) that tunes a PID in the loop; generic code (a
/// closed-loop simulation, a multi-axis drive) holds any of them behind this trait.
///
/// Contract, shared by every implementation:
/// - the step never panics and never allocates;
/// - finite inputs never produce a NaN command or state; if extreme finite inputs (or gains)
///   would overflow a state term, that term restarts from its value after a reset and the
///   output reports it ([`Output::recovered`](crate::Output::recovered)), so a controller never
///   stays frozen on an overflowed state; a command that would overflow is replaced by the
///   previous one;
/// - a sample with a non-finite reference or measurement is ignored: the controller holds its last
///   output and leaves its state untouched, so the next finite sample continues normally.
pub trait Controller<T: Real> {
    /// Runs one sample, one period (the law's own) after the previous one.
    fn step(&mut self, reference: &Reference<T>, measurement: &Measurement<T>) -> Output<T>;

    /// Clears all dynamic state (integrators, filters, estimates) back to how it was built.
    fn reset(&mut self);
}

pub(crate) use law::Law;

/// The laws of this crate as [`Controller`] runs them: each one provides its sample and its last
/// output (and may provide a fast path), and the rule every step applies (a sample with a
/// non-finite input is skipped) has one home, the [`Controller`] implementation for every
/// [`Law`]. Not nameable outside the crate.
mod law {
    use crate::{Measurement, Output, Real, Reference};

    /// A law of this crate: what [`Controller`](super::Controller) needs of it. The scalar is an
    /// associated type, not a parameter, so that no other crate could implement `Law` for a type
    /// of a third one, which would keep that crate's own generic `Controller` impls from
    /// coexisting with the one for every `Law`.
    pub trait Law {
        /// The scalar the law computes in.
        type Scalar: Real;

        /// The output of the latest sample (the default output after a reset): what a skipped
        /// sample returns again.
        fn last(&self) -> Output<Self::Scalar>;

        /// One sample whose inputs are all finite, the reference `r` and the measurement `m`
        /// (the laws' notation), one period after the previous one: advances the state, returns
        /// the output.
        fn sample(
            &mut self,
            r: &Reference<Self::Scalar>,
            m: &Measurement<Self::Scalar>,
        ) -> Output<Self::Scalar>;

        /// Back to the state after construction.
        fn clear(&mut self);

        /// The output of a sample the law answers before the rule of the skipped sample is
        /// applied, or `None` (the default), with the state untouched, to leave the sample to
        /// that rule and [`sample`](Self::sample). For a fast path that tests every input itself,
        /// in the one test it makes of its results, which is cheaper than testing them first.
        #[inline]
        fn fast(
            &mut self,
            _r: &Reference<Self::Scalar>,
            _m: &Measurement<Self::Scalar>,
        ) -> Option<Output<Self::Scalar>> {
            None
        }
    }
}

impl<T: Real, L: Law<Scalar = T>> Controller<T> for L {
    // Inlined, with each law's sample, so that a caller's loop makes no call per sample.
    #[inline]
    fn step(&mut self, reference: &Reference<T>, measurement: &Measurement<T>) -> Output<T> {
        if let Some(output) = self.fast(reference, measurement) {
            output
        } else if skipped(reference, measurement) {
            self.last()
        } else {
            self.sample(reference, measurement)
        }
    }

    fn reset(&mut self) {
        self.clear();
    }
}
