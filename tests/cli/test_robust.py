#!/usr/bin/python3
"""Data safety of the command line (docs/reliability.md), run by ctest one case at a time:

    test_robust.py CASE --fracdem BUILD/bin/fracdem --root SOURCE_DIR

Cases: resume_every (a resumed run's frames follow its own output.every), resume_branch (resumed
into another directory: fresh files from the checkpoint on, the same rows as the whole run),
resume_backwards (time.end before the checkpoint: exit 2, nothing touched), sigterm (checkpoint,
summary, 143), left_domain (a particle leaving a bounded domain stops the run, or leaves it),
lock (a second run into a directory in use is refused), stale_frames (a shorter rerun leaves no
frame of the longer one), full_disk (a write that fails leaves whole records and no temporary),
arguments (bad command lines), big_scenario (a scenario over the size limit).
"""
import csv
import json
import os
import resource
import shutil
import signal
import subprocess
import tempfile
import time
import xml.etree.ElementTree as ET

from harness import ARGS, fail, main, run


# 24 discs in a 2-D box under gravity: a few hundred steps per millisecond of simulated time
BOX = """name: box
dimension: 2
time: {{end: {end}, step: 2.0e-6}}
gravity: [0.0, -9.81]
contact: {{law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}}
walls:
  - {{name: floor, point: [0.0, 0.0], normal: [0.0, 1.0]}}
  - {{name: left, point: [0.0, 0.0], normal: [1.0, 0.0]}}
  - {{name: right, point: [0.03, 0.0], normal: [-1.0, 0.0]}}
generate:
  - lattice: {{kind: hexagonal, spacing: 0.0032, counts: [6, 4], origin: [0.004, 0.003]}}
    particle: {{radius: 0.0014, mass: 1.35e-5}}
    velocity: {{uniform: [-0.2, 0.2], seed: 5}}
output: {{{output}}}
"""


def box(folder, name, end, output="every: 1.0e-3, formats: [csv, vtk], checkpoint_every: 0.004"):
    path = os.path.join(folder, name)
    open(path, "w").write(BOX.format(end=end, output=output))
    return path


def rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def frame_times(folder):
    """The distinct times of trajectory.csv's rows, in order."""
    out = []
    for r in rows(os.path.join(folder, "trajectory.csv"))[1:]:
        t = float(r[0])
        if not out or out[-1] != t:
            out.append(t)
    return out


def ok(r, what):
    if r.returncode != 0:
        fail(f"{what}: exit {r.returncode}: {r.stderr}")


def snapshot(folder):
    """Every file's bytes under folder."""
    out = {}
    for base, _, files in os.walk(folder):
        for f in files:
            p = os.path.join(base, f)
            out[os.path.relpath(p, folder)] = open(p, "rb").read()
    return out


