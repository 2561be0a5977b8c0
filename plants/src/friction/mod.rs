//! Friction models behind one trait.
//!
//! Sign convention: the friction force `F` opposes motion, and the actuator obeys
//! `m x'' = F_applied - F - b x'`. Static maps ([`Coulomb`], [`Stribeck`]) are set-valued at zero
//! velocity and get an exact stick/slip treatment from the integrator; [`Karnopp`] replaces that
//! with a velocity band; [`Dahl`] and [`LuGre`] stick through their bristle state.

mod bristle;
mod coulomb;
mod dahl;
mod karnopp;
mod lugre;
mod stribeck;

pub use coulomb::{Coulomb, CoulombConfig};
pub use dahl::{Dahl, DahlConfig};
pub use karnopp::{Karnopp, KarnoppConfig};
pub use lugre::{LuGre, LuGreConfig};
pub use stribeck::{Stribeck, StribeckConfig};

use crate::Real;
use crate::actuator::{ActuatorConfig, State};
use crate::integrate;

/// Presliding length `F_c / sigma_0` (m) of the crate's bristle presets: that of the published
/// LuGre example (1 N / 1e5 N/m).
const PRESLIDING_LENGTH: f64 = 1e-5;

/// How a model behaves at zero velocity, which selects the integration scheme.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stiction<T> {
    /// A static map, set-valued at `v = 0`. The integrator locates every zero crossing of the
    /// velocity inside a sub-step; at rest the mass stays exactly at rest while
    /// `|applied| <= breakaway` (N) and slides when it is larger.
    Exact {
        /// The breakaway force `F_s` (N).
        breakaway: T,
    },
    /// Karnopp's band: a velocity with `|v| < half_width` (m/s) counts as zero; the contact holds
    /// (velocity reset to exactly zero) while `|applied| <= breakaway` (N).
    Band {
        /// The band's half-width (m/s).
        half_width: T,
        /// The breakaway force `F_s` (N).
        breakaway: T,
    },
    /// A dynamic (bristle) model whose force is continuous in velocity; sticking is presliding
    /// in the state, advanced by [`FrictionModel::advance`].
    Bristles,
}

/// A friction model: a force law, possibly with internal state.
///
/// Implementations must keep `force` and `advance` free of panics and allocation, and return
/// finite values for finite inputs.
pub trait FrictionModel<T: Real> {
    /// The friction force (N), opposing motion, at `velocity` (m/s) from the current state.
    ///
    /// `applied` (N) is the sum of the other forces on the mass; only sticking models use it: at
    /// zero velocity (or inside Karnopp's band) a static map returns `applied` clamped to
    /// `+-F_s`, the force that holds the mass.
    fn force(&self, velocity: T, applied: T) -> T;

    /// How the model sticks, which selects the integration scheme (see [`Stiction`]).
    fn stiction(&self) -> Stiction<T>;

    /// Advances the internal state over `dt` (s, `> 0`) with `velocity` (m/s) held and returns
    /// the mean friction force (N) over that interval.
    ///
    /// Called once per sub-step, only for [`Stiction::Bristles`] models; the default (for
    /// stateless maps) is `force(velocity, 0)`.
    fn advance(&mut self, velocity: T, dt: T) -> T {
        let _ = dt;
        self.force(velocity, T::zero())
    }

    /// Returns the internal state to its initial value (relaxed bristles).
    fn reset(&mut self) {}

    /// Advances `state` by one control period of `config` under the constant `applied` force
    /// (N), with the crate's scheme for this model's [`Stiction`].
    ///
    /// An implementation hook, not an extension point: keep the provided method. A wrapper
    /// around other models forwards it to the wrapped one, as [`Friction`] does, so that the
    /// whole period runs monomorphised on the concrete model instead of dispatching on every
    /// force evaluation.
    #[doc(hidden)]
    #[inline]
    fn integrate_period(&mut self, state: &mut State<T>, config: &ActuatorConfig<T>, applied: T) {
        integrate::period(state, self, config, applied);
    }

    /// The longest integration sub-step (s) the model supports on a mass of `mass` (kg) with
    /// additional viscous `damping` (N s/m); `None` when there is no limit.
    /// [`Actuator::new`](crate::Actuator::new) rejects longer sub-steps.
    fn max_substep(&self, mass: T, damping: T) -> Option<T> {
        damping_limit(mass, damping)
    }
}

/// The sub-step limit `m / c` of a total viscous coefficient `c` (N s/m) on `mass` (kg): it keeps
/// the explicit treatment of damping well inside its stability region (`c h / m < 2`).
fn damping_limit<T: Real>(mass: T, c: T) -> Option<T> {
    (c > T::zero()).then(|| mass / c)
}

/// The sub-step limit of a bristle model of `stiffness` (N/m) on `mass` (kg) with total damping
/// `c` (N s/m): `omega h <= 1` with `omega = sqrt(stiffness / mass)`, and the damping limit.
fn bristle_limit<T: Real>(mass: T, stiffness: T, c: T) -> Option<T> {
    let oscillation = (mass / stiffness).sqrt();
    Some(damping_limit(mass, c).map_or(oscillation, |d| d.min(oscillation)))
}

/// Any of the crate's friction models, for choosing one at run time or mixing models in one
/// [`Axes`](crate::Axes) bundle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Friction<T> {
    /// [`Coulomb`] plus viscous.
    Coulomb(Coulomb<T>),
    /// The [`Stribeck`] map.
    Stribeck(Stribeck<T>),
    /// [`Karnopp`]'s stick band.
    Karnopp(Karnopp<T>),
    /// [`Dahl`]'s bristle model.
    Dahl(Dahl<T>),
    /// The [`LuGre`] bristle model.
    LuGre(LuGre<T>),
}

macro_rules! dispatch {
    ($self:expr, $model:ident => $body:expr) => {
        match $self {
            Friction::Coulomb($model) => $body,
            Friction::Stribeck($model) => $body,
            Friction::Karnopp($model) => $body,
            Friction::Dahl($model) => $body,
            Friction::LuGre($model) => $body,
        }
    };
}

impl<T: Real> FrictionModel<T> for Friction<T> {
    #[inline]
    fn force(&self, velocity: T, applied: T) -> T {
        dispatch!(self, m => m.force(velocity, applied))
    }

    fn stiction(&self) -> Stiction<T> {
        dispatch!(self, m => m.stiction())
    }

    #[inline]
    fn advance(&mut self, velocity: T, dt: T) -> T {
        dispatch!(self, m => m.advance(velocity, dt))
    }

    fn reset(&mut self) {
        dispatch!(self, m => m.reset());
    }

    #[inline]
    fn integrate_period(&mut self, state: &mut State<T>, config: &ActuatorConfig<T>, applied: T) {
        dispatch!(self, m => m.integrate_period(state, config, applied));
    }

    fn max_substep(&self, mass: T, damping: T) -> Option<T> {
        dispatch!(self, m => m.max_substep(mass, damping))
    }
}

macro_rules! from_model {
    ($($variant:ident),*) => {$(
        impl<T> From<$variant<T>> for Friction<T> {
            fn from(model: $variant<T>) -> Self {
                Friction::$variant(model)
            }
        }
    )*};
}

from_model!(Coulomb, Stribeck, Karnopp, Dahl, LuGre);
