//! Tunes the PID of one axis on the machine, as an engineer without a model would: a relay
//! experiment on the simulated axis (yours from `--config`, or the paper's coil), the Coulomb
//! friction and the plant identified from its oscillation, the ultimate gain and period
//! corrected for the friction, and PID gains for a requested crossover and phase margin. The
//! tuned loop's crossover and margin are then measured on the simulated loop with the
//! frequency-response tool, and the tuned setup is written as `axis.toml`, which `circle`, `axis`
//! and `compare` take with `--config`.
//!
//! The crossover and margin (`crossover_hz`, `phase_margin_deg` in `--json`) are measured on the
//! simulated loop without its friction (and without a drive's cogging, `--drive real`: a force
//! of position, which makes the crossover depend on the amplitude as friction does): they
//! describe a linear loop, and the design is for the axis's linear part. With its friction the loop's response depends on the amplitude (Coulomb
//! friction acts as a damper that weakens as the motion grows); the same measurement at
//! `--measure-amplitude` with the friction is given beside it (`..._with_friction`), and comes
//! closer to the request as the amplitude grows.
//!
//! `cargo run --release --example autotune -- --help` lists the options.

use stiction_app::cli as common;

use std::io::{self, Write};
use std::path::PathBuf;

use clap::Parser;
use stiction::Setup;
use stiction::controllers::autotune::{
    AutotuneConfig, Autotuner, Failure, Phase, Tuning, Ultimate,
};
use stiction::controllers::{Period, Pid, PidConfig};
use stiction::design::PolePlacement;
use stiction::paper::MethodDesign;
use stiction::simulation::autotune::{linear_ultimate, run_autotune};
use stiction::simulation::frequency_response::{
    LoopUnderTest, Margins, Measured, Sinestream, sinestream,
};
use stiction_core::validate;

/// A relay autotune of one simulated axis.
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    /// The relay's amplitude, A (keep the relay plus the bias within the current limit).
    #[arg(long, default_value_t = 1.5)]
    relay_amplitude: f64,
    /// The relay's hysteresis on the filtered position error, m (above the sensor's noise).
    #[arg(long, default_value_t = 0.0)]
    hysteresis: f64,
    /// The bias added to the relay, A: the current that holds a constant load.
    #[arg(long, default_value_t = 0.0)]
    bias: f64,
    /// The requested crossover of the tuned loop, Hz.
    #[arg(long, default_value_t = 20.0)]
    crossover_hz: f64,
    /// The requested phase margin, degrees (between 0 and 80).
    #[arg(long, default_value_t = 45.0)]
    phase_margin_deg: f64,
    /// The longest the relay experiment may run, s of simulated time.
    #[arg(long, default_value_t = 30.0)]
    timeout: f64,
    /// The injection's amplitude for measuring the tuned loop, A.
    #[arg(long, default_value_t = 1.0)]
    measure_amplitude: f64,
    /// Friction model of the axis.
    #[arg(long, value_parser = common::FrictionParser, default_value = "stribeck")]
    friction: stiction::plants::FrictionKind,
    /// Coulomb friction level F_c, N.
    #[arg(long, default_value_t = 0.4)]
    coulomb: f64,
    #[command(flatten)]
    sensor: common::SensorArgs,
    /// Folder for the tuned axis.toml.
    #[arg(long, default_value = "out/autotune")]
    out: PathBuf,
    /// Print the summary as one JSON object instead of the table.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    config: common::ConfigArgs,
    #[command(flatten)]
    drive: common::DriveArgs,
}

/// The tuner's parameters and the options they come from.
const TUNER_OPTIONS: [(&str, &str, bool); 6] = [
    ("relay_amplitude", "--relay-amplitude", true),
    ("hysteresis", "--hysteresis", true),
    ("bias", "--bias", true),
    ("crossover", "--crossover-hz", false),
    ("phase_margin", "--phase-margin-deg", false),
    ("timeout", "--timeout", true),
];

