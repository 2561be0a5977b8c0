//! What the examples share: parsing, one-line errors that name the option at fault, a quiet exit
//! on a closed pipe, and the circle scenario's options with their validation.
//!
//! Every error is one line on stderr, `error: --option: what is wrong`, and a non-zero exit.
//! Options are checked before anything is simulated: the values the library rejects are mapped
//! back from its parameter names to the option or the file's key ([`Changes::explain`]), the
//! values it accepts but that make no experiment (a circle too fast for the 8 ms host, a run too
//! long to record) are checked here, and the output folder is probed for writing. A run that did
//! not follow its reference is an error too, naming the settings changed from the defaults
//! ([`Changes::followed`]).

use std::fmt;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::parser::ValueSource;
use stiction_controllers::{ConfigError, ErrorKind};
use stiction_paper::{self as paper, CircleRun, CircleScenario, Comparison, Method};
use stiction_plants::FrictionKind;

use crate::{ConfigCause, Setup};
use stiction_core::validate;

/// The body of an example.
pub type Run = fn() -> Result<(), Box<dyn std::error::Error>>;

/// Runs an example's body. An error is printed as one line (its message, not its debug form) and
/// fails the process; a closed stdout (`| head`) ends it quietly and successfully, since the
/// reader has what it asked for.
pub fn main_with(run: Run) -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if is_broken_pipe(e.as_ref()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn is_broken_pipe(e: &(dyn std::error::Error + 'static)) -> bool {
    e.downcast_ref::<io::Error>().is_some_and(|e| e.kind() == io::ErrorKind::BrokenPipe)
}

/// The options as parsed, and which of them the command line gave (for messages).
pub struct Parsed<T> {
    /// The options.
    pub args: T,
    /// `--name value` for every option given on the command line, in the command's order.
    pub given: Vec<String>,
}

impl<T> Parsed<T> {
    /// Whether the command line gave `option` (`--name`).
    pub fn gave(&self, option: &str) -> bool {
        gave(&self.given, option)
    }
}

/// Whether `given` (as in [`Parsed::given`]) holds `option` (`--name`).
pub fn gave(given: &[String], option: &str) -> bool {
    given.iter().any(|g| g == option || g.strip_prefix(option).is_some_and(|r| r.starts_with(' ')))
}

/// `--config FILE` and `--print-config`: the settings from a file, and the settings as one.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct ConfigArgs {
    /// Read the settings from this TOML file (write a complete one with --print-config);
    /// options given on the command line override it.
    #[arg(long, value_name = "FILE.toml")]
    pub config: Option<PathBuf>,
    /// Print the settings (defaults, the file, then the options) as a complete, commented TOML
    /// file and exit.
    #[arg(long)]
    pub print_config: bool,
}

impl ConfigArgs {
    /// The file's setup, or the paper's without a file.
    ///
    /// # Errors
    /// The file cannot be read or is not a valid setup, naming `--config` and the key.
    pub fn setup(&self) -> Result<Setup, OptionError> {
        match &self.config {
            None => Ok(Setup::paper()),
            Some(path) => Setup::load(path).map_err(|e| {
                let message = match e {
                    crate::SetupError::Io { .. } => e.to_string(),
                    _ => format!("{}: {e}", path.display()),
                };
                OptionError::new("--config", message)
            }),
        }
    }

    /// Prints `setup` as a commented TOML file when `--print-config` was given; returns whether
    /// it did (the example then ends).
    ///
    /// # Errors
    /// Writing to stdout.
    pub fn print(&self, setup: &Setup) -> io::Result<bool> {
        if self.print_config {
            stdout().write_all(setup.to_commented_toml().as_bytes())?;
        }
        Ok(self.print_config)
    }

    /// Whether a command-line option should set its value: always without a file (the option's
    /// default is the paper's), only when given with one.
    pub fn applies(&self, given: &[String], option: &str) -> bool {
        self.config.is_none() || gave(given, option)
    }

    /// The axis options in `setup`, where they apply: `--friction` (the model `friction`) at
    /// `--coulomb` (N), and the sensor's options.
    ///
    /// # Errors
    /// A level the model refuses, naming the option.
    pub fn apply_axis(
        &self,
        given: &[String],
        (friction, coulomb): (FrictionKind, f64),
        sensor: &SensorArgs,
        setup: &mut Setup,
    ) -> Result<(), Box<dyn std::error::Error>> {
        if self.applies(given, "--friction") || self.applies(given, "--coulomb") {
            setup.friction = friction.build(coulomb).map_err(explain)?;
        }
        sensor.apply(self, given, setup);
        Ok(())
    }

    /// `--bandwidth-hz` (Hz) and `--velocity-filter` (s) in `setup`'s controller design, where
    /// they apply.
    ///
    /// # Errors
    /// A value that is not positive, naming its option.
    pub fn apply_design(
        &self,
        given: &[String],
        (bandwidth_hz, velocity_filter): (f64, f64),
        setup: &mut Setup,
    ) -> Result<(), OptionError> {
        if self.applies(given, "--bandwidth-hz") {
            setup.controller.bandwidth =
                checked("--bandwidth-hz", bandwidth_hz, validate::positive)?;
        }
        if self.applies(given, "--velocity-filter") {
            setup.velocity_estimate.time_constant =
                checked("--velocity-filter", velocity_filter, validate::positive)?;
        }
        Ok(())
    }
}

/// Parses the command line. `--help` and `--version` print and exit as usual; a usage error
/// (unknown option, a value that is not a number) becomes a one-line error.
///
/// # Errors
/// A usage error, as clap's first line.
pub fn parse<T: clap::Parser>() -> Result<Parsed<T>, Message> {
    let usage = |e: clap::Error| {
        if !e.use_stderr() {
            e.exit(); // --help, --version: stdout and success.
        }
        let text = e.to_string();
        let mut lines = text.lines().map(str::trim).take_while(|l| !l.is_empty());
        let mut first = lines.next().unwrap_or_default().to_owned();
        // "the following required arguments were not provided:" lists them on the next lines.
        if first.ends_with(':') {
            first = format!("{first} {}", lines.collect::<Vec<_>>().join(" "));
        }
        Message(first.trim_start_matches("error: ").to_owned())
    };
    let command = T::command();
    let matches = command.clone().try_get_matches().map_err(usage)?;
    let given = command
        .get_arguments()
        .filter(|arg| matches.value_source(arg.get_id().as_str()) == Some(ValueSource::CommandLine))
        .filter_map(|arg| {
            let name = format!("--{}", arg.get_long()?);
            let values =
                arg.get_action().takes_values().then(|| matches.get_raw(arg.get_id().as_str()));
            Some(match values.flatten() {
                Some(values) => {
                    let values: Vec<_> = values.map(|v| v.to_string_lossy()).collect();
                    format!("{name} {}", values.join(" "))
                }
                None => name,
            })
        })
        .collect();
    let args = T::from_arg_matches(&matches).map_err(usage)?;
    Ok(Parsed { args, given })
}

/// An error message that is already complete.
#[derive(Debug)]
pub struct Message(pub String);

impl fmt::Display for Message {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Message {}

/// A rejected option: `--period: must be at least 0.256 s ...`.
#[derive(Debug)]
pub struct OptionError {
    /// The option, as spelled on the command line.
    pub option: &'static str,
    /// What is wrong with its value.
    pub message: String,
}

impl OptionError {
    fn new(option: &'static str, message: impl Into<String>) -> Self {
        Self { option, message: message.into() }
    }
}

impl fmt::Display for OptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.option, self.message)
    }
}

