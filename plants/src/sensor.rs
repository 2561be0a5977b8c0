//! Sensors: a quantized, noisy, optionally delayed position sensor, and velocity estimates from
//! sampled positions.

use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64;
use rand_pcg::rand_core::SeedableRng;

use crate::ConfigError;
use crate::Real;
use stiction_core::Period;
use stiction_core::lit;
use stiction_core::validate::{non_negative, positive};

/// Parameters of a [`PositionSensor`].
///
/// In files: `resolution_m`, `noise_std_m`, `delayed`, `seed`.
///
/// ```
/// use stiction_plants::PositionSensorConfig;
///
/// assert_eq!(PositionSensorConfig::<f64>::paper().resolution, 5e-6);
/// let config = PositionSensorConfig { noise_std: -1e-6, ..PositionSensorConfig::<f64>::ideal() };
/// assert_eq!(config.build().unwrap_err().parameter, "noise_std");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PositionSensorConfig<T> {
    /// Quantization step (m), `>= 0`; zero for none. Readings are rounded to the nearest
    /// multiple.
    pub resolution: T,
    /// Standard deviation (m), `>= 0`, of Gaussian noise added before quantization.
    pub noise_std: T,
    /// Report the previous sample's reading (a one-sample transport delay).
    pub delayed: bool,
    /// Seed of the noise generator: equal seeds give equal noise sequences.
    pub seed: u64,
}

impl<T: Real> PositionSensorConfig<T> {
    /// An ideal sensor: no quantization, no noise, no delay.
    #[must_use]
    pub fn ideal() -> Self {
        Self { resolution: T::zero(), noise_std: T::zero(), delayed: false, seed: 0 }
    }

    /// The paper's optical (laser and PSD) sensor: 5 um resolution, no noise and no delay (the
    /// paper states neither; set them as needed).
    #[must_use]
    pub fn paper() -> Self {
        Self { resolution: lit(5e-6), ..Self::ideal() }
    }

    /// Validates the parameters.
    ///
    /// # Errors
    /// A [`ConfigError`] naming `resolution` or `noise_std` when negative or not finite.
    pub fn build(self) -> Result<PositionSensor<T>, ConfigError> {
        non_negative("resolution", self.resolution)?;
        non_negative("noise_std", self.noise_std)?;
        Ok(PositionSensor {
            config: self,
            rng: Pcg64::seed_from_u64(self.seed),
            held: None,
            last: T::zero(),
        })
    }
}

/// A position sensor: `quantize(x + noise)`, optionally one sample late.
///
/// ```
/// use stiction_plants::PositionSensorConfig;
///
/// // The paper's sensor rounds to the nearest 5 um.
/// let mut sensor = PositionSensorConfig::paper().build()?;
/// assert_eq!(sensor.measure(12.4e-6), 2.0 * 5e-6);
/// assert_eq!(sensor.measure(-13.0e-6), -3.0 * 5e-6);
/// // Noise is seeded: equal seeds give equal readings, another seed others.
/// let ideal = PositionSensorConfig::ideal();
/// let noisy = |seed| PositionSensorConfig { noise_std: 1e-6, seed, ..ideal };
/// let (mut a, mut b, mut c) = (noisy(7).build()?, noisy(7).build()?, noisy(8).build()?);
/// let readings = |s: &mut stiction_plants::PositionSensor<f64>| [s.measure(0.0), s.measure(0.0)];
/// let first = readings(&mut a);
/// assert_eq!(first, readings(&mut b));
/// assert_ne!(first, readings(&mut c));
/// // A reset restarts the sequence.
/// a.reset();
/// assert_eq!(readings(&mut a), first);
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Debug)]
pub struct PositionSensor<T> {
    config: PositionSensorConfig<T>,
    rng: Pcg64,
    held: Option<T>,
    last: T,
}

