// Pass build_grid, its last part (neighbour_lists.comp): each particle lists every other particle
// within the reach plus the skin in the 27 cells around it, in grid order, kept until the lists
// stop holding (buildGrid). A particle next to a cell of more than SW_MAX_PER_CELL keeps the first
// SW_MAX_LISTED of them.
#include "backends/cpu/neighbours.h"

namespace sw {

void CpuBackend::neighbourLists(const SimConstants& c) {
    const float skin = listSkin_;
    const uint32_t blocks = (n_ + kListBlock - 1) / kListBlock;
    // Blocks of kListBlock particles each: split among the threads however few they are.
    pool_.parallelFor(blocks, [&](uint32_t bb, uint32_t be) {
        for (uint32_t block = bb; block < be; ++block) {
            std::vector<uint32_t>& out = listBlocks_[block];
            out.clear();
            const uint32_t end = std::min(n_, (block + 1) * kListBlock);
            for (uint32_t i = block * kListBlock; i < end; ++i) {
                const size_t begin = out.size();
                if (i >= gridCount_) {  // came in after the rebuild (a snapshot's): listsAround lists it
                    listBlock_[i] = block;
                    listBegin_[i] = uint32_t(begin);
                    listLen_[i] = 0;
                    listPartial_[i] = 0;
                    continue;
                }
                const float reach = listReach(i, c) + skin;
                const bool crowded =
                    scanCells(i, reach * reach, [&](uint32_t j, const model::vec3&, float) SW_VISIT { out.push_back(j); });
                // Next to a crowded cell: the first SW_MAX_LISTED only.
                if (crowded && out.size() - begin > SW_MAX_LISTED) out.resize(begin + SW_MAX_LISTED);
                listBlock_[i] = block;
                listBegin_[i] = uint32_t(begin);
                listLen_[i] = uint32_t(out.size() - begin);
                listPartial_[i] = crowded ? 1 : 0;
            }
        }
    }, 2);
}

}  // namespace sw
