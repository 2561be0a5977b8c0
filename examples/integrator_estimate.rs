//! Fig. 2 and Table 1: the PID's integrator output, times the force constant, estimates the
//! Coulomb friction level just before each reversal of a 1 Hz sine (0.4 N and 1.2 N).
//!
//! `cargo run --release --example integrator_estimate -- --help` lists the options.

use stiction_app::cli as common;

use std::io::Write;
use std::path::PathBuf;

use clap::Parser;
use stiction::paper;
use stiction::paper::{EstimateRun, EstimateScenario};
use stiction::simulation::figures::{self, Panel, Series, colours};

/// The integrator as a friction estimator (Fig. 2, Table 1).
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    #[command(flatten)]
    sensor: common::SensorArgs,
    /// Folder for the figure.
    #[arg(long, default_value = "out/integrator_estimate")]
    out: PathBuf,
}

/// The sine's ramp-in, s: the estimates before it are not judged.
const RAMP_IN: f64 = 1.0;

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, given } = common::parse::<Args>()?;
    common::check_out(&args.out)?;
    let mut runs = Vec::new();
    for coulomb in paper::FIG2_COULOMB_LEVELS {
        let scenario = EstimateScenario {
            resolution: args.sensor.resolution,
            noise_std: args.sensor.noise,
            seed: args.sensor.seed,
            ..EstimateScenario::paper(coulomb)
        };
        let run = scenario.run().map_err(common::explain)?;
        // The estimates after the ramp-in must tell the level, or the table is the sensor's.
        if !run.is_informative(RAMP_IN) {
            let what = format!(
                "the sensor swamps the estimate: at F_c = {} N its worst error after the ramp-in \
                 is {:.0} %, beyond the {:.0} % within which it tells the friction level",
                coulomb,
                100.0 * run.worst_relative_error(RAMP_IN),
                100.0 * EstimateRun::INFORMATIVE_ERROR
            );
            return Err(common::Changes::of_options(&given).blame(&what).into());
        }
        runs.push(run);
    }
    let mut out = common::stdout();
    for run in &runs {
        writeln!(out, "Coulomb friction {} N: K_t u_I just before each reversal", run.coulomb)?;
        writeln!(out, "{:>10} {:>14} {:>12}", "t (s)", "estimate (N)", "error (%)")?;
        for &(t, estimate) in &run.before_reversals {
            let error = 100.0 * (estimate.abs() - run.coulomb) / run.coulomb;
            writeln!(out, "{t:>10.3} {estimate:>14.4} {error:>12.2}")?;
        }
        let worst = 100.0 * run.worst_relative_error(RAMP_IN);
        writeln!(out, "worst error after the ramp-in: {worst:.2} %\n")?;
    }
    let written = figures::write(&args.out.join("fig2"), &[panel(&runs)])?;
    common::write_paths(&mut out, &written)?;
    Ok(())
}

fn panel(runs: &[EstimateRun]) -> Panel {
    let palette = [colours::REVERSED, colours::PID];
    let mut series = Vec::new();
    for (run, &colour) in runs.iter().zip(&palette) {
        let points = run.time.iter().copied().zip(run.estimate.iter().copied()).collect();
        series.push(Series::line(format!("K_t u_I, F_c = {} N", run.coulomb), points, colour));
        let end = run.time.last().copied().unwrap_or(0.0);
        for (level, label) in
            [(run.coulomb, format!("±{} N", run.coulomb)), (-run.coulomb, String::new())]
        {
            series.push(Series::dashed(label, vec![(0.0, level), (end, level)], colour));
        }
    }
    let largest = runs.iter().map(|r| r.coulomb).fold(0.0, f64::max);
    let command = &runs[0];
    let scale = largest / paper::CIRCLE_RADIUS;
    let points = command.time.iter().zip(&command.command).map(|(&t, &x)| (t, x * scale)).collect();
    series.push(Series::dashed("command (scaled)", points, colours::COMMAND));
    Panel {
        title: "Fig. 2: integrator output times K_t under a 1 Hz sine".into(),
        x_label: "time (s)".into(),
        y_label: "force (N)".into(),
        series,
    }
}
