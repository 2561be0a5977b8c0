//! Reference trajectories for the stiction workspace, and the fine interpolation between the
//! coarse trajectory rate and the control rate.
//!
//! Every generator implements [`Trajectory`]: sampled at a time `t` (s) it gives a [`Sample`]
//! (position, velocity, acceleration) of a scalar axis (`f32` or `f64`) or of an `SVector` path.
//! [`Reversals`] gives the instants at which a component of the command velocity changes sign,
//! computed analytically: the events at which a reversed-integral controller flips its
//! integrator.
//!
//! | generator | point | what |
//! |---|---|---|
//! | [`Sine`] | scalar | sinusoid, ramped in from rest |
//! | [`Circle`] | `Vector3` | circle in any plane, ramped in from rest |
//! | [`Polynomial`] | scalar | cubic, quintic and minimum-jerk moves of given duration |
//! | [`Profile`] | scalar | time-optimal trapezoidal-velocity or jerk-limited S-curve move |
//! | [`Synchronized`] | `SVector<N>` | `N` profiles stretched to arrive together |
//! | [`Sequence`] | scalar or `SVector` | moves and dwells, joined continuously |
//! | [`Tabulated`] | scalar or `SVector` | samples given at a fixed period (computed elsewhere or recorded) |
//!
//! The paper (Section 6) computes the trajectory and the kinematics every 8 ms and controls
//! every 1 ms. The streaming interpolators of [`interpolate`] ([`LinearInterpolator`],
//! [`CatmullRomInterpolator`], [`HermiteInterpolator`]) take one coarse sample per coarse period
//! and give the command at each fine tick, with error bounds in their documentation.
//!
//! Conventions: SI units; parameters are validated once, at construction, with a typed
//! [`ConfigError`]; sampling, pushing and interpolating never allocate and never panic. Every
//! trajectory starts at `t = 0` and rests at its start state before it.
//!
//! ```
//! use nalgebra::Vector3;
//! use stiction_trajectories::{
//!     CatmullRomInterpolator, Circle, FineInterpolator, Reversals, Trajectory,
//! };
//!
//! // The top plate draws a 1.5 mm circle in 2 s, ramped in over the first revolution.
//! let circle = Circle::builder(Vector3::new(0.0, 0.0, 0.04), 1.5e-3, 2.0_f64).build()?;
//!
//! // The x velocity reverses twice per revolution. Starting on the +x axis, the first reversal
//! // is half a revolution later: at 2 s, as the ramp (which covers half a revolution) ends.
//! let first = circle.reversals(0, 0.0, 10.0).next().unwrap();
//! assert!((first - 2.0).abs() < 1e-12);
//! assert!(circle.sample(first - 1e-3).velocity.x * circle.sample(first + 1e-3).velocity.x < 0.0);
//!
//! // Coarse samples every 8 ms, commands every 1 ms. Catmull-Rom lags two coarse periods, so
//! // push the sample for t + 16 ms to cancel the lag.
//! let (h, ticks) = (0.008, 8);
//! let mut fine = CatmullRomInterpolator::new(h, circle.sample(0.0).position)?;
//! for k in 0..250 {
//!     let t = k as f64 * h;
//!     fine.push(circle.sample(t + fine.delay()).position);
//!     for j in 0..ticks {
//!         let u = j as f64 / ticks as f64;
//!         let command = fine.sample(u);
//!         let exact = circle.sample(t + u * h).position;
//!         // Within the Catmull-Rom bound (about 1 nm here); the first two coarse periods
//!         // still interpolate the initial rest.
//!         if k >= 2 {
//!             assert!((command.position - exact).norm() < 1e-9);
//!         }
//!     }
//! }
//! # Ok::<(), stiction_trajectories::ConfigError>(())
//! ```
//!
//! # Features
//!
//! - `std` (default): use the standard library's math. Without it the crate is `no_std` and uses
//!   `libm`.
//! - `serde`: configuration files: [`MotionLimits`], [`SineBuilder`], [`CircleBuilder`],
//!   [`ProfileConfig`], [`PolynomialConfig`], [`SynchronizedConfig`] and [`Sequence`] (the
//!   sequence itself: it keeps what each segment was asked for) implement `Serialize` and
//!   `Deserialize`; reading validates (the move is built), each dimensional field named by its
//!   unit (`period_s`, `velocity_m_s`), an error about an entry of a list by its place
//!   (`segments[2].duration`, `limits[1].velocity`). Without `std`, too.
#![no_std]

mod circle;
mod error;
#[cfg(feature = "serde")]
mod files;
pub mod interpolate;
mod phase;
mod polynomial;
mod profile;
mod roots;
mod sample;
mod scalar;
mod sequence;
mod sine;
mod sync;
mod tabulated;
mod trajectory;

pub use circle::{Circle, CircleBuilder};
pub use interpolate::{
    CatmullRomInterpolator, FineInterpolator, HermiteInterpolator, LinearInterpolator,
};
pub use polynomial::{Polynomial, PolynomialConfig};
pub use profile::{MotionLimits, Profile, ProfileConfig};
pub use sample::Sample;
pub use scalar::{Scalar, Value};
pub use sequence::{Sequence, Shape};
pub use sine::{Sine, SineBuilder};
pub use stiction_core::{ConfigError, ErrorKind, Period, Real};
pub use sync::{AxisLimits, Synchronized, SynchronizedConfig};
pub use tabulated::Tabulated;
pub use trajectory::{Reversals, Trajectory};

/// The README's examples, compiled and run as doc tests (the crate documentation above is the
/// reference; the README is the package's page on crates.io).
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
