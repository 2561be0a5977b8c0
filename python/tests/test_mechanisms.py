"""Both mechanisms over arrays: forward kinematics inverts the inverse, the Jacobian is the
inverse's derivative, and bad arrays raise the documented exceptions."""

import math
import pickle

import numpy as np
import pytest

import stiction

MECHANISMS = [stiction.ThreePrps, stiction.StewartGough]


def level_poses(home):
    """A short path of level and tilted poses around home (x, y, z in m; roll, pitch, yaw in
    rad), each close to the previous, as forward kinematics is warm-started along it."""
    x, y, z = home[:3]
    s = np.linspace(0.0, 1.0, 6)[:, None]
    return np.hstack([x + 2e-3 * s, y - 1e-3 * s, z + 1e-3 * s, 0.01 * s, -0.01 * s, 0.02 * s])


@pytest.mark.parametrize("cls", MECHANISMS)
def test_forward_inverts_the_inverse(cls):
    mechanism = cls()
    poses = level_poses(mechanism.home())
    joints = mechanism.inverse(poses)
    back = mechanism.forward(joints)
    assert back.shape == poses.shape
    # Newton stops at a joint residual of 1e-12 m (the crate's default tolerance); with the
    # mechanisms' conditioning above 0.1 that is at most ~1e-11 m or rad of pose: 1e-10 is a
    # tenfold margin.
    np.testing.assert_allclose(back, poses, rtol=0.0, atol=1e-10)
    # Joints to poses to joints again.
    np.testing.assert_allclose(mechanism.inverse(back), joints, rtol=0.0, atol=1e-12)


@pytest.mark.parametrize("cls", MECHANISMS)
def test_the_jacobian_is_the_derivative_of_the_inverse(cls):
    mechanism = cls()
    home = np.array(mechanism.home())
    jacobian = mechanism.jacobian(home[None, :])
    assert jacobian.shape == (1, 6, 6)
    # At a level pose a small roll, pitch or yaw is a rotation about x, y or z of the base
    # frame, so each column is a central difference of the inverse along one coordinate. With
    # a step of 1e-6 (m or rad) the truncation error (step^2 times the third derivative, lengths
    # of a tenth of a metre) and the rounding error (1e-16 m / 1e-6) are both about 1e-10.
    step = 1e-6
    for column in range(6):
        delta = np.zeros(6)
        delta[column] = step
        ahead, behind = mechanism.inverse(np.array([home + delta, home - delta]))
        np.testing.assert_allclose(
            jacobian[0, :, column], (ahead - behind) / (2 * step), rtol=0.0, atol=1e-8
        )


def test_the_stewart_platform_is_at_zero_extension_at_home():
    mechanism = stiction.StewartGough()
    np.testing.assert_allclose(
        mechanism.inverse([mechanism.home()]), np.zeros((1, 6)), rtol=0.0, atol=1e-15
    )
    assert pickle.loads(pickle.dumps(mechanism)).to_dict() == mechanism.to_dict()
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.StewartGough({**mechanism.to_dict(), "stroke_m": -1.0})
    assert raised.value.parameter == "stroke"


@pytest.mark.parametrize("cls", MECHANISMS)
def test_forward_starts_from_the_guess_and_takes_a_config(cls):
    mechanism = cls()
    poses = level_poses(mechanism.home())
    joints = mechanism.inverse(poses[-1:])
    config = {"tolerance_m": 1e-12, "max_iterations": 50, "singularity_threshold": 1e-3}
    back = mechanism.forward(joints, guess=tuple(poses[-2]), config=config)
    np.testing.assert_allclose(back, poses[-1:], rtol=0.0, atol=1e-10)
    with pytest.raises(stiction.ConfigError) as raised:
        mechanism.forward(joints, config={**config, "tolerance_m": -1.0})
    assert raised.value.parameter == "tolerance"
    with pytest.raises((TypeError, ValueError)):
        mechanism.forward(joints, guess=(0.0, 0.0))


@pytest.mark.parametrize("cls", MECHANISMS)
def test_bad_rows_name_their_index(cls):
    mechanism = cls()
    poses = level_poses(mechanism.home())
    poses[3, 2] = math.nan
    with pytest.raises(stiction.KinematicsError, match="pose 3"):
        mechanism.inverse(poses)
    with pytest.raises(stiction.KinematicsError, match="pose 3"):
        mechanism.jacobian(poses)
    joints = np.zeros((3, 6))
    joints[1, 0] = 1.0  # a metre: beyond every stroke
    with pytest.raises(stiction.KinematicsError, match="joints 1"):
        mechanism.forward(joints)
    joints[1, 0] = math.inf
    with pytest.raises(stiction.KinematicsError, match="joints 1"):
        mechanism.forward(joints)


@pytest.mark.parametrize("cls", MECHANISMS)
@pytest.mark.parametrize("method", ["inverse", "jacobian", "forward"])
def test_arrays_of_the_wrong_shape_or_type_are_refused(cls, method):
    call = getattr(cls(), method)
    with pytest.raises(ValueError, match="6 columns"):
        call(np.zeros((2, 5)))
    for bad in (np.zeros(6), np.zeros((1, 6, 1)), [["a"] * 6], None):
        with pytest.raises((TypeError, ValueError)):
            call(bad)
    # Integers convert; an empty batch gives an empty answer.
    assert call(np.zeros((0, 6), dtype=np.int64)).shape[0] == 0
