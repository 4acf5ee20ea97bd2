"""The whole coach built into WheelsetTrack.fmu (`vehicle.model` = 2, SPEC §9): car body and two
bogie frames with bounce, pitch and roll on the four wheelsets, integrated with the complete track,
driven through fmpy as a user would.

- At rest on a perfect track (round wheels, spectrum none, standing) every one of the eight contact
  forces stays Q to 1e-6 Q and nothing moves.
- Without cross-level each side is WheelRail4.fmu with its car (`vehicle.model` = 2) to 1e-9 Q, and
  the coach does not roll.
- With cross-level at 30 m/s (German high track, moving contacts) the sides differ, the coach
  rolls, and the built-in coach is the co-simulated pair WheelsetTrack + Coach
  (`examples/cosim.py --system coach`, fmpy master, H = 0.1 ms, the interface Jacobian) to the
  co-simulation's own splitting error.
"""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import simulate_fmu

from test_coach_cosim import CASE, COACH_FMU, FORCES, HALF_TRACK_FMU, PORTS, Q, TRACK_FMU, run_cosim

needs_fmu = pytest.mark.skipif(not TRACK_FMU.is_file(), reason=f"{TRACK_FMU} is not built (cargo run --release -p fmu-build)")

ROUND = {f"{port}.flat.depth": 0.0 for port in PORTS}
BODIES = ["carBody.displacement", "carBody.pitch", "carBody.roll", "bogie[1].roll", "bogie[2].roll", "carBody.rollAcceleration"]


def run(fmu, start: dict, outputs: list[str], stop: float = 0.3) -> np.ndarray:
    return simulate_fmu(str(fmu), start_time=0.0, stop_time=stop, step_size=1e-4, output_interval=1e-4,
                        start_values=start, output=outputs)


@needs_fmu
def test_the_built_in_coach_at_rest_stays_at_rest():
    result = run(TRACK_FMU, {"vehicle.model": 2, "irregularity.spectrum": 1, "speed": 0.0, **ROUND}, [*FORCES, *BODIES])
    worst = max(float(np.max(np.abs(result[name] - Q))) for name in FORCES)
    moved = max(float(np.max(np.abs(result[name]))) for name in BODIES)
    print(f"at rest: max |F - Q| {worst:.3e} N, largest body coordinate {moved:.3e}")
    assert worst < 1e-6 * Q
    assert moved < 1e-12


@needs_fmu
def test_without_cross_level_each_side_is_wheelrail4_with_its_car():
    if not HALF_TRACK_FMU.is_file():
        pytest.skip("WheelRail4.fmu is not built")
    common = {"vehicle.model": 2, "irregularity.spectrum": 3, "irregularity.seed": 1, "contact.moving": True, "speed": 30.0}
    coach = run(TRACK_FMU, {**common, **ROUND, "irregularity.crossLevel": False}, [*FORCES, *BODIES])
    half = run(HALF_TRACK_FMU, {**common, **{f"wheel[{i}].flat.depth": 0.0 for i in range(1, 5)}},
               [f"wheel[{i}].contactForce" for i in range(1, 5)] + ["carBody.displacement", "carBody.pitch"])
    worst = max(float(np.max(np.abs(coach[f"wheelset[{i}].{side}.contactForce"] - half[f"wheel[{i}].contactForce"])))
                for i in range(1, 5) for side in ("left", "right"))
    roll = max(float(np.max(np.abs(coach[name]))) for name in ("carBody.roll", "bogie[1].roll", "bogie[2].roll"))
    print(f"without cross-level against WheelRail4 with its car: max contact force difference {worst:.3e} N, roll {roll:.3e} rad")
    assert worst <= 1e-9 * Q
    assert roll <= 1e-15
    np.testing.assert_allclose(coach["carBody.displacement"], half["carBody.displacement"], rtol=1e-9, atol=1e-15)


def halves_off(built_in: np.ndarray, pair: np.ndarray) -> tuple[float, float]:
    """The rms differences [N] of wheelset 1's symmetric and antisymmetric contact force halves,
    (F_L ± F_R)/2, between the built-in coach (fmpy rows from t = 0) and the co-simulated pair
    (rows at the communication points after each step)."""
    n = len(pair)
    left = lambda r, o: r["wheelset[1].left.contactForce"][o:o + n]
    right = lambda r, o: r["wheelset[1].right.contactForce"][o:o + n]
    symmetric = (left(built_in, 1) + right(built_in, 1) - left(pair, 0) - right(pair, 0)) / 2
    antisymmetric = (left(built_in, 1) - right(built_in, 1) - left(pair, 0) + right(pair, 0)) / 2
    return float(np.sqrt(np.mean(symmetric ** 2))), float(np.sqrt(np.mean(antisymmetric ** 2)))


@needs_fmu
def test_with_cross_level_the_built_in_coach_rolls_as_the_co_simulated_one(tmp_path):
    """The built-in coach and WheelsetTrack + Coach co-simulated (plain Jacobi, fmpy master) at a
    communication step H equal to the solver step: the pair's splitting error is first order in H,
    so both halves of the difference halve with H (measured: symmetric 43.8 → 21.5 N, antisymmetric
    76.2 → 37.4 N from 0.1 to 0.05 ms), the two models converging to one solution; a roll that
    differed between them would not."""
    if not COACH_FMU.is_file():
        pytest.skip("Coach.fmu is not built")
    start = {"vehicle.model": 2, "irregularity.spectrum": 3, "irregularity.seed": 1, "irregularity.crossLevel": True,
             "contact.moving": True, "speed": 30.0, **ROUND}
    errors = {}
    for h in (1e-4, 5e-5):
        built_in = simulate_fmu(str(TRACK_FMU), start_time=0.0, stop_time=0.3, step_size=h, output_interval=h,
                                start_values={**start, "solver.timeStep": h}, output=[*FORCES, *BODIES])
        pair, _ = run_cosim(tmp_path, "fmpy", *CASE, "--coupling", "plain", "--solver-time-step", repr(h), step=h, label=f"built-in-{h:g}")
        errors[h] = halves_off(built_in, pair)
        left, right = built_in["wheelset[1].left.contactForce"], built_in["wheelset[1].right.contactForce"]
        print(f"H = dt = {h:g} s: built-in against co-simulated, wheelset 1's halves off by {errors[h][0]:.2f} N (symmetric), "
              f"{errors[h][1]:.2f} N (antisymmetric); left - right rms {np.sqrt(np.mean((left - right) ** 2)):.0f} N, "
              f"car body roll max {np.max(np.abs(built_in['carBody.roll'])):.3e} rad")
        # The case is one where the sides differ and the coach rolls.
        assert np.sqrt(np.mean((left - right) ** 2)) > 0.05 * Q
        assert np.max(np.abs(built_in["carBody.roll"])) > 1e-4
    assert errors[1e-4][1] < 2e-3 * Q
    for half in (0, 1):
        ratio = errors[1e-4][half] / errors[5e-5][half]
        assert 1.7 < ratio < 2.3, f"half {half}: the difference fell by {ratio:.2f} when H halved"
