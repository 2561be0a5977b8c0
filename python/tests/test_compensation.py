"""Slotine-Li, the compensators and `Compensated`: the Rust examples' values, stepping equal to
`simulate`, dicts, pickling, and errors."""

import math
import pickle

import numpy as np
import pytest

import stiction
from stiction.sweep import METHODS, controller

from conftest import ACTUATOR

LIMITED = {**ACTUATOR, "current_limit_a": 3.0}


def slotine_li_config(mass, kd, lambda_, gamma):
    """`SlotineLiConfig::new(mass, kd, lambda, gamma)` as a dict: the latched sign of the command
    velocity, no hysteresis, no robustness modifications, no limits."""
    return {
        "mass_a_s2_per_m": mass,
        "kd_a_s_per_m": kd,
        "lambda_per_s": lambda_,
        "gamma_a_per_m": gamma,
        "initial_estimate_a": 0.0,
        "velocity": "command",
        "hysteresis_m_s": 0.0,
        "projection_a": {},
        "leakage_per_s": 0.0,
        "dead_zone_m_s": 0.0,
        "output_limits_a": {},
    }


def test_slotine_li_adapts_as_in_the_rust_example():
    # The `SlotineLi` doc example: 10 um behind a forward move, the estimate grows.
    law = stiction.SlotineLi(slotine_li_config(0.055, 25.0, 100.0, 500.0), period_s=1e-3)
    out = law.step(1e-5, 1e-3, 0.0, 1e-3)
    assert law.estimate > 0.0
    assert out["integral"] == law.estimate
    # phi = e' + lambda e = 1e-3 m/s, so one backward-Euler step of Eq. 8 gives
    # h gamma phi = 1e-3 * 500 * 1e-3 A; the PD part is kd lambda e = 25 * 100 * 1e-5 A.
    assert law.estimate == pytest.approx(5e-4, rel=1e-12)  # a few roundings of ~1e-16
    assert out["proportional"] == pytest.approx(0.025, rel=1e-12)
    law.reset()
    assert law.estimate == 0.0


def test_friction_feedforward_as_in_the_rust_example():
    # The compensation module's doc example: PID plus Coulomb feed-forward of 0.4 N at 0.8 N/A
    # within 3 A; on target and moving forward the feed-forward alone drives 0.5 A.
    feedforward = stiction.FrictionFeedforward(
        friction={
            "coulomb_n": 0.4,
            "stiction_n": 0.4,
            "stribeck_velocity_m_s": 1.0,
            "viscous_n_s_per_m": 0.0,
        },
        mass_kg=0.0,
        force_constant_n_per_a=0.8,
        velocity="command",
        sign="hard",
    )
    pid = stiction.Pid(stiction.pid_config(2600.0, 1.1e5, 20.7), period_s=1e-3)
    law = stiction.Compensated(pid, feedforward, {"min": -3.0, "max": 3.0})
    out = law.step(0.0, 1e-3, 0.0, 1e-3)
    assert out["command"] == 0.5
    assert out["feedforward"] == 0.5
    assert law.compensation == 0.5


def test_dither_as_in_the_rust_example():
    # 0.5 A at 250 Hz sampled at 1 kHz: 0, 0.5, 0, -0.5 (sin of multiples of pi/2, to 1e-12).
    law = stiction.Compensated(
        stiction.Pid(stiction.pid_config(0.0, 0.0, 0.0), period_s=1e-3),
        stiction.Dither(amplitude_a=0.5, frequency_hz=250.0, phase_rad=0.0),
    )
    commands = [law.step(0.0, 0.0, 0.0, 0.0)["command"] for _ in range(4)]
    np.testing.assert_allclose(commands, [0.0, 0.5, 0.0, -0.5], atol=1e-12)


def test_the_sweep_builds_every_method_of_the_comparison():
    # Every method of the comparison has its classes in the binding, so the sweep runs them all.
    assert list(METHODS) == stiction.methods()


@pytest.mark.parametrize("method", sorted(METHODS))
def test_stepping_equals_the_simulation(method, stribeck):
    law = controller(method, LIMITED, 2.0 * math.pi * 20.0, stribeck)
    t = np.arange(400) * 1e-3
    w = 2.0 * math.pi
    record = stiction.simulate(
        law, stribeck, LIMITED, 1.5e-3 * np.sin(w * t), 1.5e-3 * w * np.cos(w * t)
    )
    # The simulation ran a fresh copy: the object starts from its initial state.
    for k in range(len(t)):
        out = law.step(
            record["reference_m"][k],
            record["reference_velocity_m_s"][k],
            record["measured_position_m"][k],
            record["velocity_estimate_m_s"][k],
        )
        # The same Rust law on the same inputs: bit for bit.
        assert out["command"] == record["command_a"][k], k
        assert out["feedforward"] == record["feedforward_a"][k], k


@pytest.mark.parametrize("method", sorted(METHODS))
def test_every_method_tracks_the_sine(method, stribeck):
    t = np.arange(2001) * 1e-3
    w = 2.0 * math.pi
    law = controller(method, LIMITED, 2.0 * math.pi * 20.0, stribeck)
    record = stiction.simulate(
        law, stribeck, LIMITED, 1.5e-3 * np.sin(w * t), 1.5e-3 * w * np.cos(w * t)
    )
    error = np.abs(record["reference_m"] - record["true_position_m"])[1000:].max()
    # Measured: 19 um (LuGre observer) to 0.24 mm (PID) at 20 Hz; all within a fifth of the
    # 1.5 mm amplitude, none exact.
    assert 0.0 < error < 0.3e-3
    assert np.all(np.abs(record["command_a"]) <= 3.0)


