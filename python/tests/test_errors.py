"""Bad configuration raises the documented exceptions with Rust's messages, never crashes."""

import math

import pytest

import stiction


def test_exceptions_are_value_errors():
    assert issubclass(stiction.StictionError, ValueError)
    assert issubclass(stiction.ConfigError, stiction.StictionError)
    assert issubclass(stiction.KinematicsError, stiction.StictionError)


@pytest.mark.parametrize(
    "value, message",
    [
        (math.nan, "invalid `coulomb`: must be a finite number"),
        (math.inf, "invalid `coulomb`: must be a finite number"),
        (-1.0, "invalid `coulomb`: must not be negative"),
    ],
)
def test_an_invalid_value_is_a_config_error_naming_the_parameter(value, message):
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.Coulomb(coulomb_n=value, viscous_n_s_per_m=0.1)
    # Rust's `ConfigError` display, word for word, and its parameter (the Rust field's name).
    assert str(raised.value) == message
    assert raised.value.parameter == "coulomb"


def test_a_nested_invalid_value_names_the_nested_parameter(stribeck_config):
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.Karnopp(map={**stribeck_config, "stiction_n": 0.1}, band_m_s=1e-4)
    assert raised.value.parameter == "stiction"
    assert str(raised.value).startswith("invalid `stiction`: ")


@pytest.mark.parametrize(
    "config, message",
    [
        ({"coulomb_n": "0.4", "viscous_n_s_per_m": 0.1}, "invalid type: string"),
        ({"coulomb_n": [0.4], "viscous_n_s_per_m": 0.1}, "invalid type: sequence"),
        ({"coulomb_n": None, "viscous_n_s_per_m": 0.1}, "invalid type: unit"),
        ({"coulomb_n": 0.4}, "missing field `viscous_n_s_per_m`"),
        ({"coulomb_n": 0.4, "viscous_n_s_per_m": 0.1, "coulomb": 1.0}, "unknown field `coulomb`"),
        ({1: 0.4}, "keys are strings"),
        ({"coulomb_n": object(), "viscous_n_s_per_m": 0.1}, "no `object` values"),
        ({}, "missing field `coulomb_n`"),
    ],
)
def test_a_wrong_shape_or_type_is_a_type_error(config, message):
    with pytest.raises(TypeError, match=message):
        stiction.Coulomb(config)


@pytest.mark.parametrize(
    "config, parameter",
    [
        ({"coulomb_n": 0.0, "stiffness_n_per_m": 4e4}, "coulomb"),
        ({"coulomb_n": 0.4, "stiffness_n_per_m": -1.0}, "stiffness"),
        ({"coulomb_n": 0.4, "stiffness_n_per_m": math.inf}, "stiffness"),
    ],
)
def test_an_invalid_dahl_names_its_parameter(config, parameter):
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.Dahl(config)
    assert raised.value.parameter == parameter


def test_a_dahl_without_its_stiffness_is_a_type_error():
    with pytest.raises(TypeError, match="missing field `stiffness_n_per_m`"):
        stiction.Dahl(coulomb_n=0.4)


def test_no_configuration_is_a_type_error():
    with pytest.raises(TypeError, match="missing field `coulomb_n`"):
        stiction.Coulomb()


def test_a_dict_and_keywords_together_are_refused():
    with pytest.raises(TypeError, match="not both"):
        stiction.Coulomb({"coulomb_n": 0.4}, viscous_n_s_per_m=0.1)


def test_an_integer_too_large_is_an_error_not_a_crash():
    with pytest.raises((TypeError, OverflowError)):
        stiction.Coulomb(coulomb_n=10**30, viscous_n_s_per_m=0.1)


def test_integers_are_accepted_for_reals():
    model = stiction.Coulomb(coulomb_n=1, viscous_n_s_per_m=0)
    assert model.to_dict() == {"coulomb_n": 1.0, "viscous_n_s_per_m": 0.0}


def test_numpy_scalars_are_accepted(actuator_config):
    import numpy as np

    model = stiction.Coulomb(coulomb_n=np.float64(0.4), viscous_n_s_per_m=np.float32(0.0))
    assert model.to_dict() == {"coulomb_n": 0.4, "viscous_n_s_per_m": 0.0}
    # An integer field (`substeps`) from a numpy integer.
    config = {**actuator_config, "substeps": np.int64(3)}
    record = stiction.simulate(stiction.Pid(stiction.pid_config(1.0, 0.0, 0.0), period_s=1e-3), model, config, [0.0])
    assert record["time_s"].shape == (1,)


def test_a_deeply_nested_value_is_an_error_not_a_stack_overflow():
    value = 0.4
    for _ in range(100_000):
        value = [value]
    with pytest.raises(ValueError, match="nests at most"):
        stiction.Coulomb(coulomb_n=value, viscous_n_s_per_m=0.1)
