#!/usr/bin/python3
"""fracdem beside LAMMPS on a confined compression: 288 frictional spheres in a square box of five
fixed walls, a lid coming down at a constant speed until the packing jams, the stress on the lid
against the strain. Identical parameters in both: a linear spring with a dashpot (LAMMPS: pair and
fix wall/gran granular hooke ... damping velocity), Coulomb friction mu = 0.5 with the tangential
spring 2/7 of the normal one (tangential linear_history), the lid a plane region moving at -v
(fix wall/gran/region), fix nve/sphere. The packings differ by seed (the spheres' velocities and
their places on the lattice): the two codes' mean stresses over strain windows must agree within
the spread of the seeds (their standard errors combined, three of them), where the stress is
well above the noise.

    test_lammps_compression.py --fracdem BUILD/bin/fracdem --lmp lmp [--seeds N] [--csv FILE]
"""
import argparse
import math
import os
import random
import subprocess
import sys
import tempfile

NX, NZ, S = 6, 8, 0.0022          # lattice: NX x NX x NZ spheres S apart
W, H = NX * S, NZ * S              # the box's side and the lid's first height
R, M = 0.001, 4.2e-6               # sphere radius (m) and mass (kg)
K, C, MU = 2000.0, 0.028, 0.5      # N/m, N s/m (restitution about 0.5), Coulomb
V, STRAIN, DT = 0.05, 0.30, 2e-6   # lid speed (m/s), final strain, step (s)
END = STRAIN * H / V
EVERY = 0.002                      # s between samples of the lid's force
WINDOWS = [(0.24, 0.27), (0.27, 0.30)]


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def packing(seed):
    rng = random.Random(seed)
    pos, vel = [], []
    for a in range(NX):
        for b in range(NX):
            for c in range(NZ):
                j = lambda: 0.05 * S * (rng.random() - 0.5)  # noqa: E731 (within the lattice's gaps)
                pos.append((S * (a + 0.5) + j(), S * (b + 0.5) + j(), S * (c + 0.5) + j()))
                vel.append(tuple(0.2 * (rng.random() - 0.5) for _ in range(3)))
    return pos, vel


def lammps_input(seed):
    pos, vel = packing(seed)
    law = f"hooke {K!r} {C!r} tangential linear_history {2.0 / 7.0 * K!r} 0.0 {MU!r} damping velocity"
    s = ["units si", "atom_style sphere", "atom_modify map array", "dimension 3", "boundary f f f",
         "comm_modify vel yes", "newton off", f"region box block 0 {W!r} 0 {W!r} 0 {H!r}", "create_box 1 box"]
    s += [f"create_atoms 1 single {p[0]!r} {p[1]!r} {p[2]!r}" for p in pos]
    s += [f"set type 1 diameter {2 * R!r}", f"set type 1 mass {M!r}"]
    s += [f"set atom {i + 1} vx {v[0]!r} vy {v[1]!r} vz {v[2]!r}" for i, v in enumerate(vel)]
    s += ["pair_style granular", f"pair_coeff * * {law}",
          f"fix sides all wall/gran granular {law} xplane 0.0 {W!r}",
          f"fix sides2 all wall/gran granular {law} yplane 0.0 {W!r}",
          f"fix floor all wall/gran granular {law} zplane 0.0 NULL",
          f'variable dz equal "-{V!r}*time"',
          f"region lid plane 0 0 {H!r} 0 0 -1 side in move NULL NULL v_dz units box",
          f"fix lid all wall/gran/region granular {law} region lid contacts",
          "compute lidf all reduce sum f_lid[4]", "variable t equal time", "variable f equal c_lidf",
          "fix nve all nve/sphere", f"timestep {DT!r}", f"neighbor {0.1 * 2 * R!r} bin",
          "neigh_modify delay 0 every 1 check yes",
          f'fix out all print {round(EVERY / DT)} "${{t}} ${{f}}" file lid.txt screen no',
          f"run {round(END / DT)}"]
    return "\n".join(s) + "\n"


