//! The one view of a logged axis ([`Log`]), the one spacing rule every log is checked by
//! ([`MAX_SPACING_DEVIATION`]), and the samples the fits see: the log's derivatives at each
//! full window.

use stiction_core::validate::finite_rate;
use stiction_core::{ConfigError, ErrorKind, Period};

use super::differentiate::SavitzkyGolay;
use super::{CurrentTiming, IdentifyConfig, IdentifyError};

/// How far a time step may be from the log's *median* step, as a fraction of the median: 1 %.
/// The differentiators assume uniform sampling; a step 1 % off changes a velocity estimate by
/// about 1 %, within what the fit tolerates, while a dropped sample (a step of twice the
/// median) would double it.
///
/// Why the median and not the mean: a fault is one step, and the median of the steps does not
/// move with it, so the error names the faulty step. The mean does: in a short log one dropped
/// sample pulls it far enough that good steps fail first (four rows 1, 1 and 2 ms apart have a
/// mean of 1.33 ms, 25 % from every step). Both [`Log`] (in [`identify`](crate::identify)) and
/// [`MeasuredLog`](crate::MeasuredLog) check by this rule. The differentiators still divide by
/// the mean step, `(t_n - t_0) / n`: within the rule it is within 1 % of the median, and it is
/// the clock's rate over the whole log, which timestamp jitter does not bias step by step.
pub const MAX_SPACING_DEVIATION: f64 = 0.01;

/// The median step of `time` (at least two values).
pub(crate) fn median_step(time: &[f64]) -> f64 {
    let mut steps: Vec<f64> = time.windows(2).map(|w| w[1] - w[0]).collect();
    let middle = steps.len() / 2;
    *steps.select_nth_unstable_by(middle, f64::total_cmp).1
}

/// The first index `k` whose step `time[k] - time[k - 1]` is more than
/// [`MAX_SPACING_DEVIATION`] off `median`, if any.
pub(crate) fn irregular_step(time: &[f64], median: f64) -> Option<usize> {
    (1..time.len())
        .find(|&k| ((time[k] - time[k - 1]) - median).abs() > MAX_SPACING_DEVIATION * median)
}

