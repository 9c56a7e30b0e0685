// A world: its fixed facts, parameters, emitters and colliders, and the substep sequence that drives
// a backend. Input is validated by the C ABI layer (capi/src) before it reaches here.
#pragma once

#include "core/backend.h"
#include "core/id_pool.h"
#include "core/world_renderer.h"
#include "model/constants.h"

#include <sandwater/sandwater.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace sw {

struct Snapshot;

/// A PCG32 generator: small, seedable, the same on every platform.
struct Pcg32 {
    uint64_t state = 0x853c49e6748fea9bULL, inc = 0xda3e39cb94b95bdbULL;
    void seed(uint64_t s, uint64_t seq) {
        state = 0; inc = (seq << 1u) | 1u; next(); state += s; next();
    }
    uint32_t next() {
        const uint64_t old = state;
        state = old * 6364136223846793005ULL + inc;
        const uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
        const uint32_t rot = uint32_t(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }
    float uniform() { return float(next() >> 8) * (1.0f / 16777216.0f); }  // [0, 1)
};

// A faucet of a world (World::createFaucet). The ABI layer changes one only through its setters,
// after checking the values.
struct Faucet {
    void setEnabled(bool enabled) { def.enabled = enabled ? 1 : 0; }
    void setPose(const swVec3& position, const swVec3& direction) {
        def.position = position;
        def.direction = direction;
    }
    void setFlow(float speed, float rate) {
        def.speed = speed;
        def.rate = rate;
    }

    swFaucetDef def{};
    double pending = 0;  // in [0, 1): the share of the next particle owed (World::emit)
    uint64_t emitted = 0;
    uint32_t cursor = 0;  // next site in `order`
    std::vector<uint32_t> order;  // shuffled lattice sites over the nozzle disc
    std::vector<float> siteU, siteV;
    Pcg32 rng;
};

// A collider of a world (World::createCollider). The ABI layer changes one only through its
// setters, after checking the values; each rebuilds the shape from the def.
struct Collider {
    void setTransform(const swVec3& position, const swQuat& rotation);
    void setVelocity(const swVec3& linearVelocity, const swVec3& angularVelocity);  // kinematic ones

    swColliderDef def{};
    ColliderShape shape;
    // What the particles put on it, averaged over the last step (zero before its first step): the
    // force in N and the torque about its position in N m.
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
};

class World {
public:
    /// Calls on one world must not overlap (a world is not thread-safe): the ABI layer holds this
    /// guard for the length of each call. enterCall takes it for the call named `fn` (a string
    /// literal) or, if a call on another thread holds it, returns false with that call's name.
    bool enterCall(const char* fn, const char** other) {
        const char* expected = nullptr;
        if (call_.compare_exchange_strong(expected, fn, std::memory_order_acquire)) return true;
        *other = expected;
        return false;
    }
    void leaveCall() { call_.store(nullptr, std::memory_order_release); }

    /// The most water any grain holds now (as of the last step or add), in water units.
    uint32_t wettestGrainUnits() const { return reduction_.wettestGrain; }

    /// def is valid (checked by the ABI layer). On failure returns null with code and message.
    static std::unique_ptr<World> create(const swWorldDef& def, swResult& code, std::string& message);

    const swWorldInfo& info() const { return info_; }
    swWorldInfo currentInfo() const;  // info() with the memory figures of now
    const swModelParams& params() const { return constants_.p; }
    void setParams(const swModelParams& p);

    uint32_t count() const { return backend_->count(); }
    uint32_t capacity() const { return info_.maxParticles; }
    // Particle ids are given out once each, from 0, and stay below the walls' contact keys (a grain
    // keys its contact history by its partner's id or SW_WALL_KEY + wall): kIdLimit ids in all, a
    // world's lifetime (2000 particles a second for 24 days). Adds past them are refused, emitters
    // stop (SW_FLAG_PARTICLE_CAPACITY) and a snapshot whose next id is past them does not load.
    static constexpr uint32_t kIdLimit = SW_WALL_KEY;
    uint32_t idsLeft() const { return kIdLimit - nextId_; }

