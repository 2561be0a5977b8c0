//! One axis under one controller along any scalar path: the experiment for a user's own axis.

use std::io::Write;

use stiction_controllers::{Controller, Reference, Terms};
use stiction_core::validate::{at_most, non_negative};
use stiction_trajectories::Trajectory;

use nalgebra::Vector3;

use super::{Axis, Drive, ErrorStats, Following, Rates, SensingConfig};
use crate::CsvTable;
use crate::Error;

/// One control period of a single-axis run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisSample {
    /// Time at the start of the period, s.
    pub time: f64,
    /// The commanded position, m.
    pub reference: f64,
    /// The commanded velocity, m/s.
    pub reference_velocity: f64,
    /// The sensor's reading, m.
    pub measured: f64,
    /// The velocity estimate the controller saw, m/s.
    pub velocity_estimate: f64,
    /// The true position at `time`, m.
    pub position: f64,
    /// The true velocity at `time`, m/s.
    pub velocity: f64,
    /// The controller's command, A.
    pub command: f64,
    /// The current the actuator applies from `time` to the next sample (the command within the
    /// actuator's current limit; zero for a non-finite command), A.
    pub current: f64,
    /// The controller's terms, A.
    pub terms: Terms<f64>,
    /// The mean friction force over the period, N (opposing motion).
    pub friction: f64,
}

impl AxisSample {
    /// The tracking error of the true position against the reference at `time`, m.
    #[must_use]
    pub fn error(&self) -> f64 {
        self.reference - self.position
    }

    /// The sample's values in the order of [`AXIS_CSV_HEADER`] (the CSV file's columns).
    #[must_use]
    pub fn row(&self) -> [f64; 14] {
        let t = self.terms;
        [
            self.time,
            self.reference,
            self.reference_velocity,
            self.measured,
            self.velocity_estimate,
            self.position,
            self.velocity,
            self.command,
            self.current,
            t.proportional,
            t.integral,
            t.derivative,
            t.feedforward,
            self.friction,
        ]
    }
}

/// Everything a single-axis run recorded, one [`AxisSample`] per control period.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AxisRecord {
    /// The samples, in time order.
    pub samples: Vec<AxisSample>,
}

/// The CSV header of [`AxisRecord::write_csv`], units in the names.
pub const AXIS_CSV_HEADER: [&str; 14] = [
    "time_s",
    "reference_m",
    "reference_velocity_m_s",
    "measured_position_m",
    "velocity_estimate_m_s",
    "true_position_m",
    "true_velocity_m_s",
    "command_a",
    "current_a",
    "proportional_a",
    "integral_a",
    "derivative_a",
    "feedforward_a",
    "friction_n",
];

impl AxisRecord {
    /// Statistics of the tracking error from `from` (s) on, m.
    #[must_use]
    pub fn tracking(&self, from: f64) -> ErrorStats {
        ErrorStats::of(self.samples.iter().filter(|s| s.time >= from).map(AxisSample::error))
    }

    /// How closely the axis followed its reference from `from` (s) on; the reference's
    /// excursion is over the whole record.
    #[must_use]
    pub fn following(&self, from: f64) -> Following {
        let point = |x: f64| Vector3::new(x, 0.0, 0.0);
        Following::of(
            self.samples.iter().map(|s| (s.time >= from, point(s.reference), point(s.position))),
        )
    }

    /// Writes the record as CSV with the header [`AXIS_CSV_HEADER`]; every number in its
    /// shortest round-trip form, so reading the file back gives the same values bit for bit.
    ///
    /// # Errors
    /// The writer's.
    pub fn write_csv(&self, writer: impl Write) -> std::io::Result<()> {
        let mut table = CsvTable::new(writer, AXIS_CSV_HEADER)?;
        for s in &self.samples {
            table.numbers(s.row())?;
            table.end_row()?;
        }
        table.finish()
    }
}

/// Runs `controller` on a fresh plant of `axis` ([`Axis::build`]: its actuator in its drive
/// train) sensed by `sensing` along `path` for `duration` (s), from rest at the path's start,
/// and records every period: samples at `0, h, ..., ` up to `duration`. With a drive train the
/// controller reads the side the sensor is on, and the record's true position and velocity are
/// that side's.
///
/// # Errors
/// An invalid axis (drive train included) or sensing configuration, a velocity estimate at another period than the
/// actuator's, or a `duration` that is negative or longer than a record holds
/// ([`Rates::MAX_TICKS`] periods), naming `duration`.
pub fn simulate_axis<C, P>(
    axis: &Axis,
    sensing: &SensingConfig,
    controller: C,
    path: &P,
    duration: f64,
) -> Result<AxisRecord, Error>
where
    C: Controller<f64>,
    P: Trajectory<Scalar = f64, Point = f64>,
{
    let h = axis.actuator.period.seconds();
    non_negative("duration", duration)?;
    let longest = Rates::MAX_TICKS as f64 * h;
    at_most("duration", duration, longest)?;
    // Samples at 0, h, ..., up to the duration (1e-9 of a period absorbs the rounding of the
    // division); at most MAX_TICKS + 1.
    let ticks = (duration / h + 1e-9).floor() as usize + 1;
    let start = path.sample(0.0).position;
    let mut drive = Drive::new(controller, axis.build()?, sensing, start)?;
    let mut samples = Vec::with_capacity(ticks);
    for k in 0..ticks {
        let time = k as f64 * h;
        let wanted = path.sample(time);
        let reference = Reference::new(wanted.position, wanted.velocity, wanted.acceleration);
        let before = drive.actuator().state();
        let tick = drive.tick(&reference);
        samples.push(AxisSample {
            time,
            reference: wanted.position,
            reference_velocity: wanted.velocity,
            measured: tick.measurement.position,
            velocity_estimate: tick.measurement.velocity,
            position: before.position,
            velocity: before.velocity,
            command: tick.output.command,
            current: drive.actuator().current(),
            terms: tick.output.terms,
            friction: drive.actuator().friction_force(),
        });
    }
    Ok(AxisRecord { samples })
}
