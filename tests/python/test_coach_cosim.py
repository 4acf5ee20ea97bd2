"""The whole coach on the complete track coupled in co-simulation masters (SPEC §9, §10):
WheelsetTrack.fmu (two rails, four wheelsets) under Coach.fmu (car body and bogie frames with
bounce, pitch and roll), examples/cosim/coach/ and `examples/cosim.py --system coach`, in the fmpy
master, libcosim (fixed step and ECCO) and ecos. Every run is examples/cosim.py in its own
process, as in test_cosim.py (whose file checks and CSV reader this module reuses).

- The files: coach/OspSystemStructure.xml against libcosim's own schema, the two
  *_OspModelDescription.xml against OspModelDescription.xsd, coach/SystemStructure.ssd against
  SSP 1.0; the OSP file, the SSD and the eight power bonds declare the same 32 couplings, name to
  name at the eight primary suspensions; every name exists in the FMUs with the right causality;
  both files give Coach the primary suspension as its coupling; the run copies are valid and
  carry the run's Boolean parameters (cross-level, moving contact) in every host's form.
- The coupling cosim.py reads from WheelsetTrack's directional derivatives is k_r, c_r on each
  of the eight sides.
- At rest on a perfect track (round wheels, spectrum none, standing), 0.5 s at H = 0.1 ms, in
  every host and with either coupling (and the fmpy master's input derivatives and Gauss–Seidel
  order): every one of the eight contact forces stays Q to 1e-6 Q, the car body does not move.
- At 30 m/s over German high track with cross-level (seed 1), moving contacts, H = 0.1 ms:
  libcosim's and ecos's fixed steps give the fmpy master's results bit for bit, with either
  coupling (the same Jacobi calls with the same values), and the run is one where the sides
  differ (left ≠ right by kN, the car body rolls).
- Without cross-level the pair is the half coach twice: each side's contact forces are
  WheelRail4 + Vehicle's (`--system halfcoach`) to round-off, and the car body does not roll.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

from test_cosim import (
    COSIM,
    FMU_DIR,
    OMD_NS,
    OSP_NS,
    fmu_variables,
    osp_connections,
    osp_model_description_schema,
    osp_system_structure_schema,
    read_csv,
    ssd_connections,
    ssd_parameters,
    ssp_schema,
)

COACH_DIR = COSIM.parent / "cosim" / "coach"
TRACK_FMU = FMU_DIR / "WheelsetTrack.fmu"
COACH_FMU = FMU_DIR / "Coach.fmu"
HALF_TRACK_FMU, VEHICLE_FMU = FMU_DIR / "WheelRail4.fmu", FMU_DIR / "Vehicle.fmu"
SSV_NS = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"

Q = 9.81 * (622 / 2 + 2800 / 4 + 41762 / 8)  # Coach.fmu's static wheel load, 61 128.5625 N
K_R, C_R = 2.21e6, 165.96e3  # the primary suspension per side [N/m, N·s/m]
PORTS = [f"wheelset[{i}].{side}" for i in range(1, 5) for side in ("left", "right")]
FORCES = [f"{port}.contactForce" for port in PORTS]
CAR_BODY = ["carBody.displacement", "carBody.acceleration", "carBody.pitch", "carBody.roll"]

needs_fmus = pytest.mark.skipif(
    not (TRACK_FMU.is_file() and COACH_FMU.is_file()),
    reason=f"{TRACK_FMU} and {COACH_FMU} are not built (cargo run --release -p fmu-build; CI builds them first)",
)

# At rest the coupled pair is at its static equilibrium: every contact force Q, to 1e-6 Q (measured:
# 1.8e-9 N in every host), and the car body still.
REST_TOLERANCE = 1e-6 * Q
# 30 m/s over German high track with cross-level (seed 1), moving contacts: 0.3 s covers the
# start on the profile and a few periods of the bogies' bounce and roll.
CASE = ["--speed", "30", "--spectrum", "germanHigh", "--seed", "1", "--cross-level", "on", "--moving", "--stop-time", "0.3"]


def run_cosim(tmp_path: Path, host: str, *options: str, system: str = "coach", step: float = 1e-4, label: str = "",
              expect_failure: bool = False, timeout: float = 900.0):
    """examples/cosim.py --system SYSTEM --host HOST OPTIONS in its own process: (result, stderr)."""
    output = tmp_path / f"{system}-{host}-{label or abs(hash(options))}.csv"
    args = [sys.executable, str(COSIM), "--system", system, "--host", host, "--step", repr(step), "--output", str(output),
            "--fmu-dir", str(FMU_DIR), *options]
    done = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
    report = f"cosim.py {' '.join(args[2:])} exited with {done.returncode}\n--- stderr\n{done.stderr[-3000:]}"
    if expect_failure:
        assert done.returncode != 0, report
        return None, done.stderr
    assert done.returncode == 0, report
    result = read_csv(output)
    if system == "coach":
        assert list(result.dtype.names) == ["time", *FORCES, *CAR_BODY]
    return result, done.stderr


def forces(result: np.ndarray) -> np.ndarray:
    return np.column_stack([result[name] for name in FORCES])


# --- the files -----------------------------------------------------------------------------


def expected_connections() -> set[tuple[str, str, str, str]]:
    """SPEC §9's couplings, name to name at each primary suspension."""
    found = set()
    for port in PORTS:
        found.add(("WheelsetTrack", f"{port}.suspensionForce", "Coach", f"{port}.suspensionForce"))
        for name in ("bogieDisplacement", "bogieVelocity", "staticLoad"):
            found.add(("Coach", f"{port}.{name}", "WheelsetTrack", f"{port}.{name}"))
    return found


