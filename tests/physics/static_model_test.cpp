// The static granular model (SW_MODEL_STATIC): Cundall-Strack friction with contact history,
// rolling resistance and capillary cohesion, so that sand holds a shape. Every scene goes through
// the C API with the library's default parameters for R = 0.01 m unless a test says otherwise.
#include "physics_util.h"

#include <cmath>
#include <cstdio>
#include <numeric>

using namespace swtest;

namespace {

constexpr double kPiD = 3.14159265358979323846;

swWorldDef staticDef(swBackend backend, swVec3 domainMax) {
    swWorldDef def = worldDef(backend);
    def.model = SW_MODEL_STATIC;
    def.domainMax = domainMax;
    return def;
}

// A dry or wet square column of `width` x `width` x `height` metres centred on (cx, cz), as a user
// makes it: swWorld_AddSandBox with the default box def (the default random packing).
void addColumn(swWorldId world, float cx, float cz, float width, float height, float wetness) {
    swBoxDef box = swDefaultBoxDef();
    box.lo = vec3(cx - 0.5f * width, 0.0f, cz - 0.5f * width);
    box.hi = vec3(cx + 0.5f * width, height, cz + 0.5f * width);
    box.wetness = wetness;
    ASSERT_EQ(swWorld_AddSandBox(world, &box, nullptr), SW_OK) << swGetLastError();
}

// A square tube of four kinematic boxes around a column; returns their ids.
std::vector<swColliderId> addTube(swWorldId world, float cx, float cz, float width, float tall) {
    std::vector<swColliderId> walls;
    const float t = 0.02f, off = 0.5f * width + t;
    for (int k = 0; k < 4; ++k) {
        swColliderDef c = swDefaultColliderDef();
        c.shape = SW_SHAPE_BOX;
        c.kinematic = 1;
        c.halfExtents = k < 2 ? vec3(t, 0.5f * tall, 0.5f * width + 2 * t) : vec3(0.5f * width + 2 * t, 0.5f * tall, t);
        const float dx = k == 0 ? -off : k == 1 ? off : 0.0f, dz = k == 2 ? -off : k == 3 ? off : 0.0f;
        c.position = vec3(cx + dx, 0.5f * tall, cz + dz);
        swColliderId id{};
        EXPECT_EQ(swWorld_CreateCollider(world, &c, &id), SW_OK) << swGetLastError();
        walls.push_back(id);
    }
    return walls;
}

void stepFor(swWorldId world, float seconds) {
    const int frames = int(std::lround(seconds / 0.05f));
    for (int f = 0; f < frames; ++f) ASSERT_EQ(swWorld_Step(world, 0.05f, 0), SW_OK) << swGetLastError();
}

struct Shape {
    float height = 0;  // top of the highest grain, m
    float runout = 0;  // 95th percentile of the grains' horizontal distance from the axis, m
};

Shape measure(swWorldId world, float cx, float cz) {
    Shape s;
    std::vector<float> radial;
    for (const Particle& p : readParticles(world)) {
        if (p.phase != SW_PHASE_SAND) continue;
        s.height = std::max(s.height, p.x[1] + p.radius);
        radial.push_back(std::hypot(p.x[0] - cx, p.x[2] - cz));
    }
    if (!radial.empty()) {
        std::sort(radial.begin(), radial.end());
        s.runout = radial[size_t(0.95 * double(radial.size() - 1))];
    }
    return s;
}

// The free surface of a heap: the grains with no other grain centre above them within 1.5R
// horizontally, as (distance from the axis, top) pairs; and the highest top.
struct Surface {
    std::vector<std::pair<double, double>> grains;
    double peak = 0.0;
};

Surface freeSurface(const std::vector<Particle>& ps, float cx, float cz) {
    Surface s;
    for (const Particle& p : ps)
        if (p.phase == SW_PHASE_SAND) s.peak = std::max(s.peak, double(p.x[1] + p.radius));
    for (const Particle& p : ps) {
        if (p.phase != SW_PHASE_SAND) continue;
        bool covered = false;
        for (const Particle& q : ps)
            if (q.x[1] > p.x[1] + 0.5f * kR && std::fabs(q.x[0] - p.x[0]) < 1.5f * kR &&
                std::hypot(q.x[0] - p.x[0], q.x[2] - p.x[2]) < 1.5f * kR) {
                covered = true;
                break;
            }
        if (!covered) s.grains.emplace_back(std::hypot(p.x[0] - cx, p.x[2] - cz), double(p.x[1] + p.radius));
    }
    return s;
}

// Angle of repose of a heap, from its flank: a least-squares line of the free surface's tops
// against their distance from the axis, over the grains whose distance lies where the heap falls
// from 80% of its peak (below the rounded or flat summit) to 20% of it (and at least 3R: above the
// single layer of grains at the foot); angle = atan(-slope). Where the flank lies comes from a
// first fit, over the grains whose tops lie in that band. That first fit is not the answer: a band
// chosen by height, the fitted variable, cuts off the low tops at its foot and the high ones at
// its head, and so flattens the line, by 4-8 degrees on a heap ten grain radii tall (this was the
// heap tests' measure until 2026-12-22; ReposeMeasure below holds both to cones of known angle).
// The second fit chooses by distance, the free variable, which biases nothing. It is done once:
// iterated, the choice can run up a concave flank into its steepest part.
// Surface grains rather than the highest grain of each ring: a narrow heap has only a few rings,
// and their maxima scatter more.
double reposeAngle(const std::vector<Particle>& ps, float cx, float cz) {
    const Surface s = freeSurface(ps, cx, cz);
    const double lo = std::max(0.2 * s.peak, 3.0 * kR), hi = 0.8 * s.peak;
    struct Fit {
        double intercept = 0, slope = 0;
        int n = 0;
    };
    auto fit = [&](auto&& chosen) {
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        Fit f;
        for (const auto& [r, top] : s.grains) {
            if (!chosen(r, top)) continue;
            sx += r; sy += top; sxx += r * r; sxy += r * top;
            ++f.n;
        }
        if (f.n >= 10) {
            f.slope = (f.n * sxy - sx * sy) / (f.n * sxx - sx * sx);
            f.intercept = (sy - f.slope * sx) / f.n;
        }
        return f;
    };
    const Fit band = fit([&](double, double top) { return top >= lo && top <= hi; });
    if (band.n < 10 || !(band.slope < 0.0)) return -1.0;
    const double head = (hi - band.intercept) / band.slope, foot = (lo - band.intercept) / band.slope;
    const Fit flank = fit([&](double r, double) { return r >= head && r <= foot; });
    if (flank.n < 10) return -1.0;
    return std::atan(-flank.slope) * 180.0 / kPiD;
}

double reposeAngle(swWorldId world, float cx, float cz) { return reposeAngle(readParticles(world), cx, cz); }

}  // namespace

