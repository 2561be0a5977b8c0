//! The examples from the command line: every bad option ends in one line on stderr naming the
//! option and a non-zero exit, never a panic, a hang or a table of zeros; a good run succeeds.
//!
//! The examples are built once, in this test binary's own profile and target folder, by the cargo
//! that runs the tests (`cargo test` builds them already, so that is a no-op there; with
//! `--test cli` alone it builds them). Each run is killed after a time limit and fails the test.

mod common;

use std::path::Path;

use common::{run, run_with, scratch};

/// Asserts that `example args` failed with one error line that names `option` (an `--out`
/// folder of its own added, for the examples that write).
fn assert_rejected(example: &str, args: &[&str], option: &str) -> String {
    let out = scratch(example);
    let mut all: Vec<&str> = args.to_vec();
    if !args.contains(&"--out") {
        all.extend(["--out", out.to_str().expect("UTF-8 path")]);
    }
    assert_rejected_as_given(example, &all, option)
}

/// [`assert_rejected`] with the arguments exactly as given.
fn assert_rejected_as_given(example: &str, args: &[&str], option: &str) -> String {
    rejection(example, args, option).1
}

/// The run of `example args`, asserted to have failed with one error line that names `option`,
/// and that line.
fn rejection(example: &str, args: &[&str], option: &str) -> (common::Outcome, String) {
    let outcome = run(example, args);
    let context = format!("{example} {args:?}: stderr {:?}", outcome.stderr);
    assert!(!outcome.status.success(), "{context}: exit 0 with stdout {:?}", outcome.stdout);
    assert!(!outcome.stderr.contains("panicked"), "{context}");
    let lines: Vec<&str> = outcome.stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "{context}: not one line");
    assert!(lines[0].starts_with("error: "), "{context}");
    assert!(lines[0].contains(option), "{context}: does not name {option}");
    // No table of results on a failure.
    assert!(!outcome.stdout.contains("ratio"), "{context}: stdout {:?}", outcome.stdout);
    let line = lines[0].to_owned();
    (outcome, line)
}

/// A path no folder can be created at: below a regular file.
fn unwritable() -> String {
    let file = scratch("unwritable").join("a-file");
    std::fs::write(&file, "").expect("scratch file");
    file.join("out").to_str().expect("UTF-8 path").to_owned()
}

#[test]
fn circle_rejects_bad_options() {
    // Periods too short for the 8 ms host (these hung), too long to record (these panicked or
    // tried to allocate gigabytes), not numbers; negative values without `=`.
    for period in ["0.005", "1e-3", "1e-300", "5e-324", "-1", "nan", "1e300", "1e6"] {
        let line = assert_rejected("circle", &["--period", period], "--period");
        assert!(line.starts_with("error: --period: "), "{line}");
    }
    for (option, value) in [
        ("--coulomb", "-1"),
        ("--coulomb", "inf"),
        ("--bandwidth-hz", "-1"),
        ("--bandwidth-hz", "0"),
        ("--noise", "-1"),
        ("--resolution", "-1"),
        ("--seed", "-1"),
        // A sensor noisier or coarser than the 1.5 mm circle (the noise once froze the plate).
        ("--noise", "1"),
        ("--resolution", "1"),
    ] {
        assert_rejected("circle", &[option, value], option);
    }
    // Options with which the plate never moves: these printed a perfect 0.0000 mm, exit 0.
    for (option, value) in [("--coulomb", "3"), ("--bandwidth-hz", "1")] {
        let line = assert_rejected("circle", &[option, value], option);
        assert!(line.contains("did not follow the circle"), "{line}");
    }
    // A resolution finer than the float grid (5e-324 m) once froze the plate; the sensor now
    // reads such a position as it is, so the run tracks like an ideal sensor's.
    let out = scratch("fine");
    let args = ["--resolution", "5e-324", "--period", "0.5", "--out", out.to_str().expect("utf-8")];
    let fine = run("circle", &args);
    assert!(
        fine.status.success() && fine.stdout.contains("ratio PID / reversed"),
        "{}",
        fine.stderr
    );
    assert_rejected("circle", &["--no-such-option"], "--no-such-option");
}

#[test]
fn the_output_folder_is_checked_before_simulating() {
    let out = unwritable();
    // With a plate that would not track, the simulation's complaint would come first if the
    // folder were checked after it.
    for example in ["circle", "integrator_outputs", "sensitivity"] {
        let line = assert_rejected(example, &["--coulomb", "3", "--out", &out], "--out");
        assert!(line.starts_with("error: --out: "), "{line}");
    }
    for example in ["compare", "integrator_estimate"] {
        let line = assert_rejected(example, &["--out", &out], "--out");
        assert!(line.starts_with("error: --out: "), "{line}");
    }
}

#[test]
fn compare_rejects_bad_revolutions() {
    // -1, 0 and nan printed a table of 0.0 µm with "best" marks; inf panicked; 1e6 tried to
    // allocate 24 GB; 0.1 holds no plate sample.
    for args in [
        &["--revolutions", "-1"][..],
        &["--revolutions=-1"],
        &["--revolutions", "0"],
        &["--revolutions", "nan"],
        &["--revolutions", "inf"],
        &["--revolutions", "1e6"],
        &["--revolutions", "0.1"],
    ] {
        let line = assert_rejected("compare", args, "--revolutions");
        assert!(line.starts_with("error: --revolutions: "), "{line}");
    }
}

