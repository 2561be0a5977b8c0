//! The coverage suite of the standard errors: simulated logs of random axes, excitations,
//! sensors and sample rates, identified, and for every parameter the report does not warn of,
//! whether the truth lies within two and three reported standard errors. Shared by the fast
//! subset (`tests/coverage.rs`) and the full suite (`examples/coverage.rs`).

use rand_distr::{Distribution, Uniform};
use rand_pcg::Pcg64;
use rand_pcg::rand_core::SeedableRng;
use stiction_identification::{
    AxisSimulation, Direction, Estimate, Experiment, ExperimentConfig, IdentifyConfig, Report,
    SumOfSines, WarningKind, identify,
};
use stiction_plants::{ActuatorConfig, Period, PositionSensorConfig, StribeckConfig};
use stiction_simulation::design::PolePlacement;

/// The parameters the table counts, in its order.
pub const PARAMETERS: [&str; 9] = [
    "mass",
    "coulomb_positive",
    "coulomb_negative",
    "viscous_positive",
    "viscous_negative",
    "breakaway_positive",
    "breakaway_negative",
    "stribeck_velocity",
    "exponent",
];

/// How a log is excited.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Excitation {
    /// The identification experiment (ramps to breakaway, constant-speed moves both ways).
    Experiment,
    /// A sum of three sines, under the PID.
    Sines,
}

/// One log of the suite: the truth, the excitation, the sensor, the rate and the loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    pub mass_kg: f64,
    pub friction: StribeckConfig<f64>,
    pub excitation: Excitation,
    pub sensor: PositionSensorConfig<f64>,
    pub rate_hz: f64,
    /// The loop's pole-placement bandwidth, rad/s.
    pub bandwidth: f64,
}

/// The force constant of every axis, N/A.
const FORCE_CONSTANT: f64 = 0.8;

impl Case {
    /// Log `seed` of the suite: mass 0.02-0.5 kg, Coulomb 0.05-2 N, `F_s / F_c` 1-2 (at least
    /// 1.05, so that there is a curve), `v_s` 0.3-5 mm/s (log-uniform), exponent 0.5-2.5,
    /// viscous 0-5 N s/m; sensors from ideal to 5 um steps with noise up to 1 um; 1, 5 or 20 kHz,
    /// the loop's bandwidth 0.7-1.3 of 20, 100 or 250 Hz.
    #[must_use]
    pub fn new(seed: u64) -> Self {
        let mut rng = Pcg64::seed_from_u64(seed);
        let mut uniform = |a: f64, b: f64| Uniform::new(a, b).expect("a < b").sample(&mut rng);
        let coulomb = uniform(0.05, 2.0);
        let friction = StribeckConfig {
            coulomb,
            stiction: coulomb * uniform(1.05, 2.0),
            stribeck_velocity: (uniform(0.3e-3f64.ln(), 5e-3f64.ln())).exp(),
            exponent: uniform(0.5, 2.5),
            viscous: uniform(0.0, 5.0),
        };
        let mass_kg = uniform(0.02, 0.5);
        let excitation =
            if uniform(0.0, 1.0) < 0.5 { Excitation::Experiment } else { Excitation::Sines };
        let resolution: f64 = [0.0, 1e-7, 1e-6, 5e-6][(uniform(0.0, 4.0) as usize).min(3)];
        let noise_std =
            if uniform(0.0, 1.0) < 0.3 { 0.0 } else { uniform(0.0, resolution.clamp(2e-7, 1e-6)) };
        let sensor = PositionSensorConfig { resolution, noise_std, delayed: false, seed };
        let (rate_hz, hz) =
            [(1e3, 20.0), (5e3, 100.0), (2e4, 250.0)][(uniform(0.0, 3.0) as usize).min(2)];
        let bandwidth = 2.0 * std::f64::consts::PI * hz * uniform(0.7, 1.3);
        Self { mass_kg, friction, excitation, sensor, rate_hz, bandwidth }
    }

    /// The log of this case, identified (an error, counted apart, when the recording or the
    /// identification fails).
    pub fn identified(&self) -> Result<Report, String> {
        let f = self.friction;
        let actuator = ActuatorConfig {
            mass: self.mass_kg,
            force_constant: FORCE_CONSTANT,
            current_limit: (4.0 * f.stiction / FORCE_CONSTANT).max(3.0),
            period: Period::new(1.0 / self.rate_hz).map_err(|e| e.to_string())?,
            substeps: 10,
            ..ActuatorConfig::paper()
        };
        let design = PolePlacement::of(&actuator, self.bandwidth).map_err(|e| e.to_string())?;
        let friction = f.build().map_err(|e| e.to_string())?.into();
        let simulation = AxisSimulation::new(actuator, friction, self.sensor, &design);
        let log = match self.excitation {
            Excitation::Experiment => {
                let experiment = Experiment::new(ExperimentConfig {
                    speeds: 6,
                    ramp_rate: 2.0 * f.stiction / FORCE_CONSTANT,
                    ramp_peak: 1.5 * f.stiction / FORCE_CONSTANT,
                    ..ExperimentConfig::stiff_axis()
                })
                .map_err(|e| e.to_string())?;
                simulation.record_experiment(&experiment)
            }
            Excitation::Sines => simulation.record(&SumOfSines::paper_axis(), 8.0),
        }
        .map_err(|e| format!("recording: {e}"))?;
        let view = stiction_identification::Log { velocity: None, ..log.view() };
        identify(&view, &IdentifyConfig::for_period(FORCE_CONSTANT, log.median_period()))
            .map_err(|e| format!("identify: {e}"))
    }

