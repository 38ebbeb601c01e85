#!/usr/bin/python3
"""End-to-end tests of the fracdem command line (docs/scenario.md), run by ctest one case at a time:

    test_cli.py CASE --fracdem BUILD/bin/fracdem --root SOURCE_DIR

Cases: version, broken, golden, resume, interrupt, checkpoint_errors, vtk, walls, kill, progress, friction,
calibrate, unstable, paper_fig2, paper_fig3, paper_fig4. `golden --update` rewrites the stored outputs (after a deliberate change).
"""
import argparse
import csv
import filecmp
import json
import math
import os
import pty
import random
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

ARGS = None


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def run(args, cwd=None, timeout=600):
    return subprocess.run([ARGS.fracdem] + args, cwd=cwd, capture_output=True, text=True, timeout=timeout)


def particle_frames(pvd):
    """The particles' frames a collection lists (part 0; part 1 holds the walls' surfaces)."""
    return [d for d in ET.parse(pvd).getroot().find("Collection").findall("DataSet") if d.get("part") == "0"]


def scenario_path(*parts):
    return os.path.join(ARGS.root, "tests", "scenarios", *parts)


def with_end(src, dst, end):
    """A copy of scenario `src` whose time.end is `end`."""
    text = open(src).read()
    import re
    new, n = re.subn(r"end: [0-9.e+-]+", f"end: {end!r}", text, count=1)
    if n != 1:
        fail(f"no time.end in {src}")
    open(dst, "w").write(new)


def vtk_module():
    """VTK's Python classes from whichever module is installed: python3-vtk9's or ParaView's (the
    two packages conflict; both ship vtkmodules, only python3-vtk9 the 'vtk' umbrella)."""
    import types
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkVersion
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    return types.SimpleNamespace(vtkXMLPolyDataReader=vtkXMLPolyDataReader, vtkVersion=vtkVersion,
                                 vtk_to_numpy=vtk_to_numpy)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


# ------------------------------------------------------------------------------------------------
def case_version():
    r = run(["--version"])
    if r.returncode != 0 or not r.stdout.startswith("fracdem "):
        fail(f"--version: {r.returncode} {r.stdout!r}")
    r = run(["--help"])
    if r.returncode != 0 or "run" not in r.stdout or "calibrate" not in r.stdout:
        fail("--help does not list the commands")
    for bad in (["run"], ["frobnicate"], ["run", "x.yaml", "--threads", "0"], ["calibrate", "--restitution", "0.5"]):
        r = run(bad)
        if r.returncode != 2:
            fail(f"{bad}: exit {r.returncode}, want 2")
    r = run(["run", "/nonexistent/scenario.yaml"])
    if r.returncode != 2 or "fracdem: error: /nonexistent/scenario.yaml: cannot read the scenario file" not in r.stderr:
        fail(f"missing scenario: {r.returncode} {r.stderr!r}")


def case_broken():
    """The corpus of broken inputs (tests/scenarios/broken/, with a directory given as the scenario
    and as a particle file): each one exit 2 with exactly the expected FILE:LINE:COL messages, fast,
    and no output directory created. Then what a CSV reader should take: a UTF-8 byte-order mark
    and '#' comment lines."""
    folder = tempfile.mkdtemp()
    shutil.rmtree(folder)
    shutil.copytree(scenario_path("broken"), folder)
    os.mkdir(os.path.join(folder, "directory.yaml"))
    expected = {"directory.yaml": ["fracdem: error: directory.yaml: this is a directory, not a scenario file"]}
    for line in open(os.path.join(folder, "expected.tsv")):
        name, message = line.rstrip("\n").split("\t", 1)
        expected.setdefault(name, []).append("fracdem: error: " + message)
    files = sorted(f for f in os.listdir(folder) if f.endswith(".yaml"))
    if sorted(expected) != files:
        fail(f"expected.tsv and the broken scenarios differ: {sorted(set(files) ^ set(expected))}")
    slowest = 0.0
    for name in files:
        out = os.path.join(folder, "never-made")
        for command in (["check", name], ["run", name, "-o", out]):
            t0 = time.monotonic()
            r = run(command, cwd=folder, timeout=60)
            slowest = max(slowest, time.monotonic() - t0)
            lines = r.stderr.splitlines()
            got = [l for l in lines if l.startswith("fracdem: error:")]
            if r.returncode != 2 or got != expected[name] or len(lines) != len(got):
                fail(f"{command}: exit {r.returncode}\n got:  {lines}\n want: {expected[name]}")
            if os.path.exists(out):
                fail(f"{command} created the output directory")
    if slowest > 5.0:
        fail(f"a broken input took {slowest:.1f} s to refuse")
    # accepted: a byte-order mark, comment lines
    tmp = tempfile.mkdtemp()
    open(os.path.join(tmp, "p.csv"), "wb").write(
        b"\xef\xbb\xbf# made by hand\nradius,mass,x,vx\n# the first particle\n0.001,1e-5,0.05,0.0\n")
    open(os.path.join(tmp, "s.yaml"), "w").write(
        "dimension: 1\ntime: {end: 0.01, step: 1.0e-6}\n"
        "contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}\ngenerate:\n  - file: p.csv\n")
    r = run(["check", "s.yaml"], cwd=tmp)
    if r.returncode != 0 or "ok: 1 particle, 0 walls" not in r.stdout:
        fail(f"a CSV with a byte-order mark and comments: exit {r.returncode}: {r.stdout} {r.stderr}")
    print(f"{len(files)} broken scenarios rejected with located messages (slowest {slowest:.2f} s); "
          "a byte-order mark and comment lines accepted")


def compare_csv(got_path, want_path, rel=1e-8, abs_scale=1e-12):
    got, want = read_csv(got_path), read_csv(want_path)
    if len(got) != len(want):
        fail(f"{got_path}: {len(got)} rows, golden {len(want)}")
    worst = 0.0
    for r, (g, w) in enumerate(zip(got, want)):
        if len(g) != len(w):
            fail(f"{got_path}:{r + 1}: {len(g)} fields, golden {len(w)}")
        for a, b in zip(g, w):
            if a == b:
                continue
            try:
                x, y = float(a), float(b)
            except ValueError:
                fail(f"{got_path}:{r + 1}: '{a}' != golden '{b}'")
            if abs(x - y) > rel * abs(y) + abs_scale:
                fail(f"{got_path}:{r + 1}: {x!r} differs from golden {y!r} by more than {rel} relative")
            worst = max(worst, abs(x - y) / max(abs(y), 1e-300))
    return worst


def case_golden():
    folder = scenario_path("golden")
    for name in sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".yaml")):
        out = tempfile.mkdtemp()
        r = run(["run", os.path.join(folder, name + ".yaml"), "-o", out, "--quiet"])
        if r.returncode != 0:
            fail(f"{name}: exit {r.returncode}: {r.stderr}")
        store = os.path.join(folder, name)
        files = ["trajectory.csv", "energy.csv", "contacts.csv", "clusters.csv"]
        if ARGS.update:
            os.makedirs(store, exist_ok=True)
            for f in files:
                shutil.copy(os.path.join(out, f), os.path.join(store, f))
            print(f"{name}: golden outputs rewritten")
            continue
        worst = max(compare_csv(os.path.join(out, f), os.path.join(store, f)) for f in files)
        print(f"{name}: matches its golden outputs (largest relative difference {worst:.1e}, tolerance 1e-8)")