// The measure of the heap tests, on heaps of known angle: cones of 26, 32 and 38 degrees, 10, 14
// and 20 grain radii tall, cut from the default packing of a box (a grain is kept where its top
// is under the cone; the bottom layer is kept 4R past the cone's foot, as the few grains that run
// out around a real heap), with eight packing seeds (three at 20R). The measure finds each cone's
// angle within 4 degrees at 10R and 2 degrees at 14R and 20R, and the mean over the seeds within a
// degree. Measured (2026-12-22): means off by -0.7 to +0.2 degrees, single cones by up to 3.5 at
// 10R, 1.9 at 14R and 0.8 at 20R. The band chosen by height that the heap tests used before gave
// means off by -4.6 to -7.5 degrees at 10R, -1.6 to -2.2 at 14R and -0.7 to -0.9 at 20R (single
// cones up to 10.3 degrees off): 39 of these checks fail with it.
TEST(ReposeMeasure, FindsTheAngleOfConesCutFromThePacking) {
    for (float tall : {10.0f, 14.0f, 20.0f}) {
        const uint32_t seeds = tall < 20.0f ? 8 : 3;  // a 20R cone's measure scatters less (and costs more)
        for (double degrees : {26.0, 32.0, 38.0}) {
            const double slope = std::tan(degrees * kPiD / 180.0), height = tall * kR, foot = height / slope;
            double sum = 0.0;
            for (uint32_t seed = 1; seed <= seeds; ++seed) {
                swWorldDef def = staticDef(SW_BACKEND_CPU, vec3(1.0f, 0.8f, 1.0f));
                def.seed = seed;
                def.maxParticles = 60000;
                World world(def);
                ASSERT_TRUE(world.valid()) << swGetLastError();
                swBoxDef box = swDefaultBoxDef();
                box.lo = vec3(float(0.5 - foot - 5 * kR), 0.0f, float(0.5 - foot - 5 * kR));
                box.hi = vec3(float(0.5 + foot + 5 * kR), float(height + 2 * kR), float(0.5 + foot + 5 * kR));
                SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &box, nullptr));
                std::vector<Particle> cone;
                for (const Particle& p : readParticles(world.id())) {
                    const double r = std::hypot(p.x[0] - 0.5, p.x[2] - 0.5);
                    if (p.x[1] + p.radius <= height - r * slope || (p.x[1] < 1.5f * p.radius && r < foot + 4 * kR))
                        cone.push_back(p);
                }
                const double measured = reposeAngle(cone, 0.5f, 0.5f);
                std::printf("cone %gR tall, %g deg, seed %u: %zu grains, measured %.2f deg\n", double(tall), degrees,
                            seed, cone.size(), measured);
                EXPECT_NEAR(measured, degrees, tall < 14.0f ? 4.0 : 2.0) << tall << "R tall, seed " << seed;
                sum += measured;
            }
            EXPECT_NEAR(sum / seeds, degrees, 1.0) << tall << "R tall, the mean of " << seeds << " seeds";
        }
    }
}

