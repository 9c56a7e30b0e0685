// Every particle within the neighbour reach (listReach: h for fluid, c.u.cellSize for grains) of particle i, in the order of the
// arrays (neighbours.glsl in the gl backend): its Verlet list (neighbourLists), filtered by the
// distance now. A list is built by scanning the 27 cells of the cpu's grid; of a cell holding more
// than SW_MAX_PER_CELL particles only the first SW_MAX_PER_CELL (in grid order) are seen, so a scan
// costs at most 27 SW_MAX_PER_CELL tests however crowded the cells (buildGrid raises
// SW_FLAG_CROWDED_CELL), and a particle whose scan met such a cell keeps only the first
// SW_MAX_LISTED, so the passes visit at most SW_MAX_LISTED each there.
// Included by the passes that visit neighbours.
#pragma once

#include "backends/cpu/cpu_backend.h"

#include <Eigen/Core>

#include <algorithm>

// For the lambdas a pass hands to forNeighbours and forWalls: inlined into the neighbour loop, as
// the compiler would not always choose for a lambda that calls the model's larger formulas.
#if defined(__GNUC__)
#define SW_VISIT __attribute__((always_inline))
#else
#define SW_VISIT
#endif

namespace sw {

inline model::vec3 v3(const F4& a) { return model::vec3(a.x, a.y, a.z); }
inline void store(F4& a, const model::vec3& v) { a.x = v.x; a.y = v.y; a.z = v.z; }

template <class Fn>
void CpuBackend::forNeighbours(uint32_t i, const SimConstants& c, Fn&& fn) const {
    const model::vec3 xi = v3(pos_[i]);
    const float reach = listReach(i, c), reach2 = reach * reach;
    const uint32_t* list;
    uint32_t count;
    listOf(i, list, count);
    if (listSkin_ <= 0.0f) {  // lists of this substep's positions: every one is within reach
        forListed(i, fn);
        return;
    }
    // The distance test without a branch (with the skin a list holds about a fifth more than the
    // reach), gathering those within reach into a chunk, then the visits.
    constexpr uint32_t kChunk = 64;
    uint32_t js[kChunk];
    for (uint32_t k0 = 0; k0 < count; k0 += kChunk) {
        const uint32_t k1 = std::min(count, k0 + kChunk);
        uint32_t m = 0;
        for (uint32_t k = k0; k < k1; ++k) {
            const uint32_t j = list[k];
            const model::vec3 d = xi - v3(pos_[j]);
            js[m] = j;
            m += dot(d, d) < reach2 ? 1u : 0u;
        }
        for (uint32_t q = 0; q < m; ++q) {
            const uint32_t j = js[q];
            const model::vec3 d = xi - v3(pos_[j]);
            fn(j, d, dot(d, d));
        }
    }
}

// Every particle of i's list, some of them beyond the reach (out to the skin): for a pass whose
// formula is zero there anyway and cheaper than the distance test (density's poly6).
template <class Fn>
void CpuBackend::forListed(uint32_t i, Fn&& fn) const {
    const model::vec3 xi = v3(pos_[i]);
    const uint32_t* list;
    uint32_t count;
    listOf(i, list, count);
    for (uint32_t k = 0; k < count; ++k) {
        const uint32_t j = list[k];
        const model::vec3 d = xi - v3(pos_[j]);
        fn(j, d, dot(d, d));
    }
}

template <class Fn>
bool CpuBackend::scanCells(uint32_t i, float reach2, Fn&& fn) const {
    bool crowded = false;
    const uint32_t nx = gridDims_[0], ny = gridDims_[1], nz = gridDims_[2];
    const uint32_t cell = cell_[i];
    const int cx = int(cell % nx), cy = int((cell / nx) % ny), cz = int(cell / (nx * ny));
    const model::vec3 xi = v3(pos_[i]);
    // The reach test runs on the padded 4-float positions (4th float always 0) in one SIMD step; it
    // is symmetric in i and j.
    using Vec4Map = Eigen::Map<const Eigen::Vector4f, Eigen::Aligned16>;
    const Eigen::Vector4f xi4 = Vec4Map(&pos_[i].x);
    const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, int(nx) - 1);
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, int(nz) - 1); ++z)
        for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, int(ny) - 1); ++y) {
            const uint32_t row = nx * (uint32_t(y) + ny * uint32_t(z));
            auto scan = [&](uint32_t b, uint32_t e) SW_VISIT {
                for (uint32_t j = b; j < e; ++j) {
                    if ((xi4 - Vec4Map(&pos_[j].x)).squaredNorm() >= reach2 || j == i) continue;
                    const model::vec3 d = xi - v3(pos_[j]);
                    fn(j, d, dot(d, d));
                }
            };
            const uint32_t b = cellStart_[row + uint32_t(x0)], e = cellStart_[row + uint32_t(x1) + 1];
            if (e - b <= SW_MAX_PER_CELL) {  // no cell of the row is crowded: the row at once
                scan(b, e);
                continue;
            }
            for (int x = x0; x <= x1; ++x) {  // each cell up to its first SW_MAX_PER_CELL
                const uint32_t cb = cellStart_[row + uint32_t(x)], ce = cellStart_[row + uint32_t(x) + 1];
                crowded |= ce - cb > SW_MAX_PER_CELL;
                scan(cb, std::min(ce, cb + SW_MAX_PER_CELL));
            }
        }
    return crowded;
}

}  // namespace sw
