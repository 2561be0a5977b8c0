//! The identification's result: every estimate with its standard error, the fit's quality,
//! what the data do not excite, and the plants' configurations.

use core::fmt;

use serde::Serialize;

use stiction_plants::{ActuatorConfig, CoulombConfig, Friction, LuGreConfig, StribeckConfig};

use super::IdentifyError;

/// An estimate and its standard error (same unit).
///
/// ```
/// use stiction_identification::Estimate;
///
/// let mass = Estimate { value: 0.045, std_error: 0.0009 }; // kg
/// assert!((mass.relative_error() - 0.02).abs() < 1e-15); // 1e-15: rounding of the quotient
/// // Against the paper's 0.044 kg: 2.3 % off, about one standard error.
/// assert!((mass.relative_error_to(0.044) - 1.0 / 44.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// The estimate.
    pub value: f64,
    /// Its standard error, from the residual variance and `(J^T J)^-1` (`+inf` when the data
    /// cannot bound it).
    pub std_error: f64,
}

impl Estimate {
    /// `std_error / |value|`.
    #[must_use]
    pub fn relative_error(&self) -> f64 {
        self.std_error / self.value.abs()
    }

    /// `|value - truth| / |truth|`: how far the estimate is from a known true value, relative to
    /// it (an identification checked against a simulated plant). NaN for a zero truth estimated
    /// exactly, infinite for a zero truth missed.
    #[must_use]
    pub fn relative_error_to(&self, truth: f64) -> f64 {
        (self.value - truth).abs() / truth.abs()
    }
}

// The one direction type every stiction crate shares, re-exported where this crate had its own.
pub use stiction_core::Direction;

/// The name of a per-direction parameter: `coulomb` gives `coulomb_positive` or
/// `coulomb_negative` (any other parameter keeps its name).
#[must_use]
pub fn parameter_name(parameter: &'static str, direction: Direction) -> &'static str {
    const NAMES: [(&str, &str, &str); 4] = [
        ("coulomb", "coulomb_positive", "coulomb_negative"),
        ("viscous", "viscous_positive", "viscous_negative"),
        ("stiction", "stiction_positive", "stiction_negative"),
        ("breakaway", "breakaway_positive", "breakaway_negative"),
    ];
    let (_, positive, negative) = NAMES
        .iter()
        .find(|(p, _, _)| *p == parameter)
        .copied()
        .unwrap_or((parameter, parameter, parameter));
    match direction {
        Direction::Positive => positive,
        Direction::Negative => negative,
    }
}

/// A parameter estimated per direction; a direction without data has `None`. Magnitudes: the
/// friction at a negative velocity is `-F_c,negative + F_v,negative v`.
///
/// ```
/// use stiction_identification::{Direction, Directions, Estimate};
///
/// let coulomb = Directions {
///     positive: Some(Estimate { value: 0.40, std_error: 0.003 }),
///     negative: Some(Estimate { value: 0.42, std_error: 0.004 }),
/// };
/// assert_eq!(coulomb.get(Direction::Negative).unwrap().value, 0.42);
/// // The symmetric level is the plain mean, its error that of a mean: hypot(3, 4) / 2 = 2.5 mN.
/// // 1e-15 N: rounding.
/// let mean = coulomb.mean().unwrap();
/// assert!((mean.value - 0.41).abs() < 1e-15 && (mean.std_error - 0.0025).abs() < 1e-15);
/// // With one direction only, it is that one.
/// let forward = Directions { negative: None, ..coulomb };
/// assert_eq!(forward.mean(), forward.positive);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Directions {
    /// Moving toward positive positions.
    pub positive: Option<Estimate>,
    /// Moving toward negative positions.
    pub negative: Option<Estimate>,
}

impl Directions {
    /// The estimate for `direction`.
    #[must_use]
    pub fn get(&self, direction: Direction) -> Option<Estimate> {
        match direction {
            Direction::Positive => self.positive,
            Direction::Negative => self.negative,
        }
    }

    pub(super) fn set(&mut self, direction: Direction, estimate: Estimate) {
        match direction {
            Direction::Positive => self.positive = Some(estimate),
            Direction::Negative => self.negative = Some(estimate),
        }
    }