class StaticModel : public BackendTest<> {};

// Dry heaps made the way a lab makes one: a square tube filled with dry sand by swWorld_AddSandBox
// (the default packing, 2.5 times as tall as wide), lifted slowly, so that the grains run out at
// the bottom and build the heap layer by layer. The heap stands at an angle of repose within what
// real dry sand shows, 30-35 degrees, and keeps it: the angle changes by less than a degree
// between 1 s and 2 s after the tube is gone, and 99% of the grains move slower than 1 mm/s (a
// grain may still roll at the foot: one did at 1.2 cm/s on gl, 10R, seed 2).
// The tube rises by a quarter of its width a second (3.5 cm/s at 14R, 5 cm/s at 20R): lifted
// faster, or with more wall friction, a narrow tube carries its column up and drops it as a whole,
// and a released column spreads to a flatter deposit than the angle of repose (Lube et al. 2004;
// the dry blocks of packing_test.cpp).
// A small heap's angle differs from heap to heap (which grain lands where), and its grains give
// it only to within the measure's own error (ReposeMeasure: 2 degrees at 14R, 3.5 at 10R on cones
// of known angle). So the narrow heaps are built with several world seeds: their mean lies within
// 30-35 degrees, each heap within that range widened by the scatter of single heaps that size.
// - 14R (882 grains, 14 s): seeds 1 (the default), 2, 3, each within 28-37; cpu in `make test`,
//   gl in `make test-long`.
// - 10R (325 grains, 14.5 s), a heap ten grain radii tall: seeds 1-10, each within 24-41 (single
//   heaps measured 25.8-37.3); cpu in `make test` (about 55 s), gl in `make test-long` (about 8
//   minutes).
// - 20R (2500 grains, 18 s, two to six minutes on cpu): the default seed within 30-35; cpu,
//   `make test-long`.
// Measured (2026-12-22, mu_r = 0.30, eight substeps a contact), cpu: 30.3, 33.8, 33.2 at 14R (mean
// 32.4); 34.2, 28.2, 30.4, 33.2, 30.5, 34.2, 32.8, 30.5, 34.0, 33.3 at 10R (mean 32.1). gl: 32.6,
// 33.1, 32.7 at 14R (mean 32.8); 30.1, 33.9, 31.1, 31.7, 33.4, 28.5, 26.6, 30.7, 33.1, 30.6 at 10R
// (mean 31.0). The heaps depend on the substep: with mu_r = 0.33, going from ten substeps a
// contact to eight raised gl's 14R mean from 33.8 to 35.1 and its 10R mean from 30.9 to 33.3 (at
// ten: cpu 32.1 at 14R, 31.5 at 10R, 32.5 at 20R). The mean of five seeds at 10R moved by 2 degrees and
// more between realizations (another mu_r, the other backend's sum order: gl's first five gave
// 30.0), hence ten; after a change that moves every grain this test may still need more seeds,
// with no change to the sand's angle of repose. Heaps this small stand a little flatter than the
// larger ones (31 against 33 degrees on average).
// The default mu_r was 0.4 until then: 34.3 on average at 14R on cpu (up to 35.5); 0.35 gave 35.1
// at 14R on gl, 0.32 gave 30.1 at 10R on cpu (five seeds), all at ten substeps a contact; 0.33
// until the substep was made eight a contact (above).
class DryHeap : public BackendTest<> {
protected:
    // Builds a heap with world seed `seed` and returns its angle 2 s after the tube is gone.
    double heapAcross(float grainsAcross, uint32_t seed) {
        const float cx = 0.5f, cz = 0.5f, width = grainsAcross * kR, height = 2.5f * width;
        const float liftSpeed = 0.25f * width;  // m/s
        swWorldDef def = staticDef(backend(), vec3(1.0f, 0.8f, 1.0f));
        def.seed = seed;
        World world(def);
        EXPECT_TRUE(world.valid()) << swGetLastError();
        addColumn(world.id(), cx, cz, width, height, 0.0f);
        const std::vector<swColliderId> tube = addTube(world.id(), cx, cz, width, 0.8f);
        stepFor(world.id(), 0.5f);  // the packing settles in the tube
        for (swColliderId w : tube) EXPECT_EQ(swCollider_SetVelocity(w, vec3(0, liftSpeed, 0), vec3(0, 0, 0)), SW_OK);
        stepFor(world.id(), (height + 0.05f) / liftSpeed);  // its foot clears the column's top
        for (swColliderId w : tube) EXPECT_EQ(swDestroyCollider(w), SW_OK);
        stepFor(world.id(), 1.0f);
        const double atOne = reposeAngle(world.id(), cx, cz);
        stepFor(world.id(), 1.0f);
        const double atTwo = reposeAngle(world.id(), cx, cz);
        const swStats st = stats(world.id());
        std::vector<float> speeds;
        for (const Particle& p : readParticles(world.id()))
            speeds.push_back(std::sqrt(p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2]));
        std::sort(speeds.begin(), speeds.end());
        const float slow = speeds.empty() ? 0.0f : speeds[size_t(0.99 * double(speeds.size() - 1))];
        std::printf("angle of repose (%s, %gR across, %u grains, seed %u): %.2f deg 1 s after the tube is gone, "
                    "%.2f deg after 2 s; 99th percentile speed %.5f m/s, max %.4f m/s\n",
                    backendName(backend()), double(grainsAcross), st.sandCount, seed, atOne, atTwo, double(slow),
                    double(st.maxSpeed));
        EXPECT_LT(slow, 0.001f) << "the heap is still moving (seed " << seed << ")";
        EXPECT_LT(std::fabs(atTwo - atOne), 1.0) << "seed " << seed;
        EXPECT_EQ(st.flags & SW_FLAG_CONTACT_CAPACITY, 0u);
        return atTwo;
    }
    // Heaps with world seeds 1..seeds: their mean angle within 30-35 degrees, each within that range
    // widened by `slack` (the measure's error at that size).
    void heapsAcross(float grainsAcross, uint32_t seeds, double slack) {
        double sum = 0.0;
        for (uint32_t seed = 1; seed <= seeds; ++seed) {
            const double angle = heapAcross(grainsAcross, seed);
            EXPECT_GE(angle, 30.0 - slack) << "seed " << seed;
            EXPECT_LE(angle, 35.0 + slack) << "seed " << seed;
            sum += angle;
        }
        std::printf("angle of repose (%s, %gR across): %.2f deg, the mean of %u seeds\n", backendName(backend()),
                    double(grainsAcross), sum / seeds, seeds);
        EXPECT_GE(sum / seeds, 30.0);
        EXPECT_LE(sum / seeds, 35.0);
    }
};

