//! Errors that may come from one configuration parameter.

use stiction_core::ConfigError;

/// An error that may be a [`ConfigError`]: what lets a tool name the option or key behind a
/// library error, whichever crate's error type carries it.
pub trait ConfigCause: std::error::Error + 'static {
    /// The configuration error this is, if it is one.
    fn config(&self) -> Option<&ConfigError>;
}

impl ConfigCause for ConfigError {
    fn config(&self) -> Option<&ConfigError> {
        Some(self)
    }
}

impl ConfigCause for stiction_simulation::Error {
    fn config(&self) -> Option<&ConfigError> {
        match self {
            Self::Config(e) => Some(e),
            Self::Kinematics(_) => None,
        }
    }
}

impl ConfigCause for stiction_paper::Error {
    fn config(&self) -> Option<&ConfigError> {
        match self {
            Self::Config(e) => Some(e),
            Self::Kinematics(_) | Self::CoupledOnly(_) => None,
        }
    }
}