    /// The symmetric value: the mean of the two directions (equal weights: a symmetric model
    /// should not favour the direction that happened to be logged more), or the one there is.
    /// Its standard error is that of the mean, `sqrt(s+^2 + s-^2) / 2`.
    #[must_use]
    pub fn mean(&self) -> Option<Estimate> {
        match (self.positive, self.negative) {
            (Some(p), Some(n)) => Some(Estimate {
                value: 0.5 * (p.value + n.value),
                std_error: 0.5 * p.std_error.hypot(n.std_error),
            }),
            (one, other) => one.or(other),
        }
    }
}

/// The linear fit outside the Stribeck region, which starts the nonlinear one.
///
/// ```
/// # use stiction_identification::{IdentifyConfig, Log, identify};
/// # use stiction_plants::{Actuator, ActuatorConfig, CoulombConfig};
/// # let mut coil = Actuator::new(ActuatorConfig::paper(), CoulombConfig::paper(0.4).build()?)?;
/// # let (mut time, mut position, mut current) = (vec![], vec![], vec![]);
/// # for k in 0..2000 {
/// #     let t = f64::from(k) * 1e-3;
/// #     let i = 1.5 * (2.0 * std::f64::consts::PI * t).sin();
/// #     time.push(t);
/// #     position.push(coil.state().position);
/// #     current.push(i);
/// #     coil.step(i);
/// # }
/// # let log = Log { time: &time, position: &position, current: &current, velocity: None };
/// # let report = identify(&log, &IdentifyConfig::new(0.8)).unwrap();
/// // The paper's coil (0.044 kg, 0.4 N + 0.16 N s/m) under a 1 Hz sine of 1.5 A, as in
/// // [`Report`]'s example. The linear fit uses the fast samples only, outside the Stribeck region.
/// assert_eq!(report.linear.samples, report.samples.fast);
/// // 0.1 %: an exact log; only the smoothing of stops and reversals is left.
/// assert!(report.linear.mass.relative_error_to(0.044) < 1e-3);
/// assert!(report.linear.rms_residual < 1e-3); // N, against 0.4 N of friction
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearFit {
    /// Moving mass `m` (kg).
    pub mass: Estimate,
    /// Coulomb level `F_c` (N) per direction.
    pub coulomb: Directions,
    /// Viscous coefficient `F_v` (N s/m) per direction.
    pub viscous: Directions,
    /// Residual rms (N).
    pub rms_residual: f64,
    /// Samples fitted.
    pub samples: usize,
}

/// How many samples went where.
///
/// ```
/// # use stiction_identification::{IdentifyConfig, Log, identify};
/// # use stiction_plants::{Actuator, ActuatorConfig, CoulombConfig};
/// # let mut coil = Actuator::new(ActuatorConfig::paper(), CoulombConfig::paper(0.4).build()?)?;
/// # let (mut time, mut position, mut current) = (vec![], vec![], vec![]);
/// # for k in 0..2000 {
/// #     let t = f64::from(k) * 1e-3;
/// #     let i = 1.5 * (2.0 * std::f64::consts::PI * t).sin();
/// #     time.push(t);
/// #     position.push(coil.state().position);
/// #     current.push(i);
/// #     coil.step(i);
/// # }
/// # let log = Log { time: &time, position: &position, current: &current, velocity: None };
/// # let report = identify(&log, &IdentifyConfig::new(0.8)).unwrap();
/// // The log of [`Report`]'s example: 2000 samples, of which the 31-sample window leaves 1970;
/// // the one start from rest is the breakaway seen.
/// let counts = report.samples;
/// assert_eq!((counts.total, counts.differentiated, counts.breakaways), (2000, 1970, 1));
/// assert!(counts.sliding + counts.rest <= counts.differentiated);
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SampleCounts {
    /// Samples in the log.
    pub total: usize,
    /// Samples with a full differentiation window (the log less `2M`).
    pub differentiated: usize,
    /// Sliding samples (every speed in the window above `rest_speed`, one sign): the
    /// nonlinear fit's.
    pub sliding: usize,
    /// Sliding samples above `sliding_speed`: the linear fit's.
    pub fast: usize,
    /// Sliding samples below `sliding_speed`: the Stribeck region's.
    pub slow: usize,
    /// Samples at rest.
    pub rest: usize,
    /// Starts of motion from rest (breakaway events), both directions.
    pub breakaways: usize,
}