#[test]
fn the_other_examples_reject_bad_options() {
    assert_rejected("sensitivity", &["--period", "0.005"], "--period");
    assert_rejected("sensitivity", &["--bandwidth-hz", "-1"], "--bandwidth-hz");
    // It used to ignore unknown options and `--help`.
    assert_rejected("sensitivity", &["--no-such-option"], "--no-such-option");
    assert_rejected("sensitivity", &["--coulomb", "3"], "--coulomb");
    assert_rejected("integrator_estimate", &["--noise", "-1"], "--noise");
    assert_rejected("integrator_estimate", &["--resolution", "-1"], "--resolution");
    assert_rejected("integrator_outputs", &["--joint", "6"], "--joint");
    assert_rejected("integrator_outputs", &["--coulomb", "-1"], "--coulomb");
    assert_rejected("integrator_outputs", &["--coulomb", "3"], "--coulomb");
    assert_rejected("dwell_candidates", &["--no-such-option"], "--no-such-option");
    let out = unwritable();
    assert!(
        assert_rejected("dwell_candidates", &["--out", &out], "--out")
            .starts_with("error: --out: ")
    );
    // The dwell-aware method by its key, a misspelt one named with the option.
    assert_rejected("axis", &["--method", "reversed-dwel"], "--method");
    // The profiling driver's positional arguments, named as clap names them.
    assert_rejected_as_given("axis_counts", &["flor"], "[RUN]");
    assert_rejected_as_given("axis_counts", &["floor", "0"], "[ROUNDS]");
    assert_rejected_as_given("axis_counts", &["floor", "1", "700"], "[DURATION]");
    assert_rejected_as_given("axis_counts", &["floor", "1", "nan"], "[DURATION]");
}

#[test]
fn a_short_circle_runs_and_a_closed_pipe_ends_it_quietly() {
    let out = scratch("happy");
    let out = out.to_str().expect("UTF-8 path");
    let outcome = run("circle", &["--period", "0.5", "--out", out]);
    assert!(outcome.status.success(), "stderr {:?}", outcome.stderr);
    assert!(outcome.stderr.is_empty(), "stderr {:?}", outcome.stderr);
    assert!(outcome.stdout.contains("ratio PID / reversed"), "{}", outcome.stdout);
    assert!(Path::new(out).join("radial_error.png").is_file());

    // Beyond 1/20 of the sample rate: runs, with a warning naming the option.
    let outcome = run("circle", &["--period", "0.5", "--bandwidth-hz", "200", "--out", out]);
    assert!(outcome.status.success(), "stderr {:?}", outcome.stderr);
    assert!(outcome.stderr.starts_with("warning: --bandwidth-hz: "), "{:?}", outcome.stderr);

    // `| head` that has read enough: no panic, no error.
    let outcome = run_with("circle", &["--period", "0.5", "--out", out], true);
    assert!(outcome.status.success(), "stderr {:?}", outcome.stderr);
    assert!(outcome.stderr.is_empty(), "stderr {:?}", outcome.stderr);

    let outcome = run("sensitivity", &["--help"]);
    assert!(outcome.status.success() && outcome.stdout.contains("--bandwidth-hz"));
}

/// `--friction` takes every model the plants crate has, by its key: the models the options
/// once left out (Dahl's, GMS) run, follow their reference (or the run would be an error) and
/// print their tables naming the model; an unknown key is one line naming the option and
/// listing the keys.
#[test]
fn every_friction_model_of_the_plants_crate_is_an_option() {
    let out = scratch("models");
    let out = out.to_str().expect("UTF-8 path");
    let outcome = run("circle", &["--friction", "gms", "--period", "0.5", "--out", out]);
    assert!(outcome.status.success(), "stderr {:?}", outcome.stderr);
    assert!(outcome.stdout.contains("GMS friction"), "{}", outcome.stdout);
    assert!(outcome.stdout.contains("ratio PID / reversed"), "{}", outcome.stdout);
    for (key, name) in [("dahl", "Dahl"), ("gms", "GMS")] {
        let outcome = run("axis", &["--friction", key, "--duration", "1", "--out", out]);
        assert!(outcome.status.success(), "{key}: stderr {:?}", outcome.stderr);
        assert!(outcome.stdout.contains(&format!("{name} friction")), "{}", outcome.stdout);
        assert!(outcome.stdout.contains("rms mm"), "{key}: {}", outcome.stdout);
    }
    for example in ["circle", "axis", "sensitivity"] {
        let line = assert_rejected(example, &["--friction", "nope"], "--friction");
        assert!(line.contains("gms") && line.contains("dahl"), "{example}: {line}");
    }
    // The coupled plant takes static maps only: a bristle model is refused before running, with
    // the maps it takes, instead of a bare "outside its allowed range" on `friction`.
    for key in ["dahl", "lugre", "gms", "karnopp"] {
        let args = ["--dynamics", "coupled", "--friction", key];
        let line = assert_rejected("circle", &args, "--friction");
        assert!(line.contains("static map (coulomb, stribeck)"), "{key}: {line}");
    }
}

/// `--method` takes every per-joint method of the paper crate by its key, the LuGre observer's
/// as `lugre-observer` (the JSON names it so too); an unknown key is one line naming the option
/// and listing the keys.
#[test]
fn every_method_of_the_paper_crate_is_an_option() {
    let out = scratch("methods");
    let out = out.to_str().expect("UTF-8 path");
    let keys: Vec<&str> = stiction::Method::ALL.iter().map(|m| m.key()).collect();
    let args = ["--method", &keys.join(","), "--duration", "1", "--json", "--out", out];
    let outcome = run("axis", &args);
    assert!(outcome.status.success(), "stderr {:?}", outcome.stderr);
    let json: serde_json::Value = serde_json::from_str(&outcome.stdout).expect("JSON");
    let named: Vec<&str> = json["runs"]
        .as_array()
        .expect("one row per method")
        .iter()
        .filter_map(|row| row["method"].as_str())
        .collect();
    assert_eq!(named, keys, "{}", outcome.stdout);
    let line = assert_rejected("axis", &["--method", "lugre"], "--method");
    assert!(line.contains("lugre-observer") && line.contains("reversed-dwell"), "{line}");
}

