//! Frequency-response estimation on a simulated loop: a sinestream (one frequency at a time,
//! settled, then correlated over whole periods) or a chirp (one sweep, every frequency at once),
//! the response at each frequency by correlation with `e^{-j ω t}`, with its coherence and the
//! share of the output that is not at the excitation's frequency.
//!
//! The system is anything that takes an injected signal each period and returns the pair of
//! signals whose ratio is wanted ([`Probed`]); [`LoopUnderTest`] is one axis under its
//! controller with the injection added to the command at the plant's input, measured as the
//! open loop `L = C P` (`-u_c / u`, the controller's output over the current applied) or as the
//! plant `P` (the position read over the current applied). Both are measured in closed loop, as
//! on a machine, which keeps an axis with friction or an integrating plant at its operating
//! point.
//!
//! With friction the result depends on the amplitude (Coulomb friction acts as a damper that
//! weakens as the motion grows): [`sinestream`] measures each amplitude it is given and
//! [`amplitude_spread`] says by how much the responses differ.
//!
//! The linear, frictionless axis's response is known exactly ([`sampled_axis`]), which the
//! tests compare the estimate with.

use nalgebra::Complex;
use stiction_controllers::{Controller, Reference};
use stiction_core::validate::{at_most, non_negative, positive, too_small};
use stiction_core::{ConfigError, ErrorKind};
use stiction_plants::{ActuatorConfig, Drive, FrictionModel};

use crate::{Error, SensingConfig, Servo};

/// A system probed by an injected signal.
pub trait Probed {
    /// The sample period, s.
    fn period(&self) -> f64;

    /// One period with `injection` added at the input: the input and output signals whose
    /// ratio is the response, sampled at the start of the period.
    fn step(&mut self, injection: f64) -> (f64, f64);
}

/// Which response of an axis under control is measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measured {
    /// The open loop `L = C P`: minus the controller's command over the current applied (the
    /// command plus the injection, within the current limit). Its 0 dB crossing is the
    /// crossover, its phase there minus -180 degrees the phase margin.
    OpenLoop,
    /// The plant `P`: the position read over the current applied, m/A.
    Plant,
}

/// An axis under its controller, regulating at a setpoint, with an injection at the plant's
/// input.
#[derive(Debug, Clone)]
pub struct LoopUnderTest<C, F> {
    servo: Servo<C>,
    actuator: Drive<f64, F>,
    setpoint: Reference<f64>,
    measured: Measured,
}

impl<C: Controller<f64>, F: FrictionModel<f64>> LoopUnderTest<C, F> {
    /// The loop of `controller` around `actuator` (an actuator, or a drive train as
    /// [`Axis::build`](crate::Axis::build) gives it) sensed by `sensing`, at rest at `setpoint`
    /// (m).
    ///
    /// # Errors
    /// An invalid sensor, or a velocity estimate at another period than the actuator's.
    pub fn new(
        controller: C,
        actuator: impl Into<Drive<f64, F>>,
        sensing: &SensingConfig,
        setpoint: f64,
        measured: Measured,
    ) -> Result<Self, Error> {
        let mut actuator = actuator.into();
        actuator.reset(stiction_plants::State { position: setpoint, velocity: 0.0 });
        let servo = Servo::new(controller, sensing, actuator.config().period, setpoint)?;
        Ok(Self { servo, actuator, setpoint: Reference::setpoint(setpoint), measured })
    }
}

impl<C: Controller<f64>, F: FrictionModel<f64>> Probed for LoopUnderTest<C, F> {
    fn period(&self) -> f64 {
        self.actuator.config().period.seconds()
    }

    fn step(&mut self, injection: f64) -> (f64, f64) {
        let position = self.actuator.state().position;
        let (measurement, output) = self.servo.control(position, &self.setpoint);
        self.actuator.step(output.command + injection);
        let applied = self.actuator.current();
        match self.measured {
            Measured::OpenLoop => (applied, -output.command),
            Measured::Plant => (applied, measurement.position),
        }
    }
}

/// The response at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponsePoint {
    /// The frequency, Hz (a sinestream's is the requested one moved to a whole number of samples
    /// a period).
    pub frequency_hz: f64,
    /// The complex response, output over input.
    pub response: Complex<f64>,
    /// The coherence `|S_ab|² / (S_aa S_bb)` over the periods (sinestream) or windows (chirp):
    /// 1 for a linear, noise-free system, less as noise or a response that changes from period
    /// to period enters.
    pub coherence: f64,
    /// The share of the output's power (about its mean) that is not at the excitation's
    /// frequency, in `[0, 1]`: harmonics from friction, noise, drift. A sinestream's only: a
    /// chirp's output holds every frequency at once (`None`).
    pub distortion: Option<f64>,
}

