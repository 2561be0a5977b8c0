//! One axis, yours or the paper's, under any of the methods along a path of your choice: prints
//! the tracking-error table, writes a figure and, with `--csv`, the time series.
//!
//! `cargo run --release --example axis -- --help` lists the options.

use stiction_app::cli as common;

use std::io::{self, Write};
use std::path::{Path, PathBuf};

use clap::Parser;
use stiction::design::PolePlacement;
use stiction::paper::MethodDesign;
use stiction::setup::PathShape;
use stiction::simulation::figures::{self, Panel, Series, colours};
use stiction::simulation::{AxisRecord, ErrorStats, Travel};
use stiction::{Method, Setup};
use stiction_core::validate;

/// One axis under each chosen method along one path.
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    /// Methods to run (repeat the option, or separate with commas).
    #[arg(
        long,
        value_parser = common::MethodParser::ALL,
        value_delimiter = ',',
        default_values = ["pid", "reversed-integral"]
    )]
    method: Vec<Method>,
    /// The path: a sine, or moves out and back with dwells.
    #[arg(long, value_enum, default_value = "sine")]
    path: PathShape,
    /// Amplitude of the path, m.
    #[arg(long, default_value_t = 1.5e-3)]
    amplitude: f64,
    /// Period of the sine, or duration of each move, s.
    #[arg(long, default_value_t = 1.0)]
    path_period: f64,
    /// Simulated time, s; errors are measured over its second half.
    #[arg(long, default_value_t = 4.0)]
    duration: f64,
    /// Friction model of the axis.
    #[arg(long, value_parser = common::FrictionParser, default_value = "stribeck")]
    friction: stiction::plants::FrictionKind,
    /// Coulomb friction level F_c, N.
    #[arg(long, default_value_t = 0.4)]
    coulomb: f64,
    #[command(flatten)]
    sensor: common::SensorArgs,
    /// Closed-loop bandwidth of the pole placement, Hz.
    #[arg(long, default_value_t = 20.0)]
    bandwidth_hz: f64,
    /// Time constant of the velocity estimate's low-pass filter, s.
    #[arg(long, default_value_t = 1e-3)]
    velocity_filter: f64,
    /// Write the time series as CSV: to this file for one method, to FILE-METHOD.csv for several.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Folder for the figure.
    #[arg(long, default_value = "out/axis")]
    out: PathBuf,
    /// Print the summary as one JSON object instead of the table.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    config: common::ConfigArgs,
    #[command(flatten)]
    drive: common::DriveArgs,
}

/// The path's parameters as the trajectories name them, and the options they come from.
const PATH_OPTIONS: [(&str, &str, bool); 3] = [
    ("period", "--path-period", true),
    // The sine ramps in over one period.
    ("ramp_time", "--path-period", false),
    ("duration", "--duration", true),
];

/// One method's run.
struct Run {
    method: Method,
    error: ErrorStats,
    /// The commanded and measured travel over the measured half.
    travel: Travel,
    record: AxisRecord,
}

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, given } = common::parse::<Args>()?;
    let file = args.config.setup()?;
    let changes = common::Changes::new(&given, &args.config, &file).naming(&PATH_OPTIONS);
    let setup = settings(&args, &given, file)?;
    if args.config.print(&setup)? {
        return Ok(());
    }
    let design =
        PolePlacement::of(&setup.actuator, setup.bandwidth()).map_err(|e| changes.explain(e))?;
    for warning in design.warnings(Some(setup.velocity_estimate.time_constant)) {
        eprintln!("warning: --bandwidth-hz: {warning}");
    }
    setup.sensor.build().map_err(|e| changes.explain(e))?;
    common::check_out(&args.out)?;
    if let Some(csv) = &args.csv {
        common::check_file_folder("--csv", csv)?;
    }
    let mut methods = args.method.clone();
    methods.dedup();
    let runs = methods
        .iter()
        .map(|&method| {
            let mut design =
                MethodDesign::paper(&design, setup.actuator.current_limit, &setup.friction);
            if let Some(gains) = setup.controller.gains {
                design.pid.gains = gains;
            }
            let controller =
                design.build(method, setup.actuator.period).map_err(|e| changes.explain(e))?;
            let record = setup.run_axis(controller).map_err(|e| changes.explain(e))?;
            let from = setup.path.duration / 2.0;
            let run =
                format!("the axis did not follow its path under {}", common::method_name(method));
            let following = record.following(from);
            changes.followed(&run, &following)?;
            Ok(Run { method, error: record.tracking(from), travel: following.travel, record })
        })
        .collect::<Result<Vec<_>, Box<dyn std::error::Error>>>()?;
    let mut written = figures_of(&args.out, &runs)?;
    if let Some(csv) = &args.csv {
        written.extend(write_csv(csv, &runs)?);
    }
    let mut out = common::stdout();
    if args.json {
        common::write_json(&mut out, &summary(&setup, &design, &runs, &written))?;
    } else {
        print_table(&mut out, &setup, &design, &runs)?;
        common::write_paths(&mut out, &written)?;
    }
    Ok(())
}

