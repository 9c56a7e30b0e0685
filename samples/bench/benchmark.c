/* sandwater benchmark: throughput of each backend asked for, side by side, at several particle
 * counts, for sand only, water only and a mixed scene (a water block resting on a sand bed).
 *
 * Prints the machine, each backend's renderer (swWorldInfo.renderer), then per scene and size one
 * row with, for each backend: particle-substeps per second, milliseconds per substep, the
 * milliseconds a 1/60 s frame would take with the automatic substep, and bytes per particle
 * (swWorldInfo.bytesPerParticle); below it each backend's milliseconds per substep by pass (from
 * swStats.passMs). A backend that cannot be created here is reported with the library's message and
 * left out; a case that fails on one backend (e.g. out of memory at 1M) prints its error in that
 * backend's place. A program, not a test: it prints numbers.
 *
 *   benchmark [--sizes 16k,64k,256k] [--scenes sand,water,mixed] [--steps N] [--warmup N]
 *             [--substeps N] [--threads N] [--backend cpu,gl] [--model static|paper] [--readback]
 *
 * --readback times, instead, what an engine that draws from host copies pays a step for them (the
 * four buffers a picture needs: positions, radius, wetness, phase): a step alone; a step and then
 * swWorld_MapBuffer of the four (which waits for the GPU to finish the step); a step with the
 * asynchronous read-back (swWorld_PollReadback and swWorld_CopyReadback of what landed, then
 * swWorld_RequestReadback after the step: no wait). Each loop is timed whole, one after the other
 * on the same world, and so is the time spent in the read-back calls alone.
 *
 * Sizes the SPEC reports: 16k, 64k, 256k and 1M (--sizes 16k,64k,256k,1M); the default leaves out
 * 1M, which takes minutes per case on a small machine. Each timed step is
 * swWorld_Step(substeps * substepDt, substeps) with the automatic substep length of the scene, so
 * every substep is a full, stable one; the timed region ends after the step's stats are read back,
 * so that a backend whose step returns before its GPU work is done is still timed in full.
 */
#define _POSIX_C_SOURCE 200809L

#include <sandwater/sandwater.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define MAX_SIZES 8
#define MAX_BACKENDS 3

typedef enum Scene { SCENE_SAND = 0, SCENE_WATER = 1, SCENE_MIXED = 2, SCENE_COUNT = 3 } Scene;
static const char* const kSceneNames[SCENE_COUNT] = {"sand", "water", "mixed"};

typedef struct Options {
    uint32_t sizes[MAX_SIZES];
    int sizeCount;
    int scenes[SCENE_COUNT];
    int steps, warmup, substeps, threads;
    swBackend backends[MAX_BACKENDS];
    int backendCount;
    swModel model;
    int readback;
} Options;

/* One backend's numbers for one case, or why there are none. */
typedef struct Result {
    int ok;
    char error[256];
    uint32_t particles, fluid, sand; /* as built, before stepping */
    double particleSubstepsPerSecond, msPerSubstep, substepsPerFrame, msPerFrame;
    uint32_t bytesPerParticle;
    double mib;
    double passMs[SW_PASS_COUNT]; /* per substep */
} Result;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* Records a failed call in the result; returns 1 if r is SW_OK. */
static int ok(swResult r, const char* what, Result* out)
{
    if (r == SW_OK) return 1;
    out->ok = 0;
    snprintf(out->error, sizeof out->error, "%s: %s (%s)", what, swResultName(r), swGetLastError());
    return 0;
}

