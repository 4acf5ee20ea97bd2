"""The coupling study (SPEC §10): the coach at 30 m/s over German high-interference track (seed 1),
monolithic against co-simulated, for every host, coupling and communication step H.

    .venv/bin/python examples/cosim_study.py [--stop-time 3] [--steps 1e-4,2e-4,5e-4,1e-3,2e-3,5e-3,1e-2]
        [--hosts fmpy,libcosim,ecos] [--ecco 1e-4,1e-3] [--cases A,B] [--out docs] [--keep-csv DIR]

Two cases:

- A: no flat, the FMUs' solver.timeStep (0.1 ms): the coupling's own error on a smooth excitation;
- B: the paper's flat (0.2 mm × 25 mm) on wheel 1, at solver.timeStep = 50 µs, a step that fits
  the flat at 30 m/s (≤ 69.4 µs: 12 steps across it); the communication steps are multiples of it.

For each case: the monolithic reference (WheelRail4.fmu with vehicle.model = 2, the same
solver.timeStep, a row every 0.1 ms), then examples/cosim.py once per run in its own process:
every host (fmpy, libcosim fixed step, ecos) with the coupling `plain` (Jacobi, the suspension
force held) and `jacobian` (Vehicle's interface Jacobian read from the track's directional
derivatives), fmpy also `jacobian` with the bogie input derivatives (`--input-derivatives`) and
`jacobian` in Gauss–Seidel order (`--master gauss-seidel`: Vehicle first, then the track with
its new bogie motion), every host also `jacobian` with WheelRail4's own input extrapolation
(`--input-extrapolation`: coupling.extrapolateInputs, the bogie points carried through each step
by the free bogie frames' accelerance), at every H; and libcosim's ECCO (jacobian) from the --ecco steps. Each
run is compared with the reference at its own communication points (ECCO's points interpolated in it): rms over the four
contact forces [% of Q], the largest error [N], bounded or not (a failed run, or forces beyond
20 Q, is unstable), and the run's wall time (cosim.py's, start-up included; runs one at a time).
The default, 3 s, took 264 s on a 2-core machine at load average 4.6–5.2.

Writes results/cosim-study.csv, the table as Markdown on stdout, and docs/cosim.png: the rms
error against H (log–log), one line per host and coupling (dashed: with the input extrapolation;
dotted: ECCO), case A and case B; and wheel 1's contact force at H = 2 ms, every fmpy variant
against the monolithic run, around the flat's second impact (case B). Needs the FMUs (`cargo run --release -p fmu-build`), fmpy, libcosimpy,
ecospy, numpy and matplotlib (the venv of scripts/venv.sh).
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
COMMON = dict(speed=30.0, spectrum="germanHigh", seed=1)
CASES = {
    "A": dict(flat_depth=0.0, solver_time_step=1e-4, label="A: no flat, Δt = 0.1 ms"),
    "B": dict(flat_depth=0.2e-3, solver_time_step=5e-5, label="B: the paper's flat on wheel 1, Δt = 50 µs"),
}
UNSTABLE = 20.0 * Q
WINDOW = (0.080, 0.125)  # the flat's second impact on wheel 1 at 30 m/s (a wheel revolution after the first) [s]
# (host, algorithm, coupling, input derivatives, input extrapolation); algorithm "gauss-seidel" is the fmpy
# master's --master gauss-seidel; input extrapolation is WheelRail4's coupling.extrapolateInputs (--input-extrapolation)
VARIANTS = [("fmpy", "fixed", "plain", False, False), ("fmpy", "fixed", "jacobian", False, False),
            ("fmpy", "fixed", "jacobian", True, False), ("fmpy", "gauss-seidel", "jacobian", False, False),
            ("fmpy", "fixed", "jacobian", False, True),
            ("libcosim", "fixed", "plain", False, False), ("libcosim", "fixed", "jacobian", False, False),
            ("libcosim", "fixed", "jacobian", False, True),
            ("ecos", "fixed", "plain", False, False), ("ecos", "fixed", "jacobian", False, False),
            ("ecos", "fixed", "jacobian", False, True)]


def variant_name(host: str, algorithm: str, coupling: str, derivatives: bool, extrapolation: bool = False) -> str:
    name = host + {"ecco": " ECCO", "gauss-seidel": " Gauss–Seidel"}.get(algorithm, "") + " " + coupling
    return name + (" + input derivatives" if derivatives else "") + (" + input extrapolation" if extrapolation else "")


def run(case: str, host: str, algorithm: str, coupling: str, derivatives: bool, extrapolation: bool, step: float,
        stop_time: float, work: Path, fmu_dir: str | None) -> tuple[np.ndarray | None, float, str]:
    """One run of cosim.py: (result or None when it failed, wall time [s], the last stderr line)."""
    c = CASES[case]
    output = work / f"{case}-{host}-{algorithm}-{coupling}-{int(derivatives)}{int(extrapolation)}-{step:g}.csv"
    order = ["--master", "gauss-seidel"] if algorithm == "gauss-seidel" else ["--algorithm", algorithm]
    args = [sys.executable, str(COSIM), "--host", host, *order, "--coupling", coupling, "--step", repr(step),
            "--stop-time", repr(stop_time), "--speed", repr(COMMON["speed"]), "--spectrum", COMMON["spectrum"],
            "--seed", str(COMMON["seed"]), "--flat-depth", repr(c["flat_depth"]),
            "--solver-time-step", repr(c["solver_time_step"]), "--output", str(output)]
    if derivatives:
        args.append("--input-derivatives")
    if extrapolation:
        args.append("--input-extrapolation")
    if fmu_dir:
        args += ["--fmu-dir", fmu_dir]
    start = time.perf_counter()
    done = subprocess.run(args, capture_output=True, text=True)
    wall = time.perf_counter() - start
    last = (done.stderr.strip().splitlines() or [""])[-1]
    if "wall time" in last:
        wall = float(last.split("wall time")[1].split()[0])
    if done.returncode != 0 or not output.exists():
        return None, wall, last
    data = np.loadtxt(output, delimiter=",", skiprows=1, ndmin=2)
    return data, wall, last


def errors(reference: np.ndarray, result: np.ndarray) -> tuple[float, float]:
    """At the run's communication points: rms and largest contact-force error over the four wheels [N]."""
    difference = np.concatenate([result[:, 1 + k] - np.interp(result[:, 0], reference[:, 0], reference[:, 1 + k]) for k in range(4)])
    return float(np.sqrt(np.mean(difference ** 2))), float(np.max(np.abs(difference)))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--stop-time", type=float, default=3.0)
    parser.add_argument("--steps", default="1e-4,2e-4,5e-4,1e-3,2e-3,5e-3,1e-2")
    parser.add_argument("--hosts", default="fmpy,libcosim,ecos")
    parser.add_argument("--ecco", default="1e-4,1e-3", help="libcosim's ECCO (jacobian) starting from these H (comma-separated; empty: none)")
    parser.add_argument("--cases", default="A,B")
    parser.add_argument("--fmu-dir", help="cosim.py's --fmu-dir (default target/fmu)")
    parser.add_argument("--out", default=str(REPO / "docs"))
    parser.add_argument("--table", default=str(REPO / "results" / "cosim-study.csv"))
    parser.add_argument("--keep-csv", metavar="DIR")
    args = parser.parse_args(argv)
    steps = [float(s) for s in args.steps.split(",") if s]
    hosts = [h for h in args.hosts.split(",") if h]
    cases = [c for c in args.cases.split(",") if c]
    rows = []  # case, name, host, algorithm, coupling, derivatives, H, rms, worst, bounded, wall, extrapolation
    runs = {}
    references = {}
    began = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(args.keep_csv) if args.keep_csv else Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        for case in cases:
            reference, wall, last = run(case, "monolithic", "fixed", "plain", False, False, 1e-4, args.stop_time, work, args.fmu_dir)
            if reference is None:
                sys.exit(f"cosim_study.py: the monolithic run of case {case} failed: {last}")
            references[case] = reference
            rows.append((case, "monolithic", "monolithic", "fixed", "-", False, 1e-4, 0.0, 0.0, "reference", wall, False))
            plan = [(v, s) for v in VARIANTS if v[0] in hosts for s in steps]
            plan += [(("libcosim", "ecco", "jacobian", False, False), float(s)) for s in args.ecco.split(",") if s and "libcosim" in hosts]
            for (host, algorithm, coupling, derivatives, extrapolation), step in plan:
                result, wall, last = run(case, host, algorithm, coupling, derivatives, extrapolation, step, args.stop_time, work,
                                         args.fmu_dir)
                name = variant_name(host, algorithm, coupling, derivatives, extrapolation)
                bounded = result is not None and len(result) > 0 and bool(np.all(np.isfinite(result[:, 1:5])))
                bounded = bounded and float(np.max(np.abs(result[:, 1:5]))) < UNSTABLE
                if not bounded:
                    why = "no (run failed)" if result is None else "no (forces beyond 20 Q)"
                    rows.append((case, name, host, algorithm, coupling, derivatives, step, float("nan"), float("nan"), why, wall,
                                 extrapolation))
                    print(f"case {case}: {name} H = {step * 1e3:g} ms: unstable; {last[-120:]}", file=sys.stderr)
                    continue
                rms, worst = errors(reference, result)
                rows.append((case, name, host, algorithm, coupling, derivatives, step, rms, worst, "yes", wall, extrapolation))
                runs[(case, name, step)] = result
                print(f"case {case}: {name} H = {step * 1e3:g} ms: {100 * rms / Q:.3f} % of Q rms, wall {wall:.2f} s", file=sys.stderr)
        table = Path(args.table)
        table.parent.mkdir(parents=True, exist_ok=True)
        with open(table, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["case", "host", "algorithm", "coupling", "input_derivatives", "input_extrapolation", "H_s", "force_rms_N",
                        "force_rms_percent_Q", "force_max_N", "bounded", "wall_s"])
            for case, name, host, algorithm, coupling, derivatives, step, rms, worst, ok, wall, extrapolation in rows:
                w.writerow([case, host, algorithm, coupling, int(derivatives), int(extrapolation), f"{step:g}", f"{rms:.3f}",
                            f"{100 * rms / Q:.4f}", f"{worst:.2f}", ok, f"{wall:.2f}"])
        print(f"# {args.stop_time:g} s at {COMMON['speed']:g} m/s, {COMMON['spectrum']} seed {COMMON['seed']}; "
              f"error at each run's communication points against the monolithic run, % of Q = {Q:g} N rms over the four wheels (largest in kN)")
        for case in cases:
            print(f"\ncase {CASES[case]['label']}\n")
            names = [n for n in dict.fromkeys(r[1] for r in rows if r[0] == case and r[1] != "monolithic")]
            case_steps = sorted({r[6] for r in rows if r[0] == case and r[1] != "monolithic"})
            print("| H | " + " | ".join(names) + " |")
            print("|---|" + "---|" * len(names))
            for step in case_steps:
                cells = []
                for n in names:
                    found = [r for r in rows if r[0] == case and r[1] == n and r[6] == step]
                    if not found:
                        cells.append("")
                    elif found[0][9] != "yes":
                        cells.append("unstable")
                    else:
                        cells.append(f"{100 * found[0][7] / Q:.3g} % ({found[0][8] * 1e-3:.3g})")
                print(f"| {step * 1e3:g} ms | " + " | ".join(cells) + " |")
            print("\nwall time [s]:\n")
            print("| H | monolithic | " + " | ".join(names) + " |")
            print("|---|---|" + "---|" * len(names))
            mono = next(r[10] for r in rows if r[0] == case and r[1] == "monolithic")
            for step in case_steps:
                cells = []
                for n in names:
                    found = [r for r in rows if r[0] == case and r[1] == n and r[6] == step]
                    cells.append(f"{found[0][10]:.2f}" if found else "")
                print(f"| {step * 1e3:g} ms | {mono:.2f} (0.1 ms) | " + " | ".join(cells) + " |")
        print(f"\nwrote {table}; the study took {time.perf_counter() - began:.0f} s")
        figure(references, runs, rows, cases, Path(args.out), args.stop_time)
    return 0


