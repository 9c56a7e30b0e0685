// The backends agree (SPEC 6): a short run of the same mixed scene gives the same particles on
// another backend as on cpu, the reference, within a tolerance; a long run gives the same statistics;
// and two runs on the other backend are bitwise identical. Each backend but cpu is compared with cpu
// under both granular models (test names end in /gl_paper, /gl_static_model).
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <vector>

#include "physics_util.h"

namespace {

using namespace swtest;

// A fixed substep, shorter than the automatic choice (DEM contact duration / 10 = 147 us), so that
// both backends take exactly the same substeps.
constexpr float kSubstep = 1.25e-4f;

// Deterministic jitter in [-0.5, 0.5), the same on every run and platform.
struct Jitter {
    uint32_t state = 2024;
    float next() {
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) * (1.0f / 16777216.0f) - 0.5f;
    }
};

// Grains on a lattice of spacing 2R filling [lo, hi] (the sites swBoxDef uses), each moved by up to
// +-0.03 R per axis: neighbouring grains overlap by up to 0.06 R or stand apart, so contact springs
// act from the first substep and no distance sits exactly on a threshold (h, 2R) where the two
// backends' last bits could decide differently whether a pair interacts.
void addJitteredSand(swWorldId world, swVec3 lo, swVec3 hi, swVec3 velocity, float wetness) {
    Jitter jitter;
    std::vector<float> pos, vel, wet;
    for (float y = lo.y + kR; y <= hi.y - kR + 1e-6f; y += 2 * kR)
        for (float z = lo.z + kR; z <= hi.z - kR + 1e-6f; z += 2 * kR)
            for (float x = lo.x + kR; x <= hi.x - kR + 1e-6f; x += 2 * kR) {
                pos.insert(pos.end(), {x + 0.06f * kR * jitter.next(), y + 0.06f * kR * jitter.next(),
                                       z + 0.06f * kR * jitter.next()});
                vel.insert(vel.end(), {velocity.x, velocity.y, velocity.z});
                wet.push_back(wetness);
            }
    swParticlesDef d = swDefaultParticlesDef();
    d.phase = SW_PHASE_SAND;
    d.count = uint32_t(wet.size());
    d.positions = pos.data();
    d.velocities = vel.data();
    d.wetness = wet.data();
    ASSERT_EQ(swWorld_AddParticles(world, &d, nullptr), SW_OK) << swGetLastError();
}

swEmitterId addFaucet(swWorldId world, swVec3 position, swVec3 direction, float speed, float radius, float rate) {
    swFaucetDef faucet = swDefaultFaucetDef();
    faucet.position = position;
    faucet.direction = direction;
    faucet.speed = speed;
    faucet.radius = radius;
    faucet.rate = rate;
    swEmitterId emitter{};
    EXPECT_EQ(swWorld_CreateFaucet(world, &faucet, &emitter), SW_OK) << swGetLastError();
    return emitter;
}

// What a run leaves: every particle sorted by id, the stats, and a hash of the raw buffers in the
// world's own order (ids, positions, velocities, wetness: order included, so a different sort shows).
struct Outcome {
    std::vector<Particle> byId;
    swStats stats{};
    uint64_t hash = 0;
    swWorldInfo info{};
};

