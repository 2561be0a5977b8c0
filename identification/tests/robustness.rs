//! Edge values into every field of the identification's configuration, its window and order,
//! and the scales of a log's times, positions and currents: every identification returns (no
//! panic, no hang: a window of `usize::MAX` panicked, a tiny period or huge positions looped
//! forever, a huge force constant gave NaN estimates), with a typed error or a report whose
//! estimates are all finite. Prints its number of cases
//! (`cargo test -p stiction-identification --test robustness -- --nocapture`).

use stiction_identification::{IdentifyConfig, Log, Report, identify};
use stiction_testkit::{each_field, edges};

/// Every estimate's value (the standard errors may be infinite: the data cannot bound them).
fn values(r: &Report) -> Vec<f64> {
    let mut all = vec![r.mass.value, r.rms_residual, r.damping.unwrap_or(0.0)];
    for d in [r.coulomb, r.viscous, r.stiction, r.breakaway] {
        all.extend([d.positive, d.negative].into_iter().flatten().map(|e| e.value));
    }
    all.extend(
        [r.stribeck_velocity, r.exponent, r.stiffness].into_iter().flatten().map(|e| e.value),
    );
    all
}

/// `time`, position and current columns: two sines of velocity (both ways, accelerating),
/// 4 s at 1 kHz, each column scaled.
fn log(scales: [f64; 3]) -> [Vec<f64>; 3] {
    let time: Vec<f64> = (0..4000).map(|k| f64::from(k) * 1e-3).collect();
    let position = time.iter().map(|t| -0.01 * (2.0 * t).cos() + 0.03 / 7.0 * (7.0 * t).sin());
    let current = time.iter().map(|t| 0.3 * (2.0 * t).sin() + 0.2 * (7.0 * t).cos());
    let [a, b, c] = scales;
    [
        time.iter().map(|t| a * t).collect(),
        position.map(|x| b * x).collect(),
        current.map(|i| c * i).collect(),
    ]
}

/// Identifies and checks: returns one case.
fn case(columns: &[Vec<f64>; 3], config: &IdentifyConfig) -> usize {
    let [time, position, current] = columns;
    let log = Log { time, position, current, velocity: None };
    if let Ok(report) = identify(&log, config) {
        assert!(values(&report).iter().all(|v| v.is_finite()), "{config:?}: {report:?}");
    }
    1
}

#[test]
fn identification_edges() {
    let edges: [f64; 13] = edges![f64; 0.8];
    let base = IdentifyConfig::new(0.8);
    let ordinary = log([1.0; 3]);
    let mut cases = 0;
    for x in edges {
        for (_, config) in each_field!(base, x =>
            force_constant, rest_speed, sliding_speed, bristle_damping_ratio)
        {
            cases += case(&ordinary, &config);
        }
        for k in 0..3 {
            let mut scales = [1.0; 3];
            scales[k] = x;
            cases += case(&log(scales), &base);
        }
    }
    for window in [0, 1, 2, 3, 5, 31, 999, 3999, 4000, 4001, (1 << 40) + 1, usize::MAX] {
        for order in [0, 1, 2, 3, 12, usize::MAX] {
            cases += case(&ordinary, &IdentifyConfig { window, order, ..base });
        }
    }
    println!("identification_edges ran {cases} cases");
}
