/* Shared helpers of the C sample scenes: options, a world from them, per-frame stats lines, a summary,
 * and a few measurements on the mapped buffers. Header only; plain C99 with POSIX clocks.
 *
 * Every sample takes:
 *   --frames N    frames to simulate (each 1/60 s unless --dt)
 *   --threads N   worker threads (0 = all cores, the default)
 *   --full        the paper's particle counts (slow on a small machine)
 *   --every N     print every Nth frame (default 1)
 *   --dt S        frame length in seconds (default 1/60)
 *   --backend B   auto, cpu or gl
 *   --model M     granular model: default (the library's), paper or static
 *   --capture DIR, --size WxH, --capture-every N, --no-mp4: pictures (sample_capture.h)
 *   --help
 * A scene may take options of its own (sample_parse_extra).
 * A sample exits 1 if an API call fails, a number goes non-finite, or water is not conserved.
 */
#ifndef SANDWATER_SAMPLE_COMMON_H
#define SANDWATER_SAMPLE_COMMON_H

#if !defined(_POSIX_C_SOURCE) || _POSIX_C_SOURCE < 199309L
#  undef _POSIX_C_SOURCE
#  define _POSIX_C_SOURCE 199309L
#endif

#include <sandwater/sandwater.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static inline swVec3 sample_vec3(float x, float y, float z)
{
    swVec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

#include "sample_capture.h"

typedef struct SampleOptions {
    int frames;
    int threads;
    int full;
    int every;
    float dt;
    swBackend backend;
    swModel model;    /* SW_MODEL_DEFAULT unless --model */
    int framesGiven;  /* 1 if --frames was on the command line */
    const char* scene;    /* the program's name, for the capture's video */
    SampleCapture capture; /* --capture: pictures of the run; a scene may set capture.camera */
} SampleOptions;

/* Takes a scene's own option argv[*i] (and its value, advancing *i); returns 0 if it is not one. */
typedef int (*SampleOptionFn)(int argc, char** argv, int* i, void* user);

static inline double sample_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* Ends the program with the library's message if a call failed. */
static inline void sample_check(swResult r, const char* what)
{
    if (r != SW_OK) {
        fprintf(stderr, "error: %s failed: %s (%s)\n", what, swResultName(r), swGetLastError());
        exit(1);
    }
}
#define SAMPLE_CHECK(call) sample_check((call), #call)

static inline void sample_usage(const char* prog, const char* about, int defaultFrames, const char* extraUsage)
{
    printf("%s: %s\n\n"
           "options:\n"
           "  --frames N    frames to simulate (default %d)\n"
           "  --threads N   worker threads, 0 = all cores (default 0)\n"
           "  --full        the paper's particle counts (slow on a small machine)\n"
           "  --every N     print every Nth frame (default 1)\n"
           "  --dt S        frame length in seconds (default 1/60)\n"
           "  --backend B   auto, cpu or gl (default auto)\n"
           "  --model M     granular model: default (the library's), paper or static (default default)\n"
           "  --capture DIR write pictures to DIR/frame_NNNN.png (and DIR/<scene>.mp4 where ffmpeg exists)\n"
           "  --size WxH    picture size (default 1280x720)\n"
           "  --capture-every N  every Nth frame (default: about 24 pictures)\n"
           "  --no-mp4      no video even where ffmpeg exists\n%s",
           prog, about, defaultFrames, extraUsage ? extraUsage : "");
}

/* The value of a float option in [lo, hi]; exits 2 if it is missing or malformed. */
static inline float sample_float_arg(int argc, char** argv, int* i, const char* name, float lo, float hi)
{
    char* end = NULL;
    double v;
    if (*i + 1 >= argc) {
        fprintf(stderr, "error: %s needs a value\n", name);
        exit(2);
    }
    v = strtod(argv[++*i], &end);
    if (!end || *end != '\0' || !(v >= lo && v <= hi)) {
        fprintf(stderr, "error: %s wants a number in [%g, %g], not \"%s\"\n", name, (double)lo, (double)hi, argv[*i]);
        exit(2);
    }
    return (float)v;
}

/* The model's name as the samples print it. */
static inline const char* sample_model_name(swModel m)
{
    return m == SW_MODEL_PAPER ? "paper" : m == SW_MODEL_STATIC ? "static" : "default";
}

static inline int sample_int_arg(int argc, char** argv, int* i, const char* name)
{
    char* end = NULL;
    long v;
    if (*i + 1 >= argc) {
        fprintf(stderr, "error: %s needs a value\n", name);
        exit(2);
    }
    v = strtol(argv[++*i], &end, 10);
    if (!end || *end != '\0' || v < 0 || v > 100000000L) {
        fprintf(stderr, "error: %s wants a non-negative integer, not \"%s\"\n", name, argv[*i]);
        exit(2);
    }
    return (int)v;
}

/* Parses the common options and, through `extra` (may be NULL), the scene's own; `extraUsage` (may be
 * NULL) is their help text, one "  --name V   ..." line each. */
static inline SampleOptions sample_parse_extra(int argc, char** argv, const char* about, int defaultFrames,
                                               const char* extraUsage, SampleOptionFn extra, void* user)
{
    SampleOptions o;
    int i;
    o.frames = defaultFrames;
    o.framesGiven = 0;
    o.model = SW_MODEL_DEFAULT;
    o.threads = 0;
    o.full = 0;
    o.every = 1;
    o.dt = 1.0f / 60.0f;
    o.backend = SW_BACKEND_AUTO;
    o.scene = argc > 0 && strrchr(argv[0], '/') ? strrchr(argv[0], '/') + 1 : (argc > 0 ? argv[0] : "scene");
    sample_capture_defaults(&o.capture);
    for (i = 1; i < argc; ++i) {
        const char* a = argv[i];
        if (strcmp(a, "--frames") == 0) {
            o.frames = sample_int_arg(argc, argv, &i, a);
            o.framesGiven = 1;
        } else if (strcmp(a, "--threads") == 0) {
            o.threads = sample_int_arg(argc, argv, &i, a);
        } else if (strcmp(a, "--every") == 0) {
            o.every = sample_int_arg(argc, argv, &i, a);
            if (o.every < 1) o.every = 1;
        } else if (strcmp(a, "--full") == 0) {
            o.full = 1;
        } else if (strcmp(a, "--dt") == 0 && i + 1 < argc) {
            o.dt = (float)atof(argv[++i]);
            if (!(o.dt > 0.0f && o.dt <= 1.0f)) {
                fprintf(stderr, "error: --dt wants seconds in (0, 1]\n");
                exit(2);
            }
        } else if (strcmp(a, "--backend") == 0 && i + 1 < argc) {
            const char* b = argv[++i];
            if (strcmp(b, "auto") == 0) o.backend = SW_BACKEND_AUTO;
            else if (strcmp(b, "cpu") == 0) o.backend = SW_BACKEND_CPU;
            else if (strcmp(b, "gl") == 0) o.backend = SW_BACKEND_GL;
            else {
                fprintf(stderr, "error: unknown backend \"%s\" (auto, cpu, gl)\n", b);
                exit(2);
            }
        } else if (strcmp(a, "--model") == 0 && i + 1 < argc) {
            const char* m = argv[++i];
            if (strcmp(m, "default") == 0) o.model = SW_MODEL_DEFAULT;
            else if (strcmp(m, "paper") == 0) o.model = SW_MODEL_PAPER;
            else if (strcmp(m, "static") == 0) o.model = SW_MODEL_STATIC;
            else {
                fprintf(stderr, "error: unknown model \"%s\" (default, paper, static)\n", m);
                exit(2);
            }
        } else if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            sample_usage(argv[0], about, defaultFrames, extraUsage);
            exit(0);
        } else if (sample_capture_option(&o.capture, argc, argv, &i)) {
            /* a capture option */
        } else if (extra && extra(argc, argv, &i, user)) {
            /* the scene's own option */
        } else {
            fprintf(stderr, "error: unknown option \"%s\" (try --help)\n", a);
            exit(2);
        }
    }
    return o;
}

