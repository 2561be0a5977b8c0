//! The paper's circle experiment (Section 6, Figs. 7 and 8): the 3-PRPS plate draws a 1.5 mm
//! circle under the conventional PID and under the reversed-integral PID with the same gains.
//!
//! `cargo run --release --example circle -- --help` lists the options.

mod common;

use std::path::PathBuf;

use clap::{Parser, ValueEnum};
use stiction::figures::{self, Panel, Series, colours};
use stiction::{CircleRun, CircleScenario, Comparison, FrictionKind, paper};

#[derive(Debug, Clone, Copy, ValueEnum)]
enum FrictionArg {
    Coulomb,
    Stribeck,
    Karnopp,
    Lugre,
}

impl From<FrictionArg> for FrictionKind {
    fn from(f: FrictionArg) -> Self {
        match f {
            FrictionArg::Coulomb => Self::Coulomb,
            FrictionArg::Stribeck => Self::Stribeck,
            FrictionArg::Karnopp => Self::Karnopp,
            FrictionArg::Lugre => Self::LuGre,
        }
    }
}

/// PID against reversed-integral PID on the 3-PRPS drawing the paper's 1.5 mm circle.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// Friction model of every joint.
    #[arg(long, value_enum, default_value = "stribeck")]
    friction: FrictionArg,
    /// Coulomb friction level F_c, N.
    #[arg(long, default_value_t = 0.4)]
    coulomb: f64,
    /// Period of one revolution, s.
    #[arg(long, default_value_t = paper::CIRCLE_PERIOD)]
    period: f64,
    #[command(flatten)]
    sensor: common::SensorArgs,
    /// Closed-loop bandwidth of the pole placement, Hz.
    #[arg(long, default_value_t = 20.0)]
    bandwidth_hz: f64,
    /// Folder for the figures.
    #[arg(long, default_value = "out/circle")]
    out: PathBuf,
    /// Print the summary as one JSON object instead of the table.
    #[arg(long)]
    json: bool,
}

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    let scenario = CircleScenario {
        friction: args.friction.into(),
        coulomb: args.coulomb,
        circle_period: args.period,
        resolution: args.sensor.resolution,
        noise_std: args.sensor.noise,
        seed: args.sensor.seed,
        bandwidth: 2.0 * std::f64::consts::PI * args.bandwidth_hz,
        ..CircleScenario::paper()
    };
    let comparison = scenario.compare()?;
    let written = write_figures(&args.out, &comparison)?;
    if args.json {
        println!("{}", summary(&scenario, &comparison, &written));
    } else {
        print_table(&scenario, &comparison, &written);
    }
    Ok(())
}

fn mm(x: f64) -> f64 {
    x * 1e3
}

fn print_table(scenario: &CircleScenario, c: &Comparison, written: &[PathBuf]) {
    println!(
        "3-PRPS circle: radius {:.1} mm, {:.1} s per revolution, {:?} friction F_c = {} N, sensor {} um / noise {} um",
        mm(paper::CIRCLE_RADIUS),
        scenario.circle_period,
        scenario.friction,
        scenario.coulomb,
        scenario.resolution * 1e6,
        scenario.noise_std * 1e6,
    );
    let gains = scenario.pid_config().gains;
    println!(
        "gains (both laws): K_P = {:.0} A/m, K_I = {:.3e} A/(m s), K_D = {:.2} A s/m\n",
        gains.kp, gains.ki, gains.kd
    );
    println!(
        "{:<22} {:>14} {:>14} {:>16} {:>16}",
        "controller", "max radial mm", "rms radial mm", "max tracking mm", "rms tracking mm"
    );
    for run in [&c.pid, &c.reversed] {
        println!(
            "{:<22} {:>14.4} {:>14.4} {:>16.4} {:>16.4}",
            format!("{:?}", run.method),
            mm(run.radial.max),
            mm(run.radial.rms),
            mm(run.tracking.max),
            mm(run.tracking.rms)
        );
    }
    println!(
        "{:<22} {:>14.2} {:>14.2}   (paper: {:.2} max, {:.2} rms)",
        "ratio PID / reversed",
        c.max_ratio(),
        c.rms_ratio(),
        paper::reported::MAX_RATIO,
        paper::reported::RMS_RATIO
    );
    println!("\nPID radial-error peaks (deg): {}", angles(&c.pid));
    println!("reversed radial-error peaks (deg): {}", angles(&c.reversed));
    for path in written {
        println!("wrote {}", path.display());
    }
}

fn angles(run: &CircleRun) -> String {
    run.peak_angles.iter().map(|a| format!("{a:.1}")).collect::<Vec<_>>().join(", ")
}

fn summary(scenario: &CircleScenario, c: &Comparison, written: &[PathBuf]) -> serde_json::Value {
    let run = |r: &CircleRun| {
        serde_json::json!({
            "max_radial_error_m": r.radial.max,
            "rms_radial_error_m": r.radial.rms,
            "max_tracking_error_m": r.tracking.max,
            "rms_tracking_error_m": r.tracking.rms,
            "peak_angles_deg": r.peak_angles,
            "forward_kinematics_failures": r.record.forward_failures,
        })
    };
    serde_json::json!({
        "scenario": scenario,
        "gains": { "kp": scenario.pid_config().gains.kp, "ki": scenario.pid_config().gains.ki, "kd": scenario.pid_config().gains.kd },
        "pid": run(&c.pid),
        "reversed_integral": run(&c.reversed),
        "ratio": { "max": c.max_ratio(), "rms": c.rms_ratio() },
        "paper_ratio": { "max": paper::reported::MAX_RATIO, "rms": paper::reported::RMS_RATIO },
        "figures": written,
    })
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
