//! The page's options, the setup they make, and the page's field for every error.

use serde::{Deserialize, Serialize};
use stiction::app::ConfigCause;
use stiction::controllers::{ConfigError, Gains};
use stiction::plants::FrictionKind;
use stiction::setup::{PathShape, SetupError};
use stiction::{Method, Setup};
use stiction_core::validate;

/// What the page asks for: the axis (a dropped `axis.toml`, or the paper's), the options the user
/// set over it, the path and the methods.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Request {
    /// The text of a dropped `axis.toml`; `None` for the paper's setup ([`Setup::paper`]).
    #[serde(default)]
    pub toml: Option<String>,
    /// The options over the file's (or the paper's) settings.
    #[serde(default)]
    pub options: Options,
    /// The path: the 3-PRPS circle, or one axis along the file's sine or moves.
    pub path: Path,
    /// The methods to run, by their keys (`pid`, `reversed-integral`, ...: [`Method::key`]).
    pub methods: Vec<String>,
}

/// The paths the page offers.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Path {
    /// The paper's circle on the 3-PRPS, every joint the axis (the `circle` example).
    #[default]
    Circle,
    /// The axis alone along a sine (the `axis` example's `--path sine`).
    Sine,
    /// The axis alone along moves out and back with dwells (`--path moves`).
    Moves,
}

/// The page's fields, each named as the option of the examples it stands for, with its unit: a
/// field left out (`None`) keeps the file's (or the paper's) value, as an option not given on an
/// example's command line does.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Options {
    /// The friction model's key (`--friction`); with [`coulomb_n`](Self::coulomb_n) it replaces
    /// the axis's friction by the model's preset at that level.
    pub friction: Option<String>,
    /// The Coulomb level `F_c`, N (`--coulomb`).
    pub coulomb_n: Option<f64>,
    /// The pole placement's bandwidth, Hz (`--bandwidth-hz`).
    pub bandwidth_hz: Option<f64>,
    /// Whether the PID and the reversed integral take the explicit gains below instead of the
    /// pole placement's.
    pub explicit_gains: Option<bool>,
    /// `K_P`, A/m.
    pub kp_a_per_m: Option<f64>,
    /// `K_I`, A/(m s).
    pub ki_a_per_m_s: Option<f64>,
    /// `K_D`, A s/m.
    pub kd_a_s_per_m: Option<f64>,
    /// The position sensor's resolution, m (`--resolution`; 0 for none).
    pub resolution_m: Option<f64>,
    /// The standard deviation of the sensor's noise, m (`--noise`).
    pub noise_m: Option<f64>,
    /// The seed of the sensor's noise (`--seed`).
    pub seed: Option<u64>,
    /// The circle's period of one revolution, s (`circle --period`).
    pub circle_period_s: Option<f64>,
    /// The single axis's amplitude, m (`axis --amplitude`).
    pub amplitude_m: Option<f64>,
    /// The sine's period or each move's duration, s (`axis --path-period`).
    pub path_period_s: Option<f64>,
    /// The single axis's simulated time, s (`axis --duration`).
    pub duration_s: Option<f64>,
}

/// The page's fields an error can name: [`Options`]' fields, the dropped file, the path, the
/// methods, and the request as a whole.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)] // Each is the field of `Options` of the same name, or said above.
pub enum Field {
    File,
    Path,
    Methods,
    Request,
    Friction,
    CoulombN,
    BandwidthHz,
    KpAPerM,
    KiAPerMS,
    KdASPerM,
    ResolutionM,
    NoiseM,
    CirclePeriodS,
    AmplitudeM,
    PathPeriodS,
    DurationS,
}

/// An error, under the page's field it names.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PageError {
    /// The field at fault.
    pub field: Field,
    /// The message: the library's, naming its parameter, or the file's key and line.
    pub message: String,
}

impl PageError {
    /// `message` under `field`.
    pub fn new(field: Field, message: impl Into<String>) -> Self {
        Self { field, message: message.into() }
    }

