//! The hand-written floor of `benches/axis.rs` simulates the same physics as [`simulate_axis`]:
//! its trajectory (position, velocity and command at every tick) is `simulate_axis`'s bit for
//! bit, so that the bench's ratio compares like with like.

#[path = "../benches/common/axis_baseline.rs"]
mod axis_baseline;

use axis_baseline::{Plant, State, positions, tabulate};
use stiction::controllers::Pid;
use stiction::simulation::{Axis, AxisRecord, simulate_axis};
use stiction::trajectories::Tabulated;

/// Each tick's state at its start and command, as bit patterns (so that `-0.0` and `0.0`
/// differ).
fn bits(position: f64, velocity: f64, command: f64) -> [u64; 3] {
    [position.to_bits(), velocity.to_bits(), command.to_bits()]
}

fn of_record(record: &AxisRecord) -> Vec<[u64; 3]> {
    record.samples.iter().map(|s| bits(s.position, s.velocity, s.command)).collect()
}

fn of_floor<const RECIPROCAL: bool>(plant: &Plant, reference: &[f64]) -> Vec<[u64; 3]> {
    let mut ticks = Vec::with_capacity(reference.len());
    axis_baseline::run::<RECIPROCAL>(plant, reference, |k, s: State, command| {
        assert_eq!(k, ticks.len());
        ticks.push(bits(s.position, s.velocity, command));
    });
    ticks
}

/// The bench's 1 s and a 3 s run.
#[test]
fn the_floor_is_simulate_axis_bit_for_bit() {
    let (axis, pid, sensing, sine) = axis_baseline::simulate_speed_loop();
    let h = axis.actuator.period.seconds();
    let plant = Plant::of(&axis, &pid);
    for duration in [1.0, 3.0] {
        let samples = tabulate(&sine, h, duration);
        let table = Tabulated::new(h, &samples).unwrap();
        let controller = Pid::new(pid, axis.actuator.period).unwrap();
        let record = simulate_axis(&axis, &sensing, controller, &table, duration).unwrap();
        assert_eq!(record.samples.len(), samples.len());
        let expected = of_record(&record);
        // Along the sine itself: the same numbers (the table holds its samples).
        let controller = Pid::new(pid, axis.actuator.period).unwrap();
        let along_sine = simulate_axis(&axis, &sensing, controller, &sine, duration).unwrap();
        assert_eq!(of_record(&along_sine), expected);

        let floor = of_floor::<false>(&plant, &positions(&samples));
        assert_eq!(floor.len(), expected.len());
        for (k, (a, b)) in floor.iter().zip(&expected).enumerate() {
            assert_eq!(a, b, "tick {k}: floor {a:?}, simulate_axis {b:?} (bits)");
        }

        // The run sticks: some tick starts at rest after one that was moving (so the floor's
        // stops and breakaways are compared too).
        let stops =
            record.samples.windows(2).filter(|w| w[0].velocity != 0.0 && w[1].velocity == 0.0);
        let stops = stops.count();
        assert!(stops >= 1, "no stick over {duration} s");
        let error = record.tracking(0.0);
        assert!(error.max > 1e-6 && error.max < 0.5e-3, "{error:?}");
    }
}

/// The comparison sees a difference of physics: one more sub-step per period, or the Stribeck
/// ratio by a reciprocal (the bench's labelled variant), and the trajectories part.
#[test]
fn a_different_floor_is_told_apart() {
    let (axis, pid, sensing, sine) = axis_baseline::simulate_speed_loop();
    let h = axis.actuator.period.seconds();
    let samples = tabulate(&sine, h, 1.0);
    let table = Tabulated::new(h, &samples).unwrap();
    let record =
        simulate_axis(&axis, &sensing, Pid::new(pid, axis.actuator.period).unwrap(), &table, 1.0)
            .unwrap();
    let expected = of_record(&record);
    let eleven = Axis {
        actuator: stiction::plants::ActuatorConfig { substeps: 11, ..axis.actuator },
        ..axis
    };
    assert_ne!(of_floor::<false>(&Plant::of(&eleven, &pid), &positions(&samples)), expected);
    let reciprocal = of_floor::<true>(&Plant::of(&axis, &pid), &positions(&samples));
    assert_ne!(reciprocal, expected);
}