/// What the data say too little about, and about which parameter.
///
/// ```
/// # use stiction_identification::{IdentifyConfig, Log, identify};
/// # use stiction_plants::{Actuator, ActuatorConfig, CoulombConfig};
/// # let mut coil = Actuator::new(ActuatorConfig::paper(), CoulombConfig::paper(0.4).build()?)?;
/// # let (mut time, mut position, mut current) = (vec![], vec![], vec![]);
/// # for k in 0..2000 {
/// #     let t = f64::from(k) * 1e-3;
/// #     let i = 1.5 * (2.0 * std::f64::consts::PI * t).sin();
/// #     time.push(t);
/// #     position.push(coil.state().position);
/// #     current.push(i);
/// #     coil.step(i);
/// # }
/// # let log = Log { time: &time, position: &position, current: &current, velocity: None };
/// # let report = identify(&log, &IdentifyConfig::new(0.8)).unwrap();
/// use stiction_identification::{Warning, WarningKind};
///
/// // In [`Report`]'s log the axis starts from rest once, forward: nothing says how it breaks
/// // away backward.
/// let expected = Warning { parameter: "breakaway_negative", kind: WarningKind::NoRestPeriods };
/// assert!(report.warnings.contains(&expected));
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Warning {
    /// The parameter, as named in the report's JSON keys without the unit (`mass`,
    /// `coulomb_negative`, `stribeck_velocity`, `stiffness`, ...).
    pub parameter: &'static str,
    /// Why.
    pub kind: WarningKind,
}

/// Why a parameter is poorly determined.
///
/// ```
/// # use stiction_identification::{IdentifyConfig, Log, identify};
/// # use stiction_plants::{Actuator, ActuatorConfig, CoulombConfig};
/// # let mut coil = Actuator::new(ActuatorConfig::paper(), CoulombConfig::paper(0.4).build()?)?;
/// # let (mut time, mut position, mut current) = (vec![], vec![], vec![]);
/// # for k in 0..2000 {
/// #     let t = f64::from(k) * 1e-3;
/// #     let i = 1.5 * (2.0 * std::f64::consts::PI * t).sin();
/// #     time.push(t);
/// #     position.push(coil.state().position);
/// #     current.push(i);
/// #     coil.step(i);
/// # }
/// # let log = Log { time: &time, position: &position, current: &current, velocity: None };
/// # let report = identify(&log, &IdentifyConfig::new(0.8)).unwrap();
/// use stiction_identification::WarningKind;
///
/// // [`Report`]'s log has exact positions: no quantization, and no presliding (a Coulomb plant)
/// // for the bristle stiffness.
/// let stiffness = report.warnings.iter().find(|w| w.parameter == "stiffness").unwrap();
/// assert_eq!(stiffness.kind, WarningKind::NoPresliding { resolution: 0.0 });
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum WarningKind {
    /// The axis never slid this way: the parameter is missing (the symmetric configurations
    /// use the other direction's value).
    OneDirection,
    /// Too few sliding samples below `sliding_speed`: the Stribeck curve is not seen (the
    /// parameter is missing, or, for the static level, taken from the breakaway).
    NoLowSpeedData {
        /// Sliding samples below `sliding_speed`.
        samples: usize,
    },
    /// No start of motion from rest this way: no breakaway force.
    NoRestPeriods,
    /// The position did not change measurably at rest before breakaway: no presliding
    /// stiffness (a static map, or a sensor too coarse for micrometre deflections).
    NoPresliding {
        /// The quantization step the readings show (m); zero if they are not quantized.
        resolution: f64,
    },
    /// The standard error is a large part of the estimate (more than 10 %).
    PoorlyDetermined {
        /// `std_error / |value|`.
        relative_error: f64,
    },
    /// The two directions differ by more than twice the standard error of their difference,
    /// and by more than 1 % of their mean: the symmetric configurations' mean hides a real
    /// asymmetry.
    Asymmetric {
        /// `positive - negative`.
        difference: f64,
        /// The standard error of the difference.
        std_error: f64,
    },
    /// The nonlinear fit did not converge: the Stribeck parameters are missing and the rest
    /// are the linear fit's.
    NotConverged,
    /// The static level (the curve's `F_s`, or else the breakaway force) came out below the
    /// Coulomb level: the data show no stiction above Coulomb friction (a Coulomb-only axis, or
    /// a breakaway a hair below the Coulomb level, within its uncertainty of it). A static
    /// map has `F_s >= F_c`, so the level is set to Coulomb's (with the standard error of the
    /// difference); when no direction is left with stiction above Coulomb friction, the Stribeck
    /// curve's `v_s` and exponent describe no drop and are not determined (these warnings give
    /// the symmetric levels' difference), and the map is Coulomb's ([`Report::friction`]).
    NoStiction {
        /// The static level less the Coulomb level (N), negative.
        difference: f64,
        /// Its standard error (N).
        std_error: f64,
    },
    /// A derived value came out negative and was set to zero (for `damping`: the viscous
    /// friction already exceeds the damping of the chosen ratio).
    Clamped {
        /// The value before clamping.
        value: f64,
    },
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let p = self.parameter;
        match self.kind {
            WarningKind::OneDirection => write!(f, "`{p}`: the axis never slid this way"),
            WarningKind::NoLowSpeedData { samples } => write!(
                f,
                "`{p}`: only {samples} sliding samples below `sliding_speed`: no Stribeck curve"
            ),
            WarningKind::NoRestPeriods => {
                write!(f, "`{p}`: no start of motion from rest this way")
            }
            WarningKind::NoPresliding { resolution } => write!(
                f,
                "`{p}`: no measurable presliding displacement before breakaway (resolution {resolution:e} m)"
            ),
            WarningKind::PoorlyDetermined { relative_error } => {
                write!(f, "`{p}`: standard error {:.0} % of the estimate", 100.0 * relative_error)
            }
            WarningKind::Asymmetric { difference, std_error } => write!(
                f,
                "`{p}`: the directions differ by {difference:e} (standard error {std_error:e}); the symmetric value is their mean"
            ),
            WarningKind::NotConverged => write!(f, "`{p}`: the nonlinear fit did not converge"),
            WarningKind::NoStiction { difference, std_error } => write!(
                f,
                "`{p}`: the static level came out {:e} N below the Coulomb level (standard error {std_error:e}): no stiction above Coulomb friction is seen, so the static level is Coulomb's and the Stribeck curve is not determined",
                -difference
            ),
            WarningKind::Clamped { value } => {
                write!(f, "`{p}`: came out as {value:e}, set to zero")
            }
        }
    }
}

