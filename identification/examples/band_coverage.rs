//! The coverage of the fitted curve's band over the coverage suite's 200 logs: the fraction of
//! grid points, over every reported curve, at which the true curve lies within two reported
//! standard errors of the fitted one.
//!
//! `cargo run --release -p stiction-identification --example band_coverage`

#[path = "../tests/coverage_suite/mod.rs"]
#[allow(dead_code)] // the suite's table is the `coverage` example's; here only its logs
mod coverage;

#[path = "../tests/band_suite/mod.rs"]
mod band;

use std::process::ExitCode;

fn main() -> ExitCode {
    if let Some(extra) = std::env::args().nth(1) {
        eprintln!("error: `{extra}`: this example takes no options");
        return ExitCode::FAILURE;
    }
    for line in band::render(&band::band(0..200)) {
        println!("{line}");
    }
    ExitCode::SUCCESS
}
