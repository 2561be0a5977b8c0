//! Model-based friction feed-forward ([`FrictionFeedforward`]).

use crate::{
    ConfigError, Measurement, Real, Reference, SignShape, VelocitySource,
    compensation::{FrictionMap, Sampled, force_constant},
    validate::non_negative,
};

/// Configuration of [`FrictionFeedforward`], checked once by [`FrictionFeedforward::new`].
///
/// In files: `friction` (a [`FrictionMap`] table), `mass_kg`, `force_constant_n_per_a`,
/// `velocity`, `sign`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeedforwardConfig<T> {
    /// The friction the axis is assumed to have, N.
    pub friction: FrictionMap<T>,
    /// Mass estimate `m̂` for the inertia term `m̂ x_d''`, kg, `>= 0` (0: friction only).
    pub mass: T,
    /// Force constant `K_t`, N/U (N/A for a current command), `> 0`.
    pub force_constant: T,
    /// The velocity the map is evaluated at.
    pub velocity: VelocitySource,
    /// The sign's shape near zero velocity.
    pub sign: SignShape<T>,
}

impl<T: Real> FeedforwardConfig<T> {
    /// Feed-forward of `friction` through `force_constant` (N/U): command velocity, hard sign, no
    /// inertia term.
    #[must_use]
    pub fn new(friction: FrictionMap<T>, force_constant: T) -> Self {
        Self {
            friction,
            mass: T::zero(),
            force_constant,
            velocity: VelocitySource::Command,
            sign: SignShape::Hard,
        }
    }

    /// Checks every parameter; the error names the first one that is wrong.
    pub fn validate(self) -> Result<Self, ConfigError> {
        // The force constant first: the map's levels are checked divided by it.
        let force_constant = force_constant(self.force_constant)?;
        self.friction.validate_for(force_constant)?;
        non_negative("mass", self.mass)?;
        self.sign.validate()?;
        Ok(self)
    }
}

/// Model-based friction feed-forward: the command that a known friction map (and the moving
/// mass) would need, added before the feedback sees any error.
///
/// ```text
/// u_ff = (m̂ x_d'' + g(v) s(v) + F_v v) / K_t
/// ```
///
/// with `v` the command (default) or measured velocity and `s(v)` a hard or smoothed sign
/// ([`SignShape`]). With an exact model and the command velocity, the feedback only has to handle
/// what the model leaves out; with a wrong one, the mismatch is a disturbance that switches sign at
/// every reversal, exactly like the friction it was meant to cancel.
///
/// ```
/// use stiction_controllers::*;
/// let config = FeedforwardConfig {
///     mass: 0.044, // kg
///     sign: SignShape::Tanh { width: 1e-3 }, // m/s
///     ..FeedforwardConfig::new(FrictionMap::stribeck(0.4, 0.6, 1e-3, 0.16), 0.8)
/// };
/// let mut ff: FrictionFeedforward<f64> = FrictionFeedforward::new(config)?;
/// // Fast and not accelerating: (0.4 N + 0.16 N s/m * 0.05 m/s) / 0.8 N/A.
/// let u = ff.compensate(&Reference::new(0.0, 0.05, 0.0), &Measurement::default(), 0.0);
/// assert!((u - 0.51).abs() < 1e-9);
/// // A dwell of the command adds nothing.
/// assert_eq!(ff.compensate(&Reference::setpoint(0.0), &Measurement::default(), 0.0), 0.0);
/// # Ok::<(), ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionFeedforward<T> {
    config: FeedforwardConfig<T>,
    /// `1 / K_t`, U/N.
    inverse_force_constant: T,
    last: T,
}

impl<T: Real> FrictionFeedforward<T> {
    /// The feed-forward for a checked configuration (a static map: it needs no period).
    pub fn new(config: FeedforwardConfig<T>) -> Result<Self, ConfigError> {
        let config = config.validate()?;
        Ok(Self {
            config,
            inverse_force_constant: T::one() / config.force_constant,
            last: T::zero(),
        })
    }

    /// The configuration in use.
    #[must_use]
    pub fn config(&self) -> &FeedforwardConfig<T> {
        &self.config
    }

    /// The force the model asks for at this sample, N: `m̂ x_d'' + F(v)`.
    #[inline]
    #[must_use]
    pub fn force(&self, reference: &Reference<T>, measurement: &Measurement<T>) -> T {
        let c = &self.config;
        let velocity = c.velocity.select(reference, measurement);
        c.mass * reference.acceleration + c.friction.force(velocity, c.sign.sign(velocity))
    }
}

impl<T: Real> Sampled for FrictionFeedforward<T> {
    type Scalar = T;

    fn sample(&mut self, reference: &Reference<T>, measurement: &Measurement<T>, _applied: T) -> T {
        let command = self.force(reference, measurement) * self.inverse_force_constant;
        if command.is_finite() {
            self.last = command;
        }
        self.last
    }

    fn last(&self) -> T {
        self.last
    }

    fn clear(&mut self) {
        self.last = T::zero();
    }
}
