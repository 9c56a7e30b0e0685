"""Faucets: pouring, enabling, moving, rates, capacity, stale handles, and water conservation."""

import gc
import math

import numpy as np
import pytest

import sandwater as sw
from swtest import raises_sw

R = 0.01


def faucet(w, **kw):
    args = dict(position=(0.5, 0.6, 0.5), direction=(0, -1, 0), speed=1.0, radius=0.03, rate=1000.0)
    args.update(kw)
    return w.add_faucet(**args)


def test_a_faucet_pours_at_its_rate(world):
    e = faucet(world)
    assert e.valid and e.enabled and e.emitted == 0
    assert e.position == pytest.approx((0.5, 0.6, 0.5))
    assert e.direction == pytest.approx((0, -1, 0))
    assert (e.speed, e.radius, e.rate) == pytest.approx((1.0, 0.03, 1000.0))
    world.step(0.2)
    assert abs(e.emitted - 200) <= 30, e.emitted  # rate * time, to within a layer of the nozzle lattice
    s = world.stats()
    assert s["fluid"] == world.particle_count == e.emitted
    assert s["water_emitted"] == pytest.approx(e.emitted * world.params["w_fluid"], rel=1e-6)
    x, v = world.positions, world.velocities
    assert np.hypot(x[:, 0] - 0.5, x[:, 2] - 0.5).max() < 0.03 + 2 * R  # a stream about as wide as the nozzle
    assert (x[:, 1] < 0.6 + R).all()
    assert (v[:, 1] < 0).all()  # pouring down


def test_disable_and_enable(world):
    e = faucet(world)
    world.step(0.05)
    e.disable()
    assert not e.enabled
    n = e.emitted
    world.step(0.05)
    assert e.emitted == n
    e.enable()
    assert e.enabled
    world.step(0.05)
    assert e.emitted > n
    e.enabled = False
    assert not e.enabled
    assert not faucet(world, enabled=False).enabled


def test_zero_rate_pours_nothing(world):
    e = faucet(world, rate=0.0)
    world.step(0.05)
    assert e.emitted == 0
    e.set_rate(2.0, 500.0)
    assert (e.speed, e.rate) == pytest.approx((2.0, 500.0))
    world.step(0.1)
    assert e.emitted > 0


def test_move_pours_from_the_new_place(calm_world):
    w = calm_world
    e = faucet(w, position=(0.3, 0.5, 0.3), direction=(0, 1, 0))
    w.step(0.05)
    seen = set(w.ids.tolist())
    e.move((0.7, 0.5, 0.7))
    assert e.position == pytest.approx((0.7, 0.5, 0.7))
    assert e.direction == pytest.approx((0, 1, 0))  # kept
    w.step(0.05)
    new = np.array([i not in seen for i in w.ids.tolist()])
    assert new.any()
    x = w.positions[new]
    assert np.hypot(x[:, 0] - 0.7, x[:, 2] - 0.7).max() < 0.03 + 2 * R
    e.move((0.5, 0.5, 0.5), direction=(2, 0, 0))
    d = np.array(e.direction)
    assert d / np.linalg.norm(d) == pytest.approx([1, 0, 0])


def test_a_full_world_stops_the_faucet_and_raises_a_flag(backend):
    with sw.World(backend=backend, max_particles=300, threads=1) as w:
        e = faucet(w, rate=2000.0)
        w.step(0.3)
        s = w.stats()
        assert w.particle_count == 300 == s["fluid"]
        assert e.emitted == 300
        assert "particle_capacity" in s["flag_names"]
        assert s["flags"] & sw.FLAG_PARTICLE_CAPACITY
        w.clear_flags()
        assert w.stats()["flags"] == 0 and w.stats()["flag_names"] == []


def test_asking_more_than_the_nozzle_can_pour_raises_a_flag(world):
    e = faucet(world, radius=0.01, rate=1e6)
    world.step(0.02)
    s = world.stats()
    assert "emitter_saturated" in s["flag_names"]
    bound = math.pi * 0.01**2 * 1.0 / R**3  # the header's bound, particles per second
    assert e.emitted <= 1.5 * bound * 0.02 + 10