/// One axis's sampled log, borrowed: the view [`identify`](crate::identify) reads, of columns
/// held anywhere (a [`MeasuredLog`](crate::MeasuredLog) gives one with
/// [`view`](crate::MeasuredLog::view)). All columns have the length of `time`.
///
/// ```
/// use stiction_identification::{IdentifyConfig, IdentifyError, Log, identify};
///
/// let time: Vec<f64> = (0..100).map(|k| f64::from(k) * 1e-3).collect();
/// let position = vec![0.0; 100];
/// // One current too few: the columns must match.
/// let current = vec![0.0; 99];
/// let log = Log { time: &time, position: &position, current: &current, velocity: None };
/// let err = identify(&log, &IdentifyConfig::new(0.8)).unwrap_err();
/// assert_eq!(err, IdentifyError::LengthMismatch { column: "current", len: 99, expected: 100 });
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Log<'a> {
    /// Sample times (s): strictly increasing, each interval within [`MAX_SPACING_DEVIATION`]
    /// of the median.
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
    /// The whole logged position column (m).
    pub log_position: Vec<f64>,
    /// The force `K_t i` (N) acting about the sample, unsmoothed (see [`CurrentTiming`]).
    pub force: Vec<f64>,
    /// The force smoothed by the window (N), for the dynamics fit: smoothing it as the
    /// positions are keeps both sides of `K_t i = m a + F(v)` seen through the same filter.
    pub smoothed_force: Vec<f64>,
    /// Velocity (m/s): the smoothed central difference (or measured velocity).
    pub velocity: Vec<f64>,
    /// Acceleration (m/s^2).
    pub acceleration: Vec<f64>,
    /// The quantization step of the readings (m), if they are quantized (see [`quantum`]);
    /// zero if not.
    pub resolution: f64,
    /// The standard deviation of the readings' error (m), from their quantization and their
    /// noise (see [`reading_error`]); infinite when the velocity is measured, whose noise the
    /// positions do not tell.
    pub reading_error: f64,
    /// The unsmoothed velocity (m/s) at the log's samples `1..n-1`: the central difference of
    /// the positions (or the measured velocity). The smoothed `velocity` is the curvature
    /// kernel over it: sample `k`'s is taps `k..k + 2M - 1` of this.
    pub raw_velocity: Vec<f64>,
    /// The curvature kernel (see [`SavitzkyGolay::curvature_kernel`]).
    pub kernel: Vec<f64>,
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
        // Everything through the curvature kernel (see `SavitzkyGolay::curvature_kernel`),
        // whose `2M - 1` taps centred on the interior samples `1..n-1` give the centres
        // `M..n-M`.
        let h = filter.curvature_kernel();
        let smooth = |x: &[f64]| -> Vec<f64> {
            x.windows(h.len()).map(|w| w.iter().zip(&h).map(|(a, b)| a * b).sum()).collect()
        };
        let x = log.position;
        let differences =
            |f: &dyn Fn(usize) -> f64| -> Vec<f64> { (1..x.len() - 1).map(f).collect() };
        let central = differences(&|k| (x[k + 1] - x[k - 1]) / (2.0 * period));
        let second = differences(&|k| (x[k + 1] - 2.0 * x[k] + x[k - 1]) / (period * period));
        let raw_velocity = match log.velocity {
            Some(v) => v[1..v.len() - 1].to_vec(),
            None => central,
        };
        let velocity = smooth(&raw_velocity);
        let acceleration = smooth(&second);
        let smoothed_force = smooth(&force[1..force.len() - 1]);
        // The fits sum the squares of every column (a sum that overflows made the SVD loop
        // forever on infinities, or the estimates NaN). The smoothed columns start at the
        // log's sample `M`.
        for (quantity, values, first) in [
            ("current", log.current, 0),
            ("velocity", &velocity, m),
            ("acceleration", &acceleration, m),
        ] {
            if let Some(k) = overflow(values) {
                return Err(IdentifyError::Overflow { quantity, index: first + k });
            }
        }
        // Currents whose forces overflow, or whose squares vanish where the currents' do not
        // (the fits' sums of squares would be lost): the force constant scales them so.
        let squares = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>();
        let vanish =
            squares(&force) < f64::MIN_POSITIVE && squares(log.current) >= f64::MIN_POSITIVE;
        if vanish || overflow(&force).or(overflow(&smoothed_force)).is_some() {
            let error = ConfigError::new("force_constant", ErrorKind::Overflow);
            return Err(error.into());
        }
        let resolution = quantum(log.position);
        let reading_error = match log.velocity {
            Some(_) => f64::INFINITY,
            None => reading_error(log.position, resolution),
        };
        Ok(Self {
            period,
            position: centre(log.position),
            log_position: log.position.to_vec(),
            smoothed_force,
            force: centre(&force),
            velocity,
            acceleration,
            resolution,
            reading_error,
            raw_velocity,
            kernel: h,
            half_width: m,
        })
    }

    /// Whether the readings are fine enough for the unsmoothed velocities, their central
    /// differences, to stand for the motion at `rest_speed`: their noise, `sqrt(2)` readings'
    /// errors over two periods, a tenth of it or less. Then it biases a curve through them by
    /// under 1 % of its drop at the slowest sliding speed (a curve through a noisy speed is off
    /// by `F'' var / 2`, and it bends over `rest_speed` at the least), and a stop shows in each
    /// interval's displacement.
    pub(super) fn fine(&self, rest_speed: f64) -> bool {
        self.reading_error / (core::f64::consts::SQRT_2 * self.period) <= 0.1 * rest_speed
    }

    /// The number of samples (centres of full windows).
    pub(super) fn len(&self) -> usize {
        self.velocity.len()
    }

    /// Each sample's direction and a bound on the slowest speed in its window: `(+-1, speed)`
    /// when every velocity in the window has the sign of the sample's, `(0, 0)` otherwise. A
    /// sample slides at `speed` when the bound exceeds it, so that no slower motion (a stop,
    /// a reversal, the Stribeck region) is smoothed into it.
    ///
    /// The bound is the smallest smoothed speed in the window, and at most what the
    /// unsmoothed readings allow: smoothing hides a stop after fast motion (the window's mean
    /// speed stays high), the readings do not. Quantized readings that stay equal over `L`
    /// consecutive intervals of the window's positions bound it by `resolution / (L T)` (the
    /// unchanged readings of a held mass); [fine](Self::fine) continuous readings bound it by
    /// each interval's displacement in the sample's direction plus three standard errors of a
    /// difference of two readings, over `T` (coarser ones could not tell a stop from motion at
    /// `rest_speed` by it). Without the second, a continuous noise-free log of an axis that
    /// stick-slips slid in every window whose smoothed speeds stayed up, stops and all.
    pub(super) fn window_speeds(&self, rest_speed: f64) -> Vec<(f64, f64)> {
        let m = self.half_width;
        let n = self.len();
        let fine = self.resolution == 0.0 && self.fine(rest_speed);
        let allowance = 3.0 * core::f64::consts::SQRT_2 * self.reading_error;
        // The least displacement of each window's 2M intervals, forward and backward.
        let steps: Vec<f64> = self.log_position.windows(2).map(|w| w[1] - w[0]).collect();
        let (least_forward, least_backward) = if fine {
            let backward: Vec<f64> = steps.iter().map(|d| -d).collect();
            (sliding_min(&steps, 2 * m), sliding_min(&backward, 2 * m))
        } else {
            (Vec::new(), Vec::new())
        };
        (0..n)
            .map(|k| {
                let s = self.velocity[k].signum();
                let window = &self.velocity[k.saturating_sub(m)..(k + m + 1).min(n)];
                let smoothed = window.iter().map(|v| s * v).fold(f64::INFINITY, f64::min);
                // The window's positions are the log's k..=k + 2M.
                let positions = &self.log_position[k..=k + 2 * m];
                let held = longest_flat(positions);
                let slowest = if held > 0 {
                    smoothed.min(self.resolution / (held as f64 * self.period))
                } else {
                    smoothed
                };
                let slowest = if fine {
                    let least = if s > 0.0 { least_forward[k] } else { least_backward[k] };
                    slowest.min((least + allowance) / self.period)
                } else {
                    slowest
                };
                if slowest > 0.0 { (s, slowest) } else { (0.0, 0.0) }
            })
            .collect()
    }
}

