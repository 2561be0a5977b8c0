//! Breakaway forces from the starts of motion out of rest, and LuGre's presliding stiffness
//! from the force-displacement curve at rest before each.

use super::log::Samples;
use super::report::{Direction, Directions, Estimate};

/// One start of motion from rest: the samples `start..=end` at rest, then sliding in
/// `direction`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Start {
    start: usize,
    end: usize,
    /// The first sample sliding after the rest.
    left: usize,
    direction: Direction,
}

/// The fraction of `rest_speed` below which a raw reading that is not quantized counts as still
/// for a breakaway (see [`starts`]): 50 um/s for the default 0.5 mm/s, which a loop sliding
/// steadily at a few tenths of a millimetre per second exceeds.
const STILL_FRACTION: f64 = 0.1;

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
    let starts = starts(samples, rest_speed, STILL_FRACTION);
    let rest = samples.velocity.iter().filter(|v| v.abs() <= rest_speed).count();
    let mut forces = Directions::default();
    for d in Direction::BOTH {
        let brackets: Vec<(f64, f64)> =
            starts.iter().filter(|s| s.direction == d).map(|s| holding(samples, s)).collect();
        // At rest a static contact holds at most its breakaway force and slides above it, so
        // every start brackets it, but a rest is seen to end some time after the slide began,
        // while the force goes on rising: the lower bound is high by that rise. The start
        // whose bracket is narrowest rose slowest (a slow ramp's): its lower bound is the
        // estimate, its width the uncertainty. A start whose slide came at no more force than
        // the rest held before is no static hold (a creep, or noise read as rest): left out.
        let narrowest = brackets
            .iter()
            .filter(|b| b.1 > b.0)
            .min_by(|a, b| (a.1 - a.0).total_cmp(&(b.1 - b.0)));
        if let Some(&(lower, upper)) = narrowest {
            forces.set(d, Estimate { value: lower, std_error: upper - lower });
        }
    }
    // The presliding stiffness from the starts of rests that include a bristle's creep (which
    // speeds up toward breakaway, beyond the strict rests' bound). The start with the longest
    // presliding displacement is the best resolved (a stop under the position loop deflects
    // the bristle by nanometres, a slow force ramp by micrometres).
    let stiffness = self::starts(samples, rest_speed, 1.0)
        .iter()
        .filter_map(|s| presliding(samples, s, holding(samples, s).1))
        .max_by(|a, b| a.2.total_cmp(&b.2))
        .map(|(value, std_error, _)| Estimate { value, std_error });
    Breakaway { forces, stiffness, starts: starts.len(), rest }
}

/// The starts from rest: runs of at least a window's samples (a slower passage through zero is
/// a reversal, not a rest) with `|v| <= rest_speed` whose raw readings rest too, followed by a
/// displacement beyond the rest of more than two steps and more than `rest_speed` covers in a
/// window (so that neither a flicker nor presliding creep is a start) before the axis rests
/// again; the slide's direction is that displacement's, and it begins where the displacement
/// is first beyond.
///
/// The raw readings rest when, if quantized, they stay within one step of each other (the
/// flicker of a reading at a step boundary), and, if not, each moves less than `still` times
/// what `rest_speed` covers in a period from the one before and to the one after. Why the raw
/// readings: the smoothed speed still counts a slide as rest for up to half a window after it
/// begins, while a stiff loop drives the force far past the breakaway, and a loop can slide
/// steadily slower than `rest_speed`; either would raise the largest force "held at rest".
fn starts(samples: &Samples, rest_speed: f64, still: f64) -> Vec<Start> {
    let (m, window) = (samples.half_width, 2 * samples.half_width + 1);
    let n = samples.len();
    let (x, v, raw) = (&samples.position, &samples.velocity, &samples.log_position);
    // Half a step of slack for the rounding of the readings themselves; no band for readings
    // that are not quantized (a bristle's presliding moves them at rest).
    let quantized = samples.resolution > 0.0;
    let band = if quantized { 2.5 * samples.resolution } else { f64::INFINITY };
    let creep = still * rest_speed * samples.period;
    // Sample `k` is the log's `k + M`, with a reading on either side (`M >= 1`).
    let raw_still = |k: usize| {
        let j = k + m;
        quantized || ((raw[j] - raw[j - 1]).abs() <= creep && (raw[j + 1] - raw[j]).abs() <= creep)
    };
    let at_rest = |k: usize| v[k].abs() <= rest_speed && raw_still(k);
    let beyond = (2.0 * samples.resolution).max(rest_speed * window as f64 * samples.period);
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
        if k - start < window {
            continue;
        }
        let rest = x[k - 1];
        if let Some(left) = slide_after(samples, k, rest, beyond, &at_rest) {
            let direction = if x[left] > rest { Direction::Positive } else { Direction::Negative };
            found.push(Start { start, end: k - 1, left, direction });
        }
    }
    found
}

