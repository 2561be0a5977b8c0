//! The identification experiment: its validated configuration, its timeline and CSV export, and
//! its recording (and a sum of sines) on the built-in plant.

use approx::assert_relative_eq;
use stiction::MeasuredLog;
use stiction::controllers::{ErrorKind, Period};
use stiction::identification::{
    AxisSimulation, Experiment, ExperimentConfig, MAX_SPEEDS, RecordError, Segment, SumOfSines,
};
use stiction::paper::paper_simulation;
use stiction::plants::{Friction, PositionSensorConfig, StribeckConfig};
use stiction::simulation::Rates;
use stiction::trajectories::Trajectory;

/// A short experiment for tests: 2 mm moves at 0.5, 1.7, 5.8 and 20 mm/s.
fn short() -> ExperimentConfig {
    ExperimentConfig {
        start: -1e-3,
        stroke: 2e-3,
        min_speed: 5e-4,
        max_speed: 2e-2,
        speeds: 4,
        acceleration: 5.0,
        dwell: 0.3,
        ramp_rate: 1.0,
        ramp_peak: 1.2,
        breakaway_travel: 20e-6,
    }
}

/// The axis identified here: Stribeck F_c = 0.4 N, F_s = 0.6 N, v_s = 1 mm/s, viscous 2 N s/m.
fn friction() -> Friction<f64> {
    let config = StribeckConfig {
        coulomb: 0.4,
        stiction: 0.6,
        stribeck_velocity: 1e-3,
        exponent: 2.0,
        viscous: 2.0,
    };
    config.build().unwrap().into()
}

#[test]
fn every_invalid_parameter_is_named() {
    let base = short();
    let cases: Vec<(ExperimentConfig, &str, ErrorKind)> = vec![
        (ExperimentConfig { start: f64::NAN, ..base }, "start", ErrorKind::NotFinite),
        (ExperimentConfig { stroke: 0.0, ..base }, "stroke", ErrorKind::NotPositive),
        (ExperimentConfig { min_speed: -1e-3, ..base }, "min_speed", ErrorKind::NotPositive),
        (ExperimentConfig { min_speed: 1e-320, ..base }, "min_speed", ErrorKind::Overflow),
        (
            ExperimentConfig { max_speed: 1e-4, ..base },
            "max_speed",
            ErrorKind::BelowOther { other: "min_speed" },
        ),
        (ExperimentConfig { max_speed: f64::INFINITY, ..base }, "max_speed", ErrorKind::NotFinite),
        (ExperimentConfig { speeds: 1, ..base }, "speeds", ErrorKind::TooSmall { minimum: 2.0 }),
        (
            ExperimentConfig { speeds: MAX_SPEEDS + 1, ..base },
            "speeds",
            ErrorKind::TooLarge { maximum: MAX_SPEEDS as f64 },
        ),
        (ExperimentConfig { acceleration: 0.0, ..base }, "acceleration", ErrorKind::NotPositive),
        // 20 mm/s at 0.1 m/s² takes 4 mm to reach and leave: the stroke must be 8 mm.
        (
            ExperimentConfig { acceleration: 0.1, ..base },
            "stroke",
            ErrorKind::TooSmall { minimum: 2.0 * 2e-2 * 2e-2 / 0.1 },
        ),
        (ExperimentConfig { dwell: -1.0, ..base }, "dwell", ErrorKind::Negative),
        (ExperimentConfig { ramp_rate: 0.0, ..base }, "ramp_rate", ErrorKind::NotPositive),
        (ExperimentConfig { ramp_peak: f64::NAN, ..base }, "ramp_peak", ErrorKind::NotFinite),
        (ExperimentConfig { breakaway_travel: 0.0, ..base }, "breakaway_travel", {
            ErrorKind::NotPositive
        }),
    ];
    for (config, parameter, kind) in cases {
        let error = Experiment::new(config).unwrap_err();
        assert_eq!((error.parameter, error.kind), (parameter, kind), "{config:?}");
    }
    // One speed is fine when there is only one.
    let single = ExperimentConfig { speeds: 1, max_speed: base.min_speed, ..base };
    assert_eq!(Experiment::new(single).unwrap().speeds(), [5e-4]);
    assert!(Experiment::new(ExperimentConfig::paper_axis()).is_ok());
}

