"""Colliders: shapes, planes by normal, kinematic motion, keeping particles out, stale handles."""

import gc
import math

import numpy as np
import pytest

import sandwater as sw
from swtest import raises_sw

R = 0.01


def quat_rotate(q, v):
    x, y, z, w = np.asarray(q, dtype=float) / np.linalg.norm(q)
    u = np.array([x, y, z])
    v = np.asarray(v, dtype=float)
    return v + 2 * np.cross(u, np.cross(u, v) + w * v)


def test_a_plane_by_normal_gets_the_rotation_taking_y_onto_it(world):
    for normal in [(0, 1, 0), (1, 0, 0), (0, 0, -1), (1, 1, 0), (0, -1, 0), (0.3, -0.9, 0.2)]:
        c = world.add_collider("plane", position=(0.5, 0.2, 0.5), normal=normal)
        assert c.shape == "plane" and not c.kinematic
        n = np.asarray(normal, dtype=float) / np.linalg.norm(normal)
        assert np.linalg.norm(c.rotation) == pytest.approx(1.0, abs=1e-6)
        assert quat_rotate(c.rotation, (0, 1, 0)) == pytest.approx(n, abs=1e-6)
        assert c.normal == pytest.approx(n, abs=1e-6)
    assert world.add_collider("plane", normal=(0, 1, 0)).rotation == pytest.approx((0, 0, 0, 1))


def test_each_shape_reports_its_definition(world):
    box = world.add_collider("box", (0.5, 0.5, 0.5), half_extents=(0.1, 0.05, 0.02))
    sphere = world.add_collider("sphere", (0.2, 0.3, 0.4), radius=0.07)
    capsule = world.add_collider("capsule", (0.6, 0.3, 0.4), rotation=(0, 0, 0.7071068, 0.7071068), radius=0.03,
                                 half_height=0.1)
    assert [c.shape for c in (box, sphere, capsule)] == ["box", "sphere", "capsule"]
    assert sphere.position == pytest.approx((0.2, 0.3, 0.4))
    assert capsule.rotation == pytest.approx((0, 0, 0.7071068, 0.7071068))
    assert box.rotation == (0, 0, 0, 1)
    assert "box" in repr(box)


def test_a_kinematic_collider_moves_by_its_velocities(calm_world):
    c = calm_world.add_collider("box", (0.3, 0.5, 0.5), half_extents=(0.05, 0.05, 0.05), kinematic=True,
                                velocity=(0.1, 0, 0), angular_velocity=(0, 1.0, 0))
    assert c.kinematic and c.velocity == pytest.approx((0.1, 0, 0))
    assert c.angular_velocity == pytest.approx((0, 1, 0))
    calm_world.step(0.25)
    assert c.position == pytest.approx((0.325, 0.5, 0.5), abs=1e-4)
    angle = 0.25  # rad about +y
    expected = (0, math.sin(angle / 2), 0, math.cos(angle / 2))
    assert np.abs(np.dot(c.rotation, expected)) == pytest.approx(1.0, abs=1e-5)
    c.set_velocity((0, 0.2, 0))
    assert c.velocity == pytest.approx((0, 0.2, 0)) and c.angular_velocity == (0, 0, 0)
    calm_world.step(0.1)
    assert c.position == pytest.approx((0.325, 0.52, 0.5), abs=1e-4)


def test_a_static_collider_stays_put(world):
    c = world.add_collider("sphere", (0.5, 0.5, 0.5), radius=0.05)
    world.step(0.05)
    assert c.position == pytest.approx((0.5, 0.5, 0.5))
    with raises_sw("SW_ERROR_INVALID_ARGUMENT"):
        c.set_velocity((1, 0, 0))  # only kinematic colliders move


