/* C API conformance test for sandwater.h.
 *
 * Plain C99 that is also valid C++: built twice (conformance_c, conformance_cpp) with
 * -Wall -Wextra -Werror -pedantic. It checks that the defaults are physical and round-trip, that every
 * invalid input gives its specific error code with a fresh message and leaves the world exactly as it
 * was (stats, parameters, emitters, colliders and every mapped buffer byte for byte), and that the
 * positive path (boxes, particles, faucet, colliders, step, map) gives sane, conserved results.
 * Ends with a line "N passed, N failed"; exit status 0 only when nothing failed.
 */
#include <sandwater/sandwater.h>
#include <sandwater/sandwater_unity.h>

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#if defined(SW_TEST_HAVE_PTHREADS)
#include <pthread.h>
#endif

/* ---------------------------------------------------------------- assertions */

static int g_passed = 0;
static int g_failed = 0;

static int check_(int ok, const char* file, int line, const char* what)
{
    if (ok) {
        ++g_passed;
    } else {
        ++g_failed;
        printf("%s:%d: FAILED: %s\n", file, line, what);
    }
    return ok;
}

#define CHECK(cond) check_((cond) ? 1 : 0, __FILE__, __LINE__, #cond)

/* CHECK with a formatted explanation printed on failure. */
#define CHECKF(cond, ...)                                                                          \
    do {                                                                                           \
        if (!check_((cond) ? 1 : 0, __FILE__, __LINE__, #cond)) {                                  \
            printf("    ");                                                                        \
            printf(__VA_ARGS__);                                                                   \
            printf("\n");                                                                          \
        }                                                                                          \
    } while (0)

/* A call that must succeed; prints the library's message if it does not. */
#define CHECK_OK(call)                                                                             \
    do {                                                                                           \
        swResult r_ = (call);                                                                      \
        CHECKF(r_ == SW_OK, "%s returned %s: %s", #call, swResultName(r_), swGetLastError());      \
    } while (0)

static const char* result_name(swResult r)
{
    const char* name = swResultName(r);
    return name ? name : "(null)";
}

/* The last error is primed with a known message before each expected failure, so a call that fails
 * without writing its own message is caught (a stale message from an earlier call would pass a plain
 * "non-empty" check). */
static char g_primer[512];

static void prime_last_error(void)
{
    swParamInfo info;
    const char* msg;
    (void)swGetParamInfo(0xFFFFFFFFu, &info); /* out of range: sets a message */
    msg = swGetLastError();
    snprintf(g_primer, sizeof g_primer, "%s", msg ? msg : "");
}

static void expect_error_(swResult expected, swResult got, const char* call, const char* file, int line)
{
    const char* msg = swGetLastError();
    char what[1024];
    snprintf(what, sizeof what, "%s -> %s (expected %s)", call, result_name(got), result_name(expected));
    if (!check_(got == expected, file, line, what)) {
        printf("    message: \"%s\"\n", msg ? msg : "(null)");
        return;
    }
    snprintf(what, sizeof what, "%s: swGetLastError() is a fresh, non-empty message", call);
    if (!check_(msg != NULL && msg[0] != '\0' && strcmp(msg, g_primer) != 0, file, line, what))
        printf("    message: \"%s\", primer: \"%s\"\n", msg ? msg : "(null)", g_primer);
}

#define EXPECT_ERR(expected, call)                                                                 \
    do {                                                                                           \
        prime_last_error();                                                                        \
        expect_error_((expected), (call), #call, __FILE__, __LINE__);                              \
    } while (0)

/* ---------------------------------------------------------------- small helpers */

static swVec3 vec3(float x, float y, float z)
{
    swVec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static swQuat quat(float x, float y, float z, float w)
{
    swQuat q;
    q.x = x;
    q.y = y;
    q.z = z;
    q.w = w;
    return q;
}

static swWorldId null_world(void)
{
    swWorldId id;
    memset(&id, 0, sizeof id);
    return id;
}

static int world_is_null(swWorldId id) { return id.index1 == 0 && id.generation == 0; }

static int same_bits(const void* a, const void* b, size_t n) { return memcmp(a, b, n) == 0; }

static float* float_at(void* base, size_t offset) { return (float*)((unsigned char*)base + offset); }

static float nan_value(void) { return (float)NAN; }
static float inf_value(void) { return (float)INFINITY; }

static swStats get_stats(swWorldId w)
{
    swStats s;
    memset(&s, 0, sizeof s);
    s.structSize = sizeof s;
    CHECK_OK(swWorld_GetStats(w, &s));
    return s;
}

static swModelParams get_params(swWorldId w)
{
    swModelParams p;
    memset(&p, 0, sizeof p);
    p.structSize = sizeof p;
    CHECK_OK(swWorld_GetParams(w, &p));
    return p;
}

static swWorldInfo get_info(swWorldId w)
{
    swWorldInfo info;
    memset(&info, 0, sizeof info);
    info.structSize = sizeof info;
    CHECK_OK(swWorld_GetInfo(w, &info));
    return info;
}

static int near_rel(double a, double b, double rel) { return fabs(a - b) <= rel * (fabs(a) + fabs(b)) + 1e-12; }

/* ---------------------------------------------------------------- world snapshots */

/* The things a failed call must not change. */
typedef struct Scene {
    swWorldId world;
    swEmitterId emitters[4];
    int emitterCount;
    swColliderId colliders[8];
    int colliderCount;
} Scene;

typedef struct Snapshot {
    swStats stats;
    swModelParams params;
    swWorldInfo info;
    swBufferView view[SW_BUFFER_COUNT_];
    unsigned char* bytes[SW_BUFFER_COUNT_];
    swFaucetDef faucet[4];
    uint64_t emitted[4];
    swColliderDef collider[8];
    swVec3 colliderForce[8], colliderTorque[8];
} Snapshot;

static void snapshot_take(const Scene* scene, Snapshot* s)
{
    int b, i;
    memset(s, 0, sizeof *s);
    s->stats = get_stats(scene->world);
    s->params = get_params(scene->world);
    s->info = get_info(scene->world);
    for (b = SW_BUFFER_POSITIONS; b < SW_BUFFER_COUNT_; ++b) {
        swBufferView v;
        size_t n;
        memset(&v, 0, sizeof v);
        CHECK_OK(swWorld_MapBuffer(scene->world, (swBufferType)b, &v));
        s->view[b] = v;
        n = (size_t)v.count * v.stride;
        s->bytes[b] = (unsigned char*)malloc(n ? n : 1);
        if (n && v.data) memcpy(s->bytes[b], v.data, n);
        CHECK_OK(swWorld_UnmapBuffer(scene->world, (swBufferType)b));
    }
    for (i = 0; i < scene->emitterCount; ++i) {
        s->faucet[i].structSize = sizeof s->faucet[i];
        CHECK_OK(swEmitter_GetDef(scene->emitters[i], &s->faucet[i], &s->emitted[i]));
    }
    for (i = 0; i < scene->colliderCount; ++i) {
        s->collider[i].structSize = sizeof s->collider[i];
        CHECK_OK(swCollider_GetDef(scene->colliders[i], &s->collider[i]));
        CHECK_OK(swCollider_GetForce(scene->colliders[i], &s->colliderForce[i], &s->colliderTorque[i]));
    }
}

static void snapshot_free(Snapshot* s)
{
    int b;
    for (b = 0; b < SW_BUFFER_COUNT_; ++b) free(s->bytes[b]);
    memset(s, 0, sizeof *s);
}

/* Compares the world with `before`; prints every difference at the caller's file:line. */
static void expect_unchanged_(const Scene* scene, const Snapshot* before, const char* call, const char* file,
                              int line)
{
    Snapshot now;
    char diff[2048];
    char what[1024];
    size_t used = 0;
    int b, i;
    diff[0] = '\0';
#define NOTE_DIFF(...)                                                                             \
    do {                                                                                           \
        if (used < sizeof diff) used += (size_t)snprintf(diff + used, sizeof diff - used, __VA_ARGS__); \
    } while (0)
#define SAME_FIELD(f)                                                                              \
    if (!same_bits(&before->f, &now.f, sizeof before->f)) NOTE_DIFF(" %s", #f);
    snapshot_take(scene, &now);
    SAME_FIELD(stats.particleCount)
    SAME_FIELD(stats.fluidCount)
    SAME_FIELD(stats.sandCount)
    SAME_FIELD(stats.dryCount)
    SAME_FIELD(stats.wetCount)
    SAME_FIELD(stats.overwetCount)
    SAME_FIELD(stats.waterTotal)
    SAME_FIELD(stats.waterInSand)
    SAME_FIELD(stats.waterEmitted)
    SAME_FIELD(stats.waterAdded)
    SAME_FIELD(stats.time)
    SAME_FIELD(stats.substepsTotal)
    SAME_FIELD(stats.lastSubsteps)
    SAME_FIELD(stats.substepDt)
    SAME_FIELD(stats.maxSpeed)
    SAME_FIELD(stats.flags)
    SAME_FIELD(stats.lastStepMs)
    SAME_FIELD(stats.passMs)
    SAME_FIELD(params)
    SAME_FIELD(info.bytesAllocated)
    SAME_FIELD(info.maxParticles)
    SAME_FIELD(info.particleRadius)
    SAME_FIELD(info.grainMass)
    SAME_FIELD(info.fluidMass)
    for (b = SW_BUFFER_POSITIONS; b < SW_BUFFER_COUNT_; ++b) {
        const size_t n = (size_t)now.view[b].count * now.view[b].stride;
        if (now.view[b].count != before->view[b].count || now.view[b].stride != before->view[b].stride ||
            memcmp(now.bytes[b], before->bytes[b], n) != 0)
            NOTE_DIFF(" buffer%d", b);
    }
    for (i = 0; i < scene->emitterCount; ++i)
        if (!same_bits(&now.faucet[i], &before->faucet[i], sizeof now.faucet[i]) ||
            now.emitted[i] != before->emitted[i])
            NOTE_DIFF(" emitter%d", i);
    for (i = 0; i < scene->colliderCount; ++i)
        if (!same_bits(&now.collider[i], &before->collider[i], sizeof now.collider[i]) ||
            !same_bits(&now.colliderForce[i], &before->colliderForce[i], sizeof now.colliderForce[i]) ||
            !same_bits(&now.colliderTorque[i], &before->colliderTorque[i], sizeof now.colliderTorque[i]))
            NOTE_DIFF(" collider%d", i);
#undef SAME_FIELD
#undef NOTE_DIFF
    snprintf(what, sizeof what, "world unchanged after failed %s", call);
    if (!check_(diff[0] == '\0', file, line, what)) printf("    changed:%s\n", diff);
    snapshot_free(&now);
}

/* An invalid call: the specific error, a fresh message, and the world exactly as it was. */
#define EXPECT_REFUSED(scene, expected, call)                                                      \
    do {                                                                                           \
        Snapshot before_;                                                                          \
        snapshot_take((scene), &before_);                                                          \
        EXPECT_ERR(expected, call);                                                                \
        expect_unchanged_((scene), &before_, #call, __FILE__, __LINE__);                           \
        snapshot_free(&before_);                                                                   \
    } while (0)

/* ---------------------------------------------------------------- parameter table */

typedef struct Field {
    const char* name;
    size_t offset;
} Field;

#define PARAM_FIELD(f) { #f, offsetof(swModelParams, f) }
static const Field kParamFields[] = {
    PARAM_FIELD(k_s),   PARAM_FIELD(k_d),   PARAM_FIELD(k_t),         PARAM_FIELD(v_t_reg),
    PARAM_FIELD(k_bridge), PARAM_FIELD(grain_density), PARAM_FIELD(k_r), PARAM_FIELD(k_p),
    PARAM_FIELD(w_threshold), PARAM_FIELD(w_max), PARAM_FIELD(w_f), PARAM_FIELD(w_fluid),
    PARAM_FIELD(mu),    PARAM_FIELD(rho0),  PARAM_FIELD(k),           PARAM_FIELD(p_g),
    PARAM_FIELD(tension), PARAM_FIELD(max_speed), PARAM_FIELD(cfl),
    PARAM_FIELD(k_st), PARAM_FIELD(mu_s), PARAM_FIELD(mu_r), PARAM_FIELD(k_c), PARAM_FIELD(w_c),
    PARAM_FIELD(d_rupture), PARAM_FIELD(lubrication),
};
#undef PARAM_FIELD
#define PARAM_FIELD_COUNT ((int)(sizeof kParamFields / sizeof kParamFields[0]))

static const Field* param_field(const char* name)
{
    int i;
    for (i = 0; i < PARAM_FIELD_COUNT; ++i)
        if (name && strcmp(kParamFields[i].name, name) == 0) return &kParamFields[i];
    return NULL;
}

/* ---------------------------------------------------------------- test scene */

static const float kR = 0.01f;

static swWorldDef small_world_def(uint32_t maxParticles)
{
    swWorldDef def = swDefaultWorldDef();
    def.backend = SW_BACKEND_CPU;
    def.domainMin = vec3(0.0f, 0.0f, 0.0f);
    def.domainMax = vec3(0.5f, 0.5f, 0.5f);
    def.maxParticles = maxParticles;
    def.threadCount = 2;
    return def;
}

static swBoxDef box(float x0, float y0, float z0, float x1, float y1, float z1)
{
    swBoxDef b = swDefaultBoxDef();
    b.lo = vec3(x0, y0, z0);
    b.hi = vec3(x1, y1, z1);
    return b;
}

static swFaucetDef faucet_def(void)
{
    swFaucetDef f = swDefaultFaucetDef();
    f.position = vec3(0.15f, 0.4f, 0.15f);
    f.direction = vec3(0.0f, -1.0f, 0.0f);
    f.speed = 1.0f;
    f.radius = 0.02f;
    f.rate = 400.0f;
    f.enabled = 1;
    return f;
}

static swColliderDef collider_def(swShape shape, int kinematic)
{
    swColliderDef c = swDefaultColliderDef();
    c.shape = shape;
    c.rotation = quat(0.0f, 0.0f, 0.0f, 1.0f);
    c.kinematic = kinematic;
    switch (shape) {
    case SW_SHAPE_PLANE:
        c.position = vec3(0.0f, 0.0f, 0.0f);
        break;
    case SW_SHAPE_BOX:
        c.position = vec3(0.42f, 0.05f, 0.1f);
        c.halfExtents = vec3(0.03f, 0.05f, 0.03f);
        break;
    case SW_SHAPE_SPHERE:
        c.position = vec3(0.42f, 0.05f, 0.4f);
        c.radius = 0.04f;
        break;
    default:
        c.position = vec3(0.1f, 0.3f, 0.42f);
        c.radius = 0.02f;
        c.halfHeight = 0.05f;
        break;
    }
    if (kinematic) c.linearVelocity = vec3(0.05f, 0.0f, 0.0f);
    return c;
}

/* A small world with sand, water, a faucet and one collider of each shape, stepped a little so its
 * state is not trivial. */
static Scene make_scene(void)
{
    Scene s;
    swWorldDef def = small_world_def(6000);
    swBoxDef sand = box(0.05f, 0.0f, 0.05f, 0.25f, 0.08f, 0.25f);
    swBoxDef wet = box(0.27f, 0.0f, 0.05f, 0.37f, 0.04f, 0.15f);
    swBoxDef water = box(0.3f, 0.2f, 0.3f, 0.36f, 0.26f, 0.36f);
    swFaucetDef f = faucet_def();
    swColliderDef c;
    memset(&s, 0, sizeof s);
    CHECK_OK(swCreateWorld(&def, &s.world));
    CHECK_OK(swWorld_AddSandBox(s.world, &sand, NULL));
    wet.wetness = 0.8f;
    CHECK_OK(swWorld_AddSandBox(s.world, &wet, NULL));
    CHECK_OK(swWorld_AddWaterBox(s.world, &water, NULL));
    CHECK_OK(swWorld_CreateFaucet(s.world, &f, &s.emitters[s.emitterCount++]));
    c = collider_def(SW_SHAPE_PLANE, 0);
    CHECK_OK(swWorld_CreateCollider(s.world, &c, &s.colliders[s.colliderCount++]));
    c = collider_def(SW_SHAPE_BOX, 1);
    CHECK_OK(swWorld_CreateCollider(s.world, &c, &s.colliders[s.colliderCount++]));
    c = collider_def(SW_SHAPE_SPHERE, 0);
    CHECK_OK(swWorld_CreateCollider(s.world, &c, &s.colliders[s.colliderCount++]));
    c = collider_def(SW_SHAPE_CAPSULE, 1);
    CHECK_OK(swWorld_CreateCollider(s.world, &c, &s.colliders[s.colliderCount++]));
    CHECK_OK(swWorld_Step(s.world, 0.01f, 0));
    return s;
}

/* ---------------------------------------------------------------- tests: version and tables */

static void test_version(void)
{
    char expected[64];
    const char* text = swGetVersionString();
    CHECK(swGetVersion() == SW_VERSION);
    snprintf(expected, sizeof expected, "%d.%d.%d", SW_VERSION_MAJOR, SW_VERSION_MINOR, SW_VERSION_PATCH);
    CHECK(text != NULL);
    CHECKF(text != NULL && strcmp(text, expected) == 0, "swGetVersionString() = \"%s\", header says %s",
           text ? text : "(null)", expected);
}

static void test_result_names(void)
{
    static const swResult codes[] = {
        SW_OK, SW_ERROR_NULL_POINTER, SW_ERROR_INVALID_ARGUMENT, SW_ERROR_NOT_FINITE, SW_ERROR_OUT_OF_RANGE,
        SW_ERROR_INVALID_BOX, SW_ERROR_STALE_ID, SW_ERROR_CAPACITY, SW_ERROR_ALREADY_MAPPED,
        SW_ERROR_NOT_MAPPED, SW_ERROR_BUFFER_MAPPED, SW_ERROR_BACKEND_UNAVAILABLE, SW_ERROR_OUT_OF_MEMORY,
        SW_ERROR_UNKNOWN_NAME, SW_ERROR_INTERNAL, SW_ERROR_NOT_READY, SW_ERROR_BUSY, SW_ERROR_INVALID_SNAPSHOT,
        SW_ERROR_IO,
    };
    int i, j;
    const int n = (int)(sizeof codes / sizeof codes[0]);
    CHECK(swResultName(SW_OK) != NULL && strcmp(swResultName(SW_OK), "SW_OK") == 0);
    CHECK(swResultName(SW_ERROR_STALE_ID) != NULL && strcmp(swResultName(SW_ERROR_STALE_ID), "SW_ERROR_STALE_ID") == 0);
    CHECK(swResultName(SW_ERROR_CAPACITY) != NULL && strcmp(swResultName(SW_ERROR_CAPACITY), "SW_ERROR_CAPACITY") == 0);
    for (i = 0; i < n; ++i) {
        const char* a = swResultName(codes[i]);
        CHECKF(a != NULL && strncmp(a, "SW_", 3) == 0, "swResultName(%d) = %s", (int)codes[i], a ? a : "(null)");
        for (j = 0; j < i; ++j) {
            const char* b = swResultName(codes[j]);
            CHECKF(a == NULL || b == NULL || strcmp(a, b) != 0, "codes %d and %d share the name %s",
                   (int)codes[i], (int)codes[j], a ? a : "");
        }
    }
    CHECK(swResultName((swResult)-999) != NULL); /* unknown code: still a string, not a crash */
    CHECK(swGetLastError() != NULL);
}

static void test_pass_names(void)
{
    uint32_t i, j;
    for (i = 0; i < SW_PASS_COUNT; ++i) {
        const char* a = swPassName(i);
        CHECKF(a != NULL && a[0] != '\0', "swPassName(%u)", (unsigned)i);
        for (j = 0; j < i; ++j) CHECK(a == NULL || swPassName(j) == NULL || strcmp(a, swPassName(j)) != 0);
    }
    CHECK(swPassName(SW_PASS_FORCES) != NULL && strcmp(swPassName(SW_PASS_FORCES), "forces") == 0);
    (void)swPassName(SW_PASS_COUNT); /* out of range: must not crash */
}

static void test_param_table(void)
{
    const uint32_t count = swGetParamCount();
    const swModelParams defaults = swDefaultModelParams(kR);
    int seen[PARAM_FIELD_COUNT];
    uint32_t i;
    swParamInfo info;
    memset(seen, 0, sizeof seen);
    CHECKF(count == (uint32_t)PARAM_FIELD_COUNT, "swGetParamCount() = %u, swModelParams has %d fields",
           (unsigned)count, PARAM_FIELD_COUNT);
    CHECK((sizeof(swModelParams) - sizeof(uint32_t)) / sizeof(float) == (size_t)PARAM_FIELD_COUNT);
    for (i = 0; i < count; ++i) {
        const Field* field;
        swModelParams p = defaults;
        swModelParams expected;
        float value = -1.0f, got = -1.0f, target;
        memset(&info, 0, sizeof info);
        CHECK_OK(swGetParamInfo(i, &info));
        CHECKF(info.name && info.name[0], "param %u has a name", (unsigned)i);
        CHECKF(info.unit && info.unit[0], "param %s has a unit", info.name ? info.name : "?");
        CHECKF(info.description && strlen(info.description) > 10, "param %s has a description",
               info.name ? info.name : "?");
        CHECKF(info.minValue <= info.maxValue, "param %s range [%g, %g]", info.name ? info.name : "?",
               (double)info.minValue, (double)info.maxValue);
        field = param_field(info.name);
        CHECKF(field != NULL, "param %u is named \"%s\", not a swModelParams field", (unsigned)i,
               info.name ? info.name : "(null)");
        if (!field) continue;
        seen[field - kParamFields] += 1;
        /* the default lies in the advertised range */
        value = *float_at(&p, field->offset);
        CHECKF(value >= info.minValue && value <= info.maxValue, "default %s = %g outside [%g, %g]", info.name,
               (double)value, (double)info.minValue, (double)info.maxValue);
        /* Get by name reads that very field */
        CHECK_OK(swModelParams_Get(&p, info.name, &got));
        CHECKF(same_bits(&got, &value, sizeof got), "Get(%s) = %g, field holds %g", info.name, (double)got,
               (double)value);
        /* Set by name writes that field and only that one; Get reads it back */
        target = value * 1.5f + 0.125f;
        expected = p;
        *float_at(&expected, field->offset) = target;
        CHECK_OK(swModelParams_Set(&p, info.name, target));
        CHECKF(same_bits(&p, &expected, sizeof p), "Set(%s) changed exactly that field", info.name);
        got = 0.0f;
        CHECK_OK(swModelParams_Get(&p, info.name, &got));
        CHECKF(same_bits(&got, &target, sizeof got), "Get(%s) after Set(%g) = %g", info.name, (double)target,
               (double)got);
    }
    for (i = 0; i < (uint32_t)PARAM_FIELD_COUNT; ++i)
        CHECKF(seen[i] == 1, "field %s appears %d times in the parameter table", kParamFields[i].name, seen[i]);
}

/* ---------------------------------------------------------------- tests: defaults */

static void test_defaults(void)
{
    const swWorldDef def = swDefaultWorldDef();
    const swModelParams p = swDefaultModelParams(0.01f);
    const swModelParams p2 = swDefaultModelParams(0.02f);
    const swModelParams pBad1 = swDefaultModelParams(-1.0f);
    const swModelParams pBad2 = swDefaultModelParams(nan_value());
    const swModelParams pBad3 = swDefaultModelParams(0.0f);
    const swBoxDef b = swDefaultBoxDef();
    const swFaucetDef f = swDefaultFaucetDef();
    const swColliderDef c = swDefaultColliderDef();
    const swParticlesDef pd = swDefaultParticlesDef();
    int i;

    /* the world def: documented values */
    CHECK(def.structSize == sizeof(swWorldDef));
    CHECK(def.backend == SW_BACKEND_AUTO);
    CHECK(def.model == SW_MODEL_DEFAULT);
    CHECK(def.particleRadius == 0.01f);
    CHECK(def.domainMin.x == 0.0f && def.domainMin.y == 0.0f && def.domainMin.z == 0.0f);
    CHECK(def.domainMax.x == 1.0f && def.domainMax.y == 1.0f && def.domainMax.z == 1.0f);
    CHECK(def.gravity.x == 0.0f && def.gravity.y == -9.81f && def.gravity.z == 0.0f);
    CHECK(def.maxParticles == 200000u);
    CHECK(def.threadCount == 0u);
    CHECK(same_bits(&def.params, &p, sizeof p));
    CHECK(def.glContext == SW_GL_CONTEXT_OWN);
    CHECK(def.glGetProcAddress == NULL);

    /* model parameters: finite, physical, consistent */
    CHECK(p.structSize == sizeof(swModelParams));
    for (i = 0; i < PARAM_FIELD_COUNT; ++i) {
        swModelParams copy = p;
        const float v = *float_at(&copy, kParamFields[i].offset);
        CHECKF(isfinite(v) && v >= 0.0f, "default %s = %g", kParamFields[i].name, (double)v);
    }
    CHECKF(p.rho0 >= 900.0f && p.rho0 <= 1100.0f, "rho0 = %g kg/m^3 (water ~1000)", (double)p.rho0);
    CHECKF(p.grain_density >= 1200.0f && p.grain_density <= 3000.0f, "grain_density = %g kg/m^3 (quartz ~2650)",
           (double)p.grain_density);
    CHECK(p.k_s > 0.0f && p.k > 0.0f && p.mu > 0.0f && p.max_speed > 0.0f);
    CHECK(p.cfl > 0.0f && p.cfl <= 1.0f);
    CHECK(p.w_max > 0.0f && p.w_threshold > 0.0f && p.w_threshold < p.w_max);
    CHECK(p.w_fluid > 0.0f && p.w_fluid <= p.w_max);
    CHECKF(p.k_r * p.w_max < 0.01f, "saturated radius R - k_r w_max = %g m must stay > 0",
           (double)(0.01f - p.k_r * p.w_max));
    CHECK(p2.k_r * p2.w_max < 0.02f);
    /* scaled with R: stiffness changes, dimensionless values do not */
    CHECK(p2.k_s != p.k_s);
    CHECK(p2.w_max == p.w_max && p2.w_threshold == p.w_threshold && p2.w_fluid == p.w_fluid);
    CHECK(p2.rho0 == p.rho0 && p2.grain_density == p.grain_density);
    /* invalid R gives the R = 0.01 defaults */
    CHECK(same_bits(&pBad1, &p, sizeof p));
    CHECK(same_bits(&pBad2, &p, sizeof p));
    CHECK(same_bits(&pBad3, &p, sizeof p));

    CHECK(b.structSize == sizeof(swBoxDef));
    CHECK(b.wetness == 0.0f && b.velocity.x == 0.0f && b.velocity.y == 0.0f && b.velocity.z == 0.0f);

    CHECK(f.structSize == sizeof(swFaucetDef));
    CHECK(f.enabled == 1);
    CHECK(f.speed > 0.0f && f.radius > 0.0f && f.rate >= 0.0f);
    CHECK(f.direction.x != 0.0f || f.direction.y != 0.0f || f.direction.z != 0.0f);

    CHECK(c.structSize == sizeof(swColliderDef));
    CHECK(c.rotation.x == 0.0f && c.rotation.y == 0.0f && c.rotation.z == 0.0f && c.rotation.w == 1.0f);
    CHECK(c.kinematic == 0);

    CHECK(pd.structSize == sizeof(swParticlesDef));
    CHECK(pd.count == 0 && pd.positions == NULL && pd.velocities == NULL && pd.wetness == NULL);
}

/* info and stats name the same backend and renderer; the strings are non-empty and terminated */
static void check_renderer(const swWorldInfo* info, swStats stats)
{
    CHECKF(stats.backend == info->backend, "stats.backend %d, info.backend %d", (int)stats.backend,
           (int)info->backend);
    CHECK(stats.backend != SW_BACKEND_AUTO);
    CHECK(memchr(info->renderer, '\0', sizeof info->renderer) != NULL);
    CHECK(memchr(stats.renderer, '\0', sizeof stats.renderer) != NULL);
    CHECK(memchr(info->backendName, '\0', sizeof info->backendName) != NULL);
    CHECK(info->renderer[0] != '\0' && stats.renderer[0] != '\0');
    CHECKF(strncmp(info->renderer, stats.renderer, sizeof info->renderer) == 0, "info \"%.127s\", stats \"%.127s\"",
           info->renderer, stats.renderer);
}

static void test_world_round_trip(void)
{
    swWorldDef def = swDefaultWorldDef();
    swWorldId w = null_world();
    swModelParams got, changed;
    swWorldInfo info;
    const double pi = 3.14159265358979323846;
    double volume;

    /* the default def as is (200k capacity, auto backend, all cores) */
    CHECK_OK(swCreateWorld(&def, &w));
    CHECK(swWorld_IsValid(w) == 1);
    CHECK(!world_is_null(w));
    got = get_params(w);
    CHECKF(same_bits(&got, &def.params, sizeof got), "swWorld_GetParams equals def.params");
    info = get_info(w);
    CHECK(info.structSize == sizeof(swWorldInfo));
    /* auto resolves to a real backend, never AUTO; on cpu the renderer says why auto chose it */
    CHECKF(info.backend == SW_BACKEND_CPU || info.backend == SW_BACKEND_GL, "auto gives cpu or gl (got %d)",
           (int)info.backend);
    CHECK(strcmp(info.backendName, info.backend == SW_BACKEND_GL ? "gl" : "cpu") == 0);
    check_renderer(&info, get_stats(w));
    if (info.backend == SW_BACKEND_CPU)
        CHECKF(strncmp(info.renderer, "cpu, ", 5) == 0 && strstr(info.renderer, " (auto: ") != NULL,
               "a cpu world by auto says why: \"%s\"", info.renderer);
    CHECKF(info.model == SW_MODEL_STATIC, "the default model resolves to SW_MODEL_STATIC (got %d)", (int)info.model);
    CHECK(info.particleRadius == def.particleRadius);
    CHECK(info.h == 2.0f * def.particleRadius);
    volume = 4.0 / 3.0 * pi * pow(def.particleRadius, 3.0);
    CHECKF(near_rel(info.grainVolume, volume, 1e-5), "grainVolume %g, 4/3 pi R^3 = %g", (double)info.grainVolume, volume);
    CHECKF(near_rel(info.grainMass, def.params.grain_density * volume, 1e-5), "grainMass %g", (double)info.grainMass);
    CHECKF(near_rel(info.fluidMass, def.params.rho0 * pow(def.particleRadius, 3.0), 1e-5), "fluidMass %g",
           (double)info.fluidMass);
    CHECK(info.maxParticles == def.maxParticles);
    CHECK(info.threadCount >= 1);
    /* the static model's cells reach liquid bridges: size max(h, 2R + d_rupture) = 0.021 m */
    CHECKF(info.gridCells[0] == (uint32_t)ceil(1.0 / (2.0 * def.particleRadius + def.params.d_rupture)),
           "gridCells %u", (unsigned)info.gridCells[0]);
    CHECK(info.gridCells[1] == info.gridCells[0] && info.gridCells[2] == info.gridCells[0]);
    CHECK(info.domainMax.x == 1.0f && info.gravity.y == -9.81f);
    CHECK(info.bytesPerParticle > 0);
    CHECKF(info.bytesAllocated >= (uint64_t)info.bytesPerParticle * info.maxParticles,
           "bytesAllocated %llu >= %u per particle x %u", (unsigned long long)info.bytesAllocated,
           (unsigned)info.bytesPerParticle, (unsigned)info.maxParticles);
    {
        swStats s = get_stats(w);
        CHECK(s.structSize == sizeof(swStats));
        CHECK(s.particleCount == 0 && s.waterTotal == 0.0 && s.time == 0.0 && s.flags == 0);
        CHECK(s.substepDt > 0.0f);
    }
    /* parameters round-trip through SetParams */
    changed = get_params(w);
    changed.k_p *= 2.0f;
    changed.mu *= 0.5f;
    CHECK_OK(swWorld_SetParams(w, &changed));
    got = get_params(w);
    CHECK(same_bits(&got, &changed, sizeof got));
    CHECK_OK(swDestroyWorld(w));
    CHECK(swWorld_IsValid(w) == 0);

    /* a def with changed params and radius: GetParams gives them back exactly */
    def = small_world_def(1000);
    def.particleRadius = 0.02f;
    def.params = swDefaultModelParams(0.02f);
    def.params.k_s *= 1.25f;
    def.params.w_threshold = 0.3f;
    def.model = SW_MODEL_PAPER;
    def.seed = 1234;
    CHECK_OK(swCreateWorld(&def, &w));
    got = get_params(w);
    CHECK(same_bits(&got, &def.params, sizeof got));
    info = get_info(w);
    CHECK(info.threadCount == 2);
    CHECK(info.h == 0.04f);
    /* asked for cpu by name: "cpu, 2 threads", no auto reason */
    CHECK(info.backend == SW_BACKEND_CPU);
    check_renderer(&info, get_stats(w));
    CHECKF(strcmp(info.renderer, "cpu, 2 threads") == 0, "renderer \"%s\"", info.renderer);
    CHECK_OK(swDestroyWorld(w));

    /* SW_GL_CONTEXT_CURRENT (with or without a loader) means nothing to cpu: the world is made */
    def = small_world_def(100);
    def.glContext = SW_GL_CONTEXT_CURRENT;
    CHECK_OK(swCreateWorld(&def, &w));
    CHECK(get_info(w).backend == SW_BACKEND_CPU);
    CHECK_OK(swDestroyWorld(w));
}

/* ---------------------------------------------------------------- tests: world creation errors */

static void expect_create_fails_(const swWorldDef* def, swResult expected, const char* what, const char* file, int line)
{
    swWorldId w;
    w.index1 = 77;
    w.generation = 77;
    prime_last_error();
    expect_error_(expected, swCreateWorld(def, &w), what, file, line);
    check_(world_is_null(w), file, line, "on failure *outWorld is the null id");
    if (!world_is_null(w) && swWorld_IsValid(w)) (void)swDestroyWorld(w);
}
#define EXPECT_CREATE_FAILS(def, expected, what) expect_create_fails_(&(def), (expected), (what), __FILE__, __LINE__)

static void test_create_errors(void)
{
    swWorldDef def;
    swWorldId w = null_world();
    char what[128];
    int i;
    static const size_t vecFields[] = {
        offsetof(swWorldDef, domainMin), offsetof(swWorldDef, domainMax), offsetof(swWorldDef, gravity),
    };
    static const char* vecNames[] = {"domainMin", "domainMax", "gravity"};

    EXPECT_ERR(SW_ERROR_NULL_POINTER, swCreateWorld(NULL, &w));
    def = small_world_def(100);
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swCreateWorld(&def, NULL));

    def = small_world_def(100);
    def.structSize = 0;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_ARGUMENT, "structSize 0");
    def = small_world_def(100);
    def.structSize = sizeof(swWorldDef) + 4;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_ARGUMENT, "structSize too large");
    def = small_world_def(100);
    def.params.structSize = 12;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_ARGUMENT, "params.structSize wrong");

    def = small_world_def(100);
    def.backend = SW_BACKEND_GL;
    def.glContext = SW_GL_CONTEXT_CURRENT; /* this thread has no context current */
    EXPECT_CREATE_FAILS(def, SW_ERROR_BACKEND_UNAVAILABLE, "gl backend in the caller's context, none current");
    def.glContext = SW_GL_CONTEXT_OWN;
    def.backend = (swBackend)3;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_ARGUMENT, "backend 3");
    def.backend = SW_BACKEND_FORCE_U32;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_ARGUMENT, "backend FORCE_U32");
    def = small_world_def(100);
    def.glContext = (swGLContext)2;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_ARGUMENT, "glContext 2");
    def.glContext = SW_GL_CONTEXT_FORCE_U32;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_ARGUMENT, "glContext FORCE_U32");
    def = small_world_def(100);
    def.model = (swModel)3;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_ARGUMENT, "model 2");
    def.model = SW_MODEL_FORCE_U32;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_ARGUMENT, "model FORCE_U32");

    def = small_world_def(100);
    def.particleRadius = 0.0f;
    EXPECT_CREATE_FAILS(def, SW_ERROR_OUT_OF_RANGE, "particleRadius 0");
    def.particleRadius = -0.01f;
    EXPECT_CREATE_FAILS(def, SW_ERROR_OUT_OF_RANGE, "particleRadius < 0");
    def.particleRadius = nan_value();
    EXPECT_CREATE_FAILS(def, SW_ERROR_NOT_FINITE, "particleRadius NaN");
    def.particleRadius = inf_value();
    EXPECT_CREATE_FAILS(def, SW_ERROR_NOT_FINITE, "particleRadius inf");

    for (i = 0; i < 9; ++i) {
        def = small_world_def(100);
        *float_at(&def, vecFields[i / 3] + sizeof(float) * (size_t)(i % 3)) = nan_value();
        snprintf(what, sizeof what, "%s[%d] NaN", vecNames[i / 3], i % 3);
        EXPECT_CREATE_FAILS(def, SW_ERROR_NOT_FINITE, what);
        *float_at(&def, vecFields[i / 3] + sizeof(float) * (size_t)(i % 3)) = -inf_value();
        snprintf(what, sizeof what, "%s[%d] -inf", vecNames[i / 3], i % 3);
        EXPECT_CREATE_FAILS(def, SW_ERROR_NOT_FINITE, what);
    }
    for (i = 0; i < PARAM_FIELD_COUNT; ++i) {
        def = small_world_def(100);
        *float_at(&def.params, kParamFields[i].offset) = nan_value();
        snprintf(what, sizeof what, "params.%s NaN", kParamFields[i].name);
        EXPECT_CREATE_FAILS(def, SW_ERROR_NOT_FINITE, what);
        *float_at(&def.params, kParamFields[i].offset) = inf_value();
        snprintf(what, sizeof what, "params.%s inf", kParamFields[i].name);
        EXPECT_CREATE_FAILS(def, SW_ERROR_NOT_FINITE, what);
    }

    /* inverted and empty domains */
    def = small_world_def(100);
    def.domainMin.x = 0.6f;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_BOX, "domain inverted in x");
    def = small_world_def(100);
    def.domainMax.y = 0.0f;
    EXPECT_CREATE_FAILS(def, SW_ERROR_INVALID_BOX, "domain empty in y");

    def = small_world_def(0);
    EXPECT_CREATE_FAILS(def, SW_ERROR_OUT_OF_RANGE, "maxParticles 0");
    def = small_world_def(100);
    def.threadCount = 100000;
    EXPECT_CREATE_FAILS(def, SW_ERROR_OUT_OF_RANGE, "threadCount 100000");
    def = small_world_def(100);
    def.domainMax = vec3(1000.0f, 1000.0f, 1000.0f); /* 5e13 grid cells */
    EXPECT_CREATE_FAILS(def, SW_ERROR_OUT_OF_RANGE, "domain too large for its grid");

    /* out-of-range parameters */
    def = small_world_def(100);
    def.params.k_s = -1.0f;
    EXPECT_CREATE_FAILS(def, SW_ERROR_OUT_OF_RANGE, "k_s < 0");
    def = small_world_def(100);
    def.params.w_threshold = def.params.w_max * 1.5f;
    EXPECT_CREATE_FAILS(def, SW_ERROR_OUT_OF_RANGE, "w_threshold > w_max");
    def = small_world_def(100);
    def.params.k_r = 1.5f * def.particleRadius / def.params.w_max;
    EXPECT_CREATE_FAILS(def, SW_ERROR_OUT_OF_RANGE, "k_r * w_max >= R");
    /* the same params are fine at a larger radius, so the cross check uses the world's own R */
    def.particleRadius = 0.02f;
    CHECK_OK(swCreateWorld(&def, &w));
    CHECK_OK(swDestroyWorld(w));
}