/// A model of the Stribeck curve's exponent that [`ModelChoice`] compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExponentModel {
    /// The exponent fitted with the rest (the report's [`exponent`](Report::exponent)).
    Free,
    /// The exponent held at 1 (an exponential decay).
    One,
    /// The exponent held at 2 (a Gaussian decay, LuGre's curve).
    Two,
}

/// Which exponent of the Stribeck curve the data prefer: the Bayesian information criterion
/// (BIC) of the curve with its exponent free, held at 1 and held at 2, each fitted to the same
/// sliding samples with the same held terms. Lower is better; only differences matter.
///
/// BIC, not AIC, since the question is whether the exponent *is* a round value: BIC picks a
/// true held model as the log grows, AIC keeps preferring the free one by chance. In its
/// quasi-likelihood form, `RSS / (c s^2) + k ln n` (`s^2` the free fit's residual variance):
/// the residuals are neither white nor only noise (the smoothing, the loop), and the
/// overdispersion `c`, the ratio of the reported exponent's variance to its white-residual
/// one, keeps the likelihood ratio at what the reported standard errors support. A model is preferred when its criterion is at least 2 below every other's (below
/// 2 a difference is "not worth more than a bare mention" on Kass and Raftery's scale);
/// otherwise the data cannot tell ([`preferred`](Self::preferred) is `None`).
///
/// ```
/// use stiction_identification::{ExponentModel, ModelChoice};
///
/// let choice = ModelChoice {
///     free: Some(-1200.0),
///     exponent_1: Some(-1150.0),
///     exponent_2: Some(-1203.0),
///     overdispersion: 40.0,
///     preferred: Some(ExponentModel::Two),
/// };
/// // Exponent 2 is 3 below the free fit and 53 below exponent 1: more than the threshold of 2
/// // below every other, so `identify` would prefer it.
/// assert_eq!(choice.difference(ExponentModel::Free, ExponentModel::Two), Some(3.0));
/// assert_eq!(choice.to_string(), "the data prefer the exponent 2 (quasi-BIC, free: -1200.0, 1: -1150.0, 2: -1203.0)");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelChoice {
    /// BIC with the exponent free (`None` if not evaluated).
    pub free: Option<f64>,
    /// BIC with the exponent held at 1 (`None` when that fit did not converge).
    pub exponent_1: Option<f64>,
    /// BIC with the exponent held at 2 (`None` when that fit did not converge).
    pub exponent_2: Option<f64>,
    /// The overdispersion `c` the criterion divides the log-likelihood by (at least 1).
    pub overdispersion: f64,
    /// The model whose criterion is at least 2 below every other's, if one is.
    pub preferred: Option<ExponentModel>,
}

