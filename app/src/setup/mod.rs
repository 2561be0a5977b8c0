//! The configuration file of the examples: one axis (actuator, friction, drive train, sensor,
//! velocity estimate), its controller design and the experiments' paths, in TOML.
//!
//! Every section is optional and defaults to the paper's reproduction ([`Setup::paper`]); the
//! leaf crates' configurations read themselves through their own validation (feature `serde`),
//! so a bad value is rejected with the same message as in code, under the key's path:
//!
//! ```
//! use stiction_app::Setup;
//!
//! let setup = Setup::from_toml("[actuator]\nmass_kg = 0.1\nforce_constant_n_per_a = 2.0\n\
//!     damping_n_s_per_m = 0.0\ncurrent_limit_a = 5.0\nload_n = 0.0\nperiod_s = 0.001\n\
//!     substeps = 10\n")?;
//! assert_eq!(setup.actuator.mass, 0.1);
//!
//! let error = Setup::from_toml("[actuator]\nmass_g = 100.0\n").unwrap_err();
//! assert!(error.to_string().starts_with("actuator.mass_g: unknown field `mass_g`"), "{error}");
//! let error = Setup::from_toml("[controller]\nbandwidth_hz = -1.0\n").unwrap_err();
//! assert!(error.to_string().starts_with("controller.bandwidth_hz: "), "{error}");
//! # Ok::<(), stiction_app::SetupError>(())
//! ```
//!
//! The drive train is the section `[drive]` with the optional tables `[drive.coil]`,
//! `[drive.transmission]` and `[drive.cogging]` (the plants crate's [`DriveConfig`] file form);
//! left out, the drive is ideal, the paper's. The `real drive` of the comparison is
//! `--print-config --drive real`'s file:
//!
//! ```
//! use stiction_app::Setup;
//! use stiction_plants::DriveConfig;
//!
//! let real = Setup { drive: DriveConfig::real(), ..Setup::paper() };
//! assert_eq!(Setup::from_toml(&real.to_commented_toml())?, real);
//! let cogging = Setup::from_toml("[drive.cogging]\namplitude_n = 0.12\npitch_m = 0.002\n")?;
//! assert!(cogging.drive.coil.is_none() && cogging.drive.cogging.is_some());
//! // A value checked against the actuator is named by its key: 20 kHz is 20 samples a period.
//! let text = "[drive.coil]\nresistance_ohm = 3.5\ninductance_h = 0.001\n\
//!     back_emf_v_s_per_m = 0.8\nsupply_v = 24.0\nbandwidth_hz = 1500.0\nloop_rate_hz = 100.0\n";
//! let error = Setup::from_toml(text).unwrap_err();
//! assert!(error.to_string().starts_with("drive.coil.loop_rate_hz: "), "{error}");
//! # Ok::<(), stiction_app::SetupError>(())
//! ```
//!
//! [`Setup::to_commented_toml`] writes a complete, commented file of the current settings, a
//! starting point for one's own.

mod commented;
mod error;

pub use error::SetupError;

use serde::{Deserialize, Serialize};
use stiction_controllers::Gains;
use stiction_core::validate;
use stiction_plants::{
    ActuatorConfig, Drive, DriveConfig, Friction, PositionSensorConfig, VelocityEstimatorConfig,
    VelocityFilter,
};
use stiction_trajectories::{Sequence, Shape, Sine};

use stiction_paper::{self as paper, CircleScenario, tuning};
use stiction_simulation::Error;
use stiction_simulation::design::PolePlacement;
use stiction_simulation::{
    Axis, AxisRecord, SensingConfig, check_drive, check_sensor, simulate_axis,
};

/// Everything the examples read from a configuration file.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Setup {
    /// The actuator: mass, force constant, damping, current limit, load, period, sub-steps.
    pub actuator: ActuatorConfig<f64>,
    /// The friction model, tagged by `model`.
    pub friction: Friction<f64>,
    /// The drive train: ideal ([`DriveConfig::paper`], left out of a file) or with a current
    /// loop, a compliant transmission or cogging.
    #[serde(skip_serializing_if = "DriveConfig::is_ideal")]
    pub drive: DriveConfig<f64>,
    /// The position sensor (each joint of the manipulator seeds its noise with `seed + i`).
    pub sensor: PositionSensorConfig<f64>,
    /// The velocity estimate from the sensor's readings.
    pub velocity_estimate: VelocityEstimate,
    /// The controller design.
    pub controller: ControllerDesign,
    /// The circle of the 3-PRPS experiments (`circle`, `compare`).
    pub circle: CirclePath,
    /// The path of the single-axis example (`axis`).
    pub path: AxisPath,
}