/* ---------------------------------------------------------------- tests: errors on a live world */

static void test_param_errors(const Scene* s)
{
    int i;
    swParamInfo info;
    float v = 0.0f;
    swModelParams p = get_params(s->world);

    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_SetParams(s->world, NULL));
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_GetParams(s->world, NULL));
    p.structSize = 0;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_SetParams(s->world, &p));
    p = get_params(s->world);
    p.structSize = sizeof p + 8;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_SetParams(s->world, &p));

    for (i = 0; i < PARAM_FIELD_COUNT; ++i) {
        p = get_params(s->world);
        *float_at(&p, kParamFields[i].offset) = nan_value();
        EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_SetParams(s->world, &p));
        *float_at(&p, kParamFields[i].offset) = -inf_value();
        EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_SetParams(s->world, &p));
    }
    /* every parameter below its minimum and above its maximum (where those are finite) */
    for (i = 0; i < (int)swGetParamCount(); ++i) {
        const Field* field;
        memset(&info, 0, sizeof info);
        CHECK_OK(swGetParamInfo((uint32_t)i, &info));
        field = param_field(info.name);
        if (!field) continue;
        if (info.minValue > -1e37f) {
            p = get_params(s->world);
            *float_at(&p, field->offset) = info.minValue - (fabsf(info.minValue) * 0.5f + 1.0f);
            EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_SetParams(s->world, &p));
        }
        if (info.maxValue < 1e37f) {
            p = get_params(s->world);
            *float_at(&p, field->offset) = info.maxValue + fabsf(info.maxValue) * 0.5f + 1.0f;
            EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_SetParams(s->world, &p));
        }
    }
    p = get_params(s->world);
    p.k_s = -5.0f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_SetParams(s->world, &p));
    p = get_params(s->world);
    p.w_threshold = p.w_max + 0.1f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_SetParams(s->world, &p));
    p = get_params(s->world);
    p.k_r = kR / p.w_max; /* k_r w_max = R: a saturated grain would have radius 0 */
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_SetParams(s->world, &p));
    p = get_params(s->world);
    p.cfl = 0.0f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_SetParams(s->world, &p));

    /* the name-based accessors */
    p = get_params(s->world);
    EXPECT_ERR(SW_ERROR_UNKNOWN_NAME, swModelParams_Get(&p, "no_such_param", &v));
    EXPECT_ERR(SW_ERROR_UNKNOWN_NAME, swModelParams_Set(&p, "K_S", 1.0f));
    EXPECT_ERR(SW_ERROR_UNKNOWN_NAME, swModelParams_Set(&p, "", 1.0f));
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swModelParams_Get(NULL, "k_s", &v));
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swModelParams_Get(&p, NULL, &v));
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swModelParams_Get(&p, "k_s", NULL));
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swModelParams_Set(NULL, "k_s", 1.0f));
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swModelParams_Set(&p, NULL, 1.0f));
    EXPECT_ERR(SW_ERROR_NOT_FINITE, swModelParams_Set(&p, "k_s", nan_value()));
    EXPECT_ERR(SW_ERROR_NOT_FINITE, swModelParams_Set(&p, "w_max", -inf_value()));
    p.structSize = 0;
    EXPECT_ERR(SW_ERROR_INVALID_ARGUMENT, swModelParams_Set(&p, "k_s", 1.0f));
    EXPECT_ERR(SW_ERROR_INVALID_ARGUMENT, swModelParams_Get(&p, "k_s", &v));
    p.structSize = sizeof p;
    {
        swModelParams fresh = get_params(s->world);
        CHECK(same_bits(&p, &fresh, sizeof p)); /* failed Sets left the struct alone */
    }
    EXPECT_ERR(SW_ERROR_OUT_OF_RANGE, swGetParamInfo(swGetParamCount(), &info));
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swGetParamInfo(0, NULL));
}

