// swGetStructLayout and friends: every public struct's size and field offsets as compiled, for
// bindings to check their own declarations against. The tables are checked at compile time to
// cover each struct: fields in order, no gap before a field as large as its alignment, and no
// tail beyond the struct's alignment, so a field left out of a table does not build.
#include <sandwater/sandwater.h>
#include <sandwater/sandwater_unity.h>

#include <cstddef>
#include <cstring>

#include "capi_internal.h"

namespace {

struct Field {
    const char* name;
    size_t offset, size, align;
};

struct StructLayout {
    const char* name;
    size_t size, align;
    const Field* fields;
    size_t count;
};

#define SW_FIELD(S, f) Field{#f, offsetof(S, f), sizeof(S::f), alignof(decltype(S::f))}

constexpr Field kVec3[] = {SW_FIELD(swVec3, x), SW_FIELD(swVec3, y), SW_FIELD(swVec3, z)};
constexpr Field kQuat[] = {SW_FIELD(swQuat, x), SW_FIELD(swQuat, y), SW_FIELD(swQuat, z), SW_FIELD(swQuat, w)};
constexpr Field kWorldId[] = {SW_FIELD(swWorldId, index1), SW_FIELD(swWorldId, generation)};
constexpr Field kEmitterId[] = {SW_FIELD(swEmitterId, index1), SW_FIELD(swEmitterId, generation),
                                SW_FIELD(swEmitterId, world)};
constexpr Field kColliderId[] = {SW_FIELD(swColliderId, index1), SW_FIELD(swColliderId, generation),
                                 SW_FIELD(swColliderId, world)};
constexpr Field kModelParams[] = {
    SW_FIELD(swModelParams, structSize), SW_FIELD(swModelParams, k_s), SW_FIELD(swModelParams, k_d),
    SW_FIELD(swModelParams, k_t), SW_FIELD(swModelParams, v_t_reg), SW_FIELD(swModelParams, k_bridge),
    SW_FIELD(swModelParams, grain_density), SW_FIELD(swModelParams, k_r), SW_FIELD(swModelParams, k_p),
    SW_FIELD(swModelParams, w_threshold), SW_FIELD(swModelParams, w_max), SW_FIELD(swModelParams, w_f),
    SW_FIELD(swModelParams, w_fluid), SW_FIELD(swModelParams, mu), SW_FIELD(swModelParams, rho0),
    SW_FIELD(swModelParams, k), SW_FIELD(swModelParams, p_g), SW_FIELD(swModelParams, tension),
    SW_FIELD(swModelParams, max_speed), SW_FIELD(swModelParams, cfl), SW_FIELD(swModelParams, k_st),
    SW_FIELD(swModelParams, mu_s), SW_FIELD(swModelParams, mu_r), SW_FIELD(swModelParams, k_c),
    SW_FIELD(swModelParams, w_c), SW_FIELD(swModelParams, d_rupture), SW_FIELD(swModelParams, lubrication)};
constexpr Field kParamInfo[] = {SW_FIELD(swParamInfo, name), SW_FIELD(swParamInfo, unit),
                                SW_FIELD(swParamInfo, description), SW_FIELD(swParamInfo, minValue),
                                SW_FIELD(swParamInfo, maxValue)};
constexpr Field kWorldDef[] = {
    SW_FIELD(swWorldDef, structSize), SW_FIELD(swWorldDef, backend), SW_FIELD(swWorldDef, model),
    SW_FIELD(swWorldDef, particleRadius), SW_FIELD(swWorldDef, domainMin), SW_FIELD(swWorldDef, domainMax),
    SW_FIELD(swWorldDef, gravity), SW_FIELD(swWorldDef, maxParticles), SW_FIELD(swWorldDef, threadCount),
    SW_FIELD(swWorldDef, maxContactsPerGrain), SW_FIELD(swWorldDef, seed), SW_FIELD(swWorldDef, params),
    SW_FIELD(swWorldDef, glContext), SW_FIELD(swWorldDef, glGetProcAddress)};
constexpr Field kLoadDef[] = {
    SW_FIELD(swLoadDef, structSize), SW_FIELD(swLoadDef, backend), SW_FIELD(swLoadDef, threadCount),
    SW_FIELD(swLoadDef, glContext), SW_FIELD(swLoadDef, glGetProcAddress)};
constexpr Field kWorldInfo[] = {
    SW_FIELD(swWorldInfo, structSize), SW_FIELD(swWorldInfo, backend), SW_FIELD(swWorldInfo, model),
    SW_FIELD(swWorldInfo, particleRadius), SW_FIELD(swWorldInfo, h), SW_FIELD(swWorldInfo, grainMass),
    SW_FIELD(swWorldInfo, fluidMass), SW_FIELD(swWorldInfo, grainVolume), SW_FIELD(swWorldInfo, domainMin),
    SW_FIELD(swWorldInfo, domainMax), SW_FIELD(swWorldInfo, gravity), SW_FIELD(swWorldInfo, maxParticles),
    SW_FIELD(swWorldInfo, threadCount), SW_FIELD(swWorldInfo, gridCells), SW_FIELD(swWorldInfo, bytesAllocated),
    SW_FIELD(swWorldInfo, bytesPerParticle), SW_FIELD(swWorldInfo, backendName), SW_FIELD(swWorldInfo, renderer)};
constexpr Field kBoxDef[] = {SW_FIELD(swBoxDef, structSize), SW_FIELD(swBoxDef, lo), SW_FIELD(swBoxDef, hi),
                             SW_FIELD(swBoxDef, velocity), SW_FIELD(swBoxDef, wetness),
                             SW_FIELD(swBoxDef, packing)};
constexpr Field kParticlesDef[] = {SW_FIELD(swParticlesDef, structSize), SW_FIELD(swParticlesDef, phase),
                                   SW_FIELD(swParticlesDef, count), SW_FIELD(swParticlesDef, positions),
                                   SW_FIELD(swParticlesDef, velocities), SW_FIELD(swParticlesDef, wetness)};
constexpr Field kFaucetDef[] = {SW_FIELD(swFaucetDef, structSize), SW_FIELD(swFaucetDef, position),
                                SW_FIELD(swFaucetDef, direction), SW_FIELD(swFaucetDef, speed),
                                SW_FIELD(swFaucetDef, radius), SW_FIELD(swFaucetDef, rate),
                                SW_FIELD(swFaucetDef, enabled)};
constexpr Field kColliderDef[] = {
    SW_FIELD(swColliderDef, structSize), SW_FIELD(swColliderDef, shape), SW_FIELD(swColliderDef, position),
    SW_FIELD(swColliderDef, rotation), SW_FIELD(swColliderDef, halfExtents), SW_FIELD(swColliderDef, radius),
    SW_FIELD(swColliderDef, halfHeight), SW_FIELD(swColliderDef, kinematic), SW_FIELD(swColliderDef, linearVelocity),
    SW_FIELD(swColliderDef, angularVelocity)};
constexpr Field kBufferView[] = {SW_FIELD(swBufferView, data), SW_FIELD(swBufferView, count),
                                 SW_FIELD(swBufferView, stride)};
constexpr Field kGLBufferView[] = {SW_FIELD(swGLBufferView, name), SW_FIELD(swGLBufferView, offset),
                                   SW_FIELD(swGLBufferView, count), SW_FIELD(swGLBufferView, stride)};
constexpr Field kStats[] = {
    SW_FIELD(swStats, structSize), SW_FIELD(swStats, particleCount), SW_FIELD(swStats, fluidCount),
    SW_FIELD(swStats, sandCount), SW_FIELD(swStats, dryCount), SW_FIELD(swStats, wetCount),
    SW_FIELD(swStats, overwetCount), SW_FIELD(swStats, waterTotal), SW_FIELD(swStats, waterInSand),
    SW_FIELD(swStats, waterEmitted), SW_FIELD(swStats, waterAdded), SW_FIELD(swStats, time),
    SW_FIELD(swStats, substepsTotal), SW_FIELD(swStats, lastSubsteps), SW_FIELD(swStats, substepDt),
    SW_FIELD(swStats, maxSpeed), SW_FIELD(swStats, flags), SW_FIELD(swStats, lastStepMs), SW_FIELD(swStats, passMs),
    SW_FIELD(swStats, backend), SW_FIELD(swStats, renderer)};
constexpr Field kCamera[] = {SW_FIELD(swCamera, eye), SW_FIELD(swCamera, target), SW_FIELD(swCamera, up),
                             SW_FIELD(swCamera, fovYDegrees)};
constexpr Field kRenderDef[] = {SW_FIELD(swRenderDef, structSize), SW_FIELD(swRenderDef, autoCamera),
                                SW_FIELD(swRenderDef, camera), SW_FIELD(swRenderDef, lightDirection),
                                SW_FIELD(swRenderDef, background), SW_FIELD(swRenderDef, layers),
                                SW_FIELD(swRenderDef, glGetProcAddress), SW_FIELD(swRenderDef, engineCamera),
                                SW_FIELD(swRenderDef, view), SW_FIELD(swRenderDef, projection),
                                SW_FIELD(swRenderDef, depthConvention), SW_FIELD(swRenderDef, sceneColourTexture),
                                SW_FIELD(swRenderDef, linearOutput)};
constexpr Field kReadbackInfo[] = {SW_FIELD(swReadbackInfo, structSize), SW_FIELD(swReadbackInfo, bufferMask),
                                   SW_FIELD(swReadbackInfo, particleCount), SW_FIELD(swReadbackInfo, inFlight),
                                   SW_FIELD(swReadbackInfo, time), SW_FIELD(swReadbackInfo, landed)};
// sandwater_unity.h
constexpr Field kUnityWorldId[] = {SW_FIELD(swUnityWorldId, index1), SW_FIELD(swUnityWorldId, generation)};
constexpr Field kUnityStepData[] = {SW_FIELD(swUnityStepData, structSize), SW_FIELD(swUnityStepData, world),
                                    SW_FIELD(swUnityStepData, dt), SW_FIELD(swUnityStepData, substeps)};
constexpr Field kUnityCamera[] = {SW_FIELD(swUnityCamera, eye), SW_FIELD(swUnityCamera, target),
                                  SW_FIELD(swUnityCamera, up), SW_FIELD(swUnityCamera, fovYDegrees)};
constexpr Field kUnityDrawData[] = {SW_FIELD(swUnityDrawData, structSize), SW_FIELD(swUnityDrawData, world),
                                    SW_FIELD(swUnityDrawData, autoCamera), SW_FIELD(swUnityDrawData, camera),
                                    SW_FIELD(swUnityDrawData, width), SW_FIELD(swUnityDrawData, height),
                                    SW_FIELD(swUnityDrawData, engineCamera), SW_FIELD(swUnityDrawData, view),
                                    SW_FIELD(swUnityDrawData, projection), SW_FIELD(swUnityDrawData, depthConvention),
                                    SW_FIELD(swUnityDrawData, sceneColourTexture),
                                    SW_FIELD(swUnityDrawData, linearOutput)};
constexpr Field kUnityWorldStatus[] = {
    SW_FIELD(swUnityWorldStatus, structSize), SW_FIELD(swUnityWorldStatus, state),
    SW_FIELD(swUnityWorldStatus, backend), SW_FIELD(swUnityWorldStatus, commandsQueued),
    SW_FIELD(swUnityWorldStatus, commandsRun), SW_FIELD(swUnityWorldStatus, commandsFailed),
    SW_FIELD(swUnityWorldStatus, steps), SW_FIELD(swUnityWorldStatus, stepsFailed),
    SW_FIELD(swUnityWorldStatus, draws), SW_FIELD(swUnityWorldStatus, drawsFailed),
    SW_FIELD(swUnityWorldStatus, lastError), SW_FIELD(swUnityWorldStatus, lastDrawResult),
    SW_FIELD(swUnityWorldStatus, lastErrorMessage), SW_FIELD(swUnityWorldStatus, lastDrawMessage),
    SW_FIELD(swUnityWorldStatus, reason)};
constexpr Field kUnityPluginInfo[] = {
    SW_FIELD(swUnityPluginInfo, structSize), SW_FIELD(swUnityPluginInfo, loaded),
    SW_FIELD(swUnityPluginInfo, deviceReady), SW_FIELD(swUnityPluginInfo, unityRenderer),
    SW_FIELD(swUnityPluginInfo, glStatus), SW_FIELD(swUnityPluginInfo, deviceEvents),
    SW_FIELD(swUnityPluginInfo, worldCount), SW_FIELD(swUnityPluginInfo, eventsHandled),
    SW_FIELD(swUnityPluginInfo, eventsUnknown), SW_FIELD(swUnityPluginInfo, eventsRejected),
    SW_FIELD(swUnityPluginInfo, eventsIgnored), SW_FIELD(swUnityPluginInfo, glRenderer),
    SW_FIELD(swUnityPluginInfo, lastEventError)};

#define SW_STRUCT(S, table) StructLayout{#S, sizeof(S), alignof(S), table, sizeof(table) / sizeof(table[0])}

constexpr StructLayout kStructs[] = {
    SW_STRUCT(swVec3, kVec3), SW_STRUCT(swQuat, kQuat), SW_STRUCT(swWorldId, kWorldId),
    SW_STRUCT(swEmitterId, kEmitterId), SW_STRUCT(swColliderId, kColliderId),
    SW_STRUCT(swModelParams, kModelParams), SW_STRUCT(swParamInfo, kParamInfo), SW_STRUCT(swWorldDef, kWorldDef),
    SW_STRUCT(swLoadDef, kLoadDef),
    SW_STRUCT(swWorldInfo, kWorldInfo), SW_STRUCT(swBoxDef, kBoxDef), SW_STRUCT(swParticlesDef, kParticlesDef),
    SW_STRUCT(swFaucetDef, kFaucetDef), SW_STRUCT(swColliderDef, kColliderDef), SW_STRUCT(swBufferView, kBufferView),
    SW_STRUCT(swGLBufferView, kGLBufferView), SW_STRUCT(swStats, kStats), SW_STRUCT(swCamera, kCamera),
    SW_STRUCT(swRenderDef, kRenderDef), SW_STRUCT(swReadbackInfo, kReadbackInfo),
    SW_STRUCT(swUnityWorldId, kUnityWorldId), SW_STRUCT(swUnityStepData, kUnityStepData),
    SW_STRUCT(swUnityCamera, kUnityCamera), SW_STRUCT(swUnityDrawData, kUnityDrawData),
    SW_STRUCT(swUnityWorldStatus, kUnityWorldStatus), SW_STRUCT(swUnityPluginInfo, kUnityPluginInfo)};

// A table covers its struct: fields in increasing order without overlap, a gap before each field
// smaller than that field's alignment (else a field is missing there), and a tail smaller than the
// struct's alignment.
constexpr bool covers(const StructLayout& s) {
    size_t end = 0;
    for (size_t i = 0; i < s.count; ++i) {
        const Field& f = s.fields[i];
        if (f.offset < end || f.offset - end >= f.align) return false;
        end = f.offset + f.size;
    }
    return end <= s.size && s.size - end < s.align;
}

constexpr bool allCovered() {
    for (const StructLayout& s : kStructs)
        if (!covers(s)) return false;
    return true;
}
static_assert(allCovered(), "a struct layout table misses or misorders a field of its public struct");

const StructLayout* findStruct(const char* name) {
    if (!name) return nullptr;
    for (const StructLayout& s : kStructs)
        if (std::strcmp(s.name, name) == 0) return &s;
    return nullptr;
}

}  // namespace

