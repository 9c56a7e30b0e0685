// Running out of memory, at every allocation site a call reaches. This program replaces the global
// operator new (the library's allocations come here too: it takes operator new from the process)
// with one that records where each allocation comes from, or can be armed to fail the n-th
// allocation from one site. A site is the chain of the library's return addresses on the stack
// (backtrace), so one allocating function reached by two paths is two sites. For each call under
// test it first runs the call with memory to spare, recording its sites and how often each
// allocates, then fails each site at its first allocation and, where it allocates again, at its
// last (for a step: after most of its substeps, so that failing part-way through a step stays
// tested). The calls are deterministic (their sites and counts were the same over repeated runs),
// so every recorded site is failed; one that the armed run does not reach is a failure too.
// (Failing every allocation in turn, as this test did first, made 155 failing steps on the cpu
// backend out of its 10 sites, and took a minute.) After each failure it checks what the C API
// promises:
//   - the call returns SW_ERROR_OUT_OF_MEMORY, nothing else, and the program does not crash;
//   - swCreateWorld and the adds change nothing (the counts, the water, the next ids);
//   - a step changes nothing, bit for bit (the world's snapshot), failing at any of its substeps
//     (it used to keep the substeps it completed); the stats tell the truth (the particles in the
//     buffers, every unit of water accounted for: total = added + emitted, all finite); and the
//     next step, with memory back, succeeds (a step after a failed one used to crash) and makes the
//     world that a twin stepped with memory to spare makes.
// Only the library's own allocations fail (those called from libsandwater's code): others in the
// process, OpenGL's llvmpipe among them, are C and C++ that do not expect an exception to pass
// through them (a failure thrown through Mesa's EGL leaves its lock held). A plain executable, not
// gtest: gtest allocates too, between the arming and the call.
#include <sandwater/sandwater.h>

#include "capi_check.h"

#include <execinfo.h>
#include <link.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>
#include <string_view>
#include <vector>

