//! Runs each loop of `benches/axis.rs` (the 1-axis closed loop of `stiction.simulate`: a PID at
//! 1 kHz, 10 sub-steps, Stribeck friction) in its own function, for callgrind: its instruction
//! counts do not move with the machine's load, where the criterion times do.
//!
//! ```sh
//! cargo build --release --example axis_counts
//! valgrind --tool=callgrind --dump-instr=no --callgrind-out-file=/tmp/axis.out \
//!     target/release/examples/axis_counts
//! callgrind_annotate --inclusive=yes /tmp/axis.out | grep axis_counts::count_
//! ```
//!
//! Each `count_*` function runs its loop `rounds` times (10 unless given): its inclusive count
//! divided by `rounds` is the instructions per run, 1 s simulated (building the controller is a
//! negligible share; the reference table is built once, outside). With a loop's name (and a
//! count of rounds, and a simulated duration in seconds, 1 unless given; `all` for every loop)
//! only that loop runs, for a profiler:
//!
//! ```sh
//! perf record -F 20000 -g target/release/examples/axis_counts simulate_axis_table 20000
//! ```

use std::hint::black_box;

use stiction::controllers::{Pid, PidConfig};
use stiction::simulation::{Axis, Rates, SensingConfig, simulate_axis};
use stiction::trajectories::Sine;

#[path = "../benches/common/axis_baseline.rs"]
mod axis_baseline;
use axis_baseline::{Plant, positions, tabulate};
use clap::Parser;
use stiction::trajectories::{Tabulated, Trajectory};
use stiction_app::cli as common;

/// A loop's counting function: its rounds' summed final positions.
type Count = fn(&Loop<'_>, usize) -> f64;

/// Runs each loop of `benches/axis.rs` for an instruction count or a profile.
#[derive(Parser)]
#[command(allow_negative_numbers = true)]
struct Args {
    /// The loop to run: `simulate_axis_table`, `simulate_axis_sine`, `floor`,
    /// `floor_reciprocal`, or `all`.
    #[arg(default_value = "all", value_parser = ["all", "simulate_axis_table", "simulate_axis_sine", "floor", "floor_reciprocal"])]
    run: String,
    /// Runs of each loop, at least 1.
    #[arg(default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..))]
    rounds: u32,
    /// Simulated time of a run, s: at least one period (0.001) and at most 600 (the longest
    /// record, 600,000 periods).
    #[arg(default_value_t = 1.0, value_parser = duration)]
    duration: f64,
}

/// A simulated duration (s) from the command line: at least one period of 1 ms (a shorter run
/// is one tick at rest, and its time per simulated second a division by almost nothing) and at
/// most what a record holds ([`Rates::MAX_TICKS`] periods).
fn duration(text: &str) -> Result<f64, String> {
    let seconds: f64 = text.parse().map_err(|_| format!("not a number of seconds: {text}"))?;
    let (period, longest) = (1e-3, Rates::MAX_TICKS as f64 * 1e-3);
    if (period..=longest).contains(&seconds) {
        Ok(seconds)
    } else {
        Err(format!("must be at least {period} s (one period) and at most {longest} s: {text}"))
    }
}

/// Everything the loops read, built once.
struct Loop<'a> {
    axis: Axis,
    pid: PidConfig<f64>,
    sensing: SensingConfig,
    sine: Sine<f64>,
    table: Tabulated<'a, f64>,
    positions: Vec<f64>,
    plant: Plant,
    /// Simulated time of a run, s.
    duration: f64,
}

/// Runs `run` `rounds` times, summing what each returns (its final position), so that the
/// work is observable.
#[inline(always)]
fn sum_rounds(rounds: usize, mut run: impl FnMut() -> f64) -> f64 {
    (0..rounds).fold(0.0, |sum, _| sum + run())
}

/// One run of `simulate_axis` along `path`: its final position.
#[inline(always)]
fn simulate(l: &Loop<'_>, path: &impl Trajectory<Scalar = f64, Point = f64>) -> f64 {
    let pid = Pid::new(l.pid, l.axis.actuator.period).unwrap();
    let record = simulate_axis(&l.axis, &l.sensing, pid, black_box(path), l.duration).unwrap();
    black_box(record).samples.last().map_or(0.0, |s| s.position)
}

#[inline(never)]
fn count_simulate_axis_table(l: &Loop<'_>, rounds: usize) -> f64 {
    sum_rounds(rounds, || simulate(l, &l.table))
}

#[inline(never)]
fn count_simulate_axis_sine(l: &Loop<'_>, rounds: usize) -> f64 {
    sum_rounds(rounds, || simulate(l, &l.sine))
}

#[inline(never)]
fn count_floor(l: &Loop<'_>, rounds: usize) -> f64 {
    sum_rounds(rounds, || {
        axis_baseline::run::<false>(&l.plant, black_box(&l.positions), |_, _, _| ()).position
    })
}

#[inline(never)]
fn count_floor_reciprocal(l: &Loop<'_>, rounds: usize) -> f64 {
    sum_rounds(rounds, || {
        axis_baseline::run::<true>(&l.plant, black_box(&l.positions), |_, _, _| ()).position
    })
}

/// The thread's time on a CPU so far (s), which a loaded machine disturbs less than the
/// wall clock: Linux's `/proc/thread-self/schedstat`; `None` elsewhere.
fn cpu_time() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let nanoseconds: f64 = stat.split_whitespace().next()?.parse().ok()?;
    Some(nanoseconds * 1e-9)
}

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let (axis, pid, sensing, sine) = axis_baseline::simulate_speed_loop();
    let h = axis.actuator.period.seconds();
    let args = common::parse::<Args>()?.args;
    let (rounds, duration) = (args.rounds as usize, args.duration);
    let samples = tabulate(&sine, h, duration);
    let table = Tabulated::new(h, &samples).expect("a tabulated sine is a valid table");
    let positions = positions(&samples);
    let plant = Plant::of(&axis, &pid);
    let l = Loop { axis, pid, sensing, sine, table, positions, plant, duration };
    let counts: [(&str, Count); 4] = [
        ("simulate_axis_table", count_simulate_axis_table),
        ("simulate_axis_sine", count_simulate_axis_sine),
        ("floor", count_floor),
        ("floor_reciprocal", count_floor_reciprocal),
    ];
    let chosen = counts.iter().filter(|(name, _)| args.run == "all" || args.run == *name);
    for (name, count) in chosen {
        let (wall, cpu) = (std::time::Instant::now(), cpu_time());
        let mean = count(&l, rounds) / rounds as f64;
        let per_run = |seconds: f64| seconds / rounds as f64 / duration * 1e6;
        let wall = per_run(wall.elapsed().as_secs_f64());
        // The kernel accounts CPU time in scheduler ticks (milliseconds): a shorter span reads
        // as zero or one tick, so it is only reported over a tenth of a second or more.
        let cpu = match cpu.zip(cpu_time()) {
            Some((a, b)) if b - a >= 0.1 => format!("{:.1} us of CPU", per_run(b - a)),
            Some(_) => "too short a run to read its CPU time: give more rounds".to_owned(),
            None => "no CPU time on this system".to_owned(),
        };
        println!(
            "{name}: {wall:.1} us of wall-clock time per simulated second ({cpu}), \
             final position {mean:.6e} m"
        );
    }
    Ok(())
}
