"""Type stubs of `stiction.sweep`: single-axis sweeps on any executor."""

from concurrent.futures import Executor
from typing import Any, Callable, Iterable, Mapping

from . import Controller, Friction

ACTUATOR: dict[str, Any]
"""The paper's voice coil, `paper_actuator()`: 0.044 kg, 0.8 N/A, 3 A, 1 kHz, 10 sub-steps."""

METHODS: dict[str, Callable[[Mapping[str, Any], float], Controller]]
"""The single-axis methods by name, each from a `method_design` dict and a period (s)."""

def controller(
    method: str, actuator: Mapping[str, Any], bandwidth_rad_s: float, friction: Friction
) -> Controller:
    """`method`'s controller designed at `bandwidth_rad_s` (rad/s) for the axis."""

def case(
    coulomb_n: float,
    bandwidth_hz: float,
    method: str,
    actuator: Mapping[str, Any] = ...,
    duration_s: float = 2.0,
) -> dict[str, Any]:
    """One case: friction level (N), bandwidth (Hz), method, axis and duration (s)."""

def grid(
    levels_n: Iterable[float],
    bandwidths_hz: Iterable[float],
    methods: Iterable[str],
    **options: Any,
) -> list[dict[str, Any]]:
    """Every combination, as cases."""

def tracking_error(case: Mapping[str, Any]) -> dict[str, Any]:
    """The case's parameters and `max_error_m`, `rms_error_m` (m) over its second half."""

def sweep(
    cases: Iterable[Mapping[str, Any]], executor: Executor | None = None
) -> list[dict[str, Any]]:
    """`tracking_error` of every case, in order, serially or through `executor.map`."""
