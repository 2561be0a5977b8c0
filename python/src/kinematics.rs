//! The 3-PRPS manipulator: inverse kinematics over arrays of poses.

use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArray2, PyArrayLike2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use stiction::kinematics::{
    JOINTS, ParallelMechanism, ThreePrps, ThreePrpsParams, pose_from_xyz_rpy,
};

use crate::convert::{from_args, to_py};
use crate::errors::{KinematicsError, from_config};

/// The 3-PRPS parallel manipulator of the paper: three legs, each a horizontal carriage, an arm
/// on a vertical revolute joint, a vertical stroke and a spherical joint on the plate. Built from its geometry (`base_radius_m`,
/// `platform_radius_m`, `arm_length_m`, `home_height_m`, `horizontal_stroke_m`,
/// `vertical_stroke_m`, `first_leg_angle_rad`), the paper's by default.
#[pyclass(module = "stiction", name = "ThreePrps", frozen)]
pub struct PyThreePrps(ThreePrps<f64>);

#[pymethods]
impl PyThreePrps {
    /// Builds the mechanism from a geometry dict or keywords; none gives the paper's.
    #[new]
    #[pyo3(signature = (config = None, **kwargs))]
    fn new(
        config: Option<&Bound<'_, PyAny>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let params: ThreePrpsParams<f64> = match (config, kwargs.filter(|k| !k.is_empty())) {
            (None, None) => ThreePrpsParams::default(),
            (config, kwargs) => from_args(config, kwargs)?,
        };
        ThreePrps::new(params).map(Self).map_err(from_config)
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

    /// The joint positions (m, shape `(n, 6)`: the three horizontal carriages, then the three
    /// vertical strokes, leg by leg, as the Rust `Joints`) of the poses `poses` (shape `(n, 6)`: x, y, z in m,
    /// roll, pitch, yaw in rad). A pose out of reach or beyond a stroke raises
    /// `KinematicsError` naming its row.
    fn inverse<'py>(
        &self,
        py: Python<'py>,
        poses: PyArrayLike2<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let poses = poses.as_array();
        if poses.ncols() != 6 {
            return Err(PyValueError::new_err(format!(
                "poses must have 6 columns (x, y, z, roll, pitch, yaw), not {}",
                poses.ncols()
            )));
        }
        let mut joints = Array2::zeros((poses.nrows(), JOINTS));
        for (row, pose) in poses.rows().into_iter().enumerate() {
            let pose = pose_from_xyz_rpy(pose[0], pose[1], pose[2], pose[3], pose[4], pose[5]);
            let q = self
                .0
                .inverse(&pose)
                .map_err(|e| KinematicsError::new_err(format!("pose {row}: {e}")))?;
            for (j, &x) in q.iter().enumerate() {
                joints[[row, j]] = x;
            }
        }
        Ok(joints.into_pyarray(py))
    }

    /// The home pose: x, y, z (m), roll, pitch, yaw (rad).
    fn home(&self) -> (f64, f64, f64, f64, f64, f64) {
        let home = self.0.home();
        let t = home.translation.vector;
        let (roll, pitch, yaw) = home.rotation.euler_angles();
        (t.x, t.y, t.z, roll, pitch, yaw)
    }
}
