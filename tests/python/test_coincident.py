"""Particles added at one point: a crowded grid cell costs bounded work (SW_FLAG_CROWDED_CELL), and
coincident particles part along a direction their ids give. No test here is timed; the work bound
shows in what the particles feel (samples/README.md has the measured time)."""

import numpy as np
import pytest

import sandwater as sw

R = 0.01
MAX_PER_CELL = 64  # SW_MAX_PER_CELL (plugin/model/constants.h)


def at_one_point(n, point=(0.5, 0.5, 0.5)):
    return np.tile(np.asarray(point, np.float32), (n, 1))


def spring_bound(w, dt):
    # A dry grain at rest touching k others at its own centre feels k springs of k_s * 2R (nothing
    # else: no relative velocity, no water), each along a unit direction, so one substep of dt gives
    # it at most k * k_s * 2R * dt / m, plus gravity.
    p = w.params
    return dt * (MAX_PER_CELL * p["k_s"] * 2 * R / p["grain_mass"] + 9.81)


def grains_at_one_point(backend, n, dt):
    w = sw.World(backend=backend, model="paper", max_particles=n)
    assert w.add_particles(at_one_point(n), phase=sw.SAND) == n
    w.step(dt, substeps=1)
    return w


def test_100k_grains_at_one_point_cost_bounded_work():
    # cpu only: the gl backend's grid ranks a cell's particles against each other (grid.comp stage
    # 2), n^2 for one cell of 100k on llvmpipe; its run below uses 2000.
    n, dt = 100_000, 5e-6
    with grains_at_one_point("cpu", n, dt) as w:
        s = w.stats()
        assert s["flags"] & sw.FLAG_CROWDED_CELL and "crowded_cell" in s["flag_names"]
        speed = np.linalg.norm(w.velocities, axis=1)
        # Every grain saw at most 64 of the others: its speed is within 64 springs' worth. Seeing all
        # 100k (sqrt(n) = 316 unit springs' worth in random directions) would give ~15 m/s, the cap 5.
        assert speed.max() <= spring_bound(w, dt) * 1.0001, speed.max()
        assert speed.min() > 0.0  # every one is pushed: none is left at the point for good
        w.clear_flags()
        assert not w.stats()["flags"] & sw.FLAG_CROWDED_CELL


def test_grains_at_one_point_part_alike_on_both_backends(backend):
    n, dt = 2000, 5e-6
    with grains_at_one_point(backend, n, dt) as w, grains_at_one_point("cpu", n, dt) as ref:
        assert w.stats()["flags"] & sw.FLAG_CROWDED_CELL
        speed = np.linalg.norm(w.velocities, axis=1)
        assert speed.max() <= spring_bound(w, dt) * 1.0001 and speed.min() > 0.0
        # The same grains see the same 64 (the first of the cell in grid order) on either backend.
        a, b = w.velocities[np.argsort(w.ids)], ref.velocities[np.argsort(ref.ids)]
        assert np.abs(a - b).max() <= 1e-4 * np.abs(b).max()


def test_an_ordinary_scene_raises_no_crowded_flag(world):
    world.add_water_box((0.3, 0.0, 0.3), (0.5, 0.1, 0.5))
    world.add_sand_box((0.6, 0.0, 0.6), (0.7, 0.1, 0.7))
    world.step(0.005)
    assert not world.stats()["flags"] & sw.FLAG_CROWDED_CELL


def bbox_extent(x):
    return float((x.max(axis=0) - x.min(axis=0)).min())


def test_fluid_at_one_point_spreads(backend):
    # 2000 fluid particles at one point have no direction between them (the spiky gradient times d
    # is zero at r = 0): without the coincident rule they fall as one point.
    with sw.World(backend=backend, max_particles=2000, threads=1) as w:
        w.add_particles(at_one_point(2000), phase=sw.FLUID)
        w.step(0.02)
        x = w.positions
        assert bbox_extent(x) > 5 * R  # apart in all three directions, not just along one line
        assert len(np.unique(x, axis=0)) == 2000
        assert w.stats()["flags"] & sw.FLAG_CROWDED_CELL


def test_coincident_fluid_is_the_same_for_any_thread_count():
    def run(threads):
        with sw.World(backend="cpu", max_particles=700, threads=threads) as w:
            w.add_particles(at_one_point(600), phase=sw.FLUID)
            w.add_particles(at_one_point(100, (0.3, 0.3, 0.3)), phase=sw.SAND)
            w.step(0.003)
            order = np.argsort(w.ids)
            return w.positions[order].copy(), w.velocities[order].copy()
    (x1, v1), (x2, v2) = run(1), run(2)
    assert np.array_equal(x1, x2) and np.array_equal(v1, v2)
