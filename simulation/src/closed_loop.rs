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
use nalgebra::Vector3;
use stiction_controllers::Controller;

use stiction_core::{ConfigError, ErrorKind, Period};
use stiction_kinematics::ParallelMechanism;
use stiction_plants::FrictionModel;
use stiction_trajectories::Trajectory;

use super::host::{Command, Host, JointTicks, try_array};
use super::{Drive, Record, Recording, Tick};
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
    /// Each tick keeps about 490 bytes of joint record (see [`Record`]; none with
    /// [`Recording::Plate`]), so a run stays below about 300 MB.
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
    host: Host<M, P>,
}

impl<C, F, M, P> ClosedLoop<C, F, M, P>
where
    C: Controller<f64>,
    F: FrictionModel<f64>,
    M: ParallelMechanism<f64>,
    P: Trajectory<Scalar = f64, Point = Vector3<f64>>,
{
    /// Assembles the loop. `make_drive(joint, start, period)` builds the drive of each joint with
    /// its actuator at rest at `start` (m), the joint's position at the path's start, for the
    /// loop's control `period` (its controller built for it).
    ///
    /// # Errors
    /// The start of the path out of reach, an invalid drive, or an actuator whose period is not
    /// the loop's control period (a [`ConfigError`] naming `period`), in the error type of
    /// `make_drive` (this crate's [`Error`], or a caller's that the drive's construction needs).
    pub fn new<E: From<Error>>(
        mechanism: M,
        path: P,
        rates: Rates,
        mut make_drive: impl FnMut(usize, f64, Period<f64>) -> Result<Drive<C, F>, E>,
    ) -> Result<Self, E> {
        let (host, start) = Host::new(mechanism, path, rates)?;
        let drives = try_array(|joint| {
            let drive = make_drive(joint, start[joint], rates.control_period())?;
            check_period(drive.actuator().config().period, rates)?;
            Ok::<_, E>(drive)
        })?;
        Ok(Self { drives, host })
    }

    /// The drives, joint by joint.
    pub fn drives(&self) -> &[Drive<C, F>; 6] {
        &self.drives
    }

    /// Runs for `duration` (s) and records every control tick ([`Recording::Full`]).
    ///
    /// # Errors
    /// A `duration` that is negative, not finite or above [`Rates::max_duration`] (its record
    /// would not fit in memory); a commanded pose out of reach (the path leaves the workspace).
    pub fn run(&mut self, duration: f64) -> Result<Record, Error> {
        self.run_recording(duration, Recording::Full)
    }

    /// Runs for `duration` (s) and records what `recording` asks for.
    ///
    /// # Errors
    /// As [`run`](Self::run).
    pub fn run_recording(&mut self, duration: f64, recording: Recording) -> Result<Record, Error> {
        self.host.run(&mut self.drives, duration, recording)
    }
}

impl<C: Controller<f64>, F: FrictionModel<f64>> JointTicks for [Drive<C, F>; 6] {
    fn tick(&mut self, command: &Command, ticks: &mut [Tick; 6]) {
        for (joint, (drive, tick)) in self.iter_mut().zip(ticks).enumerate() {
            *tick = drive.tick(&command.reference(joint));
        }
    }

    fn friction(&self) -> [f64; 6] {
        core::array::from_fn(|joint| self[joint].actuator().friction_force())
    }
}

/// The loop's clock and each actuator's integration period must be one and the same: a
/// [`ConfigError`] naming `period` otherwise. The controllers and velocity estimates are built
/// for the loop's period and cannot differ from it; a plant still reads its period from its own
/// configuration (the actuator's `period_s` of a file), so that one is checked here.
pub(crate) fn check_period(period: Period<f64>, rates: Rates) -> Result<(), Error> {
    if period == rates.control_period() {
        Ok(())
    } else {
        let other = "control_period";
        Err(ConfigError::new("period", ErrorKind::Mismatch { other }).into())
    }
}
