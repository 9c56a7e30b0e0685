// Pass forces (forces.comp): fluid particles (SPH, paper eqs. 2-3, and the grains' push, eqs.
// 9-10) and grains of the paper's model (eqs. 5, 11-13); grains of the static model are
// forces_static.cpp.
#include "backends/cpu/neighbours.h"
#include "backends/cpu/wall_list.h"

namespace sw {

void CpuBackend::forces(const SimConstants& c) {
    reserveLoads(c.u.colliderCount);
    if (c.model == SW_MODEL_STATIC) grainContacts(c);  // each touching pair once, before the sums
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        // A copy of the constants on this thread's stack: the compiler then knows the stores to the
        // particle arrays cannot change them, and keeps them in registers across the neighbour loop.
        const model::Uniforms u = c.u;
        model::Physics m{u};
        uint64_t* loads = threadLoads(u.colliderCount);  // this thread's
        for (uint32_t i = b; i < e; ++i) {
            const model::vec3 xi = v3(pos_[i]), vi = v3(vel_[i]);
            model::vec3 f(0.0f);
            if (phase_[i] == SW_PHASE_FLUID) {
                const float rhoI = density_[i], pI = pressure_[i];
                const float volI = c.u.fluidMass / rhoI;
                const uint32_t idI = id_[i];
                forNeighbours(i, c, [&](uint32_t j, const model::vec3& d, float r2) SW_VISIT {
                    const float r = std::sqrt(r2);
                    const model::vec3 vj = v3(vel_[j]);
                    if (phase_[j] == SW_PHASE_FLUID) {
                        m.addFluidPairForce(f, d, r, rhoI, pI, vi, density_[j], pressure_[j], vj);
                        if (r <= 0.0f) f += m.coincidentPressureForce(rhoI, pI, density_[j], pressure_[j], idI, id_[j]);
                    } else
                        f += m.couplingOnFluid(d, r, vi, vj, pI, volI);
                });
                forWalls(m, c, xi, c.u.h, [&](const model::WallContact& s, uint32_t) SW_VISIT {
                    f += m.wallPressureForce(s.distance, s.normal, rhoI, pI);
                });
                store(acc_[i], m.fluidAcceleration(f));
            } else if (c.model == SW_MODEL_STATIC) {
                grainForcesStatic(i, c);
            } else {
                const float wi = wet_[i], ri = radius_[i];
                const uint32_t idI = id_[i];
                forNeighbours(i, c, [&](uint32_t j, const model::vec3& d, float r2) SW_VISIT {
                    const model::vec3 vj = v3(vel_[j]);
                    if (phase_[j] == SW_PHASE_SAND) {
                        const float contact = ri + radius_[j];
                        if (r2 < contact * contact)
                            f += m.grainPairForce(d, std::sqrt(r2), vi - vj, wi, wet_[j], contact, idI, id_[j]);
                    } else {
                        const float r = std::sqrt(r2);
                        f -= m.couplingOnFluid(-d, r, vj, vi, pressure_[j], c.u.fluidMass / density_[j]);
                    }
                });
                forWalls(m, c, xi, ri, [&](const model::WallContact& s, uint32_t wall) SW_VISIT {
                    const model::vec3 fw = m.grainWallForce(s.distance, s.normal, vi - s.velocity, ri, wi);
                    f += fw;
                    if (wall >= SW_DOMAIN_WALLS)
                        addLoad(m, c, loads, wall - SW_DOMAIN_WALLS, xi, fw, model::vec3(0.0f));
                });
                store(acc_[i], m.grainAcceleration(f));
            }
        }
        flushLoads(loads, u.colliderCount);
    });
}

}  // namespace sw
