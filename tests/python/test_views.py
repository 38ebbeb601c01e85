"""Views: zero-copy (their data is the engine's memory), read-only, live while the rows stay, and
visibly invalid (NaN, ids -1), never dangling, once the rows change."""
import gc

import numpy as np
import pytest

import fracdem
from conftest import pair, scenario

F = fracdem._core.Field


def address(view):
    return view.__array_interface__["data"][0]


def test_views_are_the_engines_memory_and_read_only():
    sim = fracdem.Simulation(scenario("friction2d.yaml"))
    for name, field, shape in [("positions", F.position, (3,)), ("velocities", F.velocity, (3,)),
                               ("forces", F.force, (3,)), ("spins", F.spin, (3,)), ("radii", F.radius, ()),
                               ("masses", F.mass, ()), ("ids", F.id, ()), ("materials_index", F.material, ())]:
        v = getattr(sim, name)
        assert address(v) == sim._s.address(field), name
        assert v.shape == (len(sim),) + shape and not v.flags.writeable, name
        with pytest.raises(ValueError):
            v[0] = 0
    assert sim.positions.dtype == np.float64 and sim.ids.dtype == np.int64
    assert fracdem.Simulation(pair()).spins is None  # nothing rotates without friction


def test_a_view_stays_live_while_the_rows_stay():
    sim = fracdem.Simulation(pair())  # two particles: the re-sort keeps their order
    x, ids = sim.positions, sim.ids
    sim.step(10)
    assert sim.is_current(x) and address(x) == sim._s.address(F.position)
    assert np.array_equal(x, sim.positions) and x[0, 0] > -(1e-3 + 5e-5)  # moved, seen through the old view
    sim.step(5, callback=lambda s: np.testing.assert_array_equal(x, s.positions), every=1)
    assert list(ids) == [0, 1] and sim.generation == 0


def test_insert_and_remove_invalidate_views():
    sim = fracdem.Simulation(pair())
    x, ids, r = sim.positions, sim.ids, sim.radii
    sim.insert([0.0, 5e-3, 0.0], 1e-3)
    assert not sim.is_current(x) and np.isnan(x).all() and (ids == -1).all() and np.isnan(r).all()
    assert sim.generation == 1 and len(sim.positions) == 3
    v = sim.velocities
    sim.remove(0)
    assert np.isnan(v).all() and sim.generation == 2 and list(sim.ids) == [1, 2]
    # an insertion refused changes nothing: the view stays
    w = sim.positions
    with pytest.raises(ValueError):
        sim.insert([0.0, 5e-3, 0.0], 1e-3)
    assert sim.is_current(w) and not np.isnan(w).any()


def test_the_engines_sort_and_insertion_invalidate_views_and_ids_find_rows():
    sim = fracdem.Simulation(scenario("pour.yaml"))  # re-sorted every 200 steps, pouring
    x = sim.positions
    sim.step(400)
    assert np.isnan(x).all() and sim.generation >= 1
    sim.step(4000)
    ids, rows = sim.ids, sim.rows(sim.ids)
    assert np.array_equal(rows, np.arange(len(sim)))
    assert not np.array_equal(ids, np.sort(ids)) or len(ids) < 3  # the sort moved rows: ids say who is who
    pick = ids[::-1][:5]
    assert np.array_equal(sim.get_positions(pick), sim.positions[sim.rows(pick)])
    assert (sim.rows([10 ** 9]) == -1).all()


def test_views_outlive_their_simulation():
    sim = fracdem.Simulation(pair())
    x = sim.positions
    del sim
    gc.collect()
    assert np.isnan(x).all()  # the storage kept by the view, marked invalid


def test_setters_keep_views_live():
    sim = fracdem.Simulation(pair())
    x = sim.positions
    sim.set_positions([0], [[-4e-3, 0.0, 0.0]])
    assert sim.is_current(x) and x[0, 0] == -4e-3