#[test]
fn axis_rejects_bad_options_and_writes_what_it_says() {
    for (option, value) in [
        ("--coulomb", "-1"),
        ("--amplitude", "nan"),
        ("--path-period", "0"),
        ("--duration", "-1"),
        ("--duration", "1e9"),
        ("--bandwidth-hz", "0"),
        ("--velocity-filter", "-1"),
        ("--resolution", "-1"),
        ("--noise", "-1"),
        ("--method", "all"),
        ("--path", "circle"),
    ] {
        assert_rejected("axis", &[option, value], option);
    }
    let line = assert_rejected("axis", &["--csv", &format!("{}/log.csv", unwritable())], "--csv");
    assert!(line.starts_with("error: --csv: "), "{line}");

    let out = scratch("axis");
    let csv = out.join("log.csv");
    let args = ["--duration", "1", "--method", "pid", "--csv", csv.to_str().expect("utf-8")];
    let outcome = run("axis", &[&args[..], &["--out", out.to_str().expect("utf-8")]].concat());
    assert!(outcome.status.success(), "stderr {:?}", outcome.stderr);
    assert!(outcome.stdout.contains("PID"), "{}", outcome.stdout);
    let text = std::fs::read_to_string(&csv).expect("the CSV it reports");
    // One header and one row per 1 ms sample of the 1 s run, both ends included.
    assert_eq!(text.lines().count(), 1002);
    assert!(text.starts_with("time_s,reference_m,"));
    assert!(out.join("tracking_error.svg").is_file());
}

#[test]
fn a_configuration_file_is_read_printed_and_checked_by_key() {
    let folder = scratch("config");
    // --print-config writes the current settings: the defaults with the options applied.
    let printed = run("circle", &["--print-config", "--coulomb", "0.3"]);
    assert!(printed.status.success(), "{}", printed.stderr);
    let setup = stiction::Setup::from_toml(&printed.stdout).expect("a valid file");
    assert_eq!(setup.friction, stiction::FrictionKind::Stribeck.build(0.3).unwrap());
    assert_eq!(printed.stdout, setup.to_commented_toml());
    let file = folder.join("axis.toml");
    std::fs::write(&file, &printed.stdout).expect("scratch file");
    let file = file.to_str().expect("utf-8");
    // The file's settings reach every example that takes one; an option overrides the file.
    for example in ["circle", "compare", "axis"] {
        let reread = run(example, &["--config", file, "--print-config"]);
        assert!(reread.status.success(), "{example}: {}", reread.stderr);
        let reread = stiction::Setup::from_toml(&reread.stdout).expect("valid");
        assert_eq!(reread.friction, setup.friction, "{example}");
        let overridden = run(example, &["--config", file, "--seed", "9", "--print-config"]);
        assert!(stiction::Setup::from_toml(&overridden.stdout).unwrap().sensor.seed == 9);
    }
    // Each fault names the key's path (or the file), in one line.
    let bad = |name: &str, text: &str| {
        let path = folder.join(name);
        std::fs::write(&path, text).expect("scratch file");
        path.to_str().expect("utf-8").to_owned()
    };
    for (text, key) in [
        ("[actuator]\nmass_g = 1.0\n", "actuator.mass_g: unknown field"),
        ("[controller]\nbandwidth_hz = -2.0\n", "controller.bandwidth_hz: must be greater"),
        ("[friction]\nmodel = \"magic\"\n", "friction.model: unknown variant"),
        (
            "[friction]\nmodel = \"coulomb\"\ncoulomb_n = -1.0\nviscous_n_s_per_m = 0.0\n",
            "invalid `coulomb`",
        ),
        ("[sensor]\nnoise_std_m = 1.0\n", "sensor: missing field"),
        ("[circle]\nperiod_s = 0.01\n", "circle.period_s: must be at least"),
        ("not toml [\n", "not TOML"),
    ] {
        let path = bad("bad.toml", text);
        for example in ["circle", "axis", "compare"] {
            if key.starts_with("circle.") && example == "axis" {
                continue; // the axis example has no circle
            }
            let line = assert_rejected(example, &["--config", &path], "--config");
            assert!(line.contains(key), "{example} {text:?}: {line}");
        }
    }
    let missing = folder.join("missing.toml");
    assert_rejected("circle", &["--config", missing.to_str().expect("utf-8")], "--config");
}

#[test]
fn identify_reads_a_log_names_its_faults_and_writes_an_axis_file() {
    let folder = scratch("identify");
    let out = folder.to_str().expect("utf-8");
    assert_rejected("identify", &["--force-constant", "0.8"], "--data");
    let missing = folder.join("missing.csv");
    let missing = missing.to_str().expect("utf-8");
    assert_rejected("identify", &["--data", missing, "--force-constant", "0.8"], "--data");
    let bad = folder.join("bad.csv");
    std::fs::write(&bad, "time_s,position_m\n0,0\n0.001,0\n").expect("scratch file");
    let bad = bad.to_str().expect("utf-8");
    let line = assert_rejected("identify", &["--data", bad, "--force-constant", "0.8"], "--data");
    assert!(line.contains("current_a"), "{line}");
    assert_rejected("identify", &["--simulate", "--noise", "-1"], "--noise");

    // The newcomer's run: the built-in plant's experiment, identified, its axis file read back.
    let outcome = run("identify", &["--simulate", "--json", "--out", out]);
    assert!(outcome.status.success(), "stderr {:?}", outcome.stderr);
    let json: serde_json::Value = serde_json::from_str(&outcome.stdout).expect("JSON");
    for key in [
        "mass_kg",
        "coulomb_n",
        "stiction_n",
        "stribeck_velocity_m_s",
        "viscous_n_s_per_m",
        "coulomb_positive_n",
        "coulomb_negative_n",
        "viscous_positive_n_s_per_m",
        "rms_residual_n",
    ] {
        assert!(json[key].is_number(), "{key}: {json}");
    }
    // The exponent's model choice: a model's name, or null when the data cannot tell.
    let preferred = &json["exponent_choice"]["preferred"];
    assert!(preferred.is_null() || ["free", "1", "2"].contains(&preferred.as_str().unwrap_or("")));
    assert!(json["exponent_choice"]["bic"]["free"].is_number(), "{json}");
    // Noise-free, the mass is the plant's to well within 2 % (the end-to-end test's bound).
    assert!((json["mass_kg"].as_f64().unwrap() / 0.044 - 1.0).abs() < 0.02, "{json}");
    // The fitted curve per direction, a force and a standard error at each speed.
    for direction in ["positive", "negative"] {
        let curve = &json["curve"][direction];
        let column = |key: &str| curve[key].as_array().map_or(0, Vec::len);
        let speeds = column("speeds_m_s");
        assert!(speeds > 1, "{direction}: {curve}");
        assert_eq!((column("force_n"), column("std_error_n")), (speeds, speeds), "{curve}");
    }
    let log = folder.join("experiment_log.csv");
    let reread = run(
        "identify",
        &["--data", log.to_str().unwrap(), "--force-constant", "0.8", "--json", "--out", out],
    );
    assert!(reread.status.success(), "stderr {:?}", reread.stderr);
    let again: serde_json::Value = serde_json::from_str(&reread.stdout).expect("JSON");
    assert_eq!(again["mass_kg"], json["mass_kg"]);
    let axis = folder.join("axis.toml");
    let printed = run("circle", &["--config", axis.to_str().unwrap(), "--print-config"]);
    assert!(printed.status.success(), "stderr {:?}", printed.stderr);
    let setup = stiction::Setup::from_toml(&printed.stdout).expect("the axis file");
    assert_eq!(setup.actuator.mass, json["mass_kg"].as_f64().unwrap());
    assert!(folder.join("friction_map.svg").is_file());
}

