"""The granular model choice from Python: model="static" / "paper" / None, max_contacts (the contact
history capacity per grain), angular velocities, and the contact-capacity flag. The physics of the
static model itself is tested in tests/physics; here only what the binding carries."""

import math

import numpy as np
import pytest

import sandwater as sw
from swtest import by_id, raises_sw

STATIC_PARAMS = ("k_st", "mu_s", "mu_r", "k_c", "w_c", "d_rupture", "lubrication")


@pytest.mark.parametrize("model", ["paper", "static"])
def test_info_names_the_model_asked_for(model, backend):
    with sw.World(backend=backend, max_particles=100, model=model) as w:
        assert w.info["model"] == model


def test_default_model_is_one_of_the_two_and_default_is_its_name(backend):
    with sw.World(backend=backend, max_particles=100) as a, \
            sw.World(backend=backend, max_particles=100, model="default") as b:
        assert a.info["model"] in ("paper", "static")  # the library resolves None; never "default"
        assert b.info["model"] == a.info["model"]


def test_unknown_model_is_refused_with_the_choices(backend):
    with raises_sw("SW_ERROR_INVALID_ARGUMENT", match="'static'"):
        sw.World(backend=backend, max_particles=100, model="nonsense")


@pytest.mark.parametrize("model", [2, 1.0, b"static"])
def test_model_must_be_a_name(model, backend):
    with pytest.raises(TypeError):
        sw.World(backend=backend, max_particles=100, model=model)


@pytest.mark.parametrize("count", [1, 16, 64])
def test_max_contacts_in_range_is_accepted(count, backend):
    with sw.World(backend=backend, max_particles=100, model="static", max_contacts=count) as w:
        w.add_sand_box((0.4, 0.0, 0.4), (0.44, 0.04, 0.44))
        w.step(0.005)


@pytest.mark.parametrize("count", [0, 65, -1, 2**40])
def test_max_contacts_out_of_range_is_refused(count, backend):
    with raises_sw("SW_ERROR_OUT_OF_RANGE"):
        sw.World(backend=backend, max_particles=100, model="static", max_contacts=count)


@pytest.mark.parametrize("count", [0, 65])
def test_max_contacts_range_holds_under_every_model(count, backend):
    # maxContactsPerGrain is a world-def field: the paper model ignores it but it is still checked.
    for model in ("paper", None):
        with pytest.raises(ValueError, match="64"):
            sw.World(backend=backend, max_particles=100, model=model, max_contacts=count)


@pytest.mark.parametrize("count", [4.0, "16", None])
def test_max_contacts_must_be_an_integer(count, backend):
    with pytest.raises(TypeError):
        sw.World(backend=backend, max_particles=100, max_contacts=count)


def test_static_parameters_are_in_the_table_and_round_trip(backend):
    info = sw.param_info()
    defaults = sw.default_params()
    for name in STATIC_PARAMS:
        assert name in info and info[name]["unit"] and info[name]["description"]
        assert name in defaults
    with sw.World(backend=backend, max_particles=100, model="static", mu_s=0.5, k_c=0.25) as w:
        assert w.params["mu_s"] == pytest.approx(0.5)
        assert w.params["k_c"] == pytest.approx(0.25)
        w.set_params(mu_r=0.1)
        assert w.params["mu_r"] == pytest.approx(0.1)


def test_rupture_distance_beyond_r_is_refused(backend):
    with raises_sw("SW_ERROR_OUT_OF_RANGE", match="d_rupture"):
        sw.World(backend=backend, max_particles=100, model="static", d_rupture=0.02)  # R = 0.01


def test_contact_capacity_flag_has_a_name():
    assert sw.FLAG_CONTACT_CAPACITY == 8
    assert len({sw.FLAG_PARTICLE_CAPACITY, sw.FLAG_EMITTER_SATURATED, sw.FLAG_SPEED_CLAMPED,
                sw.FLAG_CONTACT_CAPACITY}) == 4
    assert "FLAG_CONTACT_CAPACITY" in sw.__all__


