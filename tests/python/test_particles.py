"""Adding sand and water, and reading the particle arrays."""

import math

import numpy as np
import pytest

import sandwater as sw
from swtest import by_id, lattice_count, raises_sw, snapshot

R = 0.01
BOX = ((0.1, 0.1, 0.1), (0.2, 0.2, 0.2))


def test_sand_box_fills_the_documented_lattice(world):
    n = world.add_sand_box(*BOX, packing="lattice")
    assert n == lattice_count(*BOX, 2 * R) == 125
    assert world.particle_count == 125
    x = world.positions
    assert x.min(axis=0) == pytest.approx([0.1 + R] * 3, abs=1e-6)  # half a spacing inside lo
    assert x.max(axis=0) == pytest.approx([0.1 + 9 * R] * 3, abs=1e-6)
    spacing = np.unique(np.round(x[:, 0], 6))
    assert np.diff(spacing) == pytest.approx(2 * R, abs=1e-6)
    assert (world.phase == sw.SAND).all()
    assert (world.wetness == 0).all()
    assert world.radius == pytest.approx(R)


def test_sand_box_is_a_seeded_random_packing_by_default(backend):
    box = ((0.1, 0.1, 0.1), (0.22, 0.22, 0.22))  # 6 grains across (a box 5 or fewer across has no
    # room for disorder at the lattice's count, and keeps the lattice: see swPacking)

    def packed(seed):
        w = sw.World(backend=backend, seed=seed, max_particles=1000)
        n = w.add_sand_box(*box)
        return n, by_id(w, w.positions)

    n, x = packed(1)
    assert n == lattice_count(*box, 2 * R) == 216  # the lattice's count
    assert (x >= 0.1 + R - 1e-6).all() and (x <= 0.1 + 11 * R + 1e-6).all()  # inside, R from the faces
    d = np.sqrt(((x[:, None, :] - x[None, :, :]) ** 2).sum(-1))
    np.fill_diagonal(d, 1.0)
    assert d.min() >= 2 * R * (1 - 2e-3)  # no overlaps
    assert len(np.unique(np.round(x[:, 0], 4))) > 100  # no rows: the lattice has 6 distinct x
    assert np.array_equal(packed(1)[1], x)  # the world's seed decides it, bit for bit
    assert not np.array_equal(packed(2)[1], x)


def test_sand_box_refuses_an_unknown_packing(world):
    with pytest.raises(ValueError, match="packing"):
        world.add_sand_box(*BOX, packing="hexagonal")
    assert world.particle_count == 0


def test_water_box_fills_a_lattice_at_spacing_r(world):
    n = world.add_water_box(*BOX, velocity=(0.5, 0, 0))
    assert n == lattice_count(*BOX, R) == 1000
    assert (world.phase == sw.FLUID).all()
    assert world.wetness == pytest.approx(world.params["w_fluid"])  # each carries w_fluid
    assert world.radius == pytest.approx(R / 2)
    assert world.velocities == pytest.approx(np.tile([0.5, 0, 0], (n, 1)))
    s = world.stats()
    assert (s["fluid"], s["sand"], s["particles"]) == (1000, 0, 1000)
    assert s["water_added"] == pytest.approx(1000 * world.params["w_fluid"], rel=1e-6)
    assert s["water_total"] == pytest.approx(s["water_added"], rel=1e-6)


@pytest.mark.parametrize("wetness, kind", [(0.0, "dry"), (0.3, "wet"), (0.5, "wet"), (0.8, "overwet")])
def test_pre_wetted_sand_box(world, wetness, kind):
    n = world.add_sand_box(*BOX, wetness=wetness)
    p = world.params
    assert world.wetness == pytest.approx(wetness)
    assert world.radius == pytest.approx(p["R"] - p["k_r"] * wetness)  # eq. 8
    s = world.stats()
    assert s[kind] == n and s["dry"] + s["wet"] + s["overwet"] == n
    assert s["water_in_sand"] == pytest.approx(n * wetness, rel=1e-5, abs=1e-9)


def test_add_particles_of_each_phase(world):
    sand = np.array([[0.2, 0.2, 0.2], [0.3, 0.2, 0.2], [0.4, 0.2, 0.2]])
    assert world.add_particles(sand, velocities=[[0, 1, 0]] * 3, wetness=[0.0, 0.2, 0.9]) == 3
    water = [[0.5, 0.5, 0.5], [0.6, 0.5, 0.5]]
    assert world.add_particles(water, phase=sw.FLUID, wetness=0.1) == 2
    assert world.add_particles(water, phase="fluid") == 2
    s = world.stats()
    assert (s["sand"], s["fluid"]) == (3, 4)
    assert (s["dry"], s["wet"], s["overwet"]) == (1, 1, 1)
    phase = by_id(world, world.phase)
    wetness = by_id(world, world.wetness)
    assert phase.tolist() == [sw.SAND] * 3 + [sw.FLUID] * 4
    assert wetness[:5] == pytest.approx([0.0, 0.2, 0.9, 0.1, 0.1])
    assert wetness[5:] == pytest.approx(world.params["w_fluid"])  # default: a full fluid particle
    assert by_id(world, world.positions)[:3] == pytest.approx(sand)
    assert by_id(world, world.velocities)[:3] == pytest.approx(np.array([[0, 1, 0]] * 3))


