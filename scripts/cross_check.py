"""Lays WheelRail.fmu out as an FMI cross-check vendor export (modelica/fmi-cross-check rules 4.1).

    .venv/bin/python scripts/cross_check.py OUT_DIR [--fmu FMU] [--cli WHEELRAIL] [--import-with-fmpy]

writes, for the paper case (every parameter and input at its start value, 0.02 s in
communication steps of 0.1 ms):

    OUT_DIR/fmus/2.0/cs/linux64/WheelRail/<version>/WheelRail/
        WheelRail.fmu        the FMU, copied byte for byte
        WheelRail_ref.csv    the reference: `wheelrail simulate` (the exporting tool's own solver,
                             the library the FMU wraps), 10 outputs, t = 0 ... 0.02 s every 0.1 ms
        WheelRail_ref.opt    StartTime, StopTime, StepSize (the communication step), RelTol,
                             OutputIntervalLength
        WheelRail_in.csv     the five inputs, held at their start values (the FMU has inputs, so
                             an importer is told what to feed them)
        ReadMe.md            what the FMU is, how the reference was made, how to reproduce it

<version> is the version of the generating tool named in the FMU's modelDescription.xml
(`generationTool="wheelrail fmu-build 0.1.0"`). With --import-with-fmpy it also imports the
exported FMU the way `python -m fmpy.cross_check --simulate` does (simulate_fmu with the .opt's
StepSize and StopTime and the _in.csv) and records that as an importing-tool result:

    OUT_DIR/results/2.0/cs/linux64/FMPy/<fmpy version>/WheelRail/<version>/WheelRail/
        WheelRail_out.csv, passed (or failed), ReadMe.md

`passed` is written only if fmpy's own comparison (fmpy.cross_check.validate_result) accepts
the result. Check the whole tree with fmpy's validator:

    .venv/bin/python -m fmpy.cross_check.validate_vendor_repo OUT_DIR

The CSV files follow the rules' Appendix B: comma separated, header names in double quotes,
time first and increasing, unquoted C float literals (shortest round-trip, so they parse back to
the model's doubles bit for bit), Booleans as 0/1, no units, no comments, under 1 MB.
"""

import argparse
import csv
import io
import shutil
import subprocess
import sys
import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
MODEL = "WheelRail"
TOOL = "WheelRail"          # the exporting tool's ID (ours; not in fmi-standard.org's tools.csv)
FMI_VERSION, FMI_TYPE, PLATFORM = "2.0", "cs", "linux64"

START_TIME = 0.0
STOP_TIME = 0.02            # [s]
STEP_SIZE = 1e-4            # communication step [s] (= solver.timeStep)
REL_TOL = 1e-4              # passed to fmi2SetupExperiment; the FMU does not use it
# Outputs in the reference (the rules recommend at most 10); `distance` (= speed * time) is left out.
REFERENCE_OUTPUTS = [
    "contactForce", "wheelDisplacement", "railDisplacement", "contactDeflection", "wheelVelocity",
    "suspensionForce", "blockDisplacement", "ballastForce", "irregularity", "contactLost",
]


def read_model_description(fmu: Path) -> ET.Element:
    with zipfile.ZipFile(fmu) as archive:
        return ET.fromstring(archive.read("modelDescription.xml"))


def tool_version(md: ET.Element) -> str:
    """The version of the tool that generated the FMU (last word of generationTool)."""
    generation_tool = md.get("generationTool", "")
    words = generation_tool.split()
    if not words:
        raise SystemExit(f"cross_check.py: the FMU's modelDescription.xml has no generationTool ({generation_tool!r})")
    return words[-1]


def inputs_of(md: ET.Element) -> list[tuple[str, str]]:
    """(name, start literal) of every input, in modelDescription order."""
    found = []
    for sv in md.iter("ScalarVariable"):
        if sv.get("causality") == "input":
            typed = next(iter(sv))
            found.append((sv.get("name"), typed.get("start")))
    return found


def write_cross_check_csv(path: Path, header: list[str], rows: list[list[str]]) -> None:
    with open(path, "w", newline="") as f:
        f.write(",".join(f'"{name}"' for name in header) + "\n")
        for row in rows:
            f.write(",".join(row) + "\n")


def reference_rows(cli: Path) -> tuple[list[str], list[list[str]]]:
    """The paper case from the exporting tool's CLI, restricted to REFERENCE_OUTPUTS. The CLI
    writes numbers in shortest round-trip form, copied here unchanged."""
    done = subprocess.run(
        [str(cli), "simulate", "--stop-time", repr(STOP_TIME), "--output-interval", repr(STEP_SIZE)],
        capture_output=True, text=True,
    )
    if done.returncode != 0:
        raise SystemExit(f"cross_check.py: `{cli} simulate` failed ({done.returncode}): {done.stderr.strip()}")
    table = list(csv.reader(io.StringIO(done.stdout)))
    header, body = table[0], table[1:]
    columns = [header.index("time")] + [header.index(name) for name in REFERENCE_OUTPUTS]
    return ["time"] + REFERENCE_OUTPUTS, [[row[i] for i in columns] for row in body]


