//! A compliant transmission: the motor's mass and the load's mass joined by a spring and a
//! damper.

use crate::state::State;
use crate::{ConfigError, ErrorKind, Real};
use stiction_core::lit;
use stiction_core::validate::{derived_from, finite_rate, positive, unit_interval};

/// Which mass the position sensor reads.
///
/// In files: `"motor"` or `"load"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum SensorSide {
    /// The motor (collocated with the force).
    Motor,
    /// The load (non-collocated: the resonance lies between force and measurement).
    #[default]
    Load,
}

/// Parameters of a compliant transmission: the actuator's mass split into the motor's
/// `m_m = mass - load_mass`, which the coil drives, and the load's `m_L = load_mass`, which
/// carries the friction (the guided carriage), the actuator's viscous damping and its external
/// load; they are joined by a spring `k` and a damper `c`.
///
/// The two-mass system has a rigid-body mode, a resonance at
/// `f_r = sqrt(k (m_m + m_L) / (m_m m_L)) / 2 pi` (the relative motion of the masses) and, seen
/// from the motor, an anti-resonance at `f_a = sqrt(k / m_L) / 2 pi` (the load swinging on the
/// spring while the motor stands). The configuration gives the resonance and its damping ratio
/// `zeta = c / (2 sqrt(k mu))`, `mu = m_m m_L / (m_m + m_L)`, as measured on a machine, rather
/// than the spring and damper.
///
/// In files: `load_mass_kg`, `resonance_hz`, `damping_ratio`, `sensor` (`"motor"` or `"load"`).
///
/// ```
/// use stiction_plants::{SensorSide, TransmissionConfig};
///
/// let t = TransmissionConfig::<f64>::real();
/// assert_eq!((t.resonance, t.damping_ratio, t.sensor), (400.0, 0.02, SensorSide::Load));
/// // On the paper's 0.044 kg coil the anti-resonance lies at 400 Hz * sqrt(m_m / m): 226 Hz.
/// let anti = t.anti_resonance(0.044)?;
/// assert!((anti - 400.0 * (0.014_f64 / 0.044).sqrt()).abs() < 1e-9);
/// // The load cannot be the whole mass: the motor would have none.
/// let err = TransmissionConfig { load_mass: 0.044, ..t }.anti_resonance(0.044);
/// assert_eq!(err.unwrap_err().parameter, "load_mass");
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransmissionConfig<T> {
    /// The load's mass `m_L` (kg), `> 0` and less than the actuator's mass.
    pub load_mass: T,
    /// The resonance `f_r` (Hz), `> 0`.
    pub resonance: T,
    /// The resonance's damping ratio `zeta`, in `[0, 1]`.
    pub damping_ratio: T,
    /// Which mass the sensor reads.
    pub sensor: SensorSide,
}

impl<T: Real> TransmissionConfig<T> {
    /// The issue's drive: a 400 Hz resonance with 2 % damping (the range of bolted stages and
    /// flexible couplings), the load (0.030 kg of the paper's 0.044 kg: the carriage and what it
    /// carries, the coil moving 0.014 kg) on the sensor's side.
    #[must_use]
    pub fn real() -> Self {
        Self {
            load_mass: lit(0.03),
            resonance: lit(400.0),
            damping_ratio: lit(0.02),
            sensor: SensorSide::Load,
        }
    }

    /// Checks each parameter on its own (the load's mass against the actuator's is checked
    /// when the drive is built).
    pub(crate) fn validate(self) -> Result<Self, ConfigError> {
        finite_rate("load_mass", self.load_mass)?;
        positive("resonance", self.resonance)?;
        unit_interval("damping_ratio", self.damping_ratio)?;
        Ok(self)
    }

    /// The anti-resonance `f_a` (Hz) on an actuator of `mass` (kg).
    ///
    /// # Errors
    /// As the drive is built: a [`ConfigError`] naming the invalid parameter (`load_mass` at or
    /// above `mass`).
    pub fn anti_resonance(&self, mass: T) -> Result<T, ConfigError> {
        let spring = Transmission::new(*self, mass)?;
        Ok((spring.stiffness / self.load_mass).sqrt() / T::two_pi())
    }
}

