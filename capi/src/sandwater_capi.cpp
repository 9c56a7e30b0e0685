// The C ABI layer: handle tables, per-thread errors, and the validation of every argument before
// anything reaches the core. A call that fails here has changed nothing.
#include <sandwater/sandwater.h>

#include "capi_internal.h"
#include "core/id_pool.h"
#include "core/params.h"
#include "core/snapshot.h"
#include "core/world.h"
#include "model/constants.h"

static_assert(SW_MAX_CONTACTS_PER_GRAIN == 64u, "sandwater.h documents maxContactsPerGrain as 1-64");
#include "render/camera.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cerrno>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <string>
#include <vector>

namespace {
thread_local std::string t_lastError;
}  // namespace

namespace sw::capi {

swResult fail(swResult code, const char* fmt, ...) {
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    t_lastError = buf;
    return code;
}

}  // namespace sw::capi

namespace {

using sw::World;
using sw::capi::fail;
using sw::capi::guarded;

// One call on a world: holds the world's call guard (World::enterCall) from the lookup to the
// return, so that a call on another thread is refused rather than racing this one, and a world in
// use cannot be destroyed under it.
class WorldCall {
public:
    WorldCall() = default;
    WorldCall(const WorldCall&) = delete;
    WorldCall& operator=(const WorldCall&) = delete;
    ~WorldCall() {
        if (world_) world_->leaveCall();
    }
    World* get() const { return world_; }
    void hold(World* w) { world_ = w; }

private:
    World* world_ = nullptr;
};

swResult busy(const char* fn, const char* other) {
    return fail(SW_ERROR_BUSY, "%s: %s is running on this world on another thread; calls on one world must not overlap",
                fn, other ? other : "another call");
}

// The table of live worlds (an id pool: index1 = slot + 1, the generation grows on every reuse).
struct WorldRegistry {
    std::mutex mutex;
    sw::IdPool<std::unique_ptr<World>> worlds;

    World* find(swWorldId id) {
        std::lock_guard<std::mutex> lock(mutex);
        std::unique_ptr<World>* w = worlds.find(sw::slotOfIndex1(id.index1), id.generation);
        return w ? w->get() : nullptr;
    }
    // The world of id for the call fn, its guard held by `call`; STALE_ID (naming `whose` world
    // id) or BUSY otherwise.
    swResult enter(swWorldId id, const char* fn, WorldCall& call, const char* whose = "world") {
        std::lock_guard<std::mutex> lock(mutex);
        std::unique_ptr<World>* w = worlds.find(sw::slotOfIndex1(id.index1), id.generation);
        if (!w)
            return fail(SW_ERROR_STALE_ID, "%s: %s id {%u, %u} is null, destroyed or stale", fn, whose, id.index1,
                        id.generation);
        const char* other = nullptr;
        if (!(*w)->enterCall(fn, &other)) return busy(fn, other);
        call.hold(w->get());
        return SW_OK;
    }
    swWorldId add(std::unique_ptr<World> world) {
        std::lock_guard<std::mutex> lock(mutex);
        const sw::SlotId id = worlds.acquire(std::move(world));
        return swWorldId{id.index1(), id.generation};
    }
    // SW_OK, STALE_ID, or BUSY while a call on another thread uses the world.
    swResult remove(swWorldId id, const char* fn) {
        std::unique_ptr<World> dead;
        {
            std::lock_guard<std::mutex> lock(mutex);
            const uint32_t slot = sw::slotOfIndex1(id.index1);
            std::unique_ptr<World>* w = worlds.find(slot, id.generation);
            if (!w)
                return fail(SW_ERROR_STALE_ID, "%s: world id {%u, %u} is null, destroyed or stale", fn, id.index1,
                            id.generation);
            const char* other = nullptr;
            if (!(*w)->enterCall(fn, &other)) return busy(fn, other);
            dead = worlds.release(slot);  // no call can find it now
        }
        return SW_OK;  // destroyed outside the lock
    }
};

// A constant-initialised pointer, usable at any time, even during static teardown. The table is
// kept while any world lives (worlds may outlive static teardown); an empty one is freed when the
// library is unloaded or the process exits, so a host that loads and unloads the library (an
// engine's plugin reload, tests/unity) leaks nothing. A call after that makes a new table.
std::atomic<WorldRegistry*> g_registry{nullptr};

WorldRegistry& registry() {
    WorldRegistry* r = g_registry.load(std::memory_order_acquire);
    if (r) return *r;
    WorldRegistry* fresh = new WorldRegistry();
    if (g_registry.compare_exchange_strong(r, fresh, std::memory_order_acq_rel)) return *fresh;
    delete fresh;
    return *r;
}

struct RegistryTeardown {
    ~RegistryTeardown() {
        WorldRegistry* r = g_registry.load(std::memory_order_acquire);
        if (!r) return;
        {
            std::lock_guard<std::mutex> lock(r->mutex);
            if (!r->worlds.empty()) return;  // a live world keeps the table
        }
        g_registry.store(nullptr, std::memory_order_release);
        delete r;
    }
} g_registryTeardown;

bool finite(float v) { return std::isfinite(v); }
bool finite(const swVec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }
bool finite(const swQuat& q) { return finite(q.x) && finite(q.y) && finite(q.z) && finite(q.w); }
float length(const swVec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

bool insideDomain(const swWorldInfo& info, const swVec3& p) {
    return p.x >= info.domainMin.x && p.x <= info.domainMax.x && p.y >= info.domainMin.y &&
           p.y <= info.domainMax.y && p.z >= info.domainMin.z && p.z <= info.domainMax.z;
}

// The world of a call, its guard held until the call returns.
#define SW_LOOKUP(var, id, fn)                                                                          \
    WorldCall var##Call;                                                                                \
    if (const swResult var##Found = registry().enter(id, fn, var##Call); var##Found != SW_OK)           \
        return var##Found;                                                                              \
    World* var = var##Call.get()

#define SW_REQUIRE(ptr, fn)                                                                             \
    if (!(ptr)) return fail(SW_ERROR_NULL_POINTER, "%s: %s is NULL", fn, #ptr)

#define SW_STRUCT_SIZE(def, type, fn)                                                                   \
    if ((def)->structSize != sizeof(type))                                                              \
    return fail(SW_ERROR_INVALID_ARGUMENT, "%s: %s.structSize is %u, expected %u (use swDefault*)", fn,  \
                #type, (def)->structSize, unsigned(sizeof(type)))

#define SW_NOT_MAPPED(world, fn)                                                                        \
    if ((world)->anyMapped())                                                                           \
    return fail(SW_ERROR_BUFFER_MAPPED, "%s: the world cannot change while a buffer is mapped", fn)

swResult checkVec(const swVec3& v, const char* fn, const char* what) {
    if (!finite(v)) return fail(SW_ERROR_NOT_FINITE, "%s: %s (%g, %g, %g) is not finite", fn, what, double(v.x), double(v.y), double(v.z));
    return SW_OK;
}

#define SW_CHECK(expr)                  \
    do {                                \
        const swResult r_ = (expr);     \
        if (r_ != SW_OK) return r_;     \
    } while (0)

swResult checkBox(World& w, const swBoxDef* def, const char* fn) {
    SW_REQUIRE(def, fn);
    SW_STRUCT_SIZE(def, swBoxDef, fn);
    SW_CHECK(checkVec(def->lo, fn, "lo"));
    SW_CHECK(checkVec(def->hi, fn, "hi"));
    SW_CHECK(checkVec(def->velocity, fn, "velocity"));
    if (!finite(def->wetness)) return fail(SW_ERROR_NOT_FINITE, "%s: wetness is not finite", fn);
    if (def->packing != SW_PACKING_RANDOM && def->packing != SW_PACKING_LATTICE)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: packing %d is not SW_PACKING_RANDOM or SW_PACKING_LATTICE", fn,
                    int(def->packing));
    const float lo[3] = {def->lo.x, def->lo.y, def->lo.z}, hi[3] = {def->hi.x, def->hi.y, def->hi.z};
    for (int a = 0; a < 3; ++a)
        if (!(lo[a] < hi[a]))
            return fail(SW_ERROR_INVALID_BOX, "%s: box lo (%g, %g, %g) must be below hi (%g, %g, %g) on every axis", fn,
                        double(lo[0]), double(lo[1]), double(lo[2]), double(hi[0]), double(hi[1]), double(hi[2]));
    const swWorldInfo& info = w.info();
    if (!insideDomain(info, def->lo) || !insideDomain(info, def->hi))
        return fail(SW_ERROR_INVALID_BOX, "%s: box (%g, %g, %g)-(%g, %g, %g) reaches outside the domain (%g, %g, %g)-(%g, %g, %g)",
                    fn, double(lo[0]), double(lo[1]), double(lo[2]), double(hi[0]), double(hi[1]), double(hi[2]),
                    double(info.domainMin.x), double(info.domainMin.y), double(info.domainMin.z),
                    double(info.domainMax.x), double(info.domainMax.y), double(info.domainMax.z));
    return SW_OK;
}

swResult checkRoom(World& w, uint64_t adding, const char* fn) {
    if (uint64_t(w.count()) + adding > w.capacity())
        return fail(SW_ERROR_CAPACITY, "%s: adding %llu particles to %u would exceed max_particles = %u; nothing was added",
                    fn, (unsigned long long)adding, w.count(), w.capacity());
    if (adding > w.idsLeft())
        return fail(SW_ERROR_CAPACITY, "%s: adding %llu particles needs more ids than the %u this world has left (a world "
                    "gives out %u in its lifetime); nothing was added", fn, (unsigned long long)adding, w.idsLeft(),
                    World::kIdLimit);
    return SW_OK;
}

swResult addBox(swWorldId id, swPhase phase, const swBoxDef* def, uint32_t* outAdded, const char* fn) {
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, id, fn);
        SW_NOT_MAPPED(w, fn);
        SW_CHECK(checkBox(*w, def, fn));
        if (phase == SW_PHASE_SAND && (def->wetness < 0.0f || def->wetness > w->params().w_max))
            return fail(SW_ERROR_OUT_OF_RANGE, "%s: wetness %g is outside [0, w_max = %g]", fn, double(def->wetness),
                        double(w->params().w_max));
        const float spacing = (phase == SW_PHASE_SAND ? 2.0f : 1.0f) * w->info().particleRadius;
        uint32_t dims[3];
        const uint32_t n = World::latticeCount(sw::Vec3(def->lo.x, def->lo.y, def->lo.z),
                                               sw::Vec3(def->hi.x, def->hi.y, def->hi.z), spacing, dims);
        SW_CHECK(checkRoom(*w, n, fn));
        const uint32_t added = w->addBox(phase, *def);
        if (outAdded) *outAdded = added;
        return SW_OK;
    });
}

// Emitter and collider handles: index1 = slot + 1, plus the owning world's id.
// Emitter and collider calls hold their world's call guard too (in `call`).
struct EmitterRef {
    World* world = nullptr;
    sw::Faucet* faucet = nullptr;
    WorldCall call;
};

swResult findFaucet(swEmitterId id, const char* fn, EmitterRef& out) {
    SW_CHECK(registry().enter(id.world, fn, out.call, "the emitter's world"));
    World* w = out.call.get();
    sw::Faucet* f = w->faucet(sw::slotOfIndex1(id.index1), id.generation);
    if (!f) return fail(SW_ERROR_STALE_ID, "%s: emitter id {%u, %u} is null, destroyed or stale", fn, id.index1, id.generation);
    out.world = w;
    out.faucet = f;
    return SW_OK;
}

struct ColliderRef {
    World* world = nullptr;
    sw::Collider* collider = nullptr;
    WorldCall call;
};

swResult findCollider(swColliderId id, const char* fn, ColliderRef& out) {
    SW_CHECK(registry().enter(id.world, fn, out.call, "the collider's world"));
    World* w = out.call.get();
    sw::Collider* c = w->collider(sw::slotOfIndex1(id.index1), id.generation);
    if (!c) return fail(SW_ERROR_STALE_ID, "%s: collider id {%u, %u} is null, destroyed or stale", fn, id.index1, id.generation);
    out.world = w;
    out.collider = c;
    return SW_OK;
}

swResult checkFaucetMotion(World& w, const swVec3& position, const swVec3& direction, const char* fn) {
    SW_CHECK(checkVec(position, fn, "position"));
    SW_CHECK(checkVec(direction, fn, "direction"));
    if (!insideDomain(w.info(), position))
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: position (%g, %g, %g) lies outside the domain", fn, double(position.x),
                    double(position.y), double(position.z));
    if (!(length(direction) > 1e-12f)) return fail(SW_ERROR_INVALID_ARGUMENT, "%s: direction has zero length", fn);
    return SW_OK;
}

