"""3-PRPS inverse kinematics over arrays of poses, against the geometry written out in numpy."""

import math
import pickle

import numpy as np
import pytest

import stiction


def rotation(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = (f(a) for a in (roll, pitch, yaw) for f in (math.cos, math.sin))
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def inverse(geometry, pose):
    """The crate docs' inverse geometry: each arm of length l from its guide to its joint."""
    r_b, r_p, l, h0 = (geometry[k] for k in ("base_radius_m", "platform_radius_m", "arm_length_m", "home_height_m"))
    origin, R = np.array(pose[:3]), rotation(*pose[3:])
    carriages, verticals = [], []
    for i in range(3):
        angle = geometry["first_leg_angle_rad"] + math.radians(120.0 * i)
        e = np.array([math.cos(angle), math.sin(angle)])
        t = np.array([-e[1], e[0]])
        joint = origin + R @ np.array([e[0], e[1], 0.0]) * r_p
        d = joint[:2] - (e * r_b - t * l)
        radial = e @ d
        carriages.append(t @ d - math.sqrt(l * l - radial * radial))
        verticals.append(joint[2] - h0)
    return carriages + verticals


@pytest.fixture
def mechanism():
    return stiction.ThreePrps()


def poses(home):
    x, y, z = home[:3]
    return np.array(
        [
            home,
            [x + 1e-3, y, z, 0.0, 0.0, 0.0],
            [x, y - 2e-3, z + 1e-3, 0.0, 0.0, 0.0],
            [x + 5e-4, y + 5e-4, z - 1e-3, 0.01, -0.02, 0.03],
        ]
    )


def test_inverse_matches_the_geometry(mechanism):
    geometry = mechanism.to_dict()
    batch = poses(mechanism.home())
    joints = mechanism.inverse(batch)
    assert joints.shape == (4, 6)
    expected = np.array([inverse(geometry, p) for p in batch])
    # Two evaluations of the same formulas in double precision: 1e-12 m is a thousand times the
    # rounding of a few operations on lengths of a tenth of a metre.
    np.testing.assert_allclose(joints, expected, rtol=0.0, atol=1e-12)
    # The vertical strokes are zero at home by construction.
    assert np.all(joints[0, 3:] == 0.0)


def test_an_unreachable_pose_names_its_row(mechanism):
    batch = poses(mechanism.home())
    batch[2, 0] += 1.0
    with pytest.raises(stiction.KinematicsError, match="pose 2"):
        mechanism.inverse(batch)


def test_poses_of_the_wrong_shape_are_refused(mechanism):
    with pytest.raises(ValueError, match="6 columns"):
        mechanism.inverse(np.zeros((3, 5)))
    with pytest.raises((TypeError, ValueError)):
        mechanism.inverse(np.zeros(6))


def test_an_empty_batch_gives_no_joints(mechanism):
    assert mechanism.inverse(np.zeros((0, 6))).shape == (0, 6)


def test_geometry_round_trips_and_is_validated(mechanism):
    assert pickle.loads(pickle.dumps(mechanism)).to_dict() == mechanism.to_dict()
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.ThreePrps({**mechanism.to_dict(), "arm_length_m": 0.0})
    assert raised.value.parameter == "arm_length"