def test_the_coach_files_are_valid():
    schema = osp_system_structure_schema()
    schema.validate(str(COACH_DIR / "OspSystemStructure.xml"))
    descriptions = osp_model_description_schema()
    for name in ("WheelsetTrack", "Coach"):
        descriptions.validate(str(COACH_DIR / f"{name}_OspModelDescription.xml"))
    ssp_schema().validate(str(COACH_DIR / "SystemStructure.ssd"))


def test_osp_ssd_and_power_bonds_declare_the_same_couplings():
    osp = osp_connections(COACH_DIR / "OspSystemStructure.xml")
    assert set(osp) == expected_connections() and len(osp) == 32
    assert ssd_connections(COACH_DIR / "SystemStructure.ssd") == expected_connections()
    root = ET.parse(COACH_DIR / "OspSystemStructure.xml").getroot()
    bonds: dict[str, list[str]] = {}
    for connection in root.iter(f"{OSP_NS}VariableConnection"):
        if connection.get("powerBond"):
            bonds.setdefault(connection.get("powerBond"), []).append(connection.find(f"{OSP_NS}Variable").get("name"))
    assert bonds == {f"{port}.primarySuspension": [f"{port}.bogieVelocity", f"{port}.suspensionForce"] for port in PORTS}
    for model in ("WheelsetTrack", "Coach"):
        ports = {}
        for port in ET.parse(COACH_DIR / f"{model}_OspModelDescription.xml").getroot().iter(f"{OMD_NS}LinearMechanicalPort"):
            force = [v.get("ref") for v in port.find(f"{OMD_NS}Force").iter(f"{OMD_NS}Variable")]
            velocity = [v.get("ref") for v in port.find(f"{OMD_NS}LinearVelocity").iter(f"{OMD_NS}Variable")]
            ports[port.get("name")] = (force, velocity)
        assert ports == {f"{p}.primarySuspension": ([f"{p}.suspensionForce"], [f"{p}.bogieVelocity"]) for p in PORTS}, model


def test_the_coach_files_set_the_primary_suspension_as_coach_s_coupling():
    expected = {**{f"{port}.couplingStiffness": K_R for port in PORTS}, **{f"{port}.couplingDamping": C_R for port in PORTS}}
    root = ET.parse(COACH_DIR / "OspSystemStructure.xml").getroot()
    coach = next(s for s in root.iter(f"{OSP_NS}Simulator") if s.get("name") == "Coach")
    assert {v.get("variable"): float(v[0].get("value")) for v in coach.iter(f"{OSP_NS}InitialValue")} == expected
    assert ssd_parameters(COACH_DIR / "SystemStructure.ssd", "Coach") == expected
    assert ssd_parameters(COACH_DIR / "SystemStructure.ssd", "WheelsetTrack") == {}


