// Wetness through the C API (SPEC 2, the paper's 4.2-4.5): water is conserved while a faucet pours
// on sand, no grain holds more than w_max, saturated sand absorbs nothing, and a larger k_p spreads
// overwet water faster.
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "physics_util.h"

namespace {

using namespace swtest;

// Sums of the mapped wetness buffer, in double, per phase.
struct WaterCount {
    double fluid = 0, sand = 0;
    uint32_t fluidCount = 0, sandCount = 0;
    float sandMax = 0, sandMin = 0, fluidMax = 0, fluidMin = 0;
    uint32_t saturated = 0;  // grains at w_max
};

WaterCount countWater(swWorldId world, float wMax) {
    WaterCount c;
    c.sandMin = c.fluidMin = INFINITY;
    c.sandMax = c.fluidMax = -INFINITY;
    for (const Particle& p : readParticles(world)) {
        if (p.phase == SW_PHASE_SAND) {
            c.sand += p.wetness;
            ++c.sandCount;
            c.sandMax = std::max(c.sandMax, p.wetness);
            c.sandMin = std::min(c.sandMin, p.wetness);
            if (p.wetness == wMax) ++c.saturated;
        } else {
            c.fluid += p.wetness;
            ++c.fluidCount;
            c.fluidMax = std::max(c.fluidMax, p.wetness);
            c.fluidMin = std::min(c.fluidMin, p.wetness);
        }
    }
    return c;
}

// ---------------------------------------------------------------------------------------------
// A faucet pours on a bed of sand for 2400 substeps; after every substep the water in all particles
// (fluid particles' water plus grains' wetness, summed in double from the mapped buffer) must equal
// the water poured in, emitted * w_fluid, and no grain may hold more than w_max.
//
// w_fluid is raised to w_max (1.0) so that a single fluid particle can overfill a wet grain: the
// w_max limit is exercised (a transfer that would overflow is limited; the rest stays in the fluid
// particle). With the default w_fluid = 0.25 and absorption only into grains below w_threshold = 0.5,
// no grain could ever pass 0.75 and the limit would go untested.
//
// Bound. Each transfer rounds the giver and the receiver to float (half an ulp, <= 6e-8 for values
// <= 1, random sign); the scene makes ~3e5 such roundings (~80 overwet grains and their receivers
// over 2000 substeps, plus absorption), so the drift expected is ~sqrt(3e5) * 3e-8 = 2e-5 absolute,
// ~6e-8 of the ~290 units poured (measured: 3e-8). The bound 1e-6 relative is 15x above that and far
// below one fluid particle's water (1 / 290 = 3e-3 of the total): losing or duplicating one particle's
// water fails, and so does a giver that keeps 0.1% of what it spreads (measured 1.2e-5).
// A faucet 0.09 m above the bed pours 1000 particles/s at 1 m/s (its nozzle allows 1257/s).
swFaucetDef bedFaucet() {
    swFaucetDef faucet = swDefaultFaucetDef();
    faucet.position = vec3(0.08f, 0.15f, 0.08f);
    faucet.direction = vec3(0, -1, 0);
    faucet.speed = 1.0f;
    faucet.radius = 2 * kR;
    faucet.rate = 1000.0f;
    return faucet;
}

class WaterBudget : public BackendTest<BackendModel> {};

TEST_P(WaterBudget, WaterIsConservedAndNoGrainExceedsWMaxUnderAFaucet) {
    swWorldDef def = worldDef(backend());
    def.model = std::get<1>(GetParam());
    def.domainMin = vec3(0, 0, 0);
    def.domainMax = vec3(0.16f, 0.3f, 0.16f);
    def.params.w_fluid = def.params.w_max;
    World world(def);
    ASSERT_TRUE(world.valid()) << swGetLastError();
    swModelParams params{};
    SW_ASSERT_OK(swWorld_GetParams(world.id(), &params));
    const float wMax = params.w_max;

    // 8 x 3 x 8 = 192 dry grains on the floor.
    uint32_t grains = 0;
    const swBoxDef sand = boxDef(vec3(0, 0, 0), vec3(0.16f, 6 * kR, 0.16f));
    SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &sand, &grains));
    ASSERT_EQ(grains, 192u);

    const swFaucetDef faucet = bedFaucet();
    swEmitterId emitter{};
    SW_ASSERT_OK(swWorld_CreateFaucet(world.id(), &faucet, &emitter));

    // Fixed substeps of 125 us, below the automatic choice (DEM contact duration / 10 = 147 us).
    const float substep = 1.25e-4f;
    const int substeps = 2400;
    double worstRelative = 0.0, worstStatsGap = 0.0;
    float sandMax = 0.0f;
    uint64_t emitted = 0;
    for (int s = 0; s < substeps; ++s) {
        SW_ASSERT_OK(swWorld_Step(world.id(), substep, 1));
        swFaucetDef now{};
        SW_ASSERT_OK(swEmitter_GetDef(emitter, &now, &emitted));
        const WaterCount c = countWater(world.id(), wMax);
        const double poured = double(emitted) * params.w_fluid;
        const double total = c.fluid + c.sand;
        if (poured > 0) worstRelative = std::max(worstRelative, std::fabs(total - poured) / poured);
        const swStats st = stats(world.id());
        worstStatsGap = std::max(worstStatsGap, std::fabs(st.waterTotal - total) / std::max(1.0, total));
        sandMax = std::max(sandMax, c.sandMax);
        ASSERT_LE(c.sandMax, wMax) << "a grain exceeds w_max at substep " << s;
        ASSERT_GE(c.sandMin, 0.0f) << "negative wetness at substep " << s;
        if (c.fluidCount > 0) {
            ASSERT_LE(c.fluidMax, params.w_fluid) << "a fluid particle carries more than w_fluid at substep " << s;
            ASSERT_GT(c.fluidMin, 0.0f) << "an empty fluid particle survived substep " << s;
        }
    }
    const WaterCount end = countWater(world.id(), wMax);
    const swStats st = stats(world.id());
    std::printf("faucet on sand (%s): %d substeps, %llu emitted, %u fluid left, water in sand %.3f, %u grains at "
                "w_max, %u overwet;\n  worst |water - poured| / poured = %.3g, worst |stats.waterTotal - sum| "
                "/ sum = %.3g, largest grain wetness %.7g (w_max %g)\n",
                backendName(backend()), substeps, (unsigned long long)emitted, end.fluidCount, end.sand,
                end.saturated, st.overwetCount, worstRelative, worstStatsGap, double(sandMax), double(wMax));
    RecordProperty("water_relative_error", std::to_string(worstRelative));
    EXPECT_GE(st.substepsTotal, 2000u);
    // The scene did what it is for: water was absorbed, some grains filled up, some water is still fluid.
    EXPECT_GT(emitted, 200u);
    EXPECT_LT(end.fluidCount, emitted) << "no absorption happened";
    EXPECT_GT(end.fluidCount, 0u);
    EXPECT_GT(end.saturated, 0u) << "no grain reached w_max: the limit was not exercised";
    EXPECT_LT(worstRelative, 1e-6);
    EXPECT_LT(worstStatsGap, 1e-9) << "swStats.waterTotal is not the sum of the wetness buffer";
    EXPECT_NEAR(st.waterEmitted, double(emitted) * params.w_fluid, 1e-9 * st.waterEmitted);
}

