//! The drive train of one axis as it is on a machine: a voltage-driven coil under its current
//! loop, a compliant transmission and cogging, each optional, around the friction and the
//! integration of [`Actuator`].

mod cogging;
mod coil;
mod transmission;

pub use cogging::CoggingConfig;
pub use coil::CoilConfig;
pub use transmission::{SensorSide, TransmissionConfig};

use crate::actuator::substep_fits;
use crate::friction::FrictionModel;
use crate::integrate::{self, Steps};
use crate::state::State;
use crate::{Actuator, ActuatorConfig, ConfigError, ErrorKind, Real};
use cogging::Cogging;
use coil::Coil;
use stiction_core::lit;
use stiction_core::validate::too_small;
use transmission::Transmission;

/// The elements of a drive train, each optional: without any it is the ideal drive of
/// [`Actuator`] (an ideal current source into a rigid mass).
///
/// A configuration carries no period: [`Drive::new`] builds it for the actuator's.
///
/// In files: the tables `coil`, `transmission` and `cogging`, each left out for none.
///
/// ```
/// use stiction_plants::{CoilConfig, DriveConfig};
///
/// assert!(DriveConfig::<f64>::paper().is_ideal());
/// let real = DriveConfig::<f64>::real();
/// assert_eq!(real.coil, Some(CoilConfig::real()));
/// // Only the current loop of the real drive:
/// let coil_only = DriveConfig { coil: real.coil, ..DriveConfig::paper() };
/// assert!(!coil_only.is_ideal());
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DriveConfig<T> {
    /// A voltage-driven coil under a current loop; `None`: an ideal current source.
    pub coil: Option<CoilConfig<T>>,
    /// A compliant transmission; `None`: a rigid mass.
    pub transmission: Option<TransmissionConfig<T>>,
    /// Cogging; `None`: none.
    pub cogging: Option<CoggingConfig<T>>,
}

impl<T: Real> DriveConfig<T> {
    /// The paper's drive: ideal, no element. A [`Drive`] of it steps exactly as the
    /// [`Actuator`] does, bit for bit.
    #[must_use]
    pub fn paper() -> Self {
        Self { coil: None, transmission: None, cogging: None }
    }

    /// The `real drive`: [`CoilConfig::real`] (a 1.5 kHz current loop at 24 V),
    /// [`TransmissionConfig::real`] (a 400 Hz resonance with 2 % damping, the load on the
    /// sensor's side) and [`CoggingConfig::real`] (5 % cogging at a 2 mm pitch).
    #[must_use]
    pub fn real() -> Self {
        Self {
            coil: Some(CoilConfig::real()),
            transmission: Some(TransmissionConfig::real()),
            cogging: Some(CoggingConfig::real()),
        }
    }

    /// Whether it has no element: the ideal drive.
    #[must_use]
    pub fn is_ideal(&self) -> bool {
        self.coil.is_none() && self.transmission.is_none() && self.cogging.is_none()
    }

    /// Checks each element on its own (what depends on the actuator and its period is checked
    /// by [`Drive::new`]).
    pub(crate) fn validate(self) -> Result<Self, ConfigError> {
        self.coil.map(CoilConfig::validate).transpose()?;
        self.transmission.map(TransmissionConfig::validate).transpose()?;
        self.cogging.map(CoggingConfig::validate).transpose()?;
        Ok(self)
    }
}

/// The largest `omega h` of the transmission's resonance over a sub-step: 0.25 keeps the
/// midpoint scheme's frequency within 0.3 % (its error is about `(omega h)^2 / 24`) and its
/// explicit damper stable (`2 zeta omega h <= 0.5`).
const MAX_OMEGA_H: f64 = 0.25;

/// One axis's drive train with friction, stepped one control period at a time with the coil
/// current command of the position controller.
///
/// With [`DriveConfig::paper`] it is an [`Actuator`] and steps as one. Otherwise each period
/// is divided into the current loop's samples (one without a coil), each sample into equal
/// sub-steps (as many as the actuator's `substeps` ask for, and enough for the resonance:
/// `omega h <= 0.25`). Over each sub-step the coil's voltage is held and its current integrated
/// exactly, the cogging and the transmission's force are held, the motor advances by them, and
/// the mass with the friction (the load, or the only mass) is integrated by the actuator's
/// scheme, exact stick-slip included. The actuator's current limit bounds the command; a
/// non-finite command is a fault run as zero, as in [`Actuator::step`].
///
/// ```
/// use stiction_plants::{ActuatorConfig, CoulombConfig, Drive, DriveConfig};
///
/// let friction = CoulombConfig::<f64>::new(0.1).build()?;
/// let mut drive = Drive::new(ActuatorConfig::paper(), DriveConfig::real(), friction)?;
/// for _ in 0..20 {
///     drive.step(1.0);
/// }
/// // The current loop has followed the 1 A command, within 1 % while the back-EMF of the
/// // accelerating, cogging stage disturbs it, and the stage moves.
/// assert!((drive.current() - 1.0).abs() < 1e-2);
/// assert!(drive.state().velocity > 0.0);
/// // A resonance too fast for any sub-step count is refused, naming it.
/// let mut stiff = DriveConfig::real();
/// stiff.transmission.as_mut().unwrap().resonance = 1e12;
/// let err = Drive::new(ActuatorConfig::paper(), stiff, friction).unwrap_err();
/// assert_eq!(err.parameter, "resonance");
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Debug)]
pub struct Drive<T, F> {
    inner: Inner<T, F>,
}