static inline SampleOptions sample_parse(int argc, char** argv, const char* about, int defaultFrames)
{
    return sample_parse_extra(argc, argv, about, defaultFrames, NULL, NULL, NULL);
}

/* A world def with the options applied: R = 0.01 m, the given domain, room for maxParticles. */
static inline swWorldDef sample_world_def(const SampleOptions* o, swVec3 domainMax, uint32_t maxParticles)
{
    swWorldDef def = swDefaultWorldDef();
    def.backend = o->backend;
    def.model = o->model;
    def.threadCount = (uint32_t)o->threads;
    def.domainMin = sample_vec3(0.0f, 0.0f, 0.0f);
    def.domainMax = domainMax;
    def.maxParticles = maxParticles;
    return def;
}

static inline swBoxDef sample_box(float x0, float y0, float z0, float x1, float y1, float z1)
{
    swBoxDef b = swDefaultBoxDef();
    b.lo = sample_vec3(x0, y0, z0);
    b.hi = sample_vec3(x1, y1, z1);
    return b;
}

static inline swStats sample_stats(swWorldId w)
{
    swStats s;
    memset(&s, 0, sizeof s);
    s.structSize = sizeof s;
    SAMPLE_CHECK(swWorld_GetStats(w, &s));
    return s;
}

static inline swModelParams sample_params(swWorldId w)
{
    swModelParams p;
    memset(&p, 0, sizeof p);
    p.structSize = sizeof p;
    SAMPLE_CHECK(swWorld_GetParams(w, &p));
    return p;
}

