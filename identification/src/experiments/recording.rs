//! Recording a log on the built-in plant, so that identification can be tried without hardware
//! and checked against known parameters: the identification experiment (with its open-loop
//! ramps) or any other excitation, under a PID.

use stiction_controllers::{
    Controller, Measurement, Output, Period, Pid, PidConfig, Reference, Terms,
};
use stiction_plants::{
    ActuatorConfig, DriveConfig, Friction, PositionSensorConfig, StribeckConfig,
    VelocityEstimatorConfig, VelocityFilter,
};
use stiction_trajectories::{Sample, Trajectory};

use core::fmt;

use stiction_core::ConfigError;
use stiction_simulation::design::PolePlacement;
use stiction_simulation::{Axis, AxisSample, SensingConfig, simulate_axis};

use super::{Experiment, StepExperiment};
use crate::{LogColumns, LogError, MeasuredLog};

/// The control period of [`AxisSimulation::stiff`], s: 20 kHz (see there for why).
pub const STIFF_PERIOD: f64 = 5e-5;

/// The integration sub-steps per period of [`AxisSimulation::stiff`]: 5 us steps, a
/// hundredth of the period of the loop's 250 Hz poles.
pub const STIFF_SUBSTEPS: u32 = 10;

/// The pole-placement bandwidth of [`AxisSimulation::stiff`], rad/s: 250 Hz.
pub const STIFF_BANDWIDTH: f64 = 2.0 * core::f64::consts::PI * 250.0;

/// The friction of the simulated axis the `identify` example (`--simulate`) and the Python
/// binding's `identification_experiment` (by default) record the experiment on: a Stribeck map
/// of `F_c` 0.4 N (the paper's level), `F_s` 0.6 N, `v_s` 1 mm/s, exponent 2 and viscous
/// 2 N s/m, the known truth an identification of their log is judged against.
///
/// ```
/// let truth = stiction_identification::simulated_friction();
/// assert_eq!((truth.coulomb, truth.stiction, truth.viscous), (0.4, 0.6, 2.0));
/// assert!(truth.build().is_ok());
/// ```
#[must_use]
pub fn simulated_friction() -> StribeckConfig<f64> {
    StribeckConfig {
        coulomb: 0.4,
        stiction: 0.6,
        stribeck_velocity: 1e-3,
        exponent: 2.0,
        viscous: 2.0,
    }
}

/// One simulated axis under a PID: what [`record`](Self::record) and
/// [`record_experiment`](Self::record_experiment) run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisSimulation {
    /// The plant: actuator (mass, force constant, current limit, control period, sub-steps)
    /// and friction.
    pub axis: Axis,
    /// The position sensor and the velocity estimate the PID reads.
    pub sensing: SensingConfig,
    /// The PID.
    pub pid: PidConfig<f64>,
}

impl AxisSimulation {
    /// The axis of `actuator` with `friction` and the position sensor `sensor`, a velocity
    /// estimate filtered over one control period, and the PID of `design` at the actuator's
    /// current limit. The paper crate's `stiction_paper::paper_simulation` is this with
    /// the paper's actuator and 20 Hz design.
    #[must_use]
    pub fn new(
        actuator: ActuatorConfig<f64>,
        friction: Friction<f64>,
        sensor: PositionSensorConfig<f64>,
        design: &PolePlacement,
    ) -> Self {
        let period = actuator.period.seconds();
        let velocity = VelocityEstimatorConfig {
            filter: VelocityFilter::FirstOrder { time_constant: period },
        };
        Self {
            axis: Axis { actuator, friction, drive: DriveConfig::paper() },
            sensing: SensingConfig { position: sensor, velocity },
            pid: design.pid_config(actuator.current_limit),
        }
    }