def figure(references, runs, rows, cases, out: Path, stop_time: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    fig = plt.figure(figsize=(12, 9), constrained_layout=True)
    grid = fig.add_gridspec(2, 2)
    styles = {"fmpy": ("o", 9), "libcosim": ("s", 6), "ecos": ("^", 4), "libcosim ECCO": ("D", 5)}
    colours = {"plain": "tab:red", "jacobian": "tab:blue", "jacobian + input derivatives": "tab:green", "Gauss–Seidel jacobian": "tab:purple",
               "jacobian + input extrapolation": "tab:orange"}
    for k, case in enumerate(cases[:2]):
        ax = fig.add_subplot(grid[0, k])
        for name in dict.fromkeys(r[1] for r in rows if r[0] == case and r[1] != "monolithic"):
            pts = [(r[6], r[7]) for r in rows if r[0] == case and r[1] == name and r[9] == "yes" and r[7] > 0]
            bad = [r[6] for r in rows if r[0] == case and r[1] == name and r[9] != "yes"]
            host = "libcosim ECCO" if "ECCO" in name else name.split()[0]
            coupling = name.split(" ", 2 if "ECCO" in name else 1)[-1]
            marker, size = styles[host]
            colour = colours.get(coupling, "k")
            if pts:
                xs, ys = zip(*pts)
                ax.loglog(np.array(xs) * 1e3, 100 * np.array(ys) / Q, marker=marker, ms=size, mfc="none", color=colour,
                          ls=":" if "ECCO" in name else "--" if "extrapolation" in name else "-", lw=1.0, label=name)
            if bad:
                ax.scatter(np.array(bad) * 1e3, [150.0] * len(bad), marker="x", color=colour, s=30)
        ax.axhline(150.0, color="0.6", lw=0.5)
        ax.text(0.1, 165.0, "× unstable", fontsize=7, color="0.4")
        ax.set_xlabel("communication step H [ms]")
        ax.set_ylabel("rms contact-force error [% of Q]")
        ax.set_title(f"({'ab'[k]}) case {CASES[case]['label']}", loc="left", fontsize=10)
        ax.grid(True, which="both", lw=0.4, alpha=0.6)
        ax.legend(fontsize=7)
    case = "B" if "B" in cases else cases[0]
    ax = fig.add_subplot(grid[1, :])
    reference = references[case]
    t = reference[:, 0]
    window = (t >= WINDOW[0]) & (t <= WINDOW[1])
    ax.plot(t[window] * 1e3, reference[window, 1] * 1e-3, color="k", lw=1.6, label="monolithic (every 0.1 ms)")
    for name, colour in (("fmpy plain", "tab:red"), ("fmpy jacobian", "tab:blue"), ("fmpy jacobian + input derivatives", "tab:green"),
                         ("fmpy Gauss–Seidel jacobian", "tab:purple"), ("fmpy jacobian + input extrapolation", "tab:orange")):
        result = runs.get((case, name, 2e-3))
        if result is None:
            continue
        inside = (result[:, 0] >= WINDOW[0]) & (result[:, 0] <= WINDOW[1])
        ax.plot(result[inside, 0] * 1e3, result[inside, 1] * 1e-3, color=colour, marker="o", ms=3.5, lw=0.9, label=f"{name}, H = 2 ms")
    ax.set_xlabel("time [ms]")
    ax.set_ylabel("wheel 1 contact force [kN]")
    ax.set_title(f"(c) case {CASES[case]['label']}: wheel 1 at the flat's second impact, H = 2 ms "
                 "(co-simulations: values at their communication points)", loc="left", fontsize=10)
    ax.grid(True, lw=0.4, alpha=0.6)
    ax.legend(fontsize=8)
    fig.suptitle(f"The coach on the track at {COMMON['speed']:g} m/s, German high interference (seed {COMMON['seed']}), "
                 f"{stop_time:g} s: co-simulated against monolithic", fontsize=11)
    path = out / "cosim.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"wrote {path}")


if __name__ == "__main__":
    sys.exit(main())
