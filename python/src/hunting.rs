//! The hunting analysis from Python (`stiction::simulation::hunting`): whether an axis holding a
//! setpoint hunts, the stick-slip limit cycle of integral action and stiction, as the `hunting`
//! example's `--json` prints it.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use stiction::controllers::{Controller, Gains};
use stiction::plants::{ActuatorConfig, DriveConfig};
use stiction::simulation::hunting::{
    self as analysis, ContinuousLoop, HuntingError, Orbit, Outcome, StandstillPlant,
};
use stiction::simulation::{Axis, SensingConfig};

use crate::compensation::PyCompensated;
use crate::controller::{Law, PyPid};
use crate::convert::from_py;
use crate::dwell::PyDwellReversedPid;
use crate::errors::{invalid, to_py};
use crate::friction;
use crate::simulate::{LawVisitor, sensing_of, with_law};

/// The Python exception of a hunting error: a bad parameter, or a friction model that is no
/// static map (a `ConfigError` naming `friction`).
fn error(e: HuntingError) -> PyErr {
    match e {
        HuntingError::Config(e) => to_py(e),
        HuntingError::Friction(name) => invalid(
            "friction",
            format!("the hunting analysis needs a static map (coulomb or stribeck), not {name}"),
        ),
    }
}

/// The gains of the PID `controller` is (or wraps), if any.
fn gains_of(controller: &Bound<'_, PyAny>) -> Option<Gains<f64>> {
    if let Ok(pid) = controller.cast::<PyPid>() {
        Some(pid.borrow().gains())
    } else if let Ok(law) = controller.cast::<PyDwellReversedPid>() {
        Some(law.borrow().0.config().pid.gains)
    } else {
        controller.cast::<PyCompensated>().ok().map(|c| c.borrow().gains(controller.py()))
    }
}

/// The distinct orbits of the sampled loop from each start, and how many runs decided nothing.
struct Sampled<'a> {
    py: Python<'a>,
    axis: &'a Axis,
    sensing: &'a SensingConfig,
    starts: &'a [f64],
}

impl LawVisitor for Sampled<'_> {
    type Output = (Vec<Orbit>, usize);
    fn visit<C: Controller<f64> + Clone + Send>(self, law: C) -> PyResult<Self::Output> {
        let (axis, sensing, starts) = (self.axis, self.sensing, self.starts);
        // The runs hold no Python object: other threads run meanwhile.
        let outcomes = self
            .py
            .detach(move || analysis::analyse(axis, sensing, || law.clone(), 0.0, starts))
            .map_err(error)?;
        let undecided = outcomes.iter().filter(|o| **o == Outcome::Undecided).count();
        Ok((analysis::distinct_orbits(&outcomes), undecided))
    }
}

/// The continuous loop's cycles between a thousandth of the smallest and ten times the largest
/// start, largest first (as the `hunting` example's `--continuous`).
fn continuous_orbits(plant: &StandstillPlant, gains: Gains<f64>, starts: &[f64]) -> Vec<Orbit> {
    let size = |f: fn(f64, f64) -> f64, x0| starts.iter().map(|x| x.abs()).fold(x0, f);
    let (low, high) = (size(f64::min, f64::INFINITY), size(f64::max, 0.0));
    if !(low > 0.0 && high.is_finite()) {
        return Vec::new();
    }
    let lp = ContinuousLoop { plant: *plant, gains };
    let mut orbits: Vec<Orbit> =
        lp.fixed_points(1e-3 * low, 10.0 * high).into_iter().map(|f| f.orbit).collect();
    orbits.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
    orbits
}

