//! The typed configuration error shared by every crate.

use core::fmt;

/// What is wrong with a configuration parameter.
///
/// One set of kinds for every crate, so that a caller can match on the kind whichever crate
/// rejected the value. Numbers carried by a kind are in the parameter's own unit (SI, or a count).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The value is NaN, or infinite where only finite values make sense.
    NotFinite,
    /// The value is negative where only values `>= 0` make sense (gains, time constants).
    Negative,
    /// The value is zero or negative where only values `> 0` make sense (masses, periods).
    NotPositive,
    /// The value lies outside the interval the parameter allows (for example a setpoint weight
    /// outside `[0, 1]`, or a state outside its limits).
    OutOfRange,
    /// A lower bound is greater than its upper bound.
    MinAboveMax,
    /// The value must be at least as large as another parameter (for example `stiction >= coulomb`).
    BelowOther {
        /// The parameter it must not be smaller than.
        other: &'static str,
    },
    /// The value must equal another parameter (for example an actuator's period and the control
    /// period of the loop it runs in).
    Mismatch {
        /// The parameter it must equal.
        other: &'static str,
    },
    /// The value is too small for the rest of the configuration.
    TooSmall {
        /// The smallest acceptable value.
        minimum: f64,
    },
    /// The value is too large for the rest of the configuration (for example a tracking gain
    /// beyond the stable range at the sample time).
    TooLarge {
        /// The largest acceptable value.
        maximum: f64,
    },
    /// With this value the component would need more integration sub-steps per period than it
    /// allows (a friction model too stiff for the sample time): no sub-step count will do.
    TooStiff {
        /// The sub-steps per period the value needs.
        needed: f64,
        /// The most sub-steps per period allowed.
        maximum: f64,
    },
    /// The value is finite, but a quantity derived from it (a reciprocal, a product with another
    /// parameter) overflows or vanishes, so the component could not compute with it.
    Overflow,
    /// With this value the home pose cannot be reached within the strokes.
    HomeUnreachable,
    /// With this value the home pose is (close to) a singular configuration.
    HomeSingular,
    /// A prescribed duration is shorter than the limits allow.
    Infeasible {
        /// The shortest duration the limits allow (s).
        minimum_duration: f64,
    },
    /// A ramp time of zero makes the command velocity jump at t = 0; it must be accepted
    /// explicitly.
    VelocityStep,
    /// Two plane axes that are not orthonormal.
    NotOrthonormal,
    /// A fixed-capacity container is full.
    CapacityExceeded {
        /// The capacity (number of elements).
        capacity: usize,
    },
}

/// A configuration was rejected: names the parameter and says what is wrong with it.
///
/// Returned once, when a component or one of its settings is built; the steps themselves cannot
/// fail. The parameter is named as spelled in the configuration (for example `"kp"` or
/// `"substeps"`), so a caller can map it back to its own input (a command-line option, a key of a
/// configuration file).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConfigError {
    /// The rejected parameter, as named in the configuration.
    pub parameter: &'static str,
    /// What is wrong with it.
    pub kind: ErrorKind,
}

impl ConfigError {
    /// An error for `parameter` of the given kind.
    #[must_use]
    pub const fn new(parameter: &'static str, kind: ErrorKind) -> Self {
        Self { parameter, kind }
    }

    /// The same error about another parameter (for a wrapper that knows the value under the name
    /// its user gave).
    #[must_use]
    pub const fn renamed(self, parameter: &'static str) -> Self {
        Self { parameter, kind: self.kind }
    }
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::NotFinite => write!(f, "must be a finite number"),
            Self::Negative => write!(f, "must not be negative"),
            Self::NotPositive => write!(f, "must be greater than zero"),
            Self::OutOfRange => write!(f, "is outside its allowed range"),
            Self::MinAboveMax => write!(f, "has its minimum above its maximum"),
            Self::BelowOther { other } => write!(f, "must be at least `{other}`"),
            Self::Mismatch { other } => write!(f, "must equal `{other}`"),
            Self::TooSmall { minimum } => {
                write!(f, "must be at least {} for this configuration", Compact(minimum))
            }
            Self::TooLarge { maximum } => {
                write!(f, "must be at most {} for this configuration", Compact(maximum))
            }
            Self::TooStiff { needed, maximum } => write!(
                f,
                "needs {} integration sub-steps per period, more than the {} allowed",
                Compact(needed),
                Compact(maximum)
            ),
            Self::Overflow => write!(f, "is too extreme: a quantity derived from it overflows"),
            Self::HomeUnreachable => write!(f, "puts the home pose out of reach of the strokes"),
            Self::HomeSingular => write!(f, "makes the home pose singular"),
            Self::Infeasible { minimum_duration } => write!(
                f,
                "is shorter than the {} s the limits allow at the least",
                Compact(minimum_duration)
            ),
            Self::VelocityStep => {
                write!(
                    f,
                    "zero makes the velocity jump at t = 0; accept the step explicitly or ramp in"
                )
            }
            Self::NotOrthonormal => write!(f, "the plane axes must be orthonormal"),
            Self::CapacityExceeded { capacity } => {
                write!(f, "the capacity of {capacity} is exhausted")
            }
        }
    }
}

/// A number as the crates print it in messages: plain notation when it is of ordinary size,
/// scientific notation with four significant digits otherwise (a bound of 9.09e177 would
/// otherwise print 178 digits).
///
/// ```
/// use stiction_core::Compact;
/// assert_eq!(Compact(0.256).to_string(), "0.256");
/// assert_eq!(Compact(9.0909e177).to_string(), "9.091e177");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compact(pub f64);

impl fmt::Display for Compact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 || !x.is_finite() || (1e-4..1e6).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:.3e}")
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid `{}`: {}", self.parameter, self.kind)
    }
}

impl core::error::Error for ConfigError {}
