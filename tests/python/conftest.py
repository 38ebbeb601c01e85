"""The Python module's tests: run by ctest (make test) with PYTHONPATH=build/python, FRACDEM_BIN
the CLI and FRACDEM_ROOT the source tree."""
import os
import sys

import pytest

ROOT = os.environ.get("FRACDEM_ROOT", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BIN = os.environ.get("FRACDEM_BIN", os.path.join(ROOT, "build", "bin", "fracdem"))
sys.path.insert(0, os.environ.get("FRACDEM_PYTHONPATH", os.path.join(ROOT, "build", "python")))


def scenario(name):
    return os.path.join(ROOT, "tests", "scenarios", name)


@pytest.fixture
def root():
    return ROOT


@pytest.fixture
def cli():
    return BIN


def pair(gap=1e-4, speed=0.1, law=None, **extra):
    """Two equal spheres approaching head-on along x in free space, no gravity: they touch after
    exactly gap / (2 speed)."""
    r = 1e-3
    d = {"name": "pair", "dimension": 3, "time": {"end": 2e-3, "step": 1e-6},
         "contact": law or {"law": "spring-dashpot", "contact_time": 1e-4, "restitution": 0.5},
         "materials": {"grain": {"density": 2500.0}},
         "particles": [{"material": "grain", "radius": r, "position": [-(r + gap / 2), 0.0, 0.0],
                        "velocity": [speed, 0.0, 0.0]},
                       {"material": "grain", "radius": r, "position": [r + gap / 2, 0.0, 0.0],
                        "velocity": [-speed, 0.0, 0.0]}],
         "output": {"every": 1e-4}}
    d.update(extra)
    return d
