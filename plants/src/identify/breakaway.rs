//! Breakaway forces from the starts of motion out of rest, and LuGre's presliding stiffness
//! from the force-displacement curve at rest before each.

use super::log::Samples;
use super::report::{Direction, Directions, Estimate};

/// The fewest samples of a rest (a stop shorter than this is a reversal, not a rest).
const MIN_REST: usize = 5;

/// One start of motion from rest: the samples `start..=end` at rest, then sliding in
/// `direction`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Start {
    start: usize,
    end: usize,
    /// The first sample whose reading has left the rest's band.
    left: usize,
    direction: Direction,
}

/// The breakaway forces, the presliding stiffness (if the positions resolve it) and the number
/// of starts found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Breakaway {
    pub forces: Directions,
    pub stiffness: Option<Estimate>,
    pub starts: usize,
    pub rest: usize,
}

/// Finds every start from rest in `samples` and estimates from them.
///
/// At rest the acceleration is zero, so the force that the contact holds is the applied one,
/// `K_t i` (the smoothed acceleration would mix in the motion that follows).
pub(super) fn estimate(samples: &Samples, rest_speed: f64) -> Breakaway {
    let starts = starts(samples, rest_speed);
    let rest = samples.velocity.iter().filter(|v| v.abs() <= rest_speed).count();
    let mut forces = Directions::default();
    for d in Direction::BOTH {
        let mine: Vec<(f64, f64)> =
            starts.iter().filter(|s| s.direction == d).map(|s| holding(samples, s)).collect();
        // At rest a static contact holds at most its breakaway force, so the largest force
        // held before any start is the tightest lower bound; it comes with its own bracket.
        if let Some(&(value, std_error)) = mine.iter().max_by(|a, b| a.0.total_cmp(&b.0)) {
            forces.set(d, Estimate { value, std_error });
        }
    }
    let slopes: Vec<(f64, f64)> = starts
        .iter()
        .filter_map(|s| {
            let breakaway = forces.get(s.direction)?.value;
            presliding(samples, s, breakaway)
        })
        .collect();
    Breakaway { forces, stiffness: mean_of(&slopes), starts: starts.len(), rest }
}

/// The starts from rest: runs of at least `MIN_REST` samples from one with `|v| <= rest_speed`
/// whose readings stay within one resolution step of each other (the flicker of a reading at a step
/// boundary), after which the readings leave that band and move on, in the same direction, by
/// at least two more steps within a window (so that a flicker is no start).
fn starts(samples: &Samples, rest_speed: f64) -> Vec<Start> {
    let window = 2 * samples.half_width + 1;
    let n = samples.len();
    let x = &samples.position;
    // Half a step of slack for the rounding of the readings themselves.
    let band = if samples.resolution.is_finite() { 1.5 * samples.resolution } else { 0.0 };
    let at_rest = |k: usize| samples.velocity[k].abs() <= rest_speed;
    let mut found = Vec::new();
    let mut k = 0;
    while k < n {
        if !at_rest(k) {
            k += 1;
            continue;
        }
        let start = k;
        let (mut low, mut high) = (x[k], x[k]);
        while k < n && at_rest(k) && x[k].max(high) - x[k].min(low) <= band {
            (low, high) = (low.min(x[k]), high.max(x[k]));
            k += 1;
        }
        if k - start < MIN_REST || k >= n {
            continue;
        }
        let sign =
            if x[k] > high || (x[k] >= low && samples.velocity[k] > 0.0) { 1.0 } else { -1.0 };
        let edge = if sign > 0.0 { high } else { low };
        let moves_on = (k..(k + window).min(n)).any(|j| sign * (x[j] - edge) > 2.0 * band);
        // The smoothed velocity rises about half a window before the motion does: the start
        // is bracketed by the run's end and the first reading out of the band.
        let left = (k..n).find(|&j| x[j].max(high) - x[j].min(low) > band);
        if let (true, Some(left)) = (moves_on, left) {
            let direction = if sign > 0.0 { Direction::Positive } else { Direction::Negative };
            found.push(Start { start, end: k - 1, left, direction });
        }
    }
    found
}

/// The largest force held in the start's direction at rest (a lower bound of the breakaway
/// force), and the rise from it to the force when the reading left the rest (the bracket's
/// width, its uncertainty).
fn holding(samples: &Samples, s: &Start) -> (f64, f64) {
    let sign = s.direction.sign();
    let held = &samples.force[s.start..=s.end];
    let largest = held.iter().map(|f| sign * f).fold(f64::NEG_INFINITY, f64::max);
    let upper = samples.force[s.start..=s.left].iter().map(|f| sign * f).fold(largest, f64::max);
    (largest, upper - largest)
}

/// The presliding stiffness `sigma_0` (N/m) of one start, and its standard error, or `None`
/// when the positions do not resolve the displacement.
///
/// LuGre's bristle under a slowly increasing force (`v -> 0`, `g(v) -> F_s`) deflects as
/// `F_s - F = (F_s - F_0) exp(-sigma_0 (x - x_0) / F_s)`, whatever the deflection `F_0` it
/// starts from, so `ln(F_s - d F)` is linear in `d x` with slope `-sigma_0 / F_s`. The fit
/// takes the last stretch of monotone loading before the start, below 90 % of the breakaway
/// force `F_s` (closer to it the logarithm amplifies the force's noise).
fn presliding(samples: &Samples, s: &Start, breakaway: f64) -> Option<(f64, f64)> {
    let sign = s.direction.sign();
    let force = |k: usize| sign * samples.force[k];
    let mut first = s.end;
    while first > s.start && force(first - 1) <= force(first) {
        first -= 1;
    }
    let (x, y): (Vec<f64>, Vec<f64>) = (first..=s.end)
        .filter(|&k| force(k) < 0.9 * breakaway)
        .map(|k| (sign * samples.position[k], (breakaway - force(k)).ln()))
        .unzip();
    let span = x.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
        - x.iter().fold(f64::INFINITY, |a, &b| a.min(b));
    // Four resolution steps at least, so that the staircase of the readings does not set the
    // slope.
    if x.len() < 10 || !(span > 4.0 * samples.resolution) {
        return None;
    }
    let (slope, slope_error) = line(&x, &y);
    let stiffness = -slope * breakaway;
    (stiffness > 0.0).then_some((stiffness, slope_error * breakaway))
}

/// The least-squares slope of `y` on `x` and its standard error.
fn line(x: &[f64], y: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let slope = sxy / sxx;
    let rss: f64 = x.iter().zip(y).map(|(a, b)| (b - my - slope * (a - mx)).powi(2)).sum();
    (slope, (rss / (n - 2.0) / sxx).sqrt())
}

/// The mean of the values with the standard error of the mean; for one value, its own
/// uncertainty.
fn mean_of(values: &[(f64, f64)]) -> Option<Estimate> {
    let n = values.len();
    let mean = values.iter().map(|v| v.0).sum::<f64>() / n as f64;
    match n {
        0 => None,
        1 => Some(Estimate { value: mean, std_error: values[0].1 }),
        _ => {
            let var = values.iter().map(|v| (v.0 - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
            Some(Estimate { value: mean, std_error: (var / n as f64).sqrt() })
        }
    }
}
