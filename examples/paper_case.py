"""The paper's Fig. 4 through WheelRail.fmu: the paper case run with fmpy for both track models.

    .venv/bin/python examples/paper_case.py [--fmu PATH] [--out DIR] [--stop-time S]
                                            [--supports N] [--no-plot]

(`scripts/paper-case.sh` builds the FMU and the venv, then runs this.) The case is the FMU's
defaults (SPEC §3: 18 m/s, 61.13 kN static load, a rounded flat 0.2 mm deep and 25 mm long whose
leading edge reaches the contact at s0 = 0.1 m, stationary contact at mid-span, Δt = 0.1 ms),
once on the discrete FE track (`track.model` = 1) and once on the continuous analytical track
(`track.model` = 2). fmpy's `output_interval` is the communication step, and only the end of each
step is recorded, so it is set to the internal step Δt: every Newmark step is written and the
printed extremes are those of the solution, not of a coarser sampling.

The FE track is the FMU's default (`--supports N` sets `track.supportCount`): 16 supports (9.6 m)
and, beyond each end, `track.absorbingBays` = 12 absorbing supports whose pad and ballast damping
ramps up towards the end, with rail dashpots, so the impact's bending waves (about 1 kHz,
~2.7 km/s group velocity) leave the track instead of coming back to the wheel from its ends.
`cargo run --release --example reflections` measures it over 0.16 s (two impacts) at Δt = 0.1 ms:
this track follows a 200-support one to 2.4 kN, where plain free ends (`track.absorbingBays` = 0)
differ by up to 75 kN (with free ends the waves are back 2 ms after the peak, and a spurious
second impact of 137 kN comes at 11.3 ms). Here, over 25 ms, `--supports 200` changes the contact
force by at most 2.2 kN (3.7 % of Q, at 17.4 ms) and leaves the printed peak and minimum as they
are. (This script used to run a 100-support track with free ends instead, for the same extremes
but ~3.5 s of modal basis build per run.)

Writes DIR/paper-case.csv (SI units: time [s], then contact force [N], wheel displacement [m] and
rail displacement [m] under the wheel for each model, displacements downward positive from the
unloaded touching position) and DIR/paper-case.png (the three panels of Fig. 4 in kN, mm, ms), and
prints the peak and minimum contact force of each model.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

REPO = Path(__file__).resolve().parents[1]
DEFAULT_FMU = REPO / "target" / "fmu" / "WheelRail.fmu"
OUTPUTS = ("contactForce", "wheelDisplacement", "railDisplacement")
MODELS = (  # (track.model value, key in the CSV, label in the figure and the printout)
    (1, "FE", "FE (discrete supports)"),
    (2, "analytical", "analytical (continuous support)"),
)


def start_value(model_description, name: str) -> float:
    """The FMU's start value of `name` (its default), as a float."""
    variable = next(v for v in model_description.modelVariables if v.name == name)
    return float(variable.start)


def simulate(fmu: str, track_model: int, stop_time: float, supports: int | None, time_step: float):
    """One run of the paper case on `track_model`, every internal step recorded; `supports` sets
    the FE track's `track.supportCount` (None: the FMU's default)."""
    start_values = {"track.model": track_model}
    if track_model == 1 and supports is not None:
        start_values["track.supportCount"] = supports
    return simulate_fmu(
        fmu,
        stop_time=stop_time,
        output_interval=time_step,
        start_values=start_values,
        output=list(OUTPUTS) + ["contactLost"],
    )


def write_csv(path: Path, time: np.ndarray, runs: dict) -> None:
    columns = ["time"] + [f"{name}.{key}" for _, key, _ in MODELS for name in OUTPUTS]
    data = [time] + [runs[key][name] for _, key, _ in MODELS for name in OUTPUTS]
    tmp = path.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(columns)
        for row in zip(*data):
            writer.writerow([repr(float(x)) for x in row])
    tmp.replace(path)


