"""Parameter sweeps of the single-axis loop that run unchanged serially, on a process pool or on a
Dask cluster.

A case is a dict of configured objects (a friction model, a controller) and plain values; they
all pickle through their configuration dicts, so any executor can send a case to another process
or machine. `sweep(cases, executor)` runs `tracking_error` on each through `executor.map`: a
`concurrent.futures.ProcessPoolExecutor`, or a `dask.distributed.Client`'s `get_executor()`
(the `concurrent.futures` interface of a Dask cluster), or none for the serial loop::

    from concurrent.futures import ProcessPoolExecutor
    from stiction.sweep import grid, sweep

    cases = grid(levels_n=[0.2, 0.4], bandwidths_hz=[10, 20], methods=["pid", "dither"])
    serial = sweep(cases)
    with ProcessPoolExecutor() as pool:
        assert sweep(cases, pool) == serial

    from dask.distributed import Client
    with Client("tcp://scheduler:8786") as client:
        assert sweep(cases, client.get_executor()) == serial
"""

import math

import numpy as np

from ._native import (
    Compensated,
    DisturbanceObserver,
    Dither,
    DwellReversedPid,
    FrictionFeedforward,
    LuGreObserver,
    Pid,
    ReversedPid,
    SlotineLi,
    Stribeck,
    method_design,
    methods,
    paper_actuator,
    simulate,
)

# The paper's voice coil (the plants crate's `ActuatorConfig::paper`): 0.044 kg, 0.8 N/A, a 3 A
# current limit, 1 kHz with 10 sub-steps.
ACTUATOR = paper_actuator()

# How each method with Python classes builds its controller from a `method_design` dict for a
# period (s), as Rust's `MethodDesign::build` does, by its key.
_BUILDERS = {
    "pid": lambda d, period_s: Pid(d["pid"], period_s=period_s),
    "reversed-integral": lambda d, period_s: ReversedPid(
        d["pid"],
        velocity="command",
        hysteresis_m_s=d["reversal_hysteresis_m_s"],
        period_s=period_s,
    ),
    "reversed-dwell": lambda d, period_s: DwellReversedPid(d["dwell"], period_s=period_s),
    "slotine-li": lambda d, period_s: SlotineLi(d["slotine_li"], period_s=period_s),
    "friction-feedforward": lambda d, period_s: Compensated(
        Pid(d["pid"], period_s=period_s), FrictionFeedforward(d["feedforward"])
    ),
    "disturbance-observer": lambda d, period_s: Compensated(
        Pid(d["pid"], period_s=period_s), DisturbanceObserver(d["observer"])
    ),
    "lugre-observer": lambda d, period_s: Compensated(
        Pid(d["pid"], period_s=period_s), LuGreObserver(d["lugre"])
    ),
    "dither": lambda d, period_s: Compensated(
        Pid(d["pid"], period_s=period_s), Dither(d["dither"])
    ),
}

# The single-axis methods, by the keys and in the order of the method comparison (`methods()`,
# Rust's `Method::ALL`); a method without a builder here fails at import, naming it.
METHODS = {key: _BUILDERS[key] for key in methods()}


def controller(method, actuator, bandwidth_rad_s, friction):
    """The controller of `method` (a key of `METHODS`) for the axis `actuator`, designed by the
    method comparison's rules (`method_design`) at `bandwidth_rad_s` (rad/s) within the
    actuator's current limit, nominally for `friction`, built for the actuator's period."""
    limit = actuator.get("current_limit_a", math.inf)
    design = method_design(actuator, bandwidth_rad_s, limit, friction)
    return METHODS[method](design, actuator["period_s"])


def case(coulomb_n, bandwidth_hz, method, actuator=ACTUATOR, duration_s=2.0):
    """One case: the axis `actuator` (the paper's by default) with the paper's Stribeck friction
    at `coulomb_n` (N, the plants crate's preset `Stribeck.paper`) under `method` (a key of
    `METHODS`) designed at `bandwidth_hz` (Hz, see `controller`), along a 1.5 mm, 1 Hz sine for
    `duration_s` (s)."""
    friction = Stribeck.paper(coulomb_n)
    return {
        "coulomb_n": coulomb_n,
        "bandwidth_hz": bandwidth_hz,
        "method": method,
        "friction": friction,
        "controller": controller(method, actuator, 2.0 * math.pi * bandwidth_hz, friction),
        "actuator": dict(actuator),
        "duration_s": duration_s,
    }


def grid(levels_n, bandwidths_hz, methods, **options):
    """Every combination of the Coulomb levels (N), bandwidths (Hz) and methods, as cases (the
    keyword `options` passed on to `case`)."""
    return [
        case(level, bandwidth, method, **options)
        for level in levels_n
        for bandwidth in bandwidths_hz
        for method in methods
    ]


def tracking_error(case):
    """Runs one case; returns its parameters and its tracking error over the second half of the
    run: `max_error_m` and `rms_error_m` (m)."""
    period = case["actuator"]["period_s"]
    t = np.arange(round(case["duration_s"] / period) + 1) * period
    w = 2.0 * math.pi
    record = simulate(
        case["controller"],
        case["friction"],
        case["actuator"],
        1.5e-3 * np.sin(w * t),
        1.5e-3 * w * np.cos(w * t),
    )
    error = (record["reference_m"] - record["true_position_m"])[len(t) // 2 :]
    return {
        "coulomb_n": case["coulomb_n"],
        "bandwidth_hz": case["bandwidth_hz"],
        "method": case["method"],
        "max_error_m": float(np.abs(error).max()),
        "rms_error_m": float(np.sqrt(np.mean(error**2))),
    }


def sweep(cases, executor=None):
    """`tracking_error` of every case, in order: serially, or through `executor.map` (any
    `concurrent.futures.Executor`, a Dask client's `get_executor()` included)."""
    run = map if executor is None else executor.map
    return list(run(tracking_error, cases))
