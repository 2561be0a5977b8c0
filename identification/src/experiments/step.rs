//! The step experiment: open-loop current steps a little above breakaway, alternating in
//! direction, for the Stribeck velocity and exponent through a coarse sensor.
//!
//! Right after breakaway the friction stays near `F_s`, so an axis pushed a few mN above it
//! escapes slowly at first and then runs away as the friction falls to `F_c`: the delay is set
//! by the Stribeck curve (for `dv/dt = (δ + (F_s - F_c) (v / v_s)^a) / m` it scales as
//! `v_s δ^(1/a - 1)`), and shifts the next 25 ms of motion by several counts of a 5 µm sensor.
//! Steps at three excesses `δ` separate `v_s` from the exponent (through that power of `δ`)
//! and from the breakaway level. A slow ramp cannot show the delay: it cannot tell it from the
//! instant of breakaway. The log is fitted by simulating the whole transient
//! ([`fit_steps`](crate::fit_steps)).

use std::io::{self, Write};

use serde::Serialize;

use stiction_core::validate::{derived, positive};
use stiction_core::{ConfigError, Period};
use stiction_simulation::CsvTable;

/// The excesses of the steps over the breakaway current, in units of
/// [`StepExperimentConfig::excess_current`]: each pair of steps (one each way) at the next one.
pub const EXCESS_LEVELS: [f64; 3] = [1.0, 2.0, 4.0];

/// The most steps a [`StepExperiment`] has: 1000 (its log stays small).
pub const MAX_STEPS: usize = 1000;

/// The parameters of a [`StepExperiment`]; [`StepExperimentConfig::paper_axis`] gives one for
/// the paper's axis. Serialised under the field names, in SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepExperimentConfig {
    /// The breakaway current `F_s / K_t`, A (positive), or a little above it: for a first run,
    /// the upper end of the breakaway bracket of the [`Experiment`](super::Experiment)'s ramps
    /// ([`Report::breakaway`](crate::Report::breakaway) plus its standard error, the larger
    /// direction's, over the force constant), so that every step breaks away; for a second
    /// run, the first's fitted `F_s` ([`refined`](Self::refined)).
    pub breakaway_current: f64,
    /// The smallest step's excess over `breakaway_current`, A (positive): a few mN of force,
    /// more than the breakaway estimate's error, so that the axis breaks away, and little enough
    /// that it escapes slowly. The steps cycle through [`EXCESS_LEVELS`] times it.
    pub excess_current: f64,
    /// The rest before each step, s (positive): the axis sticks again.
    pub rest: f64,
    /// How long each step's current is on, s (positive).
    pub on: f64,
    /// The coast after each step with no current, s (positive): long enough for the axis to
    /// stop on Coulomb friction.
    pub coast: f64,
    /// How many steps, alternating in direction, positive first (2 to [`MAX_STEPS`]).
    pub steps: usize,
}

impl StepExperimentConfig {
    /// Steps for the paper's voice-coil axis (0.044 kg, 0.8 N/A) of a measured
    /// `breakaway_current` (A): 2.5, 5 and 10 mA above it (2, 4 and 8 mN), each 25 ms on after
    /// 10 ms at rest and followed by a 25 ms coast, twelve steps (two each way at each excess):
    /// 0.72 s. On the presets (`F_c = 0.4 N`, `F_s = 0.6 N`, `v_s = 1 mm/s`) each step travels
    /// about 1 mm and back.
    #[must_use]
    pub fn paper_axis(breakaway_current: f64) -> Self {
        Self {
            breakaway_current,
            excess_current: 2.5e-3,
            rest: 10e-3,
            on: 25e-3,
            coast: 25e-3,
            steps: 12,
        }
    }

    /// The upper end of the breakaway bracket of `report` (N): the breakaway plus its standard
    /// error (the smallest force that moved the axis), the lesser of the directions' (a
    /// direction whose ramp ended on a fast start can bracket up to the current limit);
    /// `None` without a breakaway. The first run's `breakaway_current` is this over the force
    /// constant: the bracket's lower end, through a noisy sensor tens of mN below `F_s` (noise
    /// read as motion), would leave steps that never break away, and where even the upper end
    /// is below `F_s`, [`step_runs`](crate::step_runs) raises the steps.
    #[must_use]
    pub fn breakaway_bound(report: &crate::Report) -> Option<f64> {
        let bounds = crate::Direction::BOTH.into_iter().filter_map(|d| report.breakaway.get(d));
        bounds.map(|e| e.value + e.std_error).reduce(f64::min)
    }

    /// The next run's steps after a run fitted to `fit` (force constant
    /// `force_constant`, N/A): from the fitted breakaway `F_s` (three of its standard errors
    /// above it, so that the smallest step still breaks away) at half the excess of these
    /// steps. Why a second run: the first must break away whatever the error of the ramps'
    /// breakaway, so it starts from their bracket's upper end, which through a noisy sensor is
    /// tens of mN above `F_s`; the further above, the sooner the axis escapes and the less
    /// the delay shows the curve (`v_s` and the exponent came out 15 % and 26 % off through a
    /// 1 µm sensor with 1 µm noise from 11 mN above, 2 % from 1 mN above). The fit knows `F_s`
    /// to a fraction of a mN.
    #[must_use]
    pub fn refined(self, fit: &crate::StepFit, force_constant: f64) -> Self {
        let stiction = fit.stiction.value + 3.0 * fit.stiction.std_error;
        Self {
            breakaway_current: stiction / force_constant,
            excess_current: self.excess_current / 2.0,
            ..self
        }
    }

