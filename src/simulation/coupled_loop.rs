//! The multi-rate loop of [`ClosedLoop`](super::ClosedLoop) on one coupled plant: the same path,
//! interpolation, rates, sensing and record, with the six controllers driving the joints of one
//! rigid body (a [`CoupledPlant`]) instead of six independent actuators.

use nalgebra::Vector3;
use stiction_controllers::Controller;
use stiction_kinematics::{Joints, ParallelMechanism};
use stiction_plants::{CoupledPlant, FrictionModel, RigidBody};
use stiction_trajectories::Trajectory;

use super::closed_loop::check_period;
use super::host::{Host, record_ticks, try_array};
use super::{Rates, Record, Servo, Tick};
use crate::Error;

/// The six-joint manipulator as one rigid body under closed-loop control, following a path of
/// the plate's centre at a fixed orientation.
///
/// Timing as in [`ClosedLoop`](super::ClosedLoop): at tick `k` every servo measures its joint
/// at `t_k` and commands a current, and the plant advances one control period with the six
/// currents held.
pub struct CoupledLoop<C, F, B, M, P> {
    servos: [Servo<C>; 6],
    plant: CoupledPlant<f64, B, F, 6>,
    host: Host<M, P>,
}

impl<C, F, B, M, P> CoupledLoop<C, F, B, M, P>
where
    C: Controller<f64>,
    F: FrictionModel<f64>,
    B: RigidBody<f64, 6>,
    M: ParallelMechanism<f64>,
    P: Trajectory<Scalar = f64, Point = Vector3<f64>>,
{
    /// Assembles the loop: `plant` is placed at rest at the joints of the path's start, and
    /// `make_servo(joint, start)` builds each joint's servo for its joint at `start` (m).
    ///
    /// # Errors
    /// The start of the path out of reach, an invalid servo, or a plant whose period is not the
    /// loop's control period (a [`ConfigError`](crate::plants::ConfigError) naming `period`).
    pub fn new(
        mechanism: M,
        path: P,
        rates: Rates,
        mut plant: CoupledPlant<f64, B, F, 6>,
        mut make_servo: impl FnMut(usize, f64) -> Result<Servo<C>, Error>,
    ) -> Result<Self, Error> {
        let (host, start) = Host::new(mechanism, path, rates)?;
        check_period(plant.config().period, rates)?;
        plant.reset(&start, &Joints::zeros());
        let servos = try_array(|joint| make_servo(joint, start[joint]))?;
        Ok(Self { servos, plant, host })
    }

    /// The servos, joint by joint.
    pub fn servos(&self) -> &[Servo<C>; 6] {
        &self.servos
    }

    /// The plant.
    pub fn plant(&self) -> &CoupledPlant<f64, B, F, 6> {
        &self.plant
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
        record_ticks(self.host.rates(), duration, |record| self.step(record))
    }

    /// One control tick.
    fn step(&mut self, record: &mut Record) -> Result<(), Error> {
        let command = self.host.command()?;
        let positions = self.plant.positions();
        let controls: [_; 6] = core::array::from_fn(|joint| {
            self.servos[joint].control(positions[joint], &command.reference(joint))
        });
        let states = self.plant.step(&controls.map(|(_, output)| output.command));
        let ticks: [Tick; 6] = core::array::from_fn(|joint| Tick {
            measurement: controls[joint].0,
            output: controls[joint].1,
            state: states[joint],
        });
        let friction = self.plant.friction_forces().map_or([f64::NAN; 6], Into::into);
        self.host.finish(record, &command, &ticks, friction);
        Ok(())
    }
}
