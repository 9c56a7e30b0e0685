/* Fig. 6 of the paper: a faucet pours a stream of water onto a pile of sand. The water soaks in:
 * fluid particles vanish into the grains they touch, the wet patch grows, grains that hold more than
 * w_threshold turn overwet and pass water on to their neighbours (eq. 14), and the wet sand shrinks
 * (eq. 8) and slumps.
 *
 * Default: a stepped pile of about 4.7k grains on a bed, a faucet of 600 particles/s.
 * --full: the paper's size, about 155k grains, with a faucet that pours 100k fluid particles in 20 s.
 *
 *   faucet_on_sand [--frames N] [--threads N] [--full] [--every N]
 */
#include "sample_common.h"

typedef struct Scene {
    float cx, cz;       /* the pile's axis */
    float wThreshold;
    swEmitterId faucet;
} Scene;

/* A bed `bedLayers` deep under a stepped pyramid: square layers 2 grains narrower each step. */
static uint32_t add_pile(swWorldId w, float cx, float cz, int bedGrains, int bedLayers, int pileGrains)
{
    const float d = 0.02f; /* grain diameter 2R */
    uint32_t added = 0, n = 0;
    int layer;
    swBoxDef bed = sample_box(cx - 0.5f * d * (float)bedGrains, 0.0f, cz - 0.5f * d * (float)bedGrains,
                              cx + 0.5f * d * (float)bedGrains, d * (float)bedLayers, cz + 0.5f * d * (float)bedGrains);
    SAMPLE_CHECK(swWorld_AddSandBox(w, &bed, &n));
    added += n;
    for (layer = 0; pileGrains - 2 * layer > 0; ++layer) {
        const float half = 0.5f * d * (float)(pileGrains - 2 * layer);
        const float y0 = d * (float)(bedLayers + layer);
        swBoxDef b = sample_box(cx - half, y0, cz - half, cx + half, y0 + d, cz + half);
        SAMPLE_CHECK(swWorld_AddSandBox(w, &b, &n));
        added += n;
    }
    return added;
}

static void measure(swWorldId w, void* user, char* buf, size_t size)
{
    const Scene* sc = (const Scene*)user;
    const swStats s = sample_stats(w);
    SampleView v = sample_map(w);
    const SandShape pile = sample_sand_shape(&v, -1e9f, 1e9f, -1e9f, 1e9f, sc->cx, sc->cz, -1, sc->wThreshold);
    uint64_t emitted = 0;
    swFaucetDef f;
    sample_unmap(w);
    f.structSize = sizeof f;
    SAMPLE_CHECK(swEmitter_GetDef(sc->faucet, &f, &emitted));
    snprintf(buf, size, "%8llu %9.4f %8.4f", (unsigned long long)emitted, s.waterInSand, (double)pile.top);
}

int main(int argc, char** argv)
{
    SampleOptions o = sample_parse(argc, argv,
        "Fig. 6: a faucet pours water onto a sand pile; the water soaks in and the wet sand slumps", 240);
    const int bedGrains = o.full ? 140 : 40, bedLayers = o.full ? 6 : 2, pileGrains = o.full ? 60 : 20;
    const float size = 0.02f * (float)bedGrains + 0.2f;
    const swWorldDef def = sample_world_def(&o, sample_vec3(size, o.full ? 1.2f : 0.8f, size), o.full ? 300000u : 30000u);
    swWorldId w;
    Scene sc;
    swFaucetDef f = swDefaultFaucetDef();
    swModelParams p;
    int status;

    SAMPLE_CHECK(swCreateWorld(&def, &w));
    p = sample_params(w);
    sc.cx = sc.cz = 0.5f * size;
    sc.wThreshold = p.w_threshold;
    add_pile(w, sc.cx, sc.cz, bedGrains, bedLayers, pileGrains);

    /* the nozzle a little off the pile's axis, pouring down onto its flank */
    f.position = sample_vec3(sc.cx + (o.full ? 0.1f : 0.05f), o.full ? 1.0f : 0.6f, sc.cz);
    f.direction = sample_vec3(0.0f, -1.0f, 0.0f);
    f.speed = 1.0f;
    f.radius = o.full ? 0.05f : 0.025f;
    f.rate = o.full ? 5000.0f : 600.0f;
    SAMPLE_CHECK(swWorld_CreateFaucet(w, &f, &sc.faucet));

    sample_print_header("faucet_on_sand (paper Fig. 6)",
                        "a faucet pours water on a sand pile; watch water move from fluid into sand", w, &o);
    printf("  faucet: %.0f particles/s at %.1f m/s through a %.0f mm nozzle, %.1f m above the floor\n",
           (double)f.rate, (double)f.speed, (double)f.radius * 1e3, (double)f.position.y);
    status = sample_run(w, &o, " emitted   in_sand pile_top", measure, NULL, &sc);
    {
        const swStats s = sample_stats(w);
        const double poured = s.waterEmitted;
        printf("  absorbed      %.6f of %.6f poured (%.1f%%) is in the sand; %u grains wet, %u overwet\n",
               s.waterInSand, poured, poured > 0.0 ? 100.0 * (s.waterInSand / poured) : 0.0,
               (unsigned)s.wetCount, (unsigned)s.overwetCount);
    }
    SAMPLE_CHECK(swDestroyWorld(w));
    return status;
}
