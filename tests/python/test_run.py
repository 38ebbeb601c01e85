"""Runs driven from Python: the CLI's bytes, checkpoints both ways, the GIL released while
stepping, Ctrl-C between steps, memory flat over long runs."""
import filecmp
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import fracdem
from conftest import pair, scenario

TIMING = ("wall_seconds", "particle_steps_per_second")


def files_under(folder):
    out = []
    for here, _, names in os.walk(folder):
        out += [os.path.relpath(os.path.join(here, n), folder) for n in names]
    return sorted(f for f in out if f != ".fracdem.lock")


def assert_same_outputs(a, b, ignore=()):
    """Every file the same bytes (summary.json: every key but the timings and those in `ignore`)."""
    skip = TIMING + tuple(ignore)
    fa, fb = files_under(a), files_under(b)
    assert fa == fb and len(fa) > 5
    for f in fa:
        if f == "summary.json":
            sa, sb = (json.load(open(os.path.join(d, f))) for d in (a, b))
            assert {k: v for k, v in sa.items() if k not in skip} == {k: v for k, v in sb.items() if k not in skip}
        else:
            assert filecmp.cmp(os.path.join(a, f), os.path.join(b, f), shallow=False), f


@pytest.mark.parametrize("name", ["cohesive2d.yaml", "pour.yaml", "friction2d.yaml"])
def test_the_same_bytes_as_the_cli(tmp_path, cli, name):
    subprocess.run([cli, "run", scenario(name), "-o", str(tmp_path / "cli"), "--quiet"], check=True)
    # stepped in uneven chunks, one step at a time for a while, views held across steps
    with fracdem.Simulation(scenario(name), output=tmp_path / "py") as sim:
        held = sim.positions
        sim.step(1)
        for _ in range(300):
            sim.step(1)
            held = sim.positions
        sim.step(777, callback=lambda s: s.velocities.sum(), every=50)
        sim.run(callback=lambda s: s.contacts(), every=333)
        assert sim.time == pytest.approx(sim.end_time) and held is not None
    assert sim.finished and sim.status == "finished"
    with pytest.raises(RuntimeError, match="finished"):
        sim.step(1)
    assert_same_outputs(tmp_path / "cli", tmp_path / "py")
    summary = json.load(open(tmp_path / "py" / "summary.json"))
    assert summary["status"] == "completed" and summary["wall_seconds"] > 0.0


def test_checkpoints_from_python_go_on_in_python_and_in_the_cli(tmp_path, cli):
    path = scenario("cohesive2d.yaml")
    whole = fracdem.Simulation(path)
    whole.run()
    half = fracdem.Simulation(path, output=tmp_path / "a")
    half.run(until=0.0123)
    half.save(tmp_path / "mid.fdc")
    # the CLI and Python go on from it to the same bits as the run never stopped
    subprocess.run([cli, "run", path, "--resume", str(tmp_path / "mid.fdc"), "-o", str(tmp_path / "b"), "--quiet"],
                   check=True)
    again = fracdem.Simulation(path, resume=tmp_path / "mid.fdc")
    assert again.time == pytest.approx(0.0123, abs=1e-9)
    again.run()
    order = np.argsort(whole.ids)
    assert np.array_equal(again.positions[np.argsort(again.ids)], whole.positions[order])
    rows = {}
    with open(tmp_path / "b" / "trajectory.csv") as f:
        head = f.readline().strip().split(",")
        for line in f:
            v = line.strip().split(",")
            rows[int(v[head.index("id")])] = v
    x = np.array([[float(rows[int(i)][head.index(c)]) for c in ("x", "y")] for i in whole.ids[order]])
    assert np.allclose(x, whole.positions[order][:, :2], rtol=0, atol=1e-15)
    with pytest.raises(fracdem.ScenarioError, match="checkpoint"):
        fracdem.Simulation(pair(), resume=tmp_path / "mid.fdc")  # another model's
    # the files of the run it was saved from, continued from it to the end: the CLI's bytes
    del half
    with fracdem.Simulation(path, output=tmp_path / "a", resume=tmp_path / "mid.fdc") as sim:
        sim.run()
    subprocess.run([cli, "run", path, "-o", str(tmp_path / "whole"), "--quiet"], check=True)
    assert_same_outputs(tmp_path / "whole", tmp_path / "a", ignore=("steps_this_run",))


