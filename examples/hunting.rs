//! Whether an axis hunts at a standstill: the stick-slip limit cycle of the PID (or another
//! method) holding a fixed setpoint against stiction, predicted by the hunting analysis; prints
//! the orbits, draws the largest (phase portrait and time series) and with `--json` prints
//! `{"hunts", "amplitude_m", "period_s", "stick_fraction", "orbits", "files"}`.
//!
//! `cargo run --release --example hunting -- --help` lists the options.

use stiction_app::cli as common;

use std::io::{self, Write};
use std::path::{Path, PathBuf};

use clap::Parser;
use stiction::design::PolePlacement;
use stiction::paper::MethodDesign;
use stiction::simulation::figures::{self, Panel, Series, colours};
use stiction::simulation::hunting::{
    self, ContinuousLoop, HuntingError, Orbit, Outcome, StandstillPlant, grid::with_ratio,
};
use stiction::{Method, Setup};
use stiction_core::validate;

/// Whether, how far and how often the axis hunts at a fixed setpoint.
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    /// The method holding the setpoint.
    #[arg(long, value_parser = common::MethodParser(&METHODS), default_value = "pid")]
    method: Method,
    /// Friction model of the axis: a static map, coulomb or stribeck.
    #[arg(long, value_parser = common::FrictionParser, default_value = "stribeck")]
    friction: stiction::plants::FrictionKind,
    /// Coulomb friction level F_c, N.
    #[arg(long, default_value_t = 0.4)]
    coulomb: f64,
    /// The Stribeck map's F_s / F_c (default: the map's own, the preset's 1.5).
    #[arg(long)]
    stiction_ratio: Option<f64>,
    #[command(flatten)]
    sensor: common::SensorArgs,
    /// Closed-loop bandwidth of the pole placement, Hz.
    #[arg(long, default_value_t = 20.0)]
    bandwidth_hz: f64,
    /// Time constant of the velocity estimate's low-pass filter, s.
    #[arg(long, default_value_t = 1e-3)]
    velocity_filter: f64,
    /// Proportional gain, A/m (default: the pole placement's).
    #[arg(long)]
    kp: Option<f64>,
    /// Integral gain, A/(m s) (default: the pole placement's).
    #[arg(long)]
    ki: Option<f64>,
    /// Derivative gain, A s/m (default: the pole placement's).
    #[arg(long)]
    kd: Option<f64>,
    /// The loop in continuous time (ideal derivative, the PID only); else sampled at the
    /// actuator's period.
    #[arg(long)]
    continuous: bool,
    /// Starting offset from the setpoint, m, at rest (default: 1, 3 and 10 times the band the
    /// proportional gain holds against the breakaway force, and -2 times).
    #[arg(long)]
    start: Option<f64>,
    /// Folder for the figure.
    #[arg(long, default_value = "out/hunting")]
    out: PathBuf,
    /// Print the result as one JSON object instead of the text.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    config: common::ConfigArgs,
}

