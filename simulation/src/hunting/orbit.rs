//! What a standstill run does in the end, decided from its samples: a periodic orbit (the
//! sticking points repeat), hunting without an exact period, or settling.

use stiction_plants::State;

/// A hunting orbit: the motion it repeats, and how much of it is spent stuck.
///
/// [`cycle_time`](Self::cycle_time) is the comparable period: an exact orbit of four sticks
/// and a quasi-periodic one close to it have about the same.
#[derive(Debug, Clone, PartialEq)]
pub struct Orbit {
    /// Half the peak-to-peak position over the orbit, m.
    pub amplitude: f64,
    /// The midpoint of the position's range over the orbit, m.
    pub center: f64,
    /// The period, s.
    pub period: f64,
    /// The fraction of the period spent stuck, in `[0, 1]`.
    pub stick_fraction: f64,
    /// How many times per period the axis sticks (2 for the usual symmetric cycle).
    pub returns: usize,
    /// Whether the sticking points repeat exactly (to `1e-9` of the amplitude); `false` for
    /// hunting whose points keep moving (quasi-periodic: the integrator's overshoot of the
    /// breakaway within one sample is not forgotten), reported by its mean period per two
    /// sticks over a window of cycles.
    pub periodic: bool,
    /// Whether the orbit attracts its neighbours. Orbits found by running the loop are.
    pub stable: bool,
    /// One period from a sticking point (for a quasi-periodic orbit, the window of cycles it
    /// was judged on): (time from its start in s, position in m, velocity in m/s).
    pub samples: Vec<(f64, f64, f64)>,
}

impl Orbit {
    /// The mean time of one two-stick cycle (s): the period per pair of sticks.
    #[must_use]
    pub fn cycle_time(&self) -> f64 {
        self.period * 2.0 / self.returns as f64
    }
}

/// The end of a standstill run.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// It hunts on this orbit.
    Hunts(Orbit),
    /// It comes to rest (or stays stuck for the rest of the run).
    Settles,
    /// Neither within the run (or a phase could not be integrated).
    Undecided,
}

impl Outcome {
    /// The orbit, if it hunts.
    #[must_use]
    pub fn orbit(&self) -> Option<&Orbit> {
        match self {
            Self::Hunts(orbit) => Some(orbit),
            _ => None,
        }
    }
}

/// Most sticks per period looked for.
pub const MAX_RETURNS: usize = 8;
/// Relative tolerance of a repeated sticking point.
const REPEAT: f64 = 1e-9;
/// Two-stick cycles per window of [`Trace`]'s test for steady hunting without a period.
const WINDOW: usize = 4;
/// Relative agreement of two windows' amplitude and period that counts as steady hunting: far
/// below the analysis's 2 % goal, far above the spread of a quasi-periodic orbit's windows.
const STEADY: f64 = 1e-3;
/// A stick this close to the setpoint, relative to the start's offset, ends the run as settled.
const SETTLED: f64 = 1e-5;
/// The samples at the end of a run that decide whether it settled.
const TAIL: usize = 1000;
/// A stick this many periods long ends the run as settled: the integrator's drift is too slow
/// to break away within any run worth making.
const LONGEST_STICK: usize = 50_000;

/// The judge of a standstill run: its samples, one per period, and where it stuck; it decides
/// the [`Outcome`] from them, the same way for the analysis and for the simulator.
#[derive(Debug, Clone)]
pub struct Trace {
    period: f64,
    setpoint: f64,
    samples: Vec<State<f64>>,
    /// Indices of the samples where a stick begins.
    sticks: Vec<usize>,
    start_offset: f64,
    /// How many samples in a row, up to the latest, have been at rest.
    at_rest: usize,
}

impl Trace {
    /// A run sampled every `period` (s) holding `setpoint` (m), starting at `start`.
    #[must_use]
    pub fn new(period: f64, setpoint: f64, start: State<f64>) -> Self {
        Self {
            period,
            setpoint,
            samples: vec![start],
            sticks: Vec::new(),
            start_offset: (start.position - setpoint).abs(),
            at_rest: 0,
        }
    }

    /// Adds the next sample; the outcome once it is decided.
    pub fn push(&mut self, state: State<f64>) -> Option<Outcome> {
        let previous = self.samples[self.samples.len() - 1];
        self.samples.push(state);
        let k = self.samples.len() - 1;
        if state.velocity == 0.0 && previous.velocity != 0.0 {
            self.at_rest = 1;
            self.sticks.push(k);
            if (state.position - self.setpoint).abs() < SETTLED * self.start_offset {
                return Some(Outcome::Settles);
            }
            return self.repeated().or_else(|| self.steady()).map(Outcome::Hunts);
        }
        self.at_rest = if state.velocity == 0.0 { self.at_rest + 1 } else { 0 };
        (self.at_rest >= LONGEST_STICK).then_some(Outcome::Settles)
    }