/// The tuned loop as measured: with the axis's friction at the measuring amplitude, and
/// without friction (the linear loop the design is for).
struct Measurement {
    with_friction: Option<Margins>,
    linear: Option<Margins>,
}

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, given } = common::parse::<Args>()?;
    let file = args.config.setup()?;
    let changes = common::Changes::new(&given, &args.config, &file).naming(&TUNER_OPTIONS);
    let explain = |e: stiction::Error| changes.explain(e);
    let mut setup = file;
    args.config.apply_axis(&given, (args.friction, args.coulomb), &args.sensor, &mut setup)?;
    args.drive.apply(&mut setup)?;
    if args.config.print(&setup)? {
        return Ok(());
    }
    let measure_amplitude =
        common::checked("--measure-amplitude", args.measure_amplitude, validate::positive)?;
    let config = tuner_config(&args, &setup).map_err(|e| explain(e.into()))?;
    within_current_limit(&args, &setup)?;
    setup.sensor.build().map_err(|e| explain(e.into()))?;
    common::check_out(&args.out)?;
    let axis = setup.axis();
    let actuator = axis.build().map_err(|e| explain(e.into()))?;
    let outcome =
        run_autotune(config, actuator, &setup.sensing(), 0.0).map_err(|e| explain(e.into()))?;
    let tuning = match outcome.phase {
        Phase::Done(tuning) => tuning,
        Phase::Failed(failure) => return Err(failed(failure, &args, &given, &changes)),
        _ => unreachable!("run_autotune runs to the end"),
    };
    let linear = linear_ultimate(&Autotuner::new(config, setup.actuator.period)?, &setup.actuator);
    let tuned = Setup {
        controller: stiction::setup::ControllerDesign {
            gains: Some(tuning.gains),
            ..setup.controller
        },
        ..setup
    };
    let pid = tuned_pid(&tuned).map_err(explain)?;
    let measured = Measurement {
        with_friction: margins(&tuned, pid, (args.crossover_hz, measure_amplitude), false)
            .map_err(explain)?,
        linear: margins(&tuned, pid, (args.crossover_hz, measure_amplitude), true)
            .map_err(explain)?,
    };
    let file = args.out.join("axis.toml");
    std::fs::write(&file, tuned.to_commented_toml()).map_err(|e| common::OptionError {
        option: "--out",
        message: format!("{}: {e}", file.display()),
    })?;
    let mut out = common::stdout();
    if args.json {
        common::write_json(&mut out, &summary(&args, &tuning, linear, &measured, &file))?;
    } else {
        print_table(&mut out, &args, &tuning, linear, &measured)?;
        common::write_paths(&mut out, &[file])?;
    }
    Ok(())
}

/// The tuner for `setup`'s axis. The PID it designs takes its derivative from the setup's
/// velocity estimate, as the other examples run it (the backward difference through a
/// first-order filter of pole `exp(-h / τ)`): the design's filter `T_f` is the one whose pole
/// `T_f / (T_f + h)` is the same, so the designed loop is the loop they run.
fn tuner_config(
    args: &Args,
    setup: &Setup,
) -> Result<AutotuneConfig<f64>, stiction::controllers::ConfigError> {
    let period: Period<f64> = setup.actuator.period;
    let h = period.seconds();
    let pole = (-h / setup.velocity_estimate.time_constant).exp();
    let config = AutotuneConfig {
        hysteresis: args.hysteresis,
        bias: args.bias,
        phase_margin: args.phase_margin_deg.to_radians(),
        derivative_filter: h * pole / (1.0 - pole),
        timeout: args.timeout,
        ..AutotuneConfig::new(args.relay_amplitude, std::f64::consts::TAU * args.crossover_hz)
    };
    config.validate(period)
}

/// The relay and the bias, and the measuring injection, within the actuator's current limit:
/// beyond it the drive clips them, and the experiment would measure the clipping.
fn within_current_limit(args: &Args, setup: &Setup) -> Result<(), common::OptionError> {
    let limit = setup.actuator.current_limit;
    let over = |option, message: String| Err(common::OptionError { option, message });
    let peak = args.relay_amplitude + args.bias.abs();
    if args.bias.abs() >= limit {
        return over("--bias", format!("must be below the current limit of {limit} A"));
    }
    if peak > limit {
        let most = common::number(limit - args.bias.abs());
        return over(
            "--relay-amplitude",
            format!(
                "with the bias, must stay within the current limit of {limit} A: at most {most} A"
            ),
        );
    }
    if args.measure_amplitude >= limit {
        return over(
            "--measure-amplitude",
            format!("must be below the current limit of {limit} A"),
        );
    }
    Ok(())
}