def outputs_identical(a, b):
    """Every output but summary.json (which holds timings) byte for byte, frames included."""
    names = sorted(set(os.listdir(a)) | set(os.listdir(b)))
    for n in names:
        if n in ("summary.json", ".fracdem.lock"):  # timings; the pid of the run that held the directory
            continue
        pa, pb = os.path.join(a, n), os.path.join(b, n)
        if os.path.isdir(pa):
            outputs_identical(pa, pb)
            continue
        if not os.path.exists(pa) or not os.path.exists(pb):
            fail(f"{n} is in only one of {a}, {b}")
        if not filecmp.cmp(pa, pb, shallow=False):
            fail(f"{pa} and {pb} differ")
    return len(names)


def resumed_identical(src, full, part, t_mid, tmp):
    """Run src to t_mid into part, resume it from that checkpoint to the end: the outputs must be
    those of the uninterrupted run in full (their number is returned)."""
    short = os.path.join(tmp, "short.yaml")
    with_end(src, short, t_mid)
    if run(["run", short, "-o", part, "--quiet"]).returncode != 0:
        fail("the short run failed")
    ck = os.path.join(tmp, f"at-{t_mid}.fdc")
    shutil.copy(os.path.join(part, "checkpoint.fdc"), ck)
    r = run(["run", src, "-o", part, "--resume", ck, "--quiet"])
    if r.returncode != 0:
        fail(r.stderr)
    return outputs_identical(full, part)


def case_resume():
    """A run stopped at 0.013 s and resumed to 0.03 s gives the same bytes as one run to 0.03 s."""
    tmp = tempfile.mkdtemp()
    full, part = os.path.join(tmp, "full"), os.path.join(tmp, "part")
    src = scenario_path("cohesive2d.yaml")
    r = run(["run", src, "-o", full, "--quiet"])
    if r.returncode != 0:
        fail(r.stderr)
    n = resumed_identical(src, full, part, 0.013, tmp)
    summary = json.load(open(os.path.join(full, "summary.json")))
    if summary["steps"] != 15000 or summary["contacts_open"] == 0:
        fail(f"unexpected run: {summary}")
    print(f"resumed run identical to the uninterrupted one ({n} outputs, {summary['contacts_open']} contacts open)")


def case_interrupt():
    """Ctrl-C writes a checkpoint and exits 130; resuming from it gives the uninterrupted bytes."""
    tmp = tempfile.mkdtemp()
    full, part = os.path.join(tmp, "full"), os.path.join(tmp, "part")
    src = os.path.join(tmp, "long.yaml")
    with_end(scenario_path("cohesive2d.yaml"), src, 0.12)  # a few seconds: time to interrupt it
    if run(["run", src, "-o", full, "--quiet"]).returncode != 0:
        fail("the uninterrupted run failed")
    for attempt in range(5):
        shutil.rmtree(part, ignore_errors=True)
        p = subprocess.Popen([ARGS.fracdem, "run", src, "-o", part, "--quiet"], stderr=subprocess.PIPE, text=True)
        time.sleep(0.3 + 0.2 * attempt)
        p.send_signal(signal.SIGINT)
        err = p.communicate(timeout=120)[1]
        if p.returncode == 0:
            continue  # finished before the signal: try a shorter wait
        if p.returncode != 130 or "resume with --resume" not in err:
            fail(f"Ctrl-C: exit {p.returncode}, {err!r}")
        if json.load(open(os.path.join(part, "summary.json")))["status"] != "interrupted":
            fail("the summary does not say interrupted")
        ck = os.path.join(tmp, "interrupted.fdc")
        shutil.copy(os.path.join(part, "checkpoint.fdc"), ck)
        r = run(["run", src, "-o", part, "--resume", ck, "--quiet"])
        if r.returncode != 0:
            fail(r.stderr)
        outputs_identical(full, part)
        print(f"interrupted, checkpointed, resumed: identical to the uninterrupted run")
        return
    fail("the run always finished before Ctrl-C reached it")


def case_pour():
    """Pouring and draining at once: every frame lists the particles alive then, by id; an id
    appears over one stretch of frames (inserted, then removed, never reused); the VTK frames hold
    the same particles; and a run resumed from a checkpoint taken mid-pour gives the same bytes."""
    vtk = vtk_module()
    vtk_to_numpy = vtk.vtk_to_numpy
    tmp = tempfile.mkdtemp()
    full, part = os.path.join(tmp, "full"), os.path.join(tmp, "part")
    src = scenario_path("pour.yaml")
    r = run(["run", src, "-o", full, "--quiet"])
    if r.returncode != 0:
        fail(r.stderr)
    summary = json.load(open(os.path.join(full, "summary.json")))
    if summary["particles_inserted"] != 150 or summary["particles_removed"] < 20 or summary["particles"] < 20:
        fail(f"unexpected run: {summary}")
    if summary["particles"] + summary["particles_removed"] != 151:
        fail(f"particles lost or doubled: {summary}")
    frames = {}
    for row in read_csv(os.path.join(full, "trajectory.csv"))[1:]:
        frames.setdefault(row[0], []).append(int(row[1]))
    times = list(frames)
    seen_in = {}
    for k, t in enumerate(times):
        ids = frames[t]
        if ids != sorted(set(ids)):
            fail(f"frame {t}: ids not unique and ascending")
        for i in ids:
            if i < 0 or i > 150:
                fail(f"frame {t}: id {i}")
            seen_in.setdefault(i, []).append(k)
    for i, ks in seen_in.items():
        if ks != list(range(ks[0], ks[-1] + 1)):
            fail(f"particle {i} leaves and comes back (frames {ks})")
    sets = particle_frames(os.path.join(full, "frames.pvd"))
    for k, ds in enumerate(sets):
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(full, ds.get("file")))
        reader.Update()
        ids = list(vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("id")))
        if ids != frames[times[k]]:
            fail(f"VTK frame {k} holds other particles than trajectory.csv")
    n = resumed_identical(src, full, part, 0.011, tmp)
    print(f"poured 150, {summary['particles_removed']} drained, ids stable over {len(times)} frames; "
          f"resumed mid-pour identical ({n} outputs)")


