//! The `hunting` example from the command line: a bad option ends in one line naming it and a
//! non-zero exit; a good run says whether the axis hunts, in text and in JSON, and draws it.

mod common;

use std::path::PathBuf;

use common::run;

/// A scratch folder for `--out`, unique to this test process and `name`.
fn scratch(name: &str) -> PathBuf {
    let folder =
        std::env::temp_dir().join(format!("stiction-cli-hunting-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&folder).expect("scratch folder");
    folder
}

/// Asserts that `hunting args` failed with one error line that names `option`.
fn assert_rejected(args: &[&str], option: &str) {
    let out = scratch("rejected");
    let mut all: Vec<&str> = args.to_vec();
    if !args.contains(&"--out") {
        all.extend(["--out", out.to_str().expect("UTF-8 path")]);
    }
    let outcome = run("hunting", &all);
    let context = format!("hunting {all:?}: stderr {:?}", outcome.stderr);
    assert!(!outcome.status.success(), "{context}: exit 0 with stdout {:?}", outcome.stdout);
    assert!(!outcome.stderr.contains("panicked"), "{context}");
    let lines: Vec<&str> = outcome.stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "{context}: not one line");
    assert!(lines[0].starts_with("error: "), "{context}");
    assert!(lines[0].contains(option), "{context}: does not name {option}");
    assert!(outcome.stdout.is_empty(), "{context}: stdout {:?}", outcome.stdout);
}

#[test]
fn hunting_rejects_bad_options() {
    for (args, option) in [
        (&["--kp", "-1"][..], "--kp"),
        (&["--ki", "nan"], "--ki"),
        (&["--kd", "inf"], "--kd"),
        (&["--friction", "lugre"], "--friction"),
        (&["--friction", "karnopp"], "--friction"),
        (&["--friction", "maxwell"], "--friction"),
        (&["--coulomb", "-0.4"], "--coulomb"),
        (&["--stiction-ratio", "0.5"], "--stiction-ratio"),
        (&["--stiction-ratio", "nan"], "--stiction-ratio"),
        (&["--bandwidth-hz", "0"], "--bandwidth-hz"),
        (&["--velocity-filter", "-1"], "--velocity-filter"),
        (&["--resolution", "-1"], "--resolution"),
        (&["--start", "nan"], "--start"),
        (&["--continuous", "--method", "dither"], "--continuous"),
        (&["--method", "slotine"], "--method"),
        // A method of the paper's that the analysis does not offer, by its key.
        (&["--method", "lugre-observer"], "--method"),
        (&["--bogus"], "--bogus"),
    ] {
        assert_rejected(args, option);
    }
    let file = scratch("unwritable").join("a-file");
    std::fs::write(&file, "").expect("scratch file");
    let below = file.join("out");
    assert_rejected(&["--out", below.to_str().expect("UTF-8 path")], "--out");
}

/// The JSON of `hunting args`, the run asserted to have succeeded.
fn json(args: &[&str], name: &str) -> serde_json::Value {
    let out = scratch(name);
    let mut all: Vec<&str> = args.to_vec();
    all.extend(["--json", "--out", out.to_str().expect("UTF-8 path")]);
    let outcome = run("hunting", &all);
    assert!(outcome.status.success(), "hunting {all:?}: {:?}", outcome.stderr);
    serde_json::from_str(&outcome.stdout).expect("one JSON object")
}

#[test]
fn the_paper_axis_hunts_and_says_how() {
    for (args, name) in [(&[][..], "sampled"), (&["--continuous"], "continuous")] {
        let v = json(args, name);
        assert_eq!(v["hunts"], true, "{v}");
        let amplitude = v["amplitude_m"].as_f64().expect("an amplitude");
        // Tens of micrometres: the size F_s - F_c = 0.2 N sets against the 20 Hz loop's gains.
        assert!(amplitude > 1e-5 && amplitude < 1e-4, "{v}");
        let period = v["period_s"].as_f64().expect("a period");
        assert!(period > 0.1 && period < 2.0, "{v}");
        let stuck = v["stick_fraction"].as_f64().expect("a stick fraction");
        assert!(stuck > 0.5 && stuck < 1.0, "{v}");
        let orbits = v["orbits"].as_array().expect("orbits");
        assert!(!orbits.is_empty());
        // The amplitude is the largest stable orbit's.
        let largest = orbits
            .iter()
            .filter(|o| o["stable"] == true)
            .map(|o| o["amplitude_m"].as_f64().unwrap())
            .fold(0.0, f64::max);
        assert_eq!(largest, amplitude);
        for file in v["files"].as_array().expect("files") {
            assert!(PathBuf::from(file.as_str().unwrap()).is_file(), "{file}");
        }
    }
}

#[test]
fn coulomb_friction_without_stiction_does_not_hunt() {
    let v = json(&["--friction", "coulomb"], "coulomb");
    assert_eq!(v["hunts"], false, "{v}");
    assert!(v["amplitude_m"].is_null() && v["period_s"].is_null(), "{v}");
    assert_eq!(v["files"].as_array().map(Vec::len), Some(0));
    let out = scratch("coulomb-text");
    let out = out.to_str().expect("UTF-8 path");
    let text = run("hunting", &["--friction", "coulomb", "--stiction-ratio", "1", "--out", out]);
    assert!(text.status.success(), "{:?}", text.stderr);
    assert!(text.stdout.contains("does not hunt"), "{}", text.stdout);
}
