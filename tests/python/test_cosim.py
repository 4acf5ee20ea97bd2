"""The coach on the track coupled in co-simulation masters (examples/cosim.py, examples/cosim/).

WheelRail4.fmu (track and four wheels) coupled to Vehicle.fmu (the half coach of SPEC §7.3)
under the fmpy master of examples/cosim.py, libcosim (fixed step and ECCO) and ecos, against
the monolithic run (WheelRail4.fmu alone with `vehicle.model` = 2). Every run is
examples/cosim.py in its own Python process, so a crash inside a host or an FMU fails that test
only.

- The files: OspSystemStructure.xml against the schema libcosim validates it with (the one
  compiled into the pinned libcosimpy's libcosimc.so, read out of it here), the
  *_OspModelDescription.xml against libcosim's OspModelDescription.xsd (tests/python/schemas/,
  with fmpy's fmi2Unit.xsd), SystemStructure.ssd against the SSP 1.0 schemas that fmpy ships;
  the copies cosim.py writes for a run as well. The OSP file, the SSD and the power bonds
  declare the same couplings, and every name exists in the FMUs with the right causality.
- At rest (no flat, spectrum none, standing): every contact force stays the static wheel load
  Q = 61 128.6 N (to its rounding, 0.05 N, and without drifting) over 2 s and the car body does
  not move, in every host.
- At H = 0.1 ms every co-simulation equals the monolithic run within COSIM_TOLERANCE (see there
  for why); libcosim's and ecos's fixed-step masters equal the fmpy master (the same Jacobi
  scheme) to round-off; and the coupling error shrinks as H does (1 ms, 0.5 ms, 0.1 ms). These
  run the plain coupling (`--coupling plain`, Vehicle's couplingStiffness/Damping 0), which
  pins plain Jacobi's results as they were before the interface Jacobian.
- The interface Jacobian (`--coupling jacobian`, cosim.py's default; SPEC §10): the k_c, c_c that
  cosim.py reads from WheelRail4's directional derivatives are the track's k_r, c_r; they reach
  Vehicle in every host's run files; at rest nothing moves with either coupling (and with the
  input derivatives); at H = 10 ms, where plain Jacobi diverges, every host stays bounded and
  near the monolithic run, and libcosim and ecos give the fmpy master's forces.
- WheelRail4's own extrapolation of its bogie inputs (`--input-extrapolation`,
  `coupling.extrapolateInputs`; SPEC §10): at rest nothing moves with it in any host; with the
  Jacobian coupling in Jacobi order (fmpy, libcosim, ecos) the contact forces stay within 1 % of Q
  rms of the monolithic run at H = 2 ms and 3 % at 5 ms and bounded at 10 ms, where the
  Jacobian alone misses 1 %; the three hosts agree bit for bit.

The FMUs are built by `cargo run --release -p fmu-build` (scripts/test.sh and CI build them
before pytest); the tests that run them skip, saying so, only when they are not built.
"""

from __future__ import annotations

import csv
import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
COSIM = REPO / "examples" / "cosim.py"
COSIM_DIR = REPO / "examples" / "cosim"
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
if not TARGET.is_absolute():
    TARGET = REPO / TARGET
FMU_DIR = Path(os.environ.get("WHEELRAIL_FMU_DIR", TARGET / "fmu"))
TRACK_FMU = FMU_DIR / "WheelRail4.fmu"
VEHICLE_FMU = FMU_DIR / "Vehicle.fmu"

Q = 61128.6  # static wheel load [N], SPEC §7.3
WHEELS = 4
FORCES = [f"wheel[{i}].contactForce" for i in range(1, WHEELS + 1)]

OSP_NS = "{http://opensimulationplatform.com/MSMI/OSPSystemStructure}"
OMD_NS = "{http://opensimulationplatform.com/MSMI/OSPModelDescription}"
SSD_NS = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"

needs_fmus = pytest.mark.skipif(
    not (TRACK_FMU.is_file() and VEHICLE_FMU.is_file()),
    reason=f"{TRACK_FMU} and {VEHICLE_FMU} are not built (cargo run --release -p fmu-build; CI builds them first)",
)

# The measured case of issue 11, shortened: 30 m/s over a German high-interference track (seed 1)
# with the paper's flat on wheel 1 (0.2 mm). 0.3 s covers three impacts of the flat (the first
# at 3.3 ms, then every wheel revolution, ≈ 96 ms) and the rail waves they send to wheel 2.
CASE = dict(speed=30.0, spectrum="germanHigh", seed=1, flat_depth=0.2e-3, stop_time=0.3)

