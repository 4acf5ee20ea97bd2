"""The FMI cross-check export (scripts/cross_check.py): the layout fmpy's validator accepts, and a
re-simulation with the .opt settings and the _in.csv that reproduces the _ref.csv.

fmpy 0.3.32's `fmpy.cross_check.validate_vendor_repo.validate_repo(vendor_dir)` walks
`fmus/<FMI version>/<type>/<platform>/<tool>/<version>/<model>/` (checks file sizes, the FMU's
modelDescription.xml against the schema, FMI version and type against the path, the .opt's
StartTime/StopTime/StepSize/RelTol, the _ref.csv and _in.csv: time first and increasing, every
column a variable of the FMU) and `results/.../<model>/` entries marked `passed`
(their _out.csv against the _ref.csv through fmpy's epsilon band). It returns
(FMU count, result count, problems).
"""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.cross_check.validate_vendor_repo import validate_repo
from fmpy.util import read_csv, read_ref_opt_file

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "scripts" / "cross_check.py"
MODEL = "WheelRail"

# fmpy.cross_check imports scipy.ndimage.filters, a namespace SciPy deprecates (fmpy's code, not ours).
pytestmark = pytest.mark.filterwarnings("ignore:Please import:DeprecationWarning")


def export(tmp_path, fmu_path, cli, *extra) -> list[str]:
    done = subprocess.run(
        [sys.executable, str(SCRIPT), str(tmp_path), "--fmu", fmu_path, "--cli", cli, *extra],
        capture_output=True, text=True, timeout=600,
    )
    assert done.returncode == 0, f"cross_check.py exited with {done.returncode}\n{done.stdout}\n{done.stderr}"
    return done.stdout.split()


def test_export_layout_passes_fmpys_validator(tmp_path, fmu_path, cli, model_description):
    printed = export(tmp_path, fmu_path, cli, "--import-with-fmpy")
    version = model_description.generationTool.split()[-1]
    model_dir = tmp_path / "fmus" / "2.0" / "cs" / "linux64" / "WheelRail" / version / MODEL
    result_dir = tmp_path / "results" / "2.0" / "cs" / "linux64" / "FMPy" / "0.3.32" / "WheelRail" / version / MODEL
    assert printed == [str(model_dir), str(result_dir)]

    assert sorted(p.name for p in model_dir.iterdir()) == sorted(
        [f"{MODEL}.fmu", f"{MODEL}_ref.csv", f"{MODEL}_ref.opt", f"{MODEL}_in.csv", "ReadMe.md"])
    assert (model_dir / f"{MODEL}.fmu").read_bytes() == Path(fmu_path).read_bytes()
    assert sorted(p.name for p in result_dir.iterdir()) == sorted([f"{MODEL}_out.csv", "passed", "ReadMe.md"])

    fmu_count, result_count, problems = validate_repo(str(tmp_path))
    assert (fmu_count, result_count) == (1, 1)
    assert problems == [], "\n".join(problems)

    # The rules' CSV format (Appendix B), beyond what the validator reads.
    opt = read_ref_opt_file(str(model_dir / f"{MODEL}_ref.opt"))
    assert opt == {"StartTime": 0.0, "StopTime": 0.02, "StepSize": 1e-4, "RelTol": 1e-4, "OutputIntervalLength": 1e-4}
    for name in (f"{MODEL}_ref.csv", f"{MODEL}_in.csv"):
        lines = (model_dir / name).read_text().splitlines()
        header = lines[0].split(",")
        assert header[0] == '"time"' and all(h.startswith('"') and h.endswith('"') for h in header), name
        assert all(len(line.split(",")) == len(header) and '"' not in line for line in lines[1:]), name
        assert (model_dir / name).stat().st_size < 1_000_000
    reference = read_csv(str(model_dir / f"{MODEL}_ref.csv"))
    assert reference["time"][0] == opt["StartTime"] and reference["time"][-1] == opt["StopTime"]
    assert len(reference) == 201 and len(reference.dtype.names) - 1 <= 10
    outputs = {v.name for v in model_description.modelVariables if v.causality == "output"}
    assert set(reference.dtype.names[1:]) <= outputs
    inputs = read_csv(str(model_dir / f"{MODEL}_in.csv"))
    starts = {v.name: float(v.start) for v in model_description.modelVariables if v.causality == "input"}
    assert list(inputs.dtype.names[1:]) == list(starts)
    for name, start in starts.items():
        assert np.all(inputs[name] == start), name


def test_resimulating_with_the_opt_settings_reproduces_the_reference(tmp_path, fmu_path, cli):
    export(tmp_path, fmu_path, cli)
    model_dir = next((tmp_path / "fmus").glob(f"2.0/cs/linux64/*/*/{MODEL}"))
    opt = read_ref_opt_file(str(model_dir / f"{MODEL}_ref.opt"))
    reference = read_csv(str(model_dir / f"{MODEL}_ref.csv"))
    fmu = str(model_dir / f"{MODEL}.fmu")
    assert read_model_description(fmu, validate=True).coSimulation is not None

    # As `python -m fmpy.cross_check --simulate` runs it: step size and stop time from the .opt,
    # the inputs from the _in.csv, the reference's variables recorded.
    result = simulate_fmu(
        fmu,
        start_time=opt["StartTime"],
        stop_time=opt["StopTime"],
        step_size=opt["StepSize"],
        output_interval=opt["StepSize"],
        input=read_csv(str(model_dir / f"{MODEL}_in.csv")),
        output=list(reference.dtype.names[1:]),
    )
    # fmpy interpolates the (constant) inputs as (1 - w)·u0 + w·u1, which can be an ulp off u0, so
    # the comparison allows round-off rather than demanding bit equality.
    assert len(result) == len(reference)
    np.testing.assert_allclose(result["time"], reference["time"], rtol=0, atol=1e-15)
    exact = 0
    for name in reference.dtype.names[1:]:
        mine = np.asarray(result[name], dtype=np.float64)
        ref = np.asarray(reference[name], dtype=np.float64)
        scale = max(float(np.max(np.abs(ref))), np.finfo(float).tiny)
        worst = float(np.max(np.abs(mine - ref)))
        assert worst <= 1e-12 * scale, f"{name}: largest difference {worst:.3e} (scale {scale:.3e})"
        exact += int(np.array_equal(mine, ref))
    print(f"re-simulation: {exact} of {len(reference.dtype.names) - 1} reference outputs bit-identical")
