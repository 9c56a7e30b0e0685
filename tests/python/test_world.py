"""World creation, info, parameters, lifetime."""

import gc
import math

import pytest

import sandwater as sw
from swtest import raises_sw


# The default backend, auto, is one backend chosen by the library: this test takes no backend fixture.
def test_defaults_follow_the_spec():
    with sw.World(max_particles=1000) as w:
        info = w.info
        assert info["backend"] in ("cpu", "gl")
        assert info["particle_radius"] == pytest.approx(0.01)
        assert info["h"] == pytest.approx(0.02)
        assert info["domain_min"] == (0, 0, 0)
        assert info["domain_max"] == (1, 1, 1)
        assert info["gravity"] == pytest.approx((0, -9.81, 0))
        assert info["max_particles"] == 1000
        assert info["threads"] >= 1
        assert info["model"] in ("paper", "static")
        # The grid cell is h, grown under the static model to reach liquid bridges out to d_rupture.
        cell = info["h"] if info["model"] == "paper" else max(info["h"], 2 * 0.01 + w.params["d_rupture"])
        assert info["grid_cells"] == (math.ceil(1 / cell - 1e-6),) * 3
        assert info["bytes_allocated"] >= 1000 * info["bytes_per_particle"] > 0
        assert w.particle_count == 0
        assert {k: w.params[k] for k in sw.default_params()} == pytest.approx(sw.default_params(0.01))


def test_info_reports_what_was_asked(backend):
    with sw.World(backend=backend, particle_radius=0.02, domain_min=(-1, 0, -1), domain_max=(1, 2, 1),
                  gravity=(0, -1, 0), max_particles=5000, threads=2, seed=7, model="paper") as w:
        info = w.info
        assert info["backend"] == backend
        assert info["model"] == "paper"
        assert info["domain_min"] == (-1, 0, -1)
        assert info["domain_max"] == (1, 2, 1)
        assert info["gravity"] == (0, -1, 0)
        assert info["max_particles"] == 5000
        if backend == "cpu":  # worker threads are the cpu backend's; gl reports what it uses
            assert info["threads"] == 2
        assert info["grid_cells"] == (50, 50, 50)  # 2 m / h = 0.04 m


def test_model_params_by_name_round_trip(backend):
    with sw.World(backend=backend, max_particles=100, k_s=1234.5, w_threshold=0.4, mu=0.25, k_p=3) as w:
        p = w.params
        assert p["k_s"] == pytest.approx(1234.5)
        assert p["w_threshold"] == pytest.approx(0.4)
        assert p["mu"] == pytest.approx(0.25)
        assert p["k_p"] == pytest.approx(3.0)
        defaults = sw.default_params(0.01)
        for name in set(defaults) - {"k_s", "w_threshold", "mu", "k_p"}:
            assert p[name] == pytest.approx(defaults[name]), name


def test_defaults_scale_from_the_world_radius(backend):
    with sw.World(backend=backend, particle_radius=0.02, max_particles=100) as w:
        assert {k: w.params[k] for k in sw.default_params()} == pytest.approx(sw.default_params(0.02))


def test_every_parameter_is_reported(backend):
    with sw.World(backend=backend, max_particles=100) as w:
        assert set(w.params) == set(sw.param_info()) | {"h", "R", "grain_mass", "fluid_mass", "grain_volume"}
        assert all(isinstance(v, float) for v in w.params.values())


