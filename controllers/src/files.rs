//! The file forms of the configurations (feature `serde`), declared with
//! [`stiction_core::file_form!`]: every field named by its unit (see `stiction_core::files`),
//! unknown keys rejected, and every configuration validated as it is read.

use nalgebra::SVector;
use serde::{Deserialize, Deserializer, Serialize, Serializer, de::Error as _};
use stiction_core::file_form;
use stiction_core::files::{infinity, is_infinity, is_negative_infinity, negative_infinity};

use crate::{
    AntiWindup, DerivativeSource, DisturbanceObserverConfig, DitherConfig, DwellConfig,
    FeedforwardConfig, FrictionMap, Gains, Limits, LuGreObserverConfig, MassCoulombViscous,
    MultiAxisConfig, PidConfig, Real, SignShape, SlotineLiConfig, VelocitySource,
};

/// The file form of [`Limits`]: a bound left out is infinite, which JSON cannot write.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(
    deny_unknown_fields,
    bound(serialize = "T: Real + Serialize", deserialize = "T: Real + Deserialize<'de>")
)]
struct Bounds<T> {
    #[serde(default = "negative_infinity", skip_serializing_if = "is_negative_infinity")]
    min: T,
    #[serde(default = "infinity", skip_serializing_if = "is_infinity")]
    max: T,
}

impl<T: Real + Serialize> Serialize for Limits<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        Bounds { min: self.min(), max: self.max() }.serialize(serializer)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Limits<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let Bounds { min, max } = Bounds::deserialize(deserializer)?;
        Limits::new(min, max).map_err(D::Error::custom)
    }
}

file_form! {
    GainsFile for Gains<T>, checked by |gains| gains.validate();
    kp: T => "kp_a_per_m",
    ki: T => "ki_a_per_m_s",
    kd: T => "kd_a_s_per_m",
}

file_form! {
    PidConfigFile for PidConfig<T>, checked by |config| config.validate();
    gains: Gains<T> => "gains",
    proportional_weight: T => "proportional_weight",
    derivative_weight: T => "derivative_weight",
    derivative_source: DerivativeSource => "derivative_source",
    derivative_filter: T => "derivative_filter_s",
    velocity_feedforward: T => "velocity_feedforward_a_s_per_m",
    acceleration_feedforward: T => "acceleration_feedforward_a_s2_per_m",
    output_limits: Limits<T> => "output_limits_a",
    integrator_limits: Limits<T> => "integrator_limits_a",
    anti_windup: AntiWindup<T> => "anti_windup",
}

// The infinite defaults left out, as a limit's infinite bound is: JSON cannot write them.
file_form! {
    DwellConfigFile for DwellConfig<T>, checked by |config| config.validate();
    pid: PidConfig<T> => "pid",
    standstill_band: T => "standstill_band_m_s",
    #[serde(default = "infinity", skip_serializing_if = "is_infinity")]
    bleed_time_constant: T => "bleed_time_constant_s",
    #[serde(default = "infinity", skip_serializing_if = "is_infinity")]
    in_position_band: T => "in_position_band_m",
    #[serde(default)]
    initial_friction: T => "initial_friction_a",
}

file_form! {
    SlotineLiConfigFile for SlotineLiConfig<T>, checked by |config| config.validate();
    mass: T => "mass_a_s2_per_m",
    kd: T => "kd_a_s_per_m",
    lambda: T => "lambda_per_s",
    gamma: T => "gamma_a_per_m",
    initial_estimate: T => "initial_estimate_a",
    velocity: VelocitySource => "velocity",
    hysteresis: T => "hysteresis_m_s",
    #[serde(default, skip_serializing_if = "Option::is_none")]
    sign: Option<SignShape<T>> => "sign",
    projection: Limits<T> => "projection_a",
    leakage: T => "leakage_per_s",
    dead_zone: T => "dead_zone_m_s",
    output_limits: Limits<T> => "output_limits_a",
}

file_form! {
    FrictionMapFile for FrictionMap<T>, checked by |map| map.validate();
    coulomb: T => "coulomb_n",
    stiction: T => "stiction_n",
    stribeck_velocity: T => "stribeck_velocity_m_s",
    viscous: T => "viscous_n_s_per_m",
}

