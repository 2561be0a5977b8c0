//! Dither ([`Dither`]).

use crate::{
    ConfigError, Measurement, Period, Real, Reference,
    compensation::Sampled,
    validate::{derived, finite, non_negative, positive},
};

/// Configuration of [`Dither`], checked once by [`Dither::new`] (which also takes the period
/// the dither is sampled at).
///
/// In files: `amplitude_a`, `frequency_hz`, `phase_rad`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DitherConfig<T> {
    /// Amplitude `A`, U, `>= 0`.
    pub amplitude: T,
    /// Frequency `f`, Hz, `> 0`.
    pub frequency: T,
    /// Phase at the first sample (and after a reset), rad, finite.
    pub phase: T,
}

impl<T: Real> DitherConfig<T> {
    /// A dither of amplitude `A` (U) and frequency `f` (Hz), starting at phase zero.
    #[must_use]
    pub fn new(amplitude: T, frequency: T) -> Self {
        Self { amplitude, frequency, phase: T::zero() }
    }

    /// Checks every parameter; the error names the first one that is wrong.
    pub fn validate(self) -> Result<Self, ConfigError> {
        non_negative("amplitude", self.amplitude)?;
        positive("frequency", self.frequency)?;
        // The phase advances by `2π f h`: the angular frequency must be finite.
        derived("frequency", self.frequency, T::two_pi() * self.frequency)?;
        finite("phase", self.phase)?;
        Ok(self)
    }
}

/// Dither: a high-frequency sinusoid added to the command.
///
/// A dither well above the loop's bandwidth keeps the contact moving back and forth by a few
/// micrometres, so the axis spends little time stuck: averaged over a dither period the
/// discontinuous friction force becomes a continuous function of the mean velocity, and a
/// command below the breakaway force, which alone would leave the axis stuck, moves it on
/// average. The price is the dither's own ripple in the position and a wider current
/// consumption; amplitude and frequency are a compromise between the two.
///
/// Per sample `k` with period `h`: `u_k = A sin(θ_k)`, `θ_{k+1} = θ_k + 2π f h` (kept in
/// `[0, 2π)`). The frequency must stay below the sampling's Nyquist limit `1 / (2h)` to mean what
/// it says; `f = 1 / (4h)` (250 Hz at 1 kHz) gives the samples `A (sin φ, cos φ, -sin φ, -cos φ)`.
/// At or above the sampling rate (`f h >= 1`) the samples alias, as a sampled sine's do: the
/// phase advances by the fractional part of `f h` turns, taken from the exact product (`2π f h`
/// has lost it, or overflowed), so that a whole number of turns per sample (1e300 Hz at 1 kHz, or
/// a period so long that `f h` overflows) repeats the phase, which the next ordinary sample
/// continues from.
///
/// ```
/// use stiction_controllers::*;
/// // 0.5 A at 250 Hz, sampled at 1 kHz: 0, 0.5, 0, -0.5, 0, ...
/// let mut dither = Dither::new(DitherConfig::new(0.5, 250.0), Period::new(1e-3)?)?;
/// let (r, m) = (Reference::setpoint(0.0), Measurement::default());
/// let samples: Vec<f64> = (0..4).map(|_| dither.compensate(&r, &m, 0.0)).collect();
/// assert!((samples[1] - 0.5).abs() < 1e-12 && (samples[3] + 0.5).abs() < 1e-12);
/// assert!(samples[0].abs() < 1e-12 && samples[2].abs() < 1e-12);
/// # Ok::<(), ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dither<T> {
    config: DitherConfig<T>,
    /// The initial phase reduced to `[0, 2π)`, rad.
    initial_phase: T,
    /// The phase of the next sample, rad, in `[0, 2π)`.
    phase: T,
    /// The phase advance per period, `2π f h`, rad (may be a turn or more, or infinite).
    advance: T,
    /// The advance reduced to `[0, 2π]` ([`aliased`]), for an `advance` of a turn or more.
    aliased_advance: T,
    last: T,
}

impl<T: Real> Dither<T> {
    /// The dither for a checked configuration, sampled every `period`.
    pub fn new(config: DitherConfig<T>, period: Period<T>) -> Result<Self, ConfigError> {
        let config = config.validate()?;
        let initial_phase = wrap(config.phase);
        let h = period.seconds();
        Ok(Self {
            config,
            initial_phase,
            phase: initial_phase,
            advance: T::two_pi() * config.frequency * h,
            aliased_advance: aliased(config.frequency, h),
            last: T::zero(),
        })
    }

    /// The configuration in use.
    #[must_use]
    pub fn config(&self) -> &DitherConfig<T> {
        &self.config
    }
}

/// `phase` reduced to `[0, 2π)`.
#[inline]
fn wrap<T: Real>(phase: T) -> T {
    let turn = T::two_pi();
    let wrapped = phase - (phase / turn).floor() * turn;
    // Rounding can land exactly on 2π for a phase just below a multiple of it.
    if wrapped >= turn || wrapped < T::zero() { T::zero() } else { wrapped }
}

/// The phase advance of a sample of `period` at `frequency` whose `2π f h` is a turn or more (or
/// overflowed), reduced to `[0, 2π]`: `2π` times the fractional part of `f h`, which the
/// product's rounding error holds once `f h` is too large to have one of its own. Computed once,
/// when the dither is built; only a frequency at or above the sampling rate uses it.
fn aliased<T: Real>(frequency: T, period: T) -> T {
    let turns = frequency * period;
    if !turns.is_finite() {
        // Beyond the largest float the exact product of two floats is a whole number.
        return T::zero();
    }
    // `f h = turns + error` exactly (the fused multiply-add rounds once, and the error of a
    // product is representable).
    let error = frequency.mul_add(period, -turns);
    let fraction = (turns - turns.floor()) + error;
    T::two_pi() * (fraction - fraction.floor())
}

impl<T: Real> Sampled for Dither<T> {
    type Scalar = T;

    fn sample(
        &mut self,
        _reference: &Reference<T>,
        _measurement: &Measurement<T>,
        _applied: T,
    ) -> T {
        let command = self.config.amplitude * self.phase.sin();
        let next = self.phase + self.advance;
        // Below Nyquist the step is under a turn: one comparison keeps the phase in range.
        self.phase = if next < T::two_pi() {
            next
        } else if self.advance < T::two_pi() {
            wrap(next)
        } else {
            wrap(self.phase + self.aliased_advance)
        };
        self.last = command;
        command
    }

    fn last(&self) -> T {
        self.last
    }

    fn clear(&mut self) {
        self.phase = self.initial_phase;
        self.last = T::zero();
    }
}
