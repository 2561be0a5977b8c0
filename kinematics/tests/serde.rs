//! Configuration files (feature `serde`): the mechanisms' parameters and the forward-kinematics
//! settings survive a round trip through TOML and JSON exactly, and a bad file is rejected with
//! the parameter named.

use proptest::prelude::*;
use stiction_kinematics::*;
use stiction_testkit::files::{rejection, round_trip};

/// A factor in `[0.5, 2]`, to vary a default dimension while keeping the home reachable.
fn scale() -> impl Strategy<Value = f64> {
    0.5..2.0
}

fn prps() -> impl Strategy<Value = ThreePrpsParams<f64>> {
    let d = ThreePrpsParams::<f64>::default();
    (scale(), 0.9..1.1, scale(), scale(), scale(), scale(), -10.0..10.0).prop_map(
        move |(rb, rp, arm, height, horizontal, vertical, angle)| ThreePrpsParams {
            base_radius: d.base_radius * rb,
            platform_radius: d.base_radius * rb * rp,
            arm_length: d.arm_length * arm,
            home_height: d.home_height * height,
            horizontal_stroke: d.horizontal_stroke * horizontal,
            vertical_stroke: d.vertical_stroke * vertical,
            first_leg_angle: angle,
        },
    )
}

fn stewart() -> impl Strategy<Value = StewartParams<f64>> {
    let d = StewartParams::<f64>::default();
    (scale(), scale(), 0.5..1.5, 0.5..1.5, scale(), scale()).prop_map(
        move |(rb, rp, ab, ap, height, stroke)| StewartParams {
            base_radius: d.base_radius * rb,
            platform_radius: d.platform_radius * rp,
            base_half_angle: d.base_half_angle * ab,
            platform_half_angle: d.platform_half_angle * ap,
            home_height: d.home_height * height,
            stroke: d.stroke * stroke,
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn three_prps_params_round_trip(params in prps()) {
        prop_assume!(ThreePrps::new(params).is_ok());
        round_trip(&params);
    }

    #[test]
    fn stewart_params_round_trip(params in stewart()) {
        prop_assume!(StewartGough::new(params).is_ok());
        round_trip(&params);
    }

    #[test]
    fn forward_config_round_trips(tolerance in 1e-300..1.0f64, iterations in 1usize..1000,
                                  threshold in 1e-12..0.999f64) {
        let config = ForwardConfig::new(tolerance, iterations)
            .unwrap()
            .with_singularity_threshold(threshold)
            .unwrap();
        round_trip(&config);
    }
}

#[test]
fn the_defaults_round_trip_in_f32_and_f64() {
    round_trip(&ThreePrpsParams::<f64>::default());
    round_trip(&ThreePrpsParams::<f32>::default());
    round_trip(&StewartParams::<f64>::default());
    round_trip(&StewartParams::<f32>::default());
    round_trip(&ForwardConfig::<f32>::default());
}

const PRPS: &str = "base_radius_m = 0.05\nplatform_radius_m = 0.05\narm_length_m = 0.02\n\
                    home_height_m = 0.04\nhorizontal_stroke_m = 0.003\nvertical_stroke_m = 0.003\n\
                    first_leg_angle_rad = 1.5707963267948966\n";

#[test]
fn reads_the_reconstruction() {
    assert_eq!(toml::from_str::<ThreePrpsParams<f64>>(PRPS).unwrap(), ThreePrpsParams::default());
}

#[test]
fn an_invalid_value_is_rejected_naming_the_parameter() {
    let message = rejection::<ThreePrpsParams<f64>>(&PRPS.replace("= 0.02", "= -0.02"));
    assert!(message.contains("invalid `arm_length`: must be greater than zero"), "{message}");

    // Checked as the mechanism is built: a plate too large for the arms puts home out of reach.
    let far = PRPS.replace("platform_radius_m = 0.05", "platform_radius_m = 0.08");
    let message = rejection::<ThreePrpsParams<f64>>(&far);
    assert!(
        message.contains("invalid `platform_radius`: puts the home pose out of reach"),
        "{message}"
    );

    let stewart = toml::to_string(&StewartParams::<f64>::default()).unwrap();
    let wide = stewart.replace("base_half_angle_rad = ", "base_half_angle_rad = 2.0\n#");
    let message = rejection::<StewartParams<f64>>(&wide);
    assert!(message.contains("invalid `base_half_angle`"), "{message}");

    let forward = "tolerance_m = 1e-12\nmax_iterations = 20\nsingularity_threshold = 1.5\n";
    let message = rejection::<ForwardConfig<f64>>(forward);
    assert!(message.contains("invalid `singularity_threshold`: is outside"), "{message}");
    let message = rejection::<ForwardConfig<f64>>(&forward.replace("= 20", "= 0"));
    assert!(message.contains("invalid `max_iterations`"), "{message}");
}

#[test]
fn an_unknown_key_or_a_wrong_unit_is_rejected() {
    let message = rejection::<ThreePrpsParams<f64>>(&PRPS.replace("arm_length_m", "arm_length_mm"));
    assert!(message.contains("unknown field `arm_length_mm`"), "{message}");
    let message = rejection::<ThreePrpsParams<f64>>(&PRPS.replace("angle_rad", "angle_deg"));
    assert!(message.contains("unknown field `first_leg_angle_deg`"), "{message}");
    let message = rejection::<ThreePrpsParams<f64>>(&format!("{PRPS}legs = 3\n"));
    assert!(message.contains("unknown field `legs`"), "{message}");
}
