// Moving particle state (move.comp in the gl backend): build_grid's reorder into the sorted
// permutation, with each grain's contact slots, and compact, which removes absorbed fluid keeping
// the order of the rest.
#include "backends/cpu/cpu_backend.h"

#include <algorithm>

namespace sw {

template <class T>
void CpuBackend::permute(std::vector<T>& data, std::vector<T>& scratch) {
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t k = b; k < e; ++k) scratch[k] = data[perm_[k]];
    });
    data.swap(scratch);
}

template void CpuBackend::permute(std::vector<F4>&, std::vector<F4>&);
template void CpuBackend::permute(std::vector<float>&, std::vector<float>&);
template void CpuBackend::permute(std::vector<uint32_t>&, std::vector<uint32_t>&);
template void CpuBackend::permute(std::vector<uint8_t>&, std::vector<uint8_t>&);

// Moves each grain's contact slots with it (phase_ is already in the new order). Only the slots in
// use travel, plus the end marker; fluid particles have none.
void CpuBackend::permuteContacts() {
    const uint32_t K = maxContacts_;
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t k = b; k < e; ++k) {
            if (phase_[k] != SW_PHASE_SAND) continue;
            const size_t from = size_t(perm_[k]) * K, to = size_t(k) * K;
            uint32_t used = 0;
            while (used < K && contactKey_[from + used] != SW_NO_CONTACT) ++used;
            std::copy_n(&contactKey_[from], std::min(used + 1, K), &contactKeyScratch_[to]);
            std::copy_n(&contactXi_[from], used, &contactXiScratch_[to]);
            std::copy_n(&contactRoll_[from], used, &contactRollScratch_[to]);
        }
    });
    contactKey_.swap(contactKeyScratch_);
    contactXi_.swap(contactXiScratch_);
    contactRoll_.swap(contactRollScratch_);
}

// ------------------------------------------------------------------ pass: compact

void CpuBackend::compact(const SimConstants&) {
    // Each survivor's new index (the order is kept), for the neighbour lists.
    constexpr uint32_t kRemoved = 0xFFFFFFFFu;
    uint32_t out = 0;
    for (uint32_t i = 0; i < n_; ++i) newIndex_[i] = dead_[i] ? kRemoved : out++;
    if (out == n_) return;
    out = 0;
    for (uint32_t i = 0; i < n_; ++i) {
        if (dead_[i]) continue;
        if (out != i) {
            listBlock_[out] = listBlock_[i];
            listBegin_[out] = listBegin_[i];
            listLen_[out] = listLen_[i];
            listFrom_[out] = listFrom_[i];
            // Only the state that lives on; accelerations, densities and cells are recomputed.
            pos_[out] = pos_[i]; vel_[out] = vel_[i]; omega_[out] = omega_[i];
            wet_[out] = wet_[i]; water_[out] = water_[i]; radius_[out] = radius_[i];
            phase_[out] = phase_[i]; id_[out] = id_[i];
            if (phase_[i] == SW_PHASE_SAND) {  // only grains have contact slots
                const size_t from = size_t(i) * maxContacts_, to = size_t(out) * maxContacts_;
                std::copy_n(&contactKey_[from], maxContacts_, &contactKey_[to]);
                std::copy_n(&contactXi_[from], maxContacts_, &contactXi_[to]);
                std::copy_n(&contactRoll_[from], maxContacts_, &contactRoll_[to]);
            }
        }
        dead_[out] = 0;
        ++out;
    }
    n_ = out;
    // The lists of the survivors, renumbered in place, the removed dropped (still in index order).
    if (listsValid_)
        pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
            for (uint32_t i = b; i < e; ++i) {
                uint32_t* list = listBlocks_[listBlock_[i]].data() + listBegin_[i];
                uint32_t kept = 0;
                for (uint32_t k = 0; k < listLen_[i]; ++k) {
                    const uint32_t j = newIndex_[list[k]];
                    if (j != kRemoved) list[kept++] = j;
                }
                listLen_[i] = kept;
            }
        });
}

}  // namespace sw
