// Moving particle state (move.comp in the gl backend): build_grid's reorder into the sorted
// permutation, and compact, which removes absorbed fluid keeping the order of the rest.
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

// ------------------------------------------------------------------ pass: compact

void CpuBackend::compact(const SimConstants&) {
    // Each survivor's new index (the order is kept), for the neighbour lists.
    constexpr uint32_t kRemoved = 0xFFFFFFFFu;
    uint32_t out = 0, gridKept = 0;
    for (uint32_t i = 0; i < n_; ++i) {
        if (i == gridCount_) gridKept = out;  // the rebuild's survivors: still the first ones
        newIndex_[i] = dead_[i] ? kRemoved : out++;
    }
    if (out == n_) return;
    gridCount_ = gridCount_ < n_ ? gridKept : out;
    gridCounted_ = false;  // the rebuild's cells name places that move now (listsAround counts them again)
    dropAround();  // this substep's lists are done with; the particles move
    out = 0;
    for (uint32_t i = 0; i < n_; ++i) {
        if (dead_[i]) continue;
        if (out != i) {
            listBlock_[out] = listBlock_[i];
            listBegin_[out] = listBegin_[i];
            listLen_[out] = listLen_[i];
            listFrom_[out] = listFrom_[i];
            listPartial_[out] = listPartial_[i];
            // Only the state that lives on; accelerations, densities and cells are recomputed.
            pos_[out] = pos_[i]; vel_[out] = vel_[i]; omega_[out] = omega_[i];
            wet_[out] = wet_[i]; water_[out] = water_[i]; radius_[out] = radius_[i];
            phase_[out] = phase_[i]; id_[out] = id_[i];
            if (maxContacts_ > 0) {  // the contact history's place (fluid has none)
                contactBlock_[out] = contactBlock_[i];
                contactBegin_[out] = contactBegin_[i];
                contactLen_[out] = contactLen_[i];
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
