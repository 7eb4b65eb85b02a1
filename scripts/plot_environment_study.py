#!/usr/bin/python3
"""Plot of `swarmprop study environment --output DIR` (docs/environment_study.md).

Usage: /usr/bin/python3 scripts/plot_environment_study.py DIR

Reads DIR/differences.csv and writes DIR/environment.png: one panel per
object kind, the position difference to the full model against time for each
force removed (median solid, 90th percentile dashed, log scale), and the
integrator's own error (full model at half the step) as the floor.
Needs Debian's python3-matplotlib; the python3 first on PATH may not have it,
hence /usr/bin/python3.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

FORCES = ["geopotential", "drag", "srp", "third-bodies", "integrator"]
LABELS = {
    "geopotential": "no geopotential",
    "drag": "no drag",
    "srp": "no solar radiation pressure",
    "third-bodies": "no Moon and Sun",
    "integrator": "integrator (half step)",
}
COLOURS = {"geopotential": "C0", "drag": "C1", "srp": "C2", "third-bodies": "C3", "integrator": "0.5"}


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    directory = sys.argv[1]
    with open(os.path.join(directory, "differences.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    kinds = list(dict.fromkeys(r["kind"] for r in rows))
    fig, axes = plt.subplots(1, len(kinds), figsize=(5.2 * len(kinds), 4.6), sharey=True, squeeze=False)
    for ax, kind in zip(axes[0], kinds):
        for force in FORCES:
            series = [r for r in rows if r["kind"] == kind and r["force"] == force and r["median_m"] != ""]
            # Exact zeros (t = 0; a force that does not act on the kind, such
            # as drag in GEO) have no place on a log scale: left out, and the
            # legend says so.
            series = [r for r in series if float(r["t_s"]) > 0 and float(r["median_m"]) > 0]
            label = LABELS[force]
            if not series:
                ax.plot([], [], color=COLOURS[force], label=label + ": 0 (not drawn)")
                continue
            hours = [float(r["t_s"]) / 3600.0 for r in series]
            median = [float(r["median_m"]) for r in series]
            p90 = [float(r["p90_m"]) for r in series]
            ax.plot(hours, median, color=COLOURS[force], label=label)
            ax.plot(hours, p90, color=COLOURS[force], linestyle="--", linewidth=0.8)
        objects = max(int(r["objects"]) for r in rows if r["kind"] == kind)
        ax.set_title(f"{kind} ({objects} objects)")
        ax.set_yscale("log")
        ax.set_xlabel("time (h)")
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=7, loc="lower right", title="solid: median, dashed: 90th pct.", title_fontsize=7)
    axes[0][0].set_ylabel("position difference to the full model (m)")
    fig.suptitle("One day with and without each force (swarmprop study environment)")
    fig.tight_layout()
    out = os.path.join(directory, "environment.png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
