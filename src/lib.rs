//! **stiction**: friction-compensating motion control around the reversed-integral controller.
//!
//! This facade re-exports the library crates and glues them into what the paper's
//! experiments need:
//!
//! - [`controllers`]: PID, reversed-integral PID, Slotine-Li adaptive (`no_std`);
//! - [`plants`]: friction models, voice-coil actuators, sensors;
//! - [`kinematics`]: the 3-PRPS manipulator and a Stewart-Gough platform;
//! - [`trajectories`]: reference generators and fine interpolation;
//! - [`simulation`] (the `stiction-simulation` crate, its items also here at the root): a
//!   [`Drive`] (controller + actuator + sensors), the multi-rate [`ClosedLoop`] of the
//!   manipulator, figures of merit ([`ErrorStats`], [`radial_errors`]), plots ([`figures`]),
//!   gain design for any axis ([`design`]), the 3-PRPS as one rigid body ([`dynamics`]);
//! - here: the paper's constants ([`paper`]) and its gains ([`tuning`]), the circle
//!   experiment ([`CircleScenario`]), the integrator as a friction estimator
//!   ([`EstimateScenario`], Fig. 2);
//! - logs of one axis in and out: [`MeasuredLog`] reads and writes a recording as CSV;
//!   [`identification`] gives the experiment to record one on a real axis, and records it (or a
//!   sum of sines) on the built-in plant;
//! - the method comparison: eight controllers ([`Method`], built by [`MethodDesign`]) against
//!   three friction models and four plant conditions on two paths ([`MethodComparison`]).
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
pub mod identification;
pub mod measured_log;

pub use error::Error;
pub use measured_log::{LogColumns, LogError, MeasuredLog};
#[cfg(feature = "figures")]
pub use simulation::figures;
pub use simulation::{
    AXIS_CSV_HEADER, Axis, AxisRecord, AxisSample, ClosedLoop, CoupledLoop, Drive, ErrorStats,
    Following, JointControl, JointSpaceServo, NotFollowed, PlateSample, RadialSample, Rates,
    Record, Recording, SensingConfig, Servo, Tick, Travel, angular_distance, distance_to_multiple,
    peak_angles, radial_errors, simulate_axis, time_series_header, write_time_series,
};
pub use stiction_app::{Setup, setup};
pub use stiction_paper::{
    Case, CaseResult, CircleRun, CircleScenario, Comparison, Condition, EstimateRun,
    EstimateScenario, Method, MethodComparison, MethodDesign, NominalFriction, PathKind,
    PointToPoint, tuning,
};
pub use stiction_plants::FrictionKind;

/// The README's Rust examples, compiled and run as doc tests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