impl<T: Real> PositionSensor<T> {
    /// Samples the true `position` (m) and returns the reading (m), always finite.
    ///
    /// With the delay, the first call returns its own sample (there is no earlier one). A
    /// non-finite position is not sampled: the previous reading is returned again.
    #[inline]
    pub fn measure(&mut self, position: T) -> T {
        if !position.is_finite() {
            return self.last;
        }
        // An ideal sensor reads the (finite) position itself: no call, no noise generator.
        let ideal = self.config.noise_std == T::zero() && self.config.resolution == T::zero();
        let sample = if ideal { position } else { self.read(position) };
        self.last =
            if self.config.delayed { self.held.replace(sample).unwrap_or(sample) } else { sample };
        self.last
    }

    /// The last reading (m).
    #[must_use]
    pub fn last(&self) -> T {
        self.last
    }

    /// Restarts the noise sequence from the seed and empties the delay.
    pub fn reset(&mut self) {
        self.rng = Pcg64::seed_from_u64(self.config.seed);
        self.held = None;
        self.last = T::zero();
    }

    /// The noisy and quantized reading. Out of line: the noise generator's frame would
    /// otherwise be set up in every caller's control tick, ideal sensor or not.
    #[inline(never)]
    fn read(&mut self, position: T) -> T {
        let mut x = position;
        if self.config.noise_std > T::zero() {
            let n: f64 = StandardNormal.sample(&mut self.rng);
            x += self.config.noise_std * lit(n);
        }
        let q = self.config.resolution;
        let reading = if q > T::zero() {
            let steps = x / q;
            // With a resolution so fine that the step count overflows, the sample is its own
            // quantization.
            if steps.is_finite() { steps.round() * q } else { x }
        } else {
            x
        };
        // Noise of an extreme deviation can carry a finite position past the float range: the
        // reading saturates, as a sensor at full scale.
        saturate(reading)
    }
}

/// How [`VelocityEstimator`] turns positions into a velocity.
///
/// In files: `"difference"` or `{ first-order = { time_constant_s = ... } }`.
///
/// ```
/// use stiction_plants::{Period, VelocityEstimator, VelocityEstimatorConfig, VelocityFilter};
///
/// // A 10 ms low-pass at 1 kHz on a 1 mm/s ramp: after 100 ms the estimate has risen to
/// // 1 - exp(-10) of the ramp's speed; 1e-12 m/s allows for rounding.
/// let filter = VelocityFilter::FirstOrder { time_constant: 1e-2 };
/// let config = VelocityEstimatorConfig { filter };
/// let mut estimator = VelocityEstimator::new(config, Period::new(1e-3)?)?;
/// estimator.update(0.0);
/// for k in 1..=100 {
///     estimator.update(f64::from(k) * 1e-6);
/// }
/// let expected = 1e-3 * (1.0 - (-10.0f64).exp());
/// assert!((estimator.estimate() - expected).abs() < 1e-12);
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case", deny_unknown_fields))]
pub enum VelocityFilter<T> {
    /// The backward difference `(y_k - y_(k-1)) / T`.
    Difference,
    /// The backward difference through a first-order low-pass of `time_constant` (s, `> 0`),
    /// discretized exactly for a difference held over the period:
    /// `v_k = a v_(k-1) + (1 - a) (y_k - y_(k-1)) / T`, `a = exp(-T / tau)`.
    FirstOrder {
        /// Filter time constant `tau` (s).
        #[cfg_attr(feature = "serde", serde(rename = "time_constant_s"))]
        time_constant: T,
    },
}

/// Parameters of a [`VelocityEstimator`]: the filter. The sample period is not one of them: the
/// estimator is built for the period of the loop that samples it ([`VelocityEstimator::new`]).
///
/// In files: `filter`.
///
/// ```
/// use stiction_plants::{Period, VelocityEstimator, VelocityEstimatorConfig, VelocityFilter};
///
/// let filter = VelocityFilter::FirstOrder { time_constant: 0.0 };
/// let config = VelocityEstimatorConfig { filter };
/// let err = VelocityEstimator::new(config, Period::new(1e-3).unwrap()).unwrap_err();
/// assert_eq!(err.parameter, "time_constant");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VelocityEstimatorConfig<T> {
    /// The estimate.
    pub filter: VelocityFilter<T>,
}