@pytest.mark.parametrize(
    "kwargs, code",
    [
        ({"particle_radius": 0.0}, "SW_ERROR_OUT_OF_RANGE"),
        ({"particle_radius": -0.01}, "SW_ERROR_OUT_OF_RANGE"),
        ({"particle_radius": math.nan}, "SW_ERROR_NOT_FINITE"),
        ({"particle_radius": math.inf}, "SW_ERROR_NOT_FINITE"),
        ({"domain_min": (0, 1, 0), "domain_max": (1, 0, 1)}, "SW_ERROR_INVALID_BOX"),
        ({"domain_max": (1, math.nan, 1)}, "SW_ERROR_NOT_FINITE"),
        ({"gravity": (0, -math.inf, 0)}, "SW_ERROR_NOT_FINITE"),
        ({"max_particles": 0}, "SW_ERROR_OUT_OF_RANGE"),
        ({"max_particles": -5}, "SW_ERROR_OUT_OF_RANGE"),
        ({"threads": -1}, "SW_ERROR_OUT_OF_RANGE"),
        ({"seed": -1}, "SW_ERROR_OUT_OF_RANGE"),
        ({"k_s": -1.0}, "SW_ERROR_OUT_OF_RANGE"),
        ({"k_s": math.nan}, "SW_ERROR_NOT_FINITE"),
        ({"cfl": 2.0}, "SW_ERROR_OUT_OF_RANGE"),
        ({"w_threshold": 2.0}, "SW_ERROR_OUT_OF_RANGE"),  # must stay below w_max = 1
        ({"k_r": 0.02}, "SW_ERROR_OUT_OF_RANGE"),  # k_r * w_max >= R: a saturated grain would vanish
        ({"backend": "vulkan"}, "SW_ERROR_INVALID_ARGUMENT"),
        ({"model": "magic"}, "SW_ERROR_INVALID_ARGUMENT"),
        ({"domain_min": (0, 0)}, "SW_ERROR_INVALID_ARGUMENT"),
    ],
)
def test_bad_world_arguments_raise_error(kwargs, code, backend):
    with raises_sw(code):
        sw.World(**{"max_particles": 100, "backend": backend, **kwargs})


def test_out_of_range_message_names_the_parameter(backend):
    with raises_sw("SW_ERROR_OUT_OF_RANGE", match="k_s"):
        sw.World(backend=backend, max_particles=100, k_s=-1.0)


# About the gl backend by name, whatever SANDWATER_TEST_BACKENDS says: no backend fixture.
@pytest.mark.parametrize(
    "kwargs",
    [
        {"particle_radius": "0.01"},
        {"backend": 1},
        {"domain_min": 0.0},
        {"domain_min": "abc"},
        {"gravity": (0, "down", 0)},
        {"max_particles": 100.5},
        {"threads": "2"},
        {"k_s": "stiff"},
        {"k_s": None},
        {"no_such_parameter": 1.0},
        {"h": 0.02},  # derived, not a parameter
    ],
)
def test_wrong_types_and_unknown_names_raise_type_error(kwargs, backend):
    with pytest.raises(TypeError):
        sw.World(**{"max_particles": 100, "backend": backend, **kwargs})


def test_unknown_parameter_message_lists_the_names(backend):
    with pytest.raises(TypeError, match="k_s"):
        sw.World(backend=backend, max_particles=100, ks=1.0)


def test_set_params_changes_what_is_asked(backend):
    with sw.World(backend=backend, max_particles=100) as w:
        before = w.params
        w.set_params(k_s=2500.0, w_f=0.7)
        after = w.params
        assert after["k_s"] == pytest.approx(2500.0)
        assert after["w_f"] == pytest.approx(0.7)
        assert {k: v for k, v in after.items() if k not in ("k_s", "w_f")} == \
            {k: v for k, v in before.items() if k not in ("k_s", "w_f")}


@pytest.mark.parametrize(
    "bad, error",
    [
        ({"w_threshold": 5.0}, "SW_ERROR_OUT_OF_RANGE"),
        ({"k_d": -1.0}, "SW_ERROR_OUT_OF_RANGE"),
        ({"mu": math.inf}, "SW_ERROR_NOT_FINITE"),
        ({"bogus": 1.0}, TypeError),
        ({"k_t": "rough"}, TypeError),
    ],
)
def test_set_params_is_all_or_nothing(bad, error, backend):
    with sw.World(backend=backend, max_particles=100) as w:
        before = w.params
        if isinstance(error, str):
            with raises_sw(error):
                w.set_params(k_s=2500.0, **bad)
        else:
            with pytest.raises(error):
                w.set_params(k_s=2500.0, **bad)
        assert w.params == before


