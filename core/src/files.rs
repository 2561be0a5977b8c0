//! Configuration files (feature `serde`): the file form of the crates' configurations.
//!
//! Every configuration type of the stiction crates reads and writes itself through a private
//! *file form*: a mirror with the same fields, named in files by their SI unit (`mass_kg`,
//! `period_s`, ...), that rejects unknown keys. Reading a file runs the configuration's own
//! validation, so a bad value gives the same [`ConfigError`](crate::ConfigError) as in code, its
//! message naming the parameter. [`file_form!`](crate::file_form) declares such a form; the
//! functions here are the defaults it uses for bounds that may be infinite (JSON has no
//! infinity: an absent bound is an infinite one).
//!
//! # Field names
//!
//! A dimensional field is named by its unit as a suffix, `_per_` for a division and the powers as
//! digits; dimensionless fields (an exponent, a count, a seed) keep their names:
//!
//! | suffix | unit | | suffix | unit |
//! | --- | --- | --- | --- | --- |
//! | `_m` | m | | `_n` | N |
//! | `_s` | s | | `_a` | A |
//! | `_m_s` | m/s | | `_n_per_a` | N/A |
//! | `_m_s2`, `_m_s3` | m/s², m/s³ | | `_n_per_m` | N/m |
//! | `_kg` | kg | | `_n_s_per_m` | N·s/m |
//! | `_rad` | rad | | `_per_s` | 1/s |
//! | `_rad_s` | rad/s | | `_hz` | Hz |
//!
//! A controller's command unit is written `a`: the drives of the stiction crates command coil
//! current, so `kp_a_per_m` is `K_P` in A/m (read `a` as N for a force command).
//!
//! The sample period reads and writes itself as its seconds, validated by [`Period::new`]:
//!
//! ```
//! use stiction_core::Period;
//! let period: Period<f64> = serde_json::from_str("1e-3").unwrap();
//! assert_eq!(period.seconds(), 1e-3);
//! let error = serde_json::from_str::<Period<f64>>("-1.0").unwrap_err();
//! assert!(error.to_string().contains("invalid `period`: must be greater than zero"));
//! ```

use serde::{Deserialize, Deserializer, Serialize, Serializer, de::Error as _};

use crate::{Period, Real};

impl<T: Real + Serialize> Serialize for Period<T> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        self.seconds().serialize(serializer)
    }
}

impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Period<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        Period::new(T::deserialize(deserializer)?).map_err(D::Error::custom)
    }
}

/// `+inf`: the value of an upper bound or limit that a file leaves out.
#[must_use]
pub fn infinity<T: Real>() -> T {
    T::one() / T::zero()
}

/// `-inf`: the value of a lower bound that a file leaves out.
#[must_use]
pub fn negative_infinity<T: Real>() -> T {
    -infinity::<T>()
}

/// Whether `value` is `+inf` (left out of a file).
#[must_use]
#[allow(clippy::trivially_copy_pass_by_ref)] // serde's `skip_serializing_if` passes a reference
pub fn is_infinity<T: Real>(value: &T) -> bool {
    *value == infinity()
}

/// Whether `value` is `-inf` (left out of a file).
#[must_use]
#[allow(clippy::trivially_copy_pass_by_ref)] // serde's `skip_serializing_if` passes a reference
pub fn is_negative_infinity<T: Real>(value: &T) -> bool {
    *value == negative_infinity()
}

