"""The single-axis loop run in Rust: its record, its wiring and exact sticking."""

import math

import numpy as np
import pytest

import stiction

COLUMNS = [
    "time_s",
    "reference_m",
    "reference_velocity_m_s",
    "measured_position_m",
    "velocity_estimate_m_s",
    "true_position_m",
    "true_velocity_m_s",
    "command_a",
    "current_a",
    "proportional_a",
    "integral_a",
    "derivative_a",
    "feedforward_a",
    "friction_n",
]


def sine(n, period=1e-3, amplitude=1.5e-3, frequency=1.0):
    t = np.arange(n) * period
    w = 2.0 * math.pi * frequency
    return amplitude * np.sin(w * t), amplitude * w * np.cos(w * t)


# The control period of the actuator dicts (`conftest.ACTUATOR`), s.
PERIOD_S = 1e-3


def paper_pid():
    return stiction.pid_config(3000.0, 1.5e5, 15.0)


def paper_controller():
    """The PID of `paper_pid`, built for `PERIOD_S`."""
    return stiction.Pid(paper_pid(), period_s=PERIOD_S)


def test_the_record_has_every_column_one_sample_per_period(stribeck, actuator_config):
    position, velocity = sine(500)
    record = stiction.simulate(
        paper_controller(), stribeck, actuator_config, position, velocity
    )
    assert list(record) == COLUMNS
    for column in record.values():
        assert column.shape == (500,) and column.dtype == np.float64
    np.testing.assert_array_equal(record["time_s"], np.arange(500) * 1e-3)
    np.testing.assert_array_equal(record["reference_m"], position)
    # From rest at the first reference.
    assert record["true_position_m"][0] == position[0] and record["true_velocity_m_s"][0] == 0.0


def test_the_commands_are_those_of_the_controller_stepped_on_the_measurements(
    stribeck, actuator_config
):
    position, velocity = sine(300)
    controller = stiction.ReversedPid(paper_pid(), period_s=PERIOD_S)
    record = stiction.simulate(controller, stribeck, actuator_config, position, velocity)
    replay = stiction.ReversedPid(paper_pid(), period_s=PERIOD_S)
    for k in range(300):
        out = replay.step(
            record["reference_m"][k],
            record["reference_velocity_m_s"][k],
            record["measured_position_m"][k],
            record["velocity_estimate_m_s"][k],
        )
        # The same controller on the same inputs: bit for bit.
        assert out["command"] == record["command_a"][k]
        assert out["integral"] == record["integral_a"][k]
    # The simulation ran a fresh copy: the Python object was not stepped.
    assert controller.integral == 0.0


def test_the_axis_sticks_exactly_below_the_breakaway_force(stribeck, actuator_config):
    # 0.1 mm of error under kp = 1000 A/m gives 0.1 A, 0.2 N < F_s = 0.6 N: the mass never moves.
    n = 200
    pid = stiction.Pid(stiction.pid_config(1000.0, 0.0, 0.0), period_s=1e-3)
    reference = np.full(n, 1e-4)
    reference[0] = 0.0
    record = stiction.simulate(pid, stribeck, actuator_config, reference)
    assert np.all(record["true_position_m"] == 0.0)
    assert np.all(record["true_velocity_m_s"] == 0.0)
    # The friction holds the applied force: it opposes 0.2 N.
    np.testing.assert_allclose(record["friction_n"][2:], 0.2, rtol=1e-12)


def test_the_reversed_integral_tracks_the_sine_better_than_the_pid(stribeck, actuator_config):
    position, velocity = sine(2001)
    worst = {}
    for controller in (stiction.Pid, stiction.ReversedPid):
        record = stiction.simulate(
            controller(paper_pid(), period_s=PERIOD_S), stribeck, actuator_config, position, velocity
        )
        worst[controller] = np.abs(record["reference_m"] - record["true_position_m"])[1000:].max()
    # The paper's claim on one axis (measured: 86 um against 22 um over the second second); the
    # PID still tracks, within a tenth of the 1.5 mm amplitude.
    assert worst[stiction.Pid] < 0.15e-3
    assert worst[stiction.ReversedPid] < 0.5 * worst[stiction.Pid]


