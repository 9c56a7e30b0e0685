"""Stepping, stats, determinism and threads (the GIL is released during step)."""

import math
import threading
import time

import numpy as np
import pytest

import sandwater as sw
from swtest import by_id, raises_sw

R = 0.01
STATS_KEYS = {"particles", "fluid", "sand", "dry", "wet", "overwet", "water_total", "water_in_sand",
              "water_emitted", "water_added", "time", "substeps", "last_substeps", "substep_dt", "max_speed",
              "flags", "flag_names", "step_ms", "pass_ms"}


def test_stats_of_a_new_world(world):
    s = world.stats()
    assert STATS_KEYS <= set(s)
    assert s["particles"] == s["fluid"] == s["sand"] == 0
    assert s["time"] == 0 and s["substeps"] == 0 and s["flags"] == 0 and s["flag_names"] == []
    assert tuple(s["pass_ms"]) == sw.PASSES


def test_stats_after_a_step(world):
    world.add_sand_box((0.1, 0.1, 0.1), (0.2, 0.2, 0.2), wetness=0.2)
    world.add_water_box((0.5, 0.5, 0.5), (0.55, 0.55, 0.55))
    world.step(0.01, substeps=7)
    s = world.stats()
    assert s["last_substeps"] == 7 and s["substeps"] == 7
    assert s["time"] == pytest.approx(0.01)
    assert s["fluid"] + s["sand"] == s["particles"] == world.particle_count
    assert s["dry"] + s["wet"] + s["overwet"] == s["sand"]
    assert isinstance(s["flags"], int) and isinstance(s["flag_names"], list)
    assert s["step_ms"] > 0
    assert all(ms >= 0 for ms in s["pass_ms"].values())
    assert sum(s["pass_ms"].values()) <= s["step_ms"] * 1.05 + 0.05
    world.step(0.01)
    s2 = world.stats()
    assert s2["substeps"] == 7 + s2["last_substeps"]
    assert s2["time"] == pytest.approx(0.02)
    assert 0 < s2["substep_dt"] <= 0.01
    assert 0.01 / s2["last_substeps"] <= s2["substep_dt"] * (1 + 1e-5)  # automatic substeps are stable ones


def test_a_grain_falls_as_gravity_says(backend):
    with sw.World(backend=backend, max_particles=10, gravity=(0, -2.0, 0)) as w:
        w.add_particles([[0.5, 0.5, 0.5]])
        w.step(0.1)
        assert w.velocities[0] == pytest.approx([0, -0.2, 0], abs=1e-5)
        assert w.positions[0] == pytest.approx([0.5, 0.5 - 0.5 * 2.0 * 0.1**2, 0.5], abs=2e-4)
        assert w.stats()["max_speed"] == pytest.approx(0.2, abs=1e-5)


def test_the_speed_cap_slows_and_flags(calm_world):
    calm_world.add_particles([[0.5, 0.5, 0.5]], velocities=[[0, 0, 8.0]])  # max_speed is 5 m/s
    calm_world.step(0.01)
    s = calm_world.stats()
    assert "speed_clamped" in s["flag_names"]
    assert np.linalg.norm(calm_world.velocities[0]) <= calm_world.params["max_speed"] * (1 + 1e-5)


@pytest.mark.parametrize(
    "args, code",
    [
        ((0.0,), "SW_ERROR_OUT_OF_RANGE"),
        ((-0.01,), "SW_ERROR_OUT_OF_RANGE"),
        ((1.5,), "SW_ERROR_OUT_OF_RANGE"),
        ((math.nan,), "SW_ERROR_NOT_FINITE"),
        ((math.inf,), "SW_ERROR_NOT_FINITE"),
        ((0.01, 0), "SW_ERROR_OUT_OF_RANGE"),
        ((0.01, -3), "SW_ERROR_OUT_OF_RANGE"),
        ((0.01, 100_001), "SW_ERROR_OUT_OF_RANGE"),
    ],
)
def test_bad_steps_are_refused_and_change_nothing(world, args, code):
    world.add_sand_box((0.1, 0.5, 0.1), (0.2, 0.6, 0.2))
    x0 = world.positions
    with raises_sw(code):
        world.step(*args)
    s = world.stats()
    assert s["time"] == 0 and s["substeps"] == 0
    assert (world.positions == x0).all()


