"""The gl backend's API as Python sees it: gl_buffer, backend and renderer in info and stats, the
gl_context choice, what backend="auto" picks and why, and the SANDWATER_BACKEND / SANDWATER_LIBEGL
environment variables (each in a child process, since the library reads them there)."""

import json
import os
import pathlib
import re
import subprocess
import sys

import pytest

import sandwater as sw
from swtest import raises_sw

BUFFERS = ["positions", "velocities", "angular_velocities", "wetness", "radius", "phase", "ids"]
SOFTWARE = re.compile(r"llvmpipe|softpipe|SWR")
MISSING_EGL = "/nonexistent/libsandwater-test-egl.so.1"

# A child process: creates World(**kwargs), prints its info and stats, or the error it raised.
CHILD = r"""
import json, sys
import sandwater as sw
kwargs = json.loads(sys.argv[1])
try:
    with sw.World(max_particles=200, **kwargs) as w:
        w.add_sand_box((0.4, 0.0, 0.4), (0.5, 0.05, 0.5))
        w.step(0.002)
        out = {"info": w.info, "stats": w.stats()}
except sw.Error as e:
    out = {"code": e.code, "message": str(e)}
print(json.dumps(out, default=list))
"""


def child_world(env_changes, **kwargs):
    """World(**kwargs) in a fresh process with env_changes applied (None removes a variable)."""
    env = dict(os.environ)
    env.pop("SANDWATER_BACKEND", None)  # the caller's shell must not decide these tests
    for name, value in env_changes.items():
        if value is None:
            env.pop(name, None)
        else:
            env[name] = value
    run = subprocess.run([sys.executable, "-c", CHILD, json.dumps(kwargs)], env=env, capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout.strip().splitlines()[-1])


def auto_reason(renderer):
    """The reason in "cpu, N threads (auto: REASON)", or None."""
    match = re.fullmatch(r"cpu, \d+ threads \(auto: (.+)\)", renderer)
    return match.group(1) if match else None


# ---------------------------------------------------------------- gl_buffer on cpu


@pytest.fixture
def cpu_world():
    """These tests are about the cpu backend by name (the `world` fixture runs over backends)."""
    with sw.World(backend="cpu", max_particles=20_000, threads=1) as w:
        yield w


@pytest.mark.parametrize("name", BUFFERS)
def test_a_cpu_world_has_no_gl_buffers_and_says_so(cpu_world, name):
    world = cpu_world
    world.add_sand_box((0.4, 0.0, 0.4), (0.5, 0.05, 0.5))
    before = world.positions.copy()
    with raises_sw("SW_ERROR_BACKEND_UNAVAILABLE", match="the cpu backend keeps no GL buffers") as info:
        world.gl_buffer(name)
    assert "swWorld_GetGLBuffer" in str(info.value), "the library's own message"
    assert (world.positions == before).all()
    world.step(0.002)  # still usable


def gl_world_or_skip(**kwargs):
    """A gl world, or a skip that says why there is none (a failure under SANDWATER_GL_REQUIRED=1)."""
    try:
        return sw.World(backend="gl", **kwargs)
    except sw.Error as error:
        if error.code != "SW_ERROR_BACKEND_UNAVAILABLE" or os.environ.get("SANDWATER_GL_REQUIRED") == "1":
            raise
        pytest.skip(f"no gl backend here: {error}")


def test_a_gl_world_names_its_gl_buffers_with_their_layout():
    with gl_world_or_skip(max_particles=2000) as w:
        n = w.add_sand_box((0.4, 0.0, 0.4), (0.5, 0.05, 0.5))
        w.step(0.002)
        layout = {name: w.gl_buffer(name) for name in BUFFERS}
        for name, view in layout.items():
            assert view["name"] > 0 and view["count"] == n, (name, view)
        assert (layout["positions"]["offset"], layout["positions"]["stride"]) == (0, 16)
        assert layout["radius"]["name"] == layout["positions"]["name"], "radius is the positions' w"
        assert (layout["radius"]["offset"], layout["radius"]["stride"]) == (12, 16)
        assert layout["wetness"]["name"] == layout["velocities"]["name"], "wetness is the velocities' w"
        assert (layout["wetness"]["offset"], layout["wetness"]["stride"]) == (12, 16)
        assert layout["phase"]["name"] == layout["ids"]["name"]
        assert (layout["phase"]["offset"], layout["phase"]["stride"]) == (0, 8)
        assert (layout["ids"]["offset"], layout["ids"]["stride"]) == (4, 8)
        assert w.stats()["backend"] == "gl" and w.stats()["renderer"] == w.info["renderer"]


