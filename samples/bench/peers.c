/* sandwater on the peers' reference scenes (shared/peers/common.py, measured on Taichi by
 * shared/peers/run.sh): the same particle counts, spacing, support radius and time step, so that
 * the particle-steps per second printed here can be set beside Taichi's from the same machine.
 *
 *   sph  a 32 x 64 x 32 block of water (16k: 20 x 40 x 20) at spacing d = 0.02 m (R = d, h = 2d),
 *        in the corner of a tank 4x its width, 1.25x its height + h tall and as deep; sound speed
 *        60 m/s (k = 3600), mu = 2, fixed dt 1e-4 s; 10 warm-up steps, then the timed ones.
 *   dem  a dense column of spheres r = 0.005 m on a touching FCC lattice (20 x 40 x 20 cubic cells
 *        of 4, 64k; 16k: 13 x 24 x 13) with a 1e-3 r horizontal jitter, in a box 4x its footprint
 *        and 1.5x its height; k_s = 1e4 N/m, restitution 0.3, density 2500, friction 0.5, fixed
 *        dt 4e-5 s; 300 warm-up steps (the column loads its contacts), then the timed ones.
 *        Run under the paper's model (Taichi's law: spring-dashpot, regularised friction without
 *        history) and under the default static model (contact history, rolling resistance).
 *
 * What cannot be the same: sandwater's equation of state is linear (p = k (rho - rho0), Taichi's is
 * Tait's with gamma 7), its fluid mass is rho0 R^3 (Taichi's makes the lattice sum rho0), and the
 * paper model's friction is the paper's (eq. 12: k_t (1 + w_i + w_j), regularised), set to
 * friction 0.5 times a grain's weight. Each step is one substep: swWorld_Step(10 dt, 10) per call
 * (ten steps a call, as a game steps a frame), timed from the call to its stats read back.
 *
 * Prints one line per case in run.sh's format:
 *   RESULT sandwater sph 64k: N=65536 dt=0.0001 steps=100 s/step=... particle-steps/s=... threads=2
 *
 *   peers [--sizes 16k,64k] [--scenes sph,dem-paper,dem-static] [--steps N] [--threads N] [--backend cpu|gl]
 */
#define _POSIX_C_SOURCE 200809L

