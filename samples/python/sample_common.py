"""Shared helpers of the Python sample scenes, mirroring samples/c/sample_common.h: options, a world
from them, per-frame stats lines, a summary, and a few measurements on the particle arrays.

Every sample takes:
  --frames N    frames to simulate (each 1/60 s unless --dt)
  --threads N   worker threads (0 = all cores, the default)
  --full        the paper's particle counts (slow on a small machine)
  --every N     print every Nth frame (default 1)
  --dt S        frame length in seconds (default 1/60)
  --backend B   auto, cpu or gl
  --model M     granular model: default (the library's), paper or static
A scene may add options of its own (parse's extra). A sample exits 1 if a number goes non-finite or water is not conserved (an API error raises).
"""

import argparse
import math
import time
from dataclasses import dataclass

import numpy as np

import sandwater as sw

WATER_TOLERANCE = 1e-4  # relative; the C samples use the same


MODELS = ("default", "paper", "static")


def parse(argv, about, default_frames, extra=None):
    """The common options; extra(parser) (may be None) adds the scene's own. options.frames_given
    says whether --frames was on the command line."""
    parser = argparse.ArgumentParser(description=about)
    parser.add_argument("--frames", type=int, default=None, help=f"frames to simulate (default {default_frames})")
    parser.add_argument("--threads", type=int, default=0, help="worker threads, 0 = all cores (default 0)")
    parser.add_argument("--full", action="store_true", help="the paper's particle counts (slow on a small machine)")
    parser.add_argument("--every", type=int, default=1, help="print every Nth frame (default 1)")
    parser.add_argument("--dt", type=float, default=1 / 60, help="frame length in seconds (default 1/60)")
    parser.add_argument("--backend", choices=("auto", "cpu", "gl"), default="auto", help="default auto")
    parser.add_argument("--model", choices=MODELS, default="default",
                        help="granular model: default (the library's), paper or static (default default)")
    if extra:
        extra(parser)
    options = parser.parse_args(argv)
    options.frames_given = options.frames is not None
    if not options.frames_given:
        options.frames = default_frames
    if options.frames < 0 or options.threads < 0:
        parser.error("--frames and --threads want non-negative integers")
    if not 0 < options.dt <= 1:
        parser.error("--dt wants seconds in (0, 1]")
    options.every = max(1, options.every)
    return options


def make_world(options, domain_max, max_particles):
    """R = 0.01 m, the domain [0, domain_max], room for max_particles, the options applied."""
    return sw.World(backend=options.backend, threads=options.threads, domain_min=(0, 0, 0),
                    domain_max=domain_max, max_particles=max_particles, model=model_arg(options.model))


def model_arg(name):
    """The World(model=...) value of a --model choice: None for the library's default."""
    return None if name in (None, "default") else name


def _lcg_jitter(seed, count, R):
    """(count, 3) jitter of up to +-0.04 R per axis, float32: the C samples' LCG, three draws per grain."""
    state = (seed * 747796405 + 2891336453) & 0xFFFFFFFF
    draws = np.empty(3 * count, dtype=np.uint32)
    for k in range(3 * count):
        state = (state * 1664525 + 1013904223) & 0xFFFFFFFF
        draws[k] = state
    f = np.float32
    return (((draws >> 8).astype(f) / f(16777216.0) - f(0.5)) * f(0.08) * f(R)).reshape(count, 3)


def add_jittered_shape(w, lo, hi, spacing, inside, wetness, seed):
    """Grains on a lattice of the given spacing over [lo, hi] (sites half a spacing inside lo, x fastest,
    then y, then z), keeping the sites inside(x, y, z) accepts (float32 arrays in, boolean array out;
    None: all), each moved by a jitter of up to +-0.04 R per axis. The same lattice, float32 arithmetic
    and generator as sample_add_jittered_shape in the C samples. Returns the count."""
    f = np.float32
    R = w.info["particle_radius"]
    s = f(spacing)
    nx, ny, nz = (int((f(b) - f(a)) / s) for a, b in zip(lo, hi))
    if min(nx, ny, nz) <= 0:
        return 0
    l, j, i = np.meshgrid(np.arange(nz, dtype=f), np.arange(ny, dtype=f), np.arange(nx, dtype=f), indexing="ij")
    x = f(lo[0]) + (i.ravel() + f(0.5)) * s
    y = f(lo[1]) + (j.ravel() + f(0.5)) * s
    z = f(lo[2]) + (l.ravel() + f(0.5)) * s
    keep = np.ones(x.shape, bool) if inside is None else np.asarray(inside(x, y, z), bool)
    sites = np.stack([x[keep], y[keep], z[keep]], 1)
    n = len(sites)
    if n == 0:
        return 0
    positions = sites + _lcg_jitter(seed, n, R)
    return w.add_particles(positions, phase=sw.SAND, wetness=np.full(n, wetness, dtype=f))


@dataclass
class View:
    """Positions, wetness and phase read at one moment (read-only copies)."""

    positions: np.ndarray
    wetness: np.ndarray
    phase: np.ndarray

    @classmethod
    def of(cls, w):
        return cls(w.positions, w.wetness, w.phase)


@dataclass
class SandShape:
    grains: int = 0
    top: float = 0.0
    mean_y: float = 0.0
    spread: float = 0.0  # RMS horizontal distance from the axis, m