README = """# WheelRail (FMI {fmi_version} Co-Simulation, {platform})

Vertical wheel-rail contact force under a wheel flat: a wheel of 311 kg on its primary suspension,
a Hertz contact spring that can lose contact, a rounded flat 0.2 mm deep and 25 mm long, and a
UIC 54 rail of Euler-Bernoulli beam elements on discrete pad-block-ballast supports (14 supports,
0.6 m apart), integrated with Newmark's average-acceleration method. SI units; displacements are
positive downward.

- Exporting tool: {tool} {version} (`{generation_tool}`), the Rust crate `wheelrail`; the FMU is
  built with `cargo run --release -p fmu-build`.
- FMU: `{model}.fmu`, modelIdentifier `{model}`, GUID `{guid}`; `binaries/linux64/{model}.so`
  needs only glibc and libgcc_s. Variable communication step size; the FMU splits each step into
  ceil(H / `solver.timeStep`) Newmark steps (0.1 ms by default).

## The case

The paper case: every parameter at its default and every input at its start value
(`{model}_in.csv` holds the five inputs constant: speed 18 m/s, static load 61 128.6 N, no bogie
motion, no rail irregularity). The wheel starts in static equilibrium; its flat reaches the contact
after 0.1 m of rolling (5.6 ms) and drives the contact force to its peak of about 147 kN and down
to a near loss of contact.

## Simulation settings (`{model}_ref.opt`)

StartTime {start}, StopTime {stop} s, StepSize {step} s: a fixed communication step of 0.1 ms,
equal to the FMU's internal Newmark step. RelTol is given to `fmi2SetupExperiment`; the FMU does
not use it (fixed-step Newmark; the nonlinear Hertz contact is solved exactly in every step).

## Reference (`{model}_ref.csv`)

Computed by the exporting tool's own command line, which runs the same library the FMU wraps with
the same communication steps:

    wheelrail simulate --stop-time {stop} --output-interval {step}

restricted to {n_outputs} outputs ({outputs}). Numbers are in shortest round-trip form. An importer
that sets the inputs of `{model}_in.csv` and steps the FMU by {step} s reproduces it to round-off;
fmpy 0.3.32 does (to 1e-12 of each output's largest magnitude; `scripts/cross_check.py --import-with-fmpy`
records its run under `results/`).

## Checks

The FMU passes `fmpy validate` and the FMU Manipulation Toolbox checker (`fmutool -input
{model}.fmu -check`: no error, no warning). The FMI Compliance Checker (fmuCheck) was not run.

## Reproduce

    git clone <the WheelRail repository> && cd WheelRail
    scripts/test.sh                                   # builds target/fmu/WheelRail.fmu and tests it
    .venv/bin/python scripts/cross_check.py OUT_DIR --import-with-fmpy
    .venv/bin/python -m fmpy.cross_check.validate_vendor_repo OUT_DIR
"""

RESULT_README = """# Import of {model}.fmu ({tool} {version}) with FMPy {fmpy_version}

Imported with `fmpy.simulate_fmu` as `python -m fmpy.cross_check --simulate` does: step_size and
stop time from `{model}_ref.opt`, the inputs from `{model}_in.csv`, the outputs of
`{model}_ref.csv` recorded. Written by `scripts/cross_check.py --import-with-fmpy` of the
WheelRail repository; Python {python}.

Result: {verdict} (fmpy.cross_check.validate_result: {problem}); the largest difference from the
reference over all recorded outputs is {largest:.3g} of that output's range.
"""


