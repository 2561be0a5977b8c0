//! The sampling trait shared by every generator, and the velocity-reversal events.

use crate::{Sample, Scalar, Value};

/// A reference trajectory: sampled at any time `t` (s) into position, velocity and acceleration.
///
/// Every trajectory starts at `t = 0`. Before that it holds its start state at rest; after
/// [`duration`](Trajectory::duration) it holds its end state (a point-to-point move rests at its
/// target). Periodic paths have no end and return `None`. `sample` never panics, never
/// allocates, and returns finite values for any finite `t`.
pub trait Trajectory {
    /// The scalar type, `f32` or `f64`.
    type Scalar: Scalar;
    /// What the trajectory carries: the scalar itself for one axis, an `SVector` for a path.
    type Point: Value<Scalar = Self::Scalar>;

    /// The state at time `t` (s).
    fn sample(&self, t: Self::Scalar) -> Sample<Self::Point>;

    /// The time (s) after which the state stays constant, or `None` for an endless path.
    fn duration(&self) -> Option<Self::Scalar>;
}

/// The velocity-reversal events of a trajectory, component by component.
///
/// A *reversal* of component `i` is an instant at which the sign of that component of the
/// command velocity changes. Stretches of zero velocity (rest, dwells) keep the last nonzero
/// sign, so one physical reversal is one event:
///
/// - when the velocity passes through zero, the event is the zero crossing;
/// - when it rests at zero in between (a move, a dwell, a move back), the event is the instant
///   it leaves zero with the opposite sign (the start of the return move);
/// - leaving rest for the first time is not a reversal.
///
/// This matches the convention of a reversed-integral controller that holds the last nonzero
/// sign of the command velocity. The times are computed analytically (closed form, or a
/// bisection to the resolution of the scalar where the inverse has no closed form), not by
/// sampling.
pub trait Reversals: Trajectory {
    /// The reversal times (s) of component `component` that lie in the closed interval
    /// `[t0, t1]`, in increasing order. A scalar trajectory has the single component 0; a
    /// component that does not exist has no reversals. The iterator does not allocate.
    fn reversals(
        &self,
        component: usize,
        t0: Self::Scalar,
        t1: Self::Scalar,
    ) -> impl Iterator<Item = Self::Scalar>;
}
