#!/usr/bin/env python3
"""Fig. 1 of the paper: a pile of dry grains settles. A loose, jittered column of grains is dropped on
the floor; it collapses and spreads into a heap. The paper's friction (eq. 12) has a fixed size and
holds nothing still, so the heap keeps creeping slowly flatter: the top and the spread show it.
The same scene as samples/c/pile_of_sand.c.

Default: about 4k grains.  --full: 16k grains as in the paper.

    python samples/python/pile_of_sand.py [--frames N] [--threads N] [--full] [--every N]
"""

import sys

import sample_common as common


def main(argv=None):
    options = common.parse(argv, "Fig. 1: a pile of dry grains settles", 180)
    side, layers = (20, 40) if options.full else (12, 28)  # column footprint and height, in grains
    s, size = 0.021, 1.2
    with common.make_world(options, (size, 1.0, size), 20_000 if options.full else 8_000) as w:
        cx = cz = 0.5 * size
        w_threshold = w.params["w_threshold"]
        common.add_jittered_sand(w, (cx - 0.5 * s * side, 0.02, cz - 0.5 * s * side),
                                 (cx + 0.5 * s * side, 0.02 + s * layers + 1e-4, cz + 0.5 * s * side), 0.0, 1)

        def measure():
            shape = common.sand_shape(common.View.of(w), -1e9, 1e9, -1e9, 1e9, cx, cz, -1, w_threshold)
            return f"{shape.top:7.4f} {shape.mean_y:7.4f} {shape.spread:7.4f}"

        common.print_header("pile_of_sand (paper Fig. 1)", "a column of dry grains collapses into a heap", w, options)
        return common.run(w, options, "    top   meanY  spread", measure)


if __name__ == "__main__":
    sys.exit(main())
