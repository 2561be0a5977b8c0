//! The choice of the Stribeck curve's exponent ([`ModelChoice`]): on simulated logs of known
//! exponent, the data prefer the held exponent that is true, and the free one when neither
//! round value is.

#[allow(dead_code)]
#[path = "coverage_suite/mod.rs"]
mod coverage;

use coverage::{Case, Excitation};
use stiction_identification::{ExponentModel, ModelChoice};
use stiction_plants::{PositionSensorConfig, StribeckConfig};

/// The experiment on a 0.05 kg axis (F_c 0.3 N, F_s 0.5 N, v_s 2 mm/s, viscous 1.5 N s/m) of
/// `exponent`, under a 20 Hz loop at 1 kHz, read by `sensor`: its model choice.
fn choice(exponent: f64, sensor: PositionSensorConfig<f64>) -> Option<ModelChoice> {
    let friction = StribeckConfig {
        coulomb: 0.3,
        stiction: 0.5,
        stribeck_velocity: 2e-3,
        exponent,
        viscous: 1.5,
    };
    let case = Case {
        mass_kg: 0.05,
        friction,
        excitation: Excitation::Experiment,
        sensor,
        rate_hz: 1e3,
        bandwidth: 2.0 * std::f64::consts::PI * 20.0,
    };
    let report = case.identified().expect("identified");
    println!("exponent {exponent}: {:?} {:?}", report.exponent, report.exponent_choice);
    report.exponent_choice
}

#[test]
fn a_noise_free_log_prefers_its_true_exponent() {
    let ideal = PositionSensorConfig::ideal();
    for (exponent, expected) in
        [(1.0, ExponentModel::One), (2.0, ExponentModel::Two), (0.6, ExponentModel::Free)]
    {
        let choice = choice(exponent, ideal).expect("a curve");
        assert_eq!(choice.preferred, Some(expected), "exponent {exponent}: {choice:?}");
    }
}
