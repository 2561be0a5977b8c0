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
        stiction.ReversedPid(design["pid"], period_s=1e-3),
        stiction.Coulomb(coulomb_n=0.2, viscous_n_s_per_m=0.0),
        actuator,
        reference["position"],
        reference["velocity"],
        reference["acceleration"],
    )
    # Settled at the end within 0.1 mm a quarter second after the move (measured: microns).
    assert abs(record["true_position_m"][-1] - 0.01) < 1e-4


# Polynomial, Sequence and Synchronized: their samples against closed forms computed here.


def cubic_hermite(t, x0, v0, x1, v1, duration):
    """The cubic Hermite interpolant and its two derivatives, in the Hermite basis."""
    s = t / duration
    h00, h10, h01, h11 = (
        2 * s**3 - 3 * s**2 + 1,
        s**3 - 2 * s**2 + s,
        -2 * s**3 + 3 * s**2,
        s**3 - s**2,
    )
    d00, d10, d01, d11 = 6 * s**2 - 6 * s, 3 * s**2 - 4 * s + 1, -6 * s**2 + 6 * s, 3 * s**2 - 2 * s
    e00, e10, e01, e11 = 12 * s - 6, 6 * s - 4, -12 * s + 6, 6 * s - 2
    w0, w1 = v0 * duration, v1 * duration
    position = h00 * x0 + h10 * w0 + h01 * x1 + h11 * w1
    velocity = (d00 * x0 + d10 * w0 + d01 * x1 + d11 * w1) / duration
    acceleration = (e00 * x0 + e10 * w0 + e01 * x1 + e11 * w1) / duration**2
    return position, velocity, acceleration


def minimum_jerk(t, x0, x1, duration):
    """Flash and Hogan's minimum-jerk move and its two derivatives, inside the move."""
    s, d = t / duration, x1 - x0
    return (
        x0 + d * (10 * s**3 - 15 * s**4 + 6 * s**5),
        d / duration * (30 * s**2 - 60 * s**3 + 30 * s**4),
        d / duration**2 * (60 * s - 180 * s**2 + 120 * s**3),
    )


def assert_samples(sample, expected, scale):
    # The same polynomial evaluated in another order (Horner in Rust, powers here): a few
    # roundings of values of size `scale` each, far below 1e-13 of it.
    for key, value in zip(("position", "velocity", "acceleration"), expected):
        np.testing.assert_allclose(sample[key], value, rtol=0, atol=1e-13 * scale[key])


def test_a_cubic_is_the_hermite_interpolant():
    x0, v0, x1, v1, duration = 1e-3, 0.02, 3e-3, -0.01, 0.4
    move = stiction.Polynomial.cubic(x0, v0, x1, v1, duration)
    assert move.duration == duration
    t = np.linspace(0.0, duration, 401)
    scale = {"position": 1e-2, "velocity": 1e-1, "acceleration": 1.0}
    assert_samples(move.sample(t), cubic_hermite(t, x0, v0, x1, v1, duration), scale)
    # Outside the move it coasts with its end velocity.
    after = move.sample([duration + 0.1])
    # One multiplication and one addition each side, in different orders: a few ulps.
    np.testing.assert_allclose(after["position"], [x1 + v1 * 0.1], rtol=1e-14)
    assert after["velocity"][0] == v1 and after["acceleration"][0] == 0.0
    before = move.sample(-0.1)
    assert before["position"] == pytest.approx(x0 - v0 * 0.1, rel=1e-14)
    assert move.to_dict() == {
        "kind": "cubic",
        "x0_m": x0,
        "v0_m_s": v0,
        "x1_m": x1,
        "v1_m_s": v1,
        "duration_s": duration,
    }


def test_a_minimum_jerk_move_is_flash_and_hogans():
    move = stiction.Polynomial.minimum_jerk(0.0, 2e-3, 0.5)
    t = np.linspace(0.0, 0.5, 501)
    scale = {"position": 2e-3, "velocity": 1e-2, "acceleration": 1e-1}
    assert_samples(move.sample(t), minimum_jerk(t, 0.0, 2e-3, 0.5), scale)
    # It ends exactly at its target and rests there.
    end = move.sample([0.5, 1.0, 9.0])
    np.testing.assert_array_equal(end["position"], [2e-3] * 3)
    np.testing.assert_array_equal(end["velocity"][1:], [0.0, 0.0])
    assert move.to_dict() == {"kind": "minimum_jerk", "x0_m": 0.0, "x1_m": 2e-3, "duration_s": 0.5}