    /// Lattice sites of a box (spacing 2R for sand, R for water).
    static uint32_t latticeCount(const Vec3& lo, const Vec3& hi, float spacing, uint32_t dims[3]);
    uint32_t addBox(swPhase phase, const swBoxDef& def);
    uint32_t addParticles(const swParticlesDef& def);

    // Emitters and colliders are addressed by slot index (0-based) and generation (id_pool.h);
    // a lookup gives null for a destroyed or stale one. Destroy only a live slot.
    SlotId createFaucet(const swFaucetDef& def);
    Faucet* faucet(uint32_t slot, uint32_t generation) { return faucets_.find(slot, generation); }
    void destroyFaucet(uint32_t slot) { faucets_.release(slot); }
    SlotId createCollider(const swColliderDef& def);
    Collider* collider(uint32_t slot, uint32_t generation) { return colliders_.find(slot, generation); }
    void destroyCollider(uint32_t slot) { colliders_.release(slot); }
    /// f(SlotId) for each live faucet (collider), in slot order.
    template <class F>
    void forEachFaucet(F&& f) const { faucets_.forEachLive([&](SlotId id, const Faucet&) { f(id); }); }
    template <class F>
    void forEachCollider(F&& f) const { colliders_.forEachLive([&](SlotId id, const Collider&) { f(id); }); }

    /// Substep length from the CFL, viscosity and contact-duration rules, and the colliders' speeds.
    float stableSubstep() const;
    /// False with `message` when the backend cannot run here (gl: its context cannot be bound).
    bool step(float dt, uint32_t substeps, std::string& message);

    swStats stats() const;
    void clearFlags() { flags_ = 0; }

    /// The whole world as a snapshot (core/snapshot.h). Changes nothing.
    void save(Snapshot& out);
    /// Puts a snapshot's state into this world, just created (World::create) from the snapshot's
    /// def: its counters, faucets, colliders and particles. Checks every value that the def's and
    /// the ABI layer's checks do not cover (the ABI layer checks each faucet's and collider's def);
    /// on failure returns false with the reason, and the world must be discarded.
    bool restore(const Snapshot& s, std::string& message);

    /// Host read views of the particle arrays. While any is mapped the ABI layer refuses to step or
    /// change the world; it maps a buffer only when unmapped, and unmaps only a mapped one.
    swBufferView map(swBufferType type) {
        const swBufferView view = backend_->map(type);
        mappedMask_ |= 1u << uint32_t(type);
        return view;
    }
    void unmap(swBufferType type) {
        backend_->unmap(type);
        mappedMask_ &= ~(1u << uint32_t(type));
    }
    bool isMapped(swBufferType type) const { return (mappedMask_ >> uint32_t(type)) & 1u; }
    bool anyMapped() const { return mappedMask_ != 0; }
    bool glBuffer(swBufferType type, swGLBufferView& out) { return backend_->glBuffer(type, out); }

    /// Asynchronous read-back (swWorld_RequestReadback and the two after it): mask is valid and no
    /// buffer is mapped. SW_ERROR_NOT_READY with two in flight; SW_ERROR_OUT_OF_MEMORY.
    swResult requestReadback(uint32_t mask);
    /// True if the oldest in flight landed and is now the current read-back. Never waits.
    bool pollReadback();
    swReadbackInfo readbackInfo() const;
    /// The current read-back's buffer `type`, packed; null if it does not hold it.
    const std::vector<uint8_t>* readback(swBufferType type) const {
        return (current_.mask >> uint32_t(type)) & 1u ? &current_.data[type] : nullptr;
    }