// speedCap: the world's max_speed for a new setting; a loaded faucet may have been set below a
// max_speed lowered since (emit caps what it pours), so a load passes max_speed's own upper bound.
swResult checkFaucetFlow(World& w, float speed, float rate, const char* fn, float speedCap = 0.0f) {
    if (!finite(speed) || !finite(rate)) return fail(SW_ERROR_NOT_FINITE, "%s: speed or rate is not finite", fn);
    const float cap = speedCap > 0.0f ? speedCap : w.params().max_speed;
    if (!(speed > 0.0f) || speed > cap)
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: speed %g m/s is outside (0, max_speed = %g]", fn, double(speed),
                    double(cap));
    if (rate < 0.0f || rate > 1e9f) return fail(SW_ERROR_OUT_OF_RANGE, "%s: rate %g is outside [0, 1e9] particles/s", fn, double(rate));
    return SW_OK;
}

swResult checkRotation(const swQuat& q, const char* fn) {
    if (!finite(q)) return fail(SW_ERROR_NOT_FINITE, "%s: rotation is not finite", fn);
    if (!(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w > 1e-12f))
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: rotation quaternion has zero length", fn);
    return SW_OK;
}

constexpr uint32_t kMaxRenderSize = 8192;

swResult checkFaucetDef(World& w, const swFaucetDef* def, const char* fn, float speedCap = 0.0f) {
    SW_STRUCT_SIZE(def, swFaucetDef, fn);
    SW_CHECK(checkFaucetMotion(w, def->position, def->direction, fn));
    SW_CHECK(checkFaucetFlow(w, def->speed, def->rate, fn, speedCap));
    if (!finite(def->radius)) return fail(SW_ERROR_NOT_FINITE, "%s: radius is not finite", fn);
    const float R = w.info().particleRadius;
    if (!(def->radius >= 0.5f * R) || def->radius > 200.0f * R)
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: nozzle radius %g m is outside [R/2, 200 R] = [%g, %g]", fn,
                    double(def->radius), double(0.5f * R), double(200.0f * R));
    return SW_OK;
}

swResult checkColliderDef(const swColliderDef* def, const char* fn) {
    SW_STRUCT_SIZE(def, swColliderDef, fn);
    if (def->shape < SW_SHAPE_PLANE || def->shape > SW_SHAPE_CAPSULE)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: shape %d is not a swShape", fn, int(def->shape));
    SW_CHECK(checkVec(def->position, fn, "position"));
    SW_CHECK(checkRotation(def->rotation, fn));
    SW_CHECK(checkVec(def->halfExtents, fn, "halfExtents"));
    SW_CHECK(checkVec(def->linearVelocity, fn, "linearVelocity"));
    SW_CHECK(checkVec(def->angularVelocity, fn, "angularVelocity"));
    if (!finite(def->radius) || !finite(def->halfHeight))
        return fail(SW_ERROR_NOT_FINITE, "%s: radius or halfHeight is not finite", fn);
    if (def->shape == SW_SHAPE_BOX && !(def->halfExtents.x > 0 && def->halfExtents.y > 0 && def->halfExtents.z > 0))
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: box halfExtents must be positive", fn);
    if ((def->shape == SW_SHAPE_SPHERE || def->shape == SW_SHAPE_CAPSULE) && !(def->radius > 0))
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: radius %g must be positive", fn, double(def->radius));
    if (def->shape == SW_SHAPE_CAPSULE && def->halfHeight < 0)
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: capsule halfHeight %g must not be negative", fn, double(def->halfHeight));
    return SW_OK;
}

