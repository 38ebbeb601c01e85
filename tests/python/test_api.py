"""The API's items against answers known independently: event times from the gap and the speed,
overlaps from the geometry, momentum conservation, the CLI's own calibrate output, clusters from
a union-find over the contacts."""
import json
import subprocess

import numpy as np
import pytest

import fracdem
from conftest import pair, scenario


def test_scenario_from_file_and_from_dict_run_the_same(tmp_path):
    d = pair()
    a = fracdem.Simulation(d)
    f = tmp_path / "pair.yaml"  # the same scenario written by hand, as a user would
    f.write_text("name: pair\ndimension: 3\ntime: {end: 2.0e-3, step: 1.0e-6}\n"
                 "contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.5}\n"
                 "materials: {grain: {density: 2500.0}}\nparticles:\n"
                 "  - {material: grain, radius: 1.0e-3, position: [-1.05e-3, 0, 0], velocity: [0.1, 0, 0]}\n"
                 "  - {material: grain, radius: 1.0e-3, position: [1.05e-3, 0, 0], velocity: [-0.1, 0, 0]}\n"
                 "output: {every: 1.0e-4}\n")
    b = fracdem.Simulation(fracdem.Scenario(f))
    assert a.scenario.name == b.scenario.name == "pair" and a.dt == 1e-6 and len(a) == 2
    a.step(1500)
    b.step(700)
    b.step(800)
    assert np.array_equal(a.positions, b.positions) and np.array_equal(a.velocities, b.velocities)


def test_event_times_and_overlaps_are_the_geometry():
    gap, speed = 1e-4, 0.1
    sim = fracdem.Simulation(pair(gap, speed))
    sim.run(until=gap / (2 * speed) + 2e-5)
    c = sim.contacts()
    assert len(c) == 1 and (c["i"][0], c["j"][0]) == (0, 1)
    x = sim.get_positions([0, 1])
    assert c["overlap"][0] == pytest.approx(2e-3 - np.linalg.norm(x[1] - x[0]), rel=1e-9, abs=1e-15)
    assert c["normal"][0] > 0.0
    assert c["begin"][0] == pytest.approx(gap / (2 * speed), rel=1e-9)
    assert np.allclose(c["point"][0], 0.5 * (x[0] + x[1]), atol=1e-12)
    ev = sim.events()
    assert list(ev["kind"]) == [fracdem.BEGIN] and ev["time"][0] == pytest.approx(gap / (2 * speed), rel=1e-9)
    sim.run()  # they part
    ev = sim.events()
    assert list(ev["kind"]) == [fracdem.END] and ev["max_overlap"][0] > 0.0 and ev["begin"][0] == c["begin"][0]
    assert len(sim.events()) == 0  # drained
    d = sim.diagnostics()
    assert d["contacts"] == 0 and d["particles"] == 2
    assert np.allclose(d["momentum"], 0.0, atol=1e-18)  # equal and opposite, exactly symmetric
    # the dashpot took energy: the balance closes on what the contact did (to Verlet's O(dt^2))
    assert abs(d["energy_error"]) < 1e-4 * d["energy_scale"]


def test_diagnostics_clusters_and_walls():
    sim = fracdem.Simulation(scenario("cohesive2d.yaml"))
    sim.run(until=0.01)
    groups = sim.clusters()
    # a union-find over the touching particle pairs finds the same groups
    c = sim.contacts()
    parent = {int(i): int(i) for i in sim.ids}

    def find(a):
        while parent[a] != a:
            a = parent[a]
        return a
    for i, j in zip(c["i"], c["j"]):
        if j >= 0:
            parent[find(int(i))] = find(int(j))
    expect = {}
    for i in parent:
        expect.setdefault(find(i), []).append(i)
    expect = sorted(sorted(g) for g in expect.values() if len(g) > 1)
    assert [list(g) for g in groups] == expect and len(groups) == sim.diagnostics()["clusters"]
    w = sim.walls()
    assert len(w) == 3 and w.dtype.names == ("point", "velocity", "force", "torque")
    assert sim.wall_names == ["floor", "left", "right"]
    assert w["force"][0][1] < 0.0  # the grains press on the floor


def test_a_resting_grain_presses_on_its_floor_with_its_weight():
    d = {"name": "rest", "dimension": 3, "time": {"end": 0.05, "step": 2e-6}, "gravity": [0, 0, -9.81],
         "contact": {"law": "spring-dashpot", "contact_time": 1e-4, "restitution": 0.3},
         "walls": [{"name": "floor", "point": [0, 0, 0], "normal": [0, 0, 1]}],
         "particles": [{"radius": 1e-3, "mass": 1e-5, "position": [0, 0, 1.0005e-3], "velocity": [0, 0, 0]}]}
    sim = fracdem.Simulation(d)
    sim.run()
    assert sim.walls()["force"][0] == pytest.approx([0.0, 0.0, -1e-5 * 9.81], rel=1e-6, abs=1e-15)


