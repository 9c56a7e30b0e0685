// Pass build_grid (grid.comp, move.comp stage 0 and neighbour_lists.comp in the gl backend): when
// the neighbour lists no longer hold (listsStillHold), each particle's cell, a stable counting sort
// by cell, every particle array put in that order, and new lists; otherwise nothing moves and the
// lists of the last rebuild serve, filtered by the distance in every pass (forNeighbours).
#include "backends/cpu/neighbours.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sw {

bool CpuBackend::listsStillHold(const SimConstants& c) {
    if (!listsValid_ || listReach_ != c.u.cellSize || listSkin_ <= 0.0f) return false;
    // The largest displacement since the rebuild: a max, so the same for any thread count.
    std::atomic<uint32_t> worst{0};  // the bits of a non-negative float order as the float
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        float m = 0.0f;
        for (uint32_t i = b; i < e; ++i) {
            const model::vec3 d = v3(pos_[i]) - v3(listFrom_[i]);
            m = std::max(m, dot(d, d));
        }
        uint32_t bits;
        std::memcpy(&bits, &m, sizeof bits);
        uint32_t seen = worst.load(std::memory_order_relaxed);
        while (bits > seen && !worst.compare_exchange_weak(seen, bits, std::memory_order_relaxed)) {}
    });
    float moved2;
    const uint32_t bits = worst.load();
    std::memcpy(&moved2, &bits, sizeof moved2);
    // Two particles each within half the skin of where they were cannot have closed the skin.
    const float half = 0.5f * listSkin_;
    return moved2 < half * half;  // false for NaN
}

size_t CpuBackend::gridCells(const SimConstants& c, float cellSize) const {
    uint32_t dims[3];
    gridDimsFor(c, cellSize, dims);
    return size_t(dims[0]) * dims[1] * dims[2];
}

void CpuBackend::gridDimsFor(const SimConstants& c, float cellSize, uint32_t dims[3]) const {
    const float lo[3] = {c.u.domainMin.x, c.u.domainMin.y, c.u.domainMin.z};
    const float hi[3] = {c.u.domainMax.x, c.u.domainMax.y, c.u.domainMax.z};
    for (int a = 0; a < 3; ++a) dims[a] = std::max<uint32_t>(1, uint32_t(std::ceil((hi[a] - lo[a]) / cellSize)));
}

void CpuBackend::allocateGrid(const SimConstants& c, float cellSize) {
    const size_t cells = gridCells(c, cellSize);
    if (cellStart_.size() == cells + 1) return;
    // Within the capacity of an earlier grid (the lists' two cell sizes, with a skin and without):
    // no allocation, so that a step's rollback, which may go back to the other size, cannot fail.
    if (cellStart_.capacity() >= cells + 1 && cellCursor_.capacity() >= cells) {
        cellStart_.resize(cells + 1);
        cellCursor_.resize(cells);
        return;
    }
    std::vector<uint32_t> start(cells + 1, 0), cursor(cells, 0);  // both or neither (this can run out of memory)
    start.reserve(std::max(cellStart_.capacity(), cells + 1));    // keeps the larger of the two sizes
    cursor.reserve(std::max(cellCursor_.capacity(), cells));
    cellStart_.swap(start);
    cellCursor_.swap(cursor);
}

bool CpuBackend::countCells(const SimConstants& c, float cellSize) {
    gridDimsFor(c, cellSize, gridDims_);
    const uint32_t nx = gridDims_[0], ny = gridDims_[1], nz = gridDims_[2];
    const size_t cells = size_t(nx) * ny * nz;
    const float lo[3] = {c.u.domainMin.x, c.u.domainMin.y, c.u.domainMin.z};
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t i = b; i < e; ++i) {
            const F4& x = pos_[i];
            const uint32_t cx = model::axisCell(x.x, lo[0], cellSize, nx);
            const uint32_t cy = model::axisCell(x.y, lo[1], cellSize, ny);
            const uint32_t cz = model::axisCell(x.z, lo[2], cellSize, nz);
            cell_[i] = model::cellIndex(cx, cy, cz, nx, ny);
        }
    });
    // Count per cell, then the exclusive prefix sum: cellStart_[k] is where cell k begins.
    std::fill(cellStart_.begin(), cellStart_.end(), 0u);
    bool crowded = false;
    for (uint32_t i = 0; i < n_; ++i) crowded |= ++cellStart_[cell_[i] + 1] > SW_MAX_PER_CELL;
    for (size_t k = 0; k < cells; ++k) cellStart_[k + 1] += cellStart_[k];
    return crowded;
}

void CpuBackend::buildGrid(const SimConstants& c) {
    if (listsStillHold(c)) {
        ++listLife_;
        return;
    }
    // From here the particles move: the old lists no longer hold until new ones are built (an
    // exception below, out of memory, leaves them invalid, and the next substep rebuilds).
    listsValid_ = false;
    // The skin of this rebuild: none once lists with one served fewer than kSkinMinLife substeps,
    // until kSkinRetry rebuilds later (decided from the state alone: any thread count, same lists).
    const bool skin = listSkin_ > 0.0f ? listLife_ >= kSkinMinLife : sinceSkinTry_ + 1 >= kSkinRetry;
    const float skinWidth = skin ? kSkin * c.u.R : 0.0f;
    const float cellSize = c.u.cellSize + skinWidth;
    allocateGrid(c, cellSize);
    if (skin) sinceSkinTry_ = 0;
    else if (!(listSkin_ > 0.0f)) ++sinceSkinTry_;  // counted between rebuilds without a skin
    listSkin_ = skinWidth;
    listLife_ = 1;
    if (countCells(c, cellSize)) flags_.fetch_or(SW_FLAG_CROWDED_CELL, std::memory_order_relaxed);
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
        permute(contactBlock_, scratchU_);
        permute(contactBegin_, scratchU_);
        permute(contactLen_, scratchU_);
    }
    neighbourLists(c);
    std::copy_n(pos_.begin(), n_, listFrom_.begin());
    listReach_ = c.u.cellSize;
    listsValid_ = true;
}

}  // namespace sw
