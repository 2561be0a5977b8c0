//! The eight friction-compensation methods of the comparison, built per joint from one design.
//!
//! Every method shares the pole-placement PID gains of [`PolePlacement`] (all three closed-loop
//! poles at `-ω`), so the comparison isolates what each adds against friction:
//!
//! | method | controller |
//! | --- | --- |
//! | [`Method::Pid`] | the conventional PID |
//! | [`Method::ReversedIntegral`] | the same PID with a reversed integrator (Eqs. 11-16), command-velocity sign |
//! | [`Method::ReversedDwell`] | the reversed integrator told of dwells by the reference ([`DwellReversedPid`]; not in the paper) |
//! | [`Method::SlotineLi`] | the adaptive law of Eqs. 2 and 8, parameters from [`PolePlacement::slotine_li`] |
//! | [`Method::FrictionFeedforward`] | PID + model-based feed-forward of the nominal friction map and mass |
//! | [`Method::DisturbanceObserver`] | PID + Ohnishi's disturbance observer on the nominal mass |
//! | [`Method::LuGreObserver`] | PID + LuGre-observer compensation with the nominal LuGre model |
//! | [`Method::Dither`] | PID + a sinusoidal dither |
//!
//! and, on the coupled plant only, [`Method::ManipulatorSlotineLi`]: one law of all six joints
//! (the manipulator form of Slotine and Li's, [`MethodDesign::manipulator`]).
//!
//! The model-based compensators assume the *nominal* friction of the joint's friction kind
//! ([`NominalFriction`]); a study of model error changes the plant, not the design.

use core::fmt;
use core::str::FromStr;

use nalgebra::SVector;
use serde::Serialize;
use stiction_controllers::{
    AnyLaw, Compensated, DisturbanceObserver, DisturbanceObserverConfig, Dither, DitherConfig,
    DwellConfig, DwellReversedPid, FeedforwardConfig, FrictionFeedforward, LuGreObserver,
    LuGreObserverConfig, MultiAxisConfig, MultiAxisSlotineLi, Period, Pid, PidConfig, ReversedPid,
    SignShape, SlotineLi, SlotineLiConfig, VelocitySource,
};

use stiction_plants::Friction;

use super::NominalFriction;
use crate::Error;
use stiction_simulation::design::PolePlacement;
use stiction_simulation::dynamics::{PRPS_PARAMETERS, PrpsBody, PrpsRegressor};

/// A friction-compensation method: a feedback law, possibly with a compensator.
///
/// [`key`](Self::key) names it in options, files and JSON (serde writes the same key), and is
/// what [`FromStr`] reads; [`label`](Self::label) is how tables print it.
///
/// ```
/// use stiction_paper::Method;
///
/// let method: Method = "lugre-observer".parse().unwrap();
/// assert_eq!(method, Method::LuGreObserver);
/// assert_eq!(serde_json::to_value(method).unwrap(), method.key());
/// assert!(Method::ALL.iter().all(|m| m.key().parse() == Ok(*m)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// The conventional PID (Fig. 7).
    Pid,
    /// The reversed-integral PID (Fig. 8).
    ReversedIntegral,
    /// The reversed-integral PID told of dwells by the reference: the learnt friction kept at a
    /// stop and restored in the next move's direction, the integral bled meanwhile.
    ReversedDwell,
    /// The Slotine-Li adaptive law the reversed integral is derived from.
    SlotineLi,
    /// PID plus model-based friction feed-forward.
    FrictionFeedforward,
    /// PID plus a disturbance observer.
    DisturbanceObserver,
    /// PID plus LuGre-observer friction compensation.
    #[serde(rename = "lugre-observer")]
    LuGreObserver,
    /// PID plus dither.
    Dither,
    /// The manipulator form of Slotine-Li: one law of all six joints on the coupled rigid body
    /// (not one of [`ALL`](Self::ALL): it runs on the coupled plant only).
    ManipulatorSlotineLi,
}

impl Method {
    /// Every per-joint method, in the order of the comparison's tables.
    pub const ALL: [Self; 8] = [
        Self::Pid,
        Self::ReversedIntegral,
        Self::ReversedDwell,
        Self::SlotineLi,
        Self::FrictionFeedforward,
        Self::DisturbanceObserver,
        Self::LuGreObserver,
        Self::Dither,
    ];

