"""Shared fixtures for the Python API tests. Every scene is tiny: the whole run takes well under a
minute on two cores per backend.

Backends: every test that makes a world takes the `backend` fixture, so it runs once per backend in
swtest.backends() (as Warp's tests run over devices), with ids [cpu] and [gl]; `pytest -m gl` (or
`-k gl`) selects the gl runs, `-m "not gl"` the others, and SANDWATER_TEST_BACKENDS=cpu leaves gl
out altogether. Where a gl world cannot be made (SW_ERROR_BACKEND_UNAVAILABLE) the gl runs skip
with the library's message, or fail if SANDWATER_GL_REQUIRED=1. A test that is about one backend
only does not take the fixture and says why.
"""

import pytest

import sandwater as sw
import swtest


def pytest_configure(config):
    for name in swtest.ALL_BACKENDS:
        config.addinivalue_line("markers", f"{name}: the run of a test on the {name} backend")


def pytest_collection_modifyitems(items):
    # Each backend run carries its backend's marker, so that -m selects by backend exactly (-k gl
    # would also pick any test whose name merely contains "gl").
    for item in items:
        callspec = getattr(item, "callspec", None)
        if callspec is not None and "backend" in callspec.params:
            item.add_marker(getattr(pytest.mark, callspec.params["backend"]))


@pytest.fixture(params=swtest.backends())
def backend(request):
    """The backend name to pass as World(backend=...): each test that takes it runs on each backend."""
    swtest.require_backend(request.param)
    return request.param


@pytest.fixture
def world(backend):
    """An empty 1 m cube world, R = 0.01 m, room for 20k particles (threads applies to cpu only)."""
    with sw.World(backend=backend, max_particles=20_000, threads=1) as w:
        yield w


@pytest.fixture
def calm_world(backend):
    """Like world, without gravity: particles at rest stay at rest."""
    with sw.World(backend=backend, max_particles=20_000, threads=1, gravity=(0, 0, 0)) as w:
        yield w


def pytest_terminal_summary(terminalreporter):
    # One line per backend that could not run, instead of a skip reason per test.
    for name, why in swtest.unavailable_backends().items():
        if swtest.backend_required(name):
            terminalreporter.write_line(f"{name} backend required but unavailable, its runs failed: {why}", red=True)
            continue
        skipped = sum(1 for report in terminalreporter.stats.get("skipped", []) if name in report.keywords)
        terminalreporter.write_line(f"{name} backend unavailable here, {skipped} of its runs skipped: {why}",
                                    yellow=True)
