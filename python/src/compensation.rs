//! The Slotine-Li adaptive law and the friction compensators added to a PID: built from their
//! configurations for a period (a compensator for its controller's), stepped one sample at a
//! time from Python, or handed whole to `simulate` (which builds them again for its loop's
//! period).

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use stiction::controllers::{
    AnyCompensator, Compensated, Compensator, Controller, DisturbanceObserver,
    DisturbanceObserverConfig, Dither, DitherConfig, FeedforwardConfig, FrictionFeedforward,
    Limits, LuGreObserver, LuGreObserverConfig, Measurement, Period, Reference, SlotineLi,
    SlotineLiConfig,
};

use crate::controller::{Law, PyPid, law_methods, step};
use crate::convert::{from_args, from_py, to_py};
use crate::errors::from_config;

/// The Slotine-Li adaptive friction compensation (the paper's Eqs. 2 and 8): a PD on the
/// sliding variable `phi = e' + lambda e`, the inertia feed-forward and an adapted friction
/// estimate times the direction's sign. Built from its configuration (`mass_a_s2_per_m`,
/// `kd_a_s_per_m`, `lambda_per_s`, `gamma_a_per_m`, `initial_estimate_a`, `velocity`,
/// `hysteresis_m_s`, optional `sign`, `projection_a`, `leakage_per_s`, `dead_zone_m_s`,
/// `output_limits_a`; see `design(...)["slotine_li"]`), for the period `period_s` (s).
#[pyclass(module = "stiction", name = "SlotineLi")]
#[derive(Clone)]
pub struct PySlotineLi(pub SlotineLi<f64>);

law_methods!(
    PySlotineLi,
    SlotineLi,
    SlotineLiConfig,
    "One control period, as `Pid.step`: the references (m, m/s, m/s²) and the measured
position (m) and velocity (m/s); returns `command` and its terms (A): the PD on the sliding
variable as `proportional` and `derivative`, the friction estimate times the sign as
`integral`, the inertia feed-forward as `feedforward`.",
    {
        /// The friction estimate `delta` (A).
        #[getter]
        fn estimate(&self) -> f64 {
            self.0.estimate()
        }
    }
);

/// Declares the Python class of a compensator: its configuration (validated as the Rust one),
/// `to_dict`, pickling through the dict and equality; the compensator itself is built for its
/// controller's period, and keeps its state, in a `Compensated`.
macro_rules! compensator_class {
    ($class:ident, $name:literal, $config:ident, $doc:literal) => {
        #[doc = $doc]
        #[pyclass(module = "stiction", name = $name, frozen, eq)]
        #[derive(Clone, PartialEq)]
        pub struct $class(pub $config<f64>);

        #[pymethods]
        impl $class {
            /// Builds the compensator from a dict or keywords (the configuration file's keys).
            #[new]
            #[pyo3(signature = (config = None, **kwargs))]
            fn new(
                config: Option<&Bound<'_, PyAny>>,
                kwargs: Option<&Bound<'_, PyDict>>,
            ) -> PyResult<Self> {
                let config: $config<f64> = from_args(config, kwargs)?;
                config.validate().map(Self).map_err(from_config)
            }

            /// The configuration as a dict, as in a configuration file.
            fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                to_py(py, &self.0)
            }

            /// Pickles as the class called with its dict.
            fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
                let dict = slf.get().to_dict(slf.py())?;
                (slf.get_type(), (dict,)).into_pyobject(slf.py())
            }

            fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
                Ok(format!("{}({})", $name, self.to_dict(py)?.repr()?))
            }
        }
    };
}

compensator_class!(
    PyFrictionFeedforward,
    "FrictionFeedforward",
    FeedforwardConfig,
    "Friction feed-forward `(m x_d'' + F(v)) / K_t` (A): `friction` (a map of `coulomb_n`, \
     `stiction_n` (N), `stribeck_velocity_m_s` (m/s), `viscous_n_s_per_m` (N s/m)), `mass_kg`, \
     `force_constant_n_per_a`, `velocity` (`\"command\"` or `\"measured\"`), `sign` (the sign's \
     shape)."
);
compensator_class!(
    PyDisturbanceObserver,
    "DisturbanceObserver",
    DisturbanceObserverConfig,
    "The disturbance observer `d / K_t` (A), `d = Q(s)(K_t u - M x'')`, `Q = g / (s + g)`: \
     `mass_kg`, `force_constant_n_per_a`, `bandwidth_rad_s` (g, rad/s), `estimate_limits_n` (N)."
);
compensator_class!(
    PyLuGreObserver,
    "LuGreObserver",
    LuGreObserverConfig,
    "The LuGre observer `F / K_t` (A) of an observed bristle state: `friction` (a map, as the \
     feed-forward's), `stiffness_n_per_m` (N/m), `damping_n_s_per_m` (N s/m), `gain_per_s` \
     (1/s), `velocity`, `force_constant_n_per_a` (N/A)."
);
compensator_class!(
    PyDither,
    "Dither",
    DitherConfig,
    "A dither `A sin(2 pi f t + phase)` (A): `amplitude_a` (A), `frequency_hz` (Hz), \
     `phase_rad` (rad)."
);

