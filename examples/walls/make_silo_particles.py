#!/usr/bin/python3
"""Writes silo_particles.csv: 2900 spheres of 2 mm (glass, 2500 kg/m^3) at random places inside the
silo (radius 20 mm), none overlapping, in a column up to 70 mm above its floor: they fall and
settle into a random packing before the outlet opens."""
import math
import os
import random

R, r, n, top = 0.02, 0.001, 2900, 0.07
mass = 2500.0 * 4.0 / 3.0 * math.pi * r ** 3
rng = random.Random(7)
cells = {}  # a grid of cells of one diameter: the candidates' neighbours


def free(p):
    c = tuple(int(math.floor(v / (2 * r))) for v in p)
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            for dz in (-1, 0, 1):
                for q in cells.get((c[0] + dx, c[1] + dy, c[2] + dz), ()):
                    if sum((a - b) ** 2 for a, b in zip(p, q)) < (2 * r + 1e-5) ** 2:
                        return False
    return True


placed = []
while len(placed) < n:
    rho, phi = (R - r - 2e-4) * math.sqrt(rng.random()), 2 * math.pi * rng.random()
    p = (rho * math.cos(phi), rho * math.sin(phi), r + 2e-4 + (top - r) * rng.random())
    if free(p):
        placed.append(p)
        cells.setdefault(tuple(int(math.floor(v / (2 * r))) for v in p), []).append(p)
path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "silo_particles.csv")
with open(path, "w") as f:
    f.write("radius,mass,x,y,z,vx,vy,vz\n")
    for p in placed:
        f.write(f"{r},{mass:.10g},{p[0]:.10g},{p[1]:.10g},{p[2]:.10g},0,0,0\n")
print(f"{path}: {len(placed)} particles")