def scenario(seed):
    pos, vel = packing(seed)
    law = f"{{law: spring-dashpot, stiffness: {K!r}, damping: {C!r}, friction: {MU!r}}}"
    y = ["name: lammps-compression", "dimension: 3", f"time: {{end: {END!r}, step: {DT!r}}}", f"contact: {law}",
         "walls:", "  - {name: floor, point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0]}",
         "  - {name: x0, point: [0.0, 0.0, 0.0], normal: [1.0, 0.0, 0.0]}",
         f"  - {{name: x1, point: [{W!r}, 0.0, 0.0], normal: [-1.0, 0.0, 0.0]}}",
         "  - {name: y0, point: [0.0, 0.0, 0.0], normal: [0.0, 1.0, 0.0]}",
         f"  - {{name: y1, point: [0.0, {W!r}, 0.0], normal: [0.0, -1.0, 0.0]}}",
         f"  - {{name: lid, point: [0.0, 0.0, {H!r}], normal: [0.0, 0.0, -1.0], velocity: [0.0, 0.0, {-V!r}]}}",
         "particles:"]
    y += [f"  - {{radius: {R!r}, mass: {M!r}, position: [{p[0]!r}, {p[1]!r}, {p[2]!r}], "
          f"velocity: [{v[0]!r}, {v[1]!r}, {v[2]!r}]}}" for p, v in zip(pos, vel)]
    y += [f"output: {{every: {EVERY!r}, formats: [csv]}}"]
    return "\n".join(y) + "\n"


def run_lammps(args, tmp, seed):
    d = os.path.join(tmp, f"lmp{seed}")
    os.makedirs(d, exist_ok=True)
    open(os.path.join(d, "in.lmp"), "w").write(lammps_input(seed))
    r = subprocess.run([args.lmp, "-log", "none", "-in", "in.lmp"], cwd=d, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"lammps: {r.stdout[-2000:]}")
    rows = [line.split() for line in open(os.path.join(d, "lid.txt")) if not line.startswith("#")]
    return [(float(t) * V / H, -float(f) / (W * W)) for t, f in rows]  # (strain, stress on the lid)


def run_fracdem(args, tmp, seed):
    sc = os.path.join(tmp, f"c{seed}.yaml")
    open(sc, "w").write(scenario(seed))
    out = os.path.join(tmp, f"out{seed}")
    r = subprocess.run([args.fracdem, "run", sc, "-o", out, "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"fracdem: {r.stderr}")
    lines = open(os.path.join(out, "walls.csv")).read().split("\n")
    head = lines[0].split(",")
    t, wall, fz = head.index("t"), head.index("wall"), head.index("fz")
    rows = [line.split(",") for line in lines[1:] if line]
    return [(float(r[t]) * V / H, float(r[fz]) / (W * W)) for r in rows if r[wall] == "lid"]


def window_mean(curve, lo, hi):
    vals = [s for e, s in curve if lo <= e < hi]
    return sum(vals) / len(vals)


def mean_sd(xs):
    m = sum(xs) / len(xs)
    return m, math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fracdem", required=True)
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--csv", help="write strain, stress per code and seed here")
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    seeds = list(range(1, args.seeds + 1))
    ours = {s: run_fracdem(args, tmp, s) for s in seeds}
    theirs = {s: run_lammps(args, tmp, s) for s in seeds}
    if args.csv:
        with open(args.csv, "w") as f:
            f.write("code,seed,strain,stress\n")
            for name, runs in (("fracdem", ours), ("lammps", theirs)):
                for s, curve in runs.items():
                    f.writelines(f"{name},{s},{e:.6g},{p:.6g}\n" for e, p in curve)
    ok = True
    for lo, hi in WINDOWS:
        a, sa = mean_sd([window_mean(ours[s], lo, hi) for s in seeds])
        b, sb = mean_sd([window_mean(theirs[s], lo, hi) for s in seeds])
        spread = 3.0 * math.sqrt((sa * sa + sb * sb) / len(seeds))
        print(f"strain {lo:.2f}-{hi:.2f}: fracdem {a:.4g} +- {sa:.2g} Pa, LAMMPS {b:.4g} +- {sb:.2g} Pa "
              f"(seed-to-seed standard deviations), difference {a - b:+.3g} Pa, allowed {spread:.3g}")
        if not abs(a - b) <= spread:
            ok = False
        if not (a > 3.0 * sa / math.sqrt(len(seeds)) and b > 3.0 * sb / math.sqrt(len(seeds))):
            fail(f"the stress in {lo}-{hi} is not above its noise: nothing to compare")
    if not ok:
        fail("the two codes' stresses differ beyond the seeds' spread")


if __name__ == "__main__":
    from harness import with_temporaries
    with_temporaries("lammps-compression", main)
