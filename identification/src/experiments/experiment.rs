//! The identification experiment a user runs on a real axis: constant-velocity moves both ways
//! at log-spaced speeds with dwells between them, and a slow current ramp at rest each way for
//! the breakaway force.

use std::io::{self, Write};

use serde::Serialize;

use stiction_core::validate::{
    at_least, at_most, derived, finite, non_negative, positive, too_small,
};
use stiction_core::{ConfigError, Period};
use stiction_trajectories::{MotionLimits, Sample, Sequence, Shape, Trajectory};

use stiction_simulation::CsvTable;

/// What the axis does in one segment of the [`Experiment`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Segment {
    /// At rest under the position loop.
    Dwell,
    /// At rest with the loop open and the current ramping up (positive direction).
    RampPositive,
    /// At rest with the loop open and the current ramping down (negative direction).
    RampNegative,
    /// Moving toward `start + stroke` at one speed.
    MovePositive,
    /// Moving back toward `start`.
    MoveNegative,
}

impl Segment {
    /// The segment's name in the CSV's `segment` column.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Dwell => "dwell",
            Self::RampPositive => "ramp+",
            Self::RampNegative => "ramp-",
            Self::MovePositive => "move+",
            Self::MoveNegative => "move-",
        }
    }

    /// Whether the loop is open and the current ramps.
    #[must_use]
    pub fn is_ramp(self) -> bool {
        self.ramp_direction().is_some()
    }

    /// The ramp's direction, +1 or -1; `None` when not a ramp.
    fn ramp_direction(self) -> Option<f64> {
        match self {
            Self::RampPositive => Some(1.0),
            Self::RampNegative => Some(-1.0),
            _ => None,
        }
    }
}

/// The parameters of an [`Experiment`]; [`ExperimentConfig::paper_axis`] gives one for the
/// paper's axis. Serialised (for an example's JSON summary) under the field names, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ExperimentConfig {
    /// Where the axis rests, ramps and starts every move out, m (finite).
    pub start: f64,
    /// The length of every move, m (positive): out to `start + stroke` and back.
    pub stroke: f64,
    /// The slowest move's speed, m/s (positive): below the Stribeck velocity, so that the fit
    /// sees the friction fall.
    pub min_speed: f64,
    /// The fastest move's speed, m/s (at least `min_speed`).
    pub max_speed: f64,
    /// How many speeds, log-spaced from `min_speed` to `max_speed` (1 to [`MAX_SPEEDS`]; at
    /// least 2 when the speeds differ).
    pub speeds: usize,
    /// The acceleration into and out of each move's cruise, m/s² (positive): high enough that
    /// the fastest move cruises over at least half the stroke.
    pub acceleration: f64,
    /// The rest after every move and ramp (and before the first), s (not negative): long enough
    /// for the position loop to settle.
    pub dwell: f64,
    /// How fast the breakaway ramp's current rises, A/s (positive): slow enough that the
    /// axis is quasi-static when it breaks away.
    pub ramp_rate: f64,
    /// The ramp's last current, A (positive): above the breakaway current `F_s / K_t`.
    pub ramp_peak: f64,
    /// How far the axis may move during a ramp, m (positive): a drive running the ramp hands
    /// back to the position loop once the axis has moved this far from where the ramp began
    /// (the axis has broken away; a ramp that went on would accelerate it to the end of its
    /// stroke).
    pub breakaway_travel: f64,
}

/// The most speeds an experiment has: 32 (its path has a fixed capacity of segments).
pub const MAX_SPEEDS: usize = 32;

/// Segments of the path: the first dwell, the two ramps with a dwell after each, and per speed a
/// move out, a dwell, a move back and a dwell.
const SEGMENTS: usize = 5 + 4 * MAX_SPEEDS;

impl ExperimentConfig {
    /// An experiment for the paper's voice-coil axis (±3 mm stroke, 0.044 kg, 0.8 N/A): moves
    /// of 4 mm from -2 mm at ten speeds from 0.2 mm/s (a fifth of the 1 mm/s Stribeck velocity
    /// of the presets) to 50 mm/s, accelerating at 5 m/s² (0.22 N); 0.5 s dwells; ramps of
    /// 0.5 A/s (0.4 N/s) to 1.5 A (1.2 N, twice the 0.6 N breakaway of the presets at
    /// `F_c = 0.4 N`), ended after 20 µm of motion (four counts of the paper's 5 µm sensor).
    /// About 105 s in all.
    #[must_use]
    pub fn paper_axis() -> Self {
        Self {
            start: -2e-3,
            stroke: 4e-3,
            min_speed: 2e-4,
            max_speed: 5e-2,
            speeds: 10,
            acceleration: 5.0,
            dwell: 0.5,
            ramp_rate: 0.5,
            ramp_peak: 1.5,
            breakaway_travel: 20e-6,
        }
    }

