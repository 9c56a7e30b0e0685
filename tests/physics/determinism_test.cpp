// Every backend is deterministic (SPEC 6, STYLE: gathers, two-pass counts and stable sorts, no
// float atomics): the same scene run twice, or with 1, 2 or 3 worker threads, gives bitwise the same
// particles in the same order. The thread count is a cpu setting; on gl the four runs are four runs
// of the same input, which must be bitwise identical all the same (no atomics deciding an order).
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <cstdio>
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "physics_util.h"

namespace {

using namespace swtest;

struct Snapshot {
    // Raw bytes of each mapped buffer, element by element (positions and velocities without the
    // padding float, which the header leaves unspecified).
    std::vector<uint8_t> positions, velocities, wetness, ids, phase;
    uint32_t count = 0;
    uint32_t threads = 0;  // worker threads the world resolved
    swStats stats{};
};

// A mixed scene: a bed of sand (10 x 4 x 10 = 400 grains), a block of water (10 x 6 x 10 = 600)
// resting on one side of it, and a faucet pouring on the other side; 400 substeps of 125 us with
// absorption and spreading active, and the particles re-sorted by cell every substep.
Snapshot runMixedScene(swBackend backend, uint32_t threads, swModel model) {
    Snapshot snap;
    swWorldDef def = worldDef(backend);
    def.model = model;
    def.threadCount = threads;
    def.seed = 42;
    def.domainMin = vec3(0, 0, 0);
    def.domainMax = vec3(0.2f, 0.3f, 0.2f);
    World world(def);
    EXPECT_TRUE(world.valid()) << swGetLastError();
    if (!world.valid()) return snap;
    snap.threads = info(world.id()).threadCount;
    const swBoxDef sand = boxDef(vec3(0, 0, 0), vec3(0.2f, 8 * kR, 0.2f));
    // Touching the bed (lowest fluid layer 1.5 R above the top grains' centres): absorbs at once.
    const swBoxDef water = boxDef(vec3(0.0f, 8 * kR, 0.0f), vec3(10 * kR, 14 * kR, 10 * kR));
    uint32_t n = 0;
    EXPECT_EQ(swWorld_AddSandBox(world.id(), &sand, &n), SW_OK) << swGetLastError();
    EXPECT_EQ(swWorld_AddWaterBox(world.id(), &water, &n), SW_OK) << swGetLastError();
    swFaucetDef faucet = swDefaultFaucetDef();
    faucet.position = vec3(0.15f, 0.11f, 0.15f);  // reaches the bed after ~20 ms
    faucet.direction = vec3(0.2f, -1, 0.1f);
    faucet.speed = 1.5f;
    faucet.radius = 2 * kR;
    faucet.rate = 1500.0f;
    swEmitterId emitter{};
    EXPECT_EQ(swWorld_CreateFaucet(world.id(), &faucet, &emitter), SW_OK) << swGetLastError();
    for (int f = 0; f < 10; ++f) EXPECT_EQ(swWorld_Step(world.id(), 40 * 1.25e-4f, 40), SW_OK) << swGetLastError();

    std::string error;
    uint32_t c[5] = {};
    EXPECT_TRUE(readBuffer(world.id(), SW_BUFFER_POSITIONS, 12, snap.positions, c[0], error)) << error;
    EXPECT_TRUE(readBuffer(world.id(), SW_BUFFER_VELOCITIES, 12, snap.velocities, c[1], error)) << error;
    EXPECT_TRUE(readBuffer(world.id(), SW_BUFFER_WETNESS, 4, snap.wetness, c[2], error)) << error;
    EXPECT_TRUE(readBuffer(world.id(), SW_BUFFER_IDS, 4, snap.ids, c[3], error)) << error;
    EXPECT_TRUE(readBuffer(world.id(), SW_BUFFER_PHASE, 1, snap.phase, c[4], error)) << error;
    snap.count = c[0];
    snap.stats = stats(world.id());
    return snap;
}

// Index of the first element whose bytes differ, or -1.
long firstDifference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, size_t elementBytes) {
    const size_t n = std::min(a.size(), b.size()) / elementBytes;
    for (size_t i = 0; i < n; ++i)
        if (std::memcmp(a.data() + i * elementBytes, b.data() + i * elementBytes, elementBytes) != 0) return long(i);
    return a.size() == b.size() ? -1 : long(n);
}

void expectBitwiseEqual(const Snapshot& a, const Snapshot& b, const char* what) {
    ASSERT_EQ(a.count, b.count) << what;
    EXPECT_EQ(a.stats.fluidCount, b.stats.fluidCount) << what;
    EXPECT_EQ(a.stats.wetCount, b.stats.wetCount) << what;
    EXPECT_EQ(a.stats.overwetCount, b.stats.overwetCount) << what;
    EXPECT_EQ(std::memcmp(&a.stats.waterTotal, &b.stats.waterTotal, sizeof(double)), 0) << what << ": water total";
    EXPECT_EQ(firstDifference(a.ids, b.ids, 4), -1) << what << ": particle order or ids differ at this index";
    EXPECT_EQ(firstDifference(a.phase, b.phase, 1), -1) << what << ": phases differ at this index";
    EXPECT_EQ(firstDifference(a.positions, b.positions, 12), -1) << what << ": positions differ at this index";
    EXPECT_EQ(firstDifference(a.velocities, b.velocities, 12), -1) << what << ": velocities differ at this index";
    EXPECT_EQ(firstDifference(a.wetness, b.wetness, 4), -1) << what << ": wetness differs at this index";
}

// Both granular models: the static one keeps per-contact history that is re-sorted with the grains.
class Determinism : public BackendTest<BackendModel> {};

TEST_P(Determinism, RunsAreBitwiseIdenticalForAnyThreadCount) {
    const swModel model = std::get<1>(GetParam());
    const Snapshot first = runMixedScene(backend(), 1, model);
    ASSERT_EQ(first.stats.sandCount, 400u);
    ASSERT_GT(first.stats.fluidCount, 0u);
    // The scene is not trivial: water was absorbed and emitted, so every pass had work.
    EXPECT_GT(first.stats.wetCount + first.stats.overwetCount, 0u) << "no grain got wet";
    EXPECT_GT(first.stats.waterEmitted, 0.0);
    expectBitwiseEqual(first, runMixedScene(backend(), 1, model), "second run, 1 thread");
    // The gl backend has no worker threads (a def's threadCount does not reach it): its runs on
    // two and three would be a third and a fourth repeat of the one above.
    if (backend() != SW_BACKEND_CPU) return;
    const Snapshot two = runMixedScene(backend(), 2, model), three = runMixedScene(backend(), 3, model);
    std::printf("determinism (%s): %u particles; worker threads resolved: %u, %u, %u\n", backendName(backend()),
                first.count, first.threads, two.threads, three.threads);
    EXPECT_EQ(two.threads, 2u) << "the 2-thread run did not run on 2 threads";
    expectBitwiseEqual(first, two, "2 threads");
    expectBitwiseEqual(first, three, "3 threads");
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(Backends, Determinism, testBackendsAndModels(), ParamName());
