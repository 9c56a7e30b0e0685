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

// A small deterministic generator for lattice jitter (so a column is not a perfect crystal).
struct Jitter {
    uint32_t state = 12345;
    float next() {  // uniform in [-0.5, 0.5)
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) * (1.0f / 16777216.0f) - 0.5f;
    }
};

// Grains for a square column of `width` x `width` x `height` metres centred on (cx, cz): touching
// across (spacing 2r, r the grain's radius at this wetness), layers 2.2r apart so they settle,
// with a jitter of +-0.05r across so the packing is not a crystal.
void addColumn(swWorldId world, float cx, float cz, float width, float height, float wetness) {
    const float r = kR - swDefaultModelParams(kR).k_r * wetness;
    const int across = int(std::floor((width - 2.0f * r) / (2.0f * r) + 1e-3f)) + 1;
    const int layers = int(std::floor((height - 2.0f * r) / (2.2f * r) + 1e-3f)) + 1;
    const float x0 = cx - float(across - 1) * r, z0 = cz - float(across - 1) * r;
    Jitter jitter;
    std::vector<float> pos, wet;
    for (int k = 0; k < layers; ++k)
        for (int j = 0; j < across; ++j)
            for (int i = 0; i < across; ++i) {
                pos.push_back(x0 + 2.0f * r * float(i) + 0.1f * r * jitter.next());
                pos.push_back(1.05f * r + 2.2f * r * float(k));
                pos.push_back(z0 + 2.0f * r * float(j) + 0.1f * r * jitter.next());
                wet.push_back(wetness);
            }
    swParticlesDef d = swDefaultParticlesDef();
    d.phase = SW_PHASE_SAND;
    d.count = uint32_t(wet.size());
    d.positions = pos.data();
    d.wetness = wet.data();
    ASSERT_EQ(swWorld_AddParticles(world, &d, nullptr), SW_OK) << swGetLastError();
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

// Angle of repose of a heap, from its surface: the top of the grains in radial rings of width 2R
// around the axis, a least-squares line through the rings whose top lies between 20% and 80% of
// the peak (the flank, leaving out the rounded summit and the foot), angle = atan(-slope).
double reposeAngle(swWorldId world, float cx, float cz) {
    const float ring = 2.0f * kR;
    std::vector<float> top(80, 0.0f);
    for (const Particle& p : readParticles(world)) {
        if (p.phase != SW_PHASE_SAND) continue;
        const size_t b = size_t(std::hypot(p.x[0] - cx, p.x[2] - cz) / ring);
        if (b < top.size()) top[b] = std::max(top[b], p.x[1] + p.radius);
    }
    const float peak = *std::max_element(top.begin(), top.begin() + 3);
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (size_t b = 0; b < top.size(); ++b) {
        if (top[b] < 0.2f * peak || top[b] > 0.8f * peak) continue;
        const double r = (double(b) + 0.5) * ring;
        sx += r; sy += top[b]; sxx += r * r; sxy += r * top[b];
        ++n;
    }
    if (n < 3) return -1.0;
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    return std::atan(-slope) * 180.0 / kPiD;
}

// The two long scenes below, the heap (2700 grains, 16 s) and the columns (3 x 900 grains, 25 s),
// take about 80 s and 55 s on the cpu backend on two cores. Their variants on other backends run a
// shorter (heap: half the cost) or smaller (columns: a seventh) version with the same assertions,
// until the gl backend's speed on llvmpipe is known; they will be sized up then. Each small version
// passes on the cpu backend as well (checked when it was written, by making smallScenes true for cpu).
bool smallScenes(swBackend backend) { return backend != SW_BACKEND_CPU; }

}  // namespace

class StaticModel : public BackendTest<> {};

// A dry heap made by lifting a tube full of grains (2700 grains, 20R across, 60R tall) settles at
// an angle of repose within the range of real dry sand, 25-38 degrees, and keeps it: the angle
// changes by less than a degree between 5 s and 10 s after the heap has settled.
// Short version: the same heap (a narrower one measures low on cpu, 18 degrees at 16R across and 7
// at 12R), settled 0.5 s in the tube, its angle measured 1 s and 2 s after it settled: 7.5 s of
// simulated time instead of 16 (on cpu: 31.8 degrees, against 34.2 for the full version).
TEST_P(StaticModel, DryHeapStandsAtAnAngleOfReposeAndKeepsIt) {
    const bool small = smallScenes(backend());
    const float settle = small ? 0.5f : 1.0f, liftSpeed = 0.05f, hold = small ? 1.0f : 5.0f;
    const float cx = 0.5f, cz = 0.5f, width = 0.2f;
    World world(staticDef(backend(), vec3(1.0f, 0.8f, 1.0f)));
    ASSERT_TRUE(world.valid()) << swGetLastError();
    addColumn(world.id(), cx, cz, width, 3.0f * width, 0.0f);
    const std::vector<swColliderId> tube = addTube(world.id(), cx, cz, width, 0.8f);
    stepFor(world.id(), settle);  // settle in the tube
    for (swColliderId w : tube) SW_ASSERT_OK(swCollider_SetVelocity(w, vec3(0, liftSpeed, 0), vec3(0, 0, 0)));
    stepFor(world.id(), 0.2f / liftSpeed);  // lift slowly, 0.2 m: clear of the heap
    for (swColliderId w : tube) SW_ASSERT_OK(swDestroyCollider(w));
    stepFor(world.id(), 1.0f);  // settled: what moves now is a few grains rolling at the foot
    stepFor(world.id(), hold);
    EXPECT_LT(stats(world.id()).maxSpeed, 0.01f) << "the heap is still moving";
    const double atHold = reposeAngle(world.id(), cx, cz);
    stepFor(world.id(), hold);
    const double atTwiceHold = reposeAngle(world.id(), cx, cz);
    std::printf("angle of repose (%s): %.2f deg %g s after settling, %.2f deg after %g s (%u grains)\n",
                backendName(backend()), atHold, double(hold), atTwiceHold, double(2 * hold),
                stats(world.id()).sandCount);
    EXPECT_GE(atHold, 25.0);
    EXPECT_LE(atHold, 38.0);
    EXPECT_LT(std::fabs(atTwiceHold - atHold), 1.0);
    EXPECT_EQ(stats(world.id()).flags & SW_FLAG_CONTACT_CAPACITY, 0u);
}

