//! A fit of what the paper leaves open to the four numbers it reports for the circle (Section 6,
//! Figs. 7 and 8): the PID's maximum and rms radial error, 0.223 mm and 0.0646 mm, and the
//! reversed integral's, 0.078 mm and 0.0255 mm.
//!
//! The unknowns ([`Unknown`]) are the pole placement's bandwidth, the friction's Coulomb level,
//! stiction ratio, Stribeck velocity and viscous coefficient, the velocity filter's time constant
//! and the sensor's resolution, each within bounds a real axis could have; which of them a
//! friction model has depends on the model ([`Unknown::of`]). [`fit`] searches them for one model:
//! a coarse grid over the four that move the errors most, run in parallel (rayon), then
//! Nelder-Mead refinements (argmin) over all of them from the grid's best points. The cost is
//! the worst relative residual of the four numbers ([`Evaluation::cost`]); a set is "within
//! 10 %" when that is. What no set can reach shows in the errors' crest factors, max over rms
//! ([`crest_floor`]): the paper's peaks are sharper than a model's may get.
//!
//! Every other part of the scenario is [`CircleScenario::paper`]'s, which this module leaves as it
//! is, but for the drive train, which [`FitOptions::drive`] may set (fixed, not searched): the
//! coil's current loop, a resonance and cogging change the errors' shape, not only their scale.
//! Each run keeps only the plate ([`Recording::Plate`]).

use std::f64::consts::PI;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use rayon::prelude::*;
use stiction_plants::{
    CoulombConfig, DahlConfig, DriveConfig, Friction, FrictionKind, GmsConfig, KarnoppConfig,
    LuGreConfig, StribeckConfig,
};
use stiction_simulation::Recording;

use crate::{CircleScenario, Error, Method};

/// The paper's four numbers (Section 6): PID max and rms, reversed-integral max and rms radial
/// error, m, in the order of [`Evaluation::numbers`].
pub const PAPER_NUMBERS: [f64; 4] = [0.223e-3, 0.0646e-3, 0.078e-3, 0.0255e-3];

/// The names of the four numbers, in the order of [`PAPER_NUMBERS`].
pub const NUMBER_NAMES: [&str; 4] = ["PID max", "PID rms", "reversed max", "reversed rms"];

/// One set of the unknowns, SI units.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FitPoint {
    /// The pole placement's bandwidth, Hz.
    pub bandwidth_hz: f64,
    /// Coulomb level `F_c`, N.
    pub coulomb_n: f64,
    /// Stiction over Coulomb level, `F_s / F_c`.
    pub stiction_ratio: f64,
    /// Stribeck velocity `v_s`, m/s.
    pub stribeck_velocity_m_per_s: f64,
    /// Viscous coefficient `F_v`, N s/m.
    pub viscous_n_s_per_m: f64,
    /// Time constant of the velocity estimate's first-order filter, s.
    pub velocity_filter_s: f64,
    /// The position sensor's resolution, m (0: ideal).
    pub resolution_m: f64,
}

impl FitPoint {
    /// The values of [`CircleScenario::paper`]: 20 Hz, Stribeck at 0.4 N with `F_s = 1.5 F_c`,
    /// `v_s = 1 mm/s` and `F_v = 0.16 N s/m`, a 1 ms velocity filter and an ideal sensor.
    #[must_use]
    pub fn paper() -> Self {
        let preset = StribeckConfig::paper(0.4);
        Self {
            bandwidth_hz: 20.0,
            coulomb_n: preset.coulomb,
            stiction_ratio: 1.5,
            stribeck_velocity_m_per_s: preset.stribeck_velocity,
            viscous_n_s_per_m: preset.viscous,
            velocity_filter_s: 1e-3,
            resolution_m: 0.0,
        }
    }

