//! Configuration files (feature `serde`): every configuration survives a round trip through TOML
//! and JSON exactly, and a bad file is rejected with the parameter named.

use nalgebra::SVector;
use proptest::prelude::*;
use stiction_controllers::*;
use stiction_testkit::files::{rejection, round_trip};
use stiction_testkit::floats::{finite, moderate, non_negative};

/// Limits with finite or infinite bounds on either side.
fn limits() -> impl Strategy<Value = Limits<f64>> {
    (prop::option::of(finite()), prop::option::of(finite())).prop_map(|(a, b)| {
        let (low, high) = match (a, b) {
            (Some(a), Some(b)) => (a.min(b), a.max(b)),
            (a, b) => (a.unwrap_or(f64::NEG_INFINITY), b.unwrap_or(f64::INFINITY)),
        };
        Limits::new(low, high).expect("low <= high, one of them finite")
    })
}

/// Limits that contain zero (for an initial estimate of zero).
fn limits_around_zero() -> impl Strategy<Value = Limits<f64>> {
    (non_negative(), non_negative(), any::<bool>(), any::<bool>()).prop_map(|(a, b, lo, hi)| {
        let low = if lo { f64::NEG_INFINITY } else { -a };
        let high = if hi { f64::INFINITY } else { b };
        Limits::new(low, high).unwrap()
    })
}

fn gains() -> impl Strategy<Value = Gains<f64>> {
    (non_negative(), non_negative(), non_negative()).prop_map(|(kp, ki, kd)| Gains { kp, ki, kd })
}

fn sign_shape() -> impl Strategy<Value = SignShape<f64>> {
    prop_oneof![
        Just(SignShape::Hard),
        non_negative().prop_map(|width| SignShape::DeadBand { width }),
        non_negative().prop_filter("> 0", |w| *w > 0.0).prop_map(|width| SignShape::Tanh { width }),
        moderate().prop_map(|width| SignShape::BoundaryLayer { width }),
    ]
}

fn velocity_source() -> impl Strategy<Value = VelocitySource> {
    prop_oneof![Just(VelocitySource::Command), Just(VelocitySource::Measured)]
}

fn anti_windup() -> impl Strategy<Value = AntiWindup<f64>> {
    prop_oneof![
        Just(AntiWindup::None),
        Just(AntiWindup::Clamping),
        non_negative().prop_map(|tracking_gain| AntiWindup::BackCalculation { tracking_gain }),
    ]
}

fn pid_config() -> impl Strategy<Value = PidConfig<f64>> {
    let weights = (0.0..=1.0, 0.0..=1.0);
    let source =
        prop_oneof![Just(DerivativeSource::Differenced), Just(DerivativeSource::Velocities)];
    let feedforward = (non_negative(), non_negative(), non_negative());
    (gains(), weights, source, feedforward, limits(), limits(), anti_windup()).prop_map(
        |(gains, (b, c), derivative_source, (filter, kv, ka), output, integrator, anti_windup)| {
            PidConfig {
                gains,
                proportional_weight: b,
                derivative_weight: c,
                derivative_source,
                derivative_filter: filter,
                velocity_feedforward: kv,
                acceleration_feedforward: ka,
                output_limits: output,
                integrator_limits: integrator,
                anti_windup,
            }
        },
    )
}

fn friction_map() -> impl Strategy<Value = FrictionMap<f64>> {
    (moderate(), non_negative(), moderate(), non_negative())
        .prop_map(|(fc, extra, vs, fv)| FrictionMap::stribeck(fc, fc + extra.min(1e300), vs, fv))
}

