//! Friction identification of one axis from a measured log: the moving mass, Coulomb and
//! viscous friction per direction, the Stribeck map, the breakaway force and LuGre's bristles,
//! each with its standard error; a figure of the force-velocity points with the fitted map; and
//! an `axis.toml` that `circle --config`, `compare --config` and `axis --config` read.
//!
//! `cargo run --release --example identify -- --data log.csv --force-constant 0.8`
//! `cargo run --release --example identify -- --simulate` (no hardware: the built-in plant)
//! `cargo run --release --example identify -- --simulate --experiment steps` (and the step
//! experiment after it, for the Stribeck shape through a coarse sensor)

use stiction_app::cli as common;

use std::io::{self, Write};
use std::path::{Path, PathBuf};

use clap::{Parser, ValueEnum};
use stiction::identification::{
    AxisSimulation, Direction, Directions, Estimate, Experiment, ExperimentConfig, IdentifyConfig,
    IdentifyError, Log, Report, StepExperimentConfig, StepFitConfig, WarningKind, friction_samples,
    identify, simulated_friction, step_runs,
};
use stiction::plants::{ActuatorConfig, Friction, FrictionModel};
use stiction::simulation::design::PolePlacement;
use stiction::simulation::figures::{self, Panel, Series, colours};
use stiction::{MeasuredLog, Setup};
use stiction_core::validate;

/// Identify an axis's mass and friction from a log of positions and coil currents.
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    /// The measured log: CSV with the columns time_s, position_m, current_a (velocity_m_s and
    /// force_n optional, ignored here), a header row, evenly spaced rows.
    #[arg(long, value_name = "FILE.csv", required_unless_present = "simulate")]
    data: Option<PathBuf>,
    /// The actuator's force constant K_t, N/A (the fit's scale: force = K_t i).
    #[arg(long, required_unless_present = "simulate")]
    force_constant: Option<f64>,
    /// Record the identification experiment on the built-in plant (0.044 kg, 0.8 N/A, Stribeck
    /// F_c 0.4 N, F_s 0.6 N, v_s 1 mm/s, viscous 2 N s/m) under a 20 kHz, 250 Hz loop (with
    /// `--experiment steps`: 1 kHz, 20 Hz), write its log to the output folder, and identify
    /// that.
    #[arg(long, conflicts_with = "data")]
    simulate: bool,
    /// With --simulate: the experiments recorded. `steps` adds three runs of the step
    /// experiment at 1 kHz (current steps a few mN above the breakaway, open loop, through the
    /// same sensor) after the steady-speed one, fitted by simulating them; its mass, friction
    /// levels, v_s and exponent replace the steady-speed fit's.
    #[arg(long, value_enum, default_value = "steady")]
    experiment: ExperimentArg,
    #[command(flatten)]
    sensor: common::SensorArgs,
    /// Folder for the figure, the simulated log and axis.toml.
    #[arg(long, default_value = "out/identify")]
    out: PathBuf,
    /// Print the result as one JSON object instead of the table.
    #[arg(long)]
    json: bool,
}

/// The simulated experiments, as options.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum ExperimentArg {
    /// The steady-speed experiment with its ramps, under the stiff 20 kHz loop.
    Steady,
    /// The steady-speed experiment, then the step experiment.
    Steps,
}

/// The loop bandwidth of the steady-speed run before the steps, rad/s: the paper's 20 Hz.
const PAPER_BANDWIDTH: f64 = 2.0 * std::f64::consts::PI * 20.0;