/// A built transmission: the spring, the damper and the motor's state.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Transmission<T> {
    inverse_motor_mass: T,
    stiffness: T,
    damping: T,
    /// The load's mass (kg), for the integration of its friction.
    pub(crate) load_mass: T,
    pub(crate) sensor: SensorSide,
    /// The motor's velocity (m/s).
    velocity: T,
    /// The spring's deflection `x_m - x_L` (m): a state of its own rather than the difference of
    /// the two positions, which in `f32` at centimetres would round the micrometres of
    /// deflection (and the spring force) to a few parts in ten thousand every sub-step.
    deflection: T,
}

impl<T: Real> Transmission<T> {
    /// The transmission of `config` on an actuator of (valid) `mass` (kg).
    pub(crate) fn new(config: TransmissionConfig<T>, mass: T) -> Result<Self, ConfigError> {
        let config = config.validate()?;
        let load = config.load_mass;
        if load >= mass {
            // The motor keeps a part of the mass: the bound is open, no `TooLarge` maximum.
            return Err(ConfigError::new("load_mass", ErrorKind::OutOfRange));
        }
        let motor = finite_rate("load_mass", mass - load)?;
        let reduced = motor * load / mass;
        let omega = T::two_pi() * config.resonance;
        let inputs = [("resonance", omega), ("load_mass", reduced.recip())];
        let (_, stiffness) = derived_from(inputs, reduced * omega * omega)?;
        let two = lit::<T>(2.0);
        let damping = two * config.damping_ratio * (stiffness * reduced).sqrt();
        Ok(Self {
            inverse_motor_mass: motor.recip(),
            stiffness,
            damping,
            load_mass: load,
            sensor: config.sensor,
            velocity: T::zero(),
            deflection: T::zero(),
        })
    }

    /// The motor's state, with the load at `load`.
    pub(crate) fn motor(&self, load: State<T>) -> State<T> {
        State { position: load.position + self.deflection, velocity: self.velocity }
    }

    /// The force (N) the transmission puts on the load over a sub-step of `h` (s) from `load`:
    /// the spring at the deflection of the sub-step's midpoint, predicted with the velocities,
    /// and the damper at the velocities. The midpoint makes the undamped scheme area-preserving
    /// (its step matrix has determinant 1, stable for `omega h < 2`): it adds no energy.
    #[inline]
    pub(crate) fn force(&self, load: State<T>, h: T) -> T {
        let dv = self.velocity - load.velocity;
        let dx = self.deflection + h * lit(0.5) * dv;
        self.stiffness * dx + self.damping * dv
    }

    /// Accelerates the motor over `h` (s) under the net force `force` (N); returns its
    /// velocity before.
    #[inline]
    pub(crate) fn accelerate(&mut self, force: T, h: T) -> T {
        let before = self.velocity;
        self.velocity = before + h * force * self.inverse_motor_mass;
        before
    }

    /// Advances the deflection over `h` (s) by the trapezoid of the relative velocity, from the
    /// motor's velocity `motor` and the load's `load` before the sub-step and the load's `after`.
    #[inline]
    pub(crate) fn deflect(&mut self, motor: T, load: T, after: T, h: T) {
        self.deflection += h * ((motor - load) + (self.velocity - after)) * lit(0.5);
    }

    /// The spring relaxed, the motor moving with the load at `velocity` (m/s).
    pub(crate) fn relax(&mut self, velocity: T) {
        (self.velocity, self.deflection) = (velocity, T::zero());
    }

    /// The resonance's angular frequency (rad/s) on the two masses.
    pub(crate) fn omega(&self) -> T {
        let inverse_load = self.load_mass.recip();
        (self.stiffness * (self.inverse_motor_mass + inverse_load)).sqrt()
    }
}