impl ResponsePoint {
    /// The gain, dB (`-inf` for no response at all: an axis stuck on its friction).
    #[must_use]
    pub fn magnitude_db(&self) -> f64 {
        20.0 * self.response.norm().log10()
    }

    /// The phase, degrees, in `(-180, 180]`.
    #[must_use]
    pub fn phase_deg(&self) -> f64 {
        self.response.arg().to_degrees()
    }
}

/// A measured frequency response at one excitation amplitude.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// The excitation's amplitude (in the input's unit, A for an axis).
    pub amplitude: f64,
    /// The points, in increasing frequency.
    pub points: Vec<ResponsePoint>,
}

/// The crossover and phase margin of an open-loop response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Margins {
    /// Where the gain first falls through 0 dB, Hz (interpolated in log frequency).
    pub crossover_hz: f64,
    /// The phase there plus 180 degrees, degrees.
    pub phase_margin_deg: f64,
}

impl FrequencyResponse {
    /// The phases, degrees, unwrapped from the first point so that no step exceeds 180 degrees.
    #[must_use]
    pub fn unwrapped_phase_deg(&self) -> Vec<f64> {
        let mut phases = Vec::with_capacity(self.points.len());
        let mut previous: Option<f64> = None;
        for p in &self.points {
            let mut phase = p.phase_deg();
            if let Some(before) = previous {
                phase -= 360.0 * ((phase - before) / 360.0).round();
            }
            phases.push(phase);
            previous = Some(phase);
        }
        phases
    }

    /// The crossover and phase margin of an open loop: the first fall of the gain through 0 dB
    /// between two measured points, interpolated linearly in log frequency; `None` if the gain
    /// does not cross 0 dB within the points.
    #[must_use]
    pub fn margins(&self) -> Option<Margins> {
        let phases = self.unwrapped_phase_deg();
        let pairs = self.points.windows(2).zip(phases.windows(2));
        for (p, phase) in pairs {
            let (g0, g1) = (p[0].magnitude_db(), p[1].magnitude_db());
            if g0 >= 0.0 && g1 < 0.0 {
                let s = g0 / (g0 - g1);
                let (f0, f1) = (p[0].frequency_hz.ln(), p[1].frequency_hz.ln());
                let phase = phase[0] + s * (phase[1] - phase[0]);
                let margin = (phase + 180.0).rem_euclid(360.0);
                let margin = if margin > 180.0 { margin - 360.0 } else { margin };
                return Some(Margins {
                    crossover_hz: (f0 + s * (f1 - f0)).exp(),
                    phase_margin_deg: margin,
                });
            }
        }
        None
    }
}

/// The largest differences between the responses at different amplitudes, at the same
/// frequency: `(dB, degrees)`. Zero for a linear system (up to the estimate's error); friction
/// makes it grow.
#[must_use]
pub fn amplitude_spread(responses: &[FrequencyResponse]) -> (f64, f64) {
    let (mut db, mut degrees) = (0.0_f64, 0.0_f64);
    let Some(first) = responses.first() else { return (0.0, 0.0) };
    for other in &responses[1..] {
        for (a, b) in first.points.iter().zip(&other.points) {
            db = db.max((a.magnitude_db() - b.magnitude_db()).abs());
            let d = (a.phase_deg() - b.phase_deg()).rem_euclid(360.0);
            degrees = degrees.max(d.min(360.0 - d));
        }
    }
    (db, degrees)
}

/// A sinestream: each frequency on its own, after a settling time, correlated over whole
/// periods.
#[derive(Debug, Clone, PartialEq)]
pub struct Sinestream {
    /// The frequencies, Hz, each `> 0` and at most a quarter of the sample rate (four samples a
    /// period).
    pub frequencies_hz: Vec<f64>,
    /// The amplitudes, each `> 0`: one response each.
    pub amplitudes: Vec<f64>,
    /// Periods run before measuring, and at least this long, s (the loop's own transient).
    pub settle_periods: u32,
    /// The shortest settling, s, `>= 0`.
    pub settle_s: f64,
    /// Periods measured, `>= 2` (the coherence compares them).
    pub measure_periods: u32,
}