uint64_t fnv1a(uint64_t h, const void* data, size_t bytes) {
    const uint8_t* p = static_cast<const uint8_t*>(data);
    for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

Outcome finish(swWorldId world) {
    Outcome o;
    o.info = info(world);
    o.stats = stats(world);
    o.byId = readParticles(world);
    uint64_t h = 14695981039346656037ull;
    for (const Particle& p : o.byId) {
        h = fnv1a(h, &p.id, sizeof p.id);
        h = fnv1a(h, p.x, sizeof p.x);
        h = fnv1a(h, p.v, sizeof p.v);
        h = fnv1a(h, &p.wetness, sizeof p.wetness);
    }
    o.hash = h;
    std::sort(o.byId.begin(), o.byId.end(), [](const Particle& a, const Particle& b) { return a.id < b.id; });
    return o;
}

// An agreement scene's world: the model and seed given, the domain from 0 to `size`.
swWorldDef sceneDef(swBackend backend, swModel model, uint32_t seed, swVec3 size) {
    swWorldDef def = worldDef(backend);
    def.model = model;
    def.seed = seed;
    def.domainMin = vec3(0, 0, 0);
    def.domainMax = size;
    return def;
}

// Steps `substeps` substeps of kSubstep, twenty a step, and reads the outcome.
Outcome stepAndFinish(swWorldId world, int substeps) {
    for (int done = 0; done < substeps; done += 20)
        EXPECT_EQ(swWorld_Step(world, 20 * kSubstep, 20), SW_OK) << swGetLastError();
    return finish(world);
}

// The short scene, 0.2 x 0.3 x 0.2 m: a bed of 400 jittered dry grains (10 x 4 x 10) on the floor,
// sliding at 0.2 m/s along x (floor friction shears it); a block of 10 x 6 x 10 = 600 fluid
// particles on one side of it, moving down onto it at 0.3 m/s (its lowest layer is within h of the
// top grains: absorption from the first substep); a faucet on the other side pouring 3000
// particles/s at 3 m/s (its first layer leaves the nozzle after R / 3 m/s = 3.3 ms). 40 substeps of
// 125 us: 5 ms in which every pass has work. (The faucet's emission is the core's, shared by every
// backend; what the backends must agree on is what happens to the particles after.)
Outcome runShortScene(swBackend backend, swModel model, int substeps) {
    World world(sceneDef(backend, model, 7, vec3(0.2f, 0.3f, 0.2f)));
    EXPECT_TRUE(world.valid()) << swGetLastError();
    if (!world.valid()) return Outcome{};
    addJitteredSand(world.id(), vec3(0, 0, 0), vec3(0.2f, 8 * kR, 0.2f), vec3(0.2f, 0, 0), 0.0f);
    const swBoxDef water = boxDef(vec3(0, 8 * kR, 0), vec3(10 * kR, 14 * kR, 10 * kR), 0.0f, vec3(0, -0.3f, 0));
    EXPECT_EQ(swWorld_AddWaterBox(world.id(), &water, nullptr), SW_OK) << swGetLastError();
    addFaucet(world.id(), vec3(0.15f, 0.12f, 0.15f), vec3(0.2f, -1, 0.1f), 3.0f, 2 * kR, 3000.0f);
    return stepAndFinish(world.id(), substeps);
}

// The lists scene, 0.2 x 0.3 x 0.2 m: the short scene's bed of 400 jittered dry grains at rest, a
// layer of 10 x 2 x 10 jittered grains sliding over it at 1 m/s along x, and a block of 10 x 4 x
// 10 fluid particles falling onto it at 1 m/s. Nothing is added after the start, so the cpu
// backend keeps its neighbour lists across substeps (a skin of 0.15 R: rebuilt once something
// has moved 0.75 mm, every six substeps here), renumbering them as the water soaks in; gl
// rebuilds its lists every substep. The layers pass each other by 1.25 R in 100 substeps, so
// pairs keep coming into reach that were past the skin at the last rebuild.
Outcome runListsScene(swBackend backend, swModel model, int substeps) {
    World world(sceneDef(backend, model, 5, vec3(0.2f, 0.3f, 0.2f)));
    EXPECT_TRUE(world.valid()) << swGetLastError();
    if (!world.valid()) return Outcome{};
    addJitteredSand(world.id(), vec3(0, 0, 0), vec3(0.2f, 8 * kR, 0.2f), vec3(0, 0, 0), 0.0f);
    addJitteredSand(world.id(), vec3(0.05f, 8 * kR, 0.05f), vec3(0.15f, 12 * kR, 0.15f), vec3(1.0f, 0, 0), 0.0f);
    const swBoxDef water = boxDef(vec3(0.05f, 12 * kR, 0.05f), vec3(0.15f, 16 * kR, 0.15f), 0.0f, vec3(0, -1.0f, 0));
    EXPECT_EQ(swWorld_AddWaterBox(world.id(), &water, nullptr), SW_OK) << swGetLastError();
    return stepAndFinish(world.id(), substeps);
}

// The stream scene, 0.2 x 0.3 x 0.2 m: a resting bed of 10 x 4 x 10 grains on the floor (the
// lattice packing, so that it stays put to a few microns) and a block of 3 x 3 x 3 fluid particles
// falling into it from just above at 2 m/s: a stream on a bed, as the main job's faucet pours. The
// falling fluid is fewer than one in eight, so the cpu backend keeps the bed's lists of its last
// rebuild and gives the fast ones, and the particles near them, lists of each substep
// (listsAround), counting the rebuild's cells again as the dry grains soak up some of the blob.
// (No grain is thrown: a fast grain makes a rebuild, and with grains thrown across the bed the
// lists around were never used.) gl rebuilds every list every substep.
Outcome runStreamScene(swBackend backend, swModel model, int substeps) {
    World world(sceneDef(backend, model, 9, vec3(0.2f, 0.3f, 0.2f)));
    EXPECT_TRUE(world.valid()) << swGetLastError();
    if (!world.valid()) return Outcome{};
    swBoxDef bed = boxDef(vec3(0, 0, 0), vec3(0.2f, 8 * kR, 0.2f), 0.0f, vec3(0, 0, 0));
    bed.packing = SW_PACKING_LATTICE;
    EXPECT_EQ(swWorld_AddSandBox(world.id(), &bed, nullptr), SW_OK) << swGetLastError();
    const swBoxDef water = boxDef(vec3(0.085f, 8.5f * kR, 0.085f), vec3(0.115f, 11.5f * kR, 0.115f), 0.0f, vec3(0, -2.0f, 0));
    EXPECT_EQ(swWorld_AddWaterBox(world.id(), &water, nullptr), SW_OK) << swGetLastError();
    return stepAndFinish(world.id(), substeps);
}

// The long scene, 0.3 x 0.5 x 0.3 m: a column of 8 x 8 x 16 = 1024 jittered dry grains (16R
// across, 32R tall, standing on the floor, nothing holding it) collapses while a faucet 0.1 m above
// its top pours 5000 particles/s on it through a nozzle of radius 5R. 2000 substeps of 125 us
// (0.25 s): the column has slumped to 50-80% of its height, the poured water is soaking in, and the
// grains' paths on two backends have long since diverged grain by grain (the collapse is chaotic),
// so only statistics can agree.
Outcome runLongScene(swBackend backend, swModel model) {
    World world(sceneDef(backend, model, 11, vec3(0.3f, 0.5f, 0.3f)));
    EXPECT_TRUE(world.valid()) << swGetLastError();
    if (!world.valid()) return Outcome{};
    addJitteredSand(world.id(), vec3(0.07f, 0, 0.07f), vec3(0.23f, 32 * kR, 0.23f), vec3(0, 0, 0), 0.0f);
    addFaucet(world.id(), vec3(0.15f, 0.42f, 0.15f), vec3(0, -1, 0), 1.5f, 5 * kR, 5000.0f);
    for (int frame = 0; frame < 50; ++frame)
        EXPECT_EQ(swWorld_Step(world.id(), 40 * kSubstep, 40), SW_OK) << swGetLastError();
    return finish(world.id());
}

// The q-quantile (0..1) of values (copied: sorted here).
double quantile(std::vector<double> values, double q) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    return values[size_t(std::lround(q * double(values.size() - 1)))];
}

