//! The coverage table of the identification's standard errors over `--logs` simulated logs
//! (default 200): per parameter, the logs, those whose report flags the parameter, and of the
//! others the fraction whose truth lies within two and three reported standard errors.
//!
//! `cargo run --release -p stiction-identification --example coverage`

#[path = "../tests/coverage_suite/mod.rs"]
mod coverage;

use std::process::ExitCode;

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let logs: u64 = match (args.next().as_deref(), args.next()) {
        (None, _) => 200,
        (Some("--logs"), Some(n)) => match n.parse() {
            Ok(n) if n > 0 => n,
            _ => {
                eprintln!("error: --logs: `{n}` is not a positive whole number");
                return ExitCode::FAILURE;
            }
        },
        (Some("--logs"), None) => {
            eprintln!("error: --logs: needs a number of logs");
            return ExitCode::FAILURE;
        }
        (Some(other), _) => {
            eprintln!("error: `{other}`: the only option is `--logs N`");
            return ExitCode::FAILURE;
        }
    };
    if let Some(extra) = args.next() {
        eprintln!("error: `{extra}`: the only option is `--logs N`");
        return ExitCode::FAILURE;
    }
    let (rows, failed) = coverage::table(0..logs);
    for line in coverage::render(&rows, failed) {
        println!("{line}");
    }
    ExitCode::SUCCESS
}
