//! Where the paper's axis hunts under the pole-placement PID: the regions over bandwidth and
//! `F_s / F_c`, and over the integral gain at 20 Hz, as tables of the orbit's amplitude and
//! period and a figure; with `--agreement`, the analysis against the simulator over a grid of a
//! thousand points.
//!
//! `cargo run --release --example hunting_regions -- --help` lists the options.

use stiction_app::cli as common;

use std::io::{self, Write};
use std::path::{Path, PathBuf};

use clap::Parser;
use rayon::prelude::*;
use stiction::Setup;
use stiction::controllers::Pid;
use stiction::design::PolePlacement;
use stiction::simulation::figures::{self, Panel, Series, colours};
use stiction::simulation::hunting::{
    self, Grid, Outcome, RUN_TICKS, StandstillPlant, default_offsets, grid::with_ratio,
    simulate_standstill,
};

/// The hunting regions of the paper's axis.
#[derive(Debug, Parser)]
#[command(version)]
struct Args {
    /// Also check the analysis against the simulator over a grid of this many bandwidths times
    /// 25 ratios (40: a thousand points).
    #[arg(long)]
    agreement: Option<usize>,
    /// Folder for the figure.
    #[arg(long, default_value = "out/hunting_regions")]
    out: PathBuf,
}

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// A point of the regions' figure: bandwidth (Hz), `F_s / F_c`, whether the axis hunts.
type RegionPoint = (f64, f64, bool);
/// The tables' bandwidths, Hz, and ratios `F_s / F_c`.
const BANDWIDTHS_HZ: [f64; 6] = [5.0, 10.0, 20.0, 30.0, 40.0, 50.0];
const RATIOS: [f64; 6] = [1.0, 1.1, 1.25, 1.5, 2.0, 3.0];
/// The factors on the pole placement's `K_I` at 20 Hz.
const INTEGRAL_SCALES: [f64; 5] = [0.25, 0.5, 1.0, 2.0, 4.0];

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, .. } = common::parse::<Args>()?;
    if args.agreement.is_some_and(|n| n < 2) {
        let message = "must be at least 2 bandwidths".into();
        return Err(common::OptionError { option: "--agreement", message }.into());
    }
    common::check_out(&args.out)?;
    let setup = Setup::paper();
    let (axis, sensing) = (setup.axis(), setup.sensing());
    let bandwidths: Vec<f64> = BANDWIDTHS_HZ.iter().map(|hz| TWO_PI * hz).collect();
    let by_bandwidth = Grid::run(&axis, &sensing, &bandwidths, &[1.0], &RATIOS)?;
    let by_integral = Grid::run(&axis, &sensing, &[TWO_PI * 20.0], &INTEGRAL_SCALES, &RATIOS)?;
    let mut out = common::stdout();
    writeln!(
        out,
        "hunting of the paper's axis (0.044 kg, 0.8 N/A, Stribeck F_c = 0.4 N, 1 ms) under the \
         pole-placement PID:\namplitude um / period ms of the largest orbit from rest at 1, 3, \
         10 and -2 proportional bands off; - settles\n"
    )?;
    writeln!(out, "over bandwidth (K_I as placed):")?;
    write!(out, "{}", by_bandwidth.table())?;
    writeln!(out, "\nover K_I at 20 Hz (factor on the placed K_I):")?;
    write!(out, "{}", by_integral.table())?;
    // The regions' panel: the agreement's dense grid when it ran, else the table's points.
    let mut region: Vec<RegionPoint> = by_bandwidth
        .points
        .iter()
        .map(|p| (p.bandwidth / TWO_PI, p.ratio, p.outcome.orbit().is_some()))
        .collect();
    if let Some(n) = args.agreement {
        writeln!(out)?;
        region = agreement(&mut out, n)?;
    }
    let written = figure(&args.out, &region, &by_bandwidth)?;
    common::write_paths(&mut out, &written)?;
    Ok(())
}

/// The analysis's and the simulator's verdicts from the same starts, at one grid point.
fn both(
    ratio: f64,
    hz: f64,
) -> Result<(Outcome, Outcome), Box<dyn std::error::Error + Send + Sync>> {
    let setup = Setup::paper();
    let (axis, sensing) = (with_ratio(&setup.axis(), ratio)?, setup.sensing());
    let design = PolePlacement::of(&axis.actuator, TWO_PI * hz)?;
    let config = design.pid_config(axis.actuator.current_limit);
    let plant = StandstillPlant::new(&axis)?;
    let starts = default_offsets(&plant, config.gains.kp);
    let pid = || Pid::new(config, axis.actuator.period).expect("the design's PID is valid");
    let predicted = hunting::analyse(&axis, &sensing, pid, 0.0, &starts)?;
    let simulated = starts
        .iter()
        .map(|&start| simulate_standstill(&axis, pid(), &sensing, 0.0, start, RUN_TICKS))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((hunting::verdict(&predicted), hunting::verdict(&simulated)))
}

