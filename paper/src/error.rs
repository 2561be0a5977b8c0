//! What the paper's scenarios can fail with.

use core::fmt;

use stiction_core::ConfigError;
use stiction_kinematics::KinematicsError;

use crate::Method;

/// What can go wrong building or running one of the paper's scenarios.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A configuration parameter of any crate (controller, plant, sensor, mechanism, trajectory,
    /// or the scenario's own, such as `measured_revolutions`).
    Config(ConfigError),
    /// A pose the mechanism cannot reach, or forward kinematics that failed.
    Kinematics(KinematicsError<f64>),
    /// A method that controls all six joints together, asked for one joint's controller or run
    /// on the decoupled joints: it runs on the coupled plant only.
    CoupledOnly(Method),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Config(e) => write!(f, "{e}"),
            Self::Kinematics(e) => write!(f, "kinematics: {e}"),
            Self::CoupledOnly(method) => write!(
                f,
                "the {} controls all six joints together: it runs on the coupled plant only",
                method.label()
            ),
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

/// The simulation's errors are the first two, with the same messages.
impl From<stiction_simulation::Error> for Error {
    fn from(e: stiction_simulation::Error) -> Self {
        match e {
            stiction_simulation::Error::Config(e) => Self::Config(e),
            stiction_simulation::Error::Kinematics(e) => Self::Kinematics(e),
        }
    }
}
