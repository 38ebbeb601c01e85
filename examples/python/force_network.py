#!/usr/bin/python3
"""The force network of a packing, drawn from a run's output files.

The script reads what a run wrote (the `forces` output format: forces.csv; trajectory.csv; and the
last VTK frame for the radii, which trajectory.csv does not hold) into numpy arrays, and draws the
last frame: the particles, and a line between the centres of each touching pair (from the centre
to the contact point for a wall) whose width grows with the normal force. Beside it, the normal
forces' distribution (the few strong chains carry much of the load: an exponential tail).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/force_network.py            # runs a packing first
    PYTHONPATH=build/python /usr/bin/python3 examples/python/force_network.py OUTPUT_DIR -o chains.png

OUTPUT_DIR is a run's output directory, from `fracdem run` or Python, whose scenario has
`output: {formats: [csv, vtk, forces]}`. Without one, the script runs a small 2-D packing itself
(400 discs settling under gravity into a box, about 6 s on one core) into out/python/force_network
and draws that. A 3-D run is drawn projected on its x-z plane.
"""
import argparse
import csv
import glob
import math
import os
import re
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import EllipseCollection, LineCollection


def packing():
    """Discs dropped at random into a box, settled under gravity: frictional spring-dashpot contacts."""
    return {
        "name": "force-network",
        "dimension": 2,
        "time": {"end": 0.3, "step": 4.0e-6},
        "gravity": [0.0, -9.81],
        "contact": {"law": "spring-dashpot", "contact_time": 2.0e-4, "restitution": 0.3, "friction": 0.5},
        "materials": {"grain": {"density": 2500.0}},
        "walls": [
            {"name": "floor", "point": [0.0, 0.0], "normal": [0.0, 1.0]},
            {"name": "left", "point": [0.0, 0.0], "normal": [1.0, 0.0]},
            {"name": "right", "point": [0.04, 0.0], "normal": [-1.0, 0.0]},
        ],
        "generate": [{
            "random": {"region": {"lower": [0.0, 0.0], "upper": [0.04, 0.08]}, "count": 400, "seed": 2},
            "particle": {"material": "grain", "radius": {"uniform": [0.0008, 0.0012]}},
        }],
        # frames every 10 ms; `forces` adds forces.csv (and the chains for ParaView)
        "output": {"every": 0.01, "formats": ["csv", "vtk", "forces"]},
    }


def run_packing(directory):
    import fracdem  # only needed to make the run

    start = time.perf_counter()
    # leaving the block finishes the run's files; events() is not asked for, so none are kept
    with fracdem.Simulation(packing(), output=directory, keep_events=False) as sim:
        sim.run()
    print(f"ran {len(sim)} discs to t = {sim.time:g} s into {directory} ({time.perf_counter() - start:.1f} s)")


# -- reading the outputs

def last_frame(directory):
    """t, ids, positions (n, 3) of trajectory.csv's last frame."""
    data = np.loadtxt(os.path.join(directory, "trajectory.csv"), delimiter=",", skiprows=1, ndmin=2)
    t = data[-1, 0]
    frame = data[data[:, 0] == t]
    return t, frame[:, 1].astype(np.int64), frame[:, 2:5]


def contact_forces(directory, t):
    """The touching contacts at time t from forces.csv: i, j (ids; -1 for a wall), normal force (N)
    and contact point (n, 3)."""
    i, j, normal, point = [], [], [], []
    with open(os.path.join(directory, "forces.csv")) as f:
        for row in csv.DictReader(f):
            if not math.isclose(float(row["t"]), t, rel_tol=1e-12):
                continue
            i.append(int(row["i"]))
            j.append(-1 if row["j"].startswith("wall:") else int(row["j"]))  # a wall is named, not numbered
            normal.append(float(row["normal"]))
            point.append([float(row["cx"]), float(row["cy"]), float(row["cz"])])
    return np.array(i, dtype=np.int64), np.array(j, dtype=np.int64), np.array(normal), np.array(point).reshape(-1, 3)


VTK_TYPES = {"Float64": "<f8", "Float32": "<f4", "Int64": "<i8", "Int32": "<i4", "UInt8": "u1"}


def vtp_point_data(path):
    """The named arrays of a VTK frame as fracdem writes it (raw appended data, each block a UInt64
    byte count and the values), and the frame's time."""
    with open(path, "rb") as f:
        raw = f.read()
    head, _, tail = raw.partition(b'<AppendedData encoding="raw">')
    blob = tail[tail.index(b"_") + 1:]  # the blocks begin after the underscore; offsets count from there
    time_value = float(re.search(rb'Name="TimeValue"[^>]*>([^<]+)<', head).group(1))
    arrays = {}
    for tag in re.finditer(rb"<DataArray ([^>]*)/>", head):
        attr = dict(re.findall(r'(\w+)="([^"]*)"', tag.group(1).decode()))
        if "Name" not in attr or attr.get("format") != "appended":
            continue
        at = int(attr["offset"])
        size = int(np.frombuffer(blob, "<u8", 1, at)[0])
        values = np.frombuffer(blob[at + 8:at + 8 + size], VTK_TYPES[attr["type"]])
        n = int(attr.get("NumberOfComponents", 1))
        arrays[attr["Name"]] = values if n == 1 else values.reshape(-1, n)
    return time_value, arrays


