//! The standstill plant: the simulator's mass with a static friction map, advanced exactly over
//! a held force (the zero-order hold of one control period) or integrated to rounding where the
//! Stribeck curve makes it nonlinear.

use core::fmt;

use stiction_plants::{Friction, FrictionModel, State, Stiction};

use super::ode::{self, End};
use crate::{Axis, Error};

/// Why an axis cannot be analysed.
#[derive(Debug, Clone, PartialEq)]
pub enum HuntingError {
    /// An invalid axis, controller or sensing parameter.
    Config(Error),
    /// A friction model that is not a static map: the analysis needs exact sticking with a
    /// level that depends on the velocity only (`coulomb` or `stribeck`), not a band or bristles.
    Friction(&'static str),
}

impl fmt::Display for HuntingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Config(e) => write!(f, "{e}"),
            Self::Friction(name) => write!(
                f,
                "friction: the hunting analysis needs a static map (coulomb or stribeck), not {name}"
            ),
        }
    }
}

impl std::error::Error for HuntingError {}

impl<E: Into<Error>> From<E> for HuntingError {
    fn from(e: E) -> Self {
        Self::Config(e.into())
    }
}

/// The plant at a standstill: `m x'' = K_t clamp(i) + F_load - F(x') - b x'` with a static
/// friction map `F` (Coulomb or Stribeck plus viscous), exactly the simulator's
/// ([`Axis::build`]'s actuator) but for the integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StandstillPlant {
    /// Moving mass, kg.
    pub mass: f64,
    /// Force constant, N/A.
    pub force_constant: f64,
    /// Current limit, A (`+inf` for none).
    pub current_limit: f64,
    /// Constant external force, N.
    pub load: f64,
    /// The breakaway force `F_s`, N.
    pub breakaway: f64,
    /// The sliding level `F_c`, N.
    pub coulomb: f64,
    /// The actuator's damping `b`, N s/m (the map's own viscous part is in its force law).
    pub damping: f64,
    /// The total viscous coefficient (the map's and the actuator's damping), N s/m.
    pub viscous: f64,
    /// A speed (m/s) beyond which the map's level is `F_c` to the last bit, so that the slip
    /// is linear and solved in closed form; 0 for Coulomb friction.
    pub saturation_speed: f64,
    friction: Friction<f64>,
}

impl StandstillPlant {
    /// The plant of `axis`.
    ///
    /// # Errors
    /// An invalid actuator ([`Axis::build`]'s error), a drive train that is not ideal (a
    /// [`ConfigError`](stiction_core::ConfigError) naming `drive`: the analysis is of the rigid
    /// mass under an ideal current source), or a friction model that is not a static map.
    pub fn new(axis: &Axis) -> Result<Self, HuntingError> {
        axis.build()?;
        if !axis.drive.is_ideal() {
            let kind = stiction_core::ErrorKind::OutOfRange;
            return Err(stiction_core::ConfigError::new("drive", kind).into());
        }
        let a = &axis.actuator;
        let (viscous, saturation_speed) = match axis.friction {
            Friction::Coulomb(c) => (c.config().viscous, 0.0),
            Friction::Stribeck(s) => {
                let c = s.config();
                (
                    c.viscous,
                    saturation_speed(c.coulomb, c.stiction, c.stribeck_velocity, c.exponent),
                )
            }
            other => return Err(HuntingError::Friction(other.name())),
        };
        let Stiction::Exact { breakaway } = axis.friction.stiction() else {
            return Err(HuntingError::Friction(axis.friction.name()));
        };
        Ok(Self {
            mass: a.mass,
            force_constant: a.force_constant,
            current_limit: a.current_limit,
            load: a.load,
            breakaway,
            coulomb: axis.friction.coulomb(),
            damping: a.damping,
            viscous: viscous + a.damping,
            saturation_speed,
            friction: axis.friction,
        })
    }

    /// The force (N) the coil and the load apply with `current` (A) commanded: clamped to the
    /// limit, zero for a non-finite command (the actuator's fault rule).
    #[must_use]
    pub fn applied(&self, current: f64) -> f64 {
        let i = if current.is_finite() {
            current.clamp(-self.current_limit, self.current_limit)
        } else {
            0.0
        };
        self.force_constant * i + self.load
    }

    /// The acceleration (m/s^2) under `applied` (N) sliding at `velocity` (m/s) in direction
    /// `direction` (the sign of the motion, for `velocity = 0` at breakaway).
    #[must_use]
    pub fn acceleration(&self, applied: f64, velocity: f64, direction: f64) -> f64 {
        // The map's own force law, the simulator's; at zero speed its limit in the direction.
        let friction = if velocity == 0.0 {
            direction * self.breakaway
        } else {
            self.friction.force(velocity, 0.0) + self.damping * velocity
        };
        (applied - friction) / self.mass
    }

    /// Whether the level is constant (`F_c`) at `speed` (m/s): the slip is linear there.
    fn linear_at(&self, speed: f64) -> bool {
        speed > self.saturation_speed || self.breakaway == self.coulomb
    }

