"""The coach on the track, monolithic or co-simulated in libcosim, ecos or a plain fmpy master.

    python examples/cosim.py [--system halfcoach|coach] --host {monolithic,libcosim,ecos,fmpy} [--algorithm fixed|ecco]
        --step H --stop-time T --speed V --spectrum {none,germanLow,germanHigh,fra} --seed N
        [--flat-depth D] [--cross-level on|off] [--moving] [--coupling plain|jacobian] [--input-derivatives]
        [--input-extrapolation] [--master jacobi|gauss-seidel] [--solver-time-step DT] --output FILE.csv

Two systems (`--system`, class System below), each a track FMU under a vehicle FMU, connected name
to name at the primary suspensions (the ports):

- `halfcoach` (the default): SPEC §7.3's half coach over one rail, WheelRail4.fmu under
  Vehicle.fmu (the car body and two bogie frames, bounce and pitch, on the secondary suspension),
  four ports `wheel[1…4]`, files in examples/cosim/. What follows names this system's FMUs.
- `coach`: SPEC §9's whole coach over both rails, WheelsetTrack.fmu (four wheelsets with bounce
  and roll on the complete track) under Coach.fmu (car body and two bogie frames, bounce, pitch
  and roll), eight ports `wheelset[1…4].left|right`, files in examples/cosim/coach/. Every host,
  every coupling and master option alike (not `--input-extrapolation`, WheelRail4's): read
  WheelsetTrack for WheelRail4 and Coach for Vehicle below, the port for `wheel[i]`; its
  `monolithic` run is WheelsetTrack.fmu with the whole coach inside (`vehicle.model` = 2).
  `--flat-depth` goes to wheelset 1's left wheel; `--cross-level` sets
  `irregularity.crossLevel` (default on, the FMU's default).

Hosts:

- `monolithic`: WheelRail4.fmu alone with `vehicle.model` = 2 (car), the bodies integrated inside
  it with the rest, driven by fmpy's FMU2Slave at communication step H (the FMU's own solver step
  stays `solver.timeStep`, 0.1 ms; H only sets how often a row is written: the reference is
  H = 0.1 ms, a row every solver step). The bogie-side inputs are not used in this mode.
- `fmpy`: WheelRail4.fmu (`vehicle.model` = 1, none) coupled to Vehicle.fmu by the fixed-step
  master of this file: Jacobi, at each communication point every output of both FMUs is read,
  then every connected input set, then both FMUs step by H with their inputs held constant.
  `--master gauss-seidel` runs it in Gauss–Seidel order instead: Vehicle steps first with the
  track's suspension forces of t_k, then WheelRail4 steps with Vehicle's bogie motion of t_k + H,
  held over the step (see below).
- `libcosim`: Open Simulation Platform's libcosim (libcosimpy) from examples/cosim/OspSystemStructure.xml,
  with its fixed-step algorithm (`--algorithm fixed`, Jacobi as well) or ECCO
  (`--algorithm ecco`: the communication step follows the energy residual of the four
  force × velocity power bonds, suspension force × bogie velocity, starting from H). libcosim
  0.11.2 cannot load a file with more than one power bond (see the file's comment): the fixed
  step runs from a copy without them, ECCO is built through libcosimpy's API from the file's
  simulators, connections, bonds and EccoConfiguration. ECCO's steps are not multiples of the
  FMUs' solver.timeStep (0.1 ms): the FMUs then take shorter internal steps (the interval over
  the next whole number of steps), which changes the track model's own time-step error, and
  every change of step refactorizes its matrices.
- `ecos`: Vico's ecos (ecospy) from examples/cosim/SystemStructure.ssd, zipped with the FMUs into
  an .ssp; its fixed-step algorithm is Jacobi too.

The connections (the same in every host, read from SystemStructure.ssd), i = 1…4:
WheelRail4.wheel[i].suspensionForce → Vehicle.wheel[i].suspensionForce;
Vehicle.wheel[i].bogieDisplacement / bogieVelocity / staticLoad → WheelRail4's inputs of the
same names.

The coupling (`--coupling`, every co-simulating host): `jacobian` (the default) sets Vehicle.fmu's
`wheel[i].couplingStiffness` k_c and `wheel[i].couplingDamping` c_c to ∂P_i/∂z_b,i and ∂P_i/∂v_b,i
of the track: the bogie frame then feels P = P_n + k_c (z_b − z_b,n) + c_c (v_b − v_b,n) inside each
communication step instead of the held P_n, anchored at the bogie motion of the communication
point P_n was computed from (right for Jacobi masters, which every host here is). The values are
read from WheelRail4.fmu itself, not copied: before the run the script instantiates WheelRail4 with
the run's settings through fmpy, initializes it and asks fmi2GetDirectionalDerivative for
∂ wheel[i].suspensionForce / ∂ wheel[i].bogieDisplacement and / ∂ wheel[i].bogieVelocity (the
primary suspension's k_r and c_r). They reach Vehicle as fmpy's setReal before initialization,
as Vehicle InitialValues in the libcosim run's OSP copy (and in the ECCO execution), and as a
parameter binding on Vehicle in the ecos run's .ssd. `plain` sets them to 0: plain Jacobi, the
force held over the step, bit for bit the FMUs' default.

`--master gauss-seidel` (fmpy host only, no --input-derivatives): the track's P_k is then
computed from the bogie motion of t_k itself (its inputs ended there), while Vehicle's coupling
is anchored for a Jacobi master at t_(k-1); so the master hands Vehicle
P_k − k_c (z_b,k − z_b,k-1) − c_c (v_b,k − v_b,k-1), and Vehicle integrates exactly
P_k + k_c (z_b − z_b,k) + c_c (v_b − v_b,k) through the step. Measured (3 s, 30 m/s, German high,
jacobian): 0.39 % of Q rms at H = 2 ms, 2.1 % at 5 ms, 4.1 % at 10 ms, against Jacobi's 2.3 %,
5.7 %, 8.5 % (docs/cosimulation.md).

`--input-derivatives` (fmpy host only): at each communication point the master also gives
WheelRail4's bogieDisplacement and bogieVelocity inputs their first derivatives,
fmi2SetRealInputDerivatives, from Vehicle's fmi2GetRealOutputDerivatives of the connected
outputs (the bogie velocity and acceleration), so the bogie inputs ramp through the step. The
track's suspension force after such a step comes from the ramps' end, z_b,k + ż_b,k H, while
Vehicle anchors at z_b,k: the master hands Vehicle that force less k_c ż_b,k H + c_c z̈_b,k H, the
force at the anchor's motion. The suspension force into Vehicle stays held (a ramp from backward
differences of the track's force destabilises 5 ms steps).

`--input-extrapolation` (halfcoach, every co-simulating host, Jacobi order without input
derivatives): sets WheelRail4's `coupling.extrapolateInputs` = true (the FMI layer's own Boolean
parameter; the run copies always carry the run's value, false without the option, replacing the
system files' true). WheelRail4 then carries its bogie inputs through each step by itself: from
the bogie motion set at t_k, each internal step moves the bogie points by the bogie frames'
accelerance (vehicle.bogieMass, vehicle.bogiePitchInertia, vehicle.wheelbase, the same defaults
as Vehicle's) under the wheels' own suspension forces, and its suspension forces after the step are
still read at the bogie motion set, the one Vehicle's coupling is anchored at. No host call is
needed, so libcosim and ecos get it as fmpy does. Measured (3 s, 30 m/s, German high, jacobian):
0.80 % of Q rms at H = 2 ms, 1.2 % at 5 ms, 1.5 % at 10 ms, in all three hosts bit for bit
(docs/cosimulation.md).

`--solver-time-step DT` sets `solver.timeStep` on both FMUs (and on the monolithic run); default
the FMUs' 1e-4 s. The paper's 25 mm flat at 30 m/s needs DT ≤ 69.4 µs (12 steps across it):
use 5e-5 there, and communication steps that are multiples of DT.

Every host gets the same settings: the input `speed` = V [m/s]; the parameters
`irregularity.spectrum` (1 none, 2 germanLow, 3 germanHigh, 4 fra), `irregularity.seed` = N,
`wheel[1].flat.depth` = D [m] (default 0, a round wheel; the paper's flat is 0.2e-3) and
`wheel[2…4].flat.depth` = 0 (coach: every one of the eight set, as WheelsetTrack's own default
puts the paper's flat on wheelset 1's left wheel); with `--moving`, `contact.moving` = true (the
contacts travel along the rails); coach: `irregularity.crossLevel`; everything else at the FMUs'
defaults. The Boolean parameters reach libcosim as OSP Boolean InitialValues and ecos as SSV
Booleans.

libcosim 0.11 and ecos 0.7 do not import FMI 2.0 Enumeration variables at all (they drop them
from the model description, so they can be neither set nor read). FMI 2.0 sets an Enumeration
through fmi2SetInteger, so for these two hosts the script hands over a copy of WheelRail4.fmu whose
modelDescription.xml declares the Enumeration parameters this run sets (`irregularity.spectrum`)
as Integer with the same value reference: the host then makes exactly the fmi2SetInteger call
that fmpy makes. The binary and the GUID are unchanged. The run files (the OSP copy or the .ssp)
are written to a temporary directory, or to --run-dir, which is kept.

Output: a CSV with the columns `time` [s], `wheel[1…4].contactForce` [N],
`carBody.displacement` [m], `carBody.acceleration` [m/s²] (positive downward), one row per
communication step from t = H on (ECCO: at each of its communication points); coach:
`wheelset[1…4].left|right.contactForce` [N] (wheelset 1 left, right, wheelset 2 left, …),
`carBody.displacement` [m], `carBody.acceleration` [m/s²], `carBody.pitch` [rad], `carBody.roll`
[rad] (positive when the left side goes down). The wall time of
the run (loading, initialization and stepping; not writing the CSV) goes to stderr.

The FMUs are looked up in target/fmu/ (or $CARGO_TARGET_DIR/fmu/, or --fmu-dir), where
`cargo run --release -p fmu-build` builds them. Needs only fmpy, libcosimpy, ecospy and numpy
(examples/requirements.txt); ecos needs Debian's libtbb12.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import shutil
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
COSIM_DIR = REPO / "examples" / "cosim"


@dataclass(frozen=True)
class System:
    """One coupled pair of FMUs of examples/cosim/: a track FMU (rails and wheels) under a vehicle
    FMU (the bodies above the primary suspensions), connected name to name at `ports`, the
    primary suspensions (each a name prefix: `<port>.suspensionForce` from the track to the
    vehicle, `<port>.bogieDisplacement`, `.bogieVelocity`, `.staticLoad` back; the vehicle's
    interface Jacobian `<port>.couplingStiffness`, `.couplingDamping`)."""

    name: str  # --system
    track: str  # the track FMU's file stem, and its instance name in every host
    vehicle: str  # the vehicle FMU's, and its instance name
    directory: Path  # where its OspSystemStructure.xml, SystemStructure.ssd and *_OspModelDescription.xml are
    ports: tuple[str, ...]
    car_body: tuple[str, ...]  # the vehicle's outputs written to the CSV after the contact forces
    monolithic: bool  # the track FMU carries the bodies itself (`vehicle.model` = 2): --host monolithic
    cross_level: bool  # the track FMU has `irregularity.crossLevel`
    extrapolates: bool  # the track FMU can extrapolate its bogie inputs (`coupling.extrapolateInputs`)

    @property
    def osp_file(self) -> Path:
        return self.directory / "OspSystemStructure.xml"

    @property
    def ssd_file(self) -> Path:
        return self.directory / "SystemStructure.ssd"

    @property
    def contact_forces(self) -> list[str]:
        return [f"{port}.contactForce" for port in self.ports]

    @property
    def columns(self) -> list[str]:
        return ["time", *self.contact_forces, *self.car_body]

    @property
    def coupling_stiffness(self) -> list[str]:
        return [f"{port}.couplingStiffness" for port in self.ports]

    @property
    def coupling_damping(self) -> list[str]:
        return [f"{port}.couplingDamping" for port in self.ports]


SYSTEMS = {
    # SPEC §7.3's half coach over one rail: WheelRail4.fmu under Vehicle.fmu, four wheels.
    "halfcoach": System("halfcoach", "WheelRail4", "Vehicle", COSIM_DIR, tuple(f"wheel[{i}]" for i in range(1, 5)),
                        ("carBody.displacement", "carBody.acceleration"), monolithic=True, cross_level=False, extrapolates=True),
    # SPEC §9's whole coach over both rails: WheelsetTrack.fmu under Coach.fmu, four wheelsets, eight wheels.
    "coach": System("coach", "WheelsetTrack", "Coach", COSIM_DIR / "coach",
                    tuple(f"wheelset[{i}].{side}" for i in range(1, 5) for side in ("left", "right")),
                    ("carBody.displacement", "carBody.acceleration", "carBody.pitch", "carBody.roll"), monolithic=True, cross_level=True,
                    extrapolates=False),
}


def system_of(args) -> System:
    """The run's System (`--system`); arguments without one (callers of the functions below) get
    the half coach."""
    return SYSTEMS[getattr(args, "system", "halfcoach")]


SPECTRA = {"none": 1, "germanLow": 2, "germanHigh": 3, "fra": 4}
VEHICLE_MODEL_NONE, VEHICLE_MODEL_CAR = 1, 2

OSP_NS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OSPA_NS = "http://opensimulationplatform.com/SSP/OSPAnnotations"


class CosimError(RuntimeError):
    """A run that cannot go on; main() prints it and exits with 1."""


# --- what every host shares ----------------------------------------------------------------


@dataclass(frozen=True)
class Connection:
    """One coupling: `source_element.source` (an output) drives `target_element.target` (an input)."""

    source_element: str
    source: str
    target_element: str
    target: str


def connections(system: System) -> list[Connection]:
    """The couplings of the system's SystemStructure.ssd, in its order (the fmpy master uses the
    same file as ecos; tests/python/test_cosim.py checks that OspSystemStructure.xml has the same)."""
    root = ET.parse(system.ssd_file).getroot()
    found = []
    for c in root.iter(f"{{{SSD_NS}}}Connection"):
        found.append(Connection(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector")))
    return found


def settings(args: argparse.Namespace, monolithic: bool) -> dict[str, float | int | bool]:
    """The track FMU's parameters and unconnected inputs for this run, by name."""
    system = system_of(args)
    values: dict[str, float | int | bool] = {
        "speed": float(args.speed),
        "irregularity.spectrum": SPECTRA[args.spectrum],
        "irregularity.seed": int(args.seed),
    }
    for k, port in enumerate(system.ports):
        values[f"{port}.flat.depth"] = float(args.flat_depth) if k == 0 else 0.0
    if system.cross_level:
        values["irregularity.crossLevel"] = getattr(args, "cross_level", "on") == "on"
    if getattr(args, "moving", False):
        values["contact.moving"] = True
    if args.solver_time_step is not None:
        values["solver.timeStep"] = float(args.solver_time_step)
    if monolithic:
        values["vehicle.model"] = VEHICLE_MODEL_CAR
    elif system.extrapolates:
        # The track FMU that can carry the bodies itself (WheelRail4, with vehicle.*) extrapolates
        # its bogie inputs by them (the layer's Boolean parameter), always written so that the
        # run's value replaces the system file's.
        values[EXTRAPOLATE_INPUTS] = bool(getattr(args, "input_extrapolation", False))
    return values


