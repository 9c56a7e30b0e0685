"""Type stub for sandwater (the native module sandwater._core, re-exported)."""

import os
from types import TracebackType
from typing import Any, Dict, Optional, Sequence, Tuple, Type, TypedDict, Union

import numpy as np
import numpy.typing as npt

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

__version__: str
version: str
version_info: Tuple[int, int, int]

FLUID: int
SAND: int
FLAG_PARTICLE_CAPACITY: int
FLAG_EMITTER_SATURATED: int
FLAG_SPEED_CLAMPED: int
FLAG_CONTACT_CAPACITY: int
FLAG_CROWDED_CELL: int
FLAG_NON_FINITE: int
PASSES: Tuple[str, ...]

_Vec3 = Union[Sequence[float], npt.NDArray[np.floating[Any]]]
_Quat = Union[Sequence[float], npt.NDArray[np.floating[Any]]]
_ArrayLike = npt.ArrayLike

class Error(ValueError):
    """A call that sandwater refused; .code is the C API result name, e.g. 'SW_ERROR_INVALID_BOX'."""

    code: Optional[str]
    result: Optional[int]

class _ParamInfo(TypedDict):
    unit: str
    description: str
    min: float
    max: float

def param_info() -> Dict[str, _ParamInfo]:
    """Every model parameter by name, with unit, description and allowed range."""

def default_params(particle_radius: float = 0.01) -> Dict[str, float]:
    """The default model parameters for a world of this particle radius (metres)."""

class Emitter:
    """A faucet pouring water; made by World.add_faucet."""

    @property
    def world(self) -> World: ...
    @property
    def valid(self) -> bool: ...
    def enable(self) -> None: ...
    def disable(self) -> None: ...
    enabled: bool
    def move(self, position: _Vec3, direction: Optional[_Vec3] = None) -> None:
        """Moves the nozzle; direction None keeps the current one."""
    def set_rate(self, speed: float, rate: float) -> None:
        """speed in m/s (> 0), rate in fluid particles per second (>= 0)."""
    @property
    def emitted(self) -> int:
        """Fluid particles emitted in all."""
    @property
    def position(self) -> Tuple[float, float, float]: ...
    @property
    def direction(self) -> Tuple[float, float, float]: ...
    @property
    def speed(self) -> float: ...
    @property
    def radius(self) -> float: ...
    @property
    def rate(self) -> float: ...
    def destroy(self) -> None:
        """Removes the faucet; later calls on it raise Error (SW_ERROR_STALE_ID)."""

class Collider:
    """A solid obstacle (plane, box, sphere, capsule), static or kinematic."""

    @property
    def world(self) -> World: ...
    @property
    def valid(self) -> bool: ...
    @property
    def shape(self) -> str: ...
    @property
    def kinematic(self) -> bool: ...
    @property
    def position(self) -> Tuple[float, float, float]: ...
    @property
    def rotation(self) -> Tuple[float, float, float, float]:
        """Unit quaternion (x, y, z, w)."""
    @property
    def normal(self) -> Tuple[float, float, float]:
        """rotation applied to +y: a plane's normal."""
    @property
    def velocity(self) -> Tuple[float, float, float]: ...
    @property
    def angular_velocity(self) -> Tuple[float, float, float]: ...
    @property
    def force(self) -> Tuple[float, float, float]:
        """The force ON the collider BY the particles, N, averaged over the last step (resting sand
        gives its weight); zero before the first step."""
    @property
    def torque(self) -> Tuple[float, float, float]:
        """The particles' torque on the collider about its position, N m, averaged over the last step."""
    def force_and_torque(self) -> Tuple[Tuple[float, float, float], Tuple[float, float, float]]:
        """(force, torque), as the two properties give them."""
    def set_transform(
        self, position: _Vec3, rotation: Optional[_Quat] = None, normal: Optional[_Vec3] = None
    ) -> None:
        """Teleports the collider; rotation and normal None keep the current rotation."""
    def set_velocity(self, velocity: _Vec3, angular_velocity: _Vec3 = (0.0, 0.0, 0.0)) -> None:
        """Velocities of a kinematic collider: m/s, and rad/s about its position."""
    def destroy(self) -> None: ...

class _GLBuffer(TypedDict):
    name: int
    offset: int
    count: int
    stride: int

