//! A driver for instruction counts of the circle (`benches/circle.rs` measures time): runs the
//! bench's 2 s PID circle `count` times, as the scenario keeps its full record, keeps the plate
//! only, or as the hand-written baseline of `benches/common/circle_baseline.rs`.
//!
//! `valgrind --tool=callgrind --dump-instr=no target/release/examples/circle_profile full 1`
//! (`full`, `plate` or `baseline`; the count defaults to 1). Subtract a run with count 0 for the
//! set-up, and divide by the 2 simulated seconds.

#[path = "../benches/common/circle_baseline.rs"]
mod circle_baseline;
use stiction_app::cli as common;

use std::hint::black_box;

use clap::{Parser, ValueEnum};
use stiction::simulation::Recording;
use stiction::{CircleScenario, Method};

/// Runs the bench's 2 s PID circle for an instruction count.
#[derive(Parser)]
#[command(allow_negative_numbers = true)]
struct Args {
    /// What to run.
    #[arg(value_enum, default_value = "full")]
    run: Run,
    /// How many times (0 for the set-up alone).
    #[arg(default_value_t = 1)]
    count: usize,
}

/// The runs to count.
#[derive(Clone, Copy, ValueEnum)]
enum Run {
    /// The scenario keeping its full record.
    Full,
    /// The scenario keeping the plate only.
    Plate,
    /// The hand-written baseline.
    Baseline,
}

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

/// A bad argument is one line naming it, as in the other examples.
fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args = common::parse::<Args>()?.args;
    let scenario = CircleScenario { warmup_revolutions: 0.0, ..CircleScenario::paper() };
    let plate = CircleScenario { recording: Recording::Plate, ..scenario };
    for _ in 0..args.count {
        let max = match args.run {
            Run::Full => scenario.run(Method::Pid)?.radial.max,
            Run::Plate => plate.run(Method::Pid)?.radial.max,
            Run::Baseline => circle_baseline::radial_pid(black_box(&scenario)).max,
        };
        println!("max radial error {:.6} mm", black_box(max) * 1e3);
    }
    Ok(())
}
