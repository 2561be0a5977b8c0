//! A run's per-tick joint record as a CSV time series, one row per control tick.

use std::io::{self, Write};

use super::Record;
use crate::CsvTable;

/// One per-tick series of a [`Record`], all six joints.
type Series = fn(&Record) -> &[[f64; 6]];

/// The series of one joint written for each tick, as `j{joint}_{suffix}` (the unit last).
const JOINT_SERIES: [(&str, Series); 10] = [
    ("reference_m", |r| &r.joint_reference),
    ("reference_velocity_m_s", |r| &r.joint_reference_velocity),
    ("measured_position_m", |r| &r.joint_measured),
    ("velocity_estimate_m_s", |r| &r.joint_velocity),
    ("command_a", |r| &r.joint_command),
    ("p_a", |r| &r.joint_proportional),
    ("i_a", |r| &r.joint_integral),
    ("d_a", |r| &r.joint_derivative),
    ("feedforward_a", |r| &r.joint_feedforward),
    ("friction_n", |r| &r.joint_friction),
];

/// The header [`write_time_series`] writes: `method`, `time_s`, then for each joint `j` of 0..6
/// `j{j}_reference_m`, `j{j}_reference_velocity_m_s`, `j{j}_measured_position_m` (the sensor's
/// reading), `j{j}_velocity_estimate_m_s` (the controller's), `j{j}_command_a`, the controller's terms `j{j}_p_a`,
/// `j{j}_i_a`, `j{j}_d_a`, `j{j}_feedforward_a`, and `j{j}_friction_n` (the plant's friction
/// force).
#[must_use]
pub fn time_series_header() -> Vec<String> {
    let joints = (0..6).flat_map(|j| JOINT_SERIES.iter().map(move |(s, _)| format!("j{j}_{s}")));
    ["method".to_owned(), "time_s".to_owned()].into_iter().chain(joints).collect()
}

/// Writes the joint records of several runs as one CSV table in long form: the
/// [`time_series_header`], then each run's ticks in order, each row labelled with its run's
/// `method` (one file for a comparison, to be split by that column). Numbers are written in
/// the shortest form that reads back to the same `f64`.
///
/// # Errors
/// A failed write.
pub fn write_time_series<'a>(
    out: impl Write,
    runs: impl IntoIterator<Item = (&'a str, &'a Record)>,
) -> io::Result<()> {
    let mut table = CsvTable::new(out, time_series_header())?;
    for (method, record) in runs {
        let series = JOINT_SERIES.map(|(_, series)| series(record));
        for (tick, &time) in record.time.iter().enumerate() {
            table.label(method)?;
            table.number(time)?;
            for joint in 0..6 {
                table.numbers(series.iter().map(|values| values[tick][joint]))?;
            }
            table.end_row()?;
        }
    }
    table.finish()
}
