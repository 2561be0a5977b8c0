//! The static friction map the model-based compensators assume, which velocity they evaluate it
//! at, and how they shape its sign near zero.

use crate::{
    ConfigError, ErrorKind, Measurement, Real, Reference,
    validate::{non_negative, positive},
};

/// A static friction map (N) with the Stribeck effect and viscous friction:
///
/// ```text
/// F(v) = g(v) s(v) + F_v v,     g(v) = F_c + (F_s - F_c) exp(-(v / v_s)²)
/// ```
///
/// where `s(v)` is the sign as shaped by a [`SignShape`]. With `F_s = F_c` it is Coulomb plus
/// viscous friction ([`FrictionMap::coulomb`]); `g(v)` is also the steady-state level of the
/// LuGre model.
///
/// ```
/// use stiction_controllers::FrictionMap;
/// // The paper's coil at 0.4 N: breakaway 0.6 N, Stribeck velocity 1 mm/s, 0.16 N s/m viscous.
/// let map = FrictionMap::stribeck(0.4_f64, 0.6, 1e-3, 0.16).validate().unwrap();
/// assert_eq!(map.level(0.0), 0.6);
/// assert!((map.level(0.01) - 0.4).abs() < 1e-12);
/// assert!(FrictionMap::stribeck(0.4, 0.3, 1e-3, 0.0).validate().is_err()); // F_s < F_c
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionMap<T> {
    /// Coulomb (sliding) level `F_c`, N, `>= 0`.
    pub coulomb: T,
    /// Static (breakaway) level `F_s`, N, `>= coulomb`.
    pub stiction: T,
    /// Stribeck velocity `v_s`, m/s, `> 0`.
    pub stribeck_velocity: T,
    /// Viscous coefficient `F_v`, N·s/m, `>= 0`.
    pub viscous: T,
}

impl<T: Real> FrictionMap<T> {
    /// Coulomb plus viscous friction: `F_c` (N) and `F_v` (N·s/m), no Stribeck effect.
    #[must_use]
    pub fn coulomb(coulomb: T, viscous: T) -> Self {
        Self { coulomb, stiction: coulomb, stribeck_velocity: T::one(), viscous }
    }

    /// The full map: `F_c` (N), `F_s` (N), `v_s` (m/s) and `F_v` (N·s/m).
    #[must_use]
    pub fn stribeck(coulomb: T, stiction: T, stribeck_velocity: T, viscous: T) -> Self {
        Self { coulomb, stiction, stribeck_velocity, viscous }
    }

    /// Checks every parameter; the error names the first one that is wrong.
    pub fn validate(self) -> Result<Self, ConfigError> {
        non_negative("coulomb", self.coulomb)?;
        non_negative("stiction", self.stiction)?;
        if self.stiction < self.coulomb {
            return Err(ConfigError::new("stiction", ErrorKind::OutOfRange));
        }
        positive("stribeck_velocity", self.stribeck_velocity)?;
        non_negative("viscous", self.viscous)?;
        Ok(self)
    }

    /// The level `g(v)`, N, between `F_c` (fast) and `F_s` (at rest).
    #[inline]
    #[must_use]
    pub fn level(&self, velocity: T) -> T {
        if self.stiction > self.coulomb {
            let r = velocity / self.stribeck_velocity;
            self.coulomb + (self.stiction - self.coulomb) * (-r * r).exp()
        } else {
            self.coulomb
        }
    }

    /// The friction force `g(v) sign + F_v v`, N, for a sign in `[-1, 1]` chosen by the caller.
    #[inline]
    #[must_use]
    pub fn force(&self, velocity: T, sign: T) -> T {
        self.level(velocity) * sign + self.viscous * velocity
    }
}

/// How a compensator turns a velocity into the sign `s(v)` of its friction estimate.
///
/// A hard sign cancels Coulomb friction exactly when the velocity it reads is the true one, but
/// flips at once on noise around zero; the smooth shapes trade some compensation at low speed for
/// a continuous command.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum SignShape<T> {
    /// `sgn(v)`: `+1`, `-1`, and `0` at exactly zero (so a dwell of the command adds nothing).
    /// The default.
    #[default]
    Hard,
    /// `tanh(v / width)`, `width` in m/s, `> 0`.
    Tanh {
        /// Velocity scale of the transition, m/s.
        width: T,
    },
    /// `0` while `|v| <= width`, `sgn(v)` beyond: ignores velocity noise below `width` (m/s,
    /// `>= 0`).
    DeadBand {
        /// Half-width of the band, m/s.
        width: T,
    },
}

impl<T: Real> SignShape<T> {
    /// Checks the width.
    pub fn validate(self) -> Result<Self, ConfigError> {
        match self {
            Self::Hard => {}
            Self::Tanh { width } => {
                positive("width", width)?;
            }
            Self::DeadBand { width } => {
                non_negative("width", width)?;
            }
        }
        Ok(self)
    }

    /// `s(v)`, in `[-1, 1]`.
    #[inline]
    #[must_use]
    pub fn sign(&self, velocity: T) -> T {
        match *self {
            Self::Hard => stiction_core::sign(velocity),
            Self::Tanh { width } => (velocity / width).tanh(),
            Self::DeadBand { width } => stiction_core::sign_beyond(velocity, width),
        }
    }
}

/// The velocity a friction model is evaluated at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum VelocitySource {
    /// The command velocity `x_d'`: noise-free, and ahead of the motion (friction is compensated
    /// as the command asks to move, before the axis breaks away). The default.
    #[default]
    Command,
    /// The measured velocity `x'`: the velocity the friction actually depends on, with the
    /// sensor's noise and lag.
    Measured,
}

impl VelocitySource {
    /// The selected velocity, m/s.
    #[inline]
    #[must_use]
    pub fn select<T: Real>(self, reference: &Reference<T>, measurement: &Measurement<T>) -> T {
        match self {
            Self::Command => reference.velocity,
            Self::Measured => measurement.velocity,
        }
    }
}