/// Runs of the step experiment, each from the last one's fitted breakaway.
const STEP_RUNS: usize = 3;

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args = common::parse::<Args>()?.args;
    common::check_out(&args.out)?;
    if args.experiment == ExperimentArg::Steps && !args.simulate {
        // clap's `requires` does not hold an option with a default value to it.
        let message = "`steps` is an experiment to simulate: it needs --simulate".into();
        return Err(common::OptionError { option: "--experiment", message }.into());
    }
    let mut written = Vec::new();
    let (log, force_constant) = if args.simulate {
        let (log, path) = simulate(&args)?;
        written.push(path);
        (log, ActuatorConfig::<f64>::paper().force_constant)
    } else {
        let data = args.data.as_ref().expect("clap requires --data without --simulate");
        let kt = args.force_constant.expect("clap requires --force-constant without --simulate");
        let kt = common::checked("--force-constant", kt, validate::positive)?;
        let log = MeasuredLog::from_path(data, 2).map_err(|e| common::OptionError {
            option: "--data",
            message: format!("{}: {e}", data.display()),
        })?;
        (log, kt)
    };
    // From the positions alone, as on a real axis (a simulated log's velocity is the truth).
    let view = Log { velocity: None, ..log.view() };
    let config = IdentifyConfig::for_period(force_constant, log.median_period());
    let report = identify(&view, &config).map_err(|e| common::OptionError {
        option: option_of(&e, &args),
        message: e.to_string(),
    })?;
    let report = if args.experiment == ExperimentArg::Steps {
        let (report, paths) = steps(&args, report)?;
        written.extend(paths);
        report
    } else {
        report
    };
    let samples = friction_samples(&view, &config, report.mass.value)?;
    written.extend(figure(&args.out, &report, &samples)?);
    // The report comes first even when the log does not make an axis: what it did determine,
    // and the warnings that say what it did not, are what to change the experiment by.
    let axis = write_axis(&args.out.join("axis.toml"), &report, log_option(&args));
    written.extend(axis.as_ref().ok().cloned());
    let mut out = common::stdout();
    if args.json {
        common::write_json(&mut out, &summary(&report, &written))?;
    } else {
        print_table(&mut out, &report)?;
        common::write_paths(&mut out, &written)?;
    }
    axis.map(drop)
}

/// The option an identification's error comes from: `--force-constant` for the force constant
/// (a subnormal one, or one whose forces overflow), the sensor's `--noise` for positions whose
/// derivatives overflow in a simulation, the log's option otherwise (see [`log_option`]).
fn option_of(error: &IdentifyError, args: &Args) -> &'static str {
    match error {
        IdentifyError::Config(e) if !args.simulate && e.parameter == "force_constant" => {
            "--force-constant"
        }
        IdentifyError::Overflow { quantity: "velocity" | "acceleration", .. } if args.simulate => {
            "--noise"
        }
        _ => log_option(args),
    }
}

/// The option a log that determines too little comes from: `--data`, or for the simulated
/// experiment the sensor options that degrade it (its plant and loop are fixed, and identify
/// with an ideal sensor), else `--simulate`.
fn log_option(args: &Args) -> &'static str {
    let sensor = &args.sensor;
    match (args.simulate, sensor.noise > 0.0, sensor.resolution > 0.0) {
        (false, ..) => "--data",
        (true, true, true) => "--noise and --resolution",
        (true, true, false) => "--noise",
        (true, false, true) => "--resolution",
        (true, false, false) => "--simulate",
    }
}

/// The step experiment's runs on the built-in plant at 1 kHz (the paper's actuator, open
/// loop), from the steady-speed `report`'s breakaway, fitted together; the combined report and
/// the logs' paths.
fn steps(
    args: &Args,
    report: Report,
) -> Result<(Report, Vec<PathBuf>), Box<dyn std::error::Error>> {
    let actuator = ActuatorConfig::<f64>::paper();
    let bound = StepExperimentConfig::breakaway_bound(&report).ok_or(common::OptionError {
        option: log_option(args),
        message: "the steady-speed log shows no breakaway to set the steps by".into(),
    })?;
    let first = StepExperimentConfig::paper_axis(bound / actuator.force_constant);
    // Open loop: the PID of the design is not used.
    let design = PolePlacement::of(&actuator, PAPER_BANDWIDTH)?;
    let axis = AxisSimulation::new(
        actuator,
        simulated_friction().build()?.into(),
        args.sensor.config(),
        &design,
    );
    let record = |steps: &_| {
        axis.record_steps(steps)
            .map_err(|e| Box::new(stiction::Error::from(e)) as Box<dyn std::error::Error>)
    };
    let fit_config = StepFitConfig::new(actuator.force_constant);
    let (logs, fit) = step_runs(first, STEP_RUNS, &report, &fit_config, record)?;
    let mut paths = Vec::new();
    for (k, log) in logs.iter().enumerate() {
        let path = args.out.join(format!("step_log_{}.csv", k + 1));
        log.write_path(&path)?;
        paths.push(path);
    }
    Ok((report.with_steps(&fit), paths))
}

