//! **stiction-app**: the application layer of the stiction examples, for anyone building a
//! command-line tool on the same files and options.
//!
//! - [`Setup`]: the TOML configuration file of one axis (actuator, friction, sensor, velocity
//!   estimate), its controller design and the experiments' paths, every section defaulting to
//!   the paper's reproduction, a bad value named by its key's path ([`SetupError`]);
//! - [`cli`] (feature `cli`, on by default): the options every example shares, parsed with
//!   clap, one-line errors naming the option or key at fault ([`cli::Changes::explain`]), a
//!   quiet exit on a closed pipe, and the checks that a run can be a result before it starts.
//!
//! ```
//! use stiction_app::Setup;
//!
//! let setup = Setup::from_toml("[controller]\nbandwidth_hz = 14.0\n")?;
//! assert_eq!(setup.controller.bandwidth, 14.0);
//! # Ok::<(), stiction_app::SetupError>(())
//! ```

#[cfg(feature = "cli")]
pub mod cli;
mod config_cause;
pub mod setup;

pub use config_cause::ConfigCause;
pub use setup::{Setup, SetupError};
pub use stiction_core::{ConfigError, ErrorKind, Real};
