//! Validated lower and upper bounds.

use crate::{ConfigError, ErrorKind, Real, real::is_nan, validate::finite};

/// A closed interval `[min, max]`, checked once: neither bound is NaN, `min <= max`, and the
/// interval contains a finite value.
///
/// Bounds may be infinite, for a side without a limit; but `min = +inf` or `max = -inf` would
/// leave only an infinite value to clamp to (a controller would command it), so those are
/// rejected as [`ErrorKind::NotFinite`].
///
/// ```
/// use stiction_controllers::Limits;
/// let current = Limits::new(-1.5, 2.0).unwrap(); // asymmetric, in A
/// assert_eq!(current.clamp(3.0), 2.0);
/// assert!(Limits::new(1.0, -1.0).is_err());
/// ```
///
/// In files: a table `{ min = ..., max = ... }` in the unit of the key that holds it; a bound
/// left out is infinite (no limit on that side).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits<T> {
    min: T,
    max: T,
}

impl<T: Real> Limits<T> {
    /// The interval `[min, max]`.
    pub fn new(min: T, max: T) -> Result<Self, ConfigError> {
        Self::named("min", "max", min, max)
    }

    /// The interval `[-bound, bound]`; `bound` must be `>= 0` (it may be infinite).
    pub fn symmetric(bound: T) -> Result<Self, ConfigError> {
        if is_nan(bound) {
            return Err(ConfigError::new("bound", ErrorKind::NotFinite));
        }
        if bound < T::zero() {
            return Err(ConfigError::new("bound", ErrorKind::Negative));
        }
        Ok(Self { min: -bound, max: bound })
    }

    /// No limit on either side.
    #[must_use]
    pub fn unbounded() -> Self {
        let inf = T::one() / T::zero();
        Self { min: -inf, max: inf }
    }

    /// Like [`new`](Self::new), with the parameter names to report in an error.
    pub(crate) fn named(
        min_name: &'static str,
        max_name: &'static str,
        min: T,
        max: T,
    ) -> Result<Self, ConfigError> {
        if is_nan(min) {
            return Err(ConfigError::new(min_name, ErrorKind::NotFinite));
        }
        if is_nan(max) {
            return Err(ConfigError::new(max_name, ErrorKind::NotFinite));
        }
        if min > max {
            return Err(ConfigError::new(min_name, ErrorKind::MinAboveMax));
        }
        // With `min <= max`, these two are exactly the intervals without a finite value.
        let infinity = T::one() / T::zero();
        if min == infinity {
            return Err(ConfigError::new(min_name, ErrorKind::NotFinite));
        }
        if max == -infinity {
            return Err(ConfigError::new(max_name, ErrorKind::NotFinite));
        }
        Ok(Self { min, max })
    }

    /// The lower bound.
    #[must_use]
    pub fn min(&self) -> T {
        self.min
    }

    /// The upper bound.
    #[must_use]
    pub fn max(&self) -> T {
        self.max
    }

    /// `value` moved into the interval (NaN stays NaN).
    #[inline]
    #[must_use]
    pub fn clamp(&self, value: T) -> T {
        // One bound after the other, each a comparison and a select that keeps a NaN (`minsd`
        // and `maxsd` on x86, `vmaxnm`-free compare-and-select on Arm): no branch. With
        // `min <= max` this is the nested test `value > max`, `value < min`.
        let above_min = if value < self.min { self.min } else { value };
        if above_min > self.max { self.max } else { above_min }
    }

    /// Whether `value` lies in the interval.
    #[must_use]
    pub fn contains(&self, value: T) -> bool {
        value >= self.min && value <= self.max
    }

    /// Checks that a value which must start inside the interval does.
    pub(crate) fn check_contains(
        &self,
        parameter: &'static str,
        value: T,
    ) -> Result<T, ConfigError> {
        let value = finite(parameter, value)?;
        if self.contains(value) {
            Ok(value)
        } else {
            Err(ConfigError::new(parameter, ErrorKind::OutOfRange))
        }
    }
}