def test_a_quintic_matches_the_linear_system_of_its_end_states():
    start = {"position_m": 1e-3, "velocity_m_s": 0.01, "acceleration_m_s2": -0.2}
    end = {"position_m": -2e-3, "velocity_m_s": 0.0, "acceleration_m_s2": 0.5}
    duration = 0.3
    move = stiction.Polynomial.quintic(start, end, duration)
    # The coefficients of x(t) = sum c_k t^k from the six boundary conditions, solved by numpy.
    rows = []
    for t in (0.0, duration):
        rows.append([t**k for k in range(6)])
        rows.append([k * t ** (k - 1) if k >= 1 else 0.0 for k in range(6)])
        rows.append([k * (k - 1) * t ** (k - 2) if k >= 2 else 0.0 for k in range(6)])
    rhs = [start["position_m"], start["velocity_m_s"], start["acceleration_m_s2"]]
    rhs += [end["position_m"], end["velocity_m_s"], end["acceleration_m_s2"]]
    c = np.linalg.solve(np.array(rows), np.array(rhs))
    t = np.linspace(0.0, duration, 301)
    p = np.polynomial.Polynomial(c)
    expected = (p(t), p.deriv(1)(t), p.deriv(2)(t))
    assert_samples(
        move.sample(t), expected, {"position": 1e-2, "velocity": 1e-1, "acceleration": 1.0}
    )
    # The rates left out of a state are zero.
    rest = stiction.Polynomial.quintic({"position_m": 0.0}, {"position_m": 2e-3}, 0.5)
    # Positions of 2e-3 m: a few roundings of 4e-19 m each, well inside 1e-17 m.
    np.testing.assert_allclose(
        rest.sample(t)["position"], minimum_jerk(t, 0.0, 2e-3, 0.5)[0], rtol=0, atol=1e-17
    )
    assert rest.to_dict()["start"] == {
        "position_m": 0.0,
        "velocity_m_s": 0.0,
        "acceleration_m_s2": 0.0,
    }


OUT_AND_BACK = {
    "start_m": 0.0,
    "segments": [
        {"move_to_m": 2e-3, "shape": {"minimum_jerk_s": 0.5}},
        {"dwell_s": 0.2},
        {"move_to_m": -1e-3, "shape": {"limits": LIMITS}},
        {"move_to_m": 0.0, "shape": {"cubic_s": 0.25}},
    ],
}


def test_a_sequence_joins_its_moves_and_holds_its_dwells():
    sequence = stiction.Sequence(OUT_AND_BACK)
    back = stiction.Profile(start_m=2e-3, end_m=-1e-3, limits=LIMITS)
    # 0.5 s out, 0.2 s of rest, the profile back, the 0.25 s cubic.
    assert sequence.duration == pytest.approx(0.7 + back.duration + 0.25, rel=1e-15)
    scale = {"position": 2e-3, "velocity": 1e-2, "acceleration": 1.0}
    t = np.linspace(0.0, 0.5, 201)
    assert_samples(sequence.sample(t), minimum_jerk(t, 0.0, 2e-3, 0.5), scale)
    # The dwell holds the end of the move exactly.
    dwell = sequence.sample(np.linspace(0.5, 0.7, 41)[:-1])
    np.testing.assert_array_equal(dwell["position"], np.full(40, 2e-3))
    np.testing.assert_array_equal(dwell["velocity"], np.zeros(40))
    np.testing.assert_array_equal(dwell["acceleration"], np.zeros(40))
    # The limited move is the profile between the same ends (up to the join, where the next
    # move's acceleration takes over).
    t = 0.7 + np.linspace(0.0, back.duration, 201)[:-1]
    expected = back.sample(t - 0.7)
    assert_samples(
        sequence.sample(t), [expected[k] for k in ("position", "velocity", "acceleration")], scale
    )
    # The cubic is the rest-to-rest Hermite cubic.
    start = 0.7 + back.duration
    t = start + np.linspace(0.0, 0.25, 101)[:-1]
    assert_samples(sequence.sample(t), cubic_hermite(t - start, -1e-3, 0.0, 0.0, 0.0, 0.25), scale)
    # It rests at its start before t = 0 and at its last target after the end.
    np.testing.assert_array_equal(sequence.sample([-1.0, 10.0])["position"], [0.0, 0.0])
    assert sequence.to_dict() == OUT_AND_BACK