    /// The friction of `kind` with this set's parameters, the preset's
    /// ([`FrictionKind::build`]) for the rest: Karnopp's band, Dahl's and LuGre's bristles, GMS's
    /// elements and attraction. Dahl's model has no stiction, Stribeck curve or viscous term, and
    /// Coulomb's no stiction or Stribeck curve: those values are ignored ([`Unknown::of`]).
    ///
    /// # Errors
    /// An invalid parameter, named as the friction configuration names it.
    pub fn friction(&self, kind: FrictionKind) -> Result<Friction<f64>, Error> {
        let coulomb = self.coulomb_n;
        let map = StribeckConfig {
            coulomb,
            stiction: self.stiction_ratio * coulomb,
            stribeck_velocity: self.stribeck_velocity_m_per_s,
            exponent: 2.0,
            viscous: self.viscous_n_s_per_m,
        };
        Ok(match kind {
            FrictionKind::Coulomb => {
                CoulombConfig { coulomb, viscous: self.viscous_n_s_per_m }.build()?.into()
            }
            FrictionKind::Stribeck => map.build()?.into(),
            FrictionKind::Karnopp => {
                KarnoppConfig { map, ..KarnoppConfig::paper(coulomb) }.build()?.into()
            }
            FrictionKind::Dahl => DahlConfig::paper(coulomb).build()?.into(),
            FrictionKind::LuGre => LuGreConfig {
                stiction: map.stiction,
                stribeck_velocity: map.stribeck_velocity,
                viscous: map.viscous,
                ..LuGreConfig::paper(coulomb)
            }
            .build()?
            .into(),
            FrictionKind::Gms => GmsConfig {
                stiction: map.stiction,
                stribeck_velocity: map.stribeck_velocity,
                viscous: map.viscous,
                ..GmsConfig::paper(coulomb)
            }
            .build()?
            .into(),
        })
    }

    /// [`CircleScenario::paper`] with this set and the friction of `kind`, recording the plate
    /// only.
    ///
    /// # Errors
    /// As [`friction`](Self::friction).
    pub fn scenario(&self, kind: FrictionKind) -> Result<CircleScenario, Error> {
        self.scenario_on(kind, DriveConfig::paper())
    }

    /// [`scenario`](Self::scenario) with the axes on `drive` instead of the paper's ideal one.
    ///
    /// # Errors
    /// As [`friction`](Self::friction).
    pub fn scenario_on(
        &self,
        kind: FrictionKind,
        drive: DriveConfig<f64>,
    ) -> Result<CircleScenario, Error> {
        let paper = CircleScenario::paper();
        let scenario = CircleScenario {
            axis: stiction_simulation::Axis { friction: self.friction(kind)?, drive, ..paper.axis },
            bandwidth: 2.0 * PI * self.bandwidth_hz,
            velocity_filter: self.velocity_filter_s,
            recording: Recording::Plate,
            ..paper
        };
        Ok(scenario.with_sensor(self.resolution_m, 0.0))
    }
}

/// One of the unknowns the paper leaves open, with the bounds a real axis could have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Unknown {
    /// The pole placement's bandwidth, 5 to 40 Hz: at 5 Hz the loop's band is five times the
    /// 1 Hz circle, the least for the paper's premise that "the system bandwidth is higher than
    /// the desired command frequency range" (Section 3); 40 Hz is a 25th of the 1 kHz sample
    /// rate, below the twentieth beyond which the sampled loop no longer delivers the design.
    BandwidthHz,
    /// The Coulomb level, 0.1 to 1.2 N: Fig. 2 simulates 0.4 and 1.2 N for this axis, so from a
    /// quarter of the lower to the upper; the coil delivers 2.4 N (3 A at 0.8 N/A), twice the
    /// upper end.
    Coulomb,
    /// `F_s / F_c`, 1 to 2.5: no stiction above the Coulomb level, to a breakaway force two and a
    /// half times the sliding one, a generous upper end for a sliding bearing.
    StictionRatio,
    /// The Stribeck velocity, 0.1 to 20 mm/s (searched on a log scale): a tenth to twenty times the
    /// preset's 1 mm/s; the plate moves at 9.4 mm/s on the circle, so 20 mm/s puts the whole
    /// circle on the Stribeck curve.
    StribeckVelocity,
    /// The viscous coefficient, 0 to 2 N s/m: the paper ignores damping; 2 N s/m is over twelve
    /// times the preset's and adds 0.02 N at the circle's 10 mm/s.
    Viscous,
    /// The velocity filter's time constant, 0.2 to 5 ms (log scale): from hardly any filtering of
    /// the 1 ms differences to a filter pole at 32 Hz, inside the loop's band.
    VelocityFilter,
    /// The sensor's resolution, 0 to 5 µm: from ideal to the paper's "approximately ±5 µm"
    /// (Section 5).
    Resolution,
}

