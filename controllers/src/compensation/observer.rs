//! The disturbance observer of Ohnishi et al. ([`DisturbanceObserver`]).

use crate::{
    ConfigError, Limits, Measurement, Period, Real, Reference,
    compensation::{Sampled, force_constant, observed::Observed},
    validate::positive,
};

/// Configuration of [`DisturbanceObserver`], checked once by [`DisturbanceObserver::new`].
///
/// In files: `mass_kg`, `force_constant_n_per_a`, `bandwidth_rad_s`, `estimate_limits_n` (a
/// [`Limits`](crate::Limits) table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisturbanceObserverConfig<T> {
    /// Nominal moving mass `M_n`, kg, `> 0`.
    pub mass: T,
    /// Nominal force constant `K_t`, N/U (N/A for a current command), `> 0`.
    pub force_constant: T,
    /// Bandwidth `g` of the filter `Q(s) = g / (s + g)`, rad/s, `> 0`.
    pub bandwidth: T,
    /// Bounds of the estimate `d̂`, N (unbounded by default).
    pub estimate_limits: Limits<T>,
}

impl<T: Real> DisturbanceObserverConfig<T> {
    /// An observer of mass `M_n` (kg) and force constant `K_t` (N/U) with bandwidth `g` (rad/s),
    /// its estimate unbounded.
    #[must_use]
    pub fn new(mass: T, force_constant: T, bandwidth: T) -> Self {
        Self { mass, force_constant, bandwidth, estimate_limits: Limits::unbounded() }
    }

    /// Checks every parameter; the error names the first one that is wrong.
    pub fn validate(self) -> Result<Self, ConfigError> {
        positive("mass", self.mass)?;
        force_constant(self.force_constant)?;
        positive("bandwidth", self.bandwidth)?;
        Ok(self)
    }
}

/// The disturbance observer of Ohnishi et al.: estimate every force the nominal model does not
/// explain, low-pass filtered, and cancel it.
///
/// The axis obeys `M x'' = K_t u - d`, where `d` collects friction, load and model error. The
/// observer inverts the nominal model (mass `M_n`, force constant `K_t`) and filters the result
/// with `Q(s) = g / (s + g)`:
///
/// ```text
/// d̂ = Q(s) (K_t u - M_n x'')
/// ```
///
/// Implemented from velocity, without differentiating twice: per sample `k` with period `h`,
/// the command `u_{k-1}` held over the last period and the velocities at both ends,
///
/// ```text
/// d_k = K_t u_{k-1} - M_n (x'_k - x'_{k-1}) / h      (the force the last period's motion needed)
/// d̂_k = a d̂_{k-1} + (1 - a) d_k,   a = exp(-g h)     (Q(s) discretised exactly for d held)
/// u_c = d̂_k / K_t
/// ```
///
/// With the nominal model exact, a constant disturbance `D` gives `d_k = D` at every sample, so
/// `d̂` follows `D (1 - exp(-g t))`: the continuous first-order response, sampled. The bandwidth
/// `g` sets how fast friction is learnt after a reversal, and how much of the velocity noise
/// (amplified by `M_n / h` in `d_k`) reaches the command.
///
/// ```
/// use stiction_controllers::*;
/// let config = DisturbanceObserverConfig::new(0.044, 0.8, 300.0); // kg, N/A, rad/s
/// let mut dob = DisturbanceObserver::new(config, Period::new(1e-3)?)?;
/// let r = Reference::setpoint(0.0);
/// // 0.5 A applied and the axis does not accelerate: 0.4 N of friction is holding it.
/// dob.compensate(&r, &Measurement::new(0.0, 0.0), 0.5);
/// dob.compensate(&r, &Measurement::new(0.0, 0.0), 0.5);
/// let expected = 0.4 * (1.0 - (-300.0_f64 * 1e-3).exp());
/// assert!((dob.estimate() - expected).abs() < 1e-12);
/// # Ok::<(), ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisturbanceObserver<T> {
    config: DisturbanceObserverConfig<T>,
    /// The period the observer is sampled at, s.
    period: T,
    /// `a = exp(-g h)` for that period.
    pole: T,
    observed: Observed<Estimate<T>, T>,
}

/// The observer's dynamic state.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Estimate<T> {
    /// The last finite velocity, m/s; `None` after a reset.
    previous_velocity: Option<T>,
    /// The disturbance estimate `d̂`, N.
    estimate: T,
}

impl<T: Real> Estimate<T> {
    /// As after a reset: no velocity to difference, no disturbance estimated.
    fn initial() -> Self {
        Self { previous_velocity: None, estimate: T::zero() }
    }
}

impl<T: Real> DisturbanceObserver<T> {
    /// The observer for a checked configuration, sampled every `period`.
    pub fn new(
        config: DisturbanceObserverConfig<T>,
        period: Period<T>,
    ) -> Result<Self, ConfigError> {
        let config = config.validate()?;
        let period = period.seconds();
        Ok(Self {
            config,
            period,
            pole: (-config.bandwidth * period).exp(),
            observed: Observed::new(Estimate::initial()),
        })
    }

    /// The configuration in use.
    #[must_use]
    pub fn config(&self) -> &DisturbanceObserverConfig<T> {
        &self.config
    }

    /// The disturbance estimate `d̂`, N (positive: a force pushing against positive motion).
    #[must_use]
    pub fn estimate(&self) -> T {
        self.observed.state.estimate
    }
}

impl<T: Real> Sampled for DisturbanceObserver<T> {
    type Scalar = T;

    fn sample(&mut self, _reference: &Reference<T>, measurement: &Measurement<T>, applied: T) -> T {
        let c = &self.config;
        let velocity = measurement.velocity;
        let state = self.observed.state;
        let estimate = match state.previous_velocity {
            // The first sample has no velocity change to attribute yet.
            None => state.estimate,
            Some(previous) => {
                let needed =
                    c.force_constant * applied - c.mass * (velocity - previous) / self.period;
                c.estimate_limits
                    .clamp(self.pole * state.estimate + (T::one() - self.pole) * needed)
            }
        };
        let command = estimate / c.force_constant;
        let finite = estimate.is_finite() && command.is_finite();
        let next = Estimate { previous_velocity: Some(velocity), estimate };
        self.observed.commit(finite, next, command, Estimate::initial())
    }

    fn last(&self) -> T {
        self.observed.last
    }

    fn clear(&mut self) {
        self.observed = Observed::new(Estimate::initial());
    }

    fn restarted(&self) -> bool {
        self.observed.recovered
    }
}