    /// A short label for tables and legends.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Pid => "PID",
            Self::ReversedIntegral => "reversed",
            Self::ReversedDwell => "reversed (dwell)",
            Self::SlotineLi => "Slotine-Li",
            Self::FrictionFeedforward => "friction FF",
            Self::DisturbanceObserver => "DOB",
            Self::LuGreObserver => "LuGre obs.",
            Self::Dither => "dither",
            Self::ManipulatorSlotineLi => "manipulator S-L",
        }
    }

    /// The method's key, as options, files and JSON name it: `"pid"`, `"reversed-integral"`,
    /// `"reversed-dwell"`, `"slotine-li"`, `"friction-feedforward"`, `"disturbance-observer"`,
    /// `"lugre-observer"` (the name of the LuGre model's key, `lugre`), `"dither"` and
    /// `"manipulator-slotine-li"`.
    #[must_use]
    pub const fn key(self) -> &'static str {
        match self {
            Self::Pid => "pid",
            Self::ReversedIntegral => "reversed-integral",
            Self::ReversedDwell => "reversed-dwell",
            Self::SlotineLi => "slotine-li",
            Self::FrictionFeedforward => "friction-feedforward",
            Self::DisturbanceObserver => "disturbance-observer",
            Self::LuGreObserver => "lugre-observer",
            Self::Dither => "dither",
            Self::ManipulatorSlotineLi => "manipulator-slotine-li",
        }
    }
}

/// The spelling serde once gave [`Method::LuGreObserver`] (its kebab case of `LuGre`), still
/// read so that names saved from earlier results keep working.
const OLD_LUGRE_OBSERVER_KEY: &str = "lu-gre-observer";

/// Reads the [`key`](Method::key) of one of [`Method::ALL`], exactly as written; the manipulator
/// form of Slotine-Li is no one joint's method and is not read.
///
/// ```
/// use stiction_paper::Method;
///
/// assert_eq!("dither".parse(), Ok(Method::Dither));
/// let err = "pd".parse::<Method>().unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "unknown method \"pd\": expected pid, reversed-integral, reversed-dwell, slotine-li, \
///      friction-feedforward, disturbance-observer, lugre-observer or dither"
/// );
/// ```
impl FromStr for Method {
    type Err = UnknownMethod;

    fn from_str(key: &str) -> Result<Self, Self::Err> {
        if key == OLD_LUGRE_OBSERVER_KEY {
            return Ok(Self::LuGreObserver);
        }
        Self::ALL
            .into_iter()
            .find(|method| method.key() == key)
            .ok_or_else(|| UnknownMethod(key.into()))
    }
}

/// A name that is no [`key`](Method::key) of [`Method::ALL`]; its message lists the keys.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownMethod(pub String);

impl fmt::Display for UnknownMethod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown method {:?}: expected ", self.0)?;
        for (i, method) in Method::ALL.iter().enumerate() {
            let separator = match i {
                0 => "",
                i if i + 1 == Method::ALL.len() => " or ",
                _ => ", ",
            };
            write!(f, "{separator}{}", method.key())?;
        }
        Ok(())
    }
}

impl std::error::Error for UnknownMethod {}

/// Everything the eight methods are built from; [`MethodDesign::paper`] gives the comparison's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MethodDesign {
    /// The PID of every method except Slotine-Li (pole-placement gains, limits); its output
    /// limits also bound the compensated sums.
    pub pid: PidConfig<f64>,
    /// The adaptive law.
    pub slotine_li: SlotineLiConfig<f64>,
    /// The friction feed-forward.
    pub feedforward: FeedforwardConfig<f64>,
    /// The disturbance observer.
    pub observer: DisturbanceObserverConfig<f64>,
    /// The LuGre observer.
    pub lugre: LuGreObserverConfig<f64>,
    /// The dither.
    pub dither: DitherConfig<f64>,
    /// Hysteresis of the reversed integral's direction latch on the command velocity, m/s (the
    /// comparison's: [`COMMAND_BAND`]).
    pub reversal_hysteresis: f64,
    /// The dwell-aware reversed integral's time constant with which its integral bleeds at a
    /// dwell, s (the comparison's: [`DWELL_BLEED`]); its PID is [`pid`](Self::pid), its
    /// standstill band [`reversal_hysteresis`](Self::reversal_hysteresis).
    pub dwell_bleed_time_constant: f64,
    /// The dwell-aware reversed integral's in-position band, m (infinite: no integration at a
    /// dwell).
    pub in_position_band: f64,
    /// The dwell-aware reversed integral's friction before its first move, A: the nominal
    /// Coulomb level over the force constant, as the model-based compensators assume.
    pub initial_friction: f64,
}