def case_checkpoint_errors():
    tmp = tempfile.mkdtemp()
    src = scenario_path("cohesive2d.yaml")
    short = os.path.join(tmp, "short.yaml")
    with_end(src, short, 0.002)
    if run(["run", short, "-o", tmp, "--quiet"]).returncode != 0:
        fail("run failed")
    good = open(os.path.join(tmp, "checkpoint.fdc"), "rb").read()
    damaged = {
        "corrupt": good[:100] + bytes([good[100] ^ 1]) + good[101:],
        "truncated": good[: len(good) // 2],
        "version": good[:8] + bytes([9]) + good[9:],
        "empty": b"",
    }
    want = {
        "corrupt": "checksum mismatch",
        "truncated": "truncated",
        "version": "checkpoint format version 9, this fracdem reads versions 2 to 5",
        "empty": "not a fracdem checkpoint",
    }
    for name, data in damaged.items():
        path = os.path.join(tmp, name + ".fdc")
        open(path, "wb").write(data)
        r = run(["run", src, "-o", os.path.join(tmp, "o"), "--resume", path, "--quiet"])
        if r.returncode != 2 or want[name] not in r.stderr or not r.stderr.startswith(f"fracdem: error: {path}: "):
            fail(f"{name} checkpoint: exit {r.returncode}, {r.stderr!r}")
    # a checkpoint of another scenario
    r = run(["run", scenario_path("golden", "fig2-short.yaml"), "-o", os.path.join(tmp, "o2"), "--quiet",
             "--resume", os.path.join(tmp, "checkpoint.fdc")])
    if r.returncode != 2 or "written for another model" not in r.stderr:
        fail(f"foreign checkpoint: {r.returncode} {r.stderr!r}")
    print("damaged and foreign checkpoints refused with exit 2")


def case_vtk():
    """Every frame read back with VTK's own reader matches trajectory.csv."""
    vtk = vtk_module()
    vtk_to_numpy = vtk.vtk_to_numpy
    tmp = tempfile.mkdtemp()
    short = os.path.join(tmp, "short.yaml")
    with_end(scenario_path("cohesive2d.yaml"), short, 0.005)
    if run(["run", short, "-o", tmp, "--quiet"]).returncode != 0:
        fail("run failed")
    rows = read_csv(os.path.join(tmp, "trajectory.csv"))[1:]
    by_time = {}
    for r in rows:
        by_time.setdefault(r[0], []).append([float(v) for v in r[2:8]])
    times = list(by_time)
    sets = particle_frames(os.path.join(tmp, "frames.pvd"))
    if len(sets) != len(times):
        fail(f"{len(sets)} frames in the collection, {len(times)} in trajectory.csv")
    for k, ds in enumerate(sets):
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(tmp, ds.get("file")))
        reader.Update()
        poly = reader.GetOutput()
        n = poly.GetNumberOfPoints()
        if n != 60 or poly.GetNumberOfVerts() != 60:
            fail(f"frame {k}: {n} points")
        pts = vtk_to_numpy(poly.GetPoints().GetData())
        vel = vtk_to_numpy(poly.GetPointData().GetArray("velocity"))
        ids = vtk_to_numpy(poly.GetPointData().GetArray("id"))
        rad = vtk_to_numpy(poly.GetPointData().GetArray("radius"))
        cts = vtk_to_numpy(poly.GetPointData().GetArray("contacts"))
        want = by_time[times[k]]
        if abs(float(ds.get("timestep")) - float(times[k])) > 1e-12:
            fail(f"frame {k}: timestep {ds.get('timestep')} vs {times[k]}")
        for i in range(n):
            if ids[i] != i or abs(rad[i] - 0.0014) > 1e-18 or cts[i] < 0:
                fail(f"frame {k} point {i}: id {ids[i]} radius {rad[i]}")
            for c in range(3):
                if abs(pts[i][c] - want[i][c]) > 1e-12 * (1 + abs(want[i][c])) or abs(vel[i][c] - want[i][3 + c]) > 1e-12 * (1 + abs(want[i][3 + c])):
                    fail(f"frame {k} point {i}: VTK {pts[i]} {vel[i]} vs CSV {want[i]}")
    print(f"{len(sets)} frames read back with VTK {vtk.vtkVersion.GetVTKVersion()}, matching trajectory.csv")


def case_walls():
    """Walls of every kind: walls.csv (its rows, the servo lid's motion), the surfaces read back
    with VTK (each on its shape, the drum turning at its rate between frames), the energy balance,
    and a resume through the servo's offset identical to the uninterrupted run."""
    import math
    vtk = vtk_module()
    vtk_to_numpy = vtk.vtk_to_numpy
    tmp = tempfile.mkdtemp()
    full, part = os.path.join(tmp, "full"), os.path.join(tmp, "part")
    src = scenario_path("walls3d.yaml")
    r = run(["run", src, "-o", full, "--quiet"])
    if r.returncode != 0:
        fail(r.stderr)
    rows = read_csv(os.path.join(full, "walls.csv"))
    if rows[0] != ["t", "wall", "x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz", "tx", "ty", "tz"]:
        fail(f"walls.csv header {rows[0]}")
    names = ["drum", "back", "front", "shelf", "hopper", "lid"]
    frames = sorted({float(r[0]) for r in rows[1:]})
    if len(rows) - 1 != len(frames) * len(names) or [r[1] for r in rows[1:7]] != names:
        fail(f"walls.csv: {len(rows) - 1} rows for {len(frames)} frames")
    for r in rows[1:]:
        if r[1] == "lid":  # descending at gain x force = 0.01 m/s until it touches
            t = float(r[0])
            if abs(float(r[3]) - (0.1 - 0.01 * t)) > 1e-12 or (t > 0 and abs(float(r[6]) + 0.01) > 1e-15):
                fail(f"the lid at t = {t}: y = {r[3]}, vy = {r[6]}")
    drum_fy = [float(r[9]) for r in rows[1:] if r[1] == "drum"]
    if not drum_fy[-1] < 0:
        fail(f"the particles do not rest on the drum: {drum_fy}")
    # part 1 the still walls' one file, then a file per frame for each moving wall (the drum, the lid)
    sets = [d for d in ET.parse(os.path.join(full, "frames.pvd")).getroot().find("Collection").findall("DataSet")
            if d.get("part") != "0"]
    by_part = {p: [d.get("file") for d in sets if d.get("part") == p] for p in ("1", "2", "3")}
    if (len(sets) != 3 * len(frames) or set(by_part["1"]) != {"vtk/walls.vtp"}
            or by_part["2"] != [f"vtk/wall0_{k:06d}.vtp" for k in range(len(frames))]
            or by_part["3"] != [f"vtk/wall5_{k:06d}.vtp" for k in range(len(frames))]):
        fail(f"wall surfaces in frames.pvd: {by_part}")
    first_angle = []
    for k in range(len(frames)):
        pts, wall, vel, conn, offsets = [], [], [], [], [0]
        for p in ("1", "2", "3"):  # this frame's surfaces, merged
            reader = vtk.vtkXMLPolyDataReader()
            reader.SetFileName(os.path.join(full, by_part[p][k]))
            reader.Update()
            poly = reader.GetOutput()
            base = len(pts)
            pts += list(vtk_to_numpy(poly.GetPoints().GetData()))
            wall += list(vtk_to_numpy(poly.GetCellData().GetArray("wall")))
            vel += list(vtk_to_numpy(poly.GetPointData().GetArray("velocity")))
            o = vtk_to_numpy(poly.GetPolys().GetOffsetsArray())
            conn += [base + q for q in vtk_to_numpy(poly.GetPolys().GetConnectivityArray())]
            offsets += [offsets[-1] + q for q in o[1:]]
            if poly.GetNumberOfPolys() != len(o) - 1:
                fail(f"frame {k}: {poly.GetNumberOfPolys()} triangles in {by_part[p][k]}")
        if len(wall) != len(offsets) - 1 or set(wall) != set(range(6)):
            fail(f"frame {k}: {len(wall)} triangles, walls {sorted(set(wall))}")
        seen = set()
        for c in range(len(wall)):
            w = wall[c]
            for p in conn[offsets[c]:offsets[c + 1]]:
                x, y, z = pts[p]
                if w == 0:  # on the drum, its surface turning at 20 rad/s about z
                    if abs(math.hypot(x, y) - 0.02) > 1e-12 or not -1e-12 <= z <= 0.02 + 1e-12:
                        fail(f"frame {k}: a drum point {pts[p]} off the cylinder")
                    if abs(vel[p][0] + 20 * y) > 1e-12 or abs(vel[p][1] - 20 * x) > 1e-12:
                        fail(f"frame {k}: the drum's velocity {vel[p]} at {pts[p]}")
                    if p not in seen and not first_angle[k:]:
                        first_angle.append(math.atan2(y, x))
                elif w in (1, 2) and (math.hypot(x, y) > 0.02 + 1e-12 or abs(z - (0.0 if w == 1 else 0.02)) > 1e-15):
                    fail(f"frame {k}: a disc point {pts[p]}")
                elif w == 4:  # the cone: radius tan(0.6) times the distance from the apex along y
                    s_ = y - 0.06
                    if abs(math.hypot(x, z - 0.01) - math.tan(0.6) * s_) > 1e-12 or not 0.005 - 1e-12 <= s_ <= 0.02 + 1e-12:
                        fail(f"frame {k}: a cone point {pts[p]}")
                elif w == 5 and abs(y - (0.1 - 0.01 * frames[k])) > 1e-12:
                    fail(f"frame {k}: a lid point {pts[p]}")
                seen.add(p)
    turns = [(first_angle[k + 1] - first_angle[k] - 20 * (frames[k + 1] - frames[k]) + math.pi) % (2 * math.pi) - math.pi
             for k in range(len(frames) - 1)]
    if max(abs(t) for t in turns) > 1e-9:
        fail(f"the drum's surface does not turn at its rate: {turns}")
    summary = json.load(open(os.path.join(full, "summary.json")))
    if abs(summary["energy_balance_error_relative"]) > 1e-4:
        fail(f"energy balance {summary['energy_balance_error_relative']}")
    n = resumed_identical(src, full, part, 0.013, tmp)
    print(f"{len(frames)} frames of 6 walls in walls.csv and VTK (one file for the still ones, one a frame for each "
          f"moving one), on their shapes; energy balance "
          f"{summary['energy_balance_error_relative']:.1e}; resumed through the servo: {n} files identical")


