"""The whole coach over German high-interference track with cross-level (SPEC §9, issue 21):
WheelsetTrack.fmu under Coach.fmu, co-simulated by examples/cosim.py.

    .venv/bin/python examples/coach_cross_level.py [--stop-time 3] [--step 1e-4] [--speed 30] [--seed 1]
        [--csv results/coach-cross-level.csv] [--reuse] [--out docs]

The run: `cosim.py --system coach --host fmpy --coupling jacobian --moving` at V = 30 m/s,
`irregularity.spectrum` germanHigh with `irregularity.crossLevel` on (seed 1), round wheels,
H = 0.1 ms (the FMUs' own solver.timeStep), T = 3 s: the fmpy Jacobi master, the coach's
interface Jacobian read from WheelsetTrack's directional derivatives (k_r, c_r per side), the
contacts moving along the rails. `--reuse` plots an existing CSV instead of running.

Writes the CSV (cosim.py's columns), docs/coach-cross-level.png (the leading wheelset's left and
right contact forces, their difference, the car body's roll) and prints the figures quoted in the
docs as Markdown: rms of F − Q and the extremes of each force, of the difference left − right,
the correlation of the two sides, the car body's roll rms and peak [rad], and cosim.py's wall
time (loading, initialization and stepping). The statistics leave out the first STATISTICS_FROM s: the run starts from the static
equilibrium on a perfect track, and the wheels meet the rails' profile at t = 0 (both systems of
cosim.py alike).

`--twist` also runs the case for 1 s in a Jacobi loop of its own, built from cosim.py's pieces
(its Slave, connections, settings and coupling), recording what cosim.py's CSV does not: the
suspension forces of wheelsets 1 and 2 and bogie 1's roll, and prints how the left − right
difference splits into the bogie's twist and its roll (see twist()). Needs the FMUs
(`cargo run --release -p fmu-build`), fmpy, numpy, matplotlib.
"""

from __future__ import annotations

import argparse
import csv
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
COSIM = REPO / "examples" / "cosim.py"
Q = 61_128.5625  # the coach's static wheel load [N]: 9.81 (622/2 + 2800/4 + 41762/8), Coach.fmu's staticLoad
LEFT, RIGHT = "wheelset[1].left.contactForce", "wheelset[1].right.contactForce"
ROLL = "carBody.roll"
STATISTICS_FROM = 0.1  # [s]: after the start on the profile (see the module's docstring)
FIGURE_LIMIT = 150_000  # [bytes], the docs' budget for a figure


def run(args) -> float:
    """cosim.py for the figure's case; returns its wall time [s] (from its last stderr line)."""
    command = [sys.executable, str(COSIM), "--system", "coach", "--host", "fmpy", "--coupling", "jacobian", "--moving",
               "--step", repr(args.step), "--stop-time", repr(args.stop_time), "--speed", repr(args.speed),
               "--spectrum", "germanHigh", "--cross-level", "on", "--seed", str(args.seed), "--output", str(args.csv)]
    if args.fmu_dir:
        command += ["--fmu-dir", args.fmu_dir]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"coach_cross_level.py: {' '.join(command[1:])} failed:\n{done.stderr[-3000:]}")
    found = re.search(r"wall time ([0-9.]+) s", done.stderr)
    return float(found.group(1))