static void test_box_errors(const Scene* s)
{
    swBoxDef b;
    uint32_t added = 12345;
    int i;
    static const size_t floatFields[] = {
        offsetof(swBoxDef, lo), offsetof(swBoxDef, lo) + 4, offsetof(swBoxDef, lo) + 8,
        offsetof(swBoxDef, hi), offsetof(swBoxDef, hi) + 4, offsetof(swBoxDef, hi) + 8,
        offsetof(swBoxDef, velocity), offsetof(swBoxDef, velocity) + 4, offsetof(swBoxDef, velocity) + 8,
        offsetof(swBoxDef, wetness),
    };

    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_AddSandBox(s->world, NULL, &added));
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_AddWaterBox(s->world, NULL, &added));

    b = box(0.3f, 0.3f, 0.3f, 0.4f, 0.4f, 0.4f);
    b.structSize = 0;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_AddSandBox(s->world, &b, &added));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_AddWaterBox(s->world, &b, &added));
    b.structSize = sizeof b - 4;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_AddSandBox(s->world, &b, &added));
    /* A packing that is none of the enum's (under UBSan, 7 in a C++ reader of an enum without a
     * 32-bit sentinel was undefined behaviour) */
    b = box(0.3f, 0.3f, 0.3f, 0.4f, 0.4f, 0.4f);
    b.packing = (swPacking)7;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_AddSandBox(s->world, &b, &added));
    b.packing = SW_PACKING_FORCE_U32;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_AddSandBox(s->world, &b, &added));

    for (i = 0; i < (int)(sizeof floatFields / sizeof floatFields[0]); ++i) {
        b = box(0.3f, 0.3f, 0.3f, 0.4f, 0.4f, 0.4f);
        *float_at(&b, floatFields[i]) = nan_value();
        EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_AddSandBox(s->world, &b, &added));
        if (floatFields[i] != offsetof(swBoxDef, wetness)) /* water ignores wetness */
            EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_AddWaterBox(s->world, &b, &added));
        *float_at(&b, floatFields[i]) = inf_value();
        EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_AddSandBox(s->world, &b, &added));
        if (floatFields[i] != offsetof(swBoxDef, wetness))
            EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_AddWaterBox(s->world, &b, &added));
    }

    b = box(0.4f, 0.3f, 0.3f, 0.3f, 0.4f, 0.4f); /* inverted in x */
    EXPECT_REFUSED(s, SW_ERROR_INVALID_BOX, swWorld_AddSandBox(s->world, &b, &added));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_BOX, swWorld_AddWaterBox(s->world, &b, &added));
    b = box(0.3f, 0.4f, 0.3f, 0.4f, 0.3f, 0.4f); /* inverted in y */
    EXPECT_REFUSED(s, SW_ERROR_INVALID_BOX, swWorld_AddSandBox(s->world, &b, &added));
    b = box(0.3f, 0.3f, 0.4f, 0.4f, 0.4f, 0.3f); /* inverted in z */
    EXPECT_REFUSED(s, SW_ERROR_INVALID_BOX, swWorld_AddWaterBox(s->world, &b, &added));
    b = box(0.3f, 0.3f, 0.3f, 0.3f, 0.4f, 0.4f); /* empty */
    EXPECT_REFUSED(s, SW_ERROR_INVALID_BOX, swWorld_AddSandBox(s->world, &b, &added));
    b = box(2.0f, 2.0f, 2.0f, 3.0f, 3.0f, 3.0f); /* wholly outside the domain */
    EXPECT_REFUSED(s, SW_ERROR_INVALID_BOX, swWorld_AddSandBox(s->world, &b, &added));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_BOX, swWorld_AddWaterBox(s->world, &b, &added));
    b = box(-0.1f, 0.3f, 0.3f, 0.1f, 0.4f, 0.4f); /* partly outside */
    EXPECT_REFUSED(s, SW_ERROR_INVALID_BOX, swWorld_AddSandBox(s->world, &b, &added));
    b = box(0.3f, 0.3f, 0.3f, 0.4f, 0.6f, 0.4f);
    EXPECT_REFUSED(s, SW_ERROR_INVALID_BOX, swWorld_AddWaterBox(s->world, &b, &added));

    b = box(0.3f, 0.3f, 0.3f, 0.4f, 0.4f, 0.4f);
    b.wetness = -0.1f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_AddSandBox(s->world, &b, &added));
    b.wetness = get_params(s->world).w_max * 1.01f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_AddSandBox(s->world, &b, &added));
    CHECK(added == 12345); /* a refused add reports nothing */
}