# Why co-simulation at H = 0.1 ms must equal the monolithic run to within 0.15 % of Q (rms of the
# contact-force difference, all four wheels) and 0.5 % of Q at the worst instant.
# The Jacobi coupling holds each input constant over a communication step: the wheel model sees
# the bogie point up to one step H late, the vehicle sees the suspension force up to H late. The
# primary suspension (k_r ≈ 2.2 MN/m, c_r ≈ 0.17 MN·s/m: the wheel hangs at 13.4 Hz, ζ ≈ 3.2)
# turns that lag into a suspension-force error δP ≈ H (k_r |ż_b| + c_r |z̈_b|), and the contact
# force follows the suspension force quasi-statically (the 311 kg wheel is light against the
# track's 47.6 MN/m). The bogie frames, 1.4 t on the 0.41 MN/m secondary suspension and the
# primary springs, move at the car's few Hz and their own ≈ 10–20 Hz, with |ż_b| ≲ 10 mm/s and
# |z̈_b| ≲ 2 m/s² over this track at 30 m/s, so δP ≲ 1e-4 × (2.2e6 × 0.01 + 0.17e6 × 2) ≈ 36 N
# ≈ 0.06 % of Q at H = 0.1 ms. Measured with Vehicle.fmu (every host alike): 60.5 N rms
# (0.099 % of Q), 274 N at the worst instant (the flat's impacts excite the bogie hardest). The
# bounds leave that measurement a factor 1.5 (rms) and ≈ 1.1 (peak) of room, and sit below what a
# wrong coupling gives (a sign or a missing static load: tens of % of Q; one step of extra delay:
# twice the error, 0.2 % of Q).
COSIM_RMS_TOLERANCE = 1.5e-3 * Q
COSIM_MAX_TOLERANCE = 5e-3 * Q
# Hosts running the same Jacobi scheme on the same FMUs make the same FMI calls with the same
# values (up to the few ulps by which their communication points differ): round-off.
SAME_SCHEME_TOLERANCE = 1e-6 * Q
# At rest every contact force is the static wheel load. The coach's statics give
# g (m_w + m_bogie/2 + m_car/4) = 9.81 × 6231.25 = 61 128.5625 N, the paper's Q = 61 128.6 N to its
# 0.1 N: |F - Q| ≤ 0.05 N; and the forces do not drift, to round-off.
REST_TOLERANCE = 0.05
REST_DRIFT = 1e-9 * Q


# --- running examples/cosim.py -----------------------------------------------------------


def read_csv(path: Path) -> np.ndarray:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    data = np.array([[float(x) for x in row] for row in body], dtype=np.float64)
    return np.rec.fromarrays([data[:, i] for i in range(len(header))], names=header)


def run_cosim(tmp_path: Path, host: str, *, step: float, stop_time: float, speed: float, spectrum: str, seed: int,
              flat_depth: float, algorithm: str = "fixed", run_dir: Path | None = None, timeout: float = 900.0,
              coupling: str = "plain", input_derivatives: bool = False, input_extrapolation: bool = False,
              expect_failure: bool = False):
    """examples/cosim.py in its own process; returns (result array, stderr); with `expect_failure`,
    asserts that the run fails and returns (None, stderr)."""
    label = f"{host}-{algorithm}-{coupling}-{int(input_derivatives)}{int(input_extrapolation)}-{step:g}-{spectrum}-{flat_depth:g}-{stop_time:g}"
    output = tmp_path / f"{label}.csv"
    args = [
        sys.executable, str(COSIM), "--host", host, "--algorithm", algorithm, "--step", repr(step),
        "--stop-time", repr(stop_time), "--speed", repr(speed), "--spectrum", spectrum, "--seed", str(seed),
        "--flat-depth", repr(flat_depth), "--output", str(output), "--fmu-dir", str(FMU_DIR), "--coupling", coupling,
    ]
    if input_derivatives:
        args.append("--input-derivatives")
    if input_extrapolation:
        args.append("--input-extrapolation")
    if run_dir is not None:
        args += ["--run-dir", str(run_dir)]
    done = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
    report = f"cosim.py {' '.join(args[2:])} exited with {done.returncode}\n--- stdout\n{done.stdout[-3000:]}\n--- stderr\n{done.stderr[-3000:]}"
    if expect_failure:
        assert done.returncode != 0, report
        return None, done.stderr
    assert done.returncode == 0, report
    assert "wall time" in done.stderr, report
    result = read_csv(output)
    assert list(result.dtype.names) == ["time", *FORCES, "carBody.displacement", "carBody.acceleration"]
    return result, done.stderr


def forces(result: np.ndarray) -> np.ndarray:
    return np.column_stack([result[name] for name in FORCES])


def on_reference_times(reference: np.ndarray, result: np.ndarray) -> np.ndarray:
    """The monolithic rows (every 0.1 ms) at `result`'s times: the rows themselves where the
    times are multiples of 0.1 ms (fixed steps), linear interpolation otherwise (ECCO)."""
    index = np.rint(result["time"] / 1e-4).astype(int) - 1
    exact = np.abs(result["time"] - (index + 1) * 1e-4) < 1e-9
    if np.all(exact) and index.max() < len(reference):
        return forces(reference)[index]
    return np.column_stack([np.interp(result["time"], reference["time"], reference[name]) for name in FORCES])


def coupling_error(reference: np.ndarray, result: np.ndarray) -> tuple[float, float]:
    """(rms, max) over all rows and wheels of the contact-force difference from the monolithic run [N]."""
    difference = forces(result) - on_reference_times(reference, result)
    return float(np.sqrt(np.mean(difference**2))), float(np.max(np.abs(difference)))


# --- the files -----------------------------------------------------------------------------


def osp_system_structure_schema():
    """The OspSystemStructure schema libcosim validates with: libcosim compiles it into the library,
    so it is read out of the pinned libcosimpy's libcosimc.so."""
    import libcosimpy
    import xmlschema

    library = next(Path(libcosimpy.__file__).parent.glob("libcosimc/libcosimc.so*"))
    text = library.read_bytes()
    found = re.search(rb"<xs:schema[^>]*OSPSystemStructure.*?</xs:schema>", text, re.S)
    assert found, f"no OspSystemStructure schema in {library}"
    return xmlschema.XMLSchema(found.group(0).decode("utf-8"))


def osp_model_description_schema():
    import fmpy
    import xmlschema

    fmi2 = Path(fmpy.__file__).parent / "schema" / "fmi2"  # its fmi2Unit.xsd is libcosim's
    return xmlschema.XMLSchema((HERE / "schemas" / "OspModelDescription.xsd").read_text(), base_url=str(fmi2))


