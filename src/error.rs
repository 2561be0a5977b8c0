//! One error type for everything the facade builds.

use core::fmt;

use stiction_kinematics::KinematicsError;

use crate::LogError;

pub use stiction_controllers::ConfigError;

/// What can go wrong assembling or running a simulation from the crates: the paper crate's
/// error, which already holds the simulation's and the configuration's (so its messages and
/// conversions are said once, there), or a measured log's.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A configuration parameter of any crate (controller, plant, sensor, mechanism,
    /// trajectory, scenario), a pose or forward kinematics that failed, or a method run where
    /// it cannot: [`stiction_paper::Error`], with its message.
    Paper(stiction_paper::Error),
    /// A measured log that cannot be read or is not a valid log, naming the line and column.
    Log(LogError),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Paper(e) => e.fmt(f),
            Self::Log(e) => write!(f, "log: {e}"),
        }
    }
}

impl std::error::Error for Error {}

impl From<stiction_paper::Error> for Error {
    fn from(e: stiction_paper::Error) -> Self {
        Self::Paper(e)
    }
}

impl From<ConfigError> for Error {
    fn from(e: ConfigError) -> Self {
        Self::Paper(e.into())
    }
}

impl From<KinematicsError<f64>> for Error {
    fn from(e: KinematicsError<f64>) -> Self {
        Self::Paper(e.into())
    }
}

impl From<stiction_simulation::Error> for Error {
    fn from(e: stiction_simulation::Error) -> Self {
        Self::Paper(e.into())
    }
}

/// The recording's errors: a log's as [`Error::Log`], the others as the paper crate's.
impl From<stiction_identification::RecordError> for Error {
    fn from(e: stiction_identification::RecordError) -> Self {
        match e {
            stiction_identification::RecordError::Config(e) => e.into(),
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
            Self::Paper(e) => stiction_app::ConfigCause::config(e),
            Self::Log(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use stiction_app::ConfigCause;
    use stiction_controllers::ErrorKind;
    use stiction_paper::Method;

    /// The facade's message of every error it wraps is the paper crate's, byte for byte (the
    /// examples print it as their error line), and a configuration error stays one.
    #[test]
    fn the_facade_says_what_the_paper_crate_says() {
        let config = ConfigError::new("period", ErrorKind::NotPositive);
        let wrapped = [
            (Error::from(config), stiction_paper::Error::from(config)),
            (
                Error::from(KinematicsError::Unreachable { leg: 2 }),
                KinematicsError::Unreachable { leg: 2 }.into(),
            ),
            (Error::from(stiction_simulation::Error::Config(config)), config.into()),
            (
                Error::from(stiction_paper::Error::CoupledOnly(Method::ManipulatorSlotineLi)),
                stiction_paper::Error::CoupledOnly(Method::ManipulatorSlotineLi),
            ),
        ];
        for (facade, paper) in wrapped {
            assert_eq!(facade.to_string(), paper.to_string());
            assert_eq!(facade.config(), paper.config());
            assert_eq!(facade, Error::Paper(paper));
        }
        assert_eq!(Error::from(config).config(), Some(&config));
        assert_eq!(Error::from(config).to_string(), config.to_string());
        assert!(Error::from(KinematicsError::NonFinite).to_string().starts_with("kinematics: "));
    }
}
