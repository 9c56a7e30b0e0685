// Every particle within the cell size of particle i, in grid order (neighbours.glsl in the gl
// backend): from its neighbour list, or by scanning the 27 cells when the list overflowed; the
// same particles in the same order either way. Of a cell holding more than SW_MAX_PER_CELL
// particles only the first SW_MAX_PER_CELL (in grid order) are seen, so a visit costs at most
// 27 SW_MAX_PER_CELL tests however crowded the cells (buildGrid raises SW_FLAG_CROWDED_CELL), and
// a particle whose scan met such a cell keeps only the first SW_MAX_LISTED neighbours of its list
// (neighbourLists), so the passes after the lists visit at most SW_MAX_LISTED each.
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
    const uint32_t count = neighbourCount_[i];
    if (count > SW_MAX_LISTED) {
        scanCells(i, c, fn);
        return;
    }
    const model::vec3 xi = v3(pos_[i]);
    const uint32_t* list = &neighbours_[size_t(i) * SW_MAX_LISTED];
    for (uint32_t k = 0; k < count; ++k) {
        const uint32_t j = list[k];
        const model::vec3 d = xi - v3(pos_[j]);
        fn(j, d, dot(d, d));
    }
}

template <class Fn>
bool CpuBackend::scanCells(uint32_t i, const SimConstants& c, Fn&& fn) const {
    bool crowded = false;
    const uint32_t nx = c.u.gridDims.x, ny = c.u.gridDims.y, nz = c.u.gridDims.z;
    const uint32_t cell = cell_[i];
    const int cx = int(cell % nx), cy = int((cell / nx) % ny), cz = int(cell / (nx * ny));
    const model::vec3 xi = v3(pos_[i]);
    // The reach test runs on the padded 4-float positions (4th float always 0) in one SIMD step; it
    // is symmetric in i and j, and fn gets d and r2 from the same formula as forNeighbours.
    using Vec4Map = Eigen::Map<const Eigen::Vector4f, Eigen::Aligned16>;
    const Eigen::Vector4f xi4 = Vec4Map(&pos_[i].x);
    const float h2 = c.u.cellSize * c.u.cellSize;
    const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, int(nx) - 1);
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, int(nz) - 1); ++z)
        for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, int(ny) - 1); ++y) {
            const uint32_t row = nx * (uint32_t(y) + ny * uint32_t(z));
            auto scan = [&](uint32_t b, uint32_t e) SW_VISIT {
                for (uint32_t j = b; j < e; ++j) {
                    if ((xi4 - Vec4Map(&pos_[j].x)).squaredNorm() >= h2 || j == i) continue;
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
