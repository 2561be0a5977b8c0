//! Measures the frequency response of one simulated axis under its PID, as on a machine: a
//! sinestream (or a chirp, faster) injected at the plant's input, the response at each
//! frequency by correlation, with its coherence. Writes a Bode plot and the points as CSV; with
//! several `--amplitude`s, one response each and how much they differ (friction makes the
//! response depend on the amplitude).
//!
//! The axis and its PID are those of `axis` (from `--config`, a tuned `axis.toml` included).
//!
//! `cargo run --release --example frequency_response -- --help` lists the options.

use stiction_app::cli as common;

use std::io::{self, Write};
use std::path::{Path, PathBuf};

use clap::{Parser, ValueEnum};
use stiction::Setup;
use stiction::controllers::{Pid, PidConfig};
use stiction::design::PolePlacement;
use stiction::paper::MethodDesign;
use stiction::simulation::figures::{self, Panel, Series, colours};
use stiction::simulation::frequency_response::{
    Chirp, FrequencyResponse, LoopUnderTest, Measured, Sinestream, amplitude_spread, chirp,
    sinestream,
};
use stiction_core::validate;

/// The frequency response of one simulated axis under its PID.
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    /// What to measure: the open loop (controller times plant) or the plant alone.
    #[arg(long, value_enum, default_value = "open-loop")]
    measure: MeasureArg,
    /// Injection amplitudes, A (repeat the option, or separate with commas): one response each
    /// (below 1 A the paper's 0.4 N of friction holds the axis still at some frequencies).
    #[arg(long, value_delimiter = ',', default_values = ["1", "2"])]
    amplitude: Vec<f64>,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 1.0)]
    from_hz: f64,
    /// Highest frequency, Hz (at most a quarter of the sample rate).
    #[arg(long, default_value_t = 150.0)]
    to_hz: f64,
    /// Frequencies, spaced logarithmically (at least 2).
    #[arg(long, default_value_t = 30)]
    points: usize,
    /// Sweep a logarithmic chirp of this duration, s, instead of the sinestream.
    #[arg(long)]
    chirp: Option<f64>,
    /// Friction model of the axis.
    #[arg(long, value_parser = common::FrictionParser, default_value = "stribeck")]
    friction: stiction::plants::FrictionKind,
    /// Coulomb friction level F_c, N.
    #[arg(long, default_value_t = 0.4)]
    coulomb: f64,
    #[command(flatten)]
    sensor: common::SensorArgs,
    /// Folder for the Bode plot and the CSV.
    #[arg(long, default_value = "out/frequency_response")]
    out: PathBuf,
    /// Print the summary as one JSON object instead of the table.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    config: common::ConfigArgs,
    #[command(flatten)]
    drive: common::DriveArgs,
}

/// The responses, as options.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum MeasureArg {
    /// The open loop `L = C P`: its crossover and phase margin.
    OpenLoop,
    /// The plant `P`, m/A.
    Plant,
}

/// The stream's parameters and the options they come from.
const STREAM_OPTIONS: [(&str, &str, bool); 6] = [
    ("frequencies_hz", "--to-hz", true),
    ("amplitudes", "--amplitude", true),
    ("amplitude", "--amplitude", true),
    ("start_hz", "--from-hz", true),
    ("end_hz", "--to-hz", true),
    ("duration_s", "--chirp", true),
];

/// The CSV's header, units in the names.
const CSV_HEADER: [&str; 8] = [
    "amplitude_a",
    "frequency_hz",
    "magnitude_db",
    "phase_deg",
    "real",
    "imaginary",
    "coherence",
    "distortion",
];

