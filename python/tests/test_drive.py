"""The drive train from Python: the real drive's preset dict, the ideal drive by default (the
same record bit for bit as an empty `drive`), the real drive in `simulate`, `frequency_response`
and `autotune`, and a bad table named by its parameter."""

import numpy as np
import pytest

import stiction


def sine(period_s=1e-3, seconds=1.0):
    t = np.arange(0.0, seconds, period_s)
    return 1e-3 * np.sin(2 * np.pi * t), 2e-3 * np.pi * np.cos(2 * np.pi * t)


def pid():
    return stiction.Pid(stiction.pid_config(2606.0, 1.091e5, 20.73), period_s=1e-3)


def test_the_real_drive_is_a_dict_of_the_three_elements():
    real = stiction.real_drive()
    assert set(real) == {"coil", "transmission", "cogging"}
    assert real["coil"]["loop_rate_hz"] == 20e3
    assert real["transmission"]["resonance_hz"] == 400.0
    assert real["cogging"]["pitch_m"] == 2e-3


def test_the_ideal_drive_is_the_default_and_the_real_drive_runs():
    friction = stiction.Stribeck.paper(0.4)
    actuator = stiction.paper_actuator()
    position, velocity = sine()
    ideal = stiction.simulate(pid(), friction, actuator, position, velocity)
    empty = stiction.simulate(pid(), friction, actuator, position, velocity, drive={})
    assert np.array_equal(ideal["true_position_m"], empty["true_position_m"])
    real = stiction.simulate(
        pid(), friction, actuator, position, velocity, drive=stiction.real_drive()
    )
    assert np.all(np.isfinite(real["true_position_m"]))
    error = np.abs(real["true_position_m"] - real["reference_m"]).max()
    assert 1e-6 < error < 1e-3
    assert not np.array_equal(real["true_position_m"], ideal["true_position_m"])


def test_the_real_drive_is_measured_and_tuned():
    friction = stiction.Coulomb(coulomb_n=0.0, viscous_n_s_per_m=0.0)
    actuator = stiction.paper_actuator()
    tuned = stiction.autotune(
        stiction.Coulomb(coulomb_n=0.36, viscous_n_s_per_m=0.0),
        actuator,
        1.5,
        20.0,
        drive=stiction.real_drive(),
    )
    law = stiction.Pid(tuned["pid"], period_s=1e-3)
    # The drive's linear part (no cogging): within the tuner's goals (10 %, 5 degrees), as the
    # Rust test measures it.
    linear = {k: v for k, v in stiction.real_drive().items() if k != "cogging"}
    (r,) = stiction.frequency_response(
        law, friction, actuator, np.geomspace(10.0, 40.0, 15), [0.2], drive=linear
    )
    assert r["crossover_hz"] == pytest.approx(20.0, rel=0.10)
    assert r["phase_margin_deg"] == pytest.approx(45.0, abs=5.0)


def test_a_bad_drive_is_named():
    real = stiction.real_drive()
    real["cogging"]["pitch_m"] = 0.0
    position, velocity = sine()
    with pytest.raises(stiction.ConfigError) as error:
        stiction.simulate(
            pid(), stiction.Coulomb.paper(0.4), stiction.paper_actuator(), position, velocity,
            drive=real,
        )
    assert error.value.parameter == "pitch"
    light = dict(stiction.paper_actuator(), mass_kg=0.02)
    with pytest.raises(stiction.ConfigError) as error:
        stiction.simulate(
            pid(), stiction.Coulomb.paper(0.4), light, position, velocity,
            drive=stiction.real_drive(),
        )
    assert error.value.parameter == "load_mass"