def test_gl_buffer_refuses_unknown_names_and_non_strings(world):
    with raises_sw("SW_ERROR_INVALID_ARGUMENT", match="unknown buffer 'pressure'") as info:
        world.gl_buffer("pressure")
    for name in BUFFERS:
        assert f"'{name}'" in str(info.value), "the message lists every buffer name"
    with pytest.raises(TypeError):
        world.gl_buffer(1)
    world.close()
    with raises_sw("SW_ERROR_STALE_ID"):
        world.gl_buffer("positions")


# ---------------------------------------------------------------- backend and renderer


def test_info_and_stats_carry_backend_and_renderer(cpu_world):
    world = cpu_world
    info, stats = world.info, world.stats()
    assert info["backend"] == stats["backend"] == "cpu"
    assert info["renderer"] == stats["renderer"]
    # Asked for cpu by name: no auto reason, and the thread count of the world.
    assert info["renderer"] == f"cpu, {info['threads']} threads"
    world.add_sand_box((0.4, 0.0, 0.4), (0.5, 0.05, 0.5))
    world.step(0.002)
    assert world.stats()["backend"] == "cpu" and world.stats()["renderer"] == info["renderer"]


def test_auto_says_why_it_picked_what_it_did(monkeypatch):
    monkeypatch.delenv("SANDWATER_BACKEND", raising=False)
    with sw.World(backend="auto", max_particles=100) as w:
        info, stats = w.info, w.stats()
    assert info["backend"] in ("cpu", "gl")
    assert stats["backend"] == info["backend"] and stats["renderer"] == info["renderer"]
    if info["backend"] == "gl":
        assert info["renderer"] and not SOFTWARE.search(info["renderer"]), "auto takes gl on hardware only"
        return
    reason = auto_reason(info["renderer"])
    assert reason, f"a cpu world by auto says why: {info['renderer']!r}"
    if reason.startswith("the only OpenGL is "):
        assert SOFTWARE.search(reason) and reason.endswith(", a software rasteriser"), reason


def test_auto_prefers_cpu_over_a_software_rasteriser():
    # Mesa forced to llvmpipe (on this project's machines the only GL there is anyway).
    env = {"LIBGL_ALWAYS_SOFTWARE": "1"}
    mesa = pathlib.Path("/usr/share/glvnd/egl_vendor.d/50_mesa.json")
    if mesa.exists():
        env["__EGL_VENDOR_LIBRARY_FILENAMES"] = str(mesa)
    out = child_world(env)
    assert "info" in out, out
    info = out["info"]
    assert info["backend"] == "cpu", f"auto must not run on a software rasteriser: {info['renderer']!r}"
    reason = auto_reason(info["renderer"])
    assert reason, info["renderer"]
    if reason.startswith("no headless OpenGL"):
        pytest.skip(f"no OpenGL here at all, so no software rasteriser to refuse: {reason}")
    assert re.fullmatch(r"the only OpenGL is .*(llvmpipe|softpipe|SWR).*, a software rasteriser", reason), reason


# ---------------------------------------------------------------- SANDWATER_BACKEND


def test_sandwater_backend_cpu_overrides_auto_without_a_probe():
    out = child_world({"SANDWATER_BACKEND": "cpu"})
    info = out["info"]
    assert info["backend"] == "cpu"
    assert info["renderer"] == f"cpu, {info['threads']} threads", "chosen by the variable, not by auto"
    assert out["stats"]["backend"] == "cpu" and out["stats"]["sand"] > 0


