//! Configuration files (feature `serde`): every configuration and friction model survives a round
//! trip through TOML and JSON exactly, and a bad file is rejected with the parameter named.

use proptest::prelude::*;
use serde::{Deserialize, Serialize};
use stiction_plants::*;
use stiction_testkit::files::{rejection, round_trip};
use stiction_testkit::floats::{finite, moderate, non_negative, positive};

fn stribeck() -> impl Strategy<Value = StribeckConfig<f64>> {
    (non_negative(), non_negative(), positive(), positive(), non_negative())
        .prop_map(|(coulomb, extra, stribeck_velocity, exponent, viscous)| StribeckConfig {
            coulomb,
            stiction: coulomb + extra,
            stribeck_velocity,
            exponent,
            viscous,
        })
        .prop_filter("finite stiction", |c| c.stiction.is_finite())
        // With `F_c = F_s = 0` the model holds a NaN (its saturation threshold is
        // `ln(0 / 0)`), so it is not equal to itself, however it was made; its behaviour is fine
        // (zero force).
        .prop_filter("not both levels zero", |c| c.stiction > 0.0)
}

fn lugre() -> impl Strategy<Value = LuGreConfig<f64>> {
    let levels = (moderate(), non_negative(), positive());
    let bristles = (positive(), non_negative(), non_negative(), prop::option::of(positive()));
    (levels, bristles)
        .prop_map(|((coulomb, extra, vs), (stiffness, damping, viscous, cutoff))| LuGreConfig {
            coulomb,
            stiction: coulomb + extra.min(1e300),
            stribeck_velocity: vs,
            stiffness,
            damping,
            viscous,
            damping_cutoff: cutoff,
        })
        .prop_filter("finite presliding length", |c| (c.stiction / c.stiffness).is_finite())
}

/// A GMS configuration of 1 to 8 elements of equal weight (whose sum then rounds to one).
fn gms() -> impl Strategy<Value = GmsConfig<f64>> {
    let levels = (1e-3..10.0, 0.0..10.0, 1e-5..1.0, 0.5..3.0, 0.0..1e3, 0.0..10.0);
    let elements = prop::collection::vec((1.0..1e6, 0.0..1e3), 1..=GmsConfig::<f64>::MAX_ELEMENTS);
    (levels, elements).prop_map(|((coulomb, extra, vs, exponent, attraction, viscous), given)| {
        let mut config = GmsConfig {
            coulomb,
            stiction: coulomb + extra,
            stribeck_velocity: vs,
            exponent,
            attraction,
            viscous,
            count: given.len(),
            ..GmsConfig::paper(coulomb)
        };
        let weight = 1.0 / given.len() as f64;
        for (element, (stiffness, damping)) in config.elements.iter_mut().zip(given) {
            *element = GmsElement { stiffness, damping, weight };
        }
        config
    })
}

fn friction() -> impl Strategy<Value = Friction<f64>> {
    prop_oneof![
        (non_negative(), non_negative()).prop_map(|(coulomb, viscous)| CoulombConfig {
            coulomb,
            viscous
        }
        .build()
        .unwrap()
        .into()),
        stribeck().prop_map(|c| c.build().unwrap().into()),
        (stribeck(), positive())
            .prop_map(|(map, band)| KarnoppConfig { map, band }.build().unwrap().into()),
        (positive(), positive())
            .prop_filter("finite presliding length", |(c, s)| (c / s).is_finite())
            .prop_map(|(coulomb, stiffness)| DahlConfig { coulomb, stiffness }
                .build()
                .unwrap()
                .into()),
        lugre().prop_map(|c| c.build().unwrap().into()),
        gms().prop_map(|c| c.build().unwrap().into()),
    ]
}

fn actuator() -> impl Strategy<Value = ActuatorConfig<f64>> {
    // A load below 1e290 N: with an unlimited current the largest finite force must carry it,
    // and its acceleration on a mass from 1e-6 kg stay finite.
    let load = finite().prop_filter("a load the forces can carry", |l| l.abs() < 1e290);
    let plant = (moderate(), moderate(), non_negative(), prop::option::of(moderate()), load);
    (plant, 1e-6..1.0, 1u32..=ActuatorConfig::<f64>::MAX_SUBSTEPS).prop_map(
        |((mass, force_constant, damping, limit, load), period, substeps)| ActuatorConfig {
            mass,
            force_constant,
            damping,
            current_limit: limit.unwrap_or(f64::INFINITY),
            load,
            period: Period::new(period).unwrap(),
            substeps,
        },
    )
}