impl std::error::Error for OptionError {}

/// Which option each library parameter the examples can get wrong comes from, and whether the
/// parameter is the option's value itself (`true`) or derived from it. The library names its
/// parameters as its configurations spell them (`ki`, `noise_std`); the user gave options.
const OPTION_OF_PARAMETER: [(&str, &str, bool); 17] = [
    ("coulomb", "--coulomb", true),
    // The model: the coupled plant takes only static maps (the joints stick together exactly).
    ("friction", "--friction", true),
    // The plant's sub-steps follow from the friction level (Karnopp's band on the mass), and so
    // do the presets' other friction parameters (stiction, viscous friction, LuGre's bristles).
    ("substeps", "--coulomb", false),
    ("stiction", "--coulomb", false),
    ("viscous", "--coulomb", false),
    ("stiffness", "--coulomb", false),
    ("damping", "--coulomb", false),
    ("band", "--coulomb", false),
    // The gains follow from the pole placement.
    ("kp", "--bandwidth-hz", false),
    ("ki", "--bandwidth-hz", false),
    ("kd", "--bandwidth-hz", false),
    // The pole placement's bandwidth is the option's in rad/s.
    ("bandwidth", "--bandwidth-hz", false),
    ("amplitude", "--amplitude", true),
    ("resolution", "--resolution", true),
    ("noise_std", "--noise", true),
    // The circle's period; the actuator's and the estimator's are fixed.
    ("period", "--period", true),
    ("ramp_time", "--period", false),
];