impl ModelChoice {
    /// The BIC of `model`.
    #[must_use]
    pub fn bic(&self, model: ExponentModel) -> Option<f64> {
        match model {
            ExponentModel::Free => self.free,
            ExponentModel::One => self.exponent_1,
            ExponentModel::Two => self.exponent_2,
        }
    }

    /// `BIC(a) - BIC(b)`: positive when the data prefer `b`.
    #[must_use]
    pub fn difference(&self, a: ExponentModel, b: ExponentModel) -> Option<f64> {
        Some(self.bic(a)? - self.bic(b)?)
    }
}

impl ExponentModel {
    /// The model's name in reports and JSON: `free`, `1` or `2`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Free => "free",
            Self::One => "1",
            Self::Two => "2",
        }
    }
}

impl fmt::Display for ModelChoice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.preferred {
            Some(model) => write!(f, "the data prefer the exponent {}", model.name())?,
            None => write!(f, "the data cannot tell the exponent's models apart")?,
        }
        write!(f, " (quasi-BIC")?;
        for model in [ExponentModel::Free, ExponentModel::One, ExponentModel::Two] {
            match self.bic(model) {
                Some(b) => write!(f, ", {}: {b:.1}", model.name())?,
                None => write!(f, ", {}: not converged", model.name())?,
            }
        }
        write!(f, ")")
    }
}

/// An identified axis.
///
/// The dynamics are `K_t i = m a + F(v)` with, per direction `d = sign(v)`,
/// `F(v) = d (F_c,d + (F_s,d - F_c,d) exp(-|v / v_s|^a)) + F_v,d v`. The mass, Coulomb and
/// viscous estimates are the [`linear`](Report::linear) fit's (outside the Stribeck region);
/// the curve's (`F_s`, `v_s`, `a`) come from the nonlinear fit over all sliding samples with
/// those held, and `F_s` is the breakaway force where there is one (see the
/// [method](super#method)).
///
/// ```
/// use stiction_identification::{IdentifyConfig, Log, identify};
/// use stiction_plants::{Actuator, ActuatorConfig, CoulombConfig};
///
/// // Two seconds of the paper's coil (0.044 kg) with 0.4 N Coulomb and 0.16 N s/m viscous
/// // friction, driven by a 1 Hz, 1.5 A sine sampled every 1 ms, the current logged as held.
/// let mut coil = Actuator::new(ActuatorConfig::paper(), CoulombConfig::paper(0.4).build()?)?;
/// let (mut time, mut position, mut current) = (vec![], vec![], vec![]);
/// for k in 0..2000 {
///     let t = f64::from(k) * 1e-3;
///     let i = 1.5 * (2.0 * std::f64::consts::PI * t).sin();
///     time.push(t);
///     position.push(coil.state().position);
///     current.push(i);
///     coil.step(i);
/// }
/// let log = Log { time: &time, position: &position, current: &current, velocity: None };
/// let report = identify(&log, &IdentifyConfig::new(0.8)).unwrap();
/// // 0.1 %: the log is exact; only the smoothing of stops and reversals is left.
/// assert!(report.mass.relative_error_to(0.044) < 1e-3);
/// assert!(report.coulomb.mean().unwrap().relative_error_to(0.4) < 1e-3);
/// assert!(report.viscous.mean().unwrap().relative_error_to(0.16) < 1e-3);
/// // The sine starts from rest once, moving forward: no breakaway backward, and no drop
/// // below the Coulomb level, so the map is Coulomb's.
/// assert!(report.warns("breakaway_negative"));
/// assert_eq!(report.friction().unwrap().kind(), stiction_plants::FrictionKind::Coulomb);
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// Force constant `K_t` (N/A), as given.
    pub force_constant: f64,
    /// Sample period (s): the log's mean interval.
    pub period: f64,
    /// Moving mass `m` (kg).
    pub mass: Estimate,
    /// Coulomb level `F_c` (N) per direction.
    pub coulomb: Directions,
    /// Viscous coefficient `F_v` (N s/m) per direction.
    pub viscous: Directions,
    /// Static level `F_s` (N) of the Stribeck curve per direction (its limit at `v -> 0`).
    pub stiction: Directions,
    /// Stribeck velocity `v_s` (m/s), both directions.
    pub stribeck_velocity: Option<Estimate>,
    /// Stribeck exponent `a`, both directions.
    pub exponent: Option<Estimate>,
    /// Which exponent the data prefer (free, 1 or 2), when the curve was fitted.
    pub exponent_choice: Option<ModelChoice>,
    /// Breakaway force (N) per direction. Each start from rest brackets it, between the largest
    /// force held at rest before it and the largest force until the axis slides; the estimate
    /// is the largest lower bound, and its "standard error" the distance to the smallest upper
    /// bound (small for a slow force ramp, large for fast-rising forces only, or where a
    /// coarse sensor ends the rest at the first step of presliding).
    pub breakaway: Directions,
    /// LuGre's bristle stiffness `sigma_0` (N/m) from the presliding displacement before
    /// breakaway, if the position resolution shows it.
    pub stiffness: Option<Estimate>,
    /// LuGre's bristle damping `sigma_1` (N s/m): `2 zeta sqrt(sigma_0 m) - F_v` for the
    /// configured damping ratio `zeta` of the bristle-mass oscillation `m x'' + (sigma_1 + F_v)
    /// x' + sigma_0 x = 0` (the linearized presliding dynamics), clamped at zero.
    pub damping: Option<f64>,
    /// The fitted friction curve per direction on a grid of speeds, with its standard error
    /// (see [`Curve`](crate::Curve)).
    pub curve: Curves,
    /// Residual rms (N) of the whole map over all sliding samples (of the linear fit over its
    /// samples when there is no Stribeck fit).
    pub rms_residual: f64,
    /// The linear fit outside the Stribeck region.
    pub linear: LinearFit,
    /// Sample counts.
    pub samples: SampleCounts,
    /// What the data do not excite, one entry per parameter and reason.
    pub warnings: Vec<Warning>,
    /// The experiments that determined parameters otherwise than [`Report::source`]'s default,
    /// by parameter name (as in [`Warning::parameter`]); the last entry for a name counts.
    pub sources: Vec<(&'static str, Source)>,
}

