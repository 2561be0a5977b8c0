//! The paper layer: the paper's constants, its experiments as scenarios (the circle of Figs. 7
//! and 8, the integrator as a friction estimator of Fig. 2), the gain design the reproduction
//! uses, and the comparison of seven friction-compensation methods.
//!
//! Built on the [simulation layer](crate::simulation) only; nothing there depends on this.

mod circle;
mod comparison;
mod constants;
mod coupled;
mod estimate;
mod friction;
mod methods;
pub mod tuning;

pub use circle::{CircleRun, CircleScenario, Comparison};
pub use comparison::{Case, CaseResult, Condition, MethodComparison, PathKind, PointToPoint};
pub use constants::*;
pub use estimate::{EstimateRun, EstimateScenario};
pub use friction::{NominalFriction, axis};
pub use methods::{COMMAND_BAND, Method, MethodDesign};
