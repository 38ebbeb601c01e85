#!/usr/bin/python3
"""Draw the paper's Fig. 2 from fracdem runs: particle positions over time above the plate, at
low alpha (binary contacts, the first particle meets the plate more than once) and at alpha = 0.89
(the four cluster and stay on the plate).

    /usr/bin/python3 examples/fig2/plot_fig2.py out/fig2 out/fig2-cohesive docs/img/fig2.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def trajectories(folder):
    t, x = {}, {}
    with open(f"{folder}/trajectory.csv") as f:
        for row in csv.DictReader(f):
            i = int(row["id"])
            t.setdefault(i, []).append(float(row["t"]))
            x.setdefault(i, []).append(float(row["x"]))
    return t, x


def main():
    low, high, out = sys.argv[1:4]
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for ax, folder, label in ((axes[0], low, "alpha = 0.1"), (axes[1], high, "alpha = 0.89")):
        t, x = trajectories(folder)
        for i in sorted(t):
            ax.plot(t[i], [1e3 * v for v in x[i]], lw=1.2, label=f"particle {i + 1}")
        ax.axhline(1.4, color="k", lw=0.8, ls=":")
        ax.set_ylabel("height of the centre (mm)")
        ax.set_title(f"four particles falling on a plate, fractional law, {label}", fontsize=10)
        ax.set_ylim(0, 45)
        # the collisions, magnified
        inset = ax.inset_axes([0.56, 0.5, 0.3, 0.45])
        for i in sorted(t):
            inset.plot(t[i], [1e3 * v for v in x[i]], lw=1.0)
        inset.axhline(1.4, color="k", lw=0.6, ls=":")
        inset.set_xlim(0.136, 0.152)
        inset.set_ylim(1.0, 11.0)
        inset.tick_params(labelsize=7)
    axes[0].legend(fontsize=8, loc="upper left")
    axes[1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