def ssp_schema():
    import fmpy
    import xmlschema

    return xmlschema.XMLSchema(str(Path(fmpy.__file__).parent / "ssp" / "schema" / "SystemStructureDescription.xsd"))


def test_osp_files_are_valid():
    schema = osp_system_structure_schema()
    schema.validate(str(COSIM_DIR / "OspSystemStructure.xml"))
    # The schema is the real one: it refuses what libcosim refuses.
    assert not schema.is_valid((COSIM_DIR / "OspSystemStructure.xml").read_text().replace("<BaseStepSize>0.0001", "<BaseStepSize>fast"))
    descriptions = osp_model_description_schema()
    for name in ("WheelRail4", "Vehicle"):
        descriptions.validate(str(COSIM_DIR / f"{name}_OspModelDescription.xml"))
    bad = (COSIM_DIR / "Vehicle_OspModelDescription.xml").read_text().replace("</Force>", "</Force><Force name='x'><Variable ref='y'/></Force>", 1)
    assert not descriptions.is_valid(bad), "a LinearMechanicalPort holds one Force and one LinearVelocity"


def test_ssd_is_valid():
    ssp_schema().validate(str(COSIM_DIR / "SystemStructure.ssd"))


def osp_connections(path: Path) -> dict[tuple[str, str, str, str], str | None]:
    """{(output simulator, output, input simulator, input): power bond name or None}."""
    found = {}
    for connection in ET.parse(path).getroot().iter(f"{OSP_NS}VariableConnection"):
        ends = connection.findall(f"{OSP_NS}Variable")
        assert len(ends) == 2
        causality = {e.get("causality") for e in ends}
        assert causality == {"input", "output"}, "every end says its causality (ECCO's power bonds need it)"
        source = next(e for e in ends if e.get("causality") == "output")
        target = next(e for e in ends if e.get("causality") == "input")
        key = (source.get("simulator"), source.get("name"), target.get("simulator"), target.get("name"))
        assert key not in found
        found[key] = connection.get("powerBond")
    return found


