"""The same seed gives the same rail bit for bit in both FMUs and the CLI (issue 10, SPEC §7.2).

With the flats off (`flat.depth = 0`, `wheel[i].flat.depth = 0`) and no `railIrregularity`
input, the `irregularity` output(s) are the generated track irregularity alone, r(s − offset_i).
The run is chosen so that every rolled distance is exact in binary: speed 32 m/s and
Δt = H = 2⁻¹³ s, 2⁻⁸ m (3.90625 mm) per step, and the default wheel offsets 2.5, 19 and 21.5 m
are 640, 4864 and 5504 steps. So the checks below are `==` on the f64 values, not approximate:

- WheelRail.fmu's `irregularity`, WheelRail4.fmu's `wheel[1].irregularity` and
  `wheelrail simulate`'s `irregularity` are identical at every communication point;
- wheel i of WheelRail4.fmu sees, at step n, what wheel 1 saw at step n − offset_i / (v Δt);
- another seed gives another rail (and the rail is not zero).

Both FMUs run with fmpy.simulate_fmu, as a user drives them.
"""

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import FMU_DIR

SPEED = 32.0  # [m/s]
STEP = 2.0**-13  # Δt = communication step [s]
PER_STEP = SPEED * STEP  # 2⁻⁸ m, exact
OFFSETS = {2: 2.5, 3: 19.0, 4: 21.5}  # WheelRail4's default wheel[i].offset [m]
STEPS = 6400  # 0.78 s, 25 m: past the last wheel's offset by 896 steps
SPECTRUM = {"irregularity.spectrum": 3, "irregularity.seed": 12345}  # germanHigh


def simulate(name, settings, outputs):
    return simulate_fmu(
        str(FMU_DIR / f"{name}.fmu"),
        stop_time=STEPS * STEP,
        step_size=STEP,
        output_interval=STEP,
        start_values={"speed": SPEED, "solver.timeStep": STEP, **settings},
        output=outputs,
    )


def one_wheel(settings):
    return simulate("WheelRail", {"flat.depth": 0.0, **settings}, ["irregularity", "distance"])


def four_wheels(settings):
    flats = {f"wheel[{i}].flat.depth": 0.0 for i in range(1, 5)}
    outputs = [f"wheel[{i}].irregularity" for i in range(1, 5)] + ["distance"]
    return simulate("WheelRail4", {**flats, "contact.moving": True, **settings}, outputs)


@pytest.fixture(scope="module")
def runs(run_cli):
    cli = run_cli(
        {"flat.depth": 0.0, "speed": SPEED, "solver.timeStep": STEP, **SPECTRUM},
        stop_time=STEPS * STEP,
        output_interval=STEP,
    )
    return one_wheel(SPECTRUM), four_wheels(SPECTRUM), cli


def test_the_steps_are_exact_in_binary():
    assert PER_STEP == 2.0**-8
    for offset in OFFSETS.values():
        assert (offset / PER_STEP).is_integer()


def test_both_fmus_and_the_cli_give_the_same_rail_bit_for_bit(runs):
    one, four, cli = runs
    assert len(one) == len(four) == len(cli) == STEPS + 1
    distance = np.arange(STEPS + 1) * PER_STEP
    for result in (one, four, cli):
        assert np.array_equal(result["distance"], distance), "the rolled distance is n·v·Δt exactly"
    rail = one["irregularity"]
    assert float(np.max(np.abs(rail))) > 1e-4, "a real rail, not zeros"
    assert np.array_equal(four["wheel[1].irregularity"], rail), "WheelRail4 wheel 1 vs WheelRail"
    assert np.array_equal(cli["irregularity"], rail), "wheelrail simulate vs WheelRail.fmu"


def test_each_wheel_sees_what_wheel_1_saw_offset_earlier(runs):
    _, four, _ = runs
    first = four["wheel[1].irregularity"]
    for i, offset in OFFSETS.items():
        lag = int(offset / PER_STEP)
        wheel = four[f"wheel[{i}].irregularity"]
        assert np.array_equal(wheel[lag:], first[: len(first) - lag]), f"wheel {i}, {lag} steps behind"
        assert not np.array_equal(wheel, first), f"wheel {i} is not simply wheel 1"


def test_another_seed_gives_another_rail(runs):
    one, four, _ = runs
    other = {**SPECTRUM, "irregularity.seed": 54321}
    one_other, four_other = one_wheel(other), four_wheels(other)
    assert np.array_equal(one_other["irregularity"], four_other["wheel[1].irregularity"])
    difference = np.abs(one_other["irregularity"] - one["irregularity"])
    rms = float(np.sqrt(np.mean(one["irregularity"] ** 2)))
    assert float(np.max(difference)) > rms, "seed 54321 vs 12345"
    assert np.count_nonzero(difference == 0.0) <= 1, "the rails share no value but perhaps one"
