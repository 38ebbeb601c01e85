#!/usr/bin/python3
"""The documentation's commands run as written, on a clean copy of the repository, run by ctest:

    test_docs.py readme --fracdem BUILD/bin/fracdem --root SOURCE_DIR

readme: every command in README.md's indented blocks that is not a make target (`make run` and
`make test` are what ran this), in order, from the root of a fresh copy of the tracked files with
the built CLI at build/bin/fracdem; then every complete `fracdem ...` command quoted in README.md
and docs/ (a command with a placeholder, FILE, DIR, S.yaml, CK, is a synopsis, not a command).
Each must exit 0; the heap's picture must land in out/heap/, and nothing outside out/ be written.
"""
import os
import re
import shutil
import subprocess
import tempfile

from harness import ARGS, fail, main


def tree(folder):
    out = set()
    for base, dirs, files in os.walk(folder):
        rel = os.path.relpath(base, folder)
        if rel.split(os.sep)[0] in ("out", "build"):
            continue
        out.update(os.path.normpath(os.path.join(rel, f)) for f in files)
    return out


def tracked_files():
    """The repository's files: git's list, or (no git, or a tree git will not read) every file but
    the build and output folders'."""
    listed = subprocess.run(["git", "-C", ARGS.root, "ls-files", "-z"], capture_output=True)
    if listed.returncode == 0 and listed.stdout:
        return [f for f in listed.stdout.decode().split("\0") if f]
    out = []
    for base, dirs, files in os.walk(ARGS.root):
        dirs[:] = [d for d in dirs if not (d.startswith("build") or d in ("out", ".git"))]
        out += [os.path.relpath(os.path.join(base, f), ARGS.root) for f in files]
    return out


def case_readme():
    clone = tempfile.mkdtemp()
    for rel in tracked_files():
        src = os.path.join(ARGS.root, rel)
        if os.path.isfile(src):
            os.makedirs(os.path.dirname(os.path.join(clone, rel)), exist_ok=True)
            shutil.copy2(src, os.path.join(clone, rel))
    os.makedirs(os.path.join(clone, "build", "bin"))
    os.symlink(ARGS.fracdem, os.path.join(clone, "build", "bin", "fracdem"))
    before = tree(clone)
    readme = open(os.path.join(clone, "README.md")).read()
    commands = [l[4:] for l in readme.splitlines() if l.startswith("    ") and not l.startswith("     ")
                and re.match(r"(build/bin/|examples/)", l[4:])]
    quoted = []
    for name in ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(clone, "docs")) if f.endswith(".md")):
        for c in re.findall(r"`(fracdem (?:run|check|calibrate) [^`]+)`", open(os.path.join(clone, name)).read()):
            if not re.search(r"\b(FILE|DIR|CK|S\.yaml)\b", c):
                quoted.append("build/bin/" + c)
    if len(commands) < 6:
        fail(f"README.md's commands not found: {commands}")
    env = dict(os.environ, PATH=os.path.join(clone, "build", "bin") + os.pathsep + os.environ["PATH"])
    for c in commands + quoted:
        r = subprocess.run(["bash", "-c", c], cwd=clone, capture_output=True, text=True, timeout=600, env=env)
        if r.returncode != 0:
            fail(f"`{c}`: exit {r.returncode}\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
        if "warning" in r.stderr:
            fail(f"`{c}` warns: {r.stderr}")
    png = os.path.join(clone, "out", "heap", "heap.png")
    if not os.path.isfile(png) or open(png, "rb").read(8) != b"\x89PNG\r\n\x1a\n":
        fail("the heap's picture is not at out/heap/heap.png")
    if tree(clone) != before:
        fail(f"written outside out/: {sorted(tree(clone) - before)}")
    print(f"{len(commands)} commands of README.md and {len(quoted)} quoted in the docs run as written")


if __name__ == "__main__":
    main(globals())