static swVec3 vec3(float x, float y, float z)
{
    swVec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static const char* backend_name(swBackend b)
{
    return b == SW_BACKEND_CPU ? "cpu" : b == SW_BACKEND_GL ? "gl" : "auto";
}

static void usage(void)
{
    printf("benchmark: particle-substeps per second, ms per pass and bytes per particle, per backend\n\n"
           "  --sizes LIST    particle counts, e.g. 16k,64k,256k (default; k = 1000), 1M, or 100000\n"
           "  --scenes LIST   any of sand,water,mixed (default all)\n"
           "  --steps N       timed steps per case (default 5)\n"
           "  --warmup N      untimed steps first (default 1)\n"
           "  --substeps N    substeps per step (default 4)\n"
           "  --threads N     cpu worker threads, 0 = all cores (default 0)\n"
           "  --backend LIST  any of cpu,gl,auto, side by side in that order (default cpu)\n"
           "  --model M       static or paper (default: the library default, static)\n"
           "  --readback      time the read-back of positions, radius, wetness and phase a step: none,\n"
           "                  swWorld_MapBuffer (waits for the GPU), swWorld_RequestReadback (does not)\n");
}

static uint32_t parse_count(const char* s)
{
    char* end = NULL;
    double v = strtod(s, &end);
    if (end && (*end == 'k' || *end == 'K')) {
        v *= 1e3;
        ++end;
    } else if (end && (*end == 'm' || *end == 'M')) {
        v *= 1e6;
        ++end;
    }
    if (!end || (*end != '\0' && *end != ',') || !(v >= 1.0 && v <= 1e8)) {
        fprintf(stderr, "error: bad particle count \"%s\"\n", s);
        exit(2);
    }
    return (uint32_t)v;
}

static int parse_int(const char* s, const char* name)
{
    char* end = NULL;
    long v = strtol(s, &end, 10);
    if (!end || *end != '\0' || v < 0 || v > 1000000L) {
        fprintf(stderr, "error: %s wants a non-negative integer, not \"%s\"\n", name, s);
        exit(2);
    }
    return (int)v;
}

static void parse_backends(const char* v, Options* o)
{
    const char* p = v;
    o->backendCount = 0;
    while (*p) {
        const char* comma = strchr(p, ',');
        const size_t n = comma ? (size_t)(comma - p) : strlen(p);
        swBackend b;
        int k, seen = 0;
        if (n == 3 && strncmp(p, "cpu", 3) == 0) b = SW_BACKEND_CPU;
        else if (n == 2 && strncmp(p, "gl", 2) == 0) b = SW_BACKEND_GL;
        else if (n == 4 && strncmp(p, "auto", 4) == 0) b = SW_BACKEND_AUTO;
        else {
            fprintf(stderr, "error: unknown backend \"%.*s\" (cpu, gl, auto)\n", (int)n, p);
            exit(2);
        }
        for (k = 0; k < o->backendCount; ++k) seen |= o->backends[k] == b;
        if (!seen && o->backendCount < MAX_BACKENDS) o->backends[o->backendCount++] = b;
        if (!comma) break;
        p = comma + 1;
    }
    if (o->backendCount == 0) {
        fprintf(stderr, "error: --backend wants a list such as cpu,gl\n");
        exit(2);
    }
}

static Options parse(int argc, char** argv)
{
    Options o;
    int i, k;
    memset(&o, 0, sizeof o);
    o.sizes[0] = 16000; /* k = 1000, as the paper counts particles */
    o.sizes[1] = 64000;
    o.sizes[2] = 256000;
    o.sizeCount = 3;
    for (k = 0; k < SCENE_COUNT; ++k) o.scenes[k] = 1;
    o.steps = 5;
    o.warmup = 1;
    o.substeps = 4;
    o.threads = 0;
    o.backends[0] = SW_BACKEND_CPU;
    o.backendCount = 1;
    o.model = SW_MODEL_DEFAULT;
    for (i = 1; i < argc; ++i) {
        const char* a = argv[i];
        const char* v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage();
            exit(0);
        }
        if (strcmp(a, "--readback") == 0) {
            o.readback = 1;
            continue;
        }
        if (!v) {
            fprintf(stderr, "error: %s needs a value (try --help)\n", a);
            exit(2);
        }
        ++i;
        if (strcmp(a, "--sizes") == 0) {
            const char* p = v;
            o.sizeCount = 0;
            while (*p && o.sizeCount < MAX_SIZES) {
                o.sizes[o.sizeCount++] = parse_count(p);
                p = strchr(p, ',');
                if (!p) break;
                ++p;
            }
        } else if (strcmp(a, "--scenes") == 0) {
            for (k = 0; k < SCENE_COUNT; ++k) o.scenes[k] = strstr(v, kSceneNames[k]) != NULL;
        } else if (strcmp(a, "--steps") == 0) {
            o.steps = parse_int(v, a);
            if (o.steps < 1) o.steps = 1;
        } else if (strcmp(a, "--warmup") == 0) {
            o.warmup = parse_int(v, a);
        } else if (strcmp(a, "--substeps") == 0) {
            o.substeps = parse_int(v, a);
            if (o.substeps < 1) o.substeps = 1;
        } else if (strcmp(a, "--threads") == 0) {
            o.threads = parse_int(v, a);
        } else if (strcmp(a, "--backend") == 0) {
            parse_backends(v, &o);
        } else if (strcmp(a, "--model") == 0) {
            if (strcmp(v, "static") == 0) o.model = SW_MODEL_STATIC;
            else if (strcmp(v, "paper") == 0) o.model = SW_MODEL_PAPER;
            else {
                fprintf(stderr, "error: unknown model \"%s\"\n", v);
                exit(2);
            }
        } else {
            fprintf(stderr, "error: unknown option \"%s\" (try --help)\n", a);
            exit(2);
        }
    }
    return o;
}