def test_wrong_step_types_raise_type_error(world):
    with pytest.raises(TypeError):
        world.step("0.01")
    with pytest.raises(TypeError):
        world.step(0.01, substeps=2.5)
    with pytest.raises(TypeError):
        world.step()


def mixed_scene(backend, **kwargs):
    w = sw.World(backend=backend, max_particles=3000, seed=3, **kwargs)
    w.add_sand_box((0.4, 0.0, 0.4), (0.5, 0.06, 0.5), wetness=0.1)
    w.add_water_box((0.42, 0.1, 0.42), (0.48, 0.14, 0.48))
    w.add_faucet((0.45, 0.2, 0.45), (0, -1, 0), speed=1.0, radius=0.02, rate=800)
    for _ in range(4):
        w.step(1 / 60)
    return w


# threads is a cpu setting; on gl the three runs are the same input three times, which must give
# bitwise the same result all the same.
def test_same_scene_same_result_bitwise_for_any_thread_count(backend):
    results = []
    for threads in (1, 1, 2):
        with mixed_scene(backend, threads=threads) as w:
            results.append({name: by_id(w, getattr(w, name)) for name in ("positions", "velocities", "wetness")})
            results[-1]["ids"] = np.sort(w.ids)
    for other in results[1:]:
        for name, array in results[0].items():
            assert np.array_equal(array, other[name]), name


def test_step_releases_the_gil(backend):
    with sw.World(backend=backend, max_particles=5000, threads=1) as w:
        w.add_water_box((0.3, 0.05, 0.3), (0.45, 0.15, 0.45))
        start = time.perf_counter()
        w.step(0.001, substeps=5)
        per_substep = (time.perf_counter() - start) / 5
        substeps = int(min(100_000, max(5, 0.25 / per_substep)))  # a step of about a quarter second
        window = {}

        def run():
            window["start"] = time.perf_counter()
            w.step(0.001, substeps=substeps)
            window["end"] = time.perf_counter()

        ticks = []
        thread = threading.Thread(target=run)
        thread.start()
        while thread.is_alive():
            ticks.append(time.perf_counter())  # runs only while this thread can take the GIL
            time.sleep(0.001)
        thread.join()
        duration = window["end"] - window["start"]
        inside = [t for t in ticks if window["start"] < t < window["end"]]
        assert len(inside) >= 3, (len(ticks), duration)
        # The main thread ran through most of the step, not only at its edges.
        assert inside[-1] - inside[0] > 0.5 * duration, (inside[-1] - inside[0], duration)


def test_calls_from_two_threads_are_serialised(world):
    n = world.add_sand_box((0.3, 0.0, 0.3), (0.5, 0.1, 0.5))
    errors, steps, reads = [], [0], [0]

    def stepper():
        try:  # steps, then lets the main thread read once before the next step, so the two interleave
            while reads[0] < 20 and steps[0] < 2000:
                seen = reads[0]
                world.step(1 / 240)
                steps[0] += 1
                deadline = time.monotonic() + 5.0  # a lock handed straight back could starve the reader
                while reads[0] == seen and time.monotonic() < deadline:
                    time.sleep(0.0002)
        except Exception as error:  # reported below
            errors.append(error)

    thread = threading.Thread(target=stepper)
    thread.start()
    while thread.is_alive():
        x, ids = world.positions, world.ids  # waits for a step in progress, never overlaps it
        assert x.shape == (n, 3) and len(np.unique(ids)) == n
        world.stats()
        reads[0] += 1
    thread.join()
    assert not errors, errors
    assert reads[0] >= 20 and steps[0] >= 1
    assert world.stats()["time"] == pytest.approx(steps[0] / 240)