impl MethodDesign {
    /// The comparison's design for an axis of `pole`'s mass and force constant, a current limit
    /// of `current_limit` (A) and nominally the given `friction`: the pole-placement PID
    /// ([`PolePlacement::pid_config`]), Slotine-Li from [`PolePlacement::slotine_li`] within the
    /// PID's limits, and for the compensators:
    ///
    /// - feed-forward of the [`NominalFriction`] map and the mass, at the command velocity with
    ///   a hard sign beyond the band;
    /// - disturbance observer on the nominal mass at `g = 2π · 80 Hz` (`g h = 0.5` at 1 kHz),
    ///   four times the loop's 20 Hz: fast enough to relearn friction soon after a reversal,
    ///   while the velocity noise it passes on (with the 5 µm sensor) stays about twice the
    ///   PID's own command noise;
    /// - LuGre observer of the nominal LuGre model, driven by the measured velocity as published,
    ///   with `k = 100 /s`: an error of 20 µm (twice the presliding length `F_c / σ₀`) swings the
    ///   stuck bristle estimate across its whole range, `±F_c / σ₀`, in 10 ms;
    /// - dither of the nominal `F_c / K_t` (0.5 A at 0.4 N) at 100 Hz, five times the loop's bandwidth;
    /// - [`COMMAND_BAND`] for every law that takes the command velocity's sign: the reversed
    ///   integral's and Slotine-Li's direction latch, the feed-forward's sign.
    ///
    /// The three free parameters follow these rules rather than the best score. A sweep over the
    /// whole comparison found: the DOB's errors keep falling up to `g h = 2` (320 Hz, a third
    /// lower mean error than at 80 Hz) while its command noise grows to three times the PID's at
    /// 160 Hz; `k = 100 /s` was the best of the LuGre gains tried (2 to 150 /s); a dither of 1 A
    /// (above the breakaway force) lowers errors further, with a current ripple of 0.5 A rms from
    /// sample to sample.
    #[must_use]
    pub fn paper(pole: &PolePlacement, current_limit: f64, friction: &Friction<f64>) -> Self {
        let pid = pole.pid_config(current_limit);
        let friction = NominalFriction::of_model(friction);
        let (mass, force_constant) = (pole.mass(), pole.force_constant());
        Self {
            pid,
            slotine_li: SlotineLiConfig {
                output_limits: pid.output_limits,
                velocity: VelocitySource::Command,
                hysteresis: COMMAND_BAND,
                ..pole.slotine_li()
            },
            feedforward: FeedforwardConfig {
                mass,
                sign: SignShape::DeadBand { width: COMMAND_BAND },
                ..FeedforwardConfig::new(friction.map, force_constant)
            },
            observer: DisturbanceObserverConfig::new(
                mass,
                force_constant,
                2.0 * core::f64::consts::PI * 80.0,
            ),
            lugre: LuGreObserverConfig::new(
                friction.map,
                friction.stiffness,
                friction.damping,
                100.0,
                force_constant,
            ),
            dither: DitherConfig::new(friction.map.coulomb / force_constant, 100.0),
            reversal_hysteresis: COMMAND_BAND,
            dwell_bleed_time_constant: DWELL_BLEED,
            in_position_band: f64::INFINITY,
            initial_friction: friction.map.coulomb / force_constant,
        }
    }

