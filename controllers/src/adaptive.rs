//! The paper's one-axis Slotine-Li adaptive friction compensator (Eqs. 2-9).
//!
//! Per sample `k` with period `h`, error `e = x_d - x` and `e' = x_d' - x'`:
//!
//! ```text
//! φ      = e' + Λ e                       (the sliding variable, x_r' - x')
//! x_r''  = x_d'' + Λ e'
//! δ̂_k    = Π( δ̂_{k-1} + h (Γ φ_k s_k - σ δ̂_{k-1}) )   (Eq. 8; Π projects onto the bounds)
//! u_k    = m̂ x_r'' + K_D φ_k + δ̂_k s_k                 (Eq. 2)
//! ```
//!
//! With the latched sign `s_k` of a [`DirectionLatch`](crate::DirectionLatch), no leakage (`σ = 0`),
//! no dead zone and unbounded projection, `δ̂_k s_k` is exactly the reversed integral of `Γ φ`
//! (Eq. 9), so the law equals PD plus the reversed integrals of `e` and `e'` with `K_P = K_D Λ`
//! and `K_I = Γ Λ` (Eq. 10). The robustness options (projection, σ-modification, dead zone,
//! a smooth [`SignShape`](crate::SignShape)) trade that equivalence for bounded estimates under noise and unmodelled
//! dynamics.
//!
//! Units for a command in U (A for current, N for force): `m̂` in U·s²/m (kg when U = N; `m / K_t`
//! for a current command), `K_D` in U·s/m, `Λ` in 1/s, `Γ` in U/m, `δ̂` in U.

use crate::{
    ConfigError, DirectionLatch, Law, Limits, Measurement, Output, Period, Real, Reference,
    SignShape, Terms, VelocitySource,
    signal::finite_or,
    validate::{finite, non_negative, positive, product},
};

/// Configuration of [`SlotineLi`], checked once by [`SlotineLi::new`] (which also takes the
/// period the law is sampled at).
///
/// ```
/// use stiction_controllers::SlotineLiConfig;
/// // The paper's actuator driven in current: m̂ = 0.044 kg / 0.8 N/A.
/// let config = SlotineLiConfig {
///     projection: stiction_controllers::Limits::new(0.0, 2.0).unwrap(), // A
///     ..SlotineLiConfig::new(0.044 / 0.8, 25.0, 100.0, 500.0)
/// };
/// ```
///
/// In files: `mass_a_s2_per_m`, `kd_a_s_per_m`, `lambda_per_s`, `gamma_a_per_m`,
/// `initial_estimate_a`, `velocity`, `hysteresis_m_s`, `sign` (optional), `projection_a` and
/// `output_limits_a` (each a [`Limits`] table), `leakage_per_s`, `dead_zone_m_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlotineLiConfig<T> {
    /// Mass estimate `m̂`, U·s²/m, `>= 0`.
    pub mass: T,
    /// `K_D`, the sliding-surface gain, U·s/m, `>= 0`.
    pub kd: T,
    /// Sliding-surface bandwidth `Λ`, 1/s, `> 0`.
    pub lambda: T,
    /// Adaptation gain `Γ`, U/m, `>= 0`.
    pub gamma: T,
    /// The friction estimate `δ̂` at start and after a reset, U; must lie within `projection`.
    pub initial_estimate: T,
    /// The velocity whose sign is `sgn(x')`.
    pub velocity: VelocitySource,
    /// Half-width of the direction latch's hysteresis band, m/s, `>= 0` (see [`crate::sign`]).
    pub hysteresis: T,
    /// `None` (the default): `sgn(x')` is the latched direction, `±1`. `Some(shape)`: it is
    /// `shape` applied to the velocity, without memory (the latch and its band are then not
    /// used), e.g. a [`SignShape::BoundaryLayer`] against chattering at rest.
    pub sign: Option<SignShape<T>>,
    /// Bounds the estimate is projected onto after each update, U.
    pub projection: Limits<T>,
    /// σ-modification leakage rate `σ`, 1/s, `>= 0`: pulls the estimate towards zero.
    pub leakage: T,
    /// Dead zone on `|φ|`, m/s, `>= 0`: no adaptation while `|φ|` is at or below it.
    pub dead_zone: T,
    /// Limits of the command, U.
    pub output_limits: Limits<T>,
}

impl<T: Real> SlotineLiConfig<T> {
    /// The paper's law with `m̂`, `K_D`, `Λ` and `Γ`: the latched sign of the command velocity
    /// without hysteresis, no robustness modifications, estimate starting at zero, no limits.
    #[must_use]
    pub fn new(mass: T, kd: T, lambda: T, gamma: T) -> Self {
        Self {
            mass,
            kd,
            lambda,
            gamma,
            initial_estimate: T::zero(),
            velocity: VelocitySource::Command,
            hysteresis: T::zero(),
            sign: None,
            projection: Limits::unbounded(),
            leakage: T::zero(),
            dead_zone: T::zero(),
            output_limits: Limits::unbounded(),
        }
    }