def test_a_sequence_of_points_in_space_moves_along_straight_lines():
    start, target = np.array([0.0, 0.0, 0.2]), np.array([1e-3, -2e-3, 0.2005])
    sequence = stiction.Sequence(
        start_m=list(start),
        segments=[{"move_to_m": list(target), "shape": {"minimum_jerk_s": 0.5}}, {"dwell_s": 0.1}],
    )
    assert sequence.duration == pytest.approx(0.6, rel=1e-15)
    t = np.linspace(0.0, 0.5, 101)
    s = sequence.sample(t)
    assert s["position"].shape == (101, 3)
    unit = minimum_jerk(t, 0.0, 1.0, 0.5)
    expected = [start + np.outer(unit[0], target - start)]
    expected += [np.outer(rate, target - start) for rate in unit[1:]]
    assert_samples(s, expected, {"position": 0.2, "velocity": 1e-2, "acceleration": 1e-1})
    np.testing.assert_array_equal(sequence.sample(0.55)["position"], target)
    assert sequence.sample(np.zeros((2, 4)))["velocity"].shape == (2, 4, 3)


LIMITS_3 = [
    {"velocity_m_s": 0.05, "acceleration_m_s2": 1.0},
    {"velocity_m_s": 0.02, "acceleration_m_s2": 0.5, "jerk_m_s3": 20.0},
    {"velocity_m_s": 0.1, "acceleration_m_s2": 2.0},
]
START_3, END_3 = [0.0, 1e-3, 0.0], [0.01, -4e-3, 2e-3]


def test_synchronized_axes_arrive_together_with_the_slowest():
    move = stiction.Synchronized(start_m=START_3, end_m=END_3, limits=LIMITS_3)
    assert move.axes == 3
    alone = [
        stiction.Profile(start_m=a, end_m=b, limits=limits)
        for a, b, limits in zip(START_3, END_3, LIMITS_3)
    ]
    slowest = max(p.duration for p in alone)
    assert move.duration == slowest
    end = move.sample([slowest, slowest + 1.0])
    np.testing.assert_array_equal(end["position"], [END_3, END_3])
    # At rest there, to the rounding of the stretched profiles' last phase.
    np.testing.assert_allclose(end["velocity"], np.zeros((2, 3)), rtol=0, atol=1e-16)
    # Just before the end every axis is still on its way.
    before = move.sample(0.95 * slowest)["position"]
    assert np.all(np.abs(before - END_3) > 0)
    assert np.all(np.abs(move.sample(0.95 * slowest)["velocity"]) > 0)
    # The slowest axis is its own fastest profile; each axis is its profile stretched.
    t = np.linspace(0.0, slowest, 301)
    s = move.sample(t)
    assert s["position"].shape == (301, 3)
    for i, (a, b, limits) in enumerate(zip(START_3, END_3, LIMITS_3)):
        axis = stiction.Profile(start_m=a, end_m=b, limits=limits, duration_s=slowest).sample(t)
        # The same stretched profile, sampled through the synchronised move: values up to 2
        # (m, m/s, m/s^2) agree to a few roundings of 2.2e-16 each, inside 1e-15.
        for key in ("position", "velocity", "acceleration"):
            np.testing.assert_allclose(s[key][:, i], axis[key], rtol=0, atol=1e-15)
    # A prescribed duration stretches every axis to it.
    slow = stiction.Synchronized(start_m=START_3, end_m=END_3, limits=LIMITS_3, duration_s=1.0)
    assert slow.duration == 1.0
    np.testing.assert_array_equal(slow.sample(1.0)["position"], END_3)


