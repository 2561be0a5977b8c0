"""The reference generators sampled over numpy times: their values, their derivatives, their
shapes, dicts and errors."""

import math
import pickle

import numpy as np
import pytest

import stiction

SINE = {
    "amplitude_m": 1.5e-3,
    "period_s": 1.0,
    "offset_m": 0.0,
    "phase_rad": 0.0,
    "ramp_time_s": 0.0,
    "accept_velocity_step": True,
}
CIRCLE = {
    "centre_m": [0.0, 0.0, 0.2],
    "radius_m": 0.01,
    "period_s": 1.0,
    "start_angle_rad": 0.0,
    "ramp_time_s": 0.5,
    "plane_u": [1.0, 0.0, 0.0],
    "plane_v": [0.0, 1.0, 0.0],
    "clockwise": False,
    "accept_velocity_step": False,
}
LIMITS = {"velocity_m_s": 0.05, "acceleration_m_s2": 1.0}


def generators():
    return [
        stiction.Sine({**SINE, "ramp_time_s": 0.5, "accept_velocity_step": False}),
        stiction.Circle(CIRCLE),
        stiction.Profile(start_m=0.0, end_m=0.01, limits={**LIMITS, "jerk_m_s3": 100.0}),
    ]


def test_a_sine_without_ramp_is_the_formula():
    t = np.linspace(0.0, 2.0, 801)
    s = stiction.Sine(SINE).sample(t)
    w = 2.0 * math.pi
    # The same formulas with a phase rounded differently: a few 1e-16 rad of phase, times the
    # amplitude (1.5e-3 m) and the rates' factors w, w^2 (< 40): far below these tolerances.
    np.testing.assert_allclose(s["position"], 1.5e-3 * np.sin(w * t), rtol=0, atol=1e-17)
    np.testing.assert_allclose(s["velocity"], 1.5e-3 * w * np.cos(w * t), rtol=0, atol=1e-16)
    np.testing.assert_allclose(
        s["acceleration"], -1.5e-3 * w * w * np.sin(w * t), rtol=0, atol=1e-15
    )
    assert stiction.Sine(SINE).duration is None


def test_a_trapezoidal_profile_is_the_textbook_one():
    profile = stiction.Profile(start_m=0.0, end_m=0.01, limits=LIMITS)
    # 50 ms of acceleration at 1 m/s^2 to 0.05 m/s, 0.15 s of cruise, 50 ms of deceleration.
    assert profile.duration == pytest.approx(0.25, rel=1e-15)
    s = profile.sample([0.0, 0.05, 0.1, 0.25, 1.0])
    np.testing.assert_allclose(
        s["position"], [0.0, 0.00125, 0.00375, 0.01, 0.01], rtol=1e-14, atol=1e-18
    )
    np.testing.assert_allclose(s["velocity"][2:4], [0.05, 0.0], rtol=1e-14, atol=1e-16)
    slow = stiction.Profile(start_m=0.0, end_m=0.01, limits=LIMITS, duration_s=0.5)
    assert slow.duration == pytest.approx(0.5, rel=1e-15)
    assert slow.to_dict()["duration_s"] == 0.5


# What a central difference of step h misses at the S-curve's jerk steps (up to 2 x 100 m/s^3):
# at most h / 4 times the step, in its acceleration; the other rates are smooth.
KINK = {"sine": 0.0, "circle": 0.0, "s-curve": 1e-6 * 200.0 / 4}


@pytest.mark.parametrize("name, generator", list(zip(KINK, generators())), ids=list(KINK))
def test_the_rates_are_the_derivatives(name, generator):
    t = np.linspace(0.01, 0.99, 99)
    h = 1e-6
    now, ahead, behind = (generator.sample(x) for x in (t, t + h, t - h))
    for value, rate in (("position", "velocity"), ("velocity", "acceleration")):
        numeric = (ahead[value] - behind[value]) / (2 * h)
        scale = np.abs(now[rate]).max()
        # A central difference of step 1e-6 s: its truncation (h^2 times the third derivative,
        # at most ~1e-10 of the scale here) and rounding (1e-16 of the value over 1e-6 s, at
        # most ~1e-8 of the scale) are below 1e-6 of the rate's range.
        np.testing.assert_allclose(numeric, now[rate], rtol=0, atol=1e-6 * scale + KINK[name])