def check_intact(folder, particles=60, killed=False):
    """Every file present is complete: CSV rows whole, the collection valid, its frames readable.
    `killed` (by SIGKILL, which no program can catch): the kernel may have cut the write of the
    last frame short, so an unterminated last line is allowed (and cut back by a resume); every
    line before it must be whole."""
    vtk = vtk_module()
    widths = {"trajectory.csv": 8, "energy.csv": 6, "contacts.csv": 5, "clusters.csv": 3}
    for name, width in widths.items():
        path = os.path.join(folder, name)
        if not os.path.exists(path):
            continue
        data = open(path).read()
        if data and not data.endswith("\n"):
            if not killed:
                fail(f"{path}: a partial last line")
            data = data[:data.rfind("\n") + 1]
        for r, row in enumerate(csv.reader(data.splitlines())):
            if len(row) != width:
                fail(f"{path}:{r + 1}: {len(row)} fields")
            if r > 0 and name != "contacts.csv" and name != "clusters.csv":
                [float(v) for v in row]
    pvd = os.path.join(folder, "frames.pvd")
    if os.path.exists(pvd):
        for ds in particle_frames(pvd):
            reader = vtk.vtkXMLPolyDataReader()
            reader.SetFileName(os.path.join(folder, ds.get("file")))
            reader.Update()
            if reader.GetOutput().GetNumberOfPoints() != particles:
                fail(f"{ds.get('file')} unreadable after a kill")
    for name in ("summary.json",):
        if os.path.exists(os.path.join(folder, name)):
            json.load(open(os.path.join(folder, name)))


def case_kill():
    """A run killed at any moment leaves every file it had written intact and parseable."""
    rng = random.Random(1)
    src = os.path.join(tempfile.mkdtemp(), "long.yaml")
    with_end(scenario_path("cohesive2d.yaml"), src, 0.12)
    for trial in range(4):
        tmp = tempfile.mkdtemp()
        p = subprocess.Popen([ARGS.fracdem, "run", src, "-o", tmp, "--quiet"])
        time.sleep(rng.uniform(0.05, 1.5))
        p.kill()
        p.wait()
        check_intact(tmp, killed=True)
        # and a killed run's last checkpoint still resumes
        if os.path.exists(os.path.join(tmp, "checkpoint.fdc")):
            ck = os.path.join(tmp, "saved.fdc")
            shutil.copy(os.path.join(tmp, "checkpoint.fdc"), ck)
            r = run(["run", src, "-o", tmp, "--resume", ck, "--quiet"])
            if r.returncode != 0:
                fail(f"resume after kill: {r.stderr}")
            check_intact(tmp)
    print("four runs killed at random moments left intact, parseable files")


def case_progress():
    src = os.path.join(tempfile.mkdtemp(), "p.yaml")
    with_end(scenario_path("cohesive2d.yaml"), src, 0.004)
    out = tempfile.mkdtemp()
    # on a terminal: a live bar
    pid, fd = pty.fork()
    if pid == 0:
        os.execv(ARGS.fracdem, [ARGS.fracdem, "run", src, "-o", out])
    chunks = []
    while True:
        try:
            r, _, _ = select.select([fd], [], [], 60)
            if not r:
                break
            data = os.read(fd, 4096)
        except OSError:
            break
        if not data:
            break
        chunks.append(data)
    os.waitpid(pid, 0)
    text = b"".join(chunks).decode(errors="replace")
    if "\r[" not in text or "ETA" not in text or "particle-steps/s" not in text or "contacts" not in text or "100.0%" not in text:
        fail(f"no progress bar on a terminal: {text[-300:]!r}")
    # not a terminal: plain lines; quiet: nothing
    r = run(["run", src, "-o", out])
    lines = [l for l in r.stderr.splitlines() if l.startswith("fracdem: ") and "%" in l]
    if r.returncode != 0 or not lines or "\r" in r.stderr:
        fail(f"plain progress: {r.stderr!r}")
    r = run(["run", src, "-o", out, "--quiet"])
    if r.returncode != 0 or r.stderr or r.stdout:
        fail(f"--quiet printed {r.stdout!r} {r.stderr!r}")
    print("progress bar on a terminal, plain lines otherwise, nothing with --quiet")