/// Whether the analysis finds hunting at a point.
fn hunts(ratio: f64, hz: f64) -> bool {
    both(ratio, hz).is_ok_and(|(p, _)| p.orbit().is_some())
}

/// The analysis against the simulator over `n` bandwidths from 5 to 50 Hz times 25 ratios from
/// 1 to 3, each from the four default starts; a disagreement on existence is near a boundary when the analysis changes its answer
/// within 1 % of the point's ratio or bandwidth.
/// Returns where the analysis finds hunting.
fn agreement(
    out: &mut impl Write,
    n: usize,
) -> Result<Vec<RegionPoint>, Box<dyn std::error::Error>> {
    let points: Vec<(f64, f64)> = (0..25)
        .flat_map(|i| {
            let ratio = 1.0 + 2.0 * i as f64 / 24.0;
            (0..n).map(move |j| (ratio, 5.0 * 10f64.powf(j as f64 / (n - 1) as f64)))
        })
        .collect();
    let results: Vec<_> = points
        .par_iter()
        .map(|&(ratio, hz)| both(ratio, hz).map(|r| (ratio, hz, r)).map_err(|e| e.to_string()))
        .collect::<Result<_, _>>()?;
    let (mut amplitude, mut period, mut disagree, mut hunting) = (vec![], vec![], vec![], 0);
    for (ratio, hz, (p, s)) in &results {
        match (p.orbit(), s.orbit()) {
            (Some(p), Some(s)) => {
                hunting += 1;
                amplitude.push(((p.amplitude - s.amplitude) / s.amplitude).abs());
                period.push(((p.cycle_time() - s.cycle_time()) / s.cycle_time()).abs());
            }
            (None, None) => {}
            _ => {
                let here = p.orbit().is_some();
                let near = [(0.99, 1.0), (1.01, 1.0), (1.0, 0.99), (1.0, 1.01)]
                    .iter()
                    .any(|&(a, b)| hunts(ratio * a, hz * b) != here);
                disagree.push((*ratio, *hz, near));
            }
        }
    }
    let stats = |e: &mut Vec<f64>| {
        e.sort_by(f64::total_cmp);
        (e.last().copied().unwrap_or(0.0), e.get(e.len() / 2).copied().unwrap_or(0.0))
    };
    let ((a_worst, a_median), (t_worst, t_median)) = (stats(&mut amplitude), stats(&mut period));
    writeln!(
        out,
        "the analysis against the simulator, {} points ({n} bandwidths 5-50 Hz x 25 F_s/F_c 1-3):",
        results.len()
    )?;
    writeln!(out, "  hunting in both: {hunting}; existence disagrees at {}", disagree.len())?;
    for (ratio, hz, near) in &disagree {
        let near = if *near { "within 1 % of a boundary" } else { "NOT near a boundary" };
        writeln!(out, "    F_s/F_c = {ratio:.3}, {hz:.2} Hz: {near}")?;
    }
    writeln!(
        out,
        "  amplitude error: worst {:.3} %, median {:.4} %",
        a_worst * 100.0,
        a_median * 100.0
    )?;
    writeln!(
        out,
        "  period error:    worst {:.3} %, median {:.4} %",
        t_worst * 100.0,
        t_median * 100.0
    )?;
    Ok(results.iter().map(|(ratio, hz, (p, _))| (*hz, *ratio, p.orbit().is_some())).collect())
}

/// The regions over bandwidth and ratio (`region`: bandwidth in Hz, ratio, whether it hunts),
/// and the amplitude against the ratio from `grid`.
fn figure(out: &Path, region: &[RegionPoint], grid: &Grid) -> io::Result<Vec<PathBuf>> {
    let at = |hunts: bool| {
        region.iter().filter(|p| p.2 == hunts).map(|&(hz, ratio, _)| (hz, ratio)).collect()
    };
    let regions = Panel {
        title: "Hunting regions of the paper's axis".into(),
        x_label: "bandwidth (Hz)".into(),
        y_label: "F_s / F_c".into(),
        series: vec![
            Series::dots("hunts", at(true), colours::PID),
            Series::dots("settles", at(false), colours::REVERSED),
        ],
    };
    let palette = [colours::PID, colours::REVERSED, colours::OTHER, colours::COMMAND];
    let series = BANDWIDTHS_HZ
        .iter()
        .zip(palette.iter().cycle())
        .map(|(&hz, &colour)| {
            let points = grid
                .points
                .iter()
                .filter(|p| (p.bandwidth - TWO_PI * hz).abs() < 1e-9)
                .map(|p| (p.ratio, p.outcome.orbit().map_or(0.0, |o| o.amplitude * 1e6)))
                .collect();
            Series::line(format!("{hz} Hz"), points, colour)
        })
        .collect();
    let amplitude = Panel {
        title: "Hunting amplitude".into(),
        x_label: "F_s / F_c".into(),
        y_label: "amplitude (um)".into(),
        series,
    };
    let written = figures::write(&out.join("regions"), &[regions, amplitude])
        .map_err(|e| io::Error::other(e.to_string()))?;
    Ok(written.to_vec())
}
