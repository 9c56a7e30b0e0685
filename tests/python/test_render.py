"""sandwater.render and sandwater.save_png: the picture's shape and type, that the same state gives
the same picture, that what is drawn follows the world (wet sand darker, water bluish, layers), that
a PNG written by save_png decodes (here, with zlib) to the same pixels, and that bad arguments raise
without changing the world. Renders are small: llvmpipe on two cores."""

import os
import struct
import zlib

import numpy as np
import pytest

import sandwater as sw
from swtest import raises_sw

W, H = 96, 64


def _gl_or_skip():
    """Skips (fails under SANDWATER_GL_REQUIRED=1) where no OpenGL 4.3 context can be made."""
    with sw.World(backend="cpu", max_particles=10) as w:
        try:
            sw.render(w, width=8, height=8)
        except sw.Error as e:
            if e.code != "SW_ERROR_BACKEND_UNAVAILABLE":
                raise
            if os.environ.get("SANDWATER_GL_REQUIRED") == "1":
                pytest.fail(f"SANDWATER_GL_REQUIRED=1 but: {e}")
            pytest.skip(f"no OpenGL context to render in: {e}")


@pytest.fixture(scope="module")
def gl():
    _gl_or_skip()


def scene(backend="cpu"):
    """A bed with a dry and a wet half, and a block of water above it."""
    w = sw.World(backend=backend, domain_max=(0.4, 0.3, 0.4), max_particles=20_000, threads=1)
    w.add_sand_box((0.04, 0.0, 0.1), (0.2, 0.04, 0.3))
    w.add_sand_box((0.2, 0.0, 0.1), (0.36, 0.04, 0.3), wetness=w.params["w_threshold"])
    w.add_water_box((0.15, 0.1, 0.15), (0.25, 0.16, 0.25))
    return w


TOP = {"eye": (0.2, 0.6, 0.2), "target": (0.2, 0.0, 0.2), "up": (0, 0, -1), "fov": 40}