    /// Checks every parameter; the error names the first one that is wrong.
    pub fn validate(self) -> Result<Self, ConfigError> {
        non_negative("mass", self.mass)?;
        non_negative("kd", self.kd)?;
        positive("lambda", self.lambda)?;
        // The proportional gain `K_D Λ` is a product of two parameters: it must be finite too
        // (an overflow names the extreme factor).
        product(("kd", self.kd), ("lambda", self.lambda))?;
        non_negative("gamma", self.gamma)?;
        non_negative("leakage", self.leakage)?;
        non_negative("dead_zone", self.dead_zone)?;
        finite("initial_estimate", self.initial_estimate)?;
        self.projection.check_contains("initial_estimate", self.initial_estimate)?;
        non_negative("hysteresis", self.hysteresis)?;
        if let Some(shape) = self.sign {
            shape.validate()?;
        }
        Ok(self)
    }
}

/// The one-axis Slotine-Li adaptive controller with Coulomb-friction estimation (Eq. 2 with the
/// adaptation law Eq. 8).
///
/// ```
/// use stiction_controllers::{Controller, Measurement, Period, Reference, SlotineLi, SlotineLiConfig};
/// let h = Period::new(1e-3).unwrap();
/// let mut law = SlotineLi::new(SlotineLiConfig::new(0.055, 25.0, 100.0, 500.0), h).unwrap();
/// // Lagging 10 um behind a forward move: the friction estimate grows.
/// let out = law.step(&Reference::new(1e-5, 1e-3, 0.0), &Measurement::new(0.0, 1e-3));
/// assert!(law.estimate() > 0.0);
/// assert_eq!(out.terms.integral, law.estimate()); // δ̂ sgn(x') with sgn = +1
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlotineLi<T> {
    config: SlotineLiConfig<T>,
    period: Period<T>,
    latch: DirectionLatch<T>,
    estimate: T,
    last: Output<T>,
}

impl<T: Real> SlotineLi<T> {
    /// The law for a checked configuration, sampled every `period`.
    pub fn new(config: SlotineLiConfig<T>, period: Period<T>) -> Result<Self, ConfigError> {
        let config = config.validate()?;
        Ok(Self {
            config,
            period,
            latch: DirectionLatch::new(config.velocity, config.hysteresis)?,
            estimate: config.initial_estimate,
            last: Output::default(),
        })
    }

    /// The configuration in use.
    #[must_use]
    pub fn config(&self) -> &SlotineLiConfig<T> {
        &self.config
    }

    /// The period the law was built for.
    #[must_use]
    pub fn period(&self) -> Period<T> {
        self.period
    }

    /// The friction estimate `δ̂`, U (N for a force command, A for a current command).
    #[must_use]
    pub fn estimate(&self) -> T {
        self.estimate
    }

    /// The sign `s_k` for this sample, and the latch state to keep.
    #[inline]
    fn sign(
        &self,
        reference: &Reference<T>,
        measurement: &Measurement<T>,
    ) -> (T, DirectionLatch<T>) {
        let mut latch = self.latch;
        latch.update(reference, measurement);
        let sign = match &self.config.sign {
            Some(shape) => shape.sign(self.config.velocity.select(reference, measurement)),
            None => latch.signum(),
        };
        (sign, latch)
    }

    /// The next estimate `δ̂_k` (Eq. 8, discretised with backward Euler in φ).
    #[inline]
    fn adapt(&self, phi: T, sign: T, period: T) -> T {
        let c = &self.config;
        let driving = if phi.abs() > c.dead_zone { c.gamma * phi * sign } else { T::zero() };
        c.projection.clamp(self.estimate + period * (driving - c.leakage * self.estimate))
    }
}

impl<T: Real> Law for SlotineLi<T> {
    type Scalar = T;

    fn last(&self) -> Output<T> {
        self.last
    }

    fn sample(&mut self, r: &Reference<T>, m: &Measurement<T>) -> Output<T> {
        let c = &self.config;
        let error = r.position - m.position;
        let error_rate = r.velocity - m.velocity;
        let phi = error_rate + c.lambda * error;
        let (sign, latch) = self.sign(r, m);
        // An estimate that would overflow restarts from its initial value (`Output::recovered`).
        let mut recovered = false;
        let estimate = finite_or(
            self.adapt(phi, sign, self.period.seconds()),
            c.initial_estimate,
            &mut recovered,
        );
        let terms = Terms {
            proportional: c.kd * c.lambda * error,
            integral: estimate * sign,
            derivative: c.kd * error_rate,
            feedforward: c.mass * (r.acceleration + c.lambda * error_rate),
        };
        self.latch = latch;
        self.estimate = estimate;
        self.last =
            Output::limited(terms, terms.sum(), &c.output_limits, self.last.command, recovered);
        self.last
    }

    fn clear(&mut self) {
        self.latch.reset();
        self.estimate = self.config.initial_estimate;
        self.last = Output::default();
    }
}