// A def as a binding of this version passes it, or one of 0.1.0 (ending before engineCamera), whose
// later fields take their defaults: *full is the whole def either way.
constexpr uint32_t kRenderDefSize010 = uint32_t(offsetof(swRenderDef, engineCamera));

swResult checkRender(World& w, const swRenderDef* given, uint32_t width, uint32_t height, const char* fn,
                     swRenderDef* full) {
    SW_REQUIRE(given, fn);
    if (given->structSize != sizeof(swRenderDef) && given->structSize != kRenderDefSize010)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: swRenderDef.structSize is %u, expected %u (or %u, the 0.1.0 def; use swDefaultRenderDef)",
                    fn, given->structSize, unsigned(sizeof(swRenderDef)), unsigned(kRenderDefSize010));
    *full = swDefaultRenderDef();
    std::memcpy(static_cast<void*>(full), given, given->structSize);
    full->structSize = sizeof(swRenderDef);
    const swRenderDef* def = full;
    if (width == 0 || height == 0 || width > kMaxRenderSize || height > kMaxRenderSize)
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: size %u x %u is outside [1, %u] on each side", fn, width, height,
                    kMaxRenderSize);
    if (def->engineCamera) {
        sw::render::CameraMatrices matrices;
        Eigen::Vector3f eye;
        std::string why;
        if (!sw::render::engineCameraMatrices(def->view, def->projection, def->depthConvention, &matrices, &eye, &why))
            return fail(why.find("finite") != std::string::npos ? SW_ERROR_NOT_FINITE : SW_ERROR_INVALID_ARGUMENT,
                        "%s: engineCamera: %s", fn, why.c_str());
    } else if (!def->autoCamera) {
        const swCamera& c = def->camera;
        SW_CHECK(checkVec(c.eye, fn, "camera.eye"));
        SW_CHECK(checkVec(c.target, fn, "camera.target"));
        SW_CHECK(checkVec(c.up, fn, "camera.up"));
        if (!finite(c.fovYDegrees)) return fail(SW_ERROR_NOT_FINITE, "%s: camera.fovYDegrees is not finite", fn);
        const swVec3 forward = {c.target.x - c.eye.x, c.target.y - c.eye.y, c.target.z - c.eye.z};
        const float distance = length(forward);
        if (!(distance > 1e-6f * std::max(1.0f, length(c.eye))))
            return fail(SW_ERROR_INVALID_ARGUMENT, "%s: camera.eye and camera.target are the same point (%g, %g, %g)", fn,
                        double(c.eye.x), double(c.eye.y), double(c.eye.z));
        const float upLength = length(c.up);
        const swVec3 side = {forward.y * c.up.z - forward.z * c.up.y, forward.z * c.up.x - forward.x * c.up.z,
                             forward.x * c.up.y - forward.y * c.up.x};
        if (!(upLength > 1e-12f) || !(length(side) > 1e-4f * distance * upLength))
            return fail(SW_ERROR_INVALID_ARGUMENT, "%s: camera.up (%g, %g, %g) is zero or parallel to the view direction",
                        fn, double(c.up.x), double(c.up.y), double(c.up.z));
        if (!(c.fovYDegrees > 1.0f && c.fovYDegrees < 170.0f))
            return fail(SW_ERROR_OUT_OF_RANGE, "%s: camera.fovYDegrees %g is outside (1, 170)", fn, double(c.fovYDegrees));
    }
    SW_CHECK(checkVec(def->lightDirection, fn, "lightDirection"));
    if (!(length(def->lightDirection) > 1e-12f))
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: lightDirection has zero length", fn);
    for (int k = 0; k < 4; ++k) {
        if (!finite(def->background[k])) return fail(SW_ERROR_NOT_FINITE, "%s: background[%d] is not finite", fn, k);
        if (def->background[k] < 0.0f || def->background[k] > 1.0f)
            return fail(SW_ERROR_OUT_OF_RANGE, "%s: background[%d] = %g is outside [0, 1]", fn, k, double(def->background[k]));
    }
    if (def->layers & ~uint32_t(SW_RENDER_ALL))
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: layers 0x%X has bits that are not swRenderLayer (0x%X)", fn,
                    def->layers, def->layers & ~uint32_t(SW_RENDER_ALL));
    if (w.anyMapped())
        return fail(SW_ERROR_BUFFER_MAPPED, "%s: the world cannot be rendered while a buffer is mapped (unmap it first)", fn);
    return SW_OK;
}

swCamera autoCameraOf(const swWorldInfo& info, float aspect) {
    return sw::render::autoCamera(Eigen::Vector3f(info.domainMin.x, info.domainMin.y, info.domainMin.z),
                                  Eigen::Vector3f(info.domainMax.x, info.domainMax.y, info.domainMax.z), aspect);
}

const char* const kPassNames[SW_PASS_COUNT] = {"emit", "build_grid", "density", "forces",
                                               "absorb", "spread", "integrate", "compact"};

}  // namespace

namespace sw::capi {

swResult validateWorldDef(const swWorldDef* def, swWorldDef& d, const char* fn) {
    SW_REQUIRE(def, fn);
    SW_STRUCT_SIZE(def, swWorldDef, fn);
    d = *def;
    if (d.backend != SW_BACKEND_AUTO && d.backend != SW_BACKEND_CPU && d.backend != SW_BACKEND_GL)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: backend %d is not a swBackend", fn, int(d.backend));
    if (d.glContext != SW_GL_CONTEXT_OWN && d.glContext != SW_GL_CONTEXT_CURRENT)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: glContext %d is not a swGLContext", fn, int(d.glContext));
    if (d.model != SW_MODEL_DEFAULT && d.model != SW_MODEL_PAPER && d.model != SW_MODEL_STATIC)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: model %d is not a swModel", fn, int(d.model));
    if (d.backend == SW_BACKEND_AUTO) {
        const char* env = std::getenv("SANDWATER_BACKEND");
        if (env && *env) {
            if (std::strcmp(env, "cpu") == 0) d.backend = SW_BACKEND_CPU;
            else if (std::strcmp(env, "gl") == 0) d.backend = SW_BACKEND_GL;
            else if (std::strcmp(env, "auto") != 0)
                return fail(SW_ERROR_INVALID_ARGUMENT, "%s: SANDWATER_BACKEND='%s' is not cpu, gl or auto", fn, env);
        }
    }
    if (!finite(d.particleRadius)) return fail(SW_ERROR_NOT_FINITE, "%s: particleRadius is not finite", fn);
    if (!(d.particleRadius >= 1e-5f && d.particleRadius <= 10.0f))
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: particleRadius %g m is outside [1e-5, 10]", fn, double(d.particleRadius));
    SW_CHECK(checkVec(d.domainMin, fn, "domainMin"));
    SW_CHECK(checkVec(d.domainMax, fn, "domainMax"));
    SW_CHECK(checkVec(d.gravity, fn, "gravity"));
    if (!(d.domainMin.x < d.domainMax.x && d.domainMin.y < d.domainMax.y && d.domainMin.z < d.domainMax.z))
        return fail(SW_ERROR_INVALID_BOX, "%s: domainMin must be below domainMax on every axis", fn);
    const float extent[3] = {d.domainMax.x - d.domainMin.x, d.domainMax.y - d.domainMin.y, d.domainMax.z - d.domainMin.z};
    double cells = 1;
    for (float e : extent) cells *= std::ceil(double(e) / (2.0 * d.particleRadius));
    if (cells > double(1u << 27))
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: the domain holds %.0f grid cells of size 2R; at most %u are allowed "
                    "(shrink the domain or grow particleRadius)", fn, cells, 1u << 27);
    if (length(d.gravity) > 1e4f) return fail(SW_ERROR_OUT_OF_RANGE, "%s: |gravity| exceeds 1e4 m/s^2", fn);
    if (d.maxParticles < 1 || d.maxParticles > (1u << 26))
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: maxParticles %u is outside [1, %u]", fn, d.maxParticles, 1u << 26);
    if (d.threadCount > 256) return fail(SW_ERROR_OUT_OF_RANGE, "%s: threadCount %u exceeds 256", fn, d.threadCount);
    if (d.maxContactsPerGrain < 1 || d.maxContactsPerGrain > SW_MAX_CONTACTS_PER_GRAIN)
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: maxContactsPerGrain %u is outside [1, %u]", fn, d.maxContactsPerGrain,
                    SW_MAX_CONTACTS_PER_GRAIN);
    std::string message;
    const swResult pr = sw::validateParams(d.params, d.particleRadius, message);
    if (pr != SW_OK) return fail(pr, "%s: %s", fn, message.c_str());
    return SW_OK;
}

}  // namespace sw::capi