EXTRAPOLATE_INPUTS = "coupling.extrapolateInputs"


def track_coupling(args, fmus: dict[str, Path], work: Path) -> tuple[list[float], list[float]]:
    """(k_c, c_c) per port from the track FMU itself: an fmpy instance with the run's settings,
    initialized, asked fmi2GetDirectionalDerivative for ∂ <port>.suspensionForce /
    ∂ <port>.bogieDisplacement [N/m] and / ∂ <port>.bogieVelocity [N·s/m]."""
    system = system_of(args)
    # Unzipped into a directory of its own: overwriting a loaded binary would crash the process.
    probe = Slave(fmus[system.track], f"{system.track}-coupling", Path(tempfile.mkdtemp(prefix="coupling-", dir=work)))
    probe.set(settings(args, False))
    probe.fmu.setupExperiment(startTime=0.0, stopTime=args.stop_time)
    probe.fmu.enterInitializationMode()
    probe.fmu.exitInitializationMode()
    stiffness, damping = [], []
    for port in system.ports:
        force, = probe.references([f"{port}.suspensionForce"])
        displacement, velocity = probe.references([f"{port}.bogieDisplacement", f"{port}.bogieVelocity"])
        stiffness.append(float(probe.fmu.getDirectionalDerivative([force], [displacement], [1.0])[0]))
        damping.append(float(probe.fmu.getDirectionalDerivative([force], [velocity], [1.0])[0]))
    probe.fmu.terminate()
    probe.fmu.freeInstance()
    if not all(math.isfinite(v) and v >= 0 for v in stiffness + damping):
        raise CosimError(f"{system.track}.fmu's directional derivatives are not a usable coupling: k = {stiffness}, c = {damping}")
    return stiffness, damping


