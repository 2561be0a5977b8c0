//! One error type for everything the facade builds.

use core::fmt;

use stiction_kinematics::KinematicsError;

use stiction_paper::Method;

use crate::LogError;

pub use stiction_controllers::ConfigError;

/// What can go wrong assembling or running a simulation from the crates.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A configuration parameter of any crate (controller, plant, sensor, mechanism, trajectory).
    Config(ConfigError),
    /// A pose the mechanism cannot reach, or forward kinematics that failed.
    Kinematics(KinematicsError<f64>),
    /// A method that controls all six joints together, asked for one joint's controller or run
    /// on the decoupled joints: it runs on the coupled plant only.
    CoupledOnly(Method),
    /// A measured log that cannot be read or is not a valid log, naming the line and column.
    Log(LogError),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Config(e) => write!(f, "{e}"),
            Self::Kinematics(e) => write!(f, "kinematics: {e}"),
            Self::CoupledOnly(method) => stiction_paper::Error::CoupledOnly(*method).fmt(f),
            Self::Log(e) => write!(f, "log: {e}"),
        }
    }
}

impl std::error::Error for Error {}

impl From<ConfigError> for Error {
    fn from(e: ConfigError) -> Self {
        Self::Config(e)
    }
}

impl From<KinematicsError<f64>> for Error {
    fn from(e: KinematicsError<f64>) -> Self {
        Self::Kinematics(e)
    }
}

/// The simulation's errors are the facade's first two, with the same messages.
impl From<stiction_simulation::Error> for Error {
    fn from(e: stiction_simulation::Error) -> Self {
        match e {
            stiction_simulation::Error::Config(e) => Self::Config(e),
            stiction_simulation::Error::Kinematics(e) => Self::Kinematics(e),
        }
    }
}

/// The paper's errors, with the same messages.
impl From<stiction_paper::Error> for Error {
    fn from(e: stiction_paper::Error) -> Self {
        match e {
            stiction_paper::Error::Config(e) => Self::Config(e),
            stiction_paper::Error::Kinematics(e) => Self::Kinematics(e),
            stiction_paper::Error::CoupledOnly(method) => Self::CoupledOnly(method),
        }
    }
}

/// The recording's errors, with the same messages.
impl From<stiction_identification::RecordError> for Error {
    fn from(e: stiction_identification::RecordError) -> Self {
        match e {
            stiction_identification::RecordError::Config(e) => Self::Config(e),
            stiction_identification::RecordError::Simulation(e) => e.into(),
            stiction_identification::RecordError::Log(e) => Self::Log(e),
        }
    }
}

impl From<LogError> for Error {
    fn from(e: LogError) -> Self {
        Self::Log(e)
    }
}

/// So that the examples name the option behind a configuration error of the facade too.
impl stiction_app::ConfigCause for Error {
    fn config(&self) -> Option<&ConfigError> {
        match self {
            Self::Config(e) => Some(e),
            Self::Kinematics(_) | Self::CoupledOnly(_) | Self::Log(_) => None,
        }
    }
}