def test_dahl_friction_runs_in_the_loop_and_saturates_at_its_coulomb_level(actuator_config):
    position, velocity = sine(1001)
    dahl = stiction.Dahl.paper(0.4)
    record = stiction.simulate(paper_controller(), dahl, actuator_config, position, velocity)
    friction = record["friction_n"]
    # The bristle force stays within F_c (Rust keeps |sigma_0 z| <= F_c; 1e-12 relative allows
    # for the rounding of sigma_0 (F_c / sigma_0)), and sliding along the sine brings it to F_c
    # in both directions (measured: 0.4 N to the last bits).
    assert np.all(np.abs(friction) <= 0.4 * (1.0 + 1e-12))
    assert friction.max() > 0.39 and friction.min() < -0.39


def test_the_method_design_takes_dahl_friction_as_coulomb_with_its_stiffness(actuator_config):
    dahl = stiction.Dahl(coulomb_n=0.4, stiffness_n_per_m=2e4)
    design = stiction.method_design(actuator_config, 2.0 * math.pi * 20.0, 3.0, dahl)
    # Rust's nominal friction of a Dahl model: its steady state (Coulomb at F_c, no stiction)
    # and, for the LuGre observer, its own bristle stiffness.
    nominal = design["lugre"]["friction"]
    assert (nominal["coulomb_n"], nominal["stiction_n"], nominal["viscous_n_s_per_m"]) == (
        0.4,
        0.4,
        0.0,
    )
    assert design["feedforward"]["friction"] == nominal
    assert design["lugre"]["stiffness_n_per_m"] == 2e4


def test_sensing_from_a_dict(stribeck, actuator_config):
    sensing = {
        "position": {"resolution_m": 1e-6, "noise_std_m": 0.0, "delayed": False, "seed": 1},
        "velocity": {"filter": {"first-order": {"time_constant_s": 1e-3}}},
    }
    position, velocity = sine(100)
    record = stiction.simulate(
        paper_controller(), stribeck, actuator_config, position, velocity, sensing=sensing
    )
    measured = record["measured_position_m"]
    np.testing.assert_allclose(measured / 1e-6, np.round(measured / 1e-6), atol=1e-6)


def test_mismatched_references_are_refused(stribeck, actuator_config):
    with pytest.raises(ValueError, match="reference_velocity has 3 samples"):
        stiction.simulate(
            paper_controller(), stribeck, actuator_config, np.zeros(4), np.zeros(3)
        )
    with pytest.raises(ValueError, match="empty"):
        stiction.simulate(paper_controller(), stribeck, actuator_config, [])


def test_a_non_finite_reference_names_it(stribeck, actuator_config):
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.simulate(paper_controller(), stribeck, actuator_config, [0.0, math.nan])
    assert raised.value.parameter == "reference_position"


def test_a_two_dimensional_reference_is_refused(stribeck, actuator_config):
    with pytest.raises((TypeError, ValueError)):
        stiction.simulate(paper_controller(), stribeck, actuator_config, np.zeros((2, 2)))


def test_a_bad_actuator_names_its_parameter(stribeck, actuator_config):
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.simulate(
            paper_controller(), stribeck, {**actuator_config, "mass_kg": -1.0}, [0.0]
        )
    assert raised.value.parameter == "mass"


def test_wrong_objects_are_type_errors(stribeck, actuator_config):
    with pytest.raises(TypeError, match="controller"):
        stiction.simulate("pid", stribeck, actuator_config, [0.0])
    with pytest.raises(TypeError, match="friction"):
        stiction.simulate(paper_controller(), {"coulomb_n": 1}, actuator_config, [0.0])


def test_a_seed_beyond_the_i64_range_is_read(stribeck, actuator_config):
    sensing = {
        "position": {"resolution_m": 0.0, "noise_std_m": 1e-6, "delayed": False, "seed": 2**64 - 1},
        "velocity": {"filter": "difference"},
    }
    record = stiction.simulate(
        paper_controller(), stribeck, actuator_config, np.zeros(10), sensing=sensing
    )
    # The noise is on: the readings differ from the true positions.
    assert np.any(record["measured_position_m"] != record["true_position_m"])
    with pytest.raises((TypeError, OverflowError)):
        stiction.simulate(
            paper_controller(),
            stribeck,
            actuator_config,
            np.zeros(10),
            sensing={**sensing, "position": {**sensing["position"], "seed": 2**64}},
        )
