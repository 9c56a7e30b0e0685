#!/usr/bin/env python3
"""Fig. 1 of the paper: a pile of dry grains settles. The grains start as a cone at a 35 degree slope,
loosely packed with a small jitter, and settle under gravity. The paper's friction (eq. 12) has a
fixed size and cannot hold a slope still, so under model=paper the pile keeps creeping flatter: the
top, the mean height and the spread show it. The same scene as samples/c/pile_of_sand.c, grain for
grain.

Default: about 4k grains.  --full: about 16k grains as in the paper.

    python samples/python/pile_of_sand.py [--frames N] [--threads N] [--full] [--every N] [--model M]
"""

import sys

import numpy as np

import sample_common as common


def main(argv=None):
    options = common.parse(argv, "Fig. 1: a pile of dry grains settles", 180)
    # a cone at 35 degrees holding about 4k (16k) grains at spacing 2.1 R
    radius = 0.587 if options.full else 0.37
    height = radius * 0.7
    size = 2.0 * radius + 0.4
    with common.make_world(options, (size, height + 0.2, size), 20_000 if options.full else 6_000) as w:
        cx = cz = 0.5 * size
        w_threshold = w.params["w_threshold"]

        def inside_cone(x, y, z):
            rmax = np.float32(radius) * (np.float32(1.0) - y / np.float32(height))
            return (x - np.float32(cx)) ** 2 + (z - np.float32(cz)) ** 2 <= rmax * rmax

        common.add_jittered_shape(w, (cx - radius, 0.0, cz - radius), (cx + radius, height, cz + radius),
                                  2.1 * w.info["particle_radius"], inside_cone, 0.0, 1)

        def measure():
            shape = common.sand_shape(common.View.of(w), -1e9, 1e9, -1e9, 1e9, cx, cz, -1, w_threshold)
            return f"{shape.top:7.4f} {shape.mean_y:7.4f} {shape.spread:7.4f}"

        common.print_header("pile_of_sand (paper Fig. 1)",
                            "a cone of dry grains settles (and, with the paper's friction, creeps)", w, options)
        return common.run(w, options, "    top   meanY  spread", measure)


if __name__ == "__main__":
    sys.exit(main())