struct PileStats {
    double height = 0;       // 95th percentile of the grains' centre height, m
    double wetFraction = 0;  // grains with w > 0 over all grains
    double fluid = 0;        // fluid particles left
};

PileStats pileStats(const Outcome& o) {
    PileStats s;
    std::vector<double> y;
    uint32_t wet = 0;
    for (const Particle& p : o.byId) {
        if (p.phase != SW_PHASE_SAND) continue;
        y.push_back(p.x[1]);
        if (p.wetness > 0) ++wet;
    }
    s.height = quantile(y, 0.95);
    s.wetFraction = y.empty() ? 0.0 : double(wet) / double(y.size());
    s.fluid = o.stats.fluidCount;
    return s;
}

double relativeGap(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(a), 1e-12); }

class BackendAgreement : public BackendTest<BackendModel> {
protected:
    swModel model() const { return std::get<1>(GetParam()); }
};

// Short run, per particle. Both backends compute the same equations in float, in the same pass
// order over the same stable cell order; what differs is rounding (GLSL's division and sqrt may
// differ from IEEE by an ulp or two, FMA contraction, another summation order inside a pass). Such
// differences start at an ulp of a position (~1e-8 m here) and grow with the contacts' dynamics.
// How much, was measured on the cpu backend by shifting every grain of a second copy by 1e-7 m
// (about 13 ulps) and by 1e-6 m: after 40 substeps the 99th percentile of |dx| was 6e-6 - 2e-5 h
// and 5e-5 - 3e-4 h. The bound, 1% of h at the 99th percentile, is 30x the worst of those, while
// the median particle moves 0.067 h in these 5 ms (asserted below to stay above 5x the bound), so
// a backend with a pass missing or wrong cannot pass. The 99th percentile, not the maximum, so that
// a few grains whose contact happens to open one substep apart do not decide.
// Ids must match exactly: an absorption (or emission) that happens on one backend and not on the
// other is a discrete disagreement, not rounding (the shifted copies absorbed the same particles).
// Water is counted in integer units of 2^-24 on both backends, so each conserves it exactly; the
// totals must agree to 1e-6 relative (one fluid particle's water is 1.7e-3 of this scene's).
TEST_P(BackendAgreement, ShortRunMatchesCpuPerParticle) {
    const int substeps = 40;
    const Outcome cpu = runShortScene(SW_BACKEND_CPU, model(), substeps);
    const Outcome other = runShortScene(backend(), model(), substeps);
    ASSERT_FALSE(cpu.byId.empty());
    ASSERT_EQ(cpu.stats.substepsTotal, uint64_t(substeps));
    ASSERT_EQ(other.stats.substepsTotal, uint64_t(substeps));
    const float h = cpu.info.h;

    // The same particles exist on both: compare the id lists, and name the first difference.
    std::vector<uint32_t> cpuIds, otherIds;
    for (const Particle& p : cpu.byId) cpuIds.push_back(p.id);
    for (const Particle& p : other.byId) otherIds.push_back(p.id);
    std::vector<uint32_t> onlyCpu, onlyOther;
    std::set_difference(cpuIds.begin(), cpuIds.end(), otherIds.begin(), otherIds.end(), std::back_inserter(onlyCpu));
    std::set_difference(otherIds.begin(), otherIds.end(), cpuIds.begin(), cpuIds.end(), std::back_inserter(onlyOther));
    EXPECT_TRUE(onlyCpu.empty() && onlyOther.empty())
        << onlyCpu.size() << " ids only on cpu (first " << (onlyCpu.empty() ? 0 : onlyCpu[0]) << "), "
        << onlyOther.size() << " only on " << backendName(backend()) << " (first "
        << (onlyOther.empty() ? 0 : onlyOther[0]) << ")";
    EXPECT_EQ(other.stats.fluidCount, cpu.stats.fluidCount);
    EXPECT_EQ(other.stats.sandCount, cpu.stats.sandCount);

    // Per particle, over the ids both have.
    std::vector<double> dx, dw, moved;
    uint32_t phaseMismatch = 0;
    const Outcome start = runShortScene(SW_BACKEND_CPU, model(), 0);  // the scene as built
    size_t j = 0, k = 0;
    for (const Particle& a : cpu.byId) {
        while (j < other.byId.size() && other.byId[j].id < a.id) ++j;
        if (j == other.byId.size() || other.byId[j].id != a.id) continue;
        const Particle& b = other.byId[j];
        if (a.phase != b.phase) ++phaseMismatch;
        dx.push_back(std::sqrt(double(a.x[0] - b.x[0]) * (a.x[0] - b.x[0]) + double(a.x[1] - b.x[1]) * (a.x[1] - b.x[1]) +
                               double(a.x[2] - b.x[2]) * (a.x[2] - b.x[2])));
        dw.push_back(std::fabs(double(a.wetness) - b.wetness));
        while (k < start.byId.size() && start.byId[k].id < a.id) ++k;
        if (k < start.byId.size() && start.byId[k].id == a.id) {
            const Particle& s = start.byId[k];
            moved.push_back(std::sqrt(double(a.x[0] - s.x[0]) * (a.x[0] - s.x[0]) +
                                      double(a.x[1] - s.x[1]) * (a.x[1] - s.x[1]) +
                                      double(a.x[2] - s.x[2]) * (a.x[2] - s.x[2])));
        }
    }
    ASSERT_GT(dx.size(), 500u);
    const double p99 = quantile(dx, 0.99), worst = quantile(dx, 1.0), w99 = quantile(dw, 0.99);
    const double medianMove = quantile(moved, 0.5);
    std::printf("agreement, %s vs cpu, model %s, %d substeps: %zu particles (%u fluid, %u sand); |dx| 99th "
                "percentile %.3g h, max %.3g h; |dw| 99th percentile %.3g; median motion %.3g h; water %.9g vs %.9g; "
                "hash %016llx vs %016llx\n",
                backendName(backend()), modelName(model()), substeps, dx.size(), cpu.stats.fluidCount,
                cpu.stats.sandCount, p99 / h, worst / h, w99, medianMove / h, cpu.stats.waterTotal,
                other.stats.waterTotal, (unsigned long long)cpu.hash, (unsigned long long)other.hash);
    RecordProperty("dx_p99_over_h", std::to_string(p99 / h));

    // The scene did what it is for: water was absorbed, the faucet poured, and particles moved far
    // more than the tolerance (so a backend that skips a pass cannot pass).
    EXPECT_GT(cpu.stats.wetCount + cpu.stats.overwetCount, 0u) << "no grain got wet";
    EXPECT_GT(cpu.stats.waterEmitted, 0.0) << "the faucet poured nothing";
    EXPECT_GT(medianMove, 5 * 0.01 * h) << "the scene hardly moves: the comparison would prove little";

    EXPECT_EQ(phaseMismatch, 0u);
    EXPECT_LT(p99, 0.01 * h);
    // Wetness: absorption gives equal shares to the same neighbours on both backends; spreading is
    // continuous. 1e-3 (a twentieth of one absorbed share, w_fluid / ~12 grains) at the 99th percentile.
    EXPECT_LT(w99, 1e-3);
    EXPECT_NEAR(other.stats.waterTotal, cpu.stats.waterTotal, 1e-6 * cpu.stats.waterTotal);
    EXPECT_NEAR(other.stats.waterEmitted, cpu.stats.waterEmitted, 1e-9 * cpu.stats.waterEmitted);
}

