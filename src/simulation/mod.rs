//! The reusable simulation layer: drives, the multi-rate closed loop of a parallel mechanism,
//! what a run records, figures of merit, and plots (feature `figures`).
//!
//! Nothing here knows the paper: every number comes from the caller's configuration.

mod closed_loop;
mod drive;
#[cfg(feature = "figures")]
pub mod figures;
mod metrics;
mod record;
mod time_series;

pub use closed_loop::{ClosedLoop, Rates};
pub use drive::{Drive, SensingConfig, Tick};
pub use metrics::{
    ErrorStats, RadialSample, Travel, angular_distance, distance_to_multiple, peak_angles,
    radial_errors,
};
pub use record::{PlateSample, Record};
pub use time_series::{time_series_header, write_time_series};
