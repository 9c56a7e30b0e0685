// The backend interface. The core (World) owns the pass sequence of a substep and calls these
// passes in order; each backend implements every pass under the same name, so the cpu backend and
// the GLSL one can be read side by side. The core knows no backend; backend_factory picks one.
#pragma once

#include <sandwater/sandwater.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/sph_kernels.h"
#include "model/model.h"

namespace sw {

/// Bytes a particle of buffer `type` takes packed (read-backs, the Unity snapshot): positions,
/// velocities and angular velocities 3 floats, wetness and radius 1 float, ids 1 uint32, phase 1
/// byte; 0 for what is not a buffer type.
inline uint32_t packedBufferSize(uint32_t type) {
    switch (type) {
        case SW_BUFFER_POSITIONS:
        case SW_BUFFER_VELOCITIES:
        case SW_BUFFER_ANGULAR_VELOCITIES: return 12;
        case SW_BUFFER_WETNESS:
        case SW_BUFFER_RADIUS:
        case SW_BUFFER_IDS: return 4;
        case SW_BUFFER_PHASE: return 1;
        default: return 0;
    }
}

using Vec3 = Eigen::Vector3f;
using Quat = Eigen::Quaternionf;

/// Water is counted in integer units of 2^-24 wetness, so that transfers conserve it exactly
/// (plugin/model/units.glsl).
constexpr double kWaterUnit = 1.0 / double(SW_WATER_UNITS);
using model::fromWaterUnits;
using model::toWaterUnits;

/// One solid surface as the particles see it during a substep.
struct ColliderShape {
    swShape shape = SW_SHAPE_PLANE;
    Vec3 position = Vec3::Zero();
    Quat rotation = Quat::Identity();
    Vec3 halfExtents = Vec3::Zero();
    float radius = 0, halfHeight = 0;
    Vec3 linearVelocity = Vec3::Zero();   // zero for static colliders
    Vec3 angularVelocity = Vec3::Zero();
};

/// Everything a pass needs that is constant over one substep.
struct SimConstants {
    swModelParams p{};
    swModel model = SW_MODEL_PAPER;  // resolved: PAPER or STATIC
    float cellSize = 0;              // grid cell and neighbour reach: max(h, 2R + d_rupture)
    float R = 0, h = 0, dt = 0;
    float grainMass = 0, fluidMass = 0, grainVolume = 0, fluidRadius = 0;
    Vec3 gravity = Vec3::Zero(), domainMin = Vec3::Zero(), domainMax = Vec3::Zero();
    uint32_t gridDims[3] = {1, 1, 1};
    SphKernels kernels{1.0f};
    uint32_t colliderCount = 0;
    uint32_t maxContacts = 0;        // contact history slots per grain (static model), else 0
    /// All of the above as the model reads it (plugin/model/uniforms.h): what the backends read
    /// and the gl backend uploads. refreshUniforms() fills it whenever the world's constants
    /// change; beginSubstep() updates the two fields a substep changes.
    model::Uniforms u{};
    /// The live colliders in the model's layout (plugin/model/types.glsl), colliderCount of them.
    const model::Collider* modelColliders = nullptr;
    void refreshUniforms();
    void beginSubstep(float substepDt, const model::Collider* liveColliders, uint32_t count) {
        dt = u.dt = substepDt;
        colliderCount = u.colliderCount = count;
        modelColliders = liveColliders;
    }
};

/// A collider in the model's layout (plugin/model/types.glsl).
model::Collider toModelCollider(const ColliderShape& s);

/// Particles to append (host arrays).
struct NewParticles {
    std::vector<float> positions, velocities, wetness;  // 3n, 3n, n
    std::vector<uint8_t> phase;                          // n
    std::vector<uint32_t> ids;                           // n
    uint32_t size() const { return uint32_t(phase.size()); }
    void clear() { positions.clear(); velocities.clear(); wetness.clear(); phase.clear(); ids.clear(); }
};

/// Whole-world sums, read back once per step.
struct Reduction {
    uint32_t particles = 0, fluid = 0, sand = 0, dry = 0, wet = 0, overwet = 0;
    double waterTotal = 0, waterInSand = 0;
    float maxSpeed = 0;
    uint32_t wettestGrain = 0;  // the most water a grain holds, in water units
    uint32_t flags = 0;  // swFlags raised by passes (speed clamp)
    /// What the particles put on each collider since the last reduction, summed over the substeps:
    /// SW_LOAD_WORDS per collider in the substeps' order (force x, y, z, torque x, y, z about the
    /// collider's position), in units of 1 / SW_LOAD_UNITS N (N m). The accumulators are cleared.
    std::vector<int64_t> colliderLoads;

