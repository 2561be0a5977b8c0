//! The two parallel mechanisms, the 3-PRPS and the Stewart-Gough platform: inverse and forward
//! kinematics and Jacobians over arrays of poses, one row each.

use nalgebra::Isometry3;
use numpy::ndarray::{Array2, Array3, ArrayView1, ArrayView2};
use numpy::{AllowTypeChange, IntoPyArray, PyArray2, PyArray3, PyArrayLike2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use stiction::kinematics::{
    ForwardConfig, JOINTS, Joints, ParallelMechanism, StewartGough, StewartParams, ThreePrps,
    ThreePrpsParams, pose_from_xyz_rpy,
};

use crate::convert::{from_args, from_py, to_py};
use crate::errors::{KinematicsError, from_config};

/// The rows of `array`, which must have 6 columns of `what` (named in the error).
fn rows<'a>(array: &'a ArrayView2<'a, f64>, what: &str) -> PyResult<&'a ArrayView2<'a, f64>> {
    if array.ncols() == 6 {
        Ok(array)
    } else {
        Err(PyValueError::new_err(format!("{what} must have 6 columns, not {}", array.ncols())))
    }
}

/// A pose row: x, y, z (m), roll, pitch, yaw (rad).
fn pose(row: ArrayView1<'_, f64>) -> Isometry3<f64> {
    pose_from_xyz_rpy(row[0], row[1], row[2], row[3], row[4], row[5])
}

/// A pose as a row: x, y, z (m), roll, pitch, yaw (rad).
fn pose_row(pose: &Isometry3<f64>) -> [f64; 6] {
    let t = pose.translation.vector;
    let (roll, pitch, yaw) = pose.rotation.euler_angles();
    [t.x, t.y, t.z, roll, pitch, yaw]
}

/// The error of row `row`.
fn at_row(row: usize, what: &str, error: impl std::fmt::Display) -> PyErr {
    KinematicsError::new_err(format!("{what} {row}: {error}"))
}

/// The joints (`(n, 6)`) of each pose row of `poses`.
fn inverse(
    mechanism: &dyn ParallelMechanism<f64>,
    poses: &ArrayView2<'_, f64>,
) -> PyResult<Array2<f64>> {
    let poses = rows(poses, "poses (x, y, z, roll, pitch, yaw)")?;
    let mut joints = Array2::zeros((poses.nrows(), JOINTS));
    for (row, p) in poses.rows().into_iter().enumerate() {
        let q = mechanism.inverse(&pose(p)).map_err(|e| at_row(row, "pose", e))?;
        joints.row_mut(row).iter_mut().zip(q.iter()).for_each(|(out, &x)| *out = x);
    }
    Ok(joints)
}

/// The Jacobians (`(n, 6, 6)`) at each pose row of `poses`.
fn jacobian(
    mechanism: &dyn ParallelMechanism<f64>,
    poses: &ArrayView2<'_, f64>,
) -> PyResult<Array3<f64>> {
    let poses = rows(poses, "poses (x, y, z, roll, pitch, yaw)")?;
    let mut jacobians = Array3::zeros((poses.nrows(), JOINTS, 6));
    for (row, p) in poses.rows().into_iter().enumerate() {
        let j = mechanism.jacobian(&pose(p)).map_err(|e| at_row(row, "pose", e))?;
        for i in 0..JOINTS {
            for k in 0..6 {
                jacobians[[row, i, k]] = j[(i, k)];
            }
        }
    }
    Ok(jacobians)
}

/// The poses (`(n, 6)`) of each joint row of `joints`, each solved from the previous one (the
/// first from `guess`): a trajectory's warm start.
fn forward(
    mechanism: &dyn ParallelMechanism<f64>,
    joints: &ArrayView2<'_, f64>,
    guess: Isometry3<f64>,
    config: &ForwardConfig<f64>,
) -> PyResult<Array2<f64>> {
    let joints = rows(joints, "joints")?;
    let mut poses = Array2::zeros((joints.nrows(), 6));
    let mut previous = guess;
    for (row, q) in joints.rows().into_iter().enumerate() {
        let q = Joints::from_iterator(q.iter().copied());
        let solution =
            mechanism.forward(&q, &previous, config).map_err(|e| at_row(row, "joints", e))?;
        previous = solution.pose;
        poses.row_mut(row).iter_mut().zip(pose_row(&previous)).for_each(|(out, x)| *out = x);
    }
    Ok(poses)
}

/// The warm start of `forward`: the pose row `guess` if given, else home.
fn guess(mechanism: &dyn ParallelMechanism<f64>, guess: Option<[f64; 6]>) -> Isometry3<f64> {
    guess
        .map_or_else(|| mechanism.home(), |g| pose_from_xyz_rpy(g[0], g[1], g[2], g[3], g[4], g[5]))
}