@needs_fmus
def test_the_coach_files_name_what_the_fmus_have():
    models = {"WheelsetTrack": fmu_variables(TRACK_FMU), "Coach": fmu_variables(COACH_FMU)}
    for source, output, target, input_ in expected_connections():
        assert models[source][1][output].get("causality") == "output", f"{source}.{output}"
        assert models[target][1][input_].get("causality") == "input", f"{target}.{input_}"
    for model, (root, variables) in models.items():
        assert root.get("modelName") == model  # libcosim looks for <modelName>_OspModelDescription.xml
        ssd = next(c for c in ET.parse(COACH_DIR / "SystemStructure.ssd").getroot().iter("{http://ssp-standard.org/SSP1/SystemStructureDescription}Component")
                   if c.get("name") == model)
        for connector in ssd.iter("{http://ssp-standard.org/SSP1/SystemStructureDescription}Connector"):
            assert connector.get("name") in variables, f"{model} has no {connector.get('name')}"
    track = models["WheelsetTrack"][1]
    assert float(track["suspension.stiffness"].find("Real").get("start")) == K_R
    assert float(track["suspension.damping"].find("Real").get("start")) == C_R
    # The co-simulated coach must not ride on a built-in one (SPEC's optional coach of WheelsetTrack).
    if "vehicle.model" in track:
        assert int(track["vehicle.model"].find("Enumeration").get("start")) == 1


@needs_fmus
def test_the_coupling_read_from_wheelset_track_is_its_primary_suspension(tmp_path):
    sys.path.insert(0, str(COSIM.parent))
    try:
        import cosim
    finally:
        sys.path.remove(str(COSIM.parent))
    args = argparse.Namespace(system="coach", speed=30.0, spectrum="germanHigh", seed=1, flat_depth=0.0, stop_time=1.0,
                              solver_time_step=None, coupling="jacobian", cross_level="on", moving=True)
    fmus = {"WheelsetTrack": TRACK_FMU, "Coach": COACH_FMU}
    stiffness, damping = cosim.track_coupling(args, fmus, tmp_path)
    assert stiffness == [K_R] * 8 and damping == [C_R] * 8
    values = cosim.vehicle_settings(args, fmus, tmp_path)
    assert values == {**{f"{port}.couplingStiffness": K_R for port in PORTS}, **{f"{port}.couplingDamping": C_R for port in PORTS}}
    settings = cosim.settings(args, False)
    assert settings["irregularity.crossLevel"] is True and settings["contact.moving"] is True
    assert [settings[f"{port}.flat.depth"] for port in PORTS] == [0.0] * 8  # WheelsetTrack's own default has a flat


@needs_fmus
def test_the_coach_run_copies_are_valid(tmp_path):
    """The OSP file and the SSD cosim.py writes for a coach run are valid and carry the run's
    parameters, the Booleans among them, and the coupling on Coach."""
    options = ["--stop-time", "2e-3", "--speed", "30", "--spectrum", "germanHigh", "--seed", "7", "--moving", "--cross-level", "off"]
    osp_dir, ssp_dir = tmp_path / "osp", tmp_path / "ssp"
    run_cosim(tmp_path, "libcosim", "--algorithm", "ecco", "--run-dir", str(osp_dir), *options, step=1e-3, label="ecco")
    run_cosim(tmp_path, "ecos", "--run-dir", str(ssp_dir), *options, step=1e-3, label="ecos")
    osp_system_structure_schema().validate(str(osp_dir / "OspSystemStructure.xml"))
    assert set(osp_connections(osp_dir / "OspSystemStructure.xml")) == expected_connections()
    root = ET.parse(osp_dir / "OspSystemStructure.xml").getroot()
    initial = {v.get("variable"): v[0] for v in root.iter(f"{OSP_NS}InitialValue")}
    assert (initial["irregularity.spectrum"].tag, initial["irregularity.spectrum"].get("value")) == (f"{OSP_NS}Integer", "3")
    assert (initial["irregularity.crossLevel"].tag, initial["irregularity.crossLevel"].get("value")) == (f"{OSP_NS}Boolean", "false")
    assert (initial["contact.moving"].tag, initial["contact.moving"].get("value")) == (f"{OSP_NS}Boolean", "true")
    assert float(initial["wheelset[1].left.flat.depth"].get("value")) == 0.0
    assert float(initial["wheelset[2].right.couplingDamping"].get("value")) == C_R
    for model in ("WheelsetTrack", "Coach"):
        assert (osp_dir / f"{model}_OspModelDescription.xml").is_file()
    ssp_schema().validate(str(ssp_dir / "SystemStructure.ssd"))
    with zipfile.ZipFile(ssp_dir / "coach.ssp") as archive:
        assert sorted(archive.namelist()) == ["SystemStructure.ssd", "resources/Coach.fmu", "resources/WheelsetTrack.fmu"]
    track = next(c for c in ET.parse(ssp_dir / "SystemStructure.ssd").getroot().iter("{http://ssp-standard.org/SSP1/SystemStructureDescription}Component")
                 if c.get("name") == "WheelsetTrack")
    bound = {p.get("name"): (p[0].tag, p[0].get("value")) for p in track.iter(f"{SSV_NS}Parameter")}
    assert bound["irregularity.crossLevel"] == (f"{SSV_NS}Boolean", "false")
    assert bound["contact.moving"] == (f"{SSV_NS}Boolean", "true")
    assert bound["irregularity.spectrum"] == (f"{SSV_NS}Integer", "3")
    assert ssd_parameters(ssp_dir / "SystemStructure.ssd", "Coach")["wheelset[4].left.couplingStiffness"] == K_R