def ssd_connections(path: Path) -> set[tuple[str, str, str, str]]:
    root = ET.parse(path).getroot()
    return {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector")) for c in root.iter(f"{SSD_NS}Connection")}


def expected_connections() -> set[tuple[str, str, str, str]]:
    """SPEC §7.3's couplings, name to name."""
    found = set()
    for i in range(1, WHEELS + 1):
        w = f"wheel[{i}]"
        found.add(("WheelRail4", f"{w}.suspensionForce", "Vehicle", f"{w}.suspensionForce"))
        for name in ("bogieDisplacement", "bogieVelocity", "staticLoad"):
            found.add(("Vehicle", f"{w}.{name}", "WheelRail4", f"{w}.{name}"))
    return found


def test_osp_ssd_and_power_bonds_declare_the_same_couplings():
    osp = osp_connections(COSIM_DIR / "OspSystemStructure.xml")
    assert set(osp) == expected_connections()
    assert ssd_connections(COSIM_DIR / "SystemStructure.ssd") == expected_connections()
    # One power bond per wheel: the velocity connection first, then the force connection (libcosim
    # then compares WheelRail4's bogieVelocity × suspensionForce with Vehicle's).
    root = ET.parse(COSIM_DIR / "OspSystemStructure.xml").getroot()
    bonds: dict[str, list[str]] = {}
    for connection in root.iter(f"{OSP_NS}VariableConnection"):
        if connection.get("powerBond"):
            bonds.setdefault(connection.get("powerBond"), []).append(connection.find(f"{OSP_NS}Variable").get("name"))
    assert bonds == {f"wheel[{i}].primarySuspension": [f"wheel[{i}].bogieVelocity", f"wheel[{i}].suspensionForce"] for i in range(1, WHEELS + 1)}
    # The OSP model descriptions declare the same ports as LinearMechanicalPort (Force + LinearVelocity).
    for model in ("WheelRail4", "Vehicle"):
        ports = {}
        for port in ET.parse(COSIM_DIR / f"{model}_OspModelDescription.xml").getroot().iter(f"{OMD_NS}LinearMechanicalPort"):
            force = [v.get("ref") for v in port.find(f"{OMD_NS}Force").iter(f"{OMD_NS}Variable")]
            velocity = [v.get("ref") for v in port.find(f"{OMD_NS}LinearVelocity").iter(f"{OMD_NS}Variable")]
            ports[port.get("name")] = (force, velocity)
        assert ports == {f"wheel[{i}].primarySuspension": ([f"wheel[{i}].suspensionForce"], [f"wheel[{i}].bogieVelocity"]) for i in range(1, WHEELS + 1)}, model


def fmu_variables(fmu: Path) -> tuple[ET.Element, dict[str, ET.Element]]:
    with zipfile.ZipFile(fmu) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    return root, {sv.get("name"): sv for sv in root.iter("ScalarVariable")}


def track_primary_suspension() -> tuple[float, float]:
    """WheelRail4.fmu's primary suspension (k_r [N/m], c_r [N·s/m]): its parameters' defaults."""
    variables = fmu_variables(TRACK_FMU)[1]
    return tuple(float(variables[name].find("Real").get("start")) for name in ("suspension.stiffness", "suspension.damping"))


def ssd_parameters(path: Path, component: str) -> dict[str, float | int | bool]:
    """The parameters bound inline on `component` in an SSD, by name (Real as float, Integer as
    int, Boolean as bool)."""
    ssv = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
    read = {f"{ssv}Real": float, f"{ssv}Integer": int, f"{ssv}Boolean": lambda text: text == "true"}
    found = {}
    for element in ET.parse(path).getroot().iter(f"{SSD_NS}Component"):
        if element.get("name") == component:
            for parameter in element.iter(f"{ssv}Parameter"):
                value = parameter[0]
                found[parameter.get("name")] = read[value.tag](value.get("value"))
    return found


@needs_fmus
def test_the_files_name_what_the_fmus_have():
    models = {"WheelRail4": fmu_variables(TRACK_FMU), "Vehicle": fmu_variables(VEHICLE_FMU)}
    for source, output, target, input_ in expected_connections():
        assert models[source][1][output].get("causality") == "output", f"{source}.{output}"
        assert models[target][1][input_].get("causality") == "input", f"{target}.{input_}"
        assert models[source][1][output].find("Real") is not None and models[target][1][input_].find("Real") is not None
    for model, (root, _) in models.items():
        # libcosim looks for <modelName>_OspModelDescription.xml; cosim.py copies ours to that name.
        assert root.get("modelName"), model
    track = models["WheelRail4"][1]
    for name in ("speed", "irregularity.spectrum", "irregularity.seed", "vehicle.model", *[f"wheel[{i}].flat.depth" for i in range(1, 5)],
                 *FORCES, "carBody.displacement", "carBody.acceleration"):
        assert name in track, f"WheelRail4.fmu has no {name}"


@needs_fmus
def test_the_run_copies_are_valid(tmp_path):
    """The OSP file and the SSD that cosim.py writes for a run (parameters, step, algorithm, the
    host's copy of WheelRail4.fmu) are valid too."""
    args = dict(step=1e-3, stop_time=2e-3, speed=30.0, spectrum="germanHigh", seed=7, flat_depth=0.2e-3)
    osp_dir, ssp_dir = tmp_path / "osp", tmp_path / "ssp"
    run_cosim(tmp_path, "libcosim", algorithm="ecco", run_dir=osp_dir, coupling="jacobian", **args)
    run_cosim(tmp_path, "ecos", run_dir=ssp_dir, coupling="jacobian", **args)
    osp_system_structure_schema().validate(str(osp_dir / "OspSystemStructure.xml"))
    assert set(osp_connections(osp_dir / "OspSystemStructure.xml")) == expected_connections()
    root = ET.parse(osp_dir / "OspSystemStructure.xml").getroot()
    assert root.find(f"{OSP_NS}Algorithm").text == "ecco"
    initial = {v.get("variable"): v[0] for v in root.iter(f"{OSP_NS}InitialValue")}
    assert initial["irregularity.spectrum"].tag == f"{OSP_NS}Integer" and initial["irregularity.spectrum"].get("value") == "3"
    assert float(initial["wheel[1].flat.depth"].get("value")) == 0.2e-3 and float(initial["wheel[2].flat.depth"].get("value")) == 0.0
    ssp_schema().validate(str(ssp_dir / "SystemStructure.ssd"))
    with zipfile.ZipFile(ssp_dir / "coach.ssp") as archive:
        assert sorted(archive.namelist()) == ["SystemStructure.ssd", "resources/Vehicle.fmu", "resources/WheelRail4.fmu"]
        # Stored, not recompressed (start-up time): the FMUs are zip archives already.
        assert all(info.compress_type == zipfile.ZIP_STORED for info in archive.infolist())
    with zipfile.ZipFile(osp_dir / "WheelRail4.fmu") as archive:
        assert all(info.compress_type == zipfile.ZIP_STORED for info in archive.infolist())
    # The run's coupling (the default, jacobian: read from the track FMU) on Vehicle, in both files.
    k_r, c_r = track_primary_suspension()
    vehicle = next(s for s in root.iter(f"{OSP_NS}Simulator") if s.get("name") == "Vehicle")
    osp_vehicle = {v.get("variable"): float(v[0].get("value")) for v in vehicle.iter(f"{OSP_NS}InitialValue")}
    ssd_vehicle = ssd_parameters(ssp_dir / "SystemStructure.ssd", "Vehicle")
    for values in (osp_vehicle, ssd_vehicle):
        assert values == {**{f"wheel[{i}].couplingStiffness": k_r for i in range(1, WHEELS + 1)},
                          **{f"wheel[{i}].couplingDamping": c_r for i in range(1, WHEELS + 1)}}
    # WheelRail4's extrapolation: the run's value (off) replaces the system files' (on).
    assert initial["coupling.extrapolateInputs"].tag == f"{OSP_NS}Boolean" and initial["coupling.extrapolateInputs"].get("value") == "false"
    ssv = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
    track = next(c for c in ET.parse(ssp_dir / "SystemStructure.ssd").getroot().iter(f"{SSD_NS}Component") if c.get("name") == "WheelRail4")
    assert [s.get("name") for s in track.iter(f"{ssv}ParameterSet")] == ["run"]
    assert ssd_parameters(ssp_dir / "SystemStructure.ssd", "WheelRail4")["coupling.extrapolateInputs"] is False
    # The host's copy differs from the FMU only in the spectrum's declared type.
    original, copy = fmu_variables(TRACK_FMU)[1], fmu_variables(osp_dir / "WheelRail4.fmu")[1]
    assert original.keys() == copy.keys()
    assert original["irregularity.spectrum"].find("Enumeration") is not None
    assert copy["irregularity.spectrum"].find("Integer") is not None
    assert copy["irregularity.spectrum"].get("valueReference") == original["irregularity.spectrum"].get("valueReference")
    with zipfile.ZipFile(TRACK_FMU) as a, zipfile.ZipFile(osp_dir / "WheelRail4.fmu") as b:
        assert a.namelist() == b.namelist()
        assert all(a.read(n) == b.read(n) for n in a.namelist() if n != "modelDescription.xml")


# --- at rest -------------------------------------------------------------------------------

# (host, algorithm, coupling, input derivatives, the track's input extrapolation)
REST_HOSTS = [("monolithic", "fixed", "plain", False, False)] + [
    (host, algorithm, coupling, False, extrapolation)
    for host, algorithm in (("fmpy", "fixed"), ("libcosim", "fixed"), ("libcosim", "ecco"), ("ecos", "fixed"))
    for coupling, extrapolation in (("plain", False), ("jacobian", False), ("jacobian", True))
] + [("fmpy", "fixed", "jacobian", True, False)]


@needs_fmus
@pytest.mark.parametrize("host,algorithm,coupling,derivatives,extrapolation", REST_HOSTS,
                         ids=[f"{h}-{a}" + ("" if h == "monolithic" else f"-{c}") + ("-input-derivatives" if d else "")
                              + ("-input-extrapolation" if x else "") for h, a, c, d, x in REST_HOSTS])
def test_the_coach_at_rest_stays_at_rest(tmp_path, host, algorithm, coupling, derivatives, extrapolation):
    """Standing on a perfect track with round wheels, 2 s at H = 0.1 ms, with either coupling (and
    the fmpy master with the input derivatives, and every host with the track's input
    extrapolation): every contact force is Q (|F - Q| ≤ 0.05 N < 1e-6 Q) and the car body does
    not move."""
    result, stderr = run_cosim(tmp_path, host, algorithm=algorithm, step=1e-4, stop_time=2.0, speed=0.0, spectrum="none", seed=1,
                               flat_depth=0.0, coupling=coupling, input_derivatives=derivatives, input_extrapolation=extrapolation)
    if algorithm == "ecco":
        # ECCO's adaptive steps stop at the first communication point at or past the stop time.
        assert 2.0 - 1e-9 <= result["time"][-1] <= 2.0 + 2e-3
    else:
        assert result["time"][-1] == pytest.approx(2.0, abs=1e-9)
    worst = float(np.max(np.abs(forces(result) - Q)))
    drift = float(np.max(np.abs(forces(result) - forces(result)[0])))
    print(f"{host} ({algorithm}, {coupling}{' + input derivatives' if derivatives else ''}{' + input extrapolation' if extrapolation else ''}) at rest: {len(result)} steps, max |F - Q| = {worst:.3e} N, drift {drift:.3e} N, "
          f"max |z_car| = {np.max(np.abs(result['carBody.displacement'])):.3e} m, "
          f"max |a_car| = {np.max(np.abs(result['carBody.acceleration'])):.3e} m/s2; {stderr.strip().splitlines()[-1]}")
    assert worst <= REST_TOLERANCE < 1e-6 * Q, f"max |F - Q| = {worst} N"
    assert drift <= REST_DRIFT, f"the contact forces drift by {drift} N"
    assert np.max(np.abs(result["carBody.displacement"])) <= 1e-9
    assert np.max(np.abs(result["carBody.acceleration"])) <= 1e-6


# --- against the monolithic run ------------------------------------------------------------


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """Runs of CASE, once each: results[(host, algorithm, H)] = array."""
    directory = tmp_path_factory.mktemp("cosim")
    cache = {}

    def get(host: str, step: float, algorithm: str = "fixed") -> np.ndarray:
        key = (host, algorithm, step)
        if key not in cache:
            cache[key], stderr = run_cosim(directory, host, algorithm=algorithm, step=step, **CASE)
            print(stderr.strip().splitlines()[-1])
        return cache[key]

    return get


@needs_fmus
@pytest.mark.parametrize("host", ["fmpy", "libcosim", "ecos"])
def test_cosimulation_at_a_tenth_of_a_millisecond_equals_the_monolithic_run(results, host):
    reference = results("monolithic", 1e-4)
    assert len(reference) == round(CASE["stop_time"] / 1e-4)
    assert np.max(forces(reference)) > 1.5 * Q, "the flat's impact is in the run"
    result = results(host, 1e-4)
    np.testing.assert_allclose(result["time"], reference["time"], rtol=0, atol=1e-9)
    rms, worst = coupling_error(reference, result)
    car = float(np.max(np.abs(result["carBody.displacement"] - reference["carBody.displacement"])))
    print(f"{host} at H = 0.1 ms: contact force rms {rms:.2f} N ({100 * rms / Q:.4f} % of Q), max {worst:.2f} N; "
          f"car body displacement max diff {car:.3e} m")
    assert rms <= COSIM_RMS_TOLERANCE, f"rms {rms} N"
    assert worst <= COSIM_MAX_TOLERANCE, f"max {worst} N"
    assert car <= 1e-3 * max(float(np.max(np.abs(reference["carBody.displacement"]))), 1e-6)


@needs_fmus
@pytest.mark.parametrize("host", ["libcosim", "ecos"])
def test_fixed_step_masters_equal_the_fmpy_master(results, host):
    """libcosim's and ecos's fixed-step algorithms are Jacobi, like cosim.py's fmpy master: the
    same calls with the same values, so the same results up to round-off."""
    mine, theirs = results("fmpy", 1e-4), results(host, 1e-4)
    difference = float(np.max(np.abs(forces(mine) - forces(theirs))))
    print(f"{host} against the fmpy master: max contact force difference {difference:.3e} N")
    assert difference <= SAME_SCHEME_TOLERANCE


@needs_fmus
def test_the_coupling_error_shrinks_with_the_step(results):
    """Jacobi coupling with inputs held constant is first order: the error falls with H, about
    in proportion (1 ms → 0.5 ms → 0.1 ms: ≈ 2× and ≈ 5×; asked here: at least 1.5× and 3×)."""
    reference = results("monolithic", 1e-4)
    errors = {step: coupling_error(reference, results("fmpy", step))[0] for step in (1e-3, 5e-4, 1e-4)}
    print("fmpy master, contact force rms error: " + ", ".join(f"H = {h * 1e3:g} ms: {e:.2f} N ({100 * e / Q:.4f} % Q)" for h, e in errors.items()))
    assert errors[5e-4] * 1.5 <= errors[1e-3]
    assert errors[1e-4] * 3.0 <= errors[5e-4]


# ECCO's steps are whole nanoseconds, not multiples of the FMUs' 0.1 ms solver step: the FMUs then
# take internal steps of interval / ceil(interval / 0.1 ms), shorter than the monolithic run's,
# and the result carries the track model's own time-step error at the flat's impacts (SPEC §4:
# 147.4 kN at 0.1 ms against the converged 145.6 kN) on top of the coupling error. Measured with
# WheelRail4.fmu and a stand-in vehicle at a fixed 0.15 ms (internal steps of 75 µs): 3.4 % of Q
# rms from the 0.1 ms run, against 0.06 % at a fixed 0.5 ms. Hence the looser bound here.
ECCO_RMS_TOLERANCE = 5e-2 * Q


@needs_fmus
def test_ecco_runs_the_case_near_the_monolithic_run(results):
    """libcosim's ECCO on the same case, from H = 0.1 ms: it completes, keeps its step within
    the configured bounds, and stays within ECCO_RMS_TOLERANCE of the monolithic run."""
    reference = results("monolithic", 1e-4)
    result = results("libcosim", 1e-4, "ecco")
    steps = np.diff(np.concatenate([[0.0], result["time"]]))
    assert result["time"][-1] >= CASE["stop_time"] - 1e-9
    assert steps.min() >= 1e-4 - 1e-9 and steps.max() <= 2e-3 + 1e-9
    rms, worst = coupling_error(reference, result)
    print(f"libcosim ECCO: {len(result)} steps of {steps.min() * 1e3:.3f}…{steps.max() * 1e3:.3f} ms; "
          f"contact force rms error {rms:.2f} N ({100 * rms / Q:.4f} % of Q), max {worst:.2f} N")
    assert rms <= ECCO_RMS_TOLERANCE


# --- the interface Jacobian (SPEC §10) -------------------------------------------------------


@needs_fmus
def test_the_coupling_read_from_the_track_fmu_is_its_primary_suspension(tmp_path):
    """cosim.py's k_c, c_c (fmi2GetDirectionalDerivative of WheelRail4 with the run's settings)
    are the track's k_r, c_r, exactly, for every wheel; plain gives 0."""
    import argparse

    sys.path.insert(0, str(COSIM.parent))
    try:
        import cosim
    finally:
        sys.path.remove(str(COSIM.parent))
    args = argparse.Namespace(speed=30.0, spectrum="germanHigh", seed=1, flat_depth=0.2e-3, stop_time=1.0, solver_time_step=5e-5,
                              coupling="jacobian")
    fmus = {"WheelRail4": TRACK_FMU, "Vehicle": VEHICLE_FMU}
    k_r, c_r = track_primary_suspension()
    assert (k_r, c_r) == (2.21e6, 165.96e3)
    stiffness, damping = cosim.track_coupling(args, fmus, tmp_path)
    assert stiffness == [k_r] * WHEELS and damping == [c_r] * WHEELS
    values = cosim.vehicle_settings(args, fmus, tmp_path)
    assert values["wheel[3].couplingStiffness"] == k_r and values["wheel[3].couplingDamping"] == c_r
    assert values["solver.timeStep"] == 5e-5
    args.coupling, args.solver_time_step = "plain", None
    assert set(cosim.vehicle_settings(args, fmus, tmp_path).values()) == {0.0}


def test_the_system_files_set_the_track_coupling_on_vehicle():
    """OspSystemStructure.xml and SystemStructure.ssd give Vehicle the track's primary suspension
    as its coupling (WheelRail4's directional derivatives, 2.21e6 N/m and 165.96e3 N·s/m)."""
    expected = {**{f"wheel[{i}].couplingStiffness": 2.21e6 for i in range(1, WHEELS + 1)},
                **{f"wheel[{i}].couplingDamping": 165.96e3 for i in range(1, WHEELS + 1)}}
    root = ET.parse(COSIM_DIR / "OspSystemStructure.xml").getroot()
    vehicle = next(s for s in root.iter(f"{OSP_NS}Simulator") if s.get("name") == "Vehicle")
    assert {v.get("variable"): float(v[0].get("value")) for v in vehicle.iter(f"{OSP_NS}InitialValue")} == expected
    assert ssd_parameters(COSIM_DIR / "SystemStructure.ssd", "Vehicle") == expected
    # And WheelRail4 its own extrapolation of the bogie inputs (a Boolean).
    assert ssd_parameters(COSIM_DIR / "SystemStructure.ssd", "WheelRail4") == {"coupling.extrapolateInputs": True}
    track = next(s for s in root.iter(f"{OSP_NS}Simulator") if s.get("name") == "WheelRail4")
    assert [(v.get("variable"), v[0].tag, v[0].get("value")) for v in track.iter(f"{OSP_NS}InitialValue")] == [
        ("coupling.extrapolateInputs", f"{OSP_NS}Boolean", "true")]


def test_input_extrapolation_needs_the_half_coach_in_jacobi_order(tmp_path):
    for options, message in ((["--host", "fmpy", "--system", "coach"], "needs --system halfcoach"),
                             (["--host", "monolithic"], "needs a co-simulating host"),
                             (["--host", "fmpy", "--master", "gauss-seidel"], "is for Jacobi order"),
                             (["--host", "fmpy", "--input-derivatives"], "is for Jacobi order")):
        done = subprocess.run([sys.executable, str(COSIM), *options, "--input-extrapolation", "--stop-time", "1e-3",
                               "--output", str(tmp_path / "x.csv")], capture_output=True, text=True, timeout=60)
        assert done.returncode == 2 and message in done.stderr, done.stderr


def test_input_derivatives_need_the_fmpy_host(tmp_path):
    for host in ("libcosim", "ecos", "monolithic"):
        done = subprocess.run([sys.executable, str(COSIM), "--host", host, "--input-derivatives", "--stop-time", "1e-3",
                               "--output", str(tmp_path / "x.csv")], capture_output=True, text=True, timeout=60)
        assert done.returncode == 2 and "--input-derivatives needs --host fmpy" in done.stderr, done.stderr


# German high interference at 30 m/s without a flat, 1 s at H = 10 ms: plain Jacobi diverges there
# (the bogies leave the inputs' ±1 m range within the run); with the interface Jacobian the
# scheme is stable. Measured (fmpy, libcosim and ecos alike): 7.95 % of Q rms off the monolithic
# run at the communication points (cosim_study.py --stop-time 1, case A), largest 14.5 kN; the
# bounds (12 % and 0.4 Q) leave room and sit far below a divergent run (forces of tens of Q).
COARSE = dict(speed=30.0, spectrum="germanHigh", seed=1, flat_depth=0.0, stop_time=1.0)
COARSE_STEP = 1e-2
COARSE_RMS_TOLERANCE = 0.12 * Q
COARSE_MAX_TOLERANCE = 0.4 * Q


@pytest.fixture(scope="module")
def coarse(tmp_path_factory):
    """Runs of COARSE, once each: coarse(host, coupling, input derivatives, H) = array."""
    directory = tmp_path_factory.mktemp("coarse")
    cache = {}

    def get(host: str, coupling: str = "jacobian", derivatives: bool = False, step: float = COARSE_STEP) -> np.ndarray:
        key = (host, coupling, derivatives, step)
        if key not in cache:
            cache[key], stderr = run_cosim(directory, host, step=step, coupling=coupling, input_derivatives=derivatives, **COARSE)
            print(stderr.strip().splitlines()[-1])
        return cache[key]

    return get


@needs_fmus
@pytest.mark.parametrize("host,derivatives", [("fmpy", False), ("fmpy", True), ("libcosim", False), ("ecos", False)],
                         ids=["fmpy", "fmpy-input-derivatives", "libcosim", "ecos"])
def test_the_jacobian_coupling_holds_at_ten_milliseconds(coarse, host, derivatives):
    reference = coarse("monolithic", "plain", False, 1e-4)
    result = coarse(host, "jacobian", derivatives)
    assert len(result) == 100
    rms, worst = coupling_error(reference, result)
    print(f"{host}{' + input derivatives' if derivatives else ''}, jacobian, H = 10 ms: contact force rms {rms:.1f} N "
          f"({100 * rms / Q:.2f} % of Q), max {worst:.0f} N")
    assert rms <= COARSE_RMS_TOLERANCE and worst <= COARSE_MAX_TOLERANCE


@needs_fmus
def test_plain_jacobi_diverges_at_ten_milliseconds(tmp_path):
    """The case of the test above is one where the coupling matters: plain Jacobi fails (the
    bogie displacement leaves its ±1 m range)."""
    _, stderr = run_cosim(tmp_path, "fmpy", step=COARSE_STEP, coupling="plain", expect_failure=True, **COARSE)
    assert "cosim.py: fmpy master: fmi2SetReal failed" in stderr or "non-finite" in stderr, stderr[-2000:]


@needs_fmus
@pytest.mark.parametrize("host", ["libcosim", "ecos"])
def test_the_jacobian_coupling_gives_the_same_forces_in_every_host(coarse, host):
    """libcosim's and ecos's fixed steps are Jacobi with Vehicle's coupling from their run files:
    the fmpy master's forces. Measured: identical, bit for bit; asked: 1e-9 relative."""
    mine, theirs = coarse("fmpy"), coarse(host)
    np.testing.assert_allclose(theirs["time"], mine["time"], rtol=0, atol=1e-9)
    difference = float(np.max(np.abs(forces(mine) - forces(theirs))))
    print(f"{host} against the fmpy master, jacobian at H = 10 ms: max contact force difference {difference:.3e} N")
    assert difference <= 1e-9 * Q


# --- the host's copy of an FMU, on WheelRail.fmu ---------------------------------------------

HOST_COPY_SCENARIO = r'''
import json, sys
from pathlib import Path
sys.path.insert(0, sys.argv[1])
import cosim
fmu, work, host = Path(sys.argv[2]), Path(sys.argv[3]), sys.argv[4]
copy = cosim.host_copy(fmu, {"flat.shape"}, work / "WheelRail.fmu")
forces = []
if host == "libcosim":
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.WARNING)
    (work / "OspSystemStructure.xml").write_text(
        '<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">'
        '<BaseStepSize>0.0001</BaseStepSize><Algorithm>fixedStep</Algorithm><Simulators>'
        '<Simulator name="wheelrail" source="WheelRail.fmu"><InitialValues><InitialValue variable="flat.shape">'
        '<Integer value="2"/></InitialValue></InitialValues></Simulator></Simulators></OspSystemStructure>')
    execution = CosimExecution.from_osp_config_file(str(work / "OspSystemStructure.xml"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    reference = {v.name.decode(): v.reference for v in execution.slave_variables(0)}["contactForce"]
    for _ in range(300):
        assert execution.step()
        forces.append(observer.last_real_values(0, [reference])[0])
else:
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure
    EcosLib.set_log_level("warn")
    with EcosSimulationStructure() as structure:
        structure.add_model("wheelrail", str(copy))
        structure.add_parameter_set("run", {"wheelrail::flat.shape": 2})
        with EcosSimulation(structure=structure, step_size=1e-4) as sim:
            sim.init(parameter_set="run")
            for _ in range(300):
                sim.step()
                forces.append(sim.get_real("wheelrail::contactForce"))
            sim.terminate()
print(json.dumps(forces))
'''


@pytest.mark.parametrize("host", ["libcosim", "ecos"])
def test_the_hosts_copy_sets_an_enumeration_as_fmpy_does(fmu_path, tmp_path, host):
    """libcosim and ecos drop Enumeration variables; the copy of the FMU that cosim.py hands them
    declares them Integer, and the host's fmi2SetInteger then gives exactly fmpy's run. Shown on
    WheelRail.fmu's `flat.shape` = 2 (new flat: a different peak from the default rounded one)."""
    from fmpy import simulate_fmu

    done = subprocess.run([sys.executable, "-c", HOST_COPY_SCENARIO, str(COSIM.parent), fmu_path, str(tmp_path), host],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    theirs = np.array(json.loads(done.stdout.strip().splitlines()[-1]))
    runs = {shape: simulate_fmu(fmu_path, stop_time=0.03, step_size=1e-4, output_interval=1e-4,
                                start_values={"flat.shape": shape}, output=["contactForce"])["contactForce"][1:301]
            for shape in (1, 2)}
    assert np.max(np.abs(runs[1] - runs[2])) > 1e3, "the two flat shapes differ"
    np.testing.assert_allclose(theirs, runs[2], rtol=1e-9, atol=0)


# --- the track's own input extrapolation (coupling.extrapolateInputs) -----------------------

# SPEC §10's targets, in Jacobi order with the interface Jacobian: the contact forces within 1 %
# of Q rms of the monolithic run at H = 2 ms, within 3 % at 5 ms, stable up to 10 ms. Case COARSE
# (German high, 30 m/s, no flat, 1 s). Measured, fmpy (libcosim and ecos bit for bit the same):
# with WheelRail4's input extrapolation 0.77 % at 2 ms, 1.14 % at 5 ms, 1.46 % at 10 ms (largest
# 1.5, 2.4, 3.1 kN); the Jacobian alone 2.25 %, 5.36 %, 7.95 %. The 10 ms bound is the 5 ms target:
# a run that merely stays bounded would be tens of % off.
EXTRAPOLATION_TARGETS = {2e-3: 0.01 * Q, 5e-3: 0.03 * Q, 1e-2: 0.03 * Q}


@needs_fmus
@pytest.mark.parametrize("host", ["fmpy", "libcosim", "ecos"])
@pytest.mark.parametrize("step", sorted(EXTRAPOLATION_TARGETS), ids=lambda h: f"{h * 1e3:g}ms")
def test_the_track_input_extrapolation_meets_the_targets_in_jacobi_order(coarse_extrapolated, host, step):
    reference = coarse_extrapolated("monolithic", False, 1e-4)
    result = coarse_extrapolated(host, True, step)
    assert len(result) == round(COARSE["stop_time"] / step)
    rms, worst = coupling_error(reference, result)
    print(f"{host}, jacobian + the track's input extrapolation, H = {step * 1e3:g} ms: contact force rms {rms:.1f} N "
          f"({100 * rms / Q:.2f} % of Q), max {worst:.0f} N")
    assert rms <= EXTRAPOLATION_TARGETS[step], f"{100 * rms / Q:.2f} % of Q rms"
    if host != "fmpy":
        mine = coarse_extrapolated("fmpy", True, step)
        assert float(np.max(np.abs(forces(mine) - forces(result)))) <= 1e-9 * Q, "the fmpy master's forces"


@needs_fmus
def test_without_the_input_extrapolation_jacobi_misses_the_two_millisecond_target(coarse_extrapolated):
    """The case above is one where the extrapolation matters: the Jacobian alone is over 1 %."""
    reference = coarse_extrapolated("monolithic", False, 1e-4)
    rms, _ = coupling_error(reference, coarse_extrapolated("fmpy", False, 2e-3))
    print(f"fmpy, jacobian alone, H = 2 ms: {100 * rms / Q:.2f} % of Q rms")
    assert rms > 0.015 * Q


@pytest.fixture(scope="module")
def coarse_extrapolated(tmp_path_factory):
    """Runs of COARSE with the Jacobian, once each: get(host, input extrapolation, H) = array."""
    directory = tmp_path_factory.mktemp("extrapolated")
    cache = {}

    def get(host: str, extrapolation: bool, step: float) -> np.ndarray:
        key = (host, extrapolation, step)
        if key not in cache:
            coupling = "plain" if host == "monolithic" else "jacobian"
            cache[key], stderr = run_cosim(directory, host, step=step, coupling=coupling, input_extrapolation=extrapolation, **COARSE)
            print(stderr.strip().splitlines()[-1])
        return cache[key]

    return get
