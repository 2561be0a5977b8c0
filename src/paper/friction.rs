//! The friction of the paper's joints: which model, and what a model-based compensator assumes.

use serde::Serialize;
use stiction_controllers::FrictionMap;
use stiction_plants::{CoulombConfig, Friction, KarnoppConfig, LuGreConfig, StribeckConfig};

use crate::Error;

/// The friction model of every joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FrictionKind {
    /// Coulomb plus viscous friction, no stiction (`F_s = F_c`).
    Coulomb,
    /// The Stribeck map with `F_s = 1.5 F_c`, exact stick-slip at zero velocity.
    Stribeck,
    /// The same map inside Karnopp's stick band.
    Karnopp,
    /// LuGre with the same steady-state map: presliding, frictional lag.
    LuGre,
}

impl FrictionKind {
    /// Every model, for sweeps.
    pub const ALL: [Self; 4] = [Self::Coulomb, Self::Stribeck, Self::Karnopp, Self::LuGre];

    /// The model at Coulomb level `coulomb` (N), with this crate's presets for the other
    /// parameters (see each config's `paper` constructor in `stiction-plants`).
    ///
    /// # Errors
    /// An invalid level (negative or not finite).
    pub fn build(self, coulomb: f64) -> Result<Friction<f64>, Error> {
        Ok(match self {
            Self::Coulomb => CoulombConfig::paper(coulomb).build()?.into(),
            Self::Stribeck => StribeckConfig::paper(coulomb).build()?.into(),
            Self::Karnopp => KarnoppConfig::paper(coulomb).build()?.into(),
            Self::LuGre => LuGreConfig::paper(coulomb).build()?.into(),
        })
    }
}

/// The friction a model-based compensator assumes for a joint: the plant's friction kind at its
/// nominal level, from the same presets the plants are built with (`stiction-plants`' `paper`
/// constructors).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NominalFriction {
    /// The static map: Coulomb plus viscous for [`FrictionKind::Coulomb`], the Stribeck map for
    /// Stribeck and Karnopp, LuGre's steady state for LuGre (all with the Stribeck exponent 2 of
    /// the presets).
    pub map: FrictionMap<f64>,
    /// Bristle stiffness `σ₀` the LuGre observer assumes, N/m: the LuGre preset's at this level
    /// (10 µm of presliding at `F_c`) for every kind.
    pub stiffness: f64,
    /// Bristle damping `σ₁` the LuGre observer assumes, N·s/m: the LuGre preset's.
    pub damping: f64,
}

impl NominalFriction {
    /// The nominal friction of `kind` at Coulomb level `coulomb` (N).
    #[must_use]
    pub fn of(kind: FrictionKind, coulomb: f64) -> Self {
        let lugre = LuGreConfig::<f64>::paper(coulomb);
        let map = match kind {
            FrictionKind::Coulomb => {
                let c = CoulombConfig::<f64>::paper(coulomb);
                FrictionMap::coulomb(c.coulomb, c.viscous)
            }
            FrictionKind::Stribeck | FrictionKind::Karnopp => {
                let s = StribeckConfig::<f64>::paper(coulomb);
                FrictionMap::stribeck(s.coulomb, s.stiction, s.stribeck_velocity, s.viscous)
            }
            FrictionKind::LuGre => FrictionMap::stribeck(
                lugre.coulomb,
                lugre.stiction,
                lugre.stribeck_velocity,
                lugre.viscous,
            ),
        };
        Self { map, stiffness: lugre.stiffness, damping: lugre.damping }
    }
}
