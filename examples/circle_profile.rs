//! A driver for instruction counts of the circle (`benches/circle.rs` measures time): runs the
//! bench's 2 s PID circle `count` times, as the scenario keeps its full record, keeps the plate
//! only, or as the hand-written baseline of `benches/common/circle_baseline.rs`.
//!
//! `valgrind --tool=callgrind --dump-instr=no target/release/examples/circle_profile full 1`
//! (`full`, `plate` or `baseline`; the count defaults to 1). Subtract a run with count 0 for the
//! set-up, and divide by the 2 simulated seconds.

#[path = "../benches/common/circle_baseline.rs"]
mod circle_baseline;

use std::hint::black_box;

use stiction::{CircleScenario, Method, Recording};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let which = args.next().unwrap_or_else(|| "full".into());
    let count: usize = args.next().map_or(Ok(1), |n| n.parse())?;
    let scenario = CircleScenario { warmup_revolutions: 0.0, ..CircleScenario::paper() };
    let plate = CircleScenario { recording: Recording::Plate, ..scenario };
    for _ in 0..count {
        let max = match which.as_str() {
            "full" => scenario.run(Method::Pid)?.radial.max,
            "plate" => plate.run(Method::Pid)?.radial.max,
            "baseline" => circle_baseline::radial_pid(black_box(&scenario)).max,
            other => return Err(format!("unknown run {other:?}: full, plate or baseline").into()),
        };
        println!("{which}: max radial error {:.6} mm", black_box(max) * 1e3);
    }
    Ok(())
}
