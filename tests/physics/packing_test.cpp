// Sand boxes as a user makes them (swWorld_AddSandBox with swDefaultBoxDef, the default model and
// parameters, automatic substeps): the default random packing is deterministic, has no overlaps and
// no columns, and behaves like sand: a dry block twice as tall as it is wide slumps, a damp one
// stands, and the wetnesses order as in the paper's Fig. 7. The lattice stays available as an
// option, and a dry block of it is the brick that nothing disturbs (the reason for the default).
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "physics_util.h"

namespace {

using namespace swtest;

// Grains read back in insertion order (ids), as positions.
std::vector<Particle> byId(swWorldId world) {
    std::vector<Particle> ps = readParticles(world);
    std::sort(ps.begin(), ps.end(), [](const Particle& a, const Particle& b) { return a.id < b.id; });
    return ps;
}

swWorldDef defaultsOn(swBackend backend, swModel model = SW_MODEL_DEFAULT, uint64_t seed = 1) {
    swWorldDef def = swDefaultWorldDef();
    def.backend = backend;
    def.model = model;
    def.particleRadius = kR;
    def.params = swDefaultModelParams(kR);
    def.maxParticles = 20000;
    def.seed = seed;
    def.threadCount = 2;
    return def;
}

// The packing itself (no stepping): made on the host, the same on every backend, so cpu only.
class Packing : public BackendTest<> {};

TEST_P(Packing, DefaultIsARandomPackingWithoutOverlapsOrColumnsAndTheLatticeIsAnOption) {
    const swVec3 lo = vec3(0.3f, 0.0f, 0.3f), hi = vec3(0.42f, 0.2f, 0.42f);  // 6 x 10 x 6 sites
    auto make = [&](uint64_t seed, swPacking packing, std::vector<Particle>& out) {
        World world(defaultsOn(backend(), SW_MODEL_DEFAULT, seed));
        ASSERT_TRUE(world.valid()) << swGetLastError();
        swBoxDef box = boxDef(lo, hi);
        box.packing = packing;
        uint32_t added = 0;
        SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &box, &added));
        ASSERT_EQ(added, 360u) << "the count is the lattice's, whatever the packing";
        out = byId(world.id());
    };
    std::vector<Particle> a, b, c, lattice;
    make(1, SW_PACKING_RANDOM, a);
    make(1, SW_PACKING_RANDOM, b);
    make(2, SW_PACKING_RANDOM, c);
    make(1, SW_PACKING_LATTICE, lattice);
    ASSERT_EQ(a.size(), 360u);

    // Deterministic: the same seed gives the same bits; another seed another packing.
    double moved = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
        for (int k = 0; k < 3; ++k) EXPECT_EQ(a[i].x[k], b[i].x[k]) << "grain " << i;
        moved += std::fabs(a[i].x[0] - c[i].x[0]);
    }
    EXPECT_GT(moved / a.size(), 0.1 * kR) << "the seed does not change the packing";

    // No overlaps (to the relaxation's 1e-3 R), every centre at least R inside the box.
    double closest = 1e9;
    for (size_t i = 0; i < a.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            const float l = (&lo.x)[k], h = (&hi.x)[k];
            EXPECT_GE(a[i].x[k], l + kR * (1 - 1e-5f)) << "grain " << i << " axis " << k;
            EXPECT_LE(a[i].x[k], h - kR * (1 - 1e-5f)) << "grain " << i << " axis " << k;
        }
        for (size_t j = i + 1; j < a.size(); ++j) {
            double r2 = 0;
            for (int k = 0; k < 3; ++k) r2 += double(a[i].x[k] - a[j].x[k]) * (a[i].x[k] - a[j].x[k]);
            closest = std::min(closest, std::sqrt(r2));
        }
    }
    EXPECT_GE(closest, 2.0 * kR * (1.0 - 2e-3)) << "grains overlap";

    // No columns: on the lattice every grain below the top has one exactly above it (within 0.1 R
    // sideways, 2R up: 324 of 360); in the random packing few do (measured 22: the relaxation pushes
    // a pair that overlaps nearly vertically apart vertically). Fewer than a tenth.
    auto stacked = [](const std::vector<Particle>& ps) {
        int count = 0;
        for (const Particle& p : ps)
            for (const Particle& q : ps) {
                const float dx = q.x[0] - p.x[0], dz = q.x[2] - p.x[2], dy = q.x[1] - p.x[1];
                if (dx * dx + dz * dz < 0.01f * kR * kR && dy > 1.9f * kR && dy < 2.1f * kR) {
                    ++count;
                    break;
                }
            }
        return count;
    };
    const int stackedRandom = stacked(a), stackedLattice = stacked(lattice);
    std::printf("packing (%s): closest pair %.5f R, grains with one exactly above: random %d, lattice %d of %zu\n",
                backendName(backend()), closest / kR, stackedRandom, stackedLattice, a.size());
    EXPECT_EQ(stackedLattice, 324) << "the lattice option is the simple cubic lattice (6 x 9 x 6 below the top)";
    EXPECT_LT(stackedRandom, 36) << "the random packing has columns";
    // The lattice option: sites half a spacing inside lo, spacing 2R.
    for (const Particle& p : lattice)
        for (int k = 0; k < 3; ++k) {
            const double steps = (p.x[k] - (&lo.x)[k] - kR) / (2 * kR);
            EXPECT_NEAR(steps, std::round(steps), 1e-4);
        }

    // A packing value the header does not name is refused, and nothing is added.
    World world(defaultsOn(backend()));
    swBoxDef bad = boxDef(lo, hi);
    bad.packing = swPacking(7);
    EXPECT_EQ(swWorld_AddSandBox(world.id(), &bad, nullptr), SW_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(swGetLastError()).find("packing"), std::string::npos) << swGetLastError();
    EXPECT_EQ(stats(world.id()).particleCount, 0u);
}