/// A difference between amplitudes beyond the estimate's own accuracy (0.5 dB, 3 degrees on the
/// linear axis) is the friction's.
const SPREAD_DB: f64 = 0.5;
const SPREAD_DEG: f64 = 3.0;

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let common::Parsed { args, given } = common::parse::<Args>()?;
    let file = args.config.setup()?;
    let changes = common::Changes::new(&given, &args.config, &file).naming(&STREAM_OPTIONS);
    let explain = |e: stiction::Error| changes.explain(e);
    let mut setup = file;
    args.config.apply_axis(&given, (args.friction, args.coulomb), &args.sensor, &mut setup)?;
    args.drive.apply(&mut setup)?;
    if args.config.print(&setup)? {
        return Ok(());
    }
    let frequencies = frequencies(&args)?;
    let limit = setup.actuator.current_limit;
    if let Some(&a) = args.amplitude.iter().find(|&&a| a >= limit) {
        // Beyond it the drive clips the injection, and the tool would measure the clipping.
        return Err(common::OptionError {
            option: "--amplitude",
            message: format!(
                "must be below the current limit of {limit} A, got {}",
                common::number(a)
            ),
        }
        .into());
    }
    let pid = pid(&setup).map_err(explain)?;
    setup.sensor.build().map_err(|e| explain(e.into()))?;
    common::check_out(&args.out)?;
    let measured = match args.measure {
        MeasureArg::OpenLoop => Measured::OpenLoop,
        MeasureArg::Plant => Measured::Plant,
    };
    let axis = setup.axis();
    let make = || {
        let pid = Pid::new(pid, axis.actuator.period)?;
        Ok(LoopUnderTest::new(pid, axis.build()?, &setup.sensing(), 0.0, measured)?)
    };
    let responses = match args.chirp {
        None => {
            let stream = Sinestream {
                amplitudes: args.amplitude.clone(),
                ..Sinestream::new(frequencies, 0.0)
            };
            sinestream::<_, stiction::Error>(&stream, make).map_err(explain)?
        }
        Some(duration_s) => args
            .amplitude
            .iter()
            .map(|&amplitude| {
                let sweep = Chirp {
                    start_hz: args.from_hz,
                    end_hz: args.to_hz,
                    duration_s,
                    amplitude,
                    settle_s: 1.0,
                    analysis_hz: frequencies.clone(),
                };
                chirp(&sweep, &mut make().map_err(explain)?).map_err(|e| explain(e.into()))
            })
            .collect::<Result<Vec<_>, _>>()?,
    };
    let moved = |r: &FrequencyResponse| r.points.iter().any(|p| p.magnitude_db().is_finite());
    if !responses.iter().any(moved) {
        // The amplitude when given (or nothing else changed), else the changes that could
        // explain it.
        let what = "no response at any frequency at these amplitudes: the axis sticks on its \
                    friction, or the sensor does not see it move (raise the amplitude)";
        let blamed = changes.blame(what);
        if common::gave(&given, "--amplitude") || blamed.0 == what {
            let message = what.to_owned();
            return Err(common::OptionError { option: "--amplitude", message }.into());
        }
        return Err(blamed.into());
    }
    let csv = args.out.join("frequency_response.csv");
    write_csv(&csv, &responses)?;
    let mut written = bode(&args.out, &responses)?.to_vec();
    written.push(csv);
    let mut out = common::stdout();
    if args.json {
        common::write_json(&mut out, &summary(&args, &responses, &written))?;
    } else {
        print_table(&mut out, &args, &setup, &responses)?;
        common::write_paths(&mut out, &written)?;
    }
    Ok(())
}

/// The frequencies, logarithmically spaced.
fn frequencies(args: &Args) -> Result<Vec<f64>, common::OptionError> {
    let from = common::checked("--from-hz", args.from_hz, validate::positive)?;
    let to = common::checked("--to-hz", args.to_hz, validate::positive)?;
    if to <= from {
        return Err(common::OptionError {
            option: "--to-hz",
            message: format!("must be above --from-hz ({})", common::number(from)),
        });
    }
    if !(2..=1000).contains(&args.points) {
        return Err(common::OptionError {
            option: "--points",
            message: format!("must be from 2 to 1000, got {}", args.points),
        });
    }
    if let Some(duration) = args.chirp {
        common::checked("--chirp", duration, validate::positive)?;
    }
    let ratio = (to / from).powf(1.0 / (args.points - 1) as f64);
    Ok((0..args.points).map(|i| from * ratio.powi(i as i32)).collect())
}

