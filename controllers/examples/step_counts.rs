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
//! `ROUNDS * 1024` is the instructions per step (the construction is outside it).

use std::hint::black_box;

use stiction_controllers::{Measurement, Pid, Real, Reference, ReversedPid};

#[path = "../benches/common/mod.rs"]
mod common;
use common::{batch, run};
#[path = "../benches/common/baselines.rs"]
mod baselines;
use baselines::{
    MinimalPid, REVERSAL, full_pid_config, pid_crate, plain_pid_config, run_pid_crate,
};

/// Batches per configuration.
const ROUNDS: usize = 100;

type Batch<T> = [(Reference<T>, Measurement<T>)];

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
    count_floor_f64: f64 => |batch| rounds(|| MinimalPid::new(), |pid| pid.run(batch));
    count_floor_f32: f32 => |batch| rounds(|| MinimalPid::new(), |pid| pid.run(batch));
    count_pid_crate_f64: f64 => |batch| rounds(pid_crate, |pid| run_pid_crate(pid, batch));
    count_full_f64: f64 => |batch| rounds(|| Pid::new(full_pid_config()).unwrap(), |pid| run(pid, batch));
    count_full_f32: f32 => |batch| rounds(|| Pid::new(full_pid_config()).unwrap(), |pid| run(pid, batch));
    count_plain_f64: f64 => |batch| rounds(|| Pid::new(plain_pid_config()).unwrap(), |pid| run(pid, batch));
    count_plain_f32: f32 => |batch| rounds(|| Pid::new(plain_pid_config()).unwrap(), |pid| run(pid, batch));
    count_reversed_f64: f64 => |batch| rounds(reversed, |pid| run(pid, batch));
    count_reversed_f32: f32 => |batch| rounds(reversed, |pid| run(pid, batch));
}

fn reversed<T: Real>() -> ReversedPid<T> {
    ReversedPid::reversed(full_pid_config(), REVERSAL, T::zero()).unwrap()
}

/// Builds a law and runs `round` on it `ROUNDS` times, summing what each round returns.
#[inline(always)]
fn rounds<T: Real, L>(build: impl FnOnce() -> L, mut round: impl FnMut(&mut L) -> T) -> T {
    let mut law = build();
    (0..ROUNDS).fold(T::zero(), |sum, _| sum + round(&mut law))
}

fn main() {
    let (f64s, f32s) = (batch::<f64>(), batch::<f32>());
    for count in
        [count_floor_f64, count_pid_crate_f64, count_full_f64, count_plain_f64, count_reversed_f64]
    {
        black_box(count(black_box(&f64s)));
    }
    for count in [count_floor_f32, count_full_f32, count_plain_f32, count_reversed_f32] {
        black_box(count(black_box(&f32s)));
    }
    println!("{ROUNDS} rounds of {} samples per configuration", common::SAMPLES);
}