static void print_machine(const Options* o)
{
    char model[256] = "unknown";
    char line[512];
    FILE* f = fopen("/proc/cpuinfo", "r");
    if (f) {
        while (fgets(line, sizeof line, f)) {
            if (strncmp(line, "model name", 10) == 0) {
                const char* colon = strchr(line, ':');
                if (colon) {
                    size_t n;
                    snprintf(model, sizeof model, "%s", colon + 1 + (colon[1] == ' '));
                    n = strlen(model);
                    while (n > 0 && (model[n - 1] == '\n' || model[n - 1] == ' ')) model[--n] = '\0';
                }
                break;
            }
        }
        fclose(f);
    }
    printf("sandwater %s benchmark\n", swGetVersionString());
    printf("machine: %ld cores online (nproc), CPU \"%s\"\n", sysconf(_SC_NPROCESSORS_ONLN), model);
    printf("settings: %d timed steps of %d substeps after %d warm-up step(s), cpu threads %d%s, model %s\n", o->steps,
           o->substeps, o->warmup, o->threads, o->threads == 0 ? " (all cores)" : "",
           o->model == SW_MODEL_PAPER ? "paper" : "static");
}

static swWorldDef world_def(const Options* o, swBackend backend)
{
    swWorldDef def = swDefaultWorldDef();
    def.backend = backend;
    def.model = o->model;
    def.threadCount = (uint32_t)o->threads;
    def.particleRadius = 0.01f;
    return def;
}

/* Creates a small world on each backend asked for and prints what it runs on; a backend that
 * cannot be created is reported and dropped from the list. Returns how many remain. */
static int probe_backends(Options* o)
{
    int k, kept = 0;
    printf("backends:\n");
    for (k = 0; k < o->backendCount; ++k) {
        swWorldDef def = world_def(o, o->backends[k]);
        swWorldId w;
        swWorldInfo info;
        swResult r;
        def.maxParticles = 1000;
        r = swCreateWorld(&def, &w);
        if (r != SW_OK) {
            printf("  %-4s unavailable, left out: %s (%s)\n", backend_name(o->backends[k]), swResultName(r),
                   swGetLastError());
            continue;
        }
        memset(&info, 0, sizeof info);
        info.structSize = sizeof info;
        if (swWorld_GetInfo(w, &info) == SW_OK)
            printf("  %-4s %s: %s\n", backend_name(o->backends[k]), info.backendName, info.renderer);
        swDestroyWorld(w);
        o->backends[kept++] = o->backends[k];
    }
    o->backendCount = kept;
    printf("\n");
    return kept;
}

/* Fills a world with about n particles of the scene, in a domain sized to fit, R = 0.01 m.
 * Returns 0 with out->error on failure (the world, if made, is destroyed). */
