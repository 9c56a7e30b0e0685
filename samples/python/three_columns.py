#!/usr/bin/env python3
"""Fig. 7 of the paper: three equal columns of grains dropped side by side, dry, wet (0 < w <=
w_threshold) and overwet (w > w_threshold). The wetness-scaled damper and friction (eqs. 11-12) and
the liquid bridge (eq. 13) make three different piles: the columns give each pile's top and its
spread (RMS distance of its grains from the column's axis). The same scene as
samples/c/three_columns.c.

--model paper or --model static runs the comparison under either granular model: with the paper's
friction and bridge nothing stands still and the piles run out flat; the static model's friction,
rolling resistance and capillary cohesion hold each pile where it stops (samples/README.md gives
measured heights). The summary gives each column's height and spread at the start and the end.

Default: 3 x 2.3k grains.  --full: 3 x 32k grains as in the paper.

    python samples/python/three_columns.py [--model default|paper|static] [--frames N] [--threads N] [--full]
"""

import sys

import sample_common as common


def main(argv=None):
    options = common.parse(argv, "Fig. 7: columns dropped dry, wet and overwet make three different piles", 180)
    side, layers = (20, 80) if options.full else (10, 23)
    s = 0.02  # the box holds side x layers x side grains of R = 1 cm
    pitch = depth = 2.0 if options.full else 1.0  # far enough apart that the piles do not touch
    height = s * layers + 0.3
    with common.make_world(options, (3 * pitch, height, depth), 100_000 if options.full else 8_000) as w:
        p = w.params
        cz = 0.5 * depth
        wetness = [0.0, 0.6 * p["w_threshold"], 0.5 * (p["w_threshold"] + p["w_max"])]  # dry, wet, overwet
        cxs = [pitch * (c + 0.5) for c in range(3)]
        for c, (cx, wet) in enumerate(zip(cxs, wetness)):
            # a box as a user makes one: add_sand_box's default random packing
            w.add_sand_box((cx - 0.5 * s * side, 0.05, cz - 0.5 * s * side),
                           (cx + 0.5 * s * side, 0.05 + s * layers, cz + 0.5 * s * side), wetness=wet)

        def shapes():
            view = common.View.of(w)
            return [common.sand_shape(view, cx - 0.5 * pitch, cx + 0.5 * pitch, -1e9, 1e9, cx, cz, -1,
                                      p["w_threshold"]) for cx in cxs]

        def measure():
            return "  ".join(f"{sh.top:7.3f} {sh.spread:6.3f}" for sh in shapes())

        common.print_header("three_columns (paper Fig. 7)", "dry, wet and overwet columns slump into different piles",
                            w, options)
        print(f"  wetness: dry {wetness[0]:.2f}, wet {wetness[1]:.2f}, overwet {wetness[2]:.2f} "
              f"(w_threshold {p['w_threshold']:.2f}, w_max {p['w_max']:.2f})")
        first = shapes()
        status = common.run(w, options, "dry:top spread  wet:top spread  ovw:top spread", measure)
        last = shapes()
        print(f"columns (model {w.info['model']}): top of the highest grain, spread = RMS horizontal distance "
              "from the axis")
        for name, wet, a, b in zip(("dry", "wet", "overwet"), wetness, first, last):
            kept = 100.0 * b.top / a.top if a.top > 0 else 0.0
            print(f"  {name:<8} w {wet:.2f}: height {a.top:.3f} m -> {b.top:.3f} m ({kept:.0f}%), "
                  f"spread {a.spread:.3f} m -> {b.spread:.3f} m")
        return status


if __name__ == "__main__":
    sys.exit(main())