class World:
    """A simulation world: sand grains (DEM) and water (SPH), in SI units."""

    def __init__(
        self,
        backend: str = "auto",
        particle_radius: float = 0.01,
        domain_min: _Vec3 = (0.0, 0.0, 0.0),
        domain_max: _Vec3 = (1.0, 1.0, 1.0),
        gravity: _Vec3 = (0.0, -9.81, 0.0),
        max_particles: int = 200000,
        threads: Optional[int] = None,
        seed: int = 0,
        model: Optional[str] = None,
        max_contacts: int = 16,
        gl_context: str = "own",
        gl_get_proc_address: Optional[int] = None,
        **model_params: float,
    ) -> None:
        """backend: "auto", "cpu" or "gl"; model: None (the library's validated default), "static"
        (static friction, rolling resistance and capillary cohesion: sand holds a shape) or "paper"
        (the paper's equations only); info["model"] names the one in force. max_contacts: contact
        history slots per grain for the static model on gl (the cpu keeps every contact), 1..64; a
        grain with more contacts raises FLAG_CONTACT_CAPACITY on either backend. gl_context (gl backend): "own" (a headless EGL context of the
        library's, made current for each call and the caller's put back) or "current" (the caller's
        context, current on the calling thread at creation and at every later call).
        gl_get_proc_address: with "current", the address of a C function void* (*)(const char*)
        that resolves GL entry points (e.g. ctypes.cast(f, ctypes.c_void_p).value); None uses
        eglGetProcAddress. model_params: any parameter of param_info() by name, over
        default_params(particle_radius)."""
    def close(self) -> None:
        """Destroys the world now; later calls on it raise Error."""
    @property
    def closed(self) -> bool: ...
    def __enter__(self) -> World: ...
    def __exit__(
        self,
        exc_type: Optional[Type[BaseException]],
        exc: Optional[BaseException],
        tb: Optional[TracebackType],
    ) -> None: ...
    @property
    def info(self) -> Dict[str, Any]:
        """Fixed facts: backend ("cpu" or "gl"), renderer (gl: GL_RENDERER; cpu: "cpu, N threads", and
        the reason when backend="auto" chose cpu), model ("paper" or "static"), particle_radius, h,
        masses, domain, grid_cells, memory."""
    @property
    def params(self) -> Dict[str, float]:
        """Every model parameter in force, plus the derived h, R, grain_mass, fluid_mass, grain_volume."""
    def set_params(self, **model_params: float) -> None:
        """Changes parameters between steps; all are validated first and on error nothing changes."""
    @property
    def particle_count(self) -> int: ...
    def add_sand_box(
        self,
        lo: _Vec3,
        hi: _Vec3,
        wetness: float = 0.0,
        velocity: _Vec3 = (0.0, 0.0, 0.0),
        packing: str = "random",
    ) -> int:
        """Grains filling [lo, hi], as many as a lattice of spacing 2R holds; returns how many.
        packing "random" (default): a seeded random packing, no rows or columns; "lattice": the
        simple cubic lattice itself. Refused whole if they do not fit."""
    def add_water_box(self, lo: _Vec3, hi: _Vec3, velocity: _Vec3 = (0.0, 0.0, 0.0)) -> int:
        """Fluid particles on a lattice of spacing R filling [lo, hi]; returns how many."""
    def add_particles(
        self,
        positions: _ArrayLike,
        velocities: Optional[_ArrayLike] = None,
        phase: Union[int, str] = ...,
        wetness: Optional[Union[_ArrayLike, float]] = None,
    ) -> int:
        """positions and velocities (N, 3), wetness (N,) or one value; phase FLUID or SAND."""
    def add_faucet(
        self,
        position: _Vec3,
        direction: _Vec3,
        speed: float,
        radius: float,
        rate: float,
        enabled: bool = True,
    ) -> Emitter:
        """A nozzle of radius m at position pouring along direction at speed m/s, rate particles/s."""
    def add_collider(
        self,
        shape: str,
        position: _Vec3 = (0.0, 0.0, 0.0),
        rotation: Optional[_Quat] = None,
        half_extents: Optional[_Vec3] = None,
        radius: Optional[float] = None,
        half_height: Optional[float] = None,
        normal: Optional[_Vec3] = None,
        kinematic: bool = False,
        velocity: _Vec3 = (0.0, 0.0, 0.0),
        angular_velocity: _Vec3 = (0.0, 0.0, 0.0),
    ) -> Collider:
        """shape "plane" (normal or rotation; solid below), "box" (half_extents), "sphere" (radius)
        or "capsule" (radius, half_height along local y). rotation defaults to (0, 0, 0, 1)."""
    def step(self, dt: float, substeps: Optional[int] = None) -> None:
        """Advances dt seconds (0 < dt <= 1), in stable automatic substeps unless given. Releases
        the GIL."""
    def stats(self) -> Dict[str, Any]:
        """Counts per phase (fluid, sand, dry, wet, overwet), water (water_total, water_in_sand,
        water_emitted, water_added), time, substeps, last_substeps, substep_dt, max_speed, flags,
        flag_names, step_ms and pass_ms {pass: ms}, backend and renderer (as in info)."""
    def clear_flags(self) -> None: ...
    def save(self, path: Union[str, os.PathLike[str]]) -> None:
        """Writes the whole world (particles with their water, spins and contact history, faucets,
        colliders, time, counters, flags, parameters, seed) to a snapshot file, replaced whole.
        World.load continues it bit for bit on the same backend."""
    def to_bytes(self) -> bytes:
        """The whole world as a snapshot's bytes (as save writes them)."""
    @staticmethod
    def load(path: Union[str, os.PathLike[str]], backend: Optional[str] = None, threads: Optional[int] = None) -> World:
        """A new world from a snapshot file. backend ("cpu", "gl", "auto") and threads default to
        the saved world's. A damaged, truncated, foreign or newer file raises Error
        (SW_ERROR_INVALID_SNAPSHOT); a file that cannot be read, Error (SW_ERROR_IO)."""
    @staticmethod
    def from_bytes(data: bytes, backend: Optional[str] = None, threads: Optional[int] = None) -> World:
        """A new world from a snapshot's bytes (to_bytes)."""
    @property
    def faucets(self) -> list[Emitter]:
        """The live faucets in the order they were made (a loaded world's: the saved world's)."""
    @property
    def colliders(self) -> list[Collider]:
        """The live colliders in the order they were made."""
    def gl_buffer(self, name: str) -> _GLBuffer:
        """The GL buffer that holds a particle array now (name as the array properties:
        "positions", "velocities", "angular_velocities", "wetness", "radius", "phase", "ids"):
        name (a buffer object of the world's context), offset (bytes to particle 0), count
        (particles) and stride (bytes: 16 for the vec4 arrays, 4 for the others; phase is a uint32
        per particle on the GPU). Valid until the next step or add. The gl backend only: on cpu it
        raises Error with code SW_ERROR_BACKEND_UNAVAILABLE."""
    @property
    def positions(self) -> npt.NDArray[np.float32]:
        """(N, 3) metres; a read-only copy."""
    @property
    def velocities(self) -> npt.NDArray[np.float32]:
        """(N, 3) m/s; a read-only copy."""
    @property
    def angular_velocities(self) -> npt.NDArray[np.float32]:
        """(N, 3) rad/s; zero under model "paper"; a read-only copy."""
    @property
    def wetness(self) -> npt.NDArray[np.float32]:
        """(N,) grain wetness, or the water a fluid particle carries; a read-only copy."""
    @property
    def radius(self) -> npt.NDArray[np.float32]:
        """(N,) metres; a read-only copy."""
    @property
    def phase(self) -> npt.NDArray[np.uint8]:
        """(N,) FLUID or SAND; a read-only copy."""
    @property
    def ids(self) -> npt.NDArray[np.uint32]:
        """(N,) stable particle ids (order changes between steps); a read-only copy."""

