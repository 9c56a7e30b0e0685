// The whole world's sums for the stats (reduce.comp): counts by phase and wetness, water totals in
// integer units, the wettest grain, the fastest particle, the flags the passes raised.
#include "backends/cpu/neighbours.h"

namespace sw {

void CpuBackend::reduce(const SimConstants& c, Reduction& r) {
    model::Physics m{c.u};
    r.clear();
    r.particles = n_;
    float maxSpeed2 = 0.0f;
    uint64_t total = 0, inSand = 0;
    for (uint32_t i = 0; i < n_; ++i) {
        total += water_[i];
        if (phase_[i] == SW_PHASE_FLUID) {
            ++r.fluid;
        } else {
            ++r.sand;
            inSand += water_[i];
            r.wettestGrain = std::max(r.wettestGrain, water_[i]);
            const uint32_t state = m.grainState(wet_[i]);
            r.dry += state == SW_GRAIN_DRY;
            r.wet += state == SW_GRAIN_WET;
            r.overwet += state == SW_GRAIN_OVERWET;
        }
        const model::vec3 v = v3(vel_[i]);
        maxSpeed2 = std::max(maxSpeed2, dot(v, v));
    }
    r.waterTotal = double(total) * kWaterUnit;
    r.waterInSand = double(inSand) * kWaterUnit;
    r.maxSpeed = std::sqrt(maxSpeed2);
    r.flags = flags_.exchange(0);
    r.colliderLoads.resize(std::min<size_t>(loadWords_, size_t(c.u.colliderCount) * SW_LOAD_WORDS));
    for (size_t k = 0; k < r.colliderLoads.size(); ++k) r.colliderLoads[k] = int64_t(load_[k].exchange(0));
    for (size_t k = r.colliderLoads.size(); k < loadWords_; ++k) load_[k].store(0);
}

}  // namespace sw