/// The step of quantized readings: the smallest non-zero step between consecutive readings,
/// if at least 99 % of the non-zero steps are whole multiples of it (to 0.1 %), and otherwise
/// zero (readings of a continuous sensor, or quantized too finely to tell). A log that never
/// moves gives zero too.
fn quantum(x: &[f64]) -> f64 {
    let steps: Vec<f64> = x.windows(2).map(|w| (w[1] - w[0]).abs()).filter(|&d| d > 0.0).collect();
    let q = steps.iter().copied().fold(f64::INFINITY, f64::min);
    let whole = steps.iter().filter(|&&d| ((d / q).round() - d / q).abs() < 1e-3).count();
    if q.is_finite() && whole as f64 >= 0.99 * steps.len() as f64 { q } else { 0.0 }
}

/// The least of each `width` consecutive values of `x` (`x.len() - width + 1` of them), in
/// one pass: a queue of the indices of the values that can still be a later window's least
/// (a window of 620 samples at 20 kHz made the direct minimum most of an identification's time).
fn sliding_min(x: &[f64], width: usize) -> Vec<f64> {
    let mut queue: std::collections::VecDeque<usize> = std::collections::VecDeque::new();
    let mut out = Vec::with_capacity((x.len() + 1).saturating_sub(width));
    for (j, &v) in x.iter().enumerate() {
        while queue.back().is_some_and(|&b| x[b] >= v) {
            queue.pop_back();
        }
        queue.push_back(j);
        if queue.front().is_some_and(|&f| f + width <= j) {
            queue.pop_front();
        }
        if j + 1 >= width {
            out.push(x[*queue.front().expect("holds j")]);
        }
    }
    out
}

