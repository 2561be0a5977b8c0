//! Scalar helpers of the controllers (the scalar trait itself is [`stiction_core::Real`]).

use crate::Real;

/// Whether `value` is NaN (the only value not ordered against itself).
#[inline]
pub(crate) fn is_nan<T: Real>(value: T) -> bool {
    value.partial_cmp(&value).is_none()
}