class _Camera(TypedDict):
    eye: Tuple[float, float, float]
    target: Tuple[float, float, float]
    up: Tuple[float, float, float]
    fov: float

def render(
    world: World,
    camera: Optional[Dict[str, Any]] = None,
    width: int = 640,
    height: int = 360,
    *,
    light: _Vec3 = (0.4, 1.0, 0.6),
    background: Sequence[float] = (0.60, 0.66, 0.72, 1.0),
    layers: Union[int, Sequence[str]] = ("sand", "water", "ground", "colliders", "ssao"),
) -> npt.NDArray[np.uint8]:
    """A picture of the world, headless: an (height, width, 4) uint8 array of sRGB-encoded RGBA,
    top row first. Sand as lit spheres shaded by wetness (dry light brown, wet brown, overwet dark
    brown) with ambient occlusion, water as a smooth surface, the domain floor as a checker, and the
    colliders. camera: None frames the whole domain (see auto_camera), or a dict with eye and target
    (metres), up (default (0, 1, 0)) and fov (vertical, degrees, in (1, 170); default 40). light:
    the direction towards the light; background: linear RGBA (or RGB) in [0, 1]; layers: names from
    sand, water, ground, colliders, ssao (or "all"), or the C API's swRenderLayer bits. width and
    height in [1, 8192]. A gl world draws from its own GL buffers in its context; any other world is
    drawn in a headless EGL context of the library's. The same state gives the same picture. Bad
    arguments raise Error (unknown option names TypeError); the world is never changed. Releases
    the GIL."""

def auto_camera(world: World, width: int = 640, height: int = 360) -> _Camera:
    """The camera render() uses when camera is None, for a picture of this size: above and in front
    of the domain's centre (towards +z), looking at it, fov 40, framing the whole domain box."""

def save_png(image: npt.ArrayLike, path: Union[str, "os.PathLike[str]"]) -> None:
    """Writes an (H, W, 4) RGBA (or (H, W, 3) RGB) uint8 image, top row first, as an 8-bit PNG."""
