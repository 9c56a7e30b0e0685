// The cpu backend's state for a snapshot (ParticleState, core/backend.h): saved in the particles'
// order, with each grain's contact history from both sides and the neighbour lists' state, and
// loaded back so that the next substep continues bit for bit.
#include "backends/cpu/neighbours.h"

#include <algorithm>

namespace sw {

void CpuBackend::saveState(ParticleState& s) {
    const uint32_t n = n_;
    // Every field is set below, into the storage `s` already has (a step's rollback copy keeps it).
    s.position.resize(3 * size_t(n));
    s.velocity.resize(3 * size_t(n));
    s.omega.resize(3 * size_t(n));
    s.listFrom.resize(3 * size_t(n));
    s.radius.assign(radius_.begin(), radius_.begin() + n);
    s.water.assign(water_.begin(), water_.begin() + n);
    s.id.assign(id_.begin(), id_.begin() + n);
    s.phase.assign(phase_.begin(), phase_.begin() + n);
    for (uint32_t i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a) {
            s.position[3 * size_t(i) + a] = (&pos_[i].x)[a];
            s.velocity[3 * size_t(i) + a] = (&vel_[i].x)[a];
            s.omega[3 * size_t(i) + a] = (&omega_[i].x)[a];
            s.listFrom[3 * size_t(i) + a] = (&listFrom_[i].x)[a];
        }
    s.listsValid = listsValid_;
    s.listGrid = gridCount_;
    s.listReach = listReach_;
    s.listSkin = listSkin_;
    s.listLife = listLife_;
    s.sinceSkinTry = sinceSkinTry_;
    s.contactCount.assign(n, 0u);
    s.contacts.clear();
    if (maxContacts_ == 0) return;
    // The owner (lower id) keeps each pair; its partner's side is the negation (static_contact.glsl).
    // Each grain lists its own pairs and walls first, then the pairs its partners own, in the
    // owners' order.
    std::vector<std::pair<uint32_t, uint32_t>> byId(n);  // (id, index)
    for (uint32_t i = 0; i < n; ++i) byId[i] = {id_[i], i};
    std::sort(byId.begin(), byId.end());
    auto indexOf = [&](uint32_t id) -> uint32_t {
        auto it = std::lower_bound(byId.begin(), byId.end(), std::make_pair(id, 0u));
        return it != byId.end() && it->first == id ? it->second : UINT32_MAX;
    };
    auto own = [&](uint32_t i) { return contacts_[contactFront_][contactBlock_[i]].data() + contactBegin_[i]; };
    for (uint32_t i = 0; i < n; ++i) {
        if (phase_[i] != SW_PHASE_SAND) continue;
        s.contactCount[i] += contactLen_[i];
        for (uint32_t q = 0; q < contactLen_[i]; ++q) {
            const uint32_t key = own(i)[q].key;
            const uint32_t j = key < SW_WALL_KEY ? indexOf(key) : UINT32_MAX;
            if (j != UINT32_MAX) ++s.contactCount[j];
        }
    }
    std::vector<size_t> at(n + 1, 0);
    for (uint32_t i = 0; i < n; ++i) at[i + 1] = at[i] + s.contactCount[i];
    s.contacts.resize(at[n]);
    std::vector<size_t> fill(at.begin(), at.end() - 1);
    for (uint32_t i = 0; i < n; ++i) {
        if (phase_[i] != SW_PHASE_SAND) continue;
        for (uint32_t q = 0; q < contactLen_[i]; ++q) {
            const Contact& k = own(i)[q];
            ContactRecord& r = s.contacts[fill[i]++];
            r.key = k.key;
            std::copy(k.spring, k.spring + 3, r.spring);
            std::copy(k.roll, k.roll + 3, r.roll);
        }
    }
    for (uint32_t i = 0; i < n; ++i) {
        if (phase_[i] != SW_PHASE_SAND) continue;
        for (uint32_t q = 0; q < contactLen_[i]; ++q) {
            const Contact& k = own(i)[q];
            const uint32_t j = k.key < SW_WALL_KEY ? indexOf(k.key) : UINT32_MAX;
            if (j == UINT32_MAX) continue;
            ContactRecord& r = s.contacts[fill[j]++];
            r.key = id_[i];
            for (int a = 0; a < 3; ++a) {
                r.spring[a] = -k.spring[a];
                r.roll[a] = -k.roll[a];
            }
        }
    }
}

void CpuBackend::loadState(const ParticleState& s, const SimConstants& c) {
    const uint32_t n = s.size();
    for (uint32_t i = 0; i < n; ++i) {
        const float* x = &s.position[3 * size_t(i)];
        const float* v = &s.velocity[3 * size_t(i)];
        const float* w = &s.omega[3 * size_t(i)];
        pos_[i] = F4{x[0], x[1], x[2], 0.0f};
        vel_[i] = F4{v[0], v[1], v[2], 0.0f};
        omega_[i] = F4{w[0], w[1], w[2], 0.0f};
        setWater(i, s.water[i]);
        radius_[i] = s.radius[i];
        phase_[i] = s.phase[i];
        id_[i] = s.id[i];
        if (!s.listFrom.empty()) {
            const float* f = &s.listFrom[3 * size_t(i)];
            listFrom_[i] = F4{f[0], f[1], f[2], 0.0f};
        }
    }
    n_ = n;
    if (maxContacts_ > 0) {
        // Each grain keeps the pairs it owns (its partner's id above its own) and its walls, in the
        // snapshot's order, by blocks of kListBlock as grainContacts stores them.
        contactFront_ = 0;
        for (auto& buffer : contacts_)
            for (std::vector<Contact>& b : buffer) b.clear();
        size_t at = 0;
        for (uint32_t i = 0; i < n; ++i) {
            std::vector<Contact>& out = contacts_[0][i / kListBlock];
            contactBlock_[i] = i / kListBlock;
            contactBegin_[i] = uint32_t(out.size());
            const uint32_t count = s.contactCount.empty() ? 0u : s.contactCount[i];
            for (uint32_t q = 0; q < count; ++q) {
                const ContactRecord& r = s.contacts[at + q];
                if (phase_[i] != SW_PHASE_SAND || (r.key < SW_WALL_KEY && r.key <= id_[i])) continue;
                out.push_back(Contact{r.key, {r.spring[0], r.spring[1], r.spring[2]}, {r.roll[0], r.roll[1], r.roll[2]}});
            }
            at += count;
            contactLen_[i] = uint32_t(out.size() - contactBegin_[i]);
        }
    }
    listReach_ = s.listReach;
    listSkin_ = s.listSkin;
    listLife_ = s.listLife;
    sinceSkinTry_ = s.sinceSkinTry;
    gridCount_ = std::min(s.listGrid, n);
    // Lists of another reach (the parameters changed since their rebuild) are rebuilt at the next
    // substep whatever the flag says (listsHold), so the flag is kept as saved; lists of this
    // reach are made again.
    listsValid_ = s.listsValid && s.listFrom.size() == 3 * size_t(n);
    resume(c);
}

void CpuBackend::resume(const SimConstants& c) {
    dropAround();
    for (uint32_t i = 0; i < n_; ++i) {
        acc_[i] = F4{0, 0, 0, 0};
        spinAcc_[i] = F4{0, 0, 0, 0};
        density_[i] = 0;
        pressure_[i] = 0;
        dead_[i] = 0;
    }
    if (listsValid_ && listReach_ == c.u.cellSize) restoreLists(c);
    flags_.store(0);
    for (size_t k = 0; k < loadWords_; ++k) load_[k].store(0);
}

// A copy of what a step changes: the particles in their order now, the lists' state and the
// contact history's front (its blocks by value). Allocates only where the world has grown since
// the last checkpoint.
bool CpuBackend::checkpoint() {
    Undo& u = undo_;
    const uint32_t n = n_;
    auto save = [n](auto& to, const auto& from) { to.assign(from.begin(), from.begin() + n); };
    save(u.pos, pos_);
    save(u.vel, vel_);
    save(u.omega, omega_);
    save(u.listFrom, listFrom_);
    save(u.radius, radius_);
    save(u.water, water_);
    save(u.id, id_);
    save(u.phase, phase_);
    if (maxContacts_ > 0) {
        save(u.contactBlock, contactBlock_);
        save(u.contactBegin, contactBegin_);
        save(u.contactLen, contactLen_);
        const std::vector<std::vector<Contact>>& front = contacts_[contactFront_];
        if (u.contacts.size() < front.size()) u.contacts.resize(front.size());
        for (size_t b = 0; b < front.size(); ++b) u.contacts[b].assign(front[b].begin(), front[b].end());
    }
    u.n = n;
    u.contactFront = contactFront_;
    u.listsValid = listsValid_;
    u.listReach = listReach_;
    u.listSkin = listSkin_;
    u.listLife = listLife_;
    u.sinceSkinTry = sinceSkinTry_;
    u.gridCount = gridCount_;
    return true;
}

// The checkpoint's state back, allocating nothing: the arrays are copied into their own storage
// (sized for the capacity), each contact block swapped back into place, and the lists of the last
// rebuild made again from listFrom as loadState makes them (the grid keeps the capacity of both
// its sizes, and each block of lists already held those lists once). The next substep continues
// bit for bit as if the failed step had not been.
void CpuBackend::rollback(const SimConstants& c) noexcept {
    Undo& u = undo_;
    const uint32_t n = u.n;
    std::copy_n(u.pos.begin(), n, pos_.begin());
    std::copy_n(u.vel.begin(), n, vel_.begin());
    std::copy_n(u.omega.begin(), n, omega_.begin());
    std::copy_n(u.listFrom.begin(), n, listFrom_.begin());
    std::copy_n(u.radius.begin(), n, radius_.begin());
    std::copy_n(u.id.begin(), n, id_.begin());
    std::copy_n(u.phase.begin(), n, phase_.begin());
    for (uint32_t i = 0; i < n; ++i) setWater(i, u.water[i]);
    n_ = n;
    if (maxContacts_ > 0) {
        std::copy_n(u.contactBlock.begin(), n, contactBlock_.begin());
        std::copy_n(u.contactBegin.begin(), n, contactBegin_.begin());
        std::copy_n(u.contactLen.begin(), n, contactLen_.begin());
        contactFront_ = u.contactFront;
        std::vector<std::vector<Contact>>& front = contacts_[contactFront_];
        for (size_t b = 0; b < front.size() && b < u.contacts.size(); ++b) front[b].swap(u.contacts[b]);
    }
    listReach_ = u.listReach;
    listSkin_ = u.listSkin;
    listLife_ = u.listLife;
    sinceSkinTry_ = u.sinceSkinTry;
    gridCount_ = u.gridCount;
    listsValid_ = u.listsValid;
    resume(c);
}

// The lists of the last rebuild, made again from the positions then (listFrom_): the particles are
// still in the cell order of those positions (a rebuild sorted them; compaction keeps the order), so
// the same scan in the same order gives the same lists. Compaction since the rebuild dropped the
// removed particles from the lists, as a scan without them does.
void CpuBackend::restoreLists(const SimConstants& c) {
    const float cellSize = listReach_ + listSkin_;
    allocateGrid(c, cellSize);
    pos_.swap(listFrom_);
    countCells(c, cellSize, gridCount_);
    gridCounted_ = true;
    bool sorted = true;
    for (uint32_t i = 1; i < gridCount_; ++i) sorted &= cell_[i - 1] <= cell_[i];
    if (sorted) neighbourLists(c);
    pos_.swap(listFrom_);
    listsValid_ = sorted;  // otherwise (a snapshot from another backend) the next substep rebuilds
}

}  // namespace sw