impl Sinestream {
    /// These frequencies (Hz) at this amplitude: 10 settling periods and at least 0.5 s, 10
    /// measured periods.
    #[must_use]
    pub fn new(frequencies_hz: Vec<f64>, amplitude: f64) -> Self {
        Self {
            frequencies_hz,
            amplitudes: vec![amplitude],
            settle_periods: 10,
            settle_s: 0.5,
            measure_periods: 10,
        }
    }

    /// Checks the parameters for a sample period `h` (s).
    ///
    /// # Errors
    /// A [`ConfigError`] naming `frequencies_hz` (none, or one not positive, above `1 / (4 h)`
    /// or so low that its periods would take more than [`MAX_SAMPLES`]), `amplitudes` (none, or
    /// one not positive), `settle_s` (negative, not finite or above an hour) or
    /// `measure_periods` (below 2).
    pub fn validate(&self, h: f64) -> Result<(), ConfigError> {
        nonempty("frequencies_hz", &self.frequencies_hz)?;
        let settle = at_most("settle_s", non_negative("settle_s", self.settle_s)?, MAX_SECONDS)?;
        if self.measure_periods < 2 {
            return Err(too_small("measure_periods", 2.0));
        }
        let periods = f64::from(self.settle_periods) + f64::from(self.measure_periods);
        // A frequency's run (its settling and measured periods, or the settling time and the
        // measured periods) within `MAX_SAMPLES` periods `h`: the lowest frequency this allows.
        let lowest = periods / (MAX_SAMPLES as f64 * h - settle).max(0.0);
        for &f in &self.frequencies_hz {
            at_most("frequencies_hz", positive("frequencies_hz", f)?, 0.25 / h)?;
            if f < lowest {
                return Err(too_small("frequencies_hz", lowest));
            }
        }
        nonempty("amplitudes", &self.amplitudes)?;
        for &a in &self.amplitudes {
            positive("amplitudes", a)?;
        }
        Ok(())
    }
}

/// The most samples one frequency of a sinestream, or one chirp, runs: 600 000, ten minutes at
/// 1 kHz, as a closed-loop run records at most ([`Rates::MAX_TICKS`](crate::Rates::MAX_TICKS)).
pub const MAX_SAMPLES: usize = crate::Rates::MAX_TICKS;

/// The longest settling of a sinestream, s (an hour): beyond, a run is a typo, not an
/// experiment.
const MAX_SECONDS: f64 = 3600.0;

fn nonempty(parameter: &'static str, values: &[f64]) -> Result<(), ConfigError> {
    if values.is_empty() {
        Err(ConfigError::new(parameter, ErrorKind::NotPositive))
    } else {
        Ok(())
    }
}

/// The sums of a correlation at one frequency over segments.
#[derive(Debug, Clone, Copy, Default)]
struct Correlation {
    cross: Complex<f64>,
    input_power: f64,
    output_power: f64,
    input: Complex<f64>,
    output: Complex<f64>,
}

impl Correlation {
    fn add_segment(&mut self, a: Complex<f64>, b: Complex<f64>) {
        self.cross += b * a.conj();
        self.input_power += a.norm_sqr();
        self.output_power += b.norm_sqr();
        self.input += a;
        self.output += b;
    }

    fn coherence(&self) -> f64 {
        let denominator = self.input_power * self.output_power;
        if denominator > 0.0 { self.cross.norm_sqr() / denominator } else { 0.0 }
    }
}

/// The share of `samples`' power about their mean that the fundamental `sum` (their sum with
/// `e^{-j ω k h}`) does not hold.
fn distortion(samples: &[f64], sum: Complex<f64>) -> f64 {
    let n = samples.len() as f64;
    let mean = samples.iter().sum::<f64>() / n;
    let total = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
    let fundamental = 2.0 * sum.norm_sqr() / (n * n);
    if total > 0.0 { (1.0 - fundamental / total).clamp(0.0, 1.0) } else { 0.0 }
}