/// The PID as `axis` builds it from the setup (the pole placement, or the file's gains).
fn pid(setup: &Setup) -> Result<PidConfig<f64>, stiction::Error> {
    let design = PolePlacement::of(&setup.actuator, setup.bandwidth())?;
    let mut methods = MethodDesign::paper(&design, setup.actuator.current_limit, &setup.friction);
    methods.pid.gains = setup.controller.gains.unwrap_or(methods.pid.gains);
    Ok(methods.pid)
}

fn write_csv(
    path: &Path,
    responses: &[FrequencyResponse],
) -> Result<(), Box<dyn std::error::Error>> {
    let fail = |e: &dyn std::fmt::Display| common::OptionError {
        option: "--out",
        message: format!("{}: {e}", path.display()),
    };
    let mut csv = csv::Writer::from_path(path).map_err(|e| fail(&e))?;
    csv.write_record(CSV_HEADER).map_err(|e| fail(&e))?;
    for r in responses {
        for (p, phase) in r.points.iter().zip(r.unwrapped_phase_deg()) {
            let row = [
                r.amplitude,
                p.frequency_hz,
                p.magnitude_db(),
                phase,
                p.response.re,
                p.response.im,
                p.coherence,
                p.distortion.unwrap_or(f64::NAN),
            ];
            csv.write_record(row.iter().map(f64::to_string)).map_err(|e| fail(&e))?;
        }
    }
    csv.flush().map_err(|e| fail(&e))?;
    Ok(())
}

/// Gain and phase against log frequency, one line per amplitude.
fn bode(out: &Path, responses: &[FrequencyResponse]) -> Result<[PathBuf; 2], figures::PlotError> {
    let palette = [colours::PID, colours::REVERSED, colours::OTHER, colours::COMMAND];
    let series = |value: &dyn Fn(&FrequencyResponse) -> Vec<f64>| -> Vec<Series> {
        responses
            .iter()
            .zip(palette.iter().cycle())
            .map(|(r, &colour)| {
                let points = r
                    .points
                    .iter()
                    .zip(value(r))
                    // A stuck axis's points (no response, no phase) are left out.
                    .filter(|(p, y)| p.magnitude_db().is_finite() && y.is_finite())
                    .map(|(p, y)| (p.frequency_hz.log10(), y))
                    .collect();
                Series::line(format!("{} A", r.amplitude), points, colour)
            })
            .collect()
    };
    let gain = |r: &FrequencyResponse| r.points.iter().map(|p| p.magnitude_db()).collect();
    let phase = |r: &FrequencyResponse| r.unwrapped_phase_deg();
    let x_label = "frequency (log10 Hz)".to_owned();
    let panels = [
        Panel {
            title: "Gain".into(),
            x_label: x_label.clone(),
            y_label: "gain (dB)".into(),
            series: series(&gain),
        },
        Panel {
            title: "Phase".into(),
            x_label,
            y_label: "phase (deg)".into(),
            series: series(&phase),
        },
    ];
    figures::write(&out.join("bode"), &panels)
}

/// What the amplitudes' differences say: `None` for one amplitude.
fn spread_note(responses: &[FrequencyResponse]) -> Option<String> {
    if responses.len() < 2 {
        return None;
    }
    let (db, deg) = amplitude_spread(responses);
    let stuck: Vec<String> = responses
        .iter()
        .filter(|r| r.points.iter().any(|p| !p.magnitude_db().is_finite()))
        .map(|r| format!("{} A", r.amplitude))
        .collect();
    if !stuck.is_empty() {
        return Some(format!(
            "the response depends on the amplitude (friction): the axis sticks at {}",
            stuck.join(", ")
        ));
    }
    Some(if db > SPREAD_DB || deg > SPREAD_DEG {
        format!(
            "the response depends on the amplitude (friction): up to {db:.1} dB and {deg:.1} degrees between amplitudes"
        )
    } else {
        format!(
            "the response does not depend on the amplitude (within {db:.2} dB, {deg:.2} degrees): linear here"
        )
    })
}