fn slotine_li_config() -> impl Strategy<Value = SlotineLiConfig<f64>> {
    let gains = (non_negative(), moderate(), moderate(), non_negative());
    let robustness = (non_negative(), non_negative(), non_negative());
    let sign = prop::option::of(sign_shape());
    (gains, velocity_source(), robustness, sign, limits_around_zero(), limits()).prop_map(
        |(
            (mass, kd, lambda, gamma),
            velocity,
            (hysteresis, leakage, dead_zone),
            sign,
            projection,
            output,
        )| {
            SlotineLiConfig {
                velocity,
                hysteresis,
                sign,
                projection,
                leakage,
                dead_zone,
                output_limits: output,
                ..SlotineLiConfig::new(mass, kd, lambda, gamma)
            }
        },
    )
}

fn valid<C: Copy>(config: C, check: impl Fn(C) -> Result<C, ConfigError>) -> bool {
    check(config).is_ok()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn limits_round_trip(limits in limits()) {
        let toml = round_trip(&limits);
        // An infinite bound is left out: JSON has no infinity.
        prop_assert_eq!(toml.contains("min"), limits.min().is_finite());
        prop_assert_eq!(toml.contains("max"), limits.max().is_finite());
    }

    #[test]
    fn gains_round_trip(gains in gains()) {
        round_trip(&gains);
    }

    #[test]
    fn pid_config_round_trips(config in pid_config()) {
        prop_assert!(valid(config, PidConfig::validate));
        round_trip(&config);
    }

    #[test]
    fn f32_pid_config_round_trips(kp in 0.0f32..1e30, ki in 0.0f32..1e30, kd in 0.0f32..1e30,
                                  filter in 0.0f32..1.0) {
        let config = PidConfig { derivative_filter: filter, ..PidConfig::new(kp, ki, kd) };
        round_trip(&config);
    }

    #[test]
    fn slotine_li_config_round_trips(config in slotine_li_config()) {
        prop_assert!(valid(config, SlotineLiConfig::validate));
        round_trip(&config);
    }

    #[test]
    fn feedforward_config_round_trips(friction in friction_map(), mass in non_negative(),
                                      kt in moderate(), velocity in velocity_source(),
                                      sign in sign_shape()) {
        let config =
            FeedforwardConfig { mass, velocity, sign, ..FeedforwardConfig::new(friction, kt) };
        prop_assert!(valid(config, FeedforwardConfig::validate));
        round_trip(&config);
    }

    #[test]
    fn disturbance_observer_config_round_trips(mass in moderate(), kt in moderate(),
                                               bandwidth in moderate(), limits in limits()) {
        let config = DisturbanceObserverConfig {
            estimate_limits: limits,
            ..DisturbanceObserverConfig::new(mass, kt, bandwidth)
        };
        prop_assert!(valid(config, DisturbanceObserverConfig::validate));
        round_trip(&config);
    }

    #[test]
    fn lugre_observer_config_round_trips(friction in friction_map(), stiffness in moderate(),
                                         damping in non_negative(), gain in non_negative(),
                                         kt in moderate(), velocity in velocity_source()) {
        let config = LuGreObserverConfig {
            velocity,
            ..LuGreObserverConfig::new(friction, stiffness, damping, gain, kt)
        };
        prop_assert!(valid(config, LuGreObserverConfig::validate));
        round_trip(&config);
    }

    #[test]
    fn dwell_config_round_trips(pid in pid_config(), band in non_negative(), bleed in moderate(),
                                in_position in moderate(), friction in non_negative(),
                                infinite in prop::array::uniform2(any::<bool>())) {
        let infinity = |yes: bool, value: f64| if yes { f64::INFINITY } else { value };
        let config = DwellConfig {
            in_position_band: infinity(infinite[1], in_position),
            initial_friction: friction,
            ..DwellConfig::new(pid, band, infinity(infinite[0], bleed))
        };
        prop_assert!(valid(config, DwellConfig::validate));
        let toml = round_trip(&config);
        // An infinite time constant or band is left out: JSON has no infinity.
        prop_assert_eq!(toml.contains("bleed_time_constant_s"), !infinite[0]);
        prop_assert_eq!(toml.contains("in_position_band_m"), !infinite[1]);
    }

    #[test]
    fn dither_config_round_trips(amplitude in non_negative(), frequency in moderate(),
                                 phase in finite()) {
        let config = DitherConfig { phase, ..DitherConfig::new(amplitude, frequency) };
        prop_assert!(valid(config, DitherConfig::validate));
        round_trip(&config);
    }

    #[test]
    fn multi_axis_config_round_trips(kd in prop::array::uniform2(non_negative()),
                                     lambda in prop::array::uniform2(moderate()),
                                     gamma in prop::array::uniform6(non_negative()),
                                     bounds in prop::array::uniform6(limits_around_zero()),
                                     leakage in non_negative(), dead_zone in non_negative()) {
        let config = MultiAxisConfig::<f64, 2, 6> {
            kd: SVector::from(kd),
            lambda: SVector::from(lambda),
            gamma: SVector::from(gamma),
            initial_estimate: SVector::zeros(),
            lower: SVector::from(bounds.map(|b| b.min())),
            upper: SVector::from(bounds.map(|b| b.max())),
            leakage,
            dead_zone,
        };
        prop_assert!(valid(config, MultiAxisConfig::validate));
        round_trip(&config);
    }

    #[test]
    fn mass_coulomb_viscous_round_trips(velocity in velocity_source(), sign in sign_shape()) {
        round_trip(&MassCoulombViscous::new(velocity, sign).unwrap());
    }
}