def test_insert_and_remove():
    sim = fracdem.Simulation(pair())
    new = sim.insert([0.0, 5e-3, 0.0], 1e-3, velocity=[0.0, -0.1, 0.0], material="grain")
    assert new == 2 and len(sim) == 3 and sim.diagnostics()["particles"] == 3
    assert sim.get_velocities([new])[0][1] == -0.1
    assert sim.masses[sim.rows([new])[0]] == pytest.approx(2500.0 * 4 / 3 * np.pi * 1e-9, rel=1e-12)
    with pytest.raises(ValueError, match="overlap"):
        sim.insert([0.0, 5.5e-3, 0.0], 1e-3)
    with pytest.raises(ValueError, match="material"):
        sim.insert([0.0, 9e-3, 0.0], 1e-3, material="sand")
    assert sim.remove(new) and not sim.remove(new) and len(sim) == 2
    assert sim.insert([0.0, 9e-3, 0.0], 1e-3) == 3  # ids are never reused


def test_setters_by_id():
    sim = fracdem.Simulation(pair())
    sim.set_velocities([1], [[0.0, 0.0, 0.0]])
    sim.set_positions([0], [[-3e-3, 0.0, 0.0]])
    assert np.array_equal(sim.get_positions([0]), [[-3e-3, 0.0, 0.0]])
    assert np.array_equal(sim.get_velocities([1, 0]), [[0.0, 0.0, 0.0], [0.1, 0.0, 0.0]])
    with pytest.raises(ValueError, match="particle 0: at its new position it would overlap particle 1"):
        sim.set_positions([0], [[5e-4, 0.0, 0.0]])
    with pytest.raises(ValueError, match="finite"):
        sim.set_velocities([0], [[np.nan, 0.0, 0.0]])
    with pytest.raises(ValueError, match="not in the run"):
        sim.get_positions([7])
    with pytest.raises(ValueError, match="given twice"):
        sim.set_velocities([0, 0], [[0.2, 0.0, 0.0], [0.2, 0.0, 0.0]])
    with pytest.raises(ValueError, match="half the neighbour skin"):
        sim.set_velocities([0], [[500.0, 0.0, 0.0]])
    # particle 0 (centre at -3 mm, 0.1 m/s) now reaches the resting particle 1 (centre at 1.05 mm,
    # radii 1 mm) after its gap of 2.05 mm at 0.1 m/s, beyond time.end: stepping goes on past it
    sim.run(until=0.0215)
    ev = sim.events()
    assert ev["kind"][0] == fracdem.BEGIN and ev["time"][0] == pytest.approx(2.05e-3 / 0.1, rel=1e-9)
    # a particle in a contact is not moved
    sim = fracdem.Simulation(pair())
    sim.run(until=6e-4)
    with pytest.raises(ValueError, match="in a contact"):
        sim.set_velocities([0], [[0.0, 0.0, 0.0]])


def test_energy_brought_in_by_a_setter_is_counted():
    sim = fracdem.Simulation(pair())
    sim.set_velocities([0, 1], [[0.3, 0.0, 0.0], [-0.3, 0.0, 0.0]])
    sim.run()
    d = sim.diagnostics()
    # without the kinetic energy brought in, the balance would be off by nine tenths of it
    assert d["kinetic"] > 0.0 and abs(d["energy_error"]) < 1e-4 * d["energy_scale"]