/// The experiment recorded on the built-in plant, and the log's path.
fn simulate(args: &Args) -> Result<(MeasuredLog, PathBuf), Box<dyn std::error::Error>> {
    let truth = simulated_friction();
    let sensor = args.sensor.config();
    sensor.build().map_err(|e| common::explain(e))?;
    let friction = truth.build()?.into();
    let (axis, experiment) = if args.experiment == ExperimentArg::Steps {
        // The paper's 1 kHz axis under a 20 Hz pole placement, as the step experiment's runs:
        // through a coarse sensor the stiff loop's jitter leaves a start the step fit cannot
        // use (a mass and Coulomb levels tens of per cent off).
        let actuator = ActuatorConfig::paper();
        let design = PolePlacement::of(&actuator, PAPER_BANDWIDTH)?;
        let axis = AxisSimulation::new(actuator, friction, sensor, &design);
        (axis, Experiment::new(ExperimentConfig::paper_axis())?)
    } else {
        let axis = AxisSimulation::stiff(ActuatorConfig::paper(), friction, sensor)
            .map_err(common::explain)?;
        (axis, Experiment::new(ExperimentConfig::stiff_axis())?)
    };
    let log = axis
        .record_experiment(&experiment)
        .map_err(|e| common::explain(stiction::Error::from(e)))?;
    let path = args.out.join("experiment_log.csv");
    log.write_path(&path)?;
    Ok((log, path))
}

