"""The coupling study of issue 11: the coach at 30 m/s over German high-interference track with the
paper's flat on wheel 1, monolithic against co-simulated, for several communication steps H.

    .venv/bin/python examples/cosim_study.py [--stop-time 3] [--steps 1e-4,5e-4,1e-3,2e-3]
        [--hosts fmpy,libcosim,ecos] [--ecco 1e-4,1e-3] [--out docs] [--keep-csv DIR]

Runs examples/cosim.py once per (host, H) in its own process (the monolithic reference at
H = 0.1 ms, the solver step), then writes

- a table (stdout, and results/cosim-study.csv): host, algorithm, H, the rms and the largest
  contact-force error over the four wheels against the monolithic run [N and % of Q], the rms
  car-body acceleration error [m/s²], whether the run stayed bounded, and its wall time [s];
- docs/cosim.png: (a) the four contact forces and (b) the car body's acceleration, monolithic
  against co-simulated (fmpy master) at each H, over a window around the flat's impacts;
  (c) the rms contact-force error against H for every host (log–log).

A co-simulated run is compared at its own communication points, where it has values (the
monolithic run has a row every 0.1 ms; ECCO's points are interpolated in it). A run that fails or whose
forces exceed 20 Q is reported as unstable. Needs the FMUs (`cargo run --release -p fmu-build`),
fmpy, libcosimpy, ecospy, numpy and matplotlib (the venv of scripts/venv.sh).
"""

from __future__ import annotations

import argparse
import csv
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
COSIM = REPO / "examples" / "cosim.py"
Q = 61_128.5625  # the coach's static wheel load [N] (SPEC §7.3)
FORCES = [f"wheel[{i}].contactForce" for i in range(1, 5)]
CASE = dict(speed=30.0, spectrum="germanHigh", seed=1, flat_depth=0.2e-3)
UNSTABLE = 20.0 * Q