    /// Every field back to zero, colliderLoads emptied but keeping its capacity (reduce refills a
    /// reduction in place and must not allocate).
    void clear() {
        std::vector<int64_t> loads = std::move(colliderLoads);
        loads.clear();
        *this = Reduction{};
        colliderLoads = std::move(loads);
    }
};

/// One contact of a grain's history (static model), as a snapshot holds it: the partner key (the
/// partner's id, or SW_WALL_KEY + wall index) and the springs from this grain's side.
struct ContactRecord {
    uint32_t key = 0;
    float spring[3] = {0, 0, 0};  // tangential spring displacement, m
    float roll[3] = {0, 0, 0};    // rolling spring angle, rad
};

/// Everything a backend holds between steps, in its current particle order, in a form every
/// backend reads (a snapshot's particles: plugin/core/snapshot.h). Accelerations, densities, cells
/// and the like are recomputed by the next substep and are not here.
struct ParticleState {
    std::vector<float> position, velocity, omega;  // 3 per particle
    std::vector<float> radius;                     // 1 per particle
    std::vector<uint32_t> water, id;               // water in water units
    std::vector<uint8_t> phase;
    /// Static model: each grain's contact history from its own side, both sides of every pair
    /// (swapping the sides negates the springs exactly: static_contact.glsl). contactCount per
    /// particle (0 for fluid); the records end to end in particle order.
    std::vector<uint32_t> contactCount;
    std::vector<ContactRecord> contacts;
    /// The cpu backend's neighbour lists: whether the lists of its last rebuild still serve, their
    /// reach and skin, the substeps served, rebuilds since a skin was tried, and each particle's
    /// position at that rebuild (3 per particle). From these it rebuilds the same lists; a backend
    /// without lists between substeps saves listsValid false and ignores them.
    bool listsValid = false;
    float listReach = 0, listSkin = 0;
    uint32_t listLife = 0, sinceSkinTry = 0;
    std::vector<float> listFrom;
    /// How many of the particles (the first ones) the last rebuild listed; those after them came
    /// in since (an emitter's) and have no list of the rebuild. UINT32_MAX: all of them.
    uint32_t listGrid = UINT32_MAX;
    uint32_t size() const { return uint32_t(phase.size()); }
};

/// What a backend is created with.
struct BackendOptions {
    swBackend backend = SW_BACKEND_CPU;  // CPU or GL, never AUTO
    uint32_t capacity = 0, threadCount = 0;
    uint32_t maxContactsPerGrain = 0;    // 0 outside the static model
    swGLContext glContext = SW_GL_CONTEXT_OWN;
    swGLGetProcAddress glGetProcAddress = nullptr;
};

class Backend {
public:
    virtual ~Backend() = default;
    virtual const char* name() const = 0;
    /// gl: the GL_RENDERER string; cpu: "cpu, N threads".
    virtual std::string renderer() const = 0;
    virtual uint32_t count() const = 0;
    virtual uint32_t threadCount() const = 0;
    virtual uint64_t bytesAllocated() const = 0;
    virtual uint32_t bytesPerParticle() const = 0;

    virtual void append(const NewParticles& particles, const SimConstants& c) = 0;

    // The pass sequence of one substep, in this order (World::substep):
    virtual void buildGrid(const SimConstants& c) = 0;  // counting sort by cell, stable; reorder
    virtual void density(const SimConstants& c) = 0;    // fluid density and pressure
    virtual void forces(const SimConstants& c) = 0;     // SPH, DEM, coupling, walls -> acceleration
    virtual void absorb(const SimConstants& c) = 0;     // fluid water -> grains (count, gather, settle)
    virtual void spread(const SimConstants& c) = 0;     // overwet grains -> neighbours (count, gather, settle)
    virtual void integrate(const SimConstants& c) = 0;  // symplectic Euler, fluid boundaries, radius
    virtual void compact(const SimConstants& c) = 0;    // remove absorbed fluid, order kept

