//! A relay autotuner that knows friction: it runs in the loop as a [`Controller`](crate::Controller),
//! drives the axis into a relay oscillation, identifies from that oscillation the Coulomb
//! friction and the plant, and ends with the ultimate gain and period of the linear loop and PID
//! gains for a requested crossover and phase margin.
//!
//! # The experiment
//!
//! The relay acts on the position error `e = x_d - x` through a probe filter `H` (a lead from
//! `ω_c / 3` to `3 ω_c` and a low-pass at `3 ω_c`, `ω_c` the requested crossover): a relay on the
//! error of a mass alone would find no oscillation, since the mass's phase is -180 degrees at
//! every frequency; through `H` the loop crosses -180 degrees once, at about twice the
//! crossover. The relay's output is `b ± d` (bias `b`, which cancels a load such as gravity,
//! amplitude `d`), switching to `+d` when the filtered error `σ` rises above the hysteresis `ε`
//! and to `-d` when it falls below `-ε`. The *ultimate gain* `K_u` and *period* `T_u` are those
//! of this loop: the gain `k` at which `k H P` is marginally stable, in U/m.
//!
//! # Why the plain estimate is biased, and the correction
//!
//! The describing-function estimate `K_u ≈ 4 d / (π a)` (`a` the oscillation's amplitude at the
//! relay) treats the plant as linear. The paper's axis, a mass with Coulomb friction
//! `m x'' = K_t u - F_c sgn(x')` (Eq. 1, its `δ` our `F_c`), is not: the friction's
//! fundamental is `4 F_c / π` against the velocity, a damper of `4 F_c / (π a_x ω)` that adds
//! phase lead and takes amplitude, so the oscillation runs faster and smaller than the linear
//! loop's, and `4 d / (π a)` overestimates `K_u`: by about half with `F_c` at 10 % of `K_t d`,
//! threefold at 30 %, on the paper's coil (the facade's `tests/autotune.rs` prints the table).
//!
//! The tuner identifies the friction from the same oscillation, by energy: over whole cycles
//! the actuator's work `Σ u_k (x_{k+1} - x_k)` (exact for a command held over each period) is
//! what the friction dissipates, `F_c` times the distance travelled `Σ |x_{k+1} - x_k|`; so
//! `F_c / K_t = Σ u Δx / Σ |Δx|` in command units, exactly for a mass without viscous damping
//! and whatever the waveform (no describing function in it). Viscous damping dissipates too,
//! and counts as friction here: a second relay level, which changes the viscous share of the
//! dissipation but not the Coulomb one, would tell them apart (not done).
//!
//! Then, with the oscillation's period `T` (angular frequency `ω = 2π / T`) known, it correlates
//! one more set of cycles with `e^{-j ω t}`: the fundamentals `X` of the position and `U` of the
//! relay's command. The friction's waveform follows from the relay's: on a mass driven by a
//! held relay of amplitude `d` against `F_c = r K_t d` (`r < 1`, so that it never sticks), the
//! velocity after a switch to `-d` falls at `G (d + r d)` (`G = K_t / m`) until it reverses, then
//! at `G (d - r d)` until the next switch half a period later, where by symmetry it must have
//! reached minus its starting value; so it reverses at
//!
//! ```text
//! t_r = (T / 4) (1 - r)
//! ```
//!
//! after each switch (`T / 4` without friction, the triangle wave of a square wave's
//! integral). The friction `r d sgn(x')` is therefore the relay's square wave scaled by `r` and
//! delayed by `t_r`, exactly, and its fundamental is `r e^{-jωt_r}` times the relay's. With the
//! hold `Z(ω) = e^{-jωh/2} sin(ωh/2) / (ωh/2)` that turns the samples' fundamental into the held
//! command's,
//!
//! ```text
//! X = P_c(jω) Z(ω) U (1 - r e^{-jω t_r})
//! ```
//!
//! This is the describing function of relay plus Coulomb friction on a mass: the friction's
//! describing function, a gain `r` and a lag `ω t_r`, relative to the relay's. (The textbook form,
//! `4 F_c / π` in phase with a sinusoidal velocity, puts the reversal at the quarter period of the
//! fundamental instead: on the paper's coil at `r = 0.3` that form left 5 to 6 % in `K_u`, this
//! one less than 2 %.) Solved for `P_c(jω)`, it fits a mass behind a delay, `P_c = -G e^{-jωτ} / ω²`: the
//! gain from `|P_c|`, the delay from its phase. From that model the tuner solves
//! `arg(H(ω_u) Z(ω_u) P_c(ω_u)) = -π` for the linear loop's `ω_u`, and `K_u = 1 / |H Z P_c|`
//! there. Without friction the correction vanishes and the estimate is still better than the
//! describing function's, which ignores the relay's harmonics (5 % on the paper's coil).
//!
//! # The PID
//!
//! Not Ziegler-Nichols: with the identified plant, the gains give the requested crossover `ω_c`
//! and phase margin `φ_m` on the sampled loop. The PID is the crate's [`Pid`](crate::Pid) with a
//! differenced derivative through a first-order filter `T_f` and `T_i = 4 T_d`; `T_d` is found
//! so that the PID's phase at `ω_c`, computed as the PID computes in discrete time, is
//! `φ_m + π + arg(Z P_c)`, and `K_P` so that `|C Z P_c| = 1` there.
//!
//! ```
//! use stiction_controllers::autotune::{Autotuner, AutotuneConfig, Phase};
//! use stiction_controllers::{Controller, Measurement, Period, Reference};
//!
//! // A frictionless mass of K_t / m = 18 m/(A s²), sampled at 1 kHz, tuned for 20 Hz.
//! let h = 1e-3;
//! let config = AutotuneConfig::new(1.0, 2.0 * core::f64::consts::PI * 20.0);
//! let mut tuner = Autotuner::new(config, Period::new(h)?)?;
//! let (mut x, mut v) = (0.0, 0.0);
//! let reference = Reference::setpoint(0.0);
//! while tuner.running() {
//!     let u = tuner.step(&reference, &Measurement::new(x, v)).command;
//!     x += v * h + 0.5 * 18.0 * u * h * h;
//!     v += 18.0 * u * h;
//! }
//! let Phase::Done(tuning) = tuner.phase() else { panic!("{:?}", tuner.phase()) };
//! assert!((tuning.plant_gain - 18.0).abs() < 0.2);
//! assert!(tuning.friction.abs() < 0.01);
//! # Ok::<(), stiction_controllers::ConfigError>(())
//! ```

