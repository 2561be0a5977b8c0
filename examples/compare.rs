//! The method comparison: PID, reversed-integral PID, Slotine-Li, and the four baselines
//! (friction feed-forward, disturbance observer, LuGre observer, dither) against Coulomb,
//! Stribeck-with-Karnopp and LuGre friction, at nominal friction, 50 % above and below it, and
//! with sensor quantization and noise, on the circle and on a point-to-point move with dwells.
//! With `--dynamics coupled`, on the coupled rigid body: its static friction maps only, and the
//! manipulator Slotine-Li beside the seven.
//!
//! With `--real-drive`, the same under the `real drive` condition alone (a current loop, a
//! resonance and cogging; the designs still assume the ideal drive).
//!
//! Prints one Markdown table of max / rms error (µm), and writes it as CSV, JSON and a bar chart.
//!
//! `cargo run --release --example compare -- --help` lists the options.

use stiction_app::cli as common;

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Parser;
use indicatif::{ProgressBar, ProgressStyle};
use plotters::prelude::*;
use rayon::prelude::*;
use stiction::dynamics::Dynamics;
use stiction::paper::{CaseResult, Condition, MethodDesign, PathKind};
use stiction::simulation::figures::PlotError;
use stiction::{CircleScenario, Method, MethodComparison};

/// Every method against every friction model and condition, on two paths.
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    /// Folder for the table (CSV, JSON) and the chart.
    #[arg(long, default_value = "out/compare")]
    out: PathBuf,
    /// Measured revolutions of the circle (after one ramp-in and one warm-up revolution), at
    /// least 0.256 (32 host samples of 8 ms) and at most 598 (a run is bounded at 600 s).
    #[arg(long, default_value_t = 1.0)]
    revolutions: f64,
    /// Seed of the sensor noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// With a file, the comparison runs on its axis: its actuator, sensor seed, controller
    /// design, circle, and its own friction model (scaled by the friction conditions) in place
    /// of the three presets.
    #[command(flatten)]
    config: common::ConfigArgs,
    #[command(flatten)]
    drive: common::DriveArgs,
    /// The joints' plant: six independent axes, or one coupled rigid body (the plate couples
    /// the joints, gravity loads the vertical ones), which takes static friction maps only.
    #[arg(long, default_value = "decoupled")]
    dynamics: Dynamics,
    /// Compare under the `real drive` condition instead of the four others: a 1.5 kHz current
    /// loop at 24 V, a 400 Hz resonance with 2 % damping and the load on the sensor's side, 5 %
    /// cogging at a 2 mm pitch, the designs still made for the ideal drive (files
    /// compare-real-drive.*). Six independent axes only.
    #[arg(long)]
    real_drive: bool,
}

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, given } = common::parse::<Args>()?;
    let mut setup = args.config.setup()?;
    let changes = common::Changes::new(&given, &args.config, &setup);
    if args.config.applies(&given, "--revolutions") {
        setup.circle.measured_revolutions =
            revolutions(&setup.circle_scenario(), args.revolutions)?;
    }
    if args.config.applies(&given, "--seed") {
        setup.sensor.seed = args.seed;
    }
    args.drive.apply(&mut setup)?;
    if args.config.print(&setup)? {
        return Ok(());
    }
    let circle =
        common::circle_scenario(&setup, &changes, common::period_from_file(&args.config, &given))?;
    let comparison = MethodComparison {
        circle: CircleScenario { dynamics: args.dynamics, ..circle },
        own_friction: args.config.config.is_some(),
        ..MethodComparison::paper()
    };
    common::check_coupled_drive(&comparison.circle, &given)?;
    if args.real_drive && args.dynamics == Dynamics::Coupled {
        let why = "the real drive runs on six independent axes only (--dynamics decoupled): the \
                   coupled plant's joints are ideal current sources on one rigid body";
        return Err(common::Message(format!("--real-drive: {why}")).into());
    }
    common::check_out(&args.out)?;
    let (cases, stem) = if args.real_drive {
        (comparison.cases_under(&[Condition::RealDrive]), "compare-real-drive")
    } else {
        (comparison.cases(), "compare")
    };

    let start = Instant::now();
    let progress = ProgressBar::new(cases.len() as u64).with_style(ProgressStyle::with_template(
        "{prefix} [{bar:40}] {pos}/{len} cases, {elapsed}",
    )?);
    progress.set_prefix("simulating");
    let results = cases
        .par_iter()
        .map(|case| {
            let result = comparison.run(case);
            progress.inc(1);
            result
        })
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| changes.explain(e))?;
    progress.finish_and_clear();
    let elapsed = start.elapsed().as_secs_f64();
    followed(&changes, &results)?;

    let design = comparison.design(&cases[0]).map_err(|e| changes.explain(e))?;
    let mut out = common::stdout();
    writeln!(out, "{}\n", design_line(&design))?;
    if let Some(note) = dynamics_note(&comparison) {
        writeln!(out, "{note}\n")?;
    }
    let methods = comparison.methods();
    writeln!(out, "{}", markdown_table(&results, &methods))?;
    let failures: usize = results.iter().map(|r| r.forward_failures).sum();
    writeln!(
        out,
        "{} cases in {elapsed:.1} s on {} threads; forward-kinematics failures: {failures}",
        results.len(),
        rayon::current_num_threads()
    )?;
    let csv = args.out.join(format!("{stem}.csv"));
    std::fs::write(&csv, csv_table(&results))?;
    let json = args.out.join(format!("{stem}.json"));
    let summary = serde_json::json!({
        "settings": settings_json(&comparison),
        "design": design_summary(&design),
        "results": results,
    });
    std::fs::write(&json, serde_json::to_string_pretty(&summary)?)?;
    let figures = write_chart(&args.out.join(stem), &results, &methods)?;
    common::write_paths(&mut out, &[csv, json])?;
    common::write_paths(&mut out, &figures)?;
    Ok(())
}