# ------------------------------------------------------------------------------------------------
def case_resume_every():
    """A run to 8 ms at 1 ms frames, resumed to 16 ms at 2 ms and at 0.5 ms: the frames before the
    checkpoint stay, those after it fall on the new grid, and the last frame is at time.end (before,
    a longer interval wrote nothing after the checkpoint and a shorter one a frame every step)."""
    tmp = tempfile.mkdtemp()
    first = box(tmp, "first.yaml", 0.008)
    for every, want_after in ((2.0e-3, [0.010, 0.012, 0.014, 0.016]),
                              (0.5e-3, [0.0085 + 0.0005 * k for k in range(16)])):
        out = os.path.join(tmp, f"every-{every}")
        ok(run(["run", first, "-o", out, "--quiet"]), "the first run")
        before = frame_times(out)
        ck = os.path.join(tmp, "at-8ms.fdc")
        shutil.copy(os.path.join(out, "checkpoint.fdc"), ck)
        longer = box(tmp, "longer.yaml", 0.016, f"every: {every}, formats: [csv, vtk], checkpoint_every: 0.004")
        ok(run(["run", longer, "-o", out, "--resume", ck, "--quiet"]), f"resumed at every = {every}")
        times = frame_times(out)
        if times[:len(before)] != before:
            fail(f"every = {every}: the frames before the checkpoint changed")
        after = times[len(before):]
        if len(after) != len(want_after) or any(abs(a - b) > 1.5e-6 for a, b in zip(after, want_after)):
            fail(f"every = {every}: frames after the checkpoint at {after}, want {want_after}")
        energy = [float(r[0]) for r in rows(os.path.join(out, "energy.csv"))[1:]]
        if abs(energy[-1] - 0.016) > 1.5e-6 or len(energy) != len(times):
            fail(f"every = {every}: energy.csv ends at {energy[-1]} with {len(energy)} rows for {len(times)} frames")
        pvd = [d for d in ET.parse(os.path.join(out, "frames.pvd")).getroot().findall(".//DataSet")
               if d.get("part") == "0"]
        vtk = sorted(f for f in os.listdir(os.path.join(out, "vtk")) if f.startswith("frame_"))
        if len(pvd) != len(times) or len(vtk) != len(times):
            fail(f"every = {every}: {len(pvd)} frames in frames.pvd, {len(vtk)} in vtk/, {len(times)} in the CSV")
        summary = json.load(open(os.path.join(out, "summary.json")))
        if summary["status"] != "completed" or abs(summary["time"] - 0.016) > 1.5e-6:
            fail(f"summary: {summary}")
    print("a resumed run's frames follow its own output.every (longer and shorter), up to time.end")


def case_resume_branch():
    """Resumed into an empty directory from another run's checkpoint: the new directory gets whole
    files from the checkpoint's time on, whose rows are the uninterrupted run's rows from then."""
    tmp = tempfile.mkdtemp()
    full, part, branch = (os.path.join(tmp, n) for n in ("full", "part", "branch"))
    src = box(tmp, "full.yaml", 0.012)
    ok(run(["run", src, "-o", full, "--quiet"]), "the whole run")
    ok(run(["run", box(tmp, "part.yaml", 0.006), "-o", part, "--quiet"]), "the first part")
    before = snapshot(part)
    ok(run(["run", src, "-o", branch, "--resume", os.path.join(part, "checkpoint.fdc"), "--quiet"]), "the branch")
    if snapshot(part) != before:
        fail("the branch changed the directory it was resumed from")
    want = [r for r in rows(os.path.join(full, "trajectory.csv"))[1:] if float(r[0]) >= 0.006 - 1e-9]
    got = rows(os.path.join(branch, "trajectory.csv"))
    if got[0] != rows(os.path.join(full, "trajectory.csv"))[0] or got[1:] != want:
        fail(f"the branch's trajectory ({len(got) - 1} rows) is not the whole run's from 6 ms ({len(want)} rows)")
    e_full = [r for r in rows(os.path.join(full, "energy.csv"))[1:] if float(r[0]) >= 0.006 - 1e-9]
    if rows(os.path.join(branch, "energy.csv"))[1:] != e_full:
        fail("the branch's energy.csv differs from the whole run's")
    for name in ("frames.pvd", "checkpoint.fdc", "summary.json", "contacts.csv", "clusters.csv"):
        if not os.path.exists(os.path.join(branch, name)):
            fail(f"the branch has no {name}")
    print(f"branched at 6 ms into a new directory: {len(want)} trajectory rows, the whole run's")


def case_resume_backwards():
    """--resume with a time.end before the checkpoint: exit 2 with the reason, every file as it was."""
    tmp = tempfile.mkdtemp()
    out = os.path.join(tmp, "out")
    ok(run(["run", box(tmp, "a.yaml", 0.008), "-o", out, "--quiet"]), "the run")
    before = snapshot(out)
    short = box(tmp, "short.yaml", 0.004)
    r = run(["run", short, "-o", out, "--resume", os.path.join(out, "checkpoint.fdc"), "--quiet"])
    if r.returncode != 2 or "before the time of the checkpoint" not in r.stderr or "short.yaml:3:" not in r.stderr:
        fail(f"exit {r.returncode}: {r.stderr!r}")
    if snapshot(out) != before:
        fail("the refused resume changed the outputs")
    print("a resume that would go back is refused (exit 2), nothing touched:", r.stderr.strip().splitlines()[0])


