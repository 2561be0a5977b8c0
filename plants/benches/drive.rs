//! One control period of a drive with Stribeck friction: the paper's (ideal) drive, which is
//! the actuator, against each element of the real drive alone and all of them, sliding at about
//! 10 mm/s (a joint's speed on the paper's circle).

use std::hint::black_box;
use std::time::Duration;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use stiction_plants::{ActuatorConfig, Drive, DriveConfig, State, StribeckConfig};

fn drive(c: &mut Criterion) {
    let friction = StribeckConfig::paper(0.4).build().unwrap();
    let real = DriveConfig::<f64>::real();
    let paper = DriveConfig::paper();
    let configs = [
        ("paper", paper),
        ("coil", DriveConfig { coil: real.coil, ..paper }),
        ("transmission", DriveConfig { transmission: real.transmission, ..paper }),
        ("cogging", DriveConfig { cogging: real.cogging, ..paper }),
        ("real", real),
    ];
    for (name, config) in configs {
        let mut sliding = Drive::new(ActuatorConfig::paper(), config, friction).unwrap();
        sliding.reset(State { position: 0.0, velocity: 0.01 });
        c.bench_function(&format!("drive/sliding/{name}"), |b| {
            b.iter_batched_ref(
                || sliding.clone(),
                |drive| black_box(drive.step(black_box(0.6))),
                BatchSize::SmallInput,
            )
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500));
    targets = drive
}
criterion_main!(benches);