file_form! {
    FeedforwardConfigFile for FeedforwardConfig<T>, checked by |config| config.validate();
    friction: FrictionMap<T> => "friction",
    mass: T => "mass_kg",
    force_constant: T => "force_constant_n_per_a",
    velocity: VelocitySource => "velocity",
    sign: SignShape<T> => "sign",
}

file_form! {
    DisturbanceObserverConfigFile for DisturbanceObserverConfig<T>,
        checked by |config| config.validate();
    mass: T => "mass_kg",
    force_constant: T => "force_constant_n_per_a",
    bandwidth: T => "bandwidth_rad_s",
    estimate_limits: Limits<T> => "estimate_limits_n",
}

file_form! {
    LuGreObserverConfigFile for LuGreObserverConfig<T>, checked by |config| config.validate();
    friction: FrictionMap<T> => "friction",
    stiffness: T => "stiffness_n_per_m",
    damping: T => "damping_n_s_per_m",
    gain: T => "gain_per_s",
    velocity: VelocitySource => "velocity",
    force_constant: T => "force_constant_n_per_a",
}

file_form! {
    DitherConfigFile for DitherConfig<T>, checked by |config| config.validate();
    amplitude: T => "amplitude_a",
    frequency: T => "frequency_hz",
    phase: T => "phase_rad",
}

/// The file form of [`MultiAxisConfig`]: the projection bounds as one [`Bounds`] table per
/// parameter, so that an infinite bound is left out (JSON cannot write it).
#[derive(Serialize, Deserialize)]
#[serde(
    deny_unknown_fields,
    bound(serialize = "T: Real + Serialize", deserialize = "T: Real + Deserialize<'de>")
)]
struct MultiAxisConfigFile<T: Real, const N: usize, const P: usize> {
    #[serde(rename = "kd_a_s_per_m")]
    kd: SVector<T, N>,
    #[serde(rename = "lambda_per_s")]
    lambda: SVector<T, N>,
    gamma: SVector<T, P>,
    initial_estimate: SVector<T, P>,
    projection: SVector<Bounds<T>, P>,
    #[serde(rename = "leakage_per_s")]
    leakage: T,
    #[serde(rename = "dead_zone_m_s")]
    dead_zone: T,
}

impl<T: Real + Serialize, const N: usize, const P: usize> Serialize for MultiAxisConfig<T, N, P> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        MultiAxisConfigFile {
            kd: self.kd,
            lambda: self.lambda,
            gamma: self.gamma,
            initial_estimate: self.initial_estimate,
            projection: self.lower.zip_map(&self.upper, |min, max| Bounds { min, max }),
            leakage: self.leakage,
            dead_zone: self.dead_zone,
        }
        .serialize(serializer)
    }
}

impl<'de, T: Real + Deserialize<'de>, const N: usize, const P: usize> Deserialize<'de>
    for MultiAxisConfig<T, N, P>
{
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let file = MultiAxisConfigFile::<T, N, P>::deserialize(deserializer)?;
        Self {
            kd: file.kd,
            lambda: file.lambda,
            gamma: file.gamma,
            initial_estimate: file.initial_estimate,
            lower: file.projection.map(|bounds| bounds.min),
            upper: file.projection.map(|bounds| bounds.max),
            leakage: file.leakage,
            dead_zone: file.dead_zone,
        }
        .validate()
        .map_err(D::Error::custom)
    }
}

/// The file form of [`MassCoulombViscous`], whose fields are private.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct MassCoulombViscousFile<T> {
    velocity: VelocitySource,
    sign: SignShape<T>,
}

impl<T: Real + Serialize> Serialize for MassCoulombViscous<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        MassCoulombViscousFile { velocity: self.velocity(), sign: self.sign() }
            .serialize(serializer)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for MassCoulombViscous<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let file = MassCoulombViscousFile::<T>::deserialize(deserializer)?;
        MassCoulombViscous::new(file.velocity, file.sign).map_err(D::Error::custom)
    }
}