impl Unknown {
    /// Every unknown, in [`FitPoint`]'s order.
    pub const ALL: [Self; 7] = [
        Self::BandwidthHz,
        Self::Coulomb,
        Self::StictionRatio,
        Self::StribeckVelocity,
        Self::Viscous,
        Self::VelocityFilter,
        Self::Resolution,
    ];

    /// The unknowns the coarse grid spans, those that move the errors most; the others start at
    /// [`FitPoint::paper`]'s values and are left to the refinement.
    pub const GRID: [Self; 4] =
        [Self::BandwidthHz, Self::Coulomb, Self::StictionRatio, Self::StribeckVelocity];

    /// The unknowns `kind`'s model has: Coulomb friction has no stiction or Stribeck curve,
    /// Dahl's model neither those nor a viscous term.
    #[must_use]
    pub fn of(kind: FrictionKind) -> Vec<Self> {
        let has = |u: &Self| match kind {
            FrictionKind::Coulomb => !matches!(u, Self::StictionRatio | Self::StribeckVelocity),
            FrictionKind::Dahl => {
                !matches!(u, Self::StictionRatio | Self::StribeckVelocity | Self::Viscous)
            }
            _ => true,
        };
        Self::ALL.into_iter().filter(has).collect()
    }

    /// The bounds, SI units (see each variant for why).
    #[must_use]
    pub const fn bounds(self) -> (f64, f64) {
        match self {
            Self::BandwidthHz => (5.0, 40.0),
            Self::Coulomb => (0.1, 1.2),
            Self::StictionRatio => (1.0, 2.5),
            Self::StribeckVelocity => (1e-4, 20e-3),
            Self::Viscous => (0.0, 2.0),
            Self::VelocityFilter => (2e-4, 5e-3),
            Self::Resolution => (0.0, 5e-6),
        }
    }

    /// Whether the search runs on the logarithm: the unknowns spanning decades.
    const fn logarithmic(self) -> bool {
        matches!(self, Self::StribeckVelocity | Self::VelocityFilter)
    }

    /// The unknown's value in `point`.
    #[must_use]
    pub const fn get(self, point: &FitPoint) -> f64 {
        match self {
            Self::BandwidthHz => point.bandwidth_hz,
            Self::Coulomb => point.coulomb_n,
            Self::StictionRatio => point.stiction_ratio,
            Self::StribeckVelocity => point.stribeck_velocity_m_per_s,
            Self::Viscous => point.viscous_n_s_per_m,
            Self::VelocityFilter => point.velocity_filter_s,
            Self::Resolution => point.resolution_m,
        }
    }

    /// `point` with this unknown set to `value`.
    #[must_use]
    pub const fn set(self, point: FitPoint, value: f64) -> FitPoint {
        let mut point = point;
        match self {
            Self::BandwidthHz => point.bandwidth_hz = value,
            Self::Coulomb => point.coulomb_n = value,
            Self::StictionRatio => point.stiction_ratio = value,
            Self::StribeckVelocity => point.stribeck_velocity_m_per_s = value,
            Self::Viscous => point.viscous_n_s_per_m = value,
            Self::VelocityFilter => point.velocity_filter_s = value,
            Self::Resolution => point.resolution_m = value,
        }
        point
    }

