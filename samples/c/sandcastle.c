/* A wet sandcastle stands, then a wave washes it away (issue 3: sand that holds its shape). A tower
 * (a cone cut flat at the top) inside a ring wall, built of slightly wet grains (w = 0.2) on a jittered
 * lattice, stands on the floor for 10 s; the static model's friction and capillary cohesion hold it.
 * Then a block of water (as in the paper's Fig. 9) is dropped beside it: it breaks over the wall and
 * the tower, soaks the grains until they are overwet (no cohesion left) and washes the castle away.
 * The columns give the castle's height (the top of its 10th-highest grain over the tower's
 * footprint), the share of that height kept since 0 s, the share of the grains still inside the
 * wall's outer radius, and the water in the sand.
 *
 * Default: 1.3k grains, then 15.6k fluid particles.  --full: the castle and the wave twice as large
 * (10k grains, 125k fluid).
 *
 *   sandcastle [--stand S] [--after S] [--wetness W] [--model M] [--full] [--frames N] [--every N]
 *
 * The model is static unless --model says otherwise (--model paper shows the paper's model letting the
 * castle slump while it should stand). samples/python/sandcastle.py is the same scene.
 */
#include "sample_common.h"

#define TOP_RANK 10 /* the height is the top of the 10th-highest grain: a few loose grains on top do not count */

typedef struct Castle {
    float cx, cz;         /* axis, m */
    float rb, rt, ht;     /* tower: base radius, top radius, height */
    float r0, r1, hw;     /* wall: inner and outer radius, height */
} Castle;

typedef struct Scene {
    Castle castle;
    float stand, after, wetness;
    int waveFrame, waveAdded;
    float k;              /* 1, or 2 with --full */
    float waterHi[3];     /* the block of water: x from 0.01 k to waterHi */
    float h0;             /* height at 0 s */
    double waveTime;
    float waveHeight, waveInside;
} Scene;

static int castle_inside(float x, float y, float z, const void* user)
{
    const Castle* c = (const Castle*)user;
    const float dx = x - c->cx, dz = z - c->cz;
    const float r = sqrtf(dx * dx + dz * dz);
    const int tower = y <= c->ht && r <= c->rb + (c->rt - c->rb) * y / c->ht;
    const int wall = y <= c->hw && r >= c->r0 && r <= c->r1;
    return tower || wall;
}

/* The castle's height (m) and the share of its grains inside the wall's outer radius. */
static void measure_castle(swWorldId w, const Castle* c, float* height, float* inside)
{
    const float R = sample_info(w).particleRadius;
    float tops[TOP_RANK];
    uint32_t i, grains = 0, in = 0;
    int n = 0, m;
    swBufferView rb;
    SampleView v = sample_map(w);
    SAMPLE_CHECK(swWorld_MapBuffer(w, SW_BUFFER_RADIUS, &rb));
    for (i = 0; i < v.count; ++i) {
        const float* x = v.pos + 4 * (size_t)i;
        const float dx = x[0] - c->cx, dz = x[2] - c->cz;
        const float r = sqrtf(dx * dx + dz * dz);
        if (v.phase[i] != SW_PHASE_SAND) continue;
        ++grains;
        if (r <= c->r1 + R) ++in;
        if (r <= c->rb) {
            /* keep the TOP_RANK highest tops, highest first */
            const float top = x[1] + ((const float*)rb.data)[i];
            if (n < TOP_RANK) ++n;
            else if (top <= tops[n - 1]) continue;
            for (m = n - 1; m > 0 && tops[m - 1] < top; --m) tops[m] = tops[m - 1];
            tops[m] = top;
        }
    }
    SAMPLE_CHECK(swWorld_UnmapBuffer(w, SW_BUFFER_RADIUS));
    sample_unmap(w);
    *height = n == TOP_RANK ? tops[TOP_RANK - 1] : 0.0f;
    *inside = grains ? (float)in / (float)grains : 0.0f;
}

static void measure(swWorldId w, void* user, char* buf, size_t size)
{
    const Scene* sc = (const Scene*)user;
    const swStats s = sample_stats(w);
    float h, inside;
    measure_castle(w, &sc->castle, &h, &inside);
    snprintf(buf, size, "%7.3f %6.3f %7.3f %9.4f", (double)h, sc->h0 > 0.0f ? (double)(h / sc->h0) : 0.0,
             (double)inside, s.waterInSand);
}

static void before(swWorldId w, void* user, int frame)
{
    Scene* sc = (Scene*)user;
    swBoxDef b;
    uint32_t added = 0;
    swStats s;
    if (frame != sc->waveFrame + 1) return;
    s = sample_stats(w);
    sc->waveTime = s.time;
    measure_castle(w, &sc->castle, &sc->waveHeight, &sc->waveInside);
    b = sample_box(0.01f * sc->k, 0.0f, 0.0f, sc->waterHi[0], sc->waterHi[1], sc->waterHi[2]);
    SAMPLE_CHECK(swWorld_AddWaterBox(w, &b, &added));
    sc->waveAdded = 1;
    printf("  wave: %u fluid particles dropped at t = %.3f s, x in [%.2f, %.2f] m, %.2f m high\n", (unsigned)added,
           s.time, (double)(0.01f * sc->k), (double)sc->waterHi[0], (double)sc->waterHi[1]);
    fflush(stdout);
}