def radii(directory, t):
    """The radii by id, from the last VTK frame (which must be the frame at time t)."""
    frames = sorted(glob.glob(os.path.join(directory, "vtk", "frame_*.vtp")))
    if not frames:
        raise SystemExit(f"force_network.py: no VTK frames in {directory}: the radii come from them "
                         "(write the vtk format too)")
    t_vtk, a = vtp_point_data(frames[-1])
    if not np.isclose(t_vtk, t, rtol=1e-9, atol=0.0):
        raise SystemExit(f"force_network.py: the last VTK frame is at t = {t_vtk:g} s, trajectory.csv's at {t:g} s")
    return dict(zip(a["id"].tolist(), a["radius"].tolist()))


# -- the picture

def draw(directory, out):
    t, ids, x = last_frame(directory)
    r_of = radii(directory, t)
    i, j, normal, point = contact_forces(directory, t)
    plane = [0, 1] if np.all(x[:, 2] == 0.0) else [0, 2]  # 2-D runs lie in x-y; a 3-D one is seen from the side
    row = {k: n for n, k in enumerate(ids.tolist())}
    xi = x[[row[k] for k in i]]
    # a pair's line joins the two centres; a wall's joins the centre to the contact point
    # (a pair across a periodic boundary is drawn between the centres as they lie, across the box)
    xj = np.where((j >= 0)[:, None], x[[row[k] if k >= 0 else 0 for k in j]], point)
    touching = normal > 0.0  # the forces' network: a contact pulling (damping as it opens) is left out
    if not touching.any():
        raise SystemExit(f"force_network.py: no contact presses at t = {t:g} s in {directory}")
    p_mean, p_max = normal[touching].mean(), normal[touching].max()

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 6), gridspec_kw={"width_ratios": [1.6, 1]})
    d = 2e3 * np.array([r_of[k] for k in ids.tolist()])
    ax.add_collection(EllipseCollection(d, d, 0.0, units="xy", offsets=1e3 * x[:, plane],
                                        offset_transform=ax.transData, facecolor="0.93", edgecolor="0.6",
                                        linewidth=0.4))
    segments = 1e3 * np.stack([xi[:, plane], xj[:, plane]], axis=1)[touching]
    lines = LineCollection(segments, linewidths=6.0 * normal[touching] / p_max,  # the strongest 6 points wide
                           array=normal[touching] / p_mean, cmap="plasma", capstyle="round")
    ax.add_collection(lines)
    fig.colorbar(lines, ax=ax, label="normal force / mean", shrink=0.7)
    lo, hi = (x[:, plane] - 1.2 * max(r_of.values())).min(0), (x[:, plane] + 1.2 * max(r_of.values())).max(0)
    ax.set_xlim(1e3 * lo[0], 1e3 * hi[0])
    ax.set_ylim(1e3 * min(lo[1], 0.0), 1e3 * hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("xyz"[plane[0]] + " (mm)")
    ax.set_ylabel("xyz"[plane[1]] + " (mm)")
    ax.set_title(f"{len(ids)} particles, {touching.sum()} contacts at t = {t:g} s (width: normal force)", fontsize=10)

    # the distribution of P / <P> over the pairs and the walls' contacts
    bins = np.linspace(0.0, max(6.0, np.ceil(p_max / p_mean)), 31)
    bx.hist(normal[touching] / p_mean, bins=bins, density=True, color="C0", alpha=0.7, label="contacts")
    bx.plot(bins, np.exp(-bins), "k--", lw=0.8, label="exp(-P / <P>)")
    bx.set_yscale("log")
    bx.set_xlabel("normal force / mean")
    bx.set_ylabel("probability density")
    bx.set_title(f"mean normal force {p_mean:.3g} N, largest {p_max:.3g} N", fontsize=10)
    bx.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=110)
    print(f"t = {t:g} s: {len(ids)} particles, {touching.sum()} contacts ({(j < 0).sum()} on walls), "
          f"mean normal force {p_mean:.3g} N, largest {p_max:.3g} N")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("directory", nargs="?", help="a run's output directory (default: run a packing first)")
    p.add_argument("-o", "--output", default=os.path.join("out", "python", "force_network.png"),
                   help="the PNG to write (default out/python/force_network.png)")
    args = p.parse_args()
    directory = args.directory
    if directory is None:
        directory = os.path.join("out", "python", "force_network")
        run_packing(directory)
    for name in ("trajectory.csv", "forces.csv"):
        if not os.path.exists(os.path.join(directory, name)):
            raise SystemExit(f"force_network.py: no {name} in {directory} (the scenario's output.formats "
                             "needs csv and forces)")
    draw(directory, args.output)
    print(f"force_network.py: wrote {args.output}")


if __name__ == "__main__":
    main()
