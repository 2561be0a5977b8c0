//! The paper's circle experiment (Section 6, Figs. 7 and 8): the 3-PRPS plate draws a 1.5 mm
//! circle under the conventional PID and under the reversed-integral PID with the same gains.
//!
//! `cargo run --release --example circle -- --help` lists the options.

use stiction_app::cli as common;

use std::io::{self, Write};
use std::path::PathBuf;

use clap::Parser;
use stiction::dynamics::Dynamics;
use stiction::paper::{CircleRun, Comparison};
use stiction::simulation::Recording;
use stiction::simulation::figures::{self, Panel, Series, colours};
use stiction::{CircleScenario, Method, paper};

/// PID against reversed-integral PID on the 3-PRPS drawing the paper's 1.5 mm circle.
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    #[command(flatten)]
    circle: common::CircleArgs,
    #[command(flatten)]
    config: common::ConfigArgs,
    #[command(flatten)]
    drive: common::DriveArgs,
    /// Folder for the figures.
    #[arg(long, default_value = "out/circle")]
    out: PathBuf,
    /// Print the summary as one JSON object instead of the table.
    #[arg(long)]
    json: bool,
    /// Also write every tick of both runs to this CSV file: a `method` column, `time_s`, and per
    /// joint j the reference, measured position and velocity, command, controller terms and
    /// friction force (`j0_reference_m`, ..., `j5_friction_n`).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// The joints' plant: six independent axes, or one coupled rigid body (the plate couples
    /// the joints, gravity loads the vertical ones).
    #[arg(long, default_value = "decoupled")]
    dynamics: Dynamics,
}

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, given } = common::parse::<Args>()?;
    let file = args.config.setup()?;
    let changes = common::Changes::new(&given, &args.config, &file);
    let mut setup = args.circle.apply(&args.config, &given, file)?;
    args.drive.apply(&mut setup)?;
    if args.config.print(&setup)? {
        return Ok(());
    }
    let scenario =
        common::circle_scenario(&setup, &changes, common::period_from_file(&args.config, &given))?;
    let scenario = CircleScenario { dynamics: args.dynamics, ..scenario };
    common::check_coupled_friction(&scenario)?;
    common::check_coupled_drive(&scenario, &given)?;
    common::check_out(&args.out)?;
    // Created before the run, so that a bad path fails at once, not after the simulation.
    let csv = args.csv.as_ref().map(|path| create_csv(path)).transpose()?;
    let comparison = scenario.compare().map_err(|e| changes.explain(e))?;
    changes.circle_followed(&comparison)?;
    let others = other_runs(&scenario).map_err(|e| changes.explain(e))?;
    let mut written = write_figures(&args.out, &comparison)?;
    if let (Some(file), Some(path)) = (csv, &args.csv) {
        let runs = [&comparison.pid, &comparison.reversed].map(|r| (r.method.label(), &r.record));
        stiction::simulation::write_time_series(io::BufWriter::new(file), runs)?;
        written.push(path.clone());
    }
    let mut out = common::stdout();
    if args.json {
        common::write_json(&mut out, &summary(&scenario, &comparison, &others, &written)?)?;
    } else {
        print_table(&mut out, &scenario, (&comparison, &others), &written)?;
    }
    Ok(())
}

/// The rows beside the paper's two laws: on the coupled plant the one-axis Slotine-Li on every
/// joint and the manipulator Slotine-Li of all six; none on six independent axes (the paper's
/// table). Their rows are error statistics: their runs keep the plate only.
fn other_runs(scenario: &CircleScenario) -> Result<Vec<CircleRun>, stiction::paper::Error> {
    let scenario = CircleScenario { recording: Recording::Plate, ..*scenario };
    match scenario.dynamics {
        Dynamics::Decoupled => Ok(Vec::new()),
        Dynamics::Coupled => [Method::SlotineLi, Method::ManipulatorSlotineLi]
            .into_iter()
            .map(|method| scenario.run(method))
            .collect(),
    }
}

/// The `--csv` file, created (or truncated) before anything is simulated.
fn create_csv(path: &std::path::Path) -> Result<std::fs::File, common::OptionError> {
    std::fs::File::create(path).map_err(|e| common::OptionError {
        option: "--csv",
        message: format!("{}: {e}", path.display()),
    })
}

fn mm(x: f64) -> f64 {
    x * 1e3
}