@needs_fmus
def test_the_coach_s_monolithic_run_is_the_coach_inside_wheelset_track(tmp_path):
    """`--host monolithic` runs WheelsetTrack.fmu with the whole coach inside (`vehicle.model` = 2):
    over CASE it is the co-simulated pair up to the pair's splitting error at H = 0.1 ms (plain
    Jacobi, measured: 0.13 % of Q rms over the eight contact forces, the halving with H checked in
    test_wheelset_track_coach.py), the sides differ and the coach rolls as in the pair."""
    monolithic, _ = run_cosim(tmp_path, "monolithic", *CASE, label="monolithic")
    pair, _ = run_cosim(tmp_path, "fmpy", *CASE, "--coupling", "plain", label="against-monolithic")
    assert len(monolithic) == len(pair) == 3000
    rms = float(np.sqrt(np.mean((forces(monolithic) - forces(pair)) ** 2)))
    left, right = monolithic["wheelset[1].left.contactForce"], monolithic["wheelset[1].right.contactForce"]
    roll, pair_roll = monolithic["carBody.roll"], pair["carBody.roll"]
    print(f"monolithic coach against the pair (plain, H = 0.1 ms): contact forces {rms:.1f} N rms ({100 * rms / Q:.3f} % of Q); "
          f"car body roll max {np.max(np.abs(roll)):.3e} rad, off by {np.max(np.abs(roll - pair_roll)):.3e} rad")
    assert rms < 3e-3 * Q
    assert np.sqrt(np.mean((left - right) ** 2)) > 0.05 * Q
    assert np.max(np.abs(roll - pair_roll)) < 0.01 * np.max(np.abs(roll))  # measured 6.6e-4 of it


# --- at rest -------------------------------------------------------------------------------

# (host, options)
REST_RUNS = [(host, ["--coupling", coupling, *(["--algorithm", "ecco"] if ecco else [])])
             for host, ecco in (("fmpy", False), ("libcosim", False), ("libcosim", True), ("ecos", False))
             for coupling in ("plain", "jacobian")]
REST_RUNS += [("fmpy", ["--coupling", "jacobian", "--input-derivatives"]), ("fmpy", ["--coupling", "jacobian", "--master", "gauss-seidel"])]


@needs_fmus
@pytest.mark.parametrize("host,options", REST_RUNS, ids=["-".join([h, *(o for o in opts if not o.startswith("--"))]) + ("-input-derivatives" if "--input-derivatives" in opts else "")
                                                         for h, opts in REST_RUNS])
def test_the_coach_at_rest_stays_at_rest(tmp_path, host, options):
    """Standing on a perfect track with round wheels, 0.5 s at H = 0.1 ms: all eight contact forces
    stay Q to 1e-6 Q, the car body does not move (bounce, pitch, roll)."""
    result, stderr = run_cosim(tmp_path, host, "--stop-time", "0.5", "--speed", "0", "--spectrum", "none", *options, label="rest")
    if "ecco" in options:
        assert 0.5 - 1e-9 <= result["time"][-1] <= 0.5 + 2e-3
    else:
        assert len(result) == 5000 and result["time"][-1] == pytest.approx(0.5, abs=1e-9)
    worst = float(np.max(np.abs(forces(result) - Q)))
    body = {name: float(np.max(np.abs(result[name]))) for name in CAR_BODY}
    print(f"coach at rest, {host} {' '.join(options)}: {len(result)} steps, max |F - Q| = {worst:.3e} N, car body {body}; "
          f"{stderr.strip().splitlines()[-1]}")
    assert worst < REST_TOLERANCE, f"max |F - Q| = {worst} N"
    assert body["carBody.displacement"] <= 1e-9 and body["carBody.pitch"] <= 1e-9 and body["carBody.roll"] <= 1e-9
    assert body["carBody.acceleration"] <= 1e-6