/// The compensator of any of the four classes, built for `period`.
fn compensation(
    compensator: &Bound<'_, PyAny>,
    period: Period<f64>,
) -> PyResult<AnyCompensator<f64>> {
    let built = if let Ok(k) = compensator.cast::<PyFrictionFeedforward>() {
        FrictionFeedforward::new(k.get().0).map(Into::into)
    } else if let Ok(k) = compensator.cast::<PyDisturbanceObserver>() {
        DisturbanceObserver::new(k.get().0, period).map(Into::into)
    } else if let Ok(k) = compensator.cast::<PyLuGreObserver>() {
        LuGreObserver::new(k.get().0, period).map(Into::into)
    } else if let Ok(k) = compensator.cast::<PyDither>() {
        Dither::new(k.get().0, period).map(Into::into)
    } else {
        return Err(PyTypeError::new_err(
            "compensator must be a FrictionFeedforward, DisturbanceObserver, LuGreObserver or \
             Dither",
        ));
    };
    built.map_err(from_config)
}

/// A PID with a compensator: the PID's command plus the compensation, clamped to the output
/// limits.
pub type CompensatedLaw = Compensated<f64, Law, AnyCompensator<f64>>;

/// A feedback law (`controller`, a `Pid` or `ReversedPid`, taken from its initial state) plus a
/// friction compensator (`compensator`: a `FrictionFeedforward`, `DisturbanceObserver`,
/// `LuGreObserver` or `Dither`), their sum clamped to `output_limits_a` (a dict of `min` and
/// `max`, A; by default the controller's output limits), as the method comparison builds its
/// compensated methods; the compensator is built for the controller's period. The compensation
/// is reported in the `feedforward` term.
#[pyclass(module = "stiction", name = "Compensated")]
pub struct PyCompensated {
    /// The law.
    pub law: CompensatedLaw,
    controller: Py<PyPid>,
    compensator: Py<PyAny>,
}

impl PyCompensated {
    /// The gains of its feedback PID.
    pub fn gains(&self, py: Python<'_>) -> stiction::controllers::Gains<f64> {
        self.controller.bind(py).borrow().gains()
    }

    /// The same law built afresh for `period`: its controller's and its compensator's.
    pub fn law_for(&self, py: Python<'_>, period: Period<f64>) -> PyResult<CompensatedLaw> {
        let feedback = self.controller.bind(py).borrow().law_for(period)?;
        let compensation = compensation(self.compensator.bind(py), period)?;
        Ok(Compensated::new(feedback, compensation, self.law.output_limits()))
    }
}

#[pymethods]
impl PyCompensated {
    /// Builds the law from the controller, the compensator and the limits.
    #[new]
    #[pyo3(signature = (controller, compensator, output_limits_a = None))]
    fn new(
        controller: &Bound<'_, PyAny>,
        compensator: &Bound<'_, PyAny>,
        output_limits_a: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let Ok(controller) = controller.cast::<PyPid>() else {
            return Err(PyTypeError::new_err("controller must be a Pid or a ReversedPid"));
        };
        let mut feedback = controller.borrow().law;
        feedback.reset();
        let limits: Limits<f64> = match output_limits_a {
            Some(limits) => from_py(limits)?,
            None => feedback.output_limits(),
        };
        let compensation = compensation(compensator, feedback.period())?;
        Ok(Self {
            law: Compensated::new(feedback, compensation, limits),
            controller: controller.clone().unbind(),
            compensator: compensator.clone().unbind(),
        })
    }

    /// The parts' dicts: `controller` and `compensator` (each its class's `to_dict`) and
    /// `output_limits_a`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        dict.set_item("controller", self.controller.bind(py).call_method0("to_dict")?)?;
        dict.set_item("compensator", self.compensator.bind(py).call_method0("to_dict")?)?;
        dict.set_item("output_limits_a", to_py(py, &self.law.output_limits())?)?;
        Ok(dict)
    }

    /// Pickles as a fresh law of the same parts (the state is not kept).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let this = slf.borrow();
        let limits = to_py(py, &this.law.output_limits())?;
        let parts = (this.controller.clone_ref(py), this.compensator.clone_ref(py), limits);
        (slf.get_type(), parts).into_pyobject(py)
    }

    /// The period the law is built for (its controller's), s.
    #[getter]
    fn period_s(&self) -> f64 {
        self.law.controller().period().seconds()
    }

    /// One control period, as `Pid.step`; the compensation is in `feedforward`.
    #[pyo3(signature = (reference_position, reference_velocity, position, velocity, reference_acceleration = 0.0))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        reference_position: f64,
        reference_velocity: f64,
        position: f64,
        velocity: f64,
        reference_acceleration: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let reference =
            Reference::new(reference_position, reference_velocity, reference_acceleration);
        step(py, &mut self.law, &reference, &Measurement::new(position, velocity))
    }

    /// The compensator's last compensation (A).
    #[getter]
    fn compensation(&self) -> f64 {
        self.law.compensator().compensation()
    }

    /// Back to the initial state (the controller's and the compensator's).
    fn reset(&mut self) {
        self.law.reset();
    }
}