def case_calibrate():
    for e, a in ((0.5, 0.242), (0.8, 0.102), (0.9, 0.052)):
        r = run(["calibrate", "--restitution", str(e), "--contact-time", "1e-4", "--mass", "1.35e-5", "--json"])
        if r.returncode != 0:
            fail(r.stderr)
        p = json.loads(r.stdout)
        if set(p) != {"alpha", "K", "stiffness", "damping", "restitution", "contact_time", "ends"} or not p["ends"]:
            fail(f"fields: {sorted(p)}")
        if abs(p["alpha"] - a) > 5e-4 or abs(p["restitution"] - e) > 1e-9 or abs(p["contact_time"] - 1e-4) > 1e-12:
            fail(f"e = {e}: {p}")
        if abs(p["damping"] ** p["alpha"] * p["stiffness"] ** (1 - p["alpha"]) - p["K"]) > 1e-9 * p["K"]:
            fail(f"(stiffness, damping) do not give K: {p}")
        back = json.loads(run(["calibrate", "--alpha", repr(p["alpha"]), "--stiffness", repr(p["stiffness"]), "--damping",
                               repr(p["damping"]), "--mass", "1.35e-5", "--json"]).stdout)
        if abs(back["restitution"] - e) > 1e-9 or abs(back["contact_time"] - 1e-4) > 1e-12:
            fail(f"reverse: {back}")
    # a pair: m_eff = m1 m2 / (m1 + m2)
    one = json.loads(run(["calibrate", "--restitution", "0.8", "--contact-time", "1e-4", "--mass", "0.675e-5", "--json"]).stdout)
    two = json.loads(run(["calibrate", "--restitution", "0.8", "--contact-time", "1e-4", "--mass", "1.35e-5", "--mass2", "1.35e-5", "--json"]).stdout)
    if abs(one["K"] - two["K"]) > 1e-12 * one["K"]:
        fail("--mass2 does not use the effective mass")
    # permanent cohesion: no contact time
    r = run(["calibrate", "--alpha", "0.6", "--stiffness", "13339", "--damping", "0.0284", "--mass", "1.35e-5", "--json"])
    never = json.loads(r.stdout)
    if never["contact_time"] is not None or never["restitution"] is not None or never["ends"] is not False:
        fail(f"a never-ending contact: {never}")
    r = run(["calibrate", "--alpha", "0.6", "--stiffness", "13339", "--damping", "0.0284", "--mass", "1.35e-5"])
    if "never ends" not in r.stdout:
        fail(r.stdout)
    for bad in (["calibrate", "--restitution", "1.5", "--contact-time", "1e-4", "--mass", "1"],
                ["calibrate", "--restitution", "0.5", "--contact-time", "1e300", "--mass", "1e30"],
                ["calibrate", "--restitution", "0.5", "--alpha", "0.1", "--mass", "1"],
                ["calibrate", "--contact-time", "1e-4", "--mass", "1"]):
        r = run(bad)
        if r.returncode != 2 or not r.stderr.startswith("fracdem: error: "):
            fail(f"{bad}: exit {r.returncode} {r.stderr!r}")
    # fracdem check: each interaction's binary contact; a fractional law given only (t_c, e) is
    # calibrated to them (alpha from the restitution alone), one given alpha keeps the paper's K
    tmp = tempfile.mkdtemp()
    path = os.path.join(tmp, "s.yaml")
    open(path, "w").write("""dimension: 1
time: {end: 0.01, step: 1.0e-6}
contact: {law: fractional, contact_time: 1.0e-4, restitution: 0.5}
interactions:
  - {between: [grain, plate], alpha: 0.3}
walls:
  - {name: plate, point: [0.0], normal: [1.0]}
materials: {grain: {density: 1175.0}}
particles:
  - {material: grain, radius: 0.0014, position: [0.01], velocity: [-0.21]}
""")
    r = run(["check", path])
    want = ["grain-grain              fractional      restitution 0.5000, contact time 1.0000e-04 s (alpha 0.2420, "
            "calibrated to the given restitution and contact time)",
            "grain-wall:plate         fractional      restitution 0.3618, contact time 1.3918e-04 s (alpha 0.3000, "
            "K from the spring-dashpot's k and c for the given values)"]
    if r.returncode != 0 or any(w not in r.stdout for w in want):
        fail(f"check's interactions: {r.stdout}")
    print("calibrate: both directions, JSON, pairs, cohesion, bad arguments; check's binary contacts")


def case_unstable():
    tmp = tempfile.mkdtemp()
    path = os.path.join(tmp, "blowup.yaml")
    # a soft contact hit hard: the overlap passes half the radius
    open(path, "w").write("""dimension: 1
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, stiffness: 10.0, damping: 0.0}
walls:
  - {name: plate, point: [0.0], normal: [1.0]}
particles:
  - {radius: 0.001, mass: 1.0e-5, position: [0.0011], velocity: [-50.0]}
""")
    r = run(["run", path, "-o", tmp, "--quiet"])
    if r.returncode != 3 or "unstable" not in r.stderr or "overlaps by" not in r.stderr:
        fail(f"exit {r.returncode}: {r.stderr!r}")
    summary = json.load(open(os.path.join(tmp, "summary.json")))
    if summary["status"] != "unstable":
        fail("the summary does not say unstable")
    check_intact(tmp, particles=1)
    # the checkpoint holds the last good state: resumed, the run fails again at the same step
    ck = os.path.join(tmp, "last-good.fdc")
    shutil.copy(os.path.join(tmp, "checkpoint.fdc"), ck)
    r2 = run(["run", path, "-o", tmp, "--quiet", "--resume", ck])
    if r2.returncode != 3 or r2.stderr != r.stderr:
        fail(f"resumed from the last good state: exit {r2.returncode}, {r2.stderr!r} (first: {r.stderr!r})")
    if json.load(open(os.path.join(tmp, "summary.json")))["time"] != summary["time"]:
        fail("the resumed run failed at another time")
    print("an unstable run stops with exit 3, its outputs intact, its last good state checkpointed")


def case_friction():
    """A frictional run: spin in trajectory.csv and in the VTK frames (read back with VTK), a
    closed energy balance, and a resume from its checkpoint identical to the uninterrupted run."""
    vtk = vtk_module()
    vtk_to_numpy = vtk.vtk_to_numpy
    tmp = tempfile.mkdtemp()
    full, part = os.path.join(tmp, "full"), os.path.join(tmp, "part")
    src = scenario_path("friction2d.yaml")
    r = run(["run", src, "-o", full, "--quiet"])
    if r.returncode != 0:
        fail(r.stderr)
    rows = read_csv(os.path.join(full, "trajectory.csv"))
    if rows[0] != ["t", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"]:
        fail(f"trajectory.csv header {rows[0]}")
    if rows[1][10] != "150" or any(float(r[8]) != 0 or float(r[9]) != 0 for r in rows[1:]):
        fail("the given spin is not in the first frame, or a 2-D spin is not about z")
    last_t = rows[-1][0]
    spins = {int(r[1]): float(r[10]) for r in rows[1:] if r[0] == last_t}
    if sum(1 for w in spins.values() if abs(w) > 1.0) < 10:
        fail(f"few particles turn: {spins}")
    sets = particle_frames(os.path.join(full, "frames.pvd"))
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(full, sets[-1].get("file")))
    reader.Update()
    pd = reader.GetOutput().GetPointData()
    w = vtk_to_numpy(pd.GetArray("angular_velocity"))
    ids = vtk_to_numpy(pd.GetArray("id"))
    for q, i in enumerate(ids):
        if abs(w[q][2] - spins[int(i)]) > 1e-12 * (1 + abs(spins[int(i)])) or w[q][0] != 0 or w[q][1] != 0:
            fail(f"particle {i}: VTK spin {w[q]} vs CSV {spins[int(i)]}")
    # forces.csv, the chains (VTK's reader) and the stress columns, frame by frame
    forces = read_csv(os.path.join(full, "forces.csv"))
    if forces[0] != ["t", "i", "j", "normal", "ftx", "fty", "ftz", "cx", "cy", "cz"]:
        fail(f"forces.csv header {forces[0]}")
    energy = read_csv(os.path.join(full, "energy.csv"))
    if energy[0][6:] != ["sxx", "syy", "szz", "syz", "sxz", "sxy"]:
        fail(f"energy.csv header {energy[0]}")
    chains = ET.parse(os.path.join(full, "chains.pvd")).getroot().find("Collection").findall("DataSet")
    if len(chains) != len(sets):
        fail(f"{len(chains)} chain frames, {len(sets)} frames")
    slipping = 0
    for row, ds in zip(energy[1:], chains):
        t = row[0]
        here = [f for f in forces[1:] if f[0] == t]
        if len(here) != int(row[4]):
            fail(f"t = {t}: {len(here)} rows in forces.csv, {row[4]} contacts in energy.csv")
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(full, ds.get("file")))
        reader.Update()
        poly = reader.GetOutput()
        if poly.GetNumberOfLines() != len(here):
            fail(f"t = {t}: {poly.GetNumberOfLines()} chain lines, {len(here)} contacts")
        if here:
            fn = vtk_to_numpy(poly.GetCellData().GetArray("normal_force"))
            for q, f in enumerate(here):
                if abs(fn[q] - float(f[3])) > 1e-12 * abs(float(f[3])):
                    fail(f"t = {t}: chain {q} normal force {fn[q]} vs {f[3]}")
        # the stress's trace from the rows: sum over pairs of P |l| / V (+ tangential parts)
        if not all(math.isfinite(float(v)) for v in row[6:]):
            fail(f"t = {t}: stress {row[6:]}")
        slipping += sum(1 for f in here if math.hypot(float(f[4]), float(f[5])) > 0.0)
    if slipping == 0:
        fail("no contact has a tangential force")
    summary = json.load(open(os.path.join(full, "summary.json")))
    if abs(summary["energy_balance_error_relative"]) > 1e-3:
        fail(f"energy balance {summary['energy_balance_error_relative']}")
    n = resumed_identical(src, full, part, 0.01, tmp)
    print(f"spin in CSV and VTK, energy balance {summary['energy_balance_error_relative']:.1e}, "
          f"resumed run identical ({n} outputs)")


