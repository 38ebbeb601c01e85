#!/usr/bin/python3
"""A run split between processes writes the same bytes as one on one process (docs/scaling.md), run
by ctest one case at a time under the environment FRACDEM_MPIEXEC names mpirun in:

    test_split.py CASE --fracdem BUILD/bin/fracdem --root SOURCE_DIR

Cases:
  same_bytes   the cohesive fractional box (contacts across the cuts for its 15000 steps), the
               frictional 2-D box, the rotating drum (moving walls, friction, rolling resistance),
               the closed box with a servo lid (the walls' loads summed over the processes),
               a frictional pour (insertion, removal behind a plane), the hopper (a mesh wall,
               insertion and removal, an unbounded domain), particles leaving a box and removed
               (domain.outside: remove), the cohesive and the frictional box with RK4, the
               Lees-Edwards shear cell,
               the peers' gas (frictionless and fractional) and a frictional bed, each on 1, 2, 3
               and 4 processes: every file the same bytes (summary.json: its timings and what the
               processes did aside); in the last three particles travel farther than the skin, so
               that the split is made again many times; the bricks given by `decomposition` (and
               refused where they do not multiply to the processes); 2 processes of 2 threads each
  resume       a run on 3 processes stopped halfway, resumed on 2: the same bytes as one
               uninterrupted run on 1 (the cohesive box, and the frictional pour while it pours)
  old_history  a fractional contact held by body forces for 2 10^5 steps while its pair drifts
               across the cuts: its particles change hands with a history older than 10^5 steps
               (the same bytes on 1 to 4 processes, the contact never ends)
  rebalance    a moving load: a block of particles drifting through a periodic box, on 2, 3 and 4
               processes with `rebalance` (the bricks re-cut as it moves): the same bytes as on 1,
               the load within 25% of even on average where the fixed bricks leave it 50% over
  failures     a contact that becomes unstable in one process's brick, and a particle leaving
               the domain: every process stops, one message, exit 3, the same files as on one
               process; what a split run does not do (the event-driven integrator) refused at once,
               exit 2, one message, nothing written
"""
import csv
import filecmp
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness import ARGS, fail, main, run  # noqa: E402

TIMING = ("wall_seconds", "particle_steps_per_second", "ranks", "steps_this_run", "splits", "communication_seconds",
          "split_seconds", "communication_bytes", "load_imbalance", "rebalances")


def mpirun(n, args, cwd):
    cmd = [ARGS.fracdem] + args if n == 1 else [os.environ["FRACDEM_MPIEXEC"], "-np", str(n), ARGS.fracdem] + args
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600, cwd=cwd)


def files_under(folder):
    out = []
    for here, _, names in os.walk(folder):
        out += [os.path.relpath(os.path.join(here, n), folder) for n in names]
    return sorted(f for f in out if f != ".fracdem.lock")


def same_outputs(a, b, what):
    """Every file of a and b the same bytes (summary.json: every key but the timings and what this
    process did). Returns how many."""
    fa, fb = files_under(a), files_under(b)
    if fa != fb:
        fail(f"{what}: different files: {sorted(set(fa) ^ set(fb))}")
    for f in fa:
        if f == "summary.json":
            sa, sb = (json.load(open(os.path.join(d, f))) for d in (a, b))
            for key in set(sa) | set(sb):
                if key not in TIMING and sa.get(key) != sb.get(key):
                    fail(f"{what}: summary.json's {key}: {sa.get(key)} against {sb.get(key)}")
        elif not filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False):
            fail(f"{what}: {f} differs")
    return len(fa)


def peers(folder, name, args):
    """A scenario of bench/peers/scenario.py, writing CSV and VTK frames."""
    text = subprocess.run(["/usr/bin/python3", os.path.join(ARGS.root, "bench", "peers", "scenario.py")] + args,
                          capture_output=True, text=True, check=True).stdout
    steps = int(args[2])
    text = text.replace("formats: []", "formats: [csv, vtk]").replace(
        f"output: {{every: {steps * 2e-6!r}", f"output: {{every: {steps * 2e-6 / 8!r}")
    path = os.path.join(folder, name)
    open(path, "w").write(text)
    return path


