//! The interface every single-axis law implements.

use crate::{Measurement, Output, Period, Real, Reference};

/// A single-axis feedback law, sampled at a fixed or varying period.
///
/// Implemented by [`Pid`](crate::Pid), [`ReversedPid`](crate::ReversedPid) and
/// [`SlotineLi`](crate::SlotineLi); generic code (a closed-loop simulation, a multi-axis drive)
/// holds any of them behind this trait.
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
    /// Runs one sample: `period` is the time since the previous sample.
    fn step(
        &mut self,
        reference: &Reference<T>,
        measurement: &Measurement<T>,
        period: Period<T>,
    ) -> Output<T>;

    /// Clears all dynamic state (integrators, filters, estimates) back to how it was built.
    fn reset(&mut self);
}
