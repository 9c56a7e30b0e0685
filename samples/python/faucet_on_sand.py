#!/usr/bin/env python3
"""Fig. 6 of the paper: a faucet pours a stream of water onto a pile of sand. The water soaks in:
fluid particles vanish into the grains they touch, the wet patch grows, grains that hold more than
w_threshold turn overwet and pass water on to their neighbours (eq. 14), and the wet sand shrinks
(eq. 8) and slumps. The same scene as samples/c/faucet_on_sand.c.

Default: a stepped pile of about 4.7k grains on a bed, a faucet of 600 particles/s.
--full: the paper's size, about 155k grains, with a faucet that pours 100k fluid particles in 20 s.

    python samples/python/faucet_on_sand.py [--frames N] [--threads N] [--full] [--every N]
"""

import sys

import sample_common as common

D = 0.02  # grain diameter 2R, m


def add_pile(w, cx, cz, bed_grains, bed_layers, pile_grains):
    """A bed bed_layers deep under a stepped pyramid: square layers 2 grains narrower each step."""
    half = 0.5 * D * bed_grains
    added = w.add_sand_box((cx - half, 0.0, cz - half), (cx + half, D * bed_layers, cz + half))
    layer = 0
    while pile_grains - 2 * layer > 0:
        half = 0.5 * D * (pile_grains - 2 * layer)
        y0 = D * (bed_layers + layer)
        added += w.add_sand_box((cx - half, y0, cz - half), (cx + half, y0 + D, cz + half))
        layer += 1
    return added


def main(argv=None):
    options = common.parse(argv, "Fig. 6: a faucet pours water onto a sand pile; the water soaks in and the "
                                 "wet sand slumps", 240)
    full = options.full
    bed_grains, bed_layers, pile_grains = (140, 6, 60) if full else (40, 2, 20)
    size = D * bed_grains + 0.2
    with common.make_world(options, (size, 1.2 if full else 0.8, size), 300_000 if full else 30_000) as w:
        cx = cz = 0.5 * size
        w_threshold = w.params["w_threshold"]
        add_pile(w, cx, cz, bed_grains, bed_layers, pile_grains)
        # the nozzle a little off the pile's axis, pouring down onto its flank
        faucet = w.add_faucet(position=(cx + (0.1 if full else 0.05), 1.0 if full else 0.6, cz), direction=(0, -1, 0),
                              speed=1.0, radius=0.05 if full else 0.025, rate=5000.0 if full else 600.0)

        def measure():
            s = w.stats()
            pile = common.sand_shape(common.View.of(w), -1e9, 1e9, -1e9, 1e9, cx, cz, -1, w_threshold)
            return f"{faucet.emitted:8d} {s['water_in_sand']:9.4f} {pile.top:8.4f}"

        common.print_header("faucet_on_sand (paper Fig. 6)",
                            "a faucet pours water on a sand pile; watch water move from fluid into sand", w, options)
        print(f"  faucet: {faucet.rate:.0f} particles/s at {faucet.speed:.1f} m/s through a "
              f"{faucet.radius * 1e3:.0f} mm nozzle, {faucet.position[1]:.1f} m above the floor")
        status = common.run(w, options, " emitted   in_sand pile_top", measure)
        s = w.stats()
        poured = s["water_emitted"]
        print(f"  absorbed      {s['water_in_sand']:.6f} of {poured:.6f} poured "
              f"({100 * s['water_in_sand'] / poured if poured > 0 else 0.0:.1f}%) is in the sand; "
              f"{s['wet']} grains wet, {s['overwet']} overwet")
    return status


if __name__ == "__main__":
    sys.exit(main())