    /// The value at `u` in `[0, 1]` across the bounds (on the log scale for a logarithmic one).
    fn at(self, u: f64) -> f64 {
        let (low, high) = self.bounds();
        if self.logarithmic() { low * (high / low).powf(u) } else { low + (high - low) * u }
    }
}

/// The four numbers of one set on one model, and their residuals.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Evaluation {
    /// The friction model.
    pub friction: FrictionKind,
    /// The set.
    pub point: FitPoint,
    /// PID max, PID rms, reversed max, reversed rms radial error, m ([`PAPER_NUMBERS`]' order).
    pub numbers: [f64; 4],
    /// Each number over the paper's, minus one.
    pub residuals: [f64; 4],
    /// Whether both laws' plates followed the circle (a run that did not has meaningless errors).
    pub followed: bool,
}

impl Evaluation {
    /// What the fit minimises: the square of the [`worst`](Self::worst) residual (the
    /// 10 % question is about the worst), plus a hundredth of the sum of the squares, so that
    /// the others still improve while the worst is stuck; infinite for a run that did not
    /// follow.
    #[must_use]
    pub fn cost(&self) -> f64 {
        if !self.followed {
            return f64::INFINITY;
        }
        let sum: f64 = self.residuals.iter().map(|r| r * r).sum();
        self.worst() * self.worst() + 0.01 * sum
    }

    /// The largest residual in size.
    #[must_use]
    pub fn worst(&self) -> f64 {
        self.residuals.iter().fold(0.0, |worst, r| worst.max(r.abs()))
    }

    /// Each law's crest factor, max over rms radial error, PID first: the shape of its error
    /// peaks, which the bandwidth and the friction level scale but hardly change.
    #[must_use]
    pub fn crest_factors(&self) -> [f64; 2] {
        crest_factors(&self.numbers)
    }
}

/// The floor [`FitResult::highest_crest_factors`] put under the worst residual of any set the
/// fit ran: [`crest_floor`] of a law whose highest crest factor is below the paper's, nothing
/// for a law that reached it (since some set between may hit it exactly).
#[must_use]
pub fn highest_crest_floor(highest: [f64; 2]) -> f64 {
    let paper = paper_crest_factors();
    (0..2).map(|i| (paper[i] - highest[i]).max(0.0) / (paper[i] + highest[i])).fold(0.0, f64::max)
}

/// Max over rms of `numbers` (in [`PAPER_NUMBERS`]' order), PID and reversed integral.
fn crest_factors(numbers: &[f64; 4]) -> [f64; 2] {
    [numbers[0] / numbers[1], numbers[2] / numbers[3]]
}

/// The paper's crest factors: 3.45 for the PID, 3.06 for the reversed integral.
#[must_use]
pub fn paper_crest_factors() -> [f64; 2] {
    crest_factors(&PAPER_NUMBERS)
}

/// The smallest worst residual that errors of crest factors `crest` (PID, reversed) can have,
/// whatever their scale: a law of crest factor `c` against the paper's `C` misses its max or
/// its rms by at least `|C - c| / (C + c)` (both by that much when the scale splits the
/// difference). A lower bound: the two laws' scales are not free apart.
#[must_use]
pub fn crest_floor(crest: [f64; 2]) -> f64 {
    let paper = paper_crest_factors();
    (0..2).map(|i| (paper[i] - crest[i]).abs() / (paper[i] + crest[i])).fold(0.0, f64::max)
}

/// Runs the circle under both laws at `point` on `kind`'s model.
///
/// # Errors
/// An invalid parameter (see [`FitPoint::friction`]), or a scenario the loop cannot run.
pub fn evaluate(kind: FrictionKind, point: FitPoint) -> Result<Evaluation, Error> {
    evaluate_on(kind, point, DriveConfig::paper())
}

