// The cpu backend's storage: construction, appending particles and the read views. The passes are
// in the files named as their shaders.
#include "backends/cpu/cpu_backend.h"

#include <algorithm>

namespace sw {

CpuBackend::CpuBackend(uint32_t capacity, uint32_t threadCount, uint32_t maxContactsPerGrain)
    : pool_(threadCount), cap_(capacity), maxContacts_(maxContactsPerGrain) {
    pos_.resize(cap_); vel_.resize(cap_); acc_.resize(cap_); omega_.resize(cap_); spinAcc_.resize(cap_);
    wet_.resize(cap_); radius_.resize(cap_); density_.resize(cap_); pressure_.resize(cap_);
    phase_.resize(cap_); id_.resize(cap_);
    cell_.resize(cap_); perm_.resize(cap_);
    listBlock_.resize(cap_); listBegin_.resize(cap_); listLen_.resize(cap_); listFrom_.resize(cap_);
    listPartial_.resize(cap_);
    fast_.resize(cap_); inAround_.resize(cap_); aroundPartial_.resize(cap_);
    aroundBlock_.resize(cap_); aroundBegin_.resize(cap_); aroundLen_.resize(cap_);
    newIndex_.resize(cap_);
    const size_t blocks = (size_t(cap_) + kListBlock - 1) / kListBlock;
    listBlocks_.resize(blocks);
    if (maxContacts_ > 0) {  // the static model
        contacts_[0].resize(blocks);
        contacts_[1].resize(blocks);
        contactResults_.resize(blocks);
        owners_.resize(blocks);
        nextContactBlock_.assign(cap_, 0);
        nextContactBegin_.assign(cap_, 0);
        nextContactLen_.assign(cap_, 0);
        ownersBegin_.assign(cap_, 0);
        ownersLen_.assign(cap_, 0);
        contactBlock_.assign(cap_, 0);
        contactBegin_.assign(cap_, 0);
        contactLen_.assign(cap_, 0);
    }
    water_.resize(cap_); role_.resize(cap_); dead_.resize(cap_); recvCount_.resize(cap_);
    firstReceiver_.resize(cap_); offerShare_.resize(cap_); offerRest_.resize(cap_); offered_.resize(cap_); room_.resize(cap_);
    offeredTo_.reset(new std::atomic<uint8_t>[cap_]);
    scratchF_.resize(cap_); scratchU_.resize(cap_);
}

uint32_t CpuBackend::bytesPerParticle() const {
    // Every per-particle array above, scratch included. The neighbour lists' entries and the
    // contact history are not here: their number varies (bytesAllocated counts them).
    return uint32_t(6 * sizeof(F4) + 5 * sizeof(float) + (17 + (maxContacts_ > 0 ? 8 : 0)) * sizeof(uint32_t) +
                    sizeof(uint64_t) + 8 * sizeof(uint8_t));
}

uint64_t CpuBackend::bytesAllocated() const {
    uint64_t lists = 0;
    for (const std::vector<uint32_t>& b : listBlocks_) lists += b.capacity() * sizeof(uint32_t);
    for (const std::vector<uint32_t>& b : aroundBlocks_) lists += b.capacity() * sizeof(uint32_t);
    for (const auto& b : nearBlocks_) lists += b.capacity() * sizeof(std::pair<uint32_t, uint32_t>);
    for (const std::vector<uint32_t>& b : fastSlow_) lists += b.capacity() * sizeof(uint32_t);
    lists += fastSlowBegin_.capacity() * sizeof(uint32_t) + fastCrowded_.capacity();
    lists += (fastIdx_.capacity() + aroundIdx_.capacity()) * sizeof(uint32_t) +
             (fastCells_.capacity() + nearPairs_.capacity()) * sizeof(std::pair<uint32_t, uint32_t>);
    for (const auto& buffer : contacts_)
        for (const std::vector<Contact>& b : buffer) lists += b.capacity() * sizeof(Contact);
    for (const std::vector<PairResult>& b : contactResults_) lists += b.capacity() * sizeof(PairResult);
    for (const std::vector<uint32_t>& b : owners_) lists += b.capacity() * sizeof(uint32_t);
    // A step's rollback copy (checkpoint): what the world held at the last step.
    const Undo& u = undo_;
    uint64_t undo = (u.pos.capacity() + u.vel.capacity() + u.omega.capacity() + u.listFrom.capacity()) * sizeof(F4) +
                    (u.radius.capacity() + u.water.capacity() + u.id.capacity() + u.contactBlock.capacity() +
                     u.contactBegin.capacity() + u.contactLen.capacity()) * 4 + u.phase.capacity();
    for (const std::vector<Contact>& b : u.contacts) undo += b.capacity() * sizeof(Contact);
    return uint64_t(bytesPerParticle()) * cap_ + uint64_t(cellStart_.capacity() + cellCursor_.capacity()) * 4 + lists + undo;
}

void CpuBackend::append(const NewParticles& in, const SimConstants& c) {
    model::Physics m{c.u};
    const uint32_t k = in.size();
    for (uint32_t a = 0; a < k; ++a) {
        const uint32_t i = n_ + a;
        pos_[i] = F4{in.positions[3 * a], in.positions[3 * a + 1], in.positions[3 * a + 2], 0.0f};
        vel_[i] = F4{in.velocities[3 * a], in.velocities[3 * a + 1], in.velocities[3 * a + 2], 0.0f};
        acc_[i] = F4{0, 0, 0, 0};
        omega_[i] = F4{0, 0, 0, 0};
        spinAcc_[i] = F4{0, 0, 0, 0};
        if (maxContacts_ > 0) contactLen_[i] = 0;
        setWater(i, toWaterUnits(in.wetness[a]));
        phase_[i] = in.phase[a];
        id_[i] = in.ids[a];
        density_[i] = 0;
        pressure_[i] = 0;
        dead_[i] = 0;
        radius_[i] = in.phase[a] == SW_PHASE_FLUID ? c.u.fluidRadius : m.grainRadius(wet_[i]);
    }
    // The lists of the last rebuild still hold for the particles they list; the new ones have
    // none and count as fast until the next rebuild (listsHold, listsAround).
    for (uint32_t a = 0; a < k; ++a) {
        const uint32_t i = n_ + a;
        listFrom_[i] = pos_[i];
        listBlock_[i] = 0;
        listBegin_[i] = 0;
        listLen_[i] = 0;
        listPartial_[i] = 0;
    }
    n_ += k;
}

void CpuBackend::reserveLoads(uint32_t colliders) {
    const size_t words = size_t(colliders) * SW_LOAD_WORDS;
    if (loadScratch_.size() < words * threadCount()) loadScratch_.resize(words * threadCount());
    if (words <= loadWords_) return;
    auto grown = std::make_unique<std::atomic<uint64_t>[]>(words);
    for (size_t k = 0; k < words; ++k) grown[k].store(k < loadWords_ ? load_[k].load() : 0u);
    load_ = std::move(grown);
    loadWords_ = words;
}

uint64_t* CpuBackend::threadLoads(uint32_t colliders) {
    const size_t words = size_t(colliders) * SW_LOAD_WORDS;
    uint64_t* sums = loadScratch_.data() + words * ThreadPool::threadIndex();
    std::fill_n(sums, words, 0u);
    return sums;
}

void CpuBackend::addLoad(model::Physics m, const SimConstants& c, uint64_t* sums, uint32_t k, const model::vec3& x,
                         const model::vec3& f, const model::vec3& t) {
    model::vec3 force, torque;
    m.colliderLoad(c.modelColliders[k], x, f, t, force, torque);
    uint64_t* w = &sums[size_t(k) * SW_LOAD_WORDS];
    for (int a = 0; a < 3; ++a) {
        w[a] += model::loadUnits(force[a]);
        w[3 + a] += model::loadUnits(torque[a]);
    }
}

void CpuBackend::flushLoads(const uint64_t* sums, uint32_t colliders) {
    for (size_t k = 0; k < size_t(colliders) * SW_LOAD_WORDS; ++k)
        if (sums[k] != 0) load_[k].fetch_add(sums[k], std::memory_order_relaxed);
}

swBufferView CpuBackend::map(swBufferType type) {
    swBufferView v{nullptr, n_, 0};
    switch (type) {
        case SW_BUFFER_POSITIONS: v.data = pos_.data(); v.stride = sizeof(F4); break;
        case SW_BUFFER_VELOCITIES: v.data = vel_.data(); v.stride = sizeof(F4); break;
        case SW_BUFFER_WETNESS: v.data = wet_.data(); v.stride = sizeof(float); break;
        case SW_BUFFER_RADIUS: v.data = radius_.data(); v.stride = sizeof(float); break;
        case SW_BUFFER_PHASE: v.data = phase_.data(); v.stride = sizeof(uint8_t); break;
        case SW_BUFFER_IDS: v.data = id_.data(); v.stride = sizeof(uint32_t); break;
        case SW_BUFFER_ANGULAR_VELOCITIES: v.data = omega_.data(); v.stride = sizeof(F4); break;
        default: break;
    }
    return v;
}

}  // namespace sw