// ---------------------------------------------------------------------------------------------
// Sand already at w_max takes no water: a block of water resting on it keeps every particle and all
// its water, and every grain stays exactly at w_max (spreading finds no dry or wet neighbour either).
// The same scene with dry sand absorbs, so the water does reach the sand in this scene.
class SaturatedSand : public BackendTest<> {
protected:
    struct Outcome {
        uint32_t fluidBefore = 0, fluidAfter = 0;
        WaterCount end;
        double waterBefore = 0, waterAfter = 0;
    };

    Outcome pourOnSand(float sandWetness) const {
        Outcome o;
        swWorldDef def = worldDef(backend());
        def.domainMin = vec3(0, 0, 0);
        def.domainMax = vec3(12 * kR, 0.2f, 12 * kR);
        World world(def);
        EXPECT_TRUE(world.valid()) << swGetLastError();
        if (!world.valid()) return o;
        // 6 x 2 x 6 = 72 grains; above them, touching (the lowest fluid layer is 1.5 R above the top
        // grains' centres, within h = 2R), 12 x 4 x 12 = 576 fluid particles.
        const swBoxDef sand = boxDef(vec3(0, 0, 0), vec3(12 * kR, 4 * kR, 12 * kR), sandWetness);
        const swBoxDef water = boxDef(vec3(0, 4 * kR, 0), vec3(12 * kR, 8 * kR, 12 * kR));
        uint32_t grains = 0;
        EXPECT_EQ(swWorld_AddSandBox(world.id(), &sand, &grains), SW_OK) << swGetLastError();
        EXPECT_EQ(swWorld_AddWaterBox(world.id(), &water, &o.fluidBefore), SW_OK) << swGetLastError();
        EXPECT_EQ(grains, 72u);
        EXPECT_EQ(o.fluidBefore, 576u);
        o.waterBefore = stats(world.id()).waterTotal;
        // 0.1 s, automatic substeps: the water settles onto the grains.
        for (int f = 0; f < 5; ++f) EXPECT_EQ(swWorld_Step(world.id(), 0.02f, 0), SW_OK) << swGetLastError();
        const swStats st = stats(world.id());
        o.fluidAfter = st.fluidCount;
        o.waterAfter = st.waterTotal;
        swModelParams params{};
        swWorld_GetParams(world.id(), &params);
        o.end = countWater(world.id(), params.w_max);
        return o;
    }
};