/// The methods `--method` offers: the per-joint methods but Slotine-Li's and the LuGre
/// observer's.
const METHODS: [Method; 6] = [
    Method::Pid,
    Method::ReversedIntegral,
    Method::ReversedDwell,
    Method::FrictionFeedforward,
    Method::DisturbanceObserver,
    Method::Dither,
];

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, given } = common::parse::<Args>()?;
    let file = args.config.setup()?;
    let changes = common::Changes::new(&given, &args.config, &file);
    let setup = settings(&args, &given, file)?;
    if args.config.print(&setup)? {
        return Ok(());
    }
    let axis = setup.axis();
    let plant = StandstillPlant::new(&axis).map_err(|e| hunting_error(e, &changes))?;
    let design =
        PolePlacement::of(&setup.actuator, setup.bandwidth()).map_err(|e| changes.explain(e))?;
    let mut methods = MethodDesign::paper(&design, setup.actuator.current_limit, &setup.friction);
    methods.pid.gains = gains(&args, setup.controller.gains.unwrap_or(design.gains()))?;
    let build = || methods.build(args.method, setup.actuator.period);
    build().map_err(|e| changes.explain(e))?;
    setup.sensor.build().map_err(|e| changes.explain(e))?;
    if args.continuous && args.method != Method::Pid {
        let message = "the continuous-time analysis is the PID's; leave out --method".into();
        return Err(common::OptionError { option: "--continuous", message }.into());
    }
    common::check_out(&args.out)?;
    let offsets = match args.start {
        Some(start) => vec![common::checked("--start", start, validate::finite)?],
        None => hunting::default_offsets(&plant, methods.pid.gains.kp).to_vec(),
    };
    let mut undecided = 0;
    let orbits = if args.continuous {
        continuous_orbits(&plant, &methods, &offsets)
    } else {
        let outcomes = hunting::analyse(
            &axis,
            &setup.sensing(),
            || build().expect("built above"),
            0.0,
            &offsets,
        )
        .map_err(|e| hunting_error(e, &changes))?;
        undecided = outcomes.iter().filter(|o| **o == Outcome::Undecided).count();
        hunting::distinct_orbits(&outcomes)
    };
    let written = match orbits.iter().find(|o| o.stable) {
        Some(orbit) => figures_of(&args.out, orbit)?.to_vec(),
        None => Vec::new(),
    };
    let mut out = common::stdout();
    if args.json {
        common::write_json(&mut out, &summary(&orbits, undecided, &written))?;
    } else {
        print_text(&mut out, &setup, &args, &orbits)?;
        if undecided > 0 {
            writeln!(out, "{undecided} of the runs neither repeated nor settled within the run")?;
        }
        common::write_paths(&mut out, &written)?;
    }
    Ok(())
}

/// A hunting error under the name of the option it comes from.
fn hunting_error(error: HuntingError, changes: &common::Changes) -> Box<dyn std::error::Error> {
    match error {
        HuntingError::Config(e) => changes.explain(e),
        HuntingError::Friction(name) => Box::new(common::OptionError {
            option: "--friction",
            message: format!(
                "the hunting analysis needs a static map (coulomb or stribeck), not {name}"
            ),
        }),
    }
}

/// The setup: the paper's or the file's, with the options that apply.
fn settings(
    args: &Args,
    given: &[String],
    mut setup: Setup,
) -> Result<Setup, Box<dyn std::error::Error>> {
    let config = &args.config;
    config.apply_axis(given, (args.friction, args.coulomb), &args.sensor, &mut setup)?;
    if let Some(ratio) = args.stiction_ratio {
        let ratio = common::checked("--stiction-ratio", ratio, validate::finite)?;
        let bad = |message: String| common::OptionError { option: "--stiction-ratio", message };
        let axis = with_ratio(&setup.axis(), ratio).map_err(|e| match e {
            HuntingError::Friction(name) => bad(format!("sets a Stribeck map's F_s, not {name}'s")),
            HuntingError::Config(_) => {
                bad(format!("must be at least 1 (F_s >= F_c), got {}", common::number(ratio)))
            }
        })?;
        setup.friction = axis.friction;
    }
    config.apply_design(given, (args.bandwidth_hz, args.velocity_filter), &mut setup)?;
    Ok(setup)
}

/// The PID's gains: `base` with the options given.
fn gains(
    args: &Args,
    base: stiction::controllers::Gains<f64>,
) -> Result<stiction::controllers::Gains<f64>, common::OptionError> {
    let pick = |option, value: Option<f64>, default| match value {
        Some(v) => common::checked(option, v, validate::non_negative),
        None => Ok(default),
    };
    Ok(stiction::controllers::Gains {
        kp: pick("--kp", args.kp, base.kp)?,
        ki: pick("--ki", args.ki, base.ki)?,
        kd: pick("--kd", args.kd, base.kd)?,
    })
}

