"""Co-simulation at coarse steps through the FMUs, as fmpy sees them (SPEC §10): what the model
descriptions declare, the track FMUs' directional derivatives against central differences of
their outputs, input derivatives through fmpy's `set_input_derivatives`, Vehicle.fmu's output
derivatives, and the warning for a time step too long for the flat."""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile
from ctypes import byref
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.logging import addLoggerProxy
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    calloc,
    free,
)

from conftest import FMU_DIR

K_R, C_R = 2.21e6, 165.96e3  # the paper's primary suspension [N/m, N.s/m]


def fmu_file(name: str) -> str:
    return str(Path(FMU_DIR) / f"{name}.fmu")


def model_structure(name: str) -> dict[str, list[str]]:
    """Each output's declared direct dependencies, by name."""
    with zipfile.ZipFile(fmu_file(name)) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    names = [sv.get("name") for sv in root.iter("ScalarVariable")]
    outputs = root.find("ModelStructure/Outputs")
    return {names[int(u.get("index")) - 1]: [names[int(i) - 1] for i in u.get("dependencies", "").split()] for u in outputs}


@pytest.mark.parametrize(
    "name, interpolates, derivative_order, directional",
    [("WheelRail", True, 0, True), ("WheelRail4", True, 0, True), ("Vehicle", True, 1, False)],
)
def test_the_model_descriptions_declare_what_each_fmu_provides(name, interpolates, derivative_order, directional):
    cs = read_model_description(fmu_file(name)).coSimulation
    assert cs.canInterpolateInputs == interpolates
    assert (cs.maxOutputDerivativeOrder or 0) == derivative_order
    assert cs.providesDirectionalDerivative == directional


def test_the_suspension_forces_are_the_only_direct_feedthrough():
    structure = model_structure("WheelRail4")
    loads = [f"wheel[{j}].staticLoad" for j in range(1, 5)]
    for output, dependencies in structure.items():
        if output.endswith("suspensionForce"):
            wheel = output.split(".")[0]
            assert sorted(dependencies) == sorted([f"{wheel}.bogieDisplacement", f"{wheel}.bogieVelocity", *loads]), output
        else:
            assert dependencies == [], output
    assert sorted(model_structure("WheelRail")["suspensionForce"]) == ["bogieDisplacement", "bogieVelocity", "staticLoad"]


# --- a slave with a logger -------------------------------------------------------------------

LOG: list[tuple[int, str, str]] = []


def _logger(environment, instance, status, category, message):
    LOG.append((status, (category or b"").decode(), (message or b"").decode()))


LOGGER = fmi2CallbackLoggerTYPE(_logger)


def callbacks() -> fmi2CallbackFunctions:
    """Callbacks whose logger reaches _logger. fmpy's native proxy, which formats the variadic
    message, keeps one target for the whole process (the last registered: other tests in the
    same process register theirs), so each instance registers ours again, on fresh callbacks
    (registering twice on one struct would make the proxy its own target)."""
    functions = fmi2CallbackFunctions()
    functions.logger = LOGGER
    functions.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    functions.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(functions))
    return functions


class Slave:
    def __init__(self, name: str, tmp_path: Path, start: dict[str, float]):
        self.md = read_model_description(fmu_file(name))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=extract(fmu_file(name), unzipdir=str(tmp_path / name)),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.callbacks = callbacks()  # kept alive as long as the instance
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=False)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for n, v in start.items():
            kind = next(x.type for x in self.md.modelVariables if x.name == n)
            if kind == "Real":
                self.fmu.setReal([self.vr[n]], [float(v)])
            elif kind == "Boolean":
                self.fmu.setBoolean([self.vr[n]], [bool(v)])
            else:
                self.fmu.setInteger([self.vr[n]], [int(v)])
        self.fmu.exitInitializationMode()
        self.time = 0.0

    def step(self, h: float, n: int = 1):
        for _ in range(n):
            self.fmu.doStep(self.time, h)
            self.time += h

    def get(self, names) -> list[float]:
        return self.fmu.getReal([self.vr[n] for n in names])

    def set(self, values: dict[str, float]):
        self.fmu.setReal([self.vr[n] for n in values], list(values.values()))

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


# --- directional derivatives ------------------------------------------------------------------


