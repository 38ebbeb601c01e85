#!/usr/bin/python3
"""Hostile and edge-case input on the command line, run by ctest one case at a time:

    test_inputs.py CASE --fracdem BUILD/bin/fracdem --root SOURCE_DIR

Cases: hostile (the corpus tests/scenarios/hostile/: each file's exit code and every line fracdem
prints on stderr, for check and for run), csv_columns (a particle file with a million columns: at
most 20 problems listed), inserts (what inserters place is reported: warnings at check time, the
shortfall at the end, due and placed in summary.json), summary (summary.json is strict JSON, and the
relative energy error of a pour from rest is measured against a scale that is not zero),
calibrate_range (calibrate refuses a restitution it cannot reach, naming the range), empty_output
(-o "" refused).
"""
import json
import os
import shutil
import tempfile

from harness import ARGS, fail, main, run


def strict_json(path):
    """summary.json as JSON allows it: no NaN, no Infinity."""
    def refuse(name):
        fail(f"{path}: {name} is not JSON")
    return json.load(open(path), parse_constant=refuse)


# ------------------------------------------------------------------------------------------------
def case_hostile():
    """tests/scenarios/hostile/expected.tsv: FILE, exit code, a line of stderr (after 'fracdem: ').
    check must give exactly those lines; run the same exit code, the same errors (and no output
    directory) or, where check accepts, those warnings among its own."""
    folder = tempfile.mkdtemp()
    shutil.rmtree(folder)
    shutil.copytree(os.path.join(ARGS.root, "tests", "scenarios", "hostile"), folder)
    expected = {}
    for line in open(os.path.join(folder, "expected.tsv")):
        name, code, message = line.rstrip("\n").split("\t", 2)
        e = expected.setdefault(name, {"code": int(code), "lines": []})
        if message:
            e["lines"].append("fracdem: " + message)
    files = sorted(f for f in os.listdir(folder) if f.endswith(".yaml"))
    if sorted(expected) != files:
        fail(f"expected.tsv and the files differ: {sorted(set(files) ^ set(expected))}")
    for name in files:
        want = expected[name]
        r = run(["check", name], cwd=folder, timeout=60)
        if r.returncode != want["code"] or r.stderr.splitlines() != want["lines"]:
            fail(f"check {name}: exit {r.returncode}\n got:  {r.stderr.splitlines()}\n want: {want['lines']}")
        out = os.path.join(folder, "out-" + name)
        r = run(["run", name, "-o", out, "--quiet"], cwd=folder, timeout=120)
        lines = r.stderr.splitlines()
        if r.returncode != want["code"] or (want["code"] != 0 and lines != want["lines"]) or \
                any(l not in lines for l in want["lines"]):
            fail(f"run {name}: exit {r.returncode}\n got:  {lines}\n want: {want['lines']}")
        if want["code"] != 0 and os.path.exists(out):
            fail(f"run {name} was refused but made its output directory")
    print(f"{len(files)} hostile scenarios: each one's exit code and every message, for check and run")


def case_csv_columns():
    """A header of a million unknown columns (it printed 999,994 lines, 117 MB): 20 listed, then a count."""
    tmp = tempfile.mkdtemp()
    with open(os.path.join(tmp, "wide.csv"), "w") as f:
        f.write("radius,mass,x,vx," + ",".join(f"c{k}" for k in range(1000000)) + "\n0.001,1e-5,0.01,0.0\n")
    open(os.path.join(tmp, "s.yaml"), "w").write(
        "dimension: 1\ntime: {end: 0.01, step: 1.0e-6}\n"
        "contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}\ngenerate:\n  - file: wide.csv\n")
    r = run(["check", "s.yaml"], cwd=tmp, timeout=120)
    lines = r.stderr.splitlines()
    if r.returncode != 2 or len(lines) != 21 or "999980 more problems in this file; the first 20 are listed" not in lines[-1]:
        fail(f"exit {r.returncode}, {len(lines)} lines, the last {lines[-1:]!r}")
    print(f"a million columns: {len(lines)} lines ({len(r.stderr)} bytes) on stderr")


