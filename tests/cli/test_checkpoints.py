#!/usr/bin/python3
"""Checkpoints on the command line at sizes and in situations the small runs do not reach, run by
ctest one case at a time:

    test_checkpoints.py CASE --fracdem BUILD/bin/fracdem --root SOURCE_DIR

Cases: big_resume (a run of 54872 particles with friction and fractional histories, resumed from
its own checkpoint, gives the uninterrupted run's bytes), not_a_file (a named pipe, a directory
or a device given to --resume is refused at once, exit 2), second_signal (a second SIGTERM while
the checkpoint is being written leaves no temporary file, and the checkpoint before it resumes),
output_sizes (every output file of runs from 1 to 103823 particles read back whole: the CSV files
row by row, the frames and the force chains with VTK's own reader).
"""
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

from harness import ARGS, fail, main, run


# a periodic cube of spheres on a lattice with gaps of 20 um and random velocities: contacts
# begin in the first steps, fractional (calibrated) with friction
CUBE = """name: cube
dimension: 3
time: {{end: {end}, step: 1.0e-6}}
domain: {{lower: [0, 0, 0], upper: [{side}, {side}, {side}], periodic: [true, true, true]}}
contact: {{law: fractional, contact_time: 1.0e-4, restitution: 0.8, friction: 0.3}}
generate:
  - lattice: {{kind: cubic, spacing: 0.00202, counts: [{n}, {n}, {n}], origin: [0.001, 0.001, 0.001]}}
    particle: {{radius: 0.001, mass: 1.0e-5}}
    velocity: {{uniform: [-0.2, 0.2], seed: 3}}
output: {{every: {every}, formats: [{formats}]{extra}}}
"""


def ok(r, what):
    if r.returncode != 0:
        fail(f"{what}: exit {r.returncode}: {r.stderr}")


def cube(folder, name, n, end, every, formats="csv, vtk", extra=""):
    path = os.path.join(folder, name)
    open(path, "w").write(CUBE.format(end=end, side=n * 0.00202, n=n, every=every, formats=formats, extra=extra))
    return path


def snapshot(folder):
    out = {}
    for base, _, files in os.walk(folder):
        for f in files:
            if f == ".fracdem.lock" or f == "summary.json":  # (the summary holds timings)
                continue
            p = os.path.join(base, f)
            out[os.path.relpath(p, folder)] = open(p, "rb").read()
    return out


# ------------------------------------------------------------------------------------------------
def case_big_resume():
    """38^3 = 54872 particles (the checkpoint about 9 MB): 20 steps in one run, and 10 steps then 10
    more resumed from the first run's own checkpoint; every output file the same bytes."""
    tmp = tempfile.mkdtemp()
    first = cube(tmp, "first.yaml", 38, 1.0e-5, 1.0e-5)
    whole = cube(tmp, "whole.yaml", 38, 2.0e-5, 1.0e-5)
    ok(run(["run", whole, "-o", os.path.join(tmp, "whole"), "--quiet"]), "the uninterrupted run")
    part = os.path.join(tmp, "part")
    ok(run(["run", first, "-o", part, "--quiet"]), "the first half")
    ck = os.path.join(part, "checkpoint.fdc")
    size = os.path.getsize(ck)
    if size < (1 << 20):
        fail(f"the checkpoint is {size} bytes: too small to test the sizes it is meant to")
    r = run(["run", whole, "-o", part, "--resume", ck, "--quiet"])
    ok(r, "the resume from the run's own checkpoint")
    a, b = snapshot(os.path.join(tmp, "whole")), snapshot(part)
    if a.keys() != b.keys():
        fail(f"different files: {sorted(a.keys() ^ b.keys())}")
    for name in a:
        if a[name] != b[name]:
            fail(f"{name} differs from the uninterrupted run's")
    rows = a["trajectory.csv"].count(b"\n") - 1
    print(f"54872 particles: a {size / 1e6:.1f} MB checkpoint resumes to the uninterrupted run's bytes "
          f"({len(a)} files, {rows} trajectory rows)")


def case_not_a_file():
    """--resume given a named pipe with no writer (it blocked for ever), a directory or a device:
    exit 2 at once, naming what it is."""
    tmp = tempfile.mkdtemp()
    src = cube(tmp, "s.yaml", 4, 1.0e-5, 1.0e-5)
    pipe = os.path.join(tmp, "pipe.fdc")
    os.mkfifo(pipe)
    for target, want in ((pipe, "a named pipe"), (tmp, "a directory"), ("/dev/null", "a device or another special file")):
        t0 = time.monotonic()
        r = run(["run", src, "-o", os.path.join(tmp, "out"), "--resume", target], timeout=60)
        took = time.monotonic() - t0
        if r.returncode != 2 or want not in r.stderr or took > 15:
            fail(f"{target}: exit {r.returncode} after {took:.1f} s: {r.stderr!r}")
    if os.path.exists(os.path.join(tmp, "out")):
        fail("a refused resume created the output directory")
    print("a named pipe, a directory and a device refused as checkpoints, exit 2 at once")


