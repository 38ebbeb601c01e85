#!/usr/bin/python3
"""The paper's Fig. 2 run and drawn from Python: four particles falling onto a plate in 1-D.

For each fractional order alpha the scenario examples/paper/fig2-a<alpha>.yaml is stepped from
Python (no output files); a callback records the time and the four centres' heights, followed by
particle id, and the heights are drawn against time, one panel per alpha, as
examples/paper/plot_fig2.py draws them from the CLI's trajectory.csv. At low alpha the contacts
are binary and the first particle meets the plate more than once; from alpha of about 0.4 up the
particles gather into a cluster resting on the plate.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig2.py             # all six alphas
    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig2.py 0.1 0.7 -o out.png

Each alpha is 150000 steps (0.3 s at dt = 2e-6 s), well under a second: about 3 s for all six.
"""
import argparse
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import fracdem

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIOS = os.path.join(HERE, "..", "paper")
ALPHAS = ["0.012", "0.1", "0.3", "0.5", "0.7", "0.89"]
RADIUS_MM = 1.4


def heights(alpha, every=10):
    """(t, x, ids): the times (s), the four centres' heights (m), one row per recorded step and one
    column per particle, and those particles' ids."""
    sim = fracdem.Simulation(os.path.join(SCENARIOS, f"fig2-a{alpha}.yaml"))
    ids = np.array(sim.ids)  # a copy: a view goes stale when the engine reorders its rows, an id does not
    t, x = [sim.time], [sim.get_positions(ids)[:, 0]]

    def record(s):
        t.append(s.time)
        x.append(s.get_positions(ids)[:, 0])  # by id, so each column stays one particle

    sim.run(callback=record, every=every)
    return np.array(t), np.array(x), ids


def draw(results, out):
    cols = 2
    rows = (len(results) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(10, 2.6 * rows), sharex=True, sharey=True, squeeze=False)
    for ax, (alpha, (t, x, ids)) in zip(axes.flat, results.items()):
        inset = ax.inset_axes([0.60, 0.42, 0.36, 0.52])  # the collisions, magnified
        for k, i in enumerate(ids):
            ax.plot(t, 1e3 * x[:, k], lw=1.0, label=f"particle {i + 1}")
            inset.plot(t, 1e3 * x[:, k], lw=0.8)
        for a in (ax, inset):
            a.axhline(RADIUS_MM, color="k", lw=0.6, ls=":")  # a centre one radius up touches the plate
        ax.set_title(f"alpha = {alpha}", fontsize=9)
        ax.set_ylim(0, 45)
        inset.set_xlim(0.136, 0.152)
        inset.set_ylim(1.0, 11.0)
        inset.tick_params(labelsize=6)
    for ax in axes.flat[len(results):]:
        ax.set_visible(False)
    for ax in axes[:, 0]:
        ax.set_ylabel("centre height (mm)")
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
        ax.xaxis.set_tick_params(labelbottom=True)
    axes.flat[0].legend(fontsize=7, loc="upper left")
    fig.suptitle("four particles falling on a plate (the paper's Fig. 2); the dotted line: touching the plate",
                 fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("alphas", nargs="*", default=ALPHAS, help=f"which alphas (of {' '.join(ALPHAS)})")
    p.add_argument("-o", "--output", default=os.path.join("out", "python", "fig2.png"),
                   help="the PNG to write (default out/python/fig2.png)")
    args = p.parse_args()
    unknown = [a for a in args.alphas if a not in ALPHAS]
    if unknown:
        sys.exit(f"fig2.py: no scenario for alpha {', '.join(unknown)} (there are {' '.join(ALPHAS)})")

    results = {}
    for alpha in args.alphas:
        start = time.perf_counter()
        results[alpha] = heights(alpha)
        print(f"alpha = {alpha}: {time.perf_counter() - start:.1f} s")
    draw(results, args.output)
    print(f"fig2.py: wrote {args.output}")


if __name__ == "__main__":
    main()
