//! The file forms of the configurations (feature `serde`), declared with
//! [`stiction_core::file_form!`]: every field named by its unit (see `stiction_core::files`),
//! unknown keys rejected, and every configuration validated as it is read (the mechanism's
//! parameters by building the mechanism, so an unreachable or singular home is rejected too).

use serde::{Deserialize, Deserializer, Serialize, Serializer, de::Error as _};
use stiction_core::file_form;

use crate::{ForwardConfig, Real, StewartGough, StewartParams, ThreePrps, ThreePrpsParams};

file_form! {
    ThreePrpsParamsFile for ThreePrpsParams<T>,
        checked by |params| ThreePrps::new(params).map(|_| params);
    base_radius: T => "base_radius_m",
    platform_radius: T => "platform_radius_m",
    arm_length: T => "arm_length_m",
    home_height: T => "home_height_m",
    horizontal_stroke: T => "horizontal_stroke_m",
    vertical_stroke: T => "vertical_stroke_m",
    first_leg_angle: T => "first_leg_angle_rad",
}

file_form! {
    StewartParamsFile for StewartParams<T>,
        checked by |params| StewartGough::new(params).map(|_| params);
    base_radius: T => "base_radius_m",
    platform_radius: T => "platform_radius_m",
    base_half_angle: T => "base_half_angle_rad",
    platform_half_angle: T => "platform_half_angle_rad",
    home_height: T => "home_height_m",
    stroke: T => "stroke_m",
}

/// The file form of [`ForwardConfig`], whose fields are private.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ForwardConfigFile<T> {
    tolerance_m: T,
    max_iterations: usize,
    singularity_threshold: T,
}

impl<T: Real + Serialize> Serialize for ForwardConfig<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        ForwardConfigFile {
            tolerance_m: self.tolerance(),
            max_iterations: self.max_iterations(),
            singularity_threshold: self.singularity_threshold(),
        }
        .serialize(serializer)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for ForwardConfig<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let file = ForwardConfigFile::<T>::deserialize(deserializer)?;
        ForwardConfig::new(file.tolerance_m, file.max_iterations)
            .and_then(|config| config.with_singularity_threshold(file.singularity_threshold))
            .map_err(D::Error::custom)
    }
}