#[test]
fn the_timeline_ramps_at_rest_then_moves_both_ways_at_log_spaced_speeds() {
    let experiment = Experiment::new(short()).unwrap();
    let speeds = experiment.speeds();
    assert_eq!(speeds.len(), 4);
    assert_eq!((speeds[0], speeds[3]), (5e-4, 2e-2));
    for pair in speeds.windows(2) {
        // Log-spaced: a constant ratio, 40^(1/3); rounding of the powers only.
        assert_relative_eq!(pair[1] / pair[0], 40f64.cbrt(), max_relative = 1e-12);
    }
    // Dwell, ramp up (1.2 s), dwell, ramp down, dwell, then per speed a move each way
    // (2 mm / v + v / a) with a dwell after each.
    let moves: f64 = speeds.iter().map(|v| 2.0 * (2e-3 / v + v / 5.0)).sum();
    assert_relative_eq!(
        experiment.duration(),
        0.3 * 3.0 + 2.4 + moves + 8.0 * 0.3,
        max_relative = 1e-12
    );

    let h = Period::new(1e-3).unwrap();
    let samples: Vec<_> = experiment.samples(h).collect();
    assert_eq!(samples.len(), (experiment.duration() / 1e-3).floor() as usize + 1);
    // The ramps: the reference holds at the start while the current rises to ±1.2 A at 1 A/s.
    for (segment, sign) in [(Segment::RampPositive, 1.0), (Segment::RampNegative, -1.0)] {
        let ramp: Vec<_> = samples.iter().filter(|s| s.segment == segment).collect();
        assert!((1199..=1201).contains(&ramp.len()), "{}", ramp.len());
        let t0 = ramp[0].time;
        for s in &ramp {
            assert_eq!(s.reference.position, -1e-3);
            assert_eq!(s.reference.velocity, 0.0);
            // 1 A/s from the segment's start, which lies within one 1 ms sample before the
            // first sample: the current leads `t - t0` by 0 to 1 mA (1e-12 for rounding).
            let lead = sign * s.ramp_current - (s.time - t0).min(1.2);
            assert!((-1e-12..=1e-3 + 1e-12).contains(&lead), "{lead}");
        }
    }
    assert!(samples.iter().filter(|s| !s.segment.is_ramp()).all(|s| s.ramp_current == 0.0));
    // Each speed cruises both ways, and the moves span the stroke.
    for &v in &speeds {
        for direction in [1.0, -1.0] {
            assert!(
                samples.iter().any(|s| (s.reference.velocity - direction * v).abs() < 1e-12),
                "{v} {direction}"
            );
        }
    }
    let top = samples.iter().map(|s| s.reference.position).fold(f64::MIN, f64::max);
    assert_eq!(top, 1e-3);
    assert!(
        samples
            .iter()
            .filter(|s| s.segment == Segment::MovePositive)
            .all(|s| s.reference.velocity >= 0.0)
    );
    assert!(
        samples
            .iter()
            .filter(|s| s.segment == Segment::MoveNegative)
            .all(|s| s.reference.velocity <= 0.0)
    );
    assert_eq!(experiment.sample(experiment.duration() + 1.0).reference.position, -1e-3);
}

#[test]
fn the_experiment_exports_its_samples_as_csv() {
    let experiment = Experiment::new(short()).unwrap();
    let h = Period::new(2e-3).unwrap();
    let mut text = Vec::new();
    experiment.write_csv(h, &mut text).unwrap();
    let mut reader = csv::Reader::from_reader(text.as_slice());
    let header: Vec<String> = reader.headers().unwrap().iter().map(str::to_owned).collect();
    assert_eq!(
        header,
        ["time_s", "segment", "reference_m", "reference_velocity_m_s", "current_ramp_a"]
    );
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let samples: Vec<_> = experiment.samples(h).collect();
    assert_eq!(rows.len(), samples.len());
    for (row, s) in rows.iter().zip(&samples) {
        let number = |i: usize| row[i].parse::<f64>().unwrap();
        assert_eq!(number(0), s.time);
        assert_eq!(&row[1], s.segment.label());
        assert_eq!(number(2), s.reference.position);
        assert_eq!(number(3), s.reference.velocity);
        assert_eq!(number(4), s.ramp_current);
    }
    let labels: std::collections::BTreeSet<&str> = rows.iter().map(|r| r.get(1).unwrap()).collect();
    assert_eq!(
        labels.into_iter().collect::<Vec<_>>(),
        ["dwell", "move+", "move-", "ramp+", "ramp-"]
    );
}

fn simulation(sensor: PositionSensorConfig<f64>) -> AxisSimulation {
    paper_simulation(friction(), sensor)
}

#[test]
fn the_recorded_experiment_moves_both_ways_and_the_ramps_break_away() {
    check_recording(short());
}

#[test]
fn the_paper_axis_s_experiment_records_as_well() {
    check_recording(ExperimentConfig::paper_axis());
}

