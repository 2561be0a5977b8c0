"""The sweep runs unchanged serially, on a process pool and on a Dask cluster: equal results."""

import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
from dask.distributed import Client, LocalCluster

import stiction
from stiction.sweep import case, grid, sweep, tracking_error


@pytest.fixture(scope="module")
def cases():
    # 2 friction levels x 4 bandwidths x 2 methods: 16 cases of 1 s each.
    return grid(
        levels_n=[0.2, 0.4],
        bandwidths_hz=[10.0, 15.0, 20.0, 25.0],
        methods=["pid", "reversed-integral"],
        duration_s=1.0,
    )


@pytest.fixture(scope="module")
def serial(cases):
    return sweep(cases)


def test_the_grid_is_every_combination(cases, serial):
    assert len(cases) == 16
    combinations = {(r["coulomb_n"], r["bandwidth_hz"], r["method"]) for r in serial}
    assert len(combinations) == 16
    assert all(isinstance(c["controller"], stiction.Pid) for c in cases)
    # Every loop tracks (measured: 0.02 to 0.84 mm of worst error against the 1.5 mm
    # amplitude), and friction always leaves some error.
    assert all(0.0 < r["max_error_m"] < 1.5e-3 for r in serial)


def test_a_case_is_the_paper_axis_with_the_rust_presets():
    one = case(0.2, 20.0, "reversed-integral")
    # No constant of the axis or the friction in Python: the plants crate's presets.
    assert one["actuator"] == stiction.paper_actuator()
    assert one["friction"] == stiction.Stribeck.paper(0.2)


def test_a_case_runs_the_rust_loop_of_its_design():
    # The same case assembled by hand from the Rust presets and design: 2 s of the 1.5 mm, 1 Hz
    # sine under the reversed integral designed at 20 Hz within the preset's 3 A.
    actuator, friction = stiction.paper_actuator(), stiction.Stribeck.paper(0.4)
    design = stiction.method_design(actuator, 2.0 * math.pi * 20.0, 3.0, friction)
    controller = stiction.ReversedPid(
        design["pid"],
        velocity="command",
        hysteresis_m_s=design["reversal_hysteresis_m_s"],
        period_s=1e-3,
    )
    t = np.arange(2001) * 1e-3
    w = 2.0 * math.pi
    position, velocity = 1.5e-3 * np.sin(w * t), 1.5e-3 * w * np.cos(w * t)
    record = stiction.simulate(controller, friction, actuator, position, velocity)
    error = (record["reference_m"] - record["true_position_m"])[1000:]
    result = tracking_error(case(0.4, 20.0, "reversed-integral"))
    # One computation: bit for bit.
    assert result["max_error_m"] == float(np.abs(error).max())
    assert result["rms_error_m"] == float(np.sqrt(np.mean(error**2)))


def test_a_higher_bandwidth_tracks_better(serial):
    for level in (0.2, 0.4):
        for method in ("pid", "reversed-integral"):
            errors = [
                r["max_error_m"]
                for r in serial
                if r["coulomb_n"] == level and r["method"] == method
            ]
            # In the grid's order, bandwidth rising.
            assert errors == sorted(errors, reverse=True)


def test_the_reversed_integral_beats_the_pid_at_every_level_and_bandwidth(serial):
    by_case = {(r["coulomb_n"], r["bandwidth_hz"], r["method"]): r["max_error_m"] for r in serial}
    for (level, bandwidth, method), error in by_case.items():
        if method == "pid":
            assert by_case[(level, bandwidth, "reversed-integral")] < error


def test_a_process_pool_gives_the_serial_results(cases, serial):
    with ProcessPoolExecutor(max_workers=2) as pool:
        # The same computation in other processes: bit for bit.
        assert sweep(cases, pool) == serial


def test_a_dask_cluster_gives_the_serial_results(cases, serial):
    cluster = LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    )
    with cluster, Client(cluster) as client:
        parallel = sweep(cases, client.get_executor())
        assert len(client.scheduler_info()["workers"]) == 2
    assert parallel == serial