/// A library error under the name of the option it comes from, when there is one (for an
/// example without a configuration file; see [`Changes::explain`]).
pub fn explain(error: impl ConfigCause) -> Box<dyn std::error::Error> {
    Changes::default().explain(error)
}

/// What the user changed from the defaults: the options given on the command line that change
/// the experiment, and the keys of the `--config` file whose values differ from the paper's.
/// An error the library reports about a parameter names the option or key it came from; a run
/// that did not follow its reference names these, since the defaults follow (the tests check
/// it): with one change, it made it so.
#[derive(Debug, Clone, Default)]
pub struct Changes {
    /// The options, `--name value`, in the command's order.
    options: Vec<String>,
    /// The file's keys, `section.key = value`; empty without a file.
    keys: Vec<String>,
    /// Whether a file was given.
    file: bool,
    /// The example's own options for library parameters, before [`OPTION_OF_PARAMETER`]'s
    /// (which are the circle's: the axis example's path `period` is its `--path-period`).
    own: &'static [(&'static str, &'static str, bool)],
}

/// The coupled plant decides which joints stick together, exactly: it takes only the friction
/// models that are static maps (`Stiction::Exact`), which it names from the plants crate's list.
pub fn check_coupled_friction(scenario: &CircleScenario) -> Result<(), OptionError> {
    use stiction_plants::{FrictionKind, FrictionModel, Stiction};
    let exact = |f: &stiction_plants::Friction<f64>| matches!(f.stiction(), Stiction::Exact { .. });
    if scenario.dynamics != stiction_simulation::dynamics::Dynamics::Coupled
        || exact(&scenario.axis.friction)
    {
        return Ok(());
    }
    let maps: Vec<&str> = FrictionKind::ALL
        .iter()
        .filter(|kind| kind.build(1.0).is_ok_and(|f| exact(&f)))
        .map(|kind| kind.key())
        .collect();
    Err(OptionError::new(
        "--friction",
        format!(
            "{} friction does not run with --dynamics coupled: the coupled plant decides the \
             joints' sticking exactly, which takes a static map ({})",
            scenario.axis.friction.name(),
            maps.join(", ")
        ),
    ))
}

/// The drive trains `--drive` names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DrivePreset {
    /// The paper's: an ideal current source into a rigid mass.
    Paper,
    /// The comparison's `real drive` ([`DriveConfig::real`](stiction_plants::DriveConfig::real)).
    Real,
}

impl DrivePreset {
    /// The drive train of the preset.
    #[must_use]
    pub fn config(self) -> stiction_plants::DriveConfig<f64> {
        match self {
            Self::Paper => stiction_plants::DriveConfig::paper(),
            Self::Real => stiction_plants::DriveConfig::real(),
        }
    }
}

/// `--drive`: the axis's drive train from a preset, instead of the file's (`[drive]`).
#[derive(Debug, Clone, Copy, Default, clap::Args)]
pub struct DriveArgs {
    /// The drive train: paper (an ideal current source into a rigid mass) or real (a 1.5 kHz
    /// current loop at 24 V, a 400 Hz resonance with 2 % damping and the load on the sensor's
    /// side, 5 % cogging at a 2 mm pitch); default the file's `[drive]`, else paper.
    #[arg(long, value_enum)]
    pub drive: Option<DrivePreset>,
}

impl DriveArgs {
    /// `--drive` in `setup`, if given, checked against the setup's actuator and friction (so
    /// apply it after the options that change them).
    ///
    /// # Errors
    /// A drive the actuator cannot carry (a load heavier than its mass, a current loop slower
    /// than its period), naming `--drive`.
    pub fn apply(&self, setup: &mut Setup) -> Result<(), OptionError> {
        let Some(preset) = self.drive else { return Ok(()) };
        let axis = stiction_simulation::Axis { drive: preset.config(), ..setup.axis() };
        if let Err(e) =
            stiction_plants::Drive::new(axis.actuator_config(), axis.drive, axis.friction)
        {
            return Err(OptionError::new(
                "--drive",
                format!("makes `{}` invalid on this axis: {}", e.parameter, describe(&e)),
            ));
        }
        setup.drive = axis.drive;
        Ok(())
    }
}

