"""The figure of docs/complete-track.md: a one-sided flat on the complete track.

    cargo run --release --example complete_track      # writes results/complete-track-flat.csv
    .venv/bin/python examples/complete_track_plot.py [--csv results/complete-track-flat.csv]
        [--out docs/complete-track-flat.png]

Two panels from the CSV of examples/complete_track.rs (the paper's flat on wheelset 1's left
wheel, the right wheel round, 18 m/s, stationary contact, Δt = 0.1 ms): (a) the flat wheel's
contact force for the four tracks (bi-block with the defaults, without the tie bar, the
decoupled reference, monoblock) and the paper's half track, 4-20 ms; (b) the other wheel's
F − Q, 4-30 ms. Every number written on the figure is read from the CSV.

Needs matplotlib and numpy (the venv of scripts/venv.sh).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
Q = 61_128.6  # the paper's static wheel load [N] (Inputs::default)
CASES = (  # (CSV key, label, style)
    ("biblock", "(a) bi-block, defaults", dict(color="C0", lw=1.6)),
    ("no_tie_bar", "(b) bi-block, no tie bar", dict(color="C1", lw=1.2, ls="--")),
    ("decoupled", "(c) decoupled: $k_t=0$, $I=mb^2$, $a=b$", dict(color="0.45", lw=1.0)),
    ("monoblock", "(d) monoblock", dict(color="C3", lw=1.2)),
)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--csv", type=Path, default=REPO / "results" / "complete-track-flat.csv")
    parser.add_argument("--out", type=Path, default=REPO / "docs" / "complete-track-flat.png")
    args = parser.parse_args()

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = np.genfromtxt(args.csv, delimiter=",", names=True)
    ms = data["time_s"] * 1e3
    fig, (flat_ax, other_ax) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)

    half = data["half_track_N"]
    i = int(np.argmax(half))
    flat_ax.plot(ms, half / 1e3, color="k", lw=3.0, alpha=0.18,
                 label=f"half track (paper): peak {half[i] / 1e3:.2f} kN at {ms[i]:.2f} ms")
    for key, label, style in CASES:
        f = data[f"{key}_flat_N"]
        i = int(np.argmax(f))
        flat_ax.plot(ms, f / 1e3, label=f"{label}: {f[i] / 1e3:.2f} kN", **style)
    flat_ax.axhline(Q / 1e3, color="0.7", lw=0.6)
    flat_ax.set(xlabel="time [ms]", ylabel="contact force [kN]", xlim=(4, 20), ylim=(-5, 185),
                title="flat wheel (left, 0.2 mm × 25 mm flat)")
    flat_ax.legend(fontsize=7.5, loc="upper right")

    for key, label, style in CASES:
        d = data[f"{key}_other_N"] - Q
        i = int(np.argmax(np.abs(d)))
        size = f"{abs(d[i]):.0f} N at {ms[i]:.1f} ms" if abs(d[i]) >= 1.0 else "< 1 N (exact decoupling)"
        other_ax.plot(ms, d, label=f"{label}: max |F−Q| {size}", **style)  # the CSV keeps µN
    other_ax.axhline(0.0, color="0.7", lw=0.6)
    top = float(max(np.max(np.abs(data[f"{key}_other_N"] - Q)) for key, _, _ in CASES))
    other_ax.set(xlabel="time [ms]", ylabel="F − Q [N]", xlim=(4, ms[-1]), ylim=(-1.0 * top, 2.0 * top),
                 title="other wheel of the wheelset (right, round)")
    other_ax.legend(fontsize=7.5, loc="upper right")
    fig.suptitle("One-sided flat at 18 m/s, one wheelset, stationary contact, Δt = 0.1 ms", fontsize=10)

    tmp = args.out.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    tmp.replace(args.out)
    size = args.out.stat().st_size
    print(f"wrote {args.out.relative_to(REPO) if args.out.is_relative_to(REPO) else args.out} ({size / 1e3:.0f} kB)")


if __name__ == "__main__":
    main()
