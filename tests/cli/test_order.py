#!/usr/bin/python3
"""Where the particles are in memory never shows in what a run writes (docs/architecture.md,
"Determinism"), run by ctest one case at a time:

    test_order.py CASE --fracdem BUILD/bin/fracdem --root SOURCE_DIR

Cases: memory_order (scenarios with pouring and draining, friction, the fractional law, moving,
servo and finite walls, run re-sorted in memory every step and never: every file they write is the
same bytes, the checkpoint included; summary.json differs in its timings only).
"""
import filecmp
import json
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness import ARGS, fail, main, run  # noqa: E402


def with_sort_every(src, folder, every):
    """The scenario at src with neighbor.sort_every set (its neighbour settings kept), written to folder."""
    text = open(src).read()
    if re.search(r"^neighbor:", text, re.M):
        text = re.sub(r"^neighbor: \{([^}]*)\}", lambda m: "neighbor: {" + re.sub(r",?\s*sort_every: \d+", "", m[1])
                      + f", sort_every: {every}}}", text, flags=re.M)
        text = text.replace("{, ", "{")
    else:
        text += f"\nneighbor: {{sort_every: {every}}}\n"
    path = os.path.join(folder, f"every{every}.yaml")
    open(path, "w").write(text)
    return path


def files_under(folder):
    out = []
    for here, _, names in os.walk(folder):
        out += [os.path.relpath(os.path.join(here, n), folder) for n in names]
    return sorted(out)


def case_memory_order():
    scenarios = ["pour.yaml", "friction2d.yaml", "cohesive2d.yaml", "walls3d.yaml"]
    compared = 0
    for name in scenarios:
        tmp = tempfile.mkdtemp()
        src = os.path.join(ARGS.root, "tests", "scenarios", name)
        outs = []
        for every in (1, 0):
            out = os.path.join(tmp, f"out{every}")
            r = run(["run", with_sort_every(src, tmp, every), "-o", out, "--quiet"], cwd=os.path.dirname(src))
            if r.returncode != 0:
                fail(f"{name}, sort_every {every}: exit {r.returncode}: {r.stderr}")
            outs.append(out)
        a, b = (files_under(o) for o in outs)
        if a != b:
            fail(f"{name}: the runs wrote different files: {sorted(set(a) ^ set(b))}")
        for f in a:
            if f == ".fracdem.lock":  # (the process that held the directory)
                continue
            if f == "summary.json":
                sa, sb = (json.load(open(os.path.join(o, f))) for o in outs)
                for key in set(sa) | set(sb):
                    if "second" not in key and key not in ("started", "finished", "threads") and sa.get(key) != sb.get(key):
                        fail(f"{name}: summary.json's {key}: {sa.get(key)} against {sb.get(key)}")
                continue
            if not filecmp.cmp(os.path.join(outs[0], f), os.path.join(outs[1], f), shallow=False):
                fail(f"{name}: {f} differs between a run re-sorted every step and one never re-sorted")
            compared += 1
    print(f"{len(scenarios)} scenarios re-sorted every step and never: {compared} files the same bytes")


if __name__ == "__main__":
    main(globals())
