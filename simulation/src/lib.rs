//! **stiction-simulation**: the reusable simulation of friction-compensated motion control:
//! drives (controller + actuator + sensors), single-axis runs, the multi-rate closed loop of a
//! parallel mechanism, its joint-space servo and coupled loop, what a run records, CSV time
//! series, figures of merit, the judgement of whether a run followed its reference, and plots
//! (feature `figures`); with gain design for any current-driven axis ([`design`]) and the 3-PRPS
//! manipulator as one rigid body ([`dynamics`]).
//!
//! Nothing here knows the paper: every number comes from the caller's configuration. (The
//! `paper()` constructors of the leaf crates, and [`dynamics::Disc::paper`], are published
//! parameter sets, not the paper's scenarios; those live in the `stiction` facade.)
//!
//! The rigid body is mechanism physics, and lives here because this is the lowest crate that
//! knows both the plants' [`CoupledPlant`](stiction_plants::CoupledPlant) (the joint-space
//! dynamics it supplies the body to) and the kinematics of the
//! [`ThreePrps`](stiction_kinematics::ThreePrps) (the Jacobian its mass matrix is built from),
//! and it is below the paper, which runs its scenarios on it.

pub mod autotune;
mod axis;
mod closed_loop;
mod coupled_loop;
mod csv_table;
pub mod design;
mod drive;
pub mod dynamics;
mod error;
#[cfg(feature = "figures")]
pub mod figures;
mod following;
pub mod frequency_response;
mod host;
pub mod hunting;
mod joint_space;
mod metrics;
mod record;
mod single_axis;
mod time_series;

pub use axis::Axis;
pub use closed_loop::{ClosedLoop, Rates};
pub use coupled_loop::{CoupledLoop, JointControl};
pub use csv_table::CsvTable;
pub use drive::{Drive, SensingConfig, Servo, Tick};
pub use error::Error;
pub use following::{Following, NotFollowed, check_drive, check_sensor};
pub use joint_space::JointSpaceServo;
pub use metrics::{
    ErrorStats, RadialSample, Travel, angular_distance, distance_to_multiple, peak_angles,
    radial_errors,
};
pub use record::{PlateSample, Record, Recording};
pub use single_axis::{AXIS_CSV_HEADER, AxisRecord, AxisSample, simulate_axis};
pub use stiction_core::{ConfigError, ErrorKind, Period, Real};
pub use time_series::{time_series_header, write_time_series};

/// The README's examples, compiled and run as doc tests (the crate documentation above is the
/// reference; the README is the package's page on crates.io).
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
