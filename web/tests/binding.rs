//! The binding's JSON in and out, on the host: the same numbers as the facade's runs, every error
//! under the page's field it names, and the downloaded file reading back to the settings run.

use serde_json::{Value, json};
use stiction::{CircleScenario, Setup};

fn run(request: &Value) -> Value {
    serde_json::from_str(&stiction_web::run(&request.to_string()))
        .expect("the binding answers JSON")
}

/// The answer's result, failing with its error.
fn ok(request: &Value) -> Value {
    let answer = run(request);
    assert!(answer.get("error").is_none(), "{answer}");
    answer["ok"].clone()
}

/// The field the answer's error names.
fn field(request: &Value) -> String {
    let answer = run(request);
    let rows = &answer["ok"]["rows"];
    answer["error"]["field"].as_str().unwrap_or_else(|| panic!("no error, rows {rows}")).to_owned()
}

/// A half-second circle (two laws, 1.5 s simulated): short enough for the dev profile.
fn circle(options: Value) -> Value {
    json!({ "options": options, "path": "circle", "methods": ["pid", "reversed-integral"] })
}

#[test]
fn the_circle_table_is_the_scenarios_own_numbers_as_the_example_prints_them() {
    let response = ok(&circle(json!({ "circle_period_s": 0.5, "coulomb_n": 0.3 })));
    let scenario = CircleScenario { circle_period: 0.5, ..CircleScenario::paper() }
        .with_friction(stiction::plants::FrictionKind::Stribeck, 0.3);
    let comparison = scenario.expect("a valid level").compare().expect("the circle runs");
    let mm = |x: f64| format!("{:.4}", x * 1e3);
    let rows = response["rows"].as_array().expect("rows");
    for (row, run) in rows.iter().zip([&comparison.pid, &comparison.reversed]) {
        let cells: Vec<String> =
            [run.radial.max, run.radial.rms, run.tracking.max, run.tracking.rms]
                .into_iter()
                .map(mm)
                .collect();
        assert_eq!(row["cells"], json!(cells));
        assert_eq!(row["not_followed"], Value::Null);
    }
    assert_eq!(response["ratio"][0], json!(format!("{:.2}", comparison.max_ratio())));
    assert_eq!(response["reversal_spacing_deg"], json!(60.0));
}

#[test]
fn every_error_names_the_field_it_comes_from() {
    let cases = [
        (json!({ "bandwidth_hz": -1.0 }), "bandwidth_hz"),
        (json!({ "coulomb_n": -0.4 }), "coulomb_n"),
        (json!({ "friction": "sand" }), "friction"),
        (json!({ "circle_period_s": 0.0 }), "circle_period_s"),
        // The run's duration, beyond what a record holds, is the circle's period's doing.
        (json!({ "circle_period_s": 1e6 }), "circle_period_s"),
        (json!({ "resolution_m": -1e-6 }), "resolution_m"),
        (json!({ "noise_m": -1e-6 }), "noise_m"),
        (json!({ "explicit_gains": true, "ki_a_per_m_s": -1.0 }), "ki_a_per_m_s"),
        // The gains follow from the bandwidth: an overflowing design is the bandwidth's.
        (json!({ "bandwidth_hz": 1e300 }), "bandwidth_hz"),
    ];
    for (options, expected) in cases {
        assert_eq!(field(&circle(options.clone())), expected, "{options}");
    }
    let axis = |options: Value| json!({ "options": options, "path": "sine", "methods": ["pid"] });
    assert_eq!(field(&axis(json!({ "duration_s": -1.0 }))), "duration_s");
    assert_eq!(field(&axis(json!({ "path_period_s": 0.0 }))), "path_period_s");
    assert_eq!(field(&axis(json!({ "amplitude_m": 100.0 }))), "amplitude_m");
    let methods = |methods: Value| json!({ "path": "circle", "methods": methods });
    assert_eq!(field(&methods(json!([]))), "methods");
    assert_eq!(field(&methods(json!(["pd"]))), "methods");
}

#[test]
fn a_bad_file_is_the_files_error_naming_its_key() {
    let request = json!({
        "toml": "[controller]\nbandwidth_hz = -5.0\n", "path": "circle", "methods": ["pid"]
    });
    let answer = run(&request);
    assert_eq!(answer["error"]["field"], "file");
    let message = answer["error"]["message"].as_str().expect("a message");
    assert!(message.starts_with("controller.bandwidth_hz: "), "{message}");
    let settings: Value =
        serde_json::from_str(&stiction_web::settings("[actuator]\nmass_g = 1\n")).expect("JSON");
    assert_eq!(settings["error"]["field"], "file");
    assert!(settings["error"]["message"].as_str().is_some_and(|m| m.contains("mass_g")));
}

