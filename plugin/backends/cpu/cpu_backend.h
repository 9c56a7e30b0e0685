// The cpu backend: every pass in C++ on all cores, one file per pass named as its shader in the gl
// backend (grid, neighbour_lists, move, density, forces, forces_static, transfer, integrate,
// reduce), each calling the model's formulas (plugin/model) that the shaders call too.
#pragma once

#include "core/backend.h"
#include "core/thread_pool.h"

#include <atomic>
#include <memory>

namespace sw {

// A particle's 4-float record (x, y, z, padding), as the gl backend's storage buffers hold it.
using F4 = model::vec4;

class CpuBackend final : public Backend {
public:
    CpuBackend(uint32_t capacity, uint32_t threadCount, uint32_t maxContactsPerGrain);

    const char* name() const override { return "cpu"; }
    std::string renderer() const override { return "cpu, " + std::to_string(threadCount()) + " threads"; }
    uint32_t count() const override { return n_; }
    uint32_t threadCount() const override { return pool_.threadCount(); }
    uint64_t bytesAllocated() const override;
    uint32_t bytesPerParticle() const override;

    void append(const NewParticles& particles, const SimConstants& c) override;

    void buildGrid(const SimConstants& c) override;
    void density(const SimConstants& c) override;
    void forces(const SimConstants& c) override;
    void absorb(const SimConstants& c) override;
    void spread(const SimConstants& c) override;
    void integrate(const SimConstants& c) override;
    void compact(const SimConstants& c) override;

    void reduce(const SimConstants& c, Reduction& r) override;
    bool checkpoint() override;
    void rollback(const SimConstants& c) noexcept override;
    void saveState(ParticleState& out) override;
    void loadState(const ParticleState& state, const SimConstants& c) override;
    swBufferView map(swBufferType type) override;
    void unmap(swBufferType) override {}

private:
    // How far particle i's neighbours reach: h for fluid (every formula of a pair with a fluid
    // particle is zero from h), the grid's cellSize for grains (contacts and liquid bridges).
    float listReach(uint32_t i, const SimConstants& c) const {
        return phase_[i] == SW_PHASE_FLUID ? c.u.h : c.u.cellSize;
    }
    // Every particle within listReach of particle i, in the order of the arrays: its neighbour
    // list, filtered by the distance now.
    template <class Fn>
    void forNeighbours(uint32_t i, const SimConstants& c, Fn&& fn) const;
    // Every particle of i's list with d = x_i - x_j and its length squared, some beyond the reach
    // (out to the skin).
    template <class Fn>
    void forListed(uint32_t i, Fn&& fn) const;
    // Every particle within sqrt(reach2) of i by scanning the 27 cells of the cpu's grid; true where
    // a cell held more than SW_MAX_PER_CELL (only its first ones were visited).
    template <class Fn>
    bool scanCells(uint32_t i, float reach2, Fn&& fn) const;
    // Whether the lists of the last rebuild still hold every pair within the reach: kAll when
    // the reach is the same and no particle has moved half the skin or come in since; kAround when
    // a few fluid particles have (no more than one in kFewFast, marked in fast_ and listed in
    // fastIdx_), no grain has, and the world holds sand: the lists hold for every pair of the others, and those near the fast
    // ones get lists of this substep (listsAround); kNone otherwise (a rebuild).
    enum class Hold { kNone, kAround, kAll };
    Hold listsHold(const SimConstants& c);
    // Lists of this substep, around the fast particles (a falling stream past a resting bed): each
    // fast particle, and each other within the grid's reach (cellSize) of one now, gets a list of
    // every particle within its reach now, found in the rebuild's grid (the others have moved less
    // than half the skin, so they are in the 27 cells around) and among the fast ones (by their
    // cells now). The rest keep the lists of the rebuild: no fast particle is within their reach.
    void listsAround(const SimConstants& c);
    void dropAround();  // the lists of this substep forgotten (before a rebuild or compaction)
    // Particle i's list: this substep's where it has one, the rebuild's otherwise.
    void listOf(uint32_t i, const uint32_t*& list, uint32_t& count) const {
        if (around_ && inAround_[i]) {
            list = aroundBlocks_[aroundBlock_[i]].data() + aroundBegin_[i];
            count = aroundLen_[i];
        } else {
            list = listBlocks_[listBlock_[i]].data() + listBegin_[i];
            count = listLen_[i];
        }
    }
    bool partialList(uint32_t i) const { return around_ && inAround_[i] ? aroundPartial_[i] != 0 : listPartial_[i] != 0; }
    // The grid of cells cellSize wide over the domain: its cell count, its dimensions, its arrays
    // sized (allocateGrid), and each particle's cell and the cells' starts from the positions now
    // (countCells, true where a cell holds more than SW_MAX_PER_CELL).
    size_t gridCells(const SimConstants& c, float cellSize) const;
    void gridDimsFor(const SimConstants& c, float cellSize, uint32_t dims[3]) const;
    void allocateGrid(const SimConstants& c, float cellSize);
    bool countCells(const SimConstants& c, float cellSize, uint32_t count);  // the first `count` particles
    // A loaded state's lists: those its last rebuild made, rebuilt from the positions then.
    void restoreLists(const SimConstants& c);
    // What loadState and rollback do last, n_ particles in place: their transient values zeroed,
    // the lists of the last rebuild made again where they still serve (listsValid_ and their
    // reach), no flags and no collider loads since the last reduction.
    void resume(const SimConstants& c);
    template <class T>
    void permute(std::vector<T>& data, std::vector<T>& scratch);
    void neighbourLists(const SimConstants& c);
    void grainContacts(const SimConstants& c);
    void grainForcesStatic(uint32_t i, const SimConstants& c);
    // Grain i's contact with a touching grain j that owns the pair but did not list i, added to i's
    // sums (forces_static.cpp).
    void unlistedContact(model::Physics m, uint32_t i, uint32_t j, model::vec3& f, model::vec3& torque) const;
    template <class IsPair, class GiveUnits>
    void transferWater(const SimConstants& c, bool spreading, IsPair&& isPair, GiveUnits&& giveUnits);