// The lists scene, 100 substeps: the cpu backend serves each substep from neighbour lists built
// up to several substeps before and renumbered after every absorption, gl from lists of that
// substep. Every pair within reach must still be seen: per particle, the two agree to rounding.
TEST_P(BackendAgreement, ListsKeptAcrossSubstepsSeeEveryPair) {
    const int substeps = 100;
    const Outcome start = runListsScene(SW_BACKEND_CPU, model(), 0);
    const Outcome cpu = runListsScene(SW_BACKEND_CPU, model(), substeps);
    const Outcome other = runListsScene(backend(), model(), substeps);
    ASSERT_FALSE(cpu.byId.empty());
    ASSERT_EQ(other.byId.size(), cpu.byId.size()) << "the same particles absorbed on both";
    const float h = cpu.info.h;
    std::vector<double> dx, moved;
    for (size_t k = 0; k < cpu.byId.size(); ++k) {
        const Particle& a = cpu.byId[k];
        const Particle& b = other.byId[k];
        ASSERT_EQ(a.id, b.id);
        dx.push_back(std::hypot(double(a.x[0] - b.x[0]), double(a.x[1] - b.x[1]), double(a.x[2] - b.x[2])));
    }
    for (const Particle& a : cpu.byId) {
        const auto s = std::lower_bound(start.byId.begin(), start.byId.end(), a,
                                        [](const Particle& p, const Particle& q) { return p.id < q.id; });
        if (s != start.byId.end() && s->id == a.id)
            moved.push_back(std::hypot(double(a.x[0] - s->x[0]), double(a.x[1] - s->x[1]), double(a.x[2] - s->x[2])));
    }
    // The bed stays nearly put; the layer and the water (over a third of the particles) move.
    const double p99 = quantile(dx, 0.99), move75 = quantile(moved, 0.75);
    std::printf("lists kept, %s vs cpu, model %s, %d substeps: %zu particles (%u fluid absorbed into %u wet grains); "
                "|dx| 99th percentile %.3g h; motion, 75th percentile %.3g h\n",
                backendName(backend()), modelName(model()), substeps, dx.size(),
                start.stats.fluidCount - cpu.stats.fluidCount, cpu.stats.wetCount + cpu.stats.overwetCount, p99 / h,
                move75 / h);
    EXPECT_LT(cpu.stats.fluidCount, start.stats.fluidCount) << "no water soaked in: no list was renumbered";
    EXPECT_GT(move75, 20 * 0.01 * h) << "the scene hardly moves: the comparison would prove little";
    // Rounding alone: 7e-7 h (paper) and 1.1e-6 h (static) on llvmpipe; a cpu that never rebuilt
    // its lists (missing the pairs that came into reach) measured 1.4e-3 and 1.6e-3 h. The bound
    // sits between, with room for another GPU's rounding.
    EXPECT_LT(p99, 3e-4 * h);
    EXPECT_NEAR(other.stats.waterTotal, cpu.stats.waterTotal, 1e-6 * cpu.stats.waterTotal);
}

