"""What the command-line tests share: the arguments ctest passes (CASE --fracdem BIN --root SRC),
failing with a message, and running fracdem."""
import argparse
import os
import subprocess
import sys


class Args:
    fracdem = None  # the CLI under test, an absolute path
    root = None  # the source tree


ARGS = Args()


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def run(args, timeout=600, **kw):
    return subprocess.run([ARGS.fracdem] + args, capture_output=True, text=True, timeout=timeout, **kw)


def main(cases):
    """Run the case named on the command line: the function case_NAME of `cases` (a module's globals())."""
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--fracdem", required=True)
    ap.add_argument("--root", required=True)
    a = ap.parse_args()
    ARGS.fracdem, ARGS.root = os.path.abspath(a.fracdem), os.path.abspath(a.root)
    cases["case_" + a.case]()