mod analysis;

use crate::{
    ConfigError, ErrorKind, Gains, Law, Measurement, Output, Period, PidConfig, Real, Reference,
    Terms,
};
use analysis::{Complex, Mass, Probe, RATIO, hold, pid, root};
use stiction_core::lit;
use stiction_core::validate::{finite, non_negative, positive};

/// What configures an [`Autotuner`]; checked once by [`Autotuner::new`].
///
/// In command units `U` (A for a current-driven axis) and SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutotuneConfig<T> {
    /// The relay's amplitude `d`, U, `> 0`.
    pub relay_amplitude: T,
    /// The relay's hysteresis `ε` on the filtered error, m, `>= 0`: larger than the sensor's
    /// noise, so that noise cannot switch it.
    pub hysteresis: T,
    /// The bias `b` added to the relay's output, U, finite: the command that holds the axis
    /// against a constant load (gravity, a cable's pull).
    pub bias: T,
    /// The requested crossover `ω_c` of the tuned loop, rad/s, `> 0`, at most `0.3 / h`.
    pub crossover: T,
    /// The requested phase margin `φ_m`, rad, in `(0, 1.4)` (80 degrees).
    pub phase_margin: T,
    /// The tuned PID's derivative filter `T_f`, s, `>= 0`.
    pub derivative_filter: T,
    /// Relay cycles left to settle before measuring, `>= 1`.
    pub settle_cycles: u32,
    /// Relay cycles measured, twice (period, then fundamentals), `>= 1`.
    pub cycles: u32,
    /// The largest filtered error the oscillation may reach, m, `> 0`: beyond it the tuner stops
    /// with [`Failure::TooLarge`].
    pub max_amplitude: T,
    /// The longest relay period accepted, s, `> 0`: without a switch for that long the tuner
    /// stops with [`Failure::NoOscillation`].
    pub max_period: T,
    /// The longest the whole experiment may take, s, `> 0`: [`Failure::Timeout`] after it.
    pub timeout: T,
}