def test_synchronized_takes_one_limit_for_every_axis_and_one_to_six_axes():
    for n in range(1, 7):
        start, end = [0.0] * n, [1e-3 * (k + 1) for k in range(n)]
        move = stiction.Synchronized(start_m=start, end_m=end, limits=LIMITS)
        # The longest move is the slowest under the same limits.
        assert move.duration == stiction.Profile(start_m=0.0, end_m=end[-1], limits=LIMITS).duration
        assert move.sample([0.0, 0.1])["position"].shape == (2, n)
        np.testing.assert_array_equal(move.sample(move.duration)["position"], end)
        assert move.to_dict()["limits"] == LIMITS


def new_generators():
    return [
        stiction.Polynomial.cubic(0.0, 0.01, 1e-3, 0.0, 0.3),
        stiction.Polynomial.quintic(
            {"position_m": 0.0, "velocity_m_s": 0.01}, {"position_m": 1e-3}, 0.3
        ),
        stiction.Polynomial.minimum_jerk(0.0, 1e-3, 0.3),
        stiction.Sequence(OUT_AND_BACK),
        stiction.Sequence(
            start_m=[0.0, 0.0, 0.1],
            segments=[{"move_to_m": [1e-3, 0, 0.1], "shape": {"limits": LIMITS}}],
        ),
        stiction.Synchronized(start_m=START_3, end_m=END_3, limits=LIMITS_3),
        stiction.Synchronized(start_m=[0.0], end_m=[1e-3], limits=LIMITS, duration_s=0.5),
    ]


NEW_IDS = [
    "cubic",
    "quintic",
    "minimum-jerk",
    "sequence",
    "sequence-3d",
    "synchronized",
    "synchronized-1",
]


@pytest.mark.parametrize("generator", new_generators(), ids=NEW_IDS)
def test_new_generators_pickle_and_rebuild_from_their_dicts(generator):
    cls = type(generator)
    t = np.linspace(-0.1, 1.5, 33)
    for copy in (
        pickle.loads(pickle.dumps(generator)),
        cls(**generator.to_dict()),
        cls(generator.to_dict()),
    ):
        assert type(copy) is cls
        assert copy.to_dict() == generator.to_dict()
        assert copy.duration == generator.duration
        for key, value in generator.sample(t).items():
            np.testing.assert_array_equal(copy.sample(t)[key], value)


@pytest.mark.parametrize("generator", new_generators(), ids=NEW_IDS)
def test_new_generators_refuse_bad_times(generator):
    for t in ([0.0, math.nan], math.inf):
        with pytest.raises(stiction.ConfigError) as raised:
            generator.sample(t)
        assert raised.value.parameter == "t"
    with pytest.raises((TypeError, ValueError)):
        generator.sample(["a"])
    with pytest.raises((TypeError, ValueError)):
        generator.sample(None)


def raises_config(parameter, build):
    with pytest.raises(stiction.ConfigError) as raised:
        build()
    assert raised.value.parameter == parameter, str(raised.value)
    assert isinstance(raised.value, ValueError)