/// Declares a mechanism's Python class: built from its parameters (the paper's or the crate's
/// default when none are given), `to_dict`, pickling, `home`, `inverse`, `jacobian`, `forward`.
macro_rules! mechanism_class {
    ($class:ident, $name:literal, $mechanism:ident, $params:ident, $doc:literal) => {
        #[doc = $doc]
        #[pyclass(module = "stiction", name = $name, frozen)]
        pub struct $class($mechanism<f64>);

        #[pymethods]
        impl $class {
            /// Builds the mechanism from a geometry dict or keywords; none gives the default.
            #[new]
            #[pyo3(signature = (config = None, **kwargs))]
            fn new(
                config: Option<&Bound<'_, PyAny>>,
                kwargs: Option<&Bound<'_, PyDict>>,
            ) -> PyResult<Self> {
                let params: $params<f64> = match (config, kwargs.filter(|k| !k.is_empty())) {
                    (None, None) => $params::default(),
                    (config, kwargs) => from_args(config, kwargs)?,
                };
                $mechanism::new(params).map(Self).map_err(from_config)
            }

            /// The geometry as a dict, as in a configuration file.
            fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                to_py(py, self.0.params())
            }

            /// Pickles as the class called with its dict.
            fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
                let dict = slf.get().to_dict(slf.py())?;
                (slf.get_type(), (dict,)).into_pyobject(slf.py())
            }

            /// The joint positions (m, shape `(n, 6)`, in the Rust `Joints` order) of the poses
            /// `poses` (shape `(n, 6)`: x, y, z in m, roll, pitch, yaw in rad). A pose out of
            /// reach or beyond a stroke, or not finite, raises `KinematicsError` naming its row.
            fn inverse<'py>(
                &self,
                py: Python<'py>,
                poses: PyArrayLike2<'py, f64, AllowTypeChange>,
            ) -> PyResult<Bound<'py, PyArray2<f64>>> {
                Ok(inverse(&self.0, &poses.as_array())?.into_pyarray(py))
            }

            /// The Jacobians (shape `(n, 6, 6)`) at the poses `poses` (shape `(n, 6)`, as for
            /// `inverse`): `q' = J [v; omega]`, joint rates in m/s from the plate's velocity
            /// (m/s) and angular velocity (rad/s) in the base frame. Errors as `inverse`, without
            /// the stroke check.
            fn jacobian<'py>(
                &self,
                py: Python<'py>,
                poses: PyArrayLike2<'py, f64, AllowTypeChange>,
            ) -> PyResult<Bound<'py, PyArray3<f64>>> {
                Ok(jacobian(&self.0, &poses.as_array())?.into_pyarray(py))
            }

            /// The poses (shape `(n, 6)`: x, y, z in m, roll, pitch, yaw in rad) at the joint
            /// positions `joints` (m, shape `(n, 6)`), by damped Newton iteration: row 0 from
            /// `guess` (a pose, home by default), each next row from the previous solution, as
            /// along a trajectory. `config` is the iteration's (`tolerance_m`, `max_iterations`,
            /// `singularity_threshold`; the crate's default if left out). A joint beyond its
            /// stroke, a singular or non-converging row raises `KinematicsError` naming it.
            #[pyo3(signature = (joints, guess = None, config = None))]
            fn forward<'py>(
                &self,
                py: Python<'py>,
                joints: PyArrayLike2<'py, f64, AllowTypeChange>,
                guess: Option<[f64; 6]>,
                config: Option<&Bound<'py, PyAny>>,
            ) -> PyResult<Bound<'py, PyArray2<f64>>> {
                let config: ForwardConfig<f64> = match config {
                    Some(config) => from_py(config)?,
                    None => ForwardConfig::default(),
                };
                let start = self::guess(&self.0, guess);
                Ok(forward(&self.0, &joints.as_array(), start, &config)?.into_pyarray(py))
            }

            /// The home pose: x, y, z (m), roll, pitch, yaw (rad).
            fn home(&self) -> (f64, f64, f64, f64, f64, f64) {
                let [x, y, z, roll, pitch, yaw] = pose_row(&self.0.home());
                (x, y, z, roll, pitch, yaw)
            }
        }
    };
}

mechanism_class!(
    PyThreePrps,
    "ThreePrps",
    ThreePrps,
    ThreePrpsParams,
    "The 3-PRPS parallel manipulator of the paper: three legs, each a horizontal carriage, an arm \
     on a vertical revolute joint, a vertical stroke and a spherical joint on the plate. Built \
     from its geometry (`base_radius_m`, `platform_radius_m`, `arm_length_m`, `home_height_m`, \
     `horizontal_stroke_m`, `vertical_stroke_m`, `first_leg_angle_rad`), the paper's by \
     default. Joints: the three horizontal carriages, then the three vertical strokes."
);
mechanism_class!(
    PyStewartGough,
    "StewartGough",
    StewartGough,
    StewartParams,
    "A 6-6 Stewart-Gough platform: six legs of variable length between base and plate joints in \
     pairs. Built from its geometry (`base_radius_m`, `platform_radius_m`, \
     `base_half_angle_rad`, `platform_half_angle_rad`, `home_height_m`, `stroke_m`), the \
     crate's default by default. Joints: the six leg extensions from home (m)."
);