/// The setup: the paper's or the file's (`setup`), with the options that apply.
fn settings(
    args: &Args,
    given: &[String],
    mut setup: Setup,
) -> Result<Setup, Box<dyn std::error::Error>> {
    let config = &args.config;
    let set = |option| config.applies(given, option);
    config.apply_axis(given, (args.friction, args.coulomb), &args.sensor, &mut setup)?;
    if set("--path") {
        setup.path.shape = args.path;
    }
    if set("--amplitude") {
        setup.path.amplitude = common::checked("--amplitude", args.amplitude, validate::finite)?;
    }
    if set("--path-period") {
        setup.path.period = common::checked("--path-period", args.path_period, validate::positive)?;
    }
    if set("--duration") {
        setup.path.duration = common::checked("--duration", args.duration, validate::positive)?;
    }
    config.apply_design(given, (args.bandwidth_hz, args.velocity_filter), &mut setup)?;
    args.drive.apply(&mut setup)?;
    Ok(setup)
}

fn print_table(
    out: &mut impl Write,
    setup: &Setup,
    design: &PolePlacement,
    runs: &[Run],
) -> io::Result<()> {
    let a = &setup.actuator;
    let axis = setup.axis();
    let path = &setup.path;
    writeln!(
        out,
        "one axis: {} kg, {} N/A, {} friction F_c = {} N; {} path of {} mm, {} s; bandwidth {:.1} Hz",
        a.mass,
        a.force_constant,
        axis.friction_name(),
        axis.coulomb(),
        serde_json::to_value(path.shape)
            .ok()
            .and_then(|v| v.as_str().map(str::to_owned))
            .unwrap_or_default(),
        path.amplitude * 1e3,
        path.period,
        design.bandwidth() / (2.0 * std::f64::consts::PI),
    )?;
    writeln!(out, "tracking error over the second half ({} s):\n", path.duration / 2.0)?;
    writeln!(out, "{:<22} {:>12} {:>12}", "method", "max mm", "rms mm")?;
    for r in runs {
        writeln!(
            out,
            "{:<22} {:>12.4} {:>12.4}",
            r.method.label(),
            r.error.max * 1e3,
            r.error.rms * 1e3
        )?;
    }
    Ok(())
}

fn summary(
    setup: &Setup,
    design: &PolePlacement,
    runs: &[Run],
    written: &[PathBuf],
) -> serde_json::Value {
    let rows: Vec<_> = runs
        .iter()
        .map(|r| {
            serde_json::json!({
                "method": r.method,
                "max_tracking_error_m": r.error.max,
                "rms_tracking_error_m": r.error.rms,
                "travel_m": r.travel,
            })
        })
        .collect();
    serde_json::json!({
        "setup": setup,
        "bandwidth_rad_s": design.bandwidth(),
        "runs": rows,
        "files": written,
    })
}

/// The tracking error of every run against time.
fn figures_of(out: &Path, runs: &[Run]) -> Result<Vec<PathBuf>, figures::PlotError> {
    let palette = [colours::PID, colours::REVERSED, colours::OTHER, colours::COMMAND];
    let series = runs
        .iter()
        .zip(palette.iter().cycle())
        .map(|(r, &colour)| {
            let points = r.record.samples.iter().map(|s| (s.time, s.error() * 1e3)).collect();
            Series::line(r.method.label(), points, colour)
        })
        .collect();
    let panel = Panel {
        title: "Tracking error of the axis".into(),
        x_label: "time (s)".into(),
        y_label: "error (mm)".into(),
        series,
    };
    Ok(figures::write(&out.join("tracking_error"), &[panel])?.to_vec())
}

/// Writes each run's time series (see `stiction::simulation::AXIS_CSV_HEADER`).
fn write_csv(path: &Path, runs: &[Run]) -> Result<Vec<PathBuf>, Box<dyn std::error::Error>> {
    let fail = |e: &dyn std::fmt::Display, file: &Path| common::OptionError {
        option: "--csv",
        message: format!("{}: {e}", file.display()),
    };
    let mut written = Vec::new();
    for r in runs {
        let file = if runs.len() == 1 {
            path.to_path_buf()
        } else {
            let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("axis");
            let slug = r.method.key();
            path.with_file_name(format!("{stem}-{slug}.csv"))
        };
        let writer = std::fs::File::create(&file).map_err(|e| fail(&e, &file))?;
        r.record.write_csv(io::BufWriter::new(writer)).map_err(|e| fail(&e, &file))?;
        written.push(file);
    }
    Ok(written)
}
