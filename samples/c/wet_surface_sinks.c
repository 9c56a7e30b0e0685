/* Fig. 5 of the paper: a flat bed of sand with a little water on top. The grains that absorb the
 * water shrink (eq. 8: r = R - k_r w), so the wetted patch of the surface sinks below the dry surface
 * around it. The columns give the top and the mean height of the sand under the water patch and in
 * a dry band along one edge, and the depression: how far the wet column's mean sits below the dry one.
 *
 * Default: a bed of 5.4k grains and 400 fluid particles.  --full: 29k grains and 1.6k fluid.
 *
 *   wet_surface_sinks [--frames N] [--threads N] [--full] [--every N]
 */
#include "sample_common.h"

typedef struct Scene {
    float cx, cz, patch, wThreshold;
} Scene;

static void measure(swWorldId w, void* user, char* buf, size_t size)
{
    const Scene* sc = (const Scene*)user;
    const float h = 0.5f * sc->patch;
    SampleView v = sample_map(w);
    /* under the water: the patch; away from it: a band along one edge of the bed */
    const SandShape wet = sample_sand_shape(&v, sc->cx - h, sc->cx + h, sc->cz - h, sc->cz + h, sc->cx, sc->cz, -1,
                                            sc->wThreshold);
    const SandShape dry = sample_sand_shape(&v, 0.0f, 0.1f, -1e9f, 1e9f, sc->cx, sc->cz, -1, sc->wThreshold);
    sample_unmap(w);
    /* mean heights are steadier than the tops, which a single loose grain can move */
    snprintf(buf, size, "%8.4f %8.4f %8.4f %8.4f %8.2f", (double)wet.top, (double)dry.top, (double)wet.meanY,
             (double)dry.meanY, (double)(dry.meanY - wet.meanY) * 1e3);
}

int main(int argc, char** argv)
{
    SampleOptions o = sample_parse(argc, argv,
        "Fig. 5: a little water on a flat sand bed; the wetted surface sinks", 180);
    const int bed = o.full ? 60 : 30, layers = o.full ? 8 : 6, water = o.full ? 20 : 10;
    const float size = 0.02f * (float)bed;
    const swWorldDef def = sample_world_def(&o, sample_vec3(size, 0.4f, size), o.full ? 40000u : 8000u);
    swWorldId w;
    Scene sc;
    swModelParams p;
    swBoxDef b;
    int status;

    SAMPLE_CHECK(swCreateWorld(&def, &w));
    p = sample_params(w);
    sc.cx = sc.cz = 0.5f * size;
    sc.patch = 0.01f * (float)water;
    sc.wThreshold = p.w_threshold;
    b = sample_box(0.0f, 0.0f, 0.0f, size, 0.02f * (float)layers, size);
    SAMPLE_CHECK(swWorld_AddSandBox(w, &b, NULL));
    /* a thin slab of water resting just above the bed's centre */
    b = sample_box(sc.cx - 0.5f * sc.patch, 0.02f * (float)layers + 0.002f, sc.cz - 0.5f * sc.patch,
                   sc.cx + 0.5f * sc.patch, 0.02f * (float)layers + 0.002f + 0.04f, sc.cz + 0.5f * sc.patch);
    SAMPLE_CHECK(swWorld_AddWaterBox(w, &b, NULL));
    sample_print_header("wet_surface_sinks (paper Fig. 5)",
                        "water soaks into a flat bed; wet grains shrink and the wet patch sinks", w, &o);
    status = sample_run(w, &o, " wet_top  dry_top wet_mean dry_mean sink[mm]", measure, NULL, &sc);
    SAMPLE_CHECK(swDestroyWorld(w));
    return status;
}