#include <sandwater/sandwater.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define CHUNK 10u

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static swVec3 vec3(float x, float y, float z)
{
    swVec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static int check(swResult r, const char* what)
{
    if (r == SW_OK) return 1;
    fprintf(stderr, "error: %s: %s (%s)\n", what, swResultName(r), swGetLastError());
    return 0;
}

/* A tiny deterministic generator for the jitter (the peers use numpy's; only its size matters). */
static float uniform(uint32_t* s)
{
    *s = *s * 1664525u + 1013904223u;
    return (float)((double)(*s >> 8) / 16777216.0 * 2.0 - 1.0);
}

typedef struct Case {
    const char* scene; /* sph, dem */
    const char* label; /* what the RESULT line calls it */
    swModel model;
    const char* size;
} Case;

/* Builds the case's world; returns 0 on failure. *dt gets the scene's fixed step. */
static int build(const Case* k, swBackend backend, int threads, swWorldId* out, float* dt, int* warmup)
{
    swWorldDef def = swDefaultWorldDef();
    swWorldId w;
    const int big = strcmp(k->size, "64k") == 0;
    def.backend = backend;
    def.threadCount = (uint32_t)threads;
    def.model = k->model;
    if (strcmp(k->scene, "sph") == 0) {
        const float d = 0.02f, h = 2.0f * d;
        const int nx = big ? 32 : 20, ny = big ? 64 : 40, nz = big ? 32 : 20;
        swBoxDef water = swDefaultBoxDef();
        def.particleRadius = d; /* water at spacing R, h = 2R */
        def.params = swDefaultModelParams(d);
        def.params.k = 60.0f * 60.0f;
        def.params.mu = 2.0f;
        def.domainMin = vec3(0, 0, 0);
        def.domainMax = vec3(4.0f * (float)nx * d, 1.25f * (float)ny * d + h, (float)nz * d);
        def.maxParticles = (uint32_t)(nx * ny * nz) + 16u;
        if (!check(swCreateWorld(&def, &w), "swCreateWorld")) return 0;
        water.lo = vec3(0, 0, 0);
        water.hi = vec3((float)nx * d, (float)ny * d, (float)nz * d);
        if (!check(swWorld_AddWaterBox(w, &water, NULL), "swWorld_AddWaterBox")) {
            swDestroyWorld(w);
            return 0;
        }
        *dt = 1e-4f;
        *warmup = 10;
    } else {
        const float r = 0.005f, rho = 2500.0f, kn = 1.0e4f, e = 0.3f;
        const int cx = big ? 20 : 13, cy = big ? 40 : 24, cz = big ? 20 : 13;
        const float a = 2.0f * r * sqrtf(2.0f); /* FCC cubic cell: nearest neighbours 2r apart */
        const float bx = 4.0f * (float)cx * a, by = 1.5f * (float)cy * a, bz = 4.0f * (float)cz * a;
        const double pi = 3.14159265358979323846, mass = rho * 4.0 / 3.0 * pi * r * r * r;
        const double le = log(e), zeta = -le / sqrt(pi * pi + le * le);
        const uint32_t n = (uint32_t)(4 * cx * cy * cz);
        static const float basis[4][3] = {{0, 0, 0}, {0.5f, 0.5f, 0}, {0.5f, 0, 0.5f}, {0, 0.5f, 0.5f}};
        float* pos = (float*)malloc(sizeof(float) * 3u * n);
        uint32_t seed = 1u, m = 0;
        swParticlesDef grains = swDefaultParticlesDef();
        int i, j, l, b;
        if (!pos) return 0;
        for (i = 0; i < cx; ++i)
            for (j = 0; j < cy; ++j)
                for (l = 0; l < cz; ++l)
                    for (b = 0; b < 4; ++b, ++m) {
                        pos[3 * m + 0] = ((float)i + basis[b][0]) * a + 0.5f * bx - 0.5f * (float)cx * a;
                        pos[3 * m + 1] = ((float)j + basis[b][1]) * a + r;
                        pos[3 * m + 2] = ((float)l + basis[b][2]) * a + 0.5f * bz - 0.5f * (float)cz * a;
                    }
        for (m = 0; m < n; ++m) {
            pos[3 * m + 0] += uniform(&seed) * 1e-3f * r;
            pos[3 * m + 2] += uniform(&seed) * 1e-3f * r;
        }
        def.particleRadius = r;
        def.params = swDefaultModelParams(r);
        def.params.grain_density = rho;
        def.params.k_s = kn;
        def.params.k_d = (float)(2.0 * zeta * sqrt(0.5 * mass * kn));
        def.params.k_t = (float)(0.5 * mass * 9.81);
        def.params.mu_s = 0.5f;
        def.domainMin = vec3(0, 0, 0);
        def.domainMax = vec3(bx, by, bz);
        def.maxParticles = n + 16u;
        if (!check(swCreateWorld(&def, &w), "swCreateWorld")) {
            free(pos);
            return 0;
        }
        grains.phase = SW_PHASE_SAND;
        grains.count = n;
        grains.positions = pos;
        if (!check(swWorld_AddParticles(w, &grains, NULL), "swWorld_AddParticles")) {
            free(pos);
            swDestroyWorld(w);
            return 0;
        }
        free(pos);
        *dt = 4e-5f;
        *warmup = 300;
    }
    *out = w;
    return 1;
}

static int run(const Case* k, swBackend backend, int threads, int steps)
{
    swWorldId w;
    swStats s;
    float dt;
    int warmup, done;
    double seconds = 0.0;
    if (!build(k, backend, threads, &w, &dt, &warmup)) return 0;
    memset(&s, 0, sizeof s);
    s.structSize = sizeof s;
    for (done = 0; done < warmup; done += (int)CHUNK)
        if (!check(swWorld_Step(w, dt * (float)CHUNK, CHUNK), "warm-up step")) goto fail;
    for (done = 0; done < steps; done += (int)CHUNK) {
        const double t0 = now_s();
        if (!check(swWorld_Step(w, dt * (float)CHUNK, CHUNK), "swWorld_Step") || !check(swWorld_GetStats(w, &s), "stats"))
            goto fail;
        seconds += now_s() - t0;
    }
    printf("RESULT sandwater %s %s: N=%u dt=%g steps=%d s/step=%.5f particle-steps/s=%.3e threads=%d backend=%s "
           "model=%s flags=0x%x\n",
           k->label, k->size, s.particleCount, (double)dt, done, seconds / done, (double)s.particleCount * done / seconds,
           threads, s.backend == SW_BACKEND_GL ? "gl" : "cpu", k->model == SW_MODEL_PAPER ? "paper" : "static",
           s.flags);
    fflush(stdout);
    swDestroyWorld(w);
    return 1;
fail:
    swDestroyWorld(w);
    return 0;
}

int main(int argc, char** argv)
{
    const char* sizes = "64k";
    const char* scenes = "sph,dem-paper,dem-static";
    int steps = 100, threads = 2, i, failed = 0;
    swBackend backend = SW_BACKEND_CPU;
    for (i = 1; i < argc; ++i) {
        const char* v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(argv[i], "--help") == 0) {
            printf("peers [--sizes 16k,64k] [--scenes sph,dem-paper,dem-static] [--steps N] [--threads N] "
                   "[--backend cpu|gl]\n");
            return 0;
        }
        if (!v) {
            fprintf(stderr, "error: %s needs a value (try --help)\n", argv[i]);
            return 2;
        }
        ++i;
        if (strcmp(argv[i - 1], "--sizes") == 0) sizes = v;
        else if (strcmp(argv[i - 1], "--scenes") == 0) scenes = v;
        else if (strcmp(argv[i - 1], "--steps") == 0) steps = atoi(v);
        else if (strcmp(argv[i - 1], "--threads") == 0) threads = atoi(v);
        else if (strcmp(argv[i - 1], "--backend") == 0) {
            if (strcmp(v, "cpu") == 0) backend = SW_BACKEND_CPU;
            else if (strcmp(v, "gl") == 0) backend = SW_BACKEND_GL;
            else {
                fprintf(stderr, "error: unknown backend \"%s\" (cpu, gl)\n", v);
                return 2;
            }
        } else {
            fprintf(stderr, "error: unknown option \"%s\" (try --help)\n", argv[i - 1]);
            return 2;
        }
    }
    if (steps < (int)CHUNK || threads < 0) {
        fprintf(stderr, "error: --steps wants at least %u, --threads 0 or more\n", CHUNK);
        return 2;
    }
    {
        static const char* const kSizes[2] = {"16k", "64k"};
        const Case cases[3] = {{"sph", "sph", SW_MODEL_STATIC, NULL},
                               {"dem", "dem", SW_MODEL_PAPER, NULL},
                               {"dem", "dem-static", SW_MODEL_STATIC, NULL}};
        static const char* const kNames[3] = {"sph", "dem-paper", "dem-static"};
        int z, c;
        for (z = 0; z < 2; ++z) {
            if (!strstr(sizes, kSizes[z])) continue;
            for (c = 0; c < 3; ++c) {
                Case k = cases[c];
                const char* hit = strstr(scenes, kNames[c]);
                if (!hit) continue;
                k.size = kSizes[z];
                if (!run(&k, backend, threads, steps)) failed = 1;
            }
        }
    }
    return failed;
}