fn print_table(
    out: &mut impl Write,
    args: &Args,
    setup: &Setup,
    responses: &[FrequencyResponse],
) -> io::Result<()> {
    let axis = setup.axis();
    let what = match args.measure {
        MeasureArg::OpenLoop => "open loop L = C P",
        MeasureArg::Plant => "plant P (m/A)",
    };
    let how = args.chirp.map_or("sinestream".to_owned(), |d| format!("chirp of {d} s"));
    writeln!(
        out,
        "{what} of one axis ({} friction F_c = {} N), {how}",
        axis.friction_name(),
        axis.coulomb()
    )?;
    for r in responses {
        writeln!(out, "\namplitude {} A:", r.amplitude)?;
        writeln!(
            out,
            "{:>12} {:>10} {:>11} {:>10} {:>11}",
            "Hz", "gain dB", "phase deg", "coherence", "distortion"
        )?;
        for (p, phase) in r.points.iter().zip(r.unwrapped_phase_deg()) {
            if !p.magnitude_db().is_finite() {
                writeln!(out, "{:>12.3} {:>10}", p.frequency_hz, "stuck: no response")?;
                continue;
            }
            let distortion = p.distortion.map_or("-".to_owned(), |d| format!("{d:.4}"));
            writeln!(
                out,
                "{:>12.3} {:>10.2} {:>11.1} {:>10.4} {distortion:>11}",
                p.frequency_hz,
                p.magnitude_db(),
                phase,
                p.coherence,
            )?;
        }
        if args.measure == MeasureArg::OpenLoop {
            match r.margins() {
                Some(m) => writeln!(
                    out,
                    "crossover {:.2} Hz, phase margin {:.1} degrees",
                    m.crossover_hz, m.phase_margin_deg
                )?,
                None => writeln!(out, "the gain does not cross 0 dB between these frequencies")?,
            }
        }
    }
    if let Some(note) = spread_note(responses) {
        writeln!(out, "\n{note}")?;
    } else if axis.coulomb() > 0.0 {
        writeln!(
            out,
            "\nwith friction the response depends on the amplitude: give several --amplitude to see by how much"
        )?;
    }
    Ok(())
}

/// `x` when finite: JSON has no infinity, and a stuck axis's gain is null there.
fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

fn summary(args: &Args, responses: &[FrequencyResponse], written: &[PathBuf]) -> serde_json::Value {
    let rows: Vec<_> = responses
        .iter()
        .map(|r| {
            let margins = r.margins().filter(|_| args.measure == MeasureArg::OpenLoop);
            serde_json::json!({
                "amplitude_a": r.amplitude,
                "frequency_hz": r.points.iter().map(|p| p.frequency_hz).collect::<Vec<_>>(),
                "magnitude_db": r.points.iter().map(|p| finite(p.magnitude_db())).collect::<Vec<_>>(),
                "phase_deg": r.unwrapped_phase_deg(),
                "coherence": r.points.iter().map(|p| p.coherence).collect::<Vec<_>>(),
                "distortion": r.points.iter().map(|p| p.distortion).collect::<Vec<_>>(),
                "crossover_hz": margins.map(|m| m.crossover_hz),
                "phase_margin_deg": margins.map(|m| m.phase_margin_deg),
            })
        })
        .collect();
    let (db, deg) = amplitude_spread(responses);
    serde_json::json!({
        "measured": if args.measure == MeasureArg::OpenLoop { "open-loop" } else { "plant" },
        "responses": rows,
        "amplitude_spread_db": finite(db),
        "amplitude_spread_deg": deg,
        "files": written,
    })
}
