#!/usr/bin/env python3
"""Fig. 5 of the paper: a flat bed of sand with a little water on top. The grains that absorb the
water shrink (eq. 8: r = R - k_r w), so the wetted patch of the surface sinks below the dry surface
around it. The columns give the top of the sand under the water and away from it, and the
depression between them. The same scene as samples/c/wet_surface_sinks.c.

Default: a bed of 5.4k grains and 400 fluid particles.  --full: 29k grains and 1.6k fluid.

    python samples/python/wet_surface_sinks.py [--frames N] [--threads N] [--full] [--every N]
"""

import sys

import sample_common as common


def main(argv=None):
    options = common.parse(argv, "Fig. 5: a little water on a flat sand bed; the wetted surface sinks", 180)
    bed, layers, water = (60, 8, 20) if options.full else (30, 6, 10)
    size = 0.02 * bed
    with common.make_world(options, (size, 0.4, size), 40_000 if options.full else 8_000) as w:
        cx = cz = 0.5 * size
        patch = 0.01 * water
        w_threshold = w.params["w_threshold"]
        top = 0.02 * layers
        w.add_sand_box((0, 0, 0), (size, top, size))
        # a thin slab of water resting just above the bed's centre
        w.add_water_box((cx - 0.5 * patch, top + 0.002, cz - 0.5 * patch),
                        (cx + 0.5 * patch, top + 0.002 + 0.04, cz + 0.5 * patch))

        def measure():
            view, h = common.View.of(w), 0.5 * patch
            # under the water: the patch; away from it: a band along one edge of the bed
            wet = common.sand_shape(view, cx - h, cx + h, cz - h, cz + h, cx, cz, -1, w_threshold)
            dry = common.sand_shape(view, 0.0, 0.1, -1e9, 1e9, cx, cz, -1, w_threshold)
            return f"{wet.top:8.4f} {dry.top:8.4f} {(dry.top - wet.top) * 1e3:8.2f}"

        common.print_header("wet_surface_sinks (paper Fig. 5)",
                            "water soaks into a flat bed; wet grains shrink and the wet patch sinks", w, options)
        return common.run(w, options, " wet_top  dry_top sink[mm]", measure)


if __name__ == "__main__":
    sys.exit(main())
