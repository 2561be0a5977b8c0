//! Hunting: the stick-slip limit cycle of an axis with stiction under integral action, holding a
//! fixed setpoint.
//!
//! At a standstill the integrator winds up until the applied force passes the breakaway force
//! `F_s`; the axis breaks loose, slides against the lower level `F_c`, overshoots, sticks on the
//! other side, and the cycle repeats. This module predicts it for a mass with a static friction
//! map (Coulomb, or a Stribeck curve with `F_s > F_c`, plus viscous friction) under the
//! library's controllers, with the actuator's current limit:
//!
//! - [`StandstillPlant`]: the simulator's plant, advanced over a held force in closed form where
//!   the level is constant and integrated to rounding where the Stribeck curve makes the slip
//!   nonlinear; a stop sticks exactly as in the simulator.
//! - [`SampledLoop`] / [`analyse_sampled`]: the controller as the simulator runs it (its
//!   [`Servo`](crate::Servo)), holding its command over each period on that plant; the
//!   stick-to-stick return map is iterated until the sticking points repeat: an [`Orbit`] of
//!   one or several sticks per period, or settling.
//! - [`ContinuousLoop`]: the loop in continuous time (ideal derivative), whose return map from
//!   one sticking position to the next has the orbits as fixed points, with their stability.
//! - [`Grid`]: the regions over gains, bandwidth and `F_s / F_c`.

mod continuous;
pub mod grid;
mod ode;
mod orbit;
mod plant;
mod sampled;

pub use continuous::{ContinuousLoop, FixedPoint, Return};
pub use grid::{Grid, GridPoint};
pub use orbit::{MAX_RETURNS, Orbit, Outcome, Trace};
pub use plant::{HuntingError, StandstillPlant};
pub use sampled::{SampledLoop, analyse_sampled, run_sampled, simulate_standstill};

use stiction_controllers::Controller;

use crate::{Axis, SensingConfig};

/// The periods a standstill run lasts at most before it is judged ([`Outcome::Undecided`] if
/// it neither repeats nor settles): 200 s at 1 kHz.
pub const RUN_TICKS: usize = 200_000;

/// Every orbit an axis reaches from rest at the setpoint plus each of `offsets` (m), under a
/// fresh controller from `controller` each time, sampled at the actuator's period with the
/// simulator's sensing; the outcome of each start, in order.
///
/// # Errors
/// An invalid axis or sensing, or a friction model that is not a static map.
pub fn analyse<C: Controller<f64>>(
    axis: &Axis,
    sensing: &SensingConfig,
    mut controller: impl FnMut() -> C,
    setpoint: f64,
    offsets: &[f64],
) -> Result<Vec<Outcome>, HuntingError> {
    let plant = StandstillPlant::new(axis)?;
    let period = axis.actuator.period;
    offsets
        .iter()
        .map(|&offset| {
            analyse_sampled(
                &plant,
                controller(),
                sensing,
                period,
                setpoint,
                setpoint + offset,
                RUN_TICKS,
            )
        })
        .collect()
}

/// The distinct orbits among `outcomes`, the largest amplitude first: two with periods and
/// amplitudes within `1e-6` of each other are one, or within `2e-3` if either is
/// quasi-periodic (twice the steadiness such an orbit is accepted at, since its windows from
/// different starts sample it at different cycles).
#[must_use]
pub fn distinct_orbits(outcomes: &[Outcome]) -> Vec<Orbit> {
    let mut orbits: Vec<Orbit> = Vec::new();
    for orbit in outcomes.iter().filter_map(Outcome::orbit) {
        let same = |o: &Orbit| {
            let tolerance = if o.periodic && orbit.periodic { 1e-6 } else { 2e-3 };
            let close = |a: f64, b: f64| (a - b).abs() <= tolerance * a.abs().max(b.abs());
            close(o.amplitude, orbit.amplitude) && close(o.cycle_time(), orbit.cycle_time())
        };
        if !orbits.iter().any(same) {
            orbits.push(orbit.clone());
        }
    }
    orbits.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
    orbits
}

/// What a set of runs says of the axis: it hunts on the largest of the orbits they reach if any
/// does, settles if every run settles, and is undecided otherwise.
#[must_use]
pub fn verdict(outcomes: &[Outcome]) -> Outcome {
    match distinct_orbits(outcomes).into_iter().next() {
        Some(largest) => Outcome::Hunts(largest),
        None if outcomes.iter().all(|o| *o == Outcome::Settles) => Outcome::Settles,
        None => Outcome::Undecided,
    }
}

/// The starting offsets (m) the analysis tries by default: 1, 3 and 10 times the band a
/// proportional gain of `kp` (A/m) holds against the breakaway force, `F_s / (K_t K_P)`, and
/// the opposite side's 2 times.
#[must_use]
pub fn default_offsets(plant: &StandstillPlant, kp: f64) -> [f64; 4] {
    let band = plant.breakaway.max(plant.coulomb) / (plant.force_constant * kp);
    let band = if band.is_finite() && band > 0.0 { band } else { 1e-4 };
    [band, 3.0 * band, 10.0 * band, -2.0 * band]
}