extern "C" {

uint32_t swGetVersion(void) { return SW_VERSION; }
#define SW_STRINGIFY2(x) #x
#define SW_STRINGIFY(x) SW_STRINGIFY2(x)
const char* swGetVersionString(void) {
    return SW_STRINGIFY(SW_VERSION_MAJOR) "." SW_STRINGIFY(SW_VERSION_MINOR) "." SW_STRINGIFY(SW_VERSION_PATCH);
}
const char* swGetLastError(void) { return t_lastError.c_str(); }

const char* swResultName(swResult result) {
    switch (result) {
        case SW_OK: return "SW_OK";
        case SW_ERROR_NULL_POINTER: return "SW_ERROR_NULL_POINTER";
        case SW_ERROR_INVALID_ARGUMENT: return "SW_ERROR_INVALID_ARGUMENT";
        case SW_ERROR_NOT_FINITE: return "SW_ERROR_NOT_FINITE";
        case SW_ERROR_OUT_OF_RANGE: return "SW_ERROR_OUT_OF_RANGE";
        case SW_ERROR_INVALID_BOX: return "SW_ERROR_INVALID_BOX";
        case SW_ERROR_STALE_ID: return "SW_ERROR_STALE_ID";
        case SW_ERROR_CAPACITY: return "SW_ERROR_CAPACITY";
        case SW_ERROR_ALREADY_MAPPED: return "SW_ERROR_ALREADY_MAPPED";
        case SW_ERROR_NOT_MAPPED: return "SW_ERROR_NOT_MAPPED";
        case SW_ERROR_BUFFER_MAPPED: return "SW_ERROR_BUFFER_MAPPED";
        case SW_ERROR_BACKEND_UNAVAILABLE: return "SW_ERROR_BACKEND_UNAVAILABLE";
        case SW_ERROR_OUT_OF_MEMORY: return "SW_ERROR_OUT_OF_MEMORY";
        case SW_ERROR_UNKNOWN_NAME: return "SW_ERROR_UNKNOWN_NAME";
        case SW_ERROR_INTERNAL: return "SW_ERROR_INTERNAL";
        case SW_ERROR_NOT_READY: return "SW_ERROR_NOT_READY";
        case SW_ERROR_BUSY: return "SW_ERROR_BUSY";
        case SW_ERROR_INVALID_SNAPSHOT: return "SW_ERROR_INVALID_SNAPSHOT";
        case SW_ERROR_IO: return "SW_ERROR_IO";
        default: return "SW_ERROR_UNKNOWN";
    }
}

// ------------------------------------------------------------------ parameters

swModelParams swDefaultModelParams(float particleRadius) { return sw::defaultParams(particleRadius); }
uint32_t swGetParamCount(void) { return sw::paramCount(); }

swResult swGetParamInfo(uint32_t index, swParamInfo* outInfo) {
    SW_REQUIRE(outInfo, "swGetParamInfo");
    if (index >= sw::paramCount())
        return fail(SW_ERROR_OUT_OF_RANGE, "swGetParamInfo: index %u is not below the parameter count %u", index, sw::paramCount());
    const sw::ParamDesc& d = sw::paramDesc(index);
    *outInfo = swParamInfo{d.name, d.unit, d.description, d.minValue, d.maxValue};
    return SW_OK;
}

swResult swModelParams_Get(const swModelParams* params, const char* name, float* outValue) {
    const char* fn = "swModelParams_Get";
    SW_REQUIRE(params, fn);
    SW_REQUIRE(name, fn);
    SW_REQUIRE(outValue, fn);
    SW_STRUCT_SIZE(params, swModelParams, fn);
    const sw::ParamDesc* d = sw::findParam(name);
    if (!d) return fail(SW_ERROR_UNKNOWN_NAME, "%s: no parameter is named '%s'", fn, name);
    *outValue = sw::getParam(*params, *d);
    return SW_OK;
}

swResult swModelParams_Set(swModelParams* params, const char* name, float value) {
    const char* fn = "swModelParams_Set";
    SW_REQUIRE(params, fn);
    SW_REQUIRE(name, fn);
    SW_STRUCT_SIZE(params, swModelParams, fn);
    const sw::ParamDesc* d = sw::findParam(name);
    if (!d) return fail(SW_ERROR_UNKNOWN_NAME, "%s: no parameter is named '%s'", fn, name);
    if (!std::isfinite(value)) return fail(SW_ERROR_NOT_FINITE, "%s: %s = %g is not finite", fn, name, double(value));
    sw::setParam(*params, *d, value);
    return SW_OK;
}

// ------------------------------------------------------------------ world

swWorldDef swDefaultWorldDef(void) {
    swWorldDef def;
    std::memset(&def, 0, sizeof def);
    def.structSize = sizeof(swWorldDef);
    def.backend = SW_BACKEND_AUTO;
    def.model = SW_MODEL_DEFAULT;
    def.particleRadius = 0.01f;
    def.domainMin = {0.0f, 0.0f, 0.0f};
    def.domainMax = {1.0f, 1.0f, 1.0f};
    def.gravity = {0.0f, -9.81f, 0.0f};
    def.maxParticles = 200000;
    def.threadCount = 0;
    def.maxContactsPerGrain = 16;
    def.seed = 0;
    def.params = sw::defaultParams(0.01f);
    def.glContext = SW_GL_CONTEXT_OWN;
    def.glGetProcAddress = nullptr;
    return def;
}

swResult swCreateWorld(const swWorldDef* def, swWorldId* outWorld) {
    const char* fn = "swCreateWorld";
    return guarded(fn, [&]() -> swResult {
        SW_REQUIRE(outWorld, fn);
        *outWorld = swWorldId{0, 0};
        swWorldDef d;
        SW_CHECK(sw::capi::validateWorldDef(def, d, fn));
        std::string message;
        swResult code = SW_OK;
        std::unique_ptr<World> world = World::create(d, code, message);
        if (!world) return fail(code, "%s: %s", fn, message.c_str());
        *outWorld = registry().add(std::move(world));
        return SW_OK;
    });
}

swResult swDestroyWorld(swWorldId world) {
    return guarded("swDestroyWorld", [&]() -> swResult { return registry().remove(world, "swDestroyWorld"); });
}

int swWorld_IsValid(swWorldId world) { return registry().find(world) != nullptr; }

swResult swWorld_GetInfo(swWorldId world, swWorldInfo* outInfo) {
    const char* fn = "swWorld_GetInfo";
    SW_LOOKUP(w, world, fn);
    SW_REQUIRE(outInfo, fn);
    *outInfo = w->currentInfo();
    return SW_OK;
}

swResult swWorld_GetParams(swWorldId world, swModelParams* outParams) {
    const char* fn = "swWorld_GetParams";
    SW_LOOKUP(w, world, fn);
    SW_REQUIRE(outParams, fn);
    *outParams = w->params();
    return SW_OK;
}

swResult swWorld_SetParams(swWorldId world, const swModelParams* params) {
    const char* fn = "swWorld_SetParams";
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, world, fn);
        SW_REQUIRE(params, fn);
        std::string message;
        const swResult r = sw::validateParams(*params, w->info().particleRadius, message);
        if (r != SW_OK) return fail(r, "%s: %s", fn, message.c_str());
        // A grain never holds more than w_max: lowering it below the wettest grain would leave
        // that grain above the maximum (and no rule to move its water on).
        const uint32_t wettest = w->wettestGrainUnits();
        if (sw::toWaterUnits(params->w_max) < wettest)
            return fail(SW_ERROR_OUT_OF_RANGE,
                        "%s: w_max %g is below the wettest grain's %g; a grain cannot hold more than w_max "
                        "(lower it before the sand takes on that much water)",
                        fn, double(params->w_max), double(sw::fromWaterUnits(wettest)));
        w->setParams(*params);
        return SW_OK;
    });
}

