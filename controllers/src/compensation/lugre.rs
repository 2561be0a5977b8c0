//! Friction compensation with a LuGre-state observer ([`LuGreObserver`]).

use crate::{
    ConfigError, Measurement, Period, Real, Reference, VelocitySource,
    compensation::{FrictionMap, Sampled, force_constant, observed::Observed},
    validate::{non_negative, positive, quotient},
};

/// Configuration of [`LuGreObserver`], checked once by [`LuGreObserver::new`].
///
/// In files: `friction` (a [`FrictionMap`](crate::FrictionMap) table), `stiffness_n_per_m`,
/// `damping_n_s_per_m`, `gain_per_s`, `velocity`, `force_constant_n_per_a`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LuGreObserverConfig<T> {
    /// The steady-state map: `F_c` (N, `> 0`), `F_s` (N), `v_s` (m/s) give `g(v)`; its viscous
    /// coefficient is `σ₂` (N·s/m).
    pub friction: FrictionMap<T>,
    /// Bristle stiffness `σ₀`, N/m, `> 0`.
    pub stiffness: T,
    /// Bristle damping `σ₁`, N·s/m, `>= 0`.
    pub damping: T,
    /// Error-injection gain `k`, 1/s, `>= 0` (0: an open-loop copy of the model).
    pub gain: T,
    /// The velocity that drives the bristle copy: measured by default, as in the original
    /// observer.
    pub velocity: VelocitySource,
    /// Force constant `K_t`, N/U (N/A for a current command), `> 0`.
    pub force_constant: T,
}

impl<T: Real> LuGreObserverConfig<T> {
    /// An observer of the LuGre model with steady state `friction` (N), stiffness `σ₀` (N/m) and
    /// damping `σ₁` (N·s/m), error gain `k` (1/s), driven by the measured velocity, for a force
    /// constant `K_t` (N/U).
    #[must_use]
    pub fn new(
        friction: FrictionMap<T>,
        stiffness: T,
        damping: T,
        gain: T,
        force_constant: T,
    ) -> Self {
        Self {
            friction,
            stiffness,
            damping,
            gain,
            velocity: VelocitySource::Measured,
            force_constant,
        }
    }

    /// Checks every parameter; the error names the first one that is wrong.
    pub fn validate(self) -> Result<Self, ConfigError> {
        // The force constant first: the map's levels are checked divided by it.
        let force_constant = force_constant(self.force_constant)?;
        self.friction.validate_for(force_constant)?;
        // g(v) >= F_c must stay positive: it divides the bristle relaxation rate.
        positive("coulomb", self.friction.coulomb)?;
        positive("stiffness", self.stiffness)?;
        // The relaxation rate is `σ₀ |v| / g(v)` with `g >= F_c`: its coefficient must be finite.
        quotient(("stiffness", self.stiffness), ("coulomb", self.friction.coulomb))?;
        non_negative("damping", self.damping)?;
        non_negative("gain", self.gain)?;
        Ok(self)
    }
}