    /// The loop an identification needs on the axis of `actuator` (its mass, force constant
    /// and current limit; its period and sub-steps replaced) with `friction` and the position
    /// sensor `sensor`: sampled at [`STIFF_PERIOD`] (20 kHz) with [`STIFF_SUBSTEPS`] sub-steps,
    /// the velocity estimate filtered over one period, and the pole-placement PID at
    /// [`STIFF_BANDWIDTH`] (250 Hz).
    ///
    /// Why so stiff: where the Stribeck curve falls with speed its slope is negative (down to
    /// -170 N s/m at 0.7 mm/s for `F_s - F_c = 0.2 N` over `v_s = 1 mm/s`, exponent 2), and a
    /// loop holds a constant speed there only if its damping exceeds that slope at the
    /// frequencies where sliding would diverge (`|slope| / m`, 3900 rad/s on 0.044 kg). The
    /// pole placement's `K_t K_D = 3 m ω` is 207 N s/m at 250 Hz, but the loop's delay (the
    /// hold, the difference and the filter: about two periods) takes damping away, by
    /// `K_t K_P` times the delay among others: at 10 kHz the axis stick-slipped between 0.5 and
    /// 1 mm/s, at 20 kHz it holds them to 0.03 % (`tests/identification_end_to_end.rs`). Its
    /// stiffness `K_t K_P` is 3.3e5 N/m (one 0.1 um step of the readings is 33 mN of command),
    /// so it wants a sensor of a tenth of a micrometre: with 0.1 um steps and 20 nm of noise
    /// every parameter is identified within 1 %, with 0.5 um steps the loop's jitter already
    /// hides `v_s` and the exponent. A coarser sensor needs a gentler loop (such as
    /// the paper crate's `paper_simulation`), and then the axis stick-slips through the falling part of the
    /// curve, whose `v_s` and exponent the identification reports as poorly determined.
    ///
    /// # Errors
    /// A [`ConfigError`] for a non-positive mass or force constant of `actuator`.
    pub fn stiff(
        actuator: ActuatorConfig<f64>,
        friction: Friction<f64>,
        sensor: PositionSensorConfig<f64>,
    ) -> Result<Self, ConfigError> {
        let period = Period::new(STIFF_PERIOD)?;
        let actuator = ActuatorConfig { period, substeps: STIFF_SUBSTEPS, ..actuator };
        let design = PolePlacement::of(&actuator, STIFF_BANDWIDTH)?;
        Ok(Self::new(actuator, friction, sensor, &design))
    }

    /// The axis following `path` from rest at its start for `duration` (s) under the PID,
    /// logged every control period: see [`record_experiment`](Self::record_experiment) for the
    /// columns.
    ///
    /// # Errors
    /// An invalid configuration (a [`ConfigError`] naming its parameter), or a `duration` that
    /// is negative, not finite, or longer than
    /// [`Rates::MAX_TICKS`](stiction_simulation::Rates::MAX_TICKS) control periods (naming
    /// `duration`).
    pub fn record(
        &self,
        path: &impl Trajectory<Scalar = f64, Point = f64>,
        duration: f64,
    ) -> Result<MeasuredLog, RecordError> {
        self.run(Pid::new(self.pid, self.axis.actuator.period)?, path, duration)
    }

    /// The axis running `experiment` under the PID, the PID's command replaced by the ramp's
    /// current during the ramps until the axis has moved `breakaway_travel` (then the PID,
    /// reset, holds it again), logged every control period from 0 to the experiment's end.
    ///
    /// Row `k` of the log: `time_s` = `k h`; `position_m` the sensor's reading at that time;
    /// `current_a` the current applied (after the current limit) from then to the next row;
    /// `velocity_m_s` the *true* velocity at that time and `force_n` the *true* mean friction
    /// force over the same interval as the current: the plant's truth, for checking an
    /// identification (a real axis's log has neither, or its own estimates).
    ///
    /// # Errors
    /// As [`record`](Self::record).
    pub fn record_experiment(&self, experiment: &Experiment) -> Result<MeasuredLog, RecordError> {
        let period = self.axis.actuator.period;
        let controller = RampOverride::new(Pid::new(self.pid, period)?, experiment, period);
        self.run(controller, experiment, experiment.duration())
    }

    /// The axis running the open-loop `steps` (the PID is not used): the step experiment's
    /// current applied every control period from rest at 0, logged from 0 to its end with the
    /// columns of [`record_experiment`](Self::record_experiment).
    ///
    /// # Errors
    /// As [`record`](Self::record).
    pub fn record_steps(&self, steps: &StepExperiment) -> Result<MeasuredLog, RecordError> {
        let controller = OpenLoop { steps, period: self.axis.actuator.period, step: 0 };
        self.run(controller, &AtRest { duration: steps.duration() }, steps.duration())
    }

    fn run<C: Controller<f64>>(
        &self,
        controller: C,
        path: &impl Trajectory<Scalar = f64, Point = f64>,
        duration: f64,
    ) -> Result<MeasuredLog, RecordError> {
        let record = simulate_axis(&self.axis, &self.sensing, controller, path, duration)
            .map_err(RecordError::from)?;
        let column = |f: fn(&AxisSample) -> f64| record.samples.iter().map(f).collect();
        let log = LogColumns {
            time: column(|s| s.time),
            position: column(|s| s.measured),
            current: column(|s| s.current),
            velocity: Some(column(|s| s.velocity)),
            force: Some(column(|s| s.friction)),
        };
        Ok(MeasuredLog::new(log, 2)?)
    }
}

/// What recording a log on the built-in plant can fail with.
#[derive(Debug, Clone, PartialEq)]
pub enum RecordError {
    /// An invalid configuration of the axis, its sensing, the PID or the run, naming its
    /// parameter.
    Config(ConfigError),
    /// A simulation failure other than a configuration (the single-axis simulation has none
    /// today: its error type is shared with the mechanism's loop, whose kinematics can fail).
    Simulation(stiction_simulation::Error),
    /// The recorded columns do not make a valid log (too few rows for a short `duration`).
    Log(LogError),
}

