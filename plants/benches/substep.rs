//! One plant sub-step per friction model: an actuator with one sub-step per period, stepped
//! with a slowly varying current so that it alternates between sticking and sliding.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use stiction_plants::{
    Actuator, ActuatorConfig, CoulombConfig, DahlConfig, Friction, FrictionModel, KarnoppConfig,
    LuGreConfig, Period, StribeckConfig,
};

fn bench_model<F: FrictionModel<f64> + Clone>(c: &mut Criterion, name: &str, model: F) {
    // One sub-step of 0.1 ms per call, so each iteration is exactly one sub-step.
    let config = ActuatorConfig {
        period: Period::new(1e-4).unwrap(),
        substeps: 1,
        ..ActuatorConfig::paper()
    };
    let mut coil = Actuator::new(config, model).unwrap();
    let currents: Vec<f64> =
        (0..10_000).map(|k| 0.9 * (2.0 * std::f64::consts::PI * k as f64 * 1e-4).sin()).collect();
    let mut k = 0;
    c.bench_function(name, |b| {
        b.iter(|| {
            k = (k + 1) % currents.len();
            black_box(coil.step(black_box(currents[k])))
        })
    });
}

fn substep(c: &mut Criterion) {
    bench_model(c, "substep/coulomb", CoulombConfig::paper(0.4).build().unwrap());
    bench_model(c, "substep/stribeck", StribeckConfig::paper(0.4).build().unwrap());
    bench_model(c, "substep/karnopp", KarnoppConfig::paper(0.4).build().unwrap());
    bench_model(c, "substep/dahl", DahlConfig::paper(0.4).build().unwrap());
    bench_model(c, "substep/lugre", LuGreConfig::paper(0.4).build().unwrap());
    let any: Friction<f64> = LuGreConfig::paper(0.4).build().unwrap().into();
    bench_model(c, "substep/lugre_via_enum", any);
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500));
    targets = substep
}
criterion_main!(benches);
