//! Strategies over `f64` by class of value, for properties that must hold bit for bit across the
//! whole finite range (subnormals and huge values included), and one of ordinary values.

use proptest::num::f64::{NEGATIVE, NORMAL, POSITIVE, SUBNORMAL, ZERO};
use proptest::strategy::Strategy;

/// Every finite `f64`.
pub fn finite() -> impl Strategy<Value = f64> {
    POSITIVE | NEGATIVE | ZERO | NORMAL | SUBNORMAL
}

/// Every finite `f64` `>= 0`.
pub fn non_negative() -> impl Strategy<Value = f64> {
    POSITIVE | ZERO | NORMAL | SUBNORMAL
}

/// Every finite `f64` `> 0`.
pub fn positive() -> impl Strategy<Value = f64> {
    POSITIVE | NORMAL | SUBNORMAL
}

/// Ordinary positive values, for parameters with derived quantities that must stay finite.
pub fn moderate() -> impl Strategy<Value = f64> {
    1e-6..1e6
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn finite_values_are_finite(x in finite()) {
            prop_assert!(x.is_finite());
        }

        #[test]
        fn non_negative_values_are_finite_and_not_below_zero(x in non_negative()) {
            prop_assert!(x.is_finite() && x >= 0.0 && x.is_sign_positive());
        }

        #[test]
        fn positive_values_are_finite_and_above_zero(x in positive()) {
            prop_assert!(x.is_finite() && x > 0.0);
        }

        #[test]
        fn moderate_values_are_between_a_millionth_and_a_million(x in moderate()) {
            prop_assert!((1e-6..1e6).contains(&x));
        }
    }
}
