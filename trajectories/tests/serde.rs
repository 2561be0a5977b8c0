//! Configuration files (feature `serde`): motion limits, the sine and circle builders, the
//! profile, polynomial and synchronised configurations and sequences survive a round trip
//! through TOML and JSON exactly, and a bad file is rejected with the parameter named (by its
//! place in the file for an entry of a list).

use nalgebra::Vector3;
use proptest::prelude::*;
use stiction_testkit::files::{rejection, round_trip};
use stiction_testkit::floats::moderate;
use stiction_trajectories::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn motion_limits_round_trip(v in moderate(), a in moderate(),
                                j in prop::option::of(moderate())) {
        let limits = MotionLimits { jerk: j, ..MotionLimits::new(v, a) };
        prop_assert!(Profile::new(0.0, 1.0, limits).is_ok());
        let toml = round_trip(&limits);
        prop_assert_eq!(toml.contains("jerk_m_s3"), j.is_some());
    }

    #[test]
    fn sine_builder_round_trips(amplitude in -1.0..1.0, period in 1e-3..1e3, offset in -1.0..1.0,
                                phase in -10.0..10.0, ramp in prop::option::of(0.0..10.0)) {
        let mut builder = Sine::builder(amplitude, period).offset(offset).phase(phase);
        if let Some(ramp) = ramp {
            builder = builder.ramp_time(ramp).accept_velocity_step();
        }
        round_trip(&builder);
    }

    #[test]
    fn circle_builder_round_trips(centre in prop::array::uniform3(-1.0..1.0), radius in 1e-6..1.0,
                                  period in 1e-3..1e3, start in -10.0..10.0, ramp in 1e-3..10.0,
                                  tilt in -3.0..3.0f64, clockwise in any::<bool>()) {
        let (u, v) = (Vector3::x(), Vector3::new(0.0, tilt.cos(), tilt.sin()));
        let mut builder = Circle::builder(Vector3::from(centre), radius, period)
            .start_angle(start)
            .ramp_time(ramp)
            .plane(u, v);
        if clockwise {
            builder = builder.clockwise();
        }
        prop_assert!(builder.build().is_ok());
        round_trip(&builder);
    }

    #[test]
    fn profile_configs_round_trip(start in -1.0..1.0, end in -1.0..1.0, stretch in 1.0..10.0,
                                  timed in any::<bool>(), jerk in prop::option::of(1.0..1e3)) {
        let limits = MotionLimits { jerk, ..MotionLimits::new(0.5, 2.0) };
        let fastest: f64 = Profile::new(start, end, limits).unwrap().duration().unwrap();
        let duration = timed.then_some(fastest.max(1e-3) * stretch);
        let config = ProfileConfig { start, end, limits, duration };
        prop_assert!(config.build().is_ok());
        let toml = round_trip(&config);
        prop_assert_eq!(toml.contains("duration_s"), timed);
    }

    #[test]
    fn polynomial_configs_round_trip(kind in 0..3, x in prop::array::uniform6(-1.0..1.0),
                                     duration in 1e-2..10.0) {
        let [x0, v0, a0, x1, v1, a1] = x;
        let config = match kind {
            0 => PolynomialConfig::Cubic { x0, v0, x1, v1, duration },
            1 => {
                let start = Sample { position: x0, velocity: v0, acceleration: a0 };
                let end = Sample { position: x1, velocity: v1, acceleration: a1 };
                PolynomialConfig::Quintic { start, end, duration }
            }
            _ => PolynomialConfig::MinimumJerk { x0, x1, duration },
        };
        prop_assert!(config.build().is_ok());
        round_trip(&config);
    }

    #[test]
    fn synchronized_configs_round_trip(start in prop::array::uniform3(-1.0..1.0),
                                       end in prop::array::uniform3(-1.0..1.0),
                                       per_axis in any::<bool>(), timed in any::<bool>()) {
        let one = MotionLimits::new(0.5, 2.0);
        let limits = if per_axis {
            AxisLimits::PerAxis([one, one.with_jerk(50.0), MotionLimits::new(0.1, 1.0)])
        } else {
            AxisLimits::All(one)
        };
        let (start, end) = (Vector3::from(start), Vector3::from(end));
        let config = SynchronizedConfig { start, end, limits, duration: timed.then_some(100.0) };
        prop_assert!(config.build().is_ok());
        round_trip(&config);
    }

    #[test]
    fn sequences_round_trip(targets in prop::collection::vec(prop::array::uniform3(-1.0..1.0), 0..6),
                            durations in prop::collection::vec(1e-3..1.0, 6)) {
        // Each target in turn as a cubic, a minimum-jerk and a limited move, then a rest; on a
        // scalar axis (its x) and in space.
        let shape = |i: usize| match i % 3 {
            0 => Shape::Cubic { duration: durations[i] },
            1 => Shape::MinimumJerk { duration: durations[i] },
            _ => Shape::Limited(MotionLimits::new(0.5, 2.0).with_jerk(50.0)),
        };
        let mut scalar: Sequence<f64, 12> = Sequence::new(0.5).unwrap();
        let mut space: Sequence<Vector3<f64>, 12> = Sequence::new(Vector3::zeros()).unwrap();
        for (i, &target) in targets.iter().enumerate() {
            scalar = scalar.move_to(target[0], shape(i)).unwrap().dwell(durations[i]).unwrap();
            let target = Vector3::from(target);
            space = space.move_to(target, shape(i)).unwrap().dwell(durations[i]).unwrap();
        }
        round_trip(&scalar);
        round_trip(&space);
    }
}

