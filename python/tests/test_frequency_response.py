"""The frequency response as numpy arrays (the exact response of a linear axis, one result per
amplitude with friction, bad arguments named) and the relay autotuner (its friction correction,
a PID that meets its request as the frequency response measures it, its failures)."""

import numpy as np
import pytest

import stiction


def linear_axis():
    return stiction.Coulomb(coulomb_n=0.0, viscous_n_s_per_m=0.0)


def test_the_plant_of_a_linear_axis_is_the_exact_sampled_mass():
    pid = stiction.Pid(stiction.pid_config(400.0, 6000.0, 6.0), period_s=1e-3)
    actuator = stiction.paper_actuator()
    frequencies = np.array([2.0, 10.0, 50.0, 150.0])
    (r,) = stiction.frequency_response(
        pid, linear_axis(), actuator, frequencies, [0.2], measure="plant"
    )
    assert r["amplitude_a"] == 0.2
    assert r["response"].dtype == np.complex128
    # The zero-order hold of K_t / (m s²) at 1 kHz, h² (z + 1) / (2 (z - 1)²) K_t / m.
    h = 1e-3
    z = np.exp(1j * 2 * np.pi * r["frequency_hz"] * h)
    exact = 0.8 / 0.044 * h * h * (z + 1) / (2 * (z - 1) ** 2)
    ratio = r["response"] / exact
    # The Rust test's bounds: 0.5 dB and 3 degrees (here within 1e-5 of both).
    assert np.all(np.abs(20 * np.log10(np.abs(ratio))) < 0.5)
    assert np.all(np.abs(np.angle(ratio, deg=True)) < 3.0)
    assert np.all(r["coherence"] > 0.999)
    # The plant has no crossover to report.
    assert r["crossover_hz"] is None


def test_the_open_loop_gives_crossover_and_margin_and_friction_its_amplitude_dependence():
    pid = stiction.Pid(stiction.pid_config(400.0, 6000.0, 6.0), period_s=1e-3)
    actuator = stiction.paper_actuator()
    frequencies = np.geomspace(5.0, 60.0, 12)
    (linear,) = stiction.frequency_response(pid, linear_axis(), actuator, frequencies, [0.2])
    assert 5.0 < linear["crossover_hz"] < 60.0
    assert 0.0 < linear["phase_margin_deg"] < 90.0
    small, large = stiction.frequency_response(
        pid, stiction.Coulomb.paper(0.4), actuator, frequencies, [0.6, 2.0]
    )
    # Friction: the same loop measures differently at two amplitudes.
    assert np.max(np.abs(small["magnitude_db"] - large["magnitude_db"])) > 1.0


def test_bad_arguments_are_named():
    pid = stiction.Pid(stiction.pid_config(400.0, 6000.0, 6.0), period_s=1e-3)
    actuator = stiction.paper_actuator()
    with pytest.raises(stiction.ConfigError) as error:
        stiction.frequency_response(pid, linear_axis(), actuator, [10.0], [-1.0])
    assert error.value.parameter == "amplitudes"
    with pytest.raises(stiction.ConfigError) as error:
        stiction.frequency_response(pid, linear_axis(), actuator, [400.0], [1.0])
    assert error.value.parameter == "frequencies_hz"
    with pytest.raises(ValueError, match="measure"):
        stiction.frequency_response(pid, linear_axis(), actuator, [10.0], [1.0], measure="closed")
    with pytest.raises(TypeError, match="controller"):
        stiction.frequency_response("pid", linear_axis(), actuator, [10.0], [1.0])


def test_the_autotuner_corrects_for_friction_and_tunes_a_pid_that_runs():
    actuator = stiction.paper_actuator()
    # Coulomb friction at 30 % of the 1.5 A relay's force, no viscous part.
    friction = stiction.Coulomb(coulomb_n=0.3 * 1.5 * 0.8, viscous_n_s_per_m=0.0)
    result = stiction.autotune(friction, actuator, 1.5, 20.0, phase_margin_deg=45.0)
    # The Rust suite's goal: within 5 % of the frictionless loop, where the describing
    # function is off by far more.
    gain = result["ultimate_gain_a_per_m"] / result["ultimate_gain_a_per_m_linear"]
    period = result["ultimate_period_s"] / result["ultimate_period_s_linear"]
    assert abs(gain - 1.0) < 0.05 and abs(period - 1.0) < 0.05
    df = result["ultimate_gain_a_per_m_describing_function"]
    assert df / result["ultimate_gain_a_per_m_linear"] > 2.0
    assert abs(result["coulomb_friction_a"] - 0.45) < 0.05 * 0.45
    pid = stiction.Pid(result["pid"], period_s=1e-3)
    (r,) = stiction.frequency_response(
        pid, linear_axis(), actuator, np.geomspace(14.0, 28.0, 9), [0.2]
    )
    # The tuned loop as measured: 10 % and 5 degrees of the request.
    assert abs(r["crossover_hz"] / 20.0 - 1.0) < 0.10
    assert abs(r["phase_margin_deg"] - 45.0) < 5.0


def test_a_failed_or_bad_experiment_is_an_error():
    actuator = stiction.paper_actuator()
    with pytest.raises(stiction.ConfigError) as error:
        stiction.autotune(linear_axis(), actuator, -1.0, 20.0)
    assert error.value.parameter == "relay_amplitude_a"
    with pytest.raises(stiction.ConfigError) as error:
        stiction.autotune(linear_axis(), actuator, 1.0, 1000.0)
    assert error.value.parameter == "crossover_hz"
    # 0.1 A against 0.4 N of Coulomb friction: the axis never moves.
    with pytest.raises(stiction.StictionError, match="no oscillation"):
        stiction.autotune(stiction.Coulomb.paper(0.4), actuator, 0.1, 20.0, timeout_s=5.0)
