"""Coach.fmu through fmpy (SPEC §9, §10): what its model description declares (the per-side value
references that make it connect name to name with WheelsetTrack.fmu, a unit on every Real), at
rest nothing moves and the static loads are the coach's, and a one-sided load on held wheels rolls
the bogies and the car body by the closed form of the bogie's roll stiffness
(src/vehicle/coach.rs, bogie_roll_stiffness)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from conftest import FMU_DIR

COACH = str(Path(FMU_DIR) / "Coach.fmu")
K_R, C_R = 2.21e6, 165.96e3  # the paper's primary suspension [N/m, N.s/m]
SIDES = ("left", "right")
# Q = g (m_ws/2 + m_b/4 + m_c/8) with the SPEC §9 defaults [N].
Q = 9.81 * (622 / 2 + 2800 / 4 + 41762 / 8)


def points():
    """(i, side, w) of the eight bogie points, w = 2 (i - 1) + side + 1."""
    return [(i, side, 2 * (i - 1) + s + 1) for i in range(1, 5) for s, side in enumerate(SIDES)]


def test_the_model_description_declares_the_pair_s_names_and_units():
    md = read_model_description(COACH)
    assert md.coSimulation.modelIdentifier == "Coach"
    assert md.coSimulation.canInterpolateInputs
    assert md.coSimulation.maxOutputDerivativeOrder == 1
    assert not md.coSimulation.providesDirectionalDerivative
    variables = {v.name: v for v in md.modelVariables}
    units = {u.name for u in md.unitDefinitions}
    for v in md.modelVariables:
        if v.type == "Real":
            assert v.unit in units, v.name
            assert f"[{v.unit}]" in v.description, v.name
    for i, side, w in points():
        for member, k, causality in [
            ("suspensionForce", 205, "input"),
            ("staticLoad", 101, "output"),
            ("bogieDisplacement", 102, "output"),
            ("bogieVelocity", 103, "output"),
            ("couplingStiffness", 70, "parameter"),
            ("couplingDamping", 71, "parameter"),
        ]:
            v = variables[f"wheelset[{i}].{side}.{member}"]
            assert v.valueReference == 1000 * w + k, v.name
            assert v.causality == causality, v.name
    for name in ["carBody.roll", "carBody.rollAcceleration", "carBody.pitchAcceleration", "bogie[1].roll", "bogie[2].roll"]:
        assert variables[name].causality == "output"
    assert variables["carBody.rollAcceleration"].unit == "rad/s2"


def test_at_rest_nothing_moves_and_the_loads_are_the_statics():
    result = simulate_fmu(COACH, stop_time=0.5, output_interval=1e-3)
    names = result.dtype.names[1:]
    assert len(names) == 8 * 3 + 12
    for name in names:
        column = result[name]
        if name.endswith("staticLoad"):
            assert column[0] == pytest.approx(Q, rel=1e-14), name
        else:
            assert column[0] == 0.0, name
        assert np.all(column == column[0]), name


class Coach:
    """Coach.fmu driven by hand through fmpy."""

    def __init__(self, tmp_path: Path, start: dict[str, float]):
        self.md = read_model_description(COACH)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=extract(COACH, unzipdir=str(tmp_path / "Coach")),
            modelIdentifier="Coach",
            instanceName="coach",
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.set(start)
        self.fmu.exitInitializationMode()
        self.time = 0.0

    def set(self, values: dict[str, float]):
        self.fmu.setReal([self.vr[n] for n in values], [float(x) for x in values.values()])

    def get(self, names) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vr[n] for n in names]))

    def step(self, h: float):
        self.fmu.doStep(self.time, h)
        self.time += h

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def closed_form_rolls(delta: float, a: float = 1.0, s: float = 1.0, k_s: float = 0.41e6) -> tuple[float, float, float]:
    """Rolls [rad] of bogie 1, bogie 2 and the car body under the left forces of wheelsets 1 and
    2 up by delta [N], wheels held on their primaries: the roll moment -2 a delta on bogie 1
    against k_phi = 2 k_p (k_p + k_s') / (2 k_p + k_s'), k_p = 4 k_r a^2, k_s' = 2 k_s s^2."""
    k_p, k_s2 = 4 * K_R * a * a, 2 * k_s * s * s
    k_phi = 2 * k_p * (k_p + k_s2) / (2 * k_p + k_s2)
    bogie1 = -2 * a * delta / k_phi
    bogie2 = k_s2 * bogie1 / (2 * k_p + k_s2)
    return bogie1, bogie2, 0.5 * (bogie1 + bogie2)


def test_a_one_sided_load_on_held_wheels_rolls_by_the_closed_form(tmp_path):
    """A Jacobi loop with wheels held still on their primary springs (P = Q + k_r z_b + c_r v_b +
    extra), the interface Jacobian k_r, c_r set (which makes this coupling exact at any step): the left forces of wheelsets 1 and 2 up by 5 kN
    lift bogie 1's left side (negative roll) and, after settling, every roll is the closed form's."""
    delta = 5e3
    coupling = {f"wheelset[{i}].{side}.coupling{what}": value for i, side, _ in points() for what, value in [("Stiffness", K_R), ("Damping", C_R)]}
    coach = Coach(tmp_path, {"solver.timeStep": 1e-3, **coupling})
    forces = [f"wheelset[{i}].{side}.suspensionForce" for i, side, _ in points()]
    displacement = [f"wheelset[{i}].{side}.bogieDisplacement" for i, side, _ in points()]
    velocity = [f"wheelset[{i}].{side}.bogieVelocity" for i, side, _ in points()]
    loads = coach.get([f"wheelset[{i}].{side}.staticLoad" for i, side, _ in points()])
    extra = np.zeros(8)
    extra[[0, 2]] = delta  # wheelset 1 left, wheelset 2 left
    try:
        # A Jacobi master: the wheels' forces at t_n come from the bogie motion they were given
        # at t_(n-1) (the motion Coach.fmu anchors its interface Jacobian at).
        h, given = 1e-2, (coach.get(displacement), coach.get(velocity))
        for _ in range(4000):
            wheels = loads + K_R * given[0] + C_R * given[1] + extra
            given = coach.get(displacement), coach.get(velocity)
            coach.set(dict(zip(forces, wheels)))
            coach.step(h)
        rolls = coach.get(["bogie[1].roll", "bogie[2].roll", "carBody.roll"])
        rates = coach.get(velocity)
    finally:
        coach.free()
    closed = closed_form_rolls(delta)
    print(f"rolls (bogie 1, bogie 2, car body) {rolls} rad; closed form {closed} rad")
    assert rolls[0] < rolls[2] < rolls[1] < 0.0
    np.testing.assert_allclose(rolls, closed, rtol=1e-6)
    assert np.max(np.abs(rates)) < 1e-9