def test_set_transform_teleports(world):
    c = world.add_collider("box", (0.5, 0.5, 0.5), half_extents=(0.05, 0.05, 0.05),
                           rotation=(0, 0.3826834, 0, 0.9238795))
    c.set_transform((0.4, 0.3, 0.2))
    assert c.position == pytest.approx((0.4, 0.3, 0.2))
    assert c.rotation == pytest.approx((0, 0.3826834, 0, 0.9238795))  # kept
    c.set_transform((0.4, 0.3, 0.2), rotation=(0, 0, 0, 1))
    assert c.rotation == pytest.approx((0, 0, 0, 1))
    plane = world.add_collider("plane", (0, 0.1, 0))
    plane.set_transform((0, 0.2, 0), normal=(1, 0, 0))
    assert plane.normal == pytest.approx((1, 0, 0), abs=1e-6)
    with raises_sw("SW_ERROR_NOT_FINITE"):
        c.set_transform((0.4, math.nan, 0.2))
    with raises_sw("SW_ERROR_INVALID_ARGUMENT"):
        c.set_transform((0.4, 0.3, 0.2), rotation=(0, 0, 0, 0))
    with raises_sw("SW_ERROR_INVALID_ARGUMENT"):
        c.set_transform((0.4, 0.3, 0.2), normal=(0, 1, 0))  # not a plane
    assert c.position == pytest.approx((0.4, 0.3, 0.2)) and c.rotation == pytest.approx((0, 0, 0, 1))


def test_sand_comes_to_rest_on_a_plane(backend):
    with sw.World(backend=backend, max_particles=1000, threads=1) as w:
        w.add_collider("plane", position=(0, 0.3, 0), normal=(0, 1, 0))
        n = w.add_sand_box((0.4, 0.4, 0.4), (0.5, 0.44, 0.5))
        w.step(1.0)  # falls 0.1 m, bounces, settles; the random packing's grains roll into place: at
        w.step(0.25)  # 1 s one still moved at 0.024 m/s, at 1.25 s every one is below 1e-4 m/s
        y = w.positions[:, 1]
        assert len(y) == n
        assert y.min() > 0.3 + 0.5 * R  # held by the plane, far above the floor at 0
        assert y.max() < 0.3 + 6 * R
        assert np.abs(w.velocities).max() < 0.02  # at rest


def signed_distance(shape, c, x):
    local = x - np.asarray(c.position)
    q = np.asarray(c.rotation)
    inverse = np.array([-q[0], -q[1], -q[2], q[3]])
    local = np.array([quat_rotate(inverse, p) for p in local])
    if shape == "sphere":
        return np.linalg.norm(local, axis=1) - 0.06
    if shape == "box":
        d = np.abs(local) - np.array([0.08, 0.03, 0.08])
        return np.linalg.norm(np.maximum(d, 0), axis=1) + np.minimum(d.max(axis=1), 0)
    seg = np.clip(local[:, 1], -0.05, 0.05)
    return np.linalg.norm(local - np.stack([np.zeros_like(seg), seg, np.zeros_like(seg)], 1), axis=1) - 0.04


@pytest.mark.parametrize("shape", ["sphere", "box", "capsule"])
def test_falling_sand_stays_out_of_a_solid(shape, backend):
    with sw.World(backend=backend, max_particles=1000, threads=1) as w:
        kwargs = {"sphere": {"radius": 0.06}, "box": {"half_extents": (0.08, 0.03, 0.08)},
                  "capsule": {"radius": 0.04, "half_height": 0.05, "rotation": (0, 0, 0.7071068, 0.7071068)}}[shape]
        c = w.add_collider(shape, position=(0.5, 0.3, 0.5), **kwargs)
        w.add_sand_box((0.46, 0.42, 0.46), (0.54, 0.5, 0.54))
        for _ in range(10):
            w.step(0.03)
            d = signed_distance(shape, c, w.positions.astype(float))
            assert d.min() > 0.2 * R, shape  # grain centres never inside the solid
        assert w.positions[:, 1].max() < 0.5  # they did fall onto it