TEST_P(SaturatedSand, AbsorbsNothing) {
    const swModelParams params = swDefaultModelParams(kR);
    const Outcome saturated = pourOnSand(params.w_max);
    EXPECT_EQ(saturated.fluidAfter, saturated.fluidBefore) << "saturated grains absorbed water";
    EXPECT_EQ(saturated.end.fluidCount, saturated.fluidBefore);
    EXPECT_EQ(saturated.end.sandMin, params.w_max);
    EXPECT_EQ(saturated.end.sandMax, params.w_max);
    EXPECT_EQ(saturated.end.fluidMin, params.w_fluid) << "a fluid particle gave part of its water";
    EXPECT_EQ(saturated.waterAfter, saturated.waterBefore);

    const Outcome dry = pourOnSand(0.0f);
    std::printf("water on sand for 0.1 s (%s): saturated sand keeps %u of %u fluid particles, dry sand %u\n",
                backendName(backend()), saturated.fluidAfter, saturated.fluidBefore, dry.fluidAfter);
    // The 36 top grains alone take w_threshold / w_fluid = 2 particles' water each before they stop
    // absorbing (measured: 216 of 576 absorbed, water also spreads to the lower layer).
    EXPECT_LT(dry.fluidAfter + 36, dry.fluidBefore) << "the control scene absorbed (almost) nothing";
}

// ---------------------------------------------------------------------------------------------
// A larger k_p spreads water faster (eq. 14: an overwet grain gives k_p (w - w_threshold) dt per
// substep, in equal parts, to its touching dry or wet neighbours).
//
// Scene: a column of sand in a box that fits it exactly (6 x 6 grains across): 4 dry layers with
// one layer at w_max = 1 on top, w_threshold = 0.2, radius shrink off (k_r = 0) so contacts do not
// change with wetness, no bridge. Each top grain touches one dry or wet neighbour, the one below
// (its side neighbours are overwet too), so its excess decays as exp(-k_p t) and passes to the
// layer below: after time T the water moved is 36 * 0.8 * (1 - exp(-k_p T)), as long as the
// layer below stays under w_threshold (it is then never overwet and the third layer stays dry).
// - k_p = 1/s, T = 0.1 s: 36 * 0.8 * 0.0952 = 2.74, second layer at 0.076 < 0.2: closed form, 5%
//   (the stack's contact is held by gravity throughout; what remains is discretisation, < 1%).
// - k_p = 20/s: the second layer reaches w_threshold after 14 ms, turns overwet and wets the third
//   one: more water moved (>= 36 * 0.2 = 7.2), more wet grains (72 instead of 36), wet grains deeper.
// The sand first settles for 0.1 s with k_p = 0, so that every contact exists when spreading starts.
// Its default-settings twin is OverwetSandWetsTheBedBelowAtTheDefaults.
struct SpreadOutcome {
    double moved = 0;         // water in the grains that started dry
    uint32_t wetGrains = 0;   // of those, grains with w > 0
    float deepestWetY = 1e9f; // lowest centre of a wet one, m
    // Adds up the grains of `world` whose ids are in `dry` (the grains that started dry).
    SpreadOutcome& of(swWorldId world, const std::set<uint32_t>& dry) {
        for (const Particle& p : readParticles(world)) {
            if (!dry.count(p.id)) continue;
            moved += p.wetness;
            if (p.wetness > 0) {
                ++wetGrains;
                deepestWetY = std::min(deepestWetY, p.x[1]);
            }
        }
        return *this;
    }
};