/// The coupled plant's joints are ideal current sources on one rigid body: a drive train that
/// is not ideal runs on the six independent axes only, named by `--drive` when given, else by
/// the file's `[drive]`.
///
/// # Errors
/// A drive train that is not ideal with [`Dynamics::Coupled`](stiction_simulation::dynamics::Dynamics::Coupled).
pub fn check_coupled_drive(scenario: &CircleScenario, given: &[String]) -> Result<(), OptionError> {
    if scenario.dynamics != stiction_simulation::dynamics::Dynamics::Coupled
        || scenario.axis.drive.is_ideal()
    {
        return Ok(());
    }
    let (option, what) =
        if gave(given, "--drive") { ("--drive", "this drive") } else { ("--config", "[drive]") };
    Err(OptionError::new(
        option,
        format!(
            "{what} does not run with --dynamics coupled: the coupled plant's joints are ideal \
             current sources on one rigid body (--dynamics decoupled runs it)"
        ),
    ))
}

/// The options that say where the results go or how they are printed, not what is simulated.
const OUTPUT_OPTIONS: [&str; 5] = ["--out", "--csv", "--json", "--config", "--print-config"];

impl Changes {
    /// The changes of a command line that gave `given` (as in [`Parsed::given`]) and, with
    /// `--config`, read `file` (the file's setup before any option is applied).
    pub fn new(given: &[String], config: &ConfigArgs, file: &Setup) -> Self {
        let output = |g: &String| OUTPUT_OPTIONS.iter().any(|o| gave(std::slice::from_ref(g), o));
        Self {
            options: given.iter().filter(|g| !output(g)).cloned().collect(),
            keys: file.changed_keys(&Setup::paper()),
            file: config.config.is_some(),
            own: &[],
        }
    }

    /// The same changes, the library's parameters in `own` named by the example's options
    /// (each `(parameter, option, direct)`) before the table every example shares.
    #[must_use]
    pub fn naming(self, own: &'static [(&'static str, &'static str, bool)]) -> Self {
        Self { own, ..self }
    }

    /// The changes of a command line without `--config`.
    pub fn of_options(given: &[String]) -> Self {
        Self::new(given, &ConfigArgs::default(), &Setup::paper())
    }

    /// Whether the file changed `key` (`section.key`) from the defaults.
    pub fn changed(&self, key: &str) -> bool {
        self.keys.iter().any(|k| k.strip_prefix(key).is_some_and(|rest| rest.starts_with(' ')))
    }

    /// Every change, each as the user wrote it (a key with the option it came in).
    fn list(&self) -> Vec<String> {
        let keys = self.keys.iter().map(|k| format!("{k} (--config)"));
        self.options.iter().cloned().chain(keys).collect()
    }

    /// `what` went wrong, with the change that made it so: `CHANGE: what` for one change, the
    /// changes listed after it for several (`what` alone for none).
    pub fn blame(&self, what: &str) -> Message {
        Message(match &self.list()[..] {
            [] => what.to_owned(),
            [one] => format!("{one}: {what}"),
            many => format!(
                "{what}; the defaults do not do this, and these settings differ from them: {}",
                many.join(", ")
            ),
        })
    }

    /// A library error under the option or key it comes from: the option of its parameter
    /// when the command line gave it (or there is no file, whose keys could be the cause
    /// instead), else the changed key holding the parameter (`mass` in `actuator.mass_kg`),
    /// else the changes listed.
    pub fn explain(&self, error: impl ConfigCause) -> Box<dyn std::error::Error> {
        let Some(e) = error.config() else { return Box::new(error) };
        let entry = self.own.iter().chain(&OPTION_OF_PARAMETER).find(|(p, ..)| *p == e.parameter);
        let what = describe(e);
        if let Some(&(parameter, option, direct)) = entry {
            if !self.file || gave(&self.options, option) {
                let message = if direct {
                    what
                } else {
                    format!("makes the derived `{parameter}` invalid: {what}")
                };
                return Box::new(OptionError::new(option, message));
            }
        }
        if let Some(key) = self.keys.iter().find(|k| holds(k, e.parameter)) {
            return Box::new(OptionError::new("--config", format!("{key}: {what}")));
        }
        if self.list().is_empty() {
            return Box::new(error); // nothing known to blame: the library's own message
        }
        Box::new(self.blame(&format!("invalid `{}`: {what}", e.parameter)))
    }