/// Which experiment, and which part of it, determined a parameter of a [`Report`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Source {
    /// The differentiated log's sliding samples: the constant-speed moves of the
    /// [`Experiment`](crate::Experiment) (or whatever the log moved at).
    SteadySpeeds,
    /// The starts from rest: the force ramps of the [`Experiment`](crate::Experiment).
    Ramps,
    /// The output-error fit of the [`StepExperiment`](crate::StepExperiment)'s log
    /// ([`Report::with_steps`]).
    Steps,
}

impl Source {
    /// Its name in tables and JSON: `steady speeds`, `ramps`, `steps (output error)`.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::SteadySpeeds => "steady speeds",
            Self::Ramps => "ramps",
            Self::Steps => "steps (output error)",
        }
    }
}

impl Report {
    /// The experiment that determined `parameter` (a name as in [`Warning::parameter`]): the
    /// last entry of [`sources`](Self::sources) for it, else the ramps for the breakaway and
    /// presliding, the steady speeds for the rest.
    #[must_use]
    pub fn source(&self, parameter: &str) -> Source {
        let listed = self.sources.iter().rev().find(|(name, _)| *name == parameter);
        match listed {
            Some(&(_, source)) => source,
            None if parameter.starts_with("breakaway") || parameter == "stiffness" => Source::Ramps,
            None => Source::SteadySpeeds,
        }
    }

    /// Whether some warning names `parameter`.
    #[must_use]
    pub fn warns(&self, parameter: &str) -> bool {
        self.warnings.iter().any(|w| w.parameter == parameter)
    }

    /// The symmetric Coulomb friction: the means of the two directions (see
    /// [`Directions::mean`]; a [`WarningKind::Asymmetric`] says when they differ).
    ///
    /// # Errors
    /// [`IdentifyError::Config`] when the estimates do not validate (a negative viscous
    /// coefficient from a poor fit).
    pub fn coulomb_config(&self) -> Result<CoulombConfig<f64>, IdentifyError> {
        let config = CoulombConfig { coulomb: mean(&self.coulomb), viscous: mean(&self.viscous) };
        config.build()?;
        Ok(config)
    }