/// `--experiment steps`: the step experiment after the steady-speed one, through the paper's
/// 5 um sensor with 1 um of noise; its v_s and exponent within the 10 % of the goal (the step
/// suite of the identification crate has the 20-seed figures), and each parameter's source in
/// the JSON. A bad value, or the option without `--simulate`, names `--experiment`.
#[test]
fn identify_runs_the_step_experiment_and_names_the_sources() {
    let folder = scratch("identify-steps");
    let out = folder.to_str().expect("utf-8");
    assert_rejected(
        "identify",
        &["--simulate", "--experiment", "ramp", "--out", out],
        "--experiment",
    );
    let args = ["--data", "log.csv", "--force-constant", "0.8", "--experiment", "steps"];
    assert_rejected("identify", &args, "--experiment");
    let args = ["--simulate", "--experiment", "steps", "--resolution", "5e-6", "--noise", "1e-6"];
    let outcome = run("identify", &[&args[..], &["--json", "--out", out]].concat());
    assert!(outcome.status.success(), "stderr {:?}", outcome.stderr);
    let json: serde_json::Value = serde_json::from_str(&outcome.stdout).expect("JSON");
    let v_s = json["stribeck_velocity_m_s"].as_f64().unwrap();
    let exponent = json["exponent"].as_f64().unwrap();
    assert!((v_s / 1e-3 - 1.0).abs() < 0.1 && (exponent / 2.0 - 1.0).abs() < 0.1, "{json}");
    let sources = &json["sources"];
    assert_eq!(sources["stribeck_velocity_m_s"], "steps (output error)", "{json}");
    assert_eq!(sources["breakaway_positive_n"], "ramps", "{json}");
    assert!(folder.join("step_log_3.csv").is_file());
    // Without the steps, the steady speeds determined the curve.
    let outcome = run("identify", &["--simulate", "--json", "--out", out]);
    let json: serde_json::Value = serde_json::from_str(&outcome.stdout).expect("JSON");
    assert_eq!(json["sources"]["exponent"], "steady speeds", "{json}");
}

/// A log of `rows` rows `(time, position, current)` written as CSV in `folder`, every number
/// in its shortest exact form (even the subnormal ones a `MeasuredLog` would reject).
fn write_log(folder: &Path, name: &str, rows: impl Iterator<Item = (f64, f64, f64)>) -> String {
    let mut text = String::from("time_s,position_m,current_a\n");
    for (t, x, i) in rows {
        text.push_str(&format!("{t:e},{x:e},{i:e}\n"));
    }
    let path = folder.join(name);
    std::fs::write(&path, text).expect("scratch log");
    path.to_str().expect("utf-8").to_owned()
}

/// Logs the identification cannot use end in one error line naming the option, in bounded time:
/// steps of 1e-200 s, 1e-300 s and 5e-324 s, positions with noise of 1e300 in a file or in the
/// simulation (these hung in the linear fit); force constants whose reciprocal or forces
/// overflow (reported as the `mass`, or as a Stribeck curve not identified).
#[test]
fn identify_names_the_option_of_a_log_it_cannot_use() {
    let folder = scratch("identify-extreme");
    let sines = |step: f64, noise: f64| {
        (0..2000).map(move |k| {
            let phase = 0.01 * f64::from(k);
            let x = 1e-3 * phase.sin() + noise * (7.3 * f64::from(k)).sin();
            (f64::from(k) * step, x, 0.5 * phase.cos())
        })
    };
    for step in [1e-200, 1e-300, 5e-324] {
        let log = write_log(&folder, &format!("step-{step:e}.csv"), sines(step, 0.0));
        let line =
            assert_rejected("identify", &["--data", &log, "--force-constant", "0.8"], "--data");
        assert!(line.contains("period"), "{line}");
    }
    let noisy = write_log(&folder, "noise-1e300.csv", sines(1e-3, 1e300));
    let line =
        assert_rejected("identify", &["--data", &noisy, "--force-constant", "0.8"], "--data");
    assert!(line.contains("velocity"), "{line}");
    let ordinary = write_log(&folder, "ordinary.csv", sines(1e-3, 0.0));
    for force_constant in ["5e-324", "1e300"] {
        let args = ["--data", &ordinary, "--force-constant", force_constant];
        let line = assert_rejected("identify", &args, "--force-constant");
        assert!(line.contains("force_constant"), "{line}");
    }
    // Its own folder for the simulated log (the default one is another test's).
    let out = folder.to_str().expect("utf-8");
    assert_rejected("identify", &["--simulate", "--noise=1e300", "--out", out], "--noise");
}

