"""The README's describing-function table is what `describing_function.py` computes: the
python-control describing function's hunting predictions against stiction's analysis."""

import pathlib

import describing_function
import pytest

MARKER = "<!-- output of: python python/tests/describing_function.py -->"


def readme_block():
    """The fenced block after the marker in the root README."""
    readme = pathlib.Path(__file__).parents[2] / "README.md"
    lines = readme.read_text().splitlines()
    start = lines.index(MARKER) + 2
    end = lines.index("```", start)
    return lines[start:end]


def test_the_readme_shows_the_describing_functions_errors():
    assert describing_function.table() == readme_block()


def test_the_describing_function_misses_hunting_at_the_placed_gains():
    # The paper's axis at 20 Hz, F_s / F_c = 1.5: the analysis hunts (the README's 43.7 um,
    # 565 ms), the describing function finds no cycle (its Nyquist curve crosses the negative
    # real axis only for K_I m > K_P K_t K_D).
    analysis, df = describing_function.point(20.0, 1.5, 1.0)
    assert df is None
    amplitude, period = analysis
    assert amplitude == pytest.approx(43.674e-6, rel=1e-4)
    assert period == pytest.approx(0.56525, rel=1e-4)