/// Each parameter's row: name, JSON key, estimate, unit.
fn rows(r: &Report) -> Vec<(String, &'static str, Option<Estimate>, &'static str)> {
    let mut rows = vec![("moving mass".to_owned(), "mass_kg", Some(r.mass), "kg")];
    let per_direction: [(&str, [&'static str; 3], &Directions, &'static str); 4] = [
        ("Coulomb F_c", ["coulomb_n", "coulomb_positive_n", "coulomb_negative_n"], &r.coulomb, "N"),
        (
            "viscous F_v",
            ["viscous_n_s_per_m", "viscous_positive_n_s_per_m", "viscous_negative_n_s_per_m"],
            &r.viscous,
            "N s/m",
        ),
        (
            "stiction F_s",
            ["stiction_n", "stiction_positive_n", "stiction_negative_n"],
            &r.stiction,
            "N",
        ),
        (
            "breakaway",
            ["breakaway_n", "breakaway_positive_n", "breakaway_negative_n"],
            &r.breakaway,
            "N",
        ),
    ];
    for (name, [mean, positive, negative], d, unit) in per_direction {
        rows.push((name.to_owned(), mean, d.mean(), unit));
        rows.push((format!("  {name} +"), positive, d.positive, unit));
        rows.push((format!("  {name} -"), negative, d.negative, unit));
    }
    rows.push((
        "Stribeck velocity v_s".into(),
        "stribeck_velocity_m_s",
        r.stribeck_velocity,
        "m/s",
    ));
    rows.push(("Stribeck exponent".into(), "exponent", r.exponent, ""));
    rows.push(("bristle stiffness sigma_0".into(), "stiffness_n_per_m", r.stiffness, "N/m"));
    rows
}

fn print_table(out: &mut impl Write, r: &Report) -> io::Result<()> {
    writeln!(
        out,
        "identified from {} samples ({} sliding, {} at rest, {} breakaways), period {:.4} ms, K_t = {} N/A\n",
        r.samples.total,
        r.samples.sliding,
        r.samples.rest,
        r.samples.breakaways,
        r.period * 1e3,
        r.force_constant
    )?;
    writeln!(out, "{:<28} {:>14} {:>14}  {:<6} source", "parameter", "value", "std error", "unit")?;
    for (name, key, estimate, unit) in rows(r) {
        let source = r.source(parameter_of(key)).label();
        match estimate {
            Some(e) => writeln!(
                out,
                "{name:<28} {:>14.6e} {:>14.2e}  {unit:<6} {source}",
                e.value, e.std_error
            )?,
            None => writeln!(out, "{name:<28} {:>14} {:>14}  {unit:<6} {source}", "-", "-")?,
        }
    }
    if let Some(damping) = r.damping {
        writeln!(out, "{:<28} {damping:>14.6e} {:>14}  N s/m", "bristle damping sigma_1", "")?;
    }
    writeln!(out, "{:<28} {:>14.6e} {:>14}  N", "rms residual", r.rms_residual, "")?;
    if let Some(choice) = r.exponent_choice {
        writeln!(out, "exponent model: {choice}")?;
    }
    for warning in &r.warnings {
        writeln!(out, "warning: {warning}")?;
    }
    Ok(())
}

fn summary(r: &Report, written: &[PathBuf]) -> serde_json::Value {
    let mut values = serde_json::Map::new();
    let mut errors = serde_json::Map::new();
    for (_, key, estimate, _) in rows(r) {
        values.insert(key.into(), estimate.map(|e| e.value).into());
        errors.insert(key.into(), estimate.map(|e| e.std_error).into());
    }
    values.insert("damping_n_s_per_m".into(), r.damping.into());
    values.insert("rms_residual_n".into(), r.rms_residual.into());
    values.insert("force_constant_n_per_a".into(), r.force_constant.into());
    values.insert("std_errors".into(), errors.into());
    let sources: serde_json::Map<String, serde_json::Value> = rows(r)
        .into_iter()
        .map(|(_, key, ..)| (key.to_owned(), r.source(parameter_of(key)).label().into()))
        .collect();
    values.insert("sources".into(), sources.into());
    values.insert("curve".into(), serde_json::to_value(&r.curve).unwrap_or_default());
    // Which Stribeck exponent the data prefer: `preferred` is null when they cannot tell.
    let choice = r.exponent_choice.map(|c| {
        serde_json::json!({
            "preferred": c.preferred.map(|m| m.name()),
            "bic": { "free": c.free, "exponent_1": c.exponent_1, "exponent_2": c.exponent_2 },
            "overdispersion": c.overdispersion,
        })
    });
    values.insert("exponent_choice".into(), choice.into());
    let warnings: Vec<String> = r.warnings.iter().map(ToString::to_string).collect();
    values.insert("warnings".into(), warnings.into());
    values.insert("files".into(), serde_json::to_value(written).unwrap_or_default());
    values.into()
}

/// The parameter name of a JSON key (the key less its unit): `stribeck_velocity_m_s` is
/// `stribeck_velocity`; a mean over the directions is its positive direction's.
fn parameter_of(key: &str) -> &str {
    let units = ["_m_s", "_n_s_per_m", "_n_per_m", "_kg", "_n"];
    let name = units.iter().find_map(|u| key.strip_suffix(u)).unwrap_or(key);
    match name {
        "coulomb" => "coulomb_positive",
        "viscous" => "viscous_positive",
        "stiction" => "stiction_positive",
        "breakaway" => "breakaway_positive",
        name => name,
    }
}

/// The measured friction force against velocity, with the fitted curve of each direction and
/// its band of two standard errors either side (where the report has them; else the fitted
/// symmetric map: Stribeck's, or Coulomb's where the data show no stiction above it).
fn figure(
    out: &Path,
    r: &Report,
    samples: &[stiction::identification::FrictionSample],
) -> Result<Vec<PathBuf>, Box<dyn std::error::Error>> {
    // Every tenth sample: enough to show the cloud, few enough for a readable SVG.
    let points = samples.iter().step_by(10).map(|s| (s.velocity * 1e3, s.force)).collect();
    let mut series = vec![Series::dots("measured (K_t i - m a)", points, colours::COMMAND)];
    let curves = band_series(r);
    if !curves.is_empty() {
        series.extend(curves);
    } else if let Ok(map) = r.friction() {
        let top = samples.iter().map(|s| s.velocity.abs()).fold(0.0, f64::max);
        let curve = (-400..=400)
            .filter(|&k| k != 0)
            .map(|k| {
                let v = top * f64::from(k) / 400.0;
                (v * 1e3, map.force(v, 0.0))
            })
            .collect();
        let label = match map {
            Friction::Coulomb(_) => "fitted Coulomb map",
            _ => "fitted Stribeck map",
        };
        series.push(Series::line(label, curve, colours::PID));
    }
    let panel = Panel {
        title: "Friction force against velocity".into(),
        x_label: "velocity (mm/s)".into(),
        y_label: "friction force (N)".into(),
        series,
    };
    Ok(figures::write(&out.join("friction_map"), &[panel])?.to_vec())
}

/// Each direction's fitted curve (solid) and its band of two standard errors (dashed), signed
/// as the force on the axis is (the report's are magnitudes); one legend entry each.
fn band_series(r: &Report) -> Vec<Series> {
    let mut series = Vec::new();
    for d in Direction::BOTH {
        let Some(c) = r.curve.get(d) else { continue };
        let sign = d.signum::<f64>();
        let line = |offset: f64| -> Vec<(f64, f64)> {
            let force = c.force_n.iter().zip(&c.std_error_n).map(|(f, s)| f + offset * s);
            c.speeds_m_s.iter().zip(force).map(|(v, f)| (sign * v * 1e3, sign * f)).collect()
        };
        let (curve, band) =
            if series.is_empty() { ("fitted curve", "+-2 standard errors") } else { ("", "") };
        series.push(Series::line(curve, line(0.0), colours::PID));
        series.push(Series::dashed(band, line(2.0), colours::REVERSED));
        series.push(Series::dashed("", line(-2.0), colours::REVERSED));
    }
    series
}

/// The identified axis as a configuration file: the paper's setup with the identified mass,
/// force constant and static map (the mean of the two directions: Stribeck's, or Coulomb's where
/// the data show no stiction above it). A report that makes no axis is an error naming `option`,
/// the log's (see [`not_an_axis`]).
fn write_axis(
    path: &Path,
    r: &Report,
    option: &'static str,
) -> Result<PathBuf, Box<dyn std::error::Error>> {
    let paper = Setup::paper();
    let unusable = |e| not_an_axis(&e, r, option);
    let actuator = r.actuator_config(paper.actuator).map_err(unusable)?;
    let friction = r.friction().map_err(unusable)?;
    let setup = Setup { actuator, friction, ..paper };
    std::fs::write(path, setup.to_commented_toml())?;
    Ok(path.to_path_buf())
}

/// Why `r` makes no axis file, as an error of the log's `option`: a parameter the log did not
/// determine, or a fitted value no axis has (a negative mass from current that does not drive
/// the position).
fn not_an_axis(error: &IdentifyError, r: &Report, option: &'static str) -> common::OptionError {
    let what = match error {
        IdentifyError::NotIdentified { parameter } => {
            format!("the log does not determine `{parameter}` ({})", missing(r, parameter))
        }
        IdentifyError::Config(e) => format!(
            "the fitted `{}`{} ({}): the log does not look like a mass under current",
            e.parameter,
            fitted(r, e.parameter),
            e.kind
        ),
        e => e.to_string(),
    };
    common::OptionError { option, message: format!("{what}: axis.toml not written") }
}

/// ` is <value> <unit>` of `parameter` (a JSON key less its unit) as the table prints it;
/// empty where the report has no estimate of it.
fn fitted(r: &Report, parameter: &str) -> String {
    let row = rows(r).into_iter().find(|(_, key, ..)| {
        key.strip_prefix(parameter).is_some_and(|unit| unit.is_empty() || unit.starts_with('_'))
    });
    match row {
        Some((.., Some(e), unit)) => format!(" is {:.6e} {unit}", e.value).trim_end().to_owned(),
        _ => String::new(),
    }
}

/// Why the report has no `parameter`, from its warnings.
fn missing(r: &Report, parameter: &str) -> &'static str {
    if parameter == "stiction" {
        // The static level is the Stribeck fit's, or else the breakaway force.
        return "no breakaway and no Stribeck fit";
    }
    match r.warnings.iter().find(|w| w.parameter == parameter).map(|w| w.kind) {
        Some(WarningKind::NoLowSpeedData { .. }) => "no Stribeck curve: too little slow sliding",
        Some(WarningKind::NotConverged) => "the nonlinear fit did not converge",
        _ => "see the warnings",
    }
}
