//! The multi-rate closed loop of the paper's experiment (Section 6), generic over controller,
//! friction model and mechanism.
//!
//! Every coarse period (8 ms in the paper) the host samples the plate's path, solves the inverse
//! kinematics and, through the Jacobian, the joint velocities; each joint's coarse samples are
//! interpolated to the control period (1 ms) by a cubic Hermite interpolant. Every control period
//! each of the six drives measures its joint, runs its controller and advances its actuator
//! (with the plant's own sub-steps); forward kinematics of the *measured* joints, at a rate of
//! its own, gives the plate pose the task-space error is computed from.
//!
//! Timing: control tick `k` happens at `t_k = k h`; the drive measures the state at `t_k`, the
//! reference is the interpolated command at `t_k`, and the command is held over `[t_k, t_k+1)`.
//! The coarse sample for `t = (j + 1) H` is pushed at `t = j H`, which cancels the interpolator's
//! one-period lag (the path is known in advance).

use core::num::NonZeroUsize;
use nalgebra::{Isometry3, SVector, Translation3, UnitQuaternion, Vector3, Vector6};
use stiction_controllers::{Controller, Reference};

use stiction_core::{ConfigError, ErrorKind, Period, validate};
use stiction_kinematics::{ForwardConfig, Joints, ParallelMechanism};
use stiction_plants::FrictionModel;
use stiction_trajectories::{FineInterpolator, HermiteInterpolator, Trajectory};

use super::{Drive, Record};
use crate::Error;

/// The two rates of the loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    control_period: Period<f64>,
    control_ticks_per_coarse: usize,
    control_ticks_per_forward: usize,
}

impl Rates {
    /// Control at `control_period` (the drives' actuators must run at the same period, which
    /// [`ClosedLoop::new`] checks); trajectory, inverse kinematics and the fine interpolation's
    /// coarse samples every `control_ticks_per_coarse` control periods; forward kinematics of
    /// the measured joints every `control_ticks_per_forward` (1: every tick; the task-space
    /// record has one sample per evaluation). The counts are non-zero by type, so nothing is
    /// left to check.
    #[must_use]
    pub const fn new(
        control_period: Period<f64>,
        control_ticks_per_coarse: NonZeroUsize,
        control_ticks_per_forward: NonZeroUsize,
    ) -> Self {
        Self {
            control_period,
            control_ticks_per_coarse: control_ticks_per_coarse.get(),
            control_ticks_per_forward: control_ticks_per_forward.get(),
        }
    }

    /// The control period `h`.
    #[must_use]
    pub fn control_period(&self) -> Period<f64> {
        self.control_period
    }

    /// Control periods per coarse period.
    #[must_use]
    pub fn control_ticks_per_coarse(&self) -> usize {
        self.control_ticks_per_coarse
    }

    /// Control periods between forward-kinematics evaluations.
    #[must_use]
    pub fn control_ticks_per_forward(&self) -> usize {
        self.control_ticks_per_forward
    }

    /// The most control ticks one [`ClosedLoop::run`] records: 600 000, ten minutes at 1 kHz.
    /// Each tick keeps about 490 bytes of joint record (see [`Record`]), so a run stays below
    /// about 300 MB.
    pub const MAX_TICKS: usize = 600_000;

    /// The longest duration one [`ClosedLoop::run`] accepts, s: [`MAX_TICKS`](Self::MAX_TICKS)
    /// control periods.
    #[must_use]
    pub fn max_duration(&self) -> f64 {
        Self::MAX_TICKS as f64 * self.control_period.seconds()
    }

    /// The coarse period `H`, s.
    #[must_use]
    pub fn coarse_period(&self) -> f64 {
        self.control_period.seconds() * self.control_ticks_per_coarse as f64
    }
}

/// The six-joint manipulator under closed-loop control, following a path of the plate's centre
/// at a fixed orientation.
pub struct ClosedLoop<C, F, M, P> {
    drives: [Drive<C, F>; 6],
    mechanism: M,
    path: P,
    orientation: UnitQuaternion<f64>,
    interpolator: HermiteInterpolator<Vector6<f64>>,
    rates: Rates,
    forward: ForwardConfig<f64>,
    measured_pose: Isometry3<f64>,
    tick: usize,
}

