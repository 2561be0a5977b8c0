//! The hunting analysis of a grid: the paper's axis (its Stribeck map, `v_s = 1 mm/s`) under
//! the pole-placement PID at 10 bandwidths from 5 to 50 Hz times 10 ratios `F_s / F_c` from 1
//! to 3, each point judged from the four default starts ([`Grid::run`], the points in parallel):
//! 100 points, so that the time per thousand is ten times criterion's. Throughput is in grid
//! points per second.
//!
//! `cargo bench --bench hunting`

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use stiction::Setup;
use stiction::simulation::hunting::Grid;

fn grid(c: &mut Criterion) {
    let setup = Setup::paper();
    let (axis, sensing) = (setup.axis(), setup.sensing());
    let two_pi = 2.0 * std::f64::consts::PI;
    let bandwidths: Vec<f64> =
        (0..10).map(|j| two_pi * 5.0 * 10f64.powf(f64::from(j) / 9.0)).collect();
    let ratios: Vec<f64> = (0..10).map(|i| 1.0 + 2.0 * f64::from(i) / 9.0).collect();
    let mut group = c.benchmark_group("hunting");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(20))
        .warm_up_time(Duration::from_secs(1))
        .throughput(Throughput::Elements((bandwidths.len() * ratios.len()) as u64));
    group.bench_function("grid_100_points", |b| {
        b.iter(|| {
            let grid = Grid::run(&axis, &sensing, black_box(&bandwidths), &[1.0], &ratios);
            black_box(grid.expect("a valid grid"))
        });
    });
    group.finish();
}

criterion_group!(benches, grid);
criterion_main!(benches);
