#!/usr/bin/env python3
"""Fig. 9 of the paper: a block of water breaks over a sand bed. The column of water collapses (a dam
break), runs along the bed and soaks into it. The columns give the front of the water, the water
that has gone into the sand, and the fluid particles left. The same scene as
samples/c/water_on_sand_bed.c.

Default: a bed of 2.4k grains and 4.5k fluid particles.  --full: 64k grains and 33k fluid.

    python samples/python/water_on_sand_bed.py [--frames N] [--threads N] [--full] [--every N]
"""

import sys

import sample_common as common
import sandwater as sw


def main(argv=None):
    options = common.parse(argv, "Fig. 9: a block of water breaks over a sand bed", 120)
    # bed in grains (x, y, z); water block in fluid spacings (x, y), across the whole width
    bx, by, bz = (100, 8, 80) if options.full else (40, 4, 15)
    wx, wy = (15, 14) if options.full else (10, 15)
    length, width, bed_top = 0.02 * bx, 0.02 * bz, 0.02 * by
    with common.make_world(options, (length, bed_top + 0.01 * wy + 0.25, width),
                           120_000 if options.full else 10_000) as w:
        w.add_sand_box((0, 0, 0), (length, bed_top, width))
        w.add_water_box((0, bed_top + 0.002, 0), (0.01 * wx, bed_top + 0.002 + 0.01 * wy, width))

        def measure():
            x, phase = w.positions, w.phase
            fluid = x[phase == sw.FLUID]
            front = float(fluid[:, 0].max()) if len(fluid) else 0.0
            return f"{front:7.3f} {w.stats()['water_in_sand']:9.4f}"

        common.print_header("water_on_sand_bed (paper Fig. 9)", "a block of water collapses over a sand bed and soaks in",
                            w, options)
        return common.run(w, options, "  front   in_sand", measure)


if __name__ == "__main__":
    sys.exit(main())
