//! The friction of the paper's joints: which model, and what a model-based compensator assumes.

use stiction_controllers::FrictionMap;
use stiction_plants::{Bristles, Friction, FrictionKind};

use crate::Error;
use stiction_simulation::Axis;

/// The paper's axis ([`actuator`](super::actuator)) with the `kind` preset at Coulomb level
/// `coulomb` (N) ([`FrictionKind::build`]).
///
/// # Errors
/// An invalid level (negative or not finite).
pub fn axis(kind: FrictionKind, coulomb: f64) -> Result<Axis, Error> {
    let drive = stiction_plants::DriveConfig::paper();
    Ok(Axis { actuator: super::actuator(), friction: kind.build(coulomb)?, drive })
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
    /// The nominal friction of `kind` at Coulomb level `coulomb` (N): that of its preset model.
    ///
    /// # Errors
    /// An invalid level (negative or not finite).
    pub fn of(kind: FrictionKind, coulomb: f64) -> Result<Self, Error> {
        Ok(Self::of_model(&kind.build(coulomb)?))
    }

    /// The friction a compensator assumes for a joint with `friction`: its static (or
    /// steady-state) map, and the bristle parameters of the LuGre model, or for any other
    /// model those of the LuGre preset at its Coulomb level.
    #[must_use]
    pub fn of_model(friction: &Friction<f64>) -> Self {
        let s = friction.steady_state();
        let map = FrictionMap::stribeck(s.coulomb, s.stiction, s.stribeck_velocity, s.viscous);
        let bristles = friction.bristles().unwrap_or_else(|| Bristles::paper(friction.coulomb()));
        Self { map, stiffness: bristles.stiffness, damping: bristles.damping }
    }
}