impl<T: Real> AutotuneConfig<T> {
    /// A tuner with relay amplitude `relay_amplitude` (U) for a crossover of
    /// `crossover` (rad/s): no hysteresis or bias, a 50 degree margin, a derivative filter of a
    /// tenth of the crossover's period over 2π, 4 settling and 6 measured cycles, a 10 mm limit,
    /// a 1 s longest period and a 30 s timeout.
    #[must_use]
    pub fn new(relay_amplitude: T, crossover: T) -> Self {
        Self {
            relay_amplitude,
            hysteresis: T::zero(),
            bias: T::zero(),
            crossover,
            phase_margin: lit(50.0_f64.to_radians()),
            derivative_filter: lit::<T>(0.1) / crossover,
            settle_cycles: 4,
            cycles: 6,
            max_amplitude: lit(0.01),
            max_period: T::one(),
            timeout: lit(30.0),
        }
    }

    /// Checks every parameter for a tuner sampled every `period`; the error names the first one
    /// that is wrong.
    ///
    /// # Errors
    /// A [`ConfigError`] naming the parameter: not finite, negative or not positive as each
    /// field's doc says; a `crossover` above `0.3 / h` (the probe's
    /// corner would near the Nyquist frequency; [`ErrorKind::OutOfRange`], which carries no
    /// number, so that the `f32` tuner computes nothing in `f64`); a `phase_margin` outside
    /// `(0, 1.4)` rad; a `crossover` so low against the period that the probe filter cannot be
    /// computed ([`ErrorKind::Overflow`]); zero `cycles` or `settle_cycles`; a `timeout` or `max_period` shorter
    /// than a period or longer than `u32::MAX` periods (out of range).
    pub fn validate(self, period: Period<T>) -> Result<Self, ConfigError> {
        let h = period.seconds();
        positive("relay_amplitude", self.relay_amplitude)?;
        non_negative("hysteresis", self.hysteresis)?;
        finite("bias", self.bias)?;
        if positive("crossover", self.crossover)? * h > lit(MAX_CROSSOVER_PER_SAMPLE) {
            return Err(ConfigError::new("crossover", ErrorKind::OutOfRange));
        }
        // So slow against the period that the probe's lead cannot be computed (`1 - e^{-ω h/3}`
        // rounds to zero).
        if !Probe::new(self.crossover, h).lead_gain.is_finite() {
            return Err(ConfigError::new("crossover", ErrorKind::Overflow));
        }
        let margin = positive("phase_margin", self.phase_margin)?;
        if margin >= lit(1.4) {
            return Err(ConfigError::new("phase_margin", ErrorKind::OutOfRange));
        }
        non_negative("derivative_filter", self.derivative_filter)?;
        for (name, count) in [("settle_cycles", self.settle_cycles), ("cycles", self.cycles)] {
            if count == 0 {
                return Err(ConfigError::new(name, ErrorKind::NotPositive));
            }
        }
        positive("max_amplitude", self.max_amplitude)?;
        samples("max_period", self.max_period, h)?;
        samples("timeout", self.timeout, h)?;
        Ok(self)
    }
}

/// The largest `ω_c h`: the probe's upper corner `3 ω_c` then stays below a third of the
/// Nyquist frequency.
const MAX_CROSSOVER_PER_SAMPLE: f64 = 0.3;

/// `duration` (s) in periods `h`, as a count in `T`: at least one, at most `u32::MAX` (the
/// tuner's counters).
fn samples<T: Real>(parameter: &'static str, duration: T, h: T) -> Result<T, ConfigError> {
    let count = positive(parameter, duration)? / h;
    if count >= T::one() && count <= count_of(u32::MAX) {
        Ok(count)
    } else {
        Err(ConfigError::new(parameter, ErrorKind::OutOfRange))
    }
}

