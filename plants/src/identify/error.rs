//! What can go wrong with the data of an identification.

use core::fmt;

use stiction_core::ConfigError;

/// An identification could not be made: the configuration is invalid, or the log lacks what
/// the fit needs (each variant names what is missing).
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
    /// The interval ending at `index` differs from the mean period by more than 1 %: the
    /// differentiators assume uniform sampling.
    NotUniform {
        /// The later sample's index.
        index: usize,
        /// The interval (s).
        interval: f64,
        /// The mean period (s).
        period: f64,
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
            Self::NotUniform { index, interval, period } => write!(
                f,
                "the interval of {interval} s ending at sample {index} is more than 1 % off the \
                 mean period of {period} s"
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
            Self::NotIdentified { parameter } => {
                write!(f, "`{parameter}` was not identified from these data")
            }
        }
    }
}

impl std::error::Error for IdentifyError {}
