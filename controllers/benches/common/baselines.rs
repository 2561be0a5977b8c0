//! What the controller benches compare against, and the configurations they run: shared by the
//! criterion bench (`benches/controllers.rs`) and the instruction-count driver
//! (`examples/step_counts.rs`), so that both measure the same code on the same inputs.

use std::hint::black_box;

use stiction_controllers::{
    AntiWindup, Limits, Measurement, PidConfig, Real, Reference, VelocitySource,
};

use crate::common::H;

/// The floor: the least a PID can do per sample (no filter, no limits, no anti-windup).
pub struct MinimalPid<T> {
    kp: T,
    ki: T,
    kd: T,
    h: T,
    integral: T,
    previous_error: T,
}

impl<T: Real> MinimalPid<T> {
    /// The gains of the other configurations.
    pub fn new() -> Self {
        let real = nalgebra::convert::<f64, T>;
        Self {
            kp: real(2000.0),
            ki: real(2.0e5),
            kd: real(20.0),
            h: real(H),
            integral: T::zero(),
            previous_error: T::zero(),
        }
    }

    #[inline]
    fn step(&mut self, error: T) -> T {
        self.integral += self.ki * error * self.h;
        let derivative = self.kd * (error - self.previous_error) / self.h;
        self.previous_error = error;
        self.kp * error + self.integral + derivative
    }

    /// Runs the floor over `batch`, as `common::run` runs a controller.
    pub fn run(&mut self, batch: &[(Reference<T>, Measurement<T>)]) -> T {
        let mut sum = T::zero();
        for (reference, measured) in batch {
            sum += self.step(black_box(reference.position) - black_box(measured.position));
        }
        sum
    }
}

/// The `pid` crate with the full configuration's gains and limits (it has no filter and clamps
/// its integral instead of back-calculating).
pub fn pid_crate() -> pid::Pid<f64> {
    let mut pid = pid::Pid::new(0.0, 2.5);
    pid.p(2000.0, f64::INFINITY).i(2.0e5 * H, 1.5).d(20.0 / H, f64::INFINITY);
    pid
}

/// Runs the `pid` crate over `batch`.
pub fn run_pid_crate(pid: &mut pid::Pid<f64>, batch: &[(Reference<f64>, Measurement<f64>)]) -> f64 {
    let mut sum = 0.0;
    for (reference, measured) in batch {
        pid.setpoint(black_box(reference.position));
        sum += pid.next_control_output(black_box(measured.position)).output;
    }
    sum
}

/// Every feature a step can spend time on: filtered derivative, output and integrator limits,
/// back-calculation.
pub fn full_pid_config<T: Real>() -> PidConfig<T> {
    let real = nalgebra::convert::<f64, T>;
    PidConfig {
        derivative_filter: real(0.5e-3),
        output_limits: Limits::new(real(-2.0), real(2.5)).unwrap(),
        integrator_limits: Limits::symmetric(real(1.5)).unwrap(),
        anti_windup: AntiWindup::BackCalculation { tracking_gain: real(200.0) },
        ..plain_pid_config()
    }
}

/// The same gains without filter or limits: what the floor computes, plus the contract.
pub fn plain_pid_config<T: Real>() -> PidConfig<T> {
    let real = nalgebra::convert::<f64, T>;
    PidConfig::new(real(2000.0), real(2.0e5), real(20.0))
}

/// The reversed PID's direction source in the benches.
pub const REVERSAL: VelocitySource = VelocitySource::Command;