@pytest.mark.parametrize("name, wheels", [("WheelRail", 1), ("WheelRail4", 4)])
def test_directional_derivatives_agree_with_central_differences_of_the_outputs(name, wheels, tmp_path):
    start = {"irregularity.spectrum": 3, "speed": 30.0, "contact.moving": wheels > 1}
    s = Slave(name, tmp_path, start)
    prefix = (lambda i: f"wheel[{i}].") if wheels > 1 else (lambda i: "")
    bogie = {f"{prefix(i)}bogieDisplacement": 1e-4 * i for i in range(1, wheels + 1)}
    bogie.update({f"{prefix(i)}bogieVelocity": -2e-3 * i for i in range(1, wheels + 1)})
    s.set(bogie)
    s.step(1e-3, 100)
    structure = model_structure(name)
    largest = {"bogieDisplacement": K_R, "bogieVelocity": C_R, "staticLoad": 1.0}
    steps = {"bogieDisplacement": 1e-7, "bogieVelocity": 1e-5, "staticLoad": 1.0}
    checked = 0
    for output, dependencies in structure.items():
        for known in dependencies:
            exact = s.fmu.getDirectionalDerivative([s.vr[output]], [s.vr[known]], [1.0])[0]
            (value,) = s.get([known])
            kind = known.split(".")[-1]
            h = steps[kind]
            s.set({known: value + h})
            (plus,) = s.get([output])
            s.set({known: value - h})
            (minus,) = s.get([output])
            s.set({known: value})
            central = (plus - minus) / (2 * h)
            assert abs(central - exact) <= 1e-6 * max(abs(exact), largest[kind]), f"d{output}/d{known}: {exact} against {central}"
            if kind != "staticLoad" and known.split(".")[0] == output.split(".")[0]:
                assert exact == (K_R if kind == "bogieDisplacement" else C_R)
            checked += 1
    assert checked == wheels * (2 + wheels)
    # A seed vector: the sum of the columns, weighted.
    out = [s.vr[f"{prefix(1)}suspensionForce"]]
    knowns = [s.vr[f"{prefix(1)}bogieDisplacement"], s.vr[f"{prefix(1)}bogieVelocity"]]
    combined = s.fmu.getDirectionalDerivative(out, knowns, [2.0, -3.0])[0]
    assert combined == pytest.approx(2.0 * K_R - 3.0 * C_R, rel=1e-12)
    s.free()


def test_with_the_car_inside_the_bogie_inputs_do_not_reach_the_suspension_force(tmp_path):
    s = Slave("WheelRail4", tmp_path, {"vehicle.model": 2})
    s.step(1e-3, 10)
    vr = s.vr
    d = s.fmu.getDirectionalDerivative([vr["wheel[1].suspensionForce"]], [vr["wheel[1].bogieDisplacement"]], [1.0])
    assert d == [0.0]
    s.free()


# --- input derivatives -----------------------------------------------------------------------


def bogie_sine(stop: float, dt: float = 1e-5) -> np.ndarray:
    """A 1 mm, 8 Hz bogie bounce, with its velocity."""
    t = np.arange(0.0, stop + dt / 2, dt)
    w = 2 * np.pi * 8.0
    signal = np.zeros(len(t), dtype=[("time", np.float64), ("bogieDisplacement", np.float64), ("bogieVelocity", np.float64)])
    signal["time"], signal["bogieDisplacement"], signal["bogieVelocity"] = t, 1e-3 * np.sin(w * t), 1e-3 * w * np.cos(w * t)
    return signal


@pytest.fixture
def fmpy_input_derivatives(monkeypatch):
    """fmpy 0.3.32's Input gives every group of continuous inputs a derivative buffer of 9
    values whatever their number (simulation.py, `derivatives=(value_type * 9)()`), so
    `set_input_derivatives=True` fails unless exactly 9 inputs are driven. Sized to the group
    here; everything else is fmpy's own."""
    import fmpy.simulation

    original = fmpy.simulation.Input.__init__

    def sized(self, *args, **kwargs):
        original(self, *args, **kwargs)
        self.continuous = [c._replace(derivatives=(type(c.values)._type_ * len(c.vrs))()) for c in self.continuous]

    monkeypatch.setattr(fmpy.simulation.Input, "__init__", sized)


