#!/usr/bin/python3
"""A column of 1000 spheres collapsing into a heap, in fracdem and in LIGGGHTS with the same model
(docs/model.md, "Friction and rotation": heaps): a linear spring-dashpot (k = 2000 N/m,
gamma_n = 1000 1/s, c = m_eff gamma_n), a tangential spring 2/7 k with Coulomb mu = 0.5, epsd2
rolling resistance mu_r = 0.1, on a floor of the same law. d = 2.8 mm, 2500 kg/m^3, a 10 x 10 x 10
lattice of spacing 1.02 d, small initial velocities (a perturbation per seed), 0.8 s, dt = 5 us.
Prints each heap's angle of repose (examples/heap/repose.py) for each seed and code.

    heap_collapse.py [--seeds 0 1 2 3] [--fracdem build/bin/fracdem] [--liggghts liggghts]
"""
import argparse
import math
import os
import re
import subprocess
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
D, KN, GN, MU, MUR, DT, END, N = 0.0028, 2000.0, 1000.0, 0.5, 0.1, 5e-6, 0.8, 10
R = D / 2
M = 2500 * 4 / 3 * math.pi * R ** 3


def column(seed):
    pos, vel = [], []
    sp = 1.02 * D
    for a in range(N):
        for b in range(N):
            for c in range(N):
                k = len(pos) + 1
                pos.append(((a - (N - 1) / 2) * sp, (b - (N - 1) / 2) * sp, R + 0.0002 + c * sp))
                vel.append((0.01 * math.sin(1.7 * k + seed), 0.01 * math.sin(2.3 * k + 2 * seed), 0.0))
    return pos, vel


def liggghts_input(seed):
    pos, vel = column(seed)
    s = ["units si", "atom_style sphere", "atom_modify map array", "dimension 3", "boundary f f fm",
         "communicate single vel yes", "newton off", "region box block -0.1 0.1 -0.1 0.1 0 0.1 units box",
         "create_box 1 box", f"fix m1 all property/global kn peratomtypepair 1 {KN}",
         f"fix m2 all property/global kt peratomtypepair 1 {2 / 7 * KN!r}",
         f"fix m3 all property/global gamman peratomtypepair 1 {GN}",
         "fix m4 all property/global gammat peratomtypepair 1 0.0",
         f"fix m5 all property/global coefficientFriction peratomtypepair 1 {MU}",
         f"fix m6 all property/global coefficientRollingFriction peratomtypepair 1 {MUR}"]
    s += [f"create_atoms 1 single {p[0]!r} {p[1]!r} {p[2]!r} units box" for p in pos]
    s += [f"set type 1 diameter {D}", f"set type 1 mass {M!r}"]
    s += [f"set atom {i + 1} vx {v[0]!r} vy {v[1]!r} vz {v[2]!r}" for i, v in enumerate(vel)]
    s += ["pair_style gran model hooke/stiffness tangential history rolling_friction epsd2 tangential_damping off",
          "pair_coeff * *",
          "fix wall all wall/gran model hooke/stiffness tangential history rolling_friction epsd2 primitive type 1 "
          "zplane 0.0 tangential_damping off",
          "fix g all gravity 9.81 vector 0 0 -1", "fix nve all nve/sphere", f"timestep {DT}", "neighbor 0.0003 bin",
          "neigh_modify delay 0 every 1 check yes", "thermo 20000", f"run {round(END / DT)}",
          "write_dump all custom out.txt id x y z vx vy vz modify sort id"]
    return "\n".join(s) + "\n"


def scenario(seed):
    pos, vel = column(seed)
    y = ["name: heap-collapse", "dimension: 3", f"time: {{end: {END!r}, step: {DT!r}}}",
         "gravity: [0.0, 0.0, -9.81]",
         f"contact: {{law: spring-dashpot, stiffness: {KN}, damping: {M / 2 * GN!r}, friction: {MU}, "
         f"rolling_friction: {MUR}}}",
         f"interactions:\n  - {{between: [default, floor], stiffness: {KN}, damping: {M * GN!r}}}",
         "walls:\n  - {name: floor, point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0]}", "particles:"]
    y += [f"  - {{radius: {R!r}, mass: {M!r}, position: [{p[0]!r}, {p[1]!r}, {p[2]!r}], "
          f"velocity: [{v[0]!r}, {v[1]!r}, {v[2]!r}]}}" for p, v in zip(pos, vel)]
    y += [f"output: {{every: {END!r}, formats: [csv]}}"]
    return "\n".join(y) + "\n"


def angle(out):
    r = subprocess.run(["/usr/bin/python3", os.path.join(root, "examples", "heap", "repose.py"), out, "--radius",
                        repr(R)], capture_output=True, text=True, check=True)
    return float(re.search(r"angle of repose (-?[0-9.]+)", r.stdout)[1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=float, nargs="*", default=[0, 1, 2, 3])
    ap.add_argument("--fracdem", default=os.path.join(root, "build", "bin", "fracdem"))
    ap.add_argument("--liggghts", default="liggghts")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp()
    got = {"fracdem": [], "liggghts": []}
    for seed in a.seeds:
        sc = os.path.join(tmp, "heap.yaml")
        open(sc, "w").write(scenario(seed))
        ours = os.path.join(tmp, f"ours_{seed}")
        subprocess.run([a.fracdem, "run", sc, "-o", ours, "--quiet"], check=True, capture_output=True)
        inp = os.path.join(tmp, "in.heap")
        open(inp, "w").write(liggghts_input(seed))
        subprocess.run([a.liggghts, "-log", "none", "-in", inp], cwd=tmp, check=True, capture_output=True)
        theirs = os.path.join(tmp, f"liggghts_{seed}")
        os.makedirs(theirs)
        atoms = open(os.path.join(tmp, "out.txt")).read().split("ITEM: ATOMS")[1].strip().split("\n")[1:]
        with open(os.path.join(theirs, "trajectory.csv"), "w") as f:
            f.write("t,id,x,y,z,vx,vy,vz\n")
            for line in atoms:
                v = line.split()
                f.write(f"{END},{int(v[0]) - 1}," + ",".join(v[1:7]) + "\n")
        got["fracdem"].append(angle(ours))
        got["liggghts"].append(angle(theirs))
        print(f"seed {seed:g}: fracdem {got['fracdem'][-1]:.1f} degrees, LIGGGHTS {got['liggghts'][-1]:.1f} degrees")
    for code, v in got.items():
        mean = sum(v) / len(v)
        sd = (sum((x - mean) ** 2 for x in v) / max(len(v) - 1, 1)) ** 0.5
        print(f"{code}: mean {mean:.1f} degrees, standard deviation {sd:.1f}")


if __name__ == "__main__":
    main()
