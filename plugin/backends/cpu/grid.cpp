// Pass build_grid (grid.comp, move.comp stage 0 and neighbour_lists.comp in the gl backend): each
// particle's cell, a stable counting sort by cell, every particle array put in that order, and the
// neighbour lists.
#include "backends/cpu/neighbours.h"

namespace sw {

void CpuBackend::buildGrid(const SimConstants& c) {
    const uint32_t nx = c.u.gridDims.x, ny = c.u.gridDims.y, nz = c.u.gridDims.z;
    const size_t cells = size_t(nx) * ny * nz;
    if (cellStart_.size() != cells + 1) {
        cellStart_.assign(cells + 1, 0);
        cellCursor_.assign(cells, 0);
    }
    const float lo[3] = {c.u.domainMin.x, c.u.domainMin.y, c.u.domainMin.z};
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t i = b; i < e; ++i) {
            const F4& x = pos_[i];
            const uint32_t cx = model::axisCell(x.x, lo[0], c.u.cellSize, nx);
            const uint32_t cy = model::axisCell(x.y, lo[1], c.u.cellSize, ny);
            const uint32_t cz = model::axisCell(x.z, lo[2], c.u.cellSize, nz);
            cell_[i] = model::cellIndex(cx, cy, cz, nx, ny);
        }
    });
    // Counting sort, stable: count per cell, exclusive prefix sum, scatter in particle order.
    std::fill(cellStart_.begin(), cellStart_.end(), 0u);
    bool crowded = false;
    for (uint32_t i = 0; i < n_; ++i) crowded |= ++cellStart_[cell_[i] + 1] > SW_MAX_PER_CELL;
    if (crowded) flags_.fetch_or(SW_FLAG_CROWDED_CELL, std::memory_order_relaxed);
    for (size_t k = 0; k < cells; ++k) cellStart_[k + 1] += cellStart_[k];
    std::copy(cellStart_.begin(), cellStart_.end() - 1, cellCursor_.begin());
    for (uint32_t i = 0; i < n_; ++i) perm_[cellCursor_[cell_[i]]++] = i;
    permute(pos_, scratch4_);
    permute(vel_, scratch4_);
    permute(wet_, scratchF_);
    permute(water_, scratchU_);
    permute(radius_, scratchF_);
    permute(phase_, scratchB_);
    permute(id_, scratchU_);
    permute(cell_, scratchU_);
    if (c.model == SW_MODEL_STATIC) {
        permute(omega_, scratch4_);
        permuteContacts();
    }
    neighbourLists(c);
}

}  // namespace sw