/// [`evaluate`] with the axes on `drive` ([`FitPoint::scenario_on`]): whether the drive's
/// elements change the errors' shape where the friction cannot.
///
/// # Errors
/// As [`evaluate`], and a drive the axis cannot carry.
pub fn evaluate_on(
    kind: FrictionKind,
    point: FitPoint,
    drive: DriveConfig<f64>,
) -> Result<Evaluation, Error> {
    let scenario = point.scenario_on(kind, drive)?;
    let design = scenario.design()?;
    let pid = scenario.run_with_design(Method::Pid, &design)?;
    let reversed = scenario.run_with_design(Method::ReversedIntegral, &design)?;
    let numbers = [pid.radial.max, pid.radial.rms, reversed.radial.max, reversed.radial.rms];
    let residuals = core::array::from_fn(|i| numbers[i] / PAPER_NUMBERS[i] - 1.0);
    let followed = pid.following.verdict().is_ok() && reversed.following.verdict().is_ok();
    Ok(Evaluation { friction: kind, point, numbers, residuals, followed })
}

/// How hard [`fit`] searches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitOptions {
    /// Levels per grid unknown ([`Unknown::GRID`]): the centres of as many equal cells of each
    /// bound, so 3 levels give 81 points on a model with all four.
    pub levels: usize,
    /// Grid points refined, the best first, each by its own Nelder-Mead (at least one).
    pub starts: usize,
    /// Nelder-Mead iterations of each refinement (0: the grid's best point).
    pub iterations: u64,
    /// The axes' drive train, fixed during the search ([`DriveConfig::paper`]: the ideal one).
    pub drive: DriveConfig<f64>,
}

/// The best set [`fit`] found for one model.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FitResult {
    /// The best set, rounded as [`round`] prints it, and its numbers there.
    pub best: Evaluation,
    /// Circle comparisons run (each a PID and a reversed-integral run).
    pub evaluations: usize,
    /// The highest crest factor of each law (PID, reversed) over every run of the fit that
    /// followed the circle: how peaked this model's errors get anywhere in the bounds. Below the
    /// paper's, [`crest_floor`] of them bounds what any set can reach.
    pub highest_crest_factors: [f64; 2],
}

/// Rounds `point` to the digits the fit's table prints, so that a printed set, given back, gives
/// the printed numbers: bandwidth 0.01 Hz, `F_c` 1 mN, `F_s / F_c` 0.01, `v_s` 0.01 mm/s, `F_v`
/// 0.001 N s/m, filter 0.01 ms, resolution 0.01 µm.
#[must_use]
pub fn round(point: FitPoint) -> FitPoint {
    let r =
        |x: f64, scale: f64, digits: usize| from_display(&format!("{:.digits$}", x * scale), scale);
    FitPoint {
        bandwidth_hz: r(point.bandwidth_hz, 1.0, 2),
        coulomb_n: r(point.coulomb_n, 1.0, 3),
        stiction_ratio: r(point.stiction_ratio, 1.0, 2),
        stribeck_velocity_m_per_s: r(point.stribeck_velocity_m_per_s, 1e3, 2),
        viscous_n_s_per_m: r(point.viscous_n_s_per_m, 1.0, 3),
        velocity_filter_s: r(point.velocity_filter_s, 1e3, 2),
        resolution_m: r(point.resolution_m, 1e6, 2),
    }
}

/// A printed value in a unit `scale` times the SI one (1e3 for mm/s), in SI; the one conversion
/// both [`round`] and a reader of the printed table use, so both get the same bits. NaN for text
/// that is not a number.
#[must_use]
pub fn from_display(text: &str, scale: f64) -> f64 {
    text.parse::<f64>().map_or(f64::NAN, |x| x / scale)
}

