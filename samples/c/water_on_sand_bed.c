/* Fig. 9 of the paper: a block of water breaks over a sand bed. The column of water collapses (a dam
 * break), runs along the bed and soaks into it. The columns give the front of the water, the water
 * that has gone into the sand, and the fluid particles left.
 *
 * Default: a bed of 2.4k grains and 4.5k fluid particles.  --full: 64k grains and 33k fluid.
 *
 *   water_on_sand_bed [--frames N] [--threads N] [--full] [--every N]
 */
#include "sample_common.h"

static void measure(swWorldId w, void* user, char* buf, size_t size)
{
    const swStats s = sample_stats(w);
    SampleView v = sample_map(w);
    float front = 0.0f;
    uint32_t i;
    (void)user;
    for (i = 0; i < v.count; ++i)
        if (v.phase[i] == SW_PHASE_FLUID && v.pos[4 * (size_t)i] > front) front = v.pos[4 * (size_t)i];
    sample_unmap(w);
    snprintf(buf, size, "%7.3f %9.4f", (double)front, s.waterInSand);
}

int main(int argc, char** argv)
{
    SampleOptions o = sample_parse(argc, argv, "Fig. 9: a block of water breaks over a sand bed", 120);
    /* bed in grains (x, y, z); water block in fluid spacings (x, y), across the whole width */
    const int bx = o.full ? 100 : 40, by = o.full ? 8 : 4, bz = o.full ? 80 : 15;
    const int wx = o.full ? 15 : 10, wy = o.full ? 14 : 15;
    const float length = 0.02f * (float)bx, width = 0.02f * (float)bz, bedTop = 0.02f * (float)by;
    const swWorldDef def = sample_world_def(&o, sample_vec3(length, bedTop + 0.01f * (float)wy + 0.25f, width),
                                            o.full ? 120000u : 10000u);
    swWorldId w;
    swBoxDef b;
    int status;

    SAMPLE_CHECK(swCreateWorld(&def, &w));
    b = sample_box(0.0f, 0.0f, 0.0f, length, bedTop, width);
    SAMPLE_CHECK(swWorld_AddSandBox(w, &b, NULL));
    b = sample_box(0.0f, bedTop + 0.002f, 0.0f, 0.01f * (float)wx, bedTop + 0.002f + 0.01f * (float)wy, width);
    SAMPLE_CHECK(swWorld_AddWaterBox(w, &b, NULL));
    sample_print_header("water_on_sand_bed (paper Fig. 9)", "a block of water collapses over a sand bed and soaks in", w, &o);
    status = sample_run(w, &o, "  front   in_sand", measure, NULL, NULL);
    SAMPLE_CHECK(swDestroyWorld(w));
    return status;
}