@pytest.mark.parametrize("method", sorted(METHODS))
def test_every_method_pickles_and_restarts(method, stribeck):
    law = controller(method, LIMITED, 2.0 * math.pi * 20.0, stribeck)
    first = law.step(1e-4, 1e-3, 0.0, 0.0)
    law.step(2e-4, 1e-3, 0.0, 0.0)
    copy = pickle.loads(pickle.dumps(law))
    assert type(copy) is type(law)
    assert copy.to_dict() == law.to_dict()
    # The copy is fresh: its first step is the original's first.
    assert copy.step(1e-4, 1e-3, 0.0, 0.0) == first
    law.reset()
    assert law.step(1e-4, 1e-3, 0.0, 0.0) == first


def test_compensators_rebuild_from_their_dicts(stribeck):
    design = stiction.method_design(LIMITED, 2.0 * math.pi * 20.0, 3.0, stribeck)
    for cls, key in [
        (stiction.FrictionFeedforward, "feedforward"),
        (stiction.DisturbanceObserver, "observer"),
        (stiction.LuGreObserver, "lugre"),
        (stiction.Dither, "dither"),
    ]:
        compensator = cls(design[key])
        assert compensator.to_dict() == design[key]
        assert cls(**compensator.to_dict()) == compensator
        assert pickle.loads(pickle.dumps(compensator)) == compensator
    law = stiction.SlotineLi(design["slotine_li"], period_s=1e-3)
    assert stiction.SlotineLi(**law.to_dict(), period_s=1e-3).to_dict() == design["slotine_li"]


def test_the_compensated_limits_default_to_the_pid_s(stribeck):
    design = stiction.method_design(LIMITED, 2.0 * math.pi * 20.0, 3.0, stribeck)
    law = stiction.Compensated(stiction.Pid(design["pid"], period_s=1e-3), stiction.Dither(design["dither"]))
    assert law.to_dict()["output_limits_a"] == {"min": -3.0, "max": 3.0}
    assert law.to_dict()["controller"] == design["pid"]


def test_a_bad_compensator_parameter_names_it(stribeck):
    design = stiction.method_design(LIMITED, 2.0 * math.pi * 20.0, 3.0, stribeck)
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.DisturbanceObserver({**design["observer"], "bandwidth_rad_s": -1.0})
    assert raised.value.parameter == "bandwidth"
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.SlotineLi({**design["slotine_li"], "lambda_per_s": math.nan}, period_s=1e-3)
    assert raised.value.parameter == "lambda"
    with pytest.raises(TypeError, match="missing field"):
        stiction.Dither(amplitude_a=0.5)


def test_wrong_parts_are_type_errors(stribeck):
    design = stiction.method_design(LIMITED, 2.0 * math.pi * 20.0, 3.0, stribeck)
    with pytest.raises(TypeError, match="compensator"):
        stiction.Compensated(stiction.Pid(design["pid"], period_s=1e-3), stribeck)
    with pytest.raises(TypeError, match="controller"):
        stiction.Compensated(
            stiction.SlotineLi(design["slotine_li"], period_s=1e-3), stiction.Dither(design["dither"])
        )
    with pytest.raises(stiction.ConfigError):
        stiction.Compensated(
            stiction.Pid(design["pid"], period_s=1e-3),
            stiction.Dither(design["dither"]),
            {"min": 1.0, "max": -1.0},
        )


@pytest.mark.parametrize("period", [0.0, -1e-3, math.nan])
def test_a_bad_period_is_a_config_error(period, stribeck):
    design = stiction.method_design(LIMITED, 2.0 * math.pi * 20.0, 3.0, stribeck)
    for method in ("slotine-li", "dither"):
        with pytest.raises(stiction.ConfigError) as raised:
            METHODS[method](design, period)
        assert raised.value.parameter == "period_s"


def test_a_non_finite_sample_does_not_poison_the_state(stribeck):
    for method in sorted(METHODS):
        law = controller(method, LIMITED, 2.0 * math.pi * 20.0, stribeck)
        law.step(1e-4, 1e-3, 0.0, 0.0)
        law.step(1e-4, 1e-3, math.nan, 0.0)
        assert math.isfinite(law.step(1e-4, 1e-3, 0.0, 0.0)["command"]), method


def test_design_gives_the_pole_placement_gains():
    # The `design` module's doc example: kp = 3 m w^2 / K_t, and no warnings at 20 Hz on 1 kHz;
    # 400 Hz is beyond the sample rate and unstable.
    w = 2.0 * math.pi * 20.0
    gains = stiction.design(ACTUATOR, w)["pid"]["gains"]
    assert gains["kp_a_per_m"] == pytest.approx(3.0 * 0.044 * w * w / 2.0, rel=1e-12)
    assert stiction.design(ACTUATOR, w)["warnings"] == []
    assert len(stiction.design(ACTUATOR, 2.0 * math.pi * 400.0)["warnings"]) == 2
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.design(ACTUATOR, -1.0)
    assert raised.value.parameter == "bandwidth"
