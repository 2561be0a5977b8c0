//! The whole circle simulation, decoupled and coupled (six drives with plant sub-steps, 8 ms kinematics, 1 ms forward
//! kinematics, recording): time per simulated second is the reported time divided by the
//! simulated duration printed in the benchmark's name.
//!
//! `cargo bench --bench circle`

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use stiction::dynamics::Dynamics;
use stiction::{CircleScenario, Method};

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