    /// The outcome at the end of the run without a repeat: settled if its last thousand samples
    /// stayed within `1e-5` of the start's offset from the setpoint (a forced vibration
    /// there, a dither's, is no hunting), undecided otherwise.
    #[must_use]
    pub fn finish(&self) -> Outcome {
        let tail = &self.samples[self.samples.len().saturating_sub(TAIL)..];
        let band = SETTLED * self.start_offset;
        if tail.iter().all(|s| (s.position - self.setpoint).abs() <= band) {
            Outcome::Settles
        } else {
            Outcome::Undecided
        }
    }

    /// Hunting whose sticks keep moving: two successive windows of [`WINDOW`] two-stick cycles
    /// with the same amplitude and mean period (to [`STEADY`]), reported by the later one.
    fn steady(&self) -> Option<Orbit> {
        let m = self.sticks.len();
        let span = 2 * WINDOW;
        if m <= 2 * span {
            return None;
        }
        // First the sticking points alone (the slips' ends, where the range's extremes lie for
        // a cycle without reversals): cheap, and during a transient they already differ.
        let range = |from: usize, to: usize| {
            let (l, h) = self.sticks[from..=to]
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &k| {
                    (l.min(self.samples[k].position), h.max(self.samples[k].position))
                });
            h - l
        };
        let (a, b) = (range(m - 1 - span, m - 1), range(m - 1 - 2 * span, m - 1 - span));
        if (a - b).abs() > 2.0 * STEADY * a.max(b) {
            return None;
        }
        let mut later = self.orbit(self.sticks[m - 1 - span], self.sticks[m - 1], span);
        let earlier = self.orbit(self.sticks[m - 1 - 2 * span], self.sticks[m - 1 - span], span);
        let close = |a: f64, b: f64| (a - b).abs() <= STEADY * a.abs().max(b.abs());
        (close(later.amplitude, earlier.amplitude) && close(later.period, earlier.period)).then(
            || {
                later.period /= WINDOW as f64;
                later.stick_fraction = earlier.stick_fraction.midpoint(later.stick_fraction);
                later.returns = 2;
                later.periodic = false;
                later
            },
        )
    }

    /// The orbit whose sticks repeat three times with `n` sticks per period, for the smallest
    /// such `n`.
    fn repeated(&self) -> Option<Orbit> {
        let m = self.sticks.len();
        (1..=MAX_RETURNS)
            .find(|&n| m > 2 * n && self.repeats(n))
            .map(|n| self.orbit(self.sticks[m - 1 - n], self.sticks[m - 1], n))
    }

    fn repeats(&self, n: usize) -> bool {
        let m = self.sticks.len();
        let at = |j: usize| self.samples[self.sticks[j]].position;
        let scale = (m - 1 - 2 * n..m).map(|j| (at(j) - self.setpoint).abs()).fold(0.0, f64::max);
        let tolerance = REPEAT * scale;
        let (a, b, c) = (m - 1, m - 1 - n, m - 1 - 2 * n);
        scale > 0.0
            && (at(a) - at(b)).abs() <= tolerance
            && (at(b) - at(c)).abs() <= tolerance
            && self.sticks[a] - self.sticks[b] == self.sticks[b] - self.sticks[c]
    }

    /// The orbit over the samples `from..=to` (one period of `returns` sticks).
    fn orbit(&self, from: usize, to: usize, returns: usize) -> Orbit {
        let span = &self.samples[from..=to];
        let (low, high) = span.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), s| {
            (l.min(s.position), h.max(s.position))
        });
        // A sample at rest whose next one is at rest too: a period spent stuck.
        let stuck =
            span.windows(2).filter(|w| w[0].velocity == 0.0 && w[1].velocity == 0.0).count();
        let periods = (to - from) as f64;
        Orbit {
            amplitude: 0.5 * (high - low),
            center: 0.5 * (high + low),
            period: periods * self.period,
            stick_fraction: stuck as f64 / periods,
            returns,
            periodic: true,
            stable: true,
            samples: span
                .iter()
                .enumerate()
                .map(|(i, s)| (i as f64 * self.period, s.position, s.velocity))
                .collect(),
        }
    }
}