def test_set_params_takes_effect_in_the_next_step(backend):
    with sw.World(backend=backend, max_particles=1000) as w:
        w.add_water_box((0.4, 0.1, 0.4), (0.46, 0.16, 0.46))
        w.step(0.005)
        before = w.stats()["substep_dt"]
        w.set_params(cfl=0.05)  # a smaller CFL number forces shorter substeps
        w.step(0.005)
        after = w.stats()
        assert after["substep_dt"] < before
        assert after["last_substeps"] >= math.floor(0.005 / after["substep_dt"])


def test_close_and_context_manager(backend):
    w = sw.World(backend=backend, max_particles=100)
    assert not w.closed
    with w as same:
        assert same is w
    assert w.closed
    w.close()  # closing twice is harmless
    assert "closed" in repr(w)


@pytest.mark.parametrize(
    "call",
    [
        lambda w: w.step(0.01),
        lambda w: w.positions,
        lambda w: w.ids,
        lambda w: w.stats(),
        lambda w: w.params,
        lambda w: w.info,
        lambda w: w.particle_count,
        lambda w: w.set_params(k_s=100.0),
        lambda w: w.add_sand_box((0.1, 0.1, 0.1), (0.2, 0.2, 0.2)),
        lambda w: w.add_water_box((0.1, 0.1, 0.1), (0.2, 0.2, 0.2)),
        lambda w: w.add_particles([[0.5, 0.5, 0.5]]),
        lambda w: w.add_faucet((0.5, 0.5, 0.5), (0, -1, 0), 1.0, 0.03, 100),
        lambda w: w.add_collider("sphere", (0.5, 0.5, 0.5), radius=0.1),
        lambda w: w.clear_flags(),
    ],
)
def test_calls_on_a_closed_world_raise_error(call, backend):
    w = sw.World(backend=backend, max_particles=100)
    w.close()
    with raises_sw("SW_ERROR_STALE_ID"):
        call(w)


def test_world_is_destroyed_when_collected(backend):
    w = sw.World(backend=backend, max_particles=100)
    handle = w._handle
    assert sw._core._world_is_valid(handle)
    del w
    gc.collect()
    assert not sw._core._world_is_valid(handle)


def test_close_destroys_the_native_world(backend):
    w = sw.World(backend=backend, max_particles=100)
    handle = w._handle
    w.close()
    assert not sw._core._world_is_valid(handle)


def test_many_worlds_in_turn_do_not_pile_up(backend):
    handles = []
    for _ in range(20):
        w = sw.World(backend=backend, max_particles=10_000)
        w.add_sand_box((0.1, 0.1, 0.1), (0.2, 0.2, 0.2))
        handles.append(w._handle)
    del w
    gc.collect()
    assert not any(sw._core._world_is_valid(h) for h in handles)


def test_two_worlds_are_independent(backend):
    with sw.World(backend=backend, max_particles=1000) as a, sw.World(backend=backend, max_particles=1000) as b:
        a.add_sand_box((0.1, 0.1, 0.1), (0.2, 0.2, 0.2))
        a.step(0.01)
        assert a.particle_count == 125 and b.particle_count == 0
        assert b.stats()["time"] == 0


def test_w_max_cannot_drop_below_the_wettest_grain(backend):
    # A grain never holds more than w_max: lowering it under a grain that holds more is refused,
    # and changes nothing (it used to leave the grain above the new maximum, silently).
    with sw.World(backend=backend, max_particles=200) as w:
        w.add_sand_box((0.1, 0.1, 0.1), (0.16, 0.16, 0.16), wetness=0.6)
        w.add_sand_box((0.3, 0.1, 0.1), (0.36, 0.16, 0.16), wetness=0.2)
        before = w.params
        with raises_sw("SW_ERROR_OUT_OF_RANGE"):
            w.set_params(w_max=0.5, w_threshold=0.45)
        assert w.params == before
        assert float(w.wetness.max()) == pytest.approx(0.6)
        w.set_params(w_max=0.6, w_threshold=0.45)  # down to the wettest grain: allowed
        assert w.params["w_max"] == pytest.approx(0.6)
        w.step(0.02)
        assert float(w.wetness.max()) <= w.params["w_max"] + 1e-6