/// Runs `stream` on a fresh system from `make` for each amplitude and frequency: one response
/// per amplitude.
///
/// # Errors
/// An invalid stream (see [`Sinestream::validate`]), or the error of `make`.
pub fn sinestream<S: Probed, E: From<ConfigError>>(
    stream: &Sinestream,
    mut make: impl FnMut() -> Result<S, E>,
) -> Result<Vec<FrequencyResponse>, E> {
    let h = make()?.period();
    stream.validate(h)?;
    let mut responses = Vec::with_capacity(stream.amplitudes.len());
    for &amplitude in &stream.amplitudes {
        let mut points = Vec::with_capacity(stream.frequencies_hz.len());
        for &f in &stream.frequencies_hz {
            points.push(tone(&mut make()?, stream, amplitude, f));
        }
        points.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        responses.push(FrequencyResponse { amplitude, points });
    }
    Ok(responses)
}

/// One frequency of a sinestream.
fn tone<S: Probed>(system: &mut S, stream: &Sinestream, amplitude: f64, f: f64) -> ResponsePoint {
    let h = system.period();
    // A whole number of samples a period, so that the correlation over whole periods is exact.
    let n = (1.0 / (f * h)).round().max(4.0) as usize;
    let w = core::f64::consts::TAU / (n as f64 * h);
    let settle = (stream.settle_periods as usize * n).max((stream.settle_s / h).ceil() as usize);
    let mut k = 0usize;
    let mut excite = |system: &mut S| {
        let injection = amplitude * (w * k as f64 * h).sin();
        k += 1;
        system.step(injection)
    };
    for _ in 0..settle {
        excite(system);
    }
    let mut correlation = Correlation::default();
    let mut outputs = Vec::with_capacity(n * stream.measure_periods as usize);
    for _ in 0..stream.measure_periods {
        let (mut a, mut b) = (Complex::default(), Complex::default());
        for i in 0..n {
            let rotation = Complex::from_polar(1.0, -w * i as f64 * h);
            let (input, output) = excite(system);
            a += rotation * input;
            b += rotation * output;
            outputs.push(output);
        }
        correlation.add_segment(a, b);
    }
    ResponsePoint {
        frequency_hz: w / core::f64::consts::TAU,
        response: correlation.cross / correlation.input_power,
        coherence: correlation.coherence(),
        distortion: Some(distortion(&outputs, correlation.output)),
    }
}

/// A logarithmic chirp: one sweep from `start_hz` to `end_hz`, analysed at chosen frequencies.
#[derive(Debug, Clone, PartialEq)]
pub struct Chirp {
    /// The sweep's first frequency, Hz, `> 0`.
    pub start_hz: f64,
    /// The sweep's last frequency, Hz, above `start_hz`, at most a quarter of the sample rate.
    pub end_hz: f64,
    /// The sweep's duration, s, `> 0`.
    pub duration_s: f64,
    /// Its amplitude, `> 0`.
    pub amplitude: f64,
    /// The quiet time (no excitation) before the sweep, to settle, and after it, recorded, so
    /// that the response to the sweep's end is in the record too, s, `>= 0`: a few of the
    /// loop's slowest time constants.
    pub settle_s: f64,
    /// The frequencies analysed, Hz, within the sweep.
    pub analysis_hz: Vec<f64>,
}

impl Chirp {
    /// Checks the parameters for a sample period `h` (s).
    ///
    /// # Errors
    /// A [`ConfigError`] naming the parameter at fault: a frequency not positive, `end_hz` below
    /// `start_hz` or above `1 / (4 h)`, a record (settling, sweep and tail) longer than
    /// [`MAX_SAMPLES`], a sweep shorter than two periods of `start_hz` or 32 samples, an
    /// analysis frequency outside the sweep.
    pub fn validate(&self, h: f64) -> Result<(), ConfigError> {
        positive("start_hz", self.start_hz)?;
        at_most("end_hz", positive("end_hz", self.end_hz)?, 0.25 / h)?;
        stiction_core::validate::at_least("end_hz", self.end_hz, "start_hz", self.start_hz)?;
        // The record, sweep and tail, within `MAX_SAMPLES`; the sweep at least two periods of
        // its first frequency and a few samples for each of the coherence's windows.
        let longest = MAX_SAMPLES as f64 * h;
        let settle = at_most("settle_s", non_negative("settle_s", self.settle_s)?, longest / 2.0)?;
        let duration =
            at_most("duration_s", positive("duration_s", self.duration_s)?, longest - settle)?;
        let shortest = (2.0 / self.start_hz).max((4 * CHIRP_WINDOWS) as f64 * h);
        if duration < shortest {
            return Err(too_small("duration_s", shortest));
        }
        positive("amplitude", self.amplitude)?;
        nonempty("analysis_hz", &self.analysis_hz)?;
        for &f in &self.analysis_hz {
            stiction_core::validate::inside(
                "analysis_hz",
                f,
                self.start_hz * (1.0 - 1e-12),
                self.end_hz * (1.0 + 1e-12),
            )?;
        }
        Ok(())
    }
}