def case_sigterm():
    """SIGTERM (and SIGHUP) stop the run as Ctrl-C does: a checkpoint and a summary, exit 128 + signal;
    resuming gives the uninterrupted bytes."""
    tmp = tempfile.mkdtemp()
    full = os.path.join(tmp, "full")
    src = box(tmp, "long.yaml", 0.4, "every: 0.01, formats: [csv]")
    ok(run(["run", src, "-o", full, "--quiet"]), "the uninterrupted run")
    for sig in (signal.SIGTERM, signal.SIGHUP):
        part = os.path.join(tmp, f"part-{sig}")
        for attempt in range(5):
            shutil.rmtree(part, ignore_errors=True)
            p = subprocess.Popen([ARGS.fracdem, "run", src, "-o", part, "--quiet"], stderr=subprocess.PIPE, text=True)
            time.sleep(0.3 + 0.2 * attempt)
            t0 = time.monotonic()
            p.send_signal(sig)
            err = p.communicate(timeout=120)[1]
            waited = time.monotonic() - t0
            if p.returncode == 0:
                continue
            if p.returncode != 128 + sig or "resume with --resume" not in err:
                fail(f"signal {sig}: exit {p.returncode}, {err!r}")
            if waited > 5.0:
                fail(f"signal {sig}: took {waited:.1f} s to stop")
            if json.load(open(os.path.join(part, "summary.json")))["status"] != "interrupted":
                fail("the summary does not say interrupted")
            ck = os.path.join(tmp, "stopped.fdc")
            shutil.copy(os.path.join(part, "checkpoint.fdc"), ck)
            ok(run(["run", src, "-o", part, "--resume", ck, "--quiet"]), "the resume")
            for name in ("trajectory.csv", "energy.csv", "contacts.csv", "clusters.csv"):
                if open(os.path.join(full, name), "rb").read() != open(os.path.join(part, name), "rb").read():
                    fail(f"signal {sig}: {name} differs from the uninterrupted run's")
            break
        else:
            fail(f"the run always finished before signal {sig} reached it")
    print("SIGTERM and SIGHUP: checkpoint, summary, exit 143 / 129, resumed identical")


def case_left_domain():
    """A particle thrown out of a bounded domain (no wall there) stops the run: exit 3 naming it and
    where, summary status left_domain, a checkpoint; with domain.outside: remove it leaves the run."""
    tmp = tempfile.mkdtemp()
    text = """name: escape
dimension: 2
time: {end: 0.05, step: 2.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
domain: {lower: [0.0, 0.0], upper: [0.01, 0.01]%s}
particles:
  - {radius: 0.001, mass: 1.0e-5, position: [0.005, 0.005], velocity: [0.5, 0.0]}
  - {radius: 0.001, mass: 1.0e-5, position: [0.002, 0.005], velocity: [0.0, 0.0]}
output: {every: 0.01, formats: [csv]}
"""
    stop = os.path.join(tmp, "stop.yaml")
    open(stop, "w").write(text % "")
    out = os.path.join(tmp, "stop")
    r = run(["run", stop, "-o", out, "--quiet"])
    # x = 0.005 + 0.5 t leaves [0, 0.01] at t = 0.01 s: the first step whose end is beyond it
    if r.returncode != 3 or "particle 0 left the domain at t = 0.010002 s: x = 0.010001 m" not in r.stderr:
        fail(f"exit {r.returncode}: {r.stderr!r}")
    s = json.load(open(os.path.join(out, "summary.json")))
    if s["status"] != "left_domain" or not os.path.exists(os.path.join(out, "checkpoint.fdc")):
        fail(f"summary {s}")
    remove = os.path.join(tmp, "remove.yaml")
    open(remove, "w").write(text % ", outside: remove")
    out = os.path.join(tmp, "remove")
    ok(run(["run", remove, "-o", out, "--quiet"]), "domain.outside: remove")
    s = json.load(open(os.path.join(out, "summary.json")))
    if s["particles_removed"] != 1 or s["particles"] != 1 or s["status"] != "completed":
        fail(f"summary {s}")
    print("leaving the domain: stop (exit 3, named, at t = 0.010002 s) or remove (1 removed)")


