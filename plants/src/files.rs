//! The file forms of the configurations and models (feature `serde`), declared with
//! [`stiction_core::file_form!`]: every field named by its unit (see `stiction_core::files`),
//! unknown keys rejected, and every configuration validated as it is read. A friction model
//! reads and writes itself as its configuration, so a model read from a file is always built.

use stiction_core::{file_form, file_form_as};

use crate::{
    ActuatorConfig, CoggingConfig, CoilConfig, ConfigError, Coulomb, CoulombConfig, Dahl,
    DahlConfig, DriveConfig, ErrorKind, Gms, GmsConfig, GmsElement, Karnopp, KarnoppConfig, LuGre,
    LuGreConfig, Period, PositionSensorConfig, Real, SensorSide, Stribeck, StribeckConfig,
    TransmissionConfig, VelocityEstimatorConfig, VelocityFilter,
};

file_form! {
    ActuatorConfigFile for ActuatorConfig<T>, checked by |config| config.validate();
    mass: T => "mass_kg",
    force_constant: T => "force_constant_n_per_a",
    damping: T => "damping_n_s_per_m",
    // No limit is left out: JSON has no infinity.
    #[serde(
        default = "stiction_core::files::infinity",
        skip_serializing_if = "stiction_core::files::is_infinity"
    )]
    current_limit: T => "current_limit_a",
    load: T => "load_n",
    period: Period<T> => "period_s",
    substeps: u32 => "substeps",
}

file_form! {
    CoilConfigFile for CoilConfig<T>, checked by |config| config.validate();
    resistance: T => "resistance_ohm",
    inductance: T => "inductance_h",
    back_emf: T => "back_emf_v_s_per_m",
    supply: T => "supply_v",
    bandwidth: T => "bandwidth_hz",
    loop_rate: T => "loop_rate_hz",
}

file_form! {
    TransmissionConfigFile for TransmissionConfig<T>, checked by |config| config.validate();
    load_mass: T => "load_mass_kg",
    resonance: T => "resonance_hz",
    damping_ratio: T => "damping_ratio",
    sensor: SensorSide => "sensor",
}

file_form! {
    CoggingConfigFile for CoggingConfig<T>, checked by |config| config.validate();
    amplitude: T => "amplitude_n",
    pitch: T => "pitch_m",
}

// Each element is left out for none; its checks against the actuator are the drive's.
file_form! {
    DriveConfigFile for DriveConfig<T>, checked by |config| config.validate();
    #[serde(default, skip_serializing_if = "Option::is_none")]
    coil: Option<CoilConfig<T>> => "coil",
    #[serde(default, skip_serializing_if = "Option::is_none")]
    transmission: Option<TransmissionConfig<T>> => "transmission",
    #[serde(default, skip_serializing_if = "Option::is_none")]
    cogging: Option<CoggingConfig<T>> => "cogging",
}

file_form! {
    CoulombConfigFile for CoulombConfig<T>, checked by |config| config.build().map(|_| config);
    coulomb: T => "coulomb_n",
    viscous: T => "viscous_n_s_per_m",
}

file_form! {
    StribeckConfigFile for StribeckConfig<T>, checked by |config| config.build().map(|_| config);
    coulomb: T => "coulomb_n",
    stiction: T => "stiction_n",
    stribeck_velocity: T => "stribeck_velocity_m_s",
    exponent: T => "exponent",
    viscous: T => "viscous_n_s_per_m",
}

file_form! {
    KarnoppConfigFile for KarnoppConfig<T>, checked by |config| config.build().map(|_| config);
    map: StribeckConfig<T> => "map",
    band: T => "band_m_s",
}

file_form! {
    DahlConfigFile for DahlConfig<T>, checked by |config| config.build().map(|_| config);
    coulomb: T => "coulomb_n",
    stiffness: T => "stiffness_n_per_m",
}

file_form! {
    LuGreConfigFile for LuGreConfig<T>, checked by |config| config.build().map(|_| config);
    coulomb: T => "coulomb_n",
    stiction: T => "stiction_n",
    stribeck_velocity: T => "stribeck_velocity_m_s",
    stiffness: T => "stiffness_n_per_m",
    damping: T => "damping_n_s_per_m",
    viscous: T => "viscous_n_s_per_m",
    #[serde(default, skip_serializing_if = "Option::is_none")]
    damping_cutoff: Option<T> => "damping_cutoff_m_s",
}