def decode_png(path):
    """The pixels of an 8-bit RGBA PNG as an (H, W, 4) array: chunks, CRCs, zlib, filter 0 rows."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "PNG signature"
    at, idat, header = 8, b"", None
    while at < len(data):
        (length,) = struct.unpack(">I", data[at:at + 4])
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + length]
        (crc,) = struct.unpack(">I", data[at + 8 + length:at + 12 + length])
        assert crc == zlib.crc32(kind + body) & 0xFFFFFFFF, f"CRC of {kind!r}"
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    width, height, depth, colour, _, _, interlace = header
    assert (depth, colour, interlace) == (8, 6, 0), "8-bit RGBA, not interlaced"
    raw = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(height, 1 + width * 4)
    assert (raw[:, 0] == 0).all(), "filter type 0 on every row"
    return raw[:, 1:].reshape(height, width, 4)


def test_render_returns_an_rgba_uint8_array_of_the_asked_size(gl):
    with scene() as w:
        image = sw.render(w, width=W, height=H)
        assert image.shape == (H, W, 4)
        assert image.dtype == np.uint8
        assert image.flags.writeable, "the picture is the caller's own"
        assert (image[:, :, 3] == 255).all(), "opaque with the default background"
        default = sw.render(w)
        assert default.shape == (360, 640, 4), "640 x 360 unless told"


@pytest.mark.parametrize("backend", ["cpu", "gl"])
def test_the_same_state_gives_the_same_picture(gl, backend):
    try:
        w = scene(backend)
    except sw.Error as e:
        if e.code != "SW_ERROR_BACKEND_UNAVAILABLE" or os.environ.get("SANDWATER_GL_REQUIRED") == "1":
            raise
        pytest.skip(f"no {backend} world here: {e}")
    with w:
        a = sw.render(w, width=W, height=H)
        b = sw.render(w, width=W, height=H)
        np.testing.assert_array_equal(a, b)
        c = sw.render(w, TOP, width=W, height=H)
        np.testing.assert_array_equal(c, sw.render(w, camera=TOP, width=W, height=H))
        assert (a != c).any(), "another camera, another picture"


def test_what_is_drawn_follows_the_world(gl):
    with scene() as w:
        image = sw.render(w, TOP, width=W, height=H, layers=["sand", "ground"]).astype(int)
        # Seen from straight above with the image's x along the world's x: dry left, wet right.
        row = H // 2
        dry = image[row - 2:row + 3, int(W * 0.28) - 2:int(W * 0.28) + 3, :3].reshape(-1, 3).mean(0)
        wet = image[row - 2:row + 3, int(W * 0.72) - 2:int(W * 0.72) + 3, :3].reshape(-1, 3).mean(0)
        assert dry[0] > dry[1] > dry[2] and wet[0] > wet[1] > wet[2], "both brown"
        assert dry.sum() > wet.sum() + 60, "wet sand is darker"
        water = sw.render(w, TOP, width=W, height=H).astype(int)
        centre = water[row - 2:row + 3, W // 2 - 2:W // 2 + 3, :3].reshape(-1, 3).mean(0)
        assert centre[2] > centre[0] + 20, "the water over the bed's middle is bluish"
        background = sw.render(w, TOP, width=W, height=H, layers=[])
        assert (background == background[0, 0]).all(), "no layers: the background only"
        assert tuple(sw.render(w, TOP, width=8, height=8, layers=[], background=(0, 0, 0, 0))[0, 0]) == (0, 0, 0, 0)


def engine_matrices(camera, aspect, near=0.05, far=5.0, depth="minus_one_to_one"):
    """An engine's view and projection (4x4, rows first) for a look-at camera dict, written here from
    OpenGL's definitions, with clip z in the engine's depth convention."""
    eye, target = np.array(camera["eye"], float), np.array(camera["target"], float)
    back = eye - target
    back /= np.linalg.norm(back)
    right = np.cross(camera.get("up", (0, 1, 0)), back)
    right /= np.linalg.norm(right)
    up = np.cross(back, right)
    view = np.eye(4)
    view[0, :3], view[1, :3], view[2, :3] = right, up, back
    view[:3, 3] = -view[:3, :3] @ eye
    t = 1.0 / np.tan(np.radians(camera["fov"]) / 2)
    n, f = near, far
    a, b = {"minus_one_to_one": ((f + n) / (n - f), 2 * f * n / (n - f)),
            "zero_to_one": (f / (n - f), n * f / (n - f)),
            "reversed_z": (n / (f - n), n * f / (f - n))}[depth]
    projection = np.array([[t / aspect, 0, 0, 0], [0, t, 0, 0], [0, 0, a, b], [0, 0, -1, 0]])
    return view, projection


@pytest.mark.parametrize("depth", ["minus_one_to_one", "zero_to_one", "reversed_z"])
def test_an_engines_matrices_draw_what_its_look_at_camera_draws(gl, depth):
    with scene() as w:
        camera = {"eye": (0.2, 0.35, 0.75), "target": (0.2, 0.05, 0.2), "fov": 40}
        look_at = sw.render(w, camera, W, H).astype(int)
        view, projection = engine_matrices(camera, W / H, depth=depth)
        engine = sw.render(w, width=W, height=H, view=view, projection=projection, depth=depth).astype(int)
        difference = np.abs(engine - look_at).max(axis=2)
        # The same picture but for depth precision (other near and far planes) at edges and in the
        # occlusion: nearly every pixel within a few levels.
        assert (difference <= 3).mean() > 0.97, f"{(difference > 3).mean():.1%} of pixels differ"
        assert (engine != engine[0, 0]).any(), "the world is drawn"
        # A view the other way round (the camera turned 180 degrees about y) sees none of it.
        behind = np.diag([-1.0, 1.0, -1.0, 1.0]) @ view
        empty = sw.render(w, width=W, height=H, view=behind, projection=projection, depth=depth)
        assert (empty == empty[0, 0]).all(), "nothing in front of the camera: the background only"


def test_save_png_writes_a_file_that_decodes_to_the_same_pixels(gl, tmp_path):
    with scene() as w:
        image = sw.render(w, width=W, height=H)
    path = tmp_path / "frame.png"
    sw.save_png(image, path)
    np.testing.assert_array_equal(decode_png(path), image)
    sw.save_png(image, str(tmp_path / "as_str.png"))
    assert (tmp_path / "as_str.png").read_bytes() == path.read_bytes()


def test_save_png_refuses_what_is_not_an_image(tmp_path):
    with pytest.raises(TypeError):
        sw.save_png(np.zeros((4, 4, 4), dtype=np.float32), tmp_path / "x.png")
    with pytest.raises(ValueError):
        sw.save_png(np.zeros((4, 4), dtype=np.uint8), tmp_path / "x.png")
    assert not (tmp_path / "x.png").exists()


def test_the_auto_camera_frames_the_domain():
    with sw.World(backend="cpu", domain_max=(0.8, 0.4, 0.6), max_particles=10) as w:
        c = sw.auto_camera(w, 640, 360)
        assert set(c) == {"eye", "target", "up", "fov"}
        assert c["fov"] == pytest.approx(40.0)
        assert c["target"] == pytest.approx((0.4, 0.2, 0.3))
        assert c["eye"][1] > c["target"][1] and c["eye"][2] > c["target"][2], "above and in front"


def test_bad_arguments_raise_and_change_nothing():
    with scene() as w:
        before = (w.positions.copy(), w.wetness.copy(), w.stats()["particles"])
        with raises_sw("SW_ERROR_OUT_OF_RANGE", "swWorld_RenderImage"):
            sw.render(w, width=0, height=H)
        with raises_sw("SW_ERROR_OUT_OF_RANGE"):
            sw.render(w, width=W, height=8193)
        with raises_sw("SW_ERROR_INVALID_ARGUMENT"):
            sw.render(w, {"eye": (0.2, 0.2, 0.2), "target": (0.2, 0.2, 0.2)}, W, H)
        with raises_sw("SW_ERROR_OUT_OF_RANGE"):
            sw.render(w, {"eye": (0, 1, 2), "target": (0, 0, 0), "fov": 170}, W, H)
        with raises_sw("SW_ERROR_NOT_FINITE"):
            sw.render(w, {"eye": (float("nan"), 1, 2), "target": (0, 0, 0)}, W, H)
        with raises_sw("SW_ERROR_INVALID_ARGUMENT"):
            sw.render(w, {"eye": (0, 1, 0)}, W, H)
        with raises_sw("SW_ERROR_INVALID_ARGUMENT"):
            sw.render(w, width=W, height=H, layers=["sand", "clouds"])
        with raises_sw("SW_ERROR_INVALID_ARGUMENT"):
            sw.render(w, width=W, height=H, layers=1 << 7)
        with raises_sw("SW_ERROR_OUT_OF_RANGE"):
            sw.render(w, width=W, height=H, background=(0.5, 0.5, 2.0))
        with raises_sw("SW_ERROR_INVALID_ARGUMENT"):
            sw.render(w, width=W, height=H, light=(0, 0, 0))
        with pytest.raises(TypeError):
            sw.render(w, width=W, height=H, colour="red")
        with pytest.raises(TypeError):
            sw.render(w, (0, 1, 2), W, H)
        with pytest.raises(TypeError):
            sw.render(w, {"eye": (0, 1, 2), "target": (0, 0, 0), "zoom": 2}, W, H)
        with pytest.raises(TypeError):
            sw.render(w, width=1.5, height=H)
        view, projection = engine_matrices(TOP, W / H)
        with raises_sw("SW_ERROR_INVALID_ARGUMENT", "needs both"):
            sw.render(w, width=W, height=H, view=view)
        with raises_sw("SW_ERROR_INVALID_ARGUMENT", "not both"):
            sw.render(w, TOP, W, H, view=view, projection=projection)
        with raises_sw("SW_ERROR_INVALID_ARGUMENT", "depth"):
            sw.render(w, width=W, height=H, view=view, projection=projection, depth="sideways")
        with raises_sw("SW_ERROR_INVALID_ARGUMENT", "rigid"):
            sw.render(w, width=W, height=H, view=2.0 * view, projection=projection)
        with raises_sw("SW_ERROR_INVALID_ARGUMENT", "rows"):
            sw.render(w, width=W, height=H, view=view[:3], projection=projection)
        after = (w.positions, w.wetness, w.stats()["particles"])
        np.testing.assert_array_equal(after[0], before[0])
        np.testing.assert_array_equal(after[1], before[1])
        assert after[2] == before[2]
    with raises_sw("SW_ERROR_STALE_ID"):
        sw.render(w, width=W, height=H)
