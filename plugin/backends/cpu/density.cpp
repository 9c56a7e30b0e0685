// Pass density (density.comp): SPH density and pressure of each fluid particle, the walls' share
// included (plugin/model/sph.glsl).
#include "backends/cpu/neighbours.h"
#include "backends/cpu/wall_list.h"

namespace sw {

void CpuBackend::density(const SimConstants& c) {
    model::Physics m{c.u};
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t i = b; i < e; ++i) {
            if (phase_[i] != SW_PHASE_FLUID) continue;
            float sum = m.poly6(0.0f);
            // poly6 is zero from h, so the list's pairs beyond the reach add nothing (+0, the same
            // bits as leaving them out); written without a branch.
            forListed(i, [&](uint32_t j, const model::vec3&, float r2) SW_VISIT {
                const float w = m.poly6(r2);
                sum += phase_[j] == SW_PHASE_FLUID ? w : 0.0f;
            });
            float rho = c.u.fluidMass * sum;
            forWalls(m, c, v3(pos_[i]), c.u.h, [&](const model::WallContact& s, uint32_t) SW_VISIT {
                rho += m.wallDensity(s.distance);
            });
            density_[i] = rho;
            pressure_[i] = m.fluidPressure(rho);
        }
    });
}

}  // namespace sw
