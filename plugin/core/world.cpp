#include "core/world.h"

#include "core/packing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace sw {
namespace {

Vec3 toVec(const swVec3& v) { return Vec3(v.x, v.y, v.z); }

using Clock = std::chrono::steady_clock;
float msSince(Clock::time_point t0) {
    return std::chrono::duration<float, std::milli>(Clock::now() - t0).count();
}

}  // namespace

std::unique_ptr<World> World::create(const swWorldDef& def, swResult& code, std::string& message) {
    std::unique_ptr<World> w(new World());
    const float R = def.particleRadius;
    SimConstants& c = w->constants_;
    c.R = R;
    c.h = 2.0f * R;
    c.fluidRadius = 0.5f * R;
    c.gravity = toVec(def.gravity);
    c.domainMin = toVec(def.domainMin);
    c.domainMax = toVec(def.domainMax);
    c.kernels = SphKernels(c.h);
    c.model = def.model == SW_MODEL_DEFAULT ? SW_MODEL_STATIC : def.model;
    // Contact history slots exist only in the static model.
    c.maxContacts = c.model == SW_MODEL_STATIC ? def.maxContactsPerGrain : 0u;
    w->setParams(def.params);

    const bool byAuto = def.backend == SW_BACKEND_AUTO;
    std::string autoWhy;  // "cpu: ..." or "gl: ...", from the once-per-process probe
    swBackend backend = byAuto ? resolveAutoBackend(&autoWhy) : def.backend;
    const uint32_t contactSlots = c.maxContacts;
    BackendOptions options;
    options.backend = backend;
    options.capacity = def.maxParticles;
    options.threadCount = def.threadCount;
    options.maxContactsPerGrain = contactSlots;
    options.glContext = def.glContext;
    options.glGetProcAddress = def.glGetProcAddress;
    bool outOfMemory = false;
    w->backend_ = createBackend(options, message, outOfMemory);
    if (!w->backend_ && byAuto && backend == SW_BACKEND_GL) {
        // auto does not fail where cpu works: a gl backend that cannot start here (GPU memory, a
        // shader the driver refuses) gives way to cpu, and the renderer string says why.
        autoWhy = "cpu: the gl backend failed: " + message;
        backend = options.backend = SW_BACKEND_CPU;
        message.clear();
        w->backend_ = createBackend(options, message, outOfMemory);
    }
    if (!w->backend_) {
        code = outOfMemory ? SW_ERROR_OUT_OF_MEMORY : SW_ERROR_BACKEND_UNAVAILABLE;
        return nullptr;
    }
    w->seed_ = def.seed;
    w->backendRequested_ = def.backend;
    w->threadsRequested_ = def.threadCount;
    w->maxContactsPerGrain_ = def.maxContactsPerGrain;
    w->glContext_ = def.glContext;
    w->glGetProcAddress_ = def.glGetProcAddress;

    swWorldInfo& info = w->info_;
    info.structSize = sizeof(swWorldInfo);
    info.backend = backend;
    info.model = c.model;
    info.particleRadius = R;
    info.h = c.h;
    info.domainMin = def.domainMin;
    info.domainMax = def.domainMax;
    info.gravity = def.gravity;
    info.maxParticles = def.maxParticles;
    info.threadCount = w->backend_->threadCount();
    std::snprintf(info.backendName, sizeof info.backendName, "%s", w->backend_->name());
    std::string renderer = w->backend_->renderer();
    // On cpu by auto, the reason follows: "cpu, 2 threads (auto: the only OpenGL is llvmpipe ...)".
    if (byAuto && backend == SW_BACKEND_CPU && autoWhy.rfind("cpu: ", 0) == 0)
        renderer += " (auto: " + autoWhy.substr(5) + ")";
    if (renderer.size() >= sizeof info.renderer)  // cut whole, marked, and the parenthesis closed
        renderer = renderer.substr(0, sizeof info.renderer - 5) + (byAuto ? "...)" : "...");
    std::snprintf(info.renderer, sizeof info.renderer, "%s", renderer.c_str());
    // The stats' read-backs for a full world, so that refreshing them never runs out of memory
    // after a call has changed the world (colliders reserve theirs as they come).
    w->backend_->reserveReduce(def.maxParticles, 0);
    w->refreshReduction();
    code = SW_OK;
    return w;
}

