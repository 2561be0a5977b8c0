//! **stiction-paper**: the reversed-integral paper's experiments, reproduced on the
//! `stiction-simulation` crate.
//!
//! - its constants ([`STROKE`], [`SENSOR_RESOLUTION`], the coil of [`actuator`], the stated
//!   gains) and its gain design ([`tuning`]);
//! - its experiments as scenarios: the circle of Figs. 7 and 8 ([`CircleScenario`], on six
//!   independent joints or on the 3-PRPS as one rigid body), the integrator as a friction
//!   estimator of Fig. 2 ([`EstimateScenario`]);
//! - the comparison of eight friction-compensation methods ([`Method`], built by
//!   [`MethodDesign`]) against four friction models and four plant conditions on two paths
//!   ([`MethodComparison`]);
//! - a fit of what the paper leaves open to the circle's four reported numbers (`fit`, feature `fit`).
//!
//! Built on the simulation crate and the leaf crates only; nothing below depends on this.
//!
//! ```
//! use stiction_paper::CircleScenario;
//! // A short run of the paper's circle, at 0.5 s per revolution.
//! let scenario = CircleScenario { circle_period: 0.5, ..CircleScenario::paper() };
//! let comparison = scenario.compare().unwrap();
//! assert!(comparison.reversed.radial.max < comparison.pid.radial.max);
//! ```

mod circle;
mod comparison;
mod constants;
mod coupled;
mod error;
mod estimate;
#[cfg(feature = "fit")]
pub mod fit;
mod friction;
mod methods;
mod recording;
pub mod tuning;

pub use circle::{CircleRun, CircleScenario, Comparison, RunSummary};
pub use comparison::{Case, CaseResult, Condition, MethodComparison, PathKind, PointToPoint};
pub use constants::*;
pub use error::Error;
pub use estimate::{EstimateRun, EstimateScenario};
pub use friction::{NominalFriction, axis};
pub use methods::{COMMAND_BAND, DWELL_BLEED, Method, MethodDesign, UnknownMethod};
pub use recording::paper_simulation;
pub use stiction_core::{ConfigError, ErrorKind, Real};

/// The README's example, compiled and run as a doc test.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
