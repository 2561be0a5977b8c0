//! The circle's time series as CSV: the header, one row per tick of each run, every value the
//! record's to the bit; and the example's `--csv`.

mod common;

use stiction::simulation::{Record, time_series_header, write_time_series};
use stiction::{CircleScenario, Method};

/// A short circle (0.5 s per revolution: 1.5 s, 1500 ticks) under the PID.
fn record() -> Record {
    let scenario = CircleScenario { circle_period: 0.5, ..CircleScenario::paper() };
    scenario.run(Method::Pid).unwrap().record
}

fn cells(text: &[u8]) -> (Vec<String>, Vec<Vec<String>>) {
    let mut reader = csv::Reader::from_reader(text);
    let header = reader.headers().unwrap().iter().map(str::to_owned).collect();
    let rows = reader.records().map(|r| r.unwrap().iter().map(str::to_owned).collect()).collect();
    (header, rows)
}

#[test]
fn the_time_series_holds_every_tick_of_every_run_as_recorded() {
    let record = record();
    let mut text = Vec::new();
    write_time_series(&mut text, [("PID", &record), ("again", &record)]).unwrap();
    let (header, rows) = cells(&text);

    assert_eq!(header, time_series_header());
    assert_eq!(header.len(), 2 + 6 * 10);
    assert_eq!(&header[..4], ["method", "time_s", "j0_reference_m", "j0_reference_velocity_m_s"]);
    assert_eq!(header.last().unwrap(), "j5_friction_n");
    for name in [
        "j3_measured_position_m",
        "j3_velocity_estimate_m_s",
        "j3_command_a",
        "j3_p_a",
        "j3_i_a",
        "j3_d_a",
    ] {
        assert!(header.iter().any(|h| h == name), "{name}");
    }
    let ticks = record.time.len();
    assert_eq!(ticks, 1500);
    assert_eq!(rows.len(), 2 * ticks);

    let series: [&[[f64; 6]]; 10] = [
        &record.joint_reference,
        &record.joint_reference_velocity,
        &record.joint_measured,
        &record.joint_velocity,
        &record.joint_command,
        &record.joint_proportional,
        &record.joint_integral,
        &record.joint_derivative,
        &record.joint_feedforward,
        &record.joint_friction,
    ];
    let value = |cell: &str| cell.parse::<f64>().unwrap().to_bits();
    for (k, row) in rows.iter().enumerate() {
        let tick = k % ticks;
        assert_eq!(row[0], if k < ticks { "PID" } else { "again" });
        assert_eq!(value(&row[1]), record.time[tick].to_bits());
        for joint in 0..6 {
            for (s, values) in series.iter().enumerate() {
                let cell = &row[2 + joint * 10 + s];
                assert_eq!(
                    value(cell),
                    values[tick][joint].to_bits(),
                    "{}",
                    header[2 + joint * 10 + s]
                );
            }
        }
    }
}

#[test]
fn the_recorded_terms_and_friction_are_the_loop_s() {
    let record = record();
    let limit = stiction::plants::ActuatorConfig::<f64>::paper().current_limit;
    let mut moving_friction = 0.0_f64;
    for tick in 0..record.time.len() {
        for joint in 0..6 {
            let sum = record.joint_proportional[tick][joint]
                + record.joint_integral[tick][joint]
                + record.joint_derivative[tick][joint]
                + record.joint_feedforward[tick][joint];
            // Below the current limit the command is the sum of the terms (rounding: 1e-12 A
            // against commands of about 0.5 A).
            if sum.abs() < limit {
                approx::assert_abs_diff_eq!(
                    record.joint_command[tick][joint],
                    sum,
                    epsilon = 1e-12
                );
            }
            let friction = record.joint_friction[tick][joint];
            // The preset Stribeck map at F_c = 0.4 N: F_s = 0.6 N, F_v = 0.16 N s/m, so the mean
            // friction over a tick is within F_s + F_v |v| (the circle stays below 10 mm/s; 1e-9 N
            // for the momentum balance's rounding).
            assert!(friction.abs() <= 0.6 + 0.16 * 0.01 + 1e-9, "tick {tick} joint {joint}");
            if record.joint_velocity[tick][joint].abs() > 1e-3 {
                moving_friction = moving_friction.max(friction.abs());
            }
        }
    }
    // Sliding, the friction is at least the Coulomb level.
    assert!(moving_friction >= 0.4, "{moving_friction}");
}

#[test]
fn circle_writes_its_csv_and_rejects_a_path_it_cannot_create() {
    let folder = common::scratch("csv");
    std::fs::create_dir_all(&folder).unwrap();
    let out = folder.to_str().unwrap();
    let bad = folder.join("no-such-folder").join("run.csv");
    let outcome = common::run("circle", &["--out", out, "--csv", bad.to_str().unwrap()]);
    assert!(!outcome.status.success());
    let lines: Vec<&str> = outcome.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{:?}", outcome.stderr);
    assert!(lines[0].starts_with("error: --csv: "), "{}", lines[0]);

    let path = folder.join("run.csv");
    let outcome =
        common::run("circle", &["--out", out, "--period", "0.5", "--csv", path.to_str().unwrap()]);
    assert!(outcome.status.success(), "{}", outcome.stderr);
    assert!(outcome.stdout.contains(&format!("wrote {}", path.display())), "{}", outcome.stdout);
    let (header, rows) = cells(&std::fs::read(&path).unwrap());
    assert_eq!(header, time_series_header());
    // Both laws, 1.5 s at 1 kHz each.
    assert_eq!(rows.len(), 2 * 1500);
    assert_eq!(rows[0][0], "PID");
    assert_eq!(rows.last().unwrap()[0], "reversed");
}
