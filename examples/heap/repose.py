#!/usr/bin/python3
"""The angle of repose of a heap from the last frame of trajectory.csv, and a picture of it.

Only spheres at rest count (slower than 5 cm/s: not the ones still falling). The surface height
h(r) is the highest sphere top in 1 mm rings around the heap's axis (the resting spheres' centre
in x, y); the heap's radius R is the outermost ring where h still reaches three sphere radii; the
angle is that of a straight-line fit of h against r over the flank, the rings between 25% and 75%
of R (where the cone is straight: the top is rounded and the foot spreads).

    repose.py OUTPUT_DIR [--png FILE]
"""
import argparse
import csv
import math
import os

import numpy as np


def last_frame(path):
    rows = list(csv.reader(open(path)))
    head = rows[0]
    t = rows[-1][0]
    data = np.array([[float(v) for v in r] for r in rows[1:] if r[0] == t])
    return float(t), head, data


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--png")
    ap.add_argument("--radius", type=float, default=0.0011, help="mean sphere radius, m")
    a = ap.parse_args()
    t, head, d = last_frame(os.path.join(a.out, "trajectory.csv"))
    x, y, z = d[:, 2], d[:, 3], d[:, 4]
    speed = np.linalg.norm(d[:, 5:8], axis=1)
    on = (z > -0.001) & (speed < 0.05)
    x, y, z = x[on], y[on], z[on]
    cx, cy = np.median(x), np.median(y)
    r = np.hypot(x - cx, y - cy)
    top = z + a.radius
    rc, hc = [], []
    for lo in np.arange(0.0, r.max(), 0.001):
        m = (r >= lo) & (r < lo + 0.001)
        if m.sum() >= 2:
            rc.append(lo + 0.0005)
            hc.append(top[m].max())
    rc, hc = np.array(rc), np.array(hc)
    high = np.nonzero(hc >= 3 * a.radius)[0]
    R = rc[high[-1]] + 0.0005 if len(high) else rc[-1]
    flank = (rc > 0.25 * R) & (rc < 0.75 * R)
    slope, icpt = np.polyfit(rc[flank], hc[flank], 1)
    angle = math.degrees(math.atan(-slope))
    resid = hc[flank] - (slope * rc[flank] + icpt)
    print(f"t = {t:g} s: {len(z)} spheres at rest, heap radius {R * 1000:.1f} mm, height {top.max() * 1000:.1f} mm, "
          f"angle of repose {angle:.1f} degrees (fit residual {resid.std() * 1000:.2f} mm)")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 2.8))
        side = np.abs(y - cy) < 0.004
        ax.scatter((x[side] - cx) * 1000, z[side] * 1000, s=6, c=z[side], cmap="viridis", linewidths=0)
        rr = np.linspace(0.0, R, 50)
        for sgn in (1, -1):
            ax.plot(sgn * rr * 1000, (slope * rr + icpt) * 1000, "r-", lw=1)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("z (mm)")
        ax.set_title(f"poured heap: angle of repose {angle:.1f} deg\n(a slice |y| < 4 mm through its axis)",
                     fontsize=10)
        fig.tight_layout()
        fig.savefig(a.png, dpi=130, bbox_inches="tight")
        print(f"wrote {a.png}")


if __name__ == "__main__":
    main()
