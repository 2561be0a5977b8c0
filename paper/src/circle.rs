//! The paper's circle experiment (Section 6, Figs. 7 and 8) as a configurable scenario.
//!
//! The top plate of the 3-PRPS manipulator draws a 1.5 mm circle about its home pose; the three
//! horizontal joints each reverse twice per revolution, together every 60 degrees. Each joint is
//! a voice-coil actuator with friction under either the conventional PID or the reversed-integral
//! PID with the same gains; the radial error of the measured plate centre is compared.

use nalgebra::Vector3;
use stiction_controllers::{Controller, Gains, Period, Pid, PidConfig};
use stiction_core::validate;
use stiction_kinematics::{ParallelMechanism, ThreePrps, ThreePrpsParams};
use stiction_plants::{
    DriveConfig, FrictionKind, PositionSensorConfig, StribeckConfig, VelocityEstimatorConfig,
    VelocityFilter,
};
use stiction_trajectories::{Circle, Trajectory};

use super::{Method, MethodDesign, constants as paper, tuning};
use crate::Error;
use stiction_simulation::design::PolePlacement;
use stiction_simulation::dynamics::Dynamics;
use stiction_simulation::{
    Axis, ClosedLoop, CoupledLoop, Drive, ErrorStats, Following, RadialSample, Record, Recording,
    SensingConfig, Servo, Travel, check_sensor, peak_angles, radial_errors,
};

/// Everything the circle experiment can vary; [`CircleScenario::paper`] gives the defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircleScenario {
    /// The plant of every joint: actuator, friction and drive train (ideal in
    /// [`paper`](Self::paper); another runs the six independent axes only).
    pub axis: Axis,
    /// Period of one revolution at full speed, s.
    pub circle_period: f64,
    /// Full-speed revolutions run before measuring (after the ramp-in), so that the
    /// integrators have settled.
    pub warmup_revolutions: f64,
    /// Revolutions measured.
    pub measured_revolutions: f64,
    /// Every joint's position sensor (joint `i` seeds its noise with `seed + i`).
    pub sensor: PositionSensorConfig<f64>,
    /// Closed-loop bandwidth of the pole placement, rad/s.
    pub bandwidth: f64,
    /// PID gains to use instead of the pole placement's, for the PID and the reversed integral
    /// (the other methods keep the pole placement's design).
    pub gains: Option<Gains<f64>>,
    /// Time constant of the velocity estimate's low-pass filter, s.
    pub velocity_filter: f64,
    /// Six independent axes (the default), or one coupled rigid body (see
    /// [`coupled_plant`](Self::coupled_plant)).
    pub dynamics: Dynamics,
    /// What each run's [`Record`] keeps: [`Recording::Full`] in [`paper`](Self::paper), for
    /// figures and time series of the joints; the error statistics of a [`CircleRun`] need only
    /// [`Recording::Plate`], which skips the per-tick joint series.
    pub recording: Recording,
}

impl CircleScenario {
    /// The paper's experiment as reconstructed here: the paper's coil with Stribeck friction
    /// (`F_c` = 0.4 N, stiction at 0.6 N) and 10 sub-steps per period, a 1 s circle, one
    /// warm-up and one measured revolution, an ideal sensor, a 20 Hz pole placement and a 1 ms
    /// velocity filter.
    #[must_use]
    pub fn paper() -> Self {
        Self {
            axis: Axis {
                actuator: paper::actuator(),
                friction: StribeckConfig::paper(0.4).build().expect("the preset is valid").into(),
                drive: DriveConfig::paper(),
            },
            circle_period: paper::CIRCLE_PERIOD,
            warmup_revolutions: 1.0,
            measured_revolutions: 1.0,
            sensor: PositionSensorConfig { seed: 1, ..PositionSensorConfig::ideal() },
            bandwidth: tuning::PAPER_BANDWIDTH,
            gains: None,
            velocity_filter: 1e-3,
            dynamics: Dynamics::Decoupled,
            recording: Recording::Full,
        }
    }

    /// The same scenario with the preset model of `kind` at Coulomb level `coulomb` (N) on every
    /// joint, on the same actuator.
    ///
    /// # Errors
    /// An invalid level (negative or not finite).
    pub fn with_friction(self, kind: FrictionKind, coulomb: f64) -> Result<Self, Error> {
        Ok(Self { axis: Axis { friction: kind.build(coulomb)?, ..self.axis }, ..self })
    }

