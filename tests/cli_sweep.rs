//! Every example's every numeric option, and every key of the configuration file, at the edge
//! values -1, 0, 5e-324, 1e-300, 1e300, NaN and infinity: each run ends within
//! [`LIMIT`] either in a clean result (exit 0, nothing on stderr but warnings, and for the
//! examples that report travel a plate or axis that followed) or in one error line, after any
//! warnings, that names the option or key. Never a hang, a panic, or a motionless run printed
//! as a table.
//!
//! The option sweep covers circle (on both plants, `--dynamics decoupled` and `coupled`), axis,
//! compare, identify, integrator_estimate, integrator_outputs and sensitivity, and the developer
//! tools axis_counts and circle_profile (their positional arguments, named as clap names them). The key sweep runs every key on
//! circle and axis, the two cheapest examples that read the file (a few tens of milliseconds a
//! run in the dev profile), and a sample of keys on compare (its 56 cases take seconds). Cases
//! run on two threads; the slowest are identify's, which simulate a 20 s experiment each.

mod common;

use common::scratch;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

/// Longest a run may take before it counts as a hang (the slowest finish in about 15 s).
const LIMIT: Duration = Duration::from_secs(60);

/// The edge values, as the command line and the file spell them.
const VALUES: [&str; 7] = ["-1", "0", "5e-324", "1e-300", "1e300", "nan", "inf"];

/// Runs at a time: the machine's two cores. The two tests share them, one at a time.
const THREADS: usize = 2;

/// Serialises the tests, so that no more than [`THREADS`] runs share the cores.
static CORES: Mutex<()> = Mutex::new(());

/// One run: the example, its arguments, and what an error must name.
struct Case {
    example: &'static str,
    args: Vec<String>,
    named: String,
    /// Whether it prints JSON whose runs carry their `travel_m`.
    json: bool,
}

/// Whether `example` writes into `--out`.
fn writes(example: &str) -> bool {
    !matches!(example, "axis_counts" | "circle_profile")
}

/// What is wrong with `case`'s outcome, if anything.
fn judge(case: &Case, index: usize) -> Option<String> {
    let mut args: Vec<String> = case.args.clone();
    if writes(case.example) {
        let out = scratch(&format!("out-{index}"));
        args.extend(["--out".to_owned(), out.to_str().expect("utf-8").to_owned()]);
    }
    if case.json {
        args.push("--json".to_owned());
    }
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let outcome =
        std::panic::catch_unwind(|| common::run_limited(case.example, &args, false, LIMIT));
    let label = format!("{} {}", case.example, case.args.join(" "));
    let Ok(outcome) = outcome else { return Some(format!("{label}: no end within {LIMIT:?}")) };
    let lines: Vec<&str> = outcome.stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    if outcome.stderr.contains("panicked") {
        return Some(format!("{label}: panicked: {}", outcome.stderr));
    }
    if outcome.status.success() {
        if let Some(line) = lines.iter().find(|l| !l.starts_with("warning: ")) {
            return Some(format!("{label}: exit 0 with {line:?} on stderr"));
        }
        if case.json {
            return motionless(&outcome.stdout).map(|why| format!("{label}: exit 0, {why}"));
        }
        return None;
    }
    let Some((last, warnings)) = lines.split_last() else {
        return Some(format!("{label}: failed with nothing on stderr"));
    };
    if let Some(line) = warnings.iter().find(|l| !l.starts_with("warning: ")) {
        return Some(format!("{label}: more than one error line: {line:?}, then {last:?}"));
    }
    if !last.starts_with("error: ") || !last.contains(&case.named) {
        return Some(format!("{label}: {last:?} does not name {}", case.named));
    }
    None
}