using sw::capi::fail;

extern "C" {

swResult swGetStructLayout(const char* structName, uint32_t* outSize) {
    const char* fn = "swGetStructLayout";
    if (!structName) return fail(SW_ERROR_NULL_POINTER, "%s: structName is NULL", fn);
    if (!outSize) return fail(SW_ERROR_NULL_POINTER, "%s: outSize is NULL", fn);
    const StructLayout* s = findStruct(structName);
    if (!s) return fail(SW_ERROR_UNKNOWN_NAME, "%s: no public struct is named '%s'", fn, structName);
    *outSize = uint32_t(s->size);
    return SW_OK;
}

swResult swGetFieldOffset(const char* structName, const char* fieldName, uint32_t* outOffset) {
    const char* fn = "swGetFieldOffset";
    if (!structName) return fail(SW_ERROR_NULL_POINTER, "%s: structName is NULL", fn);
    if (!fieldName) return fail(SW_ERROR_NULL_POINTER, "%s: fieldName is NULL", fn);
    if (!outOffset) return fail(SW_ERROR_NULL_POINTER, "%s: outOffset is NULL", fn);
    const StructLayout* s = findStruct(structName);
    if (!s) return fail(SW_ERROR_UNKNOWN_NAME, "%s: no public struct is named '%s'", fn, structName);
    for (size_t i = 0; i < s->count; ++i)
        if (std::strcmp(s->fields[i].name, fieldName) == 0) {
            *outOffset = uint32_t(s->fields[i].offset);
            return SW_OK;
        }
    return fail(SW_ERROR_UNKNOWN_NAME, "%s: %s has no field '%s'", fn, structName, fieldName);
}

const char* swGetStructName(uint32_t index) {
    return index < sizeof(kStructs) / sizeof(kStructs[0]) ? kStructs[index].name : nullptr;
}

const char* swGetFieldName(const char* structName, uint32_t index) {
    const StructLayout* s = findStruct(structName);
    return s && index < s->count ? s->fields[index].name : nullptr;
}

}  // extern "C"