void World::setParams(const swModelParams& p) {
    SimConstants& c = constants_;
    c.p = p;
    const float R = c.R;
    c.grainVolume = float(4.0 / 3.0 * 3.14159265358979323846 * double(R) * R * R);
    c.grainMass = p.grain_density * c.grainVolume;
    c.fluidMass = p.rho0 * R * R * R;
    info_.grainMass = c.grainMass;
    info_.fluidMass = c.fluidMass;
    info_.grainVolume = c.grainVolume;
    // One grid serves SPH (reach h) and, in the static model, liquid bridges out to d_rupture.
    c.cellSize = c.model == SW_MODEL_STATIC ? std::max(c.h, 2.0f * R + p.d_rupture) : c.h;
    for (int a = 0; a < 3; ++a) {
        c.gridDims[a] = std::max<uint32_t>(1, uint32_t(std::ceil((c.domainMax[a] - c.domainMin[a]) / c.cellSize)));
        info_.gridCells[a] = c.gridDims[a];
    }
    c.refreshUniforms();
}

swWorldInfo World::currentInfo() const {
    swWorldInfo info = info_;
    info.bytesAllocated = backend_->bytesAllocated();
    info.bytesPerParticle = backend_->bytesPerParticle();
    return info;
}

float World::stableSubstep() const {
    const SimConstants& c = constants_;
    const swModelParams& p = c.p;
    // SPH: CFL with the speed of sound sqrt(k) plus the speed cap; viscous diffusion limit.
    float dt = p.cfl * c.h / (std::sqrt(p.k) + p.max_speed);
    if (p.mu > 0.0f) dt = std::min(dt, 0.125f * c.h * c.h * p.rho0 / p.mu);
    // DEM: at least 8 substeps per contact duration pi sqrt(m*/k_s), m* the pair's reduced mass.
    // Symplectic Euler's restitution then depends on where in a substep a contact begins (0.546 to
    // 0.637 at the defaults) but is right on average over that phase (0.595 against 0.600; at ten
    // substeps 0.597): DemCollision...AtTheDefaults. Eight instead of ten: 41 substeps a 1/60 s
    // frame instead of 51 at R = 1 cm, where the SPH limit above allows 40.
    const float reduced = 0.5f * c.grainMass;
    dt = std::min(dt, 0.125f * kPi * std::sqrt(reduced / p.k_s));
    // Explicit damping stays stable (with margin 2) under the strongest damper: wet damper + bridge.
    const float damping = p.k_d * (1.0f + 2.0f * p.w_max) + p.k_bridge * std::max(0.0f, p.w_f);
    if (damping > 0.0f) dt = std::min(dt, reduced / damping);
    // Fluid-grain viscous coupling on a fluid particle with about 8 grain neighbours.
    const float coupling = 8.0f * p.mu * (c.R * c.R * c.R) * c.grainVolume * 0.5f * c.kernels.viscLaplacian(0.0f);
    if (coupling > 0.0f) dt = std::min(dt, 0.5f * c.fluidMass / coupling);
    // Colliders: in one substep a solid's surface moves, relative to a particle (at most max_speed),
    // by no more than its thinnest half-size (at least R / 2), so a particle that passed the surface
    // is still on the side it came in by and integrate's projection puts it back out there. A
    // plane's half-space has no other side. A static collider at the defaults never decides it.
    colliders_.forEachLive([&](SlotId, const Collider& col) {
        const ColliderShape& s = col.shape;
        float thin = 0, extent = 0;
        switch (s.shape) {
            case SW_SHAPE_BOX: thin = s.halfExtents.minCoeff(); extent = s.halfExtents.norm(); break;
            case SW_SHAPE_SPHERE: thin = s.radius; extent = s.radius; break;
            case SW_SHAPE_CAPSULE: thin = s.radius; extent = s.radius + s.halfHeight; break;
            default: return;
        }
        const float speed = s.linearVelocity.norm() + s.angularVelocity.norm() * extent + p.max_speed;
        dt = std::min(dt, std::max(thin, 0.5f * c.R) / speed);
    });
    return dt;
}

