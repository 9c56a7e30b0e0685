// Calls on one world from two threads at once. A world is not thread-safe; the library detects an
// overlap with a guard held for the length of each call and refuses the later call with
// SW_ERROR_BUSY (naming the call that holds the world), so misuse costs an error, never memory:
// before the guard, two threads stepping one world, or a destroy during a step, crashed every
// time, and adding water beside a step left the water total wrong for good. The guard is in the C
// API layer, the same for every backend, so the cpu backend runs it (a gl world per case adds only
// minutes on llvmpipe).
//
// Each case runs two threads for up to 2 s: one steps the world in a loop, the other makes its
// call in a loop; every result must be SW_OK or SW_ERROR_BUSY (SW_ERROR_STALE_ID once the world
// is gone), at least one call must have been refused (the threads did overlap), and afterwards the
// world must hold what the successful calls put in: particle count and water budget.
#include <sandwater/sandwater.h>

#include "capi_check.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <thread>

namespace {

using swcheck::statsOf;
using swcheck::v3;

struct Scene {
    swWorldId world{};
    swEmitterId faucet{};
    swColliderId box{};
};

// Sand, water, a faucet and a kinematic box: each step some milliseconds on the cpu.
Scene makeScene() {
    Scene s;
    swWorldDef def = swDefaultWorldDef();
    def.backend = SW_BACKEND_CPU;
    def.maxParticles = 20000;
    def.domainMax = v3(0.3f, 0.3f, 0.3f);
    def.threadCount = 2;
    if (swCreateWorld(&def, &s.world) != SW_OK) {
        CHECK(false, "swCreateWorld: %s", swGetLastError());
        return s;
    }
    swBoxDef bed = swDefaultBoxDef();
    bed.hi = v3(0.3f, 0.06f, 0.3f);
    bed.wetness = 0.05f;
    swWorld_AddSandBox(s.world, &bed, nullptr);
    swFaucetDef f = swDefaultFaucetDef();
    f.position = v3(0.15f, 0.25f, 0.15f);
    swWorld_CreateFaucet(s.world, &f, &s.faucet);
    swcheck::addMovingBox(s.world, v3(0.05f, 0.05f, 0.15f), v3(0.1f, 0.0f, 0.0f), &s.box);
    return s;
}

struct Tally {
    std::atomic<int> ok{0}, busy{0}, stale{0}, other{0};
    void count(swResult r, const char* what) {
        if (r == SW_OK) ++ok;
        else if (r == SW_ERROR_BUSY) {
            ++busy;
            const char* e = swGetLastError();
            if (busy == 1) CHECK(e && std::strstr(e, "on another thread"), "%s: BUSY says \"%s\"", what, e ? e : "");
        } else if (r == SW_ERROR_STALE_ID) ++stale;
        else {
            ++other;
            std::printf("%s: unexpected %s: %s\n", what, swResultName(r), swGetLastError());
        }
    }
};

// Steps `s` on one thread and runs `call` on another until `done` says so or 2 s have passed.
// With `pause` the stepper leaves a 2 ms window between steps for the other thread's call.
void race(const char* name, Scene& s, Tally& stepping, Tally& calling, const std::function<swResult()>& call,
          const std::function<bool()>& done, bool pause = true) {
    std::atomic<bool> stop{false};
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    std::atomic<bool> started{false};
    std::thread stepper([&] {
        started.store(true);
        while (!stop.load()) {
            stepping.count(swWorld_Step(s.world, 1.0f / 60.0f, 0), name);
            if (pause) std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    });
    while (!started.load()) std::this_thread::yield();
    // Until the stepper is inside a step: a read of the stats is refused then.
    for (;;) {
        swStats st{};
        st.structSize = sizeof st;
        const swResult r = swWorld_GetStats(s.world, &st);
        if (r != SW_OK || std::chrono::steady_clock::now() > until) {
            calling.count(r, name);
            break;
        }
        std::this_thread::yield();
    }
    while (std::chrono::steady_clock::now() < until && !done()) {
        calling.count(call(), name);
        std::this_thread::yield();
    }
    stop.store(true);
    stepper.join();
    std::printf("%s: stepping %d ok, %d busy, %d stale; the other thread %d ok, %d busy, %d stale\n", name,
                stepping.ok.load(), stepping.busy.load(), stepping.stale.load(), calling.ok.load(), calling.busy.load(),
                calling.stale.load());
    CHECK(stepping.other == 0 && calling.other == 0, "%s: a call returned something else", name);
    CHECK(stepping.busy + calling.busy > 0, "%s: the two threads never overlapped", name);
}

// What the world holds against what went in.
void checkBudget(const char* name, swWorldId w, uint32_t expectedCount) {
    const swStats st = statsOf(w);
    swBufferView view{};
    CHECK(swWorld_MapBuffer(w, SW_BUFFER_POSITIONS, &view) == SW_OK, "%s: map: %s", name, swGetLastError());
    CHECK(view.count == st.particleCount, "%s: %u in the buffer, %u in the stats", name, view.count, st.particleCount);
    swWorld_UnmapBuffer(w, SW_BUFFER_POSITIONS);
    if (expectedCount) CHECK(st.particleCount == expectedCount, "%s: %u particles, expected %u", name, st.particleCount, expectedCount);
    CHECK(std::fabs(st.waterTotal - (st.waterAdded + st.waterEmitted)) < 1e-6 * (1.0 + st.waterTotal),
          "%s: water total %.6f != added %.6f + emitted %.6f", name, st.waterTotal, st.waterAdded, st.waterEmitted);
}

}  // namespace

int main() {
    {  // Two threads stepping one world.
        Scene s = makeScene();
        Tally a, b;
        race("two threads step one world", s, a, b, [&] { return swWorld_Step(s.world, 1.0f / 60.0f, 0); },
             [] { return false; });
        checkBudget("two threads step one world", s.world, 0);
        const swStats st = statsOf(s.world);
        CHECK(std::fabs(st.time - (a.ok + b.ok) / 60.0) < 1e-6, "time %.6f s after %d steps of 1/60 s", st.time,
              a.ok.load() + b.ok.load());
        swDestroyWorld(s.world);
    }
    {  // Adding water beside a step: every add that succeeded is there, and the water adds up.
        Scene s = makeScene();
        const double addedBefore = statsOf(s.world).waterAdded;
        const double wFluid = swDefaultModelParams(0.01f).w_fluid;
        Tally a, b;
        std::atomic<uint32_t> added{0};
        race("an add beside a step", s, a, b,
             [&] {
                 swBoxDef box = swDefaultBoxDef();
                 box.lo = v3(0.2f, 0.15f, 0.2f);
                 box.hi = v3(0.22f, 0.17f, 0.22f);  // 8 water particles
                 uint32_t n = 0;
                 const swResult r = swWorld_AddWaterBox(s.world, &box, &n);
                 if (r == SW_OK) added += n;
                 return r;
             },
             [&] { return added >= 4000; });
        // (Water soaks into the bed, so the particle count is not the adds' sum: the water is.)
        checkBudget("an add beside a step", s.world, 0);
        const double addedWater = statsOf(s.world).waterAdded - addedBefore;
        CHECK(std::fabs(addedWater - double(added) * wFluid) < 1e-6 * (1.0 + addedWater),
              "%u particles added, water added %.6f, expected %.6f", added.load(), addedWater, double(added) * wFluid);
        swDestroyWorld(s.world);
    }
    {  // Emitter and collider calls beside a step.
        Scene s = makeScene();
        Tally a, b;
        int k = 0;
        race("emitter and collider calls beside a step", s, a, b,
             [&] {
                 ++k;
                 return k % 2 ? swEmitter_SetRate(s.faucet, 1.0f, 500.0f + float(k % 7))
                              : swCollider_SetVelocity(s.box, v3(0.1f, 0.0f, 0.0f), v3(0, 0, 0));
             },
             [] { return false; });
        checkBudget("emitter and collider calls beside a step", s.world, 0);
        swDestroyWorld(s.world);
    }
    {  // Destroying a world while another thread steps it back to back: refused (or, in a gap
       // between two steps, done, and the stepper's next call finds the world gone).
        Scene s = makeScene();
        Tally a, b;
        bool destroyed = false;
        race("a destroy during a step", s, a, b,
             [&] {
                 const swResult r = swDestroyWorld(s.world);
                 destroyed = destroyed || r == SW_OK;
                 return r;
             },
             [&] { return destroyed; }, false);
        if (!destroyed) CHECK(swDestroyWorld(s.world) == SW_OK, "destroy after the steps: %s", swGetLastError());
        CHECK(!swWorld_IsValid(s.world), "the world is still valid");
    }
    return swcheck::report();
}
