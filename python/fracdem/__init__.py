"""fracdem from Python: scenarios, simulations stepped from Python, zero-copy views of the particles.

    import fracdem
    sim = fracdem.Simulation("examples/paper/fig2-a0.1.yaml")
    sim.run(until=1e-3)
    print(sim.time, sim.positions[:3], sim.diagnostics()["kinetic"])

The reference is docs/python.md.
"""
import os

import numpy as np

from . import _core
from ._yaml import to_yaml
from .errors import LeftDomainError, Problem, ScenarioError, UnstableError

__version__ = _core.__version__
__all__ = ["Scenario", "Simulation", "calibrate", "ScenarioError", "UnstableError", "LeftDomainError", "Problem",
           "BEGIN", "END"]

#: The ``kind`` of a begin and of an end event (Simulation.events()).
BEGIN, END = 0, 1


class Scenario:
    """A scenario read and checked: from a YAML file's path, or from a dict with the same keys
    (docs/scenario.md). Every problem is reported at once, as a ScenarioError whose ``problems``
    lists where (the file's line and column; for a dict, the key path) and what. Relative paths in
    a dict (particle files, meshes) are taken from ``base`` (the current directory by default)."""

    def __init__(self, source, *, base=None):
        if isinstance(source, Scenario):
            self._h = source._h
        elif isinstance(source, dict):
            text, keys = to_yaml(source)
            file = os.path.join(os.path.abspath(base or os.getcwd()), "<dict>")
            try:
                self._h = _core.Scenario.from_text(text, file)
            except ScenarioError as e:
                problems = [Problem(None, None, None, p.key or _key(keys, p), p.message) if p.file == file else p
                            for p in e.problems]
                raise ScenarioError("\n".join(map(str, problems)), problems) from None
        elif isinstance(source, (str, os.PathLike)):
            self._h = _core.Scenario.from_file(os.fspath(source))
        else:
            raise TypeError(f"a scenario is a file's path or a dict, got {type(source).__name__}")

    name = property(lambda self: self._h.name)
    end_time = property(lambda self: self._h.end_time, doc="time.end, s")
    dt = property(lambda self: self._h.dt, doc="the step, s")
    dim = property(lambda self: self._h.dim)
    particles = property(lambda self: self._h.particles, doc="particles at the start")
    output_directory = property(lambda self: self._h.output_directory)
    warnings = property(lambda self: list(self._h.warnings), doc="what the checks allowed but the user should know")

    def __repr__(self):
        return f"Scenario({self.name!r}, {self.particles} particles, dt = {self.dt} s, to {self.end_time} s)"


def _key(keys, problem):
    line = problem.line
    return keys[line - 1] if line and 0 < line <= len(keys) else "(the scenario)"


def _views(field, doc):
    return property(lambda self: self._s.view(field), doc=doc)