/// How many windows a chirp's coherence is estimated over (Hann, overlapping by half).
const CHIRP_WINDOWS: usize = 8;

/// Runs `chirp` on `system`: the response at each analysis frequency from the correlation of
/// the whole record, sweep and quiet tail (`B / A`, exact for a linear system that starts and
/// ends at rest), with the coherence from eight overlapping Hann windows.
/// Faster than a sinestream (one sweep for every frequency), coarser: the response at a
/// frequency comes from the little time the sweep spends near it.
///
/// # Errors
/// An invalid chirp (see [`Chirp::validate`]).
pub fn chirp<S: Probed>(chirp: &Chirp, system: &mut S) -> Result<FrequencyResponse, ConfigError> {
    let h = system.period();
    chirp.validate(h)?;
    for _ in 0..(chirp.settle_s / h).ceil() as usize {
        system.step(0.0);
    }
    let n = (chirp.duration_s / h).ceil() as usize;
    let quiet = (chirp.settle_s / h).ceil() as usize;
    let rate = (chirp.end_hz / chirp.start_hz).ln() / chirp.duration_s;
    let (mut inputs, mut outputs) = (Vec::with_capacity(n + quiet), Vec::with_capacity(n + quiet));
    for k in 0..n + quiet {
        let t = k as f64 * h;
        let phase = core::f64::consts::TAU * chirp.start_hz * (rate * t).exp_m1() / rate;
        let injection = if k < n { chirp.amplitude * phase.sin() } else { 0.0 };
        let (a, b) = system.step(injection);
        inputs.push(a);
        outputs.push(b);
    }
    let mut points: Vec<_> =
        chirp.analysis_hz.iter().map(|&f| chirp_point(&inputs, &outputs, f, h)).collect();
    points.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(FrequencyResponse { amplitude: chirp.amplitude, points })
}

fn chirp_point(inputs: &[f64], outputs: &[f64], f: f64, h: f64) -> ResponsePoint {
    let w = core::f64::consts::TAU * f;
    let transform = |range: core::ops::Range<usize>, windowed: bool| {
        let length = range.len() as f64;
        let (mut a, mut b) = (Complex::default(), Complex::default());
        for (i, k) in range.enumerate() {
            let window = if windowed {
                0.5 - 0.5 * (core::f64::consts::TAU * i as f64 / length).cos()
            } else {
                1.0
            };
            let rotation = Complex::from_polar(window, -w * k as f64 * h);
            a += rotation * inputs[k];
            b += rotation * outputs[k];
        }
        (a, b)
    };
    let (a, b) = transform(0..inputs.len(), false);
    let mut correlation = Correlation::default();
    let length = 2 * inputs.len() / (CHIRP_WINDOWS + 1);
    for i in 0..CHIRP_WINDOWS {
        let start = i * length / 2;
        let (a, b) = transform(start..(start + length).min(inputs.len()), true);
        correlation.add_segment(a, b);
    }
    ResponsePoint {
        frequency_hz: f,
        response: b / a,
        coherence: correlation.coherence(),
        distortion: None,
    }
}

/// The exact sampled response from the current (held over each period) to the position of the
/// frictionless actuator `config` at `w` (rad/s): the zero-order-hold discretisation of
/// `K_t / (m s² + b s)`, m/A.
#[must_use]
pub fn sampled_axis(config: &ActuatorConfig<f64>, w: f64) -> Complex<f64> {
    let h = config.period.seconds();
    let gain = config.force_constant / config.mass;
    let beta = config.damping / config.mass;
    let z = Complex::from_polar(1.0, w * h);
    let one = Complex::new(1.0, 0.0);
    if beta * h < 1e-9 {
        // K_t / (m s²): h² (z + 1) / (2 (z - 1)²) times K_t / m.
        (z + one) / ((z - one) * (z - one)) * (gain * h * h / 2.0)
    } else {
        // (1 - 1/z) Z{G / (s² (s + β))} for the damped mass.
        let pole = (-beta * h).exp();
        (one * (h / beta) / (z - one) - one / (beta * beta)
            + (z - one) / ((z - pole) * (beta * beta)))
            * gain
    }
}