def case_paper_fig2():
    """The paper's Fig. 2 scenarios (examples/paper/fig2-a*.yaml), whole: in every one the first
    particle meets the plate at 0.029 m / 0.21 m/s (a gap over a speed); at a = 0.012, 0.1 and 0.3
    that first contact is binary (the next particle is 1.9 ms behind) and lasts the exact binary
    duration of fracdem calibrate (the Mittag-Leffler solution); from a = 0.5 up it never ends
    (above a ~ 0.40 a fractional contact holds)."""
    tmp = tempfile.mkdtemp()
    m_, tc, e0 = 1.35e-5, 1e-4, 0.9
    k = m_ * (math.pi ** 2 + math.log(e0) ** 2) / tc ** 2
    c = -2 * m_ * math.log(e0) / tc
    t_begin = 0.029 / 0.21
    for a in ("0.012", "0.1", "0.3", "0.5", "0.7", "0.89"):
        out = os.path.join(tmp, a)
        if run(["run", os.path.join(ARGS.root, "examples", "paper", f"fig2-a{a}.yaml"), "-o", out,
                "--quiet"]).returncode != 0:
            fail(f"a = {a}: the run failed")
        plate = [r for r in read_csv(os.path.join(out, "contacts.csv"))[1:] if r[:2] == ["0", "wall:plate"]]
        if not plate or abs(float(plate[0][2]) - t_begin) > 1e-9:
            fail(f"a = {a}: the first plate contact {plate[:1]}, want it at {t_begin}")
        exact = json.loads(run(["calibrate", "--alpha", a, "--stiffness", repr(k), "--damping", repr(c), "--mass",
                                repr(m_), "--json"]).stdout)
        if exact["ends"]:
            duration = float(plate[0][3]) - float(plate[0][2])
            if abs(duration - exact["contact_time"]) > 1e-3 * exact["contact_time"]:
                fail(f"a = {a}: the first plate contact lasts {duration}, exactly {exact['contact_time']}")
        elif len(plate) != 1 or plate[0][3] != "":
            fail(f"a = {a}: the first plate contact should hold: {plate}")
    print(f"Fig. 2: the first plate contact at {t_begin:.6f} s for six a, binary and exact below 0.4, held above")


def case_paper_fig3():
    """The paper's Fig. 3 scenarios (examples/paper/): golden values justified independently. At
    a = 0.012 (the first 9 ms): the first contact begins when particle 1, moving at 0.6 m/s, is 2r
    from particle 2 (a gap over a speed); it lasts the exact binary duration and particle 2 leaves
    along the line of centres at (1 + e) / 2 of the normal approach speed, e the exact restitution
    (fracdem calibrate's, from the Mittag-Leffler solution). At a = 0.91 (the whole run, under the
    normal form, whose force stays central) that first contact never ends: above a ~ 0.40 a
    fractional contact holds (permanent cohesion)."""
    tmp = tempfile.mkdtemp()
    r_, m_, v_, b, y2 = 0.0014, 1.35e-5, 0.6, 0.0008, 0.006
    along = math.sqrt((2 * r_) ** 2 - b ** 2)
    t_begin = (y2 - along) / v_
    n = (b / (2 * r_), along / (2 * r_))  # from 1 to 2 at the touch
    m_eff, tc, e0 = 0.5 * m_, 1e-4, 0.9
    k = m_eff * (math.pi ** 2 + math.log(e0) ** 2) / tc ** 2
    c = -2 * m_eff * math.log(e0) / tc
    src = os.path.join(ARGS.root, "examples", "paper", "fig3-a0.012.yaml")
    short = os.path.join(tmp, "short.yaml")
    with_end(src, short, 0.009)
    out = os.path.join(tmp, "low")
    if run(["run", short, "-o", out, "--quiet"]).returncode != 0:
        fail("the a = 0.012 run failed")
    exact = json.loads(run(["calibrate", "--alpha", "0.012", "--stiffness", repr(k), "--damping", repr(c),
                            "--mass", repr(m_), "--mass2", repr(m_), "--json"]).stdout)
    first = read_csv(os.path.join(out, "contacts.csv"))[1]
    if first[:2] != ["0", "1"] or abs(float(first[2]) - t_begin) > 1e-9:
        fail(f"first contact {first}, want 0,1 beginning at {t_begin}")
    duration = float(first[3]) - float(first[2])
    if abs(duration - exact["contact_time"]) > 1e-3 * exact["contact_time"]:
        fail(f"first contact lasts {duration}, the exact binary contact {exact['contact_time']}")
    rows = [r for r in read_csv(os.path.join(out, "trajectory.csv"))[1:] if abs(float(r[0]) - 0.008) < 1e-9]
    v1, v2 = ([float(x) for x in row[5:7]] for row in rows[:2])
    # momentum is conserved exactly (no wall, no gravity) ...
    if math.hypot(v1[0] + v2[0], v1[1] + v2[1] - v_) > 1e-12 * v_:
        fail(f"momentum {v1[0] + v2[0]}, {v1[1] + v2[1]}: want 0, {v_}")
    # ... and particle 2 leaves near the line of centres at the touch, at (1 + e) / 2 of the normal
    # approach speed: to within the turn of that line over the contact, v_t t_c / 2r = 6e-3 rad
    speed = 0.5 * (1 + exact["restitution"]) * v_ * n[1]
    want = (speed * n[0], speed * n[1])
    err = math.hypot(v2[0] - want[0], v2[1] - want[1]) / speed
    turn = v_ * n[0] * exact["contact_time"] / (2 * r_)
    if err > turn:
        fail(f"particle 2 leaves at {v2}, want {want} (rel err {err:.1e}, more than the turn {turn:.1e})")
    # (under the normal form: the vector form's force off the normal lets an oblique contact part)
    high = os.path.join(tmp, "high.yaml")
    with open(high, "w") as f:
        f.write(open(os.path.join(ARGS.root, "examples", "paper", "fig3-a0.91.yaml")).read()
                .replace("overlap: vector", "overlap: normal"))
    out = os.path.join(tmp, "high")
    if run(["run", high, "-o", out, "--quiet"]).returncode != 0:
        fail("the a = 0.91 run failed")
    pair = [r for r in read_csv(os.path.join(out, "contacts.csv"))[1:] if r[:2] == ["0", "1"]]
    if len(pair) != 1 or abs(float(pair[0][2]) - t_begin) > 1e-9 or pair[0][3] != "":
        fail(f"a = 0.91: the first contact {pair}, want one beginning at {t_begin} and never ending")
    print(f"Fig. 3: first contact at {t_begin:.9f} s, lasting {duration:.4e} s (exact {exact['contact_time']:.4e}), "
          f"particle 2 off at (1 + e)/2 vn (rel err {err:.1e}); at a = 0.91 it holds")