// The stream scene, 100 substeps: between rebuilds the cpu backend keeps the resting bed's lists
// and lists the fast fluid and its neighbours afresh each substep; gl lists everything each
// substep. The pairs the fast ones make with the bed must all be seen: per particle, the two agree
// to rounding, while the fast ones have gone far past the skin. (A cpu that kept the bed's lists
// without listing the fast ones absorbed other particles than gl, 423 left against 419, under
// both models; one that did not count the rebuild's cells again after an absorption differed by
// 0.0033 h at the 99th percentile under the paper's.)
TEST_P(BackendAgreement, ListsAroundAFewFastParticlesSeeEveryPair) {
    const int substeps = 100;
    const Outcome start = runStreamScene(SW_BACKEND_CPU, model(), 0);
    const Outcome cpu = runStreamScene(SW_BACKEND_CPU, model(), substeps);
    const Outcome other = runStreamScene(backend(), model(), substeps);
    ASSERT_FALSE(cpu.byId.empty());
    ASSERT_EQ(other.byId.size(), cpu.byId.size()) << "the same particles absorbed on both";
    EXPECT_LT(cpu.stats.fluidCount, start.stats.fluidCount) << "no water soaked in: no list was renumbered";
    const float h = cpu.info.h;
    std::vector<double> dx;
    double fastest = 0.0, bedMoved = 0.0;
    for (size_t k = 0; k < cpu.byId.size(); ++k) {
        const Particle& a = cpu.byId[k];
        const Particle& b = other.byId[k];
        ASSERT_EQ(a.id, b.id);
        dx.push_back(std::hypot(double(a.x[0] - b.x[0]), double(a.x[1] - b.x[1]), double(a.x[2] - b.x[2])));
        const auto s0 = std::lower_bound(start.byId.begin(), start.byId.end(), a,
                                         [](const Particle& p, const Particle& q) { return p.id < q.id; });
        ASSERT_TRUE(s0 != start.byId.end() && s0->id == a.id);
        const double moved = std::hypot(double(a.x[0] - s0->x[0]), double(a.x[1] - s0->x[1]), double(a.x[2] - s0->x[2]));
        fastest = std::max(fastest, moved);
        if (a.id < 400) bedMoved = std::max(bedMoved, moved);  // the bed was added first
    }
    const double p99 = quantile(dx, 0.99), worst = quantile(dx, 1.0);
    std::printf("lists around the fast, %s vs cpu, model %s, %d substeps: %zu particles; |dx| 99th percentile %.3g h, "
                "max %.3g h; the fast moved up to %.3g R, the bed up to %.3g R\n",
                backendName(backend()), modelName(model()), substeps, dx.size(), p99 / h, worst / h,
                fastest / kR, bedMoved / kR);
    // The fast ones crossed the skin (0.15 R) many times over; the bed was hit, where it was hit
    // by about half the skin (those grains join the fast ones), elsewhere hardly at all.
    EXPECT_GT(fastest, 1.5 * kR);
    EXPECT_GT(bedMoved, 0.01 * kR);
    EXPECT_LT(p99, 3e-4 * h);
    EXPECT_LT(worst, 3e-3 * h);
}

