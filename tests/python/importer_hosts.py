"""Runs an FMU's default run (WheelRail.fmu: the paper case) under one FMI host and prints the
outputs as JSON.

    python importer_hosts.py HOST FMU

HOST is `fmpy` (the reference importer, `simulate_fmu`), `libcosim` (Open Simulation Platform's
libcosim through libcosimpy) or `ecos` (Vico's ecos through ecospy). Every host runs the paper case
as the user would set it up in that host: all parameters and inputs at their start values, a fixed
communication step of 0.1 ms (WheelRail: = solver.timeStep), 200 steps (0.02 s). The last line on stdout is
one JSON object:

    {"host": ..., "version": ..., "steps": [0, 1, ...], "time": [...],
     "outputs": {"contactForce": [...], ..., "contactLost": [0, 1, ...]}}

`steps[i]` is the number of communication steps done when row i was read (0 = after
initialization, where the host shows it; libcosim's observers start after the first step).
Floats are printed with repr, so they round-trip exactly. tests/python/test_importers.py runs
each host in its own process, so a crash inside a host (or the FMU) fails that test only.
"""

import json
import sys
import zipfile
import xml.etree.ElementTree as ET

STEP = 1e-4          # communication step [s]
STEPS = 200          # communication steps
INSTANCE = "wheelrail"


def outputs_of(fmu: str) -> list[tuple[str, str]]:
    """(name, type) of every output, read from the FMU's own modelDescription.xml."""
    with zipfile.ZipFile(fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    found = []
    for sv in root.iter("ScalarVariable"):
        if sv.get("causality") == "output":
            kind = next(child.tag for child in sv if child.tag in ("Real", "Integer", "Boolean", "String", "Enumeration"))
            found.append((sv.get("name"), kind))
    return found


def run_fmpy(fmu: str, outputs):
    import fmpy
    from fmpy import simulate_fmu

    names = [name for name, _ in outputs]
    result = simulate_fmu(fmu, stop_time=STEPS * STEP, step_size=STEP, output_interval=STEP, output=names)
    return {
        "host": "fmpy",
        "version": fmpy.__version__,
        "steps": list(range(len(result))),
        "time": [float(t) for t in result["time"]],
        "outputs": {name: [float(v) if kind == "Real" else int(v) for v in result[name]] for name, kind in outputs},
    }


def run_libcosim(fmu: str, outputs):
    from importlib.metadata import version

    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    # libcosim counts time in integer nanoseconds.
    execution = CosimExecution.from_step_size(step_size=round(STEP * 1e9))
    slave = execution.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu, instance_name=INSTANCE))
    assert slave >= 0, "libcosim refused the FMU"
    references = {v.name.decode(): v.reference for v in execution.slave_variables(slave)}
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)

    reals = [name for name, kind in outputs if kind == "Real"]
    booleans = [name for name, kind in outputs if kind == "Boolean"]
    rows = {name: [] for name, _ in outputs}
    steps, time = [], []
    for n in range(1, STEPS + 1):
        assert execution.step(), f"libcosim step {n} failed: {execution.status()}"
        # (libcosimpy refuses an empty list of references: Vehicle.fmu has no Boolean output.)
        if reals:
            for name, value in zip(reals, observer.last_real_values(slave, [references[n_] for n_ in reals])):
                rows[name].append(float(value))
        if booleans:
            for name, value in zip(booleans, observer.last_boolean_values(slave, [references[n_] for n_ in booleans])):
                rows[name].append(int(bool(value)))
        steps.append(n)
        time.append(execution.status().current_time * 1e-9)
    return {"host": "libcosim", "version": version("libcosimpy"), "steps": steps, "time": time, "outputs": rows}


def run_ecos(fmu: str, outputs):
    from importlib.metadata import version

    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    EcosLib.set_log_level("warn")
    rows = {name: [] for name, _ in outputs}
    steps, time = [], []
    with EcosSimulationStructure() as structure:
        structure.add_model(INSTANCE, fmu)
        with EcosSimulation(structure=structure, step_size=STEP) as sim:
            assert sim.init(), f"ecos init failed: {EcosLib.get_last_error()}"

            def sample(n):
                for name, kind in outputs:
                    identifier = f"{INSTANCE}::{name}"
                    rows[name].append(sim.get_real(identifier) if kind == "Real" else int(sim.get_bool(identifier)))
                steps.append(n)
                time.append(sim.get_time())

            sample(0)
            for n in range(1, STEPS + 1):
                sim.step()
                sample(n)
            sim.terminate()
    return {"host": "ecos", "version": f"ecospy {version('ecospy')}, libecosc {EcosLib.version()}",
            "steps": steps, "time": time, "outputs": rows}


HOSTS = {"fmpy": run_fmpy, "libcosim": run_libcosim, "ecos": run_ecos}


def main(argv):
    if len(argv) != 3 or argv[1] not in HOSTS:
        print(f"usage: {argv[0]} {{{'|'.join(HOSTS)}}} FMU", file=sys.stderr)
        return 2
    host, fmu = argv[1], argv[2]
    result = HOSTS[host](fmu, outputs_of(fmu))
    sys.stdout.flush()
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
