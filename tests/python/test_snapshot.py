"""Snapshots from Python (SPEC section 5: w.save(path), sw.World.load(path)): a world saved mid-run
continues bit for bit once loaded, its faucets and colliders come back with it, it loads on the
other backend, and a damaged file raises sandwater.Error and makes no world. The C API's test
(tests/capi/snapshot_test.cpp) covers each damaged byte and the busier scenes."""

import numpy as np
import pytest

import sandwater as sw
import swtest


def busy_world(backend):
    w = sw.World(backend=backend, domain_max=(0.3, 0.3, 0.3), max_particles=4000, threads=1, seed=3)
    w.add_sand_box((0.03, 0.0, 0.05), (0.15, 0.08, 0.25), wetness=0.05)
    w.add_sand_box((0.16, 0.0, 0.05), (0.27, 0.06, 0.25), wetness=0.9)
    w.add_faucet(position=(0.1, 0.22, 0.15), direction=(0, -1, 0), speed=1.0, radius=0.02, rate=1500)
    w.add_collider("box", position=(0.03, 0.06, 0.15), half_extents=(0.01, 0.05, 0.05), kinematic=True,
                   velocity=(0.3, 0, 0))
    return w


def arrays(w):
    return [w.positions, w.velocities, w.angular_velocities, w.wetness, w.radius, w.phase, w.ids]


def same(a, b):
    return all(x.shape == y.shape and x.tobytes() == y.tobytes() for x, y in zip(arrays(a), arrays(b)))


def test_a_loaded_world_continues_bit_for_bit(backend, tmp_path):
    w = busy_world(backend)
    for _ in range(20):
        w.step(1 / 480)
    path = tmp_path / "busy.swsnap"
    w.save(path)
    loaded = sw.World.load(path)
    assert loaded.info["backend"] == backend
    assert same(loaded, w)
    assert loaded.to_bytes() == w.to_bytes()
    for _ in range(30):
        w.step(1 / 480)
        loaded.step(1 / 480)
    assert same(loaded, w)
    a, b = w.stats(), loaded.stats()
    for key in ("time", "substeps", "water_total", "water_emitted", "water_added", "fluid", "sand", "overwet", "flags"):
        assert a[key] == b[key], key
    assert b["fluid"] > 0 and b["overwet"] > 0
    # The faucet and the collider came back, as live objects of the loaded world.
    (f0,), (f1,) = w.faucets, loaded.faucets
    (c0,), (c1,) = w.colliders, loaded.colliders
    assert f1.world is loaded and f1.emitted == f0.emitted > 0
    assert c1.position == c0.position and c1.force == c0.force
    f1.disable()  # the loaded world's own faucet, not the saved one's
    assert f0.enabled and not f1.enabled
    w.close()
    loaded.close()


@pytest.mark.skipif("gl" not in swtest.backends(), reason="SANDWATER_TEST_BACKENDS leaves gl out")
def test_a_snapshot_loads_on_the_other_backend():
    # One test over both backends: a cpu snapshot into gl and back.
    swtest.require_backend("gl")
    w = busy_world("cpu")
    for _ in range(20):
        w.step(1 / 480)
    on_gl = sw.World.from_bytes(w.to_bytes(), backend="gl")
    assert on_gl.info["backend"] == "gl"
    back = sw.World.from_bytes(on_gl.to_bytes(), backend="cpu")
    assert same(on_gl, w) and same(back, w)
    for _ in range(10):
        for x in (w, on_gl, back):
            x.step(1 / 480)
    order = [np.argsort(x.ids) for x in (w, on_gl, back)]
    pa, pb, pc = (x.positions[o] for x, o in zip((w, on_gl, back), order))
    assert pa.shape == pb.shape == pc.shape
    assert np.abs(pa - pb).max() < 1e-4 and np.abs(pa - pc).max() < 1e-4
    s = on_gl.stats()
    assert s["water_total"] == pytest.approx(s["water_added"] + s["water_emitted"], rel=1e-12)


def test_a_damaged_snapshot_is_refused(backend, tmp_path):
    with sw.World(backend=backend, domain_max=(0.3, 0.3, 0.3), max_particles=500, threads=1) as w:
        w.add_sand_box((0.1, 0.0, 0.1), (0.16, 0.04, 0.16), wetness=0.3)
        w.step(1 / 480)
        good = w.to_bytes()
    for at in (0, 9, 20, 40, len(good) // 2, len(good) - 1):
        bad = bytearray(good)
        bad[at] ^= 0xFF
        with pytest.raises(sw.Error, match="snapshot") as e:
            sw.World.from_bytes(bytes(bad))
        assert e.value.code == "SW_ERROR_INVALID_SNAPSHOT"
    with pytest.raises(sw.Error, match="truncated"):
        sw.World.from_bytes(good[:-1])
    with pytest.raises(sw.Error, match="not a sandwater snapshot"):
        sw.World.from_bytes(b"PK\x03\x04 a zip file")
    path = tmp_path / "cut.swsnap"
    path.write_bytes(good[: len(good) // 3])
    with pytest.raises(sw.Error, match="truncated"):
        sw.World.load(path)
    with pytest.raises(sw.Error) as e:
        sw.World.load(tmp_path / "missing.swsnap")
    assert e.value.code == "SW_ERROR_IO"
    with pytest.raises(TypeError):
        sw.World.from_bytes("not bytes")
    with pytest.raises(TypeError):
        sw.World.load(42)
    with pytest.raises(sw.Error, match="backend"):
        sw.World.from_bytes(good, backend="vulkan")
