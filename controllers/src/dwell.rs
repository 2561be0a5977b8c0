//! The dwell-aware reversed integral ([`DwellReversedPid`]).

use crate::{
    AntiWindup, ConfigError, Law, Limits, Measurement, Output, Period, Pid, PidConfig, Real,
    Reference, Terms,
    signal::all_finite_or,
    validate::{non_negative, positive_or_infinite},
};

/// Everything that configures a [`DwellReversedPid`]; checked once by its constructor.
///
/// In files: `pid` (a [`PidConfig`] table), `standstill_band_m_s`, `bleed_time_constant_s`
/// (left out: infinite, the integral held), `in_position_band_m` (left out: infinite, no
/// integration at a dwell) and `initial_friction_a` (left out: zero).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DwellConfig<T> {
    /// The PID: gains, weights, derivative, feed-forward, limits and anti-windup (its manual mode
    /// is not used).
    pub pid: PidConfig<T>,
    /// Half-width of the command-velocity band within which the reference stands still, m/s,
    /// `>= 0`: above the residue an interpolated command leaves at rest.
    pub standstill_band: T,
    /// Time constant `τ` with which the integral bleeds towards zero while the reference stands
    /// still, s, `> 0`; infinite holds it.
    pub bleed_time_constant: T,
    /// Half-width of the in-position band, m, `> 0`: while the reference stands still the
    /// integral integrates only the error beyond it, as a load kept through the moves;
    /// infinite integrates nothing (for an axis without a standing load).
    pub in_position_band: T,
    /// The friction the law assumes before its first move has taught it one, in command units
    /// (U), `>= 0`: the first move starts from it as every later move starts from what the
    /// previous one learnt. Zero, the default, starts the first move from nothing as the
    /// paper's reversed integral does.
    pub initial_friction: T,
}

impl<T: Real> DwellConfig<T> {
    /// The dwell-aware law of `pid` with the standstill `band` (m/s), the integral bled with the
    /// time constant `bleed_time_constant` (s) at a dwell and no integration there.
    #[must_use]
    pub fn new(pid: PidConfig<T>, band: T, bleed_time_constant: T) -> Self {
        Self {
            pid,
            standstill_band: band,
            bleed_time_constant,
            in_position_band: T::one() / T::zero(),
            initial_friction: T::zero(),
        }
    }

    /// Checks every parameter; the error names the first one that is wrong.
    pub fn validate(self) -> Result<Self, ConfigError> {
        self.pid.validate()?;
        non_negative("standstill_band", self.standstill_band)?;
        positive_or_infinite("bleed_time_constant", self.bleed_time_constant)?;
        positive_or_infinite("in_position_band", self.in_position_band)?;
        non_negative("initial_friction", self.initial_friction)?;
        Ok(self)
    }
}

/// The dynamic state.
#[derive(Debug, Clone, Copy, PartialEq)]
struct DwellState<T> {
    /// The integral term in command units.
    integral: T,
    /// The friction learnt by the last move, `d (I - L)` at its stop, in command units.
    learnt: T,
    /// The load `L` the integral holds at a standstill (what it integrated there beyond the
    /// in-position band), in command units: kept through the moves, neither bled nor reversed.
    held: T,
    /// The direction of the current or last move, `+1` or `-1`.
    direction: T,
    /// Whether the reference moved at the last sample.
    moving: bool,
    last: Output<T>,
}

impl<T: Real> DwellState<T> {
    fn new(initial_friction: T) -> Self {
        Self {
            integral: T::zero(),
            learnt: initial_friction,
            held: T::zero(),
            direction: T::one(),
            moving: false,
            last: Output::default(),
        }
    }
}