def import_with_fmpy(model_dir: Path, out_dir: Path, version: str) -> Path:
    """Simulates the exported FMU with fmpy per its .opt and _in.csv and writes the result entry."""
    import numpy as np
    import fmpy
    from fmpy import simulate_fmu
    from fmpy.cross_check import validate_result
    from fmpy.util import read_csv, read_ref_opt_file

    opt = read_ref_opt_file(str(model_dir / f"{MODEL}_ref.opt"))
    reference = read_csv(str(model_dir / f"{MODEL}_ref.csv"))
    inputs = read_csv(str(model_dir / f"{MODEL}_in.csv"))
    result = simulate_fmu(
        str(model_dir / f"{MODEL}.fmu"),
        start_time=opt["StartTime"],
        stop_time=opt["StopTime"],
        step_size=opt["StepSize"],
        output_interval=opt["StepSize"],
        input=inputs,
        output=list(reference.dtype.names[1:]),
        validate=False,
    )
    problem = validate_result(result=result, reference=reference, t_start=opt["StartTime"], t_stop=opt["StopTime"])
    largest = 0.0
    for name in reference.dtype.names[1:]:
        ref = np.asarray(reference[name], dtype=float)
        scale = max(float(np.ptp(ref)), float(np.max(np.abs(ref))) * 1e-12, np.finfo(float).tiny)
        largest = max(largest, float(np.max(np.abs(np.asarray(result[name], dtype=float) - ref))) / scale)

    result_dir = (out_dir / "results" / FMI_VERSION / FMI_TYPE / PLATFORM / "FMPy" / fmpy.__version__
                  / TOOL / version / MODEL)
    result_dir.mkdir(parents=True, exist_ok=True)
    for verdict_file in ("passed", "failed", "rejected"):
        (result_dir / verdict_file).unlink(missing_ok=True)
    names = list(result.dtype.names)
    rows = [[repr(float(row[name])) if result.dtype[name].kind == "f" else str(int(row[name])) for name in names]
            for row in result]
    write_cross_check_csv(result_dir / f"{MODEL}_out.csv", names, rows)
    verdict = "passed" if problem is None else "failed"
    (result_dir / verdict).touch()
    (result_dir / "ReadMe.md").write_text(RESULT_README.format(
        model=MODEL, tool=TOOL, version=version, fmpy_version=fmpy.__version__, python=sys.version.split()[0],
        verdict=verdict, problem=problem or "no problem", largest=largest))
    return result_dir


def export(out_dir: Path, fmu: Path, cli: Path) -> Path:
    md = read_model_description(fmu)
    if md.get("fmiVersion") != FMI_VERSION or md.find("CoSimulation") is None:
        raise SystemExit(f"cross_check.py: {fmu} is not an FMI {FMI_VERSION} Co-Simulation FMU")
    version = tool_version(md)
    model_dir = out_dir / "fmus" / FMI_VERSION / FMI_TYPE / PLATFORM / TOOL / version / MODEL
    if model_dir.exists():
        shutil.rmtree(model_dir)
    model_dir.mkdir(parents=True)

    shutil.copyfile(fmu, model_dir / f"{MODEL}.fmu")

    header, rows = reference_rows(cli)
    write_cross_check_csv(model_dir / f"{MODEL}_ref.csv", header, rows)

    inputs = inputs_of(md)
    write_cross_check_csv(
        model_dir / f"{MODEL}_in.csv",
        ["time"] + [name for name, _ in inputs],
        [[repr(t)] + [start for _, start in inputs] for t in (START_TIME, STOP_TIME)],
    )

    with open(model_dir / f"{MODEL}_ref.opt", "w") as f:
        f.write(f"StartTime, {START_TIME!r}\nStopTime, {STOP_TIME!r}\nStepSize, {STEP_SIZE!r}\n"
                f"RelTol, {REL_TOL!r}\nOutputIntervalLength, {STEP_SIZE!r}\n")

    (model_dir / "ReadMe.md").write_text(README.format(
        fmi_version=FMI_VERSION, platform=PLATFORM, tool=TOOL, version=version,
        generation_tool=md.get("generationTool"), model=MODEL, guid=md.get("guid"),
        start=START_TIME, stop=STOP_TIME, step=STEP_SIZE, n_outputs=len(REFERENCE_OUTPUTS),
        outputs=", ".join(f"`{n}`" for n in REFERENCE_OUTPUTS)))
    return model_dir


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out_dir", type=Path, help="root of the vendor repository tree to write")
    parser.add_argument("--fmu", type=Path, default=REPO / "target" / "fmu" / f"{MODEL}.fmu")
    parser.add_argument("--cli", type=Path, default=REPO / "target" / "release" / "wheelrail",
                        help="the wheelrail CLI that computes the reference (cargo build --release)")
    parser.add_argument("--import-with-fmpy", action="store_true",
                        help="also import the exported FMU with fmpy and record the result under results/")
    args = parser.parse_args(argv)
    for path, build in ((args.fmu, "cargo run --release -p fmu-build"), (args.cli, "cargo build --release --bin wheelrail")):
        if not path.is_file():
            raise SystemExit(f"cross_check.py: {path} does not exist: build it with `{build}`")
    model_dir = export(args.out_dir, args.fmu, args.cli)
    print(model_dir)
    if args.import_with_fmpy:
        print(import_with_fmpy(model_dir, args.out_dir, model_dir.parent.name))
    return 0


if __name__ == "__main__":
    sys.exit(main())