/// The ideal drive is the actuator itself, so that it is the same bit for bit.
// One drive per axis: boxing the larger variant would cost an indirection every step.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
enum Inner<T, F> {
    Ideal(Actuator<T, F>),
    Train(Train<T, F>),
}

/// A drive train with at least one element.
#[derive(Clone, Debug)]
struct Train<T, F> {
    actuator: ActuatorConfig<T>,
    drive: DriveConfig<T>,
    friction: F,
    /// The mass with the friction: the load, or the only mass if rigid.
    mass: State<T>,
    coil: Option<Coil<T>>,
    transmission: Option<Transmission<T>>,
    cogging: Option<Cogging<T>>,
    /// One sub-step of the mass with the friction.
    steps: Steps<T>,
    h: T,
    /// Current-loop samples per period and sub-steps per sample.
    samples: u32,
    per_sample: u32,
    reference: T,
    /// The friction mass's state at the start of the last period and the mean force on it
    /// (besides friction and damping) over the period, for [`Drive::friction_force`].
    start: State<T>,
    applied: T,
    faults: u64,
}

impl<T: Real, F: FrictionModel<T>> Drive<T, F> {
    /// A drive at rest at position 0, built for the period of `actuator`.
    ///
    /// # Errors
    /// As [`Actuator::new`] for `actuator` and `friction` (the sub-step checked is the drive's),
    /// and a [`ConfigError`] naming the first invalid parameter of `drive`: besides the checks of
    /// each field, `loop_rate` of [`ErrorKind::TooSmall`] below one sample per period,
    /// `bandwidth` of [`ErrorKind::TooLarge`] above half the loop rate, `load_mass` of
    /// [`ErrorKind::OutOfRange`] at or above the actuator's mass, and [`ErrorKind::TooStiff`]
    /// naming `resonance` or `loop_rate` when the sub-steps they need exceed
    /// [`ActuatorConfig::MAX_SUBSTEPS`].
    pub fn new(
        actuator: ActuatorConfig<T>,
        drive: DriveConfig<T>,
        friction: F,
    ) -> Result<Self, ConfigError> {
        let (checked, drive) = (actuator.validate()?, drive.validate()?);
        if drive.is_ideal() {
            return Ok(Self { inner: Inner::Ideal(Actuator::new(actuator, friction)?) });
        }
        // The friction's sub-step is checked against the drive's, never longer than the actuator's.
        Ok(Self { inner: Inner::Train(Train::new(checked, drive, friction)?) })
    }

    /// Advances one control period with the coil current command `current` (A) held, and
    /// returns the state the sensor reads.
    #[inline]
    pub fn step(&mut self, current: T) -> State<T> {
        match &mut self.inner {
            Inner::Ideal(actuator) => actuator.step(current),
            Inner::Train(train) => train.step(current),
        }
    }

    /// The state the sensor reads (position in m, velocity in m/s).
    #[must_use]
    pub fn state(&self) -> State<T> {
        match &self.inner {
            Inner::Ideal(actuator) => actuator.state(),
            Inner::Train(train) => train.sensed(),
        }
    }

    /// The motor's state (the only mass's if rigid).
    #[must_use]
    pub fn motor(&self) -> State<T> {
        match &self.inner {
            Inner::Train(train @ Train { transmission: Some(t), .. }) => t.motor(train.mass),
            _ => self.load(),
        }
    }

    /// The load's state, the mass with the friction (the only mass's if rigid).
    #[must_use]
    pub fn load(&self) -> State<T> {
        match &self.inner {
            Inner::Ideal(actuator) => actuator.state(),
            Inner::Train(train) => train.mass,
        }
    }

    /// The coil current (A) at the end of the last period: the clamped command for an ideal
    /// current source.
    #[must_use]
    pub fn current(&self) -> T {
        match &self.inner {
            Inner::Ideal(actuator) => actuator.current(),
            Inner::Train(train) => train.coil.as_ref().map_or(train.reference, Coil::current),
        }
    }