uint32_t World::latticeCount(const Vec3& lo, const Vec3& hi, float spacing, uint32_t dims[3]) {
    uint64_t total = 1;
    for (int a = 0; a < 3; ++a) {
        const double n = std::floor(double(hi[a] - lo[a]) / spacing + 0.5 + 1e-4);
        dims[a] = n > 0 ? uint32_t(std::min(n, 4294967295.0)) : 0u;
        total *= dims[a];
    }
    return total > 0xFFFFFFFFull ? 0xFFFFFFFFu : uint32_t(total);
}

void World::appendParticles(NewParticles& batch) {
    if (batch.size() == 0) return;
    backend_->append(batch, constants_);
    batch.clear();
}

// The speed cap holds from the first moment (as integrate and emit hold it): a velocity past
// max_speed comes in at max_speed, its direction kept (worked out in double: the square of a
// float past 1.8e19 is no float). True if any was capped.
bool World::capSpeeds(NewParticles& batch) const {
    const double cap = constants_.p.max_speed;
    bool capped = false;
    for (size_t i = 0; i < batch.size(); ++i) {
        float* v = &batch.velocities[3 * i];
        const double speed = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
        if (!(speed > cap)) continue;
        for (int a = 0; a < 3; ++a) v[a] = float(double(v[a]) * (cap / speed));
        capped = true;
    }
    return capped;
}

// Adding particles changes nothing until the backend has taken them (it may run out of memory):
// the ids, the water added and the box count are committed after.
uint32_t World::addBox(swPhase phase, const swBoxDef& def) {
    const float spacing = phase == SW_PHASE_SAND ? 2.0f * constants_.R : constants_.R;
    const Vec3 lo = toVec(def.lo), hi = toVec(def.hi);
    uint32_t dims[3];
    const uint32_t n = latticeCount(lo, hi, spacing, dims);
    const float water = phase == SW_PHASE_SAND ? def.wetness : constants_.p.w_fluid;
    NewParticles batch;
    batch.positions.reserve(3 * size_t(n));
    const bool random = phase == SW_PHASE_SAND && def.packing == SW_PACKING_RANDOM;
    if (random) {
        // Each box its own stream of the world's seed, in the order the boxes were added.
        Pcg32 rng;
        rng.seed(seed_, 0x6a09e667f3bcc909ULL + sandBoxes_);
        const float from[3] = {lo.x(), lo.y(), lo.z()};
        randomPacking(from, dims, constants_.R, rng, batch.positions);
    }
    uint32_t id = nextId_;
    double added = 0.0;
    for (uint32_t k = 0; k < dims[2]; ++k)
        for (uint32_t j = 0; j < dims[1]; ++j)
            for (uint32_t i = 0; i < dims[0]; ++i) {
                if (!random) {
                    batch.positions.push_back(lo.x() + (float(i) + 0.5f) * spacing);
                    batch.positions.push_back(lo.y() + (float(j) + 0.5f) * spacing);
                    batch.positions.push_back(lo.z() + (float(k) + 0.5f) * spacing);
                }
                batch.velocities.push_back(def.velocity.x);
                batch.velocities.push_back(def.velocity.y);
                batch.velocities.push_back(def.velocity.z);
                batch.wetness.push_back(water);
                batch.phase.push_back(uint8_t(phase));
                batch.ids.push_back(id++);
                added += toWaterUnits(water) * kWaterUnit;
            }
    const bool capped = capSpeeds(batch);
    appendParticles(batch);
    nextId_ = id;
    waterAdded_ += added;
    if (random) ++sandBoxes_;
    if (capped) flags_ |= SW_FLAG_SPEED_CLAMPED;
    refreshReduction();
    return n;
}

uint32_t World::addParticles(const swParticlesDef& def) {
    NewParticles batch;
    const uint32_t n = def.count;
    batch.positions.assign(def.positions, def.positions + 3 * size_t(n));
    if (def.velocities) batch.velocities.assign(def.velocities, def.velocities + 3 * size_t(n));
    else batch.velocities.assign(3 * size_t(n), 0.0f);
    const float fallback = def.phase == SW_PHASE_FLUID ? constants_.p.w_fluid : 0.0f;
    if (def.wetness) batch.wetness.assign(def.wetness, def.wetness + n);
    else batch.wetness.assign(n, fallback);
    batch.phase.assign(n, uint8_t(def.phase));
    batch.ids.resize(n);
    double added = 0.0;
    for (uint32_t i = 0; i < n; ++i) {
        batch.ids[i] = nextId_ + i;
        added += toWaterUnits(batch.wetness[i]) * kWaterUnit;
    }
    const bool capped = capSpeeds(batch);
    appendParticles(batch);
    nextId_ += n;
    waterAdded_ += added;
    if (capped) flags_ |= SW_FLAG_SPEED_CLAMPED;
    refreshReduction();
    return n;
}