    /// Draws the world (swWorld_Render with rgba null, swWorld_RenderImage otherwise); the renderer is
    /// made on the first call. def is valid. Changes nothing in the world.
    swResult render(const swRenderDef& def, uint32_t width, uint32_t height, uint8_t* rgba, std::string& message);
    // What the renderer reads.
    Backend& backend() { return *backend_; }
    std::vector<ColliderShape> colliderShapes() const;  // the live colliders, in slot order
    swGLContext glContextMode() const { return glContext_; }  // gl backend: whose context
    swGLGetProcAddress glGetProcAddress() const { return glGetProcAddress_; }

private:
    World() = default;
    void substep(float dt);
    void moveKinematicColliders(float dt);
    void gatherColliders(float dt);  // modelColliders_ from the live colliders; the substep's constants
    void configureFaucet(Faucet& f);  // lays out the nozzle lattice and its shuffled order
    void layOutSites(Faucet& f) const;  // the nozzle lattice alone
    void emit(float dt);
    void refreshReduction();
    void appendParticles(NewParticles& batch);
    bool capSpeeds(NewParticles& batch) const;

    swWorldInfo info_{};
    SimConstants constants_{};
    std::unique_ptr<Backend> backend_;
    IdPool<Faucet> faucets_;
    IdPool<Collider> colliders_;
    std::vector<model::Collider> modelColliders_;  // the live colliders in the model's layout, in slot order
    uint64_t seed_ = 0;
    // The def's choices that info_ does not keep, for a snapshot.
    swBackend backendRequested_ = SW_BACKEND_AUTO;
    uint32_t threadsRequested_ = 0, maxContactsPerGrain_ = 0;
    uint32_t nextId_ = 0;
    uint32_t sandBoxes_ = 0;  // random packings made so far: each box's stream of the world's seed
    uint32_t flags_ = 0;
    uint32_t mappedMask_ = 0;  // bit per swBufferType mapped now
    Reduction reduction_{};
    double time_ = 0, waterEmitted_ = 0, waterAdded_ = 0;
    uint64_t substepsTotal_ = 0;
    uint32_t lastSubsteps_ = 0;
    float lastStepMs_ = 0;
    float passMs_[SW_PASS_COUNT] = {};
    std::atomic<const char*> call_{nullptr};  // the ABI call running on this world, if any
    // Read-backs: two slots in flight (oldest first by seq), and the current, landed one.
    struct Readback {
        bool busy = false, async = false;
        uint64_t seq = 0;
        uint32_t mask = 0, count = 0;
        double time = 0;
        std::vector<uint8_t> data[SW_BUFFER_COUNT_];
    };
    Readback inFlight_[2], current_;
    uint64_t readbackSeq_ = 0, readbacksLanded_ = 0;
    NewParticles emitBatch_;
    // A faucet's state as emit advances it, committed once the particles are in (World::emit).
    struct FaucetState {
        Faucet* faucet;
        double pending;
        uint64_t emitted;
        uint32_t cursor;
        Pcg32 rng;
    };
    std::vector<FaucetState> emitting_;
    // What a step puts back if it runs out of memory part-way (World::step): the world's counters
    // and stats, each faucet's stream, each kinematic collider's pose and every collider's load as
    // they were; the backend keeps its own copy of the particles where its substeps may allocate
    // (Backend::checkpoint). Kept between steps for its storage: taking it allocates only where the
    // world has grown, and putting it back allocates nothing.
    struct ColliderUndo {
        Collider* collider;
        swColliderDef def;
        ColliderShape shape;
        Vec3 force, torque;
    };
    struct StepUndo {
        double time = 0, waterEmitted = 0;
        uint64_t substepsTotal = 0;
        uint32_t lastSubsteps = 0, flags = 0, nextId = 0;
        float lastStepMs = 0;
        float passMs[SW_PASS_COUNT] = {};
        std::vector<FaucetState> faucets;
        std::vector<ColliderUndo> colliders;
        Reduction reduction;
        bool particlesSaved = false;
    };
    StepUndo undo_;
    void checkpoint();         // throws std::bad_alloc, having changed nothing
    void rollback() noexcept;  // the world as at the checkpoint
    swGLContext glContext_ = SW_GL_CONTEXT_OWN;
    swGLGetProcAddress glGetProcAddress_ = nullptr;
    // Declared after backend_, so destroyed before it: it frees GL objects in the backend's context.
    std::unique_ptr<WorldRenderer> renderer_;
};

}  // namespace sw
