//! The paper's claims, asserted on the simulated experiment with friction that has stiction
//! (`F_s = 1.5 F_c`):
//! - the reversed integral beats the PID by at least the paper's ratios (2.86x max, 2.53x rms
//!   radial error), for every stiction model, with an ideal sensor and with the paper's 5 µm
//!   quantization plus noise;
//! - the PID's error peaks recur every 60 degrees, one per joint reversal;
//! - Fig. 2: just before each reversal `K_t u_I` is within 2 % of the Coulomb level.

use stiction::paper::EstimateScenario;
use stiction::plants::PositionSensorConfig;
use stiction::simulation::distance_to_multiple;
use stiction::{CircleScenario, FrictionKind, paper};

const STICTION_MODELS: [FrictionKind; 3] =
    [FrictionKind::Stribeck, FrictionKind::Karnopp, FrictionKind::LuGre];

/// The paper's scenario with the preset `friction` at the paper's 0.4 N.
fn with_friction(friction: FrictionKind) -> CircleScenario {
    CircleScenario::paper().with_friction(friction, 0.4).unwrap()
}

fn assert_beats_paper_ratios(scenario: &CircleScenario) {
    let c = scenario.compare().unwrap();
    let label = format!("{}, {} m noise", scenario.axis.friction_name(), scenario.sensor.noise_std);
    assert!(
        c.max_ratio() >= paper::reported::MAX_RATIO,
        "{label}: max ratio {:.2} < {:.2} (PID {:.4} mm, reversed {:.4} mm)",
        c.max_ratio(),
        paper::reported::MAX_RATIO,
        c.pid.radial.max * 1e3,
        c.reversed.radial.max * 1e3
    );
    assert!(
        c.rms_ratio() >= paper::reported::RMS_RATIO,
        "{label}: rms ratio {:.2} < {:.2}",
        c.rms_ratio(),
        paper::reported::RMS_RATIO
    );
    assert_eq!(c.pid.record.forward_failures + c.reversed.record.forward_failures, 0);
}

#[test]
fn reversed_integral_beats_pid_by_the_papers_ratios() {
    for friction in STICTION_MODELS {
        assert_beats_paper_ratios(&with_friction(friction));
    }
}

#[test]
fn the_ratios_hold_with_quantization_and_noise() {
    for friction in STICTION_MODELS {
        let scenario = with_friction(friction).with_sensor(paper::SENSOR_RESOLUTION, 1e-6);
        assert_beats_paper_ratios(&scenario);
    }
}

#[test]
fn pid_error_peaks_recur_every_60_degrees() {
    // The horizontal joints reverse at every multiple of 60 degrees; a stuck joint's error
    // grows after its reversal until the controller breaks it away, so each peak follows its
    // reversal by the same lag. Six peaks, one per reversal, on a 60-degree comb.
    for friction in STICTION_MODELS {
        let run = with_friction(friction).run(stiction::Method::Pid).unwrap();
        let peaks = &run.peak_angles;
        assert_eq!(peaks.len(), 6);
        let lags: Vec<f64> = peaks.iter().map(|a| a.rem_euclid(60.0)).collect();
        let mean = lags.iter().sum::<f64>() / 6.0;
        for (peak, lag) in peaks.iter().zip(&lags) {
            // Within 5 degrees of the common lag (the 1 s circle moves 0.36 degrees per sample,
            // and the two reversal directions of a joint break away slightly differently).
            assert!(
                distance_to_multiple(lag - mean, 60.0) <= 5.0,
                "{friction:?}: peak at {peak:.1} deg, lag {lag:.1} vs mean {mean:.1} (peaks {peaks:?})"
            );
        }
        // One peak per 60-degree sector: consecutive peaks are 60 degrees apart.
        let mut sorted = peaks.clone();
        sorted.sort_by(f64::total_cmp);
        for pair in sorted.windows(2) {
            assert!((pair[1] - pair[0] - 60.0).abs() <= 8.0, "{friction:?}: peaks {sorted:?}");
        }
    }
}

#[test]
fn fig2_integrator_estimates_the_coulomb_level() {
    for coulomb in paper::FIG2_COULOMB_LEVELS {
        for scenario in [
            EstimateScenario::paper(coulomb),
            EstimateScenario {
                resolution: paper::SENSOR_RESOLUTION,
                noise_std: 1e-6,
                ..EstimateScenario::paper(coulomb)
            },
        ] {
            let run = scenario.run().unwrap();
            // Five reversals per 6 s after the 1 s ramp-in.
            assert!(run.before_reversals.iter().filter(|(t, _)| *t >= 1.0).count() >= 9);
            let worst = run.worst_relative_error(1.0);
            assert!(worst <= 0.02, "{coulomb} N: worst estimate error {:.2} %", 100.0 * worst);
        }
    }
}

#[test]
fn same_seed_same_result_other_seed_other_noise() {
    let noisy =
        CircleScenario { circle_period: 0.5, ..CircleScenario::paper() }.with_sensor(5e-6, 2e-6);
    let a = noisy.run(stiction::Method::ReversedIntegral).unwrap();
    let b = noisy.run(stiction::Method::ReversedIntegral).unwrap();
    let c = CircleScenario { sensor: PositionSensorConfig { seed: 7, ..noisy.sensor }, ..noisy }
        .run(stiction::Method::ReversedIntegral)
        .unwrap();
    assert_eq!(a.record, b.record);
    assert_ne!(a.record.joint_measured, c.record.joint_measured);
}