def test_a_kinematic_box_pushes_sand(backend):
    with sw.World(backend=backend, max_particles=2000, threads=1) as w:
        w.add_sand_box((0.3, 0.0, 0.45), (0.5, 0.06, 0.55))
        x0 = w.positions[:, 0].mean()
        shovel = w.add_collider("box", (0.25, 0.05, 0.5), half_extents=(0.02, 0.05, 0.1), kinematic=True,
                                velocity=(0.5, 0, 0))
        w.step(0.2)
        x = w.positions
        assert shovel.position[0] == pytest.approx(0.35, abs=1e-3)
        assert x[:, 0].mean() > x0 + 0.01  # the pile was pushed along +x
        inside = (np.abs(x[:, 0] - shovel.position[0]) < 0.02 - R) & (np.abs(x[:, 2] - 0.5) < 0.1 - R) \
            & (x[:, 1] < 0.1 - R)
        assert not inside.any()


@pytest.mark.parametrize(
    "args, kwargs, code",
    [
        (("box",), {}, "SW_ERROR_INVALID_ARGUMENT"),  # no half_extents
        (("sphere",), {}, "SW_ERROR_INVALID_ARGUMENT"),  # no radius
        (("capsule",), {"radius": 0.05}, "SW_ERROR_INVALID_ARGUMENT"),  # no half_height
        (("box",), {"half_extents": (0.1, 0.1, 0.1), "radius": 0.1}, "SW_ERROR_INVALID_ARGUMENT"),
        (("sphere",), {"radius": 0.1, "normal": (0, 1, 0)}, "SW_ERROR_INVALID_ARGUMENT"),
        (("plane",), {"normal": (0, 1, 0), "rotation": (0, 0, 0, 1)}, "SW_ERROR_INVALID_ARGUMENT"),
        (("plane",), {"normal": (0, 0, 0)}, "SW_ERROR_INVALID_ARGUMENT"),
        (("plane",), {"normal": (0, math.nan, 0)}, "SW_ERROR_NOT_FINITE"),
        (("cone",), {}, "SW_ERROR_INVALID_ARGUMENT"),
        (("sphere",), {"radius": -0.1}, "SW_ERROR_OUT_OF_RANGE"),
        (("sphere",), {"radius": 0.0}, "SW_ERROR_OUT_OF_RANGE"),
        (("sphere",), {"radius": math.nan}, "SW_ERROR_NOT_FINITE"),
        (("box",), {"half_extents": (0.1, 0.0, 0.1)}, "SW_ERROR_OUT_OF_RANGE"),
        (("box",), {"half_extents": (0.1, 0.1)}, "SW_ERROR_INVALID_ARGUMENT"),
        (("capsule",), {"radius": 0.05, "half_height": -0.1}, "SW_ERROR_OUT_OF_RANGE"),
        (("sphere", (0.5, math.inf, 0.5)), {"radius": 0.1}, "SW_ERROR_NOT_FINITE"),
        (("sphere",), {"radius": 0.1, "rotation": (0, 0, 0, 0)}, "SW_ERROR_INVALID_ARGUMENT"),
        (("sphere",), {"radius": 0.1, "rotation": (0, math.nan, 0, 1)}, "SW_ERROR_NOT_FINITE"),
        (("sphere",), {"radius": 0.1, "kinematic": True, "velocity": (math.nan, 0, 0)}, "SW_ERROR_NOT_FINITE"),
    ],
)
def test_bad_colliders_are_refused(world, args, kwargs, code):
    world.add_sand_box((0.1, 0.1, 0.1), (0.2, 0.2, 0.2))
    with raises_sw(code):
        world.add_collider(*args, **kwargs)
    world.step(0.01, substeps=2)
    assert world.particle_count == 125


def test_wrong_types_raise_type_error(world):
    with pytest.raises(TypeError):
        world.add_collider(3, radius=0.1)
    with pytest.raises(TypeError):
        world.add_collider("sphere", radius="big")
    with pytest.raises(TypeError):
        world.add_collider("sphere", position=0.5, radius=0.1)