static void test_particles_errors(const Scene* s)
{
    float pos[9] = {0.3f, 0.3f, 0.3f, 0.32f, 0.3f, 0.3f, 0.34f, 0.3f, 0.3f};
    float vel[9] = {0};
    float wet[3] = {0.1f, 0.2f, 0.3f};
    swParticlesDef d;
    uint32_t added = 0;
    int i;

#define FRESH_PARTICLES()                                                                          \
    do {                                                                                           \
        d = swDefaultParticlesDef();                                                               \
        d.phase = SW_PHASE_SAND;                                                                   \
        d.count = 3;                                                                               \
        d.positions = pos;                                                                         \
        d.velocities = vel;                                                                        \
        d.wetness = wet;                                                                           \
    } while (0)

    FRESH_PARTICLES();
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_AddParticles(s->world, NULL, &added));
    d.positions = NULL;
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_AddParticles(s->world, &d, &added));
    FRESH_PARTICLES();
    d.structSize = 1;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_AddParticles(s->world, &d, &added));
    FRESH_PARTICLES();
    d.phase = (swPhase)0;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_AddParticles(s->world, &d, &added));
    d.phase = (swPhase)3;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_AddParticles(s->world, &d, &added));

    /* one bad value in the last particle refuses the whole add */
    for (i = 0; i < 3; ++i) {
        FRESH_PARTICLES();
        pos[6 + i] = nan_value();
        EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_AddParticles(s->world, &d, &added));
        pos[6 + i] = inf_value();
        EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_AddParticles(s->world, &d, &added));
        pos[6 + i] = 0.9f; /* outside the 0.5 m domain */
        EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_AddParticles(s->world, &d, &added));
        pos[6 + i] = -0.01f;
        EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_AddParticles(s->world, &d, &added));
        pos[6 + i] = i == 0 ? 0.34f : 0.3f;
        vel[6 + i] = nan_value();
        EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_AddParticles(s->world, &d, &added));
        vel[6 + i] = 0.0f;
    }
    FRESH_PARTICLES();
    wet[2] = nan_value();
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_AddParticles(s->world, &d, &added));
    wet[2] = -0.1f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_AddParticles(s->world, &d, &added));
    wet[2] = get_params(s->world).w_max * 1.5f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_AddParticles(s->world, &d, &added));
    /* fluid carries (0, w_fluid] */
    d.phase = SW_PHASE_FLUID;
    wet[2] = 0.0f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_AddParticles(s->world, &d, &added));
    wet[2] = get_params(s->world).w_fluid * 1.5f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_AddParticles(s->world, &d, &added));
    wet[2] = 0.3f;
#undef FRESH_PARTICLES
}

static void test_faucet_errors(const Scene* s)
{
    swFaucetDef f;
    swEmitterId e;
    const swEmitterId live = s->emitters[0];
    int i;
    static const size_t floatFields[] = {
        offsetof(swFaucetDef, position), offsetof(swFaucetDef, position) + 4, offsetof(swFaucetDef, position) + 8,
        offsetof(swFaucetDef, direction), offsetof(swFaucetDef, direction) + 4,
        offsetof(swFaucetDef, direction) + 8, offsetof(swFaucetDef, speed), offsetof(swFaucetDef, radius),
        offsetof(swFaucetDef, rate),
    };
    memset(&e, 0, sizeof e);

    f = faucet_def();
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_CreateFaucet(s->world, NULL, &e));
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_CreateFaucet(s->world, &f, NULL));
    f.structSize = 0;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_CreateFaucet(s->world, &f, &e));
    for (i = 0; i < (int)(sizeof floatFields / sizeof floatFields[0]); ++i) {
        f = faucet_def();
        *float_at(&f, floatFields[i]) = nan_value();
        EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_CreateFaucet(s->world, &f, &e));
        *float_at(&f, floatFields[i]) = -inf_value();
        EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_CreateFaucet(s->world, &f, &e));
    }
    f = faucet_def();
    f.speed = 0.0f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateFaucet(s->world, &f, &e));
    f.speed = -1.0f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateFaucet(s->world, &f, &e));
    f = faucet_def();
    f.radius = -0.02f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateFaucet(s->world, &f, &e));
    f.radius = 0.4f * kR; /* below R/2 */
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateFaucet(s->world, &f, &e));
    f = faucet_def();
    f.rate = -1.0f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateFaucet(s->world, &f, &e));
    f = faucet_def();
    f.speed = get_params(s->world).max_speed * 2.0f; /* faster than the speed cap */
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateFaucet(s->world, &f, &e));
    f = faucet_def();
    f.direction = vec3(0.0f, 0.0f, 0.0f); /* no direction: malformed */
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_CreateFaucet(s->world, &f, &e));
    f = faucet_def();
    f.position = vec3(0.2f, 0.7f, 0.2f);
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateFaucet(s->world, &f, &e));

    /* the live emitter's setters */
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swEmitter_SetPose(live, vec3(nan_value(), 0.3f, 0.2f), vec3(0, -1, 0)));
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swEmitter_SetPose(live, vec3(0.2f, 0.3f, 0.2f), vec3(0, -inf_value(), 0)));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swEmitter_SetPose(live, vec3(0.2f, 0.3f, 0.2f), vec3(0, 0, 0)));
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swEmitter_SetPose(live, vec3(0.2f, 3.0f, 0.2f), vec3(0, -1, 0)));
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swEmitter_SetRate(live, nan_value(), 100.0f));
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swEmitter_SetRate(live, 1.0f, inf_value()));
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swEmitter_SetRate(live, 0.0f, 100.0f));
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swEmitter_SetRate(live, 1.0f, -5.0f));
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swEmitter_GetDef(live, NULL, NULL));
}

static void test_collider_errors(const Scene* s)
{
    swColliderDef c;
    swColliderId id;
    const swColliderId live = s->colliders[1]; /* kinematic box */
    int shape, i;
    memset(&id, 0, sizeof id);

    c = collider_def(SW_SHAPE_SPHERE, 0);
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_CreateCollider(s->world, NULL, &id));
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_CreateCollider(s->world, &c, NULL));
    c.structSize = 3;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_CreateCollider(s->world, &c, &id));
    c = collider_def(SW_SHAPE_SPHERE, 0);
    c.shape = (swShape)0;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_CreateCollider(s->world, &c, &id));
    c.shape = (swShape)5;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_CreateCollider(s->world, &c, &id));
    c.shape = SW_SHAPE_FORCE_U32;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_CreateCollider(s->world, &c, &id));

    /* NaN and infinity in the fields every shape uses, for each shape, static and kinematic */
    for (shape = SW_SHAPE_PLANE; shape <= SW_SHAPE_CAPSULE; ++shape) {
        static const size_t common[] = {
            offsetof(swColliderDef, position), offsetof(swColliderDef, position) + 4,
            offsetof(swColliderDef, position) + 8, offsetof(swColliderDef, rotation),
            offsetof(swColliderDef, rotation) + 12, offsetof(swColliderDef, linearVelocity),
            offsetof(swColliderDef, linearVelocity) + 4, offsetof(swColliderDef, angularVelocity) + 8,
        };
        for (i = 0; i < (int)(sizeof common / sizeof common[0]); ++i) {
            c = collider_def((swShape)shape, 1);
            *float_at(&c, common[i]) = nan_value();
            EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_CreateCollider(s->world, &c, &id));
            *float_at(&c, common[i]) = inf_value();
            EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_CreateCollider(s->world, &c, &id));
        }
        c = collider_def((swShape)shape, 0);
        c.rotation = quat(0.0f, 0.0f, 0.0f, 0.0f); /* cannot be normalised: malformed */
        EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_CreateCollider(s->world, &c, &id));
    }
    /* shape sizes: NaN, zero and negative */
    c = collider_def(SW_SHAPE_BOX, 0);
    c.halfExtents.y = nan_value();
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_CreateCollider(s->world, &c, &id));
    c.halfExtents.y = -0.01f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateCollider(s->world, &c, &id));
    c.halfExtents.y = 0.0f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateCollider(s->world, &c, &id));
    c = collider_def(SW_SHAPE_SPHERE, 0);
    c.radius = inf_value();
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_CreateCollider(s->world, &c, &id));
    c.radius = -0.04f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateCollider(s->world, &c, &id));
    c.radius = 0.0f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateCollider(s->world, &c, &id));
    c = collider_def(SW_SHAPE_CAPSULE, 0);
    c.radius = -0.02f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateCollider(s->world, &c, &id));
    c = collider_def(SW_SHAPE_CAPSULE, 0);
    c.halfHeight = -0.01f;
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_CreateCollider(s->world, &c, &id));
    c.halfHeight = nan_value();
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_CreateCollider(s->world, &c, &id));

    /* the live collider's setters */
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE,
                   swCollider_SetTransform(live, vec3(0.4f, nan_value(), 0.1f), quat(0, 0, 0, 1)));
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE,
                   swCollider_SetTransform(live, vec3(0.4f, 0.05f, 0.1f), quat(0, inf_value(), 0, 1)));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT,
                   swCollider_SetTransform(live, vec3(0.4f, 0.05f, 0.1f), quat(0, 0, 0, 0)));
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swCollider_SetVelocity(live, vec3(nan_value(), 0, 0), vec3(0, 0, 0)));
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swCollider_SetVelocity(live, vec3(0, 0, 0), vec3(0, 0, -inf_value())));
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swCollider_GetDef(live, NULL));
    {
        swVec3 torque = vec3(7, 7, 7);
        EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swCollider_GetForce(live, NULL, &torque));
        CHECK(torque.x == 7 && torque.y == 7 && torque.z == 7); /* a failed call writes nothing */
        swVec3 force = vec3(7, 7, 7);
        CHECK_OK(swCollider_GetForce(live, &force, NULL)); /* the torque is optional */
        CHECK(isfinite(force.x) && isfinite(force.y) && isfinite(force.z));
    }
    /* a static collider cannot be given a velocity */
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT,
                   swCollider_SetVelocity(s->colliders[2], vec3(0.1f, 0, 0), vec3(0, 0, 0)));
}

