#!/usr/bin/python3
"""Writes hopper.stl: a conical hopper (ASCII STL, millimetres), its outlet of radius 6 mm at
z = 0 widening at 30 degrees from the vertical to a radius of 30 mm, and a vertical bin of that
radius above it up to z = 100 mm: one mesh with a crease where the cone meets the bin. The
triangles' normals face the axis, where the particles are."""
import math
import os

N = 72  # segments around


def ring(r, z):
    return [(r * math.cos(2 * math.pi * k / N), r * math.sin(2 * math.pi * k / N), z) for k in range(N)]


def band(lower, upper):
    tris = []
    for k in range(N):
        a, b = lower[k], lower[(k + 1) % N]
        c, d = upper[(k + 1) % N], upper[k]
        # counter-clockwise seen from the axis: the normal (b - a) x (c - a) points inwards
        tris += [(a, d, c), (a, c, b)]
    return tris


def main():
    r_out, r_bin, z_top = 6.0, 30.0, 100.0
    z_cone = (r_bin - r_out) / math.tan(math.radians(30.0))
    rings = [ring(r_out + (r_bin - r_out) * q / 6, z_cone * q / 6) for q in range(7)]
    rings += [ring(r_bin, z_cone + (z_top - z_cone) * q / 4) for q in range(1, 5)]
    tris = []
    for q in range(len(rings) - 1):
        tris += band(rings[q], rings[q + 1])
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "hopper.stl")
    with open(path, "w") as f:
        f.write("solid hopper\n")
        for t in tris:
            f.write("  facet normal 0 0 0\n    outer loop\n")
            for v in t:
                f.write(f"      vertex {v[0]:.9g} {v[1]:.9g} {v[2]:.9g}\n")
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid hopper\n")
    print(f"{path}: {len(tris)} triangles, the cone {z_cone:.3f} mm high")


if __name__ == "__main__":
    main()