    /// Whether a run was a result ([`stiction_simulation::Following::verdict`]): an error naming `run`
    /// (`the plate did not follow the circle under the PID`), why, and the change that made
    /// it so (see [`blame`](Self::blame)).
    ///
    /// # Errors
    /// The run did not follow its reference.
    pub fn followed(
        &self,
        run: &str,
        following: &stiction_simulation::Following,
    ) -> Result<(), Message> {
        following
            .verdict()
            .map_err(|why| self.blame(&format!("{run}: {why}, so its errors mean nothing")))
    }

    /// [`followed`](Self::followed) for both laws of a circle comparison, naming the laws that
    /// did not follow and the forward-kinematics failures of the first.
    ///
    /// # Errors
    /// A law did not follow the circle.
    pub fn circle_followed(&self, comparison: &Comparison) -> Result<(), Message> {
        let stuck: Vec<&CircleRun> = [&comparison.pid, &comparison.reversed]
            .into_iter()
            .filter(|r| r.following.verdict().is_err())
            .collect();
        let Some(run) = stuck.first() else { return Ok(()) };
        let laws: Vec<&str> = stuck.iter().map(|r| method_name(r.method)).collect();
        let failures = match run.record.forward_failures {
            0 => String::new(),
            n => format!(" ({n} forward-kinematics failures)"),
        };
        let what =
            format!("the plate did not follow the circle under {}{failures}", laws.join(" and "));
        self.followed(&what, &run.following)
    }
}

/// Whether `key` (`section.key = value`) holds the library's `parameter`: the key's name is the
/// parameter, or the parameter and a unit suffix (`mass_kg`).
fn holds(key: &str, parameter: &str) -> bool {
    let name = key.split([' ', '=']).next().unwrap_or_default();
    let name = name.rsplit('.').next().unwrap_or_default();
    name == parameter || name.strip_prefix(parameter).is_some_and(|unit| unit.starts_with('_'))
}

/// What is wrong, with the bounds the library reports in a readable form.
fn describe(e: &ConfigError) -> String {
    match e.kind {
        ErrorKind::TooSmall { minimum } => format!("must be at least {}", number(minimum)),
        ErrorKind::TooLarge { maximum } => format!("must be at most {}", number(maximum)),
        kind => kind.to_string(),
    }
}

/// `x` in plain notation when it is of ordinary size, in scientific notation otherwise (an
/// option of 1e300 would fill the terminal), as the library prints numbers in its messages.
pub fn number(x: f64) -> String {
    stiction_core::Compact(x).to_string()
}

/// `value` checked by one of the library's validators, the error naming `option`.
///
/// # Errors
/// The validator's, as an [`OptionError`].
pub fn checked(
    option: &'static str,
    value: f64,
    rule: fn(&'static str, f64) -> Result<f64, ConfigError>,
) -> Result<f64, OptionError> {
    rule(option, value)
        .map_err(|e| OptionError::new(option, format!("{}, got {}", describe(&e), number(value))))
}

/// Creates the output folder and checks that a file can be written in it, before anything is
/// simulated (a run can take minutes; its results should not be lost to a typo).
///
/// # Errors
/// The folder cannot be created or written, naming `--out`.
pub fn check_out(folder: &Path) -> Result<(), OptionError> {
    check_folder("--out", folder)
}

/// Creates the folder of the file `file` given by `option` and checks that it can be written.
///
/// # Errors
/// The folder cannot be created or written, naming `option`.
pub fn check_file_folder(option: &'static str, file: &Path) -> Result<(), OptionError> {
    match file.parent() {
        Some(folder) if !folder.as_os_str().is_empty() => check_folder(option, folder),
        _ => check_folder(option, Path::new(".")),
    }
}

fn check_folder(option: &'static str, folder: &Path) -> Result<(), OptionError> {
    let fail = |e: io::Error| OptionError::new(option, format!("{}: {e}", folder.display()));
    std::fs::create_dir_all(folder).map_err(fail)?;
    let probe = folder.join(format!(".write-test-{}", std::process::id()));
    std::fs::File::create(&probe).map_err(fail)?;
    std::fs::remove_file(&probe).map_err(fail)
}

/// Standard output, locked: the examples write their tables with `writeln!`, so that a closed
/// pipe is an error [`main_with`] recognises, not a panic.
pub fn stdout() -> io::StdoutLock<'static> {
    io::stdout().lock()
}

