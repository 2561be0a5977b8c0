//! The logged samples of one axis, checked, and their derivatives at each full window.

use super::differentiate::SavitzkyGolay;
use super::{CurrentTiming, IdentifyConfig, IdentifyError};

/// One axis's sampled log. All columns have the length of `time`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Log<'a> {
    /// Sample times (s): strictly increasing, each interval within 1 % of the mean.
    pub time: &'a [f64],
    /// Measured position (m).
    pub position: &'a [f64],
    /// Coil current (A), timed as [`IdentifyConfig::current_timing`] says.
    pub current: &'a [f64],
    /// Measured velocity (m/s), if the axis has a velocity sensor: then it replaces the
    /// differentiated position (smoothed by the same window, to stay aligned with the force).
    pub velocity: Option<&'a [f64]>,
}

/// The log at the centres of the full windows (indices `M..n-M` of the log), with every
/// quantity aligned in time.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Samples {
    /// Sample period (s): the mean interval.
    pub period: f64,
    /// Position (m), as logged.
    pub position: Vec<f64>,
    /// The force `K_t i` (N) acting about the sample, unsmoothed (see [`CurrentTiming`]).
    pub force: Vec<f64>,
    /// The force smoothed by the window (N), for the dynamics fit: smoothing it as the
    /// positions are keeps both sides of `K_t i = m a + F(v)` seen through the same filter.
    pub smoothed_force: Vec<f64>,
    /// Velocity (m/s).
    pub velocity: Vec<f64>,
    /// Acceleration (m/s^2).
    pub acceleration: Vec<f64>,
    /// The smallest non-zero step between consecutive positions (m): the resolution the data
    /// show (`+inf` if the position never changes).
    pub resolution: f64,
    /// `M`.
    pub half_width: usize,
}

impl Samples {
    /// Checks `log` and differentiates it.
    pub(super) fn new(
        log: &Log<'_>,
        config: &IdentifyConfig,
        filter: &SavitzkyGolay,
    ) -> Result<Self, IdentifyError> {
        let period = check(log, filter)?;
        let held: Vec<f64> = match config.current_timing {
            // The first sample has no earlier current: its own stands in.
            CurrentTiming::Held => (0..log.current.len())
                .map(|k| 0.5 * (log.current[k.saturating_sub(1)] + log.current[k]))
                .collect(),
            CurrentTiming::Sampled => log.current.to_vec(),
        };
        let force: Vec<f64> = held.iter().map(|i| config.force_constant * i).collect();
        let m = filter.half_width();
        let centre = |x: &[f64]| x[m..x.len() - m].to_vec();
        let velocity = match log.velocity {
            Some(v) => filter.apply(v, 0, period),
            None => filter.apply(log.position, 1, period),
        };
        let resolution = log
            .position
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .filter(|&d| d > 0.0)
            .fold(f64::INFINITY, f64::min);
        Ok(Self {
            period,
            position: centre(log.position),
            smoothed_force: filter.apply(&force, 0, period),
            force: centre(&force),
            velocity,
            acceleration: filter.apply(log.position, 2, period),
            resolution,
            half_width: m,
        })
    }

    /// The number of samples (centres of full windows).
    pub(super) fn len(&self) -> usize {
        self.velocity.len()
    }

    /// Whether each sample slides, and which way: `Some(+1.0)` or `Some(-1.0)` when every
    /// speed in its window exceeds `rest_speed` with that sign (so that no stop is smoothed
    /// into it), `None` otherwise.
    pub(super) fn sliding(&self, rest_speed: f64) -> Vec<Option<f64>> {
        let m = self.half_width;
        let n = self.len();
        let direction = |v: f64| {
            if v > rest_speed {
                1
            } else if v < -rest_speed {
                -1
            } else {
                0
            }
        };
        let signs: Vec<i8> = self.velocity.iter().map(|&v| direction(v)).collect();
        (0..n)
            .map(|k| {
                let window = &signs[k.saturating_sub(m)..(k + m + 1).min(n)];
                let s = signs[k];
                (s != 0 && window.iter().all(|&w| w == s)).then_some(f64::from(s))
            })
            .collect()
    }
}

/// Checks the columns and returns the mean period.
fn check(log: &Log<'_>, filter: &SavitzkyGolay) -> Result<f64, IdentifyError> {
    let n = log.time.len();
    let columns = [
        ("position", Some(log.position)),
        ("current", Some(log.current)),
        ("velocity", log.velocity),
    ];
    for (column, values) in columns {
        let Some(values) = values else { continue };
        if values.len() != n {
            return Err(IdentifyError::LengthMismatch { column, len: values.len(), expected: n });
        }
        if let Some(index) = values.iter().position(|x| !x.is_finite()) {
            return Err(IdentifyError::NotFinite { column, index });
        }
    }
    if let Some(index) = log.time.iter().position(|x| !x.is_finite()) {
        return Err(IdentifyError::NotFinite { column: "time", index });
    }
    // Enough for a few windows of sliding data beyond the edges.
    let needed = 4 * (2 * filter.half_width() + 1);
    if n < needed {
        return Err(IdentifyError::TooFewSamples { got: n, needed });
    }
    if let Some(k) = log.time.windows(2).position(|w| w[1] <= w[0]) {
        return Err(IdentifyError::TimeNotIncreasing { index: k + 1 });
    }
    let period = (log.time[n - 1] - log.time[0]) / (n - 1) as f64;
    for (k, w) in log.time.windows(2).enumerate() {
        let interval = w[1] - w[0];
        if (interval - period).abs() > 0.01 * period {
            return Err(IdentifyError::NotUniform { index: k + 1, interval, period });
        }
    }
    Ok(period)
}
