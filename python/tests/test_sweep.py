"""A sweep sends its configurations to worker processes by pickle and gets the serial results."""

import itertools
from concurrent.futures import ProcessPoolExecutor

import numpy as np

import stiction

from conftest import ACTUATOR


def worst_error(case):
    """The largest tracking error (m) of one case over its second half."""
    controller, friction = case
    t = np.arange(1001) * 1e-3
    w = 2.0 * np.pi
    record = stiction.simulate(
        controller, friction, ACTUATOR, 1.5e-3 * np.sin(w * t), 1.5e-3 * w * np.cos(w * t)
    )
    return float(np.abs(record["reference_m"] - record["true_position_m"])[500:].max())


def cases():
    frictions = [
        stiction.Coulomb(coulomb_n=level, viscous_n_s_per_m=0.16) for level in (0.2, 0.4)
    ]
    controllers = [
        kind(stiction.pid_config(kp, 50.0 * kp, kp / 200.0), period_s=1e-3)
        for kind in (stiction.Pid, stiction.ReversedPid)
        for kp in (2000.0, 3000.0)
    ]
    return list(itertools.product(controllers, frictions))


def test_a_process_pool_sweep_equals_the_serial_one():
    serial = [worst_error(case) for case in cases()]
    with ProcessPoolExecutor(max_workers=2) as pool:
        parallel = list(pool.map(worst_error, cases()))
    # The same computation in another process: bit for bit.
    assert parallel == serial
    assert len(serial) == 8 and all(0.0 < e < 0.2e-3 for e in serial)