impl<C, F, M, P> ClosedLoop<C, F, M, P>
where
    C: Controller<f64>,
    F: FrictionModel<f64>,
    M: ParallelMechanism<f64>,
    P: Trajectory<Scalar = f64, Point = Vector3<f64>>,
{
    /// Assembles the loop. `make_drive(joint, start)` builds the drive of each joint with its
    /// actuator at rest at `start` (m), the joint's position at the path's start.
    ///
    /// # Errors
    /// The start of the path out of reach, an invalid drive, or an actuator whose period is not
    /// the loop's control period (a [`ConfigError`] naming `period`).
    pub fn new(
        mechanism: M,
        path: P,
        rates: Rates,
        mut make_drive: impl FnMut(usize, f64) -> Result<Drive<C, F>, Error>,
    ) -> Result<Self, Error> {
        let orientation = mechanism.home().rotation;
        let start_pose = pose(path.sample(0.0).position, orientation);
        let start = mechanism.inverse(&start_pose)?;
        let drives = try_array(|joint| {
            let drive = make_drive(joint, start[joint])?;
            // The loop's clock and each actuator's integration period must be one and the same.
            if drive.actuator().config().period != rates.control_period {
                let other = "control_period";
                return Err(ConfigError::new("period", ErrorKind::Mismatch { other }).into());
            }
            Ok(drive)
        })?;
        let interpolator = HermiteInterpolator::new(rates.coarse_period(), start)?;
        let forward = ForwardConfig::new(1e-12, 20)?;
        Ok(Self {
            drives,
            mechanism,
            path,
            orientation,
            interpolator,
            rates,
            forward,
            measured_pose: start_pose,
            tick: 0,
        })
    }

    /// The drives, joint by joint.
    pub fn drives(&self) -> &[Drive<C, F>; 6] {
        &self.drives
    }

    /// Runs for `duration` (s) and records every control tick.
    ///
    /// # Errors
    /// A `duration` that is negative, not finite or above [`Rates::max_duration`] (its record
    /// would not fit in memory); a commanded pose out of reach (the path leaves the workspace).
    pub fn run(&mut self, duration: f64) -> Result<Record, Error> {
        validate::non_negative("duration", duration)?;
        validate::at_most("duration", duration, self.rates.max_duration())?;
        // At most MAX_TICKS (plus rounding): the cast cannot saturate.
        let ticks = (duration / self.rates.control_period.seconds()).round() as usize;
        let mut record =
            Record::with_capacity(ticks, ticks / self.rates.control_ticks_per_forward + 1);
        for _ in 0..ticks {
            self.step(&mut record)?;
        }
        Ok(record)
    }

    /// One control tick, with a coarse update first when one is due.
    fn step(&mut self, record: &mut Record) -> Result<(), Error> {
        let rates = self.rates;
        let phase = self.tick % rates.control_ticks_per_coarse;
        let time = self.tick as f64 * rates.control_period.seconds();
        if phase == 0 {
            self.push_coarse(time + rates.coarse_period())?;
        }
        let fraction = phase as f64 / rates.control_ticks_per_coarse as f64;
        let command = self.interpolator.sample(fraction);
        let ticks = core::array::from_fn(|joint| {
            let reference = Reference::new(
                command.position[joint],
                command.velocity[joint],
                command.acceleration[joint],
            );
            self.drives[joint].tick(&reference)
        });
        let friction = core::array::from_fn(|joint| self.drives[joint].actuator().friction_force());
        record.push_joints(time, &command, &ticks, friction);
        if self.tick % rates.control_ticks_per_forward == 0 {
            let measured = Joints::from(ticks.map(|t| t.measurement.position));
            self.record_plate(record, time, &measured);
        }
        self.tick += 1;
        Ok(())
    }

    /// Inverse kinematics and joint velocities of the path at `time`, pushed to the interpolator.
    fn push_coarse(&mut self, time: f64) -> Result<(), Error> {
        let sample = self.path.sample(time);
        let (joints, jacobian) =
            self.mechanism.inverse_with_jacobian(&pose(sample.position, self.orientation))?;
        self.mechanism.joint_limits().check(&joints)?;
        let twist = SVector::<f64, 6>::new(
            sample.velocity.x,
            sample.velocity.y,
            sample.velocity.z,
            0.0,
            0.0,
            0.0,
        );
        self.interpolator.push(joints, jacobian * twist);
        Ok(())
    }

    /// The plate pose from the measured joints, warm-started from the last one. A joint reading
    /// the forward kinematics cannot resolve keeps the last pose (and is counted).
    fn record_plate(&mut self, record: &mut Record, time: f64, measured: &Joints<f64>) {
        match self.mechanism.forward_geometric(measured, &self.measured_pose, &self.forward) {
            Ok(solution) => self.measured_pose = solution.pose,
            Err(_) => record.forward_failures += 1,
        }
        let reference = self.path.sample(time).position;
        record.push_plate(time, reference, self.measured_pose.translation.vector);
    }
}

/// The plate's pose with its centre at `position` and the given orientation.
fn pose(position: Vector3<f64>, orientation: UnitQuaternion<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(position), orientation)
}

/// Builds `[T; 6]` from a fallible constructor.
fn try_array<T>(mut make: impl FnMut(usize) -> Result<T, Error>) -> Result<[T; 6], Error> {
    let items = [make(0)?, make(1)?, make(2)?, make(3)?, make(4)?, make(5)?];
    Ok(items)
}
