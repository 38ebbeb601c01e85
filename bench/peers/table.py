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


cases = sorted({(k[1], k[2], k[3]) for k in best if k[0] in ("lammps", "liggghts") and k[5] == "hooke"}, key=lambda c: (c[0] != "gas", c[1]))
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


# the targets (docs/performance.md, "Targets"): what each is, the figure measured, the target
targets = []


def target(what, value, goal, fmt="{:.2f}"):
    if value is not None:
        targets.append((what, fmt.format(value), f">= {goal}" if goal > 0 else f"<= {-goal}",
                        "met" if (value >= goal if goal > 0 else value <= -goal) else "not met"))


def ratio(a, b):
    return a / b if a and b else None


for problem, n, steps in cases:
    if n in (22, 46):
        target(f"{problem} N={n ** 3}: fracdem / LAMMPS", ratio(get("fracdem", problem, n, steps)[0],
                                                                get("lammps", problem, n, steps)[0]), 1.5)
for problem in ("gas", "bed"):
    target(f"{problem} N=10648 with friction: fracdem / LAMMPS gran/hooke/history",
           ratio(get("fracdem", problem, 22, 6000, 1, "friction")[0], get("lammps", problem, 22, 6000, 1, "friction")[0]),
           1.3)
for n, steps in ((22, 6000), (46, 1500)):
    target(f"gas N={n ** 3}, fractional a = 0.05: fracdem / LAMMPS's Hookean rate",
           ratio(get("fracdem", "gas", n, steps, 1, "fractional")[0], get("lammps", "gas", n, steps)[0]), 0.6)
for problem in ("gas", "bed"):
    target(f"{problem} N=97336: 2 threads / 1", ratio(get("fracdem", problem, 46, 1500, 2)[0],
                                                     get("fracdem", problem, 46, 1500, 1)[0]), 1.8)
fm, lm = get("fracdem", "gas", 46, 1500)[1], get("lammps", "gas", 46, 1500)[1]
if fm and lm:
    target("gas N=97336: peak memory, fracdem B/particle (target: LAMMPS's)", fm * 1024 / 46 ** 3,
           -round(lm * 1024 / 46 ** 3), "{:.0f}")
bigs = [k for k in best if k[0] == "fracdem" and k[5] == "big"]
if bigs:
    k = bigs[0]
    fb, fs = best[k], get("fracdem", "gas", 22, k[3], 1, "big-baseline")[0]
    lb, ls = get("lammps", "gas", k[2], k[3], 1, "big")[0], get("lammps", "gas", 22, k[3], 1, "big-baseline")[0]
    target(f"gas N={k[2] ** 3}: rate / rate at N=10648 ({k[3]} steps; LAMMPS's: "
           f"{lb / ls:.2f})" if lb and ls else f"gas N={k[2] ** 3}: rate / rate at N=10648", ratio(fb, fs), 0.7)
    target(f"gas N={k[2] ** 3}: fracdem / LAMMPS", ratio(fb, lb), 1.5)
    print(f"gas N={k[2] ** 3} ({k[3]} steps): fracdem {fb:.3e}, LAMMPS {lb:.3e} particle-steps/s; memory "
          f"{mem[k] * 1024 / k[2] ** 3:.0f} B/particle (LAMMPS "
          f"{get('lammps', 'gas', k[2], k[3], 1, 'big')[1] * 1024 / k[2] ** 3:.0f})" if lb else "")
if targets:
    width = max(len(t[0]) for t in targets)
    print(f"\n{'target':{width}s} {'measured':>9s} {'target':>8s}")
    for what, value, goal, met in targets:
        print(f"{what:{width}s} {value:>9s} {goal:>8s} {met}")