/// The paper's circle, as a user writes it.
const CIRCLE: &str = "centre_m = [0.0, 0.0, 0.04]\nradius_m = 1.5e-3\nperiod_s = 2.0\n\
                      start_angle_rad = 0.0\nramp_time_s = 2.0\nplane_u = [1.0, 0.0, 0.0]\n\
                      plane_v = [0.0, 1.0, 0.0]\nclockwise = false\naccept_velocity_step = false\n";

#[test]
fn reads_the_papers_circle_in_f64_and_f32() {
    let read: CircleBuilder<f64> = toml::from_str(CIRCLE).unwrap();
    assert_eq!(read, Circle::builder(Vector3::new(0.0, 0.0, 0.04), 1.5e-3, 2.0));
    let read: CircleBuilder<f32> = toml::from_str(CIRCLE).unwrap();
    assert_eq!(read, Circle::builder(Vector3::new(0.0, 0.0, 0.04), 1.5e-3, 2.0));
    round_trip(&read);
}

#[test]
fn an_invalid_value_is_rejected_naming_the_parameter() {
    let message =
        rejection::<CircleBuilder<f64>>(&CIRCLE.replace("radius_m = 1.5e-3", "radius_m = -1.5e-3"));
    assert!(message.contains("invalid `radius`: must be greater than zero"), "{message}");

    let skewed = CIRCLE.replace("plane_v = [0.0, 1.0, 0.0]", "plane_v = [1.0, 1.0, 0.0]");
    let message = rejection::<CircleBuilder<f64>>(&skewed);
    assert!(message.contains("invalid `plane`: the plane axes must be orthonormal"), "{message}");

    let message =
        rejection::<CircleBuilder<f64>>(&CIRCLE.replace("ramp_time_s = 2.0", "ramp_time_s = 0.0"));
    assert!(message.contains("invalid `ramp_time`: zero makes the velocity jump"), "{message}");

    let limits = "velocity_m_s = 0.01\nacceleration_m_s2 = 0.0\n";
    let message = rejection::<MotionLimits<f64>>(limits);
    assert!(message.contains("invalid `acceleration`: must be greater than zero"), "{message}");

    let sine = "amplitude_m = 1e-3\nperiod_s = -1.0\noffset_m = 0.0\nphase_rad = 0.0\n\
                ramp_time_s = 1.0\naccept_velocity_step = false\n";
    let message = rejection::<SineBuilder<f64>>(sine);
    assert!(message.contains("invalid `period`: must be greater than zero"), "{message}");
}

#[test]
fn an_unknown_key_or_a_wrong_unit_is_rejected() {
    let message = rejection::<CircleBuilder<f64>>(&CIRCLE.replace("radius_m", "radius_mm"));
    assert!(message.contains("unknown field `radius_mm`"), "{message}");
    let message = rejection::<CircleBuilder<f64>>(&format!("{CIRCLE}direction = -1.0\n"));
    assert!(message.contains("unknown field `direction`"), "{message}");
    let message = rejection::<MotionLimits<f64>>("velocity_mm_s = 10.0\nacceleration_m_s2 = 1.0\n");
    assert!(message.contains("unknown field `velocity_mm_s`"), "{message}");
    let short = CIRCLE.replace("[0.0, 0.0, 0.04]", "[0.0, 0.04]");
    assert!(toml::from_str::<CircleBuilder<f64>>(&short).is_err());
}