/// The velocity estimate: the backward difference through a first-order low-pass filter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VelocityEstimate {
    /// The filter's time constant, s, `> 0`.
    #[serde(rename = "time_constant_s")]
    pub time_constant: f64,
}

/// How the controllers are designed: the pole placement of every method, and optionally the
/// PID's own gains.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ControllerDesign {
    /// The closed-loop bandwidth of the pole placement, Hz, `> 0`.
    #[serde(rename = "bandwidth_hz")]
    pub bandwidth: f64,
    /// Gains for the PID and the reversed integral instead of the pole placement's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gains: Option<Gains<f64>>,
}

/// The circle the plate draws.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CirclePath {
    /// The period of one revolution, s, `> 0`.
    #[serde(rename = "period_s")]
    pub period: f64,
    /// Revolutions run before measuring, after the ramp-in, `>= 0`.
    pub warmup_revolutions: f64,
    /// Revolutions measured, `> 0`.
    pub measured_revolutions: f64,
}

/// The shapes of the single-axis path (with the `cli` feature also the values of the examples'
/// `--path`, spelt as in the file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum PathShape {
    /// A sine of the amplitude and period, ramped in from rest.
    Sine,
    /// Minimum-jerk moves to `+amplitude`, to `-amplitude` and back to 0, each of the period
    /// and followed by a dwell as long.
    Moves,
}

/// The single-axis path and how long it runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AxisPath {
    /// The shape.
    pub shape: PathShape,
    /// Its amplitude, m, finite.
    #[serde(rename = "amplitude_m")]
    pub amplitude: f64,
    /// The sine's period or each move's duration, s, `> 0`.
    #[serde(rename = "period_s")]
    pub period: f64,
    /// The simulated time, s, `> 0`; errors are measured over its second half.
    #[serde(rename = "duration_s")]
    pub duration: f64,
}

impl Default for Setup {
    fn default() -> Self {
        Self::paper()
    }
}

impl Default for VelocityEstimate {
    fn default() -> Self {
        Setup::paper().velocity_estimate
    }
}

impl Default for ControllerDesign {
    fn default() -> Self {
        Setup::paper().controller
    }
}

impl Default for CirclePath {
    fn default() -> Self {
        Setup::paper().circle
    }
}

impl Default for AxisPath {
    fn default() -> Self {
        Setup::paper().path
    }
}

/// A value as a message quotes it: a float in its shortest form with an exponent when large or
/// small (`1e300`, `5e-324`; TOML's own form spells out every digit), anything else as TOML
/// writes it.
fn written(value: &toml::Value) -> String {
    match value {
        toml::Value::Float(x) => format!("{x:?}"),
        other => other.to_string(),
    }
}

impl Setup {
    /// The paper's reproduction: the circle experiment's settings ([`CircleScenario::paper`])
    /// and a 1 Hz sine of 1.5 mm for 4 s on the single axis.
    #[must_use]
    pub fn paper() -> Self {
        let circle = CircleScenario::paper();
        Self {
            actuator: circle.axis.actuator,
            friction: circle.axis.friction,
            drive: circle.axis.drive,
            sensor: circle.sensor,
            velocity_estimate: VelocityEstimate { time_constant: circle.velocity_filter },
            controller: ControllerDesign {
                bandwidth: tuning::PAPER_BANDWIDTH / (2.0 * core::f64::consts::PI),
                gains: None,
            },
            circle: CirclePath {
                period: circle.circle_period,
                warmup_revolutions: circle.warmup_revolutions,
                measured_revolutions: circle.measured_revolutions,
            },
            path: AxisPath {
                shape: PathShape::Sine,
                amplitude: paper::CIRCLE_RADIUS,
                period: 1.0,
                duration: 4.0,
            },
        }
    }

