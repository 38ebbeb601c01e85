"""What the command-line tests share: the arguments ctest passes (CASE --fracdem BIN --root SRC),
failing with a message, running fracdem, and a folder of its own for each test's temporary files."""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile


class Args:
    fracdem = None  # the CLI under test, an absolute path
    root = None  # the source tree


ARGS = Args()


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def run(args, timeout=600, **kw):
    return subprocess.run([ARGS.fracdem] + args, capture_output=True, text=True, timeout=timeout, **kw)


def with_temporaries(label, body):
    """body() with every temporary folder it makes through tempfile inside one folder of the test's
    own, removed when it passes (its runs' outputs reach hundreds of MB) and named when it fails."""
    base = tempfile.mkdtemp(prefix=f"fracdem-{label}-")
    tempfile.tempdir = base
    try:
        body()
    except BaseException as e:
        if not (isinstance(e, SystemExit) and e.code in (0, None)):
            print(f"(the test's files are kept in {base})")
            raise
    tempfile.tempdir = None
    shutil.rmtree(base, ignore_errors=True)


def main(cases):
    """Run the case named on the command line: the function case_NAME of `cases` (a module's globals())."""
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--fracdem", required=True)
    ap.add_argument("--root", required=True)
    a = ap.parse_args()
    ARGS.fracdem, ARGS.root = os.path.abspath(a.fracdem), os.path.abspath(a.root)
    with_temporaries(a.case, cases["case_" + a.case])
