//! The integrator as a friction estimator (Section 4, Eqs. 17-19, Table 1 and Fig. 2).
//!
//! Under a constant disturbance `T` the PID loop's steady-state error is zero and its integral
//! term settles at `T / K_t` (Table 1). Coulomb friction is constant between reversals, so just
//! before each reversal of a slow enough command `K_t u_I` estimates the friction level `δ`
//! (Eq. 19). The paper shows it with a 1 Hz sine under 0.4 N and 1.2 N of friction (Fig. 2).

use stiction_controllers::{Pid, Reference};
use stiction_plants::{Actuator, ActuatorConfig, CoulombConfig, PositionSensorConfig};
use stiction_plants::{VelocityEstimatorConfig, VelocityFilter};
use stiction_trajectories::{Reversals, Sine, Trajectory};

use super::{constants as paper, tuning};
use crate::Error;
use stiction_simulation::design::PolePlacement;
use stiction_simulation::{Drive, SensingConfig, check_sensor};

/// One axis of the paper's actuator with pure Coulomb friction (Eq. 1) following a sine under a
/// PID.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EstimateScenario {
    /// Coulomb friction level `δ`, N.
    pub coulomb: f64,
    /// Amplitude of the sine command, m.
    pub amplitude: f64,
    /// Frequency of the sine command, Hz.
    pub frequency: f64,
    /// Length of the run, s (the sine ramps in over its first period).
    pub duration: f64,
    /// Closed-loop bandwidth of the pole placement, rad/s.
    pub bandwidth: f64,
    /// Position-sensor resolution, m.
    pub resolution: f64,
    /// Position-sensor noise standard deviation, m.
    pub noise_std: f64,
    /// Seed of the sensor noise.
    pub seed: u64,
}

impl EstimateScenario {
    /// Fig. 2's setting at friction level `coulomb` (N): a 1 Hz sine of 1.5 mm (the circle's
    /// joint amplitude), 6 s, an ideal sensor, the 20 Hz pole placement.
    #[must_use]
    pub fn paper(coulomb: f64) -> Self {
        Self {
            coulomb,
            amplitude: paper::CIRCLE_RADIUS,
            frequency: paper::FIG2_SINE_FREQUENCY,
            duration: 6.0,
            bandwidth: tuning::PAPER_BANDWIDTH,
            resolution: 0.0,
            noise_std: 0.0,
            seed: 1,
        }
    }

    /// Runs the loop.
    ///
    /// # Errors
    /// An invalid option, or a sensor that cannot see the sine ([`check_sensor`]: a resolution
    /// or noise beyond its amplitude).
    pub fn run(&self) -> Result<EstimateRun, Error> {
        let sine = Sine::builder(self.amplitude, 1.0 / self.frequency).build()?;
        let actuator = ActuatorConfig::paper();
        let pole = PolePlacement::of(&actuator, self.bandwidth)?;
        let config = pole.pid_config(actuator.current_limit);
        let friction = CoulombConfig::new(self.coulomb).build()?;
        let position = PositionSensorConfig {
            resolution: self.resolution,
            noise_std: self.noise_std,
            delayed: false,
            seed: self.seed,
        };
        check_sensor(&position, self.amplitude)?;
        let sensing = SensingConfig {
            position,
            velocity: VelocityEstimatorConfig {
                filter: VelocityFilter::FirstOrder { time_constant: 1e-3 },
            },
        };
        let start = sine.sample(0.0).position;
        let mut drive = Drive::new(
            Pid::new(config, actuator.period)?,
            Actuator::new(actuator, friction)?,
            &sensing,
            start,
        )?;
        let ticks = (self.duration / actuator.period.seconds()).round() as usize;
        let mut run = EstimateRun { coulomb: self.coulomb, ..EstimateRun::default() };
        for k in 0..ticks {
            let t = k as f64 * actuator.period.seconds();
            let s = sine.sample(t);
            let tick = drive.tick(&Reference::new(s.position, s.velocity, s.acceleration));
            run.time.push(t);
            run.command.push(s.position);
            run.estimate.push(actuator.force_constant * tick.output.terms.integral);
        }
        run.before_reversals = sine
            .reversals(0, 0.0, self.duration)
            .filter_map(|t_r| {
                let k = ((t_r / actuator.period.seconds()).ceil() as usize).checked_sub(1)?;
                Some((t_r, *run.estimate.get(k)?))
            })
            .collect();
        Ok(run)
    }
}

/// The history of one [`EstimateScenario`] run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EstimateRun {
    /// The true Coulomb level, N.
    pub coulomb: f64,
    /// Time of each control tick, s.
    pub time: Vec<f64>,
    /// The sine command, m.
    pub command: Vec<f64>,
    /// `K_t u_I`: the integral term in force units, N.
    pub estimate: Vec<f64>,
    /// Each command reversal's time (s) and the estimate at the last tick before it (N).
    pub before_reversals: Vec<(f64, f64)>,
}

impl EstimateRun {
    /// The largest relative error of an estimate that still tells the friction level: half of
    /// it. An estimate further off cannot tell `δ` from `δ / 2` or `3 δ / 2`; the paper's ideal
    /// sensor leaves under 0.4 %, its 5 µm sensor under 0.6 %.
    pub const INFORMATIVE_ERROR: f64 = 0.5;

    /// Whether the estimates after `from` (s) tell the friction level: there is one, and the
    /// worst is within [`INFORMATIVE_ERROR`](Self::INFORMATIVE_ERROR). A coarse or noisy sensor
    /// swamps them (the integrator then integrates the sensor's error, not the friction's).
    #[must_use]
    pub fn is_informative(&self, from: f64) -> bool {
        self.before_reversals.iter().any(|(t, _)| *t >= from)
            && self.worst_relative_error(from) <= Self::INFORMATIVE_ERROR
    }

    /// The largest relative error `(|estimate| - δ) / δ` over the reversals after `from` (s).
    #[must_use]
    pub fn worst_relative_error(&self, from: f64) -> f64 {
        self.before_reversals
            .iter()
            .filter(|(t, _)| *t >= from)
            .map(|(_, e)| ((e.abs() - self.coulomb) / self.coulomb).abs())
            .fold(0.0, f64::max)
    }
}