/// The continuous loop's cycles, between a thousandth of the smallest and ten times the
/// largest offset.
fn continuous_orbits(
    plant: &StandstillPlant,
    methods: &MethodDesign,
    offsets: &[f64],
) -> Vec<Orbit> {
    let continuous = ContinuousLoop { plant: *plant, gains: methods.pid.gains };
    let size = |f: fn(f64, f64) -> f64, x0| offsets.iter().map(|x| x.abs()).fold(x0, f);
    let (low, high) = (size(f64::min, f64::INFINITY), size(f64::max, 0.0));
    if !(low > 0.0 && high.is_finite()) {
        return Vec::new();
    }
    let mut orbits: Vec<Orbit> =
        continuous.fixed_points(1e-3 * low, 10.0 * high).into_iter().map(|f| f.orbit).collect();
    orbits.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
    orbits
}

fn print_text(
    out: &mut impl Write,
    setup: &Setup,
    args: &Args,
    orbits: &[Orbit],
) -> io::Result<()> {
    let a = &setup.actuator;
    let axis = setup.axis();
    let time = if args.continuous {
        "in continuous time".to_owned()
    } else {
        format!("sampled at {} ms", a.period.seconds() * 1e3)
    };
    writeln!(
        out,
        "one axis at a standstill: {} kg, {} N/A, {} friction F_c = {} N, F_s = {:.4} N; {} {}",
        a.mass,
        a.force_constant,
        axis.friction_name(),
        axis.coulomb(),
        StandstillPlant::new(&axis).map_or(f64::NAN, |p| p.breakaway),
        common::method_name(args.method),
        time,
    )?;
    let Some(largest) = orbits.iter().find(|o| o.stable) else {
        return writeln!(out, "it does not hunt: from no start does it reach a hunting orbit");
    };
    writeln!(
        out,
        "it hunts: amplitude {:.3} um, period {:.1} ms, stuck {:.1} % of the time\n",
        largest.amplitude * 1e6,
        largest.period * 1e3,
        largest.stick_fraction * 100.0
    )?;
    writeln!(
        out,
        "{:>14} {:>12} {:>8} {:>7} {:>15}",
        "amplitude um", "period ms", "stuck %", "sticks", "kind"
    )?;
    for o in orbits {
        let kind = match (o.stable, o.periodic) {
            (false, _) => "unstable",
            (true, true) => "periodic",
            (true, false) => "quasi-periodic",
        };
        writeln!(
            out,
            "{:>14.3} {:>12.1} {:>8.1} {:>7} {:>15}",
            o.amplitude * 1e6,
            o.period * 1e3,
            o.stick_fraction * 100.0,
            o.returns,
            kind
        )?;
    }
    Ok(())
}

fn summary(orbits: &[Orbit], undecided: usize, written: &[PathBuf]) -> serde_json::Value {
    let largest = orbits.iter().find(|o| o.stable);
    let rows: Vec<_> = orbits
        .iter()
        .map(|o| {
            serde_json::json!({
                "amplitude_m": o.amplitude,
                "center_m": o.center,
                "period_s": o.period,
                "stick_fraction": o.stick_fraction,
                "sticks_per_period": o.returns,
                "periodic": o.periodic,
                "stable": o.stable,
            })
        })
        .collect();
    serde_json::json!({
        "hunts": largest.is_some(),
        "amplitude_m": largest.map(|o| o.amplitude),
        "period_s": largest.map(|o| o.period),
        "stick_fraction": largest.map(|o| o.stick_fraction),
        "orbits": rows,
        "undecided_runs": undecided,
        "files": written,
    })
}

/// The orbit's phase portrait and time series.
fn figures_of(out: &Path, orbit: &Orbit) -> Result<[PathBuf; 2], figures::PlotError> {
    let points = |f: fn(&(f64, f64, f64)) -> (f64, f64)| orbit.samples.iter().map(f).collect();
    let phase = Panel {
        title: "Hunting orbit: phase portrait".into(),
        x_label: "position (um)".into(),
        y_label: "velocity (mm/s)".into(),
        series: vec![Series::line("orbit", points(|s| (s.1 * 1e6, s.2 * 1e3)), colours::PID)],
    };
    let time = Panel {
        title: "Hunting orbit: position over the orbit".into(),
        x_label: "time (s)".into(),
        y_label: "position (um)".into(),
        series: vec![Series::line("position", points(|s| (s.0, s.1 * 1e6)), colours::PID)],
    };
    figures::write(&out.join("hunting_orbit"), &[phase, time])
}