def test_scenario_errors_list_every_problem_located(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("name: bad\ndimension: 3\ntime: {end: 1.0, step: -1.0}\ncontakt: {law: hertz}\n"
                 "particles:\n  - {radius: -1.0, mass: 1.0, position: [0, 0, 0]}\n")
    with pytest.raises(fracdem.ScenarioError) as e:
        fracdem.Scenario(f)
    probs = e.value.problems
    assert len(probs) >= 3
    assert {p.line for p in probs} >= {3, 4, 6} and all(p.file == str(f) for p in probs)
    assert any("contact" in p.message for p in probs if p.line == 4)  # the nearest valid key named
    assert str(f) + ":3:" in str(e.value)
    assert isinstance(e.value, ValueError)
    d = pair()
    d["time"]["step"] = -1.0
    d["particles"][1]["radius"] = 0.0
    with pytest.raises(fracdem.ScenarioError) as e:
        fracdem.Simulation(d)
    keys = {p.key for p in e.value.problems}
    assert "time.step" in keys and any(k.startswith("particles[1]") for k in keys), keys
    assert all(p.line is None for p in e.value.problems)
    # a key the dict lacks is named, not the line the text would have had it on
    del d["contact"]
    with pytest.raises(fracdem.ScenarioError) as e:
        fracdem.Scenario(d)
    assert any(p.key == "contact" and "law" in p.message for p in e.value.problems), e.value.problems


def test_engine_errors_are_exceptions():
    d = pair(speed=50.0)  # the overlap would grow to about the radius: beyond what a soft contact allows
    d["time"]["step"] = 1e-7
    sim = fracdem.Simulation(d)
    with pytest.raises(fracdem.UnstableError, match="unstable|overlap"):
        sim.run()
    assert sim.status == "unstable"
    d = pair(domain={"lower": [-0.01, -0.01, -0.01], "upper": [0.01, 0.01, 0.01], "outside": "stop"})
    d["particles"][0]["velocity"] = [-5.0, 0.0, 0.0]
    sim = fracdem.Simulation(d)
    with pytest.raises(fracdem.LeftDomainError) as e:
        sim.run()
    assert e.value.id == 0 and sim.status == "left_domain"
    with pytest.raises(ValueError):
        sim.step(-1)
    with pytest.raises(ValueError):
        sim.step(1, callback=lambda s: None, every=0)
    with pytest.raises(TypeError):
        fracdem.Simulation(3.0)


def test_calibrate_gives_the_clis_fields(cli):
    for py_args, cli_args in [
            (dict(restitution=0.9, contact_time=1e-4, mass=1.35e-5),
             ["--restitution", "0.9", "--contact-time", "1e-4", "--mass", "1.35e-5"]),
            (dict(alpha=0.6, stiffness=1e4, damping=2.0, mass=1e-5, mass2=2e-5),
             ["--alpha", "0.6", "--stiffness", "1e4", "--damping", "2", "--mass", "1e-5", "--mass2", "2e-5"])]:
        out = subprocess.run([cli, "calibrate", "--json"] + cli_args, capture_output=True, text=True, check=True)
        assert fracdem.calibrate(**py_args) == json.loads(out.stdout)
    with pytest.raises(ValueError, match="go together"):
        fracdem.calibrate(restitution=0.9, mass=1.0)
    with pytest.raises(ValueError, match="restitution"):
        fracdem.calibrate(restitution=1.5, contact_time=1e-4, mass=1.0)


def test_insert_refuses_what_the_model_was_not_sized_for():
    empty = {"name": "empty", "dimension": 2, "time": {"end": 1.0, "step": 1e-5}, "gravity": [0.0, -9.81],
             "contact": {"law": "spring-dashpot", "contact_time": 5e-4, "restitution": 0.3},
             "walls": [{"name": "floor", "point": [0.0, 0.0], "normal": [0.0, 1.0]}],
             "materials": {"grain": {"density": 2500.0}}}
    sim = fracdem.Simulation(empty)  # no particle and no inserter to size the neighbour skin by
    with pytest.raises(ValueError, match="neighbor.skin"):
        sim.insert((0.0, 0.0011), 0.001)
    empty["neighbor"] = {"skin": 2e-4}
    sim = fracdem.Simulation(empty)
    sim.insert((0.0, 0.0011), 0.001), sim.insert((0.0, 0.010), 0.001)
    with pytest.raises(ValueError, match="half the neighbour skin"):
        sim.insert((0.0, 0.02), 0.001, velocity=(0.0, -50.0))  # 0.5 mm a step
    sim.run(until=0.1)  # the upper one falls on the lower: a contact found, no error
    assert len(sim) == 2 and sim.get_positions([1])[0][1] < 0.004


def test_a_particle_moved_mid_run_goes_on_as_a_resumed_run_would(tmp_path):
    """The engine's neighbour list and wall slots, built for the old positions, are rebuilt: a run
    edited after some steps matches the same edit saved and resumed in a fresh simulation."""
    path = scenario("cohesive2d.yaml")
    a, b = fracdem.Simulation(path), fracdem.Simulation(path)
    for s in (a, b):
        s.run(until=0.004)
    free = [int(i) for i in a.ids if int(i) not in set(a.contacts()["i"]) | set(a.contacts()["j"])
            and not any(int(i) in g for g in a.clusters())]
    moved = None
    for i in free:  # one that a jump of 2 mm up leaves clear
        try:
            a.set_positions([i], a.get_positions([i]) + [0.0, 2e-3, 0.0])
            moved = i
            break
        except ValueError:
            continue
    assert moved is not None
    b.set_positions([moved], b.get_positions([moved]) + [0.0, 2e-3, 0.0])
    b.save(tmp_path / "moved.fdc")
    c = fracdem.Simulation(path, resume=tmp_path / "moved.fdc")
    a.run(until=0.008)
    c.run(until=0.008)
    assert np.array_equal(a.positions[np.argsort(a.ids)], c.positions[np.argsort(c.ids)])


def test_a_large_dict_reads_back_every_value():
    """3000 particles through the dict's YAML text (far beyond any one line or block): every
    position, velocity and radius comes back to the bit, in order, with ids by position in the list."""
    rng = np.random.default_rng(5)
    n = 3000
    x = np.column_stack([np.arange(n) * 3e-3, rng.uniform(-1e-3, 1e-3, n), np.zeros(n)])
    v = rng.normal(0.0, 0.1, (n, 3))
    r = rng.uniform(5e-4, 1e-3, n)
    d = pair()
    d["particles"] = [{"material": "grain", "radius": r[k], "position": x[k], "velocity": v[k]} for k in range(n)]
    sim = fracdem.Simulation(d)
    order = sim.rows(np.arange(n))
    assert np.array_equal(sim.positions[order], x) and np.array_equal(sim.velocities[order], v)
    assert np.array_equal(sim.radii[order], r)