    /// The same scenario with the paper's 5 µm sensor resolution and `noise_std` (m) of noise.
    #[must_use]
    pub fn with_sensor(self, resolution: f64, noise_std: f64) -> Self {
        Self { sensor: PositionSensorConfig { resolution, noise_std, ..self.sensor }, ..self }
    }

    /// The gain design on this scenario's axis at its bandwidth.
    ///
    /// # Errors
    /// A non-positive mass, force constant or bandwidth.
    pub fn pole_placement(&self) -> Result<PolePlacement, Error> {
        Ok(PolePlacement::of(&self.axis.actuator, self.bandwidth)?)
    }

    /// The PID configuration shared by both laws: pole-placement gains (or the scenario's
    /// [`gains`](Self::gains)), derivative from the command and estimated velocities, the
    /// actuator's current limit, clamping anti-windup.
    ///
    /// # Errors
    /// As [`pole_placement`](Self::pole_placement).
    pub fn pid_config(&self) -> Result<PidConfig<f64>, Error> {
        Ok(self.design()?.pid)
    }

    /// The time of the ramp-in plus the warm-up, after which errors are measured, s.
    #[must_use]
    pub fn measure_from(&self) -> f64 {
        self.circle_period * (1.0 + self.warmup_revolutions)
    }

    /// The whole run's duration, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.measure_from() + self.circle_period * self.measured_revolutions
    }

    /// The design of every method's controller on this scenario's axis:
    /// [`pid_config`](Self::pid_config) and the compensators for the axis's friction (see
    /// [`MethodDesign::paper`]).
    ///
    /// # Errors
    /// As [`pole_placement`](Self::pole_placement).
    pub fn design(&self) -> Result<MethodDesign, Error> {
        let pole = self.pole_placement()?;
        let mut design =
            MethodDesign::paper(&pole, self.axis.actuator.current_limit, &self.axis.friction);
        if let Some(gains) = self.gains {
            design.pid.gains = gains.validate()?;
        }
        Ok(design)
    }

    /// Runs the experiment under `method`, designed by [`design`](Self::design).
    /// [`Method::ManipulatorSlotineLi`] runs on the coupled plant only
    /// ([`Dynamics::Coupled`]; [`Error::CoupledOnly`] otherwise).
    ///
    /// # Errors
    /// An invalid option (a negative friction level, a non-positive period, ...).
    pub fn run(&self, method: Method) -> Result<CircleRun, Error> {
        self.run_with_design(method, &self.design()?)
    }

    /// Runs the experiment on this scenario's plant under `method` as `design` gives it: a
    /// design made for another axis, e.g. one identified from a log
    /// ([`CircleScenario::design`] of a scenario on the identified axis), run on the true one.
    ///
    /// # Errors
    /// As [`run`](Self::run), and a sensor that cannot see the circle ([`check_sensor`]: a
    /// resolution or noise beyond its radius).
    pub fn run_with_design(
        &self,
        method: Method,
        design: &MethodDesign,
    ) -> Result<CircleRun, Error> {
        check_sensor(&self.sensor, paper::CIRCLE_RADIUS)?;
        let (mechanism, path) = self.circle_path()?;
        let duration = self.duration();
        // The paper's two laws with their own types, so that each drive calls its controller
        // directly (the same controllers as `design.build`, without `AnyLaw`'s dispatch).
        let record = match method {
            Method::ManipulatorSlotineLi => {
                self.simulate_manipulator(mechanism, path, duration, design)?
            }
            Method::Pid => {
                self.simulate_path(mechanism, path, duration, |h| Ok(Pid::new(design.pid, h)?))?
            }
            Method::ReversedIntegral => {
                self.simulate_path(mechanism, path, duration, |h| design.reversed(h))?
            }
            _ => self.simulate_path(mechanism, path, duration, |h| design.build(method, h))?,
        };
        Ok(CircleRun::new(method, self, record))
    }

    /// Runs the paper's two laws, the PID (Fig. 7) and the reversed integral (Fig. 8).
    ///
    /// # Errors
    /// As [`run`](Self::run).
    pub fn compare(&self) -> Result<Comparison, Error> {
        self.compare_with_design(&self.design()?)
    }

    /// The paper's two laws as `design` gives them, on this scenario's plant (see
    /// [`run_with_design`](Self::run_with_design)).
    ///
    /// # Errors
    /// As [`run`](Self::run).
    pub fn compare_with_design(&self, design: &MethodDesign) -> Result<Comparison, Error> {
        Ok(Comparison {
            pid: self.run_with_design(Method::Pid, design)?,
            reversed: self.run_with_design(Method::ReversedIntegral, design)?,
        })
    }

    /// The mechanism with the documented default geometry.
    ///
    /// # Errors
    /// Never for the defaults; kept for custom geometry.
    pub fn mechanism() -> Result<ThreePrps<f64>, Error> {
        Ok(ThreePrps::new(ThreePrpsParams::default())?)
    }

    /// The circle about the home pose.
    ///
    /// # Errors
    /// A non-positive period.
    pub fn circle(&self, mechanism: &ThreePrps<f64>) -> Result<Circle<f64>, Error> {
        let centre = mechanism.home().translation.vector;
        Ok(Circle::builder(centre, paper::CIRCLE_RADIUS, self.circle_period).build()?)
    }

    /// The mechanism and the circle, for valid revolutions.
    fn circle_path(&self) -> Result<(ThreePrps<f64>, Circle<f64>), Error> {
        validate::non_negative("warmup_revolutions", self.warmup_revolutions)?;
        // An infinite count passes here: the record's bound refuses it as the `duration` it makes.
        validate::positive_or_infinite("measured_revolutions", self.measured_revolutions)?;
        let mechanism = Self::mechanism()?;
        let path = self.circle(&mechanism)?;
        Ok((mechanism, path))
    }

    /// Runs the six-joint loop along `path` for `duration` (s), each joint under a fresh
    /// `controller(period)` built for the loop's control period, with this scenario's plant (six
    /// axes, or the [`coupled_plant`](Self::coupled_plant)) and sensing.
    pub(crate) fn simulate_path<C, P>(
        &self,
        mechanism: ThreePrps<f64>,
        path: P,
        duration: f64,
        mut controller: impl FnMut(Period<f64>) -> Result<C, Error>,
    ) -> Result<Record, Error>
    where
        C: Controller<f64>,
        P: Trajectory<Scalar = f64, Point = Vector3<f64>>,
    {
        if self.dynamics == Dynamics::Coupled {
            // The joints of the coupled plant, each under a servo of its own.
            let plant = self.coupled_plant(&mechanism)?;
            let mut coupled =
                CoupledLoop::new(mechanism, path, self.rates(), plant, |joint, start, period| {
                    Servo::new(controller(period)?, &self.sensing(joint), period, start)
                        .map_err(Error::from)
                })?;
            return Ok(coupled.run_recording(duration, self.recording)?);
        }
        let mut closed_loop = ClosedLoop::new(mechanism, path, self.rates(), |joint, start, h| {
            Drive::new(controller(h)?, self.axis.build()?, &self.sensing(joint), start)
                .map_err(Error::from)
        })?;
        Ok(closed_loop.run_recording(duration, self.recording)?)
    }

    /// The paper's multi-rate schedule ([`paper::rates`]) at this axis's control period.
    pub(crate) fn rates(&self) -> stiction_simulation::Rates {
        let ticks = paper::CONTROL_TICKS_PER_HOST_PERIOD;
        stiction_simulation::Rates::new(self.axis.actuator.period, ticks, ticks)
    }

    pub(crate) fn sensing(&self, joint: usize) -> SensingConfig {
        SensingConfig {
            position: PositionSensorConfig {
                seed: self.sensor.seed.wrapping_add(joint as u64),
                ..self.sensor
            },
            velocity: VelocityEstimatorConfig {
                filter: VelocityFilter::FirstOrder { time_constant: self.velocity_filter },
            },
        }
    }
}