static int build(const Options* o, swBackend backend, Scene scene, uint32_t n, swWorldId* out, Result* res)
{
    const float R = 0.01f;
    swWorldDef def = world_def(o, backend);
    swWorldId w;
    swBoxDef sand = swDefaultBoxDef(), water = swDefaultBoxDef();
    /* a square footprint of side L; sand at spacing 2R, water at R */
    const uint32_t nSand = scene == SCENE_SAND ? n : scene == SCENE_MIXED ? n / 2 : 0;
    const uint32_t nWater = n - nSand;
    float L, sandTop = 0.0f, waterTop = 0.0f;
    if (scene == SCENE_WATER) L = R * ceilf(cbrtf((float)n));
    else L = 2.0f * R * ceilf(cbrtf((float)nSand));
    if (nSand) {
        const float perLayer = (L / (2.0f * R)) * (L / (2.0f * R));
        sandTop = 2.0f * R * ceilf((float)nSand / perLayer);
    }
    if (nWater) {
        const float perLayer = (L / R) * (L / R);
        waterTop = sandTop + 0.002f + R * ceilf((float)nWater / perLayer);
    }
    def.domainMin = vec3(0.0f, 0.0f, 0.0f);
    def.domainMax = vec3(L + 0.1f, (waterTop > sandTop ? waterTop : sandTop) * 1.5f + 0.1f, L + 0.1f);
    def.maxParticles = n + n / 8 + 1024;
    if (!ok(swCreateWorld(&def, &w), "swCreateWorld", res)) return 0;
    if (nSand) {
        sand.lo = vec3(0.05f, 0.0f, 0.05f);
        sand.hi = vec3(0.05f + L, sandTop, 0.05f + L);
        if (!ok(swWorld_AddSandBox(w, &sand, NULL), "swWorld_AddSandBox", res)) {
            swDestroyWorld(w);
            return 0;
        }
    }
    if (nWater) {
        water.lo = vec3(0.05f, sandTop + 0.002f, 0.05f);
        water.hi = vec3(0.05f + L, waterTop, 0.05f + L);
        if (!ok(swWorld_AddWaterBox(w, &water, NULL), "swWorld_AddWaterBox", res)) {
            swDestroyWorld(w);
            return 0;
        }
    }
    *out = w;
    return 1;
}

static int stats_of(swWorldId w, swStats* s, Result* res)
{
    memset(s, 0, sizeof *s);
    s->structSize = sizeof *s;
    return ok(swWorld_GetStats(w, s), "swWorld_GetStats", res);
}

static Result run_case(const Options* o, swBackend backend, Scene scene, uint32_t n)
{
    Result res;
    swWorldId w;
    swWorldInfo info;
    swStats s;
    float sub;
    double wall = 0.0, particleSubsteps = 0.0;
    uint32_t p;
    int i;
    memset(&res, 0, sizeof res);
    res.ok = 1;
    if (!build(o, backend, scene, n, &w, &res)) return res;
    memset(&info, 0, sizeof info);
    info.structSize = sizeof info;
    if (!ok(swWorld_GetInfo(w, &info), "swWorld_GetInfo", &res) || !stats_of(w, &s, &res)) goto done;
    res.particles = s.particleCount;
    res.fluid = s.fluidCount;
    res.sand = s.sandCount;
    res.bytesPerParticle = info.bytesPerParticle;
    res.mib = (double)info.bytesAllocated / (1024.0 * 1024.0);
    sub = s.substepDt;
    for (i = 0; i < o->warmup; ++i)
        if (!ok(swWorld_Step(w, sub * (float)o->substeps, (uint32_t)o->substeps), "warm-up step", &res) ||
            !stats_of(w, &s, &res))
            goto done;
    for (i = 0; i < o->steps; ++i) {
        const uint32_t before = s.particleCount;
        const double t0 = now_ms();
        if (!ok(swWorld_Step(w, sub * (float)o->substeps, (uint32_t)o->substeps), "swWorld_Step", &res) ||
            !stats_of(w, &s, &res))
            goto done;
        wall += now_ms() - t0;
        particleSubsteps += 0.5 * (double)(before + s.particleCount) * (double)s.lastSubsteps;
        for (p = 0; p < SW_PASS_COUNT; ++p) res.passMs[p] += s.passMs[p];
    }
    {
        const double substeps = (double)o->steps * o->substeps;
        res.msPerSubstep = wall / substeps;
        res.particleSubstepsPerSecond = particleSubsteps / (wall * 1e-3);
        res.substepsPerFrame = ceil((1.0 / 60.0) / (double)sub - 1e-4);
        res.msPerFrame = res.msPerSubstep * res.substepsPerFrame;
        for (p = 0; p < SW_PASS_COUNT; ++p) res.passMs[p] /= substeps;
    }
done:
    swDestroyWorld(w);
    return res;
}

