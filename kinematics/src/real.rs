//! What the kinematics add to the shared scalar trait [`stiction_core::Real`].

use crate::Real;

/// The default tolerance of forward kinematics on the joint residual (m), by precision.
///
/// For `f64`, `1e-12` m: some four orders of magnitude above the rounding noise of the joint
/// coordinates of a mechanism 0.1 m across. For `f32`, `1e-6` m: about ten times its rounding
/// noise, and still well below the 5 um resolution of the paper's position sensors.
#[must_use]
pub fn default_tolerance<T: Real>() -> T {
    // The sealed scalar is f32 or f64: tell them apart by their machine epsilon.
    if T::default_epsilon() > lit(1e-10) { lit(1e-6) } else { lit(1e-12) }
}

pub(crate) use stiction_core::lit;

/// Converts an angle in degrees (an `f64` constant) into radians of the scalar type.
#[inline]
pub(crate) fn deg<T: Real>(degrees: f64) -> T {
    lit(degrees.to_radians())
}
