//! The paper's experiment as named constants, each with its source.
//!
//! Section numbers refer to the reference paper; "reconstruction" marks values this project had
//! to choose because the paper does not give them.
//!
//! The voice coil itself (moving mass 0.044 kg, force constant 0.8 N/A, 1 ms control period) has
//! one owner, the plants crate's preset [`ActuatorConfig::paper`]: [`actuator`] returns it, and
//! every number of the axis is read from there.

use core::num::NonZeroUsize;

use stiction_plants::ActuatorConfig;

use stiction_simulation::Rates;

/// The paper's voice-coil axis (Section 6): the plants crate's preset [`ActuatorConfig::paper`].
#[must_use]
pub fn actuator() -> ActuatorConfig<f64> {
    ActuatorConfig::paper()
}

/// The paper's rates (Section 6): control at the actuator's 1 ms; trajectory, inverse and
/// forward kinematics at 8 ms on the host. (Forward kinematics every 1 ms changes the reported
/// errors by under 2 %.)
#[must_use]
pub fn rates() -> Rates {
    let ticks = CONTROL_TICKS_PER_HOST_PERIOD;
    Rates::new(actuator().period, ticks, ticks)
}

/// Position-sensor resolution, m (Section 5: "approximately ±5 µm").
pub const SENSOR_RESOLUTION: f64 = 5e-6;
/// Control periods per period of trajectory generation and kinematics on the VME host: 8 (8 ms
/// at the 1 ms control period of the DSP, Section 6).
pub const CONTROL_TICKS_PER_HOST_PERIOD: NonZeroUsize = NonZeroUsize::MIN.saturating_add(7);
/// Radius of the circle drawn by the top plate, m (Section 6, Figs. 7 and 8).
pub const CIRCLE_RADIUS: f64 = 1.5e-3;
/// Period of one revolution of the circle, s. Reconstruction: the paper does not state it; 1 s
/// makes each horizontal joint move as Fig. 2's 1 Hz sine, with joint speeds (≈ 9.4 mm/s peak)
/// in the micro-positioning range of a ±3 mm stroke.
pub const CIRCLE_PERIOD: f64 = 1.0;
/// Actuator stroke, m (reconstruction: ±3 mm).
pub const STROKE: f64 = 3e-3;
/// Coulomb friction levels of the Fig. 2 simulation, N.
pub const FIG2_COULOMB_LEVELS: [f64; 2] = [0.4, 1.2];
/// Frequency of the Fig. 2 sine command, Hz.
pub const FIG2_SINE_FREQUENCY: f64 = 1.0;
/// The PID gains as stated, `(K_P, K_I, K_D)`, units not given (Section 6); see
/// [`crate::tuning`] for why they are not used.
pub const STATED_GAINS: (f64, f64, f64) = (7.0, 0.5, 4.0);

/// Reported results of the circle experiment (Section 6), m.
pub mod reported {
    /// Maximum radial error under the PID (Fig. 7), m.
    pub const PID_MAX_RADIAL_ERROR: f64 = 0.223e-3;
    /// RMS radial error under the PID (Fig. 7), m.
    pub const PID_RMS_RADIAL_ERROR: f64 = 0.0646e-3;
    /// Maximum radial error under the reversed-integral PID (Fig. 8), m.
    pub const REVERSED_MAX_RADIAL_ERROR: f64 = 0.0780e-3;
    /// RMS radial error under the reversed-integral PID (Fig. 8), m.
    pub const REVERSED_RMS_RADIAL_ERROR: f64 = 0.0255e-3;
    /// The improvement in maximum radial error, PID / reversed (≈ 2.86).
    pub const MAX_RATIO: f64 = PID_MAX_RADIAL_ERROR / REVERSED_MAX_RADIAL_ERROR;
    /// The improvement in RMS radial error, PID / reversed (≈ 2.53).
    pub const RMS_RATIO: f64 = PID_RMS_RADIAL_ERROR / REVERSED_RMS_RADIAL_ERROR;
    /// Spacing of the PID's error peaks around the circle, degrees.
    pub const PEAK_SPACING_DEG: f64 = 60.0;
}
