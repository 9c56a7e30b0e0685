/* sandwater_state_hash: a hash of every particle array after a fixed run of a mixed scene, to show
 * that a change which should not change behaviour (a refactor, a move of code) leaves every bit as
 * it was. Run it before and after the change, on the same machine, and compare the lines.
 *
 * The scene (0.3 x 0.4 x 0.3 m, R = 1 cm, seed 7): a bed of 10 x 4 x 10 jittered grains on the
 * floor, a third of them wet and a tenth overwet (spreading from the first substep), sliding at
 * 0.2 m/s; a block of 6 x 5 x 6 fluid particles falling on it; a faucet pouring 3000 particles/s;
 * a kinematic box sweeping through the bed, a kinematic sphere spinning in it and a static capsule
 * and a tilted plane (every collider shape, moving and not). 400 substeps of 125 us.
 *
 * For each backend and granular model asked for it prints one line: the particle count, then an
 * FNV-1a hash of each array in the world's own order (positions, velocities, wetness, radius,
 * phase, ids, angular velocities: order included, so a different sort shows), then one of the stats
 * (counts and water totals).
 *
 *   sandwater_state_hash [--backend cpu,gl] [--model paper,static] [--substeps 400] [--dump FILE]
 */
#include <sandwater/sandwater.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define R 0.01f

static uint32_t rng_state = 2024u;
static float jitter(void) { /* [-0.5, 0.5), the same on every platform */
    rng_state = rng_state * 1664525u + 1013904223u;
    return (float)(rng_state >> 8) * (1.0f / 16777216.0f) - 0.5f;
}

