//! End to end (issue 12): the identification experiment recorded on the built-in plant with
//! known parameters, written to CSV and read back, identified; a sum of sines likewise; and the
//! circle's ratios with gains from the identified plant.

use stiction::MeasuredLog;
use stiction::design::PolePlacement;
use stiction::identification::{AxisSimulation, Experiment, ExperimentConfig, STIFF_BANDWIDTH};
use stiction::plants::identify::{Estimate, IdentifyConfig, Log, Report, identify};
use stiction::plants::{ActuatorConfig, PositionSensorConfig, StribeckConfig};

const FORCE_CONSTANT: f64 = 0.8;
const MASS: f64 = 0.044;

fn truth() -> StribeckConfig<f64> {
    StribeckConfig {
        coulomb: 0.4,
        stiction: 0.6,
        stribeck_velocity: 1e-3,
        exponent: 2.0,
        viscous: 2.0,
    }
}

fn short() -> ExperimentConfig {
    ExperimentConfig {
        start: -0.5e-3,
        stroke: 1e-3,
        min_speed: 3e-4,
        max_speed: 2e-2,
        speeds: 8,
        acceleration: 5.0,
        dwell: 0.2,
        ramp_rate: 1.0,
        ramp_peak: 1.2,
        breakaway_travel: 20e-6,
    }
}

fn record(sensor: PositionSensorConfig<f64>) -> MeasuredLog {
    let simulation =
        AxisSimulation::stiff(ActuatorConfig::paper(), truth().build().unwrap().into(), sensor)
            .unwrap();
    let log = simulation.record_experiment(&Experiment::new(short()).unwrap()).unwrap();
    let mut text = Vec::new();
    log.write_csv(&mut text).unwrap();
    MeasuredLog::read(text.as_slice(), 2).unwrap()
}

fn rel(e: Option<Estimate>, t: f64) -> f64 {
    e.map_or(f64::NAN, |e| (e.value - t) / t)
}

fn print(report: &Report) {
    use stiction::plants::identify::Direction;
    let f = truth();
    println!("mass {:.4}", rel(Some(report.mass), MASS));
    for d in Direction::BOTH {
        println!(
            "{d:?} coulomb {:.4} viscous {:.4} stiction {:.4} breakaway {:.4}",
            rel(report.coulomb.get(d), f.coulomb),
            rel(report.viscous.get(d), f.viscous),
            rel(report.stiction.get(d), f.stiction),
            rel(report.breakaway.get(d), f.stiction)
        );
    }
    println!(
        "v_s {:.4} {:?} exponent {:.4} {:?}",
        rel(report.stribeck_velocity, f.stribeck_velocity),
        report.stribeck_velocity,
        rel(report.exponent, f.exponent),
        report.exponent
    );
    println!("{:?}", report.samples);
    println!("{:?}", report.warnings);
}

#[test]
fn explore() {
    let design = PolePlacement::of(
        &{
            let mut a = ActuatorConfig::paper();
            a.period = stiction::controllers::Period::new(1e-4).unwrap();
            a
        },
        STIFF_BANDWIDTH,
    )
    .unwrap();
    println!(
        "warnings {:?} radius {}",
        design.warnings(Some(1e-4)),
        design.sampled(Some(1e-4)).spectral_radius()
    );
    let coarse =
        PositionSensorConfig { resolution: 5e-6, noise_std: 1e-6, delayed: false, seed: 3 };
    for sensor in [PositionSensorConfig::ideal(), coarse] {
        let t = std::time::Instant::now();
        let log = record(sensor);
        println!("recorded {} rows in {:?}", log.rows(), t.elapsed());
        let c = log.columns();
        for window in [31usize, 101, 311, 601] {
            let mut config = IdentifyConfig::for_period(FORCE_CONSTANT, 1e-4);
            config.window = window;
            let l =
                Log { time: &c.time, position: &c.position, current: &c.current, velocity: None };
            let t = std::time::Instant::now();
            let report = identify(&l, &config).unwrap();
            println!("window {window} in {:?}", t.elapsed());
            print(&report);
        }
    }
}
