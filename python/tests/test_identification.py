"""Friction identification from numpy arrays: the Rust end-to-end test's sum of sines, the
example's fields, the built-in experiment's log, and bad logs."""

import math

import numpy as np
import pytest

import stiction

# The Rust tests' plant (tests/identification_end_to_end.rs): the paper's actuator with
# F_c 0.4 N, F_s 0.6 N, v_s 1 mm/s, exponent 2, viscous 2 N s/m.
PAPER_ACTUATOR = stiction.paper_actuator()
TRUTH = {
    "coulomb_n": 0.4,
    "stiction_n": 0.6,
    "stribeck_velocity_m_s": 1e-3,
    "exponent": 2.0,
    "viscous_n_s_per_m": 2.0,
}
KEYS = [
    "mass_kg",
    "coulomb_n",
    "coulomb_positive_n",
    "coulomb_negative_n",
    "viscous_n_s_per_m",
    "viscous_positive_n_s_per_m",
    "viscous_negative_n_s_per_m",
    "stiction_n",
    "stiction_positive_n",
    "stiction_negative_n",
    "breakaway_n",
    "breakaway_positive_n",
    "breakaway_negative_n",
    "stribeck_velocity_m_s",
    "exponent",
    "stiffness_n_per_m",
]


def sum_of_sines_log():
    """`paper_simulation(friction, ideal).record(&sines, 8.0)` of the Rust test: the sum of
    0.5 mm at 1 s, 0.4 mm at 0.37 s and 0.2 mm at 0.13 s (each ramped in over its period) under
    the 20 Hz pole-placement PID of the paper's 1 kHz axis, the velocity filtered over 1 ms."""
    t = np.arange(8001) * 1e-3
    reference = {"position": 0.0, "velocity": 0.0, "acceleration": 0.0}
    for amplitude, period in [(0.5e-3, 1.0), (0.4e-3, 0.37), (0.2e-3, 0.13)]:
        sine = stiction.Sine(
            amplitude_m=amplitude,
            period_s=period,
            offset_m=0.0,
            phase_rad=0.0,
            ramp_time_s=period,
            accept_velocity_step=False,
        ).sample(t)
        reference = {k: reference[k] + sine[k] for k in reference}
    pid = stiction.design(PAPER_ACTUATOR, 2.0 * math.pi * 20.0, 3.0)["pid"]
    sensing = {
        "position": {"resolution_m": 0.0, "noise_std_m": 0.0, "delayed": False, "seed": 0},
        "velocity": {"filter": {"first-order": {"time_constant_s": 1e-3}}},
    }
    record = stiction.simulate(
        stiction.Pid(pid, period_s=1e-3),
        stiction.Stribeck(TRUTH),
        PAPER_ACTUATOR,
        reference["position"],
        reference["velocity"],
        reference["acceleration"],
        sensing=sensing,
    )
    return record["time_s"], record["measured_position_m"], record["current_a"]


def test_a_sum_of_sines_gives_mass_coulomb_and_viscous_and_warns_of_the_rest():
    report = stiction.identify(*sum_of_sines_log(), 0.8)
    assert list(report) == KEYS + [
        "damping_n_s_per_m",
        "rms_residual_n",
        "force_constant_n_per_a",
        "std_errors",
        "warnings",
    ]
    assert list(report["std_errors"]) == KEYS
    assert report["force_constant_n_per_a"] == 0.8
    # The Rust test's bound, noise-free: the linear fit's parameters within 2 %.
    for key, truth in [
        ("mass_kg", 0.044),
        ("coulomb_positive_n", 0.4),
        ("coulomb_negative_n", 0.4),
        ("viscous_positive_n_s_per_m", 2.0),
        ("viscous_negative_n_s_per_m", 2.0),
    ]:
        assert report[key] == pytest.approx(truth, rel=0.02), key
        assert 0.0 < report["std_errors"][key] < math.inf, key
    # What the sines do not excite is reported, not guessed.
    warned = " ".join(report["warnings"])
    for name in ["breakaway_positive", "breakaway_negative", "stribeck_velocity", "exponent"]:
        assert f"`{name}`" in warned, name
    assert "`stiffness`" in warned and "`damping`" in warned
    assert report["stiffness_n_per_m"] is None and report["damping_n_s_per_m"] is None


def test_the_experiment_log_is_the_built_in_plant_s():
    log = stiction.identification_experiment()
    assert list(log) == ["time_s", "position_m", "current_a", "velocity_m_s", "force_n"]
    n = len(log["time_s"])
    # 20 kHz for the experiment's 21 s (measured: 417450 rows).
    assert 20.0 < n * 5e-5 < 22.0
    np.testing.assert_allclose(np.diff(log["time_s"]), 5e-5, rtol=1e-9)
    # The paper's 3 A current limit; the moves reach the experiment's 20 mm/s both ways.
    assert np.abs(log["current_a"]).max() <= 3.0
    assert log["velocity_m_s"].max() > 0.019 and log["velocity_m_s"].min() < -0.019
    # Ideal sensor: the readings are the plant's positions, starting at the experiment's start.
    assert log["position_m"][0] == -0.5e-3


def test_bad_logs_are_refused():
    t, x, i = sum_of_sines_log()
    with pytest.raises(stiction.StictionError, match="position"):
        stiction.identify(t, x[:-1], i, 0.8)
    bad = x.copy()
    bad[10] = math.nan
    with pytest.raises(stiction.StictionError):
        stiction.identify(t, bad, i, 0.8)
    uneven = t.copy()
    uneven[5] += 4e-4
    with pytest.raises(stiction.StictionError):
        stiction.identify(uneven, x, i, 0.8)
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.identify(t, x, i, -0.8)
    assert raised.value.parameter == "force_constant"
    with pytest.raises(stiction.StictionError):
        stiction.identify(t[:20], x[:20], i[:20], 0.8)
    with pytest.raises((TypeError, ValueError)):
        stiction.identify(np.zeros((2, 2)), x, i, 0.8)
    with pytest.raises((TypeError, ValueError)):
        stiction.identify(["a"], ["b"], ["c"], 0.8)