/// What a user's axis file holds: an actuator and its friction.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Axis {
    actuator: ActuatorConfig<f64>,
    friction: Friction<f64>,
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn friction_configs_and_models_round_trip(friction in friction()) {
        round_trip(&friction);
        // Each model alone, and its configuration, too.
        match friction {
            Friction::Coulomb(m) => { round_trip(&m); round_trip(&m.config()); }
            Friction::Stribeck(m) => { round_trip(&m); round_trip(&m.config()); }
            Friction::Karnopp(m) => { round_trip(&m); round_trip(&m.config()); }
            Friction::Dahl(m) => { round_trip(&m); round_trip(&m.config()); }
            Friction::LuGre(m) => { round_trip(&m); round_trip(&m.config()); }
            Friction::Gms(m) => {
                let toml = round_trip(&m.config());
                // The used elements only, one table each.
                let tables = toml.matches("[[elements]]").count();
                prop_assert_eq!(tables, m.config().count, "{}", toml);
                round_trip(&m);
            }
        }
    }

    #[test]
    fn actuator_config_round_trips(config in actuator()) {
        // Reading validates, so the round trip also shows the configuration is valid.
        let toml = round_trip(&config);
        prop_assert_eq!(toml.contains("current_limit_a"), config.current_limit.is_finite());
    }

    #[test]
    fn axis_file_round_trips(actuator in actuator(), friction in friction()) {
        round_trip(&Axis { actuator, friction });
    }

    #[test]
    fn sensor_configs_round_trip(resolution in non_negative(), noise_std in non_negative(),
                                 delayed in any::<bool>(), seed in any::<u64>(),
                                 tau in prop::option::of(positive())) {
        round_trip(&PositionSensorConfig { resolution, noise_std, delayed, seed });
        let filter = tau.map_or(VelocityFilter::Difference,
                                |time_constant| VelocityFilter::FirstOrder { time_constant });
        let estimator = VelocityEstimatorConfig { filter };
        prop_assert!(estimator.validate().is_ok());
        round_trip(&estimator);
    }
}

/// Beyond `i64::MAX`, which TOML 1.0 integers stop at: toml (spec 1.1) writes and reads it.
#[test]
fn the_largest_seed_round_trips() {
    round_trip(&PositionSensorConfig { seed: u64::MAX, ..PositionSensorConfig::<f64>::paper() });
}

/// The axis file as a user writes it, and as it is written.
const AXIS: &str = r#"[actuator]
mass_kg = 0.044
force_constant_n_per_a = 0.8
damping_n_s_per_m = 0.0
current_limit_a = 3.0
load_n = 0.0
period_s = 0.001
substeps = 10

[friction]
model = "stribeck"
coulomb_n = 0.4
stiction_n = 0.6
stribeck_velocity_m_s = 0.001
exponent = 2.0
viscous_n_s_per_m = 0.16
"#;

#[test]
fn an_axis_file_reads_and_writes_the_paper_axis() {
    let paper = Axis {
        actuator: ActuatorConfig::paper(),
        friction: StribeckConfig { stiction: 0.6, viscous: 0.16, ..StribeckConfig::paper(0.4) }
            .build()
            .unwrap()
            .into(),
    };
    assert_eq!(toml::from_str::<Axis>(AXIS).unwrap(), paper);
    assert_eq!(toml::to_string(&paper).unwrap(), AXIS);
}