    fn validated(self) -> Result<Self, ConfigError> {
        let breakaway = positive("breakaway_current", self.breakaway_current)?;
        let excess = positive("excess_current", self.excess_current)?;
        derived("excess_current", excess, breakaway + excess * EXCESS_LEVELS[2])?;
        let rest = positive("rest", self.rest)?;
        let on = positive("on", self.on)?;
        let coast = positive("coast", self.coast)?;
        if self.steps < 2 {
            return Err(stiction_core::validate::too_small("steps", 2.0));
        }
        stiction_core::validate::at_most("steps", self.steps as f64, MAX_STEPS as f64)?;
        derived("rest", rest, (rest + on + coast) * self.steps as f64)?;
        Ok(self)
    }

    /// One step's cycle: rest, on, coast, s.
    fn cycle(&self) -> f64 {
        self.rest + self.on + self.coast
    }
}

/// The step experiment: a current profile, a function of time, that a drive plays open loop
/// (in current mode, or as feed-forward with zero gains), its position logged. Step `k`
/// (from 0) pushes in the direction `(-1)^k` with `breakaway_current` plus
/// `EXCESS_LEVELS[(k / 2) % 3] * excess_current`, on from `k T + rest` to `k T + rest + on`
/// (`T` the cycle `rest + on + coast`); the current is zero elsewhere. A rest closes the log.
///
/// ```
/// use stiction_core::Period;
/// use stiction_identification::{StepExperiment, StepExperimentConfig};
/// let steps = StepExperiment::new(StepExperimentConfig::paper_axis(0.75))?;
/// assert!((steps.duration() - 0.73).abs() < 1e-12);
/// // The first step: 0.75 A + 2.5 mA forward from 10 ms to 35 ms; the second backward.
/// assert_eq!(steps.current(0.02), 0.7525);
/// assert_eq!(steps.current(0.04), 0.0);
/// assert_eq!(steps.current(0.08), -0.7525);
/// let mut csv = Vec::new();
/// steps.write_csv(Period::new(1e-3)?, &mut csv)?;
/// assert_eq!(csv.iter().filter(|&&b| b == b'\n').count(), 1 + 731);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepExperiment {
    config: StepExperimentConfig,
}

impl StepExperiment {
    /// The experiment of `config`.
    ///
    /// # Errors
    /// A [`ConfigError`] naming the first invalid parameter: a `breakaway_current`,
    /// `excess_current`, `rest`, `on` or `coast` that is not positive (or a sum of them not
    /// finite), `steps` outside 2 to [`MAX_STEPS`].
    pub fn new(config: StepExperimentConfig) -> Result<Self, ConfigError> {
        Ok(Self { config: config.validated()? })
    }

    /// The validated configuration.
    #[must_use]
    pub fn config(&self) -> &StepExperimentConfig {
        &self.config
    }

    /// How long the experiment lasts, s: the steps and a final rest.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.config.cycle() * self.config.steps as f64 + self.config.rest
    }

    /// The current of step `k`, A, signed.
    #[must_use]
    pub fn step_current(&self, k: usize) -> f64 {
        let c = &self.config;
        let level = c.breakaway_current + EXCESS_LEVELS[(k / 2) % 3] * c.excess_current;
        if k % 2 == 0 { level } else { -level }
    }

    /// The current at time `t` (s), A: the step's while one is on, zero otherwise.
    #[must_use]
    pub fn current(&self, t: f64) -> f64 {
        let c = &self.config;
        let cycle = c.cycle();
        // Before the start, after the steps, or not a time (NaN): no current.
        if !(0.0..cycle * c.steps as f64).contains(&t) {
            return 0.0;
        }
        // `t < steps * cycle`, so the index is below `steps`.
        let k = (t / cycle).floor() as usize;
        let within = t - k as f64 * cycle;
        if within >= c.rest && within < c.rest + c.on { self.step_current(k) } else { 0.0 }
    }

    /// The currents at `0, h, 2h, ...` up to the end (`h` the `period`): what a drive applies
    /// from each sample to the next.
    pub fn currents(&self, period: Period<f64>) -> impl Iterator<Item = (f64, f64)> + '_ {
        let h = period.seconds();
        let last = (self.duration() / h + 1e-9).floor() as u64;
        (0..=last).map(move |k| {
            let t = k as f64 * h;
            (t, self.current(t))
        })
    }

    /// Writes the current profile sampled every `period` as CSV: `time_s`, `current_a`,
    /// numbers in the shortest form that reads back to the same `f64`.
    ///
    /// # Errors
    /// A failed write.
    pub fn write_csv(&self, period: Period<f64>, out: impl Write) -> io::Result<()> {
        let mut table = CsvTable::new(out, ["time_s", "current_a"])?;
        for (t, current) in self.currents(period) {
            table.numbers([t, current])?;
            table.end_row()?;
        }
        table.finish()
    }
}