static void test_step_errors(const Scene* s)
{
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_Step(s->world, 0.0f, 0));
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_Step(s->world, -0.01f, 0));
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_Step(s->world, -0.0f, 4));
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_Step(s->world, 1.5f, 0));
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_Step(s->world, nan_value(), 0));
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_Step(s->world, inf_value(), 0));
    EXPECT_REFUSED(s, SW_ERROR_NOT_FINITE, swWorld_Step(s->world, -inf_value(), 1));
    EXPECT_REFUSED(s, SW_ERROR_OUT_OF_RANGE, swWorld_Step(s->world, 0.01f, 100001u));
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_GetStats(s->world, NULL));
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_GetInfo(s->world, NULL));
}

static void test_map_errors(const Scene* s)
{
    swBufferView v, v2;
    Snapshot before;
    swBoxDef b = box(0.3f, 0.3f, 0.3f, 0.4f, 0.4f, 0.4f);
    float pos[3] = {0.3f, 0.3f, 0.3f};
    swParticlesDef d = swDefaultParticlesDef();
    int t;
    d.phase = SW_PHASE_SAND;
    d.count = 1;
    d.positions = pos;
    memset(&v, 0, sizeof v);
    memset(&v2, 0, sizeof v2);

    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_MapBuffer(s->world, SW_BUFFER_POSITIONS, NULL));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_MapBuffer(s->world, (swBufferType)0, &v));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_MapBuffer(s->world, SW_BUFFER_COUNT_, &v));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_MapBuffer(s->world, (swBufferType)99, &v));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_UnmapBuffer(s->world, (swBufferType)0));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_UnmapBuffer(s->world, SW_BUFFER_FORCE_U32));
    for (t = SW_BUFFER_POSITIONS; t < SW_BUFFER_COUNT_; ++t)
        EXPECT_REFUSED(s, SW_ERROR_NOT_MAPPED, swWorld_UnmapBuffer(s->world, (swBufferType)t));

    /* while one buffer is mapped: a second map of it, steps and adds are refused */
    snapshot_take(s, &before);
    CHECK_OK(swWorld_MapBuffer(s->world, SW_BUFFER_WETNESS, &v));
    EXPECT_ERR(SW_ERROR_ALREADY_MAPPED, swWorld_MapBuffer(s->world, SW_BUFFER_WETNESS, &v2));
    EXPECT_ERR(SW_ERROR_BUFFER_MAPPED, swWorld_Step(s->world, 0.01f, 0));
    EXPECT_ERR(SW_ERROR_BUFFER_MAPPED, swWorld_Step(s->world, 0.01f, 3));
    EXPECT_ERR(SW_ERROR_BUFFER_MAPPED, swWorld_AddSandBox(s->world, &b, NULL));
    EXPECT_ERR(SW_ERROR_BUFFER_MAPPED, swWorld_AddWaterBox(s->world, &b, NULL));
    EXPECT_ERR(SW_ERROR_BUFFER_MAPPED, swWorld_AddParticles(s->world, &d, NULL));
    /* the first view is still the one that was mapped */
    CHECK(v.count == before.view[SW_BUFFER_WETNESS].count);
    CHECK(v.data != NULL && memcmp(v.data, before.bytes[SW_BUFFER_WETNESS], (size_t)v.count * v.stride) == 0);
    CHECK_OK(swWorld_UnmapBuffer(s->world, SW_BUFFER_WETNESS));
    EXPECT_ERR(SW_ERROR_NOT_MAPPED, swWorld_UnmapBuffer(s->world, SW_BUFFER_WETNESS));
    expect_unchanged_(s, &before, "calls while mapped", __FILE__, __LINE__);
    snapshot_free(&before);

    /* the same with every buffer mapped at once */
    snapshot_take(s, &before);
    for (t = SW_BUFFER_POSITIONS; t < SW_BUFFER_COUNT_; ++t) CHECK_OK(swWorld_MapBuffer(s->world, (swBufferType)t, &v));
    for (t = SW_BUFFER_POSITIONS; t < SW_BUFFER_COUNT_; ++t)
        EXPECT_ERR(SW_ERROR_ALREADY_MAPPED, swWorld_MapBuffer(s->world, (swBufferType)t, &v2));
    EXPECT_ERR(SW_ERROR_BUFFER_MAPPED, swWorld_Step(s->world, 0.01f, 0));
    EXPECT_ERR(SW_ERROR_BUFFER_MAPPED, swWorld_AddSandBox(s->world, &b, NULL));
    /* unmapping all but one still refuses */
    for (t = SW_BUFFER_POSITIONS; t < SW_BUFFER_COUNT_ - 1; ++t) CHECK_OK(swWorld_UnmapBuffer(s->world, (swBufferType)t));
    EXPECT_ERR(SW_ERROR_BUFFER_MAPPED, swWorld_Step(s->world, 0.01f, 1));
    CHECK_OK(swWorld_UnmapBuffer(s->world, (swBufferType)(SW_BUFFER_COUNT_ - 1)));
    expect_unchanged_(s, &before, "calls while all buffers mapped", __FILE__, __LINE__);
    snapshot_free(&before);
}

/* The asynchronous read-back: bad arguments are refused and change nothing (neither the world nor
 * what is in flight); on cpu a read-back lands at the first poll and holds the mapped buffers. */
static void test_readback_errors(const Scene* s)
{
    swReadbackInfo info;
    Snapshot before;
    uint32_t n = 7, mask = 1u << SW_BUFFER_POSITIONS;
    int landed = -1;
    float* copy;
    memset(&info, 0, sizeof info);
    info.structSize = sizeof info;
    snapshot_take(s, &before);
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_RequestReadback(s->world, 0));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_RequestReadback(s->world, 1u));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_RequestReadback(s->world, 0x80000000u));
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_PollReadback(s->world, NULL, &landed));
    info.structSize = 4;
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_PollReadback(s->world, &info, &landed));
    info.structSize = sizeof info;
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_CopyReadback(s->world, SW_BUFFER_POSITIONS, NULL, 0, NULL));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_CopyReadback(s->world, (swBufferType)0, NULL, 0, &n));
    EXPECT_ERR(SW_ERROR_NOT_READY, swWorld_CopyReadback(s->world, SW_BUFFER_POSITIONS, NULL, 0, &n));
    CHECK(n == 7);
    CHECK_OK(swWorld_PollReadback(s->world, &info, &landed));
    CHECK(landed == 0 && info.inFlight == 0 && info.landed == 0 && info.bufferMask == 0);
    /* two in flight, a third refused; they land in order at the polls */
    CHECK_OK(swWorld_RequestReadback(s->world, mask));
    CHECK_OK(swWorld_RequestReadback(s->world, mask | (1u << SW_BUFFER_IDS)));
    EXPECT_ERR(SW_ERROR_NOT_READY, swWorld_RequestReadback(s->world, mask));
    CHECK_OK(swWorld_PollReadback(s->world, &info, &landed));
    CHECK(landed == 1 && info.inFlight == 1 && info.bufferMask == mask && info.landed == 1);
    CHECK(info.particleCount == before.view[SW_BUFFER_POSITIONS].count);
    EXPECT_ERR(SW_ERROR_NOT_MAPPED, swWorld_CopyReadback(s->world, SW_BUFFER_IDS, NULL, 0, &n));
    CHECK_OK(swWorld_CopyReadback(s->world, SW_BUFFER_POSITIONS, NULL, 0, &n));
    CHECK(n == info.particleCount);
    copy = (float*)malloc((size_t)n * 12 + 12);
    if (n > 0) EXPECT_ERR(SW_ERROR_CAPACITY, swWorld_CopyReadback(s->world, SW_BUFFER_POSITIONS, copy, n - 1, &n));
    CHECK_OK(swWorld_CopyReadback(s->world, SW_BUFFER_POSITIONS, copy, n, &n));
    {
        uint32_t i;
        int same = 1;
        const float* mapped = (const float*)before.bytes[SW_BUFFER_POSITIONS];
        const uint32_t words = before.view[SW_BUFFER_POSITIONS].stride / 4;
        for (i = 0; i < n; ++i)
            same &= memcmp(copy + 3 * (size_t)i, mapped + (size_t)i * words, 12) == 0;
        CHECKF(same, "the read-back holds the positions swWorld_MapBuffer gives");
    }
    free(copy);
    CHECK_OK(swWorld_PollReadback(s->world, &info, &landed));
    CHECK(landed == 1 && info.inFlight == 0 && info.bufferMask == (mask | (1u << SW_BUFFER_IDS)) && info.landed == 2);
    CHECK_OK(swWorld_PollReadback(s->world, &info, NULL));
    CHECK(info.landed == 2);
    expect_unchanged_(s, &before, "read-backs", __FILE__, __LINE__);
    snapshot_free(&before);
}

/* swWorld_GetGLBuffer: every bad argument is refused and the out view is left as it was; on cpu
 * there are no GL buffers at all */
static void test_gl_buffer_errors(const Scene* s)
{
    swGLBufferView v, pattern;
    int t;
    memset(&pattern, 0xAB, sizeof pattern);
    v = pattern;

    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_GetGLBuffer(s->world, SW_BUFFER_POSITIONS, NULL));
    EXPECT_REFUSED(s, SW_ERROR_NULL_POINTER, swWorld_GetGLBuffer(s->world, (swBufferType)0, NULL));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_GetGLBuffer(s->world, (swBufferType)0, &v));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_GetGLBuffer(s->world, SW_BUFFER_COUNT_, &v));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_GetGLBuffer(s->world, (swBufferType)99, &v));
    EXPECT_REFUSED(s, SW_ERROR_INVALID_ARGUMENT, swWorld_GetGLBuffer(s->world, SW_BUFFER_FORCE_U32, &v));
    CHECKF(same_bits(&v, &pattern, sizeof v), "a refused swWorld_GetGLBuffer leaves *outView untouched");
    for (t = SW_BUFFER_POSITIONS; t < SW_BUFFER_COUNT_; ++t) {
        EXPECT_REFUSED(s, SW_ERROR_BACKEND_UNAVAILABLE, swWorld_GetGLBuffer(s->world, (swBufferType)t, &v));
        CHECKF(same_bits(&v, &pattern, sizeof v), "cpu: *outView untouched for buffer %d", t);
    }
    CHECKF(strstr(swGetLastError(), "swWorld_GetGLBuffer") != NULL, "the message names the call: \"%s\"",
           swGetLastError());
    /* the same while a buffer is mapped: a query, not a change */
    {
        swBufferView mapped;
        memset(&mapped, 0, sizeof mapped);
        CHECK_OK(swWorld_MapBuffer(s->world, SW_BUFFER_POSITIONS, &mapped));
        EXPECT_ERR(SW_ERROR_BACKEND_UNAVAILABLE, swWorld_GetGLBuffer(s->world, SW_BUFFER_POSITIONS, &v));
        CHECK(same_bits(&v, &pattern, sizeof v));
        CHECK_OK(swWorld_UnmapBuffer(s->world, SW_BUFFER_POSITIONS));
    }
}

static void test_capacity_errors(void)
{
    Scene s;
    swWorldDef def = small_world_def(300);
    swBoxDef big = box(0.0f, 0.0f, 0.0f, 0.2f, 0.2f, 0.2f); /* 10^3 grains */
    swBoxDef water = box(0.3f, 0.3f, 0.3f, 0.4f, 0.4f, 0.4f); /* 10^3 fluid */
    swBoxDef fits = box(0.0f, 0.0f, 0.0f, 0.2f, 0.06f, 0.2f); /* 10 x 3 x 10 = 300 grains */
    float pos[6] = {0.45f, 0.45f, 0.45f, 0.47f, 0.45f, 0.45f};
    swParticlesDef d = swDefaultParticlesDef();
    uint32_t added = 999;
    memset(&s, 0, sizeof s);
    d.phase = SW_PHASE_FLUID;
    d.count = 2;
    d.positions = pos;

    CHECK_OK(swCreateWorld(&def, &s.world));
    EXPECT_REFUSED(&s, SW_ERROR_CAPACITY, swWorld_AddSandBox(s.world, &big, &added));
    EXPECT_REFUSED(&s, SW_ERROR_CAPACITY, swWorld_AddWaterBox(s.world, &water, &added));
    CHECK(added == 999);
    CHECK_OK(swWorld_AddSandBox(s.world, &fits, &added));
    CHECKF(added == 300, "added %u, expected exactly 300 = capacity", (unsigned)added);
    CHECK(get_stats(s.world).particleCount == 300);
    /* full: one more particle does not fit, and nothing of it is added */
    EXPECT_REFUSED(&s, SW_ERROR_CAPACITY, swWorld_AddParticles(s.world, &d, &added));
    d.count = 1;
    EXPECT_REFUSED(&s, SW_ERROR_CAPACITY, swWorld_AddParticles(s.world, &d, &added));
    EXPECT_REFUSED(&s, SW_ERROR_CAPACITY, swWorld_AddWaterBox(s.world, &water, &added));
    CHECK_OK(swDestroyWorld(s.world));

    /* an add that fits partly is refused whole */
    def = small_world_def(1500);
    CHECK_OK(swCreateWorld(&def, &s.world));
    CHECK_OK(swWorld_AddSandBox(s.world, &big, &added));
    CHECK(added == 1000);
    EXPECT_REFUSED(&s, SW_ERROR_CAPACITY, swWorld_AddWaterBox(s.world, &water, &added));
    CHECK(get_stats(s.world).particleCount == 1000);
    CHECK_OK(swDestroyWorld(s.world));
}