def test_add_particles_accepts_any_float_array_like(world):
    positions = np.array([[0.5, 0.5, 0.5]], dtype=np.float64)
    assert world.add_particles(positions) == 1
    assert world.add_particles(np.asfortranarray(np.full((4, 3), 0.25))) == 4
    assert world.add_particles(np.zeros((0, 3)) + 0.5) == 0
    assert world.particle_count == 5


def test_arrays_have_the_documented_shapes_and_types(world):
    world.add_sand_box(*BOX)
    world.add_water_box((0.5, 0.5, 0.5), (0.55, 0.55, 0.55))
    n = world.particle_count
    expected = {
        "positions": ((n, 3), np.float32),
        "velocities": ((n, 3), np.float32),
        "wetness": ((n,), np.float32),
        "radius": ((n,), np.float32),
        "phase": ((n,), np.uint8),
        "ids": ((n,), np.uint32),
    }
    for name, (shape, dtype) in expected.items():
        array = getattr(world, name)
        assert array.shape == shape, name
        assert array.dtype == dtype, name
        assert not array.flags.writeable, name
        assert array.flags.c_contiguous, name
        with pytest.raises(ValueError):
            array[0] = 0


def test_arrays_of_an_empty_world(world):
    assert world.positions.shape == (0, 3)
    assert world.ids.shape == (0,)


def test_arrays_are_copies_that_outlive_steps_and_the_world(backend):
    w = sw.World(backend=backend, max_particles=1000)
    w.add_sand_box((0.1, 0.5, 0.1), (0.2, 0.6, 0.2))
    x0 = w.positions
    kept = x0.copy()
    w.step(0.05)  # falls under gravity: the world changes, the array does not
    assert (x0 == kept).all()
    assert w.positions[:, 1].mean() < kept[:, 1].mean()
    w.close()
    del w
    assert (x0 == kept).all()  # still readable after the world is gone


def test_reading_arrays_leaves_nothing_mapped(world):
    world.add_sand_box(*BOX)
    for _ in range(3):
        world.positions, world.velocities, world.wetness, world.radius, world.phase, world.ids
    world.step(0.01)  # would be refused with SW_ERROR_BUFFER_MAPPED if a buffer stayed mapped
    world.add_sand_box((0.3, 0.1, 0.3), (0.34, 0.14, 0.34))


def test_ids_are_unique_and_stable_across_steps(calm_world):
    w = calm_world
    rng = np.random.default_rng(1)
    # Far-apart particles with their own velocities: nothing touches, so each moves in a line.
    grid = np.stack(np.meshgrid(*[np.linspace(0.2, 0.8, 7)] * 3, indexing="ij"), -1).reshape(-1, 3)
    v = rng.uniform(-0.2, 0.2, grid.shape)
    assert w.add_particles(grid, velocities=v) == len(grid)
    ids = w.ids
    assert len(np.unique(ids)) == len(ids)
    x0, v0 = by_id(w, w.positions), by_id(w, w.velocities)
    dt = 0.02
    for _ in range(3):
        w.step(dt)
    assert sorted(w.ids.tolist()) == sorted(ids.tolist())
    assert by_id(w, w.positions) == pytest.approx(x0 + 3 * dt * v0, abs=1e-5)
    assert by_id(w, w.velocities) == pytest.approx(v0, abs=1e-6)


def test_a_box_that_does_not_fit_is_refused_whole(backend):
    with sw.World(backend=backend, max_particles=200) as w:
        assert w.add_sand_box(*BOX) == 125
        before = snapshot(w)
        with raises_sw("SW_ERROR_CAPACITY"):
            w.add_sand_box((0.5, 0.5, 0.5), (0.6, 0.6, 0.6))  # 125 more > 200
        with raises_sw("SW_ERROR_CAPACITY"):
            w.add_water_box((0.5, 0.5, 0.5), (0.55, 0.55, 0.55))
        with raises_sw("SW_ERROR_CAPACITY"):
            w.add_particles(np.full((76, 3), 0.5))
        assert snapshot(w) == before
        assert w.add_particles(np.full((75, 3), 0.5)) == 75  # exactly full is fine
        assert w.particle_count == 200
        with raises_sw("SW_ERROR_CAPACITY"):
            w.add_particles([[0.5, 0.5, 0.5]])


