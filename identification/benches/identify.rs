//! `identify` on logs of 1e5 and 1e6 rows: the paper's axis (0.044 kg, 0.8 N/A, Stribeck
//! friction) under a pole-placement PID (20 Hz at 1 kHz) following the sum of three sines,
//! once through an ideal sensor (the curve fitted through the smoothing) and once through the
//! paper's 5 um sensor with 1 um of noise (the curve at the smoothed speeds). The 1e5 rows are
//! 100 s at 1 kHz; the 1e6 rows ten such recordings end to end (one holds at most 600 000
//! periods), each continuing where the last ended in time and position.
//!
//! `cargo bench -p stiction-identification --bench identify`

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use stiction_identification::{
    AxisSimulation, IdentifyConfig, LogColumns, MeasuredLog, SumOfSines, identify,
};
use stiction_plants::{ActuatorConfig, PositionSensorConfig, StribeckConfig};
use stiction_simulation::design::PolePlacement;

/// A recording of 100 s at 1 kHz through `sensor`, `copies` times end to end (each continuing
/// in time and position where the last ended).
fn log(copies: usize, sensor: PositionSensorConfig<f64>) -> MeasuredLog {
    let actuator = ActuatorConfig::paper();
    let friction = StribeckConfig {
        coulomb: 0.4,
        stiction: 0.6,
        stribeck_velocity: 1e-3,
        exponent: 2.0,
        viscous: 2.0,
    };
    let design = PolePlacement::of(&actuator, 2.0 * std::f64::consts::PI * 20.0).unwrap();
    let axis = AxisSimulation::new(actuator, friction.build().unwrap().into(), sensor, &design);
    let one = axis.record(&SumOfSines::paper_axis(), 99.999).unwrap().into_columns();
    let (span, travel) = (100.0, one.position[one.position.len() - 1] - one.position[0]);
    let mut all = LogColumns::default();
    for k in 0..copies {
        all.time.extend(one.time.iter().map(|t| t + k as f64 * span));
        all.position.extend(one.position.iter().map(|x| x + k as f64 * travel));
        all.current.extend(&one.current);
    }
    MeasuredLog::new(all, 2).unwrap()
}

fn bench(c: &mut Criterion) {
    let coarse =
        PositionSensorConfig { resolution: 5e-6, noise_std: 1e-6, delayed: false, seed: 3 };
    let mut group = c.benchmark_group("identify");
    group.sample_size(10).measurement_time(Duration::from_secs(20));
    for (rows, copies) in [(100_000, 1), (1_000_000, 10)] {
        for (name, sensor) in [("ideal", PositionSensorConfig::ideal()), ("5um", coarse)] {
            let log = log(copies, sensor);
            assert_eq!(log.rows(), rows);
            let view = log.view();
            let config = IdentifyConfig::for_period(0.8, log.median_period());
            group.bench_function(format!("{rows}_rows_{name}"), |b| {
                b.iter(|| black_box(identify(black_box(&view), &config)))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
