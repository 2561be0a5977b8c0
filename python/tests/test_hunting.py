"""The hunting analysis from Python (`hunting`, the `hunting` example's JSON) and the dwell-aware
reversed integral (`DwellReversedPid`)."""

import math
import pickle

import pytest
from describing_function import PAPER_SENSING

import stiction

TWO_PI = 2.0 * math.pi


@pytest.fixture
def paper_axis():
    """The paper's axis and Stribeck map (the examples' default setup) and its 20 Hz design."""
    actuator = stiction.paper_actuator()
    friction = stiction.Stribeck.paper(0.4)
    design = stiction.method_design(actuator, TWO_PI * 20.0, actuator["current_limit_a"], friction)
    return actuator, friction, design


def test_the_paper_axis_hunts_as_the_readme_says(paper_axis):
    actuator, friction, design = paper_axis
    pid = stiction.Pid(design["pid"], period_s=actuator["period_s"])
    # `cargo run --release --example hunting`: 43.674 um, 565.2 ms, stuck 94.5 %.
    sampled = stiction.hunting(pid, friction, actuator, sensing=PAPER_SENSING)
    assert sampled["hunts"] and sampled["undecided_runs"] == 0
    assert round(sampled["amplitude_m"] * 1e6, 3) == 43.674
    assert round(sampled["period_s"] * 1e3, 1) == 565.2
    assert round(sampled["stick_fraction"] * 100, 1) == 94.5
    assert sampled["orbits"][0]["periodic"] is False
    # `... -- --continuous`: 49.226 um, 501.8 ms, a periodic orbit of two sticks.
    continuous = stiction.hunting(pid, friction, actuator, continuous=True)
    assert round(continuous["amplitude_m"] * 1e6, 3) == 49.226
    assert round(continuous["period_s"] * 1e3, 1) == 501.8
    (orbit,) = [o for o in continuous["orbits"] if o["stable"]]
    assert orbit["periodic"] and orbit["sticks_per_period"] == 2


def test_the_dwell_aware_law_does_not_hunt(paper_axis):
    # `cargo run --release --example hunting -- --method reversed-dwell`.
    actuator, friction, design = paper_axis
    law = stiction.DwellReversedPid(design["dwell"], period_s=actuator["period_s"])
    result = stiction.hunting(law, friction, actuator, sensing=PAPER_SENSING)
    assert result == {
        "hunts": False,
        "amplitude_m": None,
        "period_s": None,
        "stick_fraction": None,
        "orbits": [],
        "undecided_runs": 0,
    }


def test_hunting_refuses_what_it_cannot_analyse(paper_axis):
    actuator, _, design = paper_axis
    pid = stiction.Pid(design["pid"], period_s=actuator["period_s"])
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.hunting(pid, stiction.LuGre.paper(0.4), actuator)
    assert raised.value.parameter == "friction"
    friction = stiction.Stribeck.paper(0.4)
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.hunting(pid, friction, actuator, starts_m=[1e-5, math.nan])
    assert raised.value.parameter == "starts_m[1]"
    reversed_pid = stiction.ReversedPid(design["pid"], period_s=actuator["period_s"])
    with pytest.raises(ValueError, match="continuous-time analysis is the PID's"):
        stiction.hunting(reversed_pid, friction, actuator, continuous=True)
    slotine_li = stiction.SlotineLi(design["slotine_li"], period_s=actuator["period_s"])
    with pytest.raises(ValueError, match="starts_m is needed"):
        stiction.hunting(slotine_li, friction, actuator)


def dwell_law(period_s=1e-3, **changes):
    """A dwell-aware law on a PID of integral gain 1: band 1 um/s, bleed 20 ms."""
    config = {
        "pid": stiction.pid_config(0.0, 1.0, 0.0),
        "standstill_band_m_s": 1e-6,
        "bleed_time_constant_s": 0.02,
        **changes,
    }
    return stiction.DwellReversedPid(config, period_s=period_s)


def test_the_dwell_aware_law_is_the_reversed_integral_while_moving_and_bleeds_at_a_stop():
    law = dwell_law()
    reversed_pid = stiction.ReversedPid(stiction.pid_config(0.0, 1.0, 0.0), period_s=1e-3)
    # Moving: sample for sample the paper's reversed integral, through a reversal.
    for velocity in [1e-3, 1e-3, 1e-3, -1e-3, -1e-3]:
        ours = law.step(1.0, velocity, 0.0, 0.0)
        assert ours == reversed_pid.step(1.0, velocity, 0.0, 0.0)
        assert law.moving
    moved = law.integral
    assert moved != 0.0
    # Standing still: no integration, the integral bled by exp(-h / tau) per sample.
    law.step(1.0, 0.0, 0.0, 0.0)
    assert not law.moving
    first = law.integral
    law.step(1.0, 0.0, 0.0, 0.0)
    # 1e-12: the bleed factor's rounding, computed once in Rust and here again.
    assert law.integral == pytest.approx(first * math.exp(-1e-3 / 0.02), rel=1e-12)
    assert abs(first) <= abs(moved)
    law.reset()
    assert law.integral == 0.0 and law.learnt_a == 0.0


@pytest.mark.parametrize(
    ("changes", "parameter"),
    [
        ({"standstill_band_m_s": -1.0}, "standstill_band"),
        ({"bleed_time_constant_s": 0.0}, "bleed_time_constant"),
        ({"in_position_band_m": -1e-6}, "in_position_band"),
        ({"initial_friction_a": math.nan}, "initial_friction"),
    ],
)
def test_a_bad_dwell_parameter_is_named(changes, parameter):
    with pytest.raises(stiction.ConfigError) as raised:
        dwell_law(**changes)
    assert raised.value.parameter == parameter


@pytest.mark.parametrize("period", [0.0, -1e-3, math.nan, math.inf])
def test_a_bad_dwell_period_is_a_config_error(period):
    with pytest.raises(stiction.ConfigError) as raised:
        dwell_law(period_s=period)
    assert raised.value.parameter == "period_s"


def test_the_dwell_aware_law_pickles_and_rebuilds_from_its_dict():
    law = dwell_law(period_s=2e-3, in_position_band_m=1e-6, initial_friction_a=0.5)
    copy = pickle.loads(pickle.dumps(law))
    assert copy.to_dict() == law.to_dict() and copy.period_s == 2e-3
    assert stiction.DwellReversedPid(**law.to_dict(), period_s=2e-3).to_dict() == law.to_dict()
    # Infinite entries are left out, as in a file.
    assert "in_position_band_m" not in dwell_law().to_dict()


def test_simulate_runs_the_dwell_aware_law(paper_axis):
    actuator, friction, design = paper_axis
    law = stiction.DwellReversedPid(design["dwell"], period_s=actuator["period_s"])
    record = stiction.simulate(law, friction, actuator, [0.0, 1e-5, 2e-5, 2e-5], [0.0, 1e-2, 0.0, 0.0])
    assert len(record["command_a"]) == 4
    assert all(math.isfinite(c) for c in record["command_a"])
