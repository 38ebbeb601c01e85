#!/usr/bin/python3
"""The table of bench/peers/run.sh from its rows (code,problem,n,steps,threads,variant,psps,peak_kb):
best particle-steps/s of each case, ratios against LAMMPS and LIGGGHTS measured in the same run,
peak memory per particle."""
import csv
import sys
from collections import defaultdict

rows = list(csv.DictReader(open(sys.argv[1])))
best = defaultdict(float)
mem = {}
count = defaultdict(int)
for r in rows:
    key = (r["code"], r["problem"], int(r["n"]), int(r["steps"]), int(r["threads"]), r["variant"])
    best[key] = max(best[key], float(r["psps"]))
    mem[key] = min(mem.get(key, 1e30), float(r["peak_kb"]))
    count[key] += 1


def get(code, problem, n, steps, threads=1, variant="hooke"):
    k = (code, problem, n, steps, threads, variant)
    return best.get(k), mem.get(k), count.get(k, 0)


cases = sorted({(k[1], k[2], k[3]) for k in best if k[0] in ("lammps", "liggghts")}, key=lambda c: (c[0] != "gas", c[1]))
print(f"{'problem':8s} {'N':>8s} {'steps':>6s} {'fracdem':>10s} {'LAMMPS':>10s} {'LIGGGHTS':>10s} "
      f"{'/LAMMPS':>8s} {'/LIGGGHTS':>9s} {'B/particle':>11s} {'LAMMPS B/p':>11s}")
for problem, n, steps in cases:
    f, fm, reps = get("fracdem", problem, n, steps)
    l, lm, _ = get("lammps", problem, n, steps)
    g, _, _ = get("liggghts", problem, n, steps)
    N = n ** 3
    print(f"{problem:8s} {N:8d} {steps:6d} {f:10.3e} {l:10.3e} {g:10.3e} {f / l:8.2f} {f / g:9.2f} "
          f"{fm * 1024 / N:11.0f} {lm * 1024 / N:11.0f}")
print(f"(particle-steps/s, best of {reps}; peak resident memory over N, binaries and libraries included)")
l46 = get("lammps", "gas", 46, 1500)[0]
fr = get("fracdem", "gas", 46, 1500, 1, "fractional")[0]
h1 = get("fracdem", "gas", 46, 1500, 1, "hooke")[0]
h2 = get("fracdem", "gas", 46, 1500, 2, "hooke")[0]
if fr and l46:
    print(f"gas N=97336, fractional a = 0.05 (fast history): {fr:.3e} particle-steps/s = {fr / l46:.2f} x LAMMPS's Hookean rate, "
          f"{fr / h1:.2f} x fracdem's Hookean rate")
if h1 and h2:
    print(f"gas N=97336, 2 threads against 1: {h2 / h1:.2f} x ({h2:.3e} against {h1:.3e})")
for problem in ("gas", "bed"):
    f, fm, _ = get("fracdem", problem, 22, 6000, 1, "friction")
    l, lm, _ = get("lammps", problem, 22, 6000, 1, "friction")
    h = get("fracdem", problem, 22, 6000)[0]
    if f and l:
        print(f"{problem} N=10648 with friction (mu = 0.5): {f:.3e} particle-steps/s = {f / l:.2f} x LAMMPS's "
              f"gran/hooke/history ({l:.3e}), {f / h:.2f} x fracdem's frictionless rate; "
              f"memory {fm * 1024 / 10648:.0f} B/particle (LAMMPS {lm * 1024 / 10648:.0f})")
bigs = [k for k in best if k[5] == "big"]
if bigs:
    k = bigs[0]
    base = get("fracdem", "gas", 22, k[3], 1, "big-baseline")[0]
    print(f"gas N={k[2] ** 3} against N=10648, {k[3]} steps each: rate {best[k]:.3e} against {base:.3e} = {best[k] / base:.2f}, "
          f"memory {mem[k] * 1024 / k[2] ** 3:.0f} B/particle")