/// `n` in `T` (exact for `f64`, rounded for `f32`), without passing through `f64`.
fn count_of<T: Real>(n: u32) -> T {
    T::from_u32(n).unwrap_or_else(T::zero)
}

/// An ultimate gain and period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ultimate<T> {
    /// The ultimate gain `K_u`, U/m.
    pub gain: T,
    /// The ultimate period `T_u`, s.
    pub period: T,
}

/// What a finished experiment found, and the PID it designed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tuning<T> {
    /// The linear loop's ultimate gain and period, corrected for the identified friction.
    pub ultimate: Ultimate<T>,
    /// The same from the same fit with the friction left out: what the correction changes;
    /// `None` when, without it, the oscillation's phase is above -180 degrees (friction's lead
    /// taken for the plant's) and the model has no ultimate point.
    pub uncorrected: Option<Ultimate<T>>,
    /// The plain describing-function estimate, `4 d / (π a)` and the oscillation's period.
    pub describing_function: Ultimate<T>,
    /// The relay oscillation's period, s.
    pub oscillation_period: T,
    /// The oscillation's amplitude at the relay (half its peak-to-peak filtered error), m.
    pub oscillation_amplitude: T,
    /// The identified Coulomb friction in command units, `F_c / K_t`, U.
    pub friction: T,
    /// The identified plant gain `K_t / m`, m/(U s²).
    pub plant_gain: T,
    /// The identified delay beyond the sample-and-hold's, s.
    pub delay: T,
    /// The designed PID gains.
    pub gains: Gains<T>,
    /// The designed PID's derivative filter, s (the configuration's).
    pub derivative_filter: T,
}

impl<T: Real> Tuning<T> {
    /// The designed PID: these gains, a differenced derivative through the filter, everything
    /// else [`PidConfig::new`]'s.
    #[must_use]
    pub fn pid_config(&self) -> PidConfig<T> {
        let g = self.gains;
        PidConfig { derivative_filter: self.derivative_filter, ..PidConfig::new(g.kp, g.ki, g.kd) }
    }
}

/// Why an experiment ended without a result.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Failure {
    /// The relay did not switch within the longest period: the axis is stuck (friction above
    /// the relay's amplitude, a bias that does not hold the load) or too slow.
    NoOscillation,
    /// The filtered error left the allowed amplitude.
    TooLarge,
    /// The experiment took longer than the timeout.
    Timeout,
    /// The oscillation gave no usable plant: its phase is not that of a mass behind a delay, or
    /// the requested phase margin is beyond what a PID gives on it.
    NoDesign,
}

/// Where the experiment stands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Phase<T> {
    /// The relay runs and the oscillation settles.
    Settling,
    /// Measuring the oscillation's period, amplitude and friction.
    Measuring,
    /// Correlating the fundamentals at the measured period.
    Correlating,
    /// Finished: the result.
    Done(Tuning<T>),
    /// Stopped: why. The output is the bias.
    Failed(Failure),
}

/// The sums of a measurement window.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Sums<T> {
    /// Samples in the window.
    samples: u32,
    /// `Σ (u - b) Δx`, U m.
    work: T,
    /// `Σ |Δx|`, m.
    distance: T,
    /// Extremes of the filtered error, m.
    high: T,
    low: T,
    /// `e^{-j ω h k}` and the fundamentals of position and command.
    rotation: Complex<T>,
    position: Complex<T>,
    command: Complex<T>,
}

/// The relay autotuner; see the [module documentation](self).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Autotuner<T> {
    config: AutotuneConfig<T>,
    /// The sample period it is built for.
    period: Period<T>,
    probe: Probe<T>,
    /// The longest period and the timeout in periods.
    max_period: T,
    timeout: T,
    phase: Phase<T>,
    /// The relay's state, `±1`.
    relay: T,
    /// The probe's states: the last error, the lead's output, the filtered error.
    error: Option<T>,
    lead: T,
    filtered: T,
    /// The last position read, for the work and the distance of the next sample.
    position: T,
    elapsed: u32,
    since_switch: u32,
    cycles: u32,
    /// The measured period's rotation `e^{-j ω h}`.
    step: Complex<T>,
    sums: Sums<T>,
    last: Output<T>,
}

