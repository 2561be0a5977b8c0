//! Force ripple periodic in position: cogging.

use crate::{ConfigError, Real};
use stiction_core::lit;
use stiction_core::validate::{finite_rate, non_negative, product};

/// Parameters of cogging: a force `-amplitude sin(2 pi x / pitch)` (N) on the motor at its
/// position `x`, whatever the current; its stable detents lie at the whole multiples of the
/// pitch (where it vanishes and pulls back).
///
/// In files: `amplitude_n`, `pitch_m`.
///
/// ```
/// use stiction_plants::CoggingConfig;
///
/// let cogging = CoggingConfig::<f64>::real();
/// // 5 % of the paper's peak force (0.8 N/A * 3 A) at a 2 mm pitch.
/// assert!((cogging.amplitude - 0.05 * 2.4).abs() < 1e-15);
/// assert_eq!(cogging.pitch, 2e-3);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoggingConfig<T> {
    /// The ripple's amplitude (N), `>= 0`.
    pub amplitude: T,
    /// The ripple's period in position (m), `> 0`.
    pub pitch: T,
}

impl<T: Real> CoggingConfig<T> {
    /// The issue's drive: 5 % of the paper's peak force `K_t i_max = 2.4 N` (0.12 N) at a 2 mm
    /// pitch. Iron-core linear motors list cogging of 1 to 5 % of their peak force; an ironless
    /// voice coil has far less, so this is the pessimistic end.
    #[must_use]
    pub fn real() -> Self {
        Self { amplitude: lit(0.12), pitch: lit(2e-3) }
    }

    pub(crate) fn validate(self) -> Result<Self, ConfigError> {
        non_negative("amplitude", self.amplitude)?;
        product(("pitch", finite_rate("pitch", self.pitch)?.recip()), ("pitch", T::two_pi()))?;
        Ok(self)
    }
}

/// Built cogging: the amplitude and the wavenumber.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Cogging<T> {
    amplitude: T,
    /// `2 pi / pitch` (rad/m).
    wavenumber: T,
}

impl<T: Real> Cogging<T> {
    pub(crate) fn new(config: CoggingConfig<T>) -> Result<Self, ConfigError> {
        let config = config.validate()?;
        Ok(Self { amplitude: config.amplitude, wavenumber: T::two_pi() / config.pitch })
    }

    /// The cogging force (N) at `position` (m).
    #[inline]
    pub(crate) fn force(&self, position: T) -> T {
        -self.amplitude * (self.wavenumber * position).sin()
    }
}
