// Pass forces for grains of the static model (forces_static.comp): the model's contact law
// (plugin/model/static_contact.glsl) for every touching grain and wall, liquid bridges across
// small gaps, the fluid's push; and the contact history. A grain reads its springs of the last
// substep from its slots and keeps the ones it still has, in the order it meets its contacts.
#include "backends/cpu/neighbours.h"
#include "backends/cpu/wall_list.h"

namespace sw {

void CpuBackend::grainForcesStatic(uint32_t i, const SimConstants& c, uint64_t* loadSums) {
    model::Physics m{c.u};
    const uint32_t K = maxContacts_;
    const model::vec3 xi = v3(pos_[i]), vi = v3(vel_[i]), wi3 = v3(omega_[i]);
    const float wi = wet_[i], ri = radius_[i];
    const float inertia = m.grainInertia();
    uint32_t* keys = &contactKey_[size_t(i) * K];
    F4* springs = &contactXi_[size_t(i) * K];
    F4* rolls = &contactRoll_[size_t(i) * K];
    uint32_t oldKeys[SW_MAX_CONTACTS_PER_GRAIN];
    model::vec3 oldSprings[SW_MAX_CONTACTS_PER_GRAIN], oldRolls[SW_MAX_CONTACTS_PER_GRAIN];
    uint32_t oldCount = 0;
    for (; oldCount < K && keys[oldCount] != SW_NO_CONTACT; ++oldCount) {
        oldKeys[oldCount] = keys[oldCount];
        oldSprings[oldCount] = v3(springs[oldCount]);
        oldRolls[oldCount] = v3(rolls[oldCount]);
    }
    uint32_t kept = 0;
    bool overflow = false;
    model::vec3 f(0.0f), torque(0.0f);
    // One contact: the springs it had, the law, and the springs it keeps.
    auto contact = [&](uint32_t key, const model::vec3& n, float overlap, const model::vec3& vj,
                       const model::vec3& wj, float rj, float wetSum, float meanWet, float cohesion,
                       float reducedInertia, model::vec3& f, model::vec3& torque) {
        model::vec3 spring(0.0f), roll(0.0f);
        for (uint32_t k = 0; k < oldCount; ++k)
            if (oldKeys[k] == key) { spring = oldSprings[k]; roll = oldRolls[k]; break; }
        m.staticContact(n, overlap, vi, wi3, ri, vj, wj, rj, wetSum, meanWet, cohesion, reducedInertia, spring, roll,
                        f, torque);
        if (kept == K) { overflow = true; return; }
        keys[kept] = key;
        store(springs[kept], spring);
        store(rolls[kept], roll);
        ++kept;
    };
    forNeighbours(i, c, [&](uint32_t j, const model::vec3& d, float r2) SW_VISIT {
        const model::vec3 vj = v3(vel_[j]);
        if (phase_[j] == SW_PHASE_FLUID) {
            if (r2 < c.u.h2) {
                const float r = std::sqrt(r2);
                f -= m.couplingOnFluid(-d, r, vj, vi, pressure_[j], c.u.fluidMass / density_[j]);
            }
            return;
        }
        const float rj = radius_[j], touch = ri + rj;
        const float wj = wet_[j];
        const float reach = touch + c.u.d_rupture;
        if (!(r2 < reach * reach)) return;
        const float r = std::sqrt(r2);
        const model::vec3 n = m.contactNormal(d, r, id_[i], id_[j]);
        const float strength = m.cohesionStrength(wi, wj);
        if (r < touch) {
            contact(id_[j], n, touch - r, vj, v3(omega_[j]), rj, wi + wj, 0.5f * (wi + wj), strength, 0.5f * inertia, f,
                    torque);
        } else if (strength > 0.0f && c.u.d_rupture > 0.0f) {  // a liquid bridge across the gap
            f -= m.bridgePull(strength, r, touch, n);
        }
    });
    forWalls(m, c, xi, ri, [&](const model::WallContact& s, uint32_t wall) SW_VISIT {
        if (wall < SW_DOMAIN_WALLS) {
            contact(SW_WALL_KEY + wall, s.normal, ri - s.distance, s.velocity, model::vec3(0.0f), 0.0f, wi, wi, 0.0f,
                    inertia, f, torque);
            return;
        }
        // A collider: its force and torque apart first, for the collider's load.
        model::vec3 fw(0.0f), tw(0.0f);
        contact(SW_WALL_KEY + wall, s.normal, ri - s.distance, s.velocity, model::vec3(0.0f), 0.0f, wi, wi, 0.0f,
                inertia, fw, tw);
        f += fw;
        torque += tw;
        addLoad(m, c, loadSums, wall - SW_DOMAIN_WALLS, xi, fw, tw);
    });
    for (uint32_t k = kept; k < K; ++k) keys[k] = SW_NO_CONTACT;
    if (overflow) flags_.fetch_or(SW_FLAG_CONTACT_CAPACITY, std::memory_order_relaxed);
    store(acc_[i], m.grainAcceleration(f));
    store(spinAcc_[i], torque / inertia);
}

}  // namespace sw