/// The measured revolutions, checked: long enough to hold plate samples (a shorter stretch has
/// none, and every method would score a perfect 0), short enough for the record.
fn revolutions(
    circle: &stiction::CircleScenario,
    revolutions: f64,
) -> Result<f64, common::OptionError> {
    let revolutions =
        common::checked("--revolutions", revolutions, stiction_core::validate::positive)?;
    let fewest = common::min_measured_time() / circle.circle_period;
    common::check_measured("--revolutions", revolutions, fewest, "")?;
    let scenario = stiction::CircleScenario { measured_revolutions: revolutions, ..*circle };
    common::check_duration("--revolutions", revolutions, scenario.duration())?;
    Ok(revolutions)
}

/// Whether every case's plate followed its path (see `common::Changes::followed`): the
/// comparison is a table of results only if each cell is one.
fn followed(changes: &common::Changes, results: &[CaseResult]) -> Result<(), common::Message> {
    let failed: Vec<&CaseResult> =
        results.iter().filter(|r| r.following.verdict().is_err()).collect();
    let Some(first) = failed.first() else { return Ok(()) };
    let c = &first.case;
    let others = match failed.len() - 1 {
        0 => String::new(),
        1 => " (and 1 other case)".to_owned(),
        n => format!(" (and {n} other cases)"),
    };
    let run = format!(
        "the plate did not follow the {} path under {} with {} friction, {}{others}",
        c.path.label(),
        common::method_name(c.method),
        c.friction.label(),
        c.condition.label()
    );
    changes.followed(&run, &first.following)
}

/// What the coupled plant changes in the comparison (`None` on six independent axes).
fn dynamics_note(c: &MethodComparison) -> Option<String> {
    if c.circle.dynamics == Dynamics::Decoupled {
        return None;
    }
    let models = if c.own_friction {
        "the file's own friction model (a static map: Coulomb or Stribeck)"
    } else {
        "Coulomb, and Stribeck with exact sticking in place of Stribeck + Karnopp; LuGre left out"
    };
    Some(format!(
        "dynamics: {} (one rigid body: the plate couples the joints, gravity loads the vertical \
         ones). Friction: {models}. The coupled plant takes static friction maps only: it solves \
         the joints' sticking together, exactly, where a Karnopp band or LuGre's bristle state \
         approximates it per joint. Every method runs (all seven are per-joint laws), and \
         beside them the manipulator Slotine-Li, one law of all six joints.",
        c.circle.dynamics
    ))
}

/// The comparison's settings for the JSON summary.
fn settings_json(c: &MethodComparison) -> serde_json::Value {
    let mut settings = serde_json::json!({
        "circle": common::scenario_json(&c.circle),
        "point_to_point": c.point_to_point,
        "sensor_resolution": c.sensor_resolution,
        "sensor_noise": c.sensor_noise,
    });
    // Only where it is not the default, so that the default summary stays as it was.
    if c.circle.dynamics != Dynamics::Decoupled {
        settings["dynamics"] = c.circle.dynamics.name().into();
    }
    settings
}