def test_input_derivatives_make_a_coarse_step_follow_a_moving_bogie(tmp_path, fmpy_input_derivatives):
    """fmpy's set_input_derivatives against held inputs, WheelRail.fmu without flat, driven by
    a bogie bounce, contact force sampled every 2 ms against the run that reads the bogie every
    internal step."""
    stop = 0.5
    signal = bogie_sine(stop)
    common = dict(stop_time=stop, input=signal, start_values={"flat.depth": 0.0}, output=["contactForce"])
    reference = simulate_fmu(fmu_file("WheelRail"), output_interval=1e-4, **common)
    held = simulate_fmu(fmu_file("WheelRail"), output_interval=2e-3, **common)
    ramped = simulate_fmu(fmu_file("WheelRail"), output_interval=2e-3, set_input_derivatives=True, **common)

    def rms_error(result):
        at = np.interp(result["time"], reference["time"], reference["contactForce"])
        return float(np.sqrt(np.mean((result["contactForce"] - at) ** 2)))

    swing = float(np.ptp(reference["contactForce"]))
    assert swing > 1e3, swing  # the bogie's motion reaches the contact
    held_error, ramped_error = rms_error(held), rms_error(ramped)
    print(f"contact force rms error at H = 2 ms: held {held_error:.2f} N, ramped {ramped_error:.2f} N (swing {swing:.0f} N)")
    assert ramped_error < 0.2 * held_error


def test_an_input_derivative_holds_for_one_step(tmp_path):
    s = Slave("WheelRail", tmp_path, {"flat.depth": 0.0})
    s.fmu.setRealInputDerivatives([s.vr["bogieDisplacement"]], [1], [0.1])
    s.step(1e-3)
    after_one = s.get(["suspensionForce"])[0]
    # The next steps hold the input (the derivative was for one step): the same as a run that
    # ramps once and then sets the derivative back to 0.
    s.step(1e-3, 5)
    u = Slave("WheelRail", tmp_path / "b", {"flat.depth": 0.0})
    u.fmu.setRealInputDerivatives([u.vr["bogieDisplacement"]], [1], [0.1])
    u.step(1e-3)
    assert u.get(["suspensionForce"])[0] == after_one
    u.fmu.setRealInputDerivatives([u.vr["bogieDisplacement"]], [1], [0.0])
    u.step(1e-3, 5)
    assert u.get(["contactForce", "suspensionForce"]) == s.get(["contactForce", "suspensionForce"])
    # A ramp that would leave the input's range is refused and changes nothing.
    before = s.get(["contactForce"])
    s.fmu.setRealInputDerivatives([s.vr["bogieDisplacement"]], [1], [1e4])
    with pytest.raises(Exception):
        s.fmu.doStep(s.time, 1e-3)
    assert s.get(["contactForce"]) == before
    s.free()
    u.free()


# --- Vehicle.fmu's output derivatives ----------------------------------------------------------


def test_vehicle_output_derivatives_are_the_rates_of_its_outputs(tmp_path):
    s = Slave("Vehicle", tmp_path, {"solver.timeStep": 1e-6})
    q = s.get(["wheel[1].staticLoad"])[0]
    s.set({"wheel[1].suspensionForce": q - 2e4, "wheel[3].suspensionForce": q + 1e4})
    s.step(1e-3, 30)
    outputs = [v.name for v in s.md.modelVariables if v.causality == "output"]
    rates = s.fmu.getRealOutputDerivatives([s.vr[n] for n in outputs], [1] * len(outputs))
    before = s.get(outputs)
    s.step(1e-6)
    after = s.get(outputs)
    for name, rate, a, b in zip(outputs, rates, before, after):
        difference = (b - a) / 1e-6
        assert abs(difference - rate) <= 1e-3 * max(abs(rate), 1e-9), f"{name}: rate {rate} against {difference}"
    s.free()


# --- the time step and the flat ---------------------------------------------------------------


@pytest.mark.parametrize("name", ["WheelRail", "WheelRail4"])
def test_a_time_step_too_long_for_the_flat_is_warned_of_once(name, tmp_path):
    LOG.clear()
    s = Slave(name, tmp_path, {"speed": 30.0})
    s.step(1e-3, 20)
    warnings = [m for m in LOG if m[1] == "logStatusWarning"]
    assert len(warnings) == 1, LOG
    assert "30 m/s" in warnings[0][2] and "solver.timeStep" in warnings[0][2], warnings
    s.free()
    # The paper case (18 m/s) is silent.
    LOG.clear()
    s = Slave(name, tmp_path / "paper", {})
    s.step(1e-3, 20)
    assert [m for m in LOG if m[1] == "logStatusWarning"] == []
    s.free()


# --- the fmpy master in Gauss–Seidel order (examples/cosim.py --master gauss-seidel) ----------

COSIM = Path(__file__).resolve().parents[2] / "examples" / "cosim.py"
Q_COACH = 61_128.5625  # the coach's static wheel load [N]
WHEEL_FORCES = [f"wheel[{i}].contactForce" for i in range(1, 5)]