    /// Advances `state` over `duration` (s) under the held `applied` force (N): exactly (closed
    /// form) where the level is constant, to rounding below the saturation speed, and with the
    /// simulator's stick rule at every stop (it stays at rest while `|applied| <= F_s`).
    /// `visit` sees the state at the end of every phase and step. `None` if a Stribeck phase
    /// needs more than its steps.
    pub fn hold(
        &self,
        mut state: State<f64>,
        applied: f64,
        duration: f64,
        mut visit: impl FnMut(f64, State<f64>),
    ) -> Option<State<f64>> {
        let mut t = 0.0;
        // Each pass ends at a stop, a change of regime or the end; a stop followed by a
        // reversal and a stop again is at most a few passes.
        for _ in 0..64 {
            let left = duration - t;
            if left <= 0.0 {
                return Some(state);
            }
            let direction = if state.velocity != 0.0 {
                state.velocity.signum()
            } else if applied.abs() > self.breakaway {
                applied.signum()
            } else {
                visit(duration, state);
                return Some(state); // Held: the contact holds the whole period.
            };
            let (elapsed, next) = if self.linear_at(state.velocity.abs()) {
                self.linear(state, applied, direction, left)
            } else {
                self.nonlinear(state, applied, direction, left, |time, s| visit(t + time, s))?
            };
            t += elapsed;
            state = next;
            visit(t, state);
        }
        Some(state)
    }

    /// The closed-form slip at the constant level: `v(t) = v_inf + (v0 - v_inf) exp(-k t)` with
    /// `k = c / m` (uniform acceleration for `c = 0`), until the velocity reaches zero or (for
    /// Stribeck) falls back to the saturation speed, or `left` (s) passes.
    fn linear(&self, s: State<f64>, applied: f64, direction: f64, left: f64) -> (f64, State<f64>) {
        let drive = applied - direction * self.coulomb;
        let k = self.viscous / self.mass;
        let target =
            if self.breakaway == self.coulomb { 0.0 } else { direction * self.saturation_speed };
        let at = |t: f64| closed_form(s, drive, self.mass, k, t);
        let hit = time_to(s.velocity, drive, self.mass, k, target).filter(|&t| t < left);
        match hit {
            Some(t) => {
                let mut next = at(t);
                next.velocity = target;
                (t, next)
            }
            None => (left, at(left)),
        }
    }

    /// The slip below the saturation speed, integrated to rounding, until the velocity reaches
    /// zero or the saturation speed, or `left` (s) passes.
    fn nonlinear(
        &self,
        s: State<f64>,
        applied: f64,
        direction: f64,
        left: f64,
        mut visit: impl FnMut(f64, State<f64>),
    ) -> Option<(f64, State<f64>)> {
        let f = |y: &[f64; 2]| {
            // Past zero inside a trial stage, the friction keeps the direction's sign, so that
            // the event (velocity zero) is located on a smooth right-hand side.
            let v = if y[1] * direction < 0.0 { 0.0 } else { y[1] };
            [y[1], self.acceleration(applied, v, direction)]
        };
        let limit = self.saturation_speed;
        let event = |y: &[f64; 2]| {
            let speed = y[1] * direction;
            speed.min(limit - speed)
        };
        // The first step: a tenth of the time the breakaway force takes to cross the band.
        let scale = 0.1 * limit * self.mass / self.breakaway.max(f64::MIN_POSITIVE);
        // The event is zero at the start (from rest, or from the band's edge): the integrator
        // tests it at the end of each step only.
        let start = [s.position, s.velocity];
        // Errors measured against the band's width and the distance crossed in it.
        let step = scale.max(1e-12).min(left);
        let floor = [limit * step, limit];
        let end = ode::integrate(f, event, start, left, (step, floor), |t, y| {
            visit(t, State { position: y[0], velocity: y[1] });
        })?;
        Some(match end {
            End::Elapsed { state } => (left, State { position: state[0], velocity: state[1] }),
            End::Event { time, state } => {
                let speed = state[1] * direction;
                // The stop is exact at zero; the exit to the linear slip just past the saturation
                // speed, so that the closed form takes over.
                let velocity =
                    if speed < 0.5 * limit { 0.0 } else { direction * limit * (1.0 + 1e-12) };
                (time, State { position: state[0], velocity })
            }
        })
    }
}

/// The saturation speed of the Stribeck map: `v_s p^(1/a)` with the decay `p` past which the
/// level rounds to `F_c` (`ln((F_s - F_c) / (eps F_c)) + 4`, the bound the plants crate's map
/// uses), times a margin of 1.01; 0 without a Stribeck part.
fn saturation_speed(coulomb: f64, stiction: f64, stribeck_velocity: f64, exponent: f64) -> f64 {
    if stiction <= coulomb {
        return 0.0;
    }
    let p = (stiction - coulomb).ln() - coulomb.ln() - f64::EPSILON.ln() + 4.0;
    stribeck_velocity * p.max(0.0).powf(exponent.recip()) * 1.01
}