def travelled(folder):
    """The largest distance a particle moved between the first and the last frame (trajectory.csv)."""
    first, last = {}, {}
    with open(os.path.join(folder, "trajectory.csv"), newline="") as f:
        r = csv.reader(f)
        next(r)
        t0 = None
        for row in r:
            t, pid, x = float(row[0]), row[1], [float(v) for v in row[2:5]]
            t0 = t if t0 is None else t0
            (first if t == t0 else last)[pid] = x
    return max(sum((a - b) ** 2 for a, b in zip(first[p], last[p])) ** 0.5 for p in last)


def frictional_pour(folder):
    """Insertion and removal: tests/scenarios/pour.yaml with friction and rolling resistance, 400
    particles due (the region fills: some wait), 239 placed, most of them leaving through the
    remove plane; periodic across the channel."""
    text = open(os.path.join(ARGS.root, "tests", "scenarios", "pour.yaml")).read()
    for a, b in (("restitution: 0.5}", "restitution: 0.5, friction: 0.5, rolling_friction: 0.05}"),
                 ("rate: 10000.0", "rate: 20000.0"), ("count: 150", "count: 400"), ("end: 0.03", "end: 0.04")):
        assert a in text
        text = text.replace(a, b)
    path = os.path.join(folder, "frictional_pour.yaml")
    open(path, "w").write(text)
    return path


def hopper(folder):
    """examples/walls/hopper.yaml for 0.12 s: a mesh wall, insertion above it, removal below it,
    an unbounded domain (the bricks cut across the particles and the insertion region)."""
    text = open(os.path.join(ARGS.root, "examples", "walls", "hopper.yaml")).read()
    text = text.replace("end: 1.5", "end: 0.12").replace("every: 0.01", "every: 0.02")
    text = text.replace("file: hopper.stl", "file: " + os.path.join(ARGS.root, "examples", "walls", "hopper.stl"))
    path = os.path.join(folder, "hopper.yaml")
    open(path, "w").write(text)
    return path


def leaving(folder):
    """A bounded box without walls whose particles leave it and are removed (domain.outside: remove)."""
    path = os.path.join(folder, "leaving.yaml")
    open(path, "w").write(LEAVE.replace("upper: [0.04, 0.04]}", "upper: [0.04, 0.04], outside: remove}")
                          .replace("end: 0.01", "end: 0.02"))
    return path


def with_rk4(folder, name):
    """A scenario of tests/scenarios stepped with RK4 (the paper's integrator)."""
    text = open(os.path.join(ARGS.root, "tests", "scenarios", name)).read()
    assert "integrator" not in text and "\ntime:" in text
    path = os.path.join(folder, "rk4_" + name)
    open(path, "w").write(text.replace("\ntime:", "\nintegrator: rk4\ntime:"))
    return path


def shear_cell(folder):
    """examples/shear/cell.yaml to a strain of 1: Lees-Edwards shear with friction, contacts through
    the sliding gradient faces (the shear's power summed over the processes)."""
    text = open(os.path.join(ARGS.root, "examples", "shear", "cell.yaml")).read()
    assert "end: 0.5," in text and "every: 0.005" in text
    path = os.path.join(folder, "shear_cell.yaml")
    open(path, "w").write(text.replace("end: 0.5,", "end: 0.05,").replace("every: 0.005", "every: 0.01"))
    return path


