"""Helpers for the Python API tests."""

import contextlib

import numpy as np
import pytest

import sandwater as sw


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