TEST_P(DryHeap, FourteenGrainsAcrossStandsAtTheAngleOfReposeOfDrySand) { heapsAcross(14.0f, 3, 2.0); }
TEST_P(DryHeap, TenGrainsAcrossStandsAtTheAngleOfReposeOfDrySandOnAverage) { heapsAcross(10.0f, 10, 6.0); }
TEST_P(DryHeap, TwentyGrainsAcrossStandsAtTheAngleOfReposeOfDrySand) {
    if (backend() != SW_BACKEND_CPU)
        GTEST_SKIP() << "2500 grains for 18 s would take over ten minutes on llvmpipe; the 14R heap covers this backend";
    heapsAcross(20.0f, 1, 0.0);  // the default seed within 30-35
}

// Columns twice as tall as wide made by swWorld_AddSandBox in a tube, settled, then released: the
// paper's Fig. 7 with damp sand for its wet column. A damp one (w = 0.05, the strongest cohesion)
// keeps at least 85% of its height. A dry one collapses: granular column experiments (Lajeunesse,
// Mangeney-Castelnau & Vilotte 2004) give a final height of 0.88 a^(1/6) R0 for aspect ratio
// a = H0/R0 > 0.74, R0 the radius of a cylinder of the same base area; a column twice as tall as
// wide has R0 = width / sqrt(pi), a = 3.5 whatever its width, so H_final = 0.31 H0; we accept
// 0.2-0.5 of H0. An overwet one (w = 0.9) flows out at least as far as the dry one
// (95th-percentile runout) and ends lower.
// Two sizes, the same aspect ratio and assertions:
// - 12R x 24R (360 grains), settled 1 s, released for 3 s: `make test` on cpu (about 25 s), and on
//   the other backends in `make test-long` (minutes on llvmpipe);
// - 16R x 32R (about 900 grains), settled 1.5 s, the damp one watched for 6 s, the others for 4 s:
//   `make test-long` (a minute and more on cpu; cpu only). Measured on cpu with the default
//   packing: damp 1.00, dry 0.32, overwet 0.24 (2026-12-22, eight substeps a contact).
// The small one is the large one's twin in `make test`: the same aspect ratio gives the same
// expected collapse, and each of its columns spans 12 grains, enough for a tube-settled packing, a
// dry collapse to a third and an overwet spread (measured on cpu: damp 1.00, dry 0.32, overwet 0.28
// on 2026-12-20). The damp column's cohesion is held at a larger size in `make test` by
// DampColumn.SixteenCentimetresWideStandsFortyTall (packing_test.cpp).
// A wetter one (w = 0.2, cohesion at 0.73 of its strongest) keeps at least 85% of its height too:
// measured 1.00 at both sizes, cpu and gl at 12R (2026-12-22, k_c = fourteen grain weights; ten give
// the same). An earlier measure had it end at 0.64 at 16R; with k_c at five grain weights it falls
// to 0.53 there (the 12R one still stands).
class Column : public BackendTest<> {
protected:
    struct Result {
        float settled = 0;
        Shape shape;
    };
    Result release(float width, float wetness, float settleSeconds, float seconds) {
        const float cx = 0.6f, cz = 0.6f;
        World world(staticDef(backend(), vec3(1.2f, 0.6f, 1.2f)));
        EXPECT_TRUE(world.valid()) << swGetLastError();
        addColumn(world.id(), cx, cz, width, 2.0f * width, wetness);
        const std::vector<swColliderId> tube = addTube(world.id(), cx, cz, width, 0.8f);
        stepFor(world.id(), settleSeconds);
        Result r;
        r.settled = measure(world.id(), cx, cz).height;
        for (swColliderId w : tube) swDestroyCollider(w);
        stepFor(world.id(), seconds);
        r.shape = measure(world.id(), cx, cz);
        EXPECT_NEAR(stats(world.id()).waterTotal, double(stats(world.id()).sandCount) * wetness,
                    1e-6 * stats(world.id()).sandCount);
        return r;
    }
    void dampStandsDryCollapsesOverwetSpreads(bool small) {
        const float width = small ? 0.12f : 0.16f, settle = small ? 1.0f : 1.5f;
        const Result wet = release(width, 0.05f, settle, small ? 3.0f : 6.0f);
        const Result wetter = release(width, 0.2f, settle, small ? 3.0f : 4.0f);
        const Result dry = release(width, 0.0f, settle, small ? 3.0f : 4.0f);
        const Result overwet = release(width, 0.9f, settle, small ? 3.0f : 4.0f);
        std::printf("columns %gR across, %s (height after / settled height, runout m): damp %.3f/%.3f = %.2f, %.3f; "
                    "w = 0.2 %.3f/%.3f = %.2f; dry %.3f/%.3f = %.2f, %.3f; overwet %.3f/%.3f = %.2f, %.3f\n",
                    double(width / kR), backendName(backend()), wet.shape.height, wet.settled,
                    wet.shape.height / wet.settled, wet.shape.runout, wetter.shape.height, wetter.settled,
                    wetter.shape.height / wetter.settled, dry.shape.height, dry.settled,
                    dry.shape.height / dry.settled, dry.shape.runout, overwet.shape.height, overwet.settled,
                    overwet.shape.height / overwet.settled, overwet.shape.runout);
        EXPECT_GE(wet.shape.height, 0.85f * wet.settled);
        EXPECT_GE(wetter.shape.height, 0.85f * wetter.settled) << "a wet column (w = 0.2) did not stand";
        EXPECT_GE(dry.shape.height, 0.2f * dry.settled);
        EXPECT_LE(dry.shape.height, 0.5f * dry.settled);
        EXPECT_GE(overwet.shape.runout, dry.shape.runout);
        EXPECT_LE(overwet.shape.height / overwet.settled, 0.5f);
    }
};