static inline swWorldInfo sample_info(swWorldId w)
{
    swWorldInfo info;
    memset(&info, 0, sizeof info);
    info.structSize = sizeof info;
    SAMPLE_CHECK(swWorld_GetInfo(w, &info));
    return info;
}

/* Whether a lattice site (x, y, z) belongs to a shape; see sample_add_jittered_shape. */
typedef int (*SampleInsideFn)(float x, float y, float z, const void* user);

/* Grains on a lattice of the given spacing over [lo, hi] (sites half a spacing inside lo, x fastest,
 * then y, then z), keeping the sites `inside` accepts (NULL: all), each moved by a small random jitter
 * of up to +-0.04 R per axis: unlike swWorld_AddSandBox's exact stacking, a jittered lattice is not a
 * perfect crystal, so it settles and fails as real sand does. Deterministic for a given seed (three
 * draws of one LCG per kept grain; samples/python/sample_common.py uses the same). Returns the count. */
static inline uint32_t sample_add_jittered_shape(swWorldId w, swVec3 lo, swVec3 hi, float s, SampleInsideFn inside,
                                                 const void* user, float wetness, uint32_t seed)
{
    const float R = sample_info(w).particleRadius;
    const int nx = (int)((hi.x - lo.x) / s), ny = (int)((hi.y - lo.y) / s), nz = (int)((hi.z - lo.z) / s);
    const size_t n = nx > 0 && ny > 0 && nz > 0 ? (size_t)nx * ny * nz : 0;
    float* pos = (float*)malloc(3 * n * sizeof(float) + 1);
    float* wet = (float*)malloc(n * sizeof(float) + 1);
    uint32_t state = seed * 747796405u + 2891336453u, added = 0;
    size_t k = 0;
    int i, j, l;
    swParticlesDef d = swDefaultParticlesDef();
    if (!pos || !wet) {
        fprintf(stderr, "error: out of memory for %lu grains\n", (unsigned long)n);
        exit(1);
    }
    for (l = 0; l < nz; ++l)
        for (j = 0; j < ny; ++j)
            for (i = 0; i < nx; ++i) {
                const float x = lo.x + ((float)i + 0.5f) * s, y = lo.y + ((float)j + 0.5f) * s,
                            z = lo.z + ((float)l + 0.5f) * s;
                float jitter[3];
                int a;
                if (inside && !inside(x, y, z, user)) continue;
                for (a = 0; a < 3; ++a) {
                    state = state * 1664525u + 1013904223u;
                    jitter[a] = ((float)(state >> 8) / 16777216.0f - 0.5f) * 0.08f * R;
                }
                pos[3 * k + 0] = x + jitter[0];
                pos[3 * k + 1] = y + jitter[1];
                pos[3 * k + 2] = z + jitter[2];
                wet[k] = wetness;
                ++k;
            }
    d.phase = SW_PHASE_SAND;
    d.count = (uint32_t)k;
    d.positions = pos;
    d.wetness = wet;
    if (k) SAMPLE_CHECK(swWorld_AddParticles(w, &d, &added));
    free(pos);
    free(wet);
    return added;
}

/* ---------------------------------------------------------------- reading the buffers */

/* Positions, wetness and phase mapped together; unmap with sample_unmap before the next step. */
typedef struct SampleView {
    uint32_t count;
    const float* pos; /* stride 4 floats */
    const float* wet;
    const uint8_t* phase;
} SampleView;

static inline SampleView sample_map(swWorldId w)
{
    SampleView v;
    swBufferView b;
    SAMPLE_CHECK(swWorld_MapBuffer(w, SW_BUFFER_POSITIONS, &b));
    v.count = b.count;
    v.pos = (const float*)b.data;
    SAMPLE_CHECK(swWorld_MapBuffer(w, SW_BUFFER_WETNESS, &b));
    v.wet = (const float*)b.data;
    SAMPLE_CHECK(swWorld_MapBuffer(w, SW_BUFFER_PHASE, &b));
    v.phase = (const uint8_t*)b.data;
    return v;
}