/// Each file must be rejected by `C` with a message containing its expected text.
fn each_rejected<C: serde::de::DeserializeOwned + core::fmt::Debug>(files: &[(String, &str)]) {
    for (file, expected) in files {
        let message = rejection::<C>(file);
        assert!(message.contains(expected), "{file}\n{message}");
    }
}

#[test]
fn reads_a_profile_and_rejects_its_bad_keys_and_values() {
    let file =
        "start_m = 0.0\nend_m = 0.01\nlimits = { velocity_m_s = 0.05, acceleration_m_s2 = 1.0 }\n";
    let config: ProfileConfig<f64> = toml::from_str(file).unwrap();
    assert_eq!(
        config.build().unwrap(),
        Profile::new(0.0, 0.01, MotionLimits::new(0.05, 1.0)).unwrap()
    );
    each_rejected::<ProfileConfig<f64>>(&[
        (format!("{file}duration_s = 0.1\n"), "invalid `duration`: is shorter than the 0.2"),
        (format!("{file}duration_s = -1.0\n"), "invalid `duration`: must be greater than zero"),
        (file.replace("end_m = 0.01", "end_m = nan"), "invalid `end`: must be a finite number"),
        (file.replace("0.05", "0.0"), "invalid `velocity`: must be greater than zero"),
        (file.replace("start_m = 0.0\n", ""), "missing field `start_m`"),
        (format!("{file}duration_ms = 100.0\n"), "unknown field `duration_ms`"),
    ]);
}

#[test]
fn reads_each_polynomial_and_rejects_its_bad_keys_and_values() {
    let cubic = "kind = \"cubic\"\nx0_m = 0.0\nv0_m_s = 0.01\nx1_m = 1e-3\nv1_m_s = 0.0\nduration_s = 0.3\n";
    let quintic = "kind = \"quintic\"\nduration_s = 0.3\nstart = { position_m = 0.0, velocity_m_s = 0.01 }\n\
                   end = { position_m = 1e-3 }\n";
    let minimum_jerk = "kind = \"minimum_jerk\"\nx0_m = 0.0\nx1_m = 1e-3\nduration_s = 0.3\n";
    let read = |file| toml::from_str::<PolynomialConfig<f64>>(file).unwrap().build().unwrap();
    assert_eq!(read(cubic), Polynomial::cubic(0.0, 0.01, 1e-3, 0.0, 0.3).unwrap());
    let start = Sample { velocity: 0.01, ..Sample::rest(0.0) };
    assert_eq!(read(quintic), Polynomial::quintic(start, Sample::rest(1e-3), 0.3).unwrap());
    assert_eq!(read(minimum_jerk), Polynomial::minimum_jerk(0.0, 1e-3, 0.3).unwrap());
    each_rejected::<PolynomialConfig<f64>>(&[
        (cubic.replace("x0_m = 0.0", "x0_m = nan"), "invalid `x0`: must be a finite number"),
        (cubic.replace("v0_m_s = 0.01", "v0_m_s = inf"), "invalid `v0`: must be a finite number"),
        (cubic.replace("x1_m = 1e-3", "x1_m = nan"), "invalid `x1`: must be a finite number"),
        (cubic.replace("v1_m_s = 0.0", "v1_m_s = -inf"), "invalid `v1`: must be a finite number"),
        (cubic.replace("0.3", "-0.3"), "invalid `duration`: must be greater than zero"),
        (cubic.replace("v0_m_s = 0.01\n", ""), "missing field `v0_m_s`"),
        (
            quintic.replace("velocity_m_s = 0.01", "acceleration_m_s2 = nan"),
            "invalid `start.acceleration`: must be a finite number",
        ),
        (
            quintic.replace("position_m = 1e-3", "position_m = 1e-3, velocity_m_s = nan"),
            "invalid `end.velocity`: must be a finite number",
        ),
        (quintic.replace("0.3", "0.0"), "invalid `duration`: must be greater than zero"),
        (
            quintic.replace("end = { position_m = 1e-3 }", "end = { velocity_m_s = 0.0 }"),
            "missing field `position_m`",
        ),
        (
            quintic.replace("{ position_m = 1e-3 }", "{ position_m = 1e-3, jerk_m_s3 = 0.0 }"),
            "unknown field `jerk_m_s3`",
        ),
        (quintic.replace("end = { position_m = 1e-3 }\n", ""), "missing field `end`"),
        (format!("{quintic}x0_m = 0.0\n"), "unknown field `x0_m`"),
        (
            minimum_jerk.replace("x1_m = 1e-3", "x1_m = nan"),
            "invalid `x1`: must be a finite number",
        ),
        (format!("{minimum_jerk}v0_m_s = 0.0\n"), "unknown field `v0_m_s`"),
        (minimum_jerk.replace("duration_s = 0.3\n", ""), "missing field `duration_s`"),
        (minimum_jerk.replace("minimum_jerk", "septic"), "unknown variant `septic`"),
        (minimum_jerk.replace("kind = \"minimum_jerk\"\n", ""), "missing field `kind`"),
    ]);
}

