//! The kinds of friction model, with their presets, names and keys.

use core::fmt;
use core::str::FromStr;

use super::{
    CoulombConfig, DahlConfig, Friction, GmsConfig, KarnoppConfig, LuGreConfig, StribeckConfig,
};
use crate::{ConfigError, Real};

/// The kind of a [`Friction`] model, without its parameters: for choosing a model by name (a
/// command-line option, a Python argument, a file name) and building it from the crate's
/// presets.
///
/// [`key`](Self::key) is the model's tag in files (`model = "lugre"`), and what
/// [`FromStr`] accepts; [`name`](Self::name) is how tables print it.
///
/// ```
/// use stiction_plants::FrictionKind;
///
/// let kind: FrictionKind = "lugre".parse().unwrap();
/// assert_eq!(kind, FrictionKind::LuGre);
/// assert_eq!(kind.name(), "LuGre");
/// let friction = kind.build(0.4).unwrap();
/// assert_eq!(friction.kind(), kind);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum FrictionKind {
    /// [`Coulomb`](super::Coulomb) plus viscous.
    Coulomb,
    /// The [`Stribeck`](super::Stribeck) map.
    Stribeck,
    /// [`Karnopp`](super::Karnopp)'s stick band.
    Karnopp,
    /// [`Dahl`](super::Dahl)'s bristle model.
    Dahl,
    /// The [`LuGre`](super::LuGre) bristle model.
    #[cfg_attr(feature = "serde", serde(rename = "lugre"))]
    LuGre,
    /// The generalized Maxwell-slip model, [`Gms`](super::Gms).
    Gms,
}

impl FrictionKind {
    /// Every kind, in the order of [`Friction`]'s variants.
    pub const ALL: [Self; 6] =
        [Self::Coulomb, Self::Stribeck, Self::Karnopp, Self::Dahl, Self::LuGre, Self::Gms];

    /// The model's name, for tables: `"Coulomb"`, `"Stribeck"`, `"Karnopp"`, `"Dahl"`,
    /// `"LuGre"`, `"GMS"`.
    ///
    /// ```
    /// assert_eq!(stiction_plants::FrictionKind::Karnopp.name(), "Karnopp");
    /// ```
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Coulomb => "Coulomb",
            Self::Stribeck => "Stribeck",
            Self::Karnopp => "Karnopp",
            Self::Dahl => "Dahl",
            Self::LuGre => "LuGre",
            Self::Gms => "GMS",
        }
    }

    /// The model as a comparison's table labels it: its [`name`](Self::name), and for Karnopp
    /// the map its stick band holds (`"Stribeck + Karnopp"`), since the preset is that map.
    ///
    /// ```
    /// use stiction_plants::FrictionKind;
    ///
    /// assert_eq!(FrictionKind::Karnopp.label(), "Stribeck + Karnopp");
    /// assert_eq!(FrictionKind::Gms.label(), FrictionKind::Gms.name());
    /// ```
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::Karnopp => "Stribeck + Karnopp",
            other => other.name(),
        }
    }

    /// The model's key, for options and files: its tag in [`Friction`]'s file form (feature
    /// `serde`), `"coulomb"`, `"stribeck"`, `"karnopp"`, `"dahl"`, `"lugre"`, `"gms"`.
    ///
    /// ```
    /// assert_eq!(stiction_plants::FrictionKind::LuGre.key(), "lugre");
    /// ```
    #[must_use]
    pub const fn key(self) -> &'static str {
        match self {
            Self::Coulomb => "coulomb",
            Self::Stribeck => "stribeck",
            Self::Karnopp => "karnopp",
            Self::Dahl => "dahl",
            Self::LuGre => "lugre",
            Self::Gms => "gms",
        }
    }

    /// The model of this kind at Coulomb level `coulomb` (N), from the crate's presets for the
    /// other parameters: each configuration's `paper` constructor ([`CoulombConfig::paper`],
    /// [`StribeckConfig::paper`], [`KarnoppConfig::paper`], [`DahlConfig::paper`],
    /// [`LuGreConfig::paper`], [`GmsConfig::paper`]).
    ///
    /// ```
    /// use stiction_plants::{FrictionKind, StribeckConfig};
    ///
    /// let friction = FrictionKind::Stribeck.build(0.4).unwrap();
    /// assert_eq!(friction, StribeckConfig::paper(0.4).build().unwrap().into());
    /// assert_eq!(FrictionKind::Dahl.build(-1.0).unwrap_err().parameter, "coulomb");
    /// ```
    ///
    /// # Errors
    /// The preset's [`ConfigError`]: a level that is negative or not finite (zero where the
    /// model needs a positive one), or so extreme that a derived parameter overflows.
    pub fn build<T: Real>(self, coulomb: T) -> Result<Friction<T>, ConfigError> {
        Ok(match self {
            Self::Coulomb => CoulombConfig::paper(coulomb).build()?.into(),
            Self::Stribeck => StribeckConfig::paper(coulomb).build()?.into(),
            Self::Karnopp => KarnoppConfig::paper(coulomb).build()?.into(),
            Self::Dahl => DahlConfig::paper(coulomb).build()?.into(),
            Self::LuGre => LuGreConfig::paper(coulomb).build()?.into(),
            Self::Gms => GmsConfig::paper(coulomb).build()?.into(),
        })
    }
}

/// Writes the [`key`](FrictionKind::key), which [`FromStr`] reads back.
impl fmt::Display for FrictionKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

/// A friction model's key that is not one of [`FrictionKind::ALL`]'s.
///
/// ```
/// use stiction_plants::{FrictionKind, UnknownFriction};
///
/// // Keys are exact: the table name is not a key.
/// let err = "LuGre".parse::<FrictionKind>().unwrap_err();
/// assert_eq!(err, UnknownFriction("LuGre".into()));
/// assert_eq!("lugre".parse(), Ok(FrictionKind::LuGre));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownFriction(pub String);

impl fmt::Display for UnknownFriction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown friction model {:?}: expected ", self.0)?;
        for (i, kind) in FrictionKind::ALL.iter().enumerate() {
            let separator = match i {
                0 => "",
                i if i + 1 == FrictionKind::ALL.len() => " or ",
                _ => ", ",
            };
            write!(f, "{separator}{}", kind.key())?;
        }
        Ok(())
    }
}

impl std::error::Error for UnknownFriction {}

/// Reads a [`key`](FrictionKind::key), exactly as written (`"lugre"`, not `"LuGre"`).
///
/// ```
/// use stiction_plants::FrictionKind;
///
/// assert_eq!("dahl".parse(), Ok(FrictionKind::Dahl));
/// let err = "maxwell".parse::<FrictionKind>().unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "unknown friction model \"maxwell\": expected coulomb, stribeck, karnopp, dahl, lugre or gms"
/// );
/// ```
impl FromStr for FrictionKind {
    type Err = UnknownFriction;

    fn from_str(key: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|kind| kind.key() == key)
            .ok_or_else(|| UnknownFriction(key.into()))
    }
}
