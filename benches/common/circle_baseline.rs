//! A hand-written loop of the physics of [`CircleScenario::paper`] under the PID: the floor
//! that `benches/circle.rs` measures the scenario against, so that their ratio says what the
//! generic layers (controller trait, friction enum, drive, host, record) cost.
//!
//! The same numbers as the scenario, operation for operation: the circle through the 3-PRPS
//! inverse kinematics and Jacobian every coarse period into a cubic Hermite interpolant per
//! joint, six decoupled axes each with an ideal sensor, the first-order velocity estimate, the
//! PID (velocity derivative, clamping anti-windup, the current limit) and the actuator's
//! sub-steps of Heun's method with exact sticking on the Stribeck map; forward kinematics of
//! the measured joints every coarse period, and the radial error statistics kept on the fly
//! instead of a record. The path and the two kinematics are the crates' concrete functions:
//! they are the same work in both loops, and writing them again would only test a copy.
//!
//! Included by `benches/circle.rs` and `tests/circle_baseline.rs` with `#[path]`, so that the
//! test checks the bench's loop itself.

use nalgebra::{Isometry3, SVector, Translation3, Vector3};
use stiction::CircleScenario;
use stiction::kinematics::{ForwardConfig, ParallelMechanism};
use stiction::paper::{CIRCLE_RADIUS, CONTROL_TICKS_PER_HOST_PERIOD};
use stiction::simulation::ErrorStats;
use stiction::trajectories::Trajectory;

#[path = "stribeck_mass.rs"]
mod stribeck_mass;
use stribeck_mass::{State, StribeckMass};

/// The six joints' Hermite cubics `a + b u + c u^2 + d u^3` over one coarse period.
struct Hermite {
    coefficients: [[f64; 6]; 4],
    last: ([f64; 6], [f64; 6]),
    period: f64,
}

impl Hermite {
    fn push(&mut self, position: [f64; 6], velocity: [f64; 6]) {
        let (x0, v0) = self.last;
        let h = self.period;
        for j in 0..6 {
            let (m0, m1) = (v0[j] * h, velocity[j] * h);
            let d = position[j] - x0[j];
            self.coefficients[0][j] = x0[j];
            self.coefficients[1][j] = m0;
            self.coefficients[2][j] = d * 3.0 - m0 * 2.0 - m1;
            self.coefficients[3][j] = m0 + m1 - d * 2.0;
        }
        self.last = (position, velocity);
    }

    /// Joint `j`'s position and velocity at the fraction `u` of the interval.
    fn sample(&self, j: usize, u: f64) -> (f64, f64) {
        let [a, b, c, d] = self.coefficients.map(|k| k[j]);
        let position = a + (b + (c + d * u) * u) * u;
        let velocity = (b + (c * 2.0 + d * (3.0 * u)) * u) * (1.0 / self.period);
        (position, velocity)
    }
}

/// One axis: the estimate's and the PID's state, and the mass's.
#[derive(Clone, Copy)]
struct Axis {
    previous: f64,
    estimate: f64,
    integral: f64,
    mass: State,
}

/// The constants of the loop, all taken from the scenario.
struct Plant {
    kp: f64,
    ki: f64,
    kd: f64,
    limit: f64,
    h: f64,
    smoothing: f64,
    force_constant: f64,
    mass: StribeckMass,
}

impl Plant {
    fn of(scenario: &CircleScenario) -> Self {
        let pid = scenario.pid_config().expect("the paper's design is valid");
        let actuator = scenario.axis.actuator_config();
        let stiction::plants::Friction::Stribeck(map) = scenario.axis.friction else {
            panic!("the baseline is of the Stribeck map");
        };
        assert_eq!(actuator.load, 0.0, "the baseline has no load");
        let h = actuator.period.seconds();
        Self {
            kp: pid.gains.kp,
            ki: pid.gains.ki,
            kd: pid.gains.kd,
            limit: scenario.axis.actuator.current_limit,
            h,
            smoothing: (-h / scenario.velocity_filter).exp(),
            force_constant: actuator.force_constant,
            mass: StribeckMass::of(&map.config(), &actuator),
        }
    }