// An element is validated with the configuration that holds it (`GmsConfig::build`).
file_form! {
    GmsElementFile for GmsElement<T>, checked by |element| Ok(element);
    stiffness: T => "stiffness_n_per_m",
    damping: T => "damping_n_s_per_m",
    weight: T => "weight",
}

/// The file form of a [`GmsConfig`]: its used elements as a list (in TOML an array of tables,
/// `[[friction.elements]]`), which sets `count`, instead of the fixed array and its count.
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(
    deny_unknown_fields,
    bound(
        serialize = "T: Real + serde::Serialize",
        deserialize = "T: Real + serde::Deserialize<'de>"
    )
)]
struct GmsConfigFile<T> {
    #[serde(rename = "coulomb_n")]
    coulomb: T,
    #[serde(rename = "stiction_n")]
    stiction: T,
    #[serde(rename = "stribeck_velocity_m_s")]
    stribeck_velocity: T,
    exponent: T,
    #[serde(rename = "attraction_n_per_s")]
    attraction: T,
    #[serde(rename = "viscous_n_s_per_m")]
    viscous: T,
    elements: Vec<GmsElement<T>>,
}

impl<T: Real + serde::Serialize> serde::Serialize for GmsConfig<T> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let c = *self;
        let elements = c.elements.iter().take(c.count).copied().collect();
        let file = GmsConfigFile {
            coulomb: c.coulomb,
            stiction: c.stiction,
            stribeck_velocity: c.stribeck_velocity,
            exponent: c.exponent,
            attraction: c.attraction,
            viscous: c.viscous,
            elements,
        };
        file.serialize(serializer)
    }
}

impl<'de, T: Real + serde::Deserialize<'de>> serde::Deserialize<'de> for GmsConfig<T> {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let file = GmsConfigFile::<T>::deserialize(deserializer)?;
        gms_config(file).map_err(<D::Error as serde::de::Error>::custom)
    }
}

/// The configuration of a GMS file, validated; a wrong number of elements names `elements`, the
/// key the file sets it with.
fn gms_config<T: Real>(file: GmsConfigFile<T>) -> Result<GmsConfig<T>, ConfigError> {
    let capacity = GmsConfig::<T>::MAX_ELEMENTS;
    let mut elements = [GmsElement::default(); GmsConfig::<f64>::MAX_ELEMENTS];
    let slots = elements.get_mut(..file.elements.len());
    let slots =
        slots.ok_or(ConfigError::new("elements", ErrorKind::CapacityExceeded { capacity }))?;
    slots.copy_from_slice(&file.elements);
    let config = GmsConfig {
        coulomb: file.coulomb,
        stiction: file.stiction,
        stribeck_velocity: file.stribeck_velocity,
        exponent: file.exponent,
        attraction: file.attraction,
        viscous: file.viscous,
        elements,
        count: file.elements.len(),
    };
    match config.build() {
        Ok(_) => Ok(config),
        Err(e) if e.parameter == "count" => Err(e.renamed("elements")),
        Err(e) => Err(e),
    }
}

file_form! {
    PositionSensorConfigFile for PositionSensorConfig<T>,
        checked by |config| config.build().map(|_| config);
    resolution: T => "resolution_m",
    noise_std: T => "noise_std_m",
    delayed: bool => "delayed",
    seed: u64 => "seed",
}

file_form! {
    VelocityEstimatorConfigFile for VelocityEstimatorConfig<T>,
        checked by |config| config.validate();
    filter: VelocityFilter<T> => "filter",
}

file_form_as! {
    Coulomb<T> as CoulombConfig<T>,
    read by |model| model.config(), built by |config| config.build()
}

file_form_as! {
    Stribeck<T> as StribeckConfig<T>,
    read by |model| model.config(), built by |config| config.build()
}

file_form_as! {
    Karnopp<T> as KarnoppConfig<T>,
    read by |model| model.config(), built by |config| config.build()
}

file_form_as! {
    Dahl<T> as DahlConfig<T>,
    read by |model| model.config(), built by |config| config.build()
}

file_form_as! {
    LuGre<T> as LuGreConfig<T>,
    read by |model| model.config(), built by |config| config.build()
}

file_form_as! {
    Gms<T> as GmsConfig<T>,
    read by |model| model.config(), built by |config| config.build()
}