def cosim(tmp_path: Path, host: str, step: float, stop_time: float, *extra: str, speed: float = 30.0,
          spectrum: str = "germanHigh") -> np.ndarray:
    """examples/cosim.py in its own process; the contact forces [N], one row per communication point."""
    import subprocess
    import sys

    output = tmp_path / f"{host}-{step:g}-{'-'.join(extra)}.csv"
    args = [sys.executable, str(COSIM), "--host", host, "--step", repr(step), "--stop-time", repr(stop_time), "--speed", repr(speed),
            "--spectrum", spectrum, "--seed", "1", "--output", str(output), "--fmu-dir", str(FMU_DIR), *extra]
    done = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, f"cosim.py {' '.join(args[2:])}: {done.returncode}\n{done.stderr[-2000:]}"
    data = np.genfromtxt(output, delimiter=",", names=True, deletechars="")
    return np.column_stack([data["time"], *[data[name] for name in WHEEL_FORCES]])


@pytest.mark.parametrize("step", [1e-4, 5e-3])
def test_the_coach_at_rest_stays_at_rest_in_gauss_seidel_order(step, tmp_path):
    """2 s on a perfect track, standing: every contact force is Q (|F − Q| ≤ 0.05 N < 1e-6 Q), no drift."""
    result = cosim(tmp_path, "fmpy", step, 2.0, "--master", "gauss-seidel", speed=0.0, spectrum="none")
    assert result[-1, 0] == pytest.approx(2.0, abs=1e-9)
    worst = float(np.max(np.abs(result[:, 1:] - Q_COACH)))
    drift = float(np.max(np.abs(result[:, 1:] - result[0, 1:])))
    assert worst <= 0.05 < 1e-6 * Q_COACH, f"max |F - Q| = {worst} N"
    assert drift <= 1e-9 * Q_COACH, f"the contact forces drift by {drift} N"


def test_gauss_seidel_order_holds_the_contact_force_at_coarse_steps(tmp_path):
    """The coach at 30 m/s on German high track (seed 1), 0.5 s, the interface Jacobian: in
    Gauss–Seidel order the contact forces stay within 1 % of Q rms of the monolithic run at
    H = 2 ms and within 3 % at 5 ms (measured over 3 s: 0.39 % and 2.1 %), where Jacobi order is
    2.3 % and 5.7 % off; and it stays bounded at 10 ms (4.1 %). Jacobi order with the bogie input
    derivatives: 1.61 % at 2 ms over 3 s."""
    reference = cosim(tmp_path, "monolithic", 1e-4, 0.5)

    def error(result: np.ndarray) -> float:
        rows = np.round(result[:, 0] / 1e-4).astype(int) - 1
        return float(100 * np.sqrt(np.mean((result[:, 1:] - reference[rows, 1:]) ** 2)) / Q_COACH)

    measured = {}
    for step in (2e-3, 5e-3, 1e-2):
        measured[("gauss-seidel", step)] = error(cosim(tmp_path, "fmpy", step, 0.5, "--master", "gauss-seidel"))
    for step in (2e-3, 5e-3):
        measured[("jacobi", step)] = error(cosim(tmp_path, "fmpy", step, 0.5))
    # Jacobi with the bogie input derivatives: the track's force comes from the ramps' end, and the
    # master hands Vehicle the force at its anchor's motion (without that: as bad as held inputs).
    measured[("jacobi + input derivatives", 2e-3)] = error(cosim(tmp_path, "fmpy", 2e-3, 0.5, "--input-derivatives"))
    print(", ".join(f"{master} H = {step * 1e3:g} ms: {e:.3f} % of Q" for (master, step), e in measured.items()))
    assert measured[("gauss-seidel", 2e-3)] <= 1.0
    assert measured[("gauss-seidel", 5e-3)] <= 3.0
    assert measured[("gauss-seidel", 1e-2)] <= 10.0
    for step in (2e-3, 5e-3):
        assert measured[("gauss-seidel", step)] < 0.5 * measured[("jacobi", step)]
    assert measured[("jacobi + input derivatives", 2e-3)] < 0.8 * measured[("jacobi", 2e-3)]


@pytest.mark.parametrize("extra", [["--host", "libcosim"], ["--host", "fmpy", "--input-derivatives"]])
def test_gauss_seidel_order_is_refused_where_it_is_not_offered(extra, tmp_path):
    import subprocess
    import sys

    done = subprocess.run([sys.executable, str(COSIM), *extra, "--master", "gauss-seidel", "--stop-time", "1e-3",
                           "--output", str(tmp_path / "x.csv"), "--fmu-dir", str(FMU_DIR)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and "--master gauss-seidel" in done.stderr, done.stderr
    assert not (tmp_path / "x.csv").exists()