// ------------------------------------------------------------------ adding particles

swBoxDef swDefaultBoxDef(void) {
    swBoxDef def;
    std::memset(&def, 0, sizeof def);
    def.structSize = sizeof(swBoxDef);
    def.lo = {0.0f, 0.0f, 0.0f};
    def.hi = {0.1f, 0.1f, 0.1f};
    return def;
}

swResult swWorld_AddSandBox(swWorldId world, const swBoxDef* def, uint32_t* outAdded) {
    return addBox(world, SW_PHASE_SAND, def, outAdded, "swWorld_AddSandBox");
}

swResult swWorld_AddWaterBox(swWorldId world, const swBoxDef* def, uint32_t* outAdded) {
    return addBox(world, SW_PHASE_FLUID, def, outAdded, "swWorld_AddWaterBox");
}

swParticlesDef swDefaultParticlesDef(void) {
    swParticlesDef def;
    std::memset(&def, 0, sizeof def);
    def.structSize = sizeof(swParticlesDef);
    def.phase = SW_PHASE_SAND;
    return def;
}

swResult swWorld_AddParticles(swWorldId world, const swParticlesDef* def, uint32_t* outAdded) {
    const char* fn = "swWorld_AddParticles";
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, world, fn);
        SW_NOT_MAPPED(w, fn);
        SW_REQUIRE(def, fn);
        SW_STRUCT_SIZE(def, swParticlesDef, fn);
        if (def->phase != SW_PHASE_FLUID && def->phase != SW_PHASE_SAND)
            return fail(SW_ERROR_INVALID_ARGUMENT, "%s: phase %d is not SW_PHASE_FLUID or SW_PHASE_SAND", fn, int(def->phase));
        if (def->count > 0) SW_REQUIRE(def->positions, fn);
        SW_CHECK(checkRoom(*w, def->count, fn));
        const swWorldInfo& info = w->info();
        const swModelParams& p = w->params();
        for (uint32_t i = 0; i < def->count; ++i) {
            const swVec3 x = {def->positions[3 * i], def->positions[3 * i + 1], def->positions[3 * i + 2]};
            if (!finite(x)) return fail(SW_ERROR_NOT_FINITE, "%s: position of particle %u is not finite", fn, i);
            if (!insideDomain(info, x))
                return fail(SW_ERROR_OUT_OF_RANGE, "%s: particle %u at (%g, %g, %g) lies outside the domain", fn, i,
                            double(x.x), double(x.y), double(x.z));
            if (def->velocities) {
                const swVec3 v = {def->velocities[3 * i], def->velocities[3 * i + 1], def->velocities[3 * i + 2]};
                if (!finite(v)) return fail(SW_ERROR_NOT_FINITE, "%s: velocity of particle %u is not finite", fn, i);
            }
            if (def->wetness) {
                const float wv = def->wetness[i];
                if (!finite(wv)) return fail(SW_ERROR_NOT_FINITE, "%s: wetness of particle %u is not finite", fn, i);
                if (def->phase == SW_PHASE_SAND && (wv < 0.0f || wv > p.w_max))
                    return fail(SW_ERROR_OUT_OF_RANGE, "%s: wetness %g of grain %u is outside [0, w_max = %g]", fn,
                                double(wv), i, double(p.w_max));
                if (def->phase == SW_PHASE_FLUID && (wv <= 0.0f || wv > p.w_fluid))
                    return fail(SW_ERROR_OUT_OF_RANGE, "%s: water %g of fluid particle %u is outside (0, w_fluid = %g]",
                                fn, double(wv), i, double(p.w_fluid));
            }
        }
        const uint32_t added = w->addParticles(*def);
        if (outAdded) *outAdded = added;
        return SW_OK;
    });
}

// ------------------------------------------------------------------ emitters

swFaucetDef swDefaultFaucetDef(void) {
    swFaucetDef def;
    std::memset(&def, 0, sizeof def);
    def.structSize = sizeof(swFaucetDef);
    def.position = {0.5f, 0.8f, 0.5f};
    def.direction = {0.0f, -1.0f, 0.0f};
    def.speed = 1.0f;
    def.radius = 0.03f;
    def.rate = 2000.0f;
    def.enabled = 1;
    return def;
}

swResult swWorld_CreateFaucet(swWorldId world, const swFaucetDef* def, swEmitterId* outEmitter) {
    const char* fn = "swWorld_CreateFaucet";
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, world, fn);
        SW_REQUIRE(def, fn);
        SW_REQUIRE(outEmitter, fn);
        SW_CHECK(checkFaucetDef(*w, def, fn));
        const sw::SlotId id = w->createFaucet(*def);
        *outEmitter = swEmitterId{id.index1(), id.generation, world};
        return SW_OK;
    });
}

swResult swDestroyEmitter(swEmitterId emitter) {
    EmitterRef ref{};
    SW_CHECK(findFaucet(emitter, "swDestroyEmitter", ref));
    ref.world->destroyFaucet(sw::slotOfIndex1(emitter.index1));
    return SW_OK;
}

// While a call on another thread uses the world this says 0 (and sets the last error to SW_ERROR_BUSY).
int swEmitter_IsValid(swEmitterId emitter) {
    EmitterRef ref;
    return findFaucet(emitter, "swEmitter_IsValid", ref) == SW_OK;
}

swResult swEmitter_SetEnabled(swEmitterId emitter, int enabled) {
    EmitterRef ref{};
    SW_CHECK(findFaucet(emitter, "swEmitter_SetEnabled", ref));
    ref.faucet->setEnabled(enabled != 0);
    return SW_OK;
}

swResult swEmitter_SetPose(swEmitterId emitter, swVec3 position, swVec3 direction) {
    const char* fn = "swEmitter_SetPose";
    EmitterRef ref{};
    SW_CHECK(findFaucet(emitter, fn, ref));
    SW_CHECK(checkFaucetMotion(*ref.world, position, direction, fn));
    ref.faucet->setPose(position, direction);
    return SW_OK;
}

swResult swEmitter_SetRate(swEmitterId emitter, float speed, float rate) {
    const char* fn = "swEmitter_SetRate";
    EmitterRef ref{};
    SW_CHECK(findFaucet(emitter, fn, ref));
    SW_CHECK(checkFaucetFlow(*ref.world, speed, rate, fn));
    ref.faucet->setFlow(speed, rate);
    return SW_OK;
}

