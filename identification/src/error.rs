//! What can go wrong with the data of an identification.

use core::fmt;

use stiction_core::ConfigError;

/// An identification could not be made: the configuration is invalid, or the log lacks what
/// the fit needs (each variant names what is missing).
///
/// ```
/// use stiction_identification::{IdentifyConfig, IdentifyError, Log, identify};
///
/// // A 1 kHz log whose clock stands still at sample 50.
/// let mut time: Vec<f64> = (0..200).map(|k| f64::from(k) * 1e-3).collect();
/// time[50] = time[49];
/// let zeros = vec![0.0; 200];
/// let log = Log { time: &time, position: &zeros, current: &zeros, velocity: None };
/// let config = IdentifyConfig::new(0.8);
/// assert_eq!(identify(&log, &config), Err(IdentifyError::TimeNotIncreasing { index: 50 }));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum IdentifyError {
    /// An invalid [`IdentifyConfig`](super::IdentifyConfig) parameter.
    Config(ConfigError),
    /// A column's length differs from that of `time`.
    LengthMismatch {
        /// The column (`position`, `current` or `velocity`).
        column: &'static str,
        /// Its length.
        len: usize,
        /// The length of `time`.
        expected: usize,
    },
    /// A sample is NaN or infinite.
    NotFinite {
        /// The column.
        column: &'static str,
        /// The sample's index.
        index: usize,
    },
    /// `time[index] <= time[index - 1]`.
    TimeNotIncreasing {
        /// The later sample's index.
        index: usize,
    },
    /// The interval ending at `index` differs from the median interval by more than
    /// [`MAX_SPACING_DEVIATION`](crate::MAX_SPACING_DEVIATION): the differentiators assume
    /// uniform sampling.
    NotUniform {
        /// The later sample's index.
        index: usize,
        /// The interval (s).
        interval: f64,
        /// The median interval (s).
        median: f64,
    },
    /// The mean period is not one the differentiators can divide by: as
    /// [`Period`](stiction_core::Period) requires, it must be finite and positive with a finite
    /// rate `1 / T`, and the acceleration's `1 / T^2` must be finite too (below about
    /// `1e-154` s it overflows; a log whose times span more than the float range has an
    /// infinite period).
    PeriodOutOfRange {
        /// The mean period (s).
        period: f64,
    },
    /// A column, or a quantity derived from the log (the velocity or the acceleration from the
    /// positions and the period), is too large for the fits, which sum its squares: the sum
    /// overflows.
    Overflow {
        /// `current`, `velocity` or `acceleration`.
        quantity: &'static str,
        /// The log's sample by which the sum of squares overflows.
        index: usize,
    },
    /// Fewer samples than the differentiation window and the fit need.
    TooFewSamples {
        /// How many the log has.
        got: usize,
        /// How many are needed.
        needed: usize,
    },
    /// Too few samples sliding fast enough (above
    /// [`sliding_speed`](super::IdentifyConfig::sliding_speed), in both directions together)
    /// for the linear fit.
    NotEnoughMotion {
        /// How many sliding samples the log has.
        got: usize,
        /// How many are needed.
        needed: usize,
    },
    /// The data cannot separate a parameter from the others (for example `mass` when the axis
    /// never accelerates, or `viscous_positive` when it moves at one speed only).
    SingularFit {
        /// The parameter the data do not determine.
        parameter: &'static str,
    },
    /// The least-squares solver (the singular value decomposition) did not converge within its
    /// iteration limit on these data, or met numbers that are not finite.
    NotConverged,
    /// A configuration was asked for whose parameter the data did not give (for example a
    /// LuGre configuration without a presliding stiffness).
    NotIdentified {
        /// The missing parameter.
        parameter: &'static str,
    },
}

impl From<ConfigError> for IdentifyError {
    fn from(e: ConfigError) -> Self {
        Self::Config(e)
    }
}

impl fmt::Display for IdentifyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Config(e) => write!(f, "{e}"),
            Self::LengthMismatch { column, len, expected } => {
                write!(f, "column `{column}` has {len} samples, `time` has {expected}")
            }
            Self::NotFinite { column, index } => {
                write!(f, "sample {index} of `{column}` is not a finite number")
            }
            Self::TimeNotIncreasing { index } => {
                write!(f, "`time` does not increase at sample {index}")
            }
            Self::NotUniform { index, interval, median } => write!(
                f,
                "the interval of {interval} s ending at sample {index} is more than 1 % off the \
                 median interval of {median} s"
            ),
            Self::PeriodOutOfRange { period } => write!(
                f,
                "the mean period of `time`, {period:e} s, is too extreme to differentiate by: \
                 it, its rate and the square of its rate must be finite and positive"
            ),
            Self::Overflow { quantity, index } => write!(
                f,
                "the {quantity} is too large for the fit: the sum of its squares overflows by \
                 sample {index}"
            ),
            Self::TooFewSamples { got, needed } => {
                write!(f, "{got} samples, the identification needs at least {needed}")
            }
            Self::NotEnoughMotion { got, needed } => write!(
                f,
                "{got} samples sliding above `sliding_speed`, the linear fit needs at least \
                 {needed}: move the axis faster or longer"
            ),
            Self::SingularFit { parameter } => {
                write!(f, "the data do not determine `{parameter}`: excite it")
            }
            Self::NotConverged => {
                write!(f, "the least-squares solver did not converge on these data")
            }
            Self::NotIdentified { parameter } => {
                write!(f, "`{parameter}` was not identified from these data")
            }
        }
    }
}

impl std::error::Error for IdentifyError {}