// Columns twice as tall as wide (16R x 32R, about 900 grains) settled in a tube, then released. A wet
// one (w = 0.2) keeps at least 90% of its height for 10 s. A dry one collapses: granular column
// experiments (Lajeunesse, Mangeney-Castelnau & Vilotte 2004) give a final height of
// 0.88 a^(1/6) R0 for aspect ratio a = H0/R0 > 0.74, R0 the radius of a cylinder of the same base
// area; here R0 = 16R / sqrt(pi), a = 3.5, so H_final = 0.31 H0; we accept 0.2-0.5 of H0. An
// overwet one (w = 0.9) flows out at least as far as the dry one (95th-percentile runout).
// Small version: 12R x 24R (360 grains, the same aspect ratio), settled 1 s, released for 4 s (wet)
// and 3 s (dry, overwet).
class Column : public BackendTest<> {
protected:
    struct Result {
        float settled = 0;
        Shape shape;
    };
    Result release(float wetness, float seconds) {
        const bool small = smallScenes(backend());
        const float cx = 0.6f, cz = 0.6f, width = small ? 0.12f : 0.16f;
        World world(staticDef(backend(), vec3(1.2f, 0.6f, 1.2f)));
        EXPECT_TRUE(world.valid()) << swGetLastError();
        addColumn(world.id(), cx, cz, width, 2.0f * width, wetness);
        const std::vector<swColliderId> tube = addTube(world.id(), cx, cz, width, 0.8f);
        stepFor(world.id(), small ? 1.0f : 1.5f);
        Result r;
        r.settled = measure(world.id(), cx, cz).height;
        for (swColliderId w : tube) swDestroyCollider(w);
        stepFor(world.id(), seconds);
        r.shape = measure(world.id(), cx, cz);
        EXPECT_NEAR(stats(world.id()).waterTotal, double(stats(world.id()).sandCount) * wetness,
                    1e-6 * stats(world.id()).sandCount);
        return r;
    }
};

TEST_P(Column, WetColumnStandsDryCollapsesOverwetSpreads) {
    const bool small = smallScenes(backend());
    const Result wet = release(0.2f, small ? 4.0f : 10.0f);
    const Result dry = release(0.0f, small ? 3.0f : 4.0f);
    const Result overwet = release(0.9f, small ? 3.0f : 4.0f);
    std::printf("columns, %s (height after / settled height, runout m): wet %.3f/%.3f = %.2f, %.3f; dry %.3f/%.3f = %.2f, "
                "%.3f; overwet %.3f/%.3f = %.2f, %.3f\n",
                backendName(backend()), wet.shape.height, wet.settled, wet.shape.height / wet.settled, wet.shape.runout, dry.shape.height,
                dry.settled, dry.shape.height / dry.settled, dry.shape.runout, overwet.shape.height, overwet.settled,
                overwet.shape.height / overwet.settled, overwet.shape.runout);
    EXPECT_GE(wet.shape.height, 0.9f * wet.settled);
    EXPECT_GE(dry.shape.height, 0.2f * dry.settled);
    EXPECT_LE(dry.shape.height, 0.5f * dry.settled);
    EXPECT_GE(overwet.shape.runout, dry.shape.runout);
    EXPECT_LE(overwet.shape.height / overwet.settled, 0.5f);
}

// One grain resting on the floor under gravity tilted by theta: it stays put when theta is below
// the friction angle and slides (or rolls) above it. A sphere on a plane is held against sliding
// by mu_s and against rolling by mu_r (the rolling spring's limit mu_r R |F_n| against the torque
// R m g sin(theta)), so its friction angle is atan(min(mu_s, mu_r)) = 21.8 deg with the defaults.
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

INSTANTIATE_TEST_SUITE_P(Backends, StaticModel, testBackends(), ParamName());
INSTANTIATE_TEST_SUITE_P(Backends, Column, testBackends(), ParamName());
INSTANTIATE_TEST_SUITE_P(Backends, Slope, testBackends(), ParamName());
INSTANTIATE_TEST_SUITE_P(Backends, Bridge, testBackends(), ParamName());
