//! [`AnyCompensator`]: the four compensators behind one type.

use super::{DisturbanceObserver, Dither, FrictionFeedforward, LuGreObserver, Sampled};
use crate::{Measurement, Real, Reference};

/// Any of the crate's four compensators, chosen at run time, as one [`Compensator`].
///
/// For code that picks its compensator from an option or a file and still wants one concrete
/// type (one array of laws, one closed loop, no allocation): `Compensated<T, Pid<T>,
/// AnyCompensator<T>>` is every PID-plus-compensator law. Each sample it runs the compensator it
/// holds exactly as that compensator runs alone, bit for bit, and the rule of the skipped sample
/// is the same one every compensator applies.
///
/// ```
/// use stiction_controllers::*;
///
/// let map = FrictionMap::coulomb(0.4, 0.0); // F_c in N, F_v in N s/m
/// let h = Period::new(1e-3)?;
/// let mut compensators: [AnyCompensator<f64>; 2] = [
///     FrictionFeedforward::new(FeedforwardConfig::new(map, 0.8))?.into(), // K_t, N/A
///     Dither::new(DitherConfig::new(0.2, 250.0), h)?.into(),             // 0.2 A at 250 Hz
/// ];
/// let moving = (Reference::new(0.0, 1e-3, 0.0), Measurement::new(0.0, 1e-3));
/// let first: Vec<f64> =
///     compensators.iter_mut().map(|k| k.compensate(&moving.0, &moving.1, 0.0)).collect();
/// // 0.4 N / 0.8 N/A of feed-forward; the dither starts at phase 0.
/// assert_eq!(first, [0.5, 0.0]);
/// assert_eq!(compensators[0].name(), "friction-feedforward");
/// # Ok::<(), ConfigError>(())
/// ```
///
/// [`Compensator`]: super::Compensator
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyCompensator<T> {
    /// A [`FrictionFeedforward`].
    FrictionFeedforward(FrictionFeedforward<T>),
    /// A [`DisturbanceObserver`].
    DisturbanceObserver(DisturbanceObserver<T>),
    /// A [`LuGreObserver`].
    LuGreObserver(LuGreObserver<T>),
    /// A [`Dither`].
    Dither(Dither<T>),
}

/// `$body` with `$k` bound to the compensator `$self` holds, whichever it is.
macro_rules! dispatch {
    ($self:expr, $k:ident => $body:expr) => {
        match $self {
            AnyCompensator::FrictionFeedforward($k) => $body,
            AnyCompensator::DisturbanceObserver($k) => $body,
            AnyCompensator::LuGreObserver($k) => $body,
            AnyCompensator::Dither($k) => $body,
        }
    };
}

impl<T> AnyCompensator<T> {
    /// The kind of compensator held, as its type is named in kebab case
    /// (`"friction-feedforward"`, `"disturbance-observer"`, `"lugre-observer"`, `"dither"`):
    /// a short name for tables and options.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::FrictionFeedforward(_) => "friction-feedforward",
            Self::DisturbanceObserver(_) => "disturbance-observer",
            Self::LuGreObserver(_) => "lugre-observer",
            Self::Dither(_) => "dither",
        }
    }
}

// Through `Sampled`, not `Compensator`, so that the rule of the skipped sample stays in the one
// `Compensator` implementation for every `Sampled` and is applied once, not once per layer.
impl<T: Real> Sampled for AnyCompensator<T> {
    type Scalar = T;

    #[inline]
    fn last(&self) -> T {
        dispatch!(self, k => Sampled::last(k))
    }

    #[inline]
    fn sample(&mut self, r: &Reference<T>, m: &Measurement<T>, applied: T) -> T {
        dispatch!(self, k => Sampled::sample(k, r, m, applied))
    }

    fn clear(&mut self) {
        dispatch!(self, k => Sampled::clear(k));
    }

    fn restarted(&self) -> bool {
        dispatch!(self, k => Sampled::restarted(k))
    }
}

macro_rules! from_each {
    ($($variant:ident),*) => {
        $(
            impl<T> From<$variant<T>> for AnyCompensator<T> {
                fn from(compensator: $variant<T>) -> Self {
                    Self::$variant(compensator)
                }
            }
        )*
    };
}

from_each!(FrictionFeedforward, DisturbanceObserver, LuGreObserver, Dither);
