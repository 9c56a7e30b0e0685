#!/usr/bin/env python3
"""A wet sandcastle stands, then a wave washes it away (issue 3: sand that holds its shape). A tower
(a cone cut flat at the top) inside a ring wall, built of slightly wet grains (w = 0.2) on a jittered
lattice, stands on the floor for 10 s; the static model's friction and capillary cohesion hold it.
Then a block of water (as in the paper's Fig. 9) is dropped beside it: it breaks over the wall and the
tower, soaks the grains until they are overwet (no cohesion left) and washes the castle away. The
columns give the castle's height (the top of its 10th-highest grain over the tower's footprint), the
share of that height kept since 0 s, the share of the grains still inside the wall's outer radius,
and the water in the sand. The same scene as samples/c/sandcastle.c.

Default: 1.3k grains, then 15.6k fluid particles.  --full: the castle and the wave twice as large
(10k grains, 125k fluid).

    python samples/python/sandcastle.py [--stand S] [--after S] [--wetness W] [--model M] [--full] ...

The model is static unless --model says otherwise (--model paper shows the paper's model letting the
castle slump while it should stand).
"""

import argparse
import sys

import numpy as np

import sample_common as common
import sandwater as sw

TOP_RANK = 10  # the height is the top of the 10th-highest grain: a few loose grains on top do not count


def seconds(text):
    value = float(text)
    if not value >= 0:
        raise argparse.ArgumentTypeError(f"wants non-negative seconds, not {text!r}")
    return value


def add_arguments(parser):
    parser.add_argument("--stand", type=seconds, default=10.0, help="seconds the castle stands before the wave (default 10)")
    parser.add_argument("--after", type=seconds, default=2.0, help="seconds simulated after the wave (default 2)")
    parser.add_argument("--wetness", type=float, default=0.2, help="wetness of the castle's grains (default 0.2)")


class Castle:
    """The castle's shape (metres), scaled by k: a tower of base radius rb, top radius rt and height
    ht, and a ring wall from radius r0 to r1, hw high, both centred on (cx, cz)."""

    def __init__(self, k, cx, cz):
        f = np.float32
        self.cx, self.cz = f(cx), f(cz)
        self.rb, self.rt, self.ht = f(0.12 * k), f(0.07 * k), f(0.24 * k)
        self.r0, self.r1, self.hw = f(0.17 * k), f(0.21 * k), f(0.08 * k)

    def inside(self, x, y, z):
        """float32 arithmetic, as the C sample's castle_inside."""
        dx, dz = x - self.cx, z - self.cz
        r = np.sqrt(dx * dx + dz * dz)
        tower = (y <= self.ht) & (r <= self.rb + (self.rt - self.rb) * y / self.ht)
        wall = (y <= self.hw) & (r >= self.r0) & (r <= self.r1)
        return tower | wall


def measure_castle(w, castle):
    """(height in m, share of grains inside the wall's outer radius)."""
    x, radius, sand = w.positions, w.radius, w.phase == sw.SAND
    r = np.hypot(x[:, 0] - castle.cx, x[:, 2] - castle.cz)
    tops = np.sort((x[:, 1] + radius)[sand & (r <= castle.rb)])[::-1]
    height = float(tops[TOP_RANK - 1]) if len(tops) >= TOP_RANK else 0.0
    inside = float(np.count_nonzero(sand & (r <= castle.r1 + w.info["particle_radius"]))) / max(1, int(sand.sum()))
    return height, inside


def main(argv=None):
    options = common.parse(argv, "A wet sandcastle stands for 10 s, then a wave washes it away", 720, add_arguments)
    if not options.frames_given:
        options.frames = int((options.stand + options.after) / options.dt + 0.5)
    wave_frame = int(options.stand / options.dt + 0.5)  # the wave is added after this many frames
    model = "static" if options.model == "default" else options.model
    k = 2.0 if options.full else 1.0
    length, height, width = 1.1 * k, 0.6 * k, 0.5 * k
    water_hi = (0.13 * k, 0.26 * k, width)  # the block: x from 0.01 k, the whole width, on the floor
    with sw.World(backend=options.backend, threads=options.threads, domain_min=(0, 0, 0),
                  domain_max=(length, height, width), max_particles=150_000 if options.full else 20_000,
                  model=model) as w:
        p, R = w.params, w.info["particle_radius"]
        castle = Castle(k, 0.6 * k, 0.5 * width)
        # Sites 2.1 wet radii apart: the grains start 0.1 r apart, as in the other samples' 2.1 R lattice.
        f = np.float32
        spacing = f(2.1) * (f(R) - f(p["k_r"]) * f(options.wetness))
        extent = castle.r1 + f(R)
        common.add_jittered_shape(w, (castle.cx - extent, 0.0, castle.cz - extent),
                                  (castle.cx + extent, castle.ht + f(R), castle.cz + extent), spacing,
                                  castle.inside, options.wetness, 1)
        h0, _ = measure_castle(w, castle)
        at = {"start": (0.0, h0, 1.0)}

        def measure():
            h, inside = measure_castle(w, castle)
            keep = h / h0 if h0 > 0 else 0.0
            return f"{h:7.3f} {keep:6.3f} {inside:7.3f} {w.stats()['water_in_sand']:9.4f}"

        def before(frame):
            if frame == wave_frame + 1:
                s = w.stats()
                h, inside = measure_castle(w, castle)
                at["wave"] = (s["time"], h, inside)
                added = w.add_water_box((0.01 * k, 0.0, 0.0), water_hi)
                print(f"  wave: {added} fluid particles dropped at t = {s['time']:.3f} s, x in "
                      f"[{0.01 * k:.2f}, {water_hi[0]:.2f}] m, {water_hi[1]:.2f} m high", flush=True)

        common.print_header("sandcastle", "a wet sandcastle stands, then a wave washes it away", w, options)
        print(f"  castle: tower {castle.rb:.2f} m to {castle.rt:.2f} m radius, {castle.ht:.2f} m high; wall "
              f"{castle.r0:.2f}-{castle.r1:.2f} m radius, {castle.hw:.2f} m high; wetness {options.wetness:.2f} "
              f"(w_threshold {p['w_threshold']:.2f}), lattice {spacing / R:.3f} R; the wave after {options.stand:.3g} s")
        status = common.run(w, options, " height   keep  inside   in_sand", measure, before)

        s = w.stats()
        h_end, inside_end = measure_castle(w, castle)
        print("castle:")
        print(f"  height        {h0:.3f} m at 0 s", end="")
        if "wave" in at:
            t, h, inside = at["wave"]
            verdict = "stood" if h >= 0.9 * h0 else "did NOT stand"
            print(f", {h:.3f} m at {t:.3f} s before the wave ({h / h0:.1%} kept: {verdict}, >= 90% wanted)", end="")
            wash = "washed away" if h_end < 0.5 * h0 else "still standing"
            print(f", {h_end:.3f} m at {s['time']:.3f} s ({h_end / h0:.1%}: {wash})")
            print(f"  grains        {inside:.1%} inside the wall's outer radius before the wave, "
                  f"{inside_end:.1%} at the end")
        else:
            verdict = "standing" if h_end >= 0.9 * h0 else "NOT standing"
            print(f", {h_end:.3f} m at {s['time']:.3f} s ({h_end / h0:.1%} kept: {verdict}); no wave yet")
        return status


if __name__ == "__main__":
    sys.exit(main())