    /// A short experiment for the stiff 20 kHz loop ([`AxisSimulation::stiff`](super::AxisSimulation::stiff)),
    /// which a record of 600 000 samples bounds at 30 s: 1 mm moves from -0.5 mm at eight
    /// speeds from 0.3 to 20 mm/s (0.55, 1.0, 1.8 and 3.3 mm/s among them, across the Stribeck
    /// region of the presets), 0.2 s dwells, ramps at 1 A/s to 1.2 A. About 21 s.
    #[must_use]
    pub fn stiff_axis() -> Self {
        Self {
            start: -0.5e-3,
            stroke: 1e-3,
            min_speed: 3e-4,
            max_speed: 2e-2,
            speeds: 8,
            acceleration: 5.0,
            dwell: 0.2,
            ramp_rate: 1.0,
            ramp_peak: 1.2,
            breakaway_travel: 20e-6,
        }
    }

    /// The validated configuration.
    fn validated(self) -> Result<Self, ConfigError> {
        finite("start", self.start)?;
        let stroke = positive("stroke", self.stroke)?;
        derived("stroke", stroke, self.start + stroke)?;
        let min_speed = positive("min_speed", self.min_speed)?;
        // The slowest move lasts about `stroke / min_speed`: it must be finite.
        derived("min_speed", min_speed, stroke / min_speed)?;
        let max_speed =
            at_least("max_speed", finite("max_speed", self.max_speed)?, "min_speed", min_speed)?;
        let fewest = if max_speed > min_speed { 2 } else { 1 };
        if self.speeds < fewest {
            return Err(too_small("speeds", fewest as f64));
        }
        at_most("speeds", self.speeds as f64, MAX_SPEEDS as f64)?;
        let acceleration = positive("acceleration", self.acceleration)?;
        // Accelerating and braking take `v² / a` of the stroke: at most half of it.
        let shortest = 2.0 * max_speed * max_speed / acceleration;
        derived("max_speed", max_speed, shortest)?;
        if stroke < shortest {
            return Err(too_small("stroke", shortest));
        }
        non_negative("dwell", self.dwell)?;
        let rate = positive("ramp_rate", self.ramp_rate)?;
        let peak = positive("ramp_peak", self.ramp_peak)?;
        derived("ramp_rate", rate, peak / rate)?;
        positive("breakaway_travel", self.breakaway_travel)?;
        Ok(self)
    }
}

/// The identification experiment: the reference path and the open-loop current ramps, sampled
/// at any time, and exported as CSV at a chosen sample period.
///
/// The timeline, from `t = 0`: a dwell at `start`; a ramp of the current from 0 up to
/// `+ramp_peak` at `ramp_rate` with the reference holding at `start`, a dwell; the same ramp
/// down to `-ramp_peak`, a dwell; then for each speed, slowest first, a move to
/// `start + stroke` cruising at that speed, a dwell, the move back, a dwell. The moves are
/// trapezoidal-velocity [`Profile`](stiction_trajectories::Profile)s within the speed and
/// `acceleration` (a [`Sequence`] of the trajectories crate).
///
/// During a ramp the drive opens its position loop and applies the ramp's current (as
/// feed-forward with zero gains, or in current mode), until the axis has moved
/// `breakaway_travel` from where the ramp began; then it closes the loop again for the rest of
/// the segment (the reference holds at `start`).
///
/// ```
/// use stiction_core::Period;
/// use stiction_identification::{Experiment, ExperimentConfig};
/// let experiment = Experiment::new(ExperimentConfig::paper_axis())?;
/// assert!((experiment.duration() - 104.6).abs() < 0.1);
/// // The file a drive plays, sampled at 1 kHz: a header and one row per millisecond.
/// let mut csv = Vec::new();
/// experiment.write_csv(Period::new(1e-3)?, &mut csv)?;
/// assert_eq!(csv.iter().filter(|&&b| b == b'\n').count(), 1 + 104_587);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Experiment {
    config: ExperimentConfig,
    path: Sequence<f64, SEGMENTS>,
    /// The start time (s) and kind of every segment of `path`, in order.
    segments: Vec<(f64, Segment)>,
}

/// One sample of the [`Experiment`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExperimentSample {
    /// Time, s.
    pub time: f64,
    /// The segment it is in.
    pub segment: Segment,
    /// The reference (position m, velocity m/s, acceleration m/s²).
    pub reference: Sample<f64>,
    /// The open-loop current of a ramp, A (0 outside the ramps).
    pub ramp_current: f64,
}