def sand_shape(view, x0, x1, z0, z1, cx, cz, wet_class=-1, w_threshold=0.5):
    """Shape of the sand inside an x-z rectangle, over grains of one wetness class (-1: all, 0: dry,
    1: wet, 2: overwet)."""
    x, wet = view.positions, view.wetness
    keep = (view.phase == sw.SAND) & (x[:, 0] >= x0) & (x[:, 0] <= x1) & (x[:, 2] >= z0) & (x[:, 2] <= z1)
    if wet_class >= 0:
        cls = np.where(wet == 0, 0, np.where(wet <= w_threshold, 1, 2))
        keep &= cls == wet_class
    if not keep.any():
        return SandShape()
    p = x[keep].astype(np.float64)
    return SandShape(grains=int(keep.sum()), top=float(max(0.0, p[:, 1].max())), mean_y=float(p[:, 1].mean()),
                     spread=float(np.sqrt(np.mean((p[:, 0] - cx) ** 2 + (p[:, 2] - cz) ** 2))))


def print_header(scene, shows, w, options):
    info, s = w.info, w.stats()
    print(f"scene: {scene}")
    print(f"  {shows}")
    print(f"  {s['sand']} grains + {s['fluid']} fluid particles (capacity {info['max_particles']}), "
          f"R = {info['particle_radius']:.3g} m, backend {info['backend']}, model {info['model']}, "
          f"{info['threads']} threads, "
          f"substep {s['substep_dt'] * 1e3:.3g} ms, {options.frames} frames of {options.dt:.4g} s"
          f"{' (paper size)' if options.full else ''}")


def print_columns(extra=""):
    print(f"{'frame':>6} {'t[s]':>7} {'fluid':>7} {'sand':>7} {'dry':>7} {'wet':>7} {'overwet':>7} {'water':>11} "
          f"{'substeps':>8} {'ms/frame':>8}  {extra}")


def print_frame(frame, s, ms, extra=""):
    print(f"{frame:6d} {s['time']:7.3f} {s['fluid']:7d} {s['sand']:7d} {s['dry']:7d} {s['wet']:7d} "
          f"{s['overwet']:7d} {s['water_total']:11.4f} {s['last_substeps']:8d} {ms:8.1f}  {extra}", flush=True)


def water_error(s):
    """Relative water error: how far the total is from what was added and emitted."""
    expected = s["water_added"] + s["water_emitted"]
    return abs(s["water_total"] - expected) / expected if expected > 0 else abs(s["water_total"])


def healthy(s):
    if not (math.isfinite(s["max_speed"]) and math.isfinite(s["water_total"])):
        print(f"error: the simulation went non-finite (max speed {s['max_speed']})")
        return False
    if water_error(s) > WATER_TOLERANCE:
        print(f"error: water not conserved: total {s['water_total']:.9g}, added {s['water_added']:.9g} + "
              f"emitted {s['water_emitted']:.9g}")
        return False
    return True


def print_summary(w, frames, total_ms, worst_ms, ok):
    s = w.stats()
    err = water_error(s)
    print("summary:")
    print(f"  particles     {s['particles']} ({s['fluid']} fluid, {s['sand']} sand: {s['dry']} dry, {s['wet']} wet, "
          f"{s['overwet']} overwet)")
    print(f"  water         total {s['water_total']:.6f} = added {s['water_added']:.6f} + emitted "
          f"{s['water_emitted']:.6f} (relative error {err:.2e}): "
          f"{'conserved' if err <= WATER_TOLERANCE else 'NOT conserved'}")
    print(f"                in sand {s['water_in_sand']:.6f}, in fluid {s['water_total'] - s['water_in_sand']:.6f}")
    print(f"  time          {s['time']:.3f} s simulated in {s['substeps']} substeps ({s['last_substeps']} per frame)")
    rate = s["particles"] * s["substeps"] / (total_ms * 1e3) if total_ms > 0 else 0.0
    print(f"  speed         {total_ms / frames if frames else 0.0:.1f} ms per frame on average, {worst_ms:.1f} ms worst, "
          f"{rate:.2f} M particle-substeps/s")
    print("  last frame    " + ", ".join(f"{name} {ms:.2f} ms" for name, ms in s["pass_ms"].items()))
    if s["flag_names"]:
        print("  flags         " + " ".join(name.replace("_", "-") for name in s["flag_names"]))
    return 0 if ok else 1


def run(w, options, extra_columns="", measure=None, before=None):
    """The frame loop every scene shares: before(frame) (may be None) runs before each step, e.g. to
    move a collider; measure() (may be None) returns the scene's own columns. Returns the exit status."""
    total = worst = 0.0
    ok = True
    print_columns(extra_columns)
    print_frame(0, w.stats(), 0.0, measure() if measure else "")
    frame = 0
    for frame in range(1, options.frames + 1):
        if before:
            before(frame)
        start = time.perf_counter()
        w.step(options.dt)
        ms = (time.perf_counter() - start) * 1e3
        total += ms
        worst = max(worst, ms)
        s = w.stats()
        ok = healthy(s)
        if frame % options.every == 0 or frame == options.frames or not ok:
            print_frame(frame, s, ms, measure() if measure else "")
        if not ok:
            break
    return print_summary(w, frame, total, worst, ok)