impl<T: Real> Autotuner<T> {
    /// A tuner sampled every `period`; rejects an invalid configuration.
    ///
    /// # Errors
    /// As [`AutotuneConfig::validate`].
    pub fn new(config: AutotuneConfig<T>, period: Period<T>) -> Result<Self, ConfigError> {
        let config = config.validate(period)?;
        let h = period.seconds();
        let mut tuner = Self {
            config,
            period,
            probe: Probe::new(config.crossover, h),
            max_period: samples("max_period", config.max_period, h)?,
            timeout: samples("timeout", config.timeout, h)?,
            phase: Phase::Settling,
            relay: T::one(),
            error: None,
            lead: T::zero(),
            filtered: T::zero(),
            position: T::zero(),
            elapsed: 0,
            since_switch: 0,
            cycles: 0,
            step: Complex::real(T::one()),
            sums: Sums::default(),
            last: Output::default(),
        };
        tuner.clear();
        Ok(tuner)
    }

    /// The configuration in use.
    #[must_use]
    pub fn config(&self) -> &AutotuneConfig<T> {
        &self.config
    }

    /// The sample period it is built for.
    #[must_use]
    pub fn period(&self) -> Period<T> {
        self.period
    }

    /// Where the experiment stands.
    #[must_use]
    pub fn phase(&self) -> &Phase<T> {
        &self.phase
    }

    /// Whether the experiment is still running (neither done nor failed).
    #[must_use]
    pub fn running(&self) -> bool {
        matches!(self.phase, Phase::Settling | Phase::Measuring | Phase::Correlating)
    }

    /// The result, once done.
    #[must_use]
    pub fn tuning(&self) -> Option<&Tuning<T>> {
        match &self.phase {
            Phase::Done(tuning) => Some(tuning),
            _ => None,
        }
    }

    /// The probe filter's response at `w` (rad/s) as `(re, im)`: with the plant's sampled
    /// response `P(w)`, the linear loop the relay closes is `H(w) P(w)`, whose -180 degree
    /// crossing is the ultimate point (for computing the true one from a model).
    #[must_use]
    pub fn probe_response(&self, w: T) -> (T, T) {
        let r = self.probe.response(w, self.period.seconds());
        (r.re, r.im)
    }

    /// The probe filter on the error: returns the filtered error `σ`.
    fn filter(&mut self, e: T) -> T {
        let p = self.probe;
        let previous = self.error.unwrap_or(e);
        if self.error.is_none() {
            // At rest at this error: every state at its steady value (unity gain at rest).
            (self.lead, self.filtered) = (e, e);
        }
        self.error = Some(e);
        self.lead = p.pole * self.lead + p.lead_gain * (e - p.zero * previous);
        self.filtered = p.pole * self.filtered + (T::one() - p.pole) * self.lead;
        self.filtered
    }

    /// Runs the relay on `σ`; whether it switched to `+1` (a new cycle begins).
    fn switch(&mut self, sigma: T) -> bool {
        let band = self.config.hysteresis;
        let before = self.relay;
        if sigma > band {
            self.relay = T::one();
        } else if sigma < -band {
            self.relay = -T::one();
        }
        if self.relay == before {
            self.since_switch += 1;
        } else {
            self.since_switch = 0;
        }
        self.relay > before
    }

    /// Adds this sample to the window's sums.
    fn accumulate(&mut self, sigma: T, x: T) {
        let relay = self.last.terms.proportional;
        let s = &mut self.sums;
        let dx = x - self.position;
        s.samples += 1;
        s.work += relay * dx;
        s.distance += dx.abs();
        // Comparisons rather than `max` and `min`, which are calls into libm without `std`.
        if sigma > s.high {
            s.high = sigma;
        }
        if sigma < s.low {
            s.low = sigma;
        }
        if matches!(self.phase, Phase::Correlating) {
            s.position = s.position + s.rotation.scale(x);
            let command = self.config.relay_amplitude * self.relay;
            s.command = s.command + s.rotation.scale(command);
            s.rotation = s.rotation * self.step;
        }
    }

