// Two grains colliding head-on without gravity, through the C API: the linear spring-dashpot's
// analytic restitution, its (1 + w_i + w_j) wetness law, and the liquid bridge that acts only on
// separating wet pairs (SPEC 2, the paper's eqs. 5, 11, 13).
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics_util.h"

namespace {

using namespace swtest;

constexpr double kPi = 3.14159265358979323846;

// Closed form of a head-on contact of two equal grains of mass m in their relative coordinate: the
// overlap delta obeys m* delta'' = -k_s delta - c delta' with the reduced mass m* = m/2, the damping
// c = c1 while the grains approach and c = c2 while they separate (c2 = c1 + the liquid bridge's
// k_bridge max(0, w_f - (w_i + w_j)/2): the bridge force on i, s (v_j - v_i), is a damper on the
// whole relative velocity, which is normal in a head-on collision). With gamma = c / (2 m*),
// omega0^2 = k_s / m*, omega = sqrt(omega0^2 - gamma^2), approach speed v:
//   approach:  delta = (v / omega1) e^{-gamma1 t} sin(omega1 t), deepest at tan(omega1 t_m) = omega1/gamma1;
//   separation from rest at delta_m: delta = delta_m e^{-gamma2 t} (cos omega2 t + gamma2/omega2 sin omega2 t),
//   which reaches 0 at omega2 t_e = pi - atan(omega2/gamma2), with speed
//   delta_m e^{-gamma2 t_e} (omega0^2 / omega2) sin(omega2 t_e).
// For c1 = c2 this is e = exp(-pi gamma / omega), the textbook restitution (checked below).
struct ContactPrediction {
    double restitution;  // separation speed / approach speed
    double maxOverlap;   // m
};

ContactPrediction predictContact(double mass, double ks, double c1, double c2, double approachSpeed) {
    const double mStar = mass / 2.0;
    const double w0 = std::sqrt(ks / mStar);
    const double g1 = c1 / (2 * mStar), g2 = c2 / (2 * mStar);
    const double w1 = std::sqrt(w0 * w0 - g1 * g1), w2 = std::sqrt(w0 * w0 - g2 * g2);
    const double tm = std::atan2(w1, g1) / w1;
    const double dm = approachSpeed / w1 * std::exp(-g1 * tm) * std::sin(w1 * tm);
    const double te = (kPi - std::atan2(w2, g2)) / w2;
    const double vout = dm * std::exp(-g2 * te) * (w0 * w0 / w2) * std::sin(w2 * te);
    return {vout / approachSpeed, dm};
}

double textbookRestitution(double mass, double ks, double c) {
    const double mStar = mass / 2.0, gamma = c / (2 * mStar), w0sq = ks / mStar;
    return std::exp(-kPi * gamma / std::sqrt(w0sq - gamma * gamma));
}

struct CollisionResult {
    double restitution = 0;  // measured separation speed / approach speed
    double maxOverlap = 0;   // m, deepest overlap seen
    bool separated = false;  // contact ended and the grains fly apart
    double substep = 0;      // s, the length of the first step's substeps
};

// Parameters of the closed-form collisions: the library's defaults (k_s = 5000 N/m, k_d set for a
// dry restitution of 0.6, k_bridge = 4 k_d, w_f = 0.6, w_threshold = 0.5; friction is left on,
// head-on it does nothing: v_t = 0) and the radius shrink off so that d = 2R whatever the wetness.
// The model is the paper's, not the default: these tests check its eqs. 11 and 13, the wetness
// damping and the liquid bridge, which only it has (the default static model replaces the bridge by
// capillary cohesion, tested in static_model_test.cpp). Their default-settings twin is
// DryGrainsReboundWithTheAnalyticRestitutionAtTheDefaults below.
swWorldDef collisionDef(swBackend backend, float kBridge) {
    swWorldDef def = worldDef(backend);
    def.model = SW_MODEL_PAPER;
    def.gravity = vec3(0, 0, 0);
    def.threadCount = 1;
    def.params.k_bridge = kBridge;
    def.params.k_r = 0.0f;
    return def;
}

// Grain i at the left moving +x, grain j at the right moving -x, each at speed v, starting `gap`
// apart (0.05 R unless given). Fixed substeps of 5 us (substep > 0) where the test compares with the closed form to 2%:
// the contact lasts pi / omega ~ 3.3 ms, ~650 substeps, where symplectic Euler's restitution differs
// from the closed form by < 0.05% (a reference integration of these equations at 10 us: 0.07 -
// 0.4%). substep = 0: what a user gets, frames of 1/240 s with the automatic substeps (about nine
// a contact), for the twin at the defaults.
CollisionResult collide(const swWorldDef& def, float wi, float wj, float v = 0.1f, float substep = 5e-6f,
                        float gap = 0.05f * kR) {
    CollisionResult out;
    World world(def);
    EXPECT_TRUE(world.valid()) << swGetLastError();
    if (!world.valid()) return out;
    const float d = 2 * kR;
    const float pos[6] = {0.5f - kR - gap / 2, 0.5f, 0.5f, 0.5f + kR + gap / 2, 0.5f, 0.5f};
    const float vel[6] = {v, 0, 0, -v, 0, 0};
    const float wet[2] = {wi, wj};
    swParticlesDef pd = swDefaultParticlesDef();
    pd.phase = SW_PHASE_SAND;
    pd.count = 2;
    pd.positions = pos;
    pd.velocities = vel;
    pd.wetness = wet;
    uint32_t added = 0;
    EXPECT_EQ(swWorld_AddParticles(world.id(), &pd, &added), SW_OK) << swGetLastError();
    EXPECT_EQ(added, 2u);
    if (added != 2) return out;
    // Ids are read back rather than assumed: the left grain has the smaller x at the start.
    std::vector<Particle> ps = readParticles(world.id());
    const uint32_t left = ps[0].x[0] < ps[1].x[0] ? ps[0].id : ps[1].id;
    const uint32_t right = ps[0].x[0] < ps[1].x[0] ? ps[1].id : ps[0].id;

    // Approach 0.05 R at 0.2 m/s (2.5 ms), contact ~3.5 ms, then fly apart: 12 ms in all (12.5 ms
    // in three frames at the automatic substeps; the overlap is then sampled once a frame only).
    const bool automatic = substep == 0.0f;
    const int steps = automatic ? 3 : 2400;
    for (int s = 0; s < steps; ++s) {
        const swResult r = automatic ? swWorld_Step(world.id(), 1.0f / 240.0f, 0) : swWorld_Step(world.id(), substep, 1);
        if (r != SW_OK) {
            ADD_FAILURE() << swGetLastError();
            return out;
        }
        if (s == 0) out.substep = (automatic ? 1.0 / 240.0 : double(substep)) / stats(world.id()).lastSubsteps;
        ps = readParticles(world.id());
        const Particle a = findById(ps, left), b = findById(ps, right);
        out.maxOverlap = std::max(out.maxOverlap, double(d) - (double(b.x[0]) - a.x[0]));
    }
    const Particle a = findById(ps, left), b = findById(ps, right);
    out.separated = double(b.x[0]) - a.x[0] > d && b.v[0] - a.v[0] > 0;
    out.restitution = (double(b.v[0]) - a.v[0]) / (2.0 * v);
    // Head-on stays head-on: no sideways motion appears.
    EXPECT_EQ(a.v[1], 0.0f);
    EXPECT_EQ(a.v[2], 0.0f);
    return out;
}

double grainMass(const swWorldDef& def) {
    World world(def);
    return world.valid() ? info(world.id()).grainMass : 0.0;
}

// The closed form above, self-checked: with equal damping it is the textbook exp(-pi gamma/omega).
// Backend-free: it steps no world.
TEST(DemClosedForm, ReducesToTheTextbookRestitution) {
    const double m = 0.0109, ks = 5000, c = 1.67;
    EXPECT_NEAR(predictContact(m, ks, c, c, 0.2).restitution, textbookRestitution(m, ks, c), 1e-12);
}

// Dry grains: e = exp(-pi gamma / sqrt(omega0^2 - gamma^2)), gamma = k_d / m, omega0^2 = 2 k_s / m.
// Tolerance 2%: the integration error is < 0.1% (above); a damper scaled wrongly (e.g. by the
// full mass instead of along the normal only, or missing) misses by more than 10%.
class DemCollision : public BackendTest<> {};

TEST_P(DemCollision, DryGrainsReboundWithTheAnalyticRestitution) {
    const swWorldDef def = collisionDef(backend(), 0.0f);
    const double m = grainMass(def);
    ASSERT_GT(m, 0.0);
    const double expected = textbookRestitution(m, def.params.k_s, def.params.k_d);
    ASSERT_GT(expected, 0.2);  // the damping is real and the rebound measurable
    ASSERT_LT(expected, 0.9);
    const CollisionResult r = collide(def, 0.0f, 0.0f);
    ASSERT_TRUE(r.separated);
    std::printf("dry (%s): restitution %.4f, analytic %.4f; max overlap %.3g m, analytic %.3g m\n",
                backendName(backend()), r.restitution, expected, r.maxOverlap,
                predictContact(m, def.params.k_s, def.params.k_d, def.params.k_d, 0.2).maxOverlap);
    RecordProperty("restitution", std::to_string(r.restitution));
    EXPECT_NEAR(r.restitution / expected, 1.0, 0.02);
    // The spring too: the deepest overlap of the closed form, 1.7e-4 m (float positions near 0.5 m
    // resolve it to 6e-8 m, 4e-4 of it).
    const double overlap = predictContact(m, def.params.k_s, def.params.k_d, def.params.k_d, 0.2).maxOverlap;
    EXPECT_NEAR(r.maxOverlap / overlap, 1.0, 0.02);
}

// The twin at what a user gets: the default model, every default parameter (the radius shrink
// included: the grains are dry) and the automatic substeps. The default static model has the same
// normal law, so the same closed form holds, but at a few substeps a contact one collision's
// rebound depends on where in a substep the contact begins: symplectic Euler meets the spring
// first at an overlap anywhere between 0 and the closing speed times the substep. A reference
// integration of these equations (the relative coordinate, symplectic Euler) at eight substeps a
// contact gives 0.557 to 0.660 over that phase, 0.596 on average; at ten, 0.568 to 0.645, 0.594.
// So the test starts the grains at kPhases gaps spread over one substep's closing and holds the
// mean over them to 2% of the closed form and each to 12%. Measured at the defaults (8.7 substeps
// a contact, both backends): 0.546 to 0.637, 0.595 on average; at 10.2 (the rule of ten substeps
// a contact, used until 2026-12-22), 0.595 to 0.599, 0.597. A damper off by 10% moves the closed
// form from 0.600 to 0.570 or 0.630 (5%), and the mean with it.
TEST_P(DemCollision, DryGrainsReboundWithTheAnalyticRestitutionAtTheDefaults) {
    swWorldDef def = worldDef(backend());
    def.gravity = vec3(0, 0, 0);  // a head-on pair in free space: the scene, not a setting
    const double m = grainMass(def);
    ASSERT_GT(m, 0.0);
    const double expected = textbookRestitution(m, def.params.k_s, def.params.k_d);
    const float v = 0.1f;
    // Phase 0 (the usual gap) gives the substep that spaces the others.
    const CollisionResult first = collide(def, 0.0f, 0.0f, v, 0.0f);
    ASSERT_GT(first.substep, 0.0);
    constexpr int kPhases = 16;
    double sum = 0, lo = 1e9, hi = -1e9;
    for (int k = 0; k < kPhases; ++k) {
        const float gap = 0.05f * kR + float(2.0 * v * first.substep * k / kPhases);
        const CollisionResult r = k == 0 ? first : collide(def, 0.0f, 0.0f, v, 0.0f, gap);
        ASSERT_TRUE(r.separated) << "phase " << k;
        EXPECT_NEAR(r.restitution / expected, 1.0, 0.12) << "phase " << k;
        sum += r.restitution;
        lo = std::min(lo, r.restitution);
        hi = std::max(hi, r.restitution);
    }
    const double mean = sum / kPhases;
    World world(def);
    std::printf("dry at the defaults (%s, %s model, substep %.3g ms = contact / %.1f): restitution %.4f on "
                "average over %d phases (%.4f to %.4f), analytic %.4f\n",
                backendName(backend()), modelName(info(world.id()).model), first.substep * 1e3,
                kPi / std::sqrt(2.0 * def.params.k_s / m) / first.substep, mean, kPhases, lo, hi, expected);
    EXPECT_NEAR(mean / expected, 1.0, 0.02);
}

// Wet grains: the damper is k_d (1 + w_i + w_j) (eq. 11), so the same formula with c scaled gives
// a smaller rebound: with w_i = w_j = 0.25, c = 1.5 k_d and e drops from 0.60 to 0.46. A pair of
// one dry and one wet grain (w = 0.4) has c = 1.4 k_d. Grains stay at or below w_threshold so that
// no water moves between them. The bridge is off here (k_bridge = 0).
TEST_P(DemCollision, WetGrainsReboundLessByTheWetnessDampingLaw) {
    const swWorldDef def = collisionDef(backend(), 0.0f);
    const double m = grainMass(def);
    ASSERT_GT(m, 0.0);
    ASSERT_LE(0.4f, def.params.w_threshold);
    struct Case { float wi, wj; } cases[] = {{0.25f, 0.25f}, {0.0f, 0.4f}, {0.5f, 0.5f}};
    const double dry = textbookRestitution(m, def.params.k_s, def.params.k_d);
    for (const Case& c : cases) {
        const double damping = def.params.k_d * (1.0 + c.wi + c.wj);
        const double expected = textbookRestitution(m, def.params.k_s, damping);
        const CollisionResult r = collide(def, c.wi, c.wj);
        ASSERT_TRUE(r.separated);
        std::printf("wet w = (%.2f, %.2f): restitution %.4f, analytic %.4f\n", c.wi, c.wj, r.restitution, expected);
        EXPECT_NEAR(r.restitution / expected, 1.0, 0.02) << "w = " << c.wi << ", " << c.wj;
        EXPECT_LT(r.restitution, 0.95 * dry) << "wet grains must rebound less than dry ones";
    }
}

// The liquid bridge (eq. 13) acts only between two wet grains and only while they separate.
// - Approach: identical with and without the bridge (the deepest overlap is reached before any
//   separation; a bridge acting while approaching would damp the approach and make it shallower by
//   ~10% here). Allowed difference: 0.2% of the overlap, a few ulps of position.
// - Rebound: c2 = k_d (1 + 2w) + k_bridge (w_f - w) on the way out; with the defaults and w = 0.25
//   the closed form gives 0.24 instead of 0.46. Tolerance 3% (2% as above, plus the discrete start
//   of the separating phase).
// - Dry grains: k_bridge changes nothing (both must be wet): rebound equal within 1e-4.
TEST_P(DemCollision, LiquidBridgeActsOnlyOnSeparatingWetPairs) {
    const swWorldDef plain = collisionDef(backend(), 0.0f);
    swWorldDef bridged = collisionDef(backend(), 0.0f);
    bridged.params.k_bridge = swDefaultModelParams(kR).k_bridge;
    ASSERT_GT(bridged.params.k_bridge, 0.0f);
    const double m = grainMass(plain);
    ASSERT_GT(m, 0.0);
    const float w = 0.25f;
    ASSERT_LT(w, bridged.params.w_f);

    const CollisionResult wetPlain = collide(plain, w, w), wetBridged = collide(bridged, w, w);
    ASSERT_TRUE(wetPlain.separated);
    ASSERT_TRUE(wetBridged.separated);
    const double c1 = plain.params.k_d * (1.0 + 2.0 * w);
    const double c2 = c1 + bridged.params.k_bridge * std::max(0.0, double(bridged.params.w_f) - w);
    const ContactPrediction expected = predictContact(m, plain.params.k_s, c1, c2, 0.2);
    std::printf("bridge: wet approach overlap %.6g m (plain) vs %.6g m (bridge); rebound %.4f (plain) vs %.4f "
                "(bridge), closed form %.4f\n",
                wetPlain.maxOverlap, wetBridged.maxOverlap, wetPlain.restitution, wetBridged.restitution,
                expected.restitution);
    EXPECT_NEAR(wetBridged.maxOverlap, wetPlain.maxOverlap, 2e-3 * wetPlain.maxOverlap)
        << "the bridge acted while the grains approached";
    EXPECT_LT(wetBridged.restitution, 0.8 * wetPlain.restitution) << "the bridge did not hold the separation back";
    EXPECT_NEAR(wetBridged.restitution / expected.restitution, 1.0, 0.03);

    const CollisionResult dryPlain = collide(plain, 0, 0), dryBridged = collide(bridged, 0, 0);
    ASSERT_TRUE(dryBridged.separated);
    EXPECT_NEAR(dryBridged.restitution, dryPlain.restitution, 1e-4) << "the bridge acted between dry grains";
    // One wet and one dry grain: no bridge either.
    const CollisionResult mixedPlain = collide(plain, 0, 0.4f), mixedBridged = collide(bridged, 0, 0.4f);
    EXPECT_NEAR(mixedBridged.restitution, mixedPlain.restitution, 1e-4)
        << "the bridge acted between a dry and a wet grain";
}

INSTANTIATE_TEST_SUITE_P(Backends, DemCollision, testBackends(), ParamName());

}  // namespace