// ------------------------------------------------------------------ emitters

void World::configureFaucet(Faucet& f) {
    layOutSites(f);
    f.order.resize(f.siteU.size());
    for (uint32_t i = 0; i < f.order.size(); ++i) f.order[i] = i;
    for (uint32_t i = uint32_t(f.order.size()); i > 1; --i) std::swap(f.order[i - 1], f.order[f.rng.next() % i]);
    f.cursor = 0;
}

void World::layOutSites(Faucet& f) const {
    const float R = constants_.R;
    const int reach = int(std::floor(f.def.radius / R + 1e-4f));
    f.siteU.clear();
    f.siteV.clear();
    for (int b = -reach; b <= reach; ++b)
        for (int a = -reach; a <= reach; ++a)
            if (float(a * a + b * b) * R * R <= f.def.radius * f.def.radius * (1.0f + 1e-4f)) {
                f.siteU.push_back(float(a) * R);
                f.siteV.push_back(float(b) * R);
            }
}

SlotId World::createFaucet(const swFaucetDef& def) {
    const SlotId id = faucets_.acquire(Faucet{});
    Faucet& f = *faucets_.find(id.slot, id.generation);
    f.def = def;
    f.def.enabled = def.enabled ? 1 : 0;
    // The jitter's stream follows the faucet's slot and generation.
    f.rng.seed(seed_, 0x9e3779b97f4a7c15ULL + id.slot * 2654435761ULL + id.generation);
    configureFaucet(f);
    return id;
}