def case_same_bytes():
    tmp = tempfile.mkdtemp()
    scen = os.path.join(ARGS.root, "tests", "scenarios")
    drum = os.path.join(tmp, "drum.yaml")  # rotating cylinder and discs, friction and rolling resistance
    open(drum, "w").write(open(os.path.join(ARGS.root, "examples", "walls", "drum.yaml")).read()
                          .replace("end: 3.0", "end: 0.06").replace("every: 0.02", "every: 0.01"))
    cases = [(os.path.join(scen, "cohesive2d.yaml"), 0.0), (os.path.join(scen, "friction2d.yaml"), 0.0), (drum, 0.0),
             (os.path.join(scen, "walls3d.yaml"), 0.0),  # discs, a plate, a cone, a servo lid
             (frictional_pour(tmp), 0.0), (hopper(tmp), 0.0), (leaving(tmp), 0.0),
             (with_rk4(tmp, "cohesive2d.yaml"), 0.0), (with_rk4(tmp, "friction2d.yaml"), 0.0), (shear_cell(tmp), 0.0),
             (peers(tmp, "gas.yaml", ["gas", "8", "8000"]), 0.00028),
             (peers(tmp, "fractional.yaml", ["gas", "7", "8000", "--alpha", "0.6"]), 0.00028),
             (peers(tmp, "bed.yaml", ["bed", "6", "8000", "--friction", "0.5"]), 0.00028)]
    compared = 0
    for path, skin in cases:
        name = os.path.basename(path)
        outs = {}
        for n in (1, 2, 3, 4):
            out = os.path.join(tmp, f"{name}.{n}")
            r = mpirun(n, ["run", path, "-o", out, "--quiet"], os.path.dirname(path))
            if r.returncode != 0:
                fail(f"{name} on {n}: exit {r.returncode}: {r.stderr}")
            outs[n] = out
            if n > 1:
                compared += same_outputs(outs[1], out, f"{name} on 1 and {n} processes")
        if skin > 0 and not travelled(outs[1]) > skin:
            fail(f"{name}: the particles moved {travelled(outs[1])} m at most, less than the skin: no new split")
        if json.load(open(os.path.join(outs[4], "summary.json"))).get("ranks") != 4:
            fail(f"{name}: summary.json does not say 4 ranks")
    # the bricks given: 4 along x (the least surface cuts 2 x 2), the same bytes; counts that do not
    # multiply to the processes refused, the key named
    text = open(cases[0][0]).read() + "decomposition: [4, 1]\n"
    given = os.path.join(tmp, "given.yaml")
    open(given, "w").write(text)
    out = os.path.join(tmp, "given")
    r = mpirun(4, ["run", given, "-o", out, "--quiet"], tmp)
    if r.returncode != 0:
        fail(f"decomposition [4, 1] on 4: exit {r.returncode}: {r.stderr}")
    compared += same_outputs(os.path.join(tmp, "cohesive2d.yaml.1"), out, "decomposition [4, 1] on 4 processes")
    r = mpirun(3, ["run", given, "-o", os.path.join(tmp, "bad")], tmp)
    said = ours(r.stderr)
    if r.returncode != 2 or len(said) != 1 or "decomposition" not in said[0] or "for 3 processes" not in said[0]:
        fail(f"decomposition [4, 1] on 3: exit {r.returncode}: {r.stderr!r}")
    # processes and threads together
    path = cases[0][0]
    out = os.path.join(tmp, "threads")
    r = mpirun(2, ["run", path, "-o", out, "--quiet", "--threads", "2"], os.path.dirname(path))
    if r.returncode != 0:
        fail(f"2 processes of 2 threads: exit {r.returncode}: {r.stderr}")
    compared += same_outputs(os.path.join(tmp, "cohesive2d.yaml.1"), out, "2 processes of 2 threads")
    print(f"{len(cases)} scenarios on 1 to 4 processes: {compared} files the same bytes")


def case_resume():
    tmp = tempfile.mkdtemp()
    for path, end, half in ((os.path.join(ARGS.root, "tests", "scenarios", "cohesive2d.yaml"), "end: 0.03", "end: 0.02"),
                            (frictional_pour(tmp), "end: 0.04", "end: 0.013")):
        name = os.path.basename(path)
        src = open(path).read()
        assert end in src
        full, part = os.path.join(tmp, "full_" + name), os.path.join(tmp, "half_" + name)
        open(full, "w").write(src)
        open(part, "w").write(src.replace(end, half))
        one, split = os.path.join(tmp, name + ".one"), os.path.join(tmp, name + ".split")
        for n, args in ((1, ["run", full, "-o", one]), (3, ["run", part, "-o", split]),
                        (2, ["run", full, "-o", split, "--resume", os.path.join(split, "checkpoint.fdc")])):
            r = mpirun(n, args + ["--quiet"], tmp)
            if r.returncode != 0:
                fail(f"{args} on {n}: exit {r.returncode}: {r.stderr}")
        k = same_outputs(one, split, f"{name} run on 1, against 3 then resumed on 2")
        print(f"{name} stopped on 3 processes at {half}, resumed on 2: {k} files the same bytes as one run on 1")


