//! The coverage of the fitted curve's band over the coverage suite's logs
//! (`tests/coverage_suite/mod.rs`): at every speed of every reported curve (each direction's),
//! whether the true curve lies within two reported standard errors of the fitted one. Shared by
//! the test (`tests/band_coverage.rs`) and the example (`examples/band_coverage.rs`).

use stiction_identification::{Direction, Report};
use stiction_plants::StribeckConfig;

use super::coverage::Case;

/// The band's counts over a range of the suite's logs.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Band {
    /// Logs identified.
    pub logs: usize,
    /// Of those, the logs whose report has no curve (the map not determined).
    pub without_curve: usize,
    /// Curves reported (one per direction that slid).
    pub curves: usize,
    /// Their grid points.
    pub points: usize,
    /// Grid points whose true force lies within two standard errors of the fitted one.
    pub within_2: usize,
    /// Logs whose recording or identification failed.
    pub failed: usize,
}

impl Band {
    /// The fraction of grid points within the band (1 when there are none).
    #[must_use]
    pub fn fraction(&self) -> f64 {
        if self.points == 0 { 1.0 } else { self.within_2 as f64 / self.points as f64 }
    }
}

/// The true friction force (N) opposing motion at speed `v` (m/s): the suite's axes are
/// symmetric.
#[must_use]
pub fn truth(f: &StribeckConfig<f64>, v: f64) -> f64 {
    let decay = (-(v / f.stribeck_velocity).powf(f.exponent)).exp();
    f.coulomb + (f.stiction - f.coulomb) * decay + f.viscous * v
}

/// Grid points of `report`'s curves, and those within two standard errors of `friction`'s.
#[must_use]
pub fn count(report: &Report, friction: &StribeckConfig<f64>) -> (usize, usize, usize) {
    let (mut curves, mut points, mut within) = (0, 0, 0);
    for d in Direction::BOTH {
        let Some(c) = report.curve.get(d) else { continue };
        curves += 1;
        for ((&v, &f), &s) in c.speeds_m_s.iter().zip(&c.force_n).zip(&c.std_error_n) {
            points += 1;
            within += usize::from((f - truth(friction, v)).abs() <= 2.0 * s);
        }
    }
    (curves, points, within)
}

/// The band's counts over `seeds` (in parallel; each log seeded by its number).
#[must_use]
pub fn band(seeds: std::ops::Range<u64>) -> Band {
    use rayon::prelude::*;
    let outcomes: Vec<Option<(usize, usize, usize)>> = seeds
        .into_par_iter()
        .map(|seed| {
            let case = Case::new(seed);
            let report = case.identified().ok()?;
            Some(count(&report, &case.friction))
        })
        .collect();
    let mut band = Band::default();
    for outcome in outcomes {
        let Some((curves, points, within)) = outcome else {
            band.failed += 1;
            continue;
        };
        band.logs += 1;
        band.without_curve += usize::from(curves == 0);
        band.curves += curves;
        band.points += points;
        band.within_2 += within;
    }
    band
}

/// The band's figure as the example prints it (and the README shows it).
#[must_use]
pub fn render(band: &Band) -> Vec<String> {
    vec![format!(
        "Within two standard errors of the fitted curve: the true curve at {:.1} % of {} grid \
         points ({} curves of {} logs; {} logs without a curve, {} refused).",
        100.0 * band.fraction(),
        band.points,
        band.curves,
        band.logs - band.without_curve,
        band.without_curve,
        band.failed
    )]
}
