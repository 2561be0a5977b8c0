//! Which way an axis moves: the sign `sgn(x')` that the reversed integral and the adaptive law use.
//!
//! The paper's discrete rule (Eq. 13) flips when `x'(k) x'(k-1) < 0`. Taken literally it misses a
//! reversal that passes through an exact zero (`+, 0, -` never gives a negative product), and a
//! noisy measured velocity flips it many times per reversal. This module replaces the product test
//! with a latched direction:
//!
//! - the direction changes only when the velocity is strictly beyond the band on the opposite side
//!   (`v < -band` while positive, `v > band` while negative);
//! - a velocity inside the band, an exact zero included, keeps the last direction, however long it
//!   dwells there;
//! - the direction starts (and resets to) positive, so a first motion in the negative direction is a
//!   reversal like any other. This keeps the sign sequence `s_k` a plain `±1` sequence, for which
//!   Eq. 13's recursion equals `s_k Σ_{j<=k} s_j e_j` exactly.
//!
//! So one physical reversal gives exactly one flip, as long as the noise on the chosen velocity
//! stays inside the band.

use crate::{
    ConfigError, Measurement, Real, Reference,
    validate::{non_negative, positive},
};

/// The velocity whose sign decides the direction of motion.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum SignSource<T> {
    /// The reference (command) velocity `x_d'`: noise-free, and the paper's choice for its
    /// experiments (Section 6). The default.
    #[default]
    CommandVelocity,
    /// The command velocity with a hysteresis band (m/s): use it when the command dwells at
    /// rest and its velocity there is not exactly zero (an interpolated command can leave
    /// residues of rounding size, or of the interpolation error when a move ends between two
    /// coarse samples), which the exact [`SignSource::CommandVelocity`] would read as reversals.
    CommandWithHysteresis {
        /// Half-width of the dead band, m/s, `>= 0`; above the command's residue at rest.
        band: T,
    },
    /// The measured velocity `x'`, as in the derivation (Eqs. 2-11). Noise makes it chatter near
    /// zero; prefer [`SignSource::MeasuredWithHysteresis`] on real sensors.
    MeasuredVelocity,
    /// The measured velocity with a hysteresis band (m/s): the direction changes only once the
    /// velocity has crossed to beyond `band` on the other side.
    MeasuredWithHysteresis {
        /// Half-width of the dead band, m/s, `>= 0`. Choose it above the velocity noise.
        band: T,
    },
}

impl<T: Real> SignSource<T> {
    /// Checks the band of the hysteresis variants.
    pub fn validate(self) -> Result<Self, ConfigError> {
        if let Self::CommandWithHysteresis { band } | Self::MeasuredWithHysteresis { band } = self {
            non_negative("band", band)?;
        }
        Ok(self)
    }

    /// The velocity this source watches, and the band around zero it ignores.
    #[inline]
    pub(crate) fn velocity_and_band(
        &self,
        reference: &Reference<T>,
        measurement: &Measurement<T>,
    ) -> (T, T) {
        match *self {
            Self::CommandVelocity => (reference.velocity, T::zero()),
            Self::CommandWithHysteresis { band } => (reference.velocity, band),
            Self::MeasuredVelocity => (measurement.velocity, T::zero()),
            Self::MeasuredWithHysteresis { band } => (measurement.velocity, band),
        }
    }
}

/// A direction of motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Moving towards positive positions.
    Positive,
    /// Moving towards negative positions.
    Negative,
}

impl Direction {
    /// `+1` or `-1`.
    #[inline]
    #[must_use]
    pub fn signum<T: Real>(self) -> T {
        match self {
            Self::Positive => T::one(),
            Self::Negative => -T::one(),
        }
    }
}

/// The latched direction of motion, as described in the [module docs](self).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectionLatch<T> {
    source: SignSource<T>,
    direction: Direction,
}

impl<T: Real> DirectionLatch<T> {
    /// A latch watching `source`, starting in the positive direction.
    pub fn new(source: SignSource<T>) -> Result<Self, ConfigError> {
        Ok(Self { source: source.validate()?, direction: Direction::Positive })
    }

    /// The velocity source this latch watches.
    #[must_use]
    pub fn source(&self) -> SignSource<T> {
        self.source
    }

    /// The current direction.
    #[must_use]
    pub fn direction(&self) -> Direction {
        self.direction
    }

    /// `sgn(x')` as used by the laws: `+1` or `-1`.
    #[inline]
    #[must_use]
    pub fn signum(&self) -> T {
        self.direction.signum()
    }

    /// Feeds one sample; returns `true` when the direction reversed.
    #[inline]
    pub fn update(&mut self, reference: &Reference<T>, measurement: &Measurement<T>) -> bool {
        let (velocity, band) = self.source.velocity_and_band(reference, measurement);
        let seen = if velocity > band {
            Direction::Positive
        } else if velocity < -band {
            Direction::Negative
        } else {
            return false;
        };
        let flipped = self.direction != seen;
        self.direction = seen;
        flipped
    }

    /// Back to the positive direction.
    pub fn reset(&mut self) {
        self.direction = Direction::Positive;
    }
}

/// A smooth stand-in for `sgn(v)`: `v / width` saturated to `[-1, 1]` (a boundary layer of
/// half-width `width`, m/s).
///
/// Used by the adaptive laws to avoid the chattering a hard sign causes at rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryLayer<T> {
    width: T,
}

impl<T: Real> BoundaryLayer<T> {
    /// A boundary layer of half-width `width` (m/s, `> 0`).
    pub fn new(width: T) -> Result<Self, ConfigError> {
        positive("boundary_layer", width).map(|width| Self { width })
    }

    /// `clamp(v / width, -1, 1)`.
    #[inline]
    #[must_use]
    pub fn sign(&self, velocity: T) -> T {
        let s = velocity / self.width;
        if s > T::one() {
            T::one()
        } else if s < -T::one() {
            -T::one()
        } else {
            s
        }
    }
}