/// Why a JSON summary's runs are not a result: one whose plant covered less than half its
/// commanded travel (`travel_m`), the examples' own judgement checked from outside.
fn motionless(stdout: &str) -> Option<String> {
    let Ok(json) = serde_json::from_str::<serde_json::Value>(stdout) else {
        return Some(format!("not JSON: {stdout:?}"));
    };
    let runs: Vec<&serde_json::Value> = match json.get("runs") {
        Some(serde_json::Value::Array(runs)) => runs.iter().collect(),
        _ => ["pid", "reversed_integral"].iter().filter_map(|k| json.get(*k)).collect(),
    };
    if runs.is_empty() {
        return Some("no runs in the summary".to_owned());
    }
    runs.into_iter().find_map(|run| {
        let travel = |key| run["travel_m"][key].as_f64().unwrap_or(f64::NAN);
        let (commanded, measured) = (travel("commanded"), travel("measured"));
        // `Travel::TRACKED_FRACTION`, a motionless plant covering none of it.
        (!(commanded > 0.0 && measured >= 0.5 * commanded))
            .then(|| format!("a motionless run: travel {measured} m of {commanded} m"))
    })
}

/// Runs `cases` on [`THREADS`] threads and fails listing every case that went wrong.
fn sweep(cases: &[Case]) {
    let _cores = CORES.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    common::examples_folder(); // built once, before the threads
    let next = AtomicUsize::new(0);
    let failures = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..THREADS {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(case) = cases.get(i) else { break };
                    if let Some(failure) = judge(case, i) {
                        failures.lock().expect("no panic while held").push(failure);
                    }
                }
            });
        }
    });
    let failures = failures.into_inner().expect("no panic while held");
    assert!(
        failures.is_empty(),
        "{} of {} runs went wrong:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

/// `--option=value` for each option of `options` and each edge value, after `before`.
fn option_cases(example: &'static str, before: &[&str], options: &[&str], json: bool) -> Vec<Case> {
    let mut cases = Vec::new();
    for option in options {
        for value in VALUES {
            let mut args: Vec<String> = before.iter().map(|a| (*a).to_owned()).collect();
            args.push(format!("{option}={value}"));
            cases.push(Case { example, args, named: (*option).to_owned(), json });
        }
    }
    cases
}

/// Each edge value as the `position`-th positional argument (named `name` by clap) after
/// `before`, the ones after it `after`.
fn positional_cases(
    example: &'static str,
    before: &[&str],
    name: &str,
    after: &[&str],
) -> Vec<Case> {
    VALUES
        .iter()
        .map(|value| {
            let args = before.iter().chain([value]).chain(after).map(|a| (*a).to_owned()).collect();
            Case { example, args, named: name.to_owned(), json: false }
        })
        .collect()
}

#[test]
fn every_numeric_option_at_every_edge_value() {
    let circle = ["--coulomb", "--period", "--resolution", "--noise", "--seed", "--bandwidth-hz"];
    let axis = [
        "--amplitude",
        "--path-period",
        "--duration",
        "--coulomb",
        "--resolution",
        "--noise",
        "--seed",
        "--bandwidth-hz",
        "--velocity-filter",
    ];
    // identify's `--force-constant` reads a log: the one its own experiment records.
    let folder = scratch("log");
    let recorded = common::run_limited(
        "identify",
        &["--simulate", "--out", folder.to_str().expect("utf-8")],
        false,
        LIMIT,
    );
    assert!(recorded.status.success(), "identify --simulate: {}", recorded.stderr);
    let log = folder.join("experiment_log.csv");
    let log = log.to_str().expect("utf-8");
    let mut cases = Vec::new();
    cases.extend(option_cases("circle", &[], &circle, true));
    // The coupled plant solves the joints' contact together: its own ways to hang.
    cases.extend(option_cases("circle", &["--dynamics", "coupled"], &circle, true));
    cases.extend(option_cases("axis", &[], &axis, true));
    cases.extend(option_cases("compare", &[], &["--revolutions", "--seed"], false));
    cases.extend(option_cases("identify", &["--data", log], &["--force-constant"], false));
    let simulate = ["--resolution", "--noise", "--seed"];
    cases.extend(option_cases("identify", &["--simulate"], &simulate, false));
    let sensor = ["--resolution", "--noise", "--seed"];
    cases.extend(option_cases("integrator_estimate", &[], &sensor, false));
    cases.extend(option_cases("integrator_outputs", &[], &["--coulomb", "--joint"], false));
    cases.extend(option_cases("sensitivity", &[], &circle, false));
    for example in [
        "circle",
        "axis",
        "compare",
        "identify",
        "integrator_estimate",
        "integrator_outputs",
        "sensitivity",
    ] {
        let swept: Vec<&str> =
            cases.iter().filter(|c| c.example == example).map(|c| c.named.as_str()).collect();
        for option in valued_options(example) {
            assert!(swept.contains(&option.as_str()), "{example} {option} is not swept");
        }
    }
    cases.extend(positional_cases("axis_counts", &["floor"], "[ROUNDS]", &["0.01"]));
    cases.extend(positional_cases("axis_counts", &["floor", "1"], "[DURATION]", &[]));
    cases.extend(positional_cases("circle_profile", &["plate"], "[COUNT]", &[]));
    sweep(&cases);
}

/// The options of `example` that take a value, as its `--help` lists them (`--name <VALUE>`),
/// less those whose values are names or paths: the options the sweep must cover.
fn valued_options(example: &str) -> Vec<String> {
    // `--drive` and `--experiment` are names: their bad values are `tests/cli.rs`'s.
    const NOT_NUMBERS: [&str; 11] = [
        "--out",
        "--csv",
        "--config",
        "--data",
        "--friction",
        "--method",
        "--path",
        "--dynamics",
        "--drive",
        "--experiment",
        "--help",
    ];
    let help = common::run_limited(example, &["--help"], false, LIMIT).stdout;
    help.lines()
        .filter_map(|line| {
            let (option, rest) = line.trim_start().split_once(' ')?;
            (option.starts_with("--") && rest.starts_with('<')).then(|| option.to_owned())
        })
        .filter(|option| !NOT_NUMBERS.contains(&option.as_str()))
        .collect()
}

#[test]
fn every_configuration_key_at_every_edge_value() {
    let folder = scratch("keys");
    let defaults = stiction::Setup::paper().to_commented_toml();
    let keys = numeric_keys(&defaults);
    assert!(keys.len() >= 20, "only {} keys in {defaults}", keys.len());
    // The keys compare is swept on: the axis, the design and the circle it runs.
    let compare = [
        "actuator.mass_kg",
        "actuator.current_limit_a",
        "actuator.load_n",
        "velocity_estimate.time_constant_s",
        "controller.bandwidth_hz",
        "circle.measured_revolutions",
    ];
    let mut cases = Vec::new();
    for (line, key) in &keys {
        for value in VALUES {
            let file = folder.join(format!("{key}={value}.toml"));
            std::fs::write(&file, with_value(&defaults, *line, value)).expect("scratch file");
            let file = file.to_str().expect("utf-8").to_owned();
            let examples: &[&'static str] = if compare.contains(&key.as_str()) {
                &["circle", "axis", "compare"]
            } else {
                &["circle", "axis"]
            };
            for &example in examples {
                let args = vec!["--config".to_owned(), file.clone()];
                let json = example != "compare";
                cases.push(Case { example, args, named: key.clone(), json });
            }
        }
    }
    sweep(&cases);
}

/// The keys with a number of `text` (a file as `--print-config` writes it), `section.key`, each
/// with its line's index.
fn numeric_keys(text: &str) -> Vec<(usize, String)> {
    let mut section = "";
    let mut keys = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            section = name;
        } else if let Some((key, rest)) = line.split_once(" = ") {
            let value = rest.split_whitespace().next().unwrap_or_default();
            if value.parse::<f64>().is_ok() {
                keys.push((i, format!("{section}.{key}")));
            }
        }
    }
    keys
}

/// `text` with the value on line `line` replaced by `value` (as TOML spells it: a float).
fn with_value(text: &str, line: usize, value: &str) -> String {
    let value = match value {
        "-1" => "-1.0",
        "0" => "0.0",
        other => other,
    };
    let lines: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(i, l)| match l.split_once(" = ") {
            Some((key, _)) if i == line => format!("{key} = {value}"),
            _ => l.to_owned(),
        })
        .collect();
    lines.join("\n") + "\n"
}