// A faucet pours in continuous time, independent of how a step is cut into substeps. Particle k of
// a faucet leaves the nozzle when the accumulated count rate * t reaches k + 1 (kept in double, so
// a second at 2000/s is 2000 particles whether it is one substep or three thousand). emit(dt) runs at
// the end of a substep of length dt, and puts each particle emitted during it (emission time t_e in
// (0, dt]) where it would be after flying the rest of the substep, tau = dt - t_e, from the nozzle
// under gravity alone: x = x0 + v0 tau + g tau^2 / 2, v = v0 + g tau. Particle k takes lattice site
// order[k % sites] (the nozzle disc's sites in a seeded shuffled order), so one site is reused every
// `sites` particles, that is every sites / rate seconds, speed * sites / rate apart along the stream:
// at most sites * speed / R particles per second keep that spacing at R or more. A faucet asked for
// more pours at that bound and raises SW_FLAG_EMITTER_SATURATED.
// Nothing of it is committed (the faucets' counts, jitter streams and sites, the ids, the water
// emitted, the flags) until the backend has taken the particles.
void World::emit(float dt) {
    emitBatch_.clear();  // what a failed emit left
    emitting_.clear();
    uint32_t flags = 0, id = nextId_;
    double water = 0.0;
    const float R = constants_.R;
    const uint32_t cap = info_.maxParticles;
    const Vec3 g = constants_.gravity;
    const float maxSpeed = constants_.p.max_speed;
    faucets_.forEachLive([&](SlotId, Faucet& live) {
        if (!live.def.enabled || live.siteU.empty()) return;
        emitting_.push_back(FaucetState{&live, live.pending, live.emitted, live.cursor, live.rng});
        FaucetState& f = emitting_.back();
        Vec3 dir = toVec(live.def.direction).normalized();
        const Vec3 helper = std::abs(dir.y()) < 0.9f ? Vec3::UnitY() : Vec3::UnitX();
        const Vec3 u = dir.cross(helper).normalized();
        const Vec3 v = dir.cross(u);
        const Vec3 origin = toVec(live.def.position);
        const uint32_t sites = uint32_t(live.siteU.size());
        const double bound = double(sites) * double(live.def.speed) / double(R);
        double rate = double(live.def.rate);
        if (rate > bound * (1.0 + 1e-6)) {  // more than the lattice carries at this speed
            flags |= SW_FLAG_EMITTER_SATURATED;
            rate = bound;
        }
        if (!(rate > 0.0)) return;
        const double before = f.pending;  // in [0, 1): the share of the next particle already owed
        f.pending += rate * double(dt);
        const double whole = std::floor(f.pending);
        f.pending -= whole;
        uint64_t n = uint64_t(whole);
        const uint32_t room = std::min(cap - std::min(cap, backend_->count() + emitBatch_.size()), kIdLimit - id);
        if (n > room) {  // no room in the world, or no ids left
            n = room;
            flags |= SW_FLAG_PARTICLE_CAPACITY;
        }
        const Vec3 v0 = dir * live.def.speed;
        for (uint64_t k = 0; k < n; ++k) {
            // Emitted at t_e = (k + 1 - before) / rate into the substep; flown tau = dt - t_e.
            const double te = std::min(double(dt), (double(k) + 1.0 - before) / rate);
            const float tau = float(std::max(0.0, double(dt) - te));
            const uint32_t site = live.order[f.cursor];
            f.cursor = (f.cursor + 1) % sites;
            const float ju = (f.rng.uniform() - 0.5f) * 0.1f * R;
            const float jv = (f.rng.uniform() - 0.5f) * 0.1f * R;
            Vec3 x = origin + u * (live.siteU[site] + ju) + v * (live.siteV[site] + jv) + v0 * tau + g * (0.5f * tau * tau);
            for (int a = 0; a < 3; ++a)
                x[a] = std::clamp(x[a], constants_.domainMin[a] + constants_.fluidRadius,
                                  constants_.domainMax[a] - constants_.fluidRadius);
            Vec3 vel = v0 + g * tau;
            const float speed = vel.norm();
            if (speed > maxSpeed) {  // as integrate would: the cap holds for every particle
                vel *= maxSpeed / speed;
                flags |= SW_FLAG_SPEED_CLAMPED;
            }
            for (int a = 0; a < 3; ++a) {
                emitBatch_.positions.push_back(x[a]);
                emitBatch_.velocities.push_back(vel[a]);
            }
            emitBatch_.wetness.push_back(constants_.p.w_fluid);
            emitBatch_.phase.push_back(uint8_t(SW_PHASE_FLUID));
            emitBatch_.ids.push_back(id++);
            water += toWaterUnits(constants_.p.w_fluid) * kWaterUnit;
            ++f.emitted;
        }
    });
    appendParticles(emitBatch_);
    for (const FaucetState& f : emitting_) {
        f.faucet->pending = f.pending;
        f.faucet->emitted = f.emitted;
        f.faucet->cursor = f.cursor;
        f.faucet->rng = f.rng;
    }
    nextId_ = id;
    waterEmitted_ += water;
    flags_ |= flags;
}

// ------------------------------------------------------------------ colliders

namespace {

// q at unit length. Any finite non-zero q: where its squared length is no float (a component past
// 1.8e19, or all below 1e-19) the length is taken in double, where float's normalized() would give
// zero or leave q as it is.
Quat unitQuat(const Quat& q) {
    const float n2 = q.squaredNorm();
    if (std::isfinite(n2) && n2 > 1e-30f) return q.normalized();
    const double x = q.x(), y = q.y(), z = q.z(), w = q.w(), n = std::sqrt(x * x + y * y + z * z + w * w);
    if (!(n > 0.0) || !std::isfinite(n)) return Quat::Identity();
    return Quat(float(w / n), float(x / n), float(y / n), float(z / n));
}

ColliderShape shapeFromDef(const swColliderDef& def) {
    ColliderShape s;
    s.shape = def.shape;
    s.position = toVec(def.position);
    s.rotation = unitQuat(Quat(def.rotation.w, def.rotation.x, def.rotation.y, def.rotation.z));
    s.halfExtents = toVec(def.halfExtents);
    s.radius = def.radius;
    s.halfHeight = def.halfHeight;
    if (def.kinematic) {
        s.linearVelocity = toVec(def.linearVelocity);
        s.angularVelocity = toVec(def.angularVelocity);
    }
    return s;
}

}  // namespace

void Collider::setTransform(const swVec3& position, const swQuat& rotation) {
    def.position = position;
    def.rotation = rotation;
    shape = shapeFromDef(def);
}