def case_lock():
    """A second run into a directory a run is writing is refused (exit 2, naming the first's pid);
    the first finishes untouched, and a run after it may use the directory."""
    tmp = tempfile.mkdtemp()
    out = os.path.join(tmp, "out")
    src = box(tmp, "long.yaml", 0.2, "every: 0.01, formats: [csv]")
    first = subprocess.Popen([ARGS.fracdem, "run", src, "-o", out, "--quiet"], stderr=subprocess.PIPE, text=True)
    for _ in range(100):
        if os.path.exists(os.path.join(out, "trajectory.csv")):
            break
        time.sleep(0.05)
    r = run(["run", box(tmp, "short.yaml", 0.002), "-o", out, "--quiet"])
    first_err = first.communicate(timeout=300)[1]
    if first.returncode != 0:
        fail(f"the first run: exit {first.returncode}: {first_err}")
    if r.returncode != 2 or f"pid {first.pid}" not in r.stderr or "another fracdem run" not in r.stderr:
        fail(f"the second run: exit {r.returncode}: {r.stderr!r}")
    times = frame_times(out)
    if abs(times[-1] - 0.2) > 1e-6 or len(times) != 21:
        fail(f"the first run's frames: {times}")
    ok(run(["run", box(tmp, "after.yaml", 0.002), "-o", out, "--quiet"]), "a run after the first")
    print("a second run into a busy directory is refused:", r.stderr.strip())


def case_stale_frames():
    """A shorter run into a longer run's directory leaves exactly its own frames in vtk/ (those
    frames.pvd lists), and no file of a format it does not write."""
    tmp = tempfile.mkdtemp()
    out = os.path.join(tmp, "out")
    ok(run(["run", box(tmp, "long.yaml", 0.01, "every: 1.0e-3, formats: [csv, vtk, forces]"), "-o", out,
            "--quiet"]), "the long run")
    ok(run(["run", box(tmp, "short.yaml", 0.003, "every: 1.0e-3, formats: [vtk]"), "-o", out, "--quiet"]),
       "the short run")
    pvd = {d.get("file") for d in ET.parse(os.path.join(out, "frames.pvd")).getroot().findall(".//DataSet")}
    vtk = sorted("vtk/" + f for f in os.listdir(os.path.join(out, "vtk")))
    if vtk != sorted(pvd) or len(vtk) != 5:  # 4 frames and the walls' surfaces
        fail(f"vtk/ holds {vtk}, frames.pvd lists {pvd}")
    left = sorted(set(os.listdir(out)) - {"vtk", "frames.pvd", "summary.json", "checkpoint.fdc", ".fracdem.lock"})
    if left:
        fail(f"files of the earlier run left: {left}")
    print(f"a shorter rerun: {len(vtk)} frames, as listed; nothing of the earlier run left")


