"""Helpers for the Python API tests."""

import contextlib
import os

import numpy as np
import pytest

import sandwater as sw

# Every backend the suites run on, in order. To add one: name it here (the library must accept it
# as World(backend=...)); conftest.py's `backend` fixture then runs every world-making test on it.
ALL_BACKENDS = ("cpu", "gl")


def backends():
    """The backends to test: ALL_BACKENDS, or those that SANDWATER_TEST_BACKENDS (a comma list,
    e.g. "cpu") names."""
    chosen = os.environ.get("SANDWATER_TEST_BACKENDS", "").strip()
    if not chosen:
        return ALL_BACKENDS
    names = tuple(name.strip() for name in chosen.split(",") if name.strip())
    unknown = set(names) - set(ALL_BACKENDS)
    if unknown:
        raise pytest.UsageError(f"SANDWATER_TEST_BACKENDS names unknown backends {sorted(unknown)}; "
                                f"known: {', '.join(ALL_BACKENDS)}")
    return names


def backend_required(name):
    """cpu, the reference, is always required; gl where SANDWATER_GL_REQUIRED=1 (CI: it has llvmpipe)."""
    return name == "cpu" or (name == "gl" and os.environ.get("SANDWATER_GL_REQUIRED") == "1")


_probed = {}  # backend name -> None (it runs here) or the library's message


def backend_unavailable(name):
    """None if a world can be made on the backend here, else the library's message (asked once per
    run). Only SW_ERROR_BACKEND_UNAVAILABLE counts as "not here": other errors are left for the
    tests to hit."""
    if name not in _probed:
        _probed[name] = None
        try:
            sw.World(backend=name, max_particles=16).close()
        except sw.Error as error:
            if error.code == "SW_ERROR_BACKEND_UNAVAILABLE":
                _probed[name] = str(error)
    return _probed[name]


def unavailable_backends():
    """{name: message} of the backends found unavailable so far in this run."""
    return {name: why for name, why in _probed.items() if why is not None}


def require_backend(name):
    """Skips the calling test where the backend cannot run here, with the library's reason; fails
    instead where the backend is required."""
    why = backend_unavailable(name)
    if why is None:
        return
    if backend_required(name):
        pytest.fail(f"the {name} backend is required (SANDWATER_GL_REQUIRED=1) but unavailable: {why}",
                    pytrace=False)
    pytest.skip(f"the {name} backend is unavailable: {why}")


@contextlib.contextmanager
def raises_sw(code, match=None):
    """Expects sandwater.Error with this C result name, and a non-empty library message."""
    with pytest.raises(sw.Error) as info:
        yield info
    error = info.value
    assert error.code == code, f"expected {code}, got {error.code}: {error}"
    assert isinstance(error, ValueError)
    assert str(error), "the error carries the library's message"
    if match is not None:
        assert match in str(error), f"{match!r} not in {str(error)!r}"


def lattice_count(lo, hi, spacing):
    """Sites of the lattice swBoxDef documents: half a spacing inside lo, centres inside [lo, hi]."""
    n = 1
    for a, b in zip(lo, hi):
        n *= int(np.floor((b - a) / spacing - 0.5 + 1e-6)) + 1
    return n


def by_id(w, values):
    """values (per particle, in buffer order) re-ordered by particle id."""
    return values[np.argsort(w.ids, kind="stable")]


def snapshot(w):
    """Everything a caller can read, for 'nothing changed' checks."""
    s = w.stats()
    return {
        "count": w.particle_count,
        "fluid": s["fluid"],
        "sand": s["sand"],
        "water_total": s["water_total"],
        "water_added": s["water_added"],
        "ids": by_id(w, w.ids).tolist(),
        "positions": by_id(w, w.positions).tolist(),
        "wetness": by_id(w, w.wetness).tolist(),
        "params": w.params,
    }
