"""The speed benchmark compares the same computation: its plain-Python loop is `simulate`'s."""

import importlib.util
import pathlib

import numpy as np

SCRIPT = pathlib.Path(__file__).parent.parent / "benchmarks" / "simulate_speed.py"


def load_benchmark():
    spec = importlib.util.spec_from_file_location("simulate_speed", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_plain_python_loop_is_the_rust_loop():
    benchmark = load_benchmark()
    # 0.6 s of the sine: the axis starts from rest, sticks and slips at the first reversal
    # (0.25 s) and the second (0.75 s is past the end, 0.5 s of the sine's turn is inside).
    position, velocity = benchmark.sine(0.6)
    rust = benchmark.run_stiction(position, velocity)
    python = benchmark.plain_python(position.tolist(), velocity.tolist())
    assert np.any(rust["true_velocity_m_s"][1:] == 0.0), "the run should stick at some sample"
    for column, values in python.items():
        # The same operations in the same order on IEEE doubles, exp from the same libm:
        # equal to the last bit.
        np.testing.assert_array_equal(np.array(values), rust[column], err_msg=column)