    /// Reads a setup from TOML text; sections and keys left out keep the paper's values.
    ///
    /// # Errors
    /// A [`SetupError`] naming the key's path: a syntax error, an unknown key (a wrong unit in
    /// a name is an unknown key), a missing key in a section given, or an invalid value.
    pub fn from_toml(text: &str) -> Result<Self, SetupError> {
        let deserializer =
            toml::de::Deserializer::parse(text).map_err(|e| SetupError::syntax(text, &e))?;
        let setup: Self =
            serde_path_to_error::deserialize(deserializer).map_err(|e| SetupError::at(text, e))?;
        setup.validate()
    }

    /// Reads a setup from a TOML file.
    ///
    /// # Errors
    /// The file cannot be read, or as [`from_toml`](Self::from_toml).
    pub fn load(path: &std::path::Path) -> Result<Self, SetupError> {
        let text = std::fs::read_to_string(path).map_err(|e| SetupError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_toml(&text)
    }

    /// The setup as TOML, every key present and commented with its meaning and unit.
    #[must_use]
    pub fn to_commented_toml(&self) -> String {
        commented::commented(self)
    }

    /// The keys whose values differ between this setup and `other`, as `section.key = value`
    /// (the value as the file writes it) or `section.key left out` (a key `other` has that
    /// this one leaves out, such as an infinite current limit), sections and keys in
    /// alphabetical order: what a file
    /// changed from the defaults, for a message that has to say which settings could explain a
    /// run gone wrong.
    #[must_use]
    pub fn changed_keys(&self, other: &Self) -> Vec<String> {
        let (Ok(toml::Value::Table(mine)), Ok(toml::Value::Table(theirs))) =
            (toml::Value::try_from(self), toml::Value::try_from(other))
        else {
            return Vec::new(); // every field serializes: unreachable
        };
        let mut changed = Vec::new();
        for (section, values) in &mine {
            let (Some(values), other) = (values.as_table(), theirs.get(section)) else { continue };
            for (key, value) in values {
                let before = other.and_then(|t| t.get(key));
                // NaN is no file's value (validation refuses it), so `!=` is a difference.
                if before != Some(value) {
                    changed.push(format!("{section}.{key} = {}", written(value)));
                }
            }
            // A key left out of the file (an infinite current limit, no gains) that `other` has.
            let others = other.and_then(toml::Value::as_table).into_iter().flatten();
            for (key, _) in others.filter(|(key, _)| !values.contains_key(*key)) {
                changed.push(format!("{section}.{key} left out"));
            }
        }
        changed
    }

    /// Checks the facade's own sections (the leaf crates' are checked as they are read).
    fn validate(self) -> Result<Self, SetupError> {
        let check = |key: &'static str, result: Result<f64, stiction_core::ConfigError>| {
            result.map_err(|error| SetupError::Invalid { key: key.to_owned(), error })
        };
        check(
            "velocity_estimate.time_constant_s",
            validate::positive("time_constant", self.velocity_estimate.time_constant),
        )?;
        check(
            "controller.bandwidth_hz",
            validate::positive("bandwidth", self.controller.bandwidth),
        )?;
        if let Some(gains) = self.controller.gains {
            gains.validate().map_err(|error| SetupError::Invalid {
                key: "controller.gains".to_owned(),
                error,
            })?;
        }
        check("circle.period_s", validate::positive("period", self.circle.period))?;
        check(
            "circle.warmup_revolutions",
            validate::non_negative("warmup_revolutions", self.circle.warmup_revolutions),
        )?;
        check(
            "circle.measured_revolutions",
            validate::positive("measured_revolutions", self.circle.measured_revolutions),
        )?;
        check("path.amplitude_m", validate::finite("amplitude", self.path.amplitude))?;
        check("path.period_s", validate::positive("period", self.path.period))?;
        check("path.duration_s", validate::positive("duration", self.path.duration))?;
        // The pole placement of every method, from the actuator and the bandwidth: a design
        // whose gains overflow is the file's error, under the key that made it so.
        if let Err(error) = PolePlacement::of(&self.actuator, self.bandwidth()) {
            let key = match error.parameter {
                "mass" => "actuator.mass_kg",
                "force_constant" => "actuator.force_constant_n_per_a",
                _ => "controller.bandwidth_hz",
            };
            return Err(SetupError::Invalid { key: key.to_owned(), error });
        }
        self.validate_drive()?;
        Ok(self)
    }