def case_paper_fig4():
    """The paper's Fig. 4 scenarios (examples/paper/), their first 0.1 s: at a = 0.1 the gas is
    dilute and its contacts binary, so each lasts the exact binary duration (from the Mittag-Leffler
    solution, fracdem calibrate's; the same for pairs and walls, K scaling with m_eff); at a = 0.7
    contacts hold and clusters form. Both close their energy balance (kinetic energy plus the laws'
    work is conserved) to 1e-4 of the initial kinetic energy."""
    tmp = tempfile.mkdtemp()
    m_, tc, e0 = 1.35e-5, 1e-4, 0.9
    k = m_ * (math.pi ** 2 + math.log(e0) ** 2) / tc ** 2
    c = -2 * m_ * math.log(e0) / tc
    exact = json.loads(run(["calibrate", "--alpha", "0.1", "--stiffness", repr(k), "--damping", repr(c), "--mass",
                            repr(m_), "--json"]).stdout)["contact_time"]
    for a in ("0.1", "0.7"):
        short = os.path.join(tmp, f"a{a}.yaml")
        with_end(os.path.join(ARGS.root, "examples", "paper", f"fig4-a{a}.yaml"), short, 0.1)
        out = os.path.join(tmp, a)
        if run(["run", short, "-o", out, "--quiet"]).returncode != 0:
            fail(f"a = {a}: the run failed")
        summary = json.load(open(os.path.join(out, "summary.json")))
        if abs(summary["energy_balance_error_relative"]) > 1e-4:
            fail(f"a = {a}: energy balance {summary['energy_balance_error_relative']}")
        rows = read_csv(os.path.join(out, "contacts.csv"))[1:]
        if a == "0.1":
            durations = sorted(float(r[3]) - float(r[2]) for r in rows if r[3])
            median = durations[len(durations) // 2]
            if len(durations) < 50 or abs(median - exact) > 1e-3 * exact:
                fail(f"a = 0.1: {len(durations)} contacts, median duration {median}, exact {exact}")
        else:
            energy = read_csv(os.path.join(out, "energy.csv"))
            if int(energy[-1][5]) == 0 or summary["contacts_open"] < 50:
                fail(f"a = 0.7: {energy[-1]}, {summary['contacts_open']} contacts open")
    print(f"Fig. 4: a = 0.1 contacts last the exact {exact:.4e} s (median of {len(durations)}); "
          f"a = 0.7 holds {summary['contacts_open']} contacts; energy balances closed")


def hard_sphere_reference(x, v, radius, mass, walls, e, tc, count):
    """An independent event-driven run by brute force (every pair and wall at every collision,
    numpy): the first `count` collisions as (time, i, j), j a wall's name. Equal masses, no gravity."""
    import numpy as np
    x, v = np.array(x), np.array(v)
    n = len(x)
    last = np.full(n, -np.inf)
    iu, ju = np.triu_indices(n, 1)
    t, out = 0.0, []
    for _ in range(count):
        d, u = x[ju] - x[iu], v[ju] - v[iu]
        b, c = (d * u).sum(1), (d * d).sum(1) - (2 * radius) ** 2
        disc = b * b - (u * u).sum(1) * c
        with np.errstate(divide="ignore", invalid="ignore"):
            tp = np.where((b < 0) & (disc >= 0), np.where(c <= 0, 0.0, c / (-b + np.sqrt(np.maximum(disc, 0)))), np.inf)
        best, kind = tp.min(), None
        if best < np.inf:
            kind = ("pair", int(tp.argmin()))
        for name, p, nrm in walls:
            h = (x - p) @ nrm - radius
            un = v @ nrm
            with np.errstate(divide="ignore", invalid="ignore"):
                tw = np.where(un < 0, np.maximum(h, 0) / -un, np.inf)
            if tw.min() < best:
                best, kind = tw.min(), ("wall", int(tw.argmin()), name, nrm)
        x = x + v * best
        t += best
        if kind[0] == "pair":
            i, j = iu[kind[1]], ju[kind[1]]
            nv = (x[j] - x[i]) / np.linalg.norm(x[j] - x[i])
            ee = 1.0 if t - last[i] < tc or t - last[j] < tc else e
            un = (v[j] - v[i]) @ nv
            v[i] += 0.5 * (1 + ee) * un * nv
            v[j] -= 0.5 * (1 + ee) * un * nv
            last[i] = last[j] = t
            out.append((t, int(i), int(j)))
        else:
            i, name, nv = kind[1], kind[2], kind[3]
            ee = 1.0 if t - last[i] < tc else e
            v[i] -= (1 + ee) * (v[i] @ nv) * nv
            last[i] = t
            out.append((t, i, "wall:" + name))
    return out


def case_paper_fig4_event_driven():
    """The event-driven reference on the Fig. 4 box (examples/paper/fig4-event-driven.yaml), its
    first 0.2 s: the first 400 collisions are those of an independent brute-force hard-sphere run
    from the same initial state (same partners, times to 1e-9 s), and the same in a run of one
    step of 0.2 s; every joule lost is in the contact work (energy balance to 1e-12)."""
    tmp = tempfile.mkdtemp()
    short = os.path.join(tmp, "ed.yaml")
    with_end(os.path.join(ARGS.root, "examples", "paper", "fig4-event-driven.yaml"), short, 0.2)
    out = os.path.join(tmp, "out")
    if run(["run", short, "-o", out, "--quiet"]).returncode != 0:
        fail("the event-driven run failed")
    # the step is only how often frames are written and partner lists renewed: one step of 0.2 s has the
    # same collisions
    whole = os.path.join(tmp, "whole.yaml")
    text = open(short).read()
    if "step: 0.01" not in text:
        fail("the scenario's step is not 0.01 s")
    open(whole, "w").write(text.replace("step: 0.01", "step: 0.2"))
    if run(["run", whole, "-o", os.path.join(tmp, "whole"), "--quiet"]).returncode != 0:
        fail("the event-driven run in one step failed")
    one = read_csv(os.path.join(tmp, "whole", "contacts.csv"))[1:401]
    summary = json.load(open(os.path.join(out, "summary.json")))
    if abs(summary["energy_balance_error_relative"]) > 1e-12:
        fail(f"energy balance {summary['energy_balance_error_relative']}")
    traj = read_csv(os.path.join(out, "trajectory.csv"))
    first = [r for r in traj[1:] if float(r[0]) == 0.0]
    first.sort(key=lambda r: int(r[1]))
    x = [[float(r[2]), float(r[3])] for r in first]
    v = [[float(r[5]), float(r[6])] for r in first]
    walls = [("bottom", (0.0, 0.0), (0.0, 1.0)), ("top", (0.0, 0.1), (0.0, -1.0)),
             ("left", (0.0, 0.0), (1.0, 0.0)), ("right", (0.1, 0.0), (-1.0, 0.0))]
    import numpy as np
    walls = [(nm, np.array(p), np.array(nv)) for nm, p, nv in walls]
    count = 400
    want = hard_sphere_reference(x, v, 0.0014, 1.35e-5, walls, 0.9, 1e-4, count)
    got = read_csv(os.path.join(out, "contacts.csv"))[1:count + 1]
    if len(got) < count:
        fail(f"{len(got)} collisions in 0.2 s, fewer than {count}")
    worst = 0.0
    for k, ((t, i, j), row) in enumerate(zip(want, got)):
        gi, gj = int(row[0]), row[1]
        same = (gi == i and gj == str(j)) if isinstance(j, str) else {gi, int(gj) if gj.isdigit() else -1} == {i, j}
        if not same or abs(float(row[2]) - t) > 1e-9:
            fail(f"collision {k}: fracdem {row[:3]}, brute force {(i, j, t)}")
        worst = max(worst, abs(float(row[2]) - t))
        if one[k][:2] != row[:2] or abs(float(one[k][2]) - float(row[2])) > 1e-9:
            fail(f"collision {k}: step 0.01 s {row[:3]}, one step of 0.2 s {one[k][:3]}")
    print(f"event-driven Fig. 4 box: the first {count} collisions match a brute-force run (times within "
          f"{worst:.1e} s); energy balance {summary['energy_balance_error_relative']:.1e}")


def case_np_study():
    """examples/paper/np_study.py's pipeline, never its conclusion: (1) its minimum of a misfit curve
    recovers the minimum of a synthetic one (a parabola in ln alpha, the grid's points off it), and
    its bootstrap over seeds gives no spread for identical seeds and one for scattered seeds; (2) the
    1-D column's event-driven reference (its TC rule on and practically off) has the collisions of an
    independent brute-force hard-rod run from the same initial state; (3) the reduced study runs end
    to end and writes a row per box and reference, and every run's misfit."""
    import importlib.util
    import numpy as np
    spec = importlib.util.spec_from_file_location("np_study", os.path.join(ARGS.root, "examples", "paper",
                                                                           "np_study.py"))
    nps = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(nps)
    alphas = [0.02, 0.035, 0.05, 0.065, 0.08, 0.1]
    for want in (0.041, 0.058, 0.07):
        curve = np.array([0.3 + 2.0 * math.log(a / want) ** 2 for a in alphas])
        got, edge = nps.best_alpha(alphas, curve)
        if abs(got / want - 1) > 1e-9 or edge:
            fail(f"best_alpha of a parabola with its minimum at {want}: {got} (edge {edge})")
    curve = np.array([0.3 + 2.0 * math.log(a / 0.058) ** 2 for a in alphas])
    best, _, spread = nps.bootstrap(alphas, np.tile(curve, (5, 1)))
    if abs(best / 0.058 - 1) > 1e-9 or spread > 1e-12:
        fail(f"bootstrap of identical seeds: {best}, spread {spread}")
    rng = np.random.default_rng(3)
    noisy = np.array([[0.3 + 2.0 * math.log(a / (0.058 * math.exp(0.1 * rng.standard_normal()))) ** 2
                       for a in alphas] for _ in range(5)])
    best, _, spread = nps.bootstrap(alphas, noisy)
    if not (0.01 < spread < 0.3) or abs(math.log(best / 0.058)) > 0.2:
        fail(f"bootstrap of scattered seeds (ln spread 0.1 / sqrt 5): {best}, spread {spread}")
    tmp = tempfile.mkdtemp()
    box = ("1d", 1, 8, 0.3, 2.0)
    for ref, tc in (("ed", 1e-4), ("ed0", 1e-9)):
        out = os.path.join(tmp, ref)
        path = out + ".yaml"
        with open(path, "w") as f:
            f.write(nps.scenario(box, ref, None, 3, out))
        if run(["run", path, "--quiet"]).returncode != 0:
            fail(f"the 1-D column's {ref} run failed")
        first = sorted((r for r in read_csv(os.path.join(out, "trajectory.csv"))[1:] if float(r[0]) == 0.0),
                       key=lambda r: int(r[1]))
        L = nps.box_size(1, 8, 0.3)
        walls = [("left", np.array([0.0]), np.array([1.0])), ("right", np.array([L]), np.array([-1.0]))]
        count = 40
        want = hard_sphere_reference([[float(r[2])] for r in first], [[float(r[5])] for r in first], nps.R, nps.MASS,
                                     walls, 0.9, tc, count)
        got = read_csv(os.path.join(out, "contacts.csv"))[1:count + 1]
        if len(got) < count:
            fail(f"{ref}: {len(got)} collisions, fewer than {count}")
        for k, ((t, i, j), row) in enumerate(zip(want, got)):
            same = (int(row[0]) == i and row[1] == str(j)) if isinstance(j, str) else \
                {int(row[0]), int(row[1]) if row[1].isdigit() else -1} == {i, j}
            if not same or abs(float(row[2]) - t) > 1e-9:
                fail(f"{ref}: collision {k}: fracdem {row[:3]}, brute force {(i, j, t)}")
    p = subprocess.run(["/usr/bin/python3", os.path.join(ARGS.root, "examples", "paper", "np_study.py"), ARGS.fracdem,
                        os.path.join(tmp, "work"), os.path.join(tmp, "np.png"), tmp, "--jobs", "2", "--small"],
                       capture_output=True, text=True, timeout=600)
    if p.returncode != 0 or not os.path.exists(os.path.join(tmp, "np.png")):
        fail(f"np_study.py failed: {p.stderr[-2000:]}")
    rows = list(csv.DictReader([l for l in open(os.path.join(tmp, "np_study.csv")) if not l.startswith("#")]))
    keys = {(r["series"], r["np"], r["reference"]) for r in rows}
    if keys != {("1d", "4", "ed"), ("1d", "4", "ed0"), ("1d", "8", "ed"), ("1d", "8", "ed0"), ("2d-phi", "16", "ed")}:
        fail(f"np_study.csv rows {sorted(keys)}")
    grid = read_csv(os.path.join(tmp, "np_study_misfit.csv"))
    if len(grid) != 1 + 5 * 3 * 2:  # rows: (box, reference) x alphas x seeds
        fail(f"np_study_misfit.csv has {len(grid) - 1} rows, want 30")
    print(f"np study pipeline: minima and bootstrap on synthetic misfits, the 1-D references' first {count} "
          f"collisions against brute force, the reduced study's {len(rows)} rows")


def main():
    global ARGS
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--fracdem", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--update", action="store_true")
    ARGS = ap.parse_args()
    ARGS.fracdem, ARGS.root = os.path.abspath(ARGS.fracdem), os.path.abspath(ARGS.root)
    from harness import with_temporaries
    with_temporaries(ARGS.case, globals()["case_" + ARGS.case])


if __name__ == "__main__":
    main()