@pytest.mark.parametrize(
    "lo, hi, code",
    [
        ((0.2, 0.1, 0.1), (0.1, 0.2, 0.2), "SW_ERROR_INVALID_BOX"),  # inverted on x
        ((0.1, 0.1, 0.1), (0.1, 0.2, 0.2), "SW_ERROR_INVALID_BOX"),  # empty
        ((0.9, 0.9, 0.9), (1.1, 1.0, 1.0), "SW_ERROR_INVALID_BOX"),  # leaves the domain
        ((-0.1, 0.1, 0.1), (0.2, 0.2, 0.2), "SW_ERROR_INVALID_BOX"),
        ((math.nan, 0.1, 0.1), (0.2, 0.2, 0.2), "SW_ERROR_NOT_FINITE"),
        ((0.1, 0.1, 0.1), (0.2, math.inf, 0.2), "SW_ERROR_NOT_FINITE"),
        ((0.1, 0.1), (0.2, 0.2, 0.2), "SW_ERROR_INVALID_ARGUMENT"),
    ],
)
def test_bad_boxes_are_refused_and_change_nothing(world, lo, hi, code):
    world.add_sand_box(*BOX)
    before = snapshot(world)
    with raises_sw(code):
        world.add_sand_box(lo, hi)
    with raises_sw(code):
        world.add_water_box(lo, hi)
    assert snapshot(world) == before


@pytest.mark.parametrize("wetness, code", [(-0.1, "SW_ERROR_OUT_OF_RANGE"), (1.5, "SW_ERROR_OUT_OF_RANGE"),
                                           (math.nan, "SW_ERROR_NOT_FINITE")])
def test_sand_wetness_outside_zero_to_w_max_is_refused(world, wetness, code):
    with raises_sw(code):
        world.add_sand_box(*BOX, wetness=wetness)
    assert world.particle_count == 0


def test_water_box_velocity_must_be_finite(world):
    with raises_sw("SW_ERROR_NOT_FINITE"):
        world.add_water_box(*BOX, velocity=(0, math.nan, 0))
    assert world.particle_count == 0


@pytest.mark.parametrize(
    "kwargs, code",
    [
        ({"positions": [[0.5, math.nan, 0.5]]}, "SW_ERROR_NOT_FINITE"),
        ({"positions": [[0.5, 0.5, 0.5], [1.5, 0.5, 0.5]]}, "SW_ERROR_OUT_OF_RANGE"),  # outside the domain
        ({"positions": [[0.5, 0.5, 0.5]], "velocities": [[0, math.inf, 0]]}, "SW_ERROR_NOT_FINITE"),
        ({"positions": [[0.5, 0.5, 0.5]], "wetness": [2.0]}, "SW_ERROR_OUT_OF_RANGE"),
        ({"positions": [[0.5, 0.5, 0.5]], "wetness": [-0.5]}, "SW_ERROR_OUT_OF_RANGE"),
        ({"positions": [[0.5, 0.5, 0.5]], "phase": sw.FLUID, "wetness": [0.0]}, "SW_ERROR_OUT_OF_RANGE"),
        ({"positions": [[0.5, 0.5, 0.5]], "phase": sw.FLUID, "wetness": [1.0]}, "SW_ERROR_OUT_OF_RANGE"),
        ({"positions": [[0.5, 0.5, 0.5]], "phase": 7}, "SW_ERROR_INVALID_ARGUMENT"),
        ({"positions": [[0.5, 0.5, 0.5]], "phase": "mud"}, "SW_ERROR_INVALID_ARGUMENT"),
        ({"positions": [0.5, 0.5, 0.5]}, "SW_ERROR_INVALID_ARGUMENT"),  # not (N, 3)
        ({"positions": [[0.5, 0.5]]}, "SW_ERROR_INVALID_ARGUMENT"),
        ({"positions": [[0.5, 0.5, 0.5]], "velocities": [[0, 0, 0]] * 2}, "SW_ERROR_INVALID_ARGUMENT"),
        ({"positions": [[0.5, 0.5, 0.5]], "wetness": [0.1, 0.2]}, "SW_ERROR_INVALID_ARGUMENT"),
    ],
)
def test_bad_particles_are_refused_whole(world, kwargs, code):
    world.add_sand_box(*BOX)
    before = snapshot(world)
    with raises_sw(code):
        world.add_particles(**kwargs)
    assert snapshot(world) == before


@pytest.mark.parametrize(
    "call",
    [
        lambda w: w.add_sand_box("lo", (0.2, 0.2, 0.2)),
        lambda w: w.add_sand_box(0.1, (0.2, 0.2, 0.2)),
        lambda w: w.add_sand_box(*BOX, wetness="damp"),
        lambda w: w.add_water_box(*BOX, velocity=None),
        lambda w: w.add_particles("positions"),
        lambda w: w.add_particles([["a", "b", "c"]]),
        lambda w: w.add_particles([[0.5, 0.5, 0.5]], phase=1.5),
    ],
)
def test_wrong_types_raise_type_error(world, call):
    with pytest.raises(TypeError):
        call(world)
    assert world.particle_count == 0