static void test_stale_ids(void)
{
    Scene s = make_scene();
    swWorldDef def = small_world_def(100);
    swWorldId other = null_world();
    swWorldId dead = s.world;
    swEmitterId deadEmitter = s.emitters[0];
    swColliderId deadCollider = s.colliders[0];
    swEmitterId nullEmitter, forgedEmitter;
    swColliderId nullCollider, forgedCollider;
    swWorldId forged;
    swFaucetDef f = faucet_def();
    swColliderDef c = collider_def(SW_SHAPE_SPHERE, 0);
    swBoxDef b = box(0.3f, 0.3f, 0.3f, 0.4f, 0.4f, 0.4f);
    swParticlesDef pd = swDefaultParticlesDef();
    float pos[3] = {0.3f, 0.3f, 0.3f};
    swModelParams p = get_params(s.world);
    swWorldInfo info;
    swStats st;
    swBufferView v;
    swGLBufferView glv;
    swFaucetDef fout;
    swColliderDef cout_;
    uint64_t emitted = 0;
    swEmitterId e;
    swColliderId cid;
    uint32_t added = 0;

    memset(&nullEmitter, 0, sizeof nullEmitter);
    memset(&nullCollider, 0, sizeof nullCollider);
    pd.phase = SW_PHASE_SAND;
    pd.count = 1;
    pd.positions = pos;
    info.structSize = sizeof info;
    st.structSize = sizeof st;
    fout.structSize = sizeof fout;
    cout_.structSize = sizeof cout_;

    /* the null ids */
    CHECK(swWorld_IsValid(null_world()) == 0);
    CHECK(swEmitter_IsValid(nullEmitter) == 0);
    CHECK(swCollider_IsValid(nullCollider) == 0);
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_Step(null_world(), 0.01f, 0));
    EXPECT_ERR(SW_ERROR_STALE_ID, swDestroyWorld(null_world()));
    EXPECT_ERR(SW_ERROR_STALE_ID, swEmitter_SetEnabled(nullEmitter, 1));
    EXPECT_ERR(SW_ERROR_STALE_ID, swDestroyEmitter(nullEmitter));
    EXPECT_ERR(SW_ERROR_STALE_ID, swCollider_SetVelocity(nullCollider, vec3(0, 0, 0), vec3(0, 0, 0)));
    EXPECT_ERR(SW_ERROR_STALE_ID, swDestroyCollider(nullCollider));

    /* forged ids: a wrong generation or an index never handed out */
    forged = s.world;
    forged.generation += 1;
    CHECK(swWorld_IsValid(forged) == 0);
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swWorld_Step(forged, 0.01f, 0));
    forged = s.world;
    forged.index1 += 1000;
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swWorld_GetStats(forged, &st));
    forgedEmitter = s.emitters[0];
    forgedEmitter.generation += 1;
    CHECK(swEmitter_IsValid(forgedEmitter) == 0);
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swEmitter_SetEnabled(forgedEmitter, 0));
    forgedCollider = s.colliders[0];
    forgedCollider.index1 += 100;
    CHECK(swCollider_IsValid(forgedCollider) == 0);
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swDestroyCollider(forgedCollider));

    /* an id from another world */
    CHECK_OK(swCreateWorld(&def, &other));
    forgedEmitter = s.emitters[0];
    forgedEmitter.world = other;
    CHECK(swEmitter_IsValid(forgedEmitter) == 0);
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swEmitter_SetRate(forgedEmitter, 1.0f, 10.0f));
    forgedCollider = s.colliders[1];
    forgedCollider.world = other;
    CHECK(swCollider_IsValid(forgedCollider) == 0);
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swCollider_SetVelocity(forgedCollider, vec3(0, 0, 0), vec3(0, 0, 0)));

    /* a destroyed emitter and collider (the world lives on) */
    CHECK_OK(swDestroyEmitter(s.emitters[0]));
    CHECK_OK(swDestroyCollider(s.colliders[0]));
    s.emitterCount = 0; /* no longer part of the snapshot */
    s.colliders[0] = s.colliders[3];
    s.colliderCount = 3;
    CHECK(swEmitter_IsValid(deadEmitter) == 0);
    CHECK(swCollider_IsValid(deadCollider) == 0);
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swDestroyEmitter(deadEmitter));
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swEmitter_SetEnabled(deadEmitter, 1));
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swEmitter_SetPose(deadEmitter, vec3(0.2f, 0.3f, 0.2f), vec3(0, -1, 0)));
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swEmitter_SetRate(deadEmitter, 1.0f, 10.0f));
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swEmitter_GetDef(deadEmitter, &fout, &emitted));
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swDestroyCollider(deadCollider));
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swCollider_SetTransform(deadCollider, vec3(0, 0, 0), quat(0, 0, 0, 1)));
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swCollider_SetVelocity(deadCollider, vec3(0, 0, 0), vec3(0, 0, 0)));
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swCollider_GetDef(deadCollider, &cout_));
    {
        swVec3 force = vec3(7, 7, 7), torque = vec3(7, 7, 7);
        EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swCollider_GetForce(deadCollider, &force, &torque));
        CHECK(force.x == 7 && torque.x == 7);
    }
    /* a new emitter may reuse the slot, but the old id stays stale */
    CHECK_OK(swWorld_CreateFaucet(s.world, &f, &e));
    s.emitters[0] = e;
    s.emitterCount = 1;
    CHECK(swEmitter_IsValid(e) == 1);
    CHECK(swEmitter_IsValid(deadEmitter) == 0);
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swEmitter_SetEnabled(deadEmitter, 0));
    CHECK_OK(swWorld_CreateCollider(s.world, &c, &cid));
    CHECK(swCollider_IsValid(deadCollider) == 0);
    EXPECT_REFUSED(&s, SW_ERROR_STALE_ID, swCollider_GetDef(deadCollider, &cout_));

    /* the destroyed world: every call on it, and on its emitters and colliders */
    CHECK_OK(swDestroyWorld(s.world));
    CHECK(swWorld_IsValid(dead) == 0);
    CHECK(swEmitter_IsValid(e) == 0);
    CHECK(swCollider_IsValid(cid) == 0);
    EXPECT_ERR(SW_ERROR_STALE_ID, swDestroyWorld(dead));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_GetInfo(dead, &info));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_GetParams(dead, &p));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_SetParams(dead, &p));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_AddSandBox(dead, &b, &added));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_AddWaterBox(dead, &b, &added));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_AddParticles(dead, &pd, &added));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_CreateFaucet(dead, &f, &e));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_CreateCollider(dead, &c, &cid));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_Step(dead, 0.01f, 0));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_MapBuffer(dead, SW_BUFFER_POSITIONS, &v));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_GetGLBuffer(dead, SW_BUFFER_POSITIONS, &glv));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_UnmapBuffer(dead, SW_BUFFER_POSITIONS));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_GetStats(dead, &st));
    EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_ClearFlags(dead));
    EXPECT_ERR(SW_ERROR_STALE_ID, swEmitter_SetEnabled(e, 1));
    EXPECT_ERR(SW_ERROR_STALE_ID, swEmitter_SetPose(e, vec3(0.2f, 0.3f, 0.2f), vec3(0, -1, 0)));
    EXPECT_ERR(SW_ERROR_STALE_ID, swEmitter_SetRate(e, 1.0f, 1.0f));
    EXPECT_ERR(SW_ERROR_STALE_ID, swEmitter_GetDef(e, &fout, &emitted));
    EXPECT_ERR(SW_ERROR_STALE_ID, swDestroyEmitter(e));
    EXPECT_ERR(SW_ERROR_STALE_ID, swCollider_SetTransform(cid, vec3(0, 0, 0), quat(0, 0, 0, 1)));
    EXPECT_ERR(SW_ERROR_STALE_ID, swCollider_GetDef(cid, &cout_));
    {
        swVec3 force;
        EXPECT_ERR(SW_ERROR_STALE_ID, swCollider_GetForce(cid, &force, NULL));
    }
    EXPECT_ERR(SW_ERROR_STALE_ID, swDestroyCollider(cid));
    EXPECT_ERR(SW_ERROR_STALE_ID, swDestroyCollider(s.colliders[1]));

    /* a new world may reuse the slot; the old world's ids stay stale and the new one is untouched */
    {
        swWorldId fresh = null_world();
        swEmitterId fe;
        CHECK_OK(swCreateWorld(&def, &fresh));
        CHECK_OK(swWorld_CreateFaucet(fresh, &f, &fe));
        CHECK(swWorld_IsValid(dead) == 0);
        CHECK(swEmitter_IsValid(e) == 0);
        EXPECT_ERR(SW_ERROR_STALE_ID, swWorld_Step(dead, 0.01f, 0));
        EXPECT_ERR(SW_ERROR_STALE_ID, swEmitter_SetEnabled(e, 0));
        CHECK(swEmitter_IsValid(fe) == 1);
        CHECK(swWorld_IsValid(other) == 1);
        CHECK_OK(swDestroyWorld(fresh));
    }
    CHECK_OK(swDestroyWorld(other));
}

/* ---------------------------------------------------------------- tests: the positive path */

typedef struct Views {
    swBufferView v[SW_BUFFER_COUNT_];
} Views;

static void map_all(swWorldId w, Views* out)
{
    int t;
    memset(out, 0, sizeof *out);
    for (t = SW_BUFFER_POSITIONS; t < SW_BUFFER_COUNT_; ++t) CHECK_OK(swWorld_MapBuffer(w, (swBufferType)t, &out->v[t]));
}

static void unmap_all(swWorldId w)
{
    int t;
    for (t = SW_BUFFER_POSITIONS; t < SW_BUFFER_COUNT_; ++t) CHECK_OK(swWorld_UnmapBuffer(w, (swBufferType)t));
}

static int compare_u32(const void* a, const void* b)
{
    const uint32_t x = *(const uint32_t*)a, y = *(const uint32_t*)b;
    return x < y ? -1 : x > y ? 1 : 0;
}

/* Every buffer agrees with the stats and with the model's invariants. */
static void check_buffers(swWorldId w, const char* when)
{
    const swStats st = get_stats(w);
    const swModelParams p = get_params(w);
    const swWorldInfo info = get_info(w);
    const float R = info.particleRadius;
    Views views;
    uint32_t i, fluid = 0, sand = 0, dry = 0, wet = 0, overwet = 0, badPhase = 0, badPos = 0, badVel = 0;
    uint32_t badWet = 0, badRadius = 0, duplicates = 0;
    double water = 0.0, waterSand = 0.0;
    uint32_t* ids;
    map_all(w, &views);
    for (i = SW_BUFFER_POSITIONS; i < SW_BUFFER_COUNT_; ++i)
        CHECKF(views.v[i].count == st.particleCount, "%s: buffer %u count %u, stats say %u", when, (unsigned)i,
               (unsigned)views.v[i].count, (unsigned)st.particleCount);
    CHECK(views.v[SW_BUFFER_POSITIONS].stride == 16);
    CHECK(views.v[SW_BUFFER_VELOCITIES].stride == 16);
    CHECK(views.v[SW_BUFFER_WETNESS].stride == 4);
    CHECK(views.v[SW_BUFFER_RADIUS].stride == 4);
    CHECK(views.v[SW_BUFFER_PHASE].stride == 1);
    CHECK(views.v[SW_BUFFER_IDS].stride == 4);
    if (st.particleCount > 0)
        for (i = SW_BUFFER_POSITIONS; i < SW_BUFFER_COUNT_; ++i) CHECK(views.v[i].data != NULL);
    if (views.v[SW_BUFFER_POSITIONS].count != st.particleCount || views.v[SW_BUFFER_PHASE].count != st.particleCount ||
        views.v[SW_BUFFER_POSITIONS].stride != 16 || views.v[SW_BUFFER_WETNESS].stride != 4 ||
        views.v[SW_BUFFER_PHASE].stride != 1 || views.v[SW_BUFFER_IDS].stride != 4) {
        unmap_all(w);
        return;
    }
    ids = (uint32_t*)malloc(sizeof(uint32_t) * (st.particleCount + 1));
    for (i = 0; i < st.particleCount; ++i) {
        const float* x = (const float*)views.v[SW_BUFFER_POSITIONS].data + 4 * (size_t)i;
        const float* v = (const float*)views.v[SW_BUFFER_VELOCITIES].data + 4 * (size_t)i;
        const float wi = ((const float*)views.v[SW_BUFFER_WETNESS].data)[i];
        const float ri = ((const float*)views.v[SW_BUFFER_RADIUS].data)[i];
        const uint8_t ph = ((const uint8_t*)views.v[SW_BUFFER_PHASE].data)[i];
        const float speed = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        int a;
        ids[i] = ((const uint32_t*)views.v[SW_BUFFER_IDS].data)[i];
        for (a = 0; a < 3; ++a) {
            const float lo = (&info.domainMin.x)[a], hi = (&info.domainMax.x)[a];
            if (!isfinite(x[a]) || x[a] < lo - 1e-6f || x[a] > hi + 1e-6f) ++badPos;
        }
        if (!isfinite(speed) || speed > p.max_speed * 1.001f) ++badVel;
        water += wi;
        if (ph == SW_PHASE_FLUID) {
            ++fluid;
            if (!(wi > 0.0f && wi <= p.w_fluid * (1.0f + 1e-6f))) ++badWet;
            if (fabsf(ri - 0.5f * R) > 1e-7f) ++badRadius;
        } else if (ph == SW_PHASE_SAND) {
            ++sand;
            waterSand += wi;
            if (!(wi >= 0.0f && wi <= p.w_max)) ++badWet;
            if (fabsf(ri - (R - p.k_r * wi)) > 1e-6f * R) ++badRadius;
            if (wi == 0.0f) ++dry;
            else if (wi <= p.w_threshold) ++wet;
            else ++overwet;
        } else {
            ++badPhase;
        }
    }
    CHECKF(badPhase == 0, "%s: %u particles with a phase other than fluid or sand", when, (unsigned)badPhase);
    CHECKF(badPos == 0, "%s: %u coordinates non-finite or outside the domain", when, (unsigned)badPos);
    CHECKF(badVel == 0, "%s: %u speeds non-finite or above max_speed", when, (unsigned)badVel);
    CHECKF(badWet == 0, "%s: %u wetness values out of range", when, (unsigned)badWet);
    CHECKF(badRadius == 0, "%s: %u radii differ from R - k_r w (sand) or R/2 (fluid)", when, (unsigned)badRadius);
    CHECKF(fluid == st.fluidCount && sand == st.sandCount, "%s: phases %u fluid %u sand, stats %u %u", when,
           (unsigned)fluid, (unsigned)sand, (unsigned)st.fluidCount, (unsigned)st.sandCount);
    CHECKF(dry == st.dryCount && wet == st.wetCount && overwet == st.overwetCount,
           "%s: dry/wet/overwet %u/%u/%u, stats %u/%u/%u", when, (unsigned)dry, (unsigned)wet, (unsigned)overwet,
           (unsigned)st.dryCount, (unsigned)st.wetCount, (unsigned)st.overwetCount);
    CHECK(st.particleCount == st.fluidCount + st.sandCount);
    CHECK(st.sandCount == st.dryCount + st.wetCount + st.overwetCount);
    CHECKF(near_rel(water, st.waterTotal, 1e-5), "%s: buffer water %.9g, stats.waterTotal %.9g", when, water,
           st.waterTotal);
    CHECKF(near_rel(waterSand, st.waterInSand, 1e-5), "%s: buffer sand water %.9g, stats %.9g", when, waterSand,
           st.waterInSand);
    CHECKF(near_rel(st.waterTotal, st.waterAdded + st.waterEmitted, 1e-5),
           "%s: water is conserved: total %.9g, added %.9g + emitted %.9g", when, st.waterTotal, st.waterAdded,
           st.waterEmitted);
    qsort(ids, st.particleCount, sizeof(uint32_t), compare_u32);
    for (i = 1; i < st.particleCount; ++i)
        if (ids[i] == ids[i - 1]) ++duplicates;
    CHECKF(duplicates == 0, "%s: %u duplicate particle ids", when, (unsigned)duplicates);
    free(ids);
    unmap_all(w);
}

