//! One sample of every generator, and one push and one fine sample of every interpolator.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{SVector, Vector3};
use stiction_trajectories::{
    CatmullRomInterpolator, Circle, FineInterpolator, HermiteInterpolator, LinearInterpolator,
    MotionLimits, Polynomial, Profile, Reversals, Sample, Sequence, Shape, Sine, Synchronized,
    Trajectory,
};

fn sample<Tr: Trajectory<Scalar = f64>>(c: &mut Criterion, name: &str, trajectory: &Tr, t: f64) {
    c.bench_function(name, |b| b.iter(|| black_box(trajectory).sample(black_box(t))));
}

fn generators(c: &mut Criterion) {
    let sine = Sine::builder(1e-3, 1.0).build().unwrap();
    let circle = Circle::builder(Vector3::new(0.0, 0.0, 0.04), 1.5e-3, 2.0).build().unwrap();
    let cubic = Polynomial::cubic(0.0, 0.0, 1e-3, 0.0, 0.5).unwrap();
    let rest = Sample::rest;
    let quintic = Polynomial::quintic(rest(0.0), rest(1e-3), 0.5).unwrap();
    let minimum_jerk = Polynomial::minimum_jerk(0.0, 1e-3, 0.5).unwrap();
    let limits = MotionLimits::new(0.05, 2.0);
    let trapezoid = Profile::new(0.0, 1e-2, limits).unwrap();
    let s_curve = Profile::new(0.0, 1e-2, limits.with_jerk(200.0)).unwrap();
    let sync = Synchronized::new(
        SVector::<f64, 6>::zeros(),
        SVector::from_fn(|i, _| 1e-3 * i as f64),
        [limits.with_jerk(200.0); 6],
    )
    .unwrap();
    let sequence: Sequence<Vector3<f64>, 8> = Sequence::new(Vector3::zeros())
        .and_then(|s| s.move_to(Vector3::new(1e-3, 0.0, 0.0), Shape::MinimumJerk { duration: 0.5 }))
        .and_then(|s| s.dwell(0.25))
        .and_then(|s| s.move_to(Vector3::zeros(), Shape::Limited(limits.with_jerk(200.0))))
        .and_then(|s| s.dwell(0.25))
        .unwrap();

    // Times inside the interesting part of each (the ramp, a jerk phase, mid-sequence).
    sample(c, "sample/sine", &sine, 0.3);
    sample(c, "sample/circle", &circle, 0.7);
    sample(c, "sample/cubic", &cubic, 0.2);
    sample(c, "sample/quintic", &quintic, 0.2);
    sample(c, "sample/minimum_jerk", &minimum_jerk, 0.3);
    sample(c, "sample/trapezoid", &trapezoid, 0.01);
    sample(c, "sample/s_curve", &s_curve, 0.01);
    sample(c, "sample/synchronized_6", &sync, 0.05);
    sample(c, "sample/sequence", &sequence, 0.9);
    c.bench_function("reversals/circle_x_10_revolutions", |b| {
        b.iter(|| black_box(&circle).reversals(0, 0.0, black_box(20.0)).count())
    });
}

fn interpolators(c: &mut Criterion) {
    let h = 0.008;
    let q = SVector::<f64, 6>::from_fn(|i, _| 1e-4 * i as f64);
    let mut linear = LinearInterpolator::new(h, SVector::<f64, 6>::zeros()).unwrap();
    let mut catmull_rom = CatmullRomInterpolator::new(h, SVector::<f64, 6>::zeros()).unwrap();
    let mut hermite = HermiteInterpolator::new(h, SVector::<f64, 6>::zeros()).unwrap();
    c.bench_function("interpolate_6/linear_push", |b| b.iter(|| linear.push(black_box(q))));
    c.bench_function("interpolate_6/catmull_rom_push", |b| {
        b.iter(|| catmull_rom.push(black_box(q)))
    });
    c.bench_function("interpolate_6/hermite_push", |b| {
        b.iter(|| hermite.push(black_box(q), black_box(q)))
    });
    c.bench_function("interpolate_6/linear_sample", |b| {
        b.iter(|| black_box(&linear).sample(black_box(0.375)))
    });
    c.bench_function("interpolate_6/catmull_rom_sample", |b| {
        b.iter(|| black_box(&catmull_rom).sample(black_box(0.375)))
    });
    c.bench_function("interpolate_6/hermite_sample", |b| {
        b.iter(|| black_box(&hermite).sample(black_box(0.375)))
    });
}

fn config() -> Criterion {
    Criterion::default()
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500))
}

criterion_group! {
    name = benches;
    config = config();
    targets = generators, interpolators
}
criterion_main!(benches);