#[test]
fn an_invalid_value_is_rejected_naming_the_parameter() {
    let message = rejection::<Axis>(&AXIS.replace("mass_kg = 0.044", "mass_kg = -0.044"));
    assert!(message.contains("invalid `mass`: must be greater than zero"), "{message}");

    let message = rejection::<Axis>(&AXIS.replace("period_s = 0.001", "period_s = 0.0"));
    assert!(message.contains("invalid `period`: must be greater than zero"), "{message}");

    let message = rejection::<Axis>(&AXIS.replace("substeps = 10", "substeps = 0"));
    assert!(message.contains("invalid `substeps`: must be at least 1"), "{message}");

    // A model is built as it is read: the Stribeck map's own check.
    let message = rejection::<Axis>(&AXIS.replace("stiction_n = 0.6", "stiction_n = 0.3"));
    assert!(message.contains("invalid `stiction`: must be at least `coulomb`"), "{message}");

    let lugre = "model = \"lugre\"\ncoulomb_n = 0.4\nstiction_n = 0.6\n\
                 stribeck_velocity_m_s = 1e-3\n\
                 stiffness_n_per_m = -4e4\ndamping_n_s_per_m = 0.0\nviscous_n_s_per_m = 0.0\n";
    let message = rejection::<Friction<f64>>(lugre);
    assert!(message.contains("invalid `stiffness`: must be greater than zero"), "{message}");

    let sensor = "resolution_m = -5e-6\nnoise_std_m = 0.0\ndelayed = false\nseed = 0\n";
    let message = rejection::<PositionSensorConfig<f64>>(sensor);
    assert!(message.contains("invalid `resolution`: must not be negative"), "{message}");

    let json = r#"{"filter": {"first-order": {"time_constant_s": 0.0}}}"#;
    let message =
        serde_json::from_str::<VelocityEstimatorConfig<f64>>(json).unwrap_err().to_string();
    assert!(message.contains("invalid `time_constant`: must be greater than zero"), "{message}");
    // The estimate is built for its loop's period: a period of its own is no longer a key.
    let json = r#"{"period_s": 1e-3, "filter": "difference"}"#;
    let message =
        serde_json::from_str::<VelocityEstimatorConfig<f64>>(json).unwrap_err().to_string();
    assert!(message.contains("unknown field `period_s`"), "{message}");
}

#[test]
fn an_unknown_key_a_wrong_unit_or_an_unknown_model_is_rejected() {
    let message = rejection::<Axis>(&AXIS.replace("mass_kg", "mass_g"));
    assert!(message.contains("unknown field `mass_g`"), "{message}");

    let message = rejection::<Axis>(&AXIS.replace("coulomb_n", "coulomb_mn"));
    assert!(message.contains("unknown field `coulomb_mn`"), "{message}");

    let message = rejection::<Axis>(&format!("{AXIS}colour = \"red\"\n"));
    assert!(message.contains("unknown field `colour`"), "{message}");

    let message = rejection::<Axis>(&AXIS.replace("\"stribeck\"", "\"tustin\""));
    assert!(message.contains("unknown variant `tustin`"), "{message}");

    let message = rejection::<Axis>(&AXIS.replace("model = \"stribeck\"\n", ""));
    assert!(message.contains("missing field `model`"), "{message}");
}

#[test]
fn a_kind_is_written_as_its_model_tag() {
    for kind in FrictionKind::ALL {
        let file = serde_json::to_value(kind.build(0.4).unwrap()).unwrap();
        assert_eq!(file["model"], kind.key(), "{kind:?}");
        assert_eq!(serde_json::to_value(kind).unwrap(), kind.key());
        assert_eq!(serde_json::from_value::<FrictionKind>(kind.key().into()).unwrap(), kind);
    }
    let message = serde_json::from_str::<FrictionKind>("\"LuGre\"").unwrap_err().to_string();
    assert!(message.contains("unknown variant `LuGre`"), "{message}");
}

/// [`GmsConfig`]'s documented file form, two elements.
const GMS: &str = r#"[friction]
model = "gms"
coulomb_n = 0.4
stiction_n = 0.6
stribeck_velocity_m_s = 0.001
exponent = 2.0
attraction_n_per_s = 40.0
viscous_n_s_per_m = 0.16

[[friction.elements]]
stiffness_n_per_m = 30000.0
damping_n_s_per_m = 31.4
weight = 0.5

[[friction.elements]]
stiffness_n_per_m = 10000.0
damping_n_s_per_m = 10.5
weight = 0.5
"#;

#[derive(Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FrictionFile {
    friction: Friction<f64>,
}

#[test]
fn a_gms_file_reads_its_elements_as_an_array_of_tables() {
    let element = |stiffness, damping| GmsElement { stiffness, damping, weight: 0.5 };
    let mut config = GmsConfig { attraction: 40.0, count: 2, ..GmsConfig::paper(0.4) };
    config.stiction = 0.6;
    config.viscous = 0.16;
    config.elements = [GmsElement::default(); GmsConfig::<f64>::MAX_ELEMENTS];
    config.elements[..2].copy_from_slice(&[element(3e4, 31.4), element(1e4, 10.5)]);
    let file = FrictionFile { friction: config.build().unwrap().into() };
    assert_eq!(toml::from_str::<FrictionFile>(GMS).unwrap(), file);
    assert_eq!(toml::to_string(&file).unwrap(), GMS);
}