    /// The symmetric Stribeck map: each level the mean of the two directions. Without a
    /// Stribeck fit (no low-speed data) the static level is the mean breakaway force.
    ///
    /// # Errors
    /// [`IdentifyError::NotIdentified`] naming `stribeck_velocity` or `exponent` when the
    /// data do not give them; [`IdentifyError::Config`] when the estimates do not validate.
    pub fn stribeck_config(&self) -> Result<StribeckConfig<f64>, IdentifyError> {
        let config = StribeckConfig {
            coulomb: mean(&self.coulomb),
            stiction: self.static_level()?,
            stribeck_velocity: required(self.stribeck_velocity, "stribeck_velocity")?,
            exponent: required(self.exponent, "exponent")?,
            viscous: mean(&self.viscous),
        };
        config.build()?;
        Ok(config)
    }

    /// The static map the data determine, as a model: the symmetric Stribeck map (see
    /// [`stribeck_config`](Self::stribeck_config)), or Coulomb plus viscous friction (see
    /// [`coulomb_config`](Self::coulomb_config)) where no direction shows stiction above its
    /// Coulomb level (a [`WarningKind::NoStiction`] on `stribeck_velocity`).
    ///
    /// # Errors
    /// As the configuration's.
    pub fn friction(&self) -> Result<Friction<f64>, IdentifyError> {
        let no_stiction = self.warnings.iter().any(|w| {
            w.parameter == "stribeck_velocity" && matches!(w.kind, WarningKind::NoStiction { .. })
        });
        if no_stiction {
            Ok(self.coulomb_config()?.build()?.into())
        } else {
            Ok(self.stribeck_config()?.build()?.into())
        }
    }

    /// LuGre friction on the symmetric Stribeck map, with the presliding stiffness and the
    /// damping. LuGre's curve has the exponent 2 whatever the fitted one. Its `F_s` is the
    /// breakaway force where one was measured: a bristle contact creeps under a slow ramp and
    /// breaks away below its `F_s` (0.43 N for the crate's 0.6 N preset at 0.2 N/s), so for
    /// such a contact this level is low.
    ///
    /// # Errors
    /// [`IdentifyError::NotIdentified`] naming `stiffness` or `stribeck_velocity` when the
    /// data do not give them; [`IdentifyError::Config`] when the estimates do not validate.
    pub fn lugre_config(&self) -> Result<LuGreConfig<f64>, IdentifyError> {
        let config = LuGreConfig {
            coulomb: mean(&self.coulomb),
            stiction: self.static_level()?,
            stribeck_velocity: required(self.stribeck_velocity, "stribeck_velocity")?,
            stiffness: required(self.stiffness, "stiffness")?,
            damping: self.damping.ok_or(IdentifyError::NotIdentified { parameter: "damping" })?,
            viscous: mean(&self.viscous),
            damping_cutoff: None,
        };
        config.build()?;
        Ok(config)
    }

    /// `base` with the identified mass and the given force constant.
    ///
    /// # Errors
    /// [`IdentifyError::Config`] when the result does not validate (a non-positive mass from
    /// a poor fit).
    pub fn actuator_config(
        &self,
        base: ActuatorConfig<f64>,
    ) -> Result<ActuatorConfig<f64>, IdentifyError> {
        let config =
            ActuatorConfig { mass: self.mass.value, force_constant: self.force_constant, ..base };
        stiction_core::validate::positive("mass", config.mass)?;
        Ok(config)
    }

    /// The Stribeck static level: the fitted one, or else the breakaway force.
    fn static_level(&self) -> Result<f64, IdentifyError> {
        self.stiction
            .mean()
            .or(self.breakaway.mean())
            .map(|e| e.value)
            .ok_or(IdentifyError::NotIdentified { parameter: "stiction" })
    }
}

/// The mean of both directions' values (the linear fit always has at least one direction).
fn mean(directions: &Directions) -> f64 {
    directions.mean().map_or(0.0, |e| e.value)
}

