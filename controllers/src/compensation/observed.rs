//! The bookkeeping both observers share ([`Observed`]): their own state, the latest
//! compensation, and the restart after an overflow.

use crate::Real;

/// An observer's own state `S`, the compensation (U) it returned last, and whether the latest
/// sample restarted it after an overflow ([`Compensator::recovered`](super::Compensator::recovered)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Observed<S, T> {
    /// The observer's own state.
    pub(super) state: S,
    /// The latest compensation, U.
    pub(super) last: T,
    /// Whether the latest sample restarted the observer after an overflow.
    pub(super) recovered: bool,
}

impl<S, T: Real> Observed<S, T> {
    /// `initial`, with no compensation yet.
    pub(super) fn new(initial: S) -> Self {
        Self { state: initial, last: T::zero(), recovered: false }
    }

    /// Keeps `next` and returns `command` when this sample's results are `finite`. Otherwise
    /// extreme finite samples overflowed the state: restarts from `initial` (as after a reset)
    /// and returns that zero compensation, rather than keep a state that every later sample
    /// would overflow again.
    #[inline]
    pub(super) fn commit(&mut self, finite: bool, next: S, command: T, initial: S) -> T {
        *self = if finite {
            Self { state: next, last: command, recovered: false }
        } else {
            Self { recovered: true, ..Self::new(initial) }
        };
        self.last
    }
}
