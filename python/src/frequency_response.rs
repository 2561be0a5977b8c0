//! The frequency response of one axis under its controller, measured as on a machine by the
//! simulation's sinestream, as numpy arrays (python-control takes them as an `FRD`).

use numpy::{AllowTypeChange, PyArray1, PyArrayLike1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use stiction::controllers::Controller;
use stiction::plants::ActuatorConfig;
use stiction::simulation::frequency_response::{
    FrequencyResponse, LoopUnderTest, Measured, Sinestream, sinestream,
};
use stiction::simulation::{Axis, SensingConfig};

use crate::convert::from_py;
use crate::errors::to_py;
use crate::friction;
use crate::simulate::{LawVisitor, sensing_of, with_law};

/// The sinestream of one law on the axis, one response per amplitude.
struct Stream<'a, 'py> {
    py: Python<'py>,
    axis: &'a Axis,
    sensing: &'a SensingConfig,
    stream: &'a Sinestream,
    measured: Measured,
}

impl LawVisitor for Stream<'_, '_> {
    type Output = Vec<FrequencyResponse>;

    fn visit<C: Controller<f64> + Clone + Send>(self, law: C) -> PyResult<Self::Output> {
        let Self { py, axis, sensing, stream, measured } = self;
        // The runs hold no Python object: other threads run meanwhile.
        py.detach(move || {
            let make = || {
                let mut law = law.clone();
                law.reset();
                LoopUnderTest::new(law, axis.build()?, sensing, 0.0, measured)
            };
            sinestream::<_, stiction::simulation::Error>(stream, make)
        })
        .map_err(to_py)
    }
}

/// The frequency response of `controller` (a `Pid`, `ReversedPid`, `SlotineLi` or
/// `Compensated`) regulating an axis (`actuator`, its configuration dict, with `friction`,
/// sensed by `sensing` in the drive train `drive` as in `simulate`) at rest at zero, by a sinestream injected at the plant's
/// input: each frequency of `frequencies_hz` (Hz, each moved to a whole number of samples a
/// period) settled for 10 periods and at least 0.5 s, then correlated over 10 periods, at each
/// amplitude of `amplitudes` (A). `measure` is `"open-loop"` (`L = C P`, minus the controller's
/// command over the current applied) or `"plant"` (`P`, the position read over the current, m/A).
///
/// Returns a list, one dict per amplitude: `amplitude_a`, and numpy arrays `frequency_hz`,
/// `response` (complex), `magnitude_db`, `phase_deg` (unwrapped), `coherence`, `distortion`
/// (the output's share not at the frequency); for the open loop `crossover_hz` and
/// `phase_margin_deg` (`None` without a crossing). With friction the responses differ from
/// amplitude to amplitude: that is the friction, not the estimate (within 0.5 dB and 3 degrees of
/// the exact response of a linear axis up to a third of the Nyquist frequency).
#[pyfunction]
#[pyo3(signature = (controller, friction, actuator, frequencies_hz, amplitudes, measure = "open-loop", sensing = None, drive = None))]
#[allow(clippy::too_many_arguments)] // the keyword arguments of a Python function
pub fn frequency_response<'py>(
    py: Python<'py>,
    controller: &Bound<'py, PyAny>,
    friction: &Bound<'py, PyAny>,
    actuator: &Bound<'py, PyAny>,
    frequencies_hz: PyArrayLike1<'py, f64, AllowTypeChange>,
    amplitudes: PyArrayLike1<'py, f64, AllowTypeChange>,
    measure: &str,
    sensing: Option<&Bound<'py, PyAny>>,
    drive: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyList>> {
    let measured = match measure {
        "open-loop" => Measured::OpenLoop,
        "plant" => Measured::Plant,
        other => {
            let message = format!("measure must be \"open-loop\" or \"plant\", got {other:?}");
            return Err(PyValueError::new_err(message));
        }
    };
    let actuator: ActuatorConfig<f64> = from_py(actuator)?;
    let drive = crate::drive::extract(drive)?;
    let axis = Axis { actuator, friction: friction::extract(friction)?, drive };
    let sensing = sensing_of(sensing)?;
    let stream = Sinestream {
        amplitudes: amplitudes.as_array().to_vec(),
        ..Sinestream::new(frequencies_hz.as_array().to_vec(), 0.0)
    };
    let visitor = Stream { py, axis: &axis, sensing: &sensing, stream: &stream, measured };
    let responses = with_law(controller, actuator.period, visitor)?;
    let list = PyList::empty(py);
    for response in &responses {
        list.append(response_dict(py, response, measured)?)?;
    }
    Ok(list)
}

/// One response as a dict of numpy arrays.
fn response_dict<'py>(
    py: Python<'py>,
    r: &FrequencyResponse,
    measured: Measured,
) -> PyResult<Bound<'py, PyDict>> {
    let column = |f: fn(&stiction::simulation::frequency_response::ResponsePoint) -> f64| {
        PyArray1::from_vec(py, r.points.iter().map(f).collect())
    };
    let dict = PyDict::new(py);
    dict.set_item("amplitude_a", r.amplitude)?;
    dict.set_item("frequency_hz", column(|p| p.frequency_hz))?;
    let response: Vec<numpy::Complex64> =
        r.points.iter().map(|p| numpy::Complex64::new(p.response.re, p.response.im)).collect();
    dict.set_item("response", PyArray1::from_vec(py, response))?;
    dict.set_item("magnitude_db", column(|p| p.magnitude_db()))?;
    dict.set_item("phase_deg", PyArray1::from_vec(py, r.unwrapped_phase_deg()))?;
    dict.set_item("coherence", column(|p| p.coherence))?;
    dict.set_item("distortion", column(|p| p.distortion.unwrap_or(f64::NAN)))?;
    let margins = r.margins().filter(|_| measured == Measured::OpenLoop);
    dict.set_item("crossover_hz", margins.map(|m| m.crossover_hz))?;
    dict.set_item("phase_margin_deg", margins.map(|m| m.phase_margin_deg))?;
    Ok(dict)
}