@pytest.mark.parametrize(
    "kwargs, code",
    [
        ({"speed": 0.0}, "SW_ERROR_OUT_OF_RANGE"),
        ({"speed": -1.0}, "SW_ERROR_OUT_OF_RANGE"),
        ({"speed": 100.0}, "SW_ERROR_OUT_OF_RANGE"),  # above max_speed
        ({"radius": 0.001}, "SW_ERROR_OUT_OF_RANGE"),  # below R/2
        ({"rate": -1.0}, "SW_ERROR_OUT_OF_RANGE"),
        ({"direction": (0, 0, 0)}, "SW_ERROR_INVALID_ARGUMENT"),
        ({"position": (0.5, 1.5, 0.5)}, "SW_ERROR_OUT_OF_RANGE"),  # outside the domain
        ({"position": (0.5, math.nan, 0.5)}, "SW_ERROR_NOT_FINITE"),
        ({"direction": (0, -math.inf, 0)}, "SW_ERROR_NOT_FINITE"),
        ({"rate": math.nan}, "SW_ERROR_NOT_FINITE"),
        ({"radius": math.nan}, "SW_ERROR_NOT_FINITE"),
        ({"position": (0.5, 0.5)}, "SW_ERROR_INVALID_ARGUMENT"),
    ],
)
def test_bad_faucets_are_refused(world, kwargs, code):
    with raises_sw(code):
        faucet(world, **kwargs)
    world.step(0.02)
    assert world.particle_count == 0  # no faucet was made


def test_bad_changes_leave_the_faucet_as_it_was(world):
    e = faucet(world)
    with raises_sw("SW_ERROR_OUT_OF_RANGE"):
        e.set_rate(0.0, 100.0)
    with raises_sw("SW_ERROR_NOT_FINITE"):
        e.set_rate(1.0, math.inf)
    with raises_sw("SW_ERROR_OUT_OF_RANGE"):
        e.move((2, 0.5, 0.5))
    with raises_sw("SW_ERROR_INVALID_ARGUMENT"):
        e.move((0.4, 0.5, 0.5), direction=(0, 0, 0))
    with pytest.raises(TypeError):
        e.move("here")
    assert e.position == pytest.approx((0.5, 0.6, 0.5))
    assert e.direction == pytest.approx((0, -1, 0))
    assert (e.speed, e.rate) == pytest.approx((1.0, 1000.0))


def test_wrong_types_raise_type_error(world):
    with pytest.raises(TypeError):
        faucet(world, speed="fast")
    with pytest.raises(TypeError):
        faucet(world, position=None)


@pytest.mark.parametrize(
    "call",
    [
        lambda e: e.enable(),
        lambda e: e.disable(),
        lambda e: e.enabled,
        lambda e: e.emitted,
        lambda e: e.position,
        lambda e: e.move((0.5, 0.5, 0.5)),
        lambda e: e.set_rate(1.0, 10.0),
        lambda e: e.destroy(),
    ],
)
def test_a_destroyed_faucet_is_stale(world, call):
    e = faucet(world)
    other = faucet(world, position=(0.2, 0.6, 0.2))
    e.destroy()
    assert not e.valid and other.valid
    with raises_sw("SW_ERROR_STALE_ID"):
        call(e)
    # A new faucet may reuse the slot; the old handle must still be stale.
    again = faucet(world)
    assert again.valid and not e.valid
    with raises_sw("SW_ERROR_STALE_ID"):
        call(e)


def test_a_destroyed_faucet_stops_pouring(world):
    e = faucet(world)
    world.step(0.05)
    e.destroy()
    n = world.particle_count
    world.step(0.05)
    assert world.particle_count == n


def test_a_closed_worlds_faucet_is_stale(backend):
    w = sw.World(backend=backend, max_particles=1000)
    e = faucet(w)
    w.close()
    assert not e.valid
    with raises_sw("SW_ERROR_STALE_ID"):
        e.enable()
    with raises_sw("SW_ERROR_STALE_ID"):
        e.emitted


def test_a_faucet_keeps_its_world_alive(backend):
    w = sw.World(backend=backend, max_particles=1000)
    handle = w._handle
    e = faucet(w)
    del w
    gc.collect()
    assert sw._core._world_is_valid(handle) and e.valid
    e.world.step(0.05)
    assert e.emitted > 0 and e.world.particle_count == e.emitted
    del e
    gc.collect()
    assert not sw._core._world_is_valid(handle)