def test_sandwater_backend_gl_asks_for_the_gl_backend():
    out = child_world({"SANDWATER_BACKEND": "gl"})
    # Where EGL gives no OpenGL 4.3 context the gl backend refuses with its own reason (not a
    # complaint about the variable); wherever GL exists (CI: llvmpipe) it must be a gl world.
    if "code" in out:
        assert os.environ.get("SANDWATER_GL_REQUIRED") != "1", out
        assert out["code"] == "SW_ERROR_BACKEND_UNAVAILABLE", out
        assert "SANDWATER_BACKEND" not in out["message"], out
        assert out["message"].startswith("swCreateWorld: "), out
    else:
        assert out["info"]["backend"] == "gl" and out["stats"]["backend"] == "gl"
        assert out["info"]["renderer"] and "(auto:" not in out["info"]["renderer"]


def test_sandwater_backend_auto_is_the_default_rule():
    out = child_world({"SANDWATER_BACKEND": "auto"})
    info = out["info"]
    assert info["backend"] in ("cpu", "gl")
    if info["backend"] == "cpu":
        assert auto_reason(info["renderer"]), info["renderer"]


@pytest.mark.parametrize("value", ["vulkan", "CPU", "cpu "])
def test_a_bad_sandwater_backend_is_refused_by_name(value):
    out = child_world({"SANDWATER_BACKEND": value})
    assert out.get("code") == "SW_ERROR_INVALID_ARGUMENT", out
    assert f"SANDWATER_BACKEND='{value}' is not cpu, gl or auto" in out["message"], out


def test_sandwater_backend_overrides_only_auto():
    out = child_world({"SANDWATER_BACKEND": "gl"}, backend="cpu")
    assert out["info"]["backend"] == "cpu", "a backend asked for by name is kept"
    out = child_world({"SANDWATER_BACKEND": "vulkan"}, backend="cpu")
    assert out["info"]["backend"] == "cpu", "the variable is read only for auto"
    out = child_world({"SANDWATER_BACKEND": ""})
    assert out["info"]["backend"] in ("cpu", "gl"), "an empty value is no value"


# ---------------------------------------------------------------- without libEGL


def test_without_libegl_cpu_works_and_auto_says_why():
    env = {"SANDWATER_LIBEGL": MISSING_EGL}  # the library then finds no libEGL at all
    out = child_world(env, backend="cpu")
    assert out["info"]["backend"] == "cpu" and out["stats"]["sand"] > 0
    out = child_world(env)
    assert out["info"]["backend"] == "cpu"
    assert auto_reason(out["info"]["renderer"]) == f"no headless OpenGL context: {MISSING_EGL} not found", out
    out = child_world(env, backend="gl")
    assert out.get("code") == "SW_ERROR_BACKEND_UNAVAILABLE", out


# ---------------------------------------------------------------- gl_context


def test_gl_context_choices_are_checked_by_name():
    for choice in ("own", "current"):
        with sw.World(backend="cpu", max_particles=10, gl_context=choice) as w:  # no GL on cpu
            assert w.info["backend"] == "cpu"
    with raises_sw("SW_ERROR_INVALID_ARGUMENT", match="unknown gl_context 'shared'; choose one of 'own', 'current'"):
        sw.World(backend="cpu", max_particles=10, gl_context="shared")
    with pytest.raises(TypeError):
        sw.World(backend="cpu", max_particles=10, gl_context=1)


def test_gl_get_proc_address_is_an_address():
    with sw.World(backend="cpu", max_particles=10, gl_context="current", gl_get_proc_address=0) as w:
        assert w.info["backend"] == "cpu"
    with raises_sw("SW_ERROR_OUT_OF_RANGE", match="gl_get_proc_address"):
        sw.World(backend="cpu", max_particles=10, gl_get_proc_address=-1)
    with pytest.raises(TypeError):
        sw.World(backend="cpu", max_particles=10, gl_get_proc_address="eglGetProcAddress")
    with pytest.raises(TypeError):
        sw.World(backend="cpu", max_particles=10, gl_get_proc_address=1.5)
