//! The identification's settings, validated once.

use stiction_core::validate::{finite_rate, positive, unit_interval};
use stiction_core::{ConfigError, ErrorKind};

use super::IdentifyError;
use super::differentiate::SavitzkyGolay;
use super::log::check_period;

/// How the logged current relates to the sample times.
///
/// ```
/// use stiction_identification::{CurrentTiming, IdentifyConfig};
///
/// // A controller's log holds each current over its period: the default.
/// assert_eq!(IdentifyConfig::new(0.8).current_timing, CurrentTiming::Held);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurrentTiming {
    /// `current[k]` was commanded at `time[k]` and held until `time[k + 1]`: what a
    /// sampled-data controller logs (measure, compute, apply). The force acting about sample
    /// `k` is then the mean `(i_(k-1) + i_k) / 2`, which makes the central second difference of
    /// the positions exact for a held force.
    Held,
    /// `current[k]` is an instantaneous measurement at `time[k]` (a current sensor).
    Sampled,
}

/// The time the default window spans, s: 31 samples at 1 kHz (see [`IdentifyConfig`]).
pub const WINDOW_SPAN: f64 = 31e-3;

/// Settings of an identification. Build with [`IdentifyConfig::new`] and change fields as
/// needed; [`identify`](super::identify) validates them.
///
/// The defaults are chosen for logs at 1 kHz with a position resolution of about 5 um:
///
/// - `window = 31`, `order = 3`: 31 ms. With 5 um steps (1.44 um rms as white noise) the
///   acceleration noise is 0.0073 m/s^2 rms (0.3 mN on 0.044 kg; the gain is 5030 s^-2 for
///   unit noise) and the velocity noise 0.035 mm/s (the kernel applied to central
///   differences). The force passes the same kernel, which keeps the dynamics' linear terms
///   exact however fast the motion (see [`SavitzkyGolay::curvature_kernel`]), so a longer
///   window costs the samples lost around each stop and reversal, and blurs the Stribeck
///   curve; a shorter one passes more noise (the acceleration noise grows as `window^-2.5`).
/// - `rest_speed = 0.5 mm/s`: far above that velocity noise, and above the transient of one
///   5 um step through the window (5 um / 31 ms = 0.16 mm/s).
/// - `sliding_speed = 5 mm/s`: five Stribeck velocities of a typical 1 mm/s, where
///   `exp(-(v / v_s)^2)` is below 1e-10: the linear fit sees Coulomb and viscous friction only.
/// - `bristle_damping_ratio = 0.5`: that of the published LuGre example (0.4996).
///
/// ```
/// use stiction_identification::{IdentifyConfig, IdentifyError, Log, identify};
///
/// // At 2 kHz the default 31 ms window is 63 samples.
/// assert_eq!(IdentifyConfig::for_period(0.8, 5e-4).window, 63);
/// // A sliding speed below the rest speed is refused when the identification starts.
/// let config = IdentifyConfig { sliding_speed: 1e-4, ..IdentifyConfig::new(0.8) };
/// let time: Vec<f64> = (0..100).map(|k| f64::from(k) * 1e-3).collect();
/// let zeros = vec![0.0; 100];
/// let log = Log { time: &time, position: &zeros, current: &zeros, velocity: None };
/// let Err(IdentifyError::Config(err)) = identify(&log, &config) else { panic!() };
/// assert_eq!(err.parameter, "sliding_speed");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdentifyConfig {
    /// Force constant `K_t` (N/A), `> 0` with a finite reciprocal: the force is `K_t i` (the
    /// forces of a log must also stay small enough for the fit to sum their squares).
    pub force_constant: f64,
    /// Savitzky-Golay window (samples), odd, `>= 3`.
    pub window: usize,
    /// Savitzky-Golay polynomial order, `2 <= order < window`.
    pub order: usize,
    /// Speed (m/s, `> 0`) below which the axis counts as at rest; a sample slides when every
    /// speed in its window exceeds it with one sign.
    pub rest_speed: f64,
    /// Speed (m/s, `> rest_speed`) above which a sliding sample enters the linear fit (outside
    /// the Stribeck region).
    pub sliding_speed: f64,
    /// Damping ratio `zeta` (in `[0, 1]`) of the bristle-mass oscillation from which LuGre's
    /// `sigma_1` is set (see [`Report::damping`](super::Report::damping)).
    pub bristle_damping_ratio: f64,
    /// How the current is timed (see [`CurrentTiming`]).
    pub current_timing: CurrentTiming,
}

impl IdentifyConfig {
    /// The defaults (see the type's docs) for force constant `force_constant` (N/A).
    #[must_use]
    pub fn new(force_constant: f64) -> Self {
        Self {
            force_constant,
            window: 31,
            order: 3,
            rest_speed: 5e-4,
            sliding_speed: 5e-3,
            bristle_damping_ratio: 0.5,
            current_timing: CurrentTiming::Held,
        }
    }

    /// The defaults for a log sampled every `period` (s): those of [`new`](Self::new) with the
    /// window spanning the same [`WINDOW_SPAN`] (31 ms) at this sample rate (the odd number of
    /// samples nearest to it, at least `order + 2`), so that the velocity and acceleration
    /// estimates pass the same band of the signal, and average the noise over more samples at
    /// a faster rate. A `period` that [`identify`](super::identify) rejects in a log (not
    /// positive, not finite, or so short that its rate or the rate's square overflows) keeps
    /// the default window, so that the log's check names the period, not the window.
    #[must_use]
    pub fn for_period(force_constant: f64, period: f64) -> Self {
        let config = Self::new(force_constant);
        if check_period(period).is_err() {
            return config;
        }
        let samples = WINDOW_SPAN / period;
        // Nearest odd count: 2 round((n - 1) / 2) + 1, capped far beyond any useful window.
        let half = ((samples - 1.0) / 2.0).round().clamp(0.0, 1e6) as usize;
        let window = (2 * half + 1).max((config.order + 2) | 1);
        Self { window, ..config }
    }

    /// Checks every field, the window against the `samples` of the log, and builds the
    /// differentiator.
    pub(super) fn validate(&self, samples: usize) -> Result<SavitzkyGolay, IdentifyError> {
        // As a constant the actuator divides by: a subnormal's reciprocal overflows.
        finite_rate("force_constant", positive("force_constant", self.force_constant)?)?;
        let rest = positive("rest_speed", self.rest_speed)?;
        let sliding = positive("sliding_speed", self.sliding_speed)?;
        if sliding <= rest {
            let kind = ErrorKind::BelowOther { other: "rest_speed" };
            return Err(ConfigError::new("sliding_speed", kind).into());
        }
        unit_interval("bristle_damping_ratio", self.bristle_damping_ratio)?;
        // The filter's matrix has a row per sample of the window, so a window is bounded by the
        // log it smooths (one of `usize::MAX` overflowed the matrix's size, one of 2^40 + 1 asked
        // for 35 TB); a log shorter than the few windows the fit needs is `TooFewSamples`.
        if self.window > samples {
            let kind = ErrorKind::TooLarge { maximum: samples as f64 };
            return Err(ConfigError::new("window", kind).into());
        }
        SavitzkyGolay::new(self.window, self.order)
    }
}