    /// A library error under the field its parameter comes from on `path` (see [`field_of`]).
    pub(crate) fn of(error: &impl ConfigCause, path: Path, options: &Options) -> Self {
        let field = error.config().map_or(Field::Path, |e| field_of(e, path, options));
        Self::new(field, error.to_string())
    }
}

/// The field a library parameter comes from: the friction level makes the presets' other
/// friction parameters and the plant's sub-steps, the bandwidth the gains (unless they are
/// explicit), the path's period its ramp; a parameter no field sets (the actuator's `mass`, say)
/// came from the file.
fn field_of(error: &ConfigError, path: Path, options: &Options) -> Field {
    let period = if path == Path::Circle { Field::CirclePeriodS } else { Field::PathPeriodS };
    let explicit = options.explicit_gains == Some(true);
    match error.parameter {
        "friction" => Field::Friction,
        "coulomb" | "stiction" | "viscous" | "stiffness" | "damping" | "band" | "substeps" => {
            Field::CoulombN
        }
        "kp" if explicit => Field::KpAPerM,
        "ki" if explicit => Field::KiAPerMS,
        "kd" if explicit => Field::KdASPerM,
        "bandwidth" | "kp" | "ki" | "kd" => Field::BandwidthHz,
        "resolution" => Field::ResolutionM,
        "noise_std" => Field::NoiseM,
        "period" | "ramp_time" => period,
        // The circle's run lasts revolutions of its period.
        "duration" if path == Path::Circle => Field::CirclePeriodS,
        "amplitude" => Field::AmplitudeM,
        "duration" => Field::DurationS,
        _ => Field::File,
    }
}

/// The setup of a dropped file, or the paper's without one.
///
/// # Errors
/// The file's error ([`SetupError`], naming its key and line), under [`Field::File`].
pub(crate) fn read_file(toml: Option<&str>) -> Result<Setup, PageError> {
    match toml {
        None => Ok(Setup::paper()),
        Some(text) => Setup::from_toml(text)
            .map_err(|e: SetupError| PageError::new(Field::File, e.to_string())),
    }
}

