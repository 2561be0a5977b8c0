//! Whether one set of what the paper leaves open reproduces all four of its circle numbers (PID
//! max 0.223 mm and rms 0.0646 mm, reversed integral 0.078 mm and 0.0255 mm; Section 6, Figs. 7
//! and 8): per friction model, a coarse grid in parallel and a Nelder-Mead refinement
//! (`stiction::paper::fit`), the best set and its residuals. `--evaluate` runs one given set only.
//!
//! `cargo run --release --example paper_fit -- --help` lists the options.

use stiction_app::cli as common;

use std::io::{self, Write};

use clap::Parser;
use stiction::FrictionKind;
use stiction::paper::fit::{self, Evaluation, FitOptions, FitPoint, FitResult, Unknown};
use stiction::plants::DriveConfig;
use stiction_core::validate;

/// Fits the circle's unknowns (bandwidth, friction, velocity filter, sensor) to the paper's four
/// numbers, per friction model.
#[derive(Debug, Parser)]
#[command(version, allow_negative_numbers = true)]
struct Args {
    /// Friction models to fit, comma-separated (default: all).
    #[arg(long, value_parser = common::FrictionParser, value_delimiter = ',')]
    friction: Vec<FrictionKind>,
    /// Levels per grid unknown (bandwidth, F_c, F_s/F_c, v_s), 1 to 6: 4 gives 256 points.
    #[arg(long, default_value_t = 4)]
    grid: usize,
    /// Grid points refined, the best first, each by its own Nelder-Mead, 1 to 8.
    #[arg(long, default_value_t = 4)]
    starts: usize,
    /// Nelder-Mead iterations of each refinement, 0 to 1000.
    #[arg(long, default_value_t = 200)]
    iterations: u64,
    /// Drive trains, comma-separated, each fixed during its fit: paper (ideal), real, or the real
    /// drive's elements joined by `+` (coil, transmission, cogging; e.g. coil+cogging). Given,
    /// the tables get a drive column.
    #[arg(long, value_parser = drive, value_delimiter = ',')]
    drive: Vec<Drive>,
    /// Worker threads of the grid, 1 to 64.
    #[arg(long, default_value_t = 2)]
    threads: usize,
    /// Run only the set of the options below (the rest at the paper scenario's values) on each
    /// model, instead of fitting.
    #[arg(long)]
    evaluate: bool,
    #[command(flatten)]
    point: PointArgs,
    /// Print the results as one JSON object instead of the table.
    #[arg(long)]
    json: bool,
}

/// One set, in the table's units (with `--evaluate` only).
#[derive(Debug, clap::Args)]
struct PointArgs {
    /// Pole-placement bandwidth, Hz.
    #[arg(long)]
    bandwidth_hz: Option<f64>,
    /// Coulomb level F_c, N.
    #[arg(long)]
    coulomb: Option<f64>,
    /// Stiction ratio F_s / F_c, at least 1.
    #[arg(long)]
    stiction_ratio: Option<f64>,
    /// Stribeck velocity v_s, mm/s.
    #[arg(long)]
    stribeck_velocity_mm_s: Option<f64>,
    /// Viscous coefficient F_v, N s/m.
    #[arg(long)]
    viscous: Option<f64>,
    /// Velocity filter time constant, ms.
    #[arg(long)]
    velocity_filter_ms: Option<f64>,
    /// Sensor resolution, um.
    #[arg(long)]
    resolution_um: Option<f64>,
}

