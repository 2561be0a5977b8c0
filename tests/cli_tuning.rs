//! The tuning examples from the command line, `autotune` and `frequency_response`: every
//! numeric option at the edge values ends in a clean result or in one error line naming the
//! option, within a time limit; a default run prints what it promises (the autotuner's JSON keys,
//! its goals met on the paper's coil) and writes a tuned `axis.toml` that `axis` and `circle`
//! take.

mod common;

use std::path::PathBuf;
use std::time::Duration;

/// Longest a run may take (a default autotune run takes about a second in the dev profile).
const LIMIT: Duration = Duration::from_secs(60);

/// The edge values, as the command line spells them.
const VALUES: [&str; 7] = ["-1", "0", "5e-324", "1e-300", "1e300", "nan", "inf"];

/// A scratch folder unique to this test process and `name`.
fn scratch(name: &str) -> PathBuf {
    let folder =
        std::env::temp_dir().join(format!("stiction-tuning-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&folder).expect("scratch folder");
    folder
}

/// What is wrong with `example args` (with an `--out` of its own), if anything: a panic, a
/// hang, a success with an error on stderr, or a failure that is not one line naming `option`.
fn judge(example: &str, args: &[&str], option: &str, index: usize) -> Option<String> {
    let out = scratch(&format!("{example}-{index}"));
    let mut all: Vec<&str> = args.to_vec();
    all.extend(["--out", out.to_str().expect("utf-8")]);
    let label = format!("{example} {}", args.join(" "));
    let outcome = std::panic::catch_unwind(|| common::run_limited(example, &all, false, LIMIT));
    let Ok(outcome) = outcome else { return Some(format!("{label}: no end within {LIMIT:?}")) };
    if outcome.stderr.contains("panicked") {
        return Some(format!("{label}: panicked: {}", outcome.stderr));
    }
    let lines: Vec<&str> = outcome.stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    if outcome.status.success() {
        return lines.first().map(|line| format!("{label}: exit 0 with {line:?} on stderr"));
    }
    match lines[..] {
        [line] if line.starts_with("error: ") && line.contains(option) => None,
        _ => Some(format!("{label}: {lines:?} is not one error line naming {option}")),
    }
}

/// Runs every option at every edge value and fails listing what went wrong.
fn sweep(example: &str, options: &[&str]) {
    let mut failures = Vec::new();
    let mut index = 0;
    for option in options {
        for value in VALUES {
            let arg = format!("{option}={value}");
            index += 1;
            failures.extend(judge(example, &[&arg], option, index));
        }
    }
    assert!(failures.is_empty(), "{} runs went wrong:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn autotune_names_every_bad_option() {
    sweep(
        "autotune",
        &[
            "--relay-amplitude",
            "--hysteresis",
            "--bias",
            "--crossover-hz",
            "--phase-margin-deg",
            "--timeout",
            "--measure-amplitude",
            "--coulomb",
            "--resolution",
            "--noise",
        ],
    );
    // Failures of the experiment name the option to change: a relay too weak for the 0.4 N of
    // friction, a timeout shorter than the experiment, a hysteresis wider than the oscillation.
    for (args, option) in [
        (&["--relay-amplitude", "0.3"][..], "--relay-amplitude"),
        (&["--timeout", "0.1"][..], "--timeout"),
        (&["--hysteresis", "0.005"][..], "--hysteresis"),
        (&["--relay-amplitude", "2", "--bias", "1.5"][..], "--relay-amplitude"),
        (&["--crossover-hz", "100"][..], "--crossover-hz"),
        (&["--config", "missing.toml"][..], "--config"),
        (&["--no-such-option"][..], "--no-such-option"),
    ] {
        assert_eq!(judge("autotune", args, option, 0), None);
    }
}

#[test]
fn frequency_response_names_every_bad_option() {
    // Few points, so that the sweep's runs stay short.
    let options = ["--amplitude", "--from-hz", "--to-hz", "--chirp", "--coulomb", "--resolution"];
    let mut failures = Vec::new();
    for (i, option) in options.iter().enumerate() {
        for (j, value) in VALUES.iter().enumerate() {
            let arg = format!("{option}={value}");
            let args = ["--points", "3", "--from-hz", "5", &arg];
            failures.extend(judge("frequency_response", &args, option, 100 * i + j));
        }
    }
    assert!(failures.is_empty(), "{} runs went wrong:\n{}", failures.len(), failures.join("\n"));
    for (args, option) in [
        (&["--points", "1"][..], "--points"),
        (&["--from-hz", "10", "--to-hz", "5"][..], "--to-hz"),
        // Above a quarter of the 1 kHz sample rate.
        (&["--to-hz", "300", "--points", "2"][..], "--to-hz"),
        // The paper's 0.4 N holds the axis still at every frequency at 0.05 A.
        (&["--amplitude", "0.05", "--points", "2"][..], "--amplitude"),
        (&["--measure", "closed"][..], "--measure"),
    ] {
        assert_eq!(judge("frequency_response", args, option, 0), None);
    }
}

#[test]
fn autotune_meets_its_goals_and_writes_an_axis_the_other_examples_take() {
    let folder = scratch("autotune-good");
    let out = folder.to_str().expect("utf-8");
    let outcome = common::run_limited("autotune", &["--json", "--out", out], false, LIMIT);
    assert!(outcome.status.success(), "stderr {:?}", outcome.stderr);
    let json: serde_json::Value = serde_json::from_str(&outcome.stdout).expect("JSON");
    let number = |key: &str| json[key].as_f64().unwrap_or_else(|| panic!("{key}: {json}"));
    // The paper's coil with its 0.4 N Stribeck friction and the 1.5 A relay (friction at 33 %
    // of it): within the 5 % goal although Stribeck's extra friction at low speed is no
    // Coulomb friction (1.3 % and 0.4 % here).
    let gain = number("ultimate_gain_a_per_m") / number("ultimate_gain_a_per_m_linear");
    let period = number("ultimate_period_s") / number("ultimate_period_s_linear");
    assert!((gain - 1.0).abs() < 0.05 && (period - 1.0).abs() < 0.05, "{json}");
    // The measured loop: within 10 % and 5 degrees of the request (20 Hz, 45 degrees).
    let crossover = number("crossover_hz") / number("crossover_requested_hz");
    assert!((crossover - 1.0).abs() < 0.10, "{json}");
    assert!((number("phase_margin_deg") - number("phase_margin_requested_deg")).abs() < 5.0);
    let axis = folder.join("axis.toml");
    let setup = stiction::Setup::load(&axis).expect("the tuned axis file");
    let gains = setup.controller.gains.expect("tuned gains");
    assert_eq!(gains.kp, json["gains"]["kp_a_per_m"].as_f64().unwrap());
    let config = axis.to_str().expect("utf-8");
    for example in ["axis", "circle"] {
        let run = common::run_limited(example, &["--config", config, "--out", out], false, LIMIT);
        assert!(run.status.success(), "{example}: stderr {:?}", run.stderr);
    }
    let circle =
        common::run_limited("circle", &["--config", config, "--print-config"], false, LIMIT);
    assert!(circle.stdout.contains("kp_a_per_m"), "{}", circle.stdout);
}

#[test]
fn frequency_response_writes_its_plot_and_csv_and_reports_per_amplitude() {
    let folder = scratch("fr-good");
    let out = folder.to_str().expect("utf-8");
    let args = ["--amplitude", "0.5,2", "--points", "6", "--json", "--out", out];
    let outcome = common::run_limited("frequency_response", &args, false, LIMIT);
    assert!(outcome.status.success(), "stderr {:?}", outcome.stderr);
    let json: serde_json::Value = serde_json::from_str(&outcome.stdout).expect("JSON");
    assert_eq!(json["responses"].as_array().map(Vec::len), Some(2), "{json}");
    // The paper's friction: the two amplitudes differ by far more than the tool's 3 degrees.
    assert!(json["amplitude_spread_deg"].as_f64().unwrap() > 3.0, "{json}");
    for file in ["bode.png", "bode.svg", "frequency_response.csv"] {
        assert!(folder.join(file).is_file(), "{file}");
    }
    let csv = std::fs::read_to_string(folder.join("frequency_response.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 2 * 6);
    assert!(csv.starts_with("amplitude_a,frequency_hz,magnitude_db,phase_deg"));
}
