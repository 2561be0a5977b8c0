"""Hunting predicted by python-control's describing function against stiction's analysis.

The describing function treats the friction as what python-control can analyse, a memoryless
nonlinearity: the axis's friction map `F(v)` (`static_map`, zero at rest) in a loop with the
linear rest of the axis, the transfer function from the friction force to the velocity under
the PID with an ideal derivative, `s^2 / (m s^3 + (b + K_t K_D) s^2 + K_t K_P s + K_t K_I)`. A
limit cycle is an intersection of its Nyquist curve with `-1 / N(A)` at a velocity amplitude `A`
and frequency `w`: a position amplitude `A / w` and period `2 pi / w`. Stiction's analysis
(`stiction.hunting`, sampled at 1 ms through the paper's sensing, which agrees with the
simulator to about 1 %) is the reference.

`python python/tests/describing_function.py` prints the table of the README's Hunting section;
`test_describing_function.py` checks that the README shows what this computes.
"""

import math
import warnings
from concurrent.futures import ThreadPoolExecutor

import control
import numpy as np

import stiction

# The paper's sensing (the examples' default setup): an ideal sensor, a first-order velocity
# estimate of 1 ms.
PAPER_SENSING = {
    "position": {"resolution_m": 0.0, "noise_std_m": 0.0, "delayed": False, "seed": 1},
    "velocity": {"filter": {"first-order": {"time_constant_s": 1e-3}}},
}
# The grids: 10 bandwidths from 5 to 50 Hz times 10 ratios F_s / F_c from 1 to 3 (the Rust
# bench's grid, a tenth of the agreement's thousand points) at the pole placement's K_I, and
# every other of them (25 points, to keep the test short) at ten times it: beyond nine times,
# K_I m > K_P K_t K_D, the only gains at which the describing function finds a cycle here.
BANDWIDTHS_HZ = [5.0 * 10 ** (j / 9) for j in range(10)]
RATIOS = [1.0 + 2.0 * i / 9 for i in range(10)]
GRIDS = [(1.0, BANDWIDTHS_HZ, RATIOS), (10.0, BANDWIDTHS_HZ[::2], RATIOS[::2])]
# Velocity amplitudes (m/s) and frequencies (rad/s) the describing function is searched over.
AMPLITUDES_M_S = np.geomspace(1e-6, 10.0, 80)
OMEGA_RAD_S = np.geomspace(0.1, 1e5, 500)


def point(bandwidth_hz, ratio, integral_scale):
    """Both predictions at one grid point: (analysis, describing function), each `None` where
    it finds no hunting, else (amplitude m, period of a two-stick cycle s)."""
    actuator = stiction.paper_actuator()
    paper = stiction.Stribeck.paper(0.4).to_dict()
    friction = stiction.Stribeck(**{**paper, "stiction_n": ratio * paper["coulomb_n"]})
    design = stiction.design(actuator, 2 * math.pi * bandwidth_hz, actuator["current_limit_a"])
    config = design["pid"]
    config["gains"]["ki_a_per_m_s"] *= integral_scale
    pid = stiction.Pid(config, period_s=actuator["period_s"])
    result = stiction.hunting(pid, friction, actuator, sensing=PAPER_SENSING)
    analysis = None
    if result["hunts"]:
        largest = next(o for o in result["orbits"] if o["stable"])
        cycle = largest["period_s"] * 2 / largest["sticks_per_period"]
        analysis = (largest["amplitude_m"], cycle)
    return analysis, describing(actuator, friction, config["gains"])


def describing(actuator, friction, gains):
    """The describing function's largest cycle, (amplitude m, period s), or `None`."""
    m, kt = actuator["mass_kg"], actuator["force_constant_n_per_a"]
    b = actuator["damping_n_s_per_m"]
    kp, ki, kd = gains["kp_a_per_m"], gains["ki_a_per_m_s"], gains["kd_a_s_per_m"]
    loop = control.tf([1, 0, 0], [m, b + kt * kd, kt * kp, kt * ki])
    with warnings.catch_warnings():
        # Its warnings on the Nyquist curve's encirclements: the loop is stable by design.
        warnings.simplefilter("ignore")
        response = control.describing_function_response(
            loop, lambda v: float(friction.static_map(v)), AMPLITUDES_M_S, OMEGA_RAD_S
        )
    cycles = [(a / w, 2 * math.pi / w) for a, w in response.intersections]
    return max(cycles, default=None)


def stats(errors):
    """Worst and median of relative errors, in whole %: the describing function is tens or
    thousands of % off, and whole % keep the table from moving with scipy's optimiser."""
    if not errors:
        return "-", "-"
    errors = sorted(errors)
    return f"{errors[-1] * 100:.0f} %", f"{errors[len(errors) // 2] * 100:.0f} %"


def table():
    """The README's table, as lines."""
    lines = [
        "python-control's describing function (the friction map as a memoryless nonlinearity of "
        "the velocity) against the analysis,",
        "bandwidths 5-50 Hz x F_s/F_c 1-3 at the pole placement's K_I and ten times it:",
        "",
        f"{'K_I':>12} {'points':>7} {'hunts':>6} {'DF hunts':>9} {'disagree':>9} "
        f"{'amplitude error':>20} {'period error':>20}",
        f"{'':>12} {'':>7} {'':>6} {'':>9} {'':>9} {'worst / median':>20} {'worst / median':>20}",
    ]
    with ThreadPoolExecutor(max_workers=2) as pool:
        for scale, bandwidths, ratios in GRIDS:
            grid = [(hz, ratio, scale) for ratio in ratios for hz in bandwidths]
            results = list(pool.map(lambda p: point(*p), grid))
            hunts = sum(a is not None for a, _ in results)
            df_hunts = sum(d is not None for _, d in results)
            disagree = sum((a is None) != (d is None) for a, d in results)
            both = [(a, d) for a, d in results if a is not None and d is not None]
            amplitude = stats([abs(d[0] - a[0]) / a[0] for a, d in both])
            period = stats([abs(d[1] - a[1]) / a[1] for a, d in both])
            lines.append(
                f"{'placed x' + format(scale, 'g'):>12} {len(results):>7} {hunts:>6} "
                f"{df_hunts:>9} {disagree:>9} {' / '.join(amplitude):>20} "
                f"{' / '.join(period):>20}"
            )
    return lines


if __name__ == "__main__":
    print("\n".join(table()))
