/* Rendering benchmark: a faucet-on-sand scene of about 20k particles (paper Fig. 6), stepped on a
 * backend and drawn headless with swWorld_RenderImage; prints milliseconds per frame for the
 * simulation and for the rendering, then the rendering again with layers switched off one at a
 * time (what each costs), and the particle counts. A program that prints numbers, not a test.
 *
 *   render_bench [--width W] [--height H] [--frames N] [--warmup N] [--backend cpu|gl|auto]
 *                [--png FILE.rgba]
 */
#if !defined(_POSIX_C_SOURCE) || _POSIX_C_SOURCE < 199309L
#  undef _POSIX_C_SOURCE
#  define _POSIX_C_SOURCE 199309L
#endif

#include <sandwater/sandwater.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

static void check(swResult r, const char* what)
{
    if (r != SW_OK) {
        fprintf(stderr, "error: %s failed: %s (%s)\n", what, swResultName(r), swGetLastError());
        exit(1);
    }
}
#define CHECK(call) check((call), #call)

static swVec3 vec3(float x, float y, float z)
{
    swVec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static swBoxDef box(float x0, float y0, float z0, float x1, float y1, float z1)
{
    swBoxDef b = swDefaultBoxDef();
    b.lo = vec3(x0, y0, z0);
    b.hi = vec3(x1, y1, z1);
    return b;
}

/* Mean milliseconds of `reps` renders with these layers. */
static double time_render(swWorldId w, swRenderDef def, uint32_t layers, uint32_t width, uint32_t height,
                          uint8_t* rgba, int reps)
{
    double t0;
    int k;
    def.layers = layers;
    CHECK(swWorld_RenderImage(w, &def, width, height, rgba)); /* sizes its targets first */
    t0 = now_ms();
    for (k = 0; k < reps; ++k) CHECK(swWorld_RenderImage(w, &def, width, height, rgba));
    return (now_ms() - t0) / reps;
}

int main(int argc, char** argv)
{
    uint32_t width = 1280, height = 720;
    int frames = 10, warmup = 45, i, layer;
    const char* dump = NULL;
    swWorldDef def = swDefaultWorldDef();
    swWorldId w;
    swFaucetDef faucet = swDefaultFaucetDef();
    swEmitterId emitter;
    swRenderDef render = swDefaultRenderDef();
    swStats stats;
    swWorldInfo info;
    uint8_t* rgba;
    double stepMs = 0.0, renderMs = 0.0;
    const float d = 0.02f; /* grain diameter 2R */

    def.backend = SW_BACKEND_CPU;
    for (i = 1; i < argc; ++i) {
        if (!strcmp(argv[i], "--width") && i + 1 < argc) width = (uint32_t)atoi(argv[++i]);
        else if (!strcmp(argv[i], "--height") && i + 1 < argc) height = (uint32_t)atoi(argv[++i]);
        else if (!strcmp(argv[i], "--frames") && i + 1 < argc) frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--warmup") && i + 1 < argc) warmup = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--png") && i + 1 < argc) dump = argv[++i];
        else if (!strcmp(argv[i], "--backend") && i + 1 < argc) {
            ++i;
            def.backend = !strcmp(argv[i], "gl") ? SW_BACKEND_GL : !strcmp(argv[i], "auto") ? SW_BACKEND_AUTO : SW_BACKEND_CPU;
        } else {
            printf("usage: %s [--width W] [--height H] [--frames N] [--warmup N] [--backend cpu|gl|auto] [--png FILE.rgba]\n"
                   "  (--png writes the last frame's raw RGBA, top row first)\n", argv[0]);
            return !strcmp(argv[i], "--help") ? 0 : 1;
        }
    }
    if (frames < 1) frames = 1;

    /* A bed 50 x 50 grains, 6 deep, under a stepped pile, and a faucet pouring onto the pile. */
    def.domainMax = vec3(1.2f, 0.8f, 1.2f);
    def.maxParticles = 60000;
    CHECK(swCreateWorld(&def, &w));
    {
        swBoxDef b = box(0.6f - 25 * d, 0.0f, 0.6f - 25 * d, 0.6f + 25 * d, 6 * d, 0.6f + 25 * d);
        int l;
        CHECK(swWorld_AddSandBox(w, &b, NULL));
        for (l = 0; 24 - 2 * l > 0; ++l) {
            const float half = 0.5f * d * (float)(24 - 2 * l);
            b = box(0.6f - half, (float)(6 + l) * d, 0.6f - half, 0.6f + half, (float)(7 + l) * d, 0.6f + half);
            CHECK(swWorld_AddSandBox(w, &b, NULL));
        }
    }
    faucet.position = vec3(0.66f, 0.55f, 0.6f);
    faucet.direction = vec3(0.0f, -1.0f, 0.0f);
    faucet.speed = 1.5f;
    faucet.radius = 0.04f;
    faucet.rate = 6000.0f;
    CHECK(swWorld_CreateFaucet(w, &faucet, &emitter));
    CHECK(swWorld_GetInfo(w, &info));
    rgba = (uint8_t*)malloc((size_t)width * height * 4);
    if (!rgba) return 1;

    for (i = 0; i < warmup; ++i) CHECK(swWorld_Step(w, 1.0f / 60.0f, 0)); /* water in the air and in the sand */
    for (i = 0; i < frames; ++i) {
        double t0 = now_ms();
        CHECK(swWorld_Step(w, 1.0f / 60.0f, 0));
        stepMs += now_ms() - t0;
        t0 = now_ms();
        CHECK(swWorld_RenderImage(w, &render, width, height, rgba));
        renderMs += now_ms() - t0;
    }
    CHECK(swWorld_GetStats(w, &stats));
    printf("render_bench: faucet on sand, %u particles (%u sand: %u wet, %u overwet; %u fluid), %u x %u\n",
           (unsigned)stats.particleCount, (unsigned)stats.sandCount, (unsigned)stats.wetCount,
           (unsigned)stats.overwetCount, (unsigned)stats.fluidCount, (unsigned)width, (unsigned)height);
    printf("  simulation on %s (%s): %.1f ms per frame (1/60 s, %u substeps)\n", info.backendName, info.renderer,
           stepMs / frames, (unsigned)stats.lastSubsteps);
    printf("  rendering (first frame after each step): %.1f ms per frame\n", renderMs / frames);
    {
        static const struct { const char* name; uint32_t layers; } sets[] = {
            {"every layer", SW_RENDER_ALL},
            {"without ssao", SW_RENDER_ALL & ~SW_RENDER_SSAO},
            {"without water", SW_RENDER_ALL & ~SW_RENDER_WATER},
            {"sand only", SW_RENDER_SAND},
            {"background only", 0},
        };
        for (layer = 0; layer < (int)(sizeof sets / sizeof sets[0]); ++layer)
            printf("  rendering, %-16s %.1f ms\n", sets[layer].name,
                   time_render(w, render, sets[layer].layers, width, height, rgba, 3));
    }
    if (dump) {
        FILE* f = fopen(dump, "wb");
        CHECK(swWorld_RenderImage(w, &render, width, height, rgba));
        if (f) {
            fwrite(rgba, 1, (size_t)width * height * 4, f);
            fclose(f);
        }
    }
    free(rgba);
    CHECK(swDestroyWorld(w));
    return 0;
}