void Collider::setVelocity(const swVec3& linearVelocity, const swVec3& angularVelocity) {
    def.linearVelocity = linearVelocity;
    def.angularVelocity = angularVelocity;
    shape = shapeFromDef(def);
}

SlotId World::createCollider(const swColliderDef& def) {
    const uint32_t colliders = colliders_.liveCount() + 1;
    reduction_.colliderLoads.reserve(size_t(colliders) * SW_LOAD_WORDS);
    backend_->reserveReduce(info_.maxParticles, colliders);
    Collider c;
    c.def = def;
    c.def.kinematic = def.kinematic ? 1 : 0;
    c.shape = shapeFromDef(def);
    return colliders_.acquire(std::move(c));
}

std::vector<ColliderShape> World::colliderShapes() const {
    std::vector<ColliderShape> shapes;
    colliders_.forEachLive([&](SlotId, const Collider& c) { shapes.push_back(c.shape); });
    return shapes;
}

// ------------------------------------------------------------------ rendering

swResult World::render(const swRenderDef& def, uint32_t width, uint32_t height, uint8_t* rgba, std::string& message) {
    if (!renderer_) {
        renderer_ = createWorldRenderer(*this, message);
        if (!renderer_) return SW_ERROR_BACKEND_UNAVAILABLE;
    }
    return renderer_->render(def, width, height, rgba, message);
}

// ------------------------------------------------------------------ stepping

bool World::step(float dt, uint32_t substeps, std::string& message) {
    const auto t0 = Clock::now();
    // gl: one context switch for the whole step; without the context nothing can run.
    if (!backend_->bind(&message)) return false;
    const uint32_t n = substeps ? substeps : std::max<uint32_t>(1, uint32_t(std::ceil(dt / stableSubstep() - 1e-4f)));
    const float sub = dt / float(n);
    // Allocate first, commit after: what the substeps need, and the copy that a step which runs
    // out of memory part-way puts back. Out of memory here has changed nothing.
    try {
        backend_->prepareStep(constants_, n);
        checkpoint();
    } catch (...) {
        backend_->unbind();
        throw;
    }
    std::fill(passMs_, passMs_ + SW_PASS_COUNT, 0.0f);
    bool stepped = false;
    try {
        for (uint32_t i = 0; i < n; ++i) substep(sub);
        stepped = true;
        time_ += double(dt);
        lastSubsteps_ = n;
        refreshReduction();
        // The colliders' loads: the sums over the substeps, over their count, is the mean force.
        const double scale = 1.0 / (double(SW_LOAD_UNITS) * double(n));
        uint32_t k = 0;
        colliders_.forEachLive([&](SlotId, Collider& col) {
            double v[SW_LOAD_WORDS] = {};
            for (uint32_t a = 0; a < SW_LOAD_WORDS; ++a) {
                const size_t word = size_t(k) * SW_LOAD_WORDS + a;
                if (word < reduction_.colliderLoads.size()) v[a] = double(reduction_.colliderLoads[word]) * scale;
            }
            col.force = Vec3(float(v[0]), float(v[1]), float(v[2]));
            col.torque = Vec3(float(v[3]), float(v[4]), float(v[5]));
            ++k;
        });
    } catch (...) {
        // Out of memory part-way (nothing else throws here): the world as before the step, bit
        // for bit (tests/capi/out_of_memory_test.cpp fails every allocation site a step reaches).
        if (undo_.particlesSaved) {
            rollback();
        } else if (!stepped) {
            // Not reached by any allocation (such a backend's substeps allocate nothing after
            // prepareStep); were it reached, the world would stand after the substeps that
            // completed, consistent, every unit of water accounted for, its time and stats saying so.
            const uint64_t done = substepsTotal_ - undo_.substepsTotal;
            time_ += double(sub) * double(done);
            lastSubsteps_ = uint32_t(done);
            try {
                refreshReduction();
            } catch (...) {  // the stats of the last good reduction stand
            }
        }
        backend_->unbind();
        throw;
    }
    float gpuMs[SW_PASS_COUNT];
    if (backend_->passTimes(gpuMs))  // the GPU's own clock; emit stays the host's (it is host work)
        for (uint32_t p = SW_PASS_BUILD_GRID; p < SW_PASS_COUNT; ++p) passMs_[p] = gpuMs[p];
    backend_->unbind();
    lastStepMs_ = msSince(t0);
    return true;
}