/// Declares the file form of a configuration type generic over one scalar `T: Real`, and its
/// `Serialize` and `Deserialize` through that form.
///
/// ```
/// use stiction_core::{ConfigError, Real, file_form, validate};
///
/// /// A low-pass filter's configuration. In files: `time_constant_s`.
/// #[derive(Debug, Clone, Copy, PartialEq)]
/// pub struct LowPassConfig<T> {
///     /// Time constant (s), `> 0`.
///     pub time_constant: T,
/// }
///
/// impl<T: Real> LowPassConfig<T> {
///     /// Checks the time constant.
///     pub fn validate(self) -> Result<Self, ConfigError> {
///         validate::positive("time_constant", self.time_constant)?;
///         Ok(self)
///     }
/// }
///
/// file_form! {
///     LowPassConfigFile for LowPassConfig<T>, checked by |config| config.validate();
///     time_constant: T => "time_constant_s",
/// }
///
/// let config: LowPassConfig<f64> = serde_json::from_str(r#"{"time_constant_s": 4e-3}"#).unwrap();
/// assert_eq!(config, LowPassConfig { time_constant: 4e-3 });
/// assert_eq!(serde_json::to_string(&config).unwrap(), r#"{"time_constant_s":0.004}"#);
/// let bad = serde_json::from_str::<LowPassConfig<f64>>(r#"{"time_constant_s": -1.0}"#);
/// let message = bad.unwrap_err().to_string();
/// assert!(message.contains("invalid `time_constant`: must be greater than zero"));
/// let unit = serde_json::from_str::<LowPassConfig<f64>>(r#"{"time_constant_ms": 4.0}"#);
/// assert!(unit.unwrap_err().to_string().contains("unknown field `time_constant_ms`"));
/// ```
///
/// lists every field of the configuration (visible where the macro is called) with its type and
/// its name in files; a bound on `T` (`for SineBuilder<T: Scalar>`) adds to `T: Real`;
/// `#[serde(...)]` attributes before a field apply to it in the form. Deserialising builds the
/// configuration from the form and runs the check (an expression of the configuration bound to the
/// given name, `Result<Self, ConfigError>`); its error becomes the deserialiser's, so the message
/// holds the `ConfigError`'s, naming the parameter. The form denies unknown fields. The calling
/// crate must depend on `serde` (with `derive`) and `stiction-core`.
#[macro_export]
macro_rules! file_form {
    (
        $file:ident for $config:ident<$t:ident $(: $bound:path)?>,
        checked by |$checked:ident| $check:expr;
        $( $(#[$attr:meta])* $field:ident : $ty:ty => $name:literal ),+ $(,)?
    ) => {
        #[derive(::serde::Serialize, ::serde::Deserialize)]
        #[serde(
            deny_unknown_fields,
            bound(
                serialize = "T: ::stiction_core::Real + ::serde::Serialize",
                deserialize = "T: ::stiction_core::Real + ::serde::Deserialize<'de>"
            )
        )]
        struct $file<$t> {
            $( $(#[$attr])* #[serde(rename = $name)] $field: $ty, )+
        }

        impl<$t: ::stiction_core::Real $(+ $bound)? + ::serde::Serialize> ::serde::Serialize
            for $config<$t>
        {
            fn serialize<S: ::serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                let config = *self;
                ::serde::Serialize::serialize(&$file { $( $field: config.$field, )+ }, serializer)
            }
        }

        impl<'de, $t: ::stiction_core::Real $(+ $bound)? + ::serde::Deserialize<'de>>
            ::serde::Deserialize<'de> for $config<$t>
        {
            fn deserialize<D: ::serde::Deserializer<'de>>(
                deserializer: D,
            ) -> Result<Self, D::Error> {
                let file: $file<$t> = ::serde::Deserialize::deserialize(deserializer)?;
                let $checked = Self { $( $field: file.$field, )+ };
                let checked: Result<Self, $crate::ConfigError> = $check;
                checked.map_err(<D::Error as ::serde::de::Error>::custom)
            }
        }
    };
}

/// Declares the `Serialize` and `Deserialize` of a validated type generic over one scalar
/// `T: Real` (a built model) as those of its configuration: it writes the configuration it was
/// built from (`read`) and reads one, building it (`build`, a `Result<Self, ConfigError>`).
///
/// ```
/// use stiction_core::{ConfigError, Real, file_form, file_form_as, validate};
///
/// /// A gain's configuration.
/// #[derive(Debug, Clone, Copy, PartialEq)]
/// pub struct GainConfig<T> {
///     /// The gain, `>= 0`.
///     pub gain: T,
/// }
///
/// /// A validated gain, built from a [`GainConfig`].
/// #[derive(Debug, Clone, Copy, PartialEq)]
/// pub struct Gain<T>(T);
///
/// impl<T: Real> GainConfig<T> {
///     /// The validated gain.
///     pub fn build(self) -> Result<Gain<T>, ConfigError> {
///         Ok(Gain(validate::non_negative("gain", self.gain)?))
///     }
/// }
///
/// file_form! {
///     GainConfigFile for GainConfig<T>, checked by |config| config.build().map(|_| config);
///     gain: T => "gain",
/// }
/// file_form_as! {
///     Gain<T> as GainConfig<T>,
///     read by |model| GainConfig { gain: model.0 }, built by |config| config.build()
/// }
///
/// let gain: Gain<f64> = serde_json::from_str(r#"{"gain": 2.0}"#).unwrap();
/// assert_eq!(gain, Gain(2.0));
/// assert_eq!(serde_json::to_string(&gain).unwrap(), r#"{"gain":2.0}"#);
/// assert!(serde_json::from_str::<Gain<f64>>(r#"{"gain": -2.0}"#).is_err());
/// ```
#[macro_export]
macro_rules! file_form_as {
    (
        $model:ident<$t:ident> as $config:ty,
        read by |$read:ident| $reading:expr, built by |$built:ident| $building:expr $(,)?
    ) => {
        impl<$t: ::stiction_core::Real + ::serde::Serialize> ::serde::Serialize for $model<$t> {
            fn serialize<S: ::serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                let $read = self;
                let config: $config = $reading;
                ::serde::Serialize::serialize(&config, serializer)
            }
        }

        impl<'de, $t: ::stiction_core::Real + ::serde::Deserialize<'de>> ::serde::Deserialize<'de>
            for $model<$t>
        {
            fn deserialize<D: ::serde::Deserializer<'de>>(
                deserializer: D,
            ) -> Result<Self, D::Error> {
                let $built: $config = ::serde::Deserialize::deserialize(deserializer)?;
                let built: Result<Self, $crate::ConfigError> = $building;
                built.map_err(<D::Error as ::serde::de::Error>::custom)
            }
        }
    };
}
