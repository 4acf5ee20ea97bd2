"""The speed sweep (examples/speed_sweep.py) on Dask: a small sweep on a 2-worker LocalCluster
bound to loopback equals the same cases run one by one, exactly; and the one-by-one runs (a
cached FMU state restored for every speed) equal fresh fmpy.simulate_fmu runs, exactly."""

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
import speed_sweep  # noqa: E402

SPEEDS = (12.0, 25.0, 38.0)  # m/s
DEPTHS = (0.2e-3, 0.9e-3)  # m


@pytest.fixture(scope="module")
def todo():
    # The sweep's own track: the FMU's default FE track (16 supports, absorbing end layers).
    return speed_sweep.cases(SPEEDS, DEPTHS, track_model=1)


@pytest.fixture(scope="module")
def serial(fmu_path, todo):
    return [speed_sweep.run_case(fmu_path, **case) for case in todo]


def test_dask_sweep_equals_the_cases_run_one_by_one(fmu_path, todo, serial):
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        assert all(w.startswith("tcp://127.0.0.1:") for w in client.scheduler_info()["workers"])
        rows = speed_sweep.sweep(client, fmu_path, todo, show_progress=False)
        assert len({r for r in client.run(lambda: __import__("os").getpid()).values()}) == 2
    assert len(rows) == len(todo)
    for row, one in zip(rows, serial):
        # NaN (no loss of contact) compares unequal to itself: compare its text.
        assert {k: repr(v) for k, v in row.items()} == {k: repr(v) for k, v in one.items()}


def test_a_case_equals_a_fresh_simulate_fmu_run(fmu_path, todo, serial):
    """run_case restores the FMU state saved after initialization and sets the speed; that is
    the fresh run's result bit for bit, extremes and times included."""
    for case, row in zip(todo, serial):
        result = simulate_fmu(
            fmu_path,
            stop_time=row["stopTime"],
            output_interval=row["timeStep"],
            start_values={"speed": case["speed"], "flat.depth": case["depth"], "solver.timeStep": row["timeStep"]},
            output=["contactForce", "contactLost"],
        )
        assert len(result) == row["steps"] + 1
        fresh = speed_sweep.extremes(list(result["time"]), list(result["contactForce"]),
                                     [bool(x) for x in result["contactLost"]])
        assert {k: repr(row[k]) for k in fresh} == {k: repr(v) for k, v in fresh.items()}, case


def test_the_sweep_covers_the_impact_and_sees_contact_loss(serial, model_description):
    q = 61128.6
    start = {v.name: v.start for v in model_description.modelVariables}
    for row in serial:
        v = row["speed"]
        # The track the row names is the FMU's default one.
        assert (row["supportCount"], row["absorbingBays"]) == (int(start["track.supportCount"]),
                                                              int(start["track.absorbingBays"]))
        assert row["timeStep"] == 2e-5 and row["steps"] == round(row["stopTime"] / row["timeStep"])
        assert math.isclose(row["stopTime"], (0.1 + 0.025) / v + 0.015, abs_tol=row["timeStep"] + 1e-12)
        assert row["stopTime"] >= (0.1 + 0.025) / v + 0.015 - 1e-12
        # The peak comes after the flat's leading edge reaches the contact (s0 / v).
        assert row["peakTime"] > 0.1 / v and row["peakContactForce"] > 1.5 * q
        assert row["contactLost"] == (row["minContactForce"] == 0.0)
        assert row["contactLost"] == (not np.isnan(row["firstLossTime"]))
    # A 0.9 mm flat throws the wheel off the rail at every speed here; the loss is first seen
    # during or after the flat, never before it.
    deep = [r for r in serial if r["flatDepth"] == 0.9e-3]
    assert all(r["contactLost"] and r["firstLossTime"] > 0.1 / r["speed"] for r in deep)
    losses = speed_sweep.first_loss(serial)
    assert losses[0.9e-3] == SPEEDS[0]