def plot(path: Path, time: np.ndarray, runs: dict, flat_span: tuple, case: dict) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    load, speed, depth, length, track = (case[k] for k in ("load", "speed", "depth", "length", "track"))
    ms = time * 1e3
    fig, axes = plt.subplots(3, 1, figsize=(8, 10), sharex=True, constrained_layout=True,
                             gridspec_kw=dict(height_ratios=(1.4, 1, 1)))
    panels = (
        ("contactForce", 1e-3, "(a) vertical contact force", "contact force [kN]"),
        ("wheelDisplacement", 1e3, "(b) wheel displacement", "wheel displacement [mm]\n(downward +)"),
        ("railDisplacement", 1e3, "(c) rail displacement under the wheel", "rail displacement [mm]\n(downward +)"),
    )
    styles = {"FE": dict(color="tab:blue", lw=1.4), "analytical": dict(color="tab:orange", lw=1.4, ls="--")}
    for ax, (name, scale, title, ylabel) in zip(axes, panels):
        ax.axvspan(flat_span[0] * 1e3, flat_span[1] * 1e3, color="0.85", zorder=0,
                   label=f"flat passing the contact, s\u2080/v to (s\u2080 + l)/v = "
                         f"{flat_span[0] * 1e3:.2f}\u2013{flat_span[1] * 1e3:.2f} ms")
        for _, key, label in MODELS:
            ax.plot(ms, runs[key][name] * scale, label=label, **styles[key])
        ax.set_title(title, loc="left", fontsize=11)
        ax.set_ylabel(ylabel)
        ax.grid(True, lw=0.4, alpha=0.6)
    # (a): the static load, and a zoom on the impact in the empty upper part of the panel.
    ax = axes[0]
    peak = max(runs[key]["contactForce"].max() for _, key, _ in MODELS) * 1e-3
    ax.set_ylim(0, 1.6 * peak)
    ax.axhline(load * 1e-3, color="0.3", lw=0.8, ls=":")
    ax.annotate(f"static load Q = {load * 1e-3:.1f} kN", (ms[0], load * 1e-3), xytext=(4, 4),
                textcoords="offset points", ha="left", va="bottom", fontsize=9, color="0.3")
    zoom = ax.inset_axes([0.42, 0.40, 0.56, 0.52])  # its title below the top of (a)
    zoom.axvspan(flat_span[0] * 1e3, flat_span[1] * 1e3, color="0.85", zorder=0)
    window = (ms >= flat_span[0] * 1e3 - 0.3) & (ms <= flat_span[1] * 1e3 + 0.9)
    for _, key, label in MODELS:
        force = runs[key]["contactForce"] * 1e-3
        zoom.plot(ms[window], force[window], marker=".", ms=3.5, **styles[key])
        top, low = int(np.argmax(force)), int(np.argmin(force))
        fe = key == "FE"  # FE's labels right of the points, the analytical model's left
        zoom.annotate(f"{force[top]:.1f}", (ms[top], force[top]), xytext=(6, -1) if fe else (-6, 2),
                      textcoords="offset points", ha="left" if fe else "right", va="top" if fe else "bottom",
                      fontsize=7.5, color=styles[key]["color"])
        zoom.annotate(f"{force[low]:.1f}", (ms[low], force[low]), xytext=(4, -4) if fe else (-4, -4),
                      textcoords="offset points", ha="left" if fe else "right", va="top",
                      fontsize=7.5, color=styles[key]["color"])
    zoom.set_ylim(-22, 1.15 * peak)
    zoom.set_title("impact: every 0.1 ms step, peak and minimum in kN", fontsize=8)
    zoom.tick_params(labelsize=7)
    zoom.grid(True, lw=0.4, alpha=0.6)
    zoom.set_xlabel("time [ms]", fontsize=7, labelpad=1)
    zoom.set_ylabel("kN", fontsize=7, labelpad=1)
    axes[-1].set_xlabel("time [ms]")
    axes[-1].set_xlim(ms[0], ms[-1])
    # One legend for all three panels, in the empty lower right of (c).
    axes[-1].legend(loc="lower right", fontsize=9, framealpha=0.95, title="all panels", title_fontsize=8)
    fig.suptitle(
        f"Paper case (Fig. 4): rounded flat {depth * 1e3:g} mm \u00d7 {length * 1e3:g} mm at {speed:g} m/s, "
        f"Q = {load * 1e-3:.1f} kN\nstationary contact at mid-span\nFE track: {track}",
        fontsize=11,
    )
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=120)
    plt.close(fig)
    tmp.replace(path)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", default=str(DEFAULT_FMU), help="the FMU (default: %(default)s)")
    parser.add_argument("--out", default=str(REPO / "results"), help="output folder (default: %(default)s)")
    parser.add_argument("--stop-time", type=float, default=0.025, help="run length [s] (default: %(default)s)")
    parser.add_argument("--supports", type=int, default=None,
                        help="track.supportCount of the FE track (default: the FMU's, 16)")
    parser.add_argument("--no-plot", action="store_true", help="write the CSV only")
    args = parser.parse_args(argv)

    fmu = args.fmu
    if not Path(fmu).is_file():
        print(f"paper_case.py: {fmu} does not exist: build it with `cargo run --release -p fmu-build`", file=sys.stderr)
        return 2
    md = read_model_description(fmu)
    speed = start_value(md, "speed")
    load = start_value(md, "staticLoad")
    s0 = start_value(md, "flat.startDistance")
    length = start_value(md, "flat.length")
    time_step = start_value(md, "solver.timeStep")
    supports = args.supports if args.supports is not None else int(start_value(md, "track.supportCount"))
    absorbing = int(start_value(md, "track.absorbingBays"))
    track = (f"{supports} supports" + (" (the FMU's default)" if args.supports is None else "")
             + (f" + {absorbing} absorbing supports beyond each end" if absorbing else ", free ends"))
    flat_span = (s0 / speed, (s0 + length) / speed)

    runs, time = {}, None
    for track_model, key, _ in MODELS:
        result = simulate(fmu, track_model, args.stop_time, args.supports, time_step)
        if time is None:
            time = result["time"]
        elif not np.array_equal(time, result["time"]):
            raise RuntimeError("the two runs were recorded at different times")
        runs[key] = {name: np.asarray(result[name], dtype=float) for name in OUTPUTS + ("contactLost",)}

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "paper-case.csv", time, runs)
    if not args.no_plot:
        case = dict(load=load, speed=speed, depth=start_value(md, "flat.depth"), length=length, track=track)
        plot(out / "paper-case.png", time, runs, flat_span, case)

    print(f"paper case: v = {speed:g} m/s, Q = {load:.1f} N, flat at the contact {flat_span[0] * 1e3:.3f}–"
          f"{flat_span[1] * 1e3:.3f} ms, dt = {time_step * 1e3:g} ms, FE track {track}")
    for _, key, label in MODELS:
        force = runs[key]["contactForce"]
        peak, low = int(np.argmax(force)), int(np.argmin(force))
        lost = bool(np.any(runs[key]["contactLost"] > 0.5))
        print(f"  {label:32s} peak contact force {force[peak] / 1e3:7.2f} kN ({force[peak] / load:.2f} Q) at "
              f"{time[peak] * 1e3:5.2f} ms; minimum {force[low] / 1e3:6.2f} kN at {time[low] * 1e3:5.2f} ms; "
              f"contact {'lost' if lost else 'never lost'}")
    written = [out / "paper-case.csv"] + ([] if args.no_plot else [out / "paper-case.png"])
    print("wrote " + ", ".join(str(p) for p in written))
    return 0


if __name__ == "__main__":
    sys.exit(main())