@pytest.mark.parametrize(
    "call",
    [
        lambda c: c.position,
        lambda c: c.rotation,
        lambda c: c.set_transform((0.1, 0.1, 0.1)),
        lambda c: c.set_velocity((0, 0, 0)),
        lambda c: c.destroy(),
    ],
)
def test_a_destroyed_collider_is_stale(world, call):
    c = world.add_collider("sphere", (0.5, 0.5, 0.5), radius=0.1, kinematic=True)
    other = world.add_collider("sphere", (0.2, 0.5, 0.5), radius=0.1)
    c.destroy()
    assert not c.valid and other.valid
    with raises_sw("SW_ERROR_STALE_ID"):
        call(c)
    again = world.add_collider("sphere", (0.5, 0.5, 0.5), radius=0.1, kinematic=True)
    assert again.valid and not c.valid
    with raises_sw("SW_ERROR_STALE_ID"):
        call(c)


def test_a_destroyed_collider_no_longer_holds_sand(backend):
    with sw.World(backend=backend, max_particles=1000, threads=1) as w:
        floor = w.add_collider("plane", position=(0, 0.3, 0))
        w.add_sand_box((0.45, 0.32, 0.45), (0.55, 0.36, 0.55))
        w.step(0.1)
        assert w.positions[:, 1].min() > 0.3
        floor.destroy()
        w.step(0.3)
        assert w.positions[:, 1].max() < 0.3  # fell through to the domain floor


def test_a_collider_keeps_its_world_alive_and_goes_stale_with_it(backend):
    w = sw.World(backend=backend, max_particles=100)
    c = w.add_collider("sphere", (0.5, 0.5, 0.5), radius=0.1)
    handle = w._handle
    del w
    gc.collect()
    assert c.valid and sw._core._world_is_valid(handle)
    c.world.close()
    assert not c.valid
    with raises_sw("SW_ERROR_STALE_ID"):
        c.position


def test_a_box_carrying_sand_reports_its_weight_and_torque(backend):
    # The box is the sand's only floor (the domain floor is 25 cm below); the block stands 3 cm off
    # the box's centre along x, so the weight's torque about the centre is (0, 0, -0.03 W).
    with sw.World(backend=backend, max_particles=1000, threads=1) as w:
        shelf = w.add_collider("box", (0.5, 0.25, 0.5), half_extents=(0.12, 0.02, 0.12))
        assert shelf.force == (0, 0, 0) and shelf.torque == (0, 0, 0)  # before any step
        n = w.add_sand_box((0.45, 0.275, 0.45), (0.61, 0.315, 0.55))
        for _ in range(15):
            w.step(1 / 60)
        x = w.positions.astype(float)
        assert (x[:, 1] > 0.27).all()  # all on the shelf
        weight = n * w.params["grain_mass"] * 9.81
        force, torque = shelf.force_and_torque()
        assert force == shelf.force and torque == shelf.torque
        assert force[1] == pytest.approx(-weight, rel=0.05)  # ON the box BY the sand: down
        assert abs(force[0]) < 0.05 * weight and abs(force[2]) < 0.05 * weight
        expected_tz = -((x[:, 0] - 0.5).sum()) * w.params["grain_mass"] * 9.81
        assert torque[2] == pytest.approx(expected_tz, abs=0.1 * abs(expected_tz))
        assert abs(torque[0]) < 0.1 * abs(expected_tz) and abs(torque[1]) < 0.1 * abs(expected_tz)
        shelf.destroy()
        with raises_sw("SW_ERROR_STALE_ID"):
            shelf.force
        with raises_sw("SW_ERROR_STALE_ID"):
            shelf.force_and_torque()


def test_a_box_swept_at_20_m_s_through_sand_leaves_no_grain_inside(backend):
    with sw.World(backend=backend, max_particles=2000, threads=1) as w:
        w.add_sand_box((0.2, 0.0, 0.4), (0.5, 0.06, 0.6))
        box = w.add_collider("box", (0.1, 0.08, 0.5), half_extents=(0.03, 0.06, 0.15), kinematic=True,
                             velocity=(20, 0, 0))
        for _ in range(12):  # 0.5 m
            w.step(1 / 480)
            local = np.abs(w.positions.astype(float) - np.asarray(box.position))
            assert not (local < [0.03, 0.06, 0.15]).all(axis=1).any()
        assert box.force[0] < 0  # the sand resists the sweep
