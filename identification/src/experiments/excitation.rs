//! A second excitation for identification, unlike the project's own experiment: a sum of sines,
//! the kind of recording a user's own controller makes.

use stiction_core::ConfigError;
use stiction_core::validate::{derived, finite};
use stiction_trajectories::{Sample, Sine, Trajectory};

/// `x(t) = offset + Σ a_k sin(2π t / T_k)`, each sine ramped in from rest over its own period
/// (the trajectories crate's [`Sine`]), so the axis starts at rest at `offset`. It moves both
/// ways, through every speed up to its peak, and slowly through each reversal.
#[derive(Debug, Clone, PartialEq)]
pub struct SumOfSines {
    offset: f64,
    sines: Vec<Sine<f64>>,
}

impl SumOfSines {
    /// The sum of the sines of `(amplitude m, period s)` about `offset` (m).
    ///
    /// # Errors
    /// A non-finite `offset`; a sine's invalid `amplitude` or `period` (as [`Sine`] names
    /// them); a sum whose peak `|offset| + Σ |a_k|` is not finite (`amplitude`).
    pub fn new(offset: f64, components: &[(f64, f64)]) -> Result<Self, ConfigError> {
        let offset = finite("offset", offset)?;
        let sines = components
            .iter()
            .map(|&(amplitude, period)| Sine::builder(amplitude, period).build())
            .collect::<Result<Vec<_>, _>>()?;
        let peak = sines.iter().map(|s| s.amplitude().abs()).sum::<f64>() + offset.abs();
        derived("amplitude", offset, peak)?;
        Ok(Self { offset, sines })
    }

    /// Three sines for the paper's axis: 1 mm at 4 s, 0.5 mm at 1.3 s and 0.2 mm at 0.31 s
    /// (incommensurate periods, within ±1.7 mm, up to about 8 mm/s), about 0.
    #[must_use]
    pub fn paper_axis() -> Self {
        Self::new(0.0, &[(1e-3, 4.0), (0.5e-3, 1.3), (0.2e-3, 0.31)]).expect("the preset is valid")
    }

    /// The centre, m.
    #[must_use]
    pub fn offset(&self) -> f64 {
        self.offset
    }
}

impl Trajectory for SumOfSines {
    type Scalar = f64;
    type Point = f64;

    fn sample(&self, t: f64) -> Sample<f64> {
        self.sines.iter().map(|s| s.sample(t)).fold(Sample::rest(self.offset), |sum, s| Sample {
            position: sum.position + s.position,
            velocity: sum.velocity + s.velocity,
            acceleration: sum.acceleration + s.acceleration,
        })
    }

    fn duration(&self) -> Option<f64> {
        None
    }
}