fn print_table(
    out: &mut impl Write,
    scenario: &CircleScenario,
    (c, others): (&Comparison, &[CircleRun]),
    written: &[PathBuf],
) -> io::Result<()> {
    writeln!(
        out,
        "3-PRPS circle: radius {:.1} mm, {:.1} s per revolution, {} friction F_c = {} N, sensor {} um / noise {} um",
        mm(paper::CIRCLE_RADIUS),
        scenario.circle_period,
        scenario.axis.friction_name(),
        scenario.axis.coulomb(),
        scenario.sensor.resolution * 1e6,
        scenario.sensor.noise_std * 1e6,
    )?;
    if scenario.dynamics != Dynamics::Decoupled {
        writeln!(
            out,
            "dynamics: {} (one rigid body: the plate couples the joints, gravity loads the vertical ones)",
            scenario.dynamics
        )?;
    }
    let gains = scenario.pid_config().map_err(io::Error::other)?.gains;
    writeln!(
        out,
        "gains (both laws): K_P = {:.0} A/m, K_I = {:.3e} A/(m s), K_D = {:.2} A s/m\n",
        gains.kp, gains.ki, gains.kd
    )?;
    writeln!(
        out,
        "{:<22} {:>14} {:>14} {:>16} {:>16}",
        "controller", "max radial mm", "rms radial mm", "max tracking mm", "rms tracking mm"
    )?;
    for run in [&c.pid, &c.reversed].into_iter().chain(others) {
        writeln!(
            out,
            "{:<22} {:>14.4} {:>14.4} {:>16.4} {:>16.4}",
            format!("{:?}", run.method),
            mm(run.radial.max),
            mm(run.radial.rms),
            mm(run.tracking.max),
            mm(run.tracking.rms)
        )?;
    }
    writeln!(
        out,
        "{:<22} {:>14.2} {:>14.2}   (paper: {:.2} max, {:.2} rms)",
        "ratio PID / reversed",
        c.max_ratio(),
        c.rms_ratio(),
        paper::reported::MAX_RATIO,
        paper::reported::RMS_RATIO
    )?;
    writeln!(
        out,
        "plate travel over the measured revolution: {:.3} mm (PID), {:.3} mm (reversed) of {:.3} mm commanded",
        mm(c.pid.travel.measured),
        mm(c.reversed.travel.measured),
        mm(c.pid.travel.commanded)
    )?;
    for run in others {
        writeln!(
            out,
            "plate travel under {}: {:.3} mm",
            run.method.label(),
            mm(run.travel.measured)
        )?;
    }
    writeln!(out, "\nPID radial-error peaks (deg): {}", angles(&c.pid))?;
    writeln!(out, "reversed radial-error peaks (deg): {}", angles(&c.reversed))?;
    common::write_paths(out, written)
}

fn angles(run: &CircleRun) -> String {
    run.peak_angles.iter().map(|a| format!("{a:.1}")).collect::<Vec<_>>().join(", ")
}

fn summary(
    scenario: &CircleScenario,
    c: &Comparison,
    others: &[CircleRun],
    written: &[PathBuf],
) -> Result<serde_json::Value, stiction::Error> {
    let gains = scenario.pid_config()?.gains;
    let run = |r: &CircleRun| serde_json::json!(r.summary());
    let mut summary = serde_json::json!({
        "scenario": common::scenario_json(scenario),
        "gains": { "kp": gains.kp, "ki": gains.ki, "kd": gains.kd },
        "pid": run(&c.pid),
        "reversed_integral": run(&c.reversed),
        "ratio": { "max": c.max_ratio(), "rms": c.rms_ratio() },
        "paper_ratio": { "max": paper::reported::MAX_RATIO, "rms": paper::reported::RMS_RATIO },
        "figures": written,
    });
    for r in others {
        // A unit variant serializes to its kebab-case name; the keys above are snake case.
        if let Ok(serde_json::Value::String(name)) = serde_json::to_value(r.method) {
            summary[name.replace('-', "_")] = run(r);
        }
    }
    Ok(summary)
}

fn write_figures(
    out: &std::path::Path,
    c: &Comparison,
) -> Result<Vec<PathBuf>, figures::PlotError> {
    let radial = |r: &CircleRun| {
        r.radial_errors.iter().map(|s| (s.angle_deg, mm(s.error))).collect::<Vec<_>>()
    };
    let radial_panel = Panel {
        title: "Radial error around the circle (one measured revolution)".into(),
        x_label: "angle (deg)".into(),
        y_label: "radial error (mm)".into(),
        series: vec![
            Series::line("PID", sorted(radial(&c.pid)), colours::PID),
            Series::line("reversed integral", sorted(radial(&c.reversed)), colours::REVERSED),
        ],
    };
    let mut written = figures::write(&out.join("radial_error"), &[radial_panel])?.to_vec();
    let integrator_panel = |run: &CircleRun, title: &str| {
        let record = &run.record;
        let joints = [colours::PID, colours::REVERSED, colours::OTHER];
        Panel {
            title: title.into(),
            x_label: "time (s)".into(),
            y_label: "integrator output (A)".into(),
            series: (0..3)
                .map(|j| {
                    let points = record
                        .time
                        .iter()
                        .zip(record.joint_integral.iter())
                        .map(|(&t, i)| (t, i[j]))
                        .collect();
                    Series::line(format!("joint q{j}"), points, joints[j])
                })
                .collect(),
        }
    };
    written.extend(figures::write(
        &out.join("integrator_outputs"),
        &[
            integrator_panel(&c.pid, "PID: integrator outputs of the horizontal joints"),
            integrator_panel(
                &c.reversed,
                "Reversed integral: integrator outputs of the horizontal joints",
            ),
        ],
    )?);
    Ok(written)
}

/// Sorted by angle, so the line is drawn around the circle once.
fn sorted(mut points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    points
}