/// An axis without stiction above its Coulomb level is a finding the table reports, exit 0: a
/// Coulomb-only axis (simulated under the stiff loop, read with 1 um of noise) and the built-in
/// plant read with 1 mm of noise, whose static levels come out below the Coulomb level, were
/// fitted and then discarded for `stiction < coulomb`. The axis file has Coulomb's map.
#[test]
fn identify_reports_an_axis_without_stiction() {
    use stiction::identification::{AxisSimulation, Experiment, ExperimentConfig};
    use stiction::plants::{ActuatorConfig, CoulombConfig, Friction, PositionSensorConfig};
    let folder = scratch("identify-no-stiction");
    let out = folder.to_str().expect("utf-8");
    let coulomb = CoulombConfig { coulomb: 0.4, viscous: 2.0 }.build().expect("valid").into();
    let noisy = PositionSensorConfig { noise_std: 1e-6, seed: 3, ..PositionSensorConfig::ideal() };
    let axis = AxisSimulation::stiff(ActuatorConfig::paper(), coulomb, noisy).expect("valid");
    let experiment = Experiment::new(ExperimentConfig::stiff_axis()).expect("valid");
    let log = folder.join("coulomb_only.csv");
    axis.record_experiment(&experiment).expect("recorded").write_path(&log).expect("written");
    let log = log.to_str().expect("utf-8");
    for args in [
        &["--data", log, "--force-constant", "0.8", "--out", out][..],
        &["--simulate", "--noise=1e-3", "--out", out],
    ] {
        let outcome = run("identify", args);
        assert!(outcome.status.success(), "{args:?}: stderr {:?}", outcome.stderr);
        assert!(outcome.stdout.contains("moving mass"), "{args:?}: {:?}", outcome.stdout);
        let note = "`stribeck_velocity`: the static level came out";
        assert!(outcome.stdout.contains(note), "{args:?}: {:?}", outcome.stdout);
        assert!(outcome.stdout.contains("no stiction above Coulomb friction"), "{args:?}");
        let axis = std::fs::read_to_string(folder.join("axis.toml")).expect("the axis file");
        let setup = stiction::Setup::from_toml(&axis).expect("the axis file");
        assert!(matches!(setup.friction, Friction::Coulomb(_)), "{args:?}: {setup:?}");
    }
}

/// A log that determines too little for an axis file, or fits values no axis has, gets its
/// report (the table and its warnings) and the figure, then one error line naming the log's
/// option and the parameter, and no axis.toml: these ended in "`stiction` was not identified"
/// or "invalid `mass`", with no table and no option. Logs: sliding one way only, fast, never at
/// rest (no breakaway, no Stribeck curve); starting at once from rest to fast sliding
/// (breakaways, no Stribeck curve); a current that brakes the acceleration it should drive (a
/// mass of -0.3 kg); the simulated experiment read with 1 cm of noise.
#[test]
fn identify_reports_what_a_log_determines_before_naming_what_it_does_not() {
    let folder = scratch("identify-undetermined");
    let w = std::f64::consts::TAU;
    let current = |mass: f64, a: f64, v: f64| (mass * a + 0.4 * v.signum() + 2.0 * v) / 0.8;
    let one_way = (0..4000).map(|k| {
        let t = 1e-3 * f64::from(k);
        let (x, v, a) = (
            0.02 * t + 1e-3 * (2.0 * w * t).sin(),
            0.02 + 2e-3 * w * (2.0 * w * t).cos(),
            -4e-3 * w * w * (2.0 * w * t).sin(),
        );
        (t, x, current(0.044, a, v))
    });
    // Four 0.6 s segments alternating in direction: 0.2 s at rest (at 0 or 8 mm) with the force
    // ramping to 0.6 N, then 0.4 s sliding at 20 +- 8 mm/s (whole periods: 8 mm each way).
    let abrupt = (0..2400).map(|k| {
        let (t, j) = (1e-3 * f64::from(k), f64::from(k % 600));
        let (s, x0) = if k / 600 % 2 == 0 { (1.0, 0.0) } else { (-1.0, 8e-3) };
        if j < 200.0 {
            return (t, x0, s * 0.6 * j / 200.0 / 0.8);
        }
        let tau = 1e-3 * (j - 200.0);
        let x = x0 + s * (0.02 * tau + 8e-3 / (5.0 * w) * (1.0 - (5.0 * w * tau).cos()));
        let (v, a) =
            (s * (0.02 + 8e-3 * (5.0 * w * tau).sin()), s * 8e-3 * 5.0 * w * (5.0 * w * tau).cos());
        (t, x, current(0.044, a, v))
    });
    let braking = (0..4000).map(|k| {
        let t = 1e-3 * f64::from(k);
        let (x, v, a) =
            (0.02 * (w * t).sin(), 0.02 * w * (w * t).cos(), -0.02 * w * w * (w * t).sin());
        (t, x, current(-0.3, a, v))
    });
    let logs = [
        (write_log(&folder, "one_way.csv", one_way), "`stiction` (no breakaway"),
        (write_log(&folder, "abrupt.csv", abrupt), "`stribeck_velocity` (no Stribeck curve"),
        (write_log(&folder, "braking.csv", braking), "the fitted `mass` is -3.0"),
    ];
    for (k, (log, what)) in logs.iter().enumerate() {
        let out = folder.join(format!("out-{k}"));
        let out = out.to_str().expect("utf-8");
        let args = ["--data", log, "--force-constant", "0.8", "--out", out];
        assert_reported_then_rejected(&args, "--data", what);
    }
    let out = folder.join("out-simulated");
    let args = ["--simulate", "--noise=1e-2", "--out", out.to_str().expect("utf-8")];
    assert_reported_then_rejected(&args, "--noise", "axis.toml not written");
    // Too coarse a sensor for the linear fit: this named `--simulate`.
    let out = folder.to_str().expect("utf-8");
    let args = ["--simulate", "--resolution=1e-3", "--out", out];
    let line = assert_rejected("identify", &args, "--resolution");
    assert!(line.contains("sliding_speed"), "{line}");
}

