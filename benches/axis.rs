//! The 1-axis closed loop of the Python package's `stiction.simulate`, as
//! `python/benchmarks/simulate_speed.py` times it: the paper's voice coil (0.044 kg, 2 N/A, no
//! damping, no load, no current limit) under the plain PID `PidConfig::new(3000, 1.5e5, 15)` at
//! 1 kHz, 10 Heun sub-steps per period with exact stick-slip, the Stribeck map
//! `StribeckConfig::paper(0.4)`, an ideal sensor and the backward difference, along a 1.5 mm,
//! 1 Hz sine (no ramp); 1 s simulated. Criterion's throughput is in simulated milliseconds per
//! second.
//!
//! - `simulate_axis_table_1s`: [`simulate_axis`] along the sine tabulated once per period, as
//!   `stiction.simulate` passes the numpy arrays (without the conversion to and from numpy);
//! - `simulate_axis_sine_1s`: the same along the [`Sine`] itself (a `sin_cos` per tick; the
//!   same numbers, since the table holds the sine's samples);
//! - `floor_1s`: the same loop written by hand (`benches/common/axis_baseline.rs`, checked bit
//!   for bit against `simulate_axis` by `tests/axis_baseline.rs`), reading the table's
//!   positions: `simulate_axis` over it is what the generic layers and the record cost;
//! - `floor_reciprocal_1s`: the floor with `v * (1 / v_s)` in place of `v / v_s` in the
//!   Stribeck map: NOT the same numbers (the last bit of the speed ratio differs), measured only
//!   to say what the division costs.
//!
//! `cargo bench --bench axis`

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use stiction::controllers::Pid;
use stiction::simulation::simulate_axis;
use stiction::trajectories::Tabulated;

#[path = "common/axis_baseline.rs"]
mod axis_baseline;

fn axis(c: &mut Criterion) {
    let (axis, pid, sensing, sine) = axis_baseline::simulate_speed_loop();
    let duration = 1.0;
    let h = axis.actuator.period.seconds();
    let samples = axis_baseline::tabulate(&sine, h, duration);
    let table = Tabulated::new(h, &samples).unwrap();
    let positions = axis_baseline::positions(&samples);
    let plant = axis_baseline::Plant::of(&axis, &pid);
    let simulated_ms = (duration * 1e3).round() as u64;
    let mut group = c.benchmark_group("axis_simulation");
    group
        .sample_size(50)
        .measurement_time(Duration::from_secs(5))
        .warm_up_time(Duration::from_secs(1))
        // Elements are simulated milliseconds: criterion's throughput is then simulated ms per s.
        .throughput(Throughput::Elements(simulated_ms));
    group.bench_function("simulate_axis_table_1s", |b| {
        b.iter(|| {
            let pid = Pid::new(pid, axis.actuator.period).unwrap();
            let record = simulate_axis(&axis, &sensing, pid, black_box(&table), duration).unwrap();
            black_box(record).samples.len()
        })
    });
    group.bench_function("simulate_axis_sine_1s", |b| {
        b.iter(|| {
            let pid = Pid::new(pid, axis.actuator.period).unwrap();
            let record = simulate_axis(&axis, &sensing, pid, black_box(&sine), duration).unwrap();
            black_box(record).samples.len()
        })
    });
    group.bench_function("floor_1s", |b| {
        b.iter(|| axis_baseline::run::<false>(&plant, black_box(&positions), |_, _, _| ()))
    });
    group.bench_function("floor_reciprocal_1s", |b| {
        b.iter(|| axis_baseline::run::<true>(&plant, black_box(&positions), |_, _, _| ()))
    });
    group.finish();
}

criterion_group!(benches, axis);
criterion_main!(benches);