/// The set's options: name, unknown, the table's unit over SI, and the rule of its value.
type Rule = fn(&'static str, f64) -> Result<f64, stiction_core::ConfigError>;
const OPTIONS: [(&str, Unknown, f64, Rule); 7] = [
    ("--bandwidth-hz", Unknown::BandwidthHz, 1.0, validate::positive),
    ("--coulomb", Unknown::Coulomb, 1.0, validate::positive),
    ("--stiction-ratio", Unknown::StictionRatio, 1.0, at_least_one),
    ("--stribeck-velocity-mm-s", Unknown::StribeckVelocity, 1e3, validate::positive),
    ("--viscous", Unknown::Viscous, 1.0, validate::non_negative),
    ("--velocity-filter-ms", Unknown::VelocityFilter, 1e3, validate::positive),
    ("--resolution-um", Unknown::Resolution, 1e6, validate::non_negative),
];

/// A drive train of `--drive`, by the name the tables print.
#[derive(Debug, Clone)]
struct Drive {
    name: String,
    config: DriveConfig<f64>,
}

/// The real drive's elements by name, in the order a name lists them.
const ELEMENTS: [&str; 3] = ["coil", "transmission", "cogging"];

/// `--drive`'s value: paper, real, or a `+`-list of [`ELEMENTS`] (each at most once), named as
/// the tables print it (the elements in [`ELEMENTS`]' order; all three are `real`).
fn drive(text: &str) -> Result<Drive, String> {
    let real = DriveConfig::real();
    let parts: Vec<&str> = match text {
        "paper" => Vec::new(),
        "real" => ELEMENTS.to_vec(),
        _ => text.split('+').collect(),
    };
    let mut has = [false; 3];
    for part in parts {
        let i = ELEMENTS.iter().position(|e| *e == part).ok_or_else(|| {
            format!("expected paper, real or a +-list of coil, transmission, cogging, got `{text}`")
        })?;
        if has[i] {
            return Err(format!("`{part}` twice in `{text}`"));
        }
        has[i] = true;
    }
    let config = DriveConfig {
        coil: real.coil.filter(|_| has[0]),
        transmission: real.transmission.filter(|_| has[1]),
        cogging: real.cogging.filter(|_| has[2]),
    };
    let listed: Vec<&str> = ELEMENTS.iter().zip(has).filter(|(_, h)| *h).map(|(e, _)| *e).collect();
    let name = match listed.len() {
        0 => "paper".into(),
        3 => "real".into(),
        _ => listed.join("+"),
    };
    Ok(Drive { name, config })
}

fn at_least_one(parameter: &'static str, value: f64) -> Result<f64, stiction_core::ConfigError> {
    let value = validate::finite(parameter, value)?;
    validate::at_least(parameter, value, "one", 1.0)
}

impl PointArgs {
    fn values(&self) -> [Option<f64>; 7] {
        [
            self.bandwidth_hz,
            self.coulomb,
            self.stiction_ratio,
            self.stribeck_velocity_mm_s,
            self.viscous,
            self.velocity_filter_ms,
            self.resolution_um,
        ]
    }

    /// The set: the paper scenario's values where no option is given. Each value is converted as
    /// the fit's rounding converts it ([`fit::from_display`]), so a printed set gives its bits.
    fn point(&self) -> Result<FitPoint, common::OptionError> {
        let mut point = FitPoint::paper();
        for ((option, unknown, scale, rule), value) in OPTIONS.into_iter().zip(self.values()) {
            if let Some(value) = value {
                let value = common::checked(option, value, rule)?;
                point = unknown.set(point, fit::from_display(&value.to_string(), scale));
            }
        }
        Ok(point)
    }

    /// The first option given, for the error without `--evaluate`.
    fn first_given(&self) -> Option<&'static str> {
        OPTIONS.iter().zip(self.values()).find(|(_, v)| v.is_some()).map(|(o, _)| o.0)
    }
}

fn main() -> std::process::ExitCode {
    common::main_with(run)
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args = common::parse::<Args>()?.args;
    let options = check(&args)?;
    let mut models =
        if args.friction.is_empty() { FrictionKind::ALL.to_vec() } else { args.friction.clone() };
    let mut seen = Vec::new();
    models.retain(|m| {
        if seen.contains(m) {
            false
        } else {
            seen.push(*m);
            true
        }
    });
    let drives = if args.drive.is_empty() { vec![drive("paper")?] } else { args.drive.clone() };
    // Each drive with each model, the drive's rows together.
    let runs: Vec<(&Drive, FrictionKind)> =
        drives.iter().flat_map(|d| models.iter().map(move |m| (d, *m))).collect();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(args.threads).build()?;
    let results: Vec<FitResult> = if args.evaluate {
        let point = args.point.point()?;
        let evaluate = |(drive, kind): &(&Drive, FrictionKind)| {
            fit::evaluate_on(*kind, point, drive.config).map(|best| FitResult {
                best,
                evaluations: 1,
                highest_crest_factors: best.crest_factors(),
            })
        };
        pool.install(|| runs.iter().map(evaluate).collect::<Result<_, _>>()).map_err(explain)?
    } else {
        pool.install(|| {
            runs.iter()
                .map(|(drive, kind)| fit::fit(*kind, FitOptions { drive: drive.config, ..options }))
                .collect::<Result<_, _>>()
        })?
    };
    let names: Vec<&str> = runs.iter().map(|(d, _)| d.name.as_str()).collect();
    let labels = Labels { drives: (!args.drive.is_empty()).then_some(names.as_slice()) };
    let mut out = common::stdout();
    if args.json {
        common::write_json(&mut out, &json(&args, &names, &results))?;
    } else {
        print_table(&mut out, &args, &labels, &results)?;
    }
    Ok(())
}

