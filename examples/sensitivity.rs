//! How the paper's claim (PID / reversed-integral error ratios) depends on what the paper does
//! not state: the loop bandwidth, the friction level and model, and the speed of the circle.
//!
//! Each row varies one setting of the base scenario (the circle's options; the paper's by
//! default). A row whose plate did not follow the circle is marked and has no ratio.
//!
//! `cargo run --release --example sensitivity -- --help` lists the options.

use stiction_app::cli as common;

use std::io::{self, Write};
use std::path::PathBuf;

use clap::Parser;
use stiction::paper::Comparison;
use stiction::simulation::Recording;
use stiction::{CircleScenario, FrictionKind, paper};

/// PID / reversed-integral error ratios as one setting of the circle scenario varies.
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    /// The base scenario that each row varies.
    #[command(flatten)]
    circle: common::CircleArgs,
    /// Folder for the table as JSON (sensitivity.json).
    #[arg(long, default_value = "out/sensitivity")]
    out: PathBuf,
    /// Print the table as one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

/// One varied setting and its outcome (`None`: the plate did not track under one of the laws).
struct Row {
    label: String,
    scenario: CircleScenario,
    comparison: Option<Comparison>,
}

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, given } = common::parse::<Args>()?;
    // Every row is error statistics: the runs keep the plate only.
    let base = CircleScenario { recording: Recording::Plate, ..common::circle_of(&args.circle)? };
    common::check_out(&args.out)?;
    // The base must track, or every row inherits the failure.
    let comparison = base.compare().map_err(common::explain)?;
    common::Changes::of_options(&given).circle_followed(&comparison)?;
    let mut rows = Vec::new();
    for (label, scenario) in variations(&base, args.circle.friction)? {
        let comparison = scenario.compare().map_err(common::explain)?;
        let tracked = common::Changes::default().circle_followed(&comparison).is_ok();
        if !tracked {
            eprintln!("warning: {label}: the plate did not follow the circle; no ratio");
        }
        rows.push(Row { label, scenario, comparison: tracked.then_some(comparison) });
    }
    let summary = summary(&base, &rows);
    let json = args.out.join("sensitivity.json");
    std::fs::write(&json, serde_json::to_string_pretty(&summary)?)?;
    let mut out = common::stdout();
    if args.json {
        common::write_json(&mut out, &summary)?;
    } else {
        print_table(&mut out, &base, &rows)?;
        common::write_paths(&mut out, &[json])?;
    }
    Ok(())
}

/// The rows: each setting the paper leaves open, varied alone about `base`, whose friction is
/// the preset of `kind` (any model of the plants crate); the model rows are the comparison's.
fn variations(
    base: &CircleScenario,
    kind: stiction::plants::FrictionKind,
) -> Result<Vec<(String, CircleScenario)>, Box<dyn std::error::Error>> {
    let base = *base;
    let mut rows: Vec<(String, CircleScenario)> = Vec::new();
    for hz in [10.0, 15.0, 20.0, 30.0] {
        rows.push((
            format!("bandwidth {hz} Hz"),
            CircleScenario { bandwidth: 2.0 * std::f64::consts::PI * hz, ..base },
        ));
    }
    for coulomb in [0.2, 0.4, 0.8, 1.2] {
        let scenario = base.with_friction(kind, coulomb).map_err(common::explain)?;
        rows.push((format!("friction F_c = {coulomb} N"), scenario));
    }
    for friction in FrictionKind::ALL {
        // The base's level under every model: one that needs a positive level (Karnopp's
        // band, LuGre's bristles) refuses a base of 0 N, named as the `--coulomb` it is.
        let level = base.axis.coulomb();
        let scenario = base.with_friction(friction, level).map_err(common::explain)?;
        rows.push((format!("model {}", friction.name()), scenario));
    }
    for period in [0.5, 1.0, 2.0, 4.0] {
        rows.push((
            format!("circle period {period} s"),
            CircleScenario { circle_period: period, ..base },
        ));
    }
    rows.push((
        "sensor 5 um + 1 um noise".into(),
        base.with_sensor(paper::SENSOR_RESOLUTION, 1e-6),
    ));
    Ok(rows)
}

fn print_table(out: &mut impl Write, base: &CircleScenario, rows: &[Row]) -> io::Result<()> {
    writeln!(
        out,
        "PID / reversed-integral radial error, max and rms (paper: {:.2}, {:.2}); base: {}, \
         F_c = {} N, {:.1} Hz, {} s per revolution\n",
        paper::reported::MAX_RATIO,
        paper::reported::RMS_RATIO,
        base.axis.friction_name(),
        base.axis.coulomb(),
        base.bandwidth / (2.0 * std::f64::consts::PI),
        base.circle_period
    )?;
    writeln!(
        out,
        "{:<28} {:>10} {:>10} {:>14} {:>14}",
        "varied", "max ratio", "rms ratio", "PID max (mm)", "rev. max (mm)"
    )?;
    for row in rows {
        match &row.comparison {
            Some(c) => writeln!(
                out,
                "{:<28} {:>10.2} {:>10.2} {:>14.4} {:>14.4}",
                row.label,
                c.max_ratio(),
                c.rms_ratio(),
                c.pid.radial.max * 1e3,
                c.reversed.radial.max * 1e3
            )?,
            None => writeln!(out, "{:<28} {:>10}", row.label, "did not track")?,
        }
    }
    Ok(())
}

fn summary(base: &CircleScenario, rows: &[Row]) -> serde_json::Value {
    let row = |r: &Row| {
        let result = r.comparison.as_ref().map(|c| {
            serde_json::json!({
                "ratio": { "max": c.max_ratio(), "rms": c.rms_ratio() },
                "pid_max_radial_error_m": c.pid.radial.max,
                "reversed_max_radial_error_m": c.reversed.radial.max,
            })
        });
        serde_json::json!({
            "varied": r.label,
            "scenario": common::scenario_json(&r.scenario),
            "tracked": r.comparison.is_some(),
            "result": result,
        })
    };
    serde_json::json!({
        "base": common::scenario_json(base),
        "paper_ratio": { "max": paper::reported::MAX_RATIO, "rms": paper::reported::RMS_RATIO },
        "rows": rows.iter().map(row).collect::<Vec<_>>(),
    })
}