/// One law's run of the circle and its figures of merit.
#[derive(Debug, Clone)]
pub struct CircleRun {
    /// The controller.
    pub method: Method,
    /// Radial error statistics over the measured revolutions.
    pub radial: ErrorStats,
    /// Statistics of the full tracking error `|p - p_d|` over the measured revolutions.
    pub tracking: ErrorStats,
    /// The angles of the six largest radial-error peaks, degrees, largest first.
    pub peak_angles: Vec<f64>,
    /// Radial error against angle over the measured revolutions.
    pub radial_errors: Vec<RadialSample>,
    /// The plate's travel over the measured revolutions: a run whose plate did not follow the
    /// circle ([`Travel::tracked`] false) has meaningless, often zero, radial errors.
    pub travel: Travel,
    /// How closely the plate followed the circle over the measured revolutions: the judgement
    /// of [`Following::verdict`], which a run must pass for its errors to mean anything.
    pub following: Following,
    /// The record, of what the scenario's [`recording`](CircleScenario::recording) asks for.
    pub record: Record,
}

/// A run's figures of merit, as the examples' JSON and the Python package report them: the keys
/// are the field names, each with its unit.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RunSummary {
    /// The controller.
    pub method: Method,
    /// Largest radial error over the measured revolutions, m.
    pub max_radial_error_m: f64,
    /// RMS radial error over the measured revolutions, m.
    pub rms_radial_error_m: f64,
    /// Largest full tracking error `|p - p_d|`, m.
    pub max_tracking_error_m: f64,
    /// RMS full tracking error, m.
    pub rms_tracking_error_m: f64,
    /// The angles of the six largest radial-error peaks, degrees, largest first.
    pub peak_angles_deg: Vec<f64>,
    /// Forward-kinematics evaluations that did not converge (0 in a healthy run).
    pub forward_kinematics_failures: usize,
    /// The plate's travel against the reference's over the measured revolutions.
    pub travel_m: Travel,
}