    /// Fills r (every field; its colliderLoads keep their capacity). Allocates nothing once
    /// reserveReduce has been called for at least this many particles and colliders, so that a
    /// call that has changed the world can still refresh its stats when memory runs out.
    virtual void reduce(const SimConstants& c, Reduction& r) = 0;
    virtual void reserveReduce(uint32_t /*particles*/, uint32_t /*colliders*/) {}
    /// Before a step of `substeps` changes anything (World::step): makes every allocation its
    /// substeps need that does not depend on how they go (the grid, the timer queries, the scan's
    /// levels), and what a rollback's loadState needs, so that a step that runs out of memory does
    /// so here, having changed nothing. Throws std::bad_alloc.
    virtual void prepareStep(const SimConstants& /*c*/, uint32_t /*substeps*/) {}
    /// Where a substep may still allocate after prepareStep (the cpu's neighbour lists and contact
    /// history grow with the contacts): keeps a copy of the state between steps and returns true;
    /// rollback then puts it back, bit for bit, allocating nothing (World::step, when a substep
    /// runs out of memory). Where no substep allocates after prepareStep: false, and no copy.
    /// checkpoint throws std::bad_alloc, having changed nothing.
    virtual bool checkpoint() { return false; }
    virtual void rollback(const SimConstants& /*c*/) noexcept {}
    /// The whole state between steps (ParticleState), for a snapshot. Reuses `out`'s storage.
    virtual void saveState(ParticleState& out) = 0;
    /// Replaces every particle with `state` (checked: plugin/core/world.cpp), as if the world
    /// had been stepped to it: the next substep continues bit for bit as the saved world's would on
    /// the same backend. A contact list longer than this backend keeps is cut, raising
    /// SW_FLAG_CONTACT_CAPACITY at the next reduce.
    virtual void loadState(const ParticleState& state, const SimConstants& c) = 0;
    /// Asynchronous read-back (swWorld_RequestReadback) into `slot` (0 or 1) of the buffers in `mask`
    /// (bits 1u << swBufferType): 1 copies queued without waiting, 0 not supported here (the world
    /// copies through map() at once: host memory), -1 out of memory (nothing queued).
    virtual int readbackStart(uint32_t /*slot*/, uint32_t /*mask*/) { return 0; }
    /// Whether a started read-back has landed in host reach; never waits.
    virtual bool readbackLanded(uint32_t /*slot*/) { return true; }
    /// One buffer of a landed read-back, packed (packedBufferSize(type) bytes a particle), into out.
    virtual void readbackTake(uint32_t /*slot*/, swBufferType /*type*/, std::vector<uint8_t>& /*out*/) {}
    /// Forgets a started read-back (taken, or its world going).
    virtual void readbackDrop(uint32_t /*slot*/) {}
    /// Host read view of a buffer; valid until unmap or the next change.
    virtual swBufferView map(swBufferType type) = 0;
    virtual void unmap(swBufferType type) = 0;
    /// GPU milliseconds of each pass (swPass order) since the last call, where the host's clock
    /// cannot see them (the gl backend's work runs asynchronously); false where it can.
    virtual bool passTimes(float* /*ms*/) { return false; }
    /// The native GL buffer of a particle array (gl backend); false where there is none.
    virtual bool glBuffer(swBufferType, swGLBufferView&) { return false; }

    /// Makes the backend's GL context current for a run of calls, saving what was current; calls
    /// nest, and the outermost unbind restores. False with `error` if the context cannot be bound.
    /// Every other method binds for itself as well; World::step binds once around its substeps.
    virtual bool bind(std::string* /*error*/) { return true; }
    virtual void unbind() {}
};

/// Creates the backend options.backend names (never AUTO here). Returns nullptr and fills `message`
/// if that backend is not available.
// On failure: null, the reason in message, and outOfMemory true where host memory ran out.
std::unique_ptr<Backend> createBackend(const BackendOptions& options, std::string& message, bool& outOfMemory);

/// What SW_BACKEND_AUTO means on this machine: GL on a hardware GPU, CPU where the only GL is a
/// software rasteriser or there is none. Probed once per process (a headless context is created
/// and destroyed; the calling thread's current context is put back). `why` (may be null) gets the
/// reason in a few words, starting with the backend: "cpu: the only OpenGL is llvmpipe (...), a
/// software rasteriser".
swBackend resolveAutoBackend(std::string* why);

}  // namespace sw