/// Searches `kind`'s unknowns ([`Unknown::of`]) for the set closest to [`PAPER_NUMBERS`]
/// ([`Evaluation::cost`]): the grid of `options.levels` per grid unknown in parallel (on the
/// current rayon pool), then Nelder-Mead from each of its `options.starts` best points, also in
/// parallel. The result is the best of the refined sets rounded ([`round`]) and run again.
///
/// # Errors
/// A rounded best set that no longer runs (not for valid bounds).
pub fn fit(kind: FrictionKind, options: FitOptions) -> Result<FitResult, Error> {
    let unknowns = Unknown::of(kind);
    let search = Search {
        kind,
        drive: options.drive,
        unknowns: &unknowns,
        runs: AtomicUsize::new(0),
        crest: Mutex::new([0.0; 2]),
    };
    let levels = options.levels.max(1);
    let grid = grid(&unknowns, levels);
    let costs: Vec<f64> = grid.par_iter().map(|u| search.cost(u)).collect();
    let mut order: Vec<usize> = (0..grid.len()).collect();
    order.sort_by(|a, b| costs[*a].total_cmp(&costs[*b]));
    let starts: Vec<&Vec<f64>> =
        order.iter().take(options.starts.max(1)).map(|i| &grid[*i]).collect();
    let step = 0.5 / levels as f64;
    // Each refinement's set is judged rounded, as it is printed: on stick-slip the errors jump
    // with small changes, so the rounding can move the worst residual by a point or two.
    let refined: Vec<Evaluation> = starts
        .par_iter()
        .map(|start| search.refine(start, step, options.iterations))
        .map(|u| evaluate_on(kind, round(point_at(&unknowns, &clamped(&u))), options.drive))
        .collect::<Result<_, _>>()?;
    search.runs.fetch_add(refined.len(), Ordering::Relaxed);
    let best = refined
        .into_iter()
        .min_by(|a, b| a.cost().total_cmp(&b.cost()))
        .map_or_else(|| evaluate_on(kind, round(FitPoint::paper()), options.drive), Ok)?;
    let highest_crest_factors = *search.crest.lock().unwrap_or_else(PoisonError::into_inner);
    Ok(FitResult { best, evaluations: search.runs.into_inner(), highest_crest_factors })
}

/// The grid: every combination of the levels of the grid unknowns among `unknowns`, the others
/// at [`FitPoint::paper`]'s values, in `[0, 1]` coordinates of `unknowns`.
fn grid(unknowns: &[Unknown], levels: usize) -> Vec<Vec<f64>> {
    let paper = FitPoint::paper();
    let fixed: Vec<f64> = unknowns.iter().map(|u| coordinate(*u, u.get(&paper))).collect();
    let mut points = vec![fixed];
    for (i, unknown) in unknowns.iter().enumerate() {
        if !Unknown::GRID.contains(unknown) {
            continue;
        }
        points = points
            .into_iter()
            .flat_map(|p| {
                (0..levels).map(move |level| {
                    let mut p = p.clone();
                    p[i] = (level as f64 + 0.5) / levels as f64;
                    p
                })
            })
            .collect();
    }
    points
}

/// The coordinate in `[0, 1]` of `value` of `unknown` (inverse of [`Unknown::at`]).
fn coordinate(unknown: Unknown, value: f64) -> f64 {
    let (low, high) = unknown.bounds();
    if unknown.logarithmic() {
        (value / low).ln() / (high / low).ln()
    } else {
        (value - low) / (high - low)
    }
}

/// The starting simplex: `start` and one vertex a `step` along each coordinate (back, where
/// forward would leave the bounds).
fn simplex(start: &[f64], step: f64) -> Vec<Vec<f64>> {
    let mut vertices = vec![start.to_vec()];
    for i in 0..start.len() {
        let mut v = start.to_vec();
        v[i] += if v[i] + step <= 1.0 { step } else { -step };
        vertices.push(v);
    }
    vertices
}

fn clamped(u: &[f64]) -> Vec<f64> {
    u.iter().map(|x| x.clamp(0.0, 1.0)).collect()
}

/// The set at coordinates `u` of `unknowns`, the rest at [`FitPoint::paper`]'s values.
fn point_at(unknowns: &[Unknown], u: &[f64]) -> FitPoint {
    unknowns.iter().zip(u).fold(FitPoint::paper(), |p, (unknown, x)| unknown.set(p, unknown.at(*x)))
}

