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

/* A cone standing on the floor: its axis, base radius and height. */
typedef struct Cone {
    float cx, cz, radius, height;
} Cone;

static int inside_cone(float x, float y, float z, const void* user)
{
    const Cone* c = (const Cone*)user;
    const float rmax = c->radius * (1.0f - y / c->height);
    return (x - c->cx) * (x - c->cx) + (z - c->cz) * (z - c->cz) <= rmax * rmax;
}

/* Jittered grains (spacing 2.1 R) inside the cone. Returns the count added. */
static uint32_t add_cone(swWorldId w, const Cone* c)
{
    const float s = 2.1f * sample_info(w).particleRadius;
    return sample_add_jittered_shape(w, sample_vec3(c->cx - c->radius, 0.0f, c->cz - c->radius),
                                     sample_vec3(c->cx + c->radius, c->height, c->cz + c->radius), s, inside_cone, c,
                                     0.0f, 1u);
}

int main(int argc, char** argv)
{
    SampleOptions o = sample_parse(argc, argv, "Fig. 1: a pile of dry grains settles", 180);
    /* a cone at 35 degrees holding about 4k (16k) grains at spacing 2.1 R */
    const float radius = o.full ? 0.587f : 0.37f, height = radius * 0.7f;
    const float size = 2.0f * radius + 0.4f;
    const swWorldDef def = sample_world_def(&o, sample_vec3(size, height + 0.2f, size), o.full ? 20000u : 6000u);
    swWorldId w;
    Scene sc;
    swModelParams p;
    int status;

    SAMPLE_CHECK(swCreateWorld(&def, &w));
    p = sample_params(w);
    sc.cx = sc.cz = 0.5f * size;
    sc.wThreshold = p.w_threshold;
    const Cone cone = {sc.cx, sc.cz, radius, height};
    add_cone(w, &cone);
    sample_print_header("pile_of_sand (paper Fig. 1)", "a cone of dry grains settles (and, with the paper's friction, creeps)",
                        w, &o);
    status = sample_run(w, &o, "    top   meanY  spread     r95  slope", measure, NULL, &sc);
    SAMPLE_CHECK(swDestroyWorld(w));
    return status;
}