def load(path: Path) -> dict[str, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    data = np.array(rows[1:], dtype=np.float64)
    return {name: data[:, k] for k, name in enumerate(rows[0])}


def statistics(result: dict[str, np.ndarray]) -> dict[str, float]:
    after = result["time"] >= STATISTICS_FROM
    left, right, roll = result[LEFT][after], result[RIGHT][after], result[ROLL][after]
    difference = left - right
    rms = lambda x: float(np.sqrt(np.mean(x**2)))  # noqa: E731
    return {
        "left rms F - Q [N]": rms(left - Q), "left max [N]": float(left.max()), "left min [N]": float(left.min()),
        "right rms F - Q [N]": rms(right - Q), "right max [N]": float(right.max()), "right min [N]": float(right.min()),
        "left - right rms [N]": rms(difference), "left - right peak |.| [N]": float(np.max(np.abs(difference))),
        "left, right correlation": float(np.corrcoef(left, right)[0, 1]),
        "roll rms [rad]": rms(roll), "roll peak |.| [rad]": float(np.max(np.abs(roll))),
    }


def twist(args, stop_time: float = 1.0) -> None:
    """The leading bogie's wheelsets on the cross-level, from a 1 s fmpy Jacobi run of the same case
    with cosim.py's FMUs, settings and coupling: P_a,i = (P_left − P_right)/2, wheelset i's
    antisymmetric suspension force, split into the bogie's twist (P_a,1 − P_a,2)/2, which a rigid
    bogie frame cannot follow and the primary suspension carries, and its roll (P_a,1 + P_a,2)/2;
    P_a,1 against F_a,1 = (F_left − F_right)/2 (a light wheelset: P_a = F_a b/s)."""
    import tempfile

    sys.path.insert(0, str(COSIM.parent))
    import cosim

    system = cosim.SYSTEMS["coach"]
    fmu_dir = Path(args.fmu_dir) if args.fmu_dir else cosim.default_fmu_dir()
    fmus = {name: fmu_dir / f"{name}.fmu" for name in (system.track, system.vehicle)}
    run_args = argparse.Namespace(system="coach", speed=args.speed, spectrum="germanHigh", seed=args.seed, flat_depth=0.0,
                                  cross_level="on", moving=True, solver_time_step=None, stop_time=stop_time, coupling="jacobian")
    with tempfile.TemporaryDirectory(prefix="twist-") as work:
        track = cosim.Slave(fmus[system.track], system.track, Path(work))
        coach = cosim.Slave(fmus[system.vehicle], system.vehicle, Path(work))
        track.set(cosim.settings(run_args, False))
        coach.set(cosim.vehicle_settings(run_args, fmus, Path(work)))
        down = [c for c in cosim.connections(system) if c.source_element == system.track]
        up = [c for c in cosim.connections(system) if c.source_element == system.vehicle]
        down_refs = (track.references([c.source for c in down]), coach.references([c.target for c in down]))
        up_refs = (coach.references([c.source for c in up]), track.references([c.target for c in up]))
        for slave in (track, coach):
            slave.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
            slave.fmu.enterInitializationMode()
        coach.fmu.exitInitializationMode()
        track.fmu.setReal(up_refs[1], coach.fmu.getReal(up_refs[0]))
        track.fmu.exitInitializationMode()
        coach.fmu.setReal(down_refs[1], track.fmu.getReal(down_refs[0]))
        names = [f"wheelset[{i}].{side}.{q}" for i in (1, 2) for q in ("suspensionForce", "contactForce") for side in ("left", "right")]
        recorded, roll = track.references(names), coach.references(["bogie[1].roll"])
        rows = []
        for k in range(round(stop_time / args.step)):
            forces, motion = track.fmu.getReal(down_refs[0]), coach.fmu.getReal(up_refs[0])
            coach.fmu.setReal(down_refs[1], forces)
            track.fmu.setReal(up_refs[1], motion)
            for slave in (track, coach):
                slave.fmu.doStep(currentCommunicationPoint=k * args.step, communicationStepSize=args.step)
            rows.append([(k + 1) * args.step, *track.fmu.getReal(recorded), *coach.fmu.getReal(roll)])
        for slave in (track, coach):
            slave.fmu.terminate()
            slave.fmu.freeInstance()
    data = np.array(rows)
    after = data[:, 0] >= STATISTICS_FROM
    column = {name: data[after, k + 1] for k, name in enumerate(names)}
    half = lambda i, q: (column[f"wheelset[{i}].left.{q}"] - column[f"wheelset[{i}].right.{q}"]) / 2  # noqa: E731
    p1, p2, f1 = half(1, "suspensionForce"), half(2, "suspensionForce"), half(1, "contactForce")
    print(f"\ntwist ({stop_time:g} s, fmpy Jacobi, t ≥ {STATISTICS_FROM:g} s): P_a,1 and P_a,2 correlation {np.corrcoef(p1, p2)[0, 1]:.3f}; "
          f"twist part (P_a,1 − P_a,2)/2 {np.std((p1 - p2) / 2):.0f} N rms, roll part (P_a,1 + P_a,2)/2 {np.std((p1 + p2) / 2):.0f} N rms; "
          f"P_a,1 / F_a,1 = {np.std(p1) / np.std(f1):.3f} (rms ratio), correlation {np.corrcoef(p1, f1)[0, 1]:.4f}; "
          f"bogie 1 roll {np.std(data[after, -1]):.3e} rad rms")


def figure(result: dict[str, np.ndarray], args, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result["time"]
    fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True, constrained_layout=True)
    ax = axes[0]
    ax.plot(t, result[LEFT] * 1e-3, color="tab:blue", lw=0.6, label="left wheel")
    ax.plot(t, result[RIGHT] * 1e-3, color="tab:red", lw=0.6, label="right wheel")
    ax.axhline(Q * 1e-3, color="0.4", lw=0.6, ls="--", label=f"Q = {Q * 1e-3:.2f} kN")
    ax.set_ylabel("contact force [kN]")
    ax.set_title("(a) leading wheelset (wheelset 1): left and right contact forces", loc="left", fontsize=10)
    ax.legend(fontsize=8, ncol=3, loc="upper right")
    ax = axes[1]
    ax.plot(t, (result[LEFT] - result[RIGHT]) * 1e-3, color="tab:purple", lw=0.6)
    ax.axhline(0.0, color="0.4", lw=0.6)
    ax.set_ylabel("left − right [kN]")
    ax.set_title("(b) their difference", loc="left", fontsize=10)
    ax = axes[2]
    ax.plot(t, result[ROLL] * 1e3, color="k", lw=0.9)
    ax.axhline(0.0, color="0.4", lw=0.6)
    ax.set_ylabel("car body roll [mrad]")
    ax.set_xlabel("time [s]")
    ax.set_title("(c) car body roll (positive: left side down)", loc="left", fontsize=10)
    for ax in axes:
        ax.grid(True, lw=0.4, alpha=0.6)
    ax.set_xlim(0.0, float(t[-1]))
    fig.suptitle(f"Whole coach (Coach.fmu) on the complete track (WheelsetTrack.fmu) at {args.speed:g} m/s, German high "
                 f"interference with cross-level (seed {args.seed})\nmoving contacts, round wheels; co-simulated by the fmpy "
                 f"master with the interface Jacobian, H = {args.step * 1e3:g} ms", fontsize=10)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=85)
    plt.close(fig)
    size = path.stat().st_size
    print(f"wrote {path} ({size / 1e3:.0f} kB)", file=sys.stderr)
    if size > FIGURE_LIMIT:
        sys.exit(f"coach_cross_level.py: {path} is {size} bytes, over the {FIGURE_LIMIT} byte budget")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--stop-time", type=float, default=3.0, help="T [s]; default 3")
    parser.add_argument("--step", type=float, default=1e-4, help="communication step H [s]; default 1e-4")
    parser.add_argument("--speed", type=float, default=30.0, help="V [m/s]; default 30")
    parser.add_argument("--seed", type=int, default=1, help="irregularity.seed; default 1")
    parser.add_argument("--csv", type=Path, default=REPO / "results" / "coach-cross-level.csv", help="the run's CSV")
    parser.add_argument("--reuse", action="store_true", help="plot --csv as it is, without running")
    parser.add_argument("--fmu-dir", help="cosim.py's --fmu-dir (default target/fmu)")
    parser.add_argument("--out", type=Path, default=REPO / "docs", help="where coach-cross-level.png goes; default docs")
    parser.add_argument("--twist", action="store_true", help="also split the leading bogie's left − right forces into twist and roll (1 s run)")
    args = parser.parse_args(argv)
    wall = None if args.reuse else run(args)
    result = load(args.csv)
    figure(result, args, args.out / "coach-cross-level.png")
    print(f"| quantity (t = {STATISTICS_FROM:g}…{result['time'][-1]:g} s) | value |\n|---|---|")
    for name, value in statistics(result).items():
        print(f"| {name} | {value:.4g} |")
    if wall is not None:
        print(f"| cosim.py wall time [s] | {wall:.2f} |")
    if args.twist:
        twist(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
