// Pass forces for grains of the static model (forces_static.comp): the model's contact law
// (plugin/model/static_contact.glsl) for every touching grain and wall, liquid bridges across
// small gaps, the fluid's push; and the contact history.
//
// Each pair of touching grains is evaluated once, by its owner, the grain of the lower id (ids are
// stable, so the owner, and with it the pair's springs, survive every re-sort). grainContacts
// visits each grain's neighbours once: the fluid's push, liquid bridges, its own pairs and its
// walls go into its sums, and it notes the touching grains that own their pair with it;
// grainForcesStatic then adds what those owners found for it (the law is exactly antisymmetric, so
// that is the negated force and the torque the owner worked out for its partner). Every sum has a
// fixed order: the same for any thread count.
#include "backends/cpu/neighbours.h"
#include "backends/cpu/wall_list.h"

namespace sw {

void CpuBackend::grainContacts(const SimConstants& c) {
    const uint32_t blocks = (n_ + kListBlock - 1) / kListBlock;
    const uint32_t back = contactFront_ ^ 1u;
    // Blocks of kListBlock particles, one thread each, every block's contacts end to end in its
    // own vector (as the neighbour lists): the same storage for any thread count.
    pool_.parallelFor(blocks, [&](uint32_t bb, uint32_t be) {
        const model::Uniforms u = c.u;
        model::Physics m{u};
        const float inertia = m.grainInertia();
        uint64_t* loads = threadLoads(u.colliderCount);  // this thread's
        for (uint32_t block = bb; block < be; ++block) {
            std::vector<Contact>& out = contacts_[back][block];
            std::vector<PairResult>& results = contactResults_[block];
            std::vector<uint32_t>& owners = owners_[block];
            out.clear();
            results.clear();
            owners.clear();
            const uint32_t end = std::min(n_, (block + 1) * kListBlock);
            for (uint32_t i = block * kListBlock; i < end; ++i) {
                const size_t begin = out.size(), ownersBegin = owners.size();
                if (phase_[i] == SW_PHASE_SAND) {
                    // The springs of the last substep: this grain's own pairs and walls.
                    const Contact* old = contacts_[contactFront_][contactBlock_[i]].data() + contactBegin_[i];
                    const uint32_t oldCount = contactLen_[i];
                    const model::vec3 xi = v3(pos_[i]), vi = v3(vel_[i]), wi3 = v3(omega_[i]);
                    const float wi = wet_[i], ri = radius_[i];
                    const uint32_t idI = id_[i];
                    model::vec3 f(0.0f), torque(0.0f);
                    // One contact: the springs it had, the law, the springs it keeps.
                    auto evaluate = [&](uint32_t key, const model::vec3& n, float overlap, const model::vec3& vj,
                                        const model::vec3& wj, float rj, float wetSum, float meanWet, float cohesion,
                                        float reducedInertia) SW_VISIT {
                        Contact k{key, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}};
                        for (uint32_t q = 0; q < oldCount; ++q)
                            if (old[q].key == key) { k = old[q]; break; }
                        model::vec3 spring(k.spring[0], k.spring[1], k.spring[2]), roll(k.roll[0], k.roll[1], k.roll[2]);
                        const ContactForce r = m.staticContactForce(n, overlap, vi, wi3, ri, vj, wj, rj, wetSum, meanWet,
                                                                    cohesion, reducedInertia, spring, roll);
                        // Written field by field where it is kept: a Contact built on the stack and
                        // copied there made each store wait on the copy's wide load.
                        out.emplace_back();
                        Contact& kept = out.back();
                        kept.key = key;
                        kept.spring[0] = spring.x, kept.spring[1] = spring.y, kept.spring[2] = spring.z;
                        kept.roll[0] = roll.x, kept.roll[1] = roll.y, kept.roll[2] = roll.z;
                        return r;
                    };
                    forNeighbours(i, c, [&](uint32_t j, const model::vec3& d, float r2) SW_VISIT {
                        if (phase_[j] == SW_PHASE_FLUID) {
                            if (r2 < u.h2) {
                                const float r = std::sqrt(r2);
                                f -= m.couplingOnFluid(-d, r, v3(vel_[j]), vi, pressure_[j], u.fluidMass / density_[j]);
                            }
                            return;
                        }
                        const float rj = radius_[j], touch = ri + rj, reach = touch + u.d_rupture;
                        if (!(r2 < reach * reach)) return;
                        const float r = std::sqrt(r2);
                        const float wj = wet_[j];
                        const float strength = m.cohesionStrength(wi, wj);
                        if (!(r < touch)) {
                            if (strength > 0.0f && u.d_rupture > 0.0f)  // a liquid bridge across the gap
                                f -= m.bridgePull(strength, r, touch, m.contactNormal(d, r, idI, id_[j]));
                            return;
                        }
                        if (id_[j] < idI) {  // the partner owns the pair: grainForcesStatic adds it
                            owners.push_back(j);
                            return;
                        }
                        const model::vec3 n = m.contactNormal(d, r, idI, id_[j]);
                        const ContactForce k = evaluate(id_[j], n, touch - r, v3(vel_[j]), v3(omega_[j]), rj, wi + wj,
                                                        0.5f * (wi + wj), strength, 0.5f * inertia);
                        m.addContact(k, n, ri, f, torque);
                        // The partner's share, exactly the law from its side: -force, and its torque.
                        results.emplace_back();
                        results.back().force = -k.force;
                        results.back().torque = cross(rj * n, -k.ft) - k.moment;
                    });
                    forWalls(m, c, xi, ri, [&](const model::WallContact& s, uint32_t wall) SW_VISIT {
                        const ContactForce k = evaluate(SW_WALL_KEY + wall, s.normal, ri - s.distance, s.velocity,
                                                        model::vec3(0.0f), 0.0f, wi, wi, 0.0f, inertia);
                        results.push_back(PairResult{model::vec3(0.0f), model::vec3(0.0f)});  // (no partner)
                        if (wall < SW_DOMAIN_WALLS) {
                            m.addContact(k, s.normal, ri, f, torque);
                            return;
                        }
                        // A collider: its force and torque apart first, for the collider's load.
                        const model::vec3 fw = k.force, tw = cross(-ri * s.normal, k.ft) + k.moment;
                        f += fw;
                        torque += tw;
                        addLoad(m, c, loads, wall - SW_DOMAIN_WALLS, xi, fw, tw);
                    });
                    // The sums so far wait in the accelerations for grainForcesStatic.
                    store(acc_[i], f);
                    store(spinAcc_[i], torque);
                }
                nextContactBlock_[i] = block;
                nextContactBegin_[i] = uint32_t(begin);
                nextContactLen_[i] = uint32_t(out.size() - begin);
                ownersBegin_[i] = uint32_t(ownersBegin);
                ownersLen_[i] = uint32_t(owners.size() - ownersBegin);
            }
        }
        flushLoads(loads, u.colliderCount);
    }, 2);
    // Committed only now: a pass that ran out of memory halfway leaves the last substep's history.
    contactBlock_.swap(nextContactBlock_);
    contactBegin_.swap(nextContactBegin_);
    contactLen_.swap(nextContactLen_);
    contactFront_ = back;
}