def case_second_signal():
    """SIGTERM, then a second SIGTERM the moment checkpoint.fdc.tmp appears (the run exits at once):
    no temporary file is left, and the checkpoint the run wrote before (every 20 steps) resumes it. Repeated; the
    temporary file is seen on most tries (a 9 MB checkpoint takes milliseconds to write)."""
    tmp = tempfile.mkdtemp()
    src = cube(tmp, "long.yaml", 38, 1.0, 1.0, formats="csv", extra=", checkpoint_every: 2.0e-5")
    hits = 0
    for attempt in range(6):
        out = os.path.join(tmp, f"out-{attempt}")
        p = subprocess.Popen([ARGS.fracdem, "run", src, "-o", out, "--quiet"], stderr=subprocess.PIPE, text=True)
        err = []
        reader = threading.Thread(target=lambda: err.append(p.stderr.read()))
        reader.start()
        # well into the run: after its first checkpoint
        deadline = time.monotonic() + 120
        while not os.path.exists(os.path.join(out, "checkpoint.fdc")) and p.poll() is None:
            if time.monotonic() > deadline:
                fail(f"try {attempt}: no checkpoint after 120 s")
            time.sleep(0.01)
        time.sleep(0.1 * attempt)
        p.send_signal(signal.SIGTERM)
        tmpfile = os.path.join(out, "checkpoint.fdc.tmp")
        deadline = time.monotonic() + 30
        seen = False
        while p.poll() is None and time.monotonic() < deadline:
            if os.path.exists(tmpfile):
                p.send_signal(signal.SIGTERM)
                seen = True
                break
        p.wait(timeout=60)
        reader.join()
        hits += seen
        left = [f for f in os.listdir(out) if f.endswith(".tmp")]
        if left:
            fail(f"try {attempt}: {left} left behind (exit {p.returncode}, {err})")
        if p.returncode != 128 + signal.SIGTERM:
            fail(f"try {attempt}: exit {p.returncode}: {err}")
        # the checkpoint before the interrupted one is whole: a run resumes from it (and is stopped)
        q = subprocess.Popen([ARGS.fracdem, "run", src, "-o", os.path.join(tmp, f"again-{attempt}"), "--quiet",
                              "--resume", os.path.join(out, "checkpoint.fdc")], stderr=subprocess.PIPE, text=True)
        time.sleep(1.0)
        q.send_signal(signal.SIGTERM)
        again = q.communicate(timeout=60)[1]
        if q.returncode != 128 + signal.SIGTERM or "resume with --resume" not in again:
            fail(f"try {attempt}: the checkpoint left does not resume: exit {q.returncode}, {again!r}")
    if hits == 0:
        fail("the temporary checkpoint was never seen: the test did not test the second signal")
    print(f"a second SIGTERM during the checkpoint's write ({hits} of 6 tries): no temporary file left")


def case_output_sizes():
    """The other writers across the same sizes as the checkpoint's: n^3 particles for n = 1, 3, 10,
    28 (21952: a 512 KiB array of positions), 36 (46656: 1 MiB) and 47 (103823), two frames with
    csv, vtk and forces. Each frame read back with VTK lists every particle by id at the CSV's
    position and velocity (to the last digit the CSV holds), and each chains file has one line per
    row of forces.csv at that frame."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from test_cli import vtk_module
    import numpy as np
    vtk = vtk_module()
    tmp = tempfile.mkdtemp()
    for n in (1, 3, 10, 28, 36, 47):
        src = cube(tmp, f"n{n}.yaml", max(n, 6), 2.0e-6, 1.0e-6, formats="csv, vtk, forces")
        text = open(src).read().replace(f"counts: [{max(n, 6)}, {max(n, 6)}, {max(n, 6)}]", f"counts: [{n}, {n}, {n}]")
        open(src, "w").write(text)
        out = os.path.join(tmp, f"out{n}")
        ok(run(["run", src, "-o", out, "--quiet"]), f"{n}^3 particles")
        traj = np.loadtxt(os.path.join(out, "trajectory.csv"), delimiter=",", skiprows=1, ndmin=2)
        forces = open(os.path.join(out, "forces.csv")).read().splitlines()[1:]
        if traj.shape != (3 * n ** 3, 11):
            fail(f"{n}^3: trajectory.csv has {traj.shape} values, not 3 frames of {n ** 3} rows of 11")
        for k, t in enumerate((0.0, 1.0e-6, 2.0e-6)):
            rows = traj[np.abs(traj[:, 0] - t) < 1e-12]
            reader = vtk.vtkXMLPolyDataReader()
            reader.SetFileName(os.path.join(out, "vtk", f"frame_{k:06d}.vtp"))
            reader.Update()
            poly = reader.GetOutput()
            ids = vtk.vtk_to_numpy(poly.GetPointData().GetArray("id"))
            pts = vtk.vtk_to_numpy(poly.GetPoints().GetData())
            vel = vtk.vtk_to_numpy(poly.GetPointData().GetArray("velocity"))
            if poly.GetNumberOfPoints() != n ** 3 or poly.GetNumberOfVerts() != n ** 3 or \
                    not np.array_equal(ids, rows[:, 1].astype(np.int64)):
                fail(f"{n}^3, frame {k}: {poly.GetNumberOfPoints()} points, ids not the CSV's")
            if np.max(np.abs(pts - rows[:, 2:5])) > 1e-15 or np.max(np.abs(vel - rows[:, 5:8])) > 1e-13:
                fail(f"{n}^3, frame {k}: positions or velocities differ from the CSV's")
            reader = vtk.vtkXMLPolyDataReader()
            reader.SetFileName(os.path.join(out, "vtk", f"chains_{k:06d}.vtp"))
            reader.Update()
            lines = reader.GetOutput().GetNumberOfLines()
            want = sum(1 for r in forces if abs(float(r.split(",", 1)[0]) - t) < 1e-12)
            if lines != want:
                fail(f"{n}^3, frame {k}: {lines} force chains, {want} rows of forces.csv")
    print("every output read back whole from 1 to 103823 particles (CSV, VTK frames, force chains)")


if __name__ == "__main__":
    main(globals())