TEST_P(Column, DampColumnStandsDryCollapsesOverwetSpreads) { dampStandsDryCollapsesOverwetSpreads(true); }
TEST_P(Column, SixteenGrainsAcrossDampStandsDryCollapsesOverwetSpreads) {
    if (backend() != SW_BACKEND_CPU)
        GTEST_SKIP() << "3 x 900 grains for 5.5-7.5 s would take over ten minutes on llvmpipe; the 12R columns "
                        "cover this backend";
    dampStandsDryCollapsesOverwetSpreads(false);
}

// One grain resting on the floor under gravity tilted by theta: it stays put when theta is below
// the friction angle and slides (or rolls) above it. A sphere on a plane is held against sliding
// by mu_s and against rolling by mu_r (the rolling spring's limit mu_r R |F_n| against the torque
// R m g sin(theta)), so its friction angle is atan(min(mu_s, mu_r)) = 16.7 deg with the defaults.
class Slope : public BackendTest<> {
protected:
    float drift(float degrees, float seconds) {
        const float g = 9.81f, th = float(double(degrees) * kPiD / 180.0);
        swWorldDef def = staticDef(backend(), vec3(2.0f, 0.1f, 0.1f));
        def.gravity = vec3(g * std::sin(th), -g * std::cos(th), 0.0f);
        World world(def);
        EXPECT_TRUE(world.valid()) << swGetLastError();
        const float pos[3] = {0.3f, kR, 0.05f};
        swParticlesDef d = swDefaultParticlesDef();
        d.count = 1;
        d.positions = pos;
        EXPECT_EQ(swWorld_AddParticles(world.id(), &d, nullptr), SW_OK) << swGetLastError();
        stepFor(world.id(), 0.5f);  // come to rest on the floor
        const float x0 = readParticles(world.id())[0].x[0];
        stepFor(world.id(), seconds);
        return readParticles(world.id())[0].x[0] - x0;
    }
    static double frictionAngle() {
        const swModelParams p = swDefaultModelParams(kR);
        return std::atan(std::min(p.mu_s, p.mu_r)) * 180.0 / kPiD;
    }
};