void World::checkpoint() {
    StepUndo& u = undo_;
    u.time = time_;
    u.waterEmitted = waterEmitted_;
    u.substepsTotal = substepsTotal_;
    u.lastSubsteps = lastSubsteps_;
    u.flags = flags_;
    u.nextId = nextId_;
    u.lastStepMs = lastStepMs_;
    std::copy(passMs_, passMs_ + SW_PASS_COUNT, u.passMs);
    u.faucets.clear();
    faucets_.forEachLive([&](SlotId, Faucet& f) { u.faucets.push_back(FaucetState{&f, f.pending, f.emitted, f.cursor, f.rng}); });
    u.colliders.clear();
    colliders_.forEachLive([&](SlotId, Collider& c) { u.colliders.push_back(ColliderUndo{&c, c.def, c.shape, c.force, c.torque}); });
    u.reduction = reduction_;
    u.particlesSaved = backend_->checkpoint();
}

void World::rollback() noexcept {
    StepUndo& u = undo_;
    time_ = u.time;
    waterEmitted_ = u.waterEmitted;
    substepsTotal_ = u.substepsTotal;
    lastSubsteps_ = u.lastSubsteps;
    flags_ = u.flags;
    nextId_ = u.nextId;
    lastStepMs_ = u.lastStepMs;
    std::copy(u.passMs, u.passMs + SW_PASS_COUNT, passMs_);
    for (const FaucetState& f : u.faucets) {
        f.faucet->pending = f.pending;
        f.faucet->emitted = f.emitted;
        f.faucet->cursor = f.cursor;
        f.faucet->rng = f.rng;
    }
    for (const ColliderUndo& c : u.colliders) {
        c.collider->def = c.def;
        c.collider->shape = c.shape;
        c.collider->force = c.force;
        c.collider->torque = c.torque;
    }
    std::swap(reduction_, u.reduction);
    // The particles, and with them the backend's flags and the colliders' load sums since the
    // last reduction (zero: the reduction cleared them).
    backend_->rollback(constants_);
}

void World::gatherColliders(float dt) {
    modelColliders_.clear();
    colliders_.forEachLive([&](SlotId, const Collider& col) { modelColliders_.push_back(toModelCollider(col.shape)); });
    constants_.beginSubstep(dt, modelColliders_.data(), uint32_t(modelColliders_.size()));
}

void World::substep(float dt) {
    SimConstants& c = constants_;
    gatherColliders(dt);

    auto t = Clock::now();
    auto lap = [&](swPass pass) {
        const auto now = Clock::now();
        passMs_[pass] += std::chrono::duration<float, std::milli>(now - t).count();
        t = now;
    };
    backend_->buildGrid(c);   lap(SW_PASS_BUILD_GRID);
    backend_->density(c);     lap(SW_PASS_DENSITY);
    backend_->forces(c);      lap(SW_PASS_FORCES);
    backend_->absorb(c);      lap(SW_PASS_ABSORB);
    backend_->spread(c);      lap(SW_PASS_SPREAD);
    // Kinematic colliders move to where they stand at the substep's end before integrate, which
    // projects particles out of them there: the next substep's forces see no centre inside.
    moveKinematicColliders(dt);
    gatherColliders(dt);
    backend_->integrate(c);   lap(SW_PASS_INTEGRATE);
    backend_->compact(c);     lap(SW_PASS_COMPACT);
    ++substepsTotal_;  // the substep has happened; what it pours may still run out of memory
    // Emitters last: what they pour during this substep is placed where it is at its end.
    emit(dt);                 lap(SW_PASS_EMIT);
}

void World::moveKinematicColliders(float dt) {
    colliders_.forEachLive([&](SlotId, Collider& col) {
        if (!col.def.kinematic) return;
        ColliderShape& s = col.shape;
        s.position += s.linearVelocity * dt;
        const Eigen::Vector3f wdt = s.angularVelocity * (0.5f * dt);
        const Quat spin(0.0f, wdt.x(), wdt.y(), wdt.z());
        Quat q = s.rotation;
        q.coeffs() += (spin * s.rotation).coeffs();
        s.rotation = unitQuat(q);
        col.def.position = {s.position.x(), s.position.y(), s.position.z()};
        col.def.rotation = {s.rotation.x(), s.rotation.y(), s.rotation.z(), s.rotation.w()};
    });
}