/// Writes `value` as pretty JSON and a newline.
///
/// # Errors
/// A failed write.
pub fn write_json(out: &mut impl Write, value: &serde_json::Value) -> io::Result<()> {
    serde_json::to_writer_pretty(&mut *out, value)?;
    writeln!(out)
}

/// The position sensor's options.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct SensorArgs {
    /// Position-sensor resolution, m (the paper's: 5e-6; 0 for none).
    #[arg(long, default_value_t = 0.0)]
    pub resolution: f64,
    /// Standard deviation of the position-sensor noise, m.
    #[arg(long, default_value_t = 0.0)]
    pub noise: f64,
    /// Seed of the sensor noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

impl SensorArgs {
    /// Sets `setup`'s sensor from the options that apply (see [`ConfigArgs::applies`]).
    pub fn apply(&self, config: &ConfigArgs, given: &[String], setup: &mut Setup) {
        if config.applies(given, "--resolution") {
            setup.sensor.resolution = self.resolution;
        }
        if config.applies(given, "--noise") {
            setup.sensor.noise_std = self.noise;
        }
        if config.applies(given, "--seed") {
            setup.sensor.seed = self.seed;
        }
    }

    /// The position sensor of these options (validated where it is built).
    pub fn config(&self) -> stiction_plants::PositionSensorConfig<f64> {
        stiction_plants::PositionSensorConfig {
            resolution: self.resolution,
            noise_std: self.noise,
            delayed: false,
            seed: self.seed,
        }
    }
}

/// The value parser of `--friction`: a key of every model the plants crate has
/// ([`FrictionKind::ALL`]), read with its `FromStr`, so that `--help` lists them and a model
/// added there is an option here. A bad key is clap's one-line error naming the option, with
/// the plants crate's message listing the keys.
#[derive(Debug, Clone, Copy)]
pub struct FrictionParser;

impl clap::builder::TypedValueParser for FrictionParser {
    type Value = FrictionKind;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<FrictionKind, clap::Error> {
        let parse = |key: &str| key.parse::<FrictionKind>();
        parse.parse_ref(cmd, arg, value)
    }

    fn possible_values(
        &self,
    ) -> Option<Box<dyn Iterator<Item = clap::builder::PossibleValue> + '_>> {
        let keys = FrictionKind::ALL.iter().map(|kind| kind.key().into());
        Some(Box::new(keys))
    }
}

/// The value parser of `--method`: a [`key`](Method::key) of one of the methods it offers (every
/// per-joint method, [`MethodParser::ALL`], or an example's few), read with [`Method`]'s
/// `FromStr`, so that `--help` lists them and a method added to the paper crate is an option
/// here. A bad key is clap's one-line error naming the option and listing the keys.
#[derive(Debug, Clone, Copy)]
pub struct MethodParser(pub &'static [Method]);

impl MethodParser {
    /// Every per-joint method ([`Method::ALL`]).
    pub const ALL: Self = Self(&Method::ALL);
}

impl clap::builder::TypedValueParser for MethodParser {
    type Value = Method;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<Method, clap::Error> {
        // The keys listed are those offered here, which may be fewer than the paper's.
        let methods = self.0;
        let keys = move || methods.iter().map(|m| m.key()).collect::<Vec<_>>().join(", ");
        let offered = move |key: &str| match key.parse::<Method>() {
            Ok(method) if methods.contains(&method) => Ok(method),
            Ok(_) => Err(format!("{key} is not offered here: expected one of {}", keys())),
            Err(_) => Err(format!("unknown method {key:?}: expected one of {}", keys())),
        };
        offered.parse_ref(cmd, arg, value)
    }

    fn possible_values(
        &self,
    ) -> Option<Box<dyn Iterator<Item = clap::builder::PossibleValue> + '_>> {
        Some(Box::new(self.0.iter().map(|method| method.key().into())))
    }
}

