// Pass build_grid (grid.comp, move.comp stage 0 and neighbour_lists.comp in the gl backend): when
// the neighbour lists no longer hold (listsHold), each particle's cell, a stable counting sort
// by cell, every particle array put in that order, and new lists; otherwise nothing moves and the
// lists of the last rebuild serve, filtered by the distance in every pass (forNeighbours), with
// lists of this substep for the few particles that moved past half the skin and those near them
// (listsAround).
#include "backends/cpu/neighbours.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sw {

CpuBackend::Hold CpuBackend::listsHold(const SimConstants& c) {
    if (!listsValid_ || listReach_ != c.u.cellSize || listSkin_ <= 0.0f) return Hold::kNone;
    // Who has moved half the skin since the rebuild: two particles each within half the skin of
    // where they were cannot have closed the skin. A flag each, then their list in index order: the
    // same for any thread count.
    const float half = 0.5f * listSkin_, half2 = half * half;
    std::atomic<uint32_t> fastCount{0}, fastGrains{0}, grainCount{0};
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        uint32_t count = 0, fastSand = 0, sand = 0;
        for (uint32_t i = b; i < e; ++i) {
            const model::vec3 d = v3(pos_[i]) - v3(listFrom_[i]);
            const bool fast = i >= gridCount_ || !(dot(d, d) < half2);  // NaN too
            const bool grain = phase_[i] == SW_PHASE_SAND;
            fast_[i] = fast ? 1 : 0;
            count += fast ? 1u : 0u;
            fastSand += fast && grain ? 1u : 0u;
            sand += grain ? 1u : 0u;
        }
        fastCount.fetch_add(count, std::memory_order_relaxed);
        fastGrains.fetch_add(fastSand, std::memory_order_relaxed);
        grainCount.fetch_add(sand, std::memory_order_relaxed);
    });
    const uint32_t fast = fastCount.load();
    if (fast == 0) return Hold::kAll;
    // Lists around the fast ones only for a little fluid moving past sand that holds still (a
    // stream on a bed): a grain that moved half the skin makes a rebuild, and so does any motion in
    // a world of fluid alone, so that those scenes sum in the order of a rebuild as before (a
    // lattice block's symmetry holds bit for bit only so; a sloshing tank's speed after 3 s moved
    // from 0.022 to 0.032 m/s with lists around its fast particles).
    if (fast > n_ / kFewFast || fastGrains.load() > 0 || grainCount.load() == 0) return Hold::kNone;
    fastIdx_.clear();
    for (uint32_t i = 0; i < n_; ++i)
        if (fast_[i]) fastIdx_.push_back(i);
    return Hold::kAround;
}

void CpuBackend::dropAround() {
    if (!around_) return;
    for (uint32_t i : aroundIdx_) inAround_[i] = 0;
    around_ = false;
}