    /// One joint's controller for `method`, sampled every `period`.
    ///
    /// # Errors
    /// An invalid parameter of the design; [`Error::CoupledOnly`] for
    /// [`Method::ManipulatorSlotineLi`], which is no one joint's controller (see
    /// [`manipulator`](Self::manipulator)).
    pub fn build(&self, method: Method, period: Period<f64>) -> Result<AnyLaw<f64>, Error> {
        let pid = || Pid::new(self.pid, period);
        let compensated =
            |compensator| Ok(Compensated::new(pid()?, compensator, self.pid.output_limits).into());
        match method {
            Method::Pid => Ok(pid()?.into()),
            Method::ReversedIntegral => Ok(self.reversed(period)?.into()),
            Method::ReversedDwell => Ok(self.reversed_dwell(period)?.into()),
            Method::SlotineLi => Ok(SlotineLi::new(self.slotine_li, period)?.into()),
            Method::FrictionFeedforward => {
                compensated(FrictionFeedforward::new(self.feedforward)?.into())
            }
            Method::DisturbanceObserver => {
                compensated(DisturbanceObserver::new(self.observer, period)?.into())
            }
            Method::LuGreObserver => compensated(LuGreObserver::new(self.lugre, period)?.into()),
            Method::Dither => compensated(Dither::new(self.dither, period)?.into()),
            Method::ManipulatorSlotineLi => Err(Error::CoupledOnly(method)),
        }
    }

    /// [`Method::ReversedIntegral`]'s controller as its own type (for a loop that calls it
    /// directly rather than through [`AnyLaw`]), sampled every `period`.
    ///
    /// # Errors
    /// An invalid PID configuration or hysteresis.
    pub fn reversed(&self, period: Period<f64>) -> Result<ReversedPid<f64>, Error> {
        let velocity = VelocitySource::Command;
        Ok(ReversedPid::reversed(self.pid, velocity, self.reversal_hysteresis, period)?)
    }

    /// [`Method::ReversedDwell`]'s controller as its own type.
    ///
    /// # Errors
    /// An invalid PID configuration, band, bleed time constant or in-position band.
    pub fn reversed_dwell(&self, period: Period<f64>) -> Result<DwellReversedPid<f64>, Error> {
        Ok(DwellReversedPid::new(self.dwell_config(), period)?)
    }

    /// The configuration of [`reversed_dwell`](Self::reversed_dwell)'s law: the PID, the
    /// reversal hysteresis as the standstill band, the dwell's bleed, the in-position band and
    /// the initial friction.
    #[must_use]
    pub fn dwell_config(&self) -> DwellConfig<f64> {
        DwellConfig {
            in_position_band: self.in_position_band,
            initial_friction: self.initial_friction,
            ..DwellConfig::new(self.pid, self.reversal_hysteresis, self.dwell_bleed_time_constant)
        }
    }

    /// [`Method::ManipulatorSlotineLi`] for `body` with every joint's force constant
    /// `force_constant` (N/A): the one-axis [`slotine_li`](Self::slotine_li) law carried over
    /// to the six joints of the rigid body, sampled every `period`.
    ///
    /// As the one-axis law knows its axis's mass and adapts only its friction estimate, this
    /// one knows the body (its [`PrpsRegressor::parameters`] are the initial estimates, with
    /// `Γ = 0`: `M(q)`, `C(q, q')` and gravity from the model) and adapts only the six Coulomb
    /// levels, at the one-axis gain in force units (`Γ K_t`, from `slotine_li.initial_estimate
    /// K_t` within `slotine_li.projection K_t`); the viscous coefficients stay zero, as the
    /// one-axis law has none. `K_D` is the one-axis gain times `K_t` on every joint, `Λ` the
    /// same; leakage and dead zone are the one-axis law's (the dead zone on the norm of `s`).
    /// The Coulomb columns take the one-axis law's velocity; its direction latch becomes a
    /// memoryless dead band of the latch's hysteresis (`sign`, if set, as given): the
    /// regressor has no memory.
    ///
    /// # Errors
    /// An invalid parameter of the design.
    pub fn manipulator(
        &self,
        body: &PrpsBody,
        force_constant: f64,
        period: Period<f64>,
    ) -> Result<MultiAxisSlotineLi<f64, PrpsRegressor, 6, PRPS_PARAMETERS>, Error> {
        let sl = self.slotine_li.validate()?;
        let sign = sl.sign.unwrap_or(SignShape::DeadBand { width: sl.hysteresis });
        let regressor = PrpsRegressor::new(body.clone()).with_sign(sl.velocity, sign)?;
        let coulomb = sl.initial_estimate * force_constant;
        let mut config = MultiAxisConfig {
            kd: SVector::repeat(sl.kd * force_constant),
            lambda: SVector::repeat(sl.lambda),
            gamma: SVector::zeros(),
            initial_estimate: PrpsRegressor::parameters(body, [coulomb; 6], [0.0; 6]),
            leakage: sl.leakage,
            dead_zone: sl.dead_zone,
            ..MultiAxisConfig::uniform(0.0, 1.0, 0.0)
        };
        for j in COULOMB_PARAMETERS {
            config.gamma[j] = sl.gamma * force_constant;
            config.lower[j] = sl.projection.min() * force_constant;
            config.upper[j] = sl.projection.max() * force_constant;
        }
        Ok(MultiAxisSlotineLi::new(config, regressor, period)?)
    }
}

