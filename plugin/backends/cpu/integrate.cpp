// Pass integrate (integrate.comp): symplectic Euler with the speed cap, the fluid's wall boundary
// (project out, remove the velocity into the wall), radius from wetness, spin (static model), grains
// pushed out to their clearance of the colliders (where those stand at the substep's end) with the
// impulse added to the colliders' loads, and the domain clamp, all the model's (plugin/model/integrate.glsl).
#include "backends/cpu/neighbours.h"
#include "backends/cpu/wall_list.h"

namespace sw {

void CpuBackend::integrate(const SimConstants& c) {
    reserveLoads(c.u.colliderCount);
    model::Physics m{c.u};
    const float dt = c.u.dt;
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        bool clamped = false, nonFinite = false;
        uint64_t* loads = threadLoads(c.u.colliderCount);  // this thread's
        for (uint32_t i = b; i < e; ++i) {
            const model::vec3 x0 = v3(pos_[i]);
            model::vec3 v = m.stepVelocity(v3(vel_[i]), v3(acc_[i]), clamped);
            model::vec3 x = x0 + v * dt;
            bool pushed = false;  // by a collider, which may move faster than the cap
            if (phase_[i] == SW_PHASE_FLUID) {
                forWalls(m, c, x, c.u.fluidRadius, [&](const model::WallContact& s, uint32_t wall) SW_VISIT {
                    const model::vec3 dv = m.projectOutOfWall(s, c.u.fluidRadius, x, v);
                    if (wall < SW_DOMAIN_WALLS) return;
                    addLoad(m, c, loads, wall - SW_DOMAIN_WALLS, x, m.impulseForce(dv, c.u.fluidMass), model::vec3(0.0f));
                    pushed = true;
                });
                radius_[i] = c.u.fluidRadius;
            } else {
                radius_[i] = m.grainRadius(wet_[i]);
                if (c.model == SW_MODEL_STATIC) store(omega_[i], v3(omega_[i]) + v3(spinAcc_[i]) * dt);
                // No grain centre ends the substep within grainClearance of a collider (as it
                // stands at the substep's end).
                const float clearance = m.grainClearance(radius_[i]);
                for (uint32_t k = 0; k < c.u.colliderCount; ++k) {
                    const model::WallContact s = m.colliderWall(c.modelColliders[k], x);
                    if (!(s.distance < clearance)) continue;
                    const model::vec3 dv = m.projectOutOfWall(s, clearance, x, v);
                    addLoad(m, c, loads, k, x, m.impulseForce(dv, c.u.grainMass), model::vec3(0.0f));
                    pushed = true;
                }
            }
            if (pushed) v = m.capSpeed(v, clamped);  // a collider's push may not pass the cap either
            model::vec3 w = v3(omega_[i]);
            if (m.keepFinite(x0, x, v, w)) {  // never into the world (SW_FLAG_NON_FINITE)
                store(omega_[i], w);
                nonFinite = true;
            }
            store(pos_[i], m.clampToDomain(x));
            store(vel_[i], v);
        }
        if (clamped) flags_.fetch_or(SW_FLAG_SPEED_CLAMPED, std::memory_order_relaxed);
        if (nonFinite) flags_.fetch_or(SW_FLAG_NON_FINITE, std::memory_order_relaxed);
        flushLoads(loads, c.u.colliderCount);
    });
}

}  // namespace sw
