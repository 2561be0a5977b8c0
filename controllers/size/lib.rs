//! One `ReversedPid<f32>` step, out of line, for `measure.sh` to measure on
//! `thumbv7em-none-eabihf`. The configuration is a value, so the step's code is the same for
//! every configuration: what is measured is everything a step can run (the plain path, the
//! general law and their out-of-line helpers).
#![no_std]

use stiction_controllers::{Controller, Measurement, Output, Reference, ReversedPid};

/// One step of the reversed PID, as a drive's control interrupt would call it.
#[inline(never)]
pub fn reversed_pid_step_f32(
    pid: &mut ReversedPid<f32>,
    reference: &Reference<f32>,
    measurement: &Measurement<f32>,
) -> Output<f32> {
    pid.step(reference, measurement)
}
