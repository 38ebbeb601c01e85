#!/usr/bin/python3
"""fracdem scenarios of the peers' problems (lammps_gas.in, lammps_bed.in in this folder):

  gas  N = n^3 spheres of d = 2.8 mm, m = 1.35e-5 kg on a simple-cubic lattice of spacing d in a
       periodic cube, velocities uniform in [-0.1, 0.1] m/s per component, no gravity;
  bed  the same spheres on a lattice of spacing 1.05 d falling under gravity 9.81 onto a floor at
       z = 0, periodic in x and y, velocities uniform in [-0.05, 0.05] m/s.

Both: normal-only spring-dashpot k = 6669 N/m, c = m_eff gamma_n with gamma_n = 2107 1/s (LAMMPS's
gran/hooke convention: c = 0.01422 N s/m for a pair, 0.02844 N s/m for the floor), step 2e-6 s,
velocity Verlet, neighbour skin 0.1 d. `--alpha A` makes the law fractional of order A with the same
k and c (K = c^A k^(1-A)), fast history; `--friction MU` adds Coulomb friction (tangential spring
2/7 k, no tangential damping: LAMMPS's gran/hooke/history 6669 NULL 2107 0 MU 0).

    scenario.py gas|bed N_PER_SIDE STEPS [--alpha A] [--friction MU] > scenario.yaml
"""
import argparse

ap = argparse.ArgumentParser()
ap.add_argument("problem", choices=["gas", "bed"])
ap.add_argument("n", type=int)
ap.add_argument("steps", type=int)
ap.add_argument("--alpha", type=float)
ap.add_argument("--friction", type=float, help="Coulomb mu (tangential spring 2/7 k, no tangential damping)")
a = ap.parse_args()
n, d, m, dt = a.n, 0.0028, 1.35e-5, 2.0e-6
end = a.steps * dt
c_pair, c_wall = 0.5 * m * 2107.0, m * 2107.0
mu = f", friction: {a.friction!r}" if a.friction else ""
if a.alpha is None:
    law = f"{{law: spring-dashpot, stiffness: 6669.0, damping: {c_pair!r}{mu}}}"
    wall_law = f"{{between: [grain, floor], stiffness: 6669.0, damping: {c_wall!r}{mu}}}"
else:
    law = f"{{law: fractional, alpha: {a.alpha!r}, stiffness: 6669.0, damping: {c_pair!r}, history: fast{mu}}}"
    wall_law = f"{{between: [grain, floor], stiffness: 6669.0, damping: {c_wall!r}{mu}}}"
print(f"name: {a.problem}-n{n}\ndimension: 3\ntime: {{end: {end!r}, step: {dt!r}}}\ncontact: {law}")
print(f"neighbor: {{method: verlet-list, skin: {0.1 * d!r}}}")
print("materials: {grain: {density: 1000.0}}")
if a.problem == "gas":
    L = n * d
    print(f"domain: {{lower: [0.0, 0.0, 0.0], upper: [{L!r}, {L!r}, {L!r}], periodic: [true, true, true]}}")
    sp, vmax = d, 0.1
    origin = [d / 2] * 3
else:
    sp, vmax = 1.05 * d, 0.05
    L = n * sp
    print("gravity: [0.0, 0.0, -9.81]")
    print(f"domain: {{lower: [0.0, 0.0, 0.0], upper: [{L!r}, {L!r}, {2 * L!r}], periodic: [true, true, false]}}")
    print("walls:\n  - {name: floor, point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0]}")
    print(f"interactions:\n  - {wall_law}")
    origin = [sp / 2] * 3
print(f"""generate:
  - lattice: {{kind: cubic, spacing: {sp!r}, counts: [{n}, {n}, {n}], origin: {origin!r}}}
    particle: {{material: grain, radius: {d / 2!r}, mass: {m!r}}}
    velocity: {{uniform: [{-vmax!r}, {vmax!r}], seed: 4928459}}
output: {{every: {end!r}, formats: []}}""")
