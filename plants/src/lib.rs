//! Plants for the stiction workspace: friction models, a voice-coil actuator whose stick-slip
//! simulates right, and the sensors that observe it.
//!
//! # The plant
//!
//! One axis is a moving mass driven by a coil current `i` through the force constant `K_t`:
//!
//! `m x'' = K_t clamp(i, -i_max, i_max) + F_load - b x' - F_friction`
//!
//! With pure Coulomb friction and `b = 0` this is the paper's Eq. (1). [`ActuatorConfig::paper`]
//! has the paper's coil (0.044 kg, 0.8 N/A, 1 ms control period); [`Axes`] bundles `N` axes
//! (six for the 3-PRPS manipulator: [`Axes::paper_manipulator`]).
//!
//! # Friction models
//!
//! All implement [`FrictionModel`]; friction opposes motion. [`Friction`] wraps any of them.
//!
//! | model | force | sticking |
//! | --- | --- | --- |
//! | [`Coulomb`] | `F_c sign(v) + F_v v` | exact, breakaway at `F_c` |
//! | [`Stribeck`] | `(F_c + (F_s - F_c) exp(-\|v/v_s\|^a)) sign(v) + F_v v` | exact, breakaway at `F_s` |
//! | [`Karnopp`] | Stribeck outside `\|v\| < dv`, balances the applied force inside | band |
//! | [`Dahl`] | `sigma_0 z`, `z' = v - sigma_0 \|v\| z / F_c` | presliding |
//! | [`LuGre`] | `sigma_0 z + sigma_1 z' + sigma_2 v`, `z' = v - sigma_0 \|v\| z / g(v)` | presliding |
//! | [`Gms`] | `sum_i (F_i + b_i z_i') + sigma_2 v`, elastoplastic elements up to `alpha_i s(v)` | presliding |
//!
//! [`Gms`], the generalized Maxwell-slip model, adds to LuGre's behaviour presliding hysteresis
//! with non-local memory and a lagging slip law (frictional lag).
//!
//! [`FrictionKind`] names each model (`key` for options and files, `name` for tables) and builds
//! it from its preset; [`Friction`] tells the layers above what they need of any model without
//! matching on it: its [`kind`](Friction::kind), sliding level, the same model at another force
//! scale, the [`SteadyState`] map and the [`Bristles`] a compensator assumes.
//!
//! Each has a `Config` with public fields, validated by `build()` into the model (a
//! [`ConfigError`] names the offending parameter), and a `paper(coulomb)` preset at a given
//! Coulomb level; [`LuGreConfig::scaled`] documents how the published LuGre parameters (1 kg,
//! 1 N) are scaled to the paper's coil.
//!
//! # Integration
//!
//! The current is held over each control period, which is split into
//! [`ActuatorConfig::substeps`] equal sub-steps `h`. The scheme depends on the model's
//! [`Stiction`]:
//!
//! - Static maps (`Exact`): Heun's method (second order) while sliding; when the velocity would
//!   reach zero inside a sub-step the mass stops exactly at zero at the interpolated instant, and
//!   from rest it moves only if `|F_applied| > F_s`. A held mass keeps velocity `0` and its
//!   position bit for bit: no creep, no chatter.
//! - Karnopp (`Band`): Heun's method; inside the band a held mass has its velocity set to exactly
//!   zero. The band must be wider than one sub-step's change of velocity;
//!   [`Actuator::new`] checks it.
//!
//!   For both kinds of static map, a contact that holds at the start of a period holds for all
//!   of it, since the applied force is constant over the period: [`Actuator::step`] then skips
//!   the sub-steps, with the same result bit for bit.
//! - Bristle models (`Bristles`): an explicit half step gives the midpoint velocity, the bristle
//!   state is advanced by the exact solution of its equation for that velocity held, and the
//!   bristle force's exact mean over the sub-step drives the mass. The exponential update keeps
//!   the stiff bristle stable at any speed. The remaining limit is the bristle-mass oscillation,
//!   `omega = sqrt(sigma_0 / m)` (953 rad/s for [`LuGreConfig::paper`] on the paper's coil):
//!   measured, the LuGre preset goes unstable at `omega h = 1.9` (2 ms), and
//!   [`Actuator::new`] enforces `omega h <= 1` and a damping limit (1.05 ms: one sub-step per
//!   1 ms period is accepted; the default 0.1 ms has a margin of 10). Sticking is presliding:
//!   a few micrometres of elastic deflection and slow drift under varying forces, which are
//!   the models' physics, not creep of the integrator.
//!
//! Observed convergence as the sub-step is halved (the paper's coil, 0.9 A sine at 1 Hz
//! through stick, slip and reversals): second order for Coulomb, Stribeck and LuGre; Dahl and
//! Karnopp converge without a clean order. At the default 10 sub-steps the LuGre trajectory is
//! within 1 um of the converged one, the Stribeck trajectory within 12 um (its negative
//! damping amplifies errors); use more sub-steps where that matters.
//!
//! A non-finite current is a fault: the period runs with zero current and is counted in
//! [`Actuator::faults`]; the state never becomes NaN.
//!
//! # Drive train
//!
//! [`Drive`] puts the axis's actuator and friction into the drive train of a machine, each
//! element optional ([`DriveConfig`]): a voltage-driven coil `L di/dt = V - R i - K_e v` under a
//! PI current loop at its own rate with a bandwidth and the supply voltage as its limit
//! ([`CoilConfig`]), the controller's current command its reference; a compliant transmission,
//! the motor's and the load's masses through a spring and a damper, with a resonance, an
//! anti-resonance and the sensor on either side ([`TransmissionConfig`]); and cogging, a force
//! periodic in position ([`CoggingConfig`]). [`DriveConfig::paper`] has none and steps as the
//! [`Actuator`] bit for bit; [`DriveConfig::real`] has all three (a 1.5 kHz current loop at
//! 24 V, a 400 Hz resonance with 2 % damping, the load on the sensor's side, 5 % cogging at a
//! 2 mm pitch). A configuration carries no period: the drive is built for the actuator's. The
//! friction acts on the load and is integrated by the actuator's schemes, exact stick-slip
//! included, over sub-steps of the current loop's samples.
//!
//! # Coupled joints
//!
//! [`CoupledPlant`] integrates a rigid body driven by `N` joints,
//! `M(q) q'' + C(q, q') q' + g(q) = K_t i - F_f`, with the body behind [`RigidBody`], each
//! joint's actuator a [`JointConfig`] and each joint's friction a static map. The joints at
//! rest decide together which of them stick (a small complementarity problem, solved exactly
//! by an active-set iteration), so a joint held by its friction stays exactly at rest while the
//! force its neighbours' motion puts on it is within its breakaway force. On
//! [`IndependentMasses`] it reduces to independent [`Actuator`]s.
//! # Sensors
//!
//! [`PositionSensor`] quantizes (5 um for the paper), adds seeded Gaussian noise and can delay
//! by one sample; [`VelocityEstimator`] differences or low-pass filters the samples.
//!
//! # Example
//!
//! A coil with 0.4 N of Stribeck friction (breakaway 0.6 N) stays exactly put under 0.56 N and
//! slides under 0.64 N:
//!
//! ```
//! use stiction_plants::{Actuator, ActuatorConfig, ConfigError, StribeckConfig};
//!
//! # fn main() -> Result<(), ConfigError> {
//! let friction = StribeckConfig::paper(0.4).build()?;
//! let mut coil = Actuator::new(ActuatorConfig::paper(), friction)?;
//! for _ in 0..100 {
//!     coil.step(0.7); // 0.7 A * 0.8 N/A = 0.56 N < 0.6 N
//! }
//! assert_eq!(coil.state().position, 0.0);
//! assert_eq!(coil.state().velocity, 0.0);
//!
//! let state = coil.step(0.8); // 0.64 N > 0.6 N
//! assert!(state.velocity > 0.0);
//!
//! // A bad parameter names itself.
//! let err = StribeckConfig { stiction: 0.3, ..StribeckConfig::paper(0.4) }.build();
//! assert_eq!(err.unwrap_err().parameter, "stiction");
//! # Ok(())
//! # }
//! ```
//!
//! # Features
//!
//! - `serde`: configuration files. Every configuration type, every friction model and the
//!   [`Friction`] enum implement `Serialize` and `Deserialize`; reading validates (a model is
//!   built), so a bad file gives the same [`ConfigError`] as in code, and each dimensional field
//!   is named by its unit (`mass_kg`, `coulomb_n`; each type's docs list them).

mod actuator;
mod axes;
mod coupled;
mod drive;
#[cfg(feature = "serde")]
mod files;
mod friction;
mod integrate;
mod sensor;
mod state;

pub use actuator::{Actuator, ActuatorConfig};
pub use axes::Axes;
pub use coupled::{CoupledConfig, CoupledPlant, IndependentMasses, JointConfig, RigidBody};
pub use drive::{CoggingConfig, CoilConfig, Drive, DriveConfig, SensorSide, TransmissionConfig};
pub use friction::{
    Bristles, Coulomb, CoulombConfig, Dahl, DahlConfig, Friction, FrictionKind, FrictionModel, Gms,
    GmsConfig, GmsElement, Karnopp, KarnoppConfig, LuGre, LuGreConfig, SteadyState, Stiction,
    Stribeck, StribeckConfig, SubstepLimit, UnknownFriction,
};
pub use sensor::{
    PositionSensor, PositionSensorConfig, VelocityEstimator, VelocityEstimatorConfig,
    VelocityFilter,
};
pub use state::State;
pub use stiction_core::{ConfigError, ErrorKind, Period, Real};

/// The README's examples, compiled and run as doc tests (the crate documentation above is the
/// reference; the README is the package's page on crates.io).
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
