"""The capture tool's pictures of each paper scene against committed references.

Each C scene (build/release/samples) runs two frames headless with --capture at 160x90 on the cpu
backend (bitwise the same simulation on every machine), and its frames 0-2 are compared with
tests/render/references/<scene>_<frame>.png by a perceptual tolerance, not byte equality: GPU
drivers and Mesa versions round differently, but an unintended change of the look (colours, a
missing layer, a moved camera) moves far more pixels than that.

Regenerate the references after an intended change of the look:
    SANDWATER_UPDATE_REFERENCES=1 build/venv/bin/python -m pytest tests/python/test_captures.py
"""

import os
import pathlib
import shutil
import struct
import subprocess
import zlib

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SAMPLES = pathlib.Path(os.environ.get("SANDWATER_SAMPLES_DIR", ROOT / "build" / "release" / "samples"))
REFERENCES = ROOT / "tests" / "render" / "references"
SCENES = ["pile_of_sand", "wet_surface_sinks", "faucet_on_sand", "three_columns", "shovel", "water_on_sand_bed",
          "sandcastle"]
FRAMES = (0, 1, 2)
SIZE = "160x90"


def read_png(path):
    """Decodes the capture tool's PNG (8-bit RGBA, not interlaced, rows filtered none or up) to (H, W, 4) uint8."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert (depth, colour, interlace) == (8, 6, 0), "8-bit RGBA, not interlaced"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(height, width * 4 + 1)
    # The capture tool filters each row with "none" (0) or "up" (2) only; anything else is not its PNG.
    out = np.zeros((height, width * 4), dtype=np.int32)
    for y in range(height):
        kind, row = raw[y, 0], raw[y, 1:].astype(np.int32)
        assert kind in (0, 2), f"{path}: row filter {kind}, not one the capture tool writes"
        out[y] = row if kind == 0 or y == 0 else (row + out[y - 1]) & 255
    return out.astype(np.uint8).reshape(height, width, 4)


def luminance(image):
    rgb = image[..., :3].astype(np.float64) / 255.0
    return rgb @ np.array([0.2126, 0.7152, 0.0722])


def blur(a):
    """3x3 box blur, edges repeated: small shifts of an edge by a pixel count for little."""
    p = np.pad(a, 1, mode="edge")
    return sum(p[dy:dy + a.shape[0], dx:dx + a.shape[1]] for dy in range(3) for dx in range(3)) / 9.0


def ssim(a, b):
    """Global structural similarity of two luminance images (Wang et al. 2004, one window)."""
    c1, c2 = 0.01 ** 2, 0.03 ** 2
    ma, mb = a.mean(), b.mean()
    va, vb = a.var(), b.var()
    cov = ((a - ma) * (b - mb)).mean()
    return ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2))


def differences(image, reference):
    """(mean colour difference of the blurred images, share of pixels off by more than 1/8, SSIM)."""
    a, b = image[..., :3].astype(np.float64) / 255.0, reference[..., :3].astype(np.float64) / 255.0
    blurred = np.stack([np.abs(blur(a[..., k]) - blur(b[..., k])) for k in range(3)], axis=-1)
    off = (blurred.max(axis=-1) > 0.125).mean()
    return blurred.mean(), off, ssim(luminance(image), luminance(reference))


@pytest.fixture(scope="module")
def captures(tmp_path_factory):
    if not SAMPLES.is_dir():
        pytest.skip(f"the C scenes are not built at {SAMPLES} (make test builds them first)")
    return tmp_path_factory.mktemp("captures")


@pytest.mark.parametrize("scene", SCENES)
def test_a_scenes_first_frames_look_like_the_reference(scene, captures):
    out = captures / scene
    run = subprocess.run([str(SAMPLES / scene), "--frames", "2", "--threads", "1", "--backend", "cpu",
                          "--capture", str(out), "--size", SIZE, "--capture-every", "1", "--no-mp4"],
                         capture_output=True, text=True, timeout=600)
    if run.returncode != 0 and "BACKEND_UNAVAILABLE" in run.stderr and os.environ.get("SANDWATER_GL_REQUIRED") != "1":
        pytest.skip(f"no OpenGL to render with: {run.stderr.strip().splitlines()[-1]}")
    assert run.returncode == 0, run.stdout + run.stderr
    assert "capture       3 frames of 160x90" in run.stdout, run.stdout
    for frame in FRAMES:
        image = read_png(out / f"frame_{frame:04d}.png")
        assert image.shape == (90, 160, 4)
        reference_path = REFERENCES / f"{scene}_{frame}.png"
        if os.environ.get("SANDWATER_UPDATE_REFERENCES") == "1":
            REFERENCES.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(out / f"frame_{frame:04d}.png", reference_path)
            continue
        assert reference_path.exists(), f"no reference {reference_path}; see this file's docstring"
        mean, off, similarity = differences(image, read_png(reference_path))
        assert mean < 0.02 and off < 0.02 and similarity > 0.95, (
            f"{scene} frame {frame} differs from its reference: mean {mean:.4f} (< 0.02), "
            f"{off:.2%} of pixels off by > 1/8 (< 2%), SSIM {similarity:.3f} (> 0.95)")


def test_the_comparison_catches_a_change_of_the_look():
    """The tolerance is not so loose that a changed look passes: a shifted hue, a missing layer."""
    reference = read_png(REFERENCES / "faucet_on_sand_2.png")
    tinted = reference.copy()
    tinted[..., 2] = np.clip(tinted[..., 2].astype(int) + 60, 0, 255)  # bluer sand
    mean, off, _ = differences(tinted, reference)
    assert mean >= 0.02 or off >= 0.02
    background = np.broadcast_to(reference[0, 0], reference.shape).copy()  # everything but the sky gone
    mean, off, similarity = differences(background, reference)
    assert mean >= 0.02 or off >= 0.02 or similarity <= 0.95