namespace {

enum Mode { kOff, kRecord, kArmed };
std::atomic<int> gMode{kOff};
std::atomic<uint64_t> gArmedSite{0};     // armed: this site's allocations ...
std::atomic<long> gArmedLeft{0};         // ... succeed this many more times, then one fails
std::atomic<long> gFailures{0};
uintptr_t gLibraryBegin = 0, gLibraryEnd = 0;  // libsandwater's loaded segments

struct Site {
    uint64_t id;
    long count;
};
std::mutex gSitesLock;
std::vector<Site>* gSites = nullptr;  // recording: each site in the order of its first allocation

// The site of the allocation being made: a hash of the library's return addresses on the stack,
// as offsets into the library.
uint64_t siteHere() {
    void* frames[64];
    const int n = backtrace(frames, 64);
    uint64_t h = 14695981039346656037ull;
    for (int k = 0; k < n; ++k) {
        const uintptr_t a = reinterpret_cast<uintptr_t>(frames[k]);
        if (a >= gLibraryBegin && a < gLibraryEnd) h = (h ^ (a - gLibraryBegin)) * 1099511628211ull;
    }
    return h;
}

int findLibrary(dl_phdr_info* info, size_t, void*) {
    if (!info->dlpi_name || !std::strstr(info->dlpi_name, "libsandwater")) return 0;
    for (int k = 0; k < info->dlpi_phnum; ++k) {
        const ElfW(Phdr)& ph = info->dlpi_phdr[k];
        if (ph.p_type != PT_LOAD) continue;
        const uintptr_t b = info->dlpi_addr + ph.p_vaddr, e = b + ph.p_memsz;
        gLibraryBegin = gLibraryBegin ? std::min(gLibraryBegin, b) : b;
        gLibraryEnd = std::max(gLibraryEnd, e);
    }
    return 1;
}

void* allocate(std::size_t size, const void* caller) {
    const uintptr_t from = reinterpret_cast<uintptr_t>(caller);
    const int mode = gMode.load(std::memory_order_relaxed);
    if (mode != kOff && from >= gLibraryBegin && from < gLibraryEnd) {
        const uint64_t site = siteHere();
        if (mode == kRecord) {
            // The vector's own allocations come from this program, not the library: not recorded.
            std::lock_guard<std::mutex> lock(gSitesLock);
            auto it = std::find_if(gSites->begin(), gSites->end(), [&](const Site& s) { return s.id == site; });
            if (it == gSites->end()) gSites->push_back(Site{site, 1});
            else ++it->count;
        } else if (site == gArmedSite.load(std::memory_order_relaxed) && gArmedLeft.fetch_sub(1) == 0) {
            gMode.store(kOff);  // one failure per arming: what follows may allocate again
            gFailures.fetch_add(1);
            throw std::bad_alloc();
        }
    }
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size, __builtin_return_address(0)); }
void* operator new[](std::size_t size) { return allocate(size, __builtin_return_address(0)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    try {
        return allocate(size, __builtin_return_address(0));
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
    try {
        return allocate(size, __builtin_return_address(0));
    } catch (...) {
        return nullptr;
    }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

using swcheck::statsOf;
using swcheck::v3;

// A busy little world: a damp sand bed, a water block, a faucet pouring onto it, a kinematic box
// moving through the sand; `warm` frames stepped.
swWorldId busyWorld(swBackend backend, int warm) {
    swWorldDef def = swDefaultWorldDef();
    def.backend = backend;
    def.maxParticles = 4000;
    def.domainMax = v3(0.3f, 0.3f, 0.3f);
    def.threadCount = 2;
    swWorldId w{};
    if (swCreateWorld(&def, &w) != SW_OK) {
        std::printf("no %s world: %s\n", backend == SW_BACKEND_GL ? "gl" : "cpu", swGetLastError());
        return swWorldId{};
    }
    swBoxDef bed = swDefaultBoxDef();
    bed.lo = v3(0.0f, 0.0f, 0.0f);
    bed.hi = v3(0.3f, 0.04f, 0.3f);
    bed.wetness = 0.1f;
    swWorld_AddSandBox(w, &bed, nullptr);
    swBoxDef water = swDefaultBoxDef();
    water.lo = v3(0.02f, 0.1f, 0.02f);
    water.hi = v3(0.08f, 0.14f, 0.08f);
    swWorld_AddWaterBox(w, &water, nullptr);
    swFaucetDef f = swDefaultFaucetDef();
    f.position = v3(0.2f, 0.25f, 0.2f);
    swWorld_CreateFaucet(w, &f, nullptr);
    swcheck::addMovingBox(w, v3(0.1f, 0.04f, 0.15f), v3(0.5f, 0.0f, 0.0f), nullptr);
    for (int k = 0; k < warm; ++k) swWorld_Step(w, 1.0f / 60.0f, 0);
    return w;
}

// What the stats say against what the buffers hold.
void checkTruthful(swWorldId w, const char* when) {
    const swStats s = statsOf(w);
    swBufferView x{}, wet{};
    if (swWorld_MapBuffer(w, SW_BUFFER_POSITIONS, &x) != SW_OK) {
        CHECK(false, "%s: map: %s", when, swGetLastError());
        return;
    }
    swWorld_MapBuffer(w, SW_BUFFER_WETNESS, &wet);
    CHECK(x.count == s.particleCount, "%s: %u particles in the buffer, stats say %u", when, x.count, s.particleCount);
    double water = 0.0;
    bool finite = true;
    for (uint32_t i = 0; i < x.count; ++i) {
        const float* p = reinterpret_cast<const float*>(static_cast<const unsigned char*>(x.data) + size_t(i) * x.stride);
        finite = finite && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
        water += double(*reinterpret_cast<const float*>(static_cast<const unsigned char*>(wet.data) + size_t(i) * wet.stride));
    }
    swWorld_UnmapBuffer(w, SW_BUFFER_WETNESS);
    swWorld_UnmapBuffer(w, SW_BUFFER_POSITIONS);
    CHECK(finite, "%s: a position is not finite", when);
    CHECK(std::fabs(water - s.waterTotal) < 1e-3 * (1.0 + s.waterTotal), "%s: buffers hold %.6f water, stats say %.6f",
          when, water, s.waterTotal);
    CHECK(std::fabs(s.waterTotal - (s.waterAdded + s.waterEmitted)) < 1e-9 * (1.0 + s.waterTotal),
          "%s: water total %.9f != added %.9f + emitted %.9f", when, s.waterTotal, s.waterAdded, s.waterEmitted);
}

// The world's snapshot: everything a step reads and writes (swWorld_SaveToMemory).
std::vector<uint8_t> snapshotOf(swWorldId w) {
    uint64_t size = 0;
    if (swWorld_SaveToMemory(w, nullptr, 0, &size) != SW_OK) return {};
    std::vector<uint8_t> bytes(size);
    if (swWorld_SaveToMemory(w, bytes.data(), size, &size) != SW_OK) return {};
    return bytes;
}

bool sameCounts(const swStats& a, const swStats& b) {
    return a.particleCount == b.particleCount && a.waterTotal == b.waterTotal && a.waterAdded == b.waterAdded &&
           a.waterEmitted == b.waterEmitted && a.substepsTotal == b.substepsTotal && a.time == b.time;
}

uint32_t lastId(swWorldId w) {  // the highest particle id: the next add's ids follow it
    swBufferView v{};
    if (swWorld_MapBuffer(w, SW_BUFFER_IDS, &v) != SW_OK) return 0;
    uint32_t m = 0;
    for (uint32_t i = 0; i < v.count; ++i)
        m = std::max(m, *reinterpret_cast<const uint32_t*>(static_cast<const unsigned char*>(v.data) + size_t(i) * v.stride));
    swWorld_UnmapBuffer(w, SW_BUFFER_IDS);
    return m;
}

// Runs `call` on a world from `setup` with memory to spare, recording its allocation sites, then
// again with each site failing at its first allocation and, where it allocates more than once, at
// its last; `afterFailure` checks each failure. Returns the number of failures made.
template <class Setup, class Call, class AfterFailure>
int everySite(const char* name, Setup&& setup, Call&& call, AfterFailure&& afterFailure) {
    std::vector<Site> sites;
    sites.reserve(4096);
    long allocations = 0;
    {
        swWorldId w = setup();
        gSites = &sites;
        gMode.store(kRecord);
        const swResult r = call(w);
        gMode.store(kOff);
        gSites = nullptr;
        CHECK(r == SW_OK, "%s: returned %d with memory to spare: %s", name, int(r), swGetLastError());
        if (swWorld_IsValid(w)) swDestroyWorld(w);
    }
    int failures = 0;
    for (const Site& site : sites) {
        allocations += site.count;
        for (long nth : {0L, site.count - 1}) {
            swWorldId w = setup();
            const long failuresBefore = gFailures.load();
            gArmedSite.store(site.id);
            gArmedLeft.store(nth);
            gMode.store(kArmed);
            const swResult r = call(w);
            gMode.store(kOff);
            const bool failed = gFailures.load() != failuresBefore;
            CHECK(failed, "%s: site %016llx's allocation %ld of %ld was not reached", name,
                  (unsigned long long)site.id, nth + 1, site.count);
            if (failed) {
                ++failures;
                if (r != SW_OK)
                    CHECK(r == SW_ERROR_OUT_OF_MEMORY, "%s, site %016llx's allocation %ld failed: returned %d (%s)",
                          name, (unsigned long long)site.id, nth + 1, int(r), swGetLastError());
                afterFailure(w, r, long(failures));
            }
            if (swWorld_IsValid(w)) swDestroyWorld(w);
            if (site.count == 1) break;  // its first allocation is its last
        }
    }
    std::printf("%s: %ld allocations from %zu sites, each site failed at its first and last allocation (%d "
                "failures): refused with SW_ERROR_OUT_OF_MEMORY or survived, checks so far %d, failed %d\n",
                name, allocations, sites.size(), failures, swcheck::gChecks, swcheck::gFailed);
    return failures;
}

void testBackend(swBackend backend) {
    const char* bn = backend == SW_BACKEND_GL ? "gl" : "cpu";
    {
        swWorldId probe = busyWorld(backend, 0);
        if (!swWorld_IsValid(probe)) {
            std::printf("%s: skipped (%s)\n", bn, swGetLastError());
            return;
        }
        swDestroyWorld(probe);
    }
    char name[96];
    // swCreateWorld: out of memory says so, and makes no world.
    std::snprintf(name, sizeof name, "%s swCreateWorld", bn);
    swWorldId created{};
    everySite(
        name, [] { return swWorldId{}; },
        [&](swWorldId) {
            swWorldDef def = swDefaultWorldDef();
            def.backend = backend;
            def.maxParticles = 4000;
            created = swWorldId{};
            const swResult r = swCreateWorld(&def, &created);
            if (r == SW_OK) swDestroyWorld(created);
            return r;
        },
        [&](swWorldId, swResult r, long k) {
            CHECK(r == SW_ERROR_OUT_OF_MEMORY, "%s, failure %ld: %d (%s)", name, k, int(r), swGetLastError());
            CHECK(!swWorld_IsValid(created), "%s, failure %ld: a world was left", name, k);
        });
    // swWorld_AddWaterBox and swWorld_AddSandBox: a failed add changes nothing.
    for (int sand = 0; sand < 2; ++sand) {
        std::snprintf(name, sizeof name, "%s %s", bn, sand ? "swWorld_AddSandBox" : "swWorld_AddWaterBox");
        swStats before{};
        uint32_t idBefore = 0;
        everySite(
            name,
            [&] {
                swWorldId w = busyWorld(backend, 0);
                before = statsOf(w);
                idBefore = lastId(w);
                return w;
            },
            [&](swWorldId w) {
                swBoxDef b = swDefaultBoxDef();
                b.lo = v3(0.15f, 0.1f, 0.15f);  // 27 grains or 216 water particles
                b.hi = v3(0.21f, 0.16f, 0.21f);
                b.wetness = 0.2f;
                return sand ? swWorld_AddSandBox(w, &b, nullptr) : swWorld_AddWaterBox(w, &b, nullptr);
            },
            [&](swWorldId w, swResult r, long k) {
                const swStats after = statsOf(w);
                if (r != SW_OK) {
                    CHECK(sameCounts(before, after), "%s, failure %ld: the failed add changed the counts", name, k);
                    CHECK(lastId(w) == idBefore, "%s, failure %ld: ids moved", name, k);
                }
                checkTruthful(w, name);
                // The ids go on from where they were: an add now takes the next ones.
                swParticlesDef p = swDefaultParticlesDef();
                const float at[3] = {0.15f, 0.2f, 0.15f};
                p.count = 1;
                p.phase = SW_PHASE_FLUID;
                p.positions = at;
                CHECK(swWorld_AddParticles(w, &p, nullptr) == SW_OK, "%s: add after: %s", name, swGetLastError());
                if (r != SW_OK) CHECK(lastId(w) == idBefore + 1, "%s, failure %ld: an id was used up", name, k);
            });
    }
    // swWorld_Step, on a warm world and on a cold one (whose first step makes the grid): a step
    // that fails changes nothing, bit for bit (the world's snapshot is the one from before it), and
    // the step after it, with memory back, makes the world that the step would have made had it
    // never failed (the snapshot of a twin world stepped once with memory to spare).
    for (int warm = 0; warm < 2; ++warm) {
        std::snprintf(name, sizeof name, "%s swWorld_Step (%s)", bn, warm ? "warm" : "first step");
        std::vector<uint8_t> before, stepped;
        {
            swWorldId twin = busyWorld(backend, warm ? 2 : 0);
            CHECK(swWorld_Step(twin, 1.0f / 60.0f, 0) == SW_OK, "%s: the twin's step: %s", name, swGetLastError());
            stepped = snapshotOf(twin);
            swDestroyWorld(twin);
        }
        everySite(
            name,
            [&] {
                swWorldId w = busyWorld(backend, warm ? 2 : 0);
                before = snapshotOf(w);
                return w;
            },
            [&](swWorldId w) { return swWorld_Step(w, 1.0f / 60.0f, 0); },
            [&](swWorldId w, swResult r, long k) {
                checkTruthful(w, name);
                if (r != SW_OK) {
                    CHECK(snapshotOf(w) == before, "%s, failure %ld: the failed step changed the world", name, k);
                    const swResult again = swWorld_Step(w, 1.0f / 60.0f, 0);
                    CHECK(again == SW_OK, "%s: the step after a failed one: %s", name, swGetLastError());
                    checkTruthful(w, name);
                }
                CHECK(snapshotOf(w) == stepped, "%s, failure %ld: the world differs from its twin's, stepped "
                      "with memory to spare", name, k);
            });
    }
}

}  // namespace

int main() {
    dl_iterate_phdr(findLibrary, nullptr);
    if (gLibraryBegin == gLibraryEnd) {
        std::printf("libsandwater is not loaded: 1 failed\n");
        return 1;
    }
    siteHere();  // backtrace's first call loads the unwinder: not while a call is under test
    testBackend(SW_BACKEND_CPU);
    if (const char* gl = std::getenv("SANDWATER_TEST_BACKENDS"); !gl || std::string_view(gl).find("gl") != std::string_view::npos)
        testBackend(SW_BACKEND_GL);
    return swcheck::report();
}