#[test]
fn the_downloaded_file_reads_back_to_the_settings_run() {
    let options = json!({ "coulomb_n": 0.6, "friction": "karnopp", "bandwidth_hz": 15.0,
        "noise_m": 1e-7, "amplitude_m": 1e-3, "duration_s": 2.0 });
    let request = json!({ "options": options, "path": "moves", "methods": ["pid", "dither"] });
    let response = ok(&request);
    let text = response["toml"].as_str().expect("the file");
    let setup = Setup::from_toml(text).expect("the page's file reads back");
    assert_eq!(setup.friction.kind().key(), "karnopp");
    assert_eq!(setup.controller.bandwidth, 15.0);
    assert_eq!(setup.sensor.noise_std, 1e-7);
    assert_eq!(setup.path.shape, stiction::setup::PathShape::Moves);
    // Run again from the file alone: the same table.
    let again = ok(&json!({ "toml": text, "path": "moves", "methods": ["pid", "dither"] }));
    assert_eq!(again["rows"], response["rows"]);
    assert_eq!(response["rows"].as_array().map(Vec::len), Some(2));
}

#[test]
fn the_settings_of_no_file_are_the_papers() {
    let settings: Value = serde_json::from_str(&stiction_web::settings("")).expect("JSON");
    let paper = stiction_web::Options::of(&Setup::paper());
    assert_eq!(settings["ok"], serde_json::to_value(paper).expect("serializes"));
    assert_eq!(settings["ok"]["bandwidth_hz"], json!(20.0));
    let models: Value = serde_json::from_str(&stiction_web::friction_models()).expect("JSON");
    assert_eq!(models.as_array().map(Vec::len), Some(stiction::plants::FrictionKind::ALL.len()));
}

#[test]
fn the_reversal_marks_are_where_the_horizontal_joints_reverse() {
    // The page marks every `reversal_spacing_deg` from 0; the joints' command velocities change
    // sign there, at the reference plate's angle around the circle's centre.
    let scenario = CircleScenario { circle_period: 0.5, ..CircleScenario::paper() };
    let run = scenario.run(stiction::Method::Pid).expect("the circle runs");
    let record = &run.record;
    let spacing = ok(&circle(json!({ "circle_period_s": 0.5 })))["reversal_spacing_deg"]
        .as_f64()
        .expect("a spacing");
    let mut reversals = 0;
    for joint in 0..3 {
        let velocity: Vec<f64> = record.joint_reference_velocity.iter().map(|v| v[joint]).collect();
        for i in 1..velocity.len() {
            if record.time[i] < scenario.measure_from() || velocity[i - 1] * velocity[i] >= 0.0 {
                continue;
            }
            let plate = record.plate.iter().min_by(|a, b| {
                (a.time - record.time[i]).abs().total_cmp(&(b.time - record.time[i]).abs())
            });
            // The circle's centre is on the vertical axis (the home pose's x = y = 0).
            let p = plate.expect("plate samples").reference;
            let angle = p.y.atan2(p.x).to_degrees().rem_euclid(360.0);
            // Within the angle the plate turns in one 8 ms host period (5.8 degrees at 0.5 s).
            let off = stiction::simulation::distance_to_multiple(angle, spacing);
            assert!(off <= 6.0, "joint {joint} reverses at {angle:.1} deg");
            reversals += 1;
        }
    }
    assert!(reversals >= 6, "{reversals} reversals in the measured revolution");
}

/// Every method the page lists is a key the binding reads (the LuGre observer's, once
/// `lugre-observer` on the page and `lu-gre-observer` in the binding, was refused).
#[test]
fn every_method_of_the_page_is_a_key_of_the_binding() {
    let page = include_str!("../static/app.js");
    let list = page.split("const METHODS = [").nth(1).and_then(|rest| rest.split("];").next());
    let keys: Vec<&str> = list
        .expect("the page's METHODS list")
        .lines()
        .filter_map(|line| line.trim().strip_prefix("[\"")?.split('"').next())
        .collect();
    assert!(keys.len() >= 7, "{keys:?}");
    let request: stiction_web::Request =
        serde_json::from_value(json!({ "path": "circle", "methods": keys })).expect("a request");
    assert_eq!(request.methods().expect("every key read").len(), keys.len());
}
