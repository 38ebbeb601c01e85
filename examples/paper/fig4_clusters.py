#!/usr/bin/python3
"""Fig. 4 both ways (docs/paper.md): the box at a = 0.7 with walls that stick (the walls follow the
particles' fractional law) and with walls that do not (a spring-dashpot between particles and walls),
side by side at the last frame, the number of clusters against time, and how long clusters last.

A cluster (clusters.csv: two or more particles joined by contacts) is followed from frame to frame:
it is the same cluster while at least half of the smaller of the two keeps together (it may gain
or lose members); its lifetime runs from the first frame it is seen to the last. A cluster is on a
wall when one of its members is within 0.1 mm of touching one.

    /usr/bin/python3 examples/paper/fig4_clusters.py OUT.png RESULT.csv DIR_STICKING DIR_FREE
"""
import csv
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import Circle

R, BOX, NEAR = 1.4e-3, 0.1, 1e-4


def frames(folder):
    """{t: [frozenset of ids]} for every output frame (empty where no cluster), and the positions."""
    traj = list(csv.DictReader(open(os.path.join(folder, "trajectory.csv"))))
    times = sorted({float(r["t"]) for r in traj})
    out = {t: [] for t in times}
    for r in csv.DictReader(open(os.path.join(folder, "clusters.csv"))):
        out.setdefault(float(r["t"]), []).append(frozenset(int(m) for m in r["members"].split()))
    last = times[-1]
    pos = {int(r["id"]): (float(r["x"]), float(r["y"])) for r in traj if float(r["t"]) == last}
    return out, pos


def follow(by_time):
    """Each cluster's (birth, last seen) by following it from frame to frame."""
    times = sorted(by_time)
    alive, spans = {}, {}  # id -> members; id -> [birth, last]
    next_id = 0
    for t in times:
        now = {}
        for c in by_time[t]:
            best, share = None, 0
            for k, prev in alive.items():
                s = len(c & prev)
                if s * 2 >= min(len(c), len(prev)) and s > share and k not in now:
                    best, share = k, s
            if best is None:
                best, next_id = next_id, next_id + 1
                spans[best] = [t, t]
            spans[best][1] = t
            now[best] = c
        alive = now
    return spans, times


def on_wall(members, pos):
    return any(min(x, y, BOX - x, BOX - y) < R + NEAR for x, y in (pos[i] for i in members))


def main():
    out_png, out_csv, sticking, free = sys.argv[1:5]
    runs = [("walls stick (fractional, a = 0.7)", sticking), ("walls do not stick (spring-dashpot)", free)]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.6))
    palette = plt.get_cmap("tab10")
    rows = []
    for (label, folder), ax in zip(runs, axes[:2]):
        by_time, pos = frames(folder)
        spans, times = follow(by_time)
        dt = times[1] - times[0]
        end = times[-1]
        final = by_time[end]
        life = [b - a + dt for a, b in spans.values()]
        ended = [b - a + dt for a, b in spans.values() if b < end]
        walls = sum(on_wall(c, pos) for c in final)
        clustered = sum(len(c) for c in final)
        rows.append([label, len(spans), len(final), walls, clustered, f"{statistics.median(life):.3f}",
                     f"{statistics.median(ended):.3f}" if ended else "", f"{max(life):.2f}",
                     sum(1 for x in life if x >= 1.0)])
        colour = {i: "0.75" for i in pos}
        for g, members in enumerate(sorted(final, key=len, reverse=True)):
            for i in members:
                colour[i] = palette(g % 10)
        for i, (x, y) in pos.items():
            ax.add_patch(Circle((1e3 * x, 1e3 * y), 1e3 * R, color=colour[i], lw=0))
        ax.set_xlim(0, 1e3 * BOX), ax.set_ylim(0, 1e3 * BOX), ax.set_aspect("equal")
        ax.set_title(f"{label}\nt = {end:g} s: {len(final)} clusters, {walls} on a wall", fontsize=9)
        ax.set_xlabel("x (mm)"), ax.set_ylabel("y (mm)")
        axes[2].plot(times, [len(by_time[t]) for t in times], label=label)
    axes[2].set_xlabel("t (s)"), axes[2].set_ylabel("clusters"), axes[2].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    with open(out_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["walls", "clusters_seen", "clusters_at_end", "on_a_wall_at_end", "particles_clustered_at_end",
                    "median_lifetime_s", "median_lifetime_of_ended_s", "longest_lifetime_s", "lasting_1s_or_more"])
        w.writerows(rows)
    for r in rows:
        print(",".join(str(x) for x in r))


if __name__ == "__main__":
    main()