/// The state after `t` (s) of the slip `v' = drive / m - k v` from `s`.
fn closed_form(s: State<f64>, drive: f64, mass: f64, k: f64, t: f64) -> State<f64> {
    if k == 0.0 {
        let a = drive / mass;
        return State {
            position: s.position + s.velocity * t + 0.5 * a * t * t,
            velocity: s.velocity + a * t,
        };
    }
    let v_inf = drive / (mass * k);
    // 1 - exp(-k t) without cancellation for small k t.
    let decayed = -(-k * t).exp_m1();
    State {
        position: s.position + v_inf * t + (s.velocity - v_inf) * decayed / k,
        velocity: v_inf + (s.velocity - v_inf) * (1.0 - decayed),
    }
}

/// When the slip `v' = drive / m - k v` from `v0` reaches `target` (m/s), if it does.
fn time_to(v0: f64, drive: f64, mass: f64, k: f64, target: f64) -> Option<f64> {
    if k == 0.0 {
        let t = (target - v0) * mass / drive;
        return (t > 0.0 && t.is_finite()).then_some(t);
    }
    let v_inf = drive / (mass * k);
    let ratio = (target - v_inf) / (v0 - v_inf);
    (ratio > 0.0 && ratio < 1.0).then(|| -ratio.ln() / k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use stiction_plants::{ActuatorConfig, CoulombConfig, StribeckConfig};

    fn axis(friction: Friction<f64>, substeps: u32) -> Axis {
        Axis {
            actuator: ActuatorConfig { substeps, ..ActuatorConfig::paper() },
            friction,
            drive: stiction_plants::DriveConfig::paper(),
        }
    }

    #[test]
    fn a_held_contact_holds_bit_for_bit_and_a_larger_force_breaks_it() {
        let friction = StribeckConfig::paper(0.4).build().unwrap().into();
        let plant = StandstillPlant::new(&axis(friction, 10)).unwrap();
        let rest = State { position: 1e-5, velocity: 0.0 };
        // 0.6 N is the breakaway: held at it, moving just past it.
        assert_eq!(plant.hold(rest, 0.6, 1e-3, |_, _| {}), Some(rest));
        assert_eq!(plant.hold(rest, -0.6, 1e-3, |_, _| {}), Some(rest));
        let moved = plant.hold(rest, 0.61, 1e-3, |_, _| {}).unwrap();
        assert!(moved.position > rest.position && moved.velocity > 0.0);
    }

    #[test]
    fn the_closed_form_is_the_simulators_uniform_acceleration() {
        // Coulomb without viscous part: constant acceleration, which Heun's method integrates
        // exactly; 1e-12 relative: the rounding of the two computations.
        let friction = CoulombConfig::new(0.4).build().unwrap().into();
        let axis = axis(friction, 10);
        let plant = StandstillPlant::new(&axis).unwrap();
        let mut actuator = axis.build().unwrap();
        let start = State { position: 0.0, velocity: 0.0 };
        let exact = plant.hold(start, plant.applied(1.0), 1e-3, |_, _| {}).unwrap();
        let simulated = actuator.step(1.0);
        assert_relative_eq!(exact.position, simulated.position, max_relative = 1e-12);
        assert_relative_eq!(exact.velocity, simulated.velocity, max_relative = 1e-12);
        // Moving against a smaller force, it stops inside the period and sticks there.
        let moving = State { position: 0.0, velocity: 2e-3 };
        let stopped = plant.hold(moving, plant.applied(0.2), 1e-3, |_, _| {}).unwrap();
        actuator.reset(moving);
        let simulated = actuator.step(0.2);
        assert_eq!((stopped.velocity, simulated.velocity), (0.0, 0.0));
        assert_relative_eq!(stopped.position, simulated.position, max_relative = 1e-12);
    }

    #[test]
    fn the_stribeck_slip_converges_with_the_simulators_sub_steps() {
        // From rest just past the breakaway, through the Stribeck curve and out of it: the
        // simulator's second-order steps approach the analysis's integration to rounding.
        let friction = StribeckConfig::paper(0.4).build().unwrap().into();
        let plant = StandstillPlant::new(&axis(friction, 10)).unwrap();
        let start = State { position: 0.0, velocity: 0.0 };
        let exact = plant.hold(start, plant.applied(1.0), 1e-3, |_, _| {}).unwrap();
        let error = |substeps| {
            let mut actuator = axis(friction, substeps).build().unwrap();
            (actuator.step(1.0).velocity - exact.velocity).abs() / exact.velocity
        };
        // Second order towards the analysis (2.4e-3 at 10 sub-steps, 2.2e-7 at 1280): four
        // times the sub-steps, sixteen times closer.
        let ratio = error(40) / error(160);
        assert!((12.0..20.0).contains(&ratio), "{ratio}");
        assert!(error(1280) < 5e-7);
    }
}