def test_samples_keep_the_shape_of_the_times():
    t = np.zeros((2, 3))
    assert stiction.Sine(SINE).sample(t)["velocity"].shape == (2, 3)
    assert stiction.Circle(CIRCLE).sample(t)["position"].shape == (2, 3, 3)
    assert stiction.Sine(SINE).sample(0.25)["position"].shape == ()
    # Integers convert.
    start = stiction.Circle(CIRCLE).sample([0])["position"]
    np.testing.assert_array_equal(start, [[0.01, 0.0, 0.2]])


@pytest.mark.parametrize("generator", generators(), ids=["sine", "circle", "s-curve"])
def test_generators_pickle_and_rebuild_from_their_dicts(generator):
    cls = type(generator)
    t = np.linspace(0.0, 1.0, 11)
    for copy in (pickle.loads(pickle.dumps(generator)), cls(**generator.to_dict())):
        assert copy.to_dict() == generator.to_dict()
        np.testing.assert_array_equal(copy.sample(t)["position"], generator.sample(t)["position"])


def test_bad_configurations_name_their_parameter():
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.Sine({**SINE, "period_s": 0.0})
    assert raised.value.parameter == "period"
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.Sine({**SINE, "ramp_time_s": 0.0, "accept_velocity_step": False})
    assert raised.value.parameter == "ramp_time"
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.Circle({**CIRCLE, "radius_m": math.nan})
    assert raised.value.parameter == "radius"
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.Profile(start_m=0.0, end_m=0.01, limits=LIMITS, duration_s=0.1)
    assert raised.value.parameter == "duration"
    with pytest.raises(TypeError, match="missing field"):
        stiction.Profile(start_m=0.0, end_m=0.01)
    with pytest.raises(TypeError):
        stiction.Circle({**CIRCLE, "centre_m": [0.0, 0.0]})
    with pytest.raises(TypeError, match="invalid length"):
        stiction.Circle({**CIRCLE, "centre_m": [0.0, 0.0, 0.0, 0.0]})


def test_bad_times_are_refused():
    sine = stiction.Sine(SINE)
    for t in ([0.0, math.nan], [math.inf]):
        with pytest.raises(stiction.ConfigError) as raised:
            sine.sample(t)
        assert raised.value.parameter == "t"
    with pytest.raises((TypeError, ValueError)):
        sine.sample(["a", "b"])
    with pytest.raises((TypeError, ValueError)):
        sine.sample(None)


def test_a_profile_drives_the_simulation():
    # A 10 mm move sampled at the control period as the reference of one axis.
    profile = stiction.Profile(start_m=0.0, end_m=0.01, limits=LIMITS)
    t = np.arange(501) * 1e-3
    reference = profile.sample(t)
    actuator = {
        "mass_kg": 0.044,
        "force_constant_n_per_a": 2.0,
        "damping_n_s_per_m": 0.0,
        "load_n": 0.0,
        "period_s": 1e-3,
        "substeps": 10,
    }
    design = stiction.design(actuator, 2.0 * math.pi * 20.0)
    record = stiction.simulate(
        stiction.ReversedPid(design["pid"]),
        stiction.Coulomb(coulomb_n=0.2, viscous_n_s_per_m=0.0),
        actuator,
        reference["position"],
        reference["velocity"],
        reference["acceleration"],
    )
    # Settled at the end within 0.1 mm a quarter second after the move (measured: microns).
    assert abs(record["position_m"][-1] - 0.01) < 1e-4
