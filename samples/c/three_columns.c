/* Fig. 7 of the paper: three equal columns of grains dropped side by side, dry, wet (0 < w <=
 * w_threshold) and overwet (w > w_threshold). The wetness-scaled damper and friction (eqs. 11-12) and
 * the liquid bridge (eq. 13) make three different piles: the columns give each pile's top and its
 * spread (RMS distance of its grains from the column's axis).
 *
 * --model paper or --model static runs the comparison under either granular model: with the paper's
 * friction and bridge nothing stands still and the piles run out flat; the static model's friction,
 * rolling resistance and capillary cohesion hold each pile where it stops (samples/README.md gives
 * measured heights). The summary gives each column's height and spread at the start and the end.
 *
 * Each column is a box from swWorld_AddSandBox, in its default random packing.
 *
 * Default: 3 x 2.3k grains.  --full: 3 x 32k grains as in the paper.
 *
 *   three_columns [--model default|paper|static] [--frames N] [--threads N] [--full] [--every N]
 */
#include "sample_common.h"

typedef struct Scene {
    float cx[3], cz, pitch, wThreshold;
} Scene;

static void shapes(swWorldId w, const Scene* sc, SandShape s[3])
{
    int c;
    SampleView v = sample_map(w);
    for (c = 0; c < 3; ++c)
        s[c] = sample_sand_shape(&v, sc->cx[c] - 0.5f * sc->pitch, sc->cx[c] + 0.5f * sc->pitch, -1e9f, 1e9f,
                                 sc->cx[c], sc->cz, -1, sc->wThreshold);
    sample_unmap(w);
}

static void measure(swWorldId w, void* user, char* buf, size_t size)
{
    SandShape s[3];
    shapes(w, (const Scene*)user, s);
    snprintf(buf, size, "%7.3f %6.3f  %7.3f %6.3f  %7.3f %6.3f", (double)s[0].top, (double)s[0].spread,
             (double)s[1].top, (double)s[1].spread, (double)s[2].top, (double)s[2].spread);
}

int main(int argc, char** argv)
{
    SampleOptions o = sample_parse(argc, argv,
        "Fig. 7: columns dropped dry, wet and overwet make three different piles", 180);
    const int side = o.full ? 20 : 10, layers = o.full ? 80 : 23;
    const float s = 0.02f; /* the box holds side x layers x side grains of R = 1 cm */
    const float pitch = o.full ? 2.0f : 1.0f; /* far enough apart that the piles do not touch */
    const float depth = pitch;
    const float height = s * (float)layers + 0.3f;
    const swWorldDef def = sample_world_def(&o, sample_vec3(3.0f * pitch, height, depth), o.full ? 100000u : 8000u);
    swWorldId w;
    Scene sc;
    swModelParams p;
    float wetness[3];
    SandShape s0[3], s1[3];
    static const char* const names[3] = {"dry", "wet", "overwet"};
    int c, status;

    SAMPLE_CHECK(swCreateWorld(&def, &w));
    p = sample_params(w);
    sc.pitch = pitch;
    sc.cz = 0.5f * depth;
    sc.wThreshold = p.w_threshold;
    wetness[0] = 0.0f;                                   /* dry */
    wetness[1] = 0.6f * p.w_threshold;                   /* wet */
    wetness[2] = 0.5f * (p.w_threshold + p.w_max);       /* overwet */
    for (c = 0; c < 3; ++c) {
        sc.cx[c] = pitch * ((float)c + 0.5f);
        /* A box as a user makes one: swWorld_AddSandBox's default random packing. */
        swBoxDef box = swDefaultBoxDef();
        box.lo = sample_vec3(sc.cx[c] - 0.5f * s * (float)side, 0.05f, sc.cz - 0.5f * s * (float)side);
        box.hi = sample_vec3(sc.cx[c] + 0.5f * s * (float)side, 0.05f + s * (float)layers, sc.cz + 0.5f * s * (float)side);
        box.wetness = wetness[c];
        SAMPLE_CHECK(swWorld_AddSandBox(w, &box, NULL));
    }
    sample_print_header("three_columns (paper Fig. 7)", "dry, wet and overwet columns slump into different piles", w, &o);
    printf("  wetness: dry %.2f, wet %.2f, overwet %.2f (w_threshold %.2f, w_max %.2f)\n", (double)wetness[0],
           (double)wetness[1], (double)wetness[2], (double)p.w_threshold, (double)p.w_max);
    shapes(w, &sc, s0);
    status = sample_run(w, &o, "dry:top spread  wet:top spread  ovw:top spread", measure, NULL, &sc);
    shapes(w, &sc, s1);
    printf("columns (model %s): top of the highest grain, spread = RMS horizontal distance from the axis\n",
           sample_model_name(sample_info(w).model));
    for (c = 0; c < 3; ++c)
        printf("  %-8s w %.2f: height %.3f m -> %.3f m (%.0f%%), spread %.3f m -> %.3f m\n", names[c],
               (double)wetness[c], (double)s0[c].top, (double)s1[c].top,
               s0[c].top > 0.0f ? 100.0 * s1[c].top / s0[c].top : 0.0, (double)s0[c].spread, (double)s1[c].spread);
    SAMPLE_CHECK(swDestroyWorld(w));
    return status;
}
