//! Motion controllers for servo axes with friction: an industrial PID, the **reversed-integral
//! PID**, and the Slotine-Li adaptive law it is derived from.
//!
//! `#![no_std]`, no allocation, no `unsafe`. Every law is generic over [`Real`] (`f32` or `f64`),
//! validates its configuration once when built (a [`ConfigError`] names the bad parameter), is
//! built for the one [`Period`] it is sampled at (`Pid::new(config, period)`: the coefficients
//! that depend on it are computed then, and the step takes none), and
//! has a step that cannot fail: it never panics, never turns finite inputs into NaN, ignores a
//! sample with a non-finite input without letting it into its state, and recovers from an
//! overflow of its state instead of freezing ([`Output::recovered`]).
//!
//! # The method
//!
//! The reference paper (a nonlinear friction-compensation method from adaptive control, applied to
//! a 3-PRPS parallel manipulator) starts from an axis with Coulomb friction, `m x'' = u - δ sgn(x')`
//! (Eq. 1), and the Slotine-Li law `u = m̂ x_r'' + K_D φ + δ̂ sgn(x')` with `φ = e' + Λ e` (Eq. 2)
//! and the adaptation `δ̂' = Γ φ sgn(x')` (Eq. 8). The Lyapunov function `V = m φ²/2 + δ̃²/(2Γ)`
//! (Eq. 4) then decreases as `V' = -K_D φ²` (Eq. 6).
//!
//! Expanding `φ` (Eq. 10) shows the adaptive term is a PD controller plus two *reversed*
//! integrals, `K_I sgn(x') ∫ e sgn(x') dt` (Eq. 11) and its analogue for `e'`. A reversed integral
//! is an ordinary integrator whose output changes sign whenever the velocity does (Eqs. 12-14):
//! it keeps integrating from the moment of reversal, but the friction it had learnt is re-applied
//! in the new direction at once instead of being unwound through the error. Dropping the `e'`
//! integral for its proportional effect gives the practical law, Eq. 16: a PID whose integrator
//! reverses, which is [`ReversedPid`] with [`Gains::from_adaptive`].
//!
//! | paper | here |
//! | --- | --- |
//! | Eqs. 2, 8, 9: one-axis adaptive law | [`SlotineLi`] |
//! | general (manipulator) form `u = Y(q, q', q_r', q_r'') â + K_D s`, `â' = Γ Yᵀ s`, projected | [`MultiAxisSlotineLi`], [`Regressor`] |
//! | Eqs. 11-14: reversed integral | [`ReversedPid`] (integrator), [`DirectionLatch`] (sign; see [`sign`] for the vocabulary) |
//! | Eq. 16: PD + reversed integral | [`ReversedPid`] with [`Gains::from_adaptive`] |
//! | not in the paper: the reversed integral told of dwells by the reference (no hunting at a standstill) | [`DwellReversedPid`] |
//! | conventional PID of Fig. 1 | [`Pid`] |
//! | baselines (not in the paper): friction feed-forward, disturbance observer, LuGre observer, dither | [`FrictionFeedforward`], [`DisturbanceObserver`], [`LuGreObserver`], [`Dither`], added to any law by [`Compensated`] |
//! | any of the above, chosen at run time (one type, no `dyn`) | [`AnyLaw`], [`AnyCompensator`] |
//! | tuning on the machine (not in the paper): a relay autotuner that identifies Coulomb friction | [`autotune::Autotuner`] |
//!
//! # Example: one sample of each law through the common trait
//!
//! ```
//! use stiction_controllers::*;
//!
//! let config = PidConfig {
//!     output_limits: Limits::symmetric(2.0).unwrap(), // A
//!     ..PidConfig::new(1500.0, 1.0e5, 15.0)             // A/m, A/(m s), A s/m
//! };
//! let period = Period::new(1e-3).unwrap(); // 1 kHz: each law is built for its period
//! let mut laws: [&mut dyn Controller<f64>; 3] = [
//!     &mut Pid::new(config, period).unwrap(),
//!     &mut ReversedPid::reversed(config, VelocitySource::Command, 0.0, period).unwrap(),
//!     &mut SlotineLi::new(SlotineLiConfig::new(0.055, 15.0, 100.0, 1000.0), period).unwrap(),
//! ];
//! let reference = Reference::new(1e-4, 1e-3, 0.0); // m, m/s, m/s²
//! let measured = Measurement::new(0.0, 0.0);
//! for law in laws.iter_mut() {
//!     let out = law.step(&reference, &measured);
//!     assert!(out.command > 0.0 && out.command <= 2.0);
//! }
//! ```
//!
//! # Units
//!
//! Positions in m, velocities in m/s, time in s. The command is in whatever unit the actuator
//! takes, called `U` in the docs (A for the paper's current-driven voice coils): `K_P` in U/m,
//! `K_I` in U/(m·s), `K_D` in U·s/m.
//!
//! # Features
//!
//! - `std` (default): use the standard library's math. Without it the crate is `no_std` and uses
//!   `libm`.
//! - `serde`: configuration files. Every configuration type (and [`Limits`], [`Period`]) implements
//!   `Serialize` and `Deserialize`; reading validates it, so a bad file gives the same
//!   [`ConfigError`] as in code, and each dimensional field is named by its unit (`kp_a_per_m`,
//!   `derivative_filter_s`; each type's docs list them). Without `std`, too.
#![no_std]

mod adaptive;
mod any_law;
pub mod autotune;
pub mod compensation;
mod controller;
mod dwell;
#[cfg(feature = "serde")]
mod files;
mod limits;
mod multi_axis;
mod pid;
mod real;
pub mod sign;
mod signal;

pub use adaptive::{SlotineLi, SlotineLiConfig};
pub use any_law::AnyLaw;
pub use compensation::{
    AnyCompensator, Compensated, Compensator, DisturbanceObserver, DisturbanceObserverConfig,
    Dither, DitherConfig, FeedforwardConfig, FrictionFeedforward, FrictionMap, LuGreObserver,
    LuGreObserverConfig, NoFeedback,
};
pub use controller::Controller;
pub use dwell::{DwellConfig, DwellReversedPid};
pub use limits::Limits;
pub use multi_axis::{
    MassCoulombViscous, MultiAxisConfig, MultiAxisOutput, MultiAxisSlotineLi, Regressor,
    RegressorSignals,
};
pub use pid::{
    AntiWindup, DerivativeSource, Gains, IntegratorReversal, Mode, NeverReverse, Pid, PidConfig,
    ReversedPid,
};
pub use stiction_core::{ConfigError, ErrorKind, Period, Real};

use controller::Law;
pub use sign::{Direction, DirectionLatch, SignShape, VelocitySource};
pub use signal::{Measurement, Output, Reference, Terms};
use stiction_core::validate;

/// The README's examples, compiled and run as doc tests (the crate documentation above is the
/// reference; the README is the package's page on crates.io).
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
