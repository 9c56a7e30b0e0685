"""Shared fixtures for the Python API tests. Every scene is tiny: the whole run takes well under a
minute on two cores."""

import pytest

import sandwater as sw


@pytest.fixture
def world():
    """An empty 1 m cube world on the cpu backend, R = 0.01 m, room for 20k particles."""
    with sw.World(backend="cpu", max_particles=20_000, threads=1) as w:
        yield w


@pytest.fixture
def calm_world():
    """Like world, without gravity: particles at rest stay at rest."""
    with sw.World(backend="cpu", max_particles=20_000, threads=1, gravity=(0, 0, 0)) as w:
        yield w