impl<T: Real> VelocityEstimatorConfig<T> {
    /// Checks the parameters.
    ///
    /// # Errors
    /// A [`ConfigError`] naming `time_constant` when not finite and positive.
    pub fn validate(self) -> Result<Self, ConfigError> {
        if let VelocityFilter::FirstOrder { time_constant } = self.filter {
            positive("time_constant", time_constant)?;
        }
        Ok(self)
    }
}

/// A velocity estimate (m/s) from position samples (m) taken every period, the one it is built
/// for.
///
/// ```
/// use stiction_plants::{Period, VelocityEstimator, VelocityEstimatorConfig, VelocityFilter};
///
/// let config = VelocityEstimatorConfig { filter: VelocityFilter::Difference };
/// let mut estimator = VelocityEstimator::new(config, Period::new(1e-3_f64)?)?;
/// assert_eq!(estimator.update(0.0), 0.0); // no predecessor yet
/// // One 5 um quantization step in 1 ms: 5 mm/s. 1e-15 m/s: rounding of the division.
/// assert!((estimator.update(5e-6) - 5e-3).abs() < 1e-15);
/// // A NaN sample is skipped, the estimate kept.
/// assert!((estimator.update(f64::NAN) - 5e-3).abs() < 1e-15);
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VelocityEstimator<T> {
    period: T,
    /// The low-pass pole `a` (zero for the plain difference).
    smoothing: T,
    previous: Option<T>,
    estimate: T,
}

impl<T: Real> VelocityEstimator<T> {
    /// The estimator of a checked configuration for samples every `period`; the low-pass pole
    /// `a = exp(-T / tau)` is computed here, once.
    ///
    /// # Errors
    /// A [`ConfigError`] naming `time_constant` when not finite and positive.
    pub fn new(config: VelocityEstimatorConfig<T>, period: Period<T>) -> Result<Self, ConfigError> {
        let period = period.seconds();
        let smoothing = match config.validate()?.filter {
            VelocityFilter::Difference => T::zero(),
            VelocityFilter::FirstOrder { time_constant } => (-period / time_constant).exp(),
        };
        Ok(Self { period, smoothing, previous: None, estimate: T::zero() })
    }

    /// Takes the next position sample (m) and returns the velocity estimate (m/s).
    ///
    /// The first sample has no predecessor and gives zero. A non-finite sample is skipped: the
    /// previous estimate is returned and the next difference spans the gap from the last finite
    /// sample as if it were one period.
    ///
    /// Finite samples always give a finite estimate: a difference too large for `T` (say
    /// `1e306` m in 1 ms) saturates at the largest finite value, and so does the estimate. Why
    /// saturate rather than reset: the estimate keeps the direction and the size the type can
    /// hold, and, being finite, the filter recovers as soon as the samples are ordinary again
    /// (at once for the difference, with the pole `a` for the low-pass); an infinite estimate
    /// would instead turn into NaN at the next `a * inf - ...` and stay there.
    #[inline]
    pub fn update(&mut self, position: T) -> T {
        if !position.is_finite() {
            return self.estimate;
        }
        if let Some(previous) = self.previous.replace(position) {
            let difference = saturate((position - previous) / self.period);
            self.estimate =
                saturate(self.smoothing * self.estimate + (T::one() - self.smoothing) * difference);
        }
        self.estimate
    }

    /// The last estimate (m/s).
    #[must_use]
    pub fn estimate(&self) -> T {
        self.estimate
    }

    /// Forgets the history.
    pub fn reset(&mut self) {
        self.previous = None;
        self.estimate = T::zero();
    }
}

/// `x` clamped to the finite range of `T` (`x` is never NaN here: finite samples only; the
/// maximum exists for both `f32` and `f64`). Two comparisons rather than `clamp`, whose NaN
/// handling doubles the instructions of the velocity estimate's two calls; for a NaN they
/// would return it as `clamp` does.
#[inline]
fn saturate<T: Real>(x: T) -> T {
    let most = T::max_value().unwrap_or_else(T::zero);
    if x > most {
        most
    } else if x < -most {
        -most
    } else {
        x
    }
}