// Two runs on the other backend are bitwise identical: particles, order, velocities and wetness
// (the hash covers the buffers in the world's order). The cpu backend's own determinism, over
// thread counts, is determinism_test's; there the gl variant compares the buffers one by one.
TEST_P(BackendAgreement, TwoRunsAreBitwiseIdentical) {
    const int substeps = 40;
    const Outcome first = runShortScene(backend(), model(), substeps);
    const Outcome second = runShortScene(backend(), model(), substeps);
    ASSERT_FALSE(first.byId.empty());
    std::printf("repeatability, %s, model %s: hash %016llx and %016llx\n", backendName(backend()),
                modelName(model()), (unsigned long long)first.hash, (unsigned long long)second.hash);
    EXPECT_EQ(first.hash, second.hash);
    EXPECT_EQ(std::memcmp(&first.stats.waterTotal, &second.stats.waterTotal, sizeof(double)), 0);
}

// Long run, statistics. After 2000 substeps single grains have diverged, so what is compared is what
// a viewer sees: the pile's height (95th percentile of grain centre heights), the fraction of grains
// that are wet, and the number of fluid particles left; each within 5% relative. The spread that
// rounding alone causes was measured on the cpu backend against 20 copies of this scene whose grains
// start shifted by 1e-7 to 1e-5 m along x (from a few ulps to far more than two backends' rounding
// differs): at most 0.7% in pile height, 1.5% in wet fraction and 0.5% in fluid count, under either
// model. 5% is three times the largest of those, and still fails a backend whose pass is wrong
// rather than rounded differently: without absorption the fluid count is 50% higher and no grain
// is wet; without friction the pile slumps lower. The water total must still agree to 1e-6
// relative: the core emits the same particles for both, and both conserve water in integer units.
TEST_P(BackendAgreement, LongRunMatchesCpuInItsStatistics) {
    const Outcome cpu = runLongScene(SW_BACKEND_CPU, model());
    const Outcome other = runLongScene(backend(), model());
    ASSERT_FALSE(cpu.byId.empty());
    ASSERT_EQ(other.stats.substepsTotal, 2000u);
    const PileStats a = pileStats(cpu), b = pileStats(other);
    std::printf("long run, %s vs cpu, model %s, 2000 substeps: pile height %.4f vs %.4f m, wet fraction %.3f vs "
                "%.3f, fluid %g vs %g, water %.9g vs %.9g\n",
                backendName(backend()), modelName(model()), a.height, b.height, a.wetFraction, b.wetFraction,
                a.fluid, b.fluid, cpu.stats.waterTotal, other.stats.waterTotal);
    // The scene is the one described: the column (95th percentile at its top layer, 31R, at the
    // start) slumped, water soaked in (cpu: 20% of the grains wet), much of it is still fluid.
    EXPECT_LT(a.height, 0.9 * 31 * kR) << "the column did not collapse";
    EXPECT_GT(a.wetFraction, 0.1);
    EXPECT_GT(a.fluid, 200);
    EXPECT_EQ(other.stats.sandCount, cpu.stats.sandCount);
    EXPECT_LT(relativeGap(a.height, b.height), 0.05) << "pile height";
    EXPECT_LT(relativeGap(a.wetFraction, b.wetFraction), 0.05) << "wet fraction";
    EXPECT_LT(relativeGap(a.fluid, b.fluid), 0.05) << "fluid count";
    EXPECT_NEAR(other.stats.waterTotal, cpu.stats.waterTotal, 1e-6 * cpu.stats.waterTotal);
}

// Every backend but the reference is compared with it.
INSTANTIATE_TEST_SUITE_P(Backends, BackendAgreement,
                         ::testing::Combine(comparedBackends(), ::testing::Values(SW_MODEL_PAPER, SW_MODEL_STATIC)),
                         ParamName());

}  // namespace