impl CircleRun {
    /// The run's figures of merit ([`RunSummary`]).
    #[must_use]
    pub fn summary(&self) -> RunSummary {
        RunSummary {
            method: self.method,
            max_radial_error_m: self.radial.max,
            rms_radial_error_m: self.radial.rms,
            max_tracking_error_m: self.tracking.max,
            rms_tracking_error_m: self.tracking.rms,
            peak_angles_deg: self.peak_angles.clone(),
            forward_kinematics_failures: self.record.forward_failures,
            travel_m: self.travel,
        }
    }

    fn new(method: Method, scenario: &CircleScenario, record: Record) -> Self {
        let centre = Vector3::new(0.0, 0.0, ThreePrpsParams::<f64>::default().home_height);
        let radial_errors =
            radial_errors(&record.plate, centre, paper::CIRCLE_RADIUS, scenario.measure_from());
        Self {
            method,
            radial: ErrorStats::of(radial_errors.iter().map(|s| s.error)),
            tracking: ErrorStats::of(radial_errors.iter().map(|s| s.tracking_error)),
            peak_angles: peak_angles(&radial_errors, 6, 30.0),
            radial_errors,
            travel: Travel::of(&record.plate, scenario.measure_from()),
            following: Following::of_plate(&record.plate, scenario.measure_from()),
            record,
        }
    }
}

/// Both laws on the same scenario.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// The conventional PID.
    pub pid: CircleRun,
    /// The reversed-integral PID.
    pub reversed: CircleRun,
}

impl Comparison {
    /// PID over reversed maximum radial error (the paper: 2.86).
    #[must_use]
    pub fn max_ratio(&self) -> f64 {
        self.pid.radial.max / self.reversed.radial.max
    }

    /// PID over reversed RMS radial error (the paper: 2.53).
    #[must_use]
    pub fn rms_ratio(&self) -> f64 {
        self.pid.radial.rms / self.reversed.radial.rms
    }
}

#[cfg(test)]
mod tests {
    use crate::{self as paper, CircleScenario, Error, Method};

    #[test]
    fn durations_beyond_the_record_bound_are_refused_before_allocating() {
        // A 1e300 s circle or infinitely many revolutions used to overflow the record's
        // capacity (a panic); 1e6 s aborted allocating tens of gigabytes. A 1e300 s period is
        // now refused by the circle itself, beyond the longest period whose reversal times stay
        // finite (about 4e292 s), before the record's bound is reached.
        let paper = CircleScenario::paper();
        for (scenario, named) in [
            (CircleScenario { circle_period: 1e300, ..paper }, "period"),
            (CircleScenario { circle_period: 1e6, ..paper }, "duration"),
            (CircleScenario { measured_revolutions: f64::INFINITY, ..paper }, "duration"),
            (CircleScenario { measured_revolutions: 1e6, ..paper }, "duration"),
        ] {
            match scenario.run(Method::Pid) {
                Err(Error::Config(e)) => assert_eq!(e.parameter, named, "{scenario:?}"),
                other => panic!("{scenario:?}: {:?}", other.map(|r| r.radial)),
            }
        }
        assert_eq!(paper::rates().max_duration(), 600.0);
    }
}
