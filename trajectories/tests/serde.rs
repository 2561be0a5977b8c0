//! Configuration files (feature `serde`): motion limits and the sine and circle builders survive
//! a round trip through TOML and JSON exactly, and a bad file is rejected with the parameter
//! named.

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
