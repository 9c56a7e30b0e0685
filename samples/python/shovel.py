#!/usr/bin/env python3
"""Fig. 8 of the paper: a rigid shovel pushes through sand. A kinematic box collider (the blade)
comes down into a flat bed, then drives along it; grains heap up in front of it and spill around
its edges. The columns give the blade's position, the top of the heap in front of the blade, and
how many grains it has lifted above the bed's surface. The same scene as samples/c/shovel.c.

Default: a bed of 4k grains.  --full: 32k grains as in the paper.

    python samples/python/shovel.py [--frames N] [--threads N] [--full] [--every N]
"""

import sys

import numpy as np

import sample_common as common
import sandwater as sw


def main(argv=None):
    options = common.parse(argv, "Fig. 8: a kinematic shovel pushes through sand", 180)
    nx, ny, nz = (80, 5, 80) if options.full else (40, 5, 20)
    length, width, bed_top = 0.02 * nx, 0.02 * nz, 0.02 * ny
    half_thickness, half_height, bottom = 0.01, 0.08, 0.02  # the blade; bottom: its lowest edge, m
    sink_speed, push_speed = 0.3, 0.25  # m/s
    with common.make_world(options, (length, 0.5, width), 40_000 if options.full else 6_000) as w:
        w_threshold = w.params["w_threshold"]
        w.add_sand_box((0, 0, 0), (length, bed_top, width))
        # a thin blade across most of the bed, starting just above it
        blade = w.add_collider("box", position=(0.12, bed_top + half_height + 0.01, 0.5 * width),
                               half_extents=(half_thickness, half_height, 0.35 * width), kinematic=True)

        def drive(frame):
            """Down until its edge is `bottom` deep, then along x, and stop short of the far wall."""
            x, y, _ = blade.position
            v = (0.0, 0.0, 0.0)
            if y - half_height > bottom + 1e-4:
                v = (0.0, -sink_speed, 0.0)
            elif x + half_thickness < length - 0.1:
                v = (push_speed, 0.0, 0.0)
            blade.set_velocity(v)

        def measure():
            x, y, _ = blade.position
            view = common.View.of(w)
            ahead = common.sand_shape(view, x + half_thickness, x + half_thickness + 0.1, -1e9, 1e9, 0.0, 0.0, -1,
                                      w_threshold)
            lifted = int(np.count_nonzero((view.phase == sw.SAND) & (view.positions[:, 1] > bed_top + 0.01)))
            return f"{x:7.3f} {y - half_height:7.3f} {ahead.top:8.4f} {lifted:7d}"

        common.print_header("shovel (paper Fig. 8)", "a kinematic blade sinks into a sand bed and pushes a heap along",
                            w, options)
        return common.run(w, options, "blade_x  edge_y heap_top  lifted", measure, drive)


if __name__ == "__main__":
    sys.exit(main())