static uint64_t fnv1a(uint64_t h, const void* data, size_t bytes) {
    const uint8_t* p = (const uint8_t*)data;
    size_t i;
    for (i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

static int check(swResult r, const char* what) {
    if (r != SW_OK) fprintf(stderr, "error: %s: %s\n", what, swGetLastError());
    return r == SW_OK;
}

/* The hash of one buffer's `bytes` leading bytes per particle (the padding of vec4 strides left out). */
static uint64_t hash_buffer(swWorldId w, swBufferType type, size_t bytes) {
    swBufferView v;
    uint64_t h = 14695981039346656037ull;
    uint32_t i;
    if (!check(swWorld_MapBuffer(w, type, &v), "map")) return 0;
    for (i = 0; i < v.count; ++i) h = fnv1a(h, (const uint8_t*)v.data + (size_t)i * v.stride, bytes);
    swWorld_UnmapBuffer(w, type);
    return h;
}

static const char* dump_path = NULL;

/* --dump FILE: every particle as text (id, phase, position, velocity, wetness), in the world's order. */
static void dump(swWorldId w, const char* tag) {
    swBufferView pos, vel, wet, ph, ids;
    uint32_t i;
    char path[1024];
    FILE* f;
    snprintf(path, sizeof path, "%s.%s", dump_path, tag);
    f = fopen(path, "w");
    if (!f) return;
    swWorld_MapBuffer(w, SW_BUFFER_POSITIONS, &pos);
    swWorld_MapBuffer(w, SW_BUFFER_VELOCITIES, &vel);
    swWorld_MapBuffer(w, SW_BUFFER_WETNESS, &wet);
    swWorld_MapBuffer(w, SW_BUFFER_PHASE, &ph);
    swWorld_MapBuffer(w, SW_BUFFER_IDS, &ids);
    for (i = 0; i < pos.count; ++i) {
        const float* x = (const float*)((const uint8_t*)pos.data + (size_t)i * pos.stride);
        const float* v = (const float*)((const uint8_t*)vel.data + (size_t)i * vel.stride);
        fprintf(f, "%u %u %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", ((const uint32_t*)ids.data)[i],
                (unsigned)((const uint8_t*)ph.data)[i], x[0], x[1], x[2], v[0], v[1], v[2], ((const float*)wet.data)[i]);
    }
    swWorld_UnmapBuffer(w, SW_BUFFER_POSITIONS);
    swWorld_UnmapBuffer(w, SW_BUFFER_VELOCITIES);
    swWorld_UnmapBuffer(w, SW_BUFFER_WETNESS);
    swWorld_UnmapBuffer(w, SW_BUFFER_PHASE);
    swWorld_UnmapBuffer(w, SW_BUFFER_IDS);
    fclose(f);
}

static int run(swBackend backend, swModel model, int substeps) {
    swWorldDef def = swDefaultWorldDef();
    swWorldId w;
    swParticlesDef sand = swDefaultParticlesDef();
    swBoxDef water = swDefaultBoxDef();
    swFaucetDef faucet = swDefaultFaucetDef();
    swColliderDef box = swDefaultColliderDef(), ball = swDefaultColliderDef(), capsule = swDefaultColliderDef(),
                  plane = swDefaultColliderDef();
    swStats s;
    swEmitterId tap;
    swColliderId id;
    float pos[3 * 400], vel[3 * 400], wet[400];
    uint32_t n = 0;
    int x, y, z, done;
    uint64_t hs;

    def.backend = backend;
    def.model = model;
    def.particleRadius = R;
    def.seed = 7;
    def.domainMin = (swVec3){0, 0, 0};
    def.domainMax = (swVec3){0.3f, 0.4f, 0.3f};
    def.maxParticles = 20000;
    def.params = swDefaultModelParams(R);
    if (!check(swCreateWorld(&def, &w), backend == SW_BACKEND_GL ? "gl world" : "cpu world")) return 0;

    rng_state = 2024u;
    for (y = 0; y < 4; ++y)
        for (z = 0; z < 10; ++z)
            for (x = 0; x < 10; ++x) {
                pos[3 * n + 0] = 0.05f + (2 * x + 1) * R + 0.06f * R * jitter();
                pos[3 * n + 1] = (2 * y + 1) * R + 0.06f * R * jitter();
                pos[3 * n + 2] = 0.05f + (2 * z + 1) * R + 0.06f * R * jitter();
                vel[3 * n + 0] = 0.2f;
                vel[3 * n + 1] = 0.0f;
                vel[3 * n + 2] = 0.0f;
                wet[n] = (n % 10 == 3) ? 0.6f : (n % 3 == 1) ? 0.2f : 0.0f;
                ++n;
            }
    sand.phase = SW_PHASE_SAND;
    sand.count = n;
    sand.positions = pos;
    sand.velocities = vel;
    sand.wetness = wet;
    if (!check(swWorld_AddParticles(w, &sand, NULL), "sand")) return 0;

    water.lo = (swVec3){0.06f, 0.09f, 0.06f};
    water.hi = (swVec3){0.06f + 12 * R, 0.09f + 10 * R, 0.06f + 12 * R};
    water.velocity = (swVec3){0, -0.3f, 0};
    if (!check(swWorld_AddWaterBox(w, &water, NULL), "water")) return 0;

    faucet.position = (swVec3){0.2f, 0.2f, 0.2f};
    faucet.direction = (swVec3){0.2f, -1, 0.1f};
    faucet.speed = 3.0f;
    faucet.radius = 2 * R;
    faucet.rate = 3000.0f;
    if (!check(swWorld_CreateFaucet(w, &faucet, &tap), "faucet")) return 0;

    box.shape = SW_SHAPE_BOX;
    box.position = (swVec3){0.04f, 0.05f, 0.15f};
    box.halfExtents = (swVec3){0.02f, 0.05f, 0.06f};
    box.rotation = (swQuat){0, 0.1305262f, 0, 0.9914449f}; /* 15 degrees about y */
    box.kinematic = 1;
    box.linearVelocity = (swVec3){0.5f, 0, 0};
    if (!check(swWorld_CreateCollider(w, &box, &id), "box")) return 0;
    ball.shape = SW_SHAPE_SPHERE;
    ball.position = (swVec3){0.2f, 0.06f, 0.1f};
    ball.radius = 0.03f;
    ball.kinematic = 1;
    ball.angularVelocity = (swVec3){0, 0, 20.0f};
    if (!check(swWorld_CreateCollider(w, &ball, &id), "sphere")) return 0;
    capsule.shape = SW_SHAPE_CAPSULE;
    capsule.position = (swVec3){0.15f, 0.1f, 0.22f};
    capsule.rotation = (swQuat){0.7071068f, 0, 0, 0.7071068f}; /* lying along z */
    capsule.radius = 0.02f;
    capsule.halfHeight = 0.04f;
    if (!check(swWorld_CreateCollider(w, &capsule, &id), "capsule")) return 0;
    plane.shape = SW_SHAPE_PLANE;
    plane.position = (swVec3){0.28f, 0.0f, 0.0f};
    plane.rotation = (swQuat){0, 0, 0.3826834f, 0.9238795f}; /* 45 degrees about z: a slope at +x */
    if (!check(swWorld_CreateCollider(w, &plane, &id), "plane")) return 0;

    for (done = 0; done + 20 <= substeps; done += 20)
        if (!check(swWorld_Step(w, 20 * 1.25e-4f, 20), "step")) return 0;
    if (substeps < 20 && !check(swWorld_Step(w, substeps * 1.25e-4f, (uint32_t)substeps), "step")) return 0;

    if (dump_path) dump(w, backend == SW_BACKEND_GL ? (model == SW_MODEL_PAPER ? "gl_paper" : "gl_static")
                                                     : (model == SW_MODEL_PAPER ? "cpu_paper" : "cpu_static"));
    if (!check(swWorld_GetStats(w, &s), "stats")) return 0;
    hs = 14695981039346656037ull;
    hs = fnv1a(hs, &s.particleCount, sizeof s.particleCount);
    hs = fnv1a(hs, &s.fluidCount, sizeof s.fluidCount);
    hs = fnv1a(hs, &s.sandCount, sizeof s.sandCount);
    hs = fnv1a(hs, &s.wetCount, sizeof s.wetCount);
    hs = fnv1a(hs, &s.overwetCount, sizeof s.overwetCount);
    hs = fnv1a(hs, &s.waterTotal, sizeof s.waterTotal);
    hs = fnv1a(hs, &s.waterInSand, sizeof s.waterInSand);
    printf("%-3s %-6s %5u particles (%u fluid, %u wet, %u overwet)  pos %016llx  vel %016llx  wet %016llx  "
           "radius %016llx  phase %016llx  ids %016llx  omega %016llx  stats %016llx\n",
           backend == SW_BACKEND_GL ? "gl" : "cpu", model == SW_MODEL_PAPER ? "paper" : "static", s.particleCount,
           s.fluidCount, s.wetCount, s.overwetCount,
           (unsigned long long)hash_buffer(w, SW_BUFFER_POSITIONS, 12),
           (unsigned long long)hash_buffer(w, SW_BUFFER_VELOCITIES, 12),
           (unsigned long long)hash_buffer(w, SW_BUFFER_WETNESS, 4),
           (unsigned long long)hash_buffer(w, SW_BUFFER_RADIUS, 4),
           (unsigned long long)hash_buffer(w, SW_BUFFER_PHASE, 1),
           (unsigned long long)hash_buffer(w, SW_BUFFER_IDS, 4),
           (unsigned long long)hash_buffer(w, SW_BUFFER_ANGULAR_VELOCITIES, 12), (unsigned long long)hs);
    swDestroyWorld(w);
    return 1;
}

int main(int argc, char** argv) {
    const char* backends = "cpu,gl";
    const char* models = "paper,static";
    int substeps = 400, ok = 1, a;
    for (a = 1; a < argc; ++a) {
        if (!strcmp(argv[a], "--backend") && a + 1 < argc) backends = argv[++a];
        else if (!strcmp(argv[a], "--model") && a + 1 < argc) models = argv[++a];
        else if (!strcmp(argv[a], "--substeps") && a + 1 < argc) substeps = atoi(argv[++a]);
        else if (!strcmp(argv[a], "--dump") && a + 1 < argc) dump_path = argv[++a];
        else {
            fprintf(stderr, "usage: %s [--backend cpu,gl] [--model paper,static] [--substeps 400] [--dump FILE]\n", argv[0]);
            return 2;
        }
    }
    if (substeps <= 0 || (substeps > 20 && substeps % 20)) {
        fprintf(stderr, "error: --substeps must be 1-20 or a multiple of 20\n");
        return 2;
    }
    if (strstr(backends, "cpu")) {
        if (strstr(models, "paper")) ok &= run(SW_BACKEND_CPU, SW_MODEL_PAPER, substeps);
        if (strstr(models, "static")) ok &= run(SW_BACKEND_CPU, SW_MODEL_STATIC, substeps);
    }
    if (strstr(backends, "gl")) {
        if (strstr(models, "paper")) ok &= run(SW_BACKEND_GL, SW_MODEL_PAPER, substeps);
        if (strstr(models, "static")) ok &= run(SW_BACKEND_GL, SW_MODEL_STATIC, substeps);
    }
    return ok ? 0 : 1;
}
