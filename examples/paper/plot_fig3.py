#!/usr/bin/python3
"""Draw the paper's Fig. 3 from fracdem runs: the 2-D trajectories of four particles, thin while a
particle moves alone and thick while it belongs to a contact cluster (the paper's convention), one
panel per alpha.

    /usr/bin/python3 examples/paper/plot_fig3.py OUT.png DIR_A0.012 DIR_A0.5 DIR_A0.91
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import Circle

RADIUS = 0.0014


def run(folder):
    """Per particle id: the frames' (t, x, y), and the set of (t, id) in a cluster."""
    path = {}
    with open(os.path.join(folder, "trajectory.csv")) as f:
        for row in csv.DictReader(f):
            path.setdefault(int(row["id"]), []).append((float(row["t"]), float(row["x"]), float(row["y"])))
    clustered = set()
    with open(os.path.join(folder, "clusters.csv")) as f:
        for row in csv.DictReader(f):
            for m in row["members"].split():
                clustered.add((row["t"], int(m)))
    return path, clustered


def main():
    out, folders = sys.argv[1], sys.argv[2:]
    fig, axes = plt.subplots(1, len(folders), figsize=(4.2 * len(folders), 4.6), sharey=True)
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red"]
    for ax, folder in zip(axes, folders):
        alpha = folder.rstrip("/").split("-a")[-1]
        path, clustered = run(folder)
        times = sorted({p[0] for pts in path.values() for p in pts})
        keys = {t: f"{t:.15g}" for t in times}
        for i, pts in sorted(path.items()):
            c = colours[i % len(colours)]
            ax.add_patch(Circle((1e3 * pts[0][1], 1e3 * pts[0][2]), 1e3 * RADIUS, fill=False, color=c, lw=0.8))
            for (t0, x0, y0), (t1, x1, y1) in zip(pts, pts[1:]):
                together = (keys[t0], i) in clustered and (keys[t1], i) in clustered
                ax.plot([1e3 * x0, 1e3 * x1], [1e3 * y0, 1e3 * y1], color=c, lw=3.0 if together else 0.8,
                        solid_capstyle="butt")
            ax.plot([], [], color=c, lw=1.5, label=f"particle {i + 1}")
        ax.set_title(f"alpha = {alpha}", fontsize=10)
        ax.set_xlabel("x (mm)")
        ax.set_aspect("equal")
        ax.set_xlim(-12, 12)
        ax.set_ylim(-3, 24)
    axes[0].set_ylabel("y (mm)")
    axes[0].legend(fontsize=8, loc="upper left")
    fig.suptitle("particle 1 at 0.6 m/s into three at rest: thin alone, thick in a contact cluster", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"plot_fig3: wrote {out}")


if __name__ == "__main__":
    main()
