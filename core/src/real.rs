//! The scalar types the crates run on, and the sign function they share.

use nalgebra::RealField;

/// A real scalar every stiction crate runs on: `f32` (typical on a microcontroller FPU) or `f64`.
///
/// The trait is sealed: the numerical choices made in the crates (thresholds, series cut-offs,
/// rounding bounds in the tests) only ever meet IEEE binary32 or binary64 arithmetic, and every
/// law is tested for exactly these two types.
pub trait Real: RealField + Copy + Default + sealed::Sealed {
    /// The value as an `f64` (exact for both types); used to report numbers in errors.
    fn to_f64(self) -> f64;
}

impl Real for f32 {
    #[inline]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
}

impl Real for f64 {
    #[inline]
    fn to_f64(self) -> f64 {
        self
    }
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// An `f64` constant in the scalar type (rounded to nearest for `f32`).
#[inline]
#[must_use]
pub fn lit<T: Real>(value: f64) -> T {
    nalgebra::convert(value)
}

/// The sign of `x`: `+1`, `-1`, and `0` at exactly zero (unlike `signum`, which gives `±1` for
/// `±0`). NaN maps to `0`.
#[inline]
#[must_use]
pub fn sign<T: Real>(x: T) -> T {
    sign_beyond(x, T::zero())
}

/// `+1` above `band`, `-1` below `-band`, `0` in between (a dead band of half-width `band >= 0`).
#[inline]
#[must_use]
pub fn sign_beyond<T: Real>(x: T, band: T) -> T {
    if x > band {
        T::one()
    } else if x < -band {
        -T::one()
    } else {
        T::zero()
    }
}