/// The design parameters shared by every case (the friction models differ per case).
fn design_summary(d: &MethodDesign) -> serde_json::Value {
    let g = d.pid.gains;
    let s = &d.slotine_li;
    serde_json::json!({
        "pid": { "kp_a_per_m": g.kp, "ki_a_per_m_s": g.ki, "kd_a_s_per_m": g.kd },
        "slotine_li": {
            "mass_a_s2_per_m": s.mass, "damping_a_s_per_m": s.kd,
            "lambda_per_s": s.lambda, "gamma_a_per_m": s.gamma,
        },
        "observer_bandwidth_rad_per_s": d.observer.bandwidth,
        "lugre_gain_per_s": d.lugre.gain,
        "dither": { "amplitude_a": d.dither.amplitude, "frequency_hz": d.dither.frequency },
        "command_band_m_per_s": stiction::paper::COMMAND_BAND,
    })
}

fn design_line(d: &MethodDesign) -> String {
    let g = d.pid.gains;
    let s = &d.slotine_li;
    format!(
        "PID K_P = {:.0} A/m, K_I = {:.3e} A/(m s), K_D = {:.2} A s/m; Slotine-Li m = {:.4} A s²/m, \
         K_D = {:.2} A s/m, Λ = {:.1} /s, Γ = {:.0} A/m; DOB g = {:.0} rad/s; LuGre k = {} /s; \
         dither {} A at {} Hz",
        g.kp,
        g.ki,
        g.kd,
        s.mass,
        s.kd,
        s.lambda,
        s.gamma,
        d.observer.bandwidth,
        d.lugre.gain,
        d.dither.amplitude,
        d.dither.frequency
    )
}

fn um(x: f64) -> f64 {
    x * 1e6
}

/// The result of `method` for one row (path, friction, condition) of the table.
fn find(results: &[CaseResult], row: &CaseResult, method: Method) -> Option<CaseResult> {
    results.iter().copied().find(|r| {
        let (a, b) = (&r.case, &row.case);
        (a.path, a.friction, a.condition, a.method) == (b.path, b.friction, b.condition, method)
    })
}

/// The first result of each row, in the cases' order.
fn rows(results: &[CaseResult]) -> impl Iterator<Item = &CaseResult> {
    results.iter().filter(|r| r.case.method == Method::ALL[0])
}

fn markdown_table(results: &[CaseResult], methods: &[Method]) -> String {
    let mut table = String::from(
        "Max / rms error in µm: radial error on the circle, tracking error |p - p_d| on the \
         point-to-point path.\n\n| path | friction | condition |",
    );
    for method in methods {
        let _ = write!(table, " {} |", method.label());
    }
    table.push_str("\n| --- | --- | --- |");
    table.push_str(&" ---: |".repeat(methods.len()));
    for row in rows(results) {
        let c = &row.case;
        let _ = write!(
            table,
            "\n| {} | {} | {} |",
            c.path.label(),
            c.friction.label(),
            c.condition.label()
        );
        let best = methods
            .iter()
            .filter_map(|&m| find(results, row, m))
            .map(|r| r.error.max)
            .fold(f64::INFINITY, f64::min);
        for &method in methods {
            match find(results, row, method) {
                // The smallest maximum of the row in bold.
                Some(r) if r.error.max == best => {
                    let _ = write!(table, " **{:.1}** / {:.1} |", um(r.error.max), um(r.error.rms));
                }
                Some(r) => {
                    let _ = write!(table, " {:.1} / {:.1} |", um(r.error.max), um(r.error.rms));
                }
                None => table.push_str(" - |"),
            }
        }
    }
    table
}

fn csv_table(results: &[CaseResult]) -> String {
    let mut csv =
        String::from("path,friction,condition,method,max_error_m,rms_error_m,forward_failures\n");
    for r in results {
        let c = &r.case;
        let _ = writeln!(
            csv,
            "{},{},{},{},{:e},{:e},{}",
            slug(&c.path),
            slug(&c.friction),
            slug(&c.condition),
            slug(&c.method),
            r.error.max,
            r.error.rms,
            r.forward_failures
        );
    }
    csv
}

/// The serde (kebab-case) name of a unit variant.
fn slug(value: &impl serde::Serialize) -> String {
    serde_json::to_value(value).ok().and_then(|v| v.as_str().map(str::to_owned)).unwrap_or_default()
}

const METHOD_COLOURS: [RGBColor; 8] = [
    RGBColor(200, 40, 40),
    RGBColor(30, 90, 200),
    RGBColor(120, 60, 170),
    RGBColor(20, 140, 60),
    RGBColor(230, 140, 20),
    RGBColor(0, 160, 170),
    RGBColor(130, 130, 130),
    RGBColor(150, 100, 40),
];

/// Grouped bars of max and rms error per (friction, condition), one panel per path and statistic,
/// on a log scale; written as PNG and SVG.
fn write_chart(
    stem: &Path,
    results: &[CaseResult],
    methods: &[Method],
) -> Result<Vec<PathBuf>, PlotError> {
    let font =
        plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular());
    font.map_err(|_| PlotError("cannot load the embedded font".into()))?;
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    let size = (1500, 40 + 4 * 330);
    draw(BitMapBackend::new(&png, size).into_drawing_area(), results, methods)?;
    draw(SVGBackend::new(&svg, size).into_drawing_area(), results, methods)?;
    Ok(vec![png, svg])
}