def test_bad_polynomials_name_their_parameter():
    P = stiction.Polynomial
    raises_config("x0", lambda: P.cubic(math.nan, 0.0, 1.0, 0.0, 1.0))
    raises_config("v1", lambda: P.cubic(0.0, 0.0, 1.0, math.inf, 1.0))
    raises_config("duration", lambda: P.cubic(0.0, 0.0, 1.0, 0.0, -1.0))
    raises_config("duration", lambda: P.minimum_jerk(0.0, 1.0, 0.0))
    raises_config("x1", lambda: P.minimum_jerk(0.0, math.nan, 1.0))
    raises_config("duration", lambda: P.minimum_jerk(0.0, 1.0, math.nan))
    raises_config(
        "start.acceleration",
        lambda: P.quintic(
            {"position_m": 0.0, "acceleration_m_s2": math.nan}, {"position_m": 1.0}, 1.0
        ),
    )
    # Positions that overflow name the position, rates that overflow the duration.
    raises_config(
        "end.position", lambda: P.quintic({"position_m": -1e308}, {"position_m": 1e308}, 1.0)
    )
    raises_config("duration", lambda: P.quintic({"position_m": 0.0}, {"position_m": 1e300}, 1e-300))
    raises_config(
        "duration",
        lambda: P({"kind": "minimum_jerk", "x0_m": 0.0, "x1_m": 1.0, "duration_s": -2.0}),
    )
    for bad in (
        lambda: P.cubic("a", 0.0, 1.0, 0.0, 1.0),
        lambda: P.cubic(None, 0.0, 1.0, 0.0, 1.0),
        lambda: P.quintic([0.0, 0.0, 0.0, 0.0], {"position_m": 1.0}, 1.0),
        lambda: P.quintic("rest", {"position_m": 1.0}, 1.0),
        lambda: P.quintic({"position_m": "0"}, {"position_m": 1.0}, 1.0),
        lambda: P.quintic({"velocity_m_s": 0.0}, {"position_m": 1.0}, 1.0),
        lambda: P.quintic({"position_m": 0.0, "jerk": 1.0}, {"position_m": 1.0}, 1.0),
        lambda: P({"kind": "septic", "duration_s": 1.0}),
        lambda: P({"x0_m": 0.0, "x1_m": 1.0, "duration_s": 1.0}),
        lambda: P(
            {"kind": "minimum_jerk", "x0_m": 0.0, "x1_m": 1.0, "duration_s": 1.0, "v0_m_s": 0.0}
        ),
        lambda: P({"kind": "cubic", "x0_m": 0.0, "x1_m": 1.0, "duration_s": 1.0}),
        lambda: P(),
        lambda: P(3.0),
    ):
        with pytest.raises(TypeError):
            bad()


def sequence(*segments, start_m=0.0):
    return stiction.Sequence(start_m=start_m, segments=list(segments))


def test_bad_sequences_name_their_parameter():
    move = {"move_to_m": 1e-3, "shape": {"cubic_s": 0.1}}
    # 64 segments fit, 65 do not.
    assert sequence(*[move] * 64).duration == pytest.approx(6.4, rel=1e-14)
    raises_config("segments", lambda: sequence(*[move] * 65))
    raises_config("segments", lambda: sequence(*[{"dwell_s": 0.1}] * 1000))
    raises_config("start", lambda: sequence(move, start_m=math.nan))
    raises_config("start", lambda: sequence(move, start_m=[0.0, math.inf, 0.0]))
    raises_config("segments[1].duration", lambda: sequence(move, {"dwell_s": -0.1}))
    raises_config("segments[1].duration", lambda: sequence(move, {"dwell_s": math.nan}))
    raises_config(
        "segments[0].duration", lambda: sequence({"move_to_m": 1.0, "shape": {"cubic_s": -1.0}})
    )
    raises_config(
        "segments[0].duration",
        lambda: sequence({"move_to_m": 1.0, "shape": {"minimum_jerk_s": 0.0}}),
    )
    raises_config(
        "segments[2].target",
        lambda: sequence(move, move, {"move_to_m": math.nan, "shape": {"cubic_s": 1.0}}),
    )
    raises_config(
        "segments[0].target", lambda: sequence({"move_to_m": 1.7e308, "shape": {"cubic_s": 1.0}})
    )
    raises_config(
        "segments[0].duration", lambda: sequence({"move_to_m": 1e300, "shape": {"cubic_s": 1e-300}})
    )
    raises_config(
        "segments[0].velocity",
        lambda: sequence({"move_to_m": 1.0, "shape": {"limits": {**LIMITS, "velocity_m_s": 0.0}}}),
    )
    raises_config(
        "segments[0].jerk",
        lambda: sequence({"move_to_m": 1.0, "shape": {"limits": {**LIMITS, "jerk_m_s3": -1.0}}}),
    )
    for bad in (
        # A point in space among scalars, and the reverse: the start sets the points' type.
        lambda: sequence({"move_to_m": [0.0, 0.0, 1.0], "shape": {"cubic_s": 1.0}}),
        lambda: sequence(move, start_m=[0.0, 0.0, 0.0]),
        lambda: sequence({"move_to_m": [0.0, 1.0], "shape": {"cubic_s": 1.0}}),
        lambda: sequence({"move_to_m": "far", "shape": {"cubic_s": 1.0}}),
        lambda: sequence({"move_to_m": 1.0}),
        lambda: sequence({"move_to_m": 1.0, "shape": {}}),
        lambda: sequence({"move_to_m": 1.0, "shape": {"cubic_s": 1.0, "minimum_jerk_s": 1.0}}),
        lambda: sequence({"move_to_m": 1.0, "shape": {"septic_s": 1.0}}),
        lambda: sequence({"move_to_m": 1.0, "dwell_s": 1.0, "shape": {"cubic_s": 1.0}}),
        lambda: sequence({"dwell_s": 1.0, "shape": {"cubic_s": 1.0}}),
        lambda: sequence({}),
        lambda: sequence({"wait_s": 1.0}),
        lambda: sequence(3.0),
        lambda: sequence(move, start_m=None),
        lambda: stiction.Sequence(start_m=0.0, segments={"dwell_s": 1.0}),
        lambda: stiction.Sequence(segments=[move]),
    ):
        with pytest.raises(TypeError):
            bad()


