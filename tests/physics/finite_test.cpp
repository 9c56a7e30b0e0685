// Finite input never makes non-finite state (issue 13, fault 3), on every backend and under both
// models, with the default parameters but the one a case is about:
// - a grain added at 3e38 m/s beside the floor comes in at max_speed (SW_FLAG_SPEED_CLAMPED), and
//   the stats say so from the add on (the library used to report the 3e38 until the next step);
// - a tangential stiffness k_st of 1e-30, inside its range, leaves every grain finite (the
//   sliding spring -ft / k_st used to grow past float's range: 240 of 500 grains became NaN on cpu,
//   158 on gl, and the stats read a finite maximum speed and no flag);
// - a kinematic sphere spinning at 1e6 rad/s in water leaves every particle finite and below
//   max_speed;
// and in none of them does integrate's last guard (SW_FLAG_NON_FINITE) have to act. That guard
// itself is checked in the model agreement test (tests/gl/model_agreement_test.cpp).
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <cmath>
#include <vector>

#include "physics_util.h"

namespace {

using namespace swtest;

class Finite : public BackendTest<BackendModel> {
protected:
    swWorldDef def() const {
        swWorldDef d = worldDef(backend());
        d.model = std::get<1>(GetParam());
        d.domainMax = vec3(0.3f, 0.3f, 0.3f);
        return d;
    }
    // Every particle's position and velocity finite, every speed within max_speed.
    static void expectFinite(swWorldId w, float maxSpeed) {
        const std::vector<Particle> ps = readParticles(w);
        ASSERT_FALSE(ps.empty());
        int bad = 0, fast = 0;
        for (const Particle& p : ps) {
            bool finite = true;
            for (int a = 0; a < 3; ++a) finite = finite && std::isfinite(p.x[a]) && std::isfinite(p.v[a]);
            bad += finite ? 0 : 1;
            fast += std::sqrt(p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2]) > maxSpeed * 1.0001f ? 1 : 0;
        }
        EXPECT_EQ(bad, 0) << "of " << ps.size() << " particles";
        EXPECT_EQ(fast, 0) << "particles past max_speed, of " << ps.size();
        const swStats s = stats(w);
        EXPECT_TRUE(std::isfinite(s.maxSpeed) && s.maxSpeed <= maxSpeed * 1.0001f) << s.maxSpeed;
        EXPECT_EQ(s.flags & SW_FLAG_NON_FINITE, 0u) << "the last guard had to act";
        EXPECT_NEAR(s.waterTotal, s.waterAdded + s.waterEmitted, 1e-9 * (1.0 + s.waterTotal));
    }
};

TEST_P(Finite, AGrainAddedAt3e38MetresPerSecondComesInAtMaxSpeed) {
    World w(def());
    const float x[6] = {0.15f, 0.011f, 0.15f, 0.15f, 0.05f, 0.15f};
    const float v[6] = {0.0f, -3e38f, 0.0f, 3e38f, 1e30f, 0.0f};
    swParticlesDef p = swDefaultParticlesDef();
    p.count = 2;
    p.positions = x;
    p.velocities = v;
    p.phase = SW_PHASE_SAND;
    SW_ASSERT_OK(swWorld_AddParticles(w.id(), &p, nullptr));
    const float cap = def().params.max_speed;
    const swStats added = stats(w.id());
    EXPECT_NEAR(added.maxSpeed, cap, 1e-4f * cap) << "right after the add";
    EXPECT_NE(added.flags & SW_FLAG_SPEED_CLAMPED, 0u);
    const std::vector<Particle> ps = readParticles(w.id());
    ASSERT_EQ(ps.size(), 2u);
    const Particle a = findById(ps, 0), b = findById(ps, 1);
    EXPECT_NEAR(a.v[1], -cap, 1e-4f * cap) << "its direction kept";
    EXPECT_NEAR(b.v[0] / b.v[1], 3e8f, 3e4f) << "its direction kept";
    for (int k = 0; k < 3; ++k) SW_ASSERT_OK(swWorld_Step(w.id(), 1.0f / 60.0f, 0));
    expectFinite(w.id(), cap);
}

TEST_P(Finite, ATinyTangentialStiffnessKeepsEveryGrainFinite) {
    swWorldDef d = def();
    d.params.k_st = 1e-30f;  // the case: the smallest stiffness its range allows but 0
    World w(d);
    const swBoxDef box = boxDef(vec3(0.05f, 0.0f, 0.05f), vec3(0.25f, 0.1f, 0.25f), 0.05f);
    SW_ASSERT_OK(swWorld_AddSandBox(w.id(), &box, nullptr));
    for (int k = 0; k < 20; ++k) SW_ASSERT_OK(swWorld_Step(w.id(), 1.0f / 60.0f, 0));
    expectFinite(w.id(), d.params.max_speed);
}

TEST_P(Finite, ASphereSpinningAtAMillionRadiansPerSecondInWaterKeepsTheWaterFinite) {
    swWorldDef d = def();
    d.maxParticles = 5000;
    World w(d);
    const swBoxDef water = boxDef(vec3(0.05f, 0.0f, 0.05f), vec3(0.25f, 0.1f, 0.25f));
    SW_ASSERT_OK(swWorld_AddWaterBox(w.id(), &water, nullptr));
    swColliderDef c = swDefaultColliderDef();
    c.shape = SW_SHAPE_SPHERE;
    c.radius = 0.04f;
    c.position = vec3(0.15f, 0.05f, 0.15f);
    c.kinematic = 1;
    c.angularVelocity = vec3(0.0f, 1e6f, 0.0f);
    swColliderId id;
    SW_ASSERT_OK(swWorld_CreateCollider(w.id(), &c, &id));
    // 10 substeps a step: automatic ones would follow the sphere's surface speed (40 km/s) down to
    // a microsecond, 4000 substeps for each of these steps.
    for (int k = 0; k < 3; ++k) SW_ASSERT_OK(swWorld_Step(w.id(), 1.0f / 240.0f, 10));
    expectFinite(w.id(), d.params.max_speed);
}

INSTANTIATE_TEST_SUITE_P(Backends, Finite, testBackendsAndModels(), ParamName());

}  // namespace