    ThreadPool pool_;
    uint32_t cap_ = 0, n_ = 0;
    // Particle state, sorted by grid cell after buildGrid.
    // acc_ is each substep's own (forces writes it, integrate reads it), so buildGrid reorders through it.
    std::vector<F4> pos_, vel_, acc_, omega_, spinAcc_;  // spinAcc_: angular acceleration, rad/s^2
    std::vector<float> wet_, radius_, density_, pressure_;
    std::vector<uint8_t> phase_;
    std::vector<uint32_t> id_;
    // Grid and neighbour lists, rebuilt together only when the lists stop holding (Verlet lists):
    // each list has every particle within the reach plus a skin (kSkin R) at the rebuild, so it
    // holds every pair within the reach until some particle has moved half the skin. The grid's
    // cells are reach + skin wide, so that a rebuild finds those in the 27 cells around each.
    // Lists are built by blocks of kListBlock particles, one thread each, each block's lists end to
    // end in its own vector: particle i's are listBlocks_[listBlock_[i]][listBegin_[i] .. +
    // listLen_[i]]. Compact keeps them: each survivor takes its list's place with it, and its
    // entries are renumbered in place (the removed dropped), so absorbed water costs no rebuild.
    // A few fast fluid particles (no more than one in kFewFast: a stream falling past a resting bed)
    // do not make a rebuild: they and the particles near them get lists of each substep
    // (listsAround) while the rest keep theirs. A skin pays only where lists outlive a few
    // substeps: where they did not (an emitter changing the count every few substeps, a whole
    // world in motion), the next rebuilds have none
    // (cells and lists of the reach itself, rebuilt every substep, no distance filter), and a skin
    // is tried again every kSkinRetry rebuilds.
    static constexpr float kSkin = 0.15f;  // in R
    static constexpr uint32_t kSkinMinLife = 3, kSkinRetry = 32;
    static constexpr uint32_t kListBlock = 256;
    std::vector<uint32_t> cell_, perm_, cellStart_, cellCursor_;
    std::vector<std::vector<uint32_t>> listBlocks_;
    std::vector<uint32_t> listBlock_, listBegin_, listLen_, newIndex_;
    // 1 where a particle's list met a crowded cell and may lack some neighbours (the pair may be in
    // one list only): such particles exchange no water (transferWater).
    std::vector<uint8_t> listPartial_;
    std::vector<F4> listFrom_;  // each particle's position at the last rebuild (or where it came in since)
    // The particles the last rebuild listed and put in its grid: the first gridCount_ (compaction
    // keeps the order). Those after came in since (appended: an emitter's): they have no list of
    // the rebuild and count as fast (listsAround lists them each substep) until the next rebuild.
    uint32_t gridCount_ = 0;
    // Whether the grid's cells (cellStart_) count the rebuild's particles at their places now: a
    // compaction moves them, and listsAround then counts them again from listFrom_.
    bool gridCounted_ = false;
    // Lists around fast particles (listsAround), for one substep: fast_ marks the particles that
    // moved half the skin (fastIdx_ lists them), fastCells_ holds (cell now, index) of each, sorted;
    // inAround_ marks those with a list of this substep (aroundIdx_ lists them, in index order), kept
    // by blocks of kListBlock of aroundIdx_ in aroundBlocks_.
    static constexpr uint32_t kFewFast = 8;  // at most one particle in kFewFast fast, or a rebuild
    bool around_ = false;
    std::vector<uint8_t> fast_, inAround_, aroundPartial_;
    std::vector<uint32_t> fastIdx_, aroundIdx_, aroundBlock_, aroundBegin_, aroundLen_;
    std::vector<std::pair<uint32_t, uint32_t>> fastCells_, nearPairs_;  // nearPairs_: (slow j, fast i) within reach
    std::vector<std::vector<uint32_t>> aroundBlocks_;
    std::vector<std::vector<std::pair<uint32_t, uint32_t>>> nearBlocks_;  // nearPairs_ as each block of fastIdx_ found them
    std::vector<std::vector<uint32_t>> fastSlow_;  // by the same blocks: each fast one's slow neighbours within its reach
    std::vector<uint32_t> fastSlowBegin_;  // by place in fastIdx_
    std::vector<uint8_t> fastCrowded_;
    bool listsValid_ = false;
    float listReach_ = 0.0f, listSkin_ = 0.0f;
    // Substeps the lists have served; rebuilds without a skin (the first rebuild tries one).
    uint32_t listLife_ = 0, sinceSkinTry_ = kSkinRetry - 1;
    uint32_t gridDims_[3] = {1, 1, 1};
    // Wetness transfer: water in integer units (wet_ mirrors it as float), roles (SW_ROLE_*) and offers.
    std::vector<uint32_t> water_;
    std::vector<uint8_t> role_, dead_;
    std::vector<uint32_t> recvCount_, firstReceiver_, offerShare_, offerRest_, room_;
    std::vector<uint64_t> offered_;
    // 1 where a giver found a receiver this transfer (count sets it, any thread, always to 1): only
    // those receivers gather, the others (most grains, far from any water) have no offer to sum.
    std::unique_ptr<std::atomic<uint8_t>[]> offeredTo_;
    void setWater(uint32_t i, uint32_t units) {
        water_[i] = units;
        wet_[i] = fromWaterUnits(units);
    }
    // Static model: the contact history. Each pair of touching grains is kept once, by its owner
    // (the grain of the lower id), with the grain's walls: (partner key, tangential spring, rolling
    // spring), a partner key being the partner's stable id or SW_WALL_KEY + wall index. Stored by
    // blocks of kListBlock particles as the lists are, double-buffered (the front holds the last
    // substep's): grain i's are contacts_[contactFront_][contactBlock_[i]][contactBegin_[i] .. +
    // contactLen_[i]], its own pairs in the order of its list, then its walls; contactResults_ holds
    // what each pair put on the partner this substep, at the same places (zero for a wall). The
    // three indices travel with the particle in a re-sort or a compaction; the entries stay where
    // they are. owners_ (same blocks, transient) lists for each grain the touching grains that own
    // their pair with it, at ownersBegin_/ownersLen_.
    using ContactForce = model::Physics::ContactForce;
    struct PairResult {
        model::vec3 force;   // on the partner, N
        model::vec3 torque;  // on the partner, N m
    };
    struct Contact {
        uint32_t key;
        float spring[3];  // tangential spring displacement, m
        float roll[3];    // rolling spring angle, rad
    };
    uint32_t maxContacts_ = 0;  // a grain touching more raises SW_FLAG_CONTACT_CAPACITY (no slots: no cap)
    std::vector<std::vector<Contact>> contacts_[2];
    std::vector<std::vector<PairResult>> contactResults_;
    std::vector<std::vector<uint32_t>> owners_;
    std::vector<uint32_t> contactBlock_, contactBegin_, contactLen_, ownersBegin_, ownersLen_;
    std::vector<uint32_t> nextContactBlock_, nextContactBegin_, nextContactLen_;  // this substep's, until committed
    uint32_t contactFront_ = 0;
    // The state between steps as checkpoint saw it, for rollback: the particle arrays, the lists'
    // state (the lists themselves are made again from listFrom, as loadState does) and the
    // contact history's front. Its storage is kept from step to step.
    struct Undo {
        uint32_t n = 0, contactFront = 0, listLife = 0, sinceSkinTry = 0, gridCount = 0;
        bool listsValid = false;
        float listReach = 0, listSkin = 0;
        std::vector<F4> pos, vel, omega, listFrom;
        std::vector<float> radius;
        std::vector<uint32_t> water, id, contactBlock, contactBegin, contactLen;
        std::vector<uint8_t> phase;
        std::vector<std::vector<Contact>> contacts;  // contacts_[contactFront] by block
    } undo_;
    // Scratch for reordering (4-float and byte arrays use acc_ and role_, see buildGrid).
    std::vector<float> scratchF_;
    std::vector<uint32_t> scratchU_;
    std::atomic<uint32_t> flags_{0};
    // Collider loads since the last reduce: SW_LOAD_WORDS 64-bit fixed-point sums per collider
    // (plugin/model/units.glsl), added by any thread in any order with the same result.
    std::unique_ptr<std::atomic<uint64_t>[]> load_;
    size_t loadWords_ = 0;
    // Sizes the world's sums and each thread's scratch for `colliders` (before a pass's loop, so
    // the loop allocates nothing); threadLoads gives the calling thread's scratch, zeroed.
    void reserveLoads(uint32_t colliders);
    uint64_t* threadLoads(uint32_t colliders);
    std::vector<uint64_t> loadScratch_;
    // Adds what a contact at x puts on the particle (force f, torque t about x) to collider k's
    // load in `sums`, a thread's own SW_LOAD_WORDS words per collider; flushLoads adds a thread's
    // sums to the world's (one atomic add per word, not per contact: the threads do not contend).
    static void addLoad(model::Physics m, const SimConstants& c, uint64_t* sums, uint32_t k, const model::vec3& x,
                        const model::vec3& f, const model::vec3& t);
    void flushLoads(const uint64_t* sums, uint32_t colliders);
};

}  // namespace sw
