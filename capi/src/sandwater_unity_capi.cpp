// The C ABI of worlds hosted by the Unity plugin (sandwater_unity.h): every argument's form is
// checked here, on the calling thread, before a command is queued; a call that fails queues nothing.
#include <sandwater/sandwater.h>
#include <sandwater/sandwater_unity.h>

#include <cmath>
#include <cstring>

#include "capi_internal.h"
#include "unity/unity_entry.h"
#include "unity/unity_plugin.h"

namespace {

using sw::capi::fail;
using sw::capi::guarded;
using sw::unity::Command;
using sw::unity::HostedWorld;
using sw::unity::UnityPlugin;

#define SWU_REQUIRE(ptr, fn) \
    if (!(ptr)) return fail(SW_ERROR_NULL_POINTER, "%s: %s is NULL", fn, #ptr)

#define SWU_STRUCT_SIZE(def, type, fn)                                                                 \
    if ((def)->structSize != sizeof(type))                                                             \
    return fail(SW_ERROR_INVALID_ARGUMENT, "%s: %s.structSize is %u, expected %u (use swDefault*)", fn, \
                #type, (def)->structSize, unsigned(sizeof(type)))

#define SWU_CHECK(expr)              \
    do {                             \
        const swResult r_ = (expr);  \
        if (r_ != SW_OK) return r_;  \
    } while (0)

swResult loaded(UnityPlugin*& out, const char* fn) {
    out = sw::unity::plugin();
    if (!out)
        return fail(SW_ERROR_BACKEND_UNAVAILABLE,
                    "%s: the Unity plugin is not loaded (UnityPluginLoad has not run, or UnityPluginUnload has)", fn);
    return SW_OK;
}

swResult lookup(swUnityWorldId id, std::shared_ptr<HostedWorld>& out, const char* fn) {
    UnityPlugin* p = nullptr;
    SWU_CHECK(loaded(p, fn));
    out = p->find(id);
    if (!out)
        return fail(SW_ERROR_STALE_ID, "%s: hosted world id {%u, %u} is null, destroyed or stale", fn, id.index1,
                    id.generation);
    return SW_OK;
}

// Queues a command unless the world can no longer run one (FAILED, LOST).
swResult enqueue(HostedWorld& h, Command&& c, const char* fn) {
    std::lock_guard<std::mutex> lock(h.mutex);
    if (h.status.state == SW_UNITY_WORLD_FAILED || h.status.state == SW_UNITY_WORLD_LOST)
        return fail(SW_ERROR_BACKEND_UNAVAILABLE, "%s: the hosted world cannot run commands: %s", fn, h.status.reason);
    h.queue.push_back(std::move(c));
    h.status.commandsQueued = uint32_t(h.queue.size());
    return SW_OK;
}

swResult faucetHandle(HostedWorld& h, uint32_t faucet, const char* fn) {
    std::lock_guard<std::mutex> lock(h.mutex);
    if (faucet == 0 || faucet > h.faucetAlive.size() || !h.faucetAlive[faucet - 1])
        return fail(SW_ERROR_STALE_ID, "%s: faucet %u of this hosted world is null or destroyed", fn, faucet);
    return SW_OK;
}

swResult colliderHandle(HostedWorld& h, uint32_t collider, const char* fn) {
    std::lock_guard<std::mutex> lock(h.mutex);
    if (collider == 0 || collider > h.colliderAlive.size() || !h.colliderAlive[collider - 1])
        return fail(SW_ERROR_STALE_ID, "%s: collider %u of this hosted world is null or destroyed", fn, collider);
    return SW_OK;
}

bool finite3(const swVec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

swResult addBox(swUnityWorldId world, const swBoxDef* def, Command::Kind kind, const char* fn) {
    return guarded(fn, [&]() -> swResult {
        std::shared_ptr<HostedWorld> h;
        SWU_CHECK(lookup(world, h, fn));
        SWU_REQUIRE(def, fn);
        SWU_STRUCT_SIZE(def, swBoxDef, fn);
        if (def->packing != SW_PACKING_RANDOM && def->packing != SW_PACKING_LATTICE)
            return fail(SW_ERROR_INVALID_ARGUMENT, "%s: packing %d is not SW_PACKING_RANDOM or SW_PACKING_LATTICE", fn,
                        int(def->packing));
        Command c;
        c.kind = kind;
        c.box = *def;
        return enqueue(*h, std::move(c), fn);
    });
}

}  // namespace

extern "C" {

swResult swUnity_GetPluginInfo(swUnityPluginInfo* outInfo) {
    const char* fn = "swUnity_GetPluginInfo";
    SWU_REQUIRE(outInfo, fn);
    UnityPlugin* p = nullptr;
    SWU_CHECK(loaded(p, fn));
    return guarded(fn, [&]() -> swResult {
        *outInfo = p->info();
        return SW_OK;
    });
}

swResult swUnity_CreateWorld(const swWorldDef* def, swUnityWorldId* outWorld) {
    const char* fn = "swUnity_CreateWorld";
    return guarded(fn, [&]() -> swResult {
        SWU_REQUIRE(outWorld, fn);
        *outWorld = swUnityWorldId{0, 0};
        UnityPlugin* p = nullptr;
        SWU_CHECK(loaded(p, fn));
        swWorldDef resolved;
        SWU_CHECK(sw::capi::validateWorldDef(def, resolved, fn));
        *outWorld = p->createWorld(resolved);
        return SW_OK;
    });
}

swResult swUnity_DestroyWorld(swUnityWorldId world) {
    const char* fn = "swUnity_DestroyWorld";
    UnityPlugin* p = nullptr;
    SWU_CHECK(loaded(p, fn));
    if (!p->release(world))
        return fail(SW_ERROR_STALE_ID, "%s: hosted world id {%u, %u} is null, destroyed or stale", fn, world.index1,
                    world.generation);
    return SW_OK;
}

int swUnity_IsValid(swUnityWorldId world) {
    UnityPlugin* p = sw::unity::plugin();
    return p && p->find(world) != nullptr;
}

swResult swUnity_GetStatus(swUnityWorldId world, swUnityWorldStatus* outStatus) {
    const char* fn = "swUnity_GetStatus";
    std::shared_ptr<HostedWorld> h;
    SWU_CHECK(lookup(world, h, fn));
    SWU_REQUIRE(outStatus, fn);
    std::lock_guard<std::mutex> lock(h->mutex);
    *outStatus = h->status;
    return SW_OK;
}

swResult swUnity_AddSandBox(swUnityWorldId world, const swBoxDef* def) {
    return addBox(world, def, Command::Kind::AddSandBox, "swUnity_AddSandBox");
}

swResult swUnity_AddWaterBox(swUnityWorldId world, const swBoxDef* def) {
    return addBox(world, def, Command::Kind::AddWaterBox, "swUnity_AddWaterBox");
}

swResult swUnity_AddParticles(swUnityWorldId world, const swParticlesDef* def) {
    const char* fn = "swUnity_AddParticles";
    return guarded(fn, [&]() -> swResult {
        std::shared_ptr<HostedWorld> h;
        SWU_CHECK(lookup(world, h, fn));
        SWU_REQUIRE(def, fn);
        SWU_STRUCT_SIZE(def, swParticlesDef, fn);
        if (def->phase != SW_PHASE_FLUID && def->phase != SW_PHASE_SAND)
            return fail(SW_ERROR_INVALID_ARGUMENT, "%s: phase %d is not SW_PHASE_FLUID or SW_PHASE_SAND", fn,
                        int(def->phase));
        if (def->count > (1u << 26))
            return fail(SW_ERROR_CAPACITY, "%s: count %u exceeds the largest world (2^26 particles)", fn, def->count);
        if (def->count > 0) SWU_REQUIRE(def->positions, fn);
        Command c;
        c.kind = Command::Kind::AddParticles;
        c.phase = def->phase;
        const size_t n = def->count;
        c.positions.assign(def->positions, def->positions + 3 * n);
        if (def->velocities) {
            c.hasVelocities = true;
            c.velocities.assign(def->velocities, def->velocities + 3 * n);
        }
        if (def->wetness) {
            c.hasWetness = true;
            c.wetness.assign(def->wetness, def->wetness + n);
        }
        return enqueue(*h, std::move(c), fn);
    });
}

swResult swUnity_CreateFaucet(swUnityWorldId world, const swFaucetDef* def, uint32_t* outFaucet) {
    const char* fn = "swUnity_CreateFaucet";
    return guarded(fn, [&]() -> swResult {
        std::shared_ptr<HostedWorld> h;
        SWU_CHECK(lookup(world, h, fn));
        SWU_REQUIRE(def, fn);
        SWU_REQUIRE(outFaucet, fn);
        SWU_STRUCT_SIZE(def, swFaucetDef, fn);
        std::lock_guard<std::mutex> lock(h->mutex);
        if (h->status.state == SW_UNITY_WORLD_FAILED || h->status.state == SW_UNITY_WORLD_LOST)
            return fail(SW_ERROR_BACKEND_UNAVAILABLE, "%s: the hosted world cannot run commands: %s", fn,
                        h->status.reason);
        Command c;
        c.kind = Command::Kind::CreateFaucet;
        c.faucet = *def;
        h->faucetAlive.push_back(true);
        c.handle = uint32_t(h->faucetAlive.size());
        h->queue.push_back(std::move(c));
        h->status.commandsQueued = uint32_t(h->queue.size());
        *outFaucet = uint32_t(h->faucetAlive.size());
        return SW_OK;
    });
}

swResult swUnity_SetFaucet(swUnityWorldId world, uint32_t faucet, const swFaucetDef* def) {
    const char* fn = "swUnity_SetFaucet";
    return guarded(fn, [&]() -> swResult {
        std::shared_ptr<HostedWorld> h;
        SWU_CHECK(lookup(world, h, fn));
        SWU_CHECK(faucetHandle(*h, faucet, fn));
        SWU_REQUIRE(def, fn);
        SWU_STRUCT_SIZE(def, swFaucetDef, fn);
        Command c;
        c.kind = Command::Kind::SetFaucet;
        c.handle = faucet;
        c.faucet = *def;
        return enqueue(*h, std::move(c), fn);
    });
}

swResult swUnity_DestroyFaucet(swUnityWorldId world, uint32_t faucet) {
    const char* fn = "swUnity_DestroyFaucet";
    return guarded(fn, [&]() -> swResult {
        std::shared_ptr<HostedWorld> h;
        SWU_CHECK(lookup(world, h, fn));
        SWU_CHECK(faucetHandle(*h, faucet, fn));
        Command c;
        c.kind = Command::Kind::DestroyFaucet;
        c.handle = faucet;
        SWU_CHECK(enqueue(*h, std::move(c), fn));
        std::lock_guard<std::mutex> lock(h->mutex);
        h->faucetAlive[faucet - 1] = false;
        return SW_OK;
    });
}

swResult swUnity_CreateCollider(swUnityWorldId world, const swColliderDef* def, uint32_t* outCollider) {
    const char* fn = "swUnity_CreateCollider";
    return guarded(fn, [&]() -> swResult {
        std::shared_ptr<HostedWorld> h;
        SWU_CHECK(lookup(world, h, fn));
        SWU_REQUIRE(def, fn);
        SWU_REQUIRE(outCollider, fn);
        SWU_STRUCT_SIZE(def, swColliderDef, fn);
        std::lock_guard<std::mutex> lock(h->mutex);
        if (h->status.state == SW_UNITY_WORLD_FAILED || h->status.state == SW_UNITY_WORLD_LOST)
            return fail(SW_ERROR_BACKEND_UNAVAILABLE, "%s: the hosted world cannot run commands: %s", fn,
                        h->status.reason);
        Command c;
        c.kind = Command::Kind::CreateCollider;
        c.collider = *def;
        h->colliderAlive.push_back(true);
        h->colliderKinematic.push_back(def->kinematic != 0);
        c.handle = uint32_t(h->colliderAlive.size());
        h->queue.push_back(std::move(c));
        h->status.commandsQueued = uint32_t(h->queue.size());
        *outCollider = uint32_t(h->colliderAlive.size());
        return SW_OK;
    });
}

swResult swUnity_SetColliderTransform(swUnityWorldId world, uint32_t collider, swVec3 position, swQuat rotation) {
    const char* fn = "swUnity_SetColliderTransform";
    return guarded(fn, [&]() -> swResult {
        std::shared_ptr<HostedWorld> h;
        SWU_CHECK(lookup(world, h, fn));
        SWU_CHECK(colliderHandle(*h, collider, fn));
        if (!finite3(position)) return fail(SW_ERROR_NOT_FINITE, "%s: position is not finite", fn);
        Command c;
        c.kind = Command::Kind::SetColliderTransform;
        c.handle = collider;
        c.position = position;
        c.rotation = rotation;
        return enqueue(*h, std::move(c), fn);
    });
}

swResult swUnity_SetColliderVelocity(swUnityWorldId world, uint32_t collider, swVec3 linearVelocity,
                                     swVec3 angularVelocity) {
    const char* fn = "swUnity_SetColliderVelocity";
    return guarded(fn, [&]() -> swResult {
        std::shared_ptr<HostedWorld> h;
        SWU_CHECK(lookup(world, h, fn));
        SWU_CHECK(colliderHandle(*h, collider, fn));
        {
            std::lock_guard<std::mutex> lock(h->mutex);
            if (!h->colliderKinematic[collider - 1])
                return fail(SW_ERROR_INVALID_ARGUMENT,
                            "%s: collider %u is static; create it with kinematic = 1 to move it", fn, collider);
        }
        Command c;
        c.kind = Command::Kind::SetColliderVelocity;
        c.handle = collider;
        c.linearVelocity = linearVelocity;
        c.angularVelocity = angularVelocity;
        return enqueue(*h, std::move(c), fn);
    });
}

swResult swUnity_DestroyCollider(swUnityWorldId world, uint32_t collider) {
    const char* fn = "swUnity_DestroyCollider";
    return guarded(fn, [&]() -> swResult {
        std::shared_ptr<HostedWorld> h;
        SWU_CHECK(lookup(world, h, fn));
        SWU_CHECK(colliderHandle(*h, collider, fn));
        Command c;
        c.kind = Command::Kind::DestroyCollider;
        c.handle = collider;
        SWU_CHECK(enqueue(*h, std::move(c), fn));
        std::lock_guard<std::mutex> lock(h->mutex);
        h->colliderAlive[collider - 1] = false;
        return SW_OK;
    });
}

swResult swUnity_SetParams(swUnityWorldId world, const swModelParams* params) {
    const char* fn = "swUnity_SetParams";
    return guarded(fn, [&]() -> swResult {
        std::shared_ptr<HostedWorld> h;
        SWU_CHECK(lookup(world, h, fn));
        SWU_REQUIRE(params, fn);
        SWU_STRUCT_SIZE(params, swModelParams, fn);
        Command c;
        c.kind = Command::Kind::SetParams;
        c.params = *params;
        return enqueue(*h, std::move(c), fn);
    });
}

swResult swUnity_SetReadback(swUnityWorldId world, uint32_t bufferMask) {
    const char* fn = "swUnity_SetReadback";
    std::shared_ptr<HostedWorld> h;
    SWU_CHECK(lookup(world, h, fn));
    const uint32_t valid = ((1u << SW_BUFFER_COUNT_) - 1u) & ~1u;  // bits 1 .. SW_BUFFER_COUNT_-1
    if (bufferMask & ~valid)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: mask 0x%x has bits that name no swBufferType (valid: 0x%x)", fn,
                    bufferMask, valid);
    std::lock_guard<std::mutex> lock(h->mutex);
    h->readbackMask = bufferMask;
    return SW_OK;
}

swResult swUnity_GetStats(swUnityWorldId world, swStats* outStats) {
    const char* fn = "swUnity_GetStats";
    std::shared_ptr<HostedWorld> h;
    SWU_CHECK(lookup(world, h, fn));
    SWU_REQUIRE(outStats, fn);
    std::lock_guard<std::mutex> lock(h->mutex);
    if (!h->haveSnapshot)
        return fail(SW_ERROR_NOT_READY, "%s: the render thread has not run this world yet (%s)", fn, h->status.reason);
    *outStats = h->stats;
    return SW_OK;
}

swResult swUnity_CopyBuffer(swUnityWorldId world, swBufferType type, void* destination, uint32_t capacity,
                            uint32_t* outCount) {
    const char* fn = "swUnity_CopyBuffer";
    std::shared_ptr<HostedWorld> h;
    SWU_CHECK(lookup(world, h, fn));
    SWU_REQUIRE(outCount, fn);
    if (type < SW_BUFFER_POSITIONS || type >= SW_BUFFER_COUNT_)
        return fail(SW_ERROR_INVALID_ARGUMENT, "%s: %d is not a swBufferType", fn, int(type));
    std::lock_guard<std::mutex> lock(h->mutex);
    if (!h->haveSnapshot)
        return fail(SW_ERROR_NOT_READY, "%s: the render thread has not run this world yet (%s)", fn, h->status.reason);
    if (!(h->snapshotMask & (1u << uint32_t(type))))
        return fail(SW_ERROR_NOT_MAPPED, "%s: buffer %d is not in the snapshot; ask for it with swUnity_SetReadback", fn,
                    int(type));
    *outCount = h->snapshotCount;
    if (!destination) return SW_OK;
    if (capacity < h->snapshotCount)
        return fail(SW_ERROR_CAPACITY, "%s: capacity %u is below the %u particles of the snapshot", fn, capacity,
                    h->snapshotCount);
    const std::vector<unsigned char>& src = h->snapshot[type];
    if (!src.empty()) std::memcpy(destination, src.data(), src.size());
    return SW_OK;
}

swResult swUnity_GetWorld(swUnityWorldId world, swWorldId* outWorld) {
    const char* fn = "swUnity_GetWorld";
    std::shared_ptr<HostedWorld> h;
    SWU_CHECK(lookup(world, h, fn));
    SWU_REQUIRE(outWorld, fn);
    std::lock_guard<std::mutex> lock(h->mutex);
    if (h->status.state != SW_UNITY_WORLD_READY)
        return fail(SW_ERROR_NOT_READY, "%s: the hosted world is not ready: %s", fn, h->status.reason);
    *outWorld = h->world;
    return SW_OK;
}

}  // extern "C"
