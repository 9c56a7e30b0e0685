// Passes absorb and spread (transfer.comp): one transfer of water from givers to receivers as
// three gathers (paper section 5), in integer water units so that what receivers gain is exactly
// what givers lose. The roles and shares are the model's (plugin/model/units.glsl):
//  count:  each giver counts the receivers it pairs with and splits what it gives among them;
//          the remainder of the division goes to its first receiver.
//  gather: each receiver sums its offers; if they would overflow w_max it takes the same fraction
//          of every offer (rounded down) and fills up to at most w_max.
//  settle: each giver recomputes what each receiver took and loses exactly that.
#include "backends/cpu/neighbours.h"

namespace sw {

template <class IsPair, class GiveUnits>
void CpuBackend::transferWater(const SimConstants& c, bool spreading, IsPair&& isPair, GiveUnits&& giveUnits) {
    const uint32_t thUnits = toWaterUnits(c.u.w_threshold), maxUnits = toWaterUnits(c.u.w_max);
    std::atomic<uint32_t> roles{0};
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        uint32_t seen = 0;
        for (uint32_t i = b; i < e; ++i) {
            const uint32_t r = model::waterRole(spreading, phase_[i], water_[i], thUnits);
            role_[i] = uint8_t(r);
            recvCount_[i] = 0;
            offeredTo_[i].store(0, std::memory_order_relaxed);
            seen |= 1u << r;
        }
        roles.fetch_or(seen, std::memory_order_relaxed);
    });
    const uint32_t both = (1u << SW_ROLE_RECEIVER) | (1u << SW_ROLE_GIVER);
    if ((roles.load() & both) != both) return;
    // A pair both sides see: next to a crowded cell a list may hold a neighbour that does not hold
    // it back, and water offered along such a pair would be given and never taken. Particles of
    // partial lists exchange no water until the crowd clears (transfer.comp does the same).
    auto paired = [&](uint32_t i, uint32_t j, float r2) {
        return !partialList(i) && !partialList(j) && isPair(i, j, r2);
    };
    auto offer = [&](uint32_t giver, uint32_t receiver) -> uint32_t {
        return model::offerTo(offerShare_[giver], offerRest_[giver], firstReceiver_[giver], receiver);
    };
    auto taken = [&](uint32_t amount, uint32_t receiver) -> uint32_t {
        return model::takenShare(amount, offered_[receiver], room_[receiver]);
    };
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {  // count
        for (uint32_t i = b; i < e; ++i) {
            if (role_[i] != SW_ROLE_GIVER) continue;
            uint32_t count = 0, first = 0;
            forNeighbours(i, c, [&](uint32_t j, const model::vec3&, float r2) SW_VISIT {
                if (role_[j] != SW_ROLE_RECEIVER || !paired(i, j, r2)) return;
                if (count++ == 0) first = j;
                offeredTo_[j].store(1, std::memory_order_relaxed);
            });
            if (count == 0) continue;
            const uint32_t give = std::min(water_[i], giveUnits(i));
            recvCount_[i] = count;
            firstReceiver_[i] = first;
            offerShare_[i] = model::offerShare(give, count);
            offerRest_[i] = model::offerRest(give, count);
        }
    });
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {  // gather
        for (uint32_t j = b; j < e; ++j) {
            // A receiver no giver paired with has no offer: nothing to sum (its offered_ and room_
            // are never read, as settle asks only the receivers its givers paired with).
            if (role_[j] != SW_ROLE_RECEIVER || !offeredTo_[j].load(std::memory_order_relaxed)) continue;
            uint64_t total = 0;
            forNeighbours(j, c, [&](uint32_t i, const model::vec3&, float r2) SW_VISIT {
                if (role_[i] == SW_ROLE_GIVER && recvCount_[i] && paired(i, j, r2)) total += offer(i, j);
            });
            const uint32_t room = model::waterRoom(water_[j], maxUnits);
            offered_[j] = total;
            room_[j] = room;
            if (total == 0) continue;
            uint64_t gain = total;
            if (total > room) {
                gain = 0;
                forNeighbours(j, c, [&](uint32_t i, const model::vec3&, float r2) SW_VISIT {
                    if (role_[i] == SW_ROLE_GIVER && recvCount_[i] && paired(i, j, r2)) gain += taken(offer(i, j), j);
                });
            }
            setWater(j, water_[j] + uint32_t(gain));
        }
    });
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {  // settle
        for (uint32_t i = b; i < e; ++i) {
            if (role_[i] != SW_ROLE_GIVER || recvCount_[i] == 0) continue;
            uint64_t lost = 0;
            forNeighbours(i, c, [&](uint32_t j, const model::vec3&, float r2) SW_VISIT {
                if (role_[j] == SW_ROLE_RECEIVER && paired(i, j, r2)) lost += taken(offer(i, j), j);
            });
            setWater(i, water_[i] - uint32_t(lost));
        }
    });
}

// ------------------------------------------------------------------ pass: absorb

// A fluid particle gives all its water to the dry or wet grains within h; once it has none left it
// is absorbed (removed by compact).
void CpuBackend::absorb(const SimConstants& c) {
    const float h2 = c.u.h2;
    transferWater(
        c, false, [&](uint32_t, uint32_t, float r2) { return r2 < h2; }, [&](uint32_t i) { return water_[i]; });
    pool_.parallelFor(n_, [&](uint32_t b, uint32_t e) {
        for (uint32_t i = b; i < e; ++i)
            if (phase_[i] == SW_PHASE_FLUID && water_[i] == 0) dead_[i] = 1;
    });
}

// ------------------------------------------------------------------ pass: spread

// An overwet grain gives k_p (w - w_threshold) dt (eq. 14) to the dry or wet grains it touches.
void CpuBackend::spread(const SimConstants& c) {
    const double rate = model::Physics{c.u}.spreadRate();
    if (rate <= 0.0) return;
    const uint32_t thUnits = toWaterUnits(c.u.w_threshold);
    transferWater(
        c, true,
        [&](uint32_t i, uint32_t j, float r2) {
            const float contact = radius_[i] + radius_[j];
            return r2 < contact * contact;
        },
        [&](uint32_t i) { return model::spreadGive(water_[i], thUnits, rate); });
}

}  // namespace sw
