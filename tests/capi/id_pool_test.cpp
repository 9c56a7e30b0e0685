// The id pool behind every handle of the API (worlds, emitters, colliders, hosted worlds):
// white-box, on plugin/core/id_pool.h. The ids it hands out are the ones the public API returns,
// so their sequence is fixed: lowest free slot first, generation 1 on a slot's first use and one
// more on each reuse; stale, null and out-of-range ids find nothing.
#include "core/id_pool.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace {

int g_failed = 0;

#define CHECK(cond)                                                       \
    do {                                                                  \
        if (!(cond)) {                                                    \
            std::printf("%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
            ++g_failed;                                                   \
        }                                                                 \
    } while (0)

bool same(sw::SlotId id, uint32_t slot, uint32_t generation) { return id.slot == slot && id.generation == generation; }

void idsFollowTheSlotAndGenerationSequence() {
    sw::IdPool<std::string> pool;
    CHECK(pool.empty());
    CHECK(same(pool.acquire("a"), 0, 1));
    CHECK(same(pool.acquire("b"), 1, 1));
    CHECK(same(pool.acquire("c"), 2, 1));
    CHECK(!pool.empty());
    CHECK(pool.release(1) == "b");
    CHECK(pool.release(0) == "a");
    CHECK(same(pool.acquire("d"), 0, 2));  // the lowest free slot, its next generation
    CHECK(same(pool.acquire("e"), 1, 2));
    CHECK(same(pool.acquire("f"), 3, 1));  // none free: a new slot
    pool.release(0);
    CHECK(same(pool.acquire("g"), 0, 3));
    CHECK(same(pool.acquire("h"), 4, 1));
}

void lookupsFindOnlyTheLiveGeneration() {
    sw::IdPool<int> pool;
    const sw::SlotId a = pool.acquire(10);
    const sw::SlotId b = pool.acquire(20);
    CHECK(pool.find(a.slot, a.generation) && *pool.find(a.slot, a.generation) == 10);
    CHECK(pool.find(b.slot, b.generation) && *pool.find(b.slot, b.generation) == 20);
    CHECK(!pool.find(a.slot, a.generation + 1));  // not yet handed out
    CHECK(!pool.find(a.slot, 0));
    CHECK(!pool.find(2, 1));                      // out of range
    CHECK(!pool.find(UINT32_MAX, 1));
    pool.release(a.slot);
    CHECK(!pool.find(a.slot, a.generation));      // destroyed
    const sw::SlotId c = pool.acquire(30);
    CHECK(c.slot == a.slot && c.generation == a.generation + 1);
    CHECK(!pool.find(a.slot, a.generation));      // stale: the slot holds the next generation
    CHECK(pool.find(c.slot, c.generation) && *pool.find(c.slot, c.generation) == 30);
    const sw::IdPool<int>& view = pool;
    CHECK(view.find(c.slot, c.generation) == pool.find(c.slot, c.generation));
}

void publicIndicesAreSlotPlusOne() {
    CHECK((sw::SlotId{0, 1}.index1() == 1));
    CHECK((sw::SlotId{6, 2}.index1() == 7));
    CHECK(sw::slotOfIndex1(1) == 0);
    CHECK(sw::slotOfIndex1(7) == 6);
    sw::IdPool<int> pool;
    const sw::SlotId a = pool.acquire(1);
    CHECK(pool.find(sw::slotOfIndex1(a.index1()), a.generation) != nullptr);
    CHECK(pool.find(sw::slotOfIndex1(0), a.generation) == nullptr);  // the null handle
}

void iterationVisitsLiveSlotsInOrder() {
    sw::IdPool<std::unique_ptr<int>> pool;
    for (int k = 0; k < 5; ++k) pool.acquire(std::make_unique<int>(k));
    std::unique_ptr<int> gone = pool.release(1);
    CHECK(gone && *gone == 1);
    pool.release(3);
    std::vector<uint32_t> slots;
    std::vector<int> values;
    pool.forEachLive([&](sw::SlotId id, std::unique_ptr<int>& v) {
        slots.push_back(id.slot);
        values.push_back(*v);
        CHECK(id.generation == 1);
    });
    CHECK((slots == std::vector<uint32_t>{0, 2, 4}));
    CHECK((values == std::vector<int>{0, 2, 4}));
    pool.clear();
    CHECK(pool.empty());
    CHECK(same(pool.acquire(nullptr), 0, 1));  // clear() forgets the generations too
}

}  // namespace

int main() {
    idsFollowTheSlotAndGenerationSequence();
    lookupsFindOnlyTheLiveGeneration();
    publicIndicesAreSlotPlusOne();
    iterationVisitsLiveSlotsInOrder();
    std::printf("id pool: %d failed\n", g_failed);
    return g_failed ? 1 : 0;
}