/// A failed experiment: the option to change, named when the command line gave it or nothing
/// else changed from the defaults; otherwise the changes that could explain it.
fn failed(
    failure: Failure,
    args: &Args,
    given: &[String],
    changes: &common::Changes,
) -> Box<dyn std::error::Error> {
    let relay = args.relay_amplitude;
    let (option, what) = match failure {
        Failure::NoOscillation if args.hysteresis > 0.0 => (
            "--hysteresis",
            format!(
                "the relay of {relay} A did not make the axis oscillate: the hysteresis of {} m is too wide, or the axis sticks on its friction",
                args.hysteresis
            ),
        ),
        Failure::NoOscillation => (
            "--relay-amplitude",
            format!(
                "the relay of {relay} A did not make the axis oscillate (it sticks on its friction, the sensor does not see it move, or the bias does not hold its load)"
            ),
        ),
        Failure::TooLarge => {
            ("--relay-amplitude", format!("the relay of {relay} A swung the axis beyond 10 mm"))
        }
        Failure::Timeout => {
            ("--timeout", format!("the relay experiment did not finish within {} s", args.timeout))
        }
        Failure::NoDesign => (
            "--phase-margin-deg",
            format!(
                "no PID gives {} degrees at {} Hz on the identified plant (or the oscillation is not that of a mass)",
                args.phase_margin_deg, args.crossover_hz
            ),
        ),
    };
    let blamed = changes.blame(&what);
    if common::gave(given, option) || blamed.0 == what {
        Box::new(common::OptionError { option, message: what })
    } else {
        Box::new(blamed)
    }
}

/// The tuned PID as `axis` and `circle` build it from the tuned setup (its gains, the setup's
/// current limit and derivative from the velocity estimate).
fn tuned_pid(setup: &Setup) -> Result<PidConfig<f64>, stiction::Error> {
    let design = PolePlacement::of(&setup.actuator, setup.bandwidth())?;
    let mut methods = MethodDesign::paper(&design, setup.actuator.current_limit, &setup.friction);
    methods.pid.gains = setup.controller.gains.unwrap_or(methods.pid.gains);
    Ok(methods.pid)
}

/// The crossover and margin of `pid` on `setup`'s axis (without its friction and its drive's
/// cogging when `linear`),
/// by a sinestream of `amplitude` (A) at 15 frequencies 10 % apart from half to twice the
/// requested `crossover` (Hz).
fn margins(
    setup: &Setup,
    pid: PidConfig<f64>,
    (crossover, amplitude): (f64, f64),
    linear: bool,
) -> Result<Option<Margins>, stiction::Error> {
    let mut axis = setup.axis();
    if linear {
        axis.friction =
            stiction::plants::CoulombConfig { coulomb: 0.0, viscous: 0.0 }.build()?.into();
        axis.drive.cogging = None;
    }
    let frequencies = (0..=14).map(|i| crossover * 0.5 * 1.1_f64.powi(i)).collect();
    let stream = Sinestream::new(frequencies, amplitude);
    let make = || {
        let pid = Pid::new(pid, axis.actuator.period)?;
        Ok(LoopUnderTest::new(pid, axis.build()?, &setup.sensing(), 0.0, Measured::OpenLoop)?)
    };
    let responses = sinestream::<_, stiction::Error>(&stream, make)?;
    Ok(responses[0].margins())
}

fn percent(estimate: f64, truth: Option<f64>) -> String {
    truth.map_or_else(|| "-".to_owned(), |t| format!("{:+.1} %", 100.0 * (estimate / t - 1.0)))
}

