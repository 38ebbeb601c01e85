#!/usr/bin/python3
"""Draw the paper's Fig. 2 from fracdem runs: the heights of the four particles' centres over time
above the plate, one panel per alpha (binary contacts at low alpha, the first particle meeting the
plate more than once; a cluster resting on the plate from alpha of about 0.4 up).

    /usr/bin/python3 examples/paper/plot_fig2.py OUT.png DIR_A0.012 DIR_A0.1 ...
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def trajectories(folder):
    t, x = {}, {}
    with open(os.path.join(folder, "trajectory.csv")) as f:
        for row in csv.DictReader(f):
            i = int(row["id"])
            t.setdefault(i, []).append(float(row["t"]))
            x.setdefault(i, []).append(float(row["x"]))
    return t, x


def main():
    out, folders = sys.argv[1], sys.argv[2:]
    cols = 2
    rows = (len(folders) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(10, 2.6 * rows), sharex=True, sharey=True, squeeze=False)
    for ax, folder in zip(axes.flat, folders):
        alpha = folder.rstrip("/").split("-a")[-1]
        t, x = trajectories(folder)
        for i in sorted(t):
            ax.plot(t[i], [1e3 * v for v in x[i]], lw=1.0, label=f"particle {i + 1}")
        ax.axhline(1.4, color="k", lw=0.6, ls=":")
        ax.set_title(f"alpha = {alpha}", fontsize=9)
        ax.set_ylim(0, 45)
        # the collisions, magnified
        inset = ax.inset_axes([0.60, 0.42, 0.36, 0.52])
        for i in sorted(t):
            inset.plot(t[i], [1e3 * v for v in x[i]], lw=0.8)
        inset.axhline(1.4, color="k", lw=0.5, ls=":")
        inset.set_xlim(0.136, 0.152)
        inset.set_ylim(1.0, 11.0)
        inset.tick_params(labelsize=6)
    for ax in axes[:, 0]:
        ax.set_ylabel("centre height (mm)")
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    axes.flat[0].legend(fontsize=7, loc="upper left")
    fig.suptitle("four particles falling on a plate (the paper's Fig. 2); the dotted line: touching the plate",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"plot_fig2: wrote {out}")


if __name__ == "__main__":
    main()
