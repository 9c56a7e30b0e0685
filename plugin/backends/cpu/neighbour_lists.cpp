// Pass build_grid, its last part (neighbour_lists.comp): each particle lists every other particle
// within the cell size in the 27 cells around it, in grid order; valid until integrate moves them.
// A particle next to a cell of more than SW_MAX_PER_CELL keeps the first SW_MAX_LISTED of them.
#include "backends/cpu/neighbours.h"

namespace sw {

void CpuBackend::neighbourLists(const SimConstants& c) {
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t i = b; i < e; ++i) {
            uint32_t* list = &neighbours_[size_t(i) * SW_MAX_LISTED];
            uint32_t count = 0;
            const bool crowded = scanCells(i, c, [&](uint32_t j, const model::vec3&, float) SW_VISIT {
                if (count < SW_MAX_LISTED) list[count] = j;
                ++count;
            });
            // Next to a crowded cell: the first SW_MAX_LISTED only, never the scan again.
            neighbourCount_[i] = crowded ? std::min<uint32_t>(count, SW_MAX_LISTED) : count;
        }
    });
}

}  // namespace sw
