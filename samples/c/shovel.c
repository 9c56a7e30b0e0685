/* Fig. 8 of the paper: a rigid shovel pushes through sand. A kinematic box collider (the blade)
 * comes down into a flat bed, then drives along it; grains heap up in front of it and spill around
 * its edges. The columns give the blade's position, the top of the heap in front of the blade, and
 * how many grains it has lifted above the bed's surface.
 *
 * Default: a bed of 4k grains.  --full: 32k grains as in the paper.
 *
 *   shovel [--frames N] [--threads N] [--full] [--every N]
 */
#include "sample_common.h"

typedef struct Scene {
    swColliderId blade;
    float bedTop, length, width, wThreshold;
    float sinkSpeed, pushSpeed, bottom; /* m/s, m/s, m: the blade's lowest edge */
    float halfThickness, halfHeight;
} Scene;

/* Down until its edge is `bottom` deep, then along x, and stop short of the far wall. */
static void drive(swWorldId w, void* user, int frame)
{
    Scene* sc = (Scene*)user;
    swColliderDef c;
    swVec3 v = sample_vec3(0.0f, 0.0f, 0.0f), still = sample_vec3(0.0f, 0.0f, 0.0f);
    (void)w;
    (void)frame;
    c.structSize = sizeof c;
    SAMPLE_CHECK(swCollider_GetDef(sc->blade, &c));
    if (c.position.y - sc->halfHeight > sc->bottom + 1e-4f) v.y = -sc->sinkSpeed;
    else if (c.position.x + sc->halfThickness < sc->length - 0.1f) v.x = sc->pushSpeed;
    SAMPLE_CHECK(swCollider_SetVelocity(sc->blade, v, still));
}

static void measure(swWorldId w, void* user, char* buf, size_t size)
{
    const Scene* sc = (const Scene*)user;
    swColliderDef c;
    SampleView v;
    SandShape ahead;
    uint32_t i, lifted = 0;
    c.structSize = sizeof c;
    SAMPLE_CHECK(swCollider_GetDef(sc->blade, &c));
    v = sample_map(w);
    ahead = sample_sand_shape(&v, c.position.x + sc->halfThickness, c.position.x + sc->halfThickness + 0.1f, -1e9f, 1e9f,
                              0.0f, 0.0f, -1, sc->wThreshold);
    for (i = 0; i < v.count; ++i)
        if (v.phase[i] == SW_PHASE_SAND && v.pos[4 * (size_t)i + 1] > sc->bedTop + 0.01f) ++lifted;
    sample_unmap(w);
    snprintf(buf, size, "%7.3f %7.3f %8.4f %7u", (double)c.position.x, (double)(c.position.y - sc->halfHeight),
             (double)ahead.top, (unsigned)lifted);
}

int main(int argc, char** argv)
{
    SampleOptions o = sample_parse(argc, argv, "Fig. 8: a kinematic shovel pushes through sand", 180);
    const int nx = o.full ? 80 : 40, ny = 5, nz = o.full ? 80 : 20;
    Scene sc;
    swWorldDef def;
    swWorldId w;
    swModelParams p;
    swBoxDef bed;
    swColliderDef blade = swDefaultColliderDef();
    int status;

    sc.length = 0.02f * (float)nx;
    sc.width = 0.02f * (float)nz;
    sc.bedTop = 0.02f * (float)ny;
    sc.halfThickness = 0.01f;
    sc.halfHeight = 0.08f;
    sc.bottom = 0.02f;
    sc.sinkSpeed = 0.3f;
    sc.pushSpeed = 0.25f;
    def = sample_world_def(&o, sample_vec3(sc.length, 0.5f, sc.width), o.full ? 40000u : 6000u);
    SAMPLE_CHECK(swCreateWorld(&def, &w));
    p = sample_params(w);
    sc.wThreshold = p.w_threshold;
    bed = sample_box(0.0f, 0.0f, 0.0f, sc.length, sc.bedTop, sc.width);
    SAMPLE_CHECK(swWorld_AddSandBox(w, &bed, NULL));

    /* a thin blade across most of the bed, starting just above it */
    blade.shape = SW_SHAPE_BOX;
    blade.kinematic = 1;
    blade.halfExtents = sample_vec3(sc.halfThickness, sc.halfHeight, 0.35f * sc.width);
    blade.position = sample_vec3(0.12f, sc.bedTop + sc.halfHeight + 0.01f, 0.5f * sc.width);
    SAMPLE_CHECK(swWorld_CreateCollider(w, &blade, &sc.blade));

    sample_print_header("shovel (paper Fig. 8)", "a kinematic blade sinks into a sand bed and pushes a heap along", w, &o);
    status = sample_run(w, &o, "blade_x  edge_y heap_top  lifted", measure, drive, &sc);
    SAMPLE_CHECK(swDestroyWorld(w));
    return status;
}
