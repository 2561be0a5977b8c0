//! The whole circle simulation, decoupled and coupled (six drives with plant sub-steps, 8 ms inverse and
//! forward kinematics, recording): time per simulated second is the reported time divided by the
//! simulated duration printed in the benchmark's name.
//!
//! `pid_plate_2s` is `pid_2s` keeping only the plate (what the error table needs);
//! `pid_baseline_2s` is the same PID run written by hand without the generic layers
//! (`benches/common/circle_baseline.rs`, checked against the scenario by
//! `tests/circle_baseline.rs`): `pid_2s` over it is what the abstractions cost.
//!
//! `cargo bench --bench circle`

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use stiction::dynamics::Dynamics;
use stiction::simulation::Recording;
use stiction::{CircleScenario, Method};

#[path = "common/circle_baseline.rs"]
mod circle_baseline;

fn circle(c: &mut Criterion) {
    // One ramp-in revolution and one measured revolution of the paper's 1 s circle: 2 s.
    let scenario = CircleScenario { warmup_revolutions: 0.0, ..CircleScenario::paper() };
    let simulated_ms = (scenario.duration() * 1e3).round() as u64;
    let mut group = c.benchmark_group("circle_simulation");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(6))
        .warm_up_time(Duration::from_secs(1))
        // Elements are simulated milliseconds: criterion's throughput is then simulated ms per s.
        .throughput(Throughput::Elements(simulated_ms));
    for (name, law) in [("pid_2s", Method::Pid), ("reversed_2s", Method::ReversedIntegral)] {
        group.bench_function(name, |b| b.iter(|| black_box(scenario.run(law).unwrap()).radial.max));
    }
    // What the error table needs: the plate alone, no per-tick joint series.
    let plate = CircleScenario { recording: Recording::Plate, ..scenario };
    group.bench_function("pid_plate_2s", |b| {
        b.iter(|| black_box(plate.run(Method::Pid).unwrap()).radial.max)
    });
    group.bench_function("pid_baseline_2s", |b| {
        b.iter(|| black_box(circle_baseline::radial_pid(black_box(&scenario))).max)
    });
    // The same runs on one coupled rigid body (forward kinematics and the contact problem in
    // every sub-step), beside the decoupled ones.
    let coupled = CircleScenario { dynamics: Dynamics::Coupled, ..scenario };
    for (name, law) in
        [("coupled_pid_2s", Method::Pid), ("coupled_reversed_2s", Method::ReversedIntegral)]
    {
        group.bench_function(name, |b| b.iter(|| black_box(coupled.run(law).unwrap()).radial.max));
    }
    group.finish();
}

criterion_group!(benches, circle);
criterion_main!(benches);
