//! One controller of all six joints of a coupled plant: the manipulator form of Slotine and Li's
//! law on the joints' own sensors.

use nalgebra::Vector6;
use stiction_controllers::{
    Limits, Measurement, MultiAxisSlotineLi, Output, Reference, Regressor, Terms,
};
use stiction_core::validate::positive;
use stiction_kinematics::Joints;
use stiction_trajectories::Sample;

use super::SensingConfig;
use super::coupled_loop::JointControl;
use super::drive::JointSensing;
use crate::Error;

/// A [`MultiAxisSlotineLi`] of `P` parameters reading the six joints through their sensors (as
/// six [`Servo`](super::Servo)s would) and commanding their currents: the
/// [`JointControl`] of a [`CoupledLoop`](super::CoupledLoop) under the manipulator law.
///
/// The law works in its regressor's unit, a force per joint (N); joint `j`'s current is that
/// force over its force constant `K_t,j`, clamped to `limits` (A). Each [`Output`]'s terms are
/// the law's in current: `proportional` is `K_D Λ e`, `derivative` `K_D e'` (their sum the
/// law's feedback `K_D s`), `feedforward` the model part `Y â`; `integral` is zero (the law's
/// friction estimates are inside `Y â`).
#[derive(Debug, Clone)]
pub struct JointSpaceServo<R, const P: usize> {
    law: MultiAxisSlotineLi<f64, R, 6, P>,
    sensing: [JointSensing; 6],
    force_constants: Joints<f64>,
    limits: Limits<f64>,
}

impl<R: Regressor<f64, 6, P>, const P: usize> JointSpaceServo<R, P> {
    /// `law` running every period it is built for on the joints sensed as `sensing` (joint by
    /// joint, the velocity estimates built here for that period), at rest at `start` (m), with
    /// the joints' `force_constants` (N/A) and the current `limits` (A).
    ///
    /// # Errors
    /// An invalid sensor or velocity estimate configuration, or a force constant that is not
    /// positive and finite (naming `force_constant`).
    pub fn new(
        law: MultiAxisSlotineLi<f64, R, 6, P>,
        sensing: &[SensingConfig; 6],
        (force_constants, limits): ([f64; 6], Limits<f64>),
        start: &Joints<f64>,
    ) -> Result<Self, Error> {
        for k in force_constants {
            stiction_core::validate::finite("force_constant", positive("force_constant", k)?)?;
        }
        let period = law.period();
        let sensing = super::host::try_array(|j| JointSensing::new(&sensing[j], period, start[j]))?;
        Ok(Self { law, sensing, force_constants: Joints::from(force_constants), limits })
    }

    /// The law.
    pub fn law(&self) -> &MultiAxisSlotineLi<f64, R, 6, P> {
        &self.law
    }
}

impl<R: Regressor<f64, 6, P>, const P: usize> JointControl for JointSpaceServo<R, P> {
    fn control(
        &mut self,
        positions: &Joints<f64>,
        sample: &Sample<Vector6<f64>>,
    ) -> [(Measurement<f64>, Output<f64>); 6] {
        let measured: [_; 6] = core::array::from_fn(|j| self.sensing[j].measure(positions[j]));
        let measurement = Measurement {
            position: Joints::from(measured.map(|m| m.position)),
            velocity: Joints::from(measured.map(|m| m.velocity)),
        };
        let reference = Reference {
            position: sample.position,
            velocity: sample.velocity,
            acceleration: sample.acceleration,
        };
        let out = self.law.step(&reference, &measurement);
        let c = self.law.config();
        let error = reference.position - measurement.position;
        core::array::from_fn(|j| {
            let k = self.force_constants[j];
            let proportional = c.kd[j] * c.lambda[j] * error[j];
            let terms = Terms {
                proportional: proportional / k,
                integral: 0.0,
                derivative: (out.feedback[j] - proportional) / k,
                feedforward: out.model[j] / k,
            };
            let unlimited = out.command[j] / k;
            let command = self.limits.clamp(unlimited);
            let output = Output {
                command,
                terms,
                saturated: command != unlimited,
                recovered: out.recovered,
            };
            (measured[j], output)
        })
    }
}
