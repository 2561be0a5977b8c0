//! One control step of each law over the same 1024-sample batch, beside two baselines: a
//! hand-written minimal f64 PID (the floor) and the `pid` crate.
//!
//! `cargo bench -p stiction-controllers --bench controllers`

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use stiction_controllers::*;

mod common;
use common::{H, SAMPLES, batch, run};

/// The floor: the least a PID can do per sample (no filter, no limits, no anti-windup).
struct MinimalPid {
    kp: f64,
    ki: f64,
    kd: f64,
    integral: f64,
    previous_error: f64,
}

impl MinimalPid {
    #[inline]
    fn step(&mut self, error: f64) -> f64 {
        self.integral += self.ki * error * H;
        let derivative = self.kd * (error - self.previous_error) / H;
        self.previous_error = error;
        self.kp * error + self.integral + derivative
    }
}

fn full_pid_config() -> PidConfig<f64> {
    PidConfig {
        derivative_filter: 0.5e-3,
        output_limits: Limits::new(-2.0, 2.5).unwrap(),
        integrator_limits: Limits::symmetric(1.5).unwrap(),
        anti_windup: AntiWindup::BackCalculation { tracking_gain: 200.0 },
        ..PidConfig::new(2000.0, 2.0e5, 20.0)
    }
}

fn steps(c: &mut Criterion) {
    let batch = batch();
    let mut group = c.benchmark_group("controller_step_1024");
    group
        .throughput(Throughput::Elements(SAMPLES as u64))
        .measurement_time(Duration::from_secs(3))
        .warm_up_time(Duration::from_millis(500));

    group.bench_function("floor_minimal_pid", |b| {
        let mut pid =
            MinimalPid { kp: 2000.0, ki: 2.0e5, kd: 20.0, integral: 0.0, previous_error: 0.0 };
        b.iter(|| {
            let mut sum = 0.0;
            for (reference, measured) in &batch {
                sum += pid.step(black_box(reference.position) - black_box(measured.position));
            }
            sum
        });
    });
    group.bench_function("pid_crate", |b| {
        let mut pid = pid::Pid::new(0.0, 2.5);
        pid.p(2000.0, f64::INFINITY).i(2.0e5 * H, 1.5).d(20.0 / H, f64::INFINITY);
        b.iter(|| {
            let mut sum = 0.0;
            for (reference, measured) in &batch {
                pid.setpoint(black_box(reference.position));
                sum += pid.next_control_output(black_box(measured.position)).output;
            }
            sum
        });
    });
    group.bench_function("stiction_pid_filter_limits_backcalc", |b| {
        let mut pid = Pid::new(full_pid_config()).unwrap();
        b.iter(|| run(&mut pid, &batch));
    });
    group.bench_function("stiction_reversed_pid", |b| {
        let mut pid =
            ReversedPid::reversed(full_pid_config(), VelocitySource::Command, 0.0).unwrap();
        b.iter(|| run(&mut pid, &batch));
    });
    group.bench_function("stiction_slotine_li", |b| {
        let config = SlotineLiConfig {
            output_limits: Limits::new(-2.0, 2.5).unwrap(),
            ..SlotineLiConfig::new(0.055, 20.0, 100.0, 1000.0)
        };
        let mut law = SlotineLi::new(config).unwrap();
        b.iter(|| run(&mut law, &batch));
    });
    group.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
