//! One step of each friction compensator over a 1024-sample batch: alone (`Compensated::alone`,
//! without feedback) and added to the full PID by `Compensated`, beside the PID by itself.
//!
//! `cargo bench -p stiction-controllers --bench compensators`

use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use stiction_controllers::*;

mod common;
use common::{SAMPLES, batch, period, run};

fn pid() -> Pid<f64> {
    Pid::new(
        PidConfig {
            derivative_source: DerivativeSource::Velocities,
            output_limits: Limits::symmetric(3.0).unwrap(),
            ..PidConfig::new(2606.0, 1.09e5, 20.7)
        },
        period(),
    )
    .unwrap()
}

/// The paper's coil at 0.4 N of Stribeck friction.
fn friction() -> FrictionMap<f64> {
    FrictionMap::stribeck(0.4, 0.6, 1e-3, 0.16)
}

fn feedforward() -> FrictionFeedforward<f64> {
    let config = FeedforwardConfig { mass: 0.044, ..FeedforwardConfig::new(friction(), 0.8) };
    FrictionFeedforward::new(config).unwrap()
}

fn observer() -> DisturbanceObserver<f64> {
    DisturbanceObserver::new(DisturbanceObserverConfig::new(0.044, 0.8, 503.0), period()).unwrap()
}

fn lugre() -> LuGreObserver<f64> {
    LuGreObserver::new(LuGreObserverConfig::new(friction(), 4e4, 41.9, 100.0, 0.8), period())
        .unwrap()
}

fn dither() -> Dither<f64> {
    Dither::new(DitherConfig::new(0.5, 100.0), period()).unwrap()
}

fn steps(c: &mut Criterion) {
    let batch = batch();
    let mut group = c.benchmark_group("compensator_step_1024");
    group
        .throughput(Throughput::Elements(SAMPLES as u64))
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500));

    group.bench_function("pid_alone", |b| {
        let mut law = pid();
        b.iter(|| run(&mut law, &batch));
    });
    macro_rules! bench_compensator {
        ($name:literal, $make:ident) => {
            group.bench_function(concat!($name, "_alone"), |b| {
                let mut law = Compensated::alone($make());
                b.iter(|| run(&mut law, &batch));
            });
            group.bench_function(concat!("pid_plus_", $name), |b| {
                let mut law = Compensated::new(pid(), $make(), Limits::symmetric(3.0).unwrap());
                b.iter(|| run(&mut law, &batch));
            });
        };
    }
    bench_compensator!("friction_feedforward", feedforward);
    bench_compensator!("disturbance_observer", observer);
    bench_compensator!("lugre_observer", lugre);
    bench_compensator!("dither", dither);
    group.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
