#!/usr/bin/python3
"""The binary contact's restitution and duration against alpha: fracdem runs of one particle
meeting a plate (points) on the exact curves of the law's Mittag-Leffler solution (lines, from
`fracdem calibrate`). The paper's convention: k and c of the spring-dashpot for t_c = 1e-4 s and
e = 0.9, K = c^a k^(1-a).

    /usr/bin/python3 examples/paper/plot_restitution.py FRACDEM OUT.png
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

M, R, V, TC, E = 1.35e-5, 0.0014, 0.21, 1e-4, 0.9
K = M * (math.pi ** 2 + math.log(E) ** 2) / TC ** 2
C = -2 * M * math.log(E) / TC

SCENARIO = """dimension: 1
time: {{end: 0.0014, step: 2.0e-7}}
contact: {{law: fractional, alpha: {a}, stiffness: {k!r}, damping: {c!r}, history: fast}}
walls:
  - {{name: plate, point: [0.0], normal: [1.0]}}
particles:
  - {{radius: {r}, mass: {m}, position: [{x}], velocity: [{v}]}}
output: {{every: 0.0014, formats: [csv]}}
"""


def exact(fracdem, a):
    out = subprocess.run([fracdem, "calibrate", "--alpha", repr(a), "--stiffness", repr(K), "--damping", repr(C),
                          "--mass", repr(M), "--json"], capture_output=True, text=True, check=True).stdout
    p = json.loads(out)
    return (p["restitution"], p["contact_time"]) if p["ends"] else (0.0, None)


def simulated(fracdem, a, tmp):
    path = os.path.join(tmp, f"a{a}.yaml")
    open(path, "w").write(SCENARIO.format(a=a, k=K, c=C, r=R, m=M, x=R + 1e-4, v=-V))
    out = os.path.join(tmp, f"a{a}")
    subprocess.run([fracdem, "run", path, "-o", out, "--quiet"], check=True)
    rows = list(csv.reader(open(os.path.join(out, "contacts.csv"))))[1:]
    if not rows or not rows[0][3]:
        return 0.0, None
    last = list(csv.reader(open(os.path.join(out, "trajectory.csv"))))[-1]
    return float(last[5]) / V, float(rows[0][3]) - float(rows[0][2])


def main():
    fracdem, png = sys.argv[1:3]
    tmp = tempfile.mkdtemp()
    grid = [0.005 * k for k in range(81)]
    curve = [exact(fracdem, a) for a in grid]
    points = [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.39]
    sims = [simulated(fracdem, a, tmp) for a in points]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    ax1.plot(grid, [e for e, _ in curve], "k-", lw=1, label="exact (Mittag-Leffler)")
    ax1.plot(points, [e for e, _ in sims], "o", color="tab:red", label="fracdem, dt = t_c / 500")
    ax1.set_xlabel("alpha"), ax1.set_ylabel("restitution"), ax1.legend(fontsize=8)
    ends = [(a, t) for a, (_, t) in zip(grid, curve) if t]
    ax2.plot([a for a, _ in ends], [1e3 * t for _, t in ends], "k-", lw=1)
    ax2.plot([a for a, (_, t) in zip(points, sims) if t], [1e3 * t for _, t in sims if t], "o", color="tab:red")
    ax2.set_xlabel("alpha"), ax2.set_ylabel("contact duration (ms)")
    ax2.axvline(max(a for a, _ in ends), color="0.6", ls=":", lw=1)
    ax2.text(max(a for a, _ in ends) - 0.005, 0.11, "beyond this a the\ncontact never ends", fontsize=8, color="0.4",
             ha="right")
    for ax in (ax1, ax2):
        ax.set_xlim(0, 0.4)
    fig.suptitle("one particle on a plate: k, c for t_c = 1e-4 s and e = 0.9, K = c^a k^(1-a)", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    worst = max(abs(s - e) / max(e, 1e-12) for (s, _), e in zip(sims, [exact(fracdem, a)[0] for a in points]) if e)
    print(f"plot_restitution: wrote {png}; simulated restitutions within {worst:.1e} of the exact")


if __name__ == "__main__":
    main()