/// The dwell-aware reversed-integral PID: the paper's reversed integrator (Eqs. 13-14) told by
/// the reference when the axis is meant to stand still.
///
/// The paper's [`ReversedPid`](crate::ReversedPid) keeps integrating through a dwell. With
/// stiction (`F_s > F_c`) the integral then hunts at the standstill as a PID's does, and when the
/// next move starts, the latch negates whatever the hunting left, which may have the wrong sign
/// for the new direction. [`DwellReversedPid`] separates the two phases by the command velocity:
///
/// - **while the reference moves** (`|x_d'| > band`) it is the reversed integral: `I` integrates
///   `K_I e h` and changes sign when the command velocity reverses;
/// - **at the stop** (the first sample with `|x_d'| <= band`) it keeps the friction it learnt,
///   `δ̂ = d (I - L)` (`d = ±1` the direction of the move that ended, `L` the load below), and
///   from then on bleeds that part of the integral towards zero, `I - L ← (I - L) exp(-h / τ)`;
///   inside the in-position band it integrates nothing, beyond it (an axis pushed away, or a
///   standing load such as gravity) as a PID does, into the load `L`, which is kept through the
///   moves and neither bled nor reversed;
/// - **at the dwell's end** (the first sample moving again) the integral restarts from the learnt
///   friction in the new move's direction, `I = L + d' δ̂`, whatever the dwell left.
///
/// Why these and not the other candidates, measured on the method comparison's point-to-point
/// path (the table is in the workspace README's Hunting section): holding the integral at the
/// stop leaves the axis pressed against friction at the sliding level, which sensor noise breaks loose; bleeding it
/// releases that force without moving the axis. A breakaway pulse at a move's start makes the
/// move lead its reference. Integrating at a dwell, even beyond a band, hunts again with
/// stiction and keeps the force the axis stuck with as a load, so the in-position band is off
/// (infinite) unless the axis has a standing load.
///
/// Bleeding the integral cannot break the axis loose: sticking means `|K_P e + I| <= F_s / K_t`
/// at the stop, and `K_P e + λ I` for `0 <= λ <= 1` lies between `K_P e + I` and `K_P e`, which is
/// inside that band as well when the axis stopped close to the reference. With no integration
/// inside the in-position band the standstill loop is a PD with friction, which has no limit
/// cycle, so the axis cannot hunt at a dwell.
///
/// Built for one sample period, which every step is one of.
///
/// ```
/// use stiction_controllers::*;
/// let pid = PidConfig::new(2000.0, 2.0e5, 20.0); // A/m, A/(m s), A s/m
/// let h = Period::new(1e-3)?; // 1 kHz
/// let mut law = DwellReversedPid::new(DwellConfig::new(pid, 1e-6, 0.02), h)?;
/// let at_rest = Measurement::new(0.0, 0.0);
/// law.step(&Reference::new(0.0, 1e-3, 0.0), &Measurement::new(-1e-4, 0.0)); // moving
/// let learnt = law.integral();
/// assert!(learnt > 0.0);
/// law.step(&Reference::setpoint(0.0), &at_rest); // the stop: the integral bleeds
/// assert!(law.integral() < learnt);
/// law.step(&Reference::new(0.0, -1e-3, 0.0), &at_rest); // the next move, backwards
/// assert_eq!(law.integral(), -learnt);
/// # Ok::<(), ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DwellReversedPid<T> {
    config: DwellConfig<T>,
    /// The PID's proportional, derivative and feed-forward terms (its integral gain zero, no
    /// limits): the integral and the limits are this law's.
    others: Pid<T>,
    period: Period<T>,
    /// `exp(-h / τ)`, the fraction of the integral kept per sample at a dwell.
    bleed: T,
    /// `1 - exp(-K_b h)`, as the PID's back-calculation.
    tracking_fraction: T,
    state: DwellState<T>,
}

impl<T: Real> DwellReversedPid<T> {
    /// The law of `config`, sampled every `period`.
    pub fn new(config: DwellConfig<T>, period: Period<T>) -> Result<Self, ConfigError> {
        let config = config.validate()?;
        let pid = config.pid;
        let h = period.seconds();
        let others = Pid::new(
            PidConfig {
                gains: crate::Gains { ki: T::zero(), ..pid.gains },
                output_limits: Limits::unbounded(),
                integrator_limits: Limits::unbounded(),
                anti_windup: AntiWindup::None,
                ..pid
            },
            period,
        )?;
        let tracking_gain = match pid.anti_windup {
            AntiWindup::BackCalculation { tracking_gain } => tracking_gain,
            _ => T::zero(),
        };
        Ok(Self {
            config,
            others,
            period,
            bleed: (-h / config.bleed_time_constant).exp(),
            tracking_fraction: -(-tracking_gain * h).exp_m1(),
            state: DwellState::new(config.initial_friction),
        })
    }

    /// The configuration in use.
    #[must_use]
    pub fn config(&self) -> &DwellConfig<T> {
        &self.config
    }