    /// The truth of parameter `name` (of [`PARAMETERS`]).
    #[must_use]
    pub fn truth(&self, name: &str) -> f64 {
        let f = self.friction;
        match name {
            "mass" => self.mass_kg,
            "coulomb_positive" | "coulomb_negative" => f.coulomb,
            "viscous_positive" | "viscous_negative" => f.viscous,
            "breakaway_positive" | "breakaway_negative" => f.stiction,
            "stribeck_velocity" => f.stribeck_velocity,
            "exponent" => f.exponent,
            other => panic!("no parameter {other}"),
        }
    }
}

/// The report's estimate of parameter `name`, if it has one.
#[must_use]
pub fn estimate(report: &Report, name: &str) -> Option<Estimate> {
    let (p, n) = (Direction::Positive, Direction::Negative);
    match name {
        "mass" => Some(report.mass),
        "coulomb_positive" => report.coulomb.get(p),
        "coulomb_negative" => report.coulomb.get(n),
        "viscous_positive" => report.viscous.get(p),
        "viscous_negative" => report.viscous.get(n),
        "breakaway_positive" => report.breakaway.get(p),
        "breakaway_negative" => report.breakaway.get(n),
        "stribeck_velocity" => report.stribeck_velocity,
        "exponent" => report.exponent,
        _ => None,
    }
}

/// Whether the report warns of `name` for anything but an asymmetry (which says the directions
/// differ, not that the estimate is uncertain).
#[must_use]
pub fn flagged(report: &Report, name: &str) -> bool {
    report
        .warnings
        .iter()
        .any(|w| w.parameter == name && !matches!(w.kind, WarningKind::Asymmetric { .. }))
}

/// One parameter's row of the table.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Row {
    /// Logs identified.
    pub logs: usize,
    /// Of those, the logs whose report warns of the parameter or has no estimate of it.
    pub flagged: usize,
    /// Unflagged logs whose truth is within two reported standard errors.
    pub within_2: usize,
    /// ... within three.
    pub within_3: usize,
}

impl Row {
    /// Unflagged logs.
    #[must_use]
    pub fn unflagged(&self) -> usize {
        self.logs - self.flagged
    }

    /// The fraction of unflagged logs `within` (a count of them) standard errors (1 when none is
    /// unflagged).
    #[must_use]
    pub fn fraction(&self, within: usize) -> f64 {
        if self.unflagged() == 0 { 1.0 } else { within as f64 / self.unflagged() as f64 }
    }
}

/// The table over `seeds` (in parallel: each log is seeded by its number, so the counts do not
/// depend on the order): one row per parameter of [`PARAMETERS`], and the logs whose recording
/// or identification failed.
#[must_use]
pub fn table(seeds: std::ops::Range<u64>) -> ([Row; 9], usize) {
    use rayon::prelude::*;
    let outcomes: Vec<Option<[Option<f64>; 9]>> = seeds
        .into_par_iter()
        .map(|seed| {
            let case = Case::new(seed);
            let report = case.identified().ok()?;
            Some(PARAMETERS.map(|name| {
                let e = estimate(&report, name).filter(|_| !flagged(&report, name))?;
                Some((e.value - case.truth(name)).abs() / e.std_error)
            }))
        })
        .collect();
    let mut rows = [Row::default(); 9];
    let mut failed = 0;
    for outcome in outcomes {
        let Some(distances) = outcome else {
            failed += 1;
            continue;
        };
        for (row, distance) in rows.iter_mut().zip(distances) {
            row.logs += 1;
            match distance {
                None => row.flagged += 1,
                Some(z) => {
                    row.within_2 += usize::from(z <= 2.0);
                    row.within_3 += usize::from(z <= 3.0);
                }
            }
        }
    }
    (rows, failed)
}

/// The table as the example prints it (and the README shows it): a Markdown table, then the
/// failed logs.
#[must_use]
pub fn render(rows: &[Row; 9], failed: usize) -> Vec<String> {
    let mut lines = vec![
        "| parameter | logs | flagged | within 2 se | within 3 se |".to_owned(),
        "| --- | ---: | ---: | ---: | ---: |".to_owned(),
    ];
    for (name, row) in PARAMETERS.iter().zip(rows) {
        // No unflagged log: nothing to count.
        let percent = |within: usize| {
            if row.unflagged() == 0 {
                "-".to_owned()
            } else {
                format!("{:.1} %", 100.0 * row.fraction(within))
            }
        };
        lines.push(format!(
            "| `{name}` | {} | {} | {} | {} |",
            row.logs,
            row.flagged,
            percent(row.within_2),
            percent(row.within_3)
        ));
    }
    lines.push(String::new());
    lines.push(format!("Logs refused (too little fast sliding, or a recording error): {failed}."));
    lines
}
