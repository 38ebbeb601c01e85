#!/usr/bin/python3
"""The silo's discharge against Beverloo's correlation, W = C rho_b sqrt(g) (D - k d)^(5/2): runs
silo.yaml for outlets of 8, 10 and 12 mm (4, 5 and 6 particle diameters), measures each mass flow
rate over the steady part of the discharge and the settled bed's bulk density, fits C and k
(W^(2/5) is linear in D), writes beverloo.csv and prints the comparison with the published values
(C = 0.58, k = 1.5: Beverloo, Leniger and van de Velde 1961; Nedderman 1992). With --check TOL
(the test in `make test`) beverloo.csv goes to OUT, and it fails unless every rate is within TOL of
the published correlation's.

    /usr/bin/python3 beverloo.py [FRACDEM] [OUT] [--check TOL]
"""
import csv
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
D_MM = (8.0, 10.0, 12.0)
R_SILO, R_P, MASS, G = 0.02, 0.001, 2500.0 * 4.0 / 3.0 * math.pi * 0.001 ** 3, 9.81
T_OPEN = 0.41  # the shutter is away


def scenario(d_mm, out):
    text = open(os.path.join(HERE, "silo.yaml")).read()
    text = text.replace("inner_radius: 0.005", f"inner_radius: {d_mm / 2000:.6g}")
    text = text.replace("radius: 0.008}", f"radius: {d_mm / 2000 + 0.003:.6g}}}")
    text = re.sub(r"file: silo_particles.csv", f"file: {os.path.join(HERE, 'silo_particles.csv')}", text)
    path = os.path.join(out, f"silo_{d_mm:g}.yaml")
    open(path, "w").write(text)
    return path


def measure(folder):
    frames = {}
    with open(os.path.join(folder, "trajectory.csv")) as f:
        r = csv.reader(f)
        next(r)
        for row in r:
            frames.setdefault(float(row[0]), []).append(float(row[4]))
    ts = sorted(frames)
    before = frames[max(t for t in ts if t < T_OPEN - 0.01)]
    inside = [z for z in before if z > 0]
    top = sorted(inside)[-len(inside) // 20:]
    height = sum(top) / len(top) + R_P
    bulk = len(inside) * MASS / (math.pi * R_SILO ** 2 * height)
    n0 = len(inside)
    out = [(t, n0 - sum(1 for z in frames[t] if z > 0)) for t in ts if t >= T_OPEN]
    # steady: from 0.2 s after opening while the bed keeps two thirds of its height (a shallower
    # bed, under 11 mm here, flows slower than Beverloo's deep one)
    sel = [(t, n) for t, n in out if t >= T_OPEN + 0.2 and n < n0 / 3]
    mt, mn = sum(t for t, _ in sel) / len(sel), sum(n for _, n in sel) / len(sel)
    rate = sum((t - mt) * (n - mn) for t, n in sel) / sum((t - mt) ** 2 for t, _ in sel)
    return rate * MASS, bulk, len(sel)


def main():
    argv = sys.argv[1:]
    check = None
    if "--check" in argv:
        at = argv.index("--check")
        check = float(argv[at + 1])
        del argv[at:at + 2]
    fracdem = argv[0] if len(argv) > 0 else "fracdem"
    out = argv[1] if len(argv) > 1 else os.path.join(HERE, "..", "..", "out", "walls")
    os.makedirs(out, exist_ok=True)
    procs = []
    for d in D_MM:
        folder = os.path.join(out, f"silo_{d:g}")
        if check is not None or not os.path.exists(os.path.join(folder, "summary.json")):  # (a test runs anew)
            procs.append(subprocess.Popen([fracdem, "run", scenario(d, out), "-o", folder, "--quiet", "--threads", "1"]))
    for p in procs:
        if p.wait() != 0:
            sys.exit("a silo run failed")
    results = []
    for d in D_MM:
        w, bulk, n = measure(os.path.join(out, f"silo_{d:g}"))
        results.append((d / 1000, w, bulk, n))
    bulk = sum(b for _, _, b, _ in results) / len(results)
    xs, ys = [r[0] for r in results], [r[1] ** 0.4 for r in results]
    mx, my = sum(xs) / 3, sum(ys) / 3
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    k = -(my - slope * mx) / slope / (2 * R_P)
    c = slope ** 2.5 / (bulk * math.sqrt(G))
    worst = 0.0
    with open(os.path.join(out if check is not None else HERE, "beverloo.csv"), "w") as f:
        f.write("outlet_m,rate_kg_s,bulk_density,beverloo_rate_kg_s,samples\n")
        for d, w, b, n in results:
            bev = 0.58 * bulk * math.sqrt(G) * (d - 1.5 * 2 * R_P) ** 2.5
            worst = max(worst, abs(w / bev - 1.0))
            f.write(f"{d:.4g},{w:.6g},{b:.6g},{bev:.6g},{n}\n")
            print(f"D = {d * 1e3:.0f} mm: W = {w * 1e3:.3f} g/s, Beverloo (C 0.58, k 1.5) {bev * 1e3:.3f} g/s "
                  f"({w / bev - 1.0:+.1%}), bulk density {b:.0f} kg/m^3")
    print(f"fit: C = {c:.3f} (published 0.58), k = {k:.2f} (published 1.5), bulk density {bulk:.0f} kg/m^3")
    if check is not None and not worst <= check:
        print(f"FAIL: a rate is {worst:.1%} from Beverloo's, beyond {check:.0%}")
        sys.exit(1)


if __name__ == "__main__":
    main()
