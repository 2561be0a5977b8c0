//! The checks that turn a raw configuration value into a validated one.
//!
//! Each returns the value on success and a [`ConfigError`] naming `parameter` otherwise. They are
//! applied once, when a configuration is built, so that the steps never meet an invalid value.

use crate::{ConfigError, ErrorKind, Real};

fn reject<T>(parameter: &'static str, kind: ErrorKind) -> Result<T, ConfigError> {
    Err(ConfigError::new(parameter, kind))
}

/// Accepts a finite value.
pub fn finite<T: Real>(parameter: &'static str, value: T) -> Result<T, ConfigError> {
    if value.is_finite() { Ok(value) } else { reject(parameter, ErrorKind::NotFinite) }
}

/// Accepts a finite value `>= 0` (gains, time constants, widths).
pub fn non_negative<T: Real>(parameter: &'static str, value: T) -> Result<T, ConfigError> {
    if finite(parameter, value)? >= T::zero() {
        Ok(value)
    } else {
        reject(parameter, ErrorKind::Negative)
    }
}

/// Accepts a finite value `> 0`.
pub fn positive<T: Real>(parameter: &'static str, value: T) -> Result<T, ConfigError> {
    if finite(parameter, value)? > T::zero() {
        Ok(value)
    } else {
        reject(parameter, ErrorKind::NotPositive)
    }
}

/// Accepts a value `> 0`, where `+inf` means "no limit".
pub fn positive_or_infinite<T: Real>(parameter: &'static str, value: T) -> Result<T, ConfigError> {
    if value.is_finite() {
        positive(parameter, value)
    } else if value > T::zero() {
        Ok(value)
    } else {
        reject(parameter, ErrorKind::NotFinite)
    }
}

/// Accepts a finite value in `[0, 1]` (setpoint weights, fractions).
pub fn unit_interval<T: Real>(parameter: &'static str, value: T) -> Result<T, ConfigError> {
    if non_negative(parameter, value)? <= T::one() {
        Ok(value)
    } else {
        reject(parameter, ErrorKind::OutOfRange)
    }
}

/// Accepts a finite value in the open interval `(low, high)`.
pub fn inside<T: Real>(
    parameter: &'static str,
    value: T,
    low: T,
    high: T,
) -> Result<T, ConfigError> {
    let value = finite(parameter, value)?;
    if value > low && value < high { Ok(value) } else { reject(parameter, ErrorKind::OutOfRange) }
}

/// Accepts `value >= lower`, where `lower` is the (already checked) parameter `other`.
pub fn at_least<T: Real>(
    parameter: &'static str,
    value: T,
    other: &'static str,
    lower: T,
) -> Result<T, ConfigError> {
    if value >= lower { Ok(value) } else { reject(parameter, ErrorKind::BelowOther { other }) }
}

/// Accepts a `value > 0` whose reciprocal is finite (a period, a mass or a constant that the
/// component divides by): a subnormal such as `5e-324` is positive, but `1 / value` overflows.
pub fn finite_rate<T: Real>(parameter: &'static str, value: T) -> Result<T, ConfigError> {
    derived(parameter, value, value.recip())
}

/// Accepts `value` when a quantity derived from it (a reciprocal, a product with another
/// parameter) is finite; [`ErrorKind::Overflow`] otherwise.
pub fn derived<T: Real>(parameter: &'static str, value: T, derived: T) -> Result<T, ConfigError> {
    if derived.is_finite() { Ok(value) } else { reject(parameter, ErrorKind::Overflow) }
}

/// Accepts `value <= maximum` ([`ErrorKind::TooLarge`] naming the maximum otherwise).
pub fn at_most<T: Real>(parameter: &'static str, value: T, maximum: T) -> Result<T, ConfigError> {
    if value <= maximum {
        Ok(value)
    } else {
        reject(parameter, ErrorKind::TooLarge { maximum: maximum.to_f64() })
    }
}

/// A [`ErrorKind::TooSmall`] error with the minimum given in `T`.
#[must_use]
pub fn too_small<T: Real>(parameter: &'static str, minimum: T) -> ConfigError {
    ConfigError::new(parameter, ErrorKind::TooSmall { minimum: minimum.to_f64() })
}
