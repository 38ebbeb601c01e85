#!/usr/bin/python3
"""A heap poured from a Python loop that stops itself once the heap is tall enough.

The scenario is a Python dict: a 2-D box (a floor and two side walls) under gravity, frictional
spring-dashpot contacts with rolling resistance (so that discs pile up instead of spreading flat),
and no particles at the start. The loop inserts one disc at a random free spot in a narrow funnel
at the top (a spot overlapping a disc still there raises ValueError, and another is drawn), steps
a few milliseconds, and measures the heap: the highest disc top among the discs that are slow and
carried by the floor (not the ones still falling or bouncing). It stops when that height (the
median of the last few checks) reaches the target, lets the heap settle, prints the discs poured
and the time simulated, and draws the heap and its height against time (about 2 s on one core).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/pour_heap.py
    PYTHONPATH=build/python /usr/bin/python3 examples/python/pour_heap.py --target 0.02 -o heap.png
"""
import argparse
import os
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import EllipseCollection

import fracdem


WIDTH = 0.12              # the box, m
FUNNEL = (0.055, 0.065)   # where discs enter, in x, m
DROP = 0.03               # the height they enter at, m
R_MIN, R_MAX = 0.0010, 0.0013
SLOW = 0.05               # m/s: a disc slower than this that the floor carries counts as settled
WINDOW = 10               # checks the heap's height is the median of


def scenario():
    """The box, the laws and the step; particles come from the loop, not from the scenario."""
    return {
        "name": "pour-heap",
        "dimension": 2,
        "time": {"end": 10.0, "step": 1.0e-5},  # the loop decides when to stop; time.end is an upper bound
        "gravity": [0.0, -9.81],
        # the default skin is sized from the particles at the start, and there are none here
        "neighbor": {"skin": 0.2 * R_MAX},
        "domain": {"lower": [0.0, -0.01], "upper": [WIDTH, 0.1]},
        "contact": {"law": "spring-dashpot", "contact_time": 5.0e-4, "restitution": 0.1,
                    "friction": 0.8, "rolling_friction": 0.5},
        # a rough floor, so that the bottom layer stays where it lands
        "interactions": [{"between": ["grain", "floor"], "friction": 0.9, "rolling_friction": 0.8}],
        "materials": {"grain": {"density": 2500.0}},
        "walls": [
            {"name": "floor", "point": [0.0, 0.0], "normal": [0.0, 1.0]},
            {"name": "left", "point": [0.0, 0.0], "normal": [1.0, 0.0]},
            {"name": "right", "point": [WIDTH, 0.0], "normal": [-1.0, 0.0]},
        ],
    }


def pour_one(sim, rng, tries=50):
    """Insert one disc at a random free spot in the funnel; returns its id, or None if all tries overlapped."""
    radius = rng.uniform(R_MIN, R_MAX)
    for _ in range(tries):
        x = rng.uniform(FUNNEL[0] + radius, FUNNEL[1] - radius)
        y = DROP + rng.uniform(0.0, 2 * R_MAX)
        try:
            return sim.insert((x, y), radius, velocity=(0.0, -0.5), material="grain")
        except ValueError:
            continue  # the disc poured just before is still there: draw another spot
    return None


def on_floor(sim):
    """The ids of the discs the floor carries: touching it, or touching a disc it carries."""
    c = sim.contacts()
    floor = -1 - 0  # walls appear in the contacts as -1 - (their index): the floor is wall 0
    carried = set(c["i"][c["j"] == floor].tolist())
    pairs = c[(c["i"] >= 0) & (c["j"] >= 0)]
    partners = {}
    for i, j in zip(pairs["i"].tolist(), pairs["j"].tolist()):
        partners.setdefault(i, []).append(j)
        partners.setdefault(j, []).append(i)
    todo = list(carried)
    while todo:  # grow from the floor through the contact network
        for j in partners.get(todo.pop(), ()):
            if j not in carried:
                carried.add(j)
                todo.append(j)
    return np.array(sorted(carried), dtype=np.int64)