TEST_P(Slope, GrainStaysBelowTheFrictionAngleAndSlidesAbove) {
    const double angle = frictionAngle();
    const float below = drift(float(angle - 5.0), 5.0f);
    const float above = drift(float(angle + 10.0), 1.0f);
    std::printf("slope (%s): friction angle %.1f deg; drift %.2e m in 5 s at %.1f deg, %.3f m in 1 s at %.1f deg\n",
                backendName(backend()), angle, below, angle - 5.0, above, angle + 10.0);
    EXPECT_LT(std::fabs(below), 0.1f * kR);
    EXPECT_GT(above, 5.0f * kR);
}

// Two grains without gravity: the capillary bridge attracts wet grains (w = 0.2) across a gap up to
// d_rupture and not beyond; dry grains never attract. Pulled apart with a relative speed below the
// bridge's escape speed they stay bonded; above it they separate for good. The escape speed comes
// from the bridge's work W = F_c d_rupture / 2 (force F_c at contact falling linearly to 0 at
// d_rupture) against the pair's kinetic energy m* v^2 / 2, m* = m/2: v_escape = sqrt(2 W / m*).
class Bridge : public BackendTest<> {
protected:
    swWorldDef pairDef() const {
        swWorldDef def = staticDef(backend(), vec3(0.2f, 0.2f, 0.2f));
        def.gravity = vec3(0, 0, 0);
        return def;
    }
    // Two grains on the x axis with the given surface gap and separating speed each.
    static void addPair(swWorldId world, float wetness, float gap, float speed) {
        const swModelParams p = swDefaultModelParams(kR);
        const float r = kR - p.k_r * wetness;
        const float half = r + 0.5f * gap;
        const float pos[6] = {0.1f - half, 0.1f, 0.1f, 0.1f + half, 0.1f, 0.1f};
        const float vel[6] = {-speed, 0, 0, speed, 0, 0};
        const float wet[2] = {wetness, wetness};
        swParticlesDef d = swDefaultParticlesDef();
        d.count = 2;
        d.positions = pos;
        d.velocities = vel;
        d.wetness = wet;
        ASSERT_EQ(swWorld_AddParticles(world, &d, nullptr), SW_OK) << swGetLastError();
    }
    // Relative velocity along x (positive: separating) and gap after `seconds`.
    static void state(swWorldId world, float wetness, float& speed, float& gap) {
        const std::vector<Particle> ps = readParticles(world);
        const Particle a = findById(ps, 0), b = findById(ps, 1);
        const swModelParams p = swDefaultModelParams(kR);
        speed = b.v[0] - a.v[0];
        gap = (b.x[0] - a.x[0]) - 2.0f * (kR - p.k_r * wetness);
    }
};

