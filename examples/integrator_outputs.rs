//! Fig. 9: the integrator outputs of the first horizontal joint during the circle: (a) the
//! conventional PID's `u_I`, (b) the reversed integral `u_Irev`, (c) their difference, the
//! feed-forward effect of Eq. 16, each against the joint's position command.
//!
//! `cargo run --release --example integrator_outputs -- --help` lists the options.

use stiction_app::cli as common;

use std::io::Write;
use std::path::PathBuf;

use clap::Parser;
use stiction::CircleScenario;
use stiction::simulation::Record;
use stiction::simulation::figures::{self, Panel, Series, colours};

/// Integrator outputs of joint q0 under both laws (Fig. 9).
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    /// Coulomb friction level F_c, N.
    #[arg(long, default_value_t = 0.4)]
    coulomb: f64,
    /// Joint to show (0-2 are the horizontal joints).
    #[arg(long, default_value_t = 0)]
    joint: usize,
    /// Folder for the figure.
    #[arg(long, default_value = "out/integrator_outputs")]
    out: PathBuf,
}

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, given } = common::parse::<Args>()?;
    if args.joint > 5 {
        let message = format!("must be 0 to 5 (0-2 horizontal), got {}", args.joint);
        return Err(common::OptionError { option: "--joint", message }.into());
    }
    common::check_out(&args.out)?;
    let scenario = CircleScenario::paper()
        .with_friction(stiction::FrictionKind::Stribeck, args.coulomb)
        .map_err(common::explain)?;
    let comparison = scenario.compare().map_err(common::explain)?;
    common::Changes::of_options(&given).circle_followed(&comparison)?;
    let (pid, reversed) = (&comparison.pid.record, &comparison.reversed.record);
    let j = args.joint;
    let integral = |r: &Record| Record::joint(&r.joint_integral, j).collect::<Vec<_>>();
    let (u_i, u_rev) = (integral(pid), integral(reversed));
    let difference: Vec<f64> = u_rev.iter().zip(&u_i).map(|(b, a)| b - a).collect();

    // The command on the same axes, scaled to the integrators' range (the paper overlays it too).
    let range = u_i.iter().chain(&u_rev).fold(0.0f64, |m, x| m.max(x.abs()));
    let command: Vec<f64> = Record::joint(&reversed.joint_reference, j).collect();
    let amplitude = command.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE);
    let scaled: Vec<(f64, f64)> =
        reversed.time.iter().zip(&command).map(|(&t, &x)| (t, x * range / amplitude)).collect();
    let panel = |title: &str, label: &str, values: &[f64], colour| Panel {
        title: title.into(),
        x_label: "time (s)".into(),
        y_label: "current (A)".into(),
        series: vec![
            Series::line(
                label,
                reversed.time.iter().copied().zip(values.iter().copied()).collect(),
                colour,
            ),
            Series::dashed(format!("q{j} command (scaled)"), scaled.clone(), colours::COMMAND),
        ],
    };
    let panels = [
        panel("(a) PID: normal integrator output", "u_I", &u_i, colours::PID),
        panel("(b) reversed integrator output", "u_Irev", &u_rev, colours::REVERSED),
        panel(
            "(c) their difference: the feed-forward of Eq. 16",
            "u_FF = u_Irev - u_I",
            &difference,
            colours::OTHER,
        ),
    ];
    let mut out = common::stdout();
    common::write_paths(&mut out, &figures::write(&args.out.join("fig9"), &panels)?)?;
    writeln!(
        out,
        "joint q{j}: |u_I| <= {:.3} A, |u_Irev| <= {:.3} A, F_c / K_t = {:.3} A",
        u_i.iter().fold(0.0f64, |m, x| m.max(x.abs())),
        u_rev.iter().fold(0.0f64, |m, x| m.max(x.abs())),
        args.coulomb / stiction::paper::actuator().force_constant
    )?;
    Ok(())
}
