"""The paper's circle and Fig. 2 from Python equal the Rust examples' results."""

import pathlib
import typing

import numpy as np
import pytest

import stiction

# `cargo run --release --example circle -- --json` (default options: CircleScenario::paper()),
# printed with serde_json's shortest round-trip floats.
RUST_CIRCLE = {
    "ratio": {"max": 3.6162467009680133, "rms": 3.8402830478788372},
    "pid": {
        "max_radial_error_m": 0.00013357696148690945,
        "rms_radial_error_m": 5.573361345679541e-05,
        "max_tracking_error_m": 0.00016499341202928485,
        "rms_tracking_error_m": 6.57029187732192e-05,
    },
    "reversed_integral": {
        "max_radial_error_m": 3.693801129528939e-05,
        "rms_radial_error_m": 1.4512892086842301e-05,
        "max_tracking_error_m": 3.9670238044551835e-05,
        "rms_tracking_error_m": 1.518223082196856e-05,
    },
}

# The same Rust code compiled into the extension, with IEEE arithmetic (no fast-math): the
# results agree to the last bit in practice; 1e-12 relative only allows for a compiler that
# orders a reduction differently, and is far below any physical difference (a ratio's third
# digit).
RELATIVE = 1e-12


@pytest.fixture(scope="module")
def comparison():
    return stiction.compare()


def test_the_circle_ratios_equal_rusts(comparison):
    assert comparison["ratio"] == pytest.approx(RUST_CIRCLE["ratio"], rel=RELATIVE)
    # The paper's, from its reported errors, carried alongside (2.86 and 2.53 as it rounds them).
    paper = comparison["paper_ratio"]
    assert (round(paper["max"], 2), round(paper["rms"], 2)) == (2.86, 2.53)


@pytest.mark.parametrize("run", ["pid", "reversed_integral"])
def test_the_circle_errors_equal_rusts(comparison, run):
    for key, value in RUST_CIRCLE[run].items():
        assert comparison[run][key] == pytest.approx(value, rel=RELATIVE), key
    assert comparison[run]["forward_kinematics_failures"] == 0


def test_one_method_alone_is_its_comparison_run(comparison):
    alone = stiction.circle("pid")
    assert alone["method"] == "pid"
    assert alone == comparison["pid"]


def test_an_unknown_method_lists_the_known_ones():
    with pytest.raises(ValueError, match="reversed-integral"):
        stiction.circle("bang-bang")


def test_the_methods_are_rusts_keys_as_the_options_spell_them():
    assert stiction.methods() == [
        "pid",
        "reversed-integral",
        "reversed-dwell",
        "slotine-li",
        "friction-feedforward",
        "disturbance-observer",
        "lugre-observer",
        "dither",
    ]
    # The stubs' and the package's `Method` name the same keys.
    assert list(typing.get_args(stiction.Method)) == stiction.methods()
    cases = stiction.comparison_cases()
    assert {case["method"] for case in cases} == set(stiction.methods())


def test_the_old_spelling_of_the_lugre_observer_still_names_it():
    case = {"path": "point-to-point", "friction": "coulomb", "condition": "nominal"}
    old = stiction.comparison_case(**case, method="lu-gre-observer")
    assert old["case"]["method"] == "lugre-observer"


# `cargo run --release --example integrator_estimate` (Fig. 2, Table 1), as it prints them:
# times to 1 ms, estimates to 0.1 mN, the worst error to 0.01 %. The first reversal comes at
# 0.742 s, the ramp-in's end; every later one at a half period.
RUST_ESTIMATE = {
    0.4: ([0.3989] + [-0.3985, 0.3985] * 5, 0.38),
    1.2: ([1.1989] + [-1.1985, 1.1985] * 5, 0.13),
}


@pytest.mark.parametrize("coulomb", sorted(RUST_ESTIMATE))
def test_the_fig2_estimates_equal_rusts_table(coulomb):
    run = stiction.estimate(coulomb)
    estimates, worst = RUST_ESTIMATE[coulomb]
    times = [round(t, 3) for t, _ in run["before_reversals"]]
    assert times == [0.742] + [1.25 + 0.5 * k for k in range(10)]
    assert [round(e, 4) for _, e in run["before_reversals"]] == estimates
    assert round(100.0 * run["worst_relative_error"], 2) == worst
    # One sample per 1 ms control period over the 6 s run.
    assert run["time_s"].shape == run["estimate_n"].shape == run["command_m"].shape
    np.testing.assert_allclose(np.diff(run["time_s"]), 1e-3, rtol=1e-9)


def test_a_negative_level_is_a_config_error():
    with pytest.raises(stiction.ConfigError) as raised:
        stiction.estimate(-1.0)
    assert raised.value.parameter == "coulomb"


def comparison_table():
    """The root README's method-comparison table (the `compare` example's output): each row's
    path, friction and condition, and per method the max / rms error in um, one decimal."""
    readme = (pathlib.Path(__file__).parents[2] / "README.md").read_text()
    start = readme.index("| path | friction | condition | PID |")
    rows = readme[start:].split("\n\n", 1)[0].splitlines()[2:]
    return [[cell.strip().replace("**", "") for cell in row.strip("|").split("|")] for row in rows]


def test_the_method_comparison_is_the_rust_one():
    names = {
        "path": {"circle": "circle", "point-to-point": "point-to-point"},
        "friction": {"Coulomb": "coulomb", "Stribeck + Karnopp": "karnopp", "LuGre": "lugre", "GMS": "gms"},
        "condition": {
            "nominal": "nominal",
            "friction +50%": "friction-high",
            "friction -50%": "friction-low",
            "5 µm + noise": "sensor",
        },
    }
    # The table's columns are the methods in the binding's order.
    methods = stiction.methods()
    table = comparison_table()
    cases = stiction.comparison_cases()
    assert len(table) * len(methods) == len(cases) == 256
    for path, friction, condition, *cells in table:
        case = {
            "path": names["path"][path],
            "friction": names["friction"][friction],
            "condition": names["condition"][condition],
        }
        for method, cell in zip(methods, cells):
            result = stiction.comparison_case(**case, method=method)
            assert result["case"] == {**case, "method": method}
            assert result["forward_failures"] == 0
            printed = [float(x) for x in cell.split("/")]
            got = [result["error"]["max"] * 1e6, result["error"]["rms"] * 1e6]
            # The table prints um to one decimal: the same runs agree to its rounding.
            assert got == pytest.approx(printed, abs=0.05 + 1e-9), (case, method)


def test_an_unknown_comparison_case_lists_the_valid_ones():
    with pytest.raises(ValueError, match="comparison_cases"):
        stiction.comparison_case("circle", "coulomb", "nominal", "magic")


def test_the_paper_actuator_is_the_plants_preset():
    # `ActuatorConfig::paper()` in its file's keys and order: 0.044 kg, 0.8 N/A, no damping, the
    # crate's 3 A limit, no load, 1 ms and 10 sub-steps.
    assert list(stiction.paper_actuator().items()) == [
        ("mass_kg", 0.044),
        ("force_constant_n_per_a", 0.8),
        ("damping_n_s_per_m", 0.0),
        ("current_limit_a", 3.0),
        ("load_n", 0.0),
        ("period_s", 1e-3),
        ("substeps", 10),
    ]
    # A fresh dict per call: a caller's change stays its own.
    stiction.paper_actuator()["mass_kg"] = 1.0
    assert stiction.paper_actuator()["mass_kg"] == 0.044