def test_integers_beyond_a_float_or_u64_are_errors_not_crashes():
    # As for every configuration (test_errors.py): an OverflowError, or a TypeError.
    for build in (
        lambda: stiction.Polynomial.cubic(10**400, 0.0, 1.0, 0.0, 1.0),
        lambda: stiction.Polynomial.minimum_jerk(0.0, 1.0, 2**70 * 10**300),
        lambda: sequence({"dwell_s": 2**64}),
        lambda: stiction.Synchronized(start_m=[0.0], end_m=[2**64], limits=LIMITS),
    ):
        with pytest.raises((TypeError, OverflowError)):
            build()


def test_bad_synchronized_moves_name_their_parameter():
    S = stiction.Synchronized
    raises_config("start", lambda: S(start_m=[], end_m=[], limits=LIMITS))
    raises_config("start", lambda: S(start_m=[0.0] * 7, end_m=[1.0] * 7, limits=LIMITS))
    raises_config("end", lambda: S(start_m=[0.0, 0.0], end_m=[1.0], limits=LIMITS))
    raises_config("limits", lambda: S(start_m=START_3, end_m=END_3, limits=LIMITS_3[:2]))
    raises_config("limits", lambda: S(start_m=START_3, end_m=END_3, limits=[]))
    raises_config("end[1]", lambda: S(start_m=START_3, end_m=[0.0, math.nan, 0.0], limits=LIMITS))
    raises_config("start[2]", lambda: S(start_m=[0.0, 0.0, math.inf], end_m=END_3, limits=LIMITS))
    raises_config(
        "limits.velocity",
        lambda: S(start_m=START_3, end_m=END_3, limits={**LIMITS, "velocity_m_s": -1.0}),
    )
    bad_limits = [LIMITS_3[0], {**LIMITS, "acceleration_m_s2": math.nan}, LIMITS_3[2]]
    raises_config(
        "limits[1].acceleration", lambda: S(start_m=START_3, end_m=END_3, limits=bad_limits)
    )
    raises_config(
        "duration", lambda: S(start_m=START_3, end_m=END_3, limits=LIMITS_3, duration_s=0.01)
    )
    raises_config(
        "duration", lambda: S(start_m=START_3, end_m=END_3, limits=LIMITS_3, duration_s=-1.0)
    )
    raises_config(
        "duration", lambda: S(start_m=START_3, end_m=END_3, limits=LIMITS_3, duration_s=math.nan)
    )
    for bad in (
        lambda: S(start_m=0.0, end_m=[1.0], limits=LIMITS),
        lambda: S(start_m=["a"], end_m=[1.0], limits=LIMITS),
        lambda: S(start_m=[0.0], end_m=[1.0], limits=3.0),
        lambda: S(start_m=[0.0], end_m=[1.0], limits={"velocity_m_s": 1.0}),
        lambda: S(start_m=[0.0], end_m=[1.0], limits=[{**LIMITS, "speed": 1.0}]),
        lambda: S(start_m=[0.0], end_m=[1.0]),
        lambda: S(start_m=[0.0], end_m=[1.0], limits=LIMITS, duration_s="long"),
        lambda: S({"start_m": [0.0]}, end_m=[1.0], limits=LIMITS),
    ):
        with pytest.raises(TypeError):
            bad()
