//! The circle (and every scenario built on its plant) on the coupled rigid body.
//!
//! What changes against six independent axes: at home every joint still moves 0.044 kg when
//! the others are held (the masses are matched so), but the plate couples the joints (a
//! carriage's neighbours feel -6.7 g of its acceleration, and off home the carriages and the
//! vertical stages couple too), and gravity loads each vertical stage with 0.475 N (its own
//! 35.1 g and a third of the 40 g plate), a holding current of 0.594 A at 0.8 N/A, a fifth of
//! the 3 A limit. Under the paper's friction (stiction 0.6 N) stiction carries that load: the
//! vertical joints never move and need no current. Under lighter friction (F_c = 0.2 N,
//! stiction 0.3 N) they sag about 0.1 mm in the first 20 ms, the PID's integrator has learned
//! the holding current within 0.1 s (well inside the circle's ramp-in), and the joints then
//! hunt within 50 um (tests/coupled_circle.rs).

use nalgebra::Vector3;
use stiction_core::{ConfigError, ErrorKind};
use stiction_kinematics::ThreePrps;
use stiction_plants::{CoupledConfig, CoupledPlant, Friction, JointConfig};
use stiction_trajectories::Trajectory;

use super::{CircleScenario, Method, MethodDesign};
use crate::Error;
use stiction_simulation::dynamics::{Disc, Dynamics, PrpsBody, PrpsBodyConfig, STANDARD_GRAVITY};
use stiction_simulation::{CoupledLoop, JointSpaceServo, Record};

impl CircleScenario {
    /// The coupled plant of this scenario's axis: [`Disc::paper`] on `mechanism`, the joints'
    /// masses [`matched`](PrpsBodyConfig::matched) to the axis's mass at home, standard
    /// gravity, every joint with the axis's force constant, current limit and friction, at the
    /// axis's period and sub-steps.
    ///
    /// # Errors
    /// A [`ConfigError`] naming `damping` or `load` if the axis has either (the coupled plant
    /// has neither: viscous damping belongs in its friction, the load is gravity's), `drive` if
    /// its drive train is not ideal (the coupled plant's joints are ideal current sources on
    /// one rigid body), or naming
    /// what the body or the plant rejects (a friction model that is not a static map, ...).
    pub fn coupled_plant(
        &self,
        mechanism: &ThreePrps<f64>,
    ) -> Result<CoupledPlant<f64, PrpsBody, Friction<f64>, 6>, Error> {
        let actuator = self.axis.actuator_config();
        if actuator.damping != 0.0 {
            return Err(ConfigError::new("damping", ErrorKind::OutOfRange).into());
        }
        if actuator.load != 0.0 {
            return Err(ConfigError::new("load", ErrorKind::OutOfRange).into());
        }
        if !self.axis.drive.is_ideal() {
            return Err(ConfigError::new("drive", ErrorKind::OutOfRange).into());
        }
        let masses =
            PrpsBodyConfig::matched(mechanism, Disc::paper(), actuator.mass, STANDARD_GRAVITY)?;
        let body = PrpsBody::new(*mechanism, masses)?;
        let joint = JointConfig {
            force_constant: actuator.force_constant,
            current_limit: actuator.current_limit,
        };
        let config = CoupledConfig {
            joints: [joint; 6],
            period: actuator.period,
            substeps: actuator.substeps,
        };
        Ok(CoupledPlant::new(config, body, [self.axis.friction; 6])?)
    }

    /// [`simulate_path`](Self::simulate_path) on the coupled plant under the manipulator Slotine-Li of
    /// `design` ([`MethodDesign::manipulator`] on the coupled plant's body), within the
    /// one-axis law's output limits.
    ///
    /// # Errors
    /// [`Error::CoupledOnly`] unless the scenario is [`Dynamics::Coupled`]; as
    /// [`simulate_path`](Self::simulate_path).
    pub(crate) fn simulate_manipulator<P>(
        &self,
        mechanism: ThreePrps<f64>,
        path: P,
        duration: f64,
        design: &MethodDesign,
    ) -> Result<Record, Error>
    where
        P: Trajectory<Scalar = f64, Point = Vector3<f64>>,
    {
        if self.dynamics != Dynamics::Coupled {
            return Err(Error::CoupledOnly(Method::ManipulatorSlotineLi));
        }
        let plant = self.coupled_plant(&mechanism)?;
        let (body, force_constant) = (plant.body().clone(), self.axis.actuator.force_constant);
        let sensing = core::array::from_fn(|joint| self.sensing(joint));
        let drive = ([force_constant; 6], design.slotine_li.output_limits);
        let mut coupled =
            CoupledLoop::with_control(mechanism, path, self.rates(), plant, |start, period| {
                let law = design.manipulator(&body, force_constant, period)?;
                Ok::<_, Error>(JointSpaceServo::new(law, &sensing, drive, start)?)
            })?;
        Ok(coupled.run_recording(duration, self.recording)?)
    }
}
