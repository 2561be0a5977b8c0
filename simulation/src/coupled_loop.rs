//! The multi-rate loop of [`ClosedLoop`](super::ClosedLoop) on one coupled plant: the same path,
//! interpolation, rates, sensing and record, with the joints of one rigid body (a
//! [`CoupledPlant`]) instead of six independent actuators, under six controllers of their own
//! or one controller of all six ([`JointControl`]).

use nalgebra::{Vector3, Vector6};
use stiction_controllers::{Controller, Measurement, Output, Period};
use stiction_kinematics::{Joints, ParallelMechanism};
use stiction_plants::{CoupledPlant, FrictionModel, RigidBody};
use stiction_trajectories::{Sample, Trajectory};

use super::closed_loop::check_period;
use super::host::{Command, Host, JointTicks, joint_reference, try_array};
use super::{Rates, Record, Recording, Servo, Tick};
use crate::Error;

/// What controls the six joints of a [`CoupledLoop`] in one control tick: each joint under a
/// [`Servo`] of its own (`[Servo<C>; 6]`), or all six under one law, e.g. a
/// [`JointSpaceServo`](super::JointSpaceServo).
pub trait JointControl {
    /// Measures the joints at their true `positions` (m) and commands their currents (A) for
    /// the next period toward the interpolated `reference`: per joint what was measured and
    /// the command with its terms.
    fn control(
        &mut self,
        positions: &Joints<f64>,
        reference: &Sample<Vector6<f64>>,
    ) -> [(Measurement<f64>, Output<f64>); 6];
}

impl<C: Controller<f64>> JointControl for [Servo<C>; 6] {
    fn control(
        &mut self,
        positions: &Joints<f64>,
        reference: &Sample<Vector6<f64>>,
    ) -> [(Measurement<f64>, Output<f64>); 6] {
        core::array::from_fn(|joint| {
            self[joint].control(positions[joint], &joint_reference(reference, joint))
        })
    }
}

/// The six-joint manipulator as one rigid body under closed-loop control, following a path of
/// the plate's centre at a fixed orientation.
///
/// Timing as in [`ClosedLoop`](super::ClosedLoop): at tick `k` the control `K` measures every
/// joint at `t_k` and commands a current each, and the plant advances one control period with
/// the six currents held.
pub struct CoupledLoop<K, F, B, M, P> {
    joints: CoupledJoints<K, F, B>,
    host: Host<M, P>,
}

/// The joints' side of a [`CoupledLoop`]: the control and the plant.
struct CoupledJoints<K, F, B> {
    control: K,
    plant: CoupledPlant<f64, B, F, 6>,
}

impl<C, F, B, M, P> CoupledLoop<[Servo<C>; 6], F, B, M, P>
where
    C: Controller<f64>,
    F: FrictionModel<f64>,
    B: RigidBody<f64, 6>,
    M: ParallelMechanism<f64>,
    P: Trajectory<Scalar = f64, Point = Vector3<f64>>,
{
    /// Assembles the loop: `plant` is placed at rest at the joints of the path's start, and
    /// `make_servo(joint, start, period)` builds each joint's servo for its joint at `start`
    /// (m), running at the loop's control `period` (its controller built for it).
    ///
    /// # Errors
    /// The start of the path out of reach, an invalid servo, or a plant whose period is not the
    /// loop's control period (a [`ConfigError`](stiction_plants::ConfigError) naming `period`),
    /// in the error type of `make_servo`.
    pub fn new<E: From<Error>>(
        mechanism: M,
        path: P,
        rates: Rates,
        plant: CoupledPlant<f64, B, F, 6>,
        mut make_servo: impl FnMut(usize, f64, Period<f64>) -> Result<Servo<C>, E>,
    ) -> Result<Self, E> {
        Self::with_control(mechanism, path, rates, plant, |start, period| {
            try_array(|joint| make_servo(joint, start[joint], period))
        })
    }

    /// The servos, joint by joint.
    pub fn servos(&self) -> &[Servo<C>; 6] {
        &self.joints.control
    }
}

impl<K, F, B, M, P> CoupledLoop<K, F, B, M, P>
where
    K: JointControl,
    F: FrictionModel<f64>,
    B: RigidBody<f64, 6>,
    M: ParallelMechanism<f64>,
    P: Trajectory<Scalar = f64, Point = Vector3<f64>>,
{
    /// Assembles the loop under one control of all joints: `plant` is placed at rest at the
    /// joints of the path's start, and `make_control(start, period)` builds the control for the
    /// joints at `start` (m), running at the loop's control `period`.
    ///
    /// # Errors
    /// As [`new`](CoupledLoop::new), and what `make_control` returns, in its error type.
    pub fn with_control<E: From<Error>>(
        mechanism: M,
        path: P,
        rates: Rates,
        mut plant: CoupledPlant<f64, B, F, 6>,
        make_control: impl FnOnce(&Joints<f64>, Period<f64>) -> Result<K, E>,
    ) -> Result<Self, E> {
        let (host, start) = Host::new(mechanism, path, rates)?;
        check_period(plant.config().period, rates)?;
        plant.reset(&start, &Joints::zeros());
        let control = make_control(&start, rates.control_period())?;
        Ok(Self { joints: CoupledJoints { control, plant }, host })
    }

    /// The control of the joints.
    pub fn control(&self) -> &K {
        &self.joints.control
    }

    /// The plant.
    pub fn plant(&self) -> &CoupledPlant<f64, B, F, 6> {
        &self.joints.plant
    }

    /// The mechanism the host's kinematics use.
    pub fn mechanism(&self) -> &M {
        self.host.mechanism()
    }

    /// Runs for `duration` (s) and records every control tick. The recorded friction of a
    /// joint is the plant's (its contact solution at rest), NaN in a period whose state the
    /// body's model cannot evaluate.
    ///
    /// # Errors
    /// As [`ClosedLoop::run`](super::ClosedLoop::run).
    pub fn run(&mut self, duration: f64) -> Result<Record, Error> {
        self.run_recording(duration, Recording::Full)
    }

    /// Runs for `duration` (s) and records what `recording` asks for.
    ///
    /// # Errors
    /// As [`ClosedLoop::run`](super::ClosedLoop::run).
    pub fn run_recording(&mut self, duration: f64, recording: Recording) -> Result<Record, Error> {
        self.host.run(&mut self.joints, duration, recording)
    }
}

impl<K, F, B> JointTicks for CoupledJoints<K, F, B>
where
    K: JointControl,
    F: FrictionModel<f64>,
    B: RigidBody<f64, 6>,
{
    fn tick(&mut self, command: &Command, ticks: &mut [Tick; 6]) {
        let controls = self.control.control(&self.plant.positions(), &command.sample);
        let states = self.plant.step(&controls.map(|(_, output)| output.command));
        for (joint, tick) in ticks.iter_mut().enumerate() {
            let (measurement, output) = controls[joint];
            *tick = Tick { measurement, output, state: states[joint] };
        }
    }

    /// The plant's contact solution at rest, NaN in a period whose state the body's model
    /// cannot evaluate.
    fn friction(&self) -> [f64; 6] {
        self.plant.friction_forces().map_or([f64::NAN; 6], Into::into)
    }
}