/// The value of an estimate the data may not have given.
fn required(estimate: Option<Estimate>, parameter: &'static str) -> Result<f64, IdentifyError> {
    estimate.map(|e| e.value).ok_or(IdentifyError::NotIdentified { parameter })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_error_to_a_truth_is_relative_to_its_magnitude_whatever_its_sign() {
        let estimate = Estimate { value: 0.44, std_error: 0.01 };
        // 0.04 / 0.4, to the rounding of 0.44 - 0.4 (a few ulps of 0.44).
        approx::assert_relative_eq!(estimate.relative_error_to(0.4), 0.1, max_relative = 1e-14);
        let negative = Estimate { value: -0.44, std_error: 0.01 };
        assert_eq!(negative.relative_error_to(-0.4), estimate.relative_error_to(0.4));
        assert_eq!(negative.relative_error_to(0.44), 2.0);
        assert_eq!(estimate.relative_error_to(0.44), 0.0);
    }
}

/// The speeds of each direction's grid.
pub const CURVE_POINTS: usize = 32;

/// One direction's fitted friction curve on a grid of speeds, with its standard error.
///
/// The force is the magnitude of the friction opposing motion that way, as the report's
/// per-direction levels are (the force at a negative velocity is minus it):
/// `F_c,d + (F_s,d - F_c,d) exp(-(v / v_s)^a) + F_v,d v` with the report's estimates, or
/// `F_c,d + F_v,d v` where the data show no stiction that way
/// ([`WarningKind::NoStiction`]). The speeds are log-spaced (the curve's shape lives in decades
/// of speed) from `rest_speed` to the fastest sliding sample that way: the range the fit saw.
///
/// The standard error is the delta method's, `sqrt(g^T C g)` with `g` the curve's gradient in
/// the parameters, on the covariance `C` of the reported standard errors: its diagonal their
/// squares, its correlations those of the block-robust sandwich they come from (see
/// [`identify`](crate::identify)). Parameters of different fits are taken as uncorrelated: the
/// curve's fit with the linear terms held, and a breakaway force held as `F_s`. In the JSON of
/// the `identify` example: `curve.positive.speeds_m_s`, `force_n`, `std_error_n`.
///
/// ```
/// # use stiction_identification::{IdentifyConfig, Log, identify};
/// # use stiction_plants::{Actuator, ActuatorConfig, CoulombConfig};
/// # let mut coil = Actuator::new(ActuatorConfig::paper(), CoulombConfig::paper(0.4).build()?)?;
/// # let (mut time, mut position, mut current) = (vec![], vec![], vec![]);
/// # for k in 0..2000 {
/// #     let t = f64::from(k) * 1e-3;
/// #     let i = 1.5 * (2.0 * std::f64::consts::PI * t).sin();
/// #     time.push(t);
/// #     position.push(coil.state().position);
/// #     current.push(i);
/// #     coil.step(i);
/// # }
/// # let log = Log { time: &time, position: &position, current: &current, velocity: None };
/// # let report = identify(&log, &IdentifyConfig::new(0.8)).unwrap();
/// // The paper's coil with 0.4 N Coulomb and 0.16 N s/m viscous friction, as in [`Report`]'s
/// // example: no stiction, so each direction's curve is Coulomb's and viscous friction's.
/// let forward = report.curve.positive.as_ref().unwrap();
/// assert_eq!(forward.speeds_m_s.len(), stiction_identification::CURVE_POINTS);
/// for ((v, f), s) in forward.speeds_m_s.iter().zip(&forward.force_n).zip(&forward.std_error_n) {
///     // 1e-3 relative: an exact log, with only the smoothing of reversals left.
///     assert!((f - (0.4 + 0.16 * v)).abs() < 1e-3 * 0.4);
///     assert!(*s > 0.0 && *s < 1e-3);
/// }
/// # Ok::<(), stiction_plants::ConfigError>(())
/// ```
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Curve {
    /// Speeds (m/s), increasing.
    pub speeds_m_s: Vec<f64>,
    /// The fitted friction force at each speed (N).
    pub force_n: Vec<f64>,
    /// Its standard error (N).
    pub std_error_n: Vec<f64>,
}

/// The fitted curve per direction ([`Curve`]): `None` for a direction that never slid, and for
/// both when the log does not determine the map (no Stribeck curve fitted, yet stiction seen:
/// too little slow sliding, or a fit that did not converge).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Curves {
    /// Moving toward positive positions.
    pub positive: Option<Curve>,
    /// Moving toward negative positions.
    pub negative: Option<Curve>,
}

impl Curves {
    /// The curve for `direction`.
    #[must_use]
    pub fn get(&self, direction: Direction) -> Option<&Curve> {
        match direction {
            Direction::Positive => self.positive.as_ref(),
            Direction::Negative => self.negative.as_ref(),
        }
    }
}
