/* Fig. 1 of the paper: a pile of dry grains settles. The grains start as a cone at a 35 degree slope,
 * loosely packed with a small jitter, and settle under gravity. The paper's friction (eq. 12) has a
 * fixed size and cannot hold a slope still (SPEC section 2), so the pile keeps creeping flatter: the
 * columns give its top, its mean height, its spread (RMS distance from the axis) and its slope
 * (top over the radius that holds 95% of the grains).
 *
 * Default: about 4k grains.  --full: about 16k grains as in the paper.
 *
 *   pile_of_sand [--frames N] [--threads N] [--full] [--every N]
 */
#include "sample_common.h"

typedef struct Scene {
    float cx, cz, wThreshold;
} Scene;

static int compare_float(const void* a, const void* b)
{
    const float x = *(const float*)a, y = *(const float*)b;
    return x < y ? -1 : x > y ? 1 : 0;
}

static void measure(swWorldId w, void* user, char* buf, size_t size)
{
    const Scene* sc = (const Scene*)user;
    SampleView v = sample_map(w);
    const SandShape s = sample_sand_shape(&v, -1e9f, 1e9f, -1e9f, 1e9f, sc->cx, sc->cz, -1, sc->wThreshold);
    float* r = (float*)malloc(sizeof(float) * (v.count + 1));
    uint32_t i, n = 0;
    float r95 = 0.0f;
    for (i = 0; i < v.count; ++i)
        if (v.phase[i] == SW_PHASE_SAND) {
            const float dx = v.pos[4 * (size_t)i] - sc->cx, dz = v.pos[4 * (size_t)i + 2] - sc->cz;
            r[n++] = sqrtf(dx * dx + dz * dz);
        }
    sample_unmap(w);
    if (n) {
        qsort(r, n, sizeof(float), compare_float);
        r95 = r[(size_t)(0.95 * (n - 1))];
    }
    free(r);
    snprintf(buf, size, "%7.4f %7.4f %7.4f %7.4f %6.1f", (double)s.top, (double)s.meanY, (double)s.spread,
             (double)r95, r95 > 0.0f ? atan2((double)s.top, (double)r95) * 57.29578 : 0.0);
}

/* Jittered grains (spacing 2.1 R) inside a cone standing on the floor. Returns the count added. */
static uint32_t add_cone(swWorldId w, float cx, float cz, float radius, float height)
{
    const float R = 0.01f, s = 2.1f * R;
    const int n = (int)(2.0f * radius / s) + 1, ny = (int)(height / s) + 1;
    float* pos = (float*)malloc(sizeof(float) * 3 * (size_t)n * n * ny);
    uint32_t state = 12345u, count = 0, added = 0;
    int i, j, k;
    swParticlesDef d = swDefaultParticlesDef();
    for (j = 0; j < ny; ++j)
        for (k = 0; k < n; ++k)
            for (i = 0; i < n; ++i) {
                const float y = ((float)j + 0.5f) * s;
                const float x = cx - radius + ((float)i + 0.5f) * s, z = cz - radius + ((float)k + 0.5f) * s;
                const float rmax = radius * (1.0f - y / height);
                float jitter[3];
                int a;
                if ((x - cx) * (x - cx) + (z - cz) * (z - cz) > rmax * rmax) continue;
                for (a = 0; a < 3; ++a) {
                    state = state * 1664525u + 1013904223u;
                    jitter[a] = ((float)(state >> 8) / 16777216.0f - 0.5f) * 0.08f * R;
                }
                pos[3 * count + 0] = x + jitter[0];
                pos[3 * count + 1] = y + jitter[1];
                pos[3 * count + 2] = z + jitter[2];
                ++count;
            }
    d.phase = SW_PHASE_SAND;
    d.count = count;
    d.positions = pos;
    SAMPLE_CHECK(swWorld_AddParticles(w, &d, &added));
    free(pos);
    return added;
}

int main(int argc, char** argv)
{
    const SampleOptions o = sample_parse(argc, argv, "Fig. 1: a pile of dry grains settles", 180);
    /* a cone at 35 degrees holding about 4k (16k) grains at spacing 2.1 R */
    const float radius = o.full ? 0.587f : 0.37f, height = radius * 0.7f;
    const float size = 2.0f * radius + 0.4f;
    const swWorldDef def = sample_world_def(&o, sample_vec3(size, height + 0.2f, size), o.full ? 20000u : 6000u);
    swWorldId w;
    Scene sc;
    swModelParams p;
    int status;

    SAMPLE_CHECK(swCreateWorld(&def, &w));
    p.structSize = sizeof p;
    SAMPLE_CHECK(swWorld_GetParams(w, &p));
    sc.cx = sc.cz = 0.5f * size;
    sc.wThreshold = p.w_threshold;
    add_cone(w, sc.cx, sc.cz, radius, height);
    sample_print_header("pile_of_sand (paper Fig. 1)", "a cone of dry grains settles (and, with the paper's friction, creeps)",
                        w, &o);
    status = sample_run(w, &o, "    top   meanY  spread     r95  slope", measure, NULL, &sc);
    SAMPLE_CHECK(swDestroyWorld(w));
    return status;
}
