//! The file forms of the configurations and models (feature `serde`), declared with
//! [`stiction_core::file_form!`]: every field named by its unit (see `stiction_core::files`),
//! unknown keys rejected, and every configuration validated as it is read. A friction model
//! reads and writes itself as its configuration, so a model read from a file is always built.

use stiction_core::{file_form, file_form_as};

use crate::{
    ActuatorConfig, Coulomb, CoulombConfig, Dahl, DahlConfig, Karnopp, KarnoppConfig, LuGre,
    LuGreConfig, Period, PositionSensorConfig, Stribeck, StribeckConfig, VelocityEstimatorConfig,
    VelocityFilter,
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
        checked by |config| config.build().map(|_| config);
    period: T => "period_s",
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
