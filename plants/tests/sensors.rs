//! Position sensor (quantization, seeded noise, delay) and velocity estimators.

use approx::assert_relative_eq;
use proptest::prelude::*;
use stiction_plants::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// Readings are multiples of the resolution, within half a step of the truth.
    #[test]
    fn quantization_rounds_to_the_nearest_step(x in -0.01..0.01f64, q in 1e-7..1e-4f64) {
        let mut sensor = PositionSensorConfig { resolution: q, ..PositionSensorConfig::ideal() }
            .build()
            .unwrap();
        let y = sensor.measure(x);
        let steps = y / q;
        // Rounding allowance of the division and product: 1e-9 of a step.
        prop_assert!((steps - steps.round()).abs() < 1e-9);
        prop_assert!((y - x).abs() <= 0.5 * q * (1.0 + 1e-9));
    }

    #[test]
    fn quantization_works_in_f32(x in -0.01..0.01f32) {
        let mut sensor = PositionSensorConfig::<f32>::paper().build().unwrap();
        // Half a 5 um step plus f32 rounding at 1 cm (about 1e-9 m).
        prop_assert!((sensor.measure(x) - x).abs() <= 2.5e-6 + 2e-9);
    }
}

#[test]
fn noise_is_gaussian_with_the_configured_deviation_and_seeded() {
    let config = PositionSensorConfig { noise_std: 1e-6, seed: 7, ..PositionSensorConfig::ideal() };
    let mut sensor = config.build().unwrap();
    let n = 20_000;
    let samples: Vec<f64> = (0..n).map(|_| sensor.measure(1e-3) - 1e-3).collect();
    let mean = samples.iter().sum::<f64>() / n as f64;
    let std = (samples.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    // Standard errors for n = 20000: mean 7e-9 m, deviation 0.5 %; allow about four of each.
    assert!(mean.abs() < 3e-8, "{mean}");
    assert_relative_eq!(std, 1e-6, max_relative = 0.02);

    let mut again = config.build().unwrap();
    let replay: Vec<f64> = (0..n).map(|_| again.measure(1e-3) - 1e-3).collect();
    assert_eq!(samples, replay, "same seed, same noise");
    let mut other = PositionSensorConfig { seed: 8, ..config }.build().unwrap();
    assert_ne!(other.measure(1e-3) - 1e-3, samples[0]);
    sensor.reset();
    assert_eq!(sensor.measure(1e-3) - 1e-3, samples[0], "reset restarts the sequence");
}

#[test]
fn delay_reports_the_previous_sample() {
    let mut sensor =
        PositionSensorConfig { delayed: true, ..PositionSensorConfig::ideal() }.build().unwrap();
    assert_eq!(sensor.measure(1.0), 1.0, "no earlier sample: the first one is reported");
    assert_eq!(sensor.measure(2.0), 1.0);
    assert_eq!(sensor.measure(3.0), 2.0);
    assert_eq!(sensor.measure(f64::NAN), 2.0, "a non-finite sample is skipped");
    assert_eq!(sensor.measure(4.0), 3.0);
    assert_eq!(sensor.last(), 3.0);
}

#[test]
fn difference_is_exact_on_a_ramp() {
    let config = VelocityEstimatorConfig { filter: VelocityFilter::Difference };
    let mut estimator = VelocityEstimator::new(config, Period::new(1e-3).unwrap()).unwrap();
    assert_eq!(estimator.update(0.0), 0.0, "no predecessor: zero");
    for k in 1..100 {
        let v = estimator.update(2e-3 * k as f64 * 1e-3);
        // The ramp's samples carry relative rounding 1e-16; the difference divides it by 1e-3.
        assert_relative_eq!(v, 2e-3, max_relative = 1e-9);
    }
    assert_eq!(estimator.update(f64::INFINITY), estimator.estimate());
}

#[test]
fn first_order_filter_follows_its_exponential_step_response() {
    let (period, tau) = (1e-3, 5e-3);
    let config =
        VelocityEstimatorConfig { filter: VelocityFilter::FirstOrder { time_constant: tau } };
    let mut estimator = VelocityEstimator::new(config, Period::new(period).unwrap()).unwrap();
    estimator.update(0.0);
    // A ramp of 1 m/s from k = 0: the difference is a step of 1 m/s held over each period, so
    // the estimate is exactly 1 - exp(-k T / tau) at sample k.
    for k in 1..50 {
        let v = estimator.update(k as f64 * period);
        let expected = 1.0 - (-(k as f64) * period / tau).exp();
        assert_relative_eq!(v, expected, max_relative = 1e-9);
    }
    estimator.reset();
    assert_eq!(estimator.estimate(), 0.0);
}

#[test]
fn bad_sensor_parameters_are_named() {
    let p = PositionSensorConfig::<f64>::paper();
    let name = |c: PositionSensorConfig<f64>| c.build().err().unwrap().parameter;
    assert_eq!(name(PositionSensorConfig { resolution: -1e-6, ..p }), "resolution");
    assert_eq!(name(PositionSensorConfig { noise_std: f64::NAN, ..p }), "noise_std");
    let v = |period: f64, filter| {
        let config = VelocityEstimatorConfig { filter };
        Period::new(period).and_then(|p| VelocityEstimator::new(config, p)).unwrap_err().parameter
    };
    assert_eq!(v(0.0, VelocityFilter::Difference), "period");
    assert_eq!(v(1e-3, VelocityFilter::FirstOrder { time_constant: -1.0 }), "time_constant");
}

#[test]
fn huge_finite_samples_saturate_and_the_estimate_recovers() {
    // A regression: update(0) then update(1e306) at 1 ms gave inf, then NaN for ever
    // (0 * inf in the filter). Now the estimate saturates at f64::MAX and comes back.
    for filter in [VelocityFilter::Difference, VelocityFilter::FirstOrder { time_constant: 5e-3 }] {
        let config = VelocityEstimatorConfig { filter };
        let mut estimator = VelocityEstimator::new(config, Period::new(1e-3_f64).unwrap()).unwrap();
        estimator.update(0.0);
        let up = estimator.update(1e306);
        let down = estimator.update(-1e306);
        assert!(up.is_finite() && up > 0.0 && down.is_finite() && down < 0.0, "{filter:?}");
        if filter == VelocityFilter::Difference {
            assert_eq!((up, down), (f64::MAX, -f64::MAX), "saturated at the largest value");
        }
        // Back at rest: the difference recovers at once, the low-pass (pole exp(-0.2)) decays
        // from f64::MAX below 1 um/s within 3600 samples (MAX * 0.82^3600 < 1e-6).
        let mut v = f64::NAN;
        for _ in 0..4000 {
            v = estimator.update(5.0);
            assert!(v.is_finite(), "{filter:?}");
        }
        assert!(v.abs() < 1e-6, "{filter:?}: {v}");
    }
}

#[test]
fn a_period_without_a_finite_rate_is_rejected() {
    // The estimator is built for a `Period`, which refuses a rate that overflows.
    assert_eq!(Period::new(5e-324).unwrap_err(), ConfigError::new("period", ErrorKind::Overflow));
}