SpreadOutcome spreadFor(swBackend backend, float kP, float T) {
    SpreadOutcome o;
    swWorldDef def = worldDef(backend);
    def.domainMin = vec3(0, 0, 0);
    def.domainMax = vec3(12 * kR, 0.2f, 12 * kR);
    def.params.w_threshold = 0.2f;
    def.params.k_r = 0.0f;
    def.params.k_bridge = 0.0f;
    def.params.k_p = 0.0f;
    World world(def);
    EXPECT_TRUE(world.valid()) << swGetLastError();
    if (!world.valid()) return o;
    // The lattice, not the default packing: the closed form needs each top grain to touch exactly
    // one grain below it.
    const swBoxDef dryBox = boxDef(vec3(0, 0, 0), vec3(12 * kR, 8 * kR, 12 * kR), 0.0f, vec3(0, 0, 0), SW_PACKING_LATTICE);
    const swBoxDef wetBox =
        boxDef(vec3(0, 8 * kR, 0), vec3(12 * kR, 10 * kR, 12 * kR), def.params.w_max, vec3(0, 0, 0), SW_PACKING_LATTICE);
    uint32_t nDry = 0, nWet = 0;
    EXPECT_EQ(swWorld_AddSandBox(world.id(), &dryBox, &nDry), SW_OK) << swGetLastError();
    std::set<uint32_t> initiallyDry;
    for (const Particle& p : readParticles(world.id())) initiallyDry.insert(p.id);
    EXPECT_EQ(swWorld_AddSandBox(world.id(), &wetBox, &nWet), SW_OK) << swGetLastError();
    EXPECT_EQ(nDry, 144u);
    EXPECT_EQ(nWet, 36u);

    EXPECT_EQ(swWorld_Step(world.id(), 0.1f, 0), SW_OK) << swGetLastError();  // settle, no spreading
    swModelParams params{};
    EXPECT_EQ(swWorld_GetParams(world.id(), &params), SW_OK);
    params.k_p = kP;
    EXPECT_EQ(swWorld_SetParams(world.id(), &params), SW_OK) << swGetLastError();
    EXPECT_EQ(swWorld_Step(world.id(), T, 0), SW_OK) << swGetLastError();

    o.of(world.id(), initiallyDry);
    return o;
}

class Wetness : public BackendTest<> {};

TEST_P(Wetness, LargerKpSpreadsWaterFaster) {
    const float T = 0.1f;
    const SpreadOutcome slow = spreadFor(backend(), 1.0f, T), fast = spreadFor(backend(), 20.0f, T);
    const double predictedSlow = 36 * 0.8 * (1.0 - std::exp(-1.0 * T));
    std::printf("spreading for %.2f s (%s): k_p = 1: %.3f moved (closed form %.3f), %u wet grains, deepest at y = %.3f; "
                "k_p = 20: %.3f moved, %u wet grains, deepest at y = %.3f\n",
                T, backendName(backend()), slow.moved, predictedSlow, slow.wetGrains, slow.deepestWetY, fast.moved,
                fast.wetGrains, fast.deepestWetY);
    EXPECT_NEAR(slow.moved / predictedSlow, 1.0, 0.05);
    EXPECT_EQ(slow.wetGrains, 36u) << "with k_p = 1 only the layer under the overwet one should be wet";
    EXPECT_GT(fast.moved, 2.0 * slow.moved);
    EXPECT_GT(fast.moved, 0.9 * 36 * 0.2);
    EXPECT_GT(fast.wetGrains, slow.wetGrains);
    EXPECT_LT(fast.deepestWetY, slow.deepestWetY - kR) << "water did not go deeper with the larger k_p";
}

