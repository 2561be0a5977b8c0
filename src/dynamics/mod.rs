//! The 3-PRPS manipulator as one rigid body: its plate, the joints' moving masses and gravity,
//! in the joint-space form `M(q) q'' + C(q, q') q' + g(q) = tau` that a
//! [`CoupledPlant`](crate::plants::CoupledPlant) integrates; and the choice of [`Dynamics`] a
//! scenario runs on.

mod body;
mod disc;
mod model;

pub use body::{JointMatrix, PrpsBody, PrpsBodyConfig, STANDARD_GRAVITY};
pub use disc::Disc;
pub use model::{Dynamics, UnknownDynamics};