def run(host: str, algorithm: str, step: float, stop_time: float, work: Path) -> tuple[np.ndarray | None, float, str]:
    """One run of cosim.py: (result or None when it failed, wall time [s], the last stderr line)."""
    output = work / f"{host}-{algorithm}-{step:g}.csv"
    args = [sys.executable, str(COSIM), "--host", host, "--algorithm", algorithm, "--step", repr(step),
            "--stop-time", repr(stop_time), "--speed", repr(CASE["speed"]), "--spectrum", CASE["spectrum"],
            "--seed", str(CASE["seed"]), "--flat-depth", repr(CASE["flat_depth"]), "--output", str(output)]
    start = time.perf_counter()
    done = subprocess.run(args, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    last = (done.stderr.strip().splitlines() or [""])[-1]
    wall = elapsed
    if "wall time" in last:
        wall = float(last.split("wall time")[1].split()[0])
    if done.returncode != 0 or not output.exists():
        return None, wall, last
    with open(output, newline="") as f:
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return np.rec.fromarrays(data.T, names=[n.replace("[", "_").replace("]", "_").replace(".", "_") for n in names]), wall, last


def column(result: np.ndarray, name: str) -> np.ndarray:
    return result[name.replace("[", "_").replace("]", "_").replace(".", "_")]


def held(reference: np.ndarray, result: np.ndarray, name: str) -> np.ndarray:
    """`result`'s column at the reference's instants, each value held from its communication point
    (what a host sees between its points; for the figure)."""
    t, values = result["time"], column(result, name)
    index = np.searchsorted(t, reference["time"] + 1e-12, side="right") - 1
    return values[np.clip(index, 0, len(values) - 1)]


def at_points(reference: np.ndarray, result: np.ndarray, name: str) -> np.ndarray:
    """The reference's column at `result`'s communication points: its own rows where they
    coincide (fixed steps, multiples of 0.1 ms), linear interpolation otherwise (ECCO)."""
    return np.interp(result["time"], reference["time"], column(reference, name))


def errors(reference: np.ndarray, result: np.ndarray) -> tuple[float, float, float]:
    """At the co-simulation's communication points (where both have values: the coupling's
    error, not the sampling's): rms and largest contact-force error over the four wheels [N];
    rms car-body acceleration error [m/s²]."""
    difference = np.concatenate([column(result, f) - at_points(reference, result, f) for f in FORCES])
    acceleration = column(result, "carBody.acceleration") - at_points(reference, result, "carBody.acceleration")
    return float(np.sqrt(np.mean(difference ** 2))), float(np.max(np.abs(difference))), float(np.sqrt(np.mean(acceleration ** 2)))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--stop-time", type=float, default=3.0)
    parser.add_argument("--steps", default="1e-4,5e-4,1e-3,2e-3")
    parser.add_argument("--hosts", default="fmpy,libcosim,ecos")
    parser.add_argument("--ecco", default="", help="also libcosim's ECCO starting from these H (comma-separated)")
    parser.add_argument("--out", default=str(REPO / "docs"))
    parser.add_argument("--table", default=str(REPO / "results" / "cosim-study.csv"))
    parser.add_argument("--keep-csv", metavar="DIR")
    args = parser.parse_args(argv)
    steps = [float(s) for s in args.steps.split(",")]
    hosts = [h for h in args.hosts.split(",") if h]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(args.keep_csv) if args.keep_csv else Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        reference, reference_wall, last = run("monolithic", "fixed", 1e-4, args.stop_time, work)
        if reference is None:
            sys.exit(f"cosim_study.py: the monolithic run failed: {last}")
        rows = [("monolithic", "fixed", 1e-4, 0.0, 0.0, 0.0, "yes", reference_wall)]
        runs = {}
        plan = [(h, "fixed", s) for h in hosts for s in steps]
        plan += [("libcosim", "ecco", float(s)) for s in args.ecco.split(",") if s]
        for host, algorithm, step in plan:
            result, wall, last = run(host, algorithm, step, args.stop_time, work)
            bounded = result is not None and np.all(np.isfinite(np.stack([column(result, f) for f in FORCES])))
            bounded = bounded and float(np.max(np.abs(np.stack([column(result, f) for f in FORCES])))) < UNSTABLE
            if not bounded:
                rows.append((host, algorithm, step, float("nan"), float("nan"), float("nan"), "no: " + last[-80:], wall))
                continue
            rms, worst, acc = errors(reference, result)
            rows.append((host, algorithm, step, rms, worst, acc, "yes", wall))
            runs[(host, algorithm, step)] = result
        table = Path(args.table)
        table.parent.mkdir(parents=True, exist_ok=True)
        with open(table, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["host", "algorithm", "H_s", "force_rms_N", "force_rms_percent_Q", "force_max_N", "car_acc_rms_m_s2", "bounded", "wall_s"])
            for host, algorithm, step, rms, worst, acc, ok, wall in rows:
                w.writerow([host, algorithm, f"{step:g}", f"{rms:.3f}", f"{100 * rms / Q:.4f}", f"{worst:.2f}", f"{acc:.4e}", ok, f"{wall:.2f}"])
        print(f"# {args.stop_time:g} s at {CASE['speed']:g} m/s, {CASE['spectrum']} seed {CASE['seed']}, flat {CASE['flat_depth'] * 1e3:g} mm on wheel 1")
        print("| host | algorithm | H | contact force rms error | % of Q | largest | car body acc. rms error | bounded | wall time |")
        print("|---|---|---|---|---|---|---|---|---|")
        for host, algorithm, step, rms, worst, acc, ok, wall in rows:
            print(f"| {host} | {algorithm} | {step * 1e3:g} ms | {rms:.1f} N | {100 * rms / Q:.3f} % | {worst:.0f} N | {acc:.3g} m/s² | {ok} | {wall:.1f} s |")
        print(f"wrote {table}")
        figure(reference, runs, rows, steps, Path(args.out), args.stop_time)
    return 0


def figure(reference, runs, rows, steps, out: Path, stop_time: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    fig = plt.figure(figsize=(11, 10), constrained_layout=True)
    grid = fig.add_gridspec(3, 2)
    forces_ax = fig.add_subplot(grid[0, :])
    acc_ax = fig.add_subplot(grid[1, :])
    error_ax = fig.add_subplot(grid[2, 0])
    wall_ax = fig.add_subplot(grid[2, 1])
    t = reference["time"]
    # A window around the second impact of the flat (every wheel revolution, 2πR/v ≈ 96 ms).
    window = (t >= 0.09) & (t <= 0.13)
    colours = plt.cm.viridis(np.linspace(0, 0.85, len(steps)))
    for f, style in zip(FORCES[:2], ["-", "--"]):
        forces_ax.plot(t[window] * 1e3, column(reference, f)[window] * 1e-3, color="k", lw=1.6, ls=style,
                       label=f"monolithic {f.split('.')[0]}")
        for step, colour in zip(steps, colours):
            result = runs.get(("fmpy", "fixed", step))
            if result is not None:
                forces_ax.plot(t[window] * 1e3, held(reference, result, f)[window] * 1e-3, color=colour, lw=0.9, ls=style,
                               label=f"fmpy H = {step * 1e3:g} ms" if f == FORCES[0] else None)
    forces_ax.set_xlim(90, 130)
    forces_ax.set_xlabel("time [ms]")
    forces_ax.set_ylabel("contact force [kN]")
    forces_ax.set_title("(a) wheels 1 (solid) and 2 (dashed) at the flat's second impact: monolithic (black) "
                        "and co-simulated (fmpy Jacobi master)", loc="left", fontsize=10)
    forces_ax.legend(fontsize=8, ncol=3)
    forces_ax.grid(True, lw=0.4, alpha=0.6)
    wide = t <= min(stop_time, 1.0)
    acc_ax.plot(t[wide] * 1e3, column(reference, "carBody.acceleration")[wide], color="k", lw=1.4, label="monolithic")
    for step, colour in zip(steps, colours):
        result = runs.get(("fmpy", "fixed", step))
        if result is not None:
            acc_ax.plot(t[wide] * 1e3, held(reference, result, "carBody.acceleration")[wide], color=colour, lw=0.8,
                        label=f"H = {step * 1e3:g} ms")
    acc_ax.set_xlim(0, min(stop_time, 1.0) * 1e3)
    acc_ax.set_xlabel("time [ms]")
    acc_ax.set_ylabel("car body acc. [m/s²]")
    acc_ax.set_title("(b) car body acceleration (centre, downward +), first second", loc="left", fontsize=10)
    acc_ax.legend(fontsize=8, ncol=5)
    acc_ax.grid(True, lw=0.4, alpha=0.6)
    markers = {"fmpy": "o", "libcosim": "s", "ecos": "^"}
    for host in ["fmpy", "libcosim", "ecos"]:
        for algorithm in ["fixed", "ecco"]:
            pts = [(s, r) for h, a, s, r, *_ in rows if h == host and a == algorithm and np.isfinite(r) and r > 0]
            if pts:
                xs, ys = zip(*pts)
                error_ax.loglog(np.array(xs) * 1e3, 100 * np.array(ys) / Q, marker=markers[host],
                                ls="-" if algorithm == "fixed" else ":", label=f"{host} {algorithm}")
    error_ax.set_xlabel("communication step H [ms]")
    error_ax.set_ylabel("rms contact-force error [% of Q]")
    error_ax.set_title("(c) coupling error against H", loc="left", fontsize=10)
    error_ax.grid(True, which="both", lw=0.4, alpha=0.6)
    error_ax.legend(fontsize=8)
    labels = [f"{h} {a} {s * 1e3:g} ms" + ("" if ok == "yes" else " (unstable)") for h, a, s, _, _, _, ok, _ in rows]
    walls = [w for *_, w in rows]
    wall_ax.barh(range(len(rows)), walls, color="tab:gray")
    wall_ax.set_yticks(range(len(rows)), labels, fontsize=6.5)
    wall_ax.invert_yaxis()
    wall_ax.set_xlabel(f"wall time for {stop_time:g} s simulated [s]")
    wall_ax.set_title("(d) wall time of each run", loc="left", fontsize=10)
    fig.suptitle(f"The coach on the track at {CASE['speed']:g} m/s, German high interference (seed {CASE['seed']}), "
                 f"the paper's flat on wheel 1: monolithic against co-simulated", fontsize=11)
    path = out / "cosim.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"wrote {path}")


if __name__ == "__main__":
    sys.exit(main())