static void test_positive_path(void)
{
    swWorldDef def = small_world_def(20000);
    swWorldId w = null_world();
    swBoxDef sand = box(0.05f, 0.0f, 0.05f, 0.35f, 0.1f, 0.35f);   /* 15 x 5 x 15 grains */
    swBoxDef wetSand = box(0.05f, 0.0f, 0.4f, 0.15f, 0.04f, 0.5f); /* 5 x 2 x 5 grains */
    swBoxDef water = box(0.4f, 0.2f, 0.4f, 0.5f, 0.3f, 0.5f);     /* 10 x 10 x 10 fluid */
    swFaucetDef fd = faucet_def();
    swEmitterId faucet;
    swColliderId colliders[8];
    swColliderDef cd, got;
    swFaucetDef fget;
    swStats st;
    swModelParams p;
    uint64_t emitted = 0, emittedBefore;
    uint32_t added = 0, frame, substepsSum = 0;
    float grains[9] = {0.2f, 0.3f, 0.2f, 0.22f, 0.3f, 0.2f, 0.24f, 0.3f, 0.2f};
    float moreGrains[9] = {0.2f, 0.34f, 0.2f, 0.22f, 0.34f, 0.2f, 0.24f, 0.34f, 0.2f};
    float grainWet[3] = {0.0f, 0.2f, 0.9f};
    swParticlesDef pd = swDefaultParticlesDef();
    int nColliders = 0, k;
    double t;

    def.domainMax = vec3(0.6f, 0.6f, 0.6f);
    CHECK_OK(swCreateWorld(&def, &w));
    p = get_params(w);
    CHECK_OK(swWorld_AddSandBox(w, &sand, &added));
    CHECKF(added == 15 * 5 * 15, "sand box added %u grains, lattice holds 1125", (unsigned)added);
    wetSand.wetness = 0.3f;
    CHECK_OK(swWorld_AddSandBox(w, &wetSand, &added));
    CHECKF(added == 5 * 2 * 5, "wet sand box added %u grains, lattice holds 50", (unsigned)added);
    CHECK_OK(swWorld_AddWaterBox(w, &water, &added));
    CHECKF(added == 1000, "water box added %u, lattice holds 1000", (unsigned)added);
    pd.phase = SW_PHASE_SAND;
    pd.count = 3;
    pd.positions = grains;
    pd.wetness = grainWet;
    CHECK_OK(swWorld_AddParticles(w, &pd, &added));
    CHECK(added == 3);
    pd.positions = moreGrains;
    CHECK_OK(swWorld_AddParticles(w, &pd, NULL)); /* outAdded may be NULL */
    pd.count = 0;
    CHECK_OK(swWorld_AddParticles(w, &pd, &added)); /* nothing to add is not an error */
    CHECK(added == 0);

    st = get_stats(w);
    CHECK(st.sandCount == 1125 + 50 + 6);
    CHECK(st.fluidCount == 1000);
    CHECK(st.wetCount == 50 + 2 && st.overwetCount == 2 && st.dryCount == 1125 + 2);
    CHECKF(near_rel(st.waterAdded, 50 * 0.3 + 2 * (0.2 + 0.9) + 1000.0 * p.w_fluid, 1e-6), "waterAdded %.9g",
           st.waterAdded);
    check_buffers(w, "after adding");

    CHECK_OK(swWorld_CreateFaucet(w, &fd, &faucet));
    CHECK(swEmitter_IsValid(faucet) == 1);
    /* one collider of each shape, static and kinematic */
    for (k = SW_SHAPE_PLANE; k <= SW_SHAPE_CAPSULE; ++k) {
        cd = collider_def((swShape)k, 0);
        CHECK_OK(swWorld_CreateCollider(w, &cd, &colliders[nColliders++]));
        cd = collider_def((swShape)k, 1);
        cd.position.y += 0.3f;
        if (k == SW_SHAPE_PLANE) cd.position.y = 0.0f;
        cd.angularVelocity = vec3(0.0f, 0.5f, 0.0f);
        CHECK_OK(swWorld_CreateCollider(w, &cd, &colliders[nColliders++]));
    }
    for (k = 0; k < nColliders; ++k) CHECK(swCollider_IsValid(colliders[k]) == 1);

    for (frame = 0; frame < 6; ++frame) {
        CHECK_OK(swWorld_Step(w, 1.0f / 60.0f, 0));
        st = get_stats(w);
        CHECK(st.lastSubsteps >= 1);
        substepsSum += st.lastSubsteps;
    }
    st = get_stats(w);
    t = 6.0 / 60.0;
    CHECKF(fabs(st.time - t) < 1e-6, "time %.9g after 6 frames of 1/60 s", st.time);
    CHECK(st.substepsTotal == substepsSum);
    CHECKF(st.substepDt > 0.0f && st.substepDt * (float)st.lastSubsteps >= 1.0f / 60.0f * 0.999f,
           "substepDt %g x %u substeps covers the frame", (double)st.substepDt, (unsigned)st.lastSubsteps);
    CHECK(st.lastStepMs > 0.0f);
    {
        float passSum = 0.0f;
        for (k = 0; k < SW_PASS_COUNT; ++k) {
            CHECK(st.passMs[k] >= 0.0f);
            passSum += st.passMs[k];
        }
        CHECKF(passSum > 0.0f && passSum <= st.lastStepMs * 1.05f + 0.05f, "passes %g ms within step %g ms",
               (double)passSum, (double)st.lastStepMs);
    }
    CHECK_OK(swEmitter_GetDef(faucet, &fget, &emitted));
    CHECKF(emitted > 0, "the faucet emitted %llu particles", (unsigned long long)emitted);
    CHECK(fget.speed == fd.speed && fget.rate == fd.rate && fget.radius == fd.radius && fget.enabled == 1);
    CHECKF(near_rel(st.waterEmitted, (double)emitted * p.w_fluid, 1e-6), "waterEmitted %.9g for %llu particles",
           st.waterEmitted, (unsigned long long)emitted);
    CHECK((st.flags & SW_FLAG_PARTICLE_CAPACITY) == 0);
    check_buffers(w, "after stepping");

    /* kinematic colliders moved by v t; static ones did not */
    for (k = 0; k < nColliders; ++k) {
        swColliderDef expect = collider_def((swShape)(SW_SHAPE_PLANE + k / 2), k % 2);
        got.structSize = sizeof got;
        CHECK_OK(swCollider_GetDef(colliders[k], &got));
        if (k % 2) {
            expect.position.y += 0.3f;
            if (k / 2 == 0) expect.position.y = 0.0f;
            CHECKF(fabsf(got.position.x - (expect.position.x + 0.05f * (float)t)) < 1e-4f,
                   "kinematic collider %d at x = %g, expected %g", k, (double)got.position.x,
                   (double)(expect.position.x + 0.05f * (float)t));
            CHECKF(fabsf(got.rotation.y - sinf(0.25f * (float)t)) < 1e-3f, "kinematic collider %d spun to q.y = %g", k,
                   (double)got.rotation.y);
            CHECK(got.kinematic != 0);
        } else {
            CHECK(got.position.x == expect.position.x && got.position.y == expect.position.y);
            CHECK(got.rotation.w == 1.0f && got.kinematic == 0);
        }
    }

    /* disabled faucets pour nothing; enabled ones pour again */
    CHECK_OK(swEmitter_SetEnabled(faucet, 0));
    emittedBefore = emitted;
    CHECK_OK(swWorld_Step(w, 1.0f / 60.0f, 0));
    CHECK_OK(swEmitter_GetDef(faucet, &fget, &emitted));
    CHECK(emitted == emittedBefore && fget.enabled == 0);
    CHECK_OK(swEmitter_SetEnabled(faucet, 1));
    CHECK_OK(swEmitter_SetPose(faucet, vec3(0.3f, 0.45f, 0.3f), vec3(0.0f, -2.0f, 0.0f)));
    CHECK_OK(swEmitter_SetRate(faucet, 1.5f, 300.0f));
    CHECK_OK(swWorld_Step(w, 1.0f / 60.0f, 0));
    CHECK_OK(swEmitter_GetDef(faucet, &fget, &emitted));
    CHECK(emitted > emittedBefore);
    CHECK(fget.position.x == 0.3f && fget.position.y == 0.45f && fget.speed == 1.5f && fget.rate == 300.0f);
    CHECK(fget.direction.x == 0.0f && fget.direction.y < 0.0f && fget.direction.z == 0.0f);

    /* collider setters */
    CHECK_OK(swCollider_SetTransform(colliders[2], vec3(0.45f, 0.1f, 0.1f), quat(0.0f, 0.0f, 0.0f, 2.0f)));
    CHECK_OK(swCollider_SetVelocity(colliders[3], vec3(-0.1f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 0.0f)));
    got.structSize = sizeof got;
    CHECK_OK(swCollider_GetDef(colliders[2], &got));
    CHECK(got.position.x == 0.45f && got.position.y == 0.1f);
    CHECK_OK(swCollider_GetDef(colliders[3], &got));
    CHECK(got.linearVelocity.x == -0.1f);

    /* a fixed substep count is honoured exactly */
    st = get_stats(w);
    CHECK_OK(swWorld_Step(w, 0.004f, 7));
    {
        swStats after = get_stats(w);
        CHECK(after.lastSubsteps == 7);
        CHECK(after.substepsTotal == st.substepsTotal + 7);
        CHECK(fabs(after.time - st.time - 0.004) < 1e-6);
    }
    check_buffers(w, "after more steps");

    /* destroying an emitter and a collider leaves the rest alone */
    CHECK_OK(swDestroyEmitter(faucet));
    CHECK_OK(swDestroyCollider(colliders[0]));
    CHECK(swCollider_IsValid(colliders[1]) == 1);
    CHECK_OK(swWorld_Step(w, 1.0f / 60.0f, 0));
    check_buffers(w, "after destroying an emitter");
    CHECK_OK(swDestroyWorld(w));
}

/* Ids are stable: a particle keeps its id (and its data) as the engine reorders the buffers. */
static void test_stable_ids(void)
{
    swWorldDef def = small_world_def(2000);
    swWorldId w = null_world();
    swBoxDef sand = box(0.1f, 0.0f, 0.1f, 0.3f, 0.06f, 0.3f);
    Views views;
    uint32_t i, n, missing = 0;
    uint32_t* before;
    uint32_t* after;
    def.gravity = vec3(0.0f, 0.0f, 0.0f);
    CHECK_OK(swCreateWorld(&def, &w));
    CHECK_OK(swWorld_AddSandBox(w, &sand, NULL));
    map_all(w, &views);
    n = views.v[SW_BUFFER_IDS].count;
    before = (uint32_t*)malloc(sizeof(uint32_t) * (n + 1));
    after = (uint32_t*)malloc(sizeof(uint32_t) * (n + 1));
    if (views.v[SW_BUFFER_IDS].data) memcpy(before, views.v[SW_BUFFER_IDS].data, sizeof(uint32_t) * n);
    unmap_all(w);
    CHECK_OK(swWorld_Step(w, 0.01f, 3));
    map_all(w, &views);
    CHECK(views.v[SW_BUFFER_IDS].count == n);
    if (views.v[SW_BUFFER_IDS].count == n && views.v[SW_BUFFER_IDS].data)
        memcpy(after, views.v[SW_BUFFER_IDS].data, sizeof(uint32_t) * n);
    else
        memset(after, 0, sizeof(uint32_t) * n);
    unmap_all(w);
    qsort(before, n, sizeof(uint32_t), compare_u32);
    qsort(after, n, sizeof(uint32_t), compare_u32);
    for (i = 0; i < n; ++i)
        if (before[i] != after[i]) ++missing;
    CHECKF(missing == 0, "%u grain ids changed over three substeps", (unsigned)missing);
    free(before);
    free(after);
    CHECK_OK(swDestroyWorld(w));
}