/// Out 2 mm, rest, back 3 mm within limits, in a file.
const SEQUENCE: &str = "start_m = 0.0\n\
    [[segments]]\nmove_to_m = 2e-3\nshape = { minimum_jerk_s = 0.5 }\n\
    [[segments]]\ndwell_s = 0.2\n\
    [[segments]]\nmove_to_m = -1e-3\nshape = { limits = { velocity_m_s = 0.05, acceleration_m_s2 = 1.0 } }\n";

#[test]
fn reads_a_sequence_and_rejects_its_bad_keys_and_values() {
    let read: Sequence<f64, 4> = toml::from_str(SEQUENCE).unwrap();
    let limits = MotionLimits::new(0.05, 1.0);
    let built = Sequence::new(0.0).unwrap();
    let built = built.move_to(2e-3, Shape::MinimumJerk { duration: 0.5 }).unwrap();
    let built = built.dwell(0.2).unwrap().move_to(-1e-3, Shape::Limited(limits)).unwrap();
    assert_eq!(read, built);
    // The segments may come before the start.
    let read: Sequence<f64, 4> =
        toml::from_str("segments = [{ dwell_s = 0.2 }]\nstart_m = 1.0\n").unwrap();
    assert_eq!(read, Sequence::new(1.0).unwrap().dwell(0.2).unwrap());
    // Three segments do not fit in two.
    each_rejected::<Sequence<f64, 2>>(&[(SEQUENCE.to_owned(), "invalid `segments`: ")]);
    each_rejected::<Sequence<f64, 4>>(&[
        (
            SEQUENCE.replace("start_m = 0.0", "start_m = nan"),
            "invalid `start`: must be a finite number",
        ),
        (
            SEQUENCE.replace("dwell_s = 0.2", "dwell_s = -0.2"),
            "invalid `segments[1].duration`: must not be negative",
        ),
        (SEQUENCE.replace("2e-3", "nan"), "invalid `segments[0].target`: must be a finite number"),
        (SEQUENCE.replace("2e-3", "1.7e308"), "invalid `segments[0].target`"),
        (
            SEQUENCE.replace("0.5", "0.0"),
            "invalid `segments[0].duration`: must be greater than zero",
        ),
        (
            SEQUENCE.replace("0.05", "0.0"),
            "invalid `segments[2].velocity`: must be greater than zero",
        ),
        (
            SEQUENCE
                .replace("acceleration_m_s2 = 1.0", "acceleration_m_s2 = 1.0, jerk_m_s3 = -1.0"),
            "invalid `segments[2].jerk`: must be greater than zero",
        ),
        (SEQUENCE.replace("minimum_jerk_s", "septic_s"), "unknown variant `septic_s`"),
        (
            SEQUENCE.replace("shape = { minimum_jerk_s = 0.5 }\n", ""),
            "a move (`move_to_m` with a `shape`)",
        ),
        (
            SEQUENCE.replace("dwell_s = 0.2", "dwell_s = 0.2\nshape = { cubic_s = 1.0 }"),
            "or a rest (`dwell_s` alone)",
        ),
        (SEQUENCE.replace("dwell_s = 0.2", "wait_s = 0.2"), "unknown field `wait_s`"),
        (SEQUENCE.replace("start_m = 0.0\n", ""), "missing field `start_m`"),
        (format!("duration_s = 1.0\n{SEQUENCE}"), "unknown field `duration_s`"),
        (SEQUENCE.replace("2e-3", "[2e-3, 0.0, 0.0]"), "invalid type: sequence"),
    ]);
    // A point in space has three coordinates.
    let space = SEQUENCE.replace("0.0\n", "[0.0, 0.0, 0.1]\n").replace("2e-3", "[2e-3, 0.0, 0.1]");
    let space = space.replace("-1e-3", "[-1e-3, 0.0, 0.1]");
    let read: Sequence<Vector3<f64>, 4> = toml::from_str(&space).unwrap();
    assert_eq!(read.end(), Vector3::new(-1e-3, 0.0, 0.1));
    each_rejected::<Sequence<Vector3<f64>, 4>>(&[
        (space.replace("[2e-3, 0.0, 0.1]", "[2e-3, 0.0]"), "invalid length 2"),
        (space.replace("[2e-3, 0.0, 0.1]", "[2e-3, nan, 0.1]"), "invalid `segments[0].target`"),
    ]);
}