/// The Coulomb levels' places in [`PrpsRegressor`]'s parameters.
const COULOMB_PARAMETERS: core::ops::Range<usize> = 13..19;

/// The comparison's command-velocity band, m/s: within `±COMMAND_BAND` a command velocity counts
/// as no motion for every law that takes its sign.
///
/// The multi-rate loop interpolates each joint's coarse samples with cubic Hermite segments.
/// Where the path rests, the interpolated velocity is not always exactly zero: a coarse sample
/// taken a rounding error before a move ends carries a velocity of order 1e-33 m/s, and a stop
/// between coarse samples overshoots to an opposite velocity of order 1e-7 m/s. Without a band
/// every law that takes the sign of the command velocity reads that residue as a reversal, and on
/// the point-to-point path flips its friction estimate for a whole dwell. At 1 µm/s the band lies
/// far below the paths' speeds (mm/s).
pub const COMMAND_BAND: f64 = 1e-6;

/// The time constant with which [`Method::ReversedDwell`]'s integral bleeds at a dwell, s.
pub const DWELL_BLEED: f64 = 0.02;

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use stiction_plants::FrictionKind;

    #[test]
    fn nominal_friction_follows_the_plant_presets() {
        let coulomb = NominalFriction::of(FrictionKind::Coulomb, 0.4).unwrap();
        assert_eq!((coulomb.map.coulomb, coulomb.map.stiction), (0.4, 0.4));
        let stribeck = NominalFriction::of(FrictionKind::Karnopp, 0.4).unwrap();
        assert_relative_eq!(stribeck.map.stiction, 0.6, max_relative = 1e-15); // 1.5 * 0.4, rounded
        assert_relative_eq!(stribeck.map.viscous, 0.16, max_relative = 1e-15);
        let lugre = NominalFriction::of(FrictionKind::LuGre, 0.4).unwrap();
        assert_relative_eq!(lugre.stiffness, 4e4, max_relative = 1e-12);
        assert_eq!(lugre.map, stribeck.map);
    }

    #[test]
    fn every_method_builds_and_reports_its_own_kind() {
        let pole = crate::tuning::paper_design();
        let lugre = FrictionKind::LuGre.build(0.4).unwrap();
        let design = MethodDesign::paper(&pole, 3.0, &lugre);
        let h = Period::new(1e-3).unwrap();
        for method in Method::ALL {
            let built = design.build(method, h).unwrap();
            let kind = match built {
                AnyLaw::Compensated(law) => law.compensator().name(),
                law => law.name(),
            };
            let expected = match method {
                Method::Pid => "pid",
                Method::ReversedIntegral => "reversed-pid",
                Method::ReversedDwell => "dwell-reversed-pid",
                Method::SlotineLi => "slotine-li",
                Method::FrictionFeedforward => "friction-feedforward",
                Method::DisturbanceObserver => "disturbance-observer",
                Method::LuGreObserver => "lugre-observer",
                Method::Dither => "dither",
                Method::ManipulatorSlotineLi => unreachable!("not one of Method::ALL"),
            };
            assert_eq!(kind, expected, "{method:?}");
        }
        let bad = MethodDesign { dither: DitherConfig::new(0.5, 0.0), ..design };
        assert!(
            matches!(bad.build(Method::Dither, h), Err(Error::Config(e)) if e.parameter == "frequency")
        );
    }
}