static void print_header(const Options* o)
{
    int k;
    printf("%-6s %9s %8s %8s", "scene", "particles", "fluid", "sand");
    for (k = 0; k < o->backendCount; ++k)
        printf(" | %-4s %9s %10s %9s %6s", backend_name(o->backends[k]), "Mp-sub/s", "ms/substep", "ms/frame",
               "B/part");
    printf("\n");
}

static void run_row(const Options* o, Scene scene, uint32_t n)
{
    Result results[MAX_BACKENDS];
    const Result* counts = NULL;
    int k;
    uint32_t p;
    for (k = 0; k < o->backendCount; ++k) {
        results[k] = run_case(o, o->backends[k], scene, n);
        if (!counts && results[k].particles) counts = &results[k];
    }
    if (counts) printf("%-6s %9u %8u %8u", kSceneNames[scene], counts->particles, counts->fluid, counts->sand);
    else printf("%-6s %9u %8s %8s", kSceneNames[scene], n, "-", "-");
    for (k = 0; k < o->backendCount; ++k) {
        const Result* r = &results[k];
        if (r->ok)
            printf(" | %-4s %9.3f %10.3f %9.1f %6u", backend_name(o->backends[k]), r->particleSubstepsPerSecond * 1e-6,
                   r->msPerSubstep, r->msPerFrame, r->bytesPerParticle);
        else
            printf(" | %-4s %9s %10s %9s %6s", backend_name(o->backends[k]), "failed", "-", "-", "-");
    }
    printf("\n");
    for (k = 0; k < o->backendCount; ++k) {
        const Result* r = &results[k];
        if (!r->ok) {
            printf("       %-4s %s\n", backend_name(o->backends[k]), r->error);
            continue;
        }
        printf("       %-4s %.0f substeps/frame, %.1f MiB; ms/substep by pass:", backend_name(o->backends[k]),
               r->substepsPerFrame, r->mib);
        for (p = 0; p < SW_PASS_COUNT; ++p) printf(" %s %.3f", swPassName(p), r->passMs[p]);
        printf("\n");
    }
    fflush(stdout);
}

/* The read-back's cost a step: see --readback at the top. */
static const swBufferType kPicture[4] = {SW_BUFFER_POSITIONS, SW_BUFFER_RADIUS, SW_BUFFER_WETNESS, SW_BUFFER_PHASE};
static const uint32_t kPictureBytes[4] = {12, 4, 4, 1};