/// Three axes within one table of limits, in a file.
const SYNCHRONIZED: &str = "start_m = [0.0, 0.0, 0.0]\nend_m = [0.02, -0.005, 0.01]\n\
                            limits = { velocity_m_s = 0.1, acceleration_m_s2 = 1.0 }\n";

#[test]
fn reads_a_synchronized_move_and_rejects_its_bad_keys_and_values() {
    let (start, end) = (Vector3::zeros(), Vector3::new(0.02, -0.005, 0.01));
    let one = MotionLimits::new(0.1, 1.0);
    let read: SynchronizedConfig<f64, 3> = toml::from_str(SYNCHRONIZED).unwrap();
    assert_eq!(
        read,
        SynchronizedConfig { start, end, limits: AxisLimits::All(one), duration: None }
    );
    assert_eq!(read.build().unwrap(), Synchronized::new(start, end, [one; 3]).unwrap());
    let per_axis = SYNCHRONIZED.replace(
        "limits = { velocity_m_s = 0.1, acceleration_m_s2 = 1.0 }",
        "limits = [{ velocity_m_s = 0.1, acceleration_m_s2 = 1.0 }, \
         { velocity_m_s = 0.2, acceleration_m_s2 = 1.0 }, { velocity_m_s = 0.1, acceleration_m_s2 = 2.0 }]",
    );
    let read: SynchronizedConfig<f64, 3> = toml::from_str(&per_axis).unwrap();
    let limits = [one, MotionLimits::new(0.2, 1.0), MotionLimits::new(0.1, 2.0)];
    assert_eq!(read.limits, AxisLimits::PerAxis(limits));
    each_rejected::<SynchronizedConfig<f64, 3>>(&[
        (SYNCHRONIZED.replace("-0.005", "nan"), "invalid `end[1]`: must be a finite number"),
        (
            SYNCHRONIZED.replace("[0.0, 0.0, 0.0]", "[0.0, 0.0, inf]"),
            "invalid `start[2]`: must be a finite number",
        ),
        (
            SYNCHRONIZED.replace("0.1", "-1.0"),
            "invalid `limits.velocity`: must be greater than zero",
        ),
        (
            per_axis.replace("acceleration_m_s2 = 2.0", "acceleration_m_s2 = nan"),
            "invalid `limits[2].acceleration`: must be a finite number",
        ),
        (
            per_axis.replace(", { velocity_m_s = 0.1, acceleration_m_s2 = 2.0 }", ""),
            "invalid `limits`: must have 3 entries (one per axis), not 2",
        ),
        (
            SYNCHRONIZED.replace("[0.02, -0.005, 0.01]", "[0.02]"),
            "invalid `end`: must have 3 entries (one per axis), not 1",
        ),
        (
            SYNCHRONIZED.replace("[0.0, 0.0, 0.0]", "[0.0, 0.0, 0.0, 0.0]"),
            "invalid `start`: must have 3 entries (one per axis), not 4",
        ),
        (
            format!("{SYNCHRONIZED}duration_s = 0.01\n"),
            "invalid `duration`: is shorter than the 0.3 s",
        ),
        (
            format!("{SYNCHRONIZED}duration_s = -1.0\n"),
            "invalid `duration`: must be greater than zero",
        ),
        (SYNCHRONIZED.replace("acceleration_m_s2 = 1.0", "speed = 1.0"), "unknown field `speed`"),
        (SYNCHRONIZED.replace("limits = ", "limits_m = "), "unknown field `limits_m`"),
        (
            SYNCHRONIZED
                .replace("velocity_m_s = 0.1, acceleration_m_s2 = 1.0", "velocity_m_s = 0.1"),
            "missing field `acceleration_m_s2`",
        ),
    ]);
}