/// Host (trajectory and kinematics) samples the measured stretch of a circle run must hold: 32
/// samples of 8 ms, 11.25 degrees apart on one revolution, resolve the six error peaks 60 degrees
/// apart that the paper discusses (and 256 control ticks of 1 ms). A shorter stretch holds few or
/// no plate samples: its statistics are empty.
pub const MIN_MEASURED_HOST_SAMPLES: f64 = 32.0;

/// The shortest measured stretch of a circle run, s (0.256 s).
pub fn min_measured_time() -> f64 {
    MIN_MEASURED_HOST_SAMPLES * paper::rates().coarse_period()
}

/// Checks that a circle run of `duration` (s) fits in one record (`stiction_simulation::Rates::max_duration`).
///
/// # Errors
/// A longer run, naming `option`, whose value `value` makes it that long.
pub fn check_duration(option: &'static str, value: f64, duration: f64) -> Result<(), OptionError> {
    let max = paper::rates().max_duration();
    if duration <= max {
        Ok(())
    } else {
        Err(OptionError::new(
            option,
            format!(
                "{} makes the run {} s long; a run is bounded at {max} s of simulated time \
                 (its record is kept in memory)",
                number(value),
                number(duration)
            ),
        ))
    }
}

/// Checks that the measured stretch of a circle run is at least [`min_measured_time`] long:
/// `value` of `option` must be at least `minimum` (in `unit`), the value giving that length.
///
/// # Errors
/// A smaller `value`, or NaN.
pub fn check_measured(
    option: &'static str,
    value: f64,
    minimum: f64,
    unit: &str,
) -> Result<(), OptionError> {
    if value >= minimum {
        return Ok(());
    }
    Err(OptionError::new(
        option,
        format!(
            "must be at least {}{unit} (the measured stretch must hold {MIN_MEASURED_HOST_SAMPLES} \
             host samples of {} ms), got {}",
            number(minimum),
            paper::rates().coarse_period() * 1e3,
            number(value)
        ),
    ))
}

/// The options of the circle scenario (circle, sensitivity).
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct CircleArgs {
    /// Friction model of every joint.
    #[arg(long, value_parser = FrictionParser, default_value = "stribeck")]
    pub friction: FrictionKind,
    /// Coulomb friction level F_c, N.
    #[arg(long, default_value_t = 0.4)]
    pub coulomb: f64,
    /// Period of one revolution, s (at least 0.256 s: 32 host samples of 8 ms).
    #[arg(long, default_value_t = paper::CIRCLE_PERIOD)]
    pub period: f64,
    /// The position sensor's options.
    #[command(flatten)]
    pub sensor: SensorArgs,
    /// Closed-loop bandwidth of the pole placement, Hz (a warning above 1/20 of the 1 kHz
    /// sample rate).
    #[arg(long, default_value_t = 20.0)]
    pub bandwidth_hz: f64,
}

impl CircleArgs {
    /// `setup` with the options the command line gave (all of them without a file: see
    /// [`ConfigArgs::applies`]) applied. The library validates the friction level and the
    /// sensor when it builds them.
    ///
    /// # Errors
    /// A bandwidth or a period that is not positive, an invalid friction level.
    pub fn apply(
        &self,
        config: &ConfigArgs,
        given: &[String],
        mut setup: Setup,
    ) -> Result<Setup, Box<dyn std::error::Error>> {
        let set = |option| config.applies(given, option);
        if set("--friction") || set("--coulomb") {
            let friction = self.friction.build(self.coulomb).map_err(paper::Error::from);
            setup.friction = friction.map_err(explain)?;
        }
        if set("--period") {
            setup.circle.period = checked("--period", self.period, validate::positive)?;
        }
        self.sensor.apply(config, given, &mut setup);
        if set("--bandwidth-hz") {
            setup.controller.bandwidth =
                checked("--bandwidth-hz", self.bandwidth_hz, validate::positive)?;
        }
        Ok(setup)
    }
}

/// The circle scenario of `args` alone (the examples without `--config`).
///
/// # Errors
/// As [`CircleArgs::apply`] and [`circle_scenario`].
pub fn circle_of(args: &CircleArgs) -> Result<CircleScenario, Box<dyn std::error::Error>> {
    let setup = args.apply(&ConfigArgs::default(), &[], Setup::paper())?;
    circle_scenario(&setup, &Changes::default(), false)
}