def case_inserts():
    """An inserter whose region another particle's lattice fills: check warns, the run places none
    and says so at the end, and summary.json has due and placed; one that places all of them says
    nothing."""
    tmp = tempfile.mkdtemp()
    open(os.path.join(tmp, "s.yaml"), "w").write("""dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
domain: {lower: [0.0, 0.0], upper: [0.05, 0.05]}
insert:
  - region: {lower: [0.0, 0.0], upper: [0.0042, 0.0042]}
    particle: {radius: 0.001, mass: 1.0e-5}
    rate: 1000.0
    count: 5
  - region: {lower: [0.01, 0.03], upper: [0.04, 0.045]}
    particle: {radius: 0.001, mass: 1.0e-5}
    rate: 1000.0
    count: 5
generate:
  - lattice: {kind: cubic, spacing: 0.002, counts: [3, 3], origin: [0.001, 0.001]}
    particle: {radius: 0.001, mass: 1.0e-5}
""")
    r = run(["run", "s.yaml", "-o", "out", "--quiet"], cwd=tmp)
    if r.returncode != 0:
        fail(f"exit {r.returncode}: {r.stderr}")
    lines = r.stderr.splitlines()
    want_check = "insert[0]'s region has no free place at the start"
    want_end = "insert[0] placed 0 of the 5 particles due by t = 0.01 s"
    if not any(want_check in l for l in lines) or not any(want_end in l for l in lines) or \
            any("insert[1]" in l for l in lines):
        fail(f"stderr: {lines}")
    summary = strict_json(os.path.join(tmp, "out", "summary.json"))
    if summary["inserts"] != [{"due": 5, "placed": 0}, {"due": 5, "placed": 5}] or summary["particles_inserted"] != 5:
        fail(f"summary.json: inserts {summary['inserts']}, particles_inserted {summary['particles_inserted']}")
    print("an inserter with no room: warned at check time and at the end; summary.json: due 5, placed 0")


def case_summary():
    """Grains poured at rest and falling under gravity onto a floor: summary.json is strict JSON and
    its relative energy error is the absolute one over the sum of the balance's magnitudes (it was 0:
    divided by the kinetic energy put in, of which there is none)."""
    tmp = tempfile.mkdtemp()
    open(os.path.join(tmp, "s.yaml"), "w").write("""dimension: 2
time: {end: 0.05, step: 2.0e-6}
gravity: [0.0, -9.81]
contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}
domain: {lower: [0.0, 0.0], upper: [0.02, 0.02], periodic: [true, false]}
walls:
  - {name: floor, point: [0.0, 0.0], normal: [0.0, 1.0]}
insert:
  - region: {lower: [0.0, 0.01], upper: [0.02, 0.02]}
    particle: {radius: 0.001, mass: 1.0e-5}
    rate: 2000.0
    count: 40
""")
    r = run(["run", "s.yaml", "-o", "out", "--quiet"], cwd=tmp)
    if r.returncode != 0:
        fail(f"exit {r.returncode}: {r.stderr}")
    s = strict_json(os.path.join(tmp, "out", "summary.json"))
    energy = [l.split(",") for l in open(os.path.join(tmp, "out", "energy.csv")).read().splitlines()[1:]]
    kinetic, work, external = (float(v) for v in energy[-1][1:4])
    scale = kinetic + abs(work) + abs(external)  # (nothing removed, no kinetic energy put in)
    error = s["energy_balance_error"]
    if s["particles_inserted"] != 40 or not (abs(error) > 0.0 and abs(
            s["energy_balance_error_relative"] - error / scale) <= 1e-5 * abs(error / scale)):
        fail(f"relative {s['energy_balance_error_relative']}, absolute {error}, scale {scale}")
    if not abs(s["energy_balance_error_relative"]) < 1e-3:
        fail(f"the energy balance is off by {s['energy_balance_error_relative']}")
    print(f"summary.json strict; relative energy error {s['energy_balance_error_relative']:.3g} "
          f"(absolute {error:.3g} J over {scale:.3g} J)")


def case_calibrate_range():
    for e in ("1e-5", "5e-324", "0.0009"):
        r = run(["calibrate", "--restitution", e, "--contact-time", "1e-4", "--mass", "1e-5", "--json"])
        if r.returncode != 2 or "reaches restitutions from 0.001 to 1" not in r.stderr or r.stdout:
            fail(f"--restitution {e}: exit {r.returncode}: {r.stderr!r} {r.stdout!r}")
    r = run(["calibrate", "--restitution", "0.001", "--contact-time", "1e-4", "--mass", "1e-5", "--json"])
    got = json.loads(r.stdout)
    if r.returncode != 0 or abs(got["restitution"] - 1e-3) > 1e-9 or abs(got["contact_time"] - 1e-4) > 1e-12:
        fail(f"--restitution 0.001: exit {r.returncode}: {r.stdout}")
    print("calibrate: restitutions below 0.001 refused with the range; 0.001 reached")


def case_empty_output():
    tmp = tempfile.mkdtemp()
    r = run(["run", os.path.join(ARGS.root, "tests", "scenarios", "pour.yaml"), "-o", "", "--quiet"], cwd=tmp)
    if r.returncode != 2 or r.stderr.strip() != \
            "fracdem: error: -o: the output directory is empty: give a directory (out/run1, say)" or os.listdir(tmp):
        fail(f"exit {r.returncode}: {r.stderr!r}")
    print('-o "" refused, nothing written')


if __name__ == "__main__":
    main(globals())
