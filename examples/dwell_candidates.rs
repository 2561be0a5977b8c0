//! The candidates for stopping the reversed integral's hunting at a dwell, measured on the method
//! comparison's point-to-point path: the max tracking error of each (µm) on Coulomb, Stribeck +
//! Karnopp and LuGre friction, nominal and with the 5 µm sensor, beside the PID's and the paper's
//! reversed integral's. Each candidate is the dwell-aware reversed integral
//! (`stiction::controllers::DwellReversedPid`) with one setting of its design changed.
//!
//! `cargo run --release --example dwell_candidates -- --help` lists the options.

use stiction_app::cli as common;

use std::io::Write;
use std::path::PathBuf;

use clap::Parser;
use rayon::prelude::*;
use stiction::paper::{Case, Condition, Method, MethodComparison, MethodDesign, PathKind};
use stiction::plants::FrictionKind;

/// The dwell-aware reversed integral's candidates on the point-to-point path.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// Folder for the table as JSON (dwell_candidates.json).
    #[arg(long, default_value = "out/dwell_candidates")]
    out: PathBuf,
}

/// One candidate: its label, its method and how it changes the comparison's design.
struct Candidate {
    label: &'static str,
    method: Method,
    change: fn(&mut MethodDesign),
}

const CANDIDATES: [Candidate; 8] = [
    Candidate { label: "PID", method: Method::Pid, change: |_| {} },
    Candidate {
        label: "paper's reversed integral",
        method: Method::ReversedIntegral,
        change: |_| {},
    },
    Candidate {
        label: "restored at the move, bled 20 ms, first move from zero",
        method: Method::ReversedDwell,
        change: |d| d.initial_friction = 0.0,
    },
    Candidate {
        label: "first move from F_c / K_t, integral held",
        method: Method::ReversedDwell,
        change: |d| d.dwell_bleed_time_constant = f64::INFINITY,
    },
    Candidate {
        label: "... integral bled, 5 ms",
        method: Method::ReversedDwell,
        change: |d| d.dwell_bleed_time_constant = 0.005,
    },
    Candidate {
        label: "... integral bled, 20 ms (the comparison's)",
        method: Method::ReversedDwell,
        change: |_| {},
    },
    Candidate {
        label: "... integral bled, 100 ms",
        method: Method::ReversedDwell,
        change: |d| d.dwell_bleed_time_constant = 0.1,
    },
    Candidate {
        label: "... in-position band 10 um, as load",
        method: Method::ReversedDwell,
        change: |d| d.in_position_band = 10e-6,
    },
];

const FRICTIONS: [FrictionKind; 3] =
    [FrictionKind::Coulomb, FrictionKind::Karnopp, FrictionKind::LuGre];
const CONDITIONS: [Condition; 2] = [Condition::Nominal, Condition::Sensor];

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, .. } = common::parse::<Args>()?;
    common::check_out(&args.out)?;
    let comparison = MethodComparison::paper();
    let cells: Vec<(usize, FrictionKind, Condition)> = (0..CANDIDATES.len())
        .flat_map(|c| FRICTIONS.into_iter().flat_map(move |f| CONDITIONS.map(|k| (c, f, k))))
        .collect();
    let errors = cells
        .par_iter()
        .map(|&(c, friction, condition)| {
            let candidate = &CANDIDATES[c];
            let case = Case {
                path: PathKind::PointToPoint,
                friction,
                condition,
                method: candidate.method,
            };
            let mut design = comparison.design(&case)?;
            (candidate.change)(&mut design);
            let record = comparison.record(&case, &design)?;
            Ok(comparison.evaluate(&case, &record).max)
        })
        .collect::<Result<Vec<f64>, stiction::paper::Error>>()
        .map_err(common::explain)?;
    let per_row = FRICTIONS.len() * CONDITIONS.len();
    let mut out = common::stdout();
    writeln!(
        out,
        "max tracking error on the point-to-point path, um: nominal / 5 um sensor + noise"
    )?;
    writeln!(out)?;
    writeln!(
        out,
        "{:<56} {:>17} {:>17} {:>17}",
        "candidate", "Coulomb", "Stribeck+Karnopp", "LuGre"
    )?;
    let mut rows = Vec::new();
    for (candidate, row) in CANDIDATES.iter().zip(errors.chunks(per_row)) {
        let cells: Vec<String> =
            row.chunks(2).map(|p| format!("{:.1} / {:.1}", p[0] * 1e6, p[1] * 1e6)).collect();
        writeln!(
            out,
            "{:<56} {:>17} {:>17} {:>17}",
            candidate.label, cells[0], cells[1], cells[2]
        )?;
        rows.push(serde_json::json!({ "candidate": candidate.label, "max_error_m": row }));
    }
    let json = args.out.join("dwell_candidates.json");
    std::fs::write(&json, serde_json::to_string_pretty(&rows)?)?;
    common::write_paths(&mut out, &[json])?;
    Ok(())
}