fn print_table(
    out: &mut impl Write,
    args: &Args,
    t: &Tuning<f64>,
    linear: Option<Ultimate<f64>>,
    measured: &Measurement,
) -> io::Result<()> {
    writeln!(
        out,
        "relay of {} A: oscillation of {:.2} ms, {:.3} mm at the relay",
        args.relay_amplitude,
        t.oscillation_period * 1e3,
        t.oscillation_amplitude * 1e3
    )?;
    writeln!(
        out,
        "identified: Coulomb friction {:.4} A, plant gain K_t/m {:.3} m/(A s^2), delay {:.1} us\n",
        t.friction,
        t.plant_gain,
        t.delay * 1e6
    )?;
    writeln!(
        out,
        "{:<34} {:>12} {:>9} {:>12} {:>9}",
        "ultimate point", "K_u A/m", "error", "T_u ms", "error"
    )?;
    let (lg, lp) = (linear.map(|u| u.gain), linear.map(|u| u.period));
    let row = |out: &mut dyn Write, name: &str, u: Option<Ultimate<f64>>| match u {
        Some(u) => writeln!(
            out,
            "{name:<34} {:>12.1} {:>9} {:>12.3} {:>9}",
            u.gain,
            percent(u.gain, lg),
            u.period * 1e3,
            percent(u.period, lp)
        ),
        None => writeln!(out, "{name:<34} {:>12} {:>9} {:>12} {:>9}", "-", "-", "-", "-"),
    };
    row(out, "frictionless loop (exact)", linear)?;
    row(out, "corrected for friction", Some(t.ultimate))?;
    row(out, "not corrected", t.uncorrected)?;
    row(out, "describing function 4 d / (pi a)", Some(t.describing_function))?;
    let g = t.gains;
    writeln!(out, "\ntuned PID: kp {:.2} A/m, ki {:.1} A/(m s), kd {:.4} A s/m", g.kp, g.ki, g.kd)?;
    writeln!(
        out,
        "{:<34} {:>12} {:>16}",
        "tuned loop (measured)", "crossover Hz", "phase margin deg"
    )?;
    writeln!(
        out,
        "{:<34} {:>12.2} {:>16.1}",
        "requested", args.crossover_hz, args.phase_margin_deg
    )?;
    let with_friction = format!("with its friction, {} A injected", args.measure_amplitude);
    for (name, m) in
        [("without friction".to_owned(), measured.linear), (with_friction, measured.with_friction)]
    {
        match m {
            Some(m) => {
                writeln!(out, "{name:<34} {:>12.2} {:>16.1}", m.crossover_hz, m.phase_margin_deg)?
            }
            None => writeln!(out, "{name:<34} {:>12} {:>16}", "no crossing", "-")?,
        }
    }
    Ok(())
}

fn summary(
    args: &Args,
    t: &Tuning<f64>,
    linear: Option<Ultimate<f64>>,
    measured: &Measurement,
    file: &std::path::Path,
) -> serde_json::Value {
    let margin = |m: Option<Margins>| m.map(|m| (m.crossover_hz, m.phase_margin_deg));
    let (crossover, phase) = margin(measured.with_friction).unzip();
    let (crossover_linear, phase_linear) = margin(measured.linear).unzip();
    serde_json::json!({
        "ultimate_gain_a_per_m": t.ultimate.gain,
        "ultimate_period_s": t.ultimate.period,
        "ultimate_gain_a_per_m_linear": linear.map(|u| u.gain),
        "ultimate_period_s_linear": linear.map(|u| u.period),
        "ultimate_gain_a_per_m_uncorrected": t.uncorrected.map(|u| u.gain),
        "ultimate_period_s_uncorrected": t.uncorrected.map(|u| u.period),
        "ultimate_gain_a_per_m_describing_function": t.describing_function.gain,
        "oscillation_period_s": t.oscillation_period,
        "oscillation_amplitude_m": t.oscillation_amplitude,
        "coulomb_friction_a": t.friction,
        "plant_gain_m_per_a_s2": t.plant_gain,
        "delay_s": t.delay,
        "gains": { "kp_a_per_m": t.gains.kp, "ki_a_per_m_s": t.gains.ki, "kd_a_s_per_m": t.gains.kd },
        "crossover_hz": crossover_linear,
        "crossover_requested_hz": args.crossover_hz,
        "phase_margin_deg": phase_linear,
        "phase_margin_requested_deg": args.phase_margin_deg,
        "crossover_hz_with_friction": crossover,
        "phase_margin_deg_with_friction": phase,
        "measure_amplitude_a": args.measure_amplitude,
        "files": [file],
    })
}