/// The first sample from `from` on that is more than `beyond` from `rest`: where a slide out of
/// the rest ending at `from` is seen. `None` if the axis rests again for a window first (the
/// rest ended in a creep or a blip, not a slide), or the log ends.
fn slide_after(
    samples: &Samples,
    from: usize,
    rest: f64,
    beyond: f64,
    at_rest: &impl Fn(usize) -> bool,
) -> Option<usize> {
    let window = 2 * samples.half_width + 1;
    let mut resting = 0;
    for j in from..samples.len() {
        if (samples.position[j] - rest).abs() > beyond {
            return Some(j);
        }
        resting = if at_rest(j) { resting + 1 } else { 0 };
        if resting >= window {
            return None;
        }
    }
    None
}

/// The bracket of one start: the force held in its direction as the rest ends (a lower bound
/// of the breakaway force) and the largest force from then until the slide (an upper bound).
///
/// Why not the largest force of the whole rest: a stiff loop on a quantized sensor holds the
/// axis with spikes of force far above the breakaway, each too brief to move it a step (1 N
/// for 50 us moves 0.044 kg by 0.03 um), so the readings rest through forces the
/// contact does not hold.
fn holding(samples: &Samples, s: &Start) -> (f64, f64) {
    let sign = s.direction.signum::<f64>();
    let upper =
        samples.force[s.end..=s.left].iter().map(|f| sign * f).fold(f64::NEG_INFINITY, f64::max);
    (sign * samples.force[s.end], upper)
}

/// The presliding stiffness `sigma_0` (N/m) of one start, its standard error and the
/// displacement (m) it is fitted over, or `None` when the positions do not resolve the
/// displacement.
///
/// The slope of force on displacement over the first 30 % of the last stretch of monotone
/// loading before the start. Why only the first part: LuGre's bristle stiffens as
/// `sigma_0 (1 - sigma_0 z / F_s)` under a slowly rising force, so the slope falls toward
/// breakaway; over the first 30 % of a load up to `0.7 F_s` it is within about 10 % of
/// `sigma_0` (low).
fn presliding(samples: &Samples, s: &Start, breakaway: f64) -> Option<(f64, f64, f64)> {
    let sign = s.direction.signum::<f64>();
    let force = |k: usize| sign * samples.force[k];
    let mut first = s.end;
    while first > s.start && force(first - 1) <= force(first) {
        first -= 1;
    }
    let limit = force(first) + 0.3 * (breakaway - force(first));
    let (x, y): (Vec<f64>, Vec<f64>) = (first..=s.end)
        .filter(|&k| force(k) <= limit)
        .map(|k| (sign * samples.position[k], force(k)))
        .unzip();
    let span = x.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
        - x.iter().fold(f64::INFINITY, |a, &b| a.min(b));
    // Four quantization steps at least, so that the staircase of the readings does not set
    // the slope.
    if x.len() < 10 || span <= 4.0 * samples.resolution || span <= 0.0 {
        return None;
    }
    let (slope, slope_error) = line(&x, &y);
    (slope > 0.0).then_some((slope, slope_error, span))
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