static int scene_option(int argc, char** argv, int* i, void* user)
{
    Scene* sc = (Scene*)user;
    const char* a = argv[*i];
    if (strcmp(a, "--stand") == 0) sc->stand = sample_float_arg(argc, argv, i, a, 0.0f, 1e6f);
    else if (strcmp(a, "--after") == 0) sc->after = sample_float_arg(argc, argv, i, a, 0.0f, 1e6f);
    else if (strcmp(a, "--wetness") == 0) sc->wetness = sample_float_arg(argc, argv, i, a, 0.0f, 1e3f);
    else return 0;
    return 1;
}

int main(int argc, char** argv)
{
    Scene sc;
    SampleOptions o;
    swWorldDef def;
    swWorldId w;
    swModelParams p;
    Castle* c = &sc.castle;
    float length, height, width, R, spacing, extent, hEnd, insideEnd;
    int status;
    swStats s;

    memset(&sc, 0, sizeof sc);
    sc.stand = 10.0f;
    sc.after = 2.0f;
    sc.wetness = 0.2f;
    o = sample_parse_extra(argc, argv, "A wet sandcastle stands for 10 s, then a wave washes it away", 720,
                           "  --stand S     seconds the castle stands before the wave (default 10)\n"
                           "  --after S     seconds simulated after the wave (default 2)\n"
                           "  --wetness W   wetness of the castle's grains (default 0.2)\n"
                           "  (the model is static unless --model says otherwise)\n",
                           scene_option, &sc);
    if (!o.framesGiven) o.frames = (int)floor((sc.stand + sc.after) / o.dt + 0.5);
    sc.waveFrame = (int)floor(sc.stand / o.dt + 0.5); /* the wave is added after this many frames */
    if (o.model == SW_MODEL_DEFAULT) o.model = SW_MODEL_STATIC;
    sc.k = o.full ? 2.0f : 1.0f;
    length = 1.1f * sc.k;
    height = 0.6f * sc.k;
    width = 0.5f * sc.k;
    sc.waterHi[0] = 0.13f * sc.k;
    sc.waterHi[1] = 0.26f * sc.k;
    sc.waterHi[2] = width;
    c->cx = 0.6f * sc.k;
    c->cz = 0.5f * width;
    c->rb = 0.12f * sc.k;
    c->rt = 0.07f * sc.k;
    c->ht = 0.24f * sc.k;
    c->r0 = 0.17f * sc.k;
    c->r1 = 0.21f * sc.k;
    c->hw = 0.08f * sc.k;

    def = sample_world_def(&o, sample_vec3(length, height, width), o.full ? 150000u : 20000u);
    SAMPLE_CHECK(swCreateWorld(&def, &w));
    p = sample_params(w);
    R = sample_info(w).particleRadius;
    /* Sites 2.1 wet radii apart: the grains start 0.1 r apart, as in the other samples' 2.1 R lattice. */
    spacing = 2.1f * (R - p.k_r * sc.wetness);
    extent = c->r1 + R;
    sample_add_jittered_shape(w, sample_vec3(c->cx - extent, 0.0f, c->cz - extent),
                              sample_vec3(c->cx + extent, c->ht + R, c->cz + extent), spacing, castle_inside, c,
                              sc.wetness, 1u);
    measure_castle(w, c, &sc.h0, &insideEnd);

    sample_print_header("sandcastle", "a wet sandcastle stands, then a wave washes it away", w, &o);
    printf("  castle: tower %.2f m to %.2f m radius, %.2f m high; wall %.2f-%.2f m radius, %.2f m high; wetness %.2f "
           "(w_threshold %.2f), lattice %.3f R; the wave after %.3g s\n",
           (double)c->rb, (double)c->rt, (double)c->ht, (double)c->r0, (double)c->r1, (double)c->hw,
           (double)sc.wetness, (double)p.w_threshold, (double)(spacing / R), (double)sc.stand);
    status = sample_run(w, &o, " height   keep  inside   in_sand", measure, before, &sc);

    s = sample_stats(w);
    measure_castle(w, c, &hEnd, &insideEnd);
    printf("castle:\n");
    printf("  height        %.3f m at 0 s", (double)sc.h0);
    if (sc.waveAdded && sc.h0 > 0.0f) {
        printf(", %.3f m at %.3f s before the wave (%.1f%% kept: %s, >= 90%% wanted)", (double)sc.waveHeight,
               sc.waveTime, 100.0 * sc.waveHeight / sc.h0, sc.waveHeight >= 0.9f * sc.h0 ? "stood" : "did NOT stand");
        printf(", %.3f m at %.3f s (%.1f%%: %s)\n", (double)hEnd, s.time, 100.0 * hEnd / sc.h0,
               hEnd < 0.5f * sc.h0 ? "washed away" : "still standing");
        printf("  grains        %.1f%% inside the wall's outer radius before the wave, %.1f%% at the end\n",
               100.0 * sc.waveInside, 100.0 * insideEnd);
    } else if (sc.h0 > 0.0f) {
        printf(", %.3f m at %.3f s (%.1f%% kept: %s); no wave yet\n", (double)hEnd, s.time, 100.0 * hEnd / sc.h0,
               hEnd >= 0.9f * sc.h0 ? "standing" : "NOT standing");
    } else {
        printf("\n");
    }
    SAMPLE_CHECK(swDestroyWorld(w));
    return status;
}