# --- the same scheme in every host ----------------------------------------------------------


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    """Runs of CASE at H = 0.1 ms, once each: case(host, coupling) = array."""
    directory = tmp_path_factory.mktemp("coach")
    cache = {}

    def get(host: str, coupling: str) -> np.ndarray:
        if (host, coupling) not in cache:
            cache[host, coupling], stderr = run_cosim(directory, host, *CASE, "--coupling", coupling, label=f"case-{coupling}")
            print(stderr.strip().splitlines()[-1])
        return cache[host, coupling]

    return get


@needs_fmus
@pytest.mark.parametrize("coupling", ["plain", "jacobian"])
@pytest.mark.parametrize("host", ["libcosim", "ecos"])
def test_every_host_gives_the_fmpy_master_s_coach_bit_for_bit(case, host, coupling):
    """libcosim's and ecos's fixed-step masters are Jacobi like cosim.py's fmpy master, with the
    same FMUs, settings and coupling: the same FMI calls with the same values. Measured: every
    contact force and car body output identical, bit for bit."""
    mine, theirs = case("fmpy", coupling), case(host, coupling)
    assert len(mine) == len(theirs) == 3000
    np.testing.assert_allclose(theirs["time"], mine["time"], rtol=0, atol=1e-9)
    left, right = mine["wheelset[1].left.contactForce"], mine["wheelset[1].right.contactForce"]
    difference = float(np.max(np.abs(forces(mine) - forces(theirs))))
    print(f"{host} against fmpy, {coupling}: max contact force difference {difference:.3e} N; wheelset 1 left - right rms "
          f"{np.sqrt(np.mean((left - right) ** 2)):.0f} N, car body roll max {np.max(np.abs(mine['carBody.roll'])):.3e} rad")
    # The case is one where the sides differ: the cross-level loads them unequally and rolls the coach.
    assert np.sqrt(np.mean((left - right) ** 2)) > 0.05 * Q
    assert np.max(np.abs(mine["carBody.roll"])) > 1e-4
    for name in [*FORCES, *CAR_BODY]:
        assert np.array_equal(mine[name], theirs[name]), f"{host}: {name} differs from fmpy's by {np.max(np.abs(mine[name] - theirs[name]))}"


@needs_fmus
def test_without_cross_level_each_side_is_the_half_coach(tmp_path):
    """Identical rails (cross-level off) and round wheels: the coach's two sides are the half coach
    of WheelRail4 + Vehicle (`--system halfcoach`), each side's contact forces to round-off
    (measured ≈ 1e-9 N), and the car body does not roll."""
    if not (HALF_TRACK_FMU.is_file() and VEHICLE_FMU.is_file()):
        pytest.skip("WheelRail4.fmu and Vehicle.fmu are not built")
    common = ["--stop-time", "0.3", "--speed", "30", "--spectrum", "germanHigh", "--seed", "1"]
    coach, _ = run_cosim(tmp_path, "fmpy", *common, "--cross-level", "off", label="symmetric")
    half, _ = run_cosim(tmp_path, "fmpy", *common, system="halfcoach", label="half")
    worst = 0.0
    for i in range(1, 5):
        for side in ("left", "right"):
            worst = max(worst, float(np.max(np.abs(coach[f"wheelset[{i}].{side}.contactForce"] - half[f"wheel[{i}].contactForce"]))))
    roll = float(np.max(np.abs(coach["carBody.roll"])))
    print(f"coach without cross-level against the half coach: max contact force difference {worst:.3e} N, car body roll {roll:.3e} rad")
    assert worst <= 1e-9 * Q
    assert roll <= 1e-12
    np.testing.assert_allclose(coach["carBody.displacement"], half["carBody.displacement"], rtol=1e-9, atol=1e-15)