class Simulation:
    """A run of a scenario stepped from Python.

    ``output``: None (no files), a directory, or True (the scenario's ``output.directory``): there
    the run writes the CLI's files, the same bytes as ``fracdem run``. ``resume``: a checkpoint to
    go on from. ``keep_events``: keep the contacts' begin and end events for events().

    The particle arrays (positions, velocities, forces, spins, radii, masses, ids, materials) are
    read-only numpy views of the engine's memory, built on access. Rows follow the engine's order,
    which changes when it re-sorts, inserts or removes particles: ids do not. A view taken before
    such a change reads NaN (ids -1) afterwards; take views afresh after stepping.
    """

    def __init__(self, scenario, *, output=None, resume=None, threads=1, keep_events=True):
        sc = Scenario(scenario)
        write = output is not None and output is not False
        directory = None if output is True or not write else os.fspath(output)
        self.scenario = sc
        self._s = _core.Simulation(sc._h, write, directory, None if resume is None else os.fspath(resume),
                                   int(threads), bool(keep_events))

    # -- stepping
    def step(self, n=1, *, callback=None, every=1):
        """Take n steps; call ``callback(self)`` every ``every`` steps. Returns the steps taken."""
        if int(n) < 0:
            raise ValueError(f"n must be a number of steps (0 or more), got {n}")
        return self._s.advance(int(n), 0.0, self._wrap(callback), int(every))

    def run(self, until=None, *, callback=None, every=100):
        """Step until the time reaches ``until`` (s; the scenario's time.end by default), within
        half a step; call ``callback(self)`` every ``every`` steps. Returns the steps taken."""
        t = self.end_time if until is None else float(until)
        if not np.isfinite(t):
            raise ValueError(f"until must be a finite time (s), got {until}")
        return self._s.advance(-1, t, self._wrap(callback), int(every))

    def _wrap(self, callback):
        return None if callback is None else (lambda: callback(self))

    def finish(self):
        """The end of the run: its last checkpoint, the open contacts and summary.json, where it
        writes files (as ``fracdem run`` ends). Stepping afterwards is refused."""
        self._s.finish()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._s.finish()
        return False

    # -- state
    time = property(lambda self: self._s.time, doc="s")
    steps = property(lambda self: self._s.steps, doc="steps since the model's start")
    dt = property(lambda self: self._s.dt, doc="s")
    dim = property(lambda self: self._s.dim)
    end_time = property(lambda self: self._s.end_time, doc="the scenario's time.end, s")
    directory = property(lambda self: self._s.directory, doc="where the files go (None: none)")
    materials = property(lambda self: list(self._s.materials))
    wall_names = property(lambda self: list(self._s.wall_names),
                          doc="the walls' names, in the order of walls() (wall w is -1 - w in contacts())")
    status = property(lambda self: self._s.status,
                      doc="running, interrupted, unstable, left_domain, or finished (after finish())")
    finished = property(lambda self: self._s.finished)
    generation = property(lambda self: self._s.generation,
                          doc="increases each time the rows change; views of an older one read NaN")

    def __len__(self):
        return self._s.size

    positions = _views(_core.Field.position, "(N, 3) m, read-only view")
    velocities = _views(_core.Field.velocity, "(N, 3) m/s, read-only view")
    forces = _views(_core.Field.force, "(N, 3) N at the current time, read-only view")
    spins = _views(_core.Field.spin, "(N, 3) rad/s, read-only view; None where nothing rotates")
    radii = _views(_core.Field.radius, "(N,) m, read-only view")
    masses = _views(_core.Field.mass, "(N,) kg, read-only view")
    ids = _views(_core.Field.id, "(N,) the particles' stable ids, read-only view")
    materials_index = _views(_core.Field.material, "(N,) index into materials, read-only view")

    def is_current(self, view):
        """Whether a view still shows the engine's arrays (False once its rows have changed)."""
        base = view
        while isinstance(getattr(base, "base", None), np.ndarray):
            base = base.base
        fields = (_core.Field.position, _core.Field.velocity, _core.Field.force, _core.Field.spin,
                  _core.Field.radius, _core.Field.mass, _core.Field.id, _core.Field.material)
        addr = base.__array_interface__["data"][0]
        return len(self) > 0 and any(addr == self._s.address(f) for f in fields)

    # -- by id
    def rows(self, ids):
        """The rows of particles ``ids`` now (-1 for an id not in the run): positions[rows(ids)]."""
        return self._s.rows(np.atleast_1d(np.asarray(ids, dtype=np.int64)))

    def _rows_of(self, ids):
        ids = np.atleast_1d(np.asarray(ids, dtype=np.int64))
        r = self._s.rows(ids)
        if (r < 0).any():
            raise ValueError(f"particle {int(ids[np.argmax(r < 0)])} is not in the run")
        return r

    def get_positions(self, ids):
        """Copies of the positions of particles ``ids``, in that order."""
        return np.array(self.positions[self._rows_of(ids)])

    def get_velocities(self, ids):
        """Copies of the velocities of particles ``ids``, in that order."""
        return np.array(self.velocities[self._rows_of(ids)])

    def set_positions(self, ids, positions):
        """Move particles ``ids`` (each in no contact) to ``positions`` ((n, 3), m): refused
        (ValueError naming the particle, nothing changed) where one would overlap a particle or a
        wall, or lie outside a bounded domain."""
        ids = np.atleast_1d(np.asarray(ids, dtype=np.int64))
        self._s.set(ids.tolist(), np.asarray(positions, dtype=float).reshape(len(ids), -1), None)

    def set_velocities(self, ids, velocities):
        """Give particles ``ids`` (each in no contact) ``velocities`` ((n, 3), m/s); the kinetic
        energy they gain counts as brought in (the energy balance stays closed)."""
        ids = np.atleast_1d(np.asarray(ids, dtype=np.int64))
        self._s.set(ids.tolist(), None, np.asarray(velocities, dtype=float).reshape(len(ids), -1))

    # -- the particle set
    def insert(self, position, radius, *, velocity=(0.0, 0.0, 0.0), mass=None, material=0):
        """Add a particle now; returns its id. ``mass``: kg, or from the material's density;
        ``material``: an index or a name. Refused (ValueError) where it overlaps a particle or a wall."""
        if isinstance(material, str):
            if material not in self.materials:
                raise ValueError(f"no material '{material}' (the scenario's: {', '.join(self.materials)})")
            material = self.materials.index(material)
        return self._s.insert(_vec3(position, "position"), _vec3(velocity, "velocity"), float(radius),
                              None if mass is None else float(mass), int(material))

    def remove(self, id):
        """Take particle ``id`` out (its contacts end now); False if it is not in the run."""
        return self._s.remove(int(id))

    # -- what the run shows
    def contacts(self):
        """The touching contacts, by (i, j) ids: a structured array with i, j (a wall as -1 - w),
        overlap (m), normal (the normal force, N, repulsive positive), tangential (3, N, on j),
        point (3, m) and begin (the located begin, s)."""
        return self._s.contacts()

    def events(self):
        """The contacts' begins and ends since the last call: kind (BEGIN or END), i, j, time,
        begin and max_overlap (ends). Needs keep_events (the default)."""
        if not self._s.keeps_events:
            raise ValueError("this simulation keeps no events: make it with keep_events=True")
        return self._s.events()

    def diagnostics(self):
        """time, kinetic, contact_work, external_work, energy_error, energy_scale (J), momentum,
        contacts, clusters, particles, stress and kinetic_stress (xx, yy, zz, yz, xz, xy)."""
        return self._s.diagnostics()

    def clusters(self):
        """Groups of particles joined by contacts: a list of arrays of ids (singletons left out)."""
        return self._s.clusters()

    def walls(self):
        """Per wall: point, velocity, force and torque (about the point) the particles exert."""
        return self._s.walls()

    def save(self, path):
        """A checkpoint at ``path`` (``fracdem run --resume`` or Simulation(resume=...) go on from it)."""
        self._s.save(os.fspath(path))

    def __repr__(self):
        return f"Simulation({self.scenario.name!r}, {len(self)} particles, t = {self.time} s)"


def _vec3(v, what):
    a = np.asarray(v, dtype=float).ravel()
    if a.size not in (2, 3):
        raise ValueError(f"{what} must have 2 or 3 components, got {a.size}")
    return list(a) + [0.0] * (3 - a.size)


def calibrate(*, restitution=None, contact_time=None, alpha=None, stiffness=None, damping=None, mass, mass2=None):
    """The fractional law's parameters from a restitution and a contact time (or back, from alpha,
    stiffness and damping), for a particle of ``mass`` on a wall or, with ``mass2``, a pair: the
    fields of ``fracdem calibrate --json`` (alpha, K, stiffness, damping, restitution, contact_time,
    ends)."""
    f = lambda x: None if x is None else float(x)
    return _core.calibrate(f(restitution), f(contact_time), f(alpha), f(stiffness), f(damping), float(mass), f(mass2))