static void run_readback(const Options* o, swBackend backend, Scene scene, uint32_t n)
{
    Result res;
    swWorldId w;
    swStats s;
    float sub;
    double ms[3] = {0, 0, 0}, inCalls[3] = {0, 0, 0};
    uint32_t landed = 0, requested = 0, mask = 0;
    unsigned char* copy = NULL;
    size_t copyBytes = 0;
    int mode, i, b;
    memset(&res, 0, sizeof res);
    res.ok = 1;
    for (b = 0; b < 4; ++b) mask |= 1u << kPicture[b];
    if (!build(o, backend, scene, n, &w, &res) || !stats_of(w, &s, &res)) {
        printf("%-6s %9u | %-4s failed: %s\n", kSceneNames[scene], n, backend_name(backend), res.error);
        return;
    }
    sub = s.substepDt;
    for (i = 0; i < o->warmup; ++i) swWorld_Step(w, sub * (float)o->substeps, (uint32_t)o->substeps);
    for (mode = 0; mode < 3 && res.ok; ++mode) {
        const double t0 = now_ms();
        for (i = 0; i < o->steps && res.ok; ++i) {
            if (!ok(swWorld_Step(w, sub * (float)o->substeps, (uint32_t)o->substeps), "swWorld_Step", &res) ||
                !stats_of(w, &s, &res))
                break;
            const double r0 = now_ms();
            if (mode == 1) { /* mapped: waits for the step's GPU work, then a packed copy like the other */
                for (b = 0; b < 4; ++b) {
                    swBufferView v;
                    uint32_t k;
                    if (!ok(swWorld_MapBuffer(w, kPicture[b], &v), "swWorld_MapBuffer", &res)) break;
                    if (copyBytes < (size_t)v.count * kPictureBytes[b]) {
                        copyBytes = (size_t)v.count * kPictureBytes[b] * 2;
                        copy = (unsigned char*)realloc(copy, copyBytes);
                    }
                    for (k = 0; k < v.count; ++k)
                        memcpy(copy + (size_t)k * kPictureBytes[b], (const char*)v.data + (size_t)k * v.stride,
                               kPictureBytes[b]);
                    swWorld_UnmapBuffer(w, kPicture[b]);
                }
            } else if (mode == 2) { /* asynchronous: take what landed, ask for this step's */
                swReadbackInfo info;
                int got = 0;
                memset(&info, 0, sizeof info);
                info.structSize = sizeof info;
                while (ok(swWorld_PollReadback(w, &info, &got), "swWorld_PollReadback", &res) && got) {
                    ++landed;
                    for (b = 0; b < 4; ++b) {
                        uint32_t count = 0;
                        if (copyBytes < (size_t)info.particleCount * kPictureBytes[b]) {
                            copyBytes = (size_t)info.particleCount * kPictureBytes[b] * 2;
                            copy = (unsigned char*)realloc(copy, copyBytes);
                        }
                        swWorld_CopyReadback(w, kPicture[b], copy, info.particleCount, &count);
                    }
                }
                if (swWorld_RequestReadback(w, mask) == SW_OK) ++requested;
            }
            inCalls[mode] += now_ms() - r0;
        }
        ms[mode] = (now_ms() - t0) / o->steps;
        inCalls[mode] /= o->steps;
    }
    if (res.ok)
        printf("%-6s %9u | %-4s %10.3f %10.3f %10.3f | %9.3f %9.3f | %u of %u landed\n", kSceneNames[scene],
               s.particleCount, backend_name(backend), ms[0], ms[1], ms[2], inCalls[1], inCalls[2], landed, requested);
    else
        printf("%-6s %9u | %-4s failed: %s\n", kSceneNames[scene], n, backend_name(backend), res.error);
    fflush(stdout);
    free(copy);
    swDestroyWorld(w);
}

int main(int argc, char** argv)
{
    Options o = parse(argc, argv);
    int k, i;
    print_machine(&o);
    if (probe_backends(&o) == 0) {
        fprintf(stderr, "error: none of the backends asked for can be created here\n");
        return 1;
    }
    if (o.readback) {
        printf("ms per step of %d substeps (%d steps each): a step alone, + swWorld_MapBuffer of positions, radius,\n"
               "wetness and phase, + the asynchronous read-back of the same; then the ms a step spent in each\n"
               "read-back's calls (the mapped one waits there for the GPU; the asynchronous one never waits)\n",
               o.substeps, o.steps);
        printf("%-6s %9s | %-4s %10s %10s %10s | %9s %9s |\n", "scene", "particles", "", "step", "+mapped", "+async",
               "in map", "in async");
        for (i = 0; i < o.sizeCount; ++i)
            for (k = 0; k < SCENE_COUNT; ++k)
                if (o.scenes[k]) {
                    int b;
                    for (b = 0; b < o.backendCount; ++b) run_readback(&o, o.backends[b], (Scene)k, o.sizes[i]);
                }
        return 0;
    }
    print_header(&o);
    for (i = 0; i < o.sizeCount; ++i)
        for (k = 0; k < SCENE_COUNT; ++k)
            if (o.scenes[k]) run_row(&o, (Scene)k, o.sizes[i]);
    return 0;
}