OLD = """name: old-history
dimension: 2
time: {end: 0.2, step: 1.0e-6}
contact: {law: fractional, alpha: 0.5, contact_time: 1.0e-4, restitution: 0.9, history: fast}
domain: {lower: [0.0, 0.0], upper: [0.04, 0.01], periodic: [true, true]}
particles:
  - {position: [0.005, 0.005], velocity: [0.1, 0.0], radius: 0.001, mass: 1.0e-5}
  - {position: [0.007, 0.005], velocity: [0.1, 0.0], radius: 0.001, mass: 1.0e-5}
body_forces:
  - {constant: [2.0e-4, 0.0], particles: [0]}
  - {constant: [-2.0e-4, 0.0], particles: [1]}
output: {every: 0.01, formats: [csv], checkpoint_every: 0.05}
"""


def case_old_history():
    tmp = tempfile.mkdtemp()
    path = os.path.join(tmp, "old.yaml")
    open(path, "w").write(OLD)
    outs = {}
    for n in (1, 2, 3, 4):
        outs[n] = os.path.join(tmp, f"old{n}")
        r = mpirun(n, ["run", path, "-o", outs[n], "--quiet"], tmp)
        if r.returncode != 0:
            fail(f"on {n}: exit {r.returncode}: {r.stderr}")
        if n > 1:
            same_outputs(outs[1], outs[n], f"the old contact on 1 and {n} processes")
    # one contact, from the first step to the end (the body forces press the pair together: it creeps)
    rows = list(csv.DictReader(open(os.path.join(outs[1], "contacts.csv"))))
    if len(rows) != 1 or rows[0]["begin"] != "0" or rows[0]["end"] != "":
        fail(f"contacts.csv: {rows}, not one contact from t = 0 open at the end")
    # on 2 processes the cut is at x = 0.02: both particles cross it after step 10^5 (t = 0.1 s)
    crossed = {}
    with open(os.path.join(outs[1], "trajectory.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if float(row["x"]) >= 0.02 and row["id"] not in crossed:
                crossed[row["id"]] = float(row["t"])
    if sorted(crossed) != ["0", "1"] or min(crossed.values()) <= 0.1:
        fail(f"the pair crossed x = 0.02 at {crossed}: not both, after t = 0.1 s")
    splits = json.load(open(os.path.join(outs[2], "summary.json")))["splits"]
    if splits < 2:
        fail(f"on 2 processes the split was made {splits} times: no particle changed hands")
    print(f"a contact {min(crossed.values()) / 1e-6:.0f} steps old or more moved between processes ({splits} splits "
          f"on 2): the same bytes on 1 to 4")


MOVING = """name: moving-load
dimension: 2
time: {end: 0.02, step: 2.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.8}
domain: {lower: [0.0, 0.0], upper: [0.08, 0.02], periodic: [true, true]}
generate:
  - lattice: {kind: hexagonal, spacing: 0.0021, counts: [12, 8], origin: [0.005, 0.001]}
    particle: {radius: 0.001, mass: 1.0e-5}
    velocity: {uniform: [3.7, 4.3], seed: 5}
output: {every: 0.002, formats: [csv]}
"""


def case_rebalance():
    tmp = tempfile.mkdtemp()
    fixed, moving = os.path.join(tmp, "fixed.yaml"), os.path.join(tmp, "moving.yaml")
    open(fixed, "w").write(MOVING)
    open(moving, "w").write(MOVING + "rebalance: {imbalance: 1.2}\n")
    one = os.path.join(tmp, "one")
    r = mpirun(1, ["run", moving, "-o", one, "--quiet"], tmp)
    if r.returncode != 0:
        fail(f"on 1: exit {r.returncode}: {r.stderr}")
    said = []
    for n in (2, 3, 4):
        got = {}
        for name, path in (("fixed", fixed), ("rebalanced", moving)):
            out = os.path.join(tmp, f"{name}{n}")
            r = mpirun(n, ["run", path, "-o", out, "--quiet"], tmp)
            if r.returncode != 0:
                fail(f"{name} on {n}: exit {r.returncode}: {r.stderr}")
            same_outputs(one, out, f"{name} on 1 and {n} processes")
            got[name] = json.load(open(os.path.join(out, "summary.json")))
        fixed_load, load = got["fixed"]["load_imbalance"], got["rebalanced"]["load_imbalance"]
        cuts = got["rebalanced"]["rebalances"]
        if not (load < 1.25 and fixed_load > 1.5 and cuts >= 3 and got["fixed"]["rebalances"] == 0):
            fail(f"on {n}: the load {load} over the mean rebalanced ({cuts} re-cuts), {fixed_load} fixed: not within "
                 f"1.25 against above 1.5")
        said.append(f"{n}: {fixed_load:.2f} fixed, {load:.2f} with {cuts} re-cuts")
    print("the most loaded process over the mean, on " + "; ".join(said) + "; the same bytes as on 1")


CRASH = """name: crash
dimension: 2
time: {end: 0.02, step: 1.0e-5}
contact: {law: spring-dashpot, stiffness: 0.5, damping: 0.0}
particles:
  - {position: [0.000, 0.0], velocity: [0.0, 0.0], radius: 0.001, mass: 1.0e-5}
  - {position: [0.0030, 0.0], velocity: [0.0, 0.0], radius: 0.001, mass: 1.0e-5}
  - {position: [0.0100, 0.0], velocity: [0.0, 0.0], radius: 0.001, mass: 1.0e-5}
  - {position: [0.0130, 0.0], velocity: [0.0, 0.0], radius: 0.001, mass: 1.0e-5}
  - {position: [0.0200, 0.0], velocity: [0.0, 0.0], radius: 0.001, mass: 1.0e-5}
  - {position: [0.0221, 0.0], velocity: [-0.5, 0.0], radius: 0.001, mass: 1.0e-5}
output: {every: 1.0e-3, formats: [csv], checkpoint_every: 5.0e-4}
"""

LEAVE = """name: leave
dimension: 2
time: {end: 0.01, step: 2.0e-6}
domain: {lower: [0.0, 0.0], upper: [0.04, 0.04]}
contact: {law: spring-dashpot, stiffness: 6669.0, damping: 0.001}
generate:
  - lattice: {kind: cubic, spacing: 0.0032, counts: [10, 10], origin: [0.004, 0.004]}
    particle: {radius: 0.0014, mass: 1.35e-5}
    velocity: {uniform: [-2.0, 2.0], seed: 11}
output: {every: 1.0e-3, formats: [csv]}
"""


def ours(stderr):
    return [line for line in stderr.splitlines() if line.startswith("fracdem: ") and "warning" not in line]


def case_failures():
    tmp = tempfile.mkdtemp()
    # the contact 4-5 is in the last brick only (3 bricks along x): the others roll their step back
    for name, text, expect in (("crash", CRASH, "contact 4-5 overlaps"), ("leave", LEAVE, "left the domain")):
        path = os.path.join(tmp, name + ".yaml")
        open(path, "w").write(text)
        outs = []
        for n in (1, 3):
            out = os.path.join(tmp, f"{name}{n}")
            r = mpirun(n, ["run", path, "-o", out, "--quiet"], tmp)
            said = ours(r.stderr)
            if r.returncode != 3 or len(said) != 2 or expect not in said[0]:
                fail(f"{name} on {n}: exit {r.returncode}, not 3 with one message saying '{expect}': {r.stderr!r}")
            outs.append((out, said[0]))
        if outs[0][1] != outs[1][1]:
            fail(f"{name}: the message on 3 processes differs: {outs[1][1]!r} against {outs[0][1]!r}")
        same_outputs(outs[0][0], outs[1][0], f"{name} on 1 and 3 processes")
    hard = os.path.join(ARGS.root, "examples", "paper", "fig4-event-driven.yaml")
    out = os.path.join(tmp, "hard")
    r = mpirun(2, ["run", hard, "-o", out], tmp)
    said = ours(r.stderr)
    if r.returncode != 2 or len(said) != 1 or "the event-driven integrator runs on one process" not in said[0] or \
            os.path.exists(out):
        fail(f"the event-driven integrator on 2 processes: exit {r.returncode}: {r.stderr!r}")
    print("an unstable contact in one brick and a particle leaving: stopped everywhere, one message, the same files; "
          "the event-driven integrator refused")


if __name__ == "__main__":
    main(globals())