def test_water_is_conserved_while_a_faucet_pours_on_sand(backend):
    with sw.World(backend=backend, max_particles=5000, threads=1) as w:
        grains = w.add_sand_box((0.35, 0.0, 0.35), (0.65, 0.06, 0.65))
        e = w.add_faucet((0.5, 0.12, 0.5), (0, -1, 0), speed=1.0, radius=0.03, rate=1500.0)
        w_max = w.params["w_max"]
        for frame in range(30):
            w.step(1 / 60)
            s = w.stats()
            source = s["water_added"] + s["water_emitted"]
            assert s["water_total"] == pytest.approx(source, rel=1e-5), frame
            # the buffers add up to the same water
            assert float(np.sum(w.wetness, dtype=np.float64)) == pytest.approx(s["water_total"], rel=1e-5)
            sand = w.phase == sw.SAND
            assert w.wetness[sand].max() <= w_max * (1 + 1e-6)
            assert s["sand"] == grains
        s = w.stats()
        assert s["water_in_sand"] > 0 and s["wet"] + s["overwet"] > 0  # the sand soaked some up
        assert s["fluid"] < e.emitted  # absorbed fluid particles are gone
        assert s["water_emitted"] == pytest.approx(e.emitted * w.params["w_fluid"], rel=1e-6)


# One second of the default faucet (2000 particles/s) in a tall box under weak gravity, so the whole
# stream is still in the air at the end: x = x0 + v0 tau + g tau^2 / 2 for tau uniform in (0, 1] s
# gives a mean height of 1.9 - 0.5 - 1/6 m.
TALL = dict(domain_max=(1.0, 2.0, 1.0), gravity=(0.0, -1.0, 0.0), max_particles=4000)
STREAM_MEAN_Y = 1.9 - 0.5 - 1.0 / 6.0


# Automatic substeps are about 3000 in that second: on llvmpipe that is minutes, and the emission
# is the core's, the same code for both backends, so gl runs the fixed cuts only.
@pytest.mark.parametrize("substeps", [None, 1, 10, 100])
def test_a_second_of_pouring_is_the_same_however_it_is_stepped(backend, substeps):
    if backend == "gl" and substeps is None:
        pytest.skip("about 3000 substeps: too slow on llvmpipe; the cpu run covers the core's emission")
    with sw.World(backend=backend, **TALL) as w:
        e = w.add_faucet((0.5, 1.9, 0.5), (0, -1, 0), speed=1.0, radius=0.03, rate=2000.0)
        w.step(1.0, substeps=substeps)
        s = w.stats()
        assert abs(e.emitted - 2000) <= 20, e.emitted  # the rate within 1%, whatever the cut
        assert s["fluid"] == w.particle_count == e.emitted
        assert not s["flags"] & sw.FLAG_EMITTER_SATURATED  # 2000/s is below the nozzle's 2900/s
        x = w.positions
        # The stream looks the same: its mean height within a few cm of the ballistic one (the rest
        # is symplectic Euler's own error at 0.1 s substeps), and as wide as the nozzle.
        assert float(x[:, 1].mean()) == pytest.approx(STREAM_MEAN_Y, abs=0.03)
        assert x[:, 1].max() < 1.9 + R
        if substeps in (None, 100):  # at 0.1 s substeps the stream's pressure kicks some far out
            assert x[:, 1].min() > 1.9 - 1.5 - 3 * R
        assert np.hypot(x[:, 0] - 0.5, x[:, 2] - 0.5).max() < 0.03 + 2 * R


def test_the_same_cut_gives_the_same_stream_bit_for_bit():
    # cpu only: a statement about the core's seeded emission, not about a backend
    def pour(seed):
        with sw.World(backend="cpu", seed=seed, threads=1, **TALL) as w:
            w.add_faucet((0.5, 1.9, 0.5), (0, -1, 0), speed=1.0, radius=0.03, rate=2000.0)
            w.step(0.1, substeps=7)
            order = np.argsort(w.ids)
            return w.positions[order].copy()
    a, b, c = pour(1), pour(1), pour(2)
    assert np.array_equal(a, b)
    assert a.shape == c.shape and not np.array_equal(a, c)  # the jitter follows the seed


def test_the_nozzle_bound_is_sites_times_speed_over_r(world):
    # radius R: 5 lattice sites, so at 1 m/s the nozzle pours at most 5 / R = 500 particles/s
    e = faucet(world, radius=0.01, rate=400.0)
    world.step(0.1, substeps=3)
    assert e.emitted == pytest.approx(40, abs=1)
    assert not world.stats()["flags"] & sw.FLAG_EMITTER_SATURATED
    e.set_rate(1.0, 1e5)
    world.step(0.1, substeps=3)
    assert e.emitted - 40 == pytest.approx(50, abs=1)  # the bound, not the rate asked for
    assert world.stats()["flags"] & sw.FLAG_EMITTER_SATURATED
