//! Drives each configuration of `benches/controllers.rs` through the same batch, each in its own
//! function, for callgrind: its instruction counts do not move with the machine's load, where
//! the criterion times do.
//!
//! ```sh
//! cargo build --profile bench -p stiction-controllers --example step_counts
//! valgrind --tool=callgrind --callgrind-out-file=/tmp/steps.out \
//!     target/release/examples/step_counts
//! callgrind_annotate --inclusive=yes /tmp/steps.out | grep step_counts::
//! ```
//!
//! Each `count_*` function runs its batch `ROUNDS` times: its inclusive count divided by
//! `ROUNDS * 1024` is the instructions per step (building the law once is a negligible share).
//! `target/release/examples/step_counts --time 1` prints CPU times per step instead (over a
//! second each), which a loaded machine disturbs less than criterion's wall-clock times.

use std::hint::black_box;

use stiction_controllers::{Measurement, Pid, Real, Reference, ReversedPid};

#[path = "../benches/common/mod.rs"]
mod common;
use common::{batch, period, run};
#[path = "../benches/common/baselines.rs"]
mod baselines;
use baselines::{
    MinimalPid, REVERSAL, full_pid_config, pid_crate, plain_pid_config, run_pid_crate,
};

/// Batches per configuration.
const ROUNDS: usize = 100;

type Batch<T> = [(Reference<T>, Measurement<T>)];

/// A configuration's name and the function that counts it.
type Count<T> = (&'static str, fn(&Batch<T>) -> T);

/// One function per configuration and scalar, each building its law (once, a negligible share of
/// the count) and running it `ROUNDS` times, so that no two share code callgrind would merge.
macro_rules! counts {
    ($($name:ident: $t:ty => |$batch:ident| $body:expr;)*) => {$(
        #[inline(never)]
        fn $name($batch: &Batch<$t>) -> $t {
            $body
        }
    )*};
}

counts! {
    count_floor_f64: f64 => |batch| rounds(MinimalPid::new, |pid| pid.run(batch));
    count_floor_f32: f32 => |batch| rounds(MinimalPid::new, |pid| pid.run(batch));
    count_pid_crate_f64: f64 => |batch| rounds(pid_crate, |pid| run_pid_crate(pid, batch));
    count_full_f64: f64 => |batch| rounds(|| Pid::new(full_pid_config(), period()).unwrap(), |pid| run(pid, batch));
    count_full_f32: f32 => |batch| rounds(|| Pid::new(full_pid_config(), period()).unwrap(), |pid| run(pid, batch));
    count_plain_f64: f64 => |batch| rounds(|| Pid::new(plain_pid_config(), period()).unwrap(), |pid| run(pid, batch));
    count_plain_f32: f32 => |batch| rounds(|| Pid::new(plain_pid_config(), period()).unwrap(), |pid| run(pid, batch));
    count_reversed_f64: f64 => |batch| rounds(reversed, |pid| run(pid, batch));
    count_reversed_f32: f32 => |batch| rounds(reversed, |pid| run(pid, batch));
}

fn reversed<T: Real>() -> ReversedPid<T> {
    ReversedPid::reversed(full_pid_config(), REVERSAL, T::zero(), period()).unwrap()
}

/// Builds a law and runs `round` on it `ROUNDS` times, summing what each round returns.
#[inline(always)]
fn rounds<T: Real, L>(build: impl FnOnce() -> L, mut round: impl FnMut(&mut L) -> T) -> T {
    let mut law = build();
    (0..ROUNDS).fold(T::zero(), |sum, _| sum + round(&mut law))
}

/// Nanoseconds this thread has run on a CPU (Linux: `/proc/thread-self/schedstat`), which,
/// unlike the wall-clock time criterion measures, leaves out the time spent waiting for a CPU on
/// a loaded machine.
fn cpu_time_ns() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    text.split_whitespace().next()?.parse().ok()
}

/// Runs `count` for at least `seconds` of CPU time and prints the CPU time per step (the
/// clock advances at scheduler ticks, a few ms, hence the long run).
fn time<T>(name: &str, count: fn(&Batch<T>) -> T, batch: &Batch<T>, seconds: f64) {
    let Some(start) = cpu_time_ns() else {
        return println!("{name:<22} no CPU clock (/proc/thread-self/schedstat)");
    };
    let (mut calls, mut elapsed) = (0, 0);
    while (elapsed as f64) < seconds * 1e9 {
        black_box(count(black_box(batch)));
        calls += 1;
        elapsed = cpu_time_ns().unwrap_or(start) - start;
    }
    let per_step = elapsed as f64 / (calls * ROUNDS * common::SAMPLES) as f64;
    println!("{name:<22} {per_step:8.3} ns per step (CPU time over {calls} runs)");
}

fn main() {
    let (f64s, f32s) = (batch::<f64>(), batch::<f32>());
    let f64_counts: [Count<f64>; 5] = [
        ("floor_f64", count_floor_f64),
        ("pid_crate_f64", count_pid_crate_f64),
        ("full_f64", count_full_f64),
        ("plain_f64", count_plain_f64),
        ("reversed_f64", count_reversed_f64),
    ];
    let f32_counts: [Count<f32>; 4] = [
        ("floor_f32", count_floor_f32),
        ("full_f32", count_full_f32),
        ("plain_f32", count_plain_f32),
        ("reversed_f32", count_reversed_f32),
    ];
    // `--time S`: CPU times over S seconds each; otherwise one pass of each, for callgrind.
    let args: Vec<String> = std::env::args().collect();
    match args.iter().position(|a| a == "--time") {
        Some(i) => {
            let seconds = args.get(i + 1).and_then(|n| n.parse().ok()).unwrap_or(1.0);
            f64_counts.iter().for_each(|&(name, count)| time(name, count, &f64s, seconds));
            f32_counts.iter().for_each(|&(name, count)| time(name, count, &f32s, seconds));
        }
        None => {
            for (_, count) in f64_counts {
                black_box(count(black_box(&f64s)));
            }
            for (_, count) in f32_counts {
                black_box(count(black_box(&f32s)));
            }
            println!("{ROUNDS} rounds of {} samples per configuration", common::SAMPLES);
        }
    }
}