def test_the_gil_is_released_while_stepping():
    """Another Python thread runs in the middle of one long call (it could not while the engine held
    the GIL), and one that reads the arrays meanwhile is refused."""
    sim = fracdem.Simulation(scenario("cohesive2d.yaml"))
    stamps, stop, errors = [], threading.Event(), []

    def other():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            if len(stamps) == 20:
                try:
                    sim.positions
                except RuntimeError as e:
                    errors.append(str(e))
            time.sleep(0.002)
    t = threading.Thread(target=other)
    t0 = time.perf_counter()
    t.start()
    sim.run(until=0.1)  # one call, no callback; beyond time.end: stepping goes on
    t1 = time.perf_counter()
    stop.set()
    t.join()
    assert t1 - t0 > 0.2
    middle = [s for s in stamps if t0 + 0.05 < s < t1 - 0.05]
    assert len(middle) > 10, (len(middle), t1 - t0)
    assert errors and "another thread" in errors[0]


def test_only_the_stepping_thread_uses_the_simulation_in_a_callback():
    sim = fracdem.Simulation(scenario("cohesive2d.yaml"))
    seen = []

    def other():
        for call in (lambda: sim.step(1), lambda: sim.positions, lambda: sim.time):
            try:
                call()
                seen.append("ran")
            except RuntimeError as e:
                seen.append(str(e))

    def callback(s):
        s.step(2)  # the stepping thread itself may step, from its callback
        t = threading.Thread(target=other)
        t.start()
        t.join()
    steps = sim.step(10, callback=callback, every=5)
    assert steps == 10 and sim.steps == 14
    assert len(seen) == 6 and all("another thread" in x for x in seen), seen


def test_a_failing_callback_or_step_leaves_views_and_simulation_whole():
    sim = fracdem.Simulation(pair())
    x = sim.positions

    def boom(s):
        raise KeyError("from the callback")
    with pytest.raises(KeyError):
        sim.step(10, callback=boom, every=3)
    assert sim.steps == 3 and sim.is_current(x) and np.array_equal(x, sim.positions)
    d = pair(speed=50.0)
    d["time"]["step"] = 1e-7
    sim = fracdem.Simulation(d)
    x = sim.positions
    with pytest.raises(fracdem.UnstableError):
        sim.run()
    assert sim.is_current(x) and np.isfinite(x).all() and np.array_equal(x, sim.positions)
    assert sim.step(0) == 0


def test_ctrl_c_stops_between_steps_and_the_run_goes_on():
    sim = fracdem.Simulation(scenario("cohesive2d.yaml"))
    timer = threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run(until=1e3)  # hours
    assert sim.status == "interrupted" and 0.0 < sim.time < 1.0
    t = sim.time
    assert sim.step(3) == 3 and sim.time == pytest.approx(t + 3 * sim.dt) and sim.status == "running"


def rss_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


def test_memory_stays_flat_over_1e5_steps():
    d = pair(speed=0.5, law={"law": "fractional", "alpha": 0.3, "contact_time": 1e-5, "restitution": 0.7,
                             "history": "fast"},
             walls=[{"name": "left", "point": [-3e-3, 0, 0], "normal": [1, 0, 0]},
                    {"name": "right", "point": [3e-3, 0, 0], "normal": [-1, 0, 0]}])
    d["time"] = {"end": 1.0, "step": 1e-7}
    sim = fracdem.Simulation(d)  # two grains bouncing between two walls: contacts begin and end all along
    seen = [0]

    def look(s):
        seen[0] += len(s.events())
        s.positions, s.contacts(), s.diagnostics()
    for _ in range(2):
        sim.step(10000, callback=look, every=100)
    start = rss_kib()
    for _ in range(20000):
        sim.step(1)
    sim.step(60000, callback=look, every=100)
    grown = rss_kib() - start
    assert seen[0] >= 6, seen[0]  # the contacts began and ended, again and again
    assert grown < 1024, f"resident memory grew {grown} KiB over 8e4 steps"


def test_threads_give_the_same_bits():
    a = fracdem.Simulation(scenario("cohesive2d.yaml"), threads=1)
    b = fracdem.Simulation(scenario("cohesive2d.yaml"), threads=2)
    a.run(until=0.005)
    b.run(until=0.005)
    assert np.array_equal(a.positions, b.positions)
    with pytest.raises(ValueError, match="threads"):
        fracdem.Simulation(pair(), threads=0)
