//! The helpers the stiction crates' integration tests share, so that each crate's tests say only
//! what is particular to it. A dev-dependency of the workspace's crates, never published.

pub mod files;
pub mod floats;
pub mod lyapunov;
pub mod robustness;
