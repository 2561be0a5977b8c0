//! A log this project did not make: a noise-free 1 kHz log of a current-driven axis with
//! asymmetric Stribeck friction from a separate simulator (`tests/fixtures/independent-clean.*`:
//! an open-loop current ramp to breakaway, a PID at nine constant speeds from 0.3 to 60 mm/s
//! both ways, a sum of three sines; the truth in the JSON file).
//!
//! Its defect: it gave `v_s` 1.27 +- 0.11 mm/s and the exponent 1.20 +- 0.09 (truth 2 mm/s and
//! 2), 6.5 and 8.7 standard errors off, unwarned, while the same log quantized and noisy came
//! out close. The axis stick-slips at the slow speeds, and the fit had taken the force of a
//! window through a slip at the window's mean speed: the smoothing flattened the curve, and the
//! sliding test, looking at smoothed speeds, let windows with stops in (see
//! `Samples::window_speeds` and `stribeck::Through`).

use std::path::Path;

use approx::assert_relative_eq;
use stiction_identification::{Direction, Estimate, IdentifyConfig, MeasuredLog, identify};

/// The truth of the log, under its JSON keys.
#[derive(serde::Deserialize)]
struct Truth {
    mass_kg: f64,
    coulomb_positive_n: f64,
    coulomb_negative_n: f64,
    stiction_n: f64,
    stribeck_velocity_m_s: f64,
    viscous_n_s_per_m: f64,
    force_constant_n_per_a: f64,
    rows: usize,
    exponent: f64,
}

fn fixture(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures").join(name)
}

/// Mass, Coulomb, viscous and breakaway within 5 %, `v_s` and the exponent within 10 %, and
/// every estimate within three of its reported standard errors of the truth (measured: 0.02 %,
/// 0.0001 %, 0.002 %, 0.17 %, 0.9 % and 1.4 %; the largest distance 1.5 standard errors, the
/// negative viscous coefficient's).
#[test]
fn the_independent_noise_free_log_is_identified_within_its_standard_errors() {
    let truth: Truth =
        serde_json::from_str(&std::fs::read_to_string(fixture("independent-clean.json")).unwrap())
            .unwrap();
    let log = MeasuredLog::from_path(fixture("independent-clean.csv"), 2).unwrap();
    assert_eq!(log.rows(), truth.rows);
    let config = IdentifyConfig::for_period(truth.force_constant_n_per_a, log.median_period());
    let report = identify(&log.view(), &config).unwrap();
    let get = |e: &stiction_identification::Directions, d: Direction| e.get(d).expect("both ways");
    let (p, n) = (Direction::Positive, Direction::Negative);
    // The brief's tolerances: 5 % for what the linear fit and the ramps give, 10 % for the
    // curve's shape.
    let checks: [(&str, Estimate, f64, f64); 11] = [
        ("mass", report.mass, truth.mass_kg, 0.05),
        ("coulomb_positive", get(&report.coulomb, p), truth.coulomb_positive_n, 0.05),
        ("coulomb_negative", get(&report.coulomb, n), truth.coulomb_negative_n, 0.05),
        ("viscous_positive", get(&report.viscous, p), truth.viscous_n_s_per_m, 0.05),
        ("viscous_negative", get(&report.viscous, n), truth.viscous_n_s_per_m, 0.05),
        ("breakaway_positive", get(&report.breakaway, p), truth.stiction_n, 0.05),
        ("breakaway_negative", get(&report.breakaway, n), truth.stiction_n, 0.05),
        ("stiction_positive", get(&report.stiction, p), truth.stiction_n, 0.05),
        ("stiction_negative", get(&report.stiction, n), truth.stiction_n, 0.05),
        (
            "stribeck_velocity",
            report.stribeck_velocity.expect("fitted"),
            truth.stribeck_velocity_m_s,
            0.1,
        ),
        ("exponent", report.exponent.expect("fitted"), truth.exponent, 0.1),
    ];
    for (name, estimate, truth, tolerance) in checks {
        let distance = (estimate.value - truth).abs() / estimate.std_error;
        println!("{name}: {estimate:?}, {distance:.2} standard errors off");
        assert_relative_eq!(estimate.value, truth, max_relative = tolerance);
        assert!(distance <= 3.0, "{name}: {estimate:?} is {distance:.1} standard errors off");
    }
    // Nothing the log determines is warned of as poorly determined.
    assert!(
        !report.warnings.iter().any(|w| matches!(
            w.kind,
            stiction_identification::WarningKind::PoorlyDetermined { .. }
        )),
        "{:?}",
        report.warnings
    );
}
