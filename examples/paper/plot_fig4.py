#!/usr/bin/python3
"""Draw the paper's Fig. 4 from fracdem runs: the box at the last frame (t = 6 s) for each alpha,
particles coloured by contact cluster (grey: alone), and the number of contacts and of clusters
against time (energy.csv).

    /usr/bin/python3 examples/paper/plot_fig4.py OUT.png DIR_A0.1 DIR_A0.7
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import Circle


def last_frame(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "trajectory.csv"))))
    t = rows[-1]["t"]
    frame = {int(r["id"]): (float(r["x"]), float(r["y"])) for r in rows if r["t"] == t}
    groups = [r["members"].split() for r in csv.DictReader(open(os.path.join(folder, "clusters.csv")))
              if r["t"] == t]
    return float(t), frame, [[int(m) for m in g] for g in groups]


def main():
    out, folders = sys.argv[1], sys.argv[2:]
    fig, axes = plt.subplots(1, len(folders) + 1, figsize=(4.4 * (len(folders) + 1), 4.6))
    palette = plt.get_cmap("tab10")
    for ax, folder in zip(axes, folders):
        alpha = folder.rstrip("/").split("-a")[-1]
        t, frame, groups = last_frame(folder)
        colour = {i: "0.75" for i in frame}
        for g, members in enumerate(sorted(groups, key=len, reverse=True)):
            for i in members:
                colour[i] = palette(g % 10)
        for i, (x, y) in frame.items():
            ax.add_patch(Circle((1e3 * x, 1e3 * y), 1.4, color=colour[i], lw=0))
        ax.set_xlim(0, 100), ax.set_ylim(0, 100), ax.set_aspect("equal")
        ax.set_title(f"alpha = {alpha}, t = {t:g} s: {len(groups)} clusters", fontsize=10)
        ax.set_xlabel("x (mm)")
    axes[0].set_ylabel("y (mm)")
    ax = axes[-1]
    for folder, style in zip(folders, ("-", "--")):
        alpha = folder.rstrip("/").split("-a")[-1]
        rows = list(csv.DictReader(open(os.path.join(folder, "energy.csv"))))
        t = [float(r["t"]) for r in rows]
        ax.plot(t, [int(r["contacts"]) for r in rows], "k" + style, lw=1.2, label=f"contacts, alpha = {alpha}")
        ax.plot(t, [int(r["clusters"]) for r in rows], "tab:red", ls=style, lw=1.2, label=f"clusters, alpha = {alpha}")
    ax.set_xlabel("time (s)")
    ax.set_title("contacts and clusters in the box", fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"plot_fig4: wrote {out}")


if __name__ == "__main__":
    main()
