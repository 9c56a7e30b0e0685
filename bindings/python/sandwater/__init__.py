"""sandwater: real-time sand-water simulation (SPH water soaking into DEM sand).

    import sandwater as sw
    with sw.World(particle_radius=0.01, max_particles=20_000) as w:
        w.add_collider("plane", normal=(0, 1, 0))
        w.add_sand_box((0.3, 0.0, 0.3), (0.7, 0.2, 0.7))
        faucet = w.add_faucet((0.5, 0.6, 0.5), (0, -1, 0), speed=1.0, radius=0.03, rate=2000)
        for frame in range(60):
            w.step(1 / 60)
        print(w.stats()["wet"], w.wetness.max())
        sw.save_png(sw.render(w, width=640, height=360), "faucet.png")

Everything here comes from the native module ``sandwater._core``, which is written over the public
C API only. Bad arguments raise :class:`Error` (a ``ValueError``) with the library's message and
``.code``; wrong types raise ``TypeError``. Arrays returned by the world are read-only copies.
"""

from ._core import (
    FLAG_CONTACT_CAPACITY,
    FLAG_CROWDED_CELL,
    FLAG_NON_FINITE,
    FLAG_EMITTER_SATURATED,
    FLAG_PARTICLE_CAPACITY,
    FLAG_SPEED_CLAMPED,
    FLUID,
    PASSES,
    SAND,
    Collider,
    Emitter,
    Error,
    World,
    default_params,
    auto_camera,
    param_info,
    render,
    version,
    version_info,
)
from ._png import save_png

__version__ = version

__all__ = [
    "FLAG_CONTACT_CAPACITY",
    "FLAG_CROWDED_CELL",
    "FLAG_NON_FINITE",
    "FLAG_EMITTER_SATURATED",
    "FLAG_PARTICLE_CAPACITY",
    "FLAG_SPEED_CLAMPED",
    "FLUID",
    "PASSES",
    "SAND",
    "Collider",
    "Emitter",
    "Error",
    "World",
    "auto_camera",
    "default_params",
    "param_info",
    "render",
    "save_png",
    "version",
    "version_info",
]