/// A file as a user writes it: every key named by its unit.
#[test]
fn reads_a_hand_written_pid_file() {
    let file = r#"
        proportional_weight = 1.0
        derivative_weight = 0.0
        derivative_source = "velocities"
        derivative_filter_s = 5e-4
        velocity_feedforward_a_s_per_m = 0.0
        acceleration_feedforward_a_s2_per_m = 0.055
        output_limits_a = { min = -3.0, max = 3.0 }
        integrator_limits_a = {}
        anti_windup = { back-calculation = { tracking_gain_per_s = 200.0 } }

        [gains]
        kp_a_per_m = 2000.0
        ki_a_per_m_s = 2e5
        kd_a_s_per_m = 20
    "#;
    let read: PidConfig<f64> = toml::from_str(file).unwrap();
    let expected = PidConfig {
        derivative_weight: 0.0,
        derivative_source: DerivativeSource::Velocities,
        derivative_filter: 5e-4,
        acceleration_feedforward: 0.055,
        output_limits: Limits::new(-3.0, 3.0).unwrap(),
        anti_windup: AntiWindup::BackCalculation { tracking_gain: 200.0 },
        ..PidConfig::new(2000.0, 2e5, 20.0)
    };
    assert_eq!(read, expected);
}

const GAINS: &str = "kp_a_per_m = 2000.0\nki_a_per_m_s = 2e5\nkd_a_s_per_m = 20.0\n";

#[test]
fn an_invalid_value_is_rejected_naming_the_parameter() {
    let negative = GAINS.replace("kp_a_per_m = 2000.0", "kp_a_per_m = -1.0");
    let message = rejection::<Gains<f64>>(&negative);
    assert!(message.contains("invalid `kp`: must not be negative"), "{message}");

    let observer = "mass_kg = -0.044\nforce_constant_n_per_a = 0.8\nbandwidth_rad_s = 100.0\n\
                    estimate_limits_n = {}\n";
    let message = rejection::<DisturbanceObserverConfig<f64>>(observer);
    assert!(message.contains("invalid `mass`: must be greater than zero"), "{message}");

    let regressor = "velocity = \"measured\"\nsign = { tanh = { width_m_s = 0.0 } }\n";
    let message = rejection::<MassCoulombViscous<f64>>(regressor);
    assert!(message.contains("invalid `width`: must be greater than zero"), "{message}");

    let dwell = DwellConfig::new(PidConfig::new(1.0, 1.0, 0.0), 1e-6, 0.5);
    let text = toml::to_string(&dwell)
        .unwrap()
        .replace("bleed_time_constant_s = 0.5", "bleed_time_constant_s = 0.0");
    let message = rejection::<DwellConfig<f64>>(&text);
    assert!(
        message.contains("invalid `bleed_time_constant`: must be greater than zero"),
        "{message}"
    );

    let message = rejection::<Limits<f64>>("min = 1.0\nmax = -1.0\n");
    assert!(message.contains("invalid `min`: has its minimum above its maximum"), "{message}");

    // The same through JSON.
    let json = r#"{"kp_a_per_m": 1.0, "ki_a_per_m_s": -2.0, "kd_a_s_per_m": 0.0}"#;
    let message = serde_json::from_str::<Gains<f64>>(json).unwrap_err().to_string();
    assert!(message.contains("invalid `ki`: must not be negative"), "{message}");
}

