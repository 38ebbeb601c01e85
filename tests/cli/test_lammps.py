#!/usr/bin/python3
"""fracdem beside LAMMPS on one frictional problem with identical parameters: 27 spheres in a
periodic box, a linear normal spring (no damping), Coulomb friction mu = 0.5 with the tangential
spring 2/7 of it (LAMMPS: pair granular hooke ... tangential linear_history ... damping velocity,
fix nve/sphere), 2 ms with some 36 contacts. As dt falls the two trajectories meet, down to a
floor: LAMMPS takes the spin's part of the slip velocity with the full radii (r w) where fracdem
takes it at the contact point (r - delta/2, as both take the torques' arms), a difference of
delta/r. The floor falls with delta/r: with springs 100 times stiffer (overlaps 10 times
smaller) it is about 10 times lower.

    test_lammps.py --fracdem BUILD/bin/fracdem --lmp lmp
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

L = 0.009


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def particles():
    pos, vel = [], []
    for a in range(3):
        for b in range(3):
            for c in range(3):
                k = len(pos)
                pos.append((0.0015 + 0.003 * a + 0.0001 * ((k * 7) % 3 - 1), 0.0015 + 0.003 * b + 0.0001 * ((k * 5) % 3 - 1),
                            0.0015 + 0.003 * c + 0.0001 * ((k * 11) % 3 - 1)))
                vel.append((0.1 * ((k * 7 + 3) % 7 - 3), 0.1 * ((k * 3 + 1) % 7 - 3), 0.1 * ((k * 5 + 2) % 7 - 3)))
    return pos, vel


def lammps_input(k):
    pos, vel = particles()
    s = ["units si", "atom_style sphere", "dimension 3", "boundary p p p", "comm_modify vel yes", "newton off",
         f"region box block 0 {L} 0 {L} 0 {L}", "create_box 1 box"]
    s += [f"create_atoms 1 single {p[0]!r} {p[1]!r} {p[2]!r}" for p in pos]
    s += ["set type 1 diameter 0.0028", "set type 1 mass 1.35e-5"]
    s += [f"set atom {i + 1} vx {v[0]!r} vy {v[1]!r} vz {v[2]!r}" for i, v in enumerate(vel)]
    s += ["pair_style granular",
          f"pair_coeff * * hooke {k!r} 0.0 tangential linear_history {2.0 / 7.0 * k!r} 0.0 0.5 damping velocity",
          "fix nve all nve/sphere", "timestep ${dt}", "neighbor 0.0003 bin", "neigh_modify delay 0 every 1 check yes",
          "run ${nsteps}",
          "write_dump all custom out.txt id x y z vx vy vz omegax omegay omegaz modify sort id format float %.15g"]
    return "\n".join(s) + "\n"


def scenario(k, dt, end):
    pos, vel = particles()
    y = [f"name: lammps-friction", "dimension: 3", f"time: {{end: {end!r}, step: {dt!r}}}",
         f"contact: {{law: spring-dashpot, stiffness: {k!r}, damping: 0.0, friction: 0.5}}",
         f"domain: {{lower: [0.0, 0.0, 0.0], upper: [{L!r}, {L!r}, {L!r}], periodic: [true, true, true]}}", "particles:"]
    y += [f"  - {{radius: 0.0014, mass: 1.35e-5, position: [{p[0]!r}, {p[1]!r}, {p[2]!r}], "
          f"velocity: [{v[0]!r}, {v[1]!r}, {v[2]!r}]}}" for p, v in zip(pos, vel)]
    y += [f"output: {{every: {end!r}, formats: [csv]}}"]
    return "\n".join(y) + "\n"


def difference(args, tmp, k, dt, end=0.002):
    """Largest differences in position, velocity and spin at the end."""
    inp = os.path.join(tmp, "in.lmp")
    open(inp, "w").write(lammps_input(k))
    r = subprocess.run([args.lmp, "-log", "none", "-in", inp, "-var", "dt", repr(dt), "-var", "nsteps",
                        str(round(end / dt))], cwd=tmp, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"lammps: {r.stdout[-2000:]}")
    atoms = open(os.path.join(tmp, "out.txt")).read().split("ITEM: ATOMS")[1].strip().split("\n")[1:]
    theirs = {int(a.split()[0]) - 1: list(map(float, a.split()[1:])) for a in atoms}
    sc = os.path.join(tmp, "s.yaml")
    open(sc, "w").write(scenario(k, dt, end))
    out = os.path.join(tmp, "out")
    r = subprocess.run([args.fracdem, "run", sc, "-o", out, "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"fracdem: {r.stderr}")
    rows = list(csv.reader(open(os.path.join(out, "trajectory.csv"))))
    last = [row for row in rows[1:] if row[0] == rows[-1][0]]
    dx = dv = dw = 0.0
    for row in last:
        mine, t = [float(v) for v in row[2:11]], theirs[int(row[1])]
        for c in range(3):
            d = abs(mine[c] - t[c])
            dx = max(dx, min(d, L - d))
            dv = max(dv, abs(mine[3 + c] - t[3 + c]))
            dw = max(dw, abs(mine[6 + c] - t[6 + c]))
    return dx, dv, dw


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fracdem", required=True)
    ap.add_argument("--lmp", required=True)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    floors = {}
    for k, steps in ((6669.0, (2e-6, 5e-7, 2.5e-7)), (666900.0, (2e-7, 5e-8, 2.5e-8))):
        d = [difference(args, tmp, k, dt) for dt in steps]
        for dt, (dx, dv, dw) in zip(steps, d):
            print(f"k = {k:g} N/m, dt = {dt:g} s: |dx| {dx:.2e} m, |dv| {dv:.2e} m/s, |dw| {dw:.2e} rad/s")
        if not d[1][2] < 0.5 * d[0][2] or not d[1][1] < 0.8 * d[0][1]:
            fail(f"k = {k}: the trajectories do not come closer as dt falls: {d}")
        if abs(d[2][2] - d[1][2]) > 0.3 * d[1][2]:
            fail(f"k = {k}: no floor at the finest steps: {d}")
        floors[k] = d[2]
    soft, stiff = floors[6669.0], floors[666900.0]
    if not (stiff[2] < 0.2 * soft[2] and stiff[1] < 0.2 * soft[1]):
        fail(f"the floor does not fall with delta/r: {soft} against {stiff}")
    print(f"floors (spin) {soft[2]:.2e} and {stiff[2]:.2e} rad/s: {soft[2] / stiff[2]:.1f} times lower with "
          f"overlaps 10 times smaller")


if __name__ == "__main__":
    from harness import with_temporaries
    with_temporaries("lammps", main)