/// The library's parameters as this example's options name them.
const OPTION_OF_PARAMETER: [(&str, &str); 7] = [
    ("bandwidth", "--bandwidth-hz"),
    ("coulomb", "--coulomb"),
    ("stiction", "--stiction-ratio"),
    ("stribeck_velocity", "--stribeck-velocity-mm-s"),
    ("viscous", "--viscous"),
    ("time_constant", "--velocity-filter-ms"),
    ("resolution", "--resolution-um"),
];

/// A rejected set of `--evaluate`, naming the option behind the library's parameter (the
/// values passed [`PointArgs::point`]'s checks; what is left is out of scale, such as a
/// resolution beyond the circle).
fn explain(e: stiction::paper::Error) -> common::OptionError {
    let parameter = match &e {
        stiction::paper::Error::Config(c) => Some(c.parameter),
        _ => None,
    };
    let option = OPTION_OF_PARAMETER
        .iter()
        .find(|(p, _)| Some(*p) == parameter)
        .map_or("--evaluate", |(_, option)| option);
    common::OptionError { option, message: e.to_string() }
}

/// The search's options, checked.
fn check(args: &Args) -> Result<FitOptions, common::OptionError> {
    in_range("--grid", args.grid as u64, 1, 6)?;
    in_range("--starts", args.starts as u64, 1, 8)?;
    in_range("--iterations", args.iterations, 0, 1000)?;
    in_range("--threads", args.threads as u64, 1, 64)?;
    if !args.evaluate {
        if let Some(option) = args.point.first_given() {
            return Err(common::OptionError {
                option,
                message: "sets a value only with --evaluate (the fit searches it)".into(),
            });
        }
    }
    Ok(FitOptions {
        levels: args.grid,
        starts: args.starts,
        iterations: args.iterations,
        drive: DriveConfig::paper(),
    })
}

/// A count within `low..=high`: the bounds keep a fit to minutes on two cores.
fn in_range(
    option: &'static str,
    value: u64,
    low: u64,
    high: u64,
) -> Result<(), common::OptionError> {
    if (low..=high).contains(&value) {
        return Ok(());
    }
    let message = format!("must be from {low} to {high}, got {value}");
    Err(common::OptionError { option, message })
}

/// A value in the table's unit, or `-` for an unknown the model does not have.
fn cell(e: &Evaluation, unknown: Unknown, scale: f64, digits: usize) -> String {
    if Unknown::of(e.friction).contains(&unknown) {
        format!("{:.digits$}", unknown.get(&e.point) * scale)
    } else {
        "-".into()
    }
}

/// The drive column of the tables, with `--drive` only (so that without it they are as before).
struct Labels<'a> {
    /// Each result's drive.
    drives: Option<&'a [&'a str]>,
}

impl Labels<'_> {
    /// The drive cell of result `i`, or of the header for `None`; empty without the column.
    fn cell(&self, i: Option<usize>) -> String {
        self.drives.map_or_else(String::new, |d| format!("{:<20} ", i.map_or("drive", |i| d[i])))
    }
}