    /// The coil voltage (V) the current loop applied last; zero without a coil.
    #[must_use]
    pub fn voltage(&self) -> T {
        match &self.inner {
            Inner::Train(Train { coil: Some(coil), .. }) => coil.voltage(),
            _ => T::zero(),
        }
    }

    /// Places both masses at `state` (the spring relaxed), de-energizes the coil and relaxes
    /// the friction state. Non-finite components are replaced by zero.
    pub fn reset(&mut self, state: State<T>) {
        match &mut self.inner {
            Inner::Ideal(actuator) => actuator.reset(state),
            Inner::Train(train) => train.reset(state),
        }
    }

    /// How many periods received a non-finite command or were refused for a non-finite result.
    #[must_use]
    pub fn faults(&self) -> u64 {
        match &self.inner {
            Inner::Ideal(actuator) => actuator.faults(),
            Inner::Train(train) => train.faults,
        }
    }

    /// The sub-steps per control period the drive integrates.
    #[must_use]
    pub fn substeps(&self) -> u32 {
        match &self.inner {
            Inner::Ideal(actuator) => actuator.config().substeps,
            Inner::Train(train) => train.samples * train.per_sample,
        }
    }

    /// The mean friction force (N) on the mass with the friction (the load) over the last
    /// period, from its momentum balance `F = F_applied - (m dv + b dx) / period`, with the
    /// applied force the period's mean (that of the actuator when ideal).
    #[must_use]
    pub fn friction_force(&self) -> T {
        match &self.inner {
            Inner::Ideal(actuator) => actuator.friction_force(),
            Inner::Train(train) => {
                let (start, end) = (train.start, train.mass);
                let mass = train.transmission.as_ref().map_or(train.actuator.mass, |t| t.load_mass);
                let (dv, dx) = (end.velocity - start.velocity, end.position - start.position);
                let momentum = mass * dv + train.actuator.damping * dx;
                train.applied - momentum / train.actuator.period.seconds()
            }
        }
    }

    /// The actuator's validated configuration (as [`Actuator::config`]).
    #[must_use]
    pub fn config(&self) -> &ActuatorConfig<T> {
        match &self.inner {
            Inner::Ideal(actuator) => actuator.config(),
            Inner::Train(train) => &train.actuator,
        }
    }

    /// The drive train's validated configuration.
    #[must_use]
    pub fn elements(&self) -> DriveConfig<T> {
        match &self.inner {
            Inner::Ideal(_) => DriveConfig::paper(),
            Inner::Train(train) => train.drive,
        }
    }

    /// The friction model (for its state, e.g. a bristle deflection).
    #[must_use]
    pub fn friction(&self) -> &F {
        match &self.inner {
            Inner::Ideal(actuator) => actuator.friction(),
            Inner::Train(train) => &train.friction,
        }
    }
}

/// An actuator is the ideal drive, stepping as it did.
impl<T, F> From<Actuator<T, F>> for Drive<T, F> {
    fn from(actuator: Actuator<T, F>) -> Self {
        Self { inner: Inner::Ideal(actuator) }
    }
}

impl<T: Real, F: FrictionModel<T>> Train<T, F> {
    /// The train of a valid `actuator` and a valid, non-ideal `drive`.
    fn new(
        actuator: ActuatorConfig<T>,
        drive: DriveConfig<T>,
        friction: F,
    ) -> Result<Self, ConfigError> {
        let period = actuator.period.seconds();
        let transmission =
            drive.transmission.map(|t| Transmission::new(t, actuator.mass)).transpose()?;
        let samples = match drive.coil {
            Some(coil) => {
                let samples = (period * coil.loop_rate).round();
                if samples < T::one() {
                    // The rate that rounds to one sample a period.
                    return Err(too_small("loop_rate", lit::<T>(0.5) / period));
                }
                whole("loop_rate", samples)?
            }
            None => 1,
        };
        let samples_t = lit::<T>(f64::from(samples));
        // Sub-steps per sample: the actuator's count spread over the samples, and the resonance's.
        let mut needed = lit::<T>(f64::from(actuator.substeps)) / samples_t;
        if let Some(t) = &transmission {
            needed = needed.max(t.omega() * period / (samples_t * lit(MAX_OMEGA_H)));
        }
        let cause = if transmission.is_some() { "resonance" } else { "loop_rate" };
        let per_sample = whole(cause, needed.ceil().max(T::one()))?;
        let total = u64::from(samples) * u64::from(per_sample);
        let most = ActuatorConfig::<T>::MAX_SUBSTEPS;
        if total > u64::from(most) {
            let (needed, maximum) = (total as f64, f64::from(most));
            return Err(ConfigError::new(cause, ErrorKind::TooStiff { needed, maximum }));
        }
        let h = period / (samples_t * lit(f64::from(per_sample)));
        let mass = transmission.as_ref().map_or(actuator.mass, |t| t.load_mass);
        substep_fits(&friction, mass, actuator.damping, actuator.period, h)?;
        let coil = drive.coil.map(|c| Coil::new(c, period / samples_t, h)).transpose()?;
        Ok(Self {
            actuator,
            drive,
            friction,
            mass: State::default(),
            coil,
            transmission,
            cogging: drive.cogging.map(Cogging::new).transpose()?,
            steps: Steps::new(mass, actuator.damping, h, 1),
            h,
            samples,
            per_sample,
            reference: T::zero(),
            start: State::default(),
            applied: T::zero(),
            faults: 0,
        })
    }