    /// The phase after a cycle ended: the next window, or the result.
    fn next_phase(&mut self, sigma: T) {
        self.cycles += 1;
        let window = |s: &Sums<T>| Sums { high: sigma, low: sigma, ..*s };
        match self.phase {
            Phase::Settling if self.cycles >= self.config.settle_cycles => {
                self.sums = window(&Sums::default());
                self.phase = Phase::Measuring;
                self.cycles = 0;
            }
            Phase::Measuring if self.cycles >= self.config.cycles => {
                let h = self.period.seconds();
                let period = count_of::<T>(self.sums.samples) * h / count_of(self.cycles);
                self.step = Complex::cis(-lit::<T>(core::f64::consts::TAU) / period * h);
                self.sums = Sums { rotation: Complex::real(T::one()), ..self.sums };
                self.sums.samples = 0;
                self.phase = Phase::Correlating;
                self.cycles = 0;
            }
            Phase::Correlating => {
                // Renormalise the rotation once a cycle: its rounding would otherwise grow. One
                // Newton step towards `|r| = 1`, `r (3 - |r|²) / 2`, is exact to the rounding for
                // a drift this small, without a square root.
                let r = self.sums.rotation;
                let drift = r.re * r.re + r.im * r.im;
                self.sums.rotation = r.scale((lit::<T>(3.0) - drift) / lit(2.0));
                if self.cycles >= self.config.cycles {
                    self.phase = match self.analyse() {
                        Some(tuning) => Phase::Done(tuning),
                        None => Phase::Failed(Failure::NoDesign),
                    };
                }
            }
            _ => {}
        }
    }

    /// The result from the finished windows, or `None` if the plant admits no design.
    fn analyse(&self) -> Option<Tuning<T>> {
        let c = &self.config;
        let s = &self.sums;
        let h = self.period.seconds();
        let pi: T = lit(core::f64::consts::PI);
        let n = count_of::<T>(s.samples);
        let oscillation_period = n * h / count_of(self.cycles);
        let w = lit::<T>(core::f64::consts::TAU) / oscillation_period;
        let friction = if s.distance > T::zero() { s.work / s.distance } else { T::zero() };
        let amplitude = (s.high - s.low) / lit(2.0);
        let held = hold(w, h) * s.command;
        let plant = |friction: T| {
            // The friction is the relay's square wave scaled by `r = F_c / (K_t d)` and delayed
            // to the reversals, `(T / 4)(1 - r)` after each switch (see the module docs).
            let r = friction / c.relay_amplitude;
            let reversal = oscillation_period / lit(4.0) * (T::one() - r);
            let opposing = held * Complex::cis(-w * reversal).scale(r);
            Mass::fitted(s.position / (held - opposing), w)
        };
        let mass = plant(friction);
        let ultimate = self.ultimate(&mass, w)?;
        let uncorrected = self.ultimate(&plant(T::zero()), w);
        let describing_function = Ultimate {
            gain: lit::<T>(4.0) * c.relay_amplitude / (pi * amplitude),
            period: oscillation_period,
        };
        let gains = self.design(&mass)?;
        let finite = [ultimate.gain, ultimate.period, gains.kp, gains.ki, gains.kd, friction];
        finite.iter().all(|x| x.is_finite()).then_some(Tuning {
            ultimate,
            uncorrected,
            describing_function,
            oscillation_period,
            oscillation_amplitude: amplitude,
            friction,
            plant_gain: mass.gain,
            delay: mass.delay,
            gains,
            derivative_filter: c.derivative_filter,
        })
    }