TEST_P(Bridge, WetGrainsAttractOutToTheRuptureDistanceDryNever) {
    const swModelParams p = swDefaultModelParams(kR);
    for (float fraction : {0.2f, 0.5f, 0.8f, 1.2f, 1.6f}) {
        for (float wetness : {0.2f, 0.0f}) {
            World world(pairDef());
            ASSERT_TRUE(world.valid());
            addPair(world.id(), wetness, fraction * p.d_rupture, 0.0f);
            SW_ASSERT_OK(swWorld_Step(world.id(), 1e-3f, 4));
            float speed, gap;
            state(world.id(), wetness, speed, gap);
            const bool attracts = wetness > 0.0f && fraction < 1.0f;
            if (attracts) EXPECT_LT(speed, -1e-4f) << "w " << wetness << ", gap " << fraction << " d_rupture";
            else EXPECT_EQ(speed, 0.0f) << "w " << wetness << ", gap " << fraction << " d_rupture";
        }
    }
}

TEST_P(Bridge, PulledApartBelowEscapeSpeedStaysBondedAboveSeparates) {
    const swModelParams p = swDefaultModelParams(kR);
    World probe(pairDef());
    const float m = info(probe.id()).grainMass;
    // Cohesion at mean wetness 0.2: rises to full strength at w_c, falls linearly to 0 at w_f.
    const float strength = p.k_c * (p.w_f - 0.2f) / (p.w_f - p.w_c);
    const float escape = std::sqrt(2.0f * (0.5f * strength * p.d_rupture) / (0.5f * m));
    struct Run { float factor; bool bonded; };
    for (const Run run : {Run{0.5f, true}, Run{2.0f, false}}) {
        World world(pairDef());
        ASSERT_TRUE(world.valid());
        // At rest in contact first, so the bridge is formed, then pulled apart.
        addPair(world.id(), 0.2f, -strength / p.k_s, 0.5f * run.factor * escape);
        float widest = 0.0f, speed = 0.0f, gap = 0.0f;
        for (int k = 0; k < 100; ++k) {
            SW_ASSERT_OK(swWorld_Step(world.id(), 2e-3f, 0));
            state(world.id(), 0.2f, speed, gap);
            widest = std::max(widest, gap);
        }
        std::printf("bridge (%s): pulled at %.1f x escape speed (%.3f m/s): widest gap %.2f d_rupture, now %.2f, "
                    "speed %.3f m/s\n", backendName(backend()), run.factor, run.factor * escape, widest / p.d_rupture, gap / p.d_rupture, speed);
        if (run.bonded) {
            EXPECT_LT(widest, p.d_rupture) << "the bridge broke";
            EXPECT_LT(gap, 0.5f * p.d_rupture);
        } else {
            EXPECT_GT(gap, 2.0f * p.d_rupture) << "the grains did not separate";
            EXPECT_GT(speed, 0.0f);
        }
    }
}