/// Asserts that `identify args` printed its table and warnings and wrote its figure, then
/// failed with one line naming `option` that contains `what`, without an axis file.
fn assert_reported_then_rejected(args: &[&str], option: &str, what: &str) {
    let (outcome, line) = rejection("identify", args, option);
    assert!(line.starts_with(&format!("error: {option}: ")), "{args:?}: {line}");
    assert!(line.contains(what) && line.ends_with(": axis.toml not written"), "{args:?}: {line}");
    for printed in ["moving mass", "rms residual", "warning: ", "friction_map.svg"] {
        assert!(outcome.stdout.contains(printed), "{args:?}: {:?}", outcome.stdout);
    }
    let out = Path::new(args.last().expect("--out last"));
    assert!(out.join("friction_map.svg").is_file(), "{args:?}");
    assert!(!out.join("axis.toml").exists(), "{args:?}");
}

/// A complete configuration file (the defaults, as `--print-config` writes them) with `key` of
/// `section` set to `value`, written to the scratch folder; its path.
fn config_with(section: &str, key: &str, value: &str) -> String {
    let defaults = stiction::Setup::paper().to_commented_toml();
    let mut current = "";
    let text: Vec<String> = defaults
        .lines()
        .map(|line| {
            if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
                current = name;
            }
            match line.split_once(" = ") {
                Some((k, _)) if current == section && k == key => format!("{key} = {value}"),
                _ => line.to_owned(),
            }
        })
        .collect();
    let path = scratch("keys").join(format!("{section}.{key}.{value}.toml"));
    std::fs::write(&path, text.join("\n") + "\n").expect("scratch file");
    path.to_str().expect("utf-8").to_owned()
}

/// [`assert_rejected`] allowing warnings (`warning: ...` lines) before the one error line.
fn assert_refused(example: &str, args: &[&str], named: &str) -> String {
    let out = scratch(example);
    let all = [args, &["--out", out.to_str().expect("UTF-8 path")]].concat();
    let outcome = run(example, &all);
    let context = format!("{example} {all:?}: stderr {:?}", outcome.stderr);
    assert!(!outcome.status.success(), "{context}: exit 0 with stdout {:?}", outcome.stdout);
    let lines: Vec<&str> = outcome.stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    let (last, warnings) = lines.split_last().expect("an error line");
    assert!(warnings.iter().all(|w| w.starts_with("warning: ")), "{context}");
    assert!(
        last.starts_with("error: ") && last.contains(named),
        "{context}: does not name {named}"
    );
    assert!(!outcome.stdout.contains("ratio") && !outcome.stdout.contains("| ---"), "{context}");
    (*last).to_owned()
}

#[test]
fn gains_that_overflow_are_refused_not_hung() {
    // These hung: the pole computation of infinite gains looped.
    for example in ["circle", "axis", "compare", "sensitivity"] {
        let args: &[&str] = if example == "compare" { &[] } else { &["--bandwidth-hz=1e300"] };
        if example == "compare" {
            let file = config_with("controller", "bandwidth_hz", "1e300");
            let line = assert_rejected(example, &["--config", &file], "controller.bandwidth_hz");
            assert!(line.contains("too extreme"), "{line}");
            continue;
        }
        let line = assert_rejected(example, args, "--bandwidth-hz");
        assert!(line.contains("too extreme"), "{line}");
    }
    for (key, value) in [
        ("mass_kg", "1.7976931348623157e308"),
        ("mass_kg", "5e-324"),
        ("force_constant_n_per_a", "5e-324"),
        ("force_constant_n_per_a", "2.2250738585072014e-308"),
    ] {
        let file = config_with("actuator", key, value);
        for example in ["circle", "axis"] {
            assert_rejected(example, &["--config", &file], &format!("actuator.{key}"));
        }
    }
    let file = config_with("controller", "bandwidth_hz", "1e300");
    assert_rejected("axis", &["--config", &file], "controller.bandwidth_hz");
}

#[test]
fn runs_that_do_not_follow_are_errors_naming_what_changed() {
    // Each printed 0.0 µm on the circle and 1500 µm on the point-to-point path for every
    // method (compare), or 1.5000 / 1.0604 mm (axis): the plate never moved.
    let all = ["compare", "axis", "circle"];
    for (section, key, value, examples) in [
        ("actuator", "current_limit_a", "5e-324", &all[..]),
        ("actuator", "mass_kg", "1e300", &all),
        ("actuator", "load_n", "1e300", &all),
        // Without a velocity estimate the observers' loops run away; the PID's still follow.
        ("velocity_estimate", "time_constant_s", "1e300", &["compare"]),
    ] {
        let file = config_with(section, key, value);
        let named = format!("{section}.{key} = {value}");
        for &example in examples {
            let line = assert_refused(example, &["--config", &file], &named);
            if example == "compare" {
                assert!(line.contains("did not follow"), "{line}");
            }
        }
    }
    // A window of no time, or of a reference that never moves.
    let line = assert_refused("axis", &["--duration=5e-324"], "--duration");
    assert!(line.contains("did not follow"), "{line}");
    let line = assert_refused("axis", &["--duration=1e-300"], "--duration");
    assert!(line.contains("window holds no sample"), "{line}");
    let line = assert_refused("axis", &["--amplitude=0"], "--amplitude");
    assert!(line.contains("never moves"), "{line}");
    // Running away from the reference: a load beyond the current limit.
    let file = config_with("actuator", "load_n", "1e300");
    let line = assert_refused("axis", &["--config", &file], "actuator.load_n");
    assert!(line.contains("never moved would have done better"), "{line}");
    // Two changes: both listed, neither blamed alone.
    let line =
        assert_refused("axis", &["--config", &file, "--noise", "1e-9"], "actuator.load_n = 1e300");
    assert!(line.contains("--noise 1e-9"), "{line}");
}