// Fluid whose water rounds to no water unit (added with 1e-12, inside the allowed (0, w_fluid]) is
// removed at the next substep, in a world with sand or without: the gl backend skips absorb's
// transfer stages where there are no grains, but still removes fluid that came in dry (and only
// that: water is conserved, the rest stays), as the cpu's absorb does; dry fluid added later is
// removed as well.
TEST_P(Wetness, FluidWithoutWaterIsRemovedWithOrWithoutSand) {
    for (bool sand : {false, true}) {
        World world(worldDef(backend()));
        ASSERT_TRUE(world.valid()) << swGetLastError();
        if (sand) {
            swBoxDef bed = swDefaultBoxDef();
            bed.lo = vec3(0.6f, 0.0f, 0.6f);
            bed.hi = vec3(0.7f, 0.04f, 0.7f);
            SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &bed, nullptr));
        }
        swBoxDef water = swDefaultBoxDef();
        water.lo = vec3(0.1f, 0.0f, 0.1f);
        water.hi = vec3(0.2f, 0.05f, 0.2f);
        SW_ASSERT_OK(swWorld_AddWaterBox(world.id(), &water, nullptr));
        auto addDry = [&](float x) {
            const float p[6] = {x, 0.3f, 0.5f, x + 0.05f, 0.3f, 0.5f}, wetness[2] = {1e-12f, 1e-12f};
            swParticlesDef d = swDefaultParticlesDef();
            d.phase = SW_PHASE_FLUID;
            d.count = 2;
            d.positions = p;
            d.wetness = wetness;
            SW_ASSERT_OK(swWorld_AddParticles(world.id(), &d, nullptr));
        };
        addDry(0.4f);
        const swStats before = stats(world.id());
        SW_ASSERT_OK(swWorld_Step(world.id(), 1.0f / 60.0f, 0));
        swStats after = stats(world.id());
        EXPECT_EQ(after.fluidCount, before.fluidCount - 2) << backendName(backend()) << (sand ? ", with sand" : "")
                                                            << ": the two dry particles are gone, no other";
        EXPECT_NEAR(after.waterTotal, before.waterTotal, 1e-9) << "they carried no water";
        addDry(0.45f);  // later, again
        SW_ASSERT_OK(swWorld_Step(world.id(), 1.0f / 60.0f, 0));
        const swStats later = stats(world.id());
        EXPECT_EQ(later.fluidCount, after.fluidCount) << "dry fluid added later is removed too";
        SW_ASSERT_OK(swWorld_Step(world.id(), 1.0f / 60.0f, 0));
        EXPECT_EQ(stats(world.id()).fluidCount, later.fluidCount) << "and nothing else goes";
    }
}

// The twins at what a user gets: the default model and parameters, the default packing, frames of
// 1/60 s with the automatic substeps.
//
// Water budget: the faucet of the test above at its default w_fluid (0.25) pours on the same bed
// for 1 s; after every frame the water in all particles equals emitted * w_fluid (to 1e-6, the
// bound above), no grain holds more than w_max, and the bed absorbed some of it.
TEST_P(WaterBudget, WaterIsConservedUnderAFaucetAtTheDefaults) {
    swWorldDef def = worldDef(backend());
    def.model = std::get<1>(GetParam());
    def.domainMin = vec3(0, 0, 0);
    def.domainMax = vec3(0.16f, 0.3f, 0.16f);
    World world(def);
    ASSERT_TRUE(world.valid()) << swGetLastError();
    const swModelParams params = def.params;
    const swBoxDef sand = boxDef(vec3(0, 0, 0), vec3(0.16f, 6 * kR, 0.16f));
    SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &sand, nullptr));
    const swFaucetDef faucet = bedFaucet();
    swEmitterId emitter{};
    SW_ASSERT_OK(swWorld_CreateFaucet(world.id(), &faucet, &emitter));
    double worst = 0.0;
    uint64_t emitted = 0;
    for (int f = 0; f < 60; ++f) {
        SW_ASSERT_OK(swWorld_Step(world.id(), 1.0f / 60.0f, 0));
        swFaucetDef now{};
        SW_ASSERT_OK(swEmitter_GetDef(emitter, &now, &emitted));
        const WaterCount c = countWater(world.id(), params.w_max);
        const double poured = double(emitted) * params.w_fluid;
        if (poured > 0) worst = std::max(worst, std::fabs(c.fluid + c.sand - poured) / poured);
        ASSERT_LE(c.sandMax, params.w_max) << "a grain exceeds w_max after frame " << f;
        ASSERT_GE(c.sandMin, 0.0f) << "negative wetness after frame " << f;
    }
    const WaterCount end = countWater(world.id(), params.w_max);
    std::printf("faucet on sand at the defaults (%s): %llu emitted in 1 s, %u fluid left, water in sand %.3f, worst "
                "|water - poured| / poured = %.3g\n",
                paramName(GetParam()).c_str(), (unsigned long long)emitted, end.fluidCount, end.sand, worst);
    EXPECT_NEAR(double(emitted), 1000.0, 10.0) << "a second of the faucet";
    EXPECT_GT(end.sand, 0.1 * double(emitted) * params.w_fluid) << "the bed absorbed (almost) nothing";
    EXPECT_LT(worst, 1e-6);
}