void World::refreshReduction() {
    backend_->reduce(constants_, reduction_);
    flags_ |= reduction_.flags;
}

swStats World::stats() const {
    swStats s{};
    s.structSize = sizeof(swStats);
    s.particleCount = reduction_.particles;
    s.fluidCount = reduction_.fluid;
    s.sandCount = reduction_.sand;
    s.dryCount = reduction_.dry;
    s.wetCount = reduction_.wet;
    s.overwetCount = reduction_.overwet;
    s.waterTotal = reduction_.waterTotal;
    s.waterInSand = reduction_.waterInSand;
    s.waterEmitted = waterEmitted_;
    s.waterAdded = waterAdded_;
    s.time = time_;
    s.substepsTotal = substepsTotal_;
    s.lastSubsteps = lastSubsteps_;
    s.substepDt = stableSubstep();
    s.maxSpeed = reduction_.maxSpeed;
    s.flags = flags_;
    s.lastStepMs = lastStepMs_;
    std::memcpy(s.passMs, passMs_, sizeof passMs_);
    s.backend = info_.backend;
    std::memcpy(s.renderer, info_.renderer, sizeof s.renderer);
    return s;
}

// ------------------------------------------------------------------ read-backs

swResult World::requestReadback(uint32_t mask) {
    Readback* slot = !inFlight_[0].busy ? &inFlight_[0] : !inFlight_[1].busy ? &inFlight_[1] : nullptr;
    if (!slot) return SW_ERROR_NOT_READY;
    const uint32_t index = uint32_t(slot - inFlight_);
    const int started = backend_->readbackStart(index, mask);
    if (started < 0) return SW_ERROR_OUT_OF_MEMORY;
    slot->async = started > 0;
    slot->mask = mask;
    slot->count = backend_->count();
    slot->time = time_;
    slot->seq = ++readbackSeq_;
    if (!slot->async) {  // host memory: copy now, packed
        for (uint32_t type = SW_BUFFER_POSITIONS; type < SW_BUFFER_COUNT_; ++type) {
            if (!((mask >> type) & 1u)) continue;
            const uint32_t size = packedBufferSize(type);
            const swBufferView view = backend_->map(swBufferType(type));
            std::vector<uint8_t>& out = slot->data[type];
            out.resize(size_t(view.count) * size);
            const uint8_t* src = static_cast<const uint8_t*>(view.data);
            for (uint32_t k = 0; k < view.count; ++k) std::memcpy(out.data() + size_t(k) * size, src + size_t(k) * view.stride, size);
            backend_->unmap(swBufferType(type));
        }
    }
    slot->busy = true;
    return SW_OK;
}

bool World::pollReadback() {
    Readback* oldest = nullptr;
    for (Readback& r : inFlight_)
        if (r.busy && (!oldest || r.seq < oldest->seq)) oldest = &r;
    if (!oldest) return false;
    const uint32_t index = uint32_t(oldest - inFlight_);
    if (oldest->async) {
        if (!backend_->readbackLanded(index)) return false;
        for (uint32_t type = SW_BUFFER_POSITIONS; type < SW_BUFFER_COUNT_; ++type)
            if ((oldest->mask >> type) & 1u) backend_->readbackTake(index, swBufferType(type), oldest->data[type]);
        backend_->readbackDrop(index);
    }
    std::swap(current_, *oldest);  // the old current's vectors are reused by the next request
    current_.busy = false;
    oldest->busy = false;
    ++readbacksLanded_;
    return true;
}

swReadbackInfo World::readbackInfo() const {
    swReadbackInfo info{};
    info.structSize = sizeof info;
    info.bufferMask = readbacksLanded_ ? current_.mask : 0;
    info.particleCount = readbacksLanded_ ? current_.count : 0;
    info.inFlight = uint32_t(inFlight_[0].busy) + uint32_t(inFlight_[1].busy);
    info.time = readbacksLanded_ ? current_.time : 0.0;
    info.landed = readbacksLanded_;
    return info;
}

}  // namespace sw
