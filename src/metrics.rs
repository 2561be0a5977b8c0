//! The figures of merit the paper reports: radial error around the circle, its maximum and RMS,
//! and where its peaks lie.

use nalgebra::Vector3;

use crate::PlateSample;

/// Maximum absolute value and root mean square of an error series.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ErrorStats {
    /// Largest absolute error, m.
    pub max: f64,
    /// Root mean square, m.
    pub rms: f64,
}

impl ErrorStats {
    /// The statistics of `errors` (zero for an empty series).
    pub fn of(errors: impl IntoIterator<Item = f64>) -> Self {
        let (count, max, squares) = errors
            .into_iter()
            .fold((0usize, 0.0f64, 0.0f64), |(n, m, s), e| (n + 1, m.max(e.abs()), s + e * e));
        let rms = if count == 0 { 0.0 } else { (squares / count as f64).sqrt() };
        Self { max, rms }
    }
}

/// How far the plate travelled against how far it was commanded to, over a stretch of a run:
/// the lengths of the polylines through the commanded and the measured plate centres.
///
/// A plate that does not move (friction above what the current limit overcomes, zero gains, a
/// sensor the controller cannot use) sits still on its start point; on the circle that point
/// lies on the circle, so its radial error is zero, a perfect score. Comparing travels exposes it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Travel {
    /// Length of the commanded path, m.
    pub commanded: f64,
    /// Length of the measured path, m.
    pub measured: f64,
}

impl Travel {
    /// The smallest fraction of the commanded travel a run must cover to count as tracking.
    /// A run that tracks covers about all of it (measured errors and noise add a little), a plate
    /// that sticks covers almost none; half separates the two with a wide margin either side.
    pub const TRACKED_FRACTION: f64 = 0.5;

    /// The travels of the plate samples taken at or after `from_time` (s).
    #[must_use]
    pub fn of(plate: &[PlateSample], from_time: f64) -> Self {
        let after = || plate.iter().filter(move |s| s.time >= from_time);
        Self {
            commanded: path_length(after().map(|s| s.reference)),
            measured: path_length(after().map(|s| s.measured)),
        }
    }

    /// Whether the plate was commanded to move and covered at least
    /// [`TRACKED_FRACTION`](Self::TRACKED_FRACTION) of the commanded travel.
    #[must_use]
    pub fn tracked(&self) -> bool {
        self.commanded > 0.0 && self.measured >= Self::TRACKED_FRACTION * self.commanded
    }
}

/// Length of the polyline through `points`, m.
fn path_length(mut points: impl Iterator<Item = Vector3<f64>>) -> f64 {
    let Some(mut last) = points.next() else { return 0.0 };
    points
        .map(|p| {
            let step = (p - last).norm();
            last = p;
            step
        })
        .sum()
}

/// The radial error at one point of the circle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadialSample {
    /// Angle of the commanded point about the centre, degrees in `[0, 360)`, counter-clockwise
    /// from +x.
    pub angle_deg: f64,
    /// Measured distance from the centre minus the radius, m (positive: outside the circle).
    pub error: f64,
    /// Distance between measured and commanded centre of the plate, m.
    pub tracking_error: f64,
}

/// The radial errors of the plate samples taken at or after `from_time` (s), for a circle of
/// `radius` (m) about `centre` in the xy plane.
#[must_use]
pub fn radial_errors(
    plate: &[PlateSample],
    centre: Vector3<f64>,
    radius: f64,
    from_time: f64,
) -> Vec<RadialSample> {
    plate
        .iter()
        .filter(|s| s.time >= from_time)
        .map(|s| {
            let commanded = s.reference - centre;
            let measured = s.measured - centre;
            RadialSample {
                angle_deg: commanded.y.atan2(commanded.x).to_degrees().rem_euclid(360.0),
                error: measured.xy().norm() - radius,
                tracking_error: (s.measured - s.reference).norm(),
            }
        })
        .collect()
}

/// The angles (degrees) of the `count` largest peaks of `|error|`, largest first; each peak is
/// the largest value within `separation_deg` either side of it (angles wrap around).
#[must_use]
pub fn peak_angles(samples: &[RadialSample], count: usize, separation_deg: f64) -> Vec<f64> {
    let mut order: Vec<usize> = (0..samples.len()).collect();
    order.sort_by(|&a, &b| samples[b].error.abs().total_cmp(&samples[a].error.abs()));
    let mut peaks: Vec<f64> = Vec::with_capacity(count);
    for i in order {
        if peaks.len() == count {
            break;
        }
        let angle = samples[i].angle_deg;
        if peaks.iter().all(|&p| angular_distance(p, angle) >= separation_deg) {
            peaks.push(angle);
        }
    }
    peaks
}

/// Distance between two angles on the circle, degrees in `[0, 180]`.
#[must_use]
pub fn angular_distance(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// Distance (degrees) from `angle` to the nearest multiple of `spacing`.
#[must_use]
pub fn distance_to_multiple(angle: f64, spacing: f64) -> f64 {
    let r = angle.rem_euclid(spacing);
    r.min(spacing - r)
}