def vehicle_settings(args, fmus: dict[str, Path], work: Path) -> dict[str, float]:
    """The vehicle FMU's parameters for this run, by name: the coupling (jacobian: the track's
    directional derivatives; plain: 0) and solver.timeStep when given."""
    system = system_of(args)
    if args.coupling == "jacobian":
        stiffness, damping = track_coupling(args, fmus, work)
    else:
        stiffness, damping = [0.0] * len(system.ports), [0.0] * len(system.ports)
    values: dict[str, float] = {**dict(zip(system.coupling_stiffness, stiffness)), **dict(zip(system.coupling_damping, damping))}
    if args.solver_time_step is not None:
        values["solver.timeStep"] = float(args.solver_time_step)
    check_names(fmus[system.vehicle], values)
    if args.coupling == "jacobian":
        print(f"cosim.py: coupling from {system.track}'s directional derivatives: "
              f"k_c = {', '.join(f'{k:.6g}' for k in stiffness)} N/m, c_c = {', '.join(f'{c:.6g}' for c in damping)} N·s/m", file=sys.stderr)
    return values


@dataclass(frozen=True)
class Variable:
    name: str
    value_reference: int
    kind: str  # Real, Integer, Boolean, String, Enumeration
    causality: str
    start: str | None


def read_model_description(fmu: Path) -> tuple[ET.Element, dict[str, Variable]]:
    with zipfile.ZipFile(fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    variables = {}
    for sv in root.iter("ScalarVariable"):
        kind = next(child for child in sv if child.tag in ("Real", "Integer", "Boolean", "String", "Enumeration"))
        variables[sv.get("name")] = Variable(sv.get("name"), int(sv.get("valueReference")), kind.tag, sv.get("causality", "local"), kind.get("start"))
    return root, variables


def check_names(fmu: Path, names) -> dict[str, Variable]:
    """The FMU's variables; fails naming every one of `names` the FMU does not have."""
    _, variables = read_model_description(fmu)
    missing = [n for n in names if n not in variables]
    if missing:
        raise CosimError(f"{fmu} has no variable {', '.join(missing)} (is it the FMU this script expects?)")
    return variables


def check_vehicle_model_default(fmu: Path) -> None:
    """The co-simulated runs leave `vehicle.model` at its default, which must be 1 (none); a track
    FMU without it (WheelsetTrack) carries no bodies."""
    _, variables = read_model_description(fmu)
    if "vehicle.model" not in variables:
        return
    start = variables["vehicle.model"].start
    if start is not None and int(start) != VEHICLE_MODEL_NONE:
        raise CosimError(f"{fmu}: vehicle.model starts at {start}, not 1 (none): the co-simulated runs rely on that default")


def host_copy(fmu: Path, names, destination: Path) -> Path:
    """A copy of `fmu` at `destination` whose modelDescription.xml declares the Enumeration
    variables among `names` as Integer (same value reference, start, and the items' range), for
    hosts that do not import Enumerations (libcosim 0.11, ecos 0.7). Every other entry of the
    archive is copied byte for byte, stored uncompressed (ZIP_STORED): recompressing the binary
    cost more start-up time than the whole of a short run, and the host unpacks it faster too."""
    with zipfile.ZipFile(fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
        items: dict[str, list[int]] = {}
        for simple in root.iter("SimpleType"):
            enum = simple.find("Enumeration")
            if enum is not None:
                items[simple.get("name")] = [int(item.get("value")) for item in enum.iter("Item")]
        changed = []
        for sv in root.iter("ScalarVariable"):
            enum = sv.find("Enumeration")
            if sv.get("name") not in names or enum is None:
                continue
            values = items.get(enum.get("declaredType"), [])
            enum.tag = "Integer"
            enum.attrib.pop("declaredType", None)
            if values:
                enum.set("min", enum.get("min", str(min(values))))
                enum.set("max", enum.get("max", str(max(values))))
            changed.append(sv.get("name"))
        xml = ET.tostring(root, encoding="utf-8", xml_declaration=True)
        with zipfile.ZipFile(destination, "w", zipfile.ZIP_STORED) as out:
            for info in archive.infolist():
                data = xml if info.filename == "modelDescription.xml" else archive.read(info)
                stored = zipfile.ZipInfo(info.filename, info.date_time)
                stored.external_attr = info.external_attr
                stored.compress_type = zipfile.ZIP_STORED
                out.writestr(stored, data)
    if changed:
        print(f"cosim.py: the host's copy of {fmu.name} declares {', '.join(changed)} as Integer (it drops Enumerations)", file=sys.stderr)
    return destination


class Recorder:
    """The CSV's rows as the run produces them, in `columns` (a System's)."""

    def __init__(self, columns: list[str]):
        self.columns = columns
        self.rows: list[list[float]] = []

    def add(self, t: float, forces, car_body) -> None:
        row = [float(t), *map(float, forces), *map(float, car_body)]
        if not all(math.isfinite(v) for v in row):
            raise CosimError(f"non-finite output at t = {t} s: {dict(zip(self.columns, row))}")
        self.rows.append(row)

    def write(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        with open(path, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(self.columns)
            for row in self.rows:
                writer.writerow([repr(v) for v in row])


def step_count(step: float, stop_time: float) -> int:
    """The number of fixed communication steps H in T; T must be a whole number of them."""
    n = round(stop_time / step)
    if n < 1 or abs(n * step - stop_time) > 1e-9 * max(stop_time, 1.0):
        raise CosimError(f"--stop-time {stop_time} is not a whole number of --step {step}")
    return n


# --- fmpy: the monolithic run and the Jacobi master -----------------------------------------


class Slave:
    """One FMU instance through fmpy's FMU2Slave, its variables by name."""

    def __init__(self, fmu: Path, instance_name: str, work: Path):
        from fmpy import extract
        from fmpy import read_model_description as fmpy_model_description
        from fmpy.fmi2 import FMU2Slave

        description = fmpy_model_description(str(fmu))
        self.name = instance_name
        self.variables = {v.name: v for v in description.modelVariables}
        unzipped = extract(str(fmu), unzipdir=str(work / instance_name))
        self.fmu = FMU2Slave(
            guid=description.guid,
            unzipDirectory=unzipped,
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self.fmu.instantiate(loggingOn=False)

    def references(self, names) -> list[int]:
        missing = [n for n in names if n not in self.variables]
        if missing:
            raise CosimError(f"{self.name} has no variable {', '.join(missing)}")
        return [self.variables[n].valueReference for n in names]

    def set(self, values: dict[str, float | int | bool]) -> None:
        reals = [(self.variables[n].valueReference, float(v)) for n, v in values.items() if self.variables[n].type == "Real"]
        integers = [(self.variables[n].valueReference, int(v)) for n, v in values.items() if self.variables[n].type in ("Integer", "Enumeration")]
        booleans = [(self.variables[n].valueReference, bool(v)) for n, v in values.items() if self.variables[n].type == "Boolean"]
        other = [n for n in values if self.variables[n].type not in ("Real", "Integer", "Enumeration", "Boolean")]
        if other:
            raise CosimError(f"{self.name}: cannot set {other}")
        if reals:
            self.fmu.setReal([r for r, _ in reals], [v for _, v in reals])
        if integers:
            self.fmu.setInteger([r for r, _ in integers], [v for _, v in integers])
        if booleans:
            self.fmu.setBoolean([r for r, _ in booleans], [v for _, v in booleans])


def run_monolithic(args, fmus: dict[str, Path], work: Path) -> Recorder:
    system = system_of(args)
    check_names(fmus[system.track], [*settings(args, True), *system.contact_forces, *system.car_body])
    n = step_count(args.step, args.stop_time)
    track = Slave(fmus[system.track], system.track, work)
    outputs = track.references(system.contact_forces + list(system.car_body))
    track.set(settings(args, True))
    track.fmu.setupExperiment(startTime=0.0, stopTime=args.stop_time)
    track.fmu.enterInitializationMode()
    track.fmu.exitInitializationMode()
    recorder = Recorder(system.columns)
    wheels = len(system.ports)
    for k in range(n):
        track.fmu.doStep(currentCommunicationPoint=k * args.step, communicationStepSize=args.step)
        values = track.fmu.getReal(outputs)
        recorder.add((k + 1) * args.step, values[:wheels], values[wheels:])
    track.fmu.terminate()
    track.fmu.freeInstance()
    return recorder


def run_fmpy(args, fmus: dict[str, Path], work: Path) -> Recorder:
    """The fixed-step Jacobi master: at each communication point t_k = k H, read every connected
    output of both FMUs, set every connected input, then step both FMUs from t_k by H."""
    system = system_of(args)
    check_vehicle_model_default(fmus[system.track])
    n = step_count(args.step, args.stop_time)
    slaves = {system.track: Slave(fmus[system.track], system.track, work), system.vehicle: Slave(fmus[system.vehicle], system.vehicle, work)}
    # For each FMU, the FMU its outputs feed and both ends' value references, in the SSD's order.
    links = {}
    for name, slave in slaves.items():
        group = [c for c in connections(system) if c.source_element == name]
        targets = {c.target_element for c in group}
        if len(targets) != 1 or not targets <= set(slaves):
            raise CosimError(f"{name}'s outputs feed {sorted(targets)}: this master couples two FMUs both ways")
        target = targets.pop()
        links[name] = (slaves[target], slave.references([c.source for c in group]), slaves[target].references([c.target for c in group]))

    def transfer(name: str) -> None:
        target, outputs, inputs = links[name]
        target.fmu.setReal(inputs, slaves[name].fmu.getReal(outputs))

    track, vehicle = slaves[system.track], slaves[system.vehicle]
    forces = track.references(system.contact_forces)
    car_body = vehicle.references(system.car_body)
    track.set(settings(args, False))
    vehicle_values = vehicle_settings(args, fmus, work)
    vehicle.set(vehicle_values)
    # --input-derivatives: the vehicle's outputs that feed the track's bogie inputs, and those inputs.
    ramped = [c for c in connections(system) if c.source_element == system.vehicle and c.target_element == system.track
              and c.target.endswith((".bogieDisplacement", ".bogieVelocity"))]
    ramp_sources, ramp_targets = vehicle.references([c.source for c in ramped]), track.references([c.target for c in ramped])
    first_order = [1] * len(ramped)
    for slave in slaves.values():
        slave.fmu.setupExperiment(startTime=0.0, stopTime=args.stop_time)
        slave.fmu.enterInitializationMode()
    # Initialization: the vehicle's outputs (bogie points at rest, static wheel loads) first, into
    # the wheel model before it computes its static equilibrium; then its suspension forces back.
    vehicle.fmu.exitInitializationMode()
    transfer(system.vehicle)
    track.fmu.exitInitializationMode()
    transfer(system.track)

    recorder = Recorder(system.columns)
    try:
        if args.master == "gauss-seidel":
            fmpy_gauss_seidel_steps(args, n, links, track, vehicle, forces, car_body, vehicle_values, recorder)
        else:
            fmpy_steps(args, n, slaves, links, track, vehicle, forces, car_body, ramp_sources, ramp_targets, first_order, vehicle_values,
                       recorder)
    except Exception as e:  # fmpy's FMICallException: an FMU refused a call (a diverging run's inputs out of range)
        if type(e).__name__ != "FMICallException":
            raise
        raise CosimError(f"fmpy master: {e} at t = {len(recorder.rows) * args.step:g} s (the FMU's range checks refuse a diverging run's inputs)") from None
    for slave in slaves.values():
        slave.fmu.terminate()
        slave.fmu.freeInstance()
    return recorder


def anchored(system: System, vehicle_values: dict[str, float], sources: list[str]) -> list[tuple[float, float, int, int]]:
    """For each of the track's outputs that feed the vehicle (<port>.suspensionForce, in the SSD's
    order): the vehicle's k_c and c_c of that port, and where the port's bogie displacement and
    velocity sit in `sources` (names of the vehicle's outputs)."""
    found = []
    for c in connections(system):
        if c.source_element != system.track:
            continue
        wheel = c.target.rsplit(".", 1)[0]
        found.append((vehicle_values[f"{wheel}.couplingStiffness"], vehicle_values[f"{wheel}.couplingDamping"],
                      sources.index(f"{wheel}.bogieDisplacement"), sources.index(f"{wheel}.bogieVelocity")))
    return found


def fmpy_steps(args, n, slaves, links, track, vehicle, forces, car_body, ramp_sources, ramp_targets, first_order, vehicle_values,
               recorder) -> None:
    """run_fmpy's n communication steps.

    With --input-derivatives, WheelRail4 ends each step with its bogie inputs where their ramps
    took them, z_b,k + ż_b,k H, and its suspension force P_k+1 is computed from that motion; but
    Vehicle's coupling is anchored at its bogie motion of t_k, the motion a held input leaves.
    So Vehicle is handed P_k+1 − k_c ż_b,k H − c_c z̈_b,k H: the force at the anchor's motion (P is
    linear in the bogie inputs), and the coupling adds exactly the rest."""
    system = system_of(args)
    names = [c.source for c in connections(system) if c.source_element == system.vehicle and c.target_element == system.track
             and c.target.endswith((".bogieDisplacement", ".bogieVelocity"))]
    correction = anchored(system, vehicle_values, names) if args.input_derivatives else []
    last = None  # the bogie rates of the last step (ramp_sources' order)
    for k in range(n):
        t = k * args.step
        # Jacobi: all outputs at t_k are read before any input is set.
        values = {name: slaves[name].fmu.getReal(outputs) for name, (_, outputs, _) in links.items()}
        if last is not None:
            values[system.track] = [p - (kc * last[z] + cc * last[v]) * args.step for p, (kc, cc, z, v) in zip(values[system.track], correction)]
        for name, (target, _, inputs) in links.items():
            target.fmu.setReal(inputs, values[name])
        if args.input_derivatives:
            # Valid for the next doStep only: set before every step, from the outputs' rates at t_k.
            last = vehicle.fmu.getRealOutputDerivatives(ramp_sources, first_order)
            track.fmu.setRealInputDerivatives(ramp_targets, first_order, last)
        for slave in slaves.values():
            slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=args.step)
        recorder.add((k + 1) * args.step, track.fmu.getReal(forces), vehicle.fmu.getReal(car_body))


def fmpy_gauss_seidel_steps(args, n, links, track, vehicle, forces, car_body, vehicle_values, recorder) -> None:
    """run_fmpy's n communication steps in Gauss–Seidel order, Vehicle first (`--master
    gauss-seidel`): at t_k the track's suspension forces P_k go to Vehicle, Vehicle steps to
    t_k + H, and WheelRail4 then steps with Vehicle's new bogie motion, held over its step.

    P_k is then computed from the bogie motion of t_k itself (WheelRail4's inputs ended there),
    while Vehicle's interface Jacobian is anchored at the previous communication point (right for
    a Jacobi master, whose P_k comes from the motion of t_(k-1)). So Vehicle is handed
    P_k − k_c (z_k − z_(k-1)) − c_c (v_k − v_(k-1)): it then integrates exactly
    P_k + k_c (z − z_k) + c_c (v − v_k) through the step."""
    system = system_of(args)
    _, v_outputs, v_inputs = links[system.vehicle]  # Vehicle's outputs → WheelRail4's inputs
    _, t_outputs, t_inputs = links[system.track]  # WheelRail4's suspension forces → Vehicle's inputs
    correction = anchored(system, vehicle_values, [c.source for c in connections(system) if c.source_element == system.vehicle])
    previous = vehicle.fmu.getReal(v_outputs)  # the anchor: Vehicle's motion at the previous point
    for k in range(n):
        t = k * args.step
        motion = vehicle.fmu.getReal(v_outputs)
        suspension = track.fmu.getReal(t_outputs)
        vehicle.fmu.setReal(t_inputs, [p - kc * (motion[z] - previous[z]) - cc * (motion[v] - previous[v])
                                       for p, (kc, cc, z, v) in zip(suspension, correction)])
        vehicle.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=args.step)
        track.fmu.setReal(v_inputs, vehicle.fmu.getReal(v_outputs))
        track.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=args.step)
        previous = motion
        recorder.add((k + 1) * args.step, track.fmu.getReal(forces), vehicle.fmu.getReal(car_body))


# --- libcosim ----------------------------------------------------------------------------


def model_name(fmu: Path) -> str:
    root, _ = read_model_description(fmu)
    return root.get("modelName")


def host_kind(variable: Variable) -> str:
    """The type a host that drops Enumerations sets `variable` as (see host_copy): its own, or
    Integer for an Enumeration."""
    return "Integer" if variable.kind == "Enumeration" else variable.kind


def xml_value(value: float | int | bool) -> str:
    """A value as the OSP and SSV files write it (xs:double, xs:int, xs:boolean)."""
    return ("true" if value else "false") if isinstance(value, bool) else repr(value)


def osp_run_directory(args, fmus: dict[str, Path], run_dir: Path, bonds: bool) -> Path:
    """The run's copy of the system's OspSystemStructure.xml in `run_dir`, with the FMUs (the
    track's as the host's copy) and the OSP model descriptions (named by each FMU's modelName)
    beside it. `bonds` = False drops the powerBond attributes: libcosim 0.11 refuses a
    configuration with more than one bond (its check that bond names are unique runs inside the
    loop that adds the bonds, after the first one), whatever the algorithm."""
    system = system_of(args)
    values = settings(args, False)
    track_variables = check_names(fmus[system.track], values)
    check_names(fmus[system.vehicle], [c.source for c in connections(system) if c.source_element == system.vehicle] + list(system.car_body))
    check_vehicle_model_default(fmus[system.track])
    host_copy(fmus[system.track], values, run_dir / f"{system.track}.fmu")
    shutil.copyfile(fmus[system.vehicle], run_dir / f"{system.vehicle}.fmu")
    for name in (system.track, system.vehicle):
        shutil.copyfile(system.directory / f"{name}_OspModelDescription.xml", run_dir / f"{model_name(fmus[name])}_OspModelDescription.xml")

    ET.register_namespace("", OSP_NS)
    tree = ET.parse(system.osp_file)
    root = tree.getroot()
    child(root, "BaseStepSize").text = repr(args.step)
    child(root, "Algorithm").text = "ecco" if args.algorithm == "ecco" else "fixedStep"
    ecco = child(root, "EccoConfiguration")
    for tag, value in ecco_parameters(args).items():
        child(ecco, tag).text = repr(value)
    vehicle_values = vehicle_settings(args, fmus, run_dir)
    for simulator in child(root, "Simulators"):
        simulator.set("source", f"{simulator.get('name')}.fmu")
        # The run's values replace the file's (Vehicle's coupling there is the default for
        # hand-run files; the run's is read from the track FMU).
        initial = simulator.find(f"{{{OSP_NS}}}InitialValues")
        if initial is None:
            initial = ET.SubElement(simulator, f"{{{OSP_NS}}}InitialValues")
        run_values = values if simulator.get("name") == system.track else vehicle_values
        for entry in list(initial):
            if entry.get("variable") in run_values:
                initial.remove(entry)
        for name, value in run_values.items():
            kind = "Real" if simulator.get("name") != system.track else host_kind(track_variables[name])
            entry = ET.SubElement(initial, f"{{{OSP_NS}}}InitialValue", {"variable": name})
            ET.SubElement(entry, f"{{{OSP_NS}}}{kind}", {"value": xml_value(value)})
    if not bonds:
        for connection in root.iter(f"{{{OSP_NS}}}VariableConnection"):
            connection.attrib.pop("powerBond", None)
    path = run_dir / "OspSystemStructure.xml"
    tree.write(path, encoding="utf-8", xml_declaration=True)
    return path


def child(parent: ET.Element, tag: str) -> ET.Element:
    found = parent.find(f"{{{OSP_NS}}}{tag}")
    if found is None:
        raise CosimError(f"OspSystemStructure.xml: no <{tag}> in <{parent.tag.split('}')[-1]}>")
    return found


def ecco_parameters(args) -> dict[str, float]:
    """OspSystemStructure.xml's EccoConfiguration with the run's options: StepSize = H (the first
    step), the bounds widened to include H."""
    ecco = child(ET.parse(system_of(args).osp_file).getroot(), "EccoConfiguration")
    values = {e.tag.split("}")[-1]: float(e.text) for e in ecco}
    overrides = {"MinimumStepSize": args.ecco_min_step, "MaximumStepSize": args.ecco_max_step,
                 "RelativeTolerance": args.ecco_rtol, "AbsoluteTolerance": args.ecco_atol}
    values.update({k: v for k, v in overrides.items() if v is not None})
    values["StepSize"] = args.step
    values["MinimumStepSize"] = min(values["MinimumStepSize"], args.step)
    values["MaximumStepSize"] = max(values["MaximumStepSize"], args.step)
    return values


def osp_couplings(path: Path) -> list[tuple[Connection, str | None]]:
    """The VariableConnections of an OSP file: (connection, power bond name or None)."""
    found = []
    for c in ET.parse(path).getroot().iter(f"{{{OSP_NS}}}VariableConnection"):
        ends = {v.get("causality"): v for v in c.iter(f"{{{OSP_NS}}}Variable")}
        if set(ends) != {"input", "output"}:
            raise CosimError(f"{path}: every VariableConnection needs an output and an input end")
        out, inp = ends["output"], ends["input"]
        found.append((Connection(out.get("simulator"), out.get("name"), inp.get("simulator"), inp.get("name")), c.get("powerBond")))
    return found


def ecco_execution(args, run_dir: Path, values: dict[str, float | int], kinds: dict[str, str]):
    """libcosim's ECCO execution built through libcosimpy from the run's OSP file: its
    simulators, connections, initial values, EccoConfiguration and its power bonds (which
    libcosim 0.11 cannot load from the file itself, see osp_run_directory)."""
    from libcosimpy._internal import get_last_error_message
    from libcosimpy.CosimAlgorithm import CosimAlgorithm, EccoParams
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave

    system = system_of(args)
    osp_file = system.osp_file
    config = run_dir / "OspSystemStructure.xml"
    p = ecco_parameters(args)
    algorithm = CosimAlgorithm.create_ecco_algorithm(EccoParams(
        safety_factor=p["SafetyFactor"], step_size=p["StepSize"], min_step_size=p["MinimumStepSize"],
        max_step_size=p["MaximumStepSize"], min_change_rate=p["MinimumChangeRate"], max_change_rate=p["MaximumChangeRate"],
        abs_tolerance=p["AbsoluteTolerance"], rel_tolerance=p["RelativeTolerance"], p_gain=p["ProportionalGain"], i_gain=p["IntegralGain"],
    ))
    execution = CosimExecution.from_algorithm(algorithm)
    index, references = {}, {}
    for simulator in child(ET.parse(config).getroot(), "Simulators"):
        name = simulator.get("name")
        index[name] = execution.add_local_slave(CosimLocalSlave(fmu_path=str(run_dir / simulator.get("source")), instance_name=name))
        if index[name] < 0:
            raise CosimError(f"libcosim refused {name}: {get_last_error_message()}")
        references[name] = {v.name.decode(): v.reference for v in execution.slave_variables(index[name])}
    couplings = osp_couplings(osp_file)
    for c, _ in couplings:
        if execution.connect_real_variables(index[c.source_element], references[c.source_element][c.source],
                                            index[c.target_element], references[c.target_element][c.target]) is False:
            raise CosimError(f"libcosim: cannot connect {c}: {get_last_error_message()}")
    # The run copy's InitialValues, every simulator's: the track's settings (`values`, `kinds`)
    # and the vehicle's coupling and solver step, as the fixed-step algorithm gets them from the file.
    for simulator in child(ET.parse(config).getroot(), "Simulators"):
        name = simulator.get("name")
        for entry in simulator.iter(f"{{{OSP_NS}}}InitialValue"):
            variable, typed = entry.get("variable"), entry[0]
            kind = typed.tag.split("}")[-1]
            if name == system.track and variable in values:
                kind = "Integer" if kinds[variable] == "Enumeration" else kinds[variable]
            reference = references[name][variable]
            value = typed.get("value")
            if kind == "Real":
                ok = execution.real_initial_value(index[name], reference, float(value))
            elif kind == "Boolean":
                ok = execution.boolean_initial_value(index[name], reference, value == "true")
            else:
                ok = execution.integer_initial_value(index[name], reference, int(value))
            if not ok:
                raise CosimError(f"libcosim: cannot set {name}.{variable} = {value}: {get_last_error_message()}")
    bonds: dict[str, list[Connection]] = {}
    for c, bond in couplings:
        if bond:
            bonds.setdefault(bond, []).append(c)
    if not bonds:
        raise CosimError(f"{osp_file} declares no power bond: ECCO needs them")
    for bond, pair in bonds.items():
        # Each simulator of the bond: the output and the input it has in the bond's two
        # connections; ECCO compares output × input of the one with output × input of the other.
        ends = {}
        for c in pair:
            ends.setdefault(c.source_element, {})["output"] = references[c.source_element][c.source]
            ends.setdefault(c.target_element, {})["input"] = references[c.target_element][c.target]
        if len(pair) != 2 or len(ends) != 2 or any(len(e) != 2 for e in ends.values()):
            raise CosimError(f"{osp_file}: power bond {bond} is not two opposite connections between two simulators")
        (a, ea), (b, eb) = ends.items()
        if algorithm.add_power_bond(index[a], ea["output"], ea["input"], index[b], eb["output"], eb["input"]) < 0:
            raise CosimError(f"libcosim: power bond {bond}: {get_last_error_message()}")
    return execution, algorithm, index, references


def run_libcosim(args, fmus: dict[str, Path], run_dir: Path) -> Recorder:
    """libcosim's fixed-step algorithm from the run's copy of OspSystemStructure.xml (its power
    bonds dropped), or ECCO built from the same file through libcosimpy (ecco_execution).

    The whole interval runs in one libcosim call, simulate_until, with no Python in the loop: a
    time-series observer keeps the CSV's variables at every communication point, and they are
    read after the run. The rows are those a loop of execution.step() gives reading a
    last-value observer after each step, bit for bit; that loop was slower by the Python per
    step and by the observer, which has every variable of both FMUs read after every step."""
    from libcosimpy._internal import get_last_error_message
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    system = system_of(args)
    ecco = args.algorithm == "ecco"
    if ecco:
        # Every ECCO step is at least its minimum step (+ 1: nanosecond rounding).
        most_steps = math.ceil(args.stop_time / ecco_parameters(args)["MinimumStepSize"]) + 1
    else:
        most_steps = step_count(args.step, args.stop_time)
    config = osp_run_directory(args, fmus, run_dir, bonds=False)
    algorithm = None  # ECCO's: kept alive while its execution runs
    if ecco:
        values = settings(args, False)
        kinds = {n: v.kind for n, v in check_names(fmus[system.track], values).items() if n in values}
        execution, algorithm, index, references = ecco_execution(args, run_dir, values, kinds)
    else:
        execution = CosimExecution.from_osp_config_file(str(config))
        index = {name: execution.slave_index_from_instance_name(name) for name in (system.track, system.vehicle)}
        if None in index.values():
            raise CosimError(f"libcosim has simulators {[s.name.decode() for s in execution.slave_infos()]}, not {system.track} and {system.vehicle}")
        references = {name: {v.name.decode(): v.reference for v in execution.slave_variables(i)} for name, i in index.items()}
    # The CSV's variables, (simulator, variable name), in its column order.
    recorded = [(system.track, n) for n in system.contact_forces] + [(system.vehicle, n) for n in system.car_body]
    observed = list(recorded)
    if ecco:
        # ECCO reads the power bonds' inputs from the simulators, but libcosim 0.11 exposes an
        # input only for setting ("Variable with reference … not found in exposed variables"):
        # a last-value observer exposes every variable for reading, a time-series observer only
        # those it observes, so it observes the bonds' inputs too (they stay out of the CSV).
        observed += [(c.target_element, c.target) for c, bond in osp_couplings(system.osp_file) if bond]
    # The buffer holds every sample of the run, step 0 (t = 0) included; a full buffer would drop
    # the oldest, which time_series() refuses.
    observer = CosimObserver.create_time_series(buffer_size=most_steps + 1)
    if not execution.add_observer(observer=observer):
        raise CosimError(f"libcosim: add_observer failed: {get_last_error_message()}")
    for simulator, name in observed:
        if not observer.start_time_series(index[simulator], references[simulator][name], CosimVariableType.REAL):
            raise CosimError(f"libcosim: cannot observe {simulator}.{name}: {get_last_error_message()}")

    stop_ns = round(args.stop_time * 1e9)
    if not execution.simulate_until(stop_ns):
        raise CosimError(f"libcosim: simulate_until failed at t = {execution.status().current_time * 1e-9} s: {get_last_error_message()}")
    # simulate_until ends once less than 1 % of the last step is left before T; the rows end at
    # the first communication point at or past T (ECCO's steps do not land on T), so finish with
    # single steps if it stopped short.
    now = execution.status().current_time
    while now < stop_ns:
        if not execution.step():
            raise CosimError(f"libcosim: step failed at t = {now * 1e-9} s: {get_last_error_message()}")
        now = execution.status().current_time
    series = [time_series(observer, index[simulator], references[simulator][name], f"{simulator}.{name}", now) for simulator, name in recorded]
    execution.stop()
    del algorithm

    times = series[0][0]
    if any(other != times for other, _ in series[1:]):
        raise CosimError(f"libcosim: the observer's samples of {system.track} and {system.vehicle} are not at the same times")
    columns = [samples for _, samples in series]
    recorder = Recorder(system.columns)
    wheels = len(system.ports)
    for k, t in enumerate(times):
        recorder.add(t * 1e-9, [c[k] for c in columns[:wheels]], [c[k] for c in columns[wheels:]])
    return recorder


def time_series(observer, slave: int, reference: int, name: str, end_ns: int) -> tuple[list[int], list[float]]:
    """A libcosim time-series observer's samples of one Real variable (simulator `slave`, value
    reference `reference`, `name` for messages) at the communication points t_1 … t_n = `end_ns`
    (steps 1 … n): (times [ns], values). Read in chunks, as ECCO's n is not known before the run;
    fails if the observer lost a sample."""
    chunk = 1 << 15
    times: list[int] = []
    values: list[float] = []
    while not times or times[-1] < end_ns:
        # From step 1: libcosimpy trims what it read by counting the steps numbered 0.
        first = len(times) + 1
        t, steps, v = observer.time_series_real_samples(slave, reference, from_step=first, sample_count=chunk)
        if not steps or steps != list(range(first, first + len(steps))):
            raise CosimError(f"libcosim: the observer lost samples of {name} from step {first} on (its buffer was too small)")
        times += t
        values += v
    if times[-1] != end_ns:
        raise CosimError(f"libcosim: the last sample of {name} is at {times[-1]} ns, not {end_ns} ns")
    return times, values


# --- ecos --------------------------------------------------------------------------------


def ssp_file(args, fmus: dict[str, Path], run_dir: Path) -> Path:
    """The run's .ssp in `run_dir`: the system's SystemStructure.ssd with the run's parameter set
    "run" on the track (WheelRail4, WheelsetTrack) and on the vehicle (Vehicle, Coach: its
    coupling and solver step), each replacing the file's bindings, resources/<track>.fmu (the host's
    copy) and resources/<vehicle>.fmu, all stored without compression (the FMUs are zip archives
    already)."""
    system = system_of(args)
    values = settings(args, False)
    vehicle_values = vehicle_settings(args, fmus, run_dir)
    track_variables = check_names(fmus[system.track], values)
    check_vehicle_model_default(fmus[system.track])
    track_copy = host_copy(fmus[system.track], values, run_dir / f"{system.track}.fmu")
    for prefix, uri in (("ssc", SSC_NS), ("ssd", SSD_NS), ("ssv", SSV_NS), ("osp", OSPA_NS)):
        ET.register_namespace(prefix, uri)  # ecos reads the prefixes literally: keep them
    tree = ET.parse(system.ssd_file)
    root = tree.getroot()
    for component in root.iter(f"{{{SSD_NS}}}Component"):
        if component.get("name") == system.vehicle:
            for old in component.findall(f"{{{SSD_NS}}}ParameterBindings"):
                component.remove(old)
            run_parameter_set(component, {name: ("Real", value) for name, value in vehicle_values.items()})
            continue
        if component.get("name") != system.track:
            continue
        # The run's set replaces the file's (WheelRail4's extrapolation there is for hand runs).
        for old in component.findall(f"{{{SSD_NS}}}ParameterBindings"):
            component.remove(old)
        # Connectors of the parameters the host sees as Integer (see host_copy).
        for connector in component.iter(f"{{{SSD_NS}}}Connector"):
            enum = connector.find(f"{{{SSC_NS}}}Enumeration")
            if enum is not None and connector.get("name") in values:
                enum.tag = f"{{{SSC_NS}}}Integer"
                enum.attrib.pop("name", None)
        kinds = {name: host_kind(track_variables[name]) for name in values}
        run_parameter_set(component, {name: (kinds[name], value) for name, value in values.items()})
    ssd = run_dir / "SystemStructure.ssd"
    tree.write(ssd, encoding="utf-8", xml_declaration=True)
    path = run_dir / "coach.ssp"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_STORED) as archive:
        archive.write(ssd, "SystemStructure.ssd")
        archive.write(track_copy, f"resources/{system.track}.fmu")
        archive.write(fmus[system.vehicle], f"resources/{system.vehicle}.fmu")
    return path


def run_parameter_set(component: ET.Element, values: dict[str, tuple[str, float | int | bool]]) -> None:
    """Binds to an SSD component the inline parameter set "run" of `values` (name: (SSV type,
    value)), which ecos applies at init(parameter_set="run")."""
    bindings = ET.SubElement(component, f"{{{SSD_NS}}}ParameterBindings")
    binding = ET.SubElement(bindings, f"{{{SSD_NS}}}ParameterBinding")
    inline = ET.SubElement(binding, f"{{{SSD_NS}}}ParameterValues")
    parameter_set = ET.SubElement(inline, f"{{{SSV_NS}}}ParameterSet", {"version": "1.0", "name": "run"})
    parameters = ET.SubElement(parameter_set, f"{{{SSV_NS}}}Parameters")
    for name, (kind, value) in values.items():
        parameter = ET.SubElement(parameters, f"{{{SSV_NS}}}Parameter", {"name": name})
        ET.SubElement(parameter, f"{{{SSV_NS}}}{kind}", {"value": xml_value(value)})


def run_ecos(args, fmus: dict[str, Path], run_dir: Path) -> Recorder:
    from ecospy import EcosLib, EcosSimulation

    EcosLib.set_log_level("warn")
    path = ssp_file(args, fmus, run_dir)
    n = step_count(args.step, args.stop_time)
    system = system_of(args)
    forces = [f"{system.track}::{name}" for name in system.contact_forces]
    car_body = [f"{system.vehicle}::{name}" for name in system.car_body]
    recorder = Recorder(system.columns)
    with EcosSimulation(ssp_path=str(path), step_size=args.step) as sim:
        if not sim.init(parameter_set="run"):
            raise CosimError(f"ecos: init failed: {EcosLib.get_last_error()}")
        # One Python call per step, unlike run_libcosim: ecospy 0.7 can run many steps in one call
        # (step(n), step_until), but its only recorder that needs no Python per step, the CSV
        # writer, prints reals with std::to_string (six decimals: a car body displacement of
        # 5.7e-7 m is written 0.000001) and the time to six digits; its listeners call back into
        # Python at every step. So the loop stays, reading the values after each step.
        for _ in range(n):
            t = sim.step()  # the time after the step, as get_time() gives it
            recorder.add(t, [sim.get_real(f) for f in forces], [sim.get_real(c) for c in car_body])
        sim.terminate()
    return recorder


# --- command line ------------------------------------------------------------------------

HOSTS = {"monolithic": run_monolithic, "fmpy": run_fmpy, "libcosim": run_libcosim, "ecos": run_ecos}


def default_fmu_dir() -> Path:
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    if not target.is_absolute():
        target = REPO / target
    return target / "fmu"


def parse(argv) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--host", choices=list(HOSTS), required=True)
    parser.add_argument("--system", choices=list(SYSTEMS), default="halfcoach",
                        help="halfcoach (default): WheelRail4 + Vehicle, examples/cosim/; coach: WheelsetTrack + Coach, examples/cosim/coach/")
    parser.add_argument("--algorithm", choices=["fixed", "ecco"], default="fixed", help="libcosim's master algorithm (the other hosts: fixed only)")
    parser.add_argument("--step", type=float, default=1e-4, help="communication step H [s] (ECCO: the first one); default 1e-4")
    parser.add_argument("--stop-time", type=float, required=True, help="T [s]")
    parser.add_argument("--speed", type=float, default=18.0, help="train speed V [m/s]; default 18")
    parser.add_argument("--spectrum", choices=list(SPECTRA), default="none", help="track irregularity spectrum; default none")
    parser.add_argument("--seed", type=int, default=1, help="irregularity.seed; default 1")
    parser.add_argument("--flat-depth", type=float, default=0.0,
                        help="the flat depth D [m] of wheel 1 (coach: wheelset 1's left wheel; the others: 0); default 0, the paper's flat is 0.2e-3")
    parser.add_argument("--cross-level", choices=["on", "off"], default="on", help="coach: irregularity.crossLevel; default on")
    parser.add_argument("--moving", action="store_true", help="contact.moving = true on the track FMU (the wheels roll along the rails)")
    parser.add_argument("--coupling", choices=["plain", "jacobian"], default="jacobian",
                        help="Vehicle's interface Jacobian: jacobian (default; k_c, c_c read from WheelRail4's directional derivatives) or plain (0: held force)")
    parser.add_argument("--input-derivatives", action="store_true",
                        help="fmpy host: set WheelRail4's bogie input derivatives from Vehicle's output derivatives before every step")
    parser.add_argument("--master", choices=["jacobi", "gauss-seidel"], default="jacobi",
                        help="fmpy host's order: jacobi (default; every output read before any input is set) or gauss-seidel (Vehicle steps first, then WheelRail4 with its new bogie motion)")
    parser.add_argument("--input-extrapolation", action="store_true",
                        help="halfcoach: WheelRail4's coupling.extrapolateInputs = true (its bogie inputs extrapolated through each step by the bogie frames' accelerance; every host)")
    parser.add_argument("--solver-time-step", type=float, help="solver.timeStep of both FMUs [s] (default: the FMUs', 1e-4)")
    parser.add_argument("--output", type=Path, required=True, help="the CSV to write")
    parser.add_argument("--fmu-dir", type=Path, default=default_fmu_dir(), help="where the system's two FMUs are (default target/fmu)")
    parser.add_argument("--run-dir", type=Path, help="write the host's run files here and keep them (default: a temporary directory)")
    parser.add_argument("--ecco-min-step", type=float, help="ECCO's minimum step [s] (default: OspSystemStructure.xml's)")
    parser.add_argument("--ecco-max-step", type=float, help="ECCO's maximum step [s] (default: OspSystemStructure.xml's)")
    parser.add_argument("--ecco-rtol", type=float, help="ECCO's relative tolerance (default: OspSystemStructure.xml's)")
    parser.add_argument("--ecco-atol", type=float, help="ECCO's absolute tolerance on the energy residual [J] (default: OspSystemStructure.xml's)")
    args = parser.parse_args(argv)
    if args.host == "monolithic" and not SYSTEMS[args.system].monolithic:
        parser.error(f"--system {args.system} has no monolithic run ({SYSTEMS[args.system].track}.fmu carries no bodies)")
    if args.cross_level == "off" and not SYSTEMS[args.system].cross_level:
        parser.error(f"--cross-level needs --system coach ({SYSTEMS[args.system].track}.fmu has one rail)")
    if args.algorithm == "ecco" and args.host != "libcosim":
        parser.error("--algorithm ecco needs --host libcosim")
    if args.input_derivatives and args.host != "fmpy":
        parser.error("--input-derivatives needs --host fmpy (libcosim's and ecos's fixed-step masters set no input derivatives)")
    if args.master != "jacobi" and args.host != "fmpy":
        parser.error("--master gauss-seidel needs --host fmpy (libcosim's and ecos's fixed-step masters are Jacobi)")
    if args.master != "jacobi" and args.input_derivatives:
        parser.error("--master gauss-seidel takes no --input-derivatives (WheelRail4 gets Vehicle's motion at the step's end, held)")
    if args.input_extrapolation and not SYSTEMS[args.system].extrapolates:
        parser.error(f"--input-extrapolation needs --system halfcoach ({SYSTEMS[args.system].track}.fmu has no bogie frames of its own to extrapolate by)")
    if args.input_extrapolation and args.host == "monolithic":
        parser.error("--input-extrapolation needs a co-simulating host (the monolithic run carries the bodies inside)")
    if args.input_extrapolation and (args.master != "jacobi" or args.input_derivatives):
        parser.error("--input-extrapolation is for Jacobi order without input derivatives (it predicts the bogie motion a Jacobi master holds)")
    if args.solver_time_step is not None and not (args.solver_time_step > 0 and math.isfinite(args.solver_time_step)):
        parser.error("--solver-time-step must be positive")
    if not (args.step > 0 and math.isfinite(args.step)) or not (args.stop_time > 0 and math.isfinite(args.stop_time)):
        parser.error("--step and --stop-time must be positive")
    return args


def main(argv=None) -> int:
    args = parse(sys.argv[1:] if argv is None else argv)
    system = SYSTEMS[args.system]
    names = [system.track] if args.host == "monolithic" else [system.track, system.vehicle]
    fmus = {name: args.fmu_dir / f"{name}.fmu" for name in names}
    missing = [str(p) for p in fmus.values() if not p.is_file()]
    if missing:
        print(f"cosim.py: {', '.join(missing)} not found: build the FMUs with `cargo run --release -p fmu-build`", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="cosim-") as temporary:
        run_dir = args.run_dir if args.run_dir is not None else Path(temporary)
        run_dir.mkdir(parents=True, exist_ok=True)
        try:
            start = time.perf_counter()
            recorder = HOSTS[args.host](args, fmus, run_dir)
            wall = time.perf_counter() - start
        except CosimError as e:
            print(f"cosim.py: {e}", file=sys.stderr)
            return 1
    recorder.write(args.output)
    label = f"{system.name}, {args.host}" + (f" ({args.algorithm})" if args.host == "libcosim" else "")
    if args.host != "monolithic":
        label += f", {args.coupling} coupling" + (" + input derivatives" if args.input_derivatives else "")
        label += ", Gauss–Seidel" if args.master == "gauss-seidel" else ""
        label += ", track inputs extrapolated" if args.input_extrapolation else ""
    print(
        f"cosim.py: {label}: wall time {wall:.3f} s for {args.stop_time:g} s simulated, "
        f"{len(recorder.rows)} communication steps (H = {args.step:g} s)",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
