//! The input batch every controller bench runs over.

use std::hint::black_box;

use stiction_controllers::{Controller, Measurement, Period, Real, Reference};

/// Samples per batch.
pub const SAMPLES: usize = 1024;
/// Sample time, s.
pub const H: f64 = 1e-3;

/// A 1 Hz sine reference of 1.5 mm and a measurement lagging it by 2 ms with a small offset,
/// computed in `f64` and rounded to `T`.
pub fn batch<T: Real>() -> Vec<(Reference<T>, Measurement<T>)> {
    let real = nalgebra::convert::<f64, T>;
    (0..SAMPLES)
        .map(|k| {
            let w = 2.0 * std::f64::consts::PI;
            let t = k as f64 * H;
            let lag = t - 2e-3;
            let reference = Reference::new(
                real(1.5e-3 * (w * t).sin()),
                real(1.5e-3 * w * (w * t).cos()),
                real(-1.5e-3 * w * w * (w * t).sin()),
            );
            let measured = Measurement::new(
                real(1.5e-3 * (w * lag).sin() + 1e-6),
                real(1.5e-3 * w * (w * lag).cos()),
            );
            (reference, measured)
        })
        .collect()
}

/// The period every bench's law is built for: [`H`].
pub fn period<T: Real>() -> Period<T> {
    Period::new(nalgebra::convert(H)).unwrap()
}

/// Steps `law` through `batch`; the summed commands keep the work observable.
pub fn run<T: Real, C: Controller<T>>(law: &mut C, batch: &[(Reference<T>, Measurement<T>)]) -> T {
    let mut sum = T::zero();
    for (reference, measured) in batch {
        sum += law.step(black_box(reference), black_box(measured)).command;
    }
    sum
}
