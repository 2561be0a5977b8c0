"""PID and reversed PID: configuration, one step at a time, pickling."""

import math
import pickle

import pytest

import stiction


def test_pid_config_is_the_rust_default():
    config = stiction.pid_config(2000.0, 0.0, 0.0)
    assert config["gains"] == {"kp_a_per_m": 2000.0, "ki_a_per_m_s": 0.0, "kd_a_s_per_m": 0.0}
    assert config["anti_windup"] == "clamping"
    # Unbounded limits are left out, as in a file.
    assert config["output_limits_a"] == {}


def test_pid_step_gives_the_command_and_its_terms():
    pid = stiction.Pid(stiction.pid_config(2000.0, 0.0, 0.0), period_s=1e-3)
    out = pid.step(1e-3, 0.0, 0.0, 0.0)
    # 2000 A/m * 1 mm, as in the Rust doc example.
    assert out == {
        "command": 2.0,
        "proportional": 2.0,
        "integral": 0.0,
        "derivative": 0.0,
        "feedforward": 0.0,
    }


def test_the_reversed_integral_flips_at_a_reversal():
    # The Rust doc example of `ReversedPid`: ki = 1, 1 m of error, 1 s periods.
    pid = stiction.ReversedPid(stiction.pid_config(0.0, 1.0, 0.0), period_s=1.0)
    pid.step(1.0, 1.0, 0.0, 0.0)
    assert pid.step(1.0, 1.0, 0.0, 0.0)["integral"] == 2.0
    assert pid.step(1.0, -1.0, 0.0, 0.0)["integral"] == -1.0
    assert pid.integral == -1.0
    pid.reset()
    assert pid.integral == 0.0


def test_a_plain_pid_does_not_flip():
    pid = stiction.Pid(stiction.pid_config(0.0, 1.0, 0.0), period_s=1.0)
    pid.step(1.0, 1.0, 0.0, 0.0)
    assert pid.step(1.0, -1.0, 0.0, 0.0)["integral"] == 2.0


@pytest.mark.parametrize("period", [0.0, -1e-3, math.nan, math.inf])
def test_a_bad_period_is_a_config_error(period):
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.Pid(stiction.pid_config(1.0, 1.0, 0.0), period_s=period)
    assert raised.value.parameter == "period_s"
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.ReversedPid(stiction.pid_config(1.0, 1.0, 0.0), period_s=period)
    assert raised.value.parameter == "period_s"


def test_a_non_finite_sample_does_not_poison_the_state():
    pid = stiction.Pid(stiction.pid_config(1.0, 1.0, 0.0), period_s=1.0)
    pid.step(1.0, 0.0, 0.0, 0.0)
    pid.step(1.0, 0.0, math.nan, 0.0)
    assert math.isfinite(pid.step(1.0, 0.0, 0.0, 0.0)["command"])


def test_an_invalid_gain_names_it():
    config = stiction.pid_config(-1.0, 0.0, 0.0)
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.Pid(config, period_s=1e-3)
    assert raised.value.parameter == "kp"


def test_an_invalid_hysteresis_names_it():
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.ReversedPid(stiction.pid_config(1.0, 1.0, 0.0), hysteresis_m_s=-1.0, period_s=1e-3)
    assert raised.value.parameter == "hysteresis"


def test_an_unknown_velocity_source_is_a_type_error():
    with pytest.raises(TypeError, match="unknown variant `sideways`"):
        stiction.ReversedPid(stiction.pid_config(1.0, 1.0, 0.0), velocity="sideways", period_s=1e-3)


def test_controllers_pickle_and_rebuild_from_their_dicts():
    pid = stiction.Pid(stiction.pid_config(1.0, 2.0, 3.0), period_s=2e-3)
    assert pickle.loads(pickle.dumps(pid)).to_dict() == pid.to_dict()
    assert pickle.loads(pickle.dumps(pid)).period_s == 2e-3
    assert stiction.Pid(**pid.to_dict(), period_s=pid.period_s).to_dict() == pid.to_dict()
    reversed_pid = stiction.ReversedPid(
        stiction.pid_config(1.0, 2.0, 3.0),
        velocity="measured",
        hysteresis_m_s=1e-4,
        period_s=1e-3,
    )
    copy = pickle.loads(pickle.dumps(reversed_pid))
    assert copy.to_dict() == reversed_pid.to_dict()
    assert copy.to_dict()["velocity"] == "measured"
    assert stiction.ReversedPid(**reversed_pid.to_dict(), period_s=1e-3).to_dict() == reversed_pid.to_dict()


def test_a_reversed_pid_is_a_pid():
    # As Rust's ReversedPid is a Pid with a reversal rule: stepping, the integrator and the
    # reset are the PID's; its copy is a ReversedPid again.
    reversed_pid = stiction.ReversedPid(stiction.pid_config(0.0, 1.0, 0.0), period_s=1.0)
    assert isinstance(reversed_pid, stiction.Pid)
    assert type(pickle.loads(pickle.dumps(reversed_pid))) is stiction.ReversedPid
    reversed_pid.step(1.0, 1.0, 0.0, 0.0)
    assert reversed_pid.integral == 1.0
    reversed_pid.reset()
    assert reversed_pid.integral == 0.0
