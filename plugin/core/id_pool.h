// Slots addressed by index and generation: the one id scheme of every handle table in the library
// (the ABI layer's world registry, a world's faucets and colliders, the Unity plugin's hosted
// worlds). acquire() takes the lowest free slot, a new one at the end only when none is free, and
// bumps that slot's generation: a slot's first id has generation 1 and each reuse the next one, so
// an id of a released object never finds its slot's next occupant. Public ids carry
// index1 = slot + 1 (0 is the null handle). Not thread-safe: the owner locks where it must.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sw {

/// A slot and the generation it had when acquired.
struct SlotId {
    uint32_t slot = 0;
    uint32_t generation = 0;
    uint32_t index1() const { return slot + 1; }  // as public ids carry it
};

/// The slot of a public id's index1; the null index 0 gives a slot no pool holds.
constexpr uint32_t slotOfIndex1(uint32_t index1) { return index1 == 0 ? UINT32_MAX : index1 - 1; }

template <class T>
class IdPool {
public:
    /// Puts value in the lowest free slot (appending one if none is free) and bumps its generation.
    SlotId acquire(T value) {
        uint32_t slot = 0;
        while (slot < slots_.size() && slots_[slot].live) ++slot;
        if (slot == slots_.size()) slots_.emplace_back();
        Slot& s = slots_[slot];
        s.generation += 1;
        s.value = std::move(value);
        s.live = true;
        return SlotId{slot, s.generation};
    }

    /// The live object in `slot` if its generation is `generation`; null when the slot is out of
    /// range, free, or holds a later generation.
    T* find(uint32_t slot, uint32_t generation) {
        if (slot >= slots_.size() || !slots_[slot].live || slots_[slot].generation != generation) return nullptr;
        return &slots_[slot].value;
    }
    const T* find(uint32_t slot, uint32_t generation) const {
        return const_cast<IdPool*>(this)->find(slot, generation);
    }

    /// Frees a live slot (its generation stays until the next acquire bumps it) and hands back the
    /// object, so that the caller decides where it is destroyed. The slot keeps a default T.
    T release(uint32_t slot) {
        Slot& s = slots_[slot];
        T out = std::move(s.value);
        s.value = T{};
        s.live = false;
        return out;
    }

    /// Calls f(SlotId, T&) for every live slot, in slot order.
    template <class F>
    void forEachLive(F&& f) {
        for (uint32_t k = 0; k < slots_.size(); ++k)
            if (slots_[k].live) f(SlotId{k, slots_[k].generation}, slots_[k].value);
    }
    template <class F>
    void forEachLive(F&& f) const {
        for (uint32_t k = 0; k < slots_.size(); ++k)
            if (slots_[k].live) f(SlotId{k, slots_[k].generation}, static_cast<const T&>(slots_[k].value));
    }

    /// How many slots are live.
    uint32_t liveCount() const {
        uint32_t n = 0;
        for (const Slot& s : slots_) n += s.live ? 1u : 0u;
        return n;
    }

    /// True when no slot is live.
    bool empty() const {
        for (const Slot& s : slots_)
            if (s.live) return false;
        return true;
    }

    /// Every slot, free ones too, in slot order: f(generation, live, const T&) (a free slot's T is
    /// a default one). With appendSlot, what a snapshot keeps of a pool.
    template <class F>
    void forEachSlot(F&& f) const {
        for (const Slot& s : slots_) f(s.generation, s.live, static_cast<const T&>(s.value));
    }
    /// Appends a slot as forEachSlot saw it; its next acquire bumps `generation`.
    void appendSlot(uint32_t generation, bool live, T value) {
        slots_.emplace_back();
        Slot& s = slots_.back();
        s.generation = generation;
        s.live = live;
        s.value = std::move(value);
    }

    /// Forgets every slot and generation.
    void clear() { slots_.clear(); }

private:
    struct Slot {
        T value{};
        uint32_t generation = 0;
        bool live = false;
    };
    std::vector<Slot> slots_;
};

}  // namespace sw