void CpuBackend::listsAround(const SimConstants& c) {
    const float cellSize = listReach_ + listSkin_;
    if (!gridCounted_) {  // after a compaction: the rebuild's cells, counted again where its particles are now
        pos_.swap(listFrom_);
        countCells(c, cellSize, gridCount_);
        pos_.swap(listFrom_);
        gridCounted_ = true;
    }
    const uint32_t nx = gridDims_[0], ny = gridDims_[1], nz = gridDims_[2];
    const float lo[3] = {c.u.domainMin.x, c.u.domainMin.y, c.u.domainMin.z};
    auto cellNow = [&](uint32_t i, int out[3]) {
        const F4& x = pos_[i];
        out[0] = int(model::axisCell(x.x, lo[0], cellSize, nx));
        out[1] = int(model::axisCell(x.y, lo[1], cellSize, ny));
        out[2] = int(model::axisCell(x.z, lo[2], cellSize, nz));
    };
    auto cellIndex = [&](int x, int y, int z) { return uint32_t(x) + nx * (uint32_t(y) + ny * uint32_t(z)); };
    // The fast particles by their cells now.
    fastCells_.clear();
    for (uint32_t i : fastIdx_) {
        int cc[3];
        cellNow(i, cc);
        fastCells_.push_back({cellIndex(cc[0], cc[1], cc[2]), i});
    }
    std::sort(fastCells_.begin(), fastCells_.end());
    // aroundSlow: fn(j) for each particle of the rebuild's grid (not fast: their places there are
    // old) in the 27 cells around cc, in grid order, each cell up to its first SW_MAX_PER_CELL; true
    // where a cell was crowded. aroundFast: fn(j) for each fast particle in those cells now, by cell
    // and index.
    auto forCells = [&](const int cc[3], auto&& visit) {  // the 27 cells around cc, in index order
        for (int z = std::max(cc[2] - 1, 0); z <= std::min(cc[2] + 1, int(nz) - 1); ++z)
            for (int y = std::max(cc[1] - 1, 0); y <= std::min(cc[1] + 1, int(ny) - 1); ++y)
                for (int x = std::max(cc[0] - 1, 0); x <= std::min(cc[0] + 1, int(nx) - 1); ++x) visit(cellIndex(x, y, z));
    };
    auto aroundSlow = [&](const int cc[3], auto&& fn) {
        bool crowded = false;
        forCells(cc, [&](uint32_t cell) {
            const uint32_t cb = cellStart_[cell], ce = cellStart_[cell + 1];
            crowded |= ce - cb > SW_MAX_PER_CELL;
            for (uint32_t j = cb; j < std::min(ce, cb + SW_MAX_PER_CELL); ++j)
                if (!fast_[j]) fn(j);
        });
        return crowded;
    };
    auto aroundFast = [&](const int cc[3], auto&& fn) {  // a row of up to three cells is a run of cell indices: one search a row
        for (int z = std::max(cc[2] - 1, 0); z <= std::min(cc[2] + 1, int(nz) - 1); ++z)
            for (int y = std::max(cc[1] - 1, 0); y <= std::min(cc[1] + 1, int(ny) - 1); ++y) {
                const uint32_t first = cellIndex(std::max(cc[0] - 1, 0), y, z);
                const uint32_t last = cellIndex(std::min(cc[0] + 1, int(nx) - 1), y, z);
                auto it = std::lower_bound(fastCells_.begin(), fastCells_.end(), std::make_pair(first, 0u));
                for (; it != fastCells_.end() && it->first <= last; ++it) fn(it->second);
            }
    };
    // Who gets a list of this substep: the fast, and every particle within the grid's reach of one
    // (the largest of the reaches) now, with the fast ones near it (nearPairs_: (slow j, fast i),
    // sorted below by j, each j's fast ones in index order). A particle left out has no fast one
    // within its reach, and its other neighbours are in its rebuild's list.
    // Found by blocks of kNearBlock fast particles, one thread each, each block's pairs in its own
    // vector, then joined in the blocks' order: the pairs in fastIdx_'s order, for any thread count.
    // The same scan keeps, for the fast one's own list below, the slow ones within its reach
    // (fastSlow_: the k-th fast one's from fastSlowBegin_[k] of its block's vector to the next
    // one's begin, or the vector's end for a block's last, in scan order).
    const float reach2 = c.u.cellSize * c.u.cellSize;
    const uint32_t fastCount = uint32_t(fastIdx_.size());
    constexpr uint32_t kNearBlock = 32;  // a few hundred fast particles still split among the threads
    const uint32_t nearBlocks = (fastCount + kNearBlock - 1) / kNearBlock;
    if (nearBlocks_.size() < nearBlocks) nearBlocks_.resize(nearBlocks);
    if (fastSlow_.size() < nearBlocks) fastSlow_.resize(nearBlocks);
    // Each on its own: an allocation that fails leaves the others as they were.
    if (fastSlowBegin_.size() < fastCount) fastSlowBegin_.resize(fastCount);
    if (fastCrowded_.size() < fastCount) fastCrowded_.resize(fastCount);
    pool_.parallelFor(nearBlocks, [&](uint32_t bb, uint32_t be) {
        for (uint32_t block = bb; block < be; ++block) {
            std::vector<std::pair<uint32_t, uint32_t>>& out = nearBlocks_[block];
            std::vector<uint32_t>& slow = fastSlow_[block];
            out.clear();
            slow.clear();
            const uint32_t last = std::min(fastCount, (block + 1) * kNearBlock);
            for (uint32_t k = block * kNearBlock; k < last; ++k) {
                const uint32_t i = fastIdx_[k];
                const float reach = listReach(i, c), r2 = reach * reach;
                int cc[3];
                cellNow(i, cc);
                const model::vec3 xi = v3(pos_[i]);
                fastSlowBegin_[k] = uint32_t(slow.size());
                fastCrowded_[k] = aroundSlow(cc, [&](uint32_t j) {
                    const model::vec3 d = xi - v3(pos_[j]);
                    const float d2 = dot(d, d);
                    if (d2 < reach2) out.push_back({j, i});
                    if (d2 < r2) slow.push_back(j);
                }) ? 1 : 0;
            }
        }
    }, 2);
    nearPairs_.clear();
    for (uint32_t block = 0; block < nearBlocks; ++block)
        nearPairs_.insert(nearPairs_.end(), nearBlocks_[block].begin(), nearBlocks_[block].end());
    for (uint32_t i : fastIdx_) inAround_[i] = 1;
    for (const std::pair<uint32_t, uint32_t>& p : nearPairs_) inAround_[p.first] = 1;
    aroundIdx_.clear();
    for (uint32_t i = 0; i < n_; ++i)
        if (inAround_[i]) aroundIdx_.push_back(i);
    around_ = true;
    // The pairs by their slow particle, in the fast ones' order (a stable sort).
    std::stable_sort(nearPairs_.begin(), nearPairs_.end(),
                     [](const std::pair<uint32_t, uint32_t>& a, const std::pair<uint32_t, uint32_t>& b) { return a.first < b.first; });
    // Their lists (no skin: they serve this substep): a fast particle's, every particle within its
    // reach now; another's, its rebuild's list without the fast ones, then the fast ones near it.
    const uint32_t count = uint32_t(aroundIdx_.size());
    const uint32_t blocks = (count + kListBlock - 1) / kListBlock;
    if (aroundBlocks_.size() < blocks) aroundBlocks_.resize(blocks);
    pool_.parallelFor(blocks, [&](uint32_t bb, uint32_t be) {
        for (uint32_t block = bb; block < be; ++block) {
            std::vector<uint32_t>& out = aroundBlocks_[block];
            out.clear();
            const uint32_t first = block * kListBlock, last = std::min(count, (block + 1) * kListBlock);
            auto pair = std::lower_bound(nearPairs_.begin(), nearPairs_.end(), std::make_pair(aroundIdx_[first], 0u),
                                         [](const std::pair<uint32_t, uint32_t>& a, const std::pair<uint32_t, uint32_t>& b) {
                                             return a.first < b.first;
                                         });
            // The place in fastIdx_ of the next fast one (both lists are in index order).
            uint32_t fastK = uint32_t(std::lower_bound(fastIdx_.begin(), fastIdx_.end(), aroundIdx_[first]) - fastIdx_.begin());
            for (uint32_t k = first; k < last; ++k) {
                const uint32_t i = aroundIdx_[k];
                const size_t begin = out.size();
                bool crowded;
                if (fast_[i]) {
                    // The slow ones the search above found within its reach, then the fast ones.
                    const uint32_t place = fastK++;
                    const std::vector<uint32_t>& slow = fastSlow_[place / kNearBlock];
                    const bool lastOfBlock = (place + 1) % kNearBlock == 0 || place + 1 == fastCount;
                    out.insert(out.end(), slow.begin() + fastSlowBegin_[place],
                               lastOfBlock ? slow.end() : slow.begin() + fastSlowBegin_[place + 1]);
                    crowded = fastCrowded_[place] != 0;
                    const float reach = listReach(i, c), r2 = reach * reach;
                    const model::vec3 xi = v3(pos_[i]);
                    int cc[3];
                    cellNow(i, cc);
                    aroundFast(cc, [&](uint32_t j) {
                        const model::vec3 d = xi - v3(pos_[j]);
                        if (j != i && dot(d, d) < r2) out.push_back(j);
                    });
                    if (crowded && out.size() - begin > SW_MAX_LISTED) out.resize(begin + SW_MAX_LISTED);
                    // In the order of the arrays, as every list of a rebuild is (its scan of the 27
                    // cells visits them in index order): the same order of sums around a fast
                    // particle as anywhere else, so a symmetric arrangement (the lattice) stays
                    // symmetric.
                    std::sort(out.begin() + long(begin), out.end());
                } else {
                    // The rebuild's list is in index order, and so are the fast ones near i (in
                    // fastIdx_'s order): merged, they are in that order too.
                    const uint32_t* list = listBlocks_[listBlock_[i]].data() + listBegin_[i];
                    const uint32_t len = listLen_[i];
                    uint32_t q = 0;
                    for (; pair != nearPairs_.end() && pair->first == i; ++pair) {
                        for (; q < len && list[q] < pair->second; ++q)
                            if (!fast_[list[q]]) out.push_back(list[q]);
                        out.push_back(pair->second);
                    }
                    for (; q < len; ++q)
                        if (!fast_[list[q]]) out.push_back(list[q]);
                    crowded = listPartial_[i] != 0;
                }
                aroundBlock_[i] = block;
                aroundBegin_[i] = uint32_t(begin);
                aroundLen_[i] = uint32_t(out.size() - begin);
                aroundPartial_[i] = crowded ? 1 : 0;
            }
        }
    }, 2);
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

bool CpuBackend::countCells(const SimConstants& c, float cellSize, uint32_t count) {
    gridDimsFor(c, cellSize, gridDims_);
    const uint32_t nx = gridDims_[0], ny = gridDims_[1], nz = gridDims_[2];
    const size_t cells = size_t(nx) * ny * nz;
    const float lo[3] = {c.u.domainMin.x, c.u.domainMin.y, c.u.domainMin.z};
    pool_.parallelFor(count, [&](uint32_t b, uint32_t e) {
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
    for (uint32_t i = 0; i < count; ++i) crowded |= ++cellStart_[cell_[i] + 1] > SW_MAX_PER_CELL;
    for (size_t k = 0; k < cells; ++k) cellStart_[k + 1] += cellStart_[k];
    return crowded;
}

void CpuBackend::buildGrid(const SimConstants& c) {
    dropAround();
    const Hold hold = listsHold(c);
    if (hold != Hold::kNone) {
        ++listLife_;
        if (hold == Hold::kAround) listsAround(c);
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
    gridCount_ = n_;
    gridCounted_ = true;
    if (countCells(c, cellSize, n_)) flags_.fetch_or(SW_FLAG_CROWDED_CELL, std::memory_order_relaxed);
    std::copy(cellStart_.begin(), cellStart_.end() - 1, cellCursor_.begin());
    for (uint32_t i = 0; i < n_; ++i) perm_[cellCursor_[cell_[i]]++] = i;
    // The accelerations and the water roles are each substep's own (forces and every transfer write
    // them before they are read), so they serve as the 4-float and the byte scratch here.
    permute(pos_, acc_);
    permute(vel_, acc_);
    permute(wet_, scratchF_);
    permute(water_, scratchU_);
    permute(radius_, scratchF_);
    permute(phase_, role_);
    permute(id_, scratchU_);
    permute(cell_, scratchU_);
    if (c.model == SW_MODEL_STATIC) {
        permute(omega_, acc_);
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
