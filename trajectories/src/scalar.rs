//! The scalar types (`f32`, `f64`) and the values a trajectory can carry (scalars and fixed-size
//! vectors).

use core::fmt::Debug;
use core::ops::{Add, Sub};

use nalgebra::SVector;

use crate::Real;

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
    impl<T: super::Scalar, const N: usize> Sealed for nalgebra::SVector<T, N> {}
}

/// The scalar of a trajectory: a [`Real`] (`f32` or `f64`) that is also a one-dimensional
/// [`Value`], so a scalar axis is simply a trajectory whose point type is `T`.
///
/// This adds nothing to the shared [`Real`] but that link; it exists because the crate's generic
/// code needs to use its scalar as a point.
pub trait Scalar: Real + Value<Scalar = Self> {}

impl Scalar for f32 {}
impl Scalar for f64 {}

/// What a trajectory or an interpolator carries: a scalar `T` or a vector `SVector<T, N>`
/// (a Cartesian point, a pose as a 6-vector, or several joints at once).
///
/// Only the vector-space operations that interpolation and straight-line moves need. Sealed:
/// implemented for `f32`, `f64` and `SVector<T, N>` with `T` one of them.
pub trait Value:
    Copy + Debug + PartialEq + Add<Output = Self> + Sub<Output = Self> + sealed::Sealed
{
    /// The scalar type of the components.
    type Scalar: Scalar;
    /// The number of components (1 for a scalar).
    const DIM: usize;
    /// The zero value.
    fn zeros() -> Self;
    /// The value multiplied by the scalar `k`.
    #[must_use]
    fn scale(self, k: Self::Scalar) -> Self;
    /// Component `i`, or zero when `i >= DIM`.
    fn component(&self, i: usize) -> Self::Scalar;
    /// The Euclidean norm (the absolute value of a scalar).
    fn euclidean_norm(&self) -> Self::Scalar;
    /// Whether every component is finite (neither infinite nor NaN).
    fn all_finite(&self) -> bool;
}

macro_rules! impl_scalar_value {
    ($t:ty) => {
        impl Value for $t {
            type Scalar = $t;
            const DIM: usize = 1;
            fn zeros() -> Self {
                0.0
            }
            fn scale(self, k: Self) -> Self {
                self * k
            }
            fn component(&self, i: usize) -> Self {
                if i == 0 { *self } else { 0.0 }
            }
            fn euclidean_norm(&self) -> Self {
                self.abs()
            }
            fn all_finite(&self) -> bool {
                self.is_finite()
            }
        }
    };
}
impl_scalar_value!(f32);
impl_scalar_value!(f64);

impl<T: Scalar, const N: usize> Value for SVector<T, N> {
    type Scalar = T;
    const DIM: usize = N;
    fn zeros() -> Self {
        SVector::zeros()
    }
    fn scale(self, k: T) -> Self {
        self * k
    }
    fn component(&self, i: usize) -> T {
        self.get(i).copied().unwrap_or_else(T::zero)
    }
    fn euclidean_norm(&self) -> T {
        self.norm()
    }
    fn all_finite(&self) -> bool {
        self.iter().all(|x| x.is_finite())
    }
}

pub(crate) use stiction_core::lit;

/// Zero of the scalar type (callable where the scalar is an associated type).
#[inline]
pub(crate) fn zero<T: Scalar>() -> T {
    T::zero()
}

/// One of the scalar type.
#[inline]
pub(crate) fn one<T: Scalar>() -> T {
    T::one()
}
