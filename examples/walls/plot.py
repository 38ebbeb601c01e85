#!/usr/bin/python3
"""Draws the wall examples from their outputs (run each first: build/bin/fracdem run X.yaml -o out/walls/X) into
docs/img/walls_examples.png, and prints what it measures: the drum's dynamic angle of repose,
the compression's peak deviator stress, the hopper's discharge rate.

    /usr/bin/python3 plot.py [OUT]        (OUT: where the runs wrote, default out/walls/ of the repository)
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def rows(path):
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        return head, [list(map(lambda v: v, line)) for line in r]


def frames(path):
    """trajectory.csv as {t: [(x, y, z), ...]}."""
    _, data = rows(path)
    out = {}
    for r in data:
        out.setdefault(float(r[0]), []).append((float(r[2]), float(r[3]), float(r[4])))
    return out


def drum(out, ax):
    """The angle of repose from the bed's centroid: a flat free surface is the chord of the drum
    normal to the line from the drum's axis to the centroid of the circular segment."""
    fr = frames(os.path.join(out, "drum", "trajectory.csv"))
    angles = []
    for t, pts in fr.items():
        if t < 1.0:
            continue
        xc = sum(p[0] for p in pts) / len(pts)
        yc = sum(p[1] for p in pts) / len(pts)
        angles.append(math.degrees(math.atan2(xc, -yc)))
    mean = sum(angles) / len(angles)
    sd = math.sqrt(sum((a - mean) ** 2 for a in angles) / (len(angles) - 1))
    last = fr[max(fr)]
    ax.add_patch(plt.Circle((0, 0), 25, fill=False, color="k"))
    ax.scatter([p[0] * 1e3 for p in last], [p[1] * 1e3 for p in last], s=9, c=[p[2] for p in last], cmap="viridis")
    th = math.radians(mean)
    # the free surface: the chord normal to u = (sin, -cos) through the bed's outermost layer
    u = (math.sin(th), -math.cos(th))
    h = sorted(p[0] * u[0] + p[1] * u[1] for p in last)[:12]
    d = (sum(h) / len(h) - 0.0015) * 1e3
    half = math.sqrt(max(25 ** 2 - d * d, 0.0))
    c = (u[0] * d, u[1] * d)
    ax.plot([c[0] - half * math.cos(th), c[0] + half * math.cos(th)],
            [c[1] - half * math.sin(th), c[1] + half * math.sin(th)], "r--", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlim(-27, 27), ax.set_ylim(-27, 27)
    ax.set_title(f"drum at 2 rad/s: repose {mean:.1f} +- {sd:.1f} deg")
    ax.set_xlabel("x (mm)"), ax.set_ylabel("y (mm)")
    print(f"drum: dynamic angle of repose {mean:.2f} deg, standard deviation {sd:.2f} over {len(angles)} frames")


def compression(out, ax):
    head, data = rows(os.path.join(out, "compression", "walls.csv"))
    by = {}
    for r in data:
        by.setdefault(float(r[0]), {})[r[1]] = [float(v) for v in r[2:]]
    # the loading from where the descending top wall first touches the packing
    t0 = min(t for t in by if t >= 0.15 and by[t]["top"][8] > 0)
    h0 = by[t0]["top"][2]
    eps, q, ev = [], [], []
    v0 = None
    for t in sorted(by):
        w = by[t]
        if t < t0:
            continue
        wx, wy, h = w["right"][0] - w["left"][0], w["front"][1] - w["back"][1], w["top"][2]
        s1 = w["top"][8] / (wx * wy)  # fz of the particles on the top wall over its area now
        s3 = 0.5 * (w["right"][6] / (wy * h) + w["front"][7] / (wy * h))  # (their push outwards)
        v = wx * wy * h
        v0 = v0 or v
        eps.append(100 * (h0 - h) / h0), q.append((s1 - s3) / 1e3), ev.append(100 * (v0 - v) / v0)
    ax.plot(eps, q, label="deviator stress (kPa)")
    ax.plot(eps, ev, label="volumetric strain (%)")
    ax.set_xlabel("axial strain (%)")
    ax.legend(fontsize=7)
    ax.set_title("servo-confined compression (2 kPa)")
    print(f"compression: peak deviator stress {max(q):.2f} kPa at {eps[q.index(max(q))]:.2f}% axial strain")


def hopper(out, ax):
    fr = frames(os.path.join(out, "hopper", "trajectory.csv"))
    ts = sorted(fr)
    inserted = [min(1500, math.floor(4000 * t + 1e-9) + 1) for t in ts]
    left = [i - len(fr[t]) for t, i in zip(ts, inserted)]
    ax.plot(ts, [len(fr[t]) for t in ts], label="in the hopper")
    ax.plot(ts, left, label="discharged")
    # the steady discharge: a line through the discharged count while it grows, from 0.5 to 0.9 s
    sel = [(t, n) for t, n in zip(ts, left) if 0.5 <= t <= 0.9]
    n = len(sel)
    mt, mn = sum(t for t, _ in sel) / n, sum(v for _, v in sel) / n
    rate = sum((t - mt) * (v - mn) for t, v in sel) / sum((t - mt) ** 2 for t, _ in sel)
    ax.set_xlabel("t (s)"), ax.legend(fontsize=7)
    ax.set_title(f"STL hopper, 12 mm outlet: {rate:.0f} particles/s")
    print(f"hopper: discharge {rate:.0f} particles/s ({rate * 3.5e-5 * 1e3:.2f} g/s) from 0.5 to 0.9 s")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "out", "walls")
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    drum(out, axes[0])
    compression(out, axes[1])
    hopper(out, axes[2])
    fig.tight_layout()
    path = os.path.join(HERE, "..", "..", "docs", "img", "walls_examples.png")
    fig.savefig(path, dpi=110)
    print(os.path.normpath(path))


if __name__ == "__main__":
    main()