def case_full_disk():
    """Files that cannot grow (RLIMIT_FSIZE: writes fail as on a full disk): the run ends with exit 1
    naming the file, every CSV holds whole records, no temporary file is left, and the last
    checkpoint written resumes the run once there is room."""
    tmp = tempfile.mkdtemp()
    src = box(tmp, "run.yaml", 0.03, "every: 2.0e-4, formats: [csv, vtk], checkpoint_every: 0.005")
    limits = (4_000, 60_000, 200_000)
    for limit in limits:
        out = os.path.join(tmp, f"out-{limit}")

        def cap():
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

        r = run(["run", src, "-o", out, "--quiet"], preexec_fn=cap)
        if r.returncode != 1 or "cannot write" not in r.stderr or "File too large" not in r.stderr \
                or "every output file holds whole records" not in r.stderr:
            fail(f"limit {limit}: exit {r.returncode}: {r.stderr!r}")
        for base, _, files in os.walk(out):
            for f in files:
                p = os.path.join(base, f)
                if f.endswith(".tmp"):
                    fail(f"limit {limit}: a temporary file is left: {p}")
                if f.endswith(".csv"):
                    data = open(p, "rb").read()
                    if data and not data.endswith(b"\n"):
                        fail(f"limit {limit}: {p} ends inside a record")
                    if f == "trajectory.csv":
                        n = {len(row) for row in rows(p)}
                        if n != {8}:
                            fail(f"limit {limit}: rows of {n} fields in {p}")
        ck = os.path.join(out, "checkpoint.fdc")
        if os.path.exists(ck):
            kept = os.path.join(tmp, f"ck-{limit}.fdc")
            shutil.copy(ck, kept)
            ok(run(["run", src, "-o", out, "--resume", kept, "--quiet"]), f"limit {limit}: the resume")
            if abs(json.load(open(os.path.join(out, "summary.json")))["time"] - 0.03) > 1e-6:
                fail(f"limit {limit}: the resumed run did not reach time.end")
    print(f"writes failing at {', '.join(str(l) for l in limits)} bytes: exit 1, whole records, no temporary, "
          "the last checkpoint resumes")


def case_arguments():
    """Bad command lines: one line in fracdem's words each (no parser's dump), exit 2."""
    tmp = tempfile.mkdtemp()
    good = box(tmp, "s.yaml", 0.001)
    cases = {
        ("frobnicate",): "unknown command 'frobnicate'",
        ("run", good, "--threads", "0"): "--threads: must be a whole number from 1 to 4096, got '0'",
        ("run", good, "--threads", "-3"): "--threads: must be a whole number from 1 to 4096, got '-3'",
        ("run", good, "--threads", "many"): "--threads: must be a whole number from 1 to 4096, got 'many'",
        ("run", good, "--threads", "1e9"): "--threads: must be a whole number from 1 to 4096, got '1e9'",
        ("run",): "scenario is required",
        ("run", good, "extra"): "not expected: extra",
        ("check", os.path.join(tmp, "missing.yaml")): "cannot read the scenario file",
        ("run", good, "--resume", os.path.join(tmp, "missing.fdc")): "cannot read the checkpoint",
    }
    for args, want in cases.items():
        r = run(list(args), cwd=tmp)
        lines = r.stderr.splitlines()
        if r.returncode != 2 or len(lines) != 1 or not lines[0].startswith("fracdem: error: ") or want not in lines[0] \
                or len(lines[0]) > 200:
            fail(f"{args}: exit {r.returncode}: {r.stderr!r}")
    if os.path.exists(os.path.join(tmp, "out")):
        fail("a refused command line created the output directory")
    print(f"{len(cases)} bad command lines: one clear line each, exit 2")


def case_big_scenario():
    """A scenario file over the size limit (an explicit particle list of 200000 particles) is refused
    at once with the way out (a CSV file), not parsed for minutes into gigabytes."""
    tmp = tempfile.mkdtemp()
    path = os.path.join(tmp, "big.yaml")
    with open(path, "w") as f:
        f.write("dimension: 3\ntime: {end: 0.01, step: 1.0e-6}\n"
                "contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}\nparticles:\n")
        for k in range(200000):
            f.write(f"  - {{radius: 0.0001, mass: 1.0e-9, position: [{k * 0.001:.3f}, 0.0, 0.0], "
                    "velocity: [0.0, 0.0, 0.0]}\n")
    t0 = time.monotonic()
    r = run(["check", path])
    took = time.monotonic() - t0
    if r.returncode != 2 or "over the 16 MB a scenario may take" not in r.stderr or "CSV file" not in r.stderr:
        fail(f"exit {r.returncode}: {r.stderr!r}")
    if took > 5.0:
        fail(f"took {took:.1f} s to refuse")
    print(f"a {os.path.getsize(path) / 1e6:.0f} MB scenario refused in {took:.2f} s, pointing to a CSV file")


if __name__ == "__main__":
    main(globals())