static inline void sample_unmap(swWorldId w)
{
    SAMPLE_CHECK(swWorld_UnmapBuffer(w, SW_BUFFER_POSITIONS));
    SAMPLE_CHECK(swWorld_UnmapBuffer(w, SW_BUFFER_WETNESS));
    SAMPLE_CHECK(swWorld_UnmapBuffer(w, SW_BUFFER_PHASE));
}

/* Shape of the sand inside an x-z rectangle: the top (m), the mean height, and the RMS horizontal
 * distance from (cx, cz) (m), over grains of the given wetness class (-1: all, 0: dry, 1: wet,
 * 2: overwet; wThreshold splits wet from overwet). */
typedef struct SandShape {
    uint32_t grains;
    float top;
    float meanY;
    float spread;
} SandShape;

static inline SandShape sample_sand_shape(const SampleView* v, float x0, float x1, float z0, float z1, float cx,
                                          float cz, int wetClass, float wThreshold)
{
    SandShape s;
    double sumY = 0.0, sumR2 = 0.0;
    uint32_t i;
    memset(&s, 0, sizeof s);
    for (i = 0; i < v->count; ++i) {
        const float* x = v->pos + 4 * (size_t)i;
        const float w = v->wet[i];
        int cls;
        if (v->phase[i] != SW_PHASE_SAND) continue;
        if (x[0] < x0 || x[0] > x1 || x[2] < z0 || x[2] > z1) continue;
        cls = w == 0.0f ? 0 : (w <= wThreshold ? 1 : 2);
        if (wetClass >= 0 && cls != wetClass) continue;
        ++s.grains;
        if (x[1] > s.top) s.top = x[1];
        sumY += x[1];
        sumR2 += (double)(x[0] - cx) * (x[0] - cx) + (double)(x[2] - cz) * (x[2] - cz);
    }
    if (s.grains) {
        s.meanY = (float)(sumY / s.grains);
        s.spread = (float)sqrt(sumR2 / s.grains);
    }
    return s;
}

/* ---------------------------------------------------------------- printing */

static inline void sample_print_header(const char* scene, const char* shows, swWorldId w, const SampleOptions* o)
{
    const swWorldInfo info = sample_info(w);
    const swStats st = sample_stats(w);
    printf("scene: %s\n", scene);
    printf("  %s\n", shows);
    printf("  %u grains + %u fluid particles (capacity %u), R = %.3g m, backend %s, model %s, %u threads, "
           "substep %.3g ms, %d frames of %.4g s%s\n",
           (unsigned)st.sandCount, (unsigned)st.fluidCount, (unsigned)info.maxParticles, (double)info.particleRadius,
           info.backendName, sample_model_name(info.model), (unsigned)info.threadCount, (double)st.substepDt * 1e3,
           o->frames, (double)o->dt,
           o->full ? " (paper size)" : "");
}

/* The column titles of sample_print_frame, with the scene's own columns appended. */
static inline void sample_print_columns(const char* extra)
{
    printf("%6s %7s %7s %7s %7s %7s %7s %11s %8s %8s  %s\n", "frame", "t[s]", "fluid", "sand", "dry", "wet", "overwet",
           "water", "substeps", "ms/frame", extra ? extra : "");
}

/* One line of per-frame stats; `extra` is the scene's own columns (may be NULL). */
static inline void sample_print_frame(int frame, const swStats* s, double ms, const char* extra)
{
    printf("%6d %7.3f %7u %7u %7u %7u %7u %11.4f %8u %8.1f  %s\n", frame, s->time, (unsigned)s->fluidCount,
           (unsigned)s->sandCount, (unsigned)s->dryCount, (unsigned)s->wetCount, (unsigned)s->overwetCount,
           s->waterTotal, (unsigned)s->lastSubsteps, ms, extra ? extra : "");
    fflush(stdout);
}

/* Relative water error: how far the total is from what was added and emitted. */
static inline double sample_water_error(const swStats* s)
{
    const double expected = s->waterAdded + s->waterEmitted;
    return expected > 0.0 ? fabs(s->waterTotal - expected) / expected : fabs(s->waterTotal);
}

/* A frame's health: finite speeds and conserved water. Returns 0 and says why if not. */
static inline int sample_healthy(const swStats* s)
{
    if (!isfinite(s->maxSpeed) || !isfinite(s->waterTotal)) {
        fprintf(stderr, "error: the simulation went non-finite (max speed %g)\n", (double)s->maxSpeed);
        return 0;
    }
    if (sample_water_error(s) > 1e-4) {
        fprintf(stderr, "error: water not conserved: total %.9g, added %.9g + emitted %.9g\n", s->waterTotal,
                s->waterAdded, s->waterEmitted);
        return 0;
    }
    return 1;
}