    /// Checks the drive train against the actuator it drives (its loop rate against the
    /// period, its load against the mass, the sub-steps its resonance needs), naming the key
    /// that made it fail; each element's own values are checked as the file is read. An
    /// actuator or friction error is left for the run, which names it as for the ideal drive.
    fn validate_drive(&self) -> Result<(), SetupError> {
        const KEYS: [(&str, &str); 5] = [
            ("loop_rate", "drive.coil.loop_rate_hz"),
            ("bandwidth", "drive.coil.bandwidth_hz"),
            ("inductance", "drive.coil.inductance_h"),
            ("load_mass", "drive.transmission.load_mass_kg"),
            ("resonance", "drive.transmission.resonance_hz"),
        ];
        if self.drive.is_ideal() {
            return Ok(());
        }
        let Err(error) = Drive::new(self.axis().actuator_config(), self.drive, self.friction)
        else {
            return Ok(());
        };
        match KEYS.iter().find(|(parameter, _)| *parameter == error.parameter) {
            Some((_, key)) => Err(SetupError::Invalid { key: (*key).to_owned(), error }),
            None => Ok(()),
        }
    }

    /// The axis: this actuator, friction and drive train.
    #[must_use]
    pub fn axis(&self) -> Axis {
        Axis { actuator: self.actuator, friction: self.friction, drive: self.drive }
    }

    /// The pole placement's bandwidth, rad/s.
    #[must_use]
    pub fn bandwidth(&self) -> f64 {
        2.0 * core::f64::consts::PI * self.controller.bandwidth
    }

    /// One axis's sensing: this sensor and the velocity estimate at the actuator's period.
    #[must_use]
    pub fn sensing(&self) -> SensingConfig {
        SensingConfig {
            position: self.sensor,
            velocity: VelocityEstimatorConfig {
                filter: VelocityFilter::FirstOrder {
                    time_constant: self.velocity_estimate.time_constant,
                },
            },
        }
    }

    /// The circle experiment of this setup (every joint with this axis and sensor; the
    /// decoupled dynamics).
    #[must_use]
    pub fn circle_scenario(&self) -> CircleScenario {
        CircleScenario {
            axis: self.axis(),
            circle_period: self.circle.period,
            warmup_revolutions: self.circle.warmup_revolutions,
            measured_revolutions: self.circle.measured_revolutions,
            sensor: self.sensor,
            bandwidth: self.bandwidth(),
            gains: self.controller.gains,
            velocity_filter: self.velocity_estimate.time_constant,
            ..CircleScenario::paper()
        }
    }

    /// The single axis under `controller` along [`path`](Self::path), recorded.
    ///
    /// # Errors
    /// An invalid axis, sensor or path, a duration longer than a record holds, an amplitude
    /// beyond what the actuator drives ([`check_drive`]) or a sensor that cannot see it
    /// ([`check_sensor`]).
    pub fn run_axis<C: stiction_controllers::Controller<f64>>(
        &self,
        controller: C,
    ) -> Result<AxisRecord, Error> {
        let (axis, sensing) = (self.axis(), self.sensing());
        let AxisPath { shape, amplitude: a, period: t, duration } = self.path;
        check_sensor(&self.sensor, a)?;
        match shape {
            PathShape::Sine => {
                let sine = Sine::builder(a, t).build()?;
                check_drive(&self.actuator, &sine, duration, a)?;
                Ok(simulate_axis(&axis, &sensing, controller, &sine, duration)?)
            }
            PathShape::Moves => {
                let shape = Shape::MinimumJerk { duration: t };
                let moves = Sequence::<f64, 6>::new(0.0)?
                    .move_to(a, shape)?
                    .dwell(t)?
                    .move_to(-a, shape)?
                    .dwell(t)?
                    .move_to(0.0, shape)?
                    .dwell(t)?;
                check_drive(&self.actuator, &moves, duration, a)?;
                Ok(simulate_axis(&axis, &sensing, controller, &moves, duration)?)
            }
        }
    }
}