fn check_recording(config: ExperimentConfig) {
    let experiment = Experiment::new(config).unwrap();
    let sensor =
        PositionSensorConfig { resolution: 5e-6, noise_std: 1e-6, delayed: false, seed: 7 };
    let log = simulation(sensor).record_experiment(&experiment).unwrap();
    assert_eq!(log.rows(), (experiment.duration() / 1e-3).floor() as usize + 1);
    // The times are k h: their steps are h to rounding.
    assert_relative_eq!(log.median_period(), 1e-3, max_relative = 1e-9);
    let velocity = log.velocity().unwrap();

    // The breakaway: in each ramp the axis sticks until K_t |i| passes F_s = 0.6 N, i.e.
    // |i| = 0.75 A, and slides from the first period after. The ramp rises `ramp_rate h` per
    // period, so the current of the first moving row is within that of 0.75 A.
    for (segment, sign) in [(Segment::RampPositive, 1.0), (Segment::RampNegative, -1.0)] {
        let rows: Vec<usize> = (0..log.rows())
            .filter(|&k| experiment.sample(log.time()[k]).segment == segment)
            .collect();
        let first_moving = rows
            .iter()
            .copied()
            .find(|&k| log.current()[k].abs() > 0.1 && velocity[k + 1] != 0.0)
            .expect("the axis breaks away");
        let current = log.current()[first_moving];
        assert!(current * sign > 0.0);
        approx::assert_abs_diff_eq!(current.abs(), 0.75, epsilon = config.ramp_rate * 1e-3);
        // Until then the axis stood still under the open-loop ramp.
        let start = rows[0];
        assert!(velocity[start + 10..=first_moving].iter().all(|&v| v == 0.0));
        // Once it has moved 20 µm the PID holds it again: 100 ms after the breakaway the
        // current is no longer the ramp's.
        let later = first_moving + 100;
        assert!(rows.contains(&later));
        let ramp = experiment.sample(log.time()[later]).ramp_current;
        assert!((log.current()[later] - ramp).abs() > 1e-3, "{}", log.current()[later]);
    }

    // Both ways at every speed: over each move and the dwell after it the axis travels the
    // stroke in the move's direction, to within the friction deflection of the 20 Hz loop
    // (F_s over its stiffness K_t K_P: 0.6 N / 1737 N/m = 0.35 mm) that its integrator has not
    // yet worked off; and it goes the move's way through the cruise: over the middle half of
    // the cruise its mean velocity has the move's sign and half to 1.5 times its speed (at the
    // slow speeds it sticks and slips, at the fast ones the loop is still settling; a stuck or
    // reversed axis would fail).
    let times = log.time();
    let row_at = |t: f64| times.partition_point(|&x| x < t).min(log.rows() - 1);
    for &speed in &experiment.speeds() {
        for (segment, sign) in [(Segment::MovePositive, 1.0), (Segment::MoveNegative, -1.0)] {
            let rows: Vec<usize> = (0..log.rows())
                .filter(|&k| {
                    let s = experiment.sample(times[k]);
                    s.segment == segment && (s.reference.velocity - sign * speed).abs() < 1e-12
                })
                .collect();
            let (first, last) = (rows[0], rows[rows.len() - 1]);
            let braking = speed / config.acceleration;
            let settled = row_at(times[last] + braking + config.dwell - 1e-3); // the dwell's end
            let start = row_at(times[first] - braking); // the acceleration before the cruise
            let travel = log.position()[settled] - log.position()[start];
            assert!((travel - sign * config.stroke).abs() < 0.35e-3, "{speed} {sign}: {travel}");
            let (a, b) = (rows[rows.len() / 4], rows[3 * rows.len() / 4]);
            let mean = (log.position()[b] - log.position()[a]) / (times[b] - times[a]);
            assert!((0.5..1.5).contains(&(mean / (sign * speed))), "{speed} {sign}: {mean}");
        }
    }

    // A simulated log round-trips through its CSV.
    let mut text = Vec::new();
    log.write_csv(&mut text).unwrap();
    assert_eq!(MeasuredLog::read(text.as_slice(), 2).unwrap(), log);
}

#[test]
fn a_sum_of_sines_under_the_pid_moves_both_ways_over_a_range_of_speeds() {
    let sines = SumOfSines::paper_axis();
    let log = simulation(PositionSensorConfig::ideal()).record(&sines, 20.0).unwrap();
    assert_eq!(log.rows(), 20_001);
    let velocity = log.velocity().unwrap();
    let fastest = velocity.iter().copied().fold(f64::MIN, f64::max);
    let slowest = velocity.iter().copied().fold(f64::MAX, f64::min);
    // Both ways, faster than the 1 mm/s Stribeck velocity (the reference peaks near 8 mm/s).
    assert!(fastest > 5e-3 && slowest < -5e-3, "{fastest} {slowest}");
    // It follows the reference: within the friction deflection (0.35 mm at F_s over the 20 Hz
    // loop's stiffness).
    for (k, &t) in log.time().iter().enumerate() {
        assert!((log.position()[k] - sines.sample(t).position).abs() < 0.35e-3, "{t}");
    }
    let error = SumOfSines::new(0.0, &[(1e-3, 0.0)]).unwrap_err();
    assert_eq!(error.parameter, "period");
    assert_eq!(Rates::MAX_TICKS, 600_000);
    let error = simulation(PositionSensorConfig::ideal()).record(&sines, 601.0).unwrap_err();
    assert!(matches!(error, RecordError::Config(e) if e.parameter == "duration"));
    let bad = PositionSensorConfig { resolution: -1e-6, ..PositionSensorConfig::ideal() };
    let error = simulation(bad).record(&sines, 1.0).unwrap_err();
    assert!(matches!(error, RecordError::Config(e) if e.parameter == "resolution"), "{error}");
}