    /// The period the law is built for.
    #[must_use]
    pub fn period(&self) -> Period<T> {
        self.period
    }

    /// The integral term, in command units.
    #[must_use]
    pub fn integral(&self) -> T {
        self.state.integral
    }

    /// The friction learnt by the last move (the integral at its stop, signed by its direction),
    /// in command units.
    #[must_use]
    pub fn learnt(&self) -> T {
        self.state.learnt
    }

    /// Whether the reference moved at the last sample.
    #[must_use]
    pub fn moving(&self) -> bool {
        self.state.moving
    }

    /// The integral this sample starts from and the error it integrates, from the phase of the
    /// reference: the reversed integral while it moves, the bled one at a standstill; at a
    /// standstill also the friction part of that start, what is not the held load.
    fn start(&mut self, r: &Reference<T>, error: T) -> (T, T, Option<T>) {
        let state = &mut self.state;
        let moving = r.velocity.abs() > self.config.standstill_band;
        let was_moving = core::mem::replace(&mut state.moving, moving);
        // Only the part above the load held at the dwells is friction, to restore or reverse.
        let friction = state.integral - state.held;
        if moving {
            let direction = if r.velocity > T::zero() { T::one() } else { -T::one() };
            let reversed = direction != core::mem::replace(&mut state.direction, direction);
            let start = if !was_moving {
                // The dwell's end: the learnt friction in the new direction.
                state.held + direction * state.learnt
            } else if reversed {
                state.held - friction
            } else {
                state.integral
            };
            (start, error, None)
        } else {
            if was_moving {
                state.learnt = state.direction * friction;
            }
            let band = self.config.in_position_band;
            // The error beyond the in-position band (zero inside it; with an infinite band,
            // always zero).
            let beyond = if error.abs() > band {
                if error > T::zero() { error - band } else { error + band }
            } else {
                T::zero()
            };
            let bled = friction * self.bleed;
            (state.held + bled, beyond, Some(bled))
        }
    }

    /// The integral used this sample and the one kept, with the command they give, under the
    /// configured limits and anti-windup.
    fn integrate(&self, start: T, error: T, others: T) -> (T, T, T) {
        let pid = &self.config.pid;
        let limits = &pid.integrator_limits;
        let start = limits.clamp(start);
        let candidate = limits.clamp(start + pid.gains.ki * error * self.period.seconds());
        let unlimited = others + candidate;
        let excess = unlimited - pid.output_limits.clamp(unlimited);
        let (used, kept) = match pid.anti_windup {
            _ if excess == T::zero() => (candidate, candidate),
            // Integrate only what does not push further into the active limit.
            AntiWindup::Clamping if excess * (candidate - start) > T::zero() => (start, start),
            AntiWindup::BackCalculation { .. } if excess.is_finite() => {
                (candidate, limits.clamp(candidate - self.tracking_fraction * excess))
            }
            _ => (candidate, candidate),
        };
        (used, kept, others + used)
    }
}

impl<T: Real> Law for DwellReversedPid<T> {
    type Scalar = T;

    fn last(&self) -> Output<T> {
        self.state.last
    }

    fn sample(&mut self, r: &Reference<T>, m: &Measurement<T>) -> Output<T> {
        let others = Law::sample(&mut self.others, r, m);
        let mut recovered = others.recovered;
        let (start, error, friction) = self.start(r, r.position - m.position);
        let (used, kept, unlimited) = self.integrate(start, error, others.terms.sum());
        // An overflowing integrator restarts from zero, as the PID's, and so does its load.
        let restarted = !kept.is_finite();
        let (used, kept) = all_finite_or(used, kept, T::zero(), &mut recovered);
        if let Some(friction) = friction {
            // At a standstill what was integrated beyond the in-position band is load.
            self.state.held = kept - friction;
        }
        if restarted || !self.state.held.is_finite() {
            self.state.held = T::zero();
        }
        let terms = Terms { integral: used, ..others.terms };
        let unlimited = if unlimited.is_finite() { unlimited } else { terms.sum() };
        let outputs = &self.config.pid.output_limits;
        let last = Output::limited(terms, unlimited, outputs, self.state.last.command, recovered);
        self.state.integral = kept;
        self.state.last = last;
        last
    }

    fn clear(&mut self) {
        Law::clear(&mut self.others);
        self.state = DwellState::new(self.config.initial_friction);
    }
}