swResult swEmitter_GetDef(swEmitterId emitter, swFaucetDef* outDef, uint64_t* outEmitted) {
    const char* fn = "swEmitter_GetDef";
    EmitterRef ref{};
    SW_CHECK(findFaucet(emitter, fn, ref));
    SW_REQUIRE(outDef, fn);
    *outDef = ref.faucet->def;
    if (outEmitted) *outEmitted = ref.faucet->emitted;
    return SW_OK;
}

// ------------------------------------------------------------------ colliders

swColliderDef swDefaultColliderDef(void) {
    swColliderDef def;
    std::memset(&def, 0, sizeof def);
    def.structSize = sizeof(swColliderDef);
    def.shape = SW_SHAPE_BOX;
    def.position = {0.5f, 0.5f, 0.5f};
    def.rotation = {0.0f, 0.0f, 0.0f, 1.0f};
    def.halfExtents = {0.05f, 0.05f, 0.05f};
    def.radius = 0.05f;
    def.halfHeight = 0.05f;
    return def;
}

swResult swWorld_CreateCollider(swWorldId world, const swColliderDef* def, swColliderId* outCollider) {
    const char* fn = "swWorld_CreateCollider";
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, world, fn);
        SW_REQUIRE(def, fn);
        SW_REQUIRE(outCollider, fn);
        SW_CHECK(checkColliderDef(def, fn));
        const sw::SlotId id = w->createCollider(*def);
        *outCollider = swColliderId{id.index1(), id.generation, world};
        return SW_OK;
    });
}

swResult swDestroyCollider(swColliderId collider) {
    ColliderRef ref{};
    SW_CHECK(findCollider(collider, "swDestroyCollider", ref));
    ref.world->destroyCollider(sw::slotOfIndex1(collider.index1));
    return SW_OK;
}

// While a call on another thread uses the world this says 0 (and sets the last error to SW_ERROR_BUSY).
int swCollider_IsValid(swColliderId collider) {
    ColliderRef ref;
    return findCollider(collider, "swCollider_IsValid", ref) == SW_OK;
}

swResult swCollider_SetTransform(swColliderId collider, swVec3 position, swQuat rotation) {
    const char* fn = "swCollider_SetTransform";
    ColliderRef ref{};
    SW_CHECK(findCollider(collider, fn, ref));
    SW_CHECK(checkVec(position, fn, "position"));
    SW_CHECK(checkRotation(rotation, fn));
    ref.collider->setTransform(position, rotation);
    return SW_OK;
}

swResult swCollider_SetVelocity(swColliderId collider, swVec3 linearVelocity, swVec3 angularVelocity) {
    const char* fn = "swCollider_SetVelocity";
    ColliderRef ref{};
    SW_CHECK(findCollider(collider, fn, ref));
    SW_CHECK(checkVec(linearVelocity, fn, "linearVelocity"));
    SW_CHECK(checkVec(angularVelocity, fn, "angularVelocity"));
    if (!ref.collider->def.kinematic)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: the collider is static; create it with kinematic = 1 to move it", fn);
    ref.collider->setVelocity(linearVelocity, angularVelocity);
    return SW_OK;
}

swResult swCollider_GetDef(swColliderId collider, swColliderDef* outDef) {
    const char* fn = "swCollider_GetDef";
    ColliderRef ref{};
    SW_CHECK(findCollider(collider, fn, ref));
    SW_REQUIRE(outDef, fn);
    *outDef = ref.collider->def;
    return SW_OK;
}

swResult swCollider_GetForce(swColliderId collider, swVec3* outForce, swVec3* outTorque) {
    const char* fn = "swCollider_GetForce";
    ColliderRef ref{};
    SW_CHECK(findCollider(collider, fn, ref));
    SW_REQUIRE(outForce, fn);
    const sw::Collider& c = *ref.collider;
    *outForce = swVec3{c.force.x(), c.force.y(), c.force.z()};
    if (outTorque) *outTorque = swVec3{c.torque.x(), c.torque.y(), c.torque.z()};
    return SW_OK;
}

// ------------------------------------------------------------------ stepping and reading

swResult swWorld_Step(swWorldId world, float dt, uint32_t substeps) {
    const char* fn = "swWorld_Step";
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, world, fn);
        SW_NOT_MAPPED(w, fn);
        if (!finite(dt)) return fail(SW_ERROR_NOT_FINITE, "%s: dt is not finite", fn);
        if (!(dt > 0.0f) || dt > 1.0f) return fail(SW_ERROR_OUT_OF_RANGE, "%s: dt %g s is outside (0, 1]", fn, double(dt));
        if (substeps > 100000) return fail(SW_ERROR_OUT_OF_RANGE, "%s: substeps %u exceeds 100000", fn, substeps);
        if (substeps == 0 && double(dt) / w->stableSubstep() > 100000.0)
            return fail(SW_ERROR_OUT_OF_RANGE, "%s: dt %g s needs more than 100000 substeps of %g s", fn, double(dt),
                        double(w->stableSubstep()));
        std::string message;
        if (!w->step(dt, substeps, message))
            return fail(SW_ERROR_BACKEND_UNAVAILABLE, "%s: %s", fn, message.c_str());
        return SW_OK;
    });
}

swResult swWorld_MapBuffer(swWorldId world, swBufferType type, swBufferView* outView) {
    const char* fn = "swWorld_MapBuffer";
    SW_LOOKUP(w, world, fn);
    SW_REQUIRE(outView, fn);
    if (type < SW_BUFFER_POSITIONS || type >= SW_BUFFER_COUNT_)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: %d is not a swBufferType", fn, int(type));
    if (w->isMapped(type)) return fail(SW_ERROR_ALREADY_MAPPED, "%s: buffer %d is already mapped", fn, int(type));
    *outView = w->map(type);
    return SW_OK;
}

swResult swWorld_GetGLBuffer(swWorldId world, swBufferType type, swGLBufferView* outView) {
    const char* fn = "swWorld_GetGLBuffer";
    SW_LOOKUP(w, world, fn);
    SW_REQUIRE(outView, fn);
    if (type < SW_BUFFER_POSITIONS || type >= SW_BUFFER_COUNT_)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: %d is not a swBufferType", fn, int(type));
    swGLBufferView view{};
    if (!w->glBuffer(type, view))
        return fail(SW_ERROR_BACKEND_UNAVAILABLE, "%s: the %s backend keeps no GL buffers (use the gl backend)", fn,
                    w->info().backendName);
    *outView = view;
    return SW_OK;
}

swResult swWorld_UnmapBuffer(swWorldId world, swBufferType type) {
    const char* fn = "swWorld_UnmapBuffer";
    SW_LOOKUP(w, world, fn);
    if (type < SW_BUFFER_POSITIONS || type >= SW_BUFFER_COUNT_)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: %d is not a swBufferType", fn, int(type));
    if (!w->isMapped(type)) return fail(SW_ERROR_NOT_MAPPED, "%s: buffer %d is not mapped", fn, int(type));
    w->unmap(type);
    return SW_OK;
}

// ------------------------------------------------------------------ read-backs

namespace {
constexpr uint32_t kBufferMaskAll = ((1u << SW_BUFFER_COUNT_) - 1u) & ~1u;  // bits SW_BUFFER_POSITIONS..
}