impl fmt::Display for RecordError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Config(e) => write!(f, "{e}"),
            Self::Simulation(e) => write!(f, "{e}"),
            Self::Log(e) => write!(f, "log: {e}"),
        }
    }
}

impl std::error::Error for RecordError {}

impl From<ConfigError> for RecordError {
    fn from(e: ConfigError) -> Self {
        Self::Config(e)
    }
}

impl From<LogError> for RecordError {
    fn from(e: LogError) -> Self {
        Self::Log(e)
    }
}

impl From<stiction_simulation::Error> for RecordError {
    fn from(e: stiction_simulation::Error) -> Self {
        match e {
            stiction_simulation::Error::Config(e) => Self::Config(e),
            other => Self::Simulation(other),
        }
    }
}

/// A controller that plays the experiment's open-loop ramps in place of `inner`'s command and
/// hands back to `inner` (reset, so that it starts from the axis where it is rather than from
/// state it gathered before the ramp) once the axis has moved `breakaway_travel` or the ramp has
/// ended. It counts its own steps to know the time: step `k` is at `k h`, as in the drive's loop,
/// for the period `h` it is built for.
struct RampOverride<'a, C> {
    inner: C,
    experiment: &'a Experiment,
    period: Period<f64>,
    step: u64,
    /// The ramp under way.
    ramp: Option<Ramp>,
}

/// A ramp under way.
#[derive(Clone, Copy)]
struct Ramp {
    /// Its segment of the experiment.
    segment: usize,
    /// The position measured as it began, m.
    origin: f64,
    /// Whether the axis has moved `breakaway_travel` from there (the loop is closed again).
    broke_away: bool,
}

impl<'a, C: Controller<f64>> RampOverride<'a, C> {
    fn new(inner: C, experiment: &'a Experiment, period: Period<f64>) -> Self {
        Self { inner, experiment, period, step: 0, ramp: None }
    }

    /// Whether the loop is open: a ramp under way and the axis not yet broken away.
    fn open(&self) -> bool {
        self.ramp.is_some_and(|r| !r.broke_away)
    }

    /// The ramp at time `t` with the axis measured at `position`.
    fn ramp_at(&self, t: f64, position: f64) -> Option<Ramp> {
        let (index, kind) = self.experiment.segment_at(t);
        let segment = index.filter(|_| kind.is_ramp())?;
        let ramp = match self.ramp {
            Some(ramp) if ramp.segment == segment => ramp,
            _ => Ramp { segment, origin: position, broke_away: false },
        };
        let travel = self.experiment.config().breakaway_travel;
        let broke_away = ramp.broke_away || (position - ramp.origin).abs() > travel;
        Some(Ramp { broke_away, ..ramp })
    }
}

impl<C: Controller<f64>> Controller<f64> for RampOverride<'_, C> {
    fn step(&mut self, reference: &Reference<f64>, measurement: &Measurement<f64>) -> Output<f64> {
        let t = self.step as f64 * self.period.seconds();
        self.step += 1;
        let was_open = self.open();
        self.ramp = self.ramp_at(t, measurement.position);
        if self.open() {
            let current = self.experiment.sample(t).ramp_current;
            let terms = Terms { feedforward: current, ..Terms::default() };
            return Output { command: current, terms, ..Output::default() };
        }
        if was_open {
            self.inner.reset();
        }
        self.inner.step(reference, measurement)
    }

    fn reset(&mut self) {
        self.inner.reset();
        self.step = 0;
        self.ramp = None;
    }
}

/// A controller that ignores the measurement and plays the step experiment's currents, counting
/// its own steps for the time as [`RampOverride`] does.
struct OpenLoop<'a> {
    steps: &'a StepExperiment,
    period: Period<f64>,
    step: u64,
}

impl Controller<f64> for OpenLoop<'_> {
    fn step(&mut self, _: &Reference<f64>, _: &Measurement<f64>) -> Output<f64> {
        let current = self.steps.current(self.step as f64 * self.period.seconds());
        self.step += 1;
        let terms = Terms { feedforward: current, ..Terms::default() };
        Output { command: current, terms, ..Output::default() }
    }

    fn reset(&mut self) {
        self.step = 0;
    }
}

/// A reference resting at 0 for `duration` (s): the open-loop run's path, which nothing follows.
struct AtRest {
    duration: f64,
}

impl Trajectory for AtRest {
    type Scalar = f64;
    type Point = f64;

    fn sample(&self, _: f64) -> Sample<f64> {
        Sample::rest(0.0)
    }

    fn duration(&self) -> Option<f64> {
        Some(self.duration)
    }
}