def test_running_out_of_contact_slots_raises_the_flag(backend):
    # A wet lattice block: each inner grain touches its 6 face neighbours, more than 4 slots hold.
    with sw.World(backend=backend, max_particles=1000, threads=1, model="static", max_contacts=4) as w:
        w.add_collider("plane", normal=(0, 1, 0))
        w.add_sand_box((0.4, 0.0, 0.4), (0.5, 0.1, 0.5), wetness=0.1)
        w.step(0.02)
        s = w.stats()
        assert s["flags"] & sw.FLAG_CONTACT_CAPACITY
        assert "contact_capacity" in s["flag_names"]
        w.clear_flags()
        assert not w.stats()["flags"] & sw.FLAG_CONTACT_CAPACITY


def test_enough_contact_slots_raise_no_flag(backend):
    with sw.World(backend=backend, max_particles=1000, threads=1, model="static") as w:
        w.add_collider("plane", normal=(0, 1, 0))
        w.add_sand_box((0.4, 0.0, 0.4), (0.5, 0.1, 0.5), wetness=0.1)
        w.step(0.02)
        assert "contact_capacity" not in w.stats()["flag_names"]


def test_angular_velocities_are_a_read_only_n_by_3_array(world):
    assert world.angular_velocities.shape == (0, 3)
    world.add_sand_box((0.4, 0.4, 0.4), (0.46, 0.46, 0.46))
    world.add_water_box((0.1, 0.1, 0.1), (0.13, 0.13, 0.13))
    omega = world.angular_velocities
    assert omega.shape == (world.particle_count, 3)
    assert omega.dtype == np.float32
    assert not omega.flags.writeable
    assert np.all(omega == 0)  # nothing has moved yet
    with pytest.raises(ValueError):
        omega[0, 0] = 1.0


def test_angular_velocities_on_a_closed_world_raise(backend):
    w = sw.World(backend=backend, max_particles=100)
    w.close()
    with raises_sw("SW_ERROR_STALE_ID"):
        w.angular_velocities


SLOPE_DEG = 35.0  # steeper than atan(mu_r) with the default mu_r: a grain rolls


def _grains_on_a_slope(backend, model):
    """Five grains resting on a plane tilted SLOPE_DEG about z (downhill is -x), 0.3 s later."""
    w = sw.World(backend=backend, max_particles=100, threads=1, model=model)
    a = math.radians(SLOPE_DEG)
    n = np.array([-math.sin(a), math.cos(a), 0.0])
    origin = np.array([0.6, 0.4, 0.0])
    w.add_collider("plane", position=tuple(origin), normal=tuple(n))
    R = w.info["particle_radius"]
    zs = np.linspace(0.2, 0.8, 5)  # far apart along z: five single grains, not a pile
    positions = np.array([origin + [0.0, 0.0, z] + n * R for z in zs])
    w.add_particles(positions)
    for _ in range(18):
        w.step(1 / 60)
    return w, n


def test_angular_velocities_stay_zero_under_the_paper_model(backend):
    w, _ = _grains_on_a_slope(backend, "paper")
    with w:
        assert np.all(w.angular_velocities == 0)


def test_grains_rolling_down_a_slope_spin_under_the_static_model(backend):
    w, n = _grains_on_a_slope(backend, "static")
    with w:
        v = by_id(w, w.velocities).astype(np.float64)
        omega = by_id(w, w.angular_velocities).astype(np.float64)
        r = by_id(w, w.radius).astype(np.float64)
        assert np.all(v[:, 0] < -0.05), v  # moving downhill
        assert np.all(np.linalg.norm(omega, axis=1) > 1.0), omega  # rad/s, and spinning
        # Rolling, not skidding: the contact point's velocity v + omega x (-r n) is small next to v.
        slip = v + np.cross(omega, -r[:, None] * n)
        assert np.all(np.linalg.norm(slip, axis=1) < 0.25 * np.linalg.norm(v, axis=1)), (v, omega)