swResult swWorld_RequestReadback(swWorldId world, uint32_t bufferMask) {
    const char* fn = "swWorld_RequestReadback";
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, world, fn);
        if (bufferMask == 0 || (bufferMask & ~kBufferMaskAll))
            return fail(SW_ERROR_INVALID_ARGUMENT, "%s: bufferMask 0x%X is not a non-empty set of (1u << swBufferType) bits (0x%X)",
                        fn, bufferMask, kBufferMaskAll);
        SW_NOT_MAPPED(w, fn);
        const swResult r = w->requestReadback(bufferMask);
        if (r == SW_ERROR_NOT_READY)
            return fail(r, "%s: two read-backs are in flight already; swWorld_PollReadback collects the oldest once it landed", fn);
        if (r == SW_ERROR_OUT_OF_MEMORY) return fail(r, "%s: no memory for the read-back's copies", fn);
        return r;
    });
}

swResult swWorld_PollReadback(swWorldId world, swReadbackInfo* outInfo, int* outLanded) {
    const char* fn = "swWorld_PollReadback";
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, world, fn);
        SW_REQUIRE(outInfo, fn);
        SW_STRUCT_SIZE(outInfo, swReadbackInfo, fn);
        const bool landed = w->pollReadback();
        *outInfo = w->readbackInfo();
        if (outLanded) *outLanded = landed ? 1 : 0;
        return SW_OK;
    });
}

swResult swWorld_CopyReadback(swWorldId world, swBufferType type, void* destination, uint32_t capacity,
                              uint32_t* outCount) {
    const char* fn = "swWorld_CopyReadback";
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, world, fn);
        SW_REQUIRE(outCount, fn);
        if (type < SW_BUFFER_POSITIONS || type >= SW_BUFFER_COUNT_)
            return fail(SW_ERROR_INVALID_ARGUMENT, "%s: %d is not a swBufferType", fn, int(type));
        const swReadbackInfo info = w->readbackInfo();
        if (info.landed == 0) return fail(SW_ERROR_NOT_READY, "%s: no read-back has landed yet (swWorld_PollReadback)", fn);
        const std::vector<uint8_t>* data = w->readback(type);
        if (!data) return fail(SW_ERROR_NOT_MAPPED, "%s: buffer %d is not in the current read-back (mask 0x%X)", fn, int(type), info.bufferMask);
        *outCount = info.particleCount;
        if (!destination) return SW_OK;
        if (capacity < info.particleCount)
            return fail(SW_ERROR_CAPACITY, "%s: capacity %u is below the read-back's %u particles", fn, capacity, info.particleCount);
        if (!data->empty()) std::memcpy(destination, data->data(), data->size());
        return SW_OK;
    });
}

const char* swPassName(uint32_t pass) { return pass < SW_PASS_COUNT ? kPassNames[pass] : "unknown"; }

swResult swWorld_GetStats(swWorldId world, swStats* outStats) {
    const char* fn = "swWorld_GetStats";
    SW_LOOKUP(w, world, fn);
    SW_REQUIRE(outStats, fn);
    *outStats = w->stats();
    return SW_OK;
}

swResult swWorld_ClearFlags(swWorldId world) {
    SW_LOOKUP(w, world, "swWorld_ClearFlags");
    w->clearFlags();
    return SW_OK;
}

// ------------------------------------------------------------------ snapshots

namespace {

swResult saveSnapshot(swWorldId world, std::vector<uint8_t>& bytes, const char* fn) {
    SW_LOOKUP(w, world, fn);
    sw::Snapshot snapshot;
    w->save(snapshot);
    sw::encodeSnapshot(snapshot, bytes);
    return SW_OK;
}

swResult loadSnapshot(const swLoadDef* def, const uint8_t* data, size_t size, swWorldId* outWorld, const char* fn) {
    const swLoadDef load = def ? *def : swDefaultLoadDef();
    SW_STRUCT_SIZE(&load, swLoadDef, fn);
    if (load.backend != SW_BACKEND_AUTO && load.backend != SW_BACKEND_CPU && load.backend != SW_BACKEND_GL)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: backend %d is not a swBackend", fn, int(load.backend));
    if (load.threadCount > 256) return fail(SW_ERROR_OUT_OF_RANGE, "%s: threadCount %u exceeds 256", fn, load.threadCount);
    if (load.glContext != SW_GL_CONTEXT_OWN && load.glContext != SW_GL_CONTEXT_CURRENT)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: glContext %d is not a swGLContext", fn, int(load.glContext));
    sw::Snapshot s;
    std::string message;
    if (!sw::decodeSnapshot(data, size, s, message))
        return fail(SW_ERROR_INVALID_SNAPSHOT, "%s: the snapshot is %s", fn, message.c_str());
    // The world as the saved one was created, with the load def's machine-dependent choices.
    swWorldDef d = swDefaultWorldDef();
    d.backend = load.backend != SW_BACKEND_AUTO ? load.backend : s.backendRequested;
    d.model = s.model;
    d.particleRadius = s.particleRadius;
    d.domainMin = s.domainMin;
    d.domainMax = s.domainMax;
    d.gravity = s.gravity;
    d.maxParticles = s.maxParticles;
    d.threadCount = load.threadCount != 0 ? load.threadCount : s.threadCount;
    d.maxContactsPerGrain = s.maxContactsPerGrain;
    d.seed = s.seed;
    d.params = s.params;
    d.glContext = load.glContext;
    d.glGetProcAddress = load.glGetProcAddress;
    if (s.model != SW_MODEL_PAPER && s.model != SW_MODEL_STATIC)
        return fail(SW_ERROR_INVALID_SNAPSHOT, "%s: the snapshot is damaged: model %d is not a resolved swModel", fn,
                    int(s.model));
    swWorldDef resolved;
    if (sw::capi::validateWorldDef(&d, resolved, fn) != SW_OK)
        return fail(SW_ERROR_INVALID_SNAPSHOT, "%s: the snapshot's world is not one this library makes: %s", fn,
                    std::string(swGetLastError()).c_str());
    swResult code = SW_OK;
    std::unique_ptr<World> w = World::create(resolved, code, message);
    if (!w) return fail(code, "%s: %s", fn, message.c_str());
    for (size_t k = 0; k < s.faucets.size(); ++k)
        if (s.faucets[k].live &&
            checkFaucetDef(*w, &s.faucets[k].def, fn, sw::findParam("max_speed")->maxValue) != SW_OK)
            return fail(SW_ERROR_INVALID_SNAPSHOT, "%s: the snapshot's faucet %zu: %s", fn, k + 1,
                        std::string(swGetLastError()).c_str());
    for (size_t k = 0; k < s.colliders.size(); ++k)
        if (s.colliders[k].live && checkColliderDef(&s.colliders[k].def, fn) != SW_OK)
            return fail(SW_ERROR_INVALID_SNAPSHOT, "%s: the snapshot's collider %zu: %s", fn, k + 1,
                        std::string(swGetLastError()).c_str());
    if (!w->restore(s, message))
        return fail(SW_ERROR_INVALID_SNAPSHOT, "%s: the snapshot is damaged: %s", fn, message.c_str());
    *outWorld = registry().add(std::move(w));
    return SW_OK;
}

}  // namespace

swResult swWorld_SaveToMemory(swWorldId world, void* buffer, uint64_t capacity, uint64_t* outSize) {
    const char* fn = "swWorld_SaveToMemory";
    return guarded(fn, [&]() -> swResult {
        SW_REQUIRE(outSize, fn);
        if (!buffer && capacity != 0) return fail(SW_ERROR_NULL_POINTER, "%s: buffer is NULL with capacity %llu", fn,
                                                  (unsigned long long)capacity);
        std::vector<uint8_t> bytes;
        SW_CHECK(saveSnapshot(world, bytes, fn));
        *outSize = bytes.size();
        if (!buffer) return SW_OK;
        if (capacity < bytes.size())
            return fail(SW_ERROR_CAPACITY, "%s: the snapshot takes %zu bytes, the buffer holds %llu", fn, bytes.size(),
                        (unsigned long long)capacity);
        std::memcpy(buffer, bytes.data(), bytes.size());
        return SW_OK;
    });
}