/// `value` checked by `rule`, the error under `field`.
fn checked(
    field: Field,
    parameter: &'static str,
    value: f64,
    rule: fn(&'static str, f64) -> Result<f64, ConfigError>,
) -> Result<f64, PageError> {
    rule(parameter, value).map_err(|e| PageError::new(field, e.to_string()))
}

impl Options {
    /// Every field of `setup`, for the page to show: the friction's model and level, the
    /// design's bandwidth and gains (the pole placement's when the file gives none), the sensor,
    /// the circle's period and the single axis's path.
    #[must_use]
    pub fn of(setup: &Setup) -> Self {
        let gains = setup
            .controller
            .gains
            .or_else(|| setup.circle_scenario().pid_config().ok().map(|pid| pid.gains));
        Self {
            friction: Some(setup.friction.kind().key().to_owned()),
            coulomb_n: Some(setup.friction.coulomb()),
            bandwidth_hz: Some(setup.controller.bandwidth),
            explicit_gains: Some(setup.controller.gains.is_some()),
            kp_a_per_m: gains.map(|g| g.kp),
            ki_a_per_m_s: gains.map(|g| g.ki),
            kd_a_s_per_m: gains.map(|g| g.kd),
            resolution_m: Some(setup.sensor.resolution),
            noise_m: Some(setup.sensor.noise_std),
            seed: Some(setup.sensor.seed),
            circle_period_s: Some(setup.circle.period),
            amplitude_m: Some(setup.path.amplitude),
            path_period_s: Some(setup.path.period),
            duration_s: Some(setup.path.duration),
        }
    }

    /// `setup` with these options applied, as the examples apply their options over a file: the
    /// friction's preset of the model at the level when either is given, each value checked as
    /// the examples check it (the leaf crates check theirs when they are built).
    ///
    /// # Errors
    /// An unknown friction model, a level the preset refuses, a bandwidth, period or duration
    /// that is not positive, an amplitude that is not finite, gains that are negative.
    pub fn apply(&self, mut setup: Setup) -> Result<Setup, PageError> {
        if self.friction.is_some() || self.coulomb_n.is_some() {
            let kind = match &self.friction {
                Some(key) => key
                    .parse::<FrictionKind>()
                    .map_err(|e| PageError::new(Field::Friction, e.to_string()))?,
                None => setup.friction.kind(),
            };
            let coulomb = self.coulomb_n.unwrap_or_else(|| setup.friction.coulomb());
            setup.friction =
                kind.build(coulomb).map_err(|e| PageError::new(Field::CoulombN, e.to_string()))?;
        }
        if let Some(hz) = self.bandwidth_hz {
            setup.controller.bandwidth =
                checked(Field::BandwidthHz, "bandwidth", hz, validate::positive)?;
        }
        match self.explicit_gains {
            Some(true) => setup.controller.gains = Some(self.gains(&setup)?),
            Some(false) => setup.controller.gains = None,
            None => {}
        }
        self.apply_sensor(&mut setup);
        if let Some(period) = self.circle_period_s {
            setup.circle.period =
                checked(Field::CirclePeriodS, "period", period, validate::positive)?;
        }
        if let Some(amplitude) = self.amplitude_m {
            setup.path.amplitude =
                checked(Field::AmplitudeM, "amplitude", amplitude, validate::finite)?;
        }
        if let Some(period) = self.path_period_s {
            setup.path.period = checked(Field::PathPeriodS, "period", period, validate::positive)?;
        }
        if let Some(duration) = self.duration_s {
            setup.path.duration =
                checked(Field::DurationS, "duration", duration, validate::positive)?;
        }
        Ok(setup)
    }

    /// The explicit gains, each left out keeping the setup's (or the pole placement's), checked.
    fn gains(&self, setup: &Setup) -> Result<Gains<f64>, PageError> {
        let base = match setup.controller.gains {
            Some(gains) => gains,
            None => {
                setup
                    .circle_scenario()
                    .pid_config()
                    .map_err(|e| PageError::new(Field::BandwidthHz, e.to_string()))?
                    .gains
            }
        };
        let gains = Gains {
            kp: self.kp_a_per_m.unwrap_or(base.kp),
            ki: self.ki_a_per_m_s.unwrap_or(base.ki),
            kd: self.kd_a_s_per_m.unwrap_or(base.kd),
        };
        gains
            .validate()
            .map_err(|e| PageError::new(field_of(&e, Path::Circle, self), e.to_string()))
    }

    /// The sensor's fields over the setup's (validated where the sensor is built).
    fn apply_sensor(&self, setup: &mut Setup) {
        if let Some(resolution) = self.resolution_m {
            setup.sensor.resolution = resolution;
        }
        if let Some(noise) = self.noise_m {
            setup.sensor.noise_std = noise;
        }
        if let Some(seed) = self.seed {
            setup.sensor.seed = seed;
        }
    }
}

impl Request {
    /// The setup this request runs: the file's (or the paper's) with the options, and the path's
    /// shape for a single-axis path.
    ///
    /// # Errors
    /// The dropped file's error (under [`Field::File`]), and as [`Options::apply`].
    pub fn setup(&self) -> Result<Setup, PageError> {
        let mut setup = self.options.apply(read_file(self.toml.as_deref())?)?;
        match self.path {
            Path::Circle => {}
            Path::Sine => setup.path.shape = PathShape::Sine,
            Path::Moves => setup.path.shape = PathShape::Moves,
        }
        Ok(setup)
    }

    /// The methods, by their keys, duplicates dropped.
    ///
    /// # Errors
    /// None chosen, or a key that is no per-joint method ([`Method::ALL`]).
    pub fn methods(&self) -> Result<Vec<Method>, PageError> {
        if self.methods.is_empty() {
            return Err(PageError::new(Field::Methods, "choose at least one method"));
        }
        let mut methods = Vec::new();
        for key in &self.methods {
            let method = key
                .parse::<Method>()
                .map_err(|_| PageError::new(Field::Methods, format!("unknown method `{key}`")))?;
            if !methods.contains(&method) {
                methods.push(method);
            }
        }
        Ok(methods)
    }
}