/// The standard deviation of the error of readings `x` (m) with quantization step
/// `resolution`: the larger of the quantization's `q / sqrt(12)` and the white noise that the
/// third differences show, `median |d3 x| / (0.6745 sqrt(20))` (a third difference of white
/// noise has `sqrt(20)` times its standard deviation, and the median absolute value of a
/// normal variable is 0.6745 of its standard deviation; the median ignores the few large third
/// differences where motion starts or stops). Smooth motion adds its third derivative times
/// `T^3` to a third difference, so a fast, strongly curved log reads as noisier than it is:
/// the side on which the fit stays careful.
fn reading_error(x: &[f64], resolution: f64) -> f64 {
    let mut third: Vec<f64> =
        x.windows(4).map(|w| (w[3] - 3.0 * w[2] + 3.0 * w[1] - w[0]).abs()).collect();
    let noise = if third.is_empty() {
        0.0
    } else {
        let middle = third.len() / 2;
        *third.select_nth_unstable_by(middle, f64::total_cmp).1 / (0.6745 * 20f64.sqrt())
    };
    noise.max(resolution / 12f64.sqrt())
}

/// The first index of `x` by which the running sum of its squares is not finite, if any.
fn overflow(x: &[f64]) -> Option<usize> {
    let mut sum = 0.0;
    x.iter().position(|v| {
        sum += v * v;
        !sum.is_finite()
    })
}

/// The longest run of consecutive equal values, in intervals.
fn longest_flat(x: &[f64]) -> usize {
    let (mut longest, mut run) = (0, 0);
    for w in x.windows(2) {
        run = if w[1] == w[0] { run + 1 } else { 0 };
        longest = longest.max(run);
    }
    longest
}

/// Checks the columns and returns the mean period (see [`MAX_SPACING_DEVIATION`] for why the
/// mean).
fn check(log: &Log<'_>, filter: &SavitzkyGolay) -> Result<f64, IdentifyError> {
    // Enough for a few windows of sliding data beyond the edges.
    check_columns(log, 4 * (2 * filter.half_width() + 1))
}

/// Checks the columns as [`check`] does, with at least `needed` rows, and returns the mean
/// period.
pub(super) fn check_columns(log: &Log<'_>, needed: usize) -> Result<f64, IdentifyError> {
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
    if n < needed {
        return Err(IdentifyError::TooFewSamples { got: n, needed });
    }
    if let Some(k) = log.time.windows(2).position(|w| w[1] <= w[0]) {
        return Err(IdentifyError::TimeNotIncreasing { index: k + 1 });
    }
    let period = check_period((log.time[n - 1] - log.time[0]) / (n - 1) as f64)?;
    let median = median_step(log.time);
    if let Some(index) = irregular_step(log.time, median) {
        let interval = log.time[index] - log.time[index - 1];
        return Err(IdentifyError::NotUniform { index, interval, median });
    }
    Ok(period)
}

/// The mean `period` (s) of a log, if the differentiators can divide by it: a valid
/// [`Period`] (finite, positive, with a finite rate), whose rate squared is finite too, for the
/// acceleration (a period of 1e-200 s passes `Period`, but its square is zero).
pub(super) fn check_period(period: f64) -> Result<f64, IdentifyError> {
    Period::new(period)
        .and_then(|p| finite_rate("period", p.seconds() * p.seconds()))
        .map(|_| period)
        .map_err(|_| IdentifyError::PeriodOutOfRange { period })
}