#[test]
fn a_sensor_or_an_amplitude_beyond_the_motion_is_refused_before_running() {
    // These printed errors of 6840 mm and 42 mm (axis) or 60 % and 1e100 N (the estimate).
    for example in ["axis", "circle", "sensitivity", "integrator_estimate"] {
        for option in ["--resolution", "--noise"] {
            let line = assert_rejected(example, &[option, "1e300"], option);
            assert!(line.contains("must be at most 0.0015"), "{line}");
        }
    }
    let line = assert_rejected("axis", &["--amplitude=1e300"], "--amplitude");
    assert!(line.contains("must be at most"), "{line}");
    // Within what the actuator drives, a large stroke still runs: ±1 m at 1 Hz takes 1.7 N.
    let out = scratch("stroke");
    let args = ["--amplitude=-1", "--duration=2", "--out", out.to_str().expect("utf-8")];
    let outcome = run("axis", &args);
    assert!(outcome.status.success(), "{}", outcome.stderr);
    let file = config_with("sensor", "resolution_m", "0.01");
    let line = assert_rejected("axis", &["--config", &file], "sensor.resolution_m");
    assert!(line.contains("must be at most"), "{line}");
}

#[test]
fn an_estimate_swamped_by_the_sensor_is_an_error() {
    // These printed errors of 277413 % and 43358 % as a table; the sensor options are now
    // bounded by the sine's 1.5 mm, and what passes that bound but still swamps the estimate
    // (over half the friction level off) is said so.
    for (option, value) in [("--noise", "1"), ("--resolution", "1")] {
        assert_rejected("integrator_estimate", &[option, value], option);
    }
    for (option, value) in [("--noise", "1e-3"), ("--resolution", "1e-3")] {
        let line = assert_rejected("integrator_estimate", &[option, value], option);
        assert!(line.contains("swamps the estimate"), "{line}");
    }
    // The paper's sensor leaves the estimate within 0.6 %.
    let out = scratch("estimate");
    let args = ["--resolution", "5e-6", "--out", out.to_str().expect("utf-8")];
    let outcome = run("integrator_estimate", &args);
    assert!(outcome.status.success(), "{}", outcome.stderr);
}

#[test]
fn a_bad_key_of_a_leaf_section_is_named_as_written_on_its_own_line() {
    let folder = scratch("leaf-keys");
    let write = |name: &str, text: &str| {
        let path = folder.join(name);
        std::fs::write(&path, text).expect("scratch file");
        path.to_str().expect("utf-8").to_owned()
    };
    let actuator = |mass: &str| {
        format!(
            "# comment\n\n\n\n\n[actuator]\nmass_kg = {mass}\nforce_constant_n_per_a = 0.8\n\
             damping_n_s_per_m = 0.0\ncurrent_limit_a = 3.0\nload_n = 0.0\nperiod_s = 0.001\n\
             substeps = 10\n"
        )
    };
    // The section's header is line 6, the key line 7: "actuator: invalid `mass` (line 6)".
    let file = write("nan.toml", &actuator("nan"));
    let line = assert_rejected("circle", &["--config", &file], "actuator.mass_kg");
    assert!(line.contains("actuator.mass_kg: invalid `mass`"), "{line}");
    assert!(line.ends_with("(line 7)"), "{line}");
    let file = config_with("friction", "stiction_n", "0.1");
    let line = assert_rejected("axis", &["--config", &file], "friction.stiction_n");
    assert!(line.contains("must be at least `coulomb`"), "{line}");
    // A bad value a million characters long is not echoed whole.
    let long = "9".repeat(1_000_000);
    for text in [
        actuator(&format!("\"{long}\"")),
        format!("[friction]\nmodel = \"{long}\"\n"),
        format!("[actuator]\n{long} = 1.0\n"),
    ] {
        let file = write("long.toml", &text);
        let line = assert_rejected("circle", &["--config", &file], "--config");
        assert!(line.len() < 400, "{} characters: {}", line.len(), &line[..400]);
        assert!(line.contains("99999…"), "{line}");
    }
}

#[test]
fn the_developer_tools_refuse_negative_and_tiny_arguments() {
    // A negative value was "unexpected argument '-1'", naming nothing; a duration shorter than
    // one period printed a time per simulated second of inf or 1e145 us, its axis at rest.
    assert_rejected_as_given("axis_counts", &["floor", "-1"], "[ROUNDS]");
    for duration in ["-1", "5e-324", "1e-300", "0.0009"] {
        assert_rejected_as_given("axis_counts", &["floor", "1", duration], "[DURATION]");
    }
    // It used clap's own exit: a usage block over several lines.
    assert_rejected_as_given("circle_profile", &["plate", "-1"], "[COUNT]");
    assert_rejected_as_given("circle_profile", &["nope"], "[RUN]");
}