// A bed of grains with room for only 2 contacts each cannot keep every contact's history: the
// world says so with SW_FLAG_CONTACT_CAPACITY (and the default 16 does not).
TEST_P(StaticModel, ContactCapacityFlag) {
    for (uint32_t slots : {2u, 16u}) {
        swWorldDef def = staticDef(backend(), vec3(0.2f, 0.2f, 0.2f));
        def.maxContactsPerGrain = slots;
        World world(def);
        ASSERT_TRUE(world.valid()) << swGetLastError();
        const swBoxDef bed = boxDef(vec3(0, 0, 0), vec3(0.2f, 0.08f, 0.2f));
        SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &bed, nullptr));
        stepFor(world.id(), 0.2f);
        const bool raised = (stats(world.id()).flags & SW_FLAG_CONTACT_CAPACITY) != 0;
        EXPECT_EQ(raised, slots == 2u) << slots << " slots";
    }
}

// Sand in free flight keeps its total momentum. Without gravity and away from walls only pair
// forces act (springs, friction, rolling resistance, cohesion, bridges), each the exact negation
// of its partner's, so sum m v changes by float rounding alone. The cpu backend evaluates each pair
// once and hands the partner the negation: a partner's share lost, added twice or taken from the
// wrong pair shows here as a drift far above rounding (a 2% error in the share's tangential part
// drifted 1.4e-2). Two damp blocks of different sizes (cohesion
// holds them together and bridges form), offset from each other, collide: 8 x 8 x 8 grains at
// (0.3, 0.1, -0.2) m/s and 4 x 4 x 4 against its +x face, off-centre, at (-0.4, 0, 0.1) m/s.
TEST_P(StaticModel, SandInFreeFlightKeepsItsMomentum) {
    swWorldDef def = staticDef(backend(), vec3(1.0f, 1.0f, 1.0f));
    def.gravity = vec3(0, 0, 0);
    World world(def);
    ASSERT_TRUE(world.valid()) << swGetLastError();
    const float c = 0.5f, a = 8 * kR;  // the big block spans c +- a on every axis
    const swBoxDef big = boxDef(vec3(c - a, c - a, c - a), vec3(c + a, c + a, c + a), 0.05f, vec3(0.3f, 0.1f, -0.2f));
    const swBoxDef small = boxDef(vec3(c + a + 0.5f * kR, c, c - 6 * kR), vec3(c + a + 8.5f * kR, c + 8 * kR, c + 2 * kR),
                                  0.05f, vec3(-0.4f, 0.0f, 0.1f));
    uint32_t nBig = 0, nSmall = 0;
    SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &big, &nBig));
    SW_ASSERT_OK(swWorld_AddSandBox(world.id(), &small, &nSmall));
    ASSERT_EQ(nBig, 512u);
    ASSERT_EQ(nSmall, 64u);
    // 0.3 s: the blocks travel < 0.15 m, staying > 0.2 m from every wall.
    const MomentumRecord run = recordMomentum(world.id(), readParticles(world.id()), 1.0, 15, 0.02f);
    const swStats st = stats(world.id());
    EXPECT_EQ(st.flags & SW_FLAG_SPEED_CLAMPED, 0u) << "the speed cap would break momentum conservation";
    std::printf("sand in free flight (%s): %llu substeps, worst momentum drift %.3g of sum m|v|, mean velocity change "
                "%.4f m/s\n", backendName(backend()), (unsigned long long)st.substepsTotal, run.worstDrift,
                run.meanVelocityChange);
    EXPECT_GT(run.meanVelocityChange, 0.05) << "the blocks hardly interacted; the test would prove little";
    EXPECT_LT(run.worstDrift, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Backends, StaticModel, testBackends(), ParamName());
INSTANTIATE_TEST_SUITE_P(Backends, DryHeap, testBackends(), ParamName());
INSTANTIATE_TEST_SUITE_P(Backends, Column, testBackends(), ParamName());
INSTANTIATE_TEST_SUITE_P(Backends, Slope, testBackends(), ParamName());
INSTANTIATE_TEST_SUITE_P(Backends, Bridge, testBackends(), ParamName());