fn print_table(
    out: &mut impl Write,
    args: &Args,
    labels: &Labels,
    results: &[FitResult],
) -> io::Result<()> {
    let [a, b, c, d] = fit::PAPER_NUMBERS.map(|x| x * 1e3);
    writeln!(
        out,
        "the paper: PID max {a} mm, rms {b} mm; reversed integral max {c} mm, rms {d} mm"
    )?;
    if args.evaluate {
        writeln!(out, "one set, as given\n")?;
    } else {
        writeln!(
            out,
            "fit: grid of {} levels per grid unknown, then up to {} Nelder-Mead iterations from \
             each of its {} best points\n",
            args.grid, args.iterations, args.starts
        )?;
    }
    writeln!(
        out,
        "{}{:<9} {:>8} {:>6} {:>8} {:>9} {:>9} {:>7} {:>7}",
        labels.cell(None),
        "model",
        "f_bw Hz",
        "F_c N",
        "F_s/F_c",
        "v_s mm/s",
        "F_v Ns/m",
        "T_v ms",
        "res um"
    )?;
    for (i, r) in results.iter().enumerate() {
        let e = &r.best;
        let cells = OPTIONS.map(|(_, unknown, scale, _)| {
            let digits = match unknown {
                Unknown::Coulomb | Unknown::Viscous => 3,
                _ => 2,
            };
            cell(e, unknown, scale, digits)
        });
        let [bw, fc, ratio, vs, fv, tv, res] = cells;
        writeln!(
            out,
            "{}{:<9} {bw:>8} {fc:>6} {ratio:>8} {vs:>9} {fv:>9} {tv:>7} {res:>7}",
            labels.cell(Some(i)),
            e.friction.key()
        )?;
    }
    writeln!(
        out,
        "\n{}{:<9} {:>17} {:>17} {:>17} {:>17} {:>7}",
        labels.cell(None),
        "model",
        "PID max mm",
        "PID rms mm",
        "rev. max mm",
        "rev. rms mm",
        "worst"
    )?;
    for (i, r) in results.iter().enumerate() {
        let e = &r.best;
        let cells = core::array::from_fn::<_, 4, _>(|i| {
            format!("{:.4} ({:+.1}%)", e.numbers[i] * 1e3, e.residuals[i] * 100.0)
        });
        let [pm, pr, rm, rr] = cells;
        let followed = if e.followed { "" } else { " (did not follow the circle)" };
        writeln!(
            out,
            "{}{:<9} {pm:>17} {pr:>17} {rm:>17} {rr:>17} {:>6.1}%{followed}",
            labels.cell(Some(i)),
            e.friction.key(),
            e.worst() * 100.0
        )?;
    }
    print_crest(out, args, labels, results)?;
    let runs: usize = results.iter().map(|r| r.evaluations).sum();
    writeln!(out, "\n{runs} circle comparisons run")
}

/// The crest factors (max over rms) of the best sets and the highest of the fit's runs, with
/// the floor each puts under the worst residual (`fit::crest_floor`).
fn print_crest(
    out: &mut impl Write,
    args: &Args,
    labels: &Labels,
    results: &[FitResult],
) -> io::Result<()> {
    let [pid, rev] = fit::paper_crest_factors();
    writeln!(
        out,
        "\ncrest factors, max over rms (the paper: PID {pid:.2}, reversed {rev:.2}), and the floor \
         they put under the worst residual"
    )?;
    let highest = if args.evaluate { "" } else { "   highest of the fit's runs" };
    let drive = labels.cell(None);
    writeln!(out, "{drive}{:<9} {:>5} {:>5} {:>6}{highest}", "model", "PID", "rev.", "floor")?;
    for (i, r) in results.iter().enumerate() {
        let crest = r.best.crest_factors();
        let floor = fit::crest_floor(crest) * 100.0;
        write!(
            out,
            "{}{:<9} {:>5.2} {:>5.2} {floor:>5.1}%",
            labels.cell(Some(i)),
            r.best.friction.key(),
            crest[0],
            crest[1]
        )?;
        if !args.evaluate {
            let [p, v] = r.highest_crest_factors;
            let floor = fit::highest_crest_floor(r.highest_crest_factors) * 100.0;
            write!(out, "   {p:>5.2} {v:>5.2} {floor:>5.1}%")?;
        }
        writeln!(out)?;
    }
    Ok(())
}

fn json(args: &Args, drives: &[&str], results: &[FitResult]) -> serde_json::Value {
    let models: Vec<_> = results
        .iter()
        .zip(drives)
        .map(|(r, drive)| {
            let e = &r.best;
            serde_json::json!({
                "friction": e.friction.key(),
                "drive": drive,
                "unknowns": Unknown::of(e.friction),
                "point": e.point,
                "numbers_m": e.numbers,
                "residuals": e.residuals,
                "worst_residual": e.worst(),
                "within_10_percent": e.followed && e.worst() <= 0.1,
                "followed": e.followed,
                "evaluations": r.evaluations,
                "crest_factors": e.crest_factors(),
                "crest_floor": fit::crest_floor(e.crest_factors()),
                "highest_crest_factors": r.highest_crest_factors,
                "highest_crest_floor": fit::highest_crest_floor(r.highest_crest_factors),
            })
        })
        .collect();
    serde_json::json!({
        "paper_numbers_m": fit::PAPER_NUMBERS,
        "number_names": fit::NUMBER_NAMES,
        "evaluate": args.evaluate,
        "grid_levels": args.grid,
        "starts": args.starts,
        "iterations": args.iterations,
        "paper_crest_factors": fit::paper_crest_factors(),
        "models": models,
    })
}