INSTANTIATE_TEST_SUITE_P(Backends, Packing, ::testing::Values(SW_BACKEND_CPU), ParamName());

// Blocks twice as tall as wide (10 x 20 x 10 cm, 250 grains each), dropped at once in one world,
// far apart: dry, damp (w = 0.05, the strongest cohesion), wet (0.25) and overwet (0.9). After 3 s:
// - a dry block slumps below half its height under both models (Lube et al. 2004 measure about a
//   third for this aspect ratio; measured 0.25 static, 0.15-0.17 paper, which has no static friction);
// - in the static model a damp block keeps 85% (measured 0.97), a wet one stands higher than the dry
//   one (0.94) and an overwet one lower (0.16): Fig. 7's order;
// - under the paper model a dry block on the lattice option keeps 0.99 of its height: its columns of
//   grains exactly on top of each other stand, as nothing there breaks their symmetry (why the
//   lattice is not the default). Under the static model it falls (to 0.25) since mu_r is 0.30 (it stood
//   at 0.4, the default until 2026-12-22), so there it is printed, not held; the lattice's sites
//   are tested by Packing.DefaultIsARandomPacking... above.
class Blocks : public BackendTest<BackendModel> {
protected:
    swModel model() const { return std::get<1>(GetParam()); }
};

TEST_P(Blocks, DryBlocksSlumpAndDampOnesStandAtTheDefaults) {
    World world(defaultsOn(backend(), model()));
    ASSERT_TRUE(world.valid()) << swGetLastError();
    const bool staticModel = model() == SW_MODEL_STATIC;
    struct Block {
        const char* name;
        float wetness;
        swPacking packing;
        float x;
    };
    std::vector<Block> blocks = {{"dry", 0.0f, SW_PACKING_RANDOM, 0.15f}, {"dry lattice", 0.0f, SW_PACKING_LATTICE, 0.85f}};
    if (staticModel) {
        blocks.push_back({"damp", 0.05f, SW_PACKING_RANDOM, 0.15f});
        blocks.push_back({"wet", 0.25f, SW_PACKING_RANDOM, 0.5f});
        blocks.push_back({"overwet", 0.9f, SW_PACKING_RANDOM, 0.85f});
    }
    // Two rows along z (0.2 and 0.8), so that no two blocks' heaps meet.
    std::vector<uint32_t> firstId;
    uint32_t next = 0;
    for (size_t b = 0; b < blocks.size(); ++b) {
        const float z = b < 2 ? 0.2f : 0.75f;
        const swBoxDef box = [&] {
            swBoxDef d = boxDef(vec3(blocks[b].x - 0.05f, 0.0f, z - 0.05f), vec3(blocks[b].x + 0.05f, 0.2f, z + 0.05f),
                                blocks[b].wetness);
            d.packing = blocks[b].packing;
            return d;
        }();
        uint32_t added = 0;
        SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &box, &added));
        ASSERT_EQ(added, 250u);
        firstId.push_back(next);
        next += added;
    }
    for (int f = 0; f < 90; ++f) SW_ASSERT_OK(swWorld_Step(world.id(), 1.0f / 30.0f, 0));

    // Height: the 99th percentile of the grains' tops (a lone grain on top does not count).
    const std::vector<Particle> ps = readParticles(world.id());
    std::vector<double> ratio(blocks.size());
    for (size_t b = 0; b < blocks.size(); ++b) {
        std::vector<float> tops;
        for (const Particle& p : ps)
            if (p.id >= firstId[b] && p.id < firstId[b] + 250) tops.push_back(p.x[1] + kR);
        ASSERT_EQ(tops.size(), 250u);
        std::sort(tops.begin(), tops.end());
        ratio[b] = tops[size_t(0.99 * (tops.size() - 1))] / 0.2;
        std::printf("block (%s, %s): %s keeps %.2f of its height\n", backendName(backend()), modelName(model()),
                    blocks[b].name, ratio[b]);
    }
    EXPECT_LT(ratio[0], 0.5) << "a dry block of the default packing stood";
    if (!staticModel) {
        EXPECT_GT(ratio[1], 0.95) << "the lattice option is no longer the lattice that stands";
    } else {
        EXPECT_GE(ratio[2], 0.85) << "a damp block did not stand";
        EXPECT_GT(ratio[3], ratio[0] + 0.2) << "a wet block did not stand higher than a dry one";
        EXPECT_LT(ratio[4], ratio[0]) << "an overwet block did not spread flatter than a dry one";
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, Blocks, testBackendsAndModels(), ParamName());