/// Above every cost of a run that followed the circle within a factor of two or so on each
/// number: a set that fails to run or to follow.
const FAILED: f64 = 1e3;

/// One model's search: what it runs on, how many runs it made and the highest crest factors
/// they had (shared by the parallel grid and refinements).
struct Search<'a> {
    kind: FrictionKind,
    drive: DriveConfig<f64>,
    unknowns: &'a [Unknown],
    runs: AtomicUsize,
    crest: Mutex<[f64; 2]>,
}

impl Search<'_> {
    /// The cost at coordinates `u`: [`Evaluation::cost`] at the nearest set within the bounds,
    /// plus the squared distance outside them (so that Nelder-Mead comes back), [`FAILED`] for
    /// a set that fails.
    fn cost(&self, u: &[f64]) -> f64 {
        self.runs.fetch_add(1, Ordering::Relaxed);
        let inside = clamped(u);
        let outside: f64 = u.iter().zip(&inside).map(|(a, b)| (a - b) * (a - b)).sum();
        let run = match evaluate_on(self.kind, point_at(self.unknowns, &inside), self.drive) {
            Ok(e) if e.followed => {
                let mut crest = self.crest.lock().unwrap_or_else(PoisonError::into_inner);
                let new = e.crest_factors();
                *crest = [crest[0].max(new[0]), crest[1].max(new[1])];
                e.cost().min(FAILED)
            }
            _ => FAILED,
        };
        run + 10.0 * outside
    }

    /// Nelder-Mead from `start` with a simplex of `step`: the best coordinates.
    fn refine(&self, start: &[f64], step: f64, iterations: u64) -> Vec<f64> {
        let initial = start.to_vec();
        if iterations == 0 {
            return initial;
        }
        let solver = NelderMead::new(simplex(start, step));
        // The cost never fails and the simplex has n + 1 vertices, so the optimiser cannot
        // either; should it, the start stands.
        match Executor::new(Problem(self), solver).configure(|s| s.max_iters(iterations)).run() {
            Ok(result) => {
                let state = result.state();
                state.get_best_param().cloned().unwrap_or(initial)
            }
            Err(_) => initial,
        }
    }
}

/// Nelder-Mead's view of a search.
struct Problem<'a, 'b>(&'a Search<'b>);

impl CostFunction for Problem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        Ok(self.0.cost(u))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_point_is_the_paper_scenario() {
        let scenario = FitPoint::paper().scenario(FrictionKind::Stribeck).unwrap();
        let paper = CircleScenario { recording: Recording::Plate, ..CircleScenario::paper() };
        assert_eq!(scenario, paper);
    }

    #[test]
    fn coordinates_round_trip_and_the_grid_spans_the_grid_unknowns() {
        for unknown in Unknown::ALL {
            let (low, high) = unknown.bounds();
            for value in [low.max(1e-6 * high), 0.5 * (low + high), high] {
                approx::assert_relative_eq!(
                    unknown.at(coordinate(unknown, value)),
                    value,
                    max_relative = 1e-12
                );
            }
        }
        let stribeck = Unknown::of(FrictionKind::Stribeck);
        assert_eq!(grid(&stribeck, 3).len(), 81);
        assert_eq!(grid(&Unknown::of(FrictionKind::Dahl), 3).len(), 9);
        assert_eq!(
            simplex(&[0.75, 0.25], 0.5),
            vec![vec![0.75, 0.25], vec![0.25, 0.25], vec![0.75, 0.75]]
        );
    }

    #[test]
    fn a_rounded_set_reads_back_to_the_same_bits() {
        let point =
            round(FitPoint { stribeck_velocity_m_per_s: 1.234_567e-3, ..FitPoint::paper() });
        assert_eq!(point.stribeck_velocity_m_per_s, from_display("1.23", 1e3));
        assert_eq!(round(point), point);
    }
}
