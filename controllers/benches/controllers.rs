//! One control step of each law over the same 1024-sample batch, beside two baselines: a
//! hand-written minimal PID (the floor) and the `pid` crate; the PID in its full configuration
//! (filter, limits, back-calculation) and in a plain one (no filter, no limits), in `f64` and
//! `f32`.
//!
//! `cargo bench -p stiction-controllers --bench controllers`
//!
//! The same code runs under callgrind, for instruction counts that do not move with the
//! machine's load: see `examples/step_counts.rs`.

use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use stiction_controllers::*;

mod common;
use common::{SAMPLES, batch, period, run};
#[path = "common/baselines.rs"]
mod baselines;
use baselines::{
    MinimalPid, REVERSAL, full_pid_config, pid_crate, plain_pid_config, run_pid_crate,
};

fn steps(c: &mut Criterion) {
    let (batch, batch_f32) = (batch::<f64>(), batch::<f32>());
    let mut group = c.benchmark_group("controller_step_1024");
    group
        .throughput(Throughput::Elements(SAMPLES as u64))
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));

    group.bench_function("floor_minimal_pid", |b| {
        let mut pid = MinimalPid::<f64>::new();
        b.iter(|| pid.run(&batch));
    });
    group.bench_function("pid_crate", |b| {
        let mut pid = pid_crate();
        b.iter(|| run_pid_crate(&mut pid, &batch));
    });
    group.bench_function("stiction_pid_filter_limits_backcalc", |b| {
        let mut pid = Pid::new(full_pid_config(), period()).unwrap();
        b.iter(|| run(&mut pid, &batch));
    });
    group.bench_function("stiction_pid_plain", |b| {
        let mut pid = Pid::new(plain_pid_config(), period()).unwrap();
        b.iter(|| run(&mut pid, &batch));
    });
    group.bench_function("stiction_reversed_pid", |b| {
        let mut pid = ReversedPid::reversed(full_pid_config(), REVERSAL, 0.0, period()).unwrap();
        b.iter(|| run(&mut pid, &batch));
    });
    group.bench_function("f32_floor_minimal_pid", |b| {
        let mut pid = MinimalPid::<f32>::new();
        b.iter(|| pid.run(&batch_f32));
    });
    group.bench_function("f32_stiction_pid_filter_limits_backcalc", |b| {
        let mut pid = Pid::new(full_pid_config(), period()).unwrap();
        b.iter(|| run(&mut pid, &batch_f32));
    });
    group.bench_function("f32_stiction_pid_plain", |b| {
        let mut pid = Pid::new(plain_pid_config(), period()).unwrap();
        b.iter(|| run(&mut pid, &batch_f32));
    });
    group.bench_function("f32_stiction_reversed_pid", |b| {
        let mut pid = ReversedPid::reversed(full_pid_config(), REVERSAL, 0.0, period()).unwrap();
        b.iter(|| run(&mut pid, &batch_f32));
    });
    group.bench_function("stiction_slotine_li", |b| {
        let config = SlotineLiConfig {
            output_limits: Limits::new(-2.0, 2.5).unwrap(),
            ..SlotineLiConfig::new(0.055, 20.0, 100.0, 1000.0)
        };
        let mut law = SlotineLi::new(config, period()).unwrap();
        b.iter(|| run(&mut law, &batch));
    });
    group.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