swResult swWorld_Save(swWorldId world, const char* path) {
    const char* fn = "swWorld_Save";
    return guarded(fn, [&]() -> swResult {
        SW_REQUIRE(path, fn);
        if (!*path) return fail(SW_ERROR_INVALID_ARGUMENT, "%s: path is empty", fn);
        std::vector<uint8_t> bytes;
        SW_CHECK(saveSnapshot(world, bytes, fn));
        // Written beside the file, then renamed over it: a failed save leaves any old file whole.
        const std::string temp = std::string(path) + ".partial";
        std::FILE* f = std::fopen(temp.c_str(), "wb");
        if (!f) return fail(SW_ERROR_IO, "%s: cannot write '%s': %s", fn, temp.c_str(), std::strerror(errno));
        const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
        const bool closed = std::fclose(f) == 0;
        if (!written || !closed) {
            const int e = errno;
            std::remove(temp.c_str());
            return fail(SW_ERROR_IO, "%s: writing '%s' failed: %s", fn, temp.c_str(), std::strerror(e));
        }
        if (std::rename(temp.c_str(), path) != 0) {
            const int e = errno;
            std::remove(temp.c_str());
            return fail(SW_ERROR_IO, "%s: cannot replace '%s': %s", fn, path, std::strerror(e));
        }
        return SW_OK;
    });
}

swLoadDef swDefaultLoadDef(void) {
    swLoadDef def;
    std::memset(&def, 0, sizeof def);
    def.structSize = sizeof(swLoadDef);
    def.backend = SW_BACKEND_AUTO;
    def.threadCount = 0;
    def.glContext = SW_GL_CONTEXT_OWN;
    def.glGetProcAddress = nullptr;
    return def;
}

swResult swLoadWorldFromMemory(const swLoadDef* def, const void* data, uint64_t size, swWorldId* outWorld) {
    const char* fn = "swLoadWorldFromMemory";
    return guarded(fn, [&]() -> swResult {
        SW_REQUIRE(outWorld, fn);
        *outWorld = swWorldId{0, 0};
        if (!data && size != 0) return fail(SW_ERROR_NULL_POINTER, "%s: data is NULL", fn);
        if (size > SIZE_MAX) return fail(SW_ERROR_OUT_OF_RANGE, "%s: size %llu is more than this machine addresses", fn,
                                         (unsigned long long)size);
        return loadSnapshot(def, static_cast<const uint8_t*>(data), size_t(size), outWorld, fn);
    });
}

swResult swLoadWorld(const swLoadDef* def, const char* path, swWorldId* outWorld) {
    const char* fn = "swLoadWorld";
    return guarded(fn, [&]() -> swResult {
        SW_REQUIRE(outWorld, fn);
        *outWorld = swWorldId{0, 0};
        SW_REQUIRE(path, fn);
        std::FILE* f = std::fopen(path, "rb");
        if (!f) return fail(SW_ERROR_IO, "%s: cannot open '%s': %s", fn, path, std::strerror(errno));
        std::vector<uint8_t> bytes;
        uint8_t chunk[1 << 16];
        size_t got = 0;
        try {
            while ((got = std::fread(chunk, 1, sizeof chunk, f)) > 0) bytes.insert(bytes.end(), chunk, chunk + got);
        } catch (...) {
            std::fclose(f);
            throw;
        }
        const bool failed = std::ferror(f) != 0;
        std::fclose(f);
        if (failed) return fail(SW_ERROR_IO, "%s: reading '%s' failed", fn, path);
        return loadSnapshot(def, bytes.data(), bytes.size(), outWorld, fn);
    });
}

swResult swWorld_GetEmitters(swWorldId world, swEmitterId* outIds, uint32_t capacity, uint32_t* outCount) {
    const char* fn = "swWorld_GetEmitters";
    SW_LOOKUP(w, world, fn);
    SW_REQUIRE(outCount, fn);
    if (!outIds && capacity != 0) return fail(SW_ERROR_NULL_POINTER, "%s: outIds is NULL with capacity %u", fn, capacity);
    uint32_t k = 0;
    w->forEachFaucet([&](sw::SlotId id) {
        if (k < capacity) outIds[k] = swEmitterId{id.index1(), id.generation, world};
        ++k;
    });
    *outCount = k;
    return SW_OK;
}

swResult swWorld_GetColliders(swWorldId world, swColliderId* outIds, uint32_t capacity, uint32_t* outCount) {
    const char* fn = "swWorld_GetColliders";
    SW_LOOKUP(w, world, fn);
    SW_REQUIRE(outCount, fn);
    if (!outIds && capacity != 0) return fail(SW_ERROR_NULL_POINTER, "%s: outIds is NULL with capacity %u", fn, capacity);
    uint32_t k = 0;
    w->forEachCollider([&](sw::SlotId id) {
        if (k < capacity) outIds[k] = swColliderId{id.index1(), id.generation, world};
        ++k;
    });
    *outCount = k;
    return SW_OK;
}

// ------------------------------------------------------------------ rendering

swRenderDef swDefaultRenderDef(void) {
    swRenderDef def;
    std::memset(&def, 0, sizeof def);
    def.structSize = sizeof(swRenderDef);
    def.autoCamera = 1;
    swWorldInfo unit{};
    unit.domainMin = {0.0f, 0.0f, 0.0f};
    unit.domainMax = {1.0f, 1.0f, 1.0f};
    def.camera = autoCameraOf(unit, 16.0f / 9.0f);
    def.lightDirection = {0.4f, 1.0f, 0.6f};
    def.background[0] = 0.60f;
    def.background[1] = 0.66f;
    def.background[2] = 0.72f;
    def.background[3] = 1.0f;
    def.layers = SW_RENDER_ALL;
    def.glGetProcAddress = nullptr;
    def.engineCamera = 0;
    for (int k = 0; k < 4; ++k) def.view[5 * k] = def.projection[5 * k] = 1.0f;  // identity
    def.depthConvention = SW_DEPTH_NEGATIVE_ONE_TO_ONE;
    def.sceneColourTexture = 0;
    def.linearOutput = 0;
    return def;
}

swResult swWorld_GetAutoCamera(swWorldId world, float aspect, swCamera* outCamera) {
    const char* fn = "swWorld_GetAutoCamera";
    SW_LOOKUP(w, world, fn);
    SW_REQUIRE(outCamera, fn);
    if (!finite(aspect)) return fail(SW_ERROR_NOT_FINITE, "%s: aspect is not finite", fn);
    if (!(aspect >= 1.0f / 64.0f && aspect <= 64.0f))
        return fail(SW_ERROR_OUT_OF_RANGE, "%s: aspect %g is outside [1/64, 64]", fn, double(aspect));
    *outCamera = autoCameraOf(w->info(), aspect);
    return SW_OK;
}

swResult swWorld_Render(swWorldId world, const swRenderDef* def, uint32_t width, uint32_t height) {
    const char* fn = "swWorld_Render";
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, world, fn);
        swRenderDef full;
        SW_CHECK(checkRender(*w, def, width, height, fn, &full));
        std::string message;
        const swResult r = w->render(full, width, height, nullptr, message);
        if (r != SW_OK) return fail(r, "%s: %s", fn, message.c_str());
        return SW_OK;
    });
}

swResult swWorld_RenderImage(swWorldId world, const swRenderDef* def, uint32_t width, uint32_t height, uint8_t* rgba) {
    const char* fn = "swWorld_RenderImage";
    return guarded(fn, [&]() -> swResult {
        SW_LOOKUP(w, world, fn);
        SW_REQUIRE(rgba, fn);
        swRenderDef full;
        SW_CHECK(checkRender(*w, def, width, height, fn, &full));
        std::string message;
        const swResult r = w->render(full, width, height, rgba, message);
        if (r != SW_OK) return fail(r, "%s: %s", fn, message.c_str());
        return SW_OK;
    });
}

}  // extern "C"