// Spreading: a layer of overwet sand (w_max) on a dry bed, both in the default packing. In 0.5 s
// at the default k_p (5/s) an overwet grain passes on 1 - exp(-2.5) = 92% of its excess over
// w_threshold while it touches dry or wet grains: at least a quarter of the layer's excess,
// 36 * 0.5 / 4, must be in the bed, spread over most of the bed's top layer (36 grains; the water
// goes deeper only once that layer itself passes w_threshold), and no water is lost. Twice the
// default k_p moves more in the first 0.1 s.
TEST_P(Wetness, OverwetSandWetsTheBedBelowAtTheDefaults) {
    auto spread = [&](float kpFactor, float seconds, SpreadOutcome& o, double& total) {
        swWorldDef def = worldDef(backend());
        def.domainMin = vec3(0, 0, 0);
        def.domainMax = vec3(12 * kR, 0.2f, 12 * kR);
        def.params.k_p *= kpFactor;
        World world(def);
        ASSERT_TRUE(world.valid()) << swGetLastError();
        const swBoxDef dryBox = boxDef(vec3(0, 0, 0), vec3(12 * kR, 8 * kR, 12 * kR));
        const swBoxDef wetBox = boxDef(vec3(0, 8 * kR, 0), vec3(12 * kR, 10 * kR, 12 * kR), def.params.w_max);
        SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &dryBox, nullptr));
        std::set<uint32_t> dry;
        for (const Particle& p : readParticles(world.id())) dry.insert(p.id);
        SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &wetBox, nullptr));
        const double before = stats(world.id()).waterTotal;
        const int frames = int(std::lround(seconds * 60.0f));
        for (int f = 0; f < frames; ++f) SW_ASSERT_OK(swWorld_Step(world.id(), 1.0f / 60.0f, 0));
        o.of(world.id(), dry);
        total = stats(world.id()).waterTotal - before;
    };
    const swModelParams p = swDefaultModelParams(kR);
    SpreadOutcome half, early, earlyFast;
    double lost = 0, lostEarly = 0, lostFast = 0;
    spread(1.0f, 0.5f, half, lost);
    spread(1.0f, 0.1f, early, lostEarly);
    spread(2.0f, 0.1f, earlyFast, lostFast);
    std::printf("overwet on dry at the defaults (%s): 0.5 s: %.3f moved, %u wet grains, deepest at y = %.3f; 0.1 s: "
                "%.3f moved at k_p, %.3f at 2 k_p\n",
                backendName(backend()), half.moved, half.wetGrains, half.deepestWetY, early.moved, earlyFast.moved);
    EXPECT_GT(half.moved, 0.25 * 36 * (p.w_max - p.w_threshold));
    EXPECT_GE(half.wetGrains, 30u) << "the water reached only a few of the grains under the overwet layer";
    EXPECT_GT(earlyFast.moved, 1.2 * early.moved) << "a larger k_p did not spread faster";
    for (double d : {lost, lostEarly, lostFast}) EXPECT_NEAR(d, 0.0, 1e-5) << "water was lost or made";
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(Backends, WaterBudget, testBackendsAndModels(), ParamName());
INSTANTIATE_TEST_SUITE_P(Backends, SaturatedSand, testBackends(), ParamName());
INSTANTIATE_TEST_SUITE_P(Backends, Wetness, testBackends(), ParamName());