// Grain i's contact with a touching grain j that owns the pair but did not list i (only next to a
// crowded cell, SW_FLAG_CROWDED_CELL, where each keeps its first SW_MAX_LISTED): this side pushes
// alone, springs from nothing. Out of line: rare, and the law inlined here would crowd the loop
// below.
#if defined(__GNUC__)
__attribute__((noinline))
#endif
void CpuBackend::unlistedContact(model::Physics m, uint32_t i, uint32_t j, model::vec3& f, model::vec3& torque) const {
    const model::vec3 d = v3(pos_[i]) - v3(pos_[j]);
    const float r = length(d), touch = radius_[i] + radius_[j];
    const model::vec3 n = m.contactNormal(d, r, id_[i], id_[j]);
    const float wi = wet_[i], wj = wet_[j];
    model::vec3 spring(0.0f), roll(0.0f);
    m.staticContact(n, touch - r, v3(vel_[i]), v3(omega_[i]), radius_[i], v3(vel_[j]), v3(omega_[j]), radius_[j],
                    wi + wj, 0.5f * (wi + wj), m.cohesionStrength(wi, wj), 0.5f * m.grainInertia(), spring, roll, f,
                    torque);
}

void CpuBackend::grainForcesStatic(uint32_t i, const SimConstants& c) {
    model::Physics m{c.u};
    model::vec3 f = v3(acc_[i]), torque = v3(spinAcc_[i]);
    const uint32_t idI = id_[i];
    const uint32_t* owners = owners_[contactBlock_[i]].data() + ownersBegin_[i];
    const uint32_t ownerCount = ownersLen_[i];
    for (uint32_t q = 0; q < ownerCount; ++q) {
        const uint32_t j = owners[q];
        const Contact* theirs = contacts_[contactFront_][contactBlock_[j]].data() + contactBegin_[j];
        const uint32_t count = contactLen_[j];
        uint32_t k = 0;
        while (k < count && theirs[k].key != idI) ++k;
        if (k < count) {
            const PairResult& r = contactResults_[contactBlock_[j]][contactBegin_[j] + k];
            f += r.force;
            torque += r.torque;
            continue;
        }
        unlistedContact(m, i, j, f, torque);  // the owner did not list this grain
    }
    if (contactLen_[i] + ownerCount > maxContacts_) flags_.fetch_or(SW_FLAG_CONTACT_CAPACITY, std::memory_order_relaxed);
    store(acc_[i], m.grainAcceleration(f));
    store(spinAcc_[i], torque / m.grainInertia());
}

}  // namespace sw
