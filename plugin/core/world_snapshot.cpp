// A world to a snapshot and back (core/snapshot.h holds the format). A restored world continues
// bit for bit as the saved one would on the same backend: everything a step reads is in the
// snapshot, the particles in the backend's order.
#include "core/snapshot.h"
#include "core/world.h"

#include "core/params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sw {
namespace {

bool finite3(const float* v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
bool finiteVec(const swVec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
swVec3 toSw(const Vec3& v) { return swVec3{v.x(), v.y(), v.z()}; }

}  // namespace

void World::save(Snapshot& s) {
    s = Snapshot{};
    s.backendRequested = backendRequested_;
    s.backendSaved = info_.backend;
    s.model = constants_.model;
    s.particleRadius = info_.particleRadius;
    s.domainMin = info_.domainMin;
    s.domainMax = info_.domainMax;
    s.gravity = info_.gravity;
    s.maxParticles = info_.maxParticles;
    s.threadCount = threadsRequested_;
    s.maxContactsPerGrain = maxContactsPerGrain_;
    s.seed = seed_;
    s.params = constants_.p;
    s.nextId = nextId_;
    s.sandBoxes = sandBoxes_;
    s.flags = flags_;
    s.lastSubsteps = lastSubsteps_;
    s.substepsTotal = substepsTotal_;
    s.time = time_;
    s.waterEmitted = waterEmitted_;
    s.waterAdded = waterAdded_;
    faucets_.forEachSlot([&](uint32_t generation, bool live, const Faucet& f) {
        SnapshotFaucet out;
        out.generation = generation;
        out.live = live;
        if (live) {
            out.def = f.def;
            out.pending = f.pending;
            out.emitted = f.emitted;
            out.cursor = f.cursor;
            out.order = f.order;
            out.rngState = f.rng.state;
            out.rngInc = f.rng.inc;
        }
        s.faucets.push_back(std::move(out));
    });
    colliders_.forEachSlot([&](uint32_t generation, bool live, const Collider& c) {
        SnapshotCollider out;
        out.generation = generation;
        out.live = live;
        if (live) {
            out.def = c.def;
            out.position = toSw(c.shape.position);
            out.rotation = swQuat{c.shape.rotation.x(), c.shape.rotation.y(), c.shape.rotation.z(), c.shape.rotation.w()};
            out.linearVelocity = toSw(c.shape.linearVelocity);
            out.angularVelocity = toSw(c.shape.angularVelocity);
            out.force = toSw(c.force);
            out.torque = toSw(c.torque);
        }
        s.colliders.push_back(out);
    });
    backend_->saveState(s.particles);
}

bool World::restore(const Snapshot& s, std::string& message) {
    char buf[256];
    auto refuse = [&](const char* why) {
        message = why;
        return false;
    };
    const SimConstants& c = constants_;
    if (!(std::isfinite(s.time) && s.time >= 0.0) || !(std::isfinite(s.waterEmitted) && s.waterEmitted >= 0.0) ||
        !(std::isfinite(s.waterAdded) && s.waterAdded >= 0.0))
        return refuse("its time or water counters are negative or not finite");
    if (s.nextId > kIdLimit) {
        std::snprintf(buf, sizeof buf, "its next particle id %u is past the last a world gives out (%u)", s.nextId,
                      kIdLimit - 1);
        return refuse(buf);
    }

    // Faucets: each live one's def was checked by the ABI layer; its nozzle lattice is the def's.
    for (uint32_t k = 0; k < s.faucets.size(); ++k) {
        const SnapshotFaucet& in = s.faucets[k];
        Faucet f;
        if (in.live) {
            f.def = in.def;
            f.def.enabled = in.def.enabled ? 1 : 0;
            layOutSites(f);
            const size_t sites = f.siteU.size();
            bool shuffled = in.order.size() == sites && in.cursor < std::max<size_t>(sites, 1);
            for (uint32_t site : in.order) shuffled &= site < sites;
            if (!shuffled || in.generation == 0 || !(in.pending >= 0.0 && in.pending < 1.0) || (in.rngInc & 1u) == 0) {
                std::snprintf(buf, sizeof buf, "faucet %u's state does not fit its nozzle (%zu sites)", k + 1, sites);
                return refuse(buf);
            }
            f.order = in.order;
            f.cursor = in.cursor;
            f.pending = in.pending;
            f.emitted = in.emitted;
            f.rng.state = in.rngState;
            f.rng.inc = in.rngInc;
        }
        faucets_.appendSlot(in.generation, in.live, std::move(f));
    }
    // Colliders: the def checked by the ABI layer; where a kinematic one has moved to.
    uint32_t liveColliders = 0;
    for (uint32_t k = 0; k < s.colliders.size(); ++k) {
        const SnapshotCollider& in = s.colliders[k];
        Collider col;
        if (in.live) {
            const float qn = in.rotation.x * in.rotation.x + in.rotation.y * in.rotation.y +
                             in.rotation.z * in.rotation.z + in.rotation.w * in.rotation.w;
            if (in.generation == 0 || !finiteVec(in.position) || !finiteVec(in.linearVelocity) ||
                !finiteVec(in.angularVelocity) || !finiteVec(in.force) || !finiteVec(in.torque) ||
                !(std::fabs(qn - 1.0f) < 1e-3f)) {
                std::snprintf(buf, sizeof buf, "collider %u's pose, velocity or load is not finite or not a rotation", k + 1);
                return refuse(buf);
            }
            col.def = in.def;
            col.def.kinematic = in.def.kinematic ? 1 : 0;
            col.setTransform(in.def.position, in.def.rotation);  // the shape of the def
            col.shape.position = Vec3(in.position.x, in.position.y, in.position.z);
            col.shape.rotation = Quat(in.rotation.w, in.rotation.x, in.rotation.y, in.rotation.z);
            col.shape.linearVelocity = Vec3(in.linearVelocity.x, in.linearVelocity.y, in.linearVelocity.z);
            col.shape.angularVelocity = Vec3(in.angularVelocity.x, in.angularVelocity.y, in.angularVelocity.z);
            col.force = Vec3(in.force.x, in.force.y, in.force.z);
            col.torque = Vec3(in.torque.x, in.torque.y, in.torque.z);
            ++liveColliders;
        }
        colliders_.appendSlot(in.generation, in.live, std::move(col));
    }

    // Particles: in the domain, finite, of a known phase, each grain's radius its wetness's,
    // water within what a particle can hold, ids unique and below the next id.
    const ParticleState& p = s.particles;
    const uint32_t n = p.size();
    if (n > info_.maxParticles) {
        std::snprintf(buf, sizeof buf, "it holds %u particles, more than its world's capacity %u", n, info_.maxParticles);
        return refuse(buf);
    }
    const uint32_t fluidCap = toWaterUnits(findParam("w_fluid")->maxValue);
    const uint32_t grainCap = toWaterUnits(c.p.w_max);
    uint64_t units = 0;
    for (uint32_t i = 0; i < n; ++i) {
        const float* x = &p.position[3 * size_t(i)];
        bool inside = finite3(x);
        for (int a = 0; a < 3 && inside; ++a) inside = x[a] >= c.domainMin[a] && x[a] <= c.domainMax[a];
        const bool fluid = p.phase[i] == SW_PHASE_FLUID;
        const bool phase = fluid || p.phase[i] == SW_PHASE_SAND;
        // A fluid particle's radius is R / 2; a grain's follows its wetness at each integrate, so
        // after new parameters (k_r) and before the next step it may be the old rule's: any in
        // (0, R] (the smallest k_r * w_max allows is above 0).
        const bool sized = fluid ? std::fabs(p.radius[i] - c.fluidRadius) <= 1e-4f * c.R
                                 : p.radius[i] > 0.0f && p.radius[i] <= c.R * (1.0f + 1e-6f);
        const bool water = p.water[i] <= (fluid ? fluidCap : grainCap);
        const bool listed = p.listFrom.empty() || finite3(&p.listFrom[3 * size_t(i)]);
        if (!inside || !phase || !sized || !water || !listed || !finite3(&p.velocity[3 * size_t(i)]) ||
            !finite3(&p.omega[3 * size_t(i)]) || p.id[i] >= s.nextId) {
            std::snprintf(buf, sizeof buf, "particle %u (id %u) is outside the domain, not finite, of no phase, or "
                          "holds water or a radius it cannot have", i, p.id[i]);
            return refuse(buf);
        }
        units += p.water[i];
    }
    std::vector<uint32_t> ids(p.id);
    std::sort(ids.begin(), ids.end());
    if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) return refuse("two of its particles have one id");
    for (const ContactRecord& r : p.contacts)
        if (!finite3(r.spring) || !finite3(r.roll)) return refuse("a grain's contact history is not finite");
    if (!(std::isfinite(p.listReach) && std::isfinite(p.listSkin) && p.listReach >= 0.0f && p.listSkin >= 0.0f))
        return refuse("its neighbour lists' reach is not finite");
    if (p.listGrid != UINT32_MAX && p.listGrid > n) return refuse("its neighbour lists name more particles than it holds");
    // Water is never lost or made: what the particles hold is what was added and emitted.
    const double held = double(units) * kWaterUnit, counted = s.waterAdded + s.waterEmitted;
    if (!(std::fabs(held - counted) <= 1e-6 * (1.0 + counted))) {
        std::snprintf(buf, sizeof buf, "its particles hold %.9g of water, and its counters say %.9g was added and emitted",
                      held, counted);
        return refuse(buf);
    }

    nextId_ = s.nextId;
    sandBoxes_ = s.sandBoxes;
    flags_ = s.flags;
    lastSubsteps_ = s.lastSubsteps;
    substepsTotal_ = s.substepsTotal;
    time_ = s.time;
    waterEmitted_ = s.waterEmitted;
    waterAdded_ = s.waterAdded;
    reduction_.colliderLoads.reserve(size_t(liveColliders) * SW_LOAD_WORDS);
    backend_->reserveReduce(info_.maxParticles, liveColliders);
    backend_->loadState(p, constants_);
    refreshReduction();
    return true;
}

}  // namespace sw