// The damp column: 16 cm wide and 40 cm tall (1280 grains, w = 0.05), dropped at once at the
// defaults, keeps at least 85% of its height after 3 s, as real damp sand of that width does
// (Pakpour et al. 2012 stand such columns well over half a metre). Measured on cpu: 0.95. With the
// cohesion of five grain weights used before (k_c, now fourteen) it fell to 0.41; with ten and the
// rolling friction mu_r = 0.33 to 0.38 (ten had held it, 0.97, when mu_r was 0.4); with twelve and
// mu_r = 0.30 to 0.39 (twelve held it, 0.95, at mu_r = 0.33; thirteen and fourteen hold it at 0.30).
class DampColumn : public BackendTest<> {};

TEST_P(DampColumn, SixteenCentimetresWideStandsFortyTall) {
    World world(defaultsOn(backend()));
    ASSERT_TRUE(world.valid()) << swGetLastError();
    const float height = 0.4f;
    const swBoxDef box = boxDef(vec3(0.42f, 0.0f, 0.42f), vec3(0.58f, height, 0.58f), 0.05f);
    uint32_t added = 0;
    SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &box, &added));
    ASSERT_EQ(added, 1280u);
    for (int f = 0; f < 90; ++f) SW_ASSERT_OK(swWorld_Step(world.id(), 1.0f / 30.0f, 0));
    std::vector<float> tops;
    for (const Particle& p : readParticles(world.id())) tops.push_back(p.x[1] + p.radius);
    std::sort(tops.begin(), tops.end());
    const double kept = tops[size_t(0.99 * (tops.size() - 1))] / height;
    std::printf("damp column 16 x 40 cm (%s): keeps %.2f of its height\n", backendName(backend()), kept);
    EXPECT_GE(kept, 0.85) << "a damp column 16 cm wide did not stand 40 cm tall";
}

INSTANTIATE_TEST_SUITE_P(Backends, DampColumn, testBackends(), ParamName());

}  // namespace