    /// The linear loop's ultimate point with the plant `mass`: the frequency above the probe's
    /// centre where `H Z P` crosses -180 degrees.
    fn ultimate(&self, mass: &Mass<T>, w: T) -> Option<Ultimate<T>> {
        let h = self.period.seconds();
        let lag = mass.delay + h / lit(2.0);
        if !(mass.gain > T::zero() && lag > T::zero()) {
            return None;
        }
        let phase = |w: T| (self.probe.response(w, h) * hold(w, h)).arg() - w * mass.delay;
        let nyquist = lit::<T>(core::f64::consts::PI) / h;
        let low = if w < self.config.crossover { w } else { self.config.crossover };
        // Also false for a NaN phase (a model that did not fit).
        if phase(low).partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
            return None;
        }
        let wu = root(low, nyquist * lit(0.999), false, phase);
        let loop_gain = (self.probe.response(wu, h) * mass.sampled(wu, h)).norm();
        Some(Ultimate { gain: loop_gain.recip(), period: lit::<T>(core::f64::consts::TAU) / wu })
    }

    /// PID gains for the requested crossover and margin on `mass`.
    fn design(&self, mass: &Mass<T>) -> Option<Gains<T>> {
        let c = &self.config;
        let (h, wc) = (self.period.seconds(), c.crossover);
        let plant = mass.sampled(wc, h);
        // The phase the PID must add at the crossover: the margin plus the plant's lag beyond
        // -180 degrees (measured from -180 degrees so that no wrap of the angle intervenes).
        let wanted = c.phase_margin - plant.scale(-T::one()).arg();
        let pole = T::one() / (T::one() + h / c.derivative_filter);
        // `T_d ω_c` from 1e-3 to 100: from integral to derivative action at the crossover.
        let phase = |td: T| wanted - pid(wc, h, td, pole).arg();
        let (low, high) = (lit::<T>(1e-3) / wc, lit::<T>(100.0) / wc);
        if !(phase(low) > T::zero() && phase(high) < T::zero()) {
            return None;
        }
        let td = root(low, high, true, phase);
        let kp = (pid(wc, h, td, pole) * plant).norm().recip();
        Some(Gains { kp, ki: kp / (td * lit(RATIO)), kd: kp * td })
    }

    /// Stops with `failure`.
    fn fail(&mut self, failure: Failure) {
        self.phase = Phase::Failed(failure);
    }

    fn output(&self) -> Output<T> {
        let relay =
            if self.running() { self.config.relay_amplitude * self.relay } else { T::zero() };
        let terms =
            Terms { proportional: relay, feedforward: self.config.bias, ..Terms::default() };
        Output { command: terms.sum(), terms, saturated: false, recovered: false }
    }
}

impl<T: Real> Law for Autotuner<T> {
    type Scalar = T;

    fn last(&self) -> Output<T> {
        self.last
    }

    /// One relay sample, one period (the configuration's) after the previous one.
    fn sample(&mut self, r: &Reference<T>, m: &Measurement<T>) -> Output<T> {
        if !self.running() {
            return self.last;
        }
        let (e, x) = (r.position - m.position, m.position);
        let first = self.error.is_none();
        let sigma = self.filter(e);
        if !sigma.is_finite() {
            // An error so large that the filter overflowed: far beyond any amplitude allowed.
            self.fail(Failure::TooLarge);
        } else {
            let rising = self.switch(sigma);
            if !first && !matches!(self.phase, Phase::Settling) {
                self.accumulate(sigma, x);
            }
            self.position = x;
            self.elapsed += 1;
            if rising {
                self.next_phase(sigma);
            }
            if sigma.abs() > self.config.max_amplitude {
                self.fail(Failure::TooLarge);
            } else if count_of::<T>(self.since_switch) >= self.max_period {
                self.fail(Failure::NoOscillation);
            } else if count_of::<T>(self.elapsed) >= self.timeout && self.running() {
                self.fail(Failure::Timeout);
            }
        }
        self.last = self.output();
        self.last
    }

    fn clear(&mut self) {
        self.phase = Phase::Settling;
        self.relay = T::one();
        self.error = None;
        (self.lead, self.filtered, self.position) = (T::zero(), T::zero(), T::zero());
        (self.elapsed, self.since_switch, self.cycles) = (0, 0, 0);
        self.step = Complex::real(T::one());
        self.sums = Sums::default();
        self.last = self.output();
    }
}