    /// One control period under the command `current` (A).
    #[inline]
    fn step(&mut self, current: T) -> State<T> {
        let limit = self.actuator.current_limit;
        let clamped = current.clamp(-limit, limit);
        self.reference =
            if current.is_finite() && (self.actuator.force_constant * clamped).is_finite() {
                clamped
            } else {
                self.faults += 1;
                T::zero()
            };
        let start = (self.mass, self.transmission, self.coil);
        let mut applied = T::zero();
        for _ in 0..self.samples {
            if let Some(coil) = &mut self.coil {
                coil.sample(self.reference);
            }
            for _ in 0..self.per_sample {
                applied += self.substep();
            }
        }
        let substeps = lit::<T>(f64::from(self.samples * self.per_sample));
        (self.start, self.applied) = (start.0, applied / substeps);
        let finite = |s: State<T>| s.position.is_finite() && s.velocity.is_finite();
        let current_finite = self.coil.as_ref().is_none_or(|c| c.current().is_finite());
        let motor_finite = self.transmission.as_ref().is_none_or(|t| finite(t.motor(self.mass)));
        if !(finite(self.mass) && motor_finite && current_finite) {
            // Only reachable with forces past the float range: refuse the period.
            self.faults += 1;
            (self.mass, self.transmission, self.coil) = start;
            self.friction.reset();
            // Held still: no mean force to report, and none that is not finite.
            self.applied = T::zero();
        }
        self.sensed()
    }

    /// The state of the mass the sensor reads.
    fn sensed(&self) -> State<T> {
        match &self.transmission {
            Some(t) if t.sensor == SensorSide::Motor => t.motor(self.mass),
            _ => self.mass,
        }
    }

    /// One sub-step: the coil, the cogging and the transmission's force held over it; returns
    /// the force (N) it applied to the mass with the friction.
    #[inline]
    fn substep(&mut self) -> T {
        let h = self.h;
        let motor = self.transmission.as_ref().map_or(self.mass, |t| t.motor(self.mass));
        let current = self.coil.as_mut().map_or(self.reference, |c| c.advance(motor.velocity));
        let cogging = self.cogging.as_ref().map_or(T::zero(), |c| c.force(motor.position));
        let motor_force = self.actuator.force_constant * current + cogging;
        let (state, friction, steps) = (&mut self.mass, &mut self.friction, &self.steps);
        let Some(t) = &mut self.transmission else {
            let applied = motor_force + self.actuator.load;
            integrate::period(state, friction, steps, applied);
            return applied;
        };
        let (spring, load) = (t.force(*state, h), state.velocity);
        let motor = t.accelerate(motor_force - spring, h);
        let applied = spring + self.actuator.load;
        integrate::period(state, friction, steps, applied);
        t.deflect(motor, load, state.velocity, h);
        applied
    }

    fn reset(&mut self, state: State<T>) {
        let clean = |x: T| if x.is_finite() { x } else { T::zero() };
        self.mass = State { position: clean(state.position), velocity: clean(state.velocity) };
        if let Some(t) = &mut self.transmission {
            t.relax(self.mass.velocity);
        }
        if let Some(coil) = &mut self.coil {
            coil.reset();
        }
        self.friction.reset();
        (self.reference, self.start, self.applied) = (T::zero(), self.mass, T::zero());
    }
}

/// A count `value` (whole, `>= 1`) as a `u32`; [`ErrorKind::TooStiff`] naming `parameter`
/// above the sub-step limit.
fn whole<T: Real>(parameter: &'static str, value: T) -> Result<u32, ConfigError> {
    let most = ActuatorConfig::<T>::MAX_SUBSTEPS;
    if value > lit(f64::from(most)) {
        let (needed, maximum) = (value.to_f64(), f64::from(most));
        return Err(ConfigError::new(parameter, ErrorKind::TooStiff { needed, maximum }));
    }
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // in 1..=2^18
    Ok(value.to_f64() as u32)
}