/// Friction compensation with an observer of the LuGre bristle state (Canudas de Wit, Olsson,
/// Åström and Lischinsky, 1995).
///
/// The LuGre model writes friction through an unmeasurable bristle deflection `z`:
/// `z' = v - σ₀ |v| z / g(v)`, `F = σ₀ z + σ₁ z' + σ₂ v`, with `g(v)` the Stribeck level of a
/// [`FrictionMap`](crate::FrictionMap). The compensator runs a copy of that state driven by the
/// velocity, corrected by the tracking error `e = x_d - x`, and feeds the estimated force forward:
///
/// ```text
/// ẑ' = v - σ₀ |v| ẑ / g(v) + k e
/// F̂  = σ₀ ẑ + σ₁ ẑ' + σ₂ v,        u_c = F̂ / K_t
/// ```
///
/// The correction `k e` (k in 1/s) is the observer's error injection: a lagging axis (`e > 0`
/// while moving forward) means friction was underestimated, and raising `ẑ` raises `F̂`. The
/// original work pairs it with a passive feedback law to show `e → 0`; at rest (`v = 0`) it is an
/// integrator of the error with gain `σ₀ k / K_t` (U/(m·s)), during sliding it is shunted by the
/// bristle relaxation `σ₀ |v| / g(v)`. Like any integrator it winds up while the error persists
/// at rest (a saturated actuator, a blocked axis): the observer has no limit of its own.
///
/// Discretisation: the state equation is linear in `ẑ` for `v` and `e` held over the period, so
/// each sample advances it by its exact solution,
/// `ẑ_k = ẑ_{k-1} e^{-c h} + (v + k e) h φ(c h)`, `c = σ₀ |v| / g(v)`,
/// `φ(x) = (1 - e^{-x}) / x`: stable however stiff the bristles (`c h` reaches hundreds when
/// sliding fast), and exact for the slow, nearly undamped motion at rest.
///
/// ```
/// use stiction_controllers::*;
/// // The paper's coil with LuGre friction at 0.4 N (σ₀ = 4e4 N/m, σ₁ = 41.9 N s/m).
/// let friction = FrictionMap::stribeck(0.4_f64, 0.6, 1e-3, 0.16);
/// let config = LuGreObserverConfig::new(friction, 4e4, 41.9, 2.0, 0.8);
/// let mut observer = LuGreObserver::new(config, Period::new(1e-3)?)?;
/// // Sliding steadily forward at 20 mm/s on target: F̂ settles at the steady state, 0.4032 N.
/// let (r, m) = (Reference::new(0.0, 0.02, 0.0), Measurement::new(0.0, 0.02));
/// for _ in 0..50 {
///     observer.compensate(&r, &m, 0.0);
/// }
/// assert!((observer.force() - 0.4032).abs() < 1e-6);
/// # Ok::<(), ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LuGreObserver<T> {
    config: LuGreObserverConfig<T>,
    /// The period the observer is sampled at, s.
    period: T,
    observed: Observed<Bristles<T>, T>,
}

/// The observed bristle state.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Bristles<T> {
    /// The observed bristle deflection `ẑ`, m.
    deflection: T,
    /// The estimated friction force `F̂`, N.
    force: T,
}

impl<T: Real> Bristles<T> {
    /// Relaxed: no deflection, no force.
    fn relaxed() -> Self {
        Self { deflection: T::zero(), force: T::zero() }
    }
}

impl<T: Real> LuGreObserver<T> {
    /// The observer for a checked configuration, sampled every `period`, bristles relaxed.
    pub fn new(config: LuGreObserverConfig<T>, period: Period<T>) -> Result<Self, ConfigError> {
        Ok(Self {
            config: config.validate()?,
            period: period.seconds(),
            observed: Observed::new(Bristles::relaxed()),
        })
    }

    /// The configuration in use.
    #[must_use]
    pub fn config(&self) -> &LuGreObserverConfig<T> {
        &self.config
    }

    /// The observed bristle deflection `ẑ`, m.
    #[must_use]
    pub fn deflection(&self) -> T {
        self.observed.state.deflection
    }

    /// The estimated friction force `F̂`, N.
    #[must_use]
    pub fn force(&self) -> T {
        self.observed.state.force
    }
}

/// `(e^{-x}, (1 - e^{-x}) / x)` for `x >= 0`, the second 1 at 0: the decay of the bristle state
/// over a period and the fraction of its drive it integrates, from one `exp_m1` without
/// cancellation for small `x`.
#[inline]
fn relaxation<T: Real>(x: T) -> (T, T) {
    let change = (-x).exp_m1();
    let fraction = if x > T::zero() { -change / x } else { T::one() };
    (T::one() + change, fraction)
}

impl<T: Real> Sampled for LuGreObserver<T> {
    type Scalar = T;

    fn sample(&mut self, reference: &Reference<T>, measurement: &Measurement<T>, _applied: T) -> T {
        let (c, h) = (&self.config, self.period);
        let velocity = c.velocity.select(reference, measurement);
        let error = reference.position - measurement.position;
        let rate = c.stiffness * velocity.abs() / c.friction.level(velocity);
        let drive = velocity + c.gain * error;
        let (decay, fraction) = relaxation(rate * h);
        let deflection = self.observed.state.deflection * decay + drive * h * fraction;
        let deflection_rate = drive - rate * deflection;
        let force =
            c.stiffness * deflection + c.damping * deflection_rate + c.friction.viscous * velocity;
        let command = force / c.force_constant;
        let finite = deflection.is_finite() && force.is_finite() && command.is_finite();
        self.observed.commit(finite, Bristles { deflection, force }, command, Bristles::relaxed())
    }

    fn last(&self) -> T {
        self.observed.last
    }

    fn clear(&mut self) {
        self.observed = Observed::new(Bristles::relaxed());
    }

    fn restarted(&self) -> bool {
        self.observed.recovered
    }
}
