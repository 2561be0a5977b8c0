//! A hand-written loop of the 1-axis closed loop that the Python package's `stiction.simulate`
//! runs: the floor that `benches/axis.rs` measures [`simulate_axis`] against, so that their
//! ratio says what the generic layers (controller trait, friction enum, drive, record) cost, and
//! plain Python over it says what ratio this model allows at all.
//!
//! The same numbers as [`simulate_axis`], operation for operation: an ideal position sensor,
//! the conventional PID in its plain configuration (`P + I + D` on the error, the derivative
//! differenced, no filter, limits or feed-forward: [`PidConfig::new`]'s), the actuator's current
//! held over the period, and its sub-steps of Heun's method with exact stick-slip on the
//! Stribeck map (the plants crate's `integrate::exact`), the map's own shortcuts included. What
//! it leaves out changes no number of the trajectory: the velocity estimate (the plain PID reads
//! it only to test it for finiteness), the finiteness tests and fault counting, the damping
//! term (`0 * v`), the period's mean friction force and the record (a callback per tick sees
//! position, velocity and command instead).
//!
//! Included by `benches/axis.rs` and `tests/axis_baseline.rs` with `#[path]`, so that the test
//! checks the bench's loop itself.

use stiction::controllers::PidConfig;
use stiction::plants::{
    ActuatorConfig, DriveConfig, Friction, Period, PositionSensorConfig, StribeckConfig,
    VelocityEstimatorConfig, VelocityFilter,
};

#[path = "stribeck_mass.rs"]
mod stribeck_mass;
use stiction::simulation::{Axis, SensingConfig};
use stiction::trajectories::{Sample, Sine, Trajectory};
pub use stribeck_mass::State;
use stribeck_mass::StribeckMass;

/// The loop of `python/benchmarks/simulate_speed.py` (the paper's voice coil under a plain PID at
/// 1 kHz, 10 sub-steps, Stribeck friction): its axis, PID configuration and sensing, and its
/// reference sine (1.5 mm, 1 Hz, no ramp).
pub fn simulate_speed_loop() -> (Axis, PidConfig<f64>, SensingConfig, Sine<f64>) {
    let actuator = ActuatorConfig {
        mass: 0.044,
        force_constant: 2.0,
        damping: 0.0,
        current_limit: f64::INFINITY,
        load: 0.0,
        period: Period::new(1e-3).unwrap(),
        substeps: 10,
    };
    let friction = StribeckConfig::paper(0.4).build().unwrap().into();
    let sensing = SensingConfig {
        position: PositionSensorConfig::ideal(),
        velocity: VelocityEstimatorConfig { filter: VelocityFilter::Difference },
    };
    let sine = Sine::builder(1.5e-3, 1.0).ramp_time(0.0).accept_velocity_step().build().unwrap();
    (
        Axis { actuator, friction, drive: DriveConfig::paper() },
        PidConfig::new(3000.0, 1.5e5, 15.0),
        sensing,
        sine,
    )
}

/// `path` sampled at `0, h, ..., duration` (s, `h` the `period`): one sample per control
/// period, as the Python package passes a reference (a [`Tabulated`] of them replays it).
pub fn tabulate(
    path: &impl Trajectory<Scalar = f64, Point = f64>,
    period: f64,
    duration: f64,
) -> Vec<Sample<f64>> {
    // As `simulate_axis` counts its ticks (1e-9 of a period absorbs the division's rounding).
    let n = (duration / period + 1e-9).floor() as usize + 1;
    (0..n).map(|k| path.sample(k as f64 * period)).collect()
}

/// The positions of `samples`, m.
pub fn positions(samples: &[Sample<f64>]) -> Vec<f64> {
    samples.iter().map(|s| s.position).collect()
}

/// The constants of the loop, all taken from the axis and the PID's configuration.
pub struct Plant {
    kp: f64,
    ki: f64,
    kd: f64,
    h: f64,
    inverse_period: f64,
    force_constant: f64,
    load: f64,
    mass: StribeckMass,
}

impl Plant {
    /// The loop of `axis` (a Stribeck map of exponent 2, no damping, no current limit) under a
    /// PID of `pid`, a plain configuration.
    pub fn of(axis: &Axis, pid: &PidConfig<f64>) -> Self {
        let (kp, ki, kd) = (pid.gains.kp, pid.gains.ki, pid.gains.kd);
        assert_eq!(*pid, PidConfig::new(kp, ki, kd), "the baseline is of the plain PID");
        let actuator = axis.actuator_config();
        let Friction::Stribeck(map) = axis.friction else {
            panic!("the baseline is of the Stribeck map");
        };
        assert_eq!(actuator.current_limit, f64::INFINITY, "the baseline has no current limit");
        let h = actuator.period.seconds();
        Self {
            kp,
            ki,
            kd,
            h,
            inverse_period: 1.0 / h,
            force_constant: actuator.force_constant,
            load: actuator.load,
            mass: StribeckMass::of(&map.config(), &actuator),
        }
    }
}

/// Runs the loop from rest at `reference[0]`, one control period per reference position, and
/// hands `each` the tick's index, the state at its start and the command of its period; returns
/// the final state. With `RECIPROCAL` the Stribeck map multiplies by `1 / v_s` instead of
/// dividing by `v_s`: faster, but not the same numbers.
#[inline(always)]
pub fn run<const RECIPROCAL: bool>(
    plant: &Plant,
    reference: &[f64],
    mut each: impl FnMut(usize, State, f64),
) -> State {
    let Some(&start) = reference.first() else { return State { position: 0.0, velocity: 0.0 } };
    let mut state = State { position: start, velocity: 0.0 };
    let mut integral = 0.0;
    // The run starts on the reference, so the first error is zero and its rate `(0 - 0) / h`
    // is `+0`, the PID's rate after a reset.
    let mut previous = 0.0;
    for (k, &wanted) in reference.iter().enumerate() {
        // The ideal sensor reads the position itself.
        let error = wanted - state.position;
        let rate = (error - previous) * plant.inverse_period;
        previous = error;
        integral += plant.ki * error * plant.h;
        let command = plant.kp * error + integral + plant.kd * rate + 0.0;
        each(k, state, command);

        let applied = plant.force_constant * command + plant.load;
        plant.mass.period::<RECIPROCAL>(&mut state, applied);
    }
    state
}
