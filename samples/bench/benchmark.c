/* sandwater benchmark: throughput of a backend at several particle counts, for sand only, water only
 * and a mixed scene (a water block resting on a sand bed).
 *
 * Prints, per case: particle-substeps per second, milliseconds per substep for each pass (from
 * swStats.passMs), the milliseconds a 1/60 s frame would take with the automatic substep, and bytes
 * per particle (swWorldInfo.bytesPerParticle). A program, not a test: it prints numbers.
 *
 *   benchmark [--sizes 16k,64k,256k] [--scenes sand,water,mixed] [--steps N] [--warmup N]
 *             [--substeps N] [--threads N] [--backend cpu|gl|auto] [--model static|paper]
 *
 * Each timed step is swWorld_Step(substeps * substepDt, substeps) with the automatic substep length
 * of the scene, so every substep is a full, stable one.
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

typedef enum Scene { SCENE_SAND = 0, SCENE_WATER = 1, SCENE_MIXED = 2, SCENE_COUNT = 3 } Scene;
static const char* const kSceneNames[SCENE_COUNT] = {"sand", "water", "mixed"};

typedef struct Options {
    uint32_t sizes[MAX_SIZES];
    int sizeCount;
    int scenes[SCENE_COUNT];
    int steps, warmup, substeps, threads;
    swBackend backend;
    swModel model;
} Options;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

static void check(swResult r, const char* what)
{
    if (r != SW_OK) {
        fprintf(stderr, "error: %s: %s (%s)\n", what, swResultName(r), swGetLastError());
        exit(1);
    }
}

static swVec3 vec3(float x, float y, float z)
{
    swVec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static void usage(void)
{
    printf("benchmark: particle-substeps per second, ms per pass and bytes per particle\n\n"
           "  --sizes LIST    particle counts, e.g. 16k,64k,256k (default; k = 1000) or 100000\n"
           "  --scenes LIST   any of sand,water,mixed (default all)\n"
           "  --steps N       timed steps per case (default 5)\n"
           "  --warmup N      untimed steps first (default 1)\n"
           "  --substeps N    substeps per step (default 4)\n"
           "  --threads N     worker threads, 0 = all cores (default 0)\n"
           "  --backend B     cpu, gl or auto (default cpu)\n"
           "  --model M       static or paper (default: the library default, static)\n");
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
    o.backend = SW_BACKEND_CPU;
    o.model = SW_MODEL_DEFAULT;
    for (i = 1; i < argc; ++i) {
        const char* a = argv[i];
        const char* v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage();
            exit(0);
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
            if (strcmp(v, "cpu") == 0) o.backend = SW_BACKEND_CPU;
            else if (strcmp(v, "gl") == 0) o.backend = SW_BACKEND_GL;
            else if (strcmp(v, "auto") == 0) o.backend = SW_BACKEND_AUTO;
            else {
                fprintf(stderr, "error: unknown backend \"%s\"\n", v);
                exit(2);
            }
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
    printf("settings: %d timed steps of %d substeps after %d warm-up step(s), threads %d%s, model %s\n\n", o->steps,
           o->substeps, o->warmup, o->threads, o->threads == 0 ? " (all cores)" : "",
           o->model == SW_MODEL_PAPER ? "paper" : "static");
}

/* Fills a world with about n particles of the scene, in a domain sized to fit, R = 0.01 m. */
static swWorldId build(const Options* o, Scene scene, uint32_t n)
{
    const float R = 0.01f;
    swWorldDef def = swDefaultWorldDef();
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
    def.backend = o->backend;
    def.model = o->model;
    def.threadCount = (uint32_t)o->threads;
    def.particleRadius = R;
    def.domainMin = vec3(0.0f, 0.0f, 0.0f);
    def.domainMax = vec3(L + 0.1f, (waterTop > sandTop ? waterTop : sandTop) * 1.5f + 0.1f, L + 0.1f);
    def.maxParticles = n + n / 8 + 1024;
    check(swCreateWorld(&def, &w), "swCreateWorld");
    if (nSand) {
        sand.lo = vec3(0.05f, 0.0f, 0.05f);
        sand.hi = vec3(0.05f + L, sandTop, 0.05f + L);
        check(swWorld_AddSandBox(w, &sand, NULL), "swWorld_AddSandBox");
    }
    if (nWater) {
        water.lo = vec3(0.05f, sandTop + 0.002f, 0.05f);
        water.hi = vec3(0.05f + L, waterTop, 0.05f + L);
        check(swWorld_AddWaterBox(w, &water, NULL), "swWorld_AddWaterBox");
    }
    return w;
}

static swStats stats_of(swWorldId w)
{
    swStats s;
    memset(&s, 0, sizeof s);
    s.structSize = sizeof s;
    check(swWorld_GetStats(w, &s), "swWorld_GetStats");
    return s;
}

static void run_case(const Options* o, Scene scene, uint32_t n)
{
    swWorldId w = build(o, scene, n);
    swWorldInfo info;
    swStats s = stats_of(w);
    const float sub = s.substepDt;
    double passMs[SW_PASS_COUNT];
    double wall = 0.0, particleSubsteps = 0.0;
    uint32_t p;
    int i;
    memset(passMs, 0, sizeof passMs);
    memset(&info, 0, sizeof info);
    info.structSize = sizeof info;
    check(swWorld_GetInfo(w, &info), "swWorld_GetInfo");
    for (i = 0; i < o->warmup; ++i) check(swWorld_Step(w, sub * (float)o->substeps, (uint32_t)o->substeps), "warm-up step");
    for (i = 0; i < o->steps; ++i) {
        const uint32_t before = stats_of(w).particleCount;
        const double t0 = now_ms();
        check(swWorld_Step(w, sub * (float)o->substeps, (uint32_t)o->substeps), "swWorld_Step");
        wall += now_ms() - t0;
        s = stats_of(w);
        particleSubsteps += 0.5 * (double)(before + s.particleCount) * (double)s.lastSubsteps;
        for (p = 0; p < SW_PASS_COUNT; ++p) passMs[p] += s.passMs[p];
    }
    {
        const double substeps = (double)o->steps * o->substeps;
        const double msPerSubstep = wall / substeps;
        const double perFrame = ceil((1.0 / 60.0) / (double)sub - 1e-4);
        printf("%-6s %8u  %6u fluid %6u sand  %7.2f M particle-substeps/s  %8.2f ms/substep  %4.0f substeps/frame "
               "-> %8.1f ms/frame  %4u B/particle (%.1f MiB)\n",
               kSceneNames[scene], (unsigned)s.particleCount, (unsigned)s.fluidCount, (unsigned)s.sandCount,
               particleSubsteps / (wall * 1e3), msPerSubstep, perFrame, msPerSubstep * perFrame,
               (unsigned)info.bytesPerParticle, (double)info.bytesAllocated / (1024.0 * 1024.0));
        printf("       ms/substep by pass:");
        for (p = 0; p < SW_PASS_COUNT; ++p) printf(" %s %.3f", swPassName(p), passMs[p] / substeps);
        printf("\n");
        fflush(stdout);
    }
    check(swDestroyWorld(w), "swDestroyWorld");
}

int main(int argc, char** argv)
{
    const Options o = parse(argc, argv);
    int k, i;
    print_machine(&o);
    for (i = 0; i < o.sizeCount; ++i)
        for (k = 0; k < SCENE_COUNT; ++k)
            if (o.scenes[k]) run_case(&o, (Scene)k, o.sizes[i]);
    return 0;
}