/* The closing lines common to every scene; returns the exit status. */
static inline int sample_print_summary(swWorldId w, int frames, double totalMs, double worstMs, int healthy)
{
    const swStats s = sample_stats(w);
    uint32_t p;
    printf("summary:\n");
    printf("  particles     %u (%u fluid, %u sand: %u dry, %u wet, %u overwet)\n", (unsigned)s.particleCount,
           (unsigned)s.fluidCount, (unsigned)s.sandCount, (unsigned)s.dryCount, (unsigned)s.wetCount,
           (unsigned)s.overwetCount);
    printf("  water         total %.6f = added %.6f + emitted %.6f (relative error %.2e): %s\n", s.waterTotal,
           s.waterAdded, s.waterEmitted, sample_water_error(&s), sample_water_error(&s) <= 1e-4 ? "conserved" : "NOT conserved");
    printf("                in sand %.6f, in fluid %.6f\n", s.waterInSand, s.waterTotal - s.waterInSand);
    printf("  time          %.3f s simulated in %llu substeps (%u per frame)\n", s.time,
           (unsigned long long)s.substepsTotal, (unsigned)s.lastSubsteps);
    printf("  speed         %.1f ms per frame on average, %.1f ms worst, %.2f M particle-substeps/s\n",
           frames > 0 ? totalMs / frames : 0.0, worstMs,
           totalMs > 0.0 ? (double)s.particleCount * (double)s.substepsTotal / (totalMs * 1e3) : 0.0);
    printf("  last frame    ");
    for (p = 0; p < SW_PASS_COUNT; ++p) printf("%s %.2f ms%s", swPassName(p), (double)s.passMs[p], p + 1 < SW_PASS_COUNT ? ", " : "\n");
    if (s.flags) {
        printf("  flags        %s%s%s%s\n", (s.flags & SW_FLAG_PARTICLE_CAPACITY) ? " particle-capacity" : "",
               (s.flags & SW_FLAG_EMITTER_SATURATED) ? " emitter-saturated" : "",
               (s.flags & SW_FLAG_SPEED_CLAMPED) ? " speed-clamped" : "",
               (s.flags & SW_FLAG_CONTACT_CAPACITY) ? " contact-capacity" : "");
    }
    return healthy ? 0 : 1;
}

/* The frame loop every scene shares: step, measure, print. `measure` (may be NULL) writes the scene's
 * own columns for the frame into buf; `before` (may be NULL) runs before each step, e.g. to move a
 * collider. Returns the exit status after printing the summary. */
typedef void (*SampleMeasureFn)(swWorldId w, void* user, char* buf, size_t size);
typedef void (*SampleBeforeFn)(swWorldId w, void* user, int frame);

static inline int sample_run(swWorldId w, SampleOptions* o, const char* extraColumns, SampleMeasureFn measure,
                             SampleBeforeFn before, void* user)
{
    double total = 0.0, worst = 0.0;
    int frame, healthy = 1, status;
    char extra[256];
    swStats s = sample_stats(w);
    SampleCapture* cap = &o->capture;
    const int capturing = cap->dir != NULL;
    if (!sample_capture_start(cap, o->frames)) return 1;
    sample_print_columns(extraColumns);
    extra[0] = '\0';
    if (measure) measure(w, user, extra, sizeof extra);
    sample_print_frame(0, &s, 0.0, extra);
    healthy = sample_capture_frame(cap, w, 0, o->frames, sample_now_ms);
    for (frame = 1; frame <= o->frames && healthy; ++frame) {
        double t0, ms;
        if (before) before(w, user, frame);
        t0 = sample_now_ms();
        SAMPLE_CHECK(swWorld_Step(w, o->dt, 0));
        ms = sample_now_ms() - t0;
        total += ms;
        if (ms > worst) worst = ms;
        s = sample_stats(w);
        healthy = sample_healthy(&s);
        if (healthy) healthy = sample_capture_frame(cap, w, frame, o->frames, sample_now_ms);
        if (capturing) sample_progress(frame, o->frames, total / frame);
        /* While capturing, the progress bar stands in for the frame lines; the last one still prints. */
        if ((!capturing && frame % o->every == 0) || frame == o->frames || !healthy) {
            extra[0] = '\0';
            if (measure) measure(w, user, extra, sizeof extra);
            sample_print_frame(frame, &s, ms, extra);
        }
    }
    status = sample_print_summary(w, frame - 1, total, worst, healthy);
    sample_capture_finish(cap, o->scene, frame - 1, total);
    return status;
}

#endif /* SANDWATER_SAMPLE_COMMON_H */