/// Whether the circle's period comes from `--config`'s file (for messages): a file was given and
/// `--period` was not.
pub fn period_from_file(config: &ConfigArgs, given: &[String]) -> bool {
    config.config.is_some() && !gave(given, "--period")
}

/// The circle scenario of `setup`, checked: the measured stretch long enough, the run short
/// enough to record; a warning on stderr for a design the sampled loop does not deliver. With
/// `from_file` (a file gave the circle, `--period` did not) an error names the file's key under
/// `--config`: the revolutions when `changes` has the file changing them, else the period.
///
/// # Errors
/// A period or revolutions too short or too long for the experiment.
pub fn circle_scenario(
    setup: &Setup,
    changes: &Changes,
    from_file: bool,
) -> Result<CircleScenario, Box<dyn std::error::Error>> {
    let scenario = setup.circle_scenario();
    let (period, measured) = (scenario.circle_period, scenario.measured_revolutions);
    let in_file = |key: &str, e: OptionError| {
        if from_file { OptionError::new("--config", format!("{key}: {}", e.message)) } else { e }
    };
    let by_file = |key| from_file && changes.changed(key);
    // The measured stretch is the period times the measured revolutions.
    if by_file("circle.measured_revolutions") {
        let fewest = min_measured_time() / period;
        check_measured("--config", measured, fewest, "")
            .map_err(|e| in_file("circle.measured_revolutions", e))?;
    } else {
        check_measured("--period", period, min_measured_time() / measured, " s")
            .map_err(|e| in_file("circle.period_s", e))?;
    }
    // The run is the period times the ramp-in, the warm-up and the measured revolutions.
    let (key, value) = [
        ("circle.warmup_revolutions", scenario.warmup_revolutions),
        ("circle.measured_revolutions", measured),
    ]
    .into_iter()
    .find(|(key, _)| by_file(key))
    .unwrap_or(("circle.period_s", period));
    check_duration("--period", value, scenario.duration()).map_err(|e| in_file(key, e))?;
    warn_design(&scenario)?;
    Ok(scenario)
}

/// Warns on stderr, naming `--bandwidth-hz`, about what the sampled loop of the scenario's
/// pole placement does not deliver (see `stiction_simulation::design`): a bandwidth beyond a twentieth of
/// the sample rate, where the comparison says more about sampling than about friction, or an
/// unstable loop.
///
/// # Errors
/// An invalid axis or bandwidth.
pub fn warn_design(scenario: &CircleScenario) -> Result<(), Box<dyn std::error::Error>> {
    let design = scenario.pole_placement().map_err(explain)?;
    for warning in design.warnings(Some(scenario.velocity_filter)) {
        eprintln!("warning: --bandwidth-hz: {warning}");
    }
    Ok(())
}

/// A law as a sentence names it: "the PID", "the reversed-integral PID", a baseline by its label.
pub fn method_name(method: Method) -> &'static str {
    match method {
        Method::Pid => "the PID",
        Method::ReversedIntegral => "the reversed-integral PID",
        other => other.label(),
    }
}

/// The figure folder's paths, for the "wrote" lines.
pub fn write_paths(out: &mut impl Write, paths: &[PathBuf]) -> io::Result<()> {
    for path in paths {
        writeln!(out, "wrote {}", path.display())?;
    }
    Ok(())
}

/// The scenario's settings for a JSON summary.
pub fn scenario_json(s: &CircleScenario) -> serde_json::Value {
    serde_json::json!({
        "friction": s.axis.friction_name().to_lowercase(),
        "coulomb": s.axis.coulomb(),
        "mass": s.axis.actuator.mass,
        "force_constant": s.axis.actuator.force_constant,
        "current_limit": s.axis.actuator.current_limit,
        "substeps": s.axis.actuator_config().substeps,
        "circle_period": s.circle_period,
        "warmup_revolutions": s.warmup_revolutions,
        "measured_revolutions": s.measured_revolutions,
        "resolution": s.sensor.resolution,
        "noise_std": s.sensor.noise_std,
        "seed": s.sensor.seed,
        "bandwidth": s.bandwidth,
        "velocity_filter": s.velocity_filter,
    })
}
