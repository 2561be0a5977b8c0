//! **stiction**: friction-compensating motion control around the reversed-integral controller.
//!
//! This facade re-exports the workspace's crates under one name, each as a module:
//!
//! - [`controllers`]: PID, reversed-integral PID, Slotine-Li adaptive, the friction
//!   compensators and the relay autotuner (`no_std`);
//! - [`plants`]: friction models, voice-coil actuators, sensors, coupled joints;
//! - [`kinematics`]: the 3-PRPS manipulator and a Stewart-Gough platform;
//! - [`trajectories`]: reference generators and fine interpolation;
//! - [`simulation`]: drives, single-axis runs, the multi-rate closed loop, records, metrics,
//!   figures, gain design ([`design`]), the 3-PRPS as one rigid body ([`dynamics`]), the
//!   frequency response and the hunting analysis;
//! - [`identification`]: logs of one axis in and out ([`MeasuredLog`]), the experiment, its
//!   recording on the built-in plant, and the fits ([`identification::identify`]);
//! - [`paper`]: the paper's constants, gains and scenarios: the circle ([`CircleScenario`]), the
//!   integrator as friction estimator, the comparison of the methods ([`Method`],
//!   [`MethodComparison`]);
//! - [`app`]: the examples' configuration file ([`Setup`]) and command-line layer.
//!
//! The root holds only the names nearly every user needs: the circle, the methods and their
//! comparison, the configuration file, the friction kinds, the measured log and one [`Error`]
//! that every crate's error converts into.
//!
//! ```
//! use stiction::CircleScenario;
//! // A short run of the paper's circle, at 0.5 s per revolution.
//! let scenario = CircleScenario { circle_period: 0.5, ..CircleScenario::paper() };
//! let comparison = scenario.compare().unwrap();
//! assert!(comparison.reversed.radial.max < comparison.pid.radial.max);
//! ```

pub use stiction_app as app;
pub use stiction_controllers as controllers;
pub use stiction_kinematics as kinematics;
pub use stiction_paper as paper;
pub use stiction_plants as plants;
pub use stiction_simulation as simulation;
pub use stiction_simulation::{design, dynamics};
pub use stiction_trajectories as trajectories;

mod error;
pub use stiction_identification as identification;
pub use stiction_identification::measured_log;

pub use error::Error;
pub use measured_log::{LogColumns, LogError, MeasuredLog};
pub use stiction_app::{Setup, setup};
pub use stiction_paper::{CircleScenario, Method, MethodComparison};
pub use stiction_plants::FrictionKind;

/// The README's Rust examples, compiled and run as doc tests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
