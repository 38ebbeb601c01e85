#!/usr/bin/python3
"""The tables of bench/peers/ranks.sh from its rows (CSV: code, problem, n, steps, ranks, psps,
comm_seconds, comm_bytes, splits): each code's best particle-steps per second on 1 and 2
processes and the spread of its runs, the 2-process speed-up (best against best, and its range
over the runs paired rep by rep), then fracdem's communication per step against the subdomain."""
import csv
import sys
from collections import defaultdict

rows = list(csv.DictReader(open(sys.argv[1])))
runs = defaultdict(list)
for r in rows:
    if r["problem"] != "gas-comm":
        runs[(r["problem"], r["code"], int(r["ranks"]))].append(float(r["psps"]))

print("| problem | code | 1 process, M particle-steps/s | 2 processes | 2 against 1 (runs paired: range) |")
print("|---|---|---|---|---|")
for p in ("gas", "bed"):
    for code in ("fracdem", "lammps"):
        one, two = runs.get((p, code, 1)), runs.get((p, code, 2))
        if not one or not two:
            continue
        pairs = [b / a for a, b in zip(one, two)]
        spread = lambda v: f"{max(v) / 1e6:.3g} ({min(v) / 1e6:.3g}-{max(v) / 1e6:.3g})"
        print(f"| {p} | {code} | {spread(one)} | {spread(two)} | {max(two) / max(one):.2f}x "
              f"({min(pairs):.2f}-{max(pairs):.2f}) |")
for p in ("gas", "bed"):
    f = [max(runs[(p, "fracdem", k)]) for k in (1, 2)] if (p, "fracdem", 2) in runs else None
    m = [max(runs[(p, "lammps", k)]) for k in (1, 2)] if (p, "lammps", 2) in runs else None
    if f and m:
        print(f"{p}: fracdem on 2 processes at {f[1] / m[1]:.2f}x LAMMPS on 2 ranks (on 1: {f[0] / m[0]:.2f}x)")

print()
print("| gas on 2 processes | particles per process | steps | bytes sent per step (both) | seconds in exchanges per step | share of the step | splits |")
print("|---|---|---|---|---|---|---|")
for r in rows:
    if r["problem"] != "gas-comm":
        continue
    n, steps = int(r["n"]), int(r["steps"])
    per_step = float(r["psps"]) / n ** 3  # steps per second
    comm = float(r["comm_seconds"]) / steps
    print(f"| n = {n} | {n ** 3 // 2} | {steps} | {float(r['comm_bytes']) / steps / 1e3:.0f} kB | {comm * 1e6:.0f} us | "
          f"{comm * per_step:.1%} | {r['splits']} |")
