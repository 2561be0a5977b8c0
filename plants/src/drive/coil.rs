//! A voltage-driven coil under a PI current loop: `L di/dt = V - R i - K_e v`, the voltage
//! set by a discrete PI controller at its own rate and limited by the supply.

use crate::{ConfigError, Real};
use stiction_core::validate::{self, finite_rate, non_negative, positive, quotient};

/// Parameters of a voltage-driven coil and its current loop.
///
/// The loop samples the coil current at `loop_rate` and holds its voltage until the next
/// sample (zero-order hold, no computation delay). Its PI gains are designed on the exact
/// discrete coil: the integral's zero cancels the coil's electrical pole, which leaves a
/// first-order closed loop whose pole is `exp(-2 pi bandwidth / loop_rate)`, so that at the
/// samples a current step is followed exactly as `1 - exp(-2 pi bandwidth t)` while the
/// voltage stays within `+-supply` (the integral is clamped there: anti-windup). The back-EMF
/// is a disturbance the integral rejects; there is no feed-forward of it.
///
/// In files: `resistance_ohm`, `inductance_h`, `back_emf_v_s_per_m`, `supply_v`,
/// `bandwidth_hz`, `loop_rate_hz`.
///
/// ```
/// use stiction_plants::CoilConfig;
///
/// let coil = CoilConfig::<f64>::real();
/// assert_eq!((coil.supply, coil.bandwidth, coil.loop_rate), (24.0, 1500.0, 20e3));
/// // The electrical time constant L / R: 0.29 ms.
/// assert!((coil.inductance / coil.resistance - 2.857e-4).abs() < 1e-7);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoilConfig<T> {
    /// Winding resistance `R` (ohm), `> 0`.
    pub resistance: T,
    /// Winding inductance `L` (H), `> 0`.
    pub inductance: T,
    /// Back-EMF constant `K_e` (V s/m), `>= 0`; in SI units it equals the force constant.
    pub back_emf: T,
    /// Supply voltage (V), `> 0`: the loop's voltage is limited to `+-supply`.
    pub supply: T,
    /// The current loop's closed-loop bandwidth (Hz), `> 0` and at most half the loop rate.
    pub bandwidth: T,
    /// The current loop's sample rate (Hz), `> 0`; rounded to a whole number of samples per
    /// control period when the drive is built.
    pub loop_rate: T,
}

impl<T: Real> CoilConfig<T> {
    /// The issue's drive, with winding values typical of small voice-coil actuators of the
    /// paper's force constant (0.8 N/A): 3.5 ohm and 1 mH (data sheets of such coils give a few
    /// ohms and around a millihenry, electrical time constants of 0.2 to 0.5 ms), the back-EMF
    /// constant equal to the force constant (0.8 V s/m, as SI units make it), a 24 V supply (3 A
    /// need 10.5 V), a 1.5 kHz current loop sampled at 20 kHz.
    #[must_use]
    pub fn real() -> Self {
        Self {
            resistance: stiction_core::lit(3.5),
            inductance: stiction_core::lit(1e-3),
            back_emf: stiction_core::lit(0.8),
            supply: stiction_core::lit(24.0),
            bandwidth: stiction_core::lit(1500.0),
            loop_rate: stiction_core::lit(20e3),
        }
    }

    /// Checks each parameter on its own (the checks against the control period are made by
    /// [`Coil::new`]).
    pub(crate) fn validate(self) -> Result<Self, ConfigError> {
        finite_rate("resistance", self.resistance)?;
        finite_rate("inductance", self.inductance)?;
        non_negative("back_emf", self.back_emf)?;
        quotient(("supply", positive("supply", self.supply)?), ("resistance", self.resistance))?;
        positive("bandwidth", self.bandwidth)?;
        finite_rate("loop_rate", self.loop_rate)?;
        Ok(self)
    }
}

/// A coil and its current loop, built for a loop sample and an integration sub-step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Coil<T> {
    /// The proportional gain (V/A).
    gain: T,
    /// The integral's increment per sample and ampere of error (V/A).
    increment: T,
    supply: T,
    back_emf: T,
    conductance: T,
    /// `exp(-R h / L)` over one sub-step `h`.
    decay: T,
    /// The mean of `exp(-R t / L)` over one sub-step: `(1 - decay) / (R h / L)`.
    mean: T,
    current: T,
    integral: T,
    voltage: T,
}

impl<T: Real> Coil<T> {
    /// The coil of a (validated) `config`, sampled every `sample` (s) and integrated in
    /// sub-steps of `substep` (s).
    ///
    /// # Errors
    /// [`ErrorKind::TooLarge`](crate::ErrorKind::TooLarge) naming `bandwidth` above half the
    /// loop rate, or [`ErrorKind::Overflow`](crate::ErrorKind::Overflow) naming `inductance`
    /// when the coil is so slow against a sample that its gains are out of range.
    pub(crate) fn new(config: CoilConfig<T>, sample: T, substep: T) -> Result<Self, ConfigError> {
        let half_rate = sample.recip() * stiction_core::lit(0.5);
        validate::at_most("bandwidth", config.bandwidth, half_rate)?;
        let rate = config.resistance / config.inductance;
        // `1 - exp(-x)` without cancellation for small `x`.
        let rise = |x: T| -(-x).exp_m1();
        let (coil, pole) = (rise(rate * sample), rise(T::two_pi() * config.bandwidth * sample));
        let gain = config.resistance * pole / coil;
        let x = rate * substep;
        let mean = rise(x) / x;
        validate::derived("inductance", config.inductance, gain + mean)?;
        Ok(Self {
            gain,
            increment: config.resistance * pole,
            supply: config.supply,
            back_emf: config.back_emf,
            conductance: config.resistance.recip(),
            decay: (-x).exp(),
            mean,
            current: T::zero(),
            integral: T::zero(),
            voltage: T::zero(),
        })
    }

    /// One sample of the loop: the voltage for the current `reference` (A), held until the next.
    #[inline]
    pub(crate) fn sample(&mut self, reference: T) {
        let error = reference - self.current;
        let supply = self.supply;
        self.voltage = (self.gain * error + self.integral).clamp(-supply, supply);
        self.integral = (self.integral + self.increment * error).clamp(-supply, supply);
    }

    /// Integrates one sub-step exactly with the voltage and the coil's `velocity` (m/s) held;
    /// returns the mean current over it (A).
    #[inline]
    pub(crate) fn advance(&mut self, velocity: T) -> T {
        let steady = (self.voltage - self.back_emf * velocity) * self.conductance;
        let offset = self.current - steady;
        self.current = steady + offset * self.decay;
        steady + offset * self.mean
    }

    /// The coil current (A) now.
    pub(crate) fn current(&self) -> T {
        self.current
    }

    /// The voltage (V) the loop applies.
    pub(crate) fn voltage(&self) -> T {
        self.voltage
    }

    /// De-energized: no current, voltage or integral.
    pub(crate) fn reset(&mut self) {
        (self.current, self.integral, self.voltage) = (T::zero(), T::zero(), T::zero());
    }
}