static void test_capacity_flags(void)
{
    swWorldDef def = small_world_def(400);
    swWorldId w = null_world();
    swBoxDef sand = box(0.1f, 0.0f, 0.1f, 0.3f, 0.06f, 0.3f); /* 10 x 3 x 10 = 300 */
    swFaucetDef fd = faucet_def();
    swEmitterId e;
    swStats st;
    int frame;
    CHECK_OK(swCreateWorld(&def, &w));
    CHECK_OK(swWorld_AddSandBox(w, &sand, NULL));
    fd.rate = 3000.0f;
    fd.speed = 2.0f;
    fd.radius = 0.03f;
    CHECK_OK(swWorld_CreateFaucet(w, &fd, &e));
    for (frame = 0; frame < 10; ++frame) CHECK_OK(swWorld_Step(w, 1.0f / 60.0f, 0));
    st = get_stats(w);
    CHECKF(st.flags & SW_FLAG_PARTICLE_CAPACITY, "a faucet in a full world raises SW_FLAG_PARTICLE_CAPACITY (flags %u)",
           (unsigned)st.flags);
    CHECKF(st.particleCount <= 400, "%u particles in a world of capacity 400", (unsigned)st.particleCount);
    check_buffers(w, "full world");
    CHECK_OK(swWorld_ClearFlags(w));
    CHECK(get_stats(w).flags == 0);
    CHECK_OK(swDestroyWorld(w));

    /* a faucet asked for more than its nozzle pours: saturated */
    def = small_world_def(20000);
    CHECK_OK(swCreateWorld(&def, &w));
    fd = faucet_def();
    fd.radius = 0.5f * kR;
    fd.speed = 0.5f;
    fd.rate = 1.0e6f;
    CHECK_OK(swWorld_CreateFaucet(w, &fd, &e));
    for (frame = 0; frame < 4; ++frame) /* the stream advances R per layer: 1/30 s for two layers */
        CHECK_OK(swWorld_Step(w, 1.0f / 60.0f, 0));
    st = get_stats(w);
    CHECKF(st.flags & SW_FLAG_EMITTER_SATURATED, "an over-asked faucet raises SW_FLAG_EMITTER_SATURATED (flags %u)",
           (unsigned)st.flags);
    CHECK((st.flags & SW_FLAG_PARTICLE_CAPACITY) == 0);
    CHECKF(st.fluidCount > 0 && st.fluidCount <= 4, "the nozzle bound (one site, 50 per second) limits the pour: %u particles in 1/15 s",
           (unsigned)st.fluidCount);
    CHECK_OK(swDestroyWorld(w));
}

/* ---------------------------------------------------------------- per-thread errors */

#if defined(SW_TEST_HAVE_PTHREADS)
typedef struct ThreadResult {
    swResult code;
    char before[256];
    char after[256];
} ThreadResult;

static void* fail_on_another_thread(void* arg)
{
    ThreadResult* r = (ThreadResult*)arg;
    float v = 0.0f;
    swModelParams p = swDefaultModelParams(kR);
    snprintf(r->before, sizeof r->before, "%s", swGetLastError());
    r->code = swModelParams_Get(&p, "only_on_the_other_thread", &v);
    snprintf(r->after, sizeof r->after, "%s", swGetLastError());
    return NULL;
}

static void test_thread_errors(void)
{
    pthread_t thread;
    ThreadResult r;
    char mine[512];
    memset(&r, 0, sizeof r);
    prime_last_error();
    snprintf(mine, sizeof mine, "%s", swGetLastError());
    CHECK(pthread_create(&thread, NULL, fail_on_another_thread, &r) == 0);
    CHECK(pthread_join(thread, NULL) == 0);
    CHECK(r.code == SW_ERROR_UNKNOWN_NAME);
    CHECKF(r.before[0] == '\0', "a new thread starts with no error, not \"%s\"", r.before);
    CHECKF(strstr(r.after, "only_on_the_other_thread") != NULL, "the thread's message names the parameter: \"%s\"",
           r.after);
    CHECKF(strcmp(swGetLastError(), mine) == 0, "this thread's message is its own: \"%s\"", swGetLastError());
}
#else
static void test_thread_errors(void) {}
#endif

/* ---------------------------------------------------------------- main */

/* ---------------------------------------------------------------- struct layouts */

typedef struct LayoutField {
    const char* structName;
    const char* fieldName;
    size_t offset;
} LayoutField;

/* What this compiler makes of the header, against what the library was compiled with. */
#define LAYOUT_FIELD(S, f) { #S, #f, offsetof(S, f) }
static const LayoutField kLayoutFields[] = {
    LAYOUT_FIELD(swVec3, z), LAYOUT_FIELD(swRenderDef, layers), LAYOUT_FIELD(swRenderDef, glGetProcAddress), LAYOUT_FIELD(swCamera, fovYDegrees), LAYOUT_FIELD(swQuat, w), LAYOUT_FIELD(swEmitterId, world),
    LAYOUT_FIELD(swModelParams, k_s), LAYOUT_FIELD(swModelParams, lubrication), LAYOUT_FIELD(swWorldDef, seed),
    LAYOUT_FIELD(swWorldDef, params), LAYOUT_FIELD(swWorldDef, glGetProcAddress), LAYOUT_FIELD(swLoadDef, threadCount),
    LAYOUT_FIELD(swLoadDef, glGetProcAddress), LAYOUT_FIELD(swWorldInfo, gridCells),
    LAYOUT_FIELD(swWorldInfo, bytesAllocated), LAYOUT_FIELD(swWorldInfo, renderer), LAYOUT_FIELD(swBoxDef, wetness),
    LAYOUT_FIELD(swParticlesDef, positions), LAYOUT_FIELD(swParticlesDef, wetness), LAYOUT_FIELD(swFaucetDef, enabled),
    LAYOUT_FIELD(swColliderDef, angularVelocity), LAYOUT_FIELD(swBufferView, stride), LAYOUT_FIELD(swGLBufferView, stride),
    LAYOUT_FIELD(swStats, waterTotal), LAYOUT_FIELD(swStats, substepsTotal), LAYOUT_FIELD(swStats, passMs),
    LAYOUT_FIELD(swStats, renderer), LAYOUT_FIELD(swParamInfo, maxValue), LAYOUT_FIELD(swUnityDrawData, camera),
    LAYOUT_FIELD(swUnityDrawData, height), LAYOUT_FIELD(swUnityStepData, substeps),
    LAYOUT_FIELD(swUnityWorldStatus, reason), LAYOUT_FIELD(swUnityPluginInfo, lastEventError),
    LAYOUT_FIELD(swRenderDef, engineCamera), LAYOUT_FIELD(swRenderDef, projection),
    LAYOUT_FIELD(swRenderDef, linearOutput), LAYOUT_FIELD(swUnityDrawData, view),
    LAYOUT_FIELD(swUnityDrawData, linearOutput), LAYOUT_FIELD(swReadbackInfo, time),
    LAYOUT_FIELD(swReadbackInfo, landed),
};

static void test_struct_layouts(void)
{
    static const struct { const char* name; size_t size; } sizes[] = {
        {"swVec3", sizeof(swVec3)}, {"swQuat", sizeof(swQuat)}, {"swWorldId", sizeof(swWorldId)},
        {"swEmitterId", sizeof(swEmitterId)}, {"swColliderId", sizeof(swColliderId)},
        {"swModelParams", sizeof(swModelParams)}, {"swParamInfo", sizeof(swParamInfo)},
        {"swWorldDef", sizeof(swWorldDef)}, {"swLoadDef", sizeof(swLoadDef)}, {"swWorldInfo", sizeof(swWorldInfo)}, {"swBoxDef", sizeof(swBoxDef)},
        {"swParticlesDef", sizeof(swParticlesDef)}, {"swFaucetDef", sizeof(swFaucetDef)},
        {"swColliderDef", sizeof(swColliderDef)}, {"swBufferView", sizeof(swBufferView)},
        {"swGLBufferView", sizeof(swGLBufferView)}, {"swStats", sizeof(swStats)},
        {"swCamera", sizeof(swCamera)}, {"swRenderDef", sizeof(swRenderDef)},
        {"swReadbackInfo", sizeof(swReadbackInfo)},
        {"swUnityWorldId", sizeof(swUnityWorldId)}, {"swUnityStepData", sizeof(swUnityStepData)},
        {"swUnityCamera", sizeof(swUnityCamera)}, {"swUnityDrawData", sizeof(swUnityDrawData)},
        {"swUnityWorldStatus", sizeof(swUnityWorldStatus)}, {"swUnityPluginInfo", sizeof(swUnityPluginInfo)},
    };
    const int nSizes = (int)(sizeof sizes / sizeof sizes[0]);
    const int nFields = (int)(sizeof kLayoutFields / sizeof kLayoutFields[0]);
    uint32_t size = 0, offset = 0, count = 0, i, f;
    int k;
    for (k = 0; k < nSizes; ++k) {
        size = 0;
        CHECK_OK(swGetStructLayout(sizes[k].name, &size));
        CHECKF(size == sizes[k].size, "swGetStructLayout(%s) = %u, sizeof here = %u", sizes[k].name, size,
               (unsigned)sizes[k].size);
    }
    for (k = 0; k < nFields; ++k) {
        offset = 0xFFFFFFFFu;
        CHECK_OK(swGetFieldOffset(kLayoutFields[k].structName, kLayoutFields[k].fieldName, &offset));
        CHECKF(offset == kLayoutFields[k].offset, "swGetFieldOffset(%s, %s) = %u, offsetof here = %u",
               kLayoutFields[k].structName, kLayoutFields[k].fieldName, offset, (unsigned)kLayoutFields[k].offset);
    }
    /* Every listed struct has a size and fields whose offsets lie inside it, in increasing order. */
    for (i = 0; swGetStructName(i) != NULL; ++i) {
        const char* name = swGetStructName(i);
        uint32_t last = 0;
        CHECK_OK(swGetStructLayout(name, &size));
        for (f = 0; swGetFieldName(name, f) != NULL; ++f) {
            CHECK_OK(swGetFieldOffset(name, swGetFieldName(name, f), &offset));
            CHECKF(offset < size && (f == 0 ? offset == 0 : offset > last), "%s.%s at %u (size %u, previous %u)",
                   name, swGetFieldName(name, f), offset, size, last);
            last = offset;
        }
        CHECKF(f > 0, "%s lists no fields", name);
        ++count;
    }
    CHECKF(count == (uint32_t)nSizes, "swGetStructName lists %u structs, this test knows %d", count, nSizes);
    CHECK(swGetFieldName("swVec3", 0) != NULL && strcmp(swGetFieldName("swVec3", 0), "x") == 0);
    CHECK(swGetFieldName("swVec3", 2) != NULL && strcmp(swGetFieldName("swVec3", 2), "z") == 0);
    CHECK(swGetFieldName("swVec3", 3) == NULL);
    CHECK(swGetFieldName("swNoSuchStruct", 0) == NULL);
    CHECK(swGetFieldName(NULL, 0) == NULL);
    CHECK(swGetStructName(0xFFFFFFFFu) == NULL);

    /* Errors: nothing written, a message given. */
    size = 1234;
    EXPECT_ERR(SW_ERROR_UNKNOWN_NAME, swGetStructLayout("swNoSuchStruct", &size));
    CHECK(size == 1234);
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swGetStructLayout(NULL, &size));
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swGetStructLayout("swVec3", NULL));
    offset = 1234;
    EXPECT_ERR(SW_ERROR_UNKNOWN_NAME, swGetFieldOffset("swVec3", "w", &offset));
    EXPECT_ERR(SW_ERROR_UNKNOWN_NAME, swGetFieldOffset("swNoSuchStruct", "x", &offset));
    CHECK(offset == 1234);
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swGetFieldOffset(NULL, "x", &offset));
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swGetFieldOffset("swVec3", NULL, &offset));
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swGetFieldOffset("swVec3", "x", NULL));
}

/* Without a Unity host nothing loaded the plugin: every swUnity_* call says so and writes nothing. */
static void test_unity_without_plugin(void)
{
    swWorldDef def = swDefaultWorldDef();
    swUnityWorldId id = {7, 7};
    swUnityWorldId some = {1, 1};
    swUnityPluginInfo info;
    swBoxDef b = swDefaultBoxDef();
    EXPECT_ERR(SW_ERROR_BACKEND_UNAVAILABLE, swUnity_GetPluginInfo(&info));
    EXPECT_ERR(SW_ERROR_BACKEND_UNAVAILABLE, swUnity_CreateWorld(&def, &id));
    CHECKF(strstr(swGetLastError(), "UnityPluginLoad") != NULL, "message: %s", swGetLastError());
    CHECK(id.index1 == 0 && id.generation == 0);
    EXPECT_ERR(SW_ERROR_BACKEND_UNAVAILABLE, swUnity_AddSandBox(some, &b));
    EXPECT_ERR(SW_ERROR_BACKEND_UNAVAILABLE, swUnity_DestroyWorld(some));
    EXPECT_ERR(SW_ERROR_NULL_POINTER, swUnity_GetPluginInfo(NULL));
    CHECK(swUnity_IsValid(some) == 0);
}

int main(void)
{
    Scene s;
    test_version();
    CHECKF(swGetLastError() != NULL && swGetLastError()[0] == '\0', "no error yet on this thread: \"%s\"",
           swGetLastError() ? swGetLastError() : "(null)");
    test_result_names();
    test_pass_names();
    test_param_table();
    test_struct_layouts();
    test_unity_without_plugin();
    test_defaults();
    test_world_round_trip();
    test_create_errors();

    s = make_scene();
    if (swWorld_IsValid(s.world)) {
        test_param_errors(&s);
        test_box_errors(&s);
        test_particles_errors(&s);
        test_faucet_errors(&s);
        test_collider_errors(&s);
        test_step_errors(&s);
        test_map_errors(&s);
        test_readback_errors(&s);
        test_gl_buffer_errors(&s);
        CHECK_OK(swDestroyWorld(s.world));
    }
    test_capacity_errors();
    test_stale_ids();
    test_positive_path();
    test_stable_ids();
    test_capacity_flags();
    test_thread_errors();

    printf("%d passed, %d failed\n", g_passed, g_failed);
    return g_failed == 0 ? 0 : 1;
}