/// `--drive paper|real` in the examples that simulate one axis or the circle, and the file's
/// `[drive]` tables: a bad preset, a bad value, a drive the actuator cannot carry and a drive on
/// the coupled plant are each one line naming the option or the key; `--print-config --drive
/// real` writes a file that reads back as the real drive.
#[test]
fn the_drive_option_and_section_are_checked() {
    for example in ["axis", "circle", "compare", "autotune", "frequency_response"] {
        let line = assert_rejected(example, &["--drive", "stiff"], "--drive");
        assert!(line.contains("invalid value 'stiff'"), "{example}: {line}");
        let printed = run(example, &["--drive", "real", "--print-config"]);
        assert!(printed.status.success(), "{example}: {}", printed.stderr);
        let setup = stiction::Setup::from_toml(&printed.stdout).expect("a valid file");
        assert_eq!(setup.drive, stiction::plants::DriveConfig::real(), "{example}");
    }
    let folder = scratch("drive");
    let write = |name: &str, text: &str| {
        let path = folder.join(name);
        std::fs::write(&path, text).expect("scratch file");
        path.to_str().expect("utf-8").to_owned()
    };
    let real =
        stiction::Setup { drive: stiction::plants::DriveConfig::real(), ..Default::default() };
    let file = write("real.toml", &real.to_commented_toml());
    // The file's drive reaches the example; `--drive paper` overrides it.
    let reread = run("axis", &["--config", &file, "--print-config"]);
    assert_eq!(stiction::Setup::from_toml(&reread.stdout).unwrap().drive, real.drive);
    let paper = run("axis", &["--config", &file, "--drive", "paper", "--print-config"]);
    assert!(stiction::Setup::from_toml(&paper.stdout).unwrap().drive.is_ideal());
    let text = real.to_commented_toml();
    for (from, to, key) in [
        ("supply_v = 24.0", "supply_v = -24.0", "drive.coil.supply_v"),
        ("loop_rate_hz = 20000.0", "loop_rate_hz = 100.0", "drive.coil.loop_rate_hz"),
        ("load_mass_kg = 0.03", "load_mass_kg = 0.05", "drive.transmission.load_mass_kg"),
        ("pitch_m = 0.002", "pitch_m = 0.0", "drive.cogging.pitch_m"),
    ] {
        assert!(text.contains(from), "{from}");
        let bad = write("bad.toml", &text.replace(from, to));
        let line = assert_rejected("axis", &["--config", &bad], key);
        assert!(line.starts_with("error: --config: "), "{line}");
    }
    // The real drive's load (0.03 kg) on a lighter actuator.
    let light = stiction::Setup {
        actuator: stiction::plants::ActuatorConfig {
            mass: 0.02,
            ..stiction::Setup::paper().actuator
        },
        ..Default::default()
    };
    let light = write("light.toml", &light.to_commented_toml());
    let line = assert_rejected("axis", &["--config", &light, "--drive", "real"], "--drive");
    assert!(line.contains("load_mass"), "{line}");
    // The coupled plant's joints are ideal current sources.
    let coupled = ["--dynamics", "coupled"];
    assert_rejected("circle", &[&coupled[..], &["--drive", "real"]].concat(), "--drive");
    assert_rejected("circle", &[&coupled[..], &["--config", &file]].concat(), "--config");
    assert_rejected("compare", &[&coupled[..], &["--real-drive"]].concat(), "--real-drive");
}

#[test]
fn paper_fit_rejects_bad_options() {
    // The search's counts: out of range, not numbers.
    for (option, value) in [
        ("--grid", "0"),
        ("--grid", "7"),
        ("--grid", "-1"),
        ("--grid", "x"),
        ("--iterations", "1001"),
        ("--iterations", "1.5"),
        ("--threads", "0"),
        ("--threads", "65"),
        ("--friction", "maxwell"),
        // A drive: not a preset, an unknown element, an element twice, an empty element.
        ("--drive", "stiff"),
        ("--drive", "coil+spring"),
        ("--drive", "coil+coil"),
        ("--drive", "coil+"),
    ] {
        let line = assert_rejected_as_given("paper_fit", &[option, value], option);
        assert!(line.starts_with("error: "), "{line}");
    }
    // A set's value outside `--evaluate` would be silently searched over instead.
    assert_rejected_as_given("paper_fit", &["--bandwidth-hz", "14"], "--bandwidth-hz");
    assert_rejected_as_given("paper_fit", &["--viscous", "0.1", "--grid", "1"], "--viscous");
    // A set's bad values, each named; the resolution passes its own check but not the circle's.
    for (option, value) in [
        ("--bandwidth-hz", "0"),
        ("--bandwidth-hz", "nan"),
        ("--coulomb", "-0.4"),
        ("--stiction-ratio", "0.5"),
        ("--stiction-ratio", "inf"),
        ("--stribeck-velocity-mm-s", "0"),
        ("--viscous", "-1"),
        ("--velocity-filter-ms", "0"),
        ("--resolution-um", "-1"),
        ("--resolution-um", "2000"),
    ] {
        let line = assert_rejected_as_given("paper_fit", &["--evaluate", option, value], option);
        assert!(line.starts_with(&format!("error: {option}: ")), "{line}");
    }
}

#[test]
fn paper_fit_evaluates_a_set_and_fits_on_a_tiny_grid() {
    // The paper scenario at 14 Hz: the numbers the circle example prints there.
    let outcome =
        run("paper_fit", &["--evaluate", "--bandwidth-hz", "14", "--friction", "stribeck"]);
    assert!(outcome.status.success(), "{}", outcome.stderr);
    assert!(outcome.stdout.contains("0.2209 (-1.0%)"), "{}", outcome.stdout);
    // One grid point and two iterations: a fit that ends, with its JSON; on a drive of two
    // elements, named in the elements' own order.
    let args = ["--friction", "dahl", "--grid", "1", "--iterations", "2", "--json"];
    let outcome = run("paper_fit", &[&args[..], &["--drive", "cogging+coil"]].concat());
    assert!(outcome.status.success(), "{}", outcome.stderr);
    let json: serde_json::Value = serde_json::from_str(&outcome.stdout).expect("JSON");
    let model = &json["models"][0];
    assert_eq!(model["friction"], "dahl");
    assert_eq!(model["drive"], "coil+cogging");
    assert!(model["evaluations"].as_u64().is_some_and(|n| n > 2), "{model}");
    assert!(model["worst_residual"].as_f64().is_some_and(f64::is_finite), "{model}");
}