    /// One control period: measure, control, integrate.
    #[inline]
    fn tick(&self, axis: &mut Axis, reference: f64, reference_velocity: f64) {
        let x = axis.mass.position;
        let difference = (x - axis.previous) / self.h;
        axis.previous = x;
        axis.estimate = self.smoothing * axis.estimate + (1.0 - self.smoothing) * difference;

        let error = reference - x;
        let proportional = self.kp * error;
        let derivative = self.kd * (reference_velocity - axis.estimate);
        let start = axis.integral;
        let candidate = start + self.ki * error * self.h;
        // The command's sum, in its order (the library's PID tests this one against the limits).
        let unlimited = proportional + candidate + derivative;
        let excess = unlimited - unlimited.clamp(-self.limit, self.limit);
        let integral = if excess * (candidate - start) > 0.0 { start } else { candidate };
        axis.integral = integral;
        let current = (proportional + integral + derivative).clamp(-self.limit, self.limit);

        let applied = self.force_constant * current;
        self.mass.period::<false>(&mut axis.mass, applied);
    }
}

/// The radial error statistics of `scenario` (the paper's, possibly without warm-up) under the
/// PID, by the hand-written loop.
pub fn radial_pid(scenario: &CircleScenario) -> ErrorStats {
    let plant = Plant::of(scenario);
    let mechanism = CircleScenario::mechanism().expect("the default geometry is valid");
    let path = scenario.circle(&mechanism).expect("the paper's circle is valid");
    let orientation = mechanism.home().rotation;
    let pose = |p: Vector3<f64>| Isometry3::from_parts(Translation3::from(p), orientation);
    let forward = ForwardConfig::new(1e-12, 20).expect("a valid solver configuration");
    let centre = mechanism.home().translation.vector;
    let per_coarse = CONTROL_TICKS_PER_HOST_PERIOD.get();

    let mut measured_pose = pose(path.sample(0.0).position);
    let start = mechanism.inverse(&measured_pose).expect("the circle starts in reach");
    let start: [f64; 6] = start.into();
    let coarse = plant.h * per_coarse as f64;
    let mut hermite = Hermite {
        coefficients: [start, [0.0; 6], [0.0; 6], [0.0; 6]],
        last: (start, [0.0; 6]),
        period: coarse,
    };
    let mut axes = start.map(|position| Axis {
        previous: position,
        estimate: 0.0,
        integral: 0.0,
        mass: State { position, velocity: 0.0 },
    });

    let ticks = (scenario.duration() / plant.h).round() as usize;
    let from = scenario.measure_from();
    let (mut count, mut max, mut squares) = (0usize, 0.0f64, 0.0f64);
    for tick in 0..ticks {
        let phase = tick % per_coarse;
        let time = tick as f64 * plant.h;
        if phase == 0 {
            let sample = path.sample(time + coarse);
            let (joints, jacobian) = mechanism
                .inverse_with_jacobian(&pose(sample.position))
                .expect("the circle stays in reach");
            let v = sample.velocity;
            let twist = SVector::<f64, 6>::new(v.x, v.y, v.z, 0.0, 0.0, 0.0);
            hermite.push(joints.into(), (jacobian * twist).into());
            // The plate from the joints measured at this tick, before they move.
            let measured = SVector::<f64, 6>::from(axes.map(|a| a.mass.position));
            if let Ok(solution) = mechanism.forward_geometric(&measured, &measured_pose, &forward) {
                measured_pose = solution.pose;
            }
            if time >= from {
                let error = (measured_pose.translation.vector - centre).xy().norm() - CIRCLE_RADIUS;
                (count, max, squares) = (count + 1, max.max(error.abs()), squares + error * error);
            }
        }
        let u = phase as f64 / per_coarse as f64;
        for (j, axis) in axes.iter_mut().enumerate() {
            let (reference, velocity) = hermite.sample(j, u);
            plant.tick(axis, reference, velocity);
        }
    }
    let rms = if count == 0 { 0.0 } else { (squares / count as f64).sqrt() };
    ErrorStats { max, rms }
}