#[test]
fn a_gms_file_is_validated_naming_the_key() {
    let message = rejection::<FrictionFile>(&GMS.replace("weight = 0.5\n\n", "weight = 0.25\n\n"));
    assert!(message.contains("invalid `weight`"), "{message}");

    let message = rejection::<FrictionFile>(
        &GMS.replace("stiffness_n_per_m = 10000.0", "stiffness_n_per_m = 0.0"),
    );
    assert!(message.contains("invalid `stiffness`: must be greater than zero"), "{message}");

    let message =
        rejection::<FrictionFile>(&GMS.replace("weight = 0.5", "weight = 0.5\nmass_kg = 1.0"));
    assert!(message.contains("unknown field `mass_kg`"), "{message}");

    let (head, _) = GMS.split_once("\n[[").unwrap();
    let message = rejection::<FrictionFile>(&format!("{head}elements = []\n"));
    assert!(message.contains("invalid `elements`: is outside its allowed range"), "{message}");

    let (_, element) = GMS.rsplit_once("\n[[").unwrap();
    let nine = format!("{head}{}", format!("\n[[{element}").repeat(9));
    let message = rejection::<FrictionFile>(&nine);
    assert!(message.contains("invalid `elements`: the capacity of 8 is exhausted"), "{message}");
}

/// The real drive's file as a user writes it, and as it is written.
const REAL_DRIVE: &str = r#"[coil]
resistance_ohm = 3.5
inductance_h = 0.001
back_emf_v_s_per_m = 0.8
supply_v = 24.0
bandwidth_hz = 1500.0
loop_rate_hz = 20000.0

[transmission]
load_mass_kg = 0.03
resonance_hz = 400.0
damping_ratio = 0.02
sensor = "load"

[cogging]
amplitude_n = 0.12
pitch_m = 0.002
"#;

#[test]
fn a_drive_file_reads_and_writes_the_real_drive_and_an_empty_one_is_ideal() {
    assert_eq!(toml::from_str::<DriveConfig<f64>>(REAL_DRIVE).unwrap(), DriveConfig::real());
    assert_eq!(toml::to_string(&DriveConfig::<f64>::real()).unwrap(), REAL_DRIVE);
    assert_eq!(round_trip(&DriveConfig::<f64>::paper()), "");
    let motor =
        TransmissionConfig { sensor: SensorSide::Motor, ..TransmissionConfig::<f64>::real() };
    let coil_and_motor =
        DriveConfig { coil: Some(CoilConfig::real()), transmission: Some(motor), cogging: None };
    assert!(round_trip(&coil_and_motor).contains("sensor = \"motor\""));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Any valid drive configuration comes back exactly through TOML and JSON.
    #[test]
    fn drive_configs_round_trip(
        coil in prop::option::of((positive(), positive(), non_negative(), 1e-3..1e3, positive(), positive())),
        transmission in prop::option::of((positive(), positive(), 0.0..=1.0, proptest::bool::ANY)),
        cogging in prop::option::of((non_negative(), 1e-6..1.0)),
    ) {
        let coil = coil.map(|(resistance, inductance, back_emf, supply, bandwidth, loop_rate)| {
            CoilConfig { resistance, inductance, back_emf, supply, bandwidth, loop_rate }
        });
        let transmission = transmission.map(|(load_mass, resonance, damping_ratio, motor)| {
            let sensor = if motor { SensorSide::Motor } else { SensorSide::Load };
            TransmissionConfig { load_mass, resonance, damping_ratio, sensor }
        });
        let cogging = cogging.map(|(amplitude, pitch)| CoggingConfig { amplitude, pitch });
        let config = DriveConfig { coil, transmission, cogging };
        // Only the configurations the drive's own checks accept are files.
        prop_assume!(toml::from_str::<DriveConfig<f64>>(&toml::to_string(&config).unwrap()).is_ok());
        round_trip(&config);
    }
}

#[test]
fn an_invalid_drive_value_or_key_is_rejected_naming_it() {
    let cases = [
        (
            "resistance_ohm = 3.5",
            "resistance_ohm = 0.0",
            "invalid `resistance`: must be greater than zero",
        ),
        ("damping_ratio = 0.02", "damping_ratio = 2.0", "invalid `damping_ratio`"),
        ("pitch_m = 0.002", "pitch_m = -0.002", "invalid `pitch`: must be greater than zero"),
        ("supply_v = 24.0", "supply_volts = 24.0", "unknown field `supply_volts`"),
        ("sensor = \"load\"", "sensor = \"belt\"", "unknown variant `belt`"),
    ];
    for (from, to, expected) in cases {
        let message = rejection::<DriveConfig<f64>>(&REAL_DRIVE.replace(from, to));
        assert!(message.contains(expected), "{message}");
    }
}
