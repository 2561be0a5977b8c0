//! The fitted curve's band (`Report::curve`) over the coverage suite's 200 logs
//! (`tests/band_suite/mod.rs`): the figure in the crate's README. The goal is that the band of two
//! standard errors holds the true curve at 90 % of the grid points; the README states the
//! measured figure against it, and this test fails when the figure moves.

#[path = "coverage_suite/mod.rs"]
#[allow(dead_code)] // the suite's table is `tests/coverage.rs`'s; here only its logs
mod coverage;

#[path = "band_suite/mod.rs"]
mod band;

use std::sync::OnceLock;

use approx::assert_relative_eq;
use stiction_identification::{CURVE_POINTS, Direction};

/// The full suite's counts, computed once for the tests that read them (about a minute).
fn full_suite() -> &'static band::Band {
    static BAND: OnceLock<band::Band> = OnceLock::new();
    BAND.get_or_init(|| band::band(0..200))
}

/// The README's figure is the full suite's (the line after the example's command).
#[test]
fn the_readme_band_figure_is_the_full_suite() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("the README");
    let marker = "<!-- output of: cargo run --release -p stiction-identification --example band_coverage -->";
    assert!(readme.contains(marker), "no block marked `{marker}`");
    let lines = band::render(full_suite());
    let block: Vec<String> = readme
        .lines()
        .skip_while(|l| *l != marker)
        .skip(1)
        .take(lines.len())
        .map(str::to_owned)
        .collect();
    assert_eq!(block, lines, "refresh the README:\n{}", lines.join("\n"));
}

/// Each reported curve is the reported map's per-direction force, on a grid from `rest_speed`
/// to its fastest sliding speed, with a positive, finite error (the first logs of the suite).
#[test]
fn each_curve_is_the_reported_map_with_a_finite_error() {
    let mut checked = 0;
    for seed in 0..8 {
        let case = coverage::Case::new(seed);
        let Ok(report) = case.identified() else { continue };
        for d in Direction::BOTH {
            let Some(curve) = report.curve.get(d) else { continue };
            checked += 1;
            assert_eq!(curve.speeds_m_s.len(), CURVE_POINTS);
            assert!(curve.speeds_m_s.windows(2).all(|w| w[0] < w[1]), "{seed}");
            let level = |e: &stiction_identification::Directions| e.get(d).unwrap().value;
            let (f_c, f_v) = (level(&report.coulomb), level(&report.viscous));
            let drop = match (report.stribeck_velocity, report.exponent) {
                (Some(v_s), Some(a)) => Some((level(&report.stiction) - f_c, v_s.value, a.value)),
                _ => None,
            };
            for ((&v, &f), &s) in
                curve.speeds_m_s.iter().zip(&curve.force_n).zip(&curve.std_error_n)
            {
                let decay = drop.map_or(0.0, |(df, v_s, a)| df * (-(v / v_s).powf(a)).exp());
                // 1e-12: the same expression, evaluated as powf here and as exp(a ln) there.
                assert_relative_eq!(f, f_c + decay + f_v * v, max_relative = 1e-12);
                assert!(s.is_finite() && s > 0.0, "{seed} {d:?} {v}: {s}");
            }
        }
    }
    assert!(checked > 4, "only {checked} curves among the first logs");
}