fn draw<B: DrawingBackend>(
    root: DrawingArea<B, plotters::coord::Shift>,
    results: &[CaseResult],
    methods: &[Method],
) -> Result<(), PlotError> {
    let error = |e: DrawingAreaErrorKind<B::ErrorType>| PlotError(e.to_string());
    root.fill(&WHITE).map_err(error)?;
    let (legend, body) = root.split_vertically(40);
    draw_legend(&legend, methods).map_err(error)?;
    let panels = body.split_evenly((4, 1));
    let mut index = 0;
    for path in PathKind::ALL {
        for (statistic, value) in [
            ("max", (|r: &CaseResult| r.error.max) as fn(&CaseResult) -> f64),
            ("rms", |r| r.error.rms),
        ] {
            let rows: Vec<&CaseResult> = rows(results).filter(|r| r.case.path == path).collect();
            let title = format!("{}: {statistic} error (µm, log scale)", path.label());
            draw_panel(&panels[index], &title, (results, methods), &rows, value)?;
            index += 1;
        }
    }
    root.present().map_err(error)
}

fn draw_panel<B: DrawingBackend>(
    area: &DrawingArea<B, plotters::coord::Shift>,
    title: &str,
    (results, methods): (&[CaseResult], &[Method]),
    rows: &[&CaseResult],
    value: fn(&CaseResult) -> f64,
) -> Result<(), PlotError> {
    let error = |e: DrawingAreaErrorKind<B::ErrorType>| PlotError(e.to_string());
    let bars: Vec<(usize, usize, f64)> = rows
        .iter()
        .enumerate()
        .flat_map(|(g, row)| {
            methods.iter().enumerate().filter_map(move |(m, &method)| {
                find(results, row, method).map(|r| (g, m, um(value(&r))))
            })
        })
        .collect();
    let top = bars.iter().map(|b| b.2).fold(1.0, f64::max) * 1.5;
    let bottom = bars.iter().map(|b| b.2).fold(top, f64::min).max(1e-3) / 1.5;
    let groups = rows.len();
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .build_cartesian_2d(
            // Group g is centred on x = g, so that the integer ticks label the groups.
            -0.5..groups as f64 - 0.5,
            (bottom..top).log_scale(),
        )
        .map_err(error)?;
    let labels: Vec<String> = rows
        .iter()
        .map(|r| format!("{} {}", r.case.friction.name(), short_condition(r.case.condition)))
        .collect();
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(groups)
        .x_label_formatter(&|x| {
            let g = x.round();
            let label = (g >= 0.0 && (x - g).abs() < 1e-6).then(|| labels.get(g as usize));
            label.flatten().cloned().unwrap_or_default()
        })
        .y_desc("error (µm)")
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(error)?;
    let width = 0.8 / methods.len() as f64;
    for (m, colour) in METHOD_COLOURS.iter().take(methods.len()).enumerate() {
        chart
            .draw_series(bars.iter().filter(|b| b.1 == m).map(|&(g, _, y)| {
                let x0 = g as f64 - 0.4 + m as f64 * width;
                Rectangle::new([(x0, bottom), (x0 + width, y)], colour.filled())
            }))
            .map_err(error)?;
    }
    Ok(())
}

/// One row of coloured boxes naming the methods, above the panels: 190 px apart, closer for
/// more than seven, so that the row fits the width.
fn draw_legend<B: DrawingBackend>(
    area: &DrawingArea<B, plotters::coord::Shift>,
    methods: &[Method],
) -> Result<(), DrawingAreaErrorKind<B::ErrorType>> {
    let spacing = (1400 / methods.len() as i32).min(190);
    for (m, method) in methods.iter().enumerate() {
        let x = 90 + spacing * m as i32;
        area.draw(&Rectangle::new([(x, 14), (x + 16, 30)], METHOD_COLOURS[m].filled()))?;
        area.draw(&Text::new(method.label(), (x + 24, 14), ("sans-serif", 16)))?;
    }
    Ok(())
}

fn short_condition(condition: stiction::paper::Condition) -> &'static str {
    match condition {
        stiction::paper::Condition::Nominal => "nom.",
        stiction::paper::Condition::FrictionHigh => "+50%",
        stiction::paper::Condition::FrictionLow => "-50%",
        stiction::paper::Condition::Sensor => "sensor",
        stiction::paper::Condition::RealDrive => "real",
    }
}