def heap_height(sim):
    """The highest disc top among the settled discs (slow, and carried by the floor), m.
    Discs still falling, or bouncing off the heap, do not count."""
    speed = np.linalg.norm(sim.velocities, axis=1)
    settled = np.isin(sim.ids, on_floor(sim)) & (speed < SLOW)
    if not settled.any():
        return 0.0
    return float(np.max(sim.positions[settled, 1] + sim.radii[settled]))


def draw(sim, history, target, t_stop, out):
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [2.2, 1]})
    xy = sim.positions[:, :2] * 1e3
    d = 2e3 * np.array(sim.radii)
    # the discs to scale, coloured by when they were poured (ids grow with each insert)
    discs = EllipseCollection(d, d, 0.0, units="xy", offsets=xy, offset_transform=ax.transData,
                              array=np.array(sim.ids, dtype=float), cmap="viridis", edgecolor="k", linewidth=0.3)
    ax.add_collection(discs)
    ax.axhline(1e3 * target, color="r", lw=0.8, ls="--", label="target height")
    ax.axvspan(1e3 * FUNNEL[0], 1e3 * FUNNEL[1], ymin=0.85, color="0.85", label="funnel")
    ax.set_xlim(0, 1e3 * WIDTH)
    ax.set_ylim(0, 1e3 * DROP * 1.15)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_title(f"{len(sim)} discs at t = {sim.time:.2f} s (colour: order poured)", fontsize=10)
    ax.legend(fontsize=8, loc="upper right")
    fig.colorbar(discs, ax=ax, label="particle id", shrink=0.8)

    t, h = np.array(history).T
    median = [np.median(h[max(0, k - WINDOW + 1):k + 1]) for k in range(len(h))]
    bx.plot(t, 1e3 * h, lw=0.6, color="0.6", label="each check")
    bx.plot(t, 1e3 * np.array(median), lw=1.2, label=f"median of {WINDOW}")
    bx.axvline(t_stop, color="k", lw=0.6, ls=":", label="pouring stops")
    bx.axhline(1e3 * target, color="r", lw=0.8, ls="--")
    bx.legend(fontsize=8, loc="upper left")
    bx.set_xlabel("time (s)")
    bx.set_ylabel("heap height (mm)")
    bx.set_title("highest settled disc top", fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--target", type=float, default=0.02, help="stop at this heap height, m (default 0.02)")
    p.add_argument("--every", type=int, default=250, help="steps between two discs (default 250: 2.5 ms)")
    p.add_argument("--max-particles", type=int, default=600, help="give up after this many discs")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("-o", "--output", default=os.path.join("out", "python", "pour_heap.png"),
                   help="the PNG to write (default out/python/pour_heap.png)")
    args = p.parse_args()

    rng = np.random.default_rng(args.seed)
    sim = fracdem.Simulation(scenario(), keep_events=False)  # events() is not asked for: keep none
    history = [(0.0, 0.0)]
    start = time.perf_counter()
    height = 0.0
    while height < args.target and len(sim) < args.max_particles:
        if pour_one(sim, rng) is None:
            print(f"t = {sim.time:.3f} s: no free spot in the funnel, waiting")
        sim.step(args.every)
        history.append((sim.time, heap_height(sim)))
        # the stream keeps the heap's top discs moving, so one check jumps up and down: the
        # median of the last few is the heap's height
        height = float(np.median([h for _, h in history[-WINDOW:]]))
    reached, t_stop = height >= args.target, sim.time
    # let what is still falling land, so that the picture shows the heap at rest
    sim.run(until=sim.time + 0.15, callback=lambda s: history.append((s.time, heap_height(s))), every=1000)

    elapsed = time.perf_counter() - start
    print(f"{'reached' if reached else 'did not reach'} {1e3 * args.target:.1f} mm with {len(sim)} discs "
          f"at t = {t_stop:.3f} s; settled: {1e3 * history[-1][1]:.1f} mm at t = {sim.time:.3f} s "
          f"({sim.steps} steps, {elapsed:.1f} s)")
    draw(sim, history, args.target, t_stop, args.output)
    print(f"pour_heap.py: wrote {args.output}")


if __name__ == "__main__":
    main()