#[test]
fn an_invalid_nested_value_is_rejected_naming_the_parameter() {
    let file = "kd_a_s_per_m = [1.0, 1.0]\nlambda_per_s = [50.0, -50.0]\n\
                gamma = [0, 0, 0, 0, 0, 0]\n\
                initial_estimate = [0, 0, 0, 0, 0, 0]\nprojection = [{}, {}, {}, {}, {}, {}]\n\
                leakage_per_s = 0.0\ndead_zone_m_s = 0.0\n";
    let message = rejection::<MultiAxisConfig<f64, 2, 6>>(file);
    assert!(message.contains("invalid `lambda`: must be greater than zero"), "{message}");
    let short = file.replace("[50.0, -50.0]", "[50.0]");
    assert!(toml::from_str::<MultiAxisConfig<f64, 2, 6>>(&short).is_err());

    let back_calculation = "anti_windup = { back-calculation = { tracking_gain_per_s = -1.0 } }";
    let file = format!(
        "{back_calculation}\n{}",
        toml::to_string(&PidConfig::new(1.0, 0.0, 0.0))
            .unwrap()
            .replace("anti_windup = \"clamping\"\n", "")
    );
    let message = rejection::<PidConfig<f64>>(&file);
    assert!(message.contains("invalid `tracking_gain`: must not be negative"), "{message}");
}

#[test]
fn an_unknown_key_or_a_wrong_unit_is_rejected() {
    let unknown = format!("{GAINS}kf = 1.0\n");
    let message = rejection::<Gains<f64>>(&unknown);
    assert!(message.contains("unknown field `kf`"), "{message}");

    let wrong_unit = GAINS.replace("kp_a_per_m", "kp_a_per_mm");
    let message = rejection::<Gains<f64>>(&wrong_unit);
    assert!(message.contains("unknown field `kp_a_per_mm`"), "{message}");

    // The bare name of the field in code is not its name in files.
    let bare = "mass = 0.044\nforce_constant_n_per_a = 0.8\nbandwidth_rad_s = 100.0\n\
                estimate_limits_n = {}\n";
    let message = rejection::<DisturbanceObserverConfig<f64>>(bare);
    assert!(message.contains("unknown field `mass`"), "{message}");

    let message = rejection::<Limits<f64>>("min_a = 1.0\n");
    assert!(message.contains("unknown field `min_a`"), "{message}");

    let shape = "friction = { coulomb_n = 0.4, stiction_n = 0.6, stribeck_velocity_m_s = 1e-3, \
                 viscous_n_s_per_m = 0.0 }\nmass_kg = 0.0\nforce_constant_n_per_a = 0.8\n\
                 velocity = \"command\"\nsign = { tanh = { width = 1e-3 } }\n";
    let message = rejection::<FeedforwardConfig<f64>>(shape);
    // (toml words an unknown key of an enum variant's table its own way.)
    assert!(message.contains("unexpected keys in table: width,"), "{message}");
}