/// The summary dict of `orbits`: the `hunting` example's JSON.
fn summary<'py>(
    py: Python<'py>,
    orbits: &[Orbit],
    undecided: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let largest = orbits.iter().find(|o| o.stable);
    let dict = PyDict::new(py);
    dict.set_item("hunts", largest.is_some())?;
    dict.set_item("amplitude_m", largest.map(|o| o.amplitude))?;
    dict.set_item("period_s", largest.map(|o| o.period))?;
    dict.set_item("stick_fraction", largest.map(|o| o.stick_fraction))?;
    let rows = orbits
        .iter()
        .map(|o| {
            let row = PyDict::new(py);
            row.set_item("amplitude_m", o.amplitude)?;
            row.set_item("center_m", o.center)?;
            row.set_item("period_s", o.period)?;
            row.set_item("stick_fraction", o.stick_fraction)?;
            row.set_item("sticks_per_period", o.returns)?;
            row.set_item("periodic", o.periodic)?;
            row.set_item("stable", o.stable)?;
            Ok(row)
        })
        .collect::<PyResult<Vec<_>>>()?;
    dict.set_item("orbits", rows)?;
    dict.set_item("undecided_runs", undecided)?;
    Ok(dict)
}

/// Whether the axis (`actuator`, its configuration dict, with `friction`, a `Coulomb` or
/// `Stribeck` map) hunts holding a setpoint under `controller` (a `Pid`, `ReversedPid`,
/// `SlotineLi` or `Compensated`), from rest at each of `starts_m` (m off the setpoint; by
/// default 1, 3, 10 and -2 times the band the proportional gain holds against the breakaway
/// force, which needs a PID), sampled at the actuator's period through `sensing` (as
/// `simulate` takes it), or with `continuous=True` in continuous time (a PID's gains, ideal
/// derivative). The `hunting` example's JSON as a dict: `hunts`, `amplitude_m` (half the
/// peak-to-peak position of the stable orbit with the largest amplitude), `period_s`,
/// `stick_fraction` (`None` where it does not hunt), `orbits` (each: `amplitude_m`,
/// `center_m`, `period_s`, `stick_fraction`, `sticks_per_period`, `periodic`, `stable`),
/// `undecided_runs`.
#[pyfunction]
#[pyo3(signature = (controller, friction, actuator, starts_m = None, continuous = false, sensing = None))]
pub fn hunting<'py>(
    py: Python<'py>,
    controller: &Bound<'py, PyAny>,
    friction: &Bound<'py, PyAny>,
    actuator: &Bound<'py, PyAny>,
    starts_m: Option<Vec<f64>>,
    continuous: bool,
    sensing: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let actuator: ActuatorConfig<f64> = from_py(actuator)?;
    // The analysis holds a rigid axis on an ideal current source: it refuses a drive train.
    let axis =
        Axis { actuator, friction: friction::extract(friction)?, drive: DriveConfig::paper() };
    let sensing = sensing_of(sensing)?;
    let plant = StandstillPlant::new(&axis).map_err(error)?;
    let gains = gains_of(controller);
    let starts = match (starts_m, gains) {
        (Some(starts), _) => {
            if let Some(i) = starts.iter().position(|x| !x.is_finite()) {
                return Err(invalid(&format!("starts_m[{i}]"), "must be finite"));
            }
            starts
        }
        (None, Some(gains)) => analysis::default_offsets(&plant, gains.kp).to_vec(),
        (None, None) => {
            return Err(PyValueError::new_err(
                "starts_m is needed for a controller without a PID (the default starts are \
                 proportional bands)",
            ));
        }
    };
    if continuous {
        let is_plain =
            controller.cast::<PyPid>().is_ok_and(|pid| matches!(pid.borrow().law, Law::Plain(_)));
        let (Some(gains), true) = (gains, is_plain) else {
            return Err(PyValueError::new_err(
                "the continuous-time analysis is the PID's: controller must be a Pid",
            ));
        };
        let orbits = py.detach(|| continuous_orbits(&plant, gains, &starts));
        return summary(py, &orbits, 0);
    }
    let visitor = Sampled { py, axis: &axis, sensing: &sensing, starts: &starts };
    let (orbits, undecided) = with_law(controller, actuator.period, visitor)?;
    summary(py, &orbits, undecided)
}