impl Experiment {
    /// The experiment of `config`.
    ///
    /// # Errors
    /// A [`ConfigError`] naming the first invalid parameter: a non-finite `start`; a `stroke`,
    /// `min_speed`, `acceleration`, `ramp_rate`, `ramp_peak` or `breakaway_travel` that is not
    /// positive; `max_speed` below `min_speed`; `speeds` outside 1 to [`MAX_SPEEDS`] (or 1 when
    /// the speeds differ); a `stroke` too short for the fastest move to cruise over half of it
    /// at this `acceleration`; a negative `dwell`.
    pub fn new(config: ExperimentConfig) -> Result<Self, ConfigError> {
        let config = config.validated()?;
        let ramp = config.ramp_peak / config.ramp_rate;
        let (start, end) = (config.start, config.start + config.stroke);
        let mut path = Sequence::new(start)?;
        let mut kinds = vec![Segment::Dwell];
        path = path.dwell(config.dwell)?;
        for kind in [Segment::RampPositive, Segment::RampNegative] {
            path = path.dwell(ramp)?.dwell(config.dwell)?;
            kinds.extend([kind, Segment::Dwell]);
        }
        for speed in speeds(&config) {
            let shape = Shape::Limited(MotionLimits::new(speed, config.acceleration));
            path = path.move_to(end, shape)?.dwell(config.dwell)?;
            path = path.move_to(start, shape)?.dwell(config.dwell)?;
            kinds.extend([Segment::MovePositive, Segment::Dwell]);
            kinds.extend([Segment::MoveNegative, Segment::Dwell]);
        }
        let segments = path.segment_starts().zip(kinds).collect();
        Ok(Self { config, path, segments })
    }

    /// The validated configuration.
    #[must_use]
    pub fn config(&self) -> &ExperimentConfig {
        &self.config
    }

    /// The speeds of the moves, m/s, slowest first.
    #[must_use]
    pub fn speeds(&self) -> Vec<f64> {
        speeds(&self.config).collect()
    }

    /// How long the experiment lasts, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.path.duration().unwrap_or(0.0)
    }

    /// The experiment at time `t` (s); after its end it rests at `start`.
    #[must_use]
    pub fn sample(&self, t: f64) -> ExperimentSample {
        let (index, segment) = self.segment_at(t);
        let ramp_current = match (segment.ramp_direction(), index) {
            (Some(direction), Some(index)) => {
                let elapsed = t - self.segments[index].0;
                direction * (self.config.ramp_rate * elapsed).min(self.config.ramp_peak)
            }
            _ => 0.0,
        };
        ExperimentSample { time: t, segment, reference: self.path.sample(t), ramp_current }
    }

    /// The index and kind of the segment at `t`: the last that has started (zero-length ones
    /// give way to their successor, as in the [`Sequence`]); a dwell before the start and
    /// after the end.
    pub(crate) fn segment_at(&self, t: f64) -> (Option<usize>, Segment) {
        let started = self.segments.partition_point(|(start, _)| *start <= t);
        match started.checked_sub(1) {
            Some(index) if t <= self.duration() => (Some(index), self.segments[index].1),
            _ => (None, Segment::Dwell),
        }
    }

    /// The samples at `0, h, 2h, ...` up to the end (`h` the `period`).
    pub fn samples(&self, period: Period<f64>) -> impl Iterator<Item = ExperimentSample> + '_ {
        let h = period.seconds();
        // The duration is finite and the period positive with a finite rate; a count beyond
        // `u64` saturates and the iterator ends at the duration anyway.
        let last = (self.duration() / h).floor() as u64;
        (0..=last).map(move |k| self.sample(k as f64 * h))
    }

    /// Writes the experiment sampled every `period` as CSV: `time_s`, `segment` (see
    /// [`Segment::label`]), `reference_m`, `reference_velocity_m_s`, `current_ramp_a` (the
    /// open-loop current during the ramps, 0 elsewhere), numbers in the shortest form that
    /// reads back to the same `f64`. A drive plays the reference (its velocity as feed-forward)
    /// and, in the `ramp` segments, the current, as described on [`Experiment`].
    ///
    /// # Errors
    /// A failed write.
    pub fn write_csv(&self, period: Period<f64>, out: impl Write) -> io::Result<()> {
        let header =
            ["time_s", "segment", "reference_m", "reference_velocity_m_s", "current_ramp_a"];
        let mut table = CsvTable::new(out, header)?;
        for sample in self.samples(period) {
            table.number(sample.time)?;
            table.label(sample.segment.label())?;
            let reference = sample.reference;
            table.numbers([reference.position, reference.velocity, sample.ramp_current])?;
            table.end_row()?;
        }
        table.finish()
    }
}

impl Trajectory for Experiment {
    type Scalar = f64;
    type Point = f64;

    fn sample(&self, t: f64) -> Sample<f64> {
        self.path.sample(t)
    }

    fn duration(&self) -> Option<f64> {
        self.path.duration()
    }
}

/// The `speeds` log-spaced speeds from `min_speed` to `max_speed`, m/s.
fn speeds(config: &ExperimentConfig) -> impl Iterator<Item = f64> {
    let (low, high, n) = (config.min_speed, config.max_speed, config.speeds);
    let ratio = high / low;
    (0..n).map(move |k| match k {
        0 => low,
        k if k == n - 1 => high, // exact, not rounded through the powers
        k => low * ratio.powf(k as f64 / (n - 1) as f64),
    })
}
