//! The mechanical state of one axis.

/// Position and velocity of a moving mass.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State<T> {
    /// Position (m).
    pub position: T,
    /// Velocity (m/s).
    pub velocity: T,
}
