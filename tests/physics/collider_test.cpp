// Colliders at game speeds (issue 11): no particle centre ends a step inside a collider, whether a
// kinematic one sweeps through a bed at 5 or 20 m/s or particles are thrown at a static one at
// 20 m/s, for every shape, sand and water; and a collider reports the force and torque the
// particles put on it (sand resting on a box weighs on it). Default parameters, the default model
// and automatic substeps throughout, on every backend.
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "physics_util.h"

namespace {

using namespace swtest;

// The default world (the default model, R = 1 cm, the 1 m box) on a backend.
swWorldDef defaultWorld(swBackend backend) {
    swWorldDef def = worldDef(backend);
    def.model = SW_MODEL_DEFAULT;
    return def;
}

swQuat identity() { return swQuat{0, 0, 0, 1}; }

// Rotation by `angle` about a unit axis.
swQuat aboutAxis(float x, float y, float z, float angle) {
    const float s = std::sin(0.5f * angle);
    return swQuat{x * s, y * s, z * s, std::cos(0.5f * angle)};
}

// Conjugate rotation of v by q (into the collider's frame).
void rotateInverse(const swQuat& q, const double v[3], double out[3]) {
    const double x = -q.x, y = -q.y, z = -q.z, w = q.w;
    const double t[3] = {2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])};
    out[0] = v[0] + w * t[0] + (y * t[2] - z * t[1]);
    out[1] = v[1] + w * t[1] + (z * t[0] - x * t[2]);
    out[2] = v[2] + w * t[2] + (x * t[1] - y * t[0]);
}

// Signed distance of point p from the collider's surface (negative inside), in double, written
// here from the header's definitions of the shapes, not from the library's code.
double signedDistance(const swColliderDef& c, const float p[3]) {
    const double d[3] = {double(p[0]) - c.position.x, double(p[1]) - c.position.y, double(p[2]) - c.position.z};
    double l[3];
    rotateInverse(c.rotation, d, l);
    switch (c.shape) {
        case SW_SHAPE_PLANE: return l[1];
        case SW_SHAPE_SPHERE: return std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) - c.radius;
        case SW_SHAPE_CAPSULE: {
            const double y = std::fmax(-c.halfHeight, std::fmin(double(c.halfHeight), l[1]));
            const double q[3] = {l[0], l[1] - y, l[2]};
            return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]) - c.radius;
        }
        default: {
            const double h[3] = {c.halfExtents.x, c.halfExtents.y, c.halfExtents.z};
            double outside = 0, inside = -1e30;
            for (int a = 0; a < 3; ++a) {
                const double q = std::fabs(l[a]) - h[a];
                outside += q > 0 ? q * q : 0;
                inside = std::fmax(inside, q);
            }
            return inside > 0 ? std::sqrt(outside) : inside;
        }
    }
}

swColliderDef getDef(swColliderId id) {
    swColliderDef def{};
    def.structSize = sizeof def;
    EXPECT_EQ(swCollider_GetDef(id, &def), SW_OK) << swGetLastError();
    return def;
}

// After each step: how many particle centres are inside the collider (distance < 0), and the
// smallest distance any centre had, over the whole run.
struct Inside {
    int worst = 0;      // the most centres inside after one step
    int steps = 0;      // steps that ended with a centre inside
    double nearest = 1e30;
};

void count(swWorldId world, swColliderId collider, Inside& tally) {
    const swColliderDef def = getDef(collider);
    int inside = 0;
    for (const Particle& p : readParticles(world)) {
        const double d = signedDistance(def, p.x);
        tally.nearest = std::fmin(tally.nearest, d);
        inside += d < 0.0;
    }
    tally.worst = std::max(tally.worst, inside);
    tally.steps += inside > 0;
}

class Colliders : public BackendTest<swBackend> {};

// ---------------------------------------------------------------- kinematic sweeps

swColliderDef shapeDef(swShape shape) {
    swColliderDef c = swDefaultColliderDef();
    c.shape = shape;
    c.rotation = identity();
    c.kinematic = 1;
    switch (shape) {
        case SW_SHAPE_BOX:  // the box: 6 cm along the sweep, 16 cm tall, 40 cm across
            c.halfExtents = vec3(0.03f, 0.08f, 0.2f);
            c.position = vec3(0.08f, 0.10f, 0.5f);
            break;
        case SW_SHAPE_SPHERE:
            c.radius = 0.06f;
            c.position = vec3(0.05f, 0.07f, 0.5f);
            break;
        case SW_SHAPE_CAPSULE:  // lying across the sweep (local y along z)
            c.radius = 0.04f;
            c.halfHeight = 0.12f;
            c.rotation = aboutAxis(1, 0, 0, 1.5707963f);
            c.position = vec3(0.07f, 0.06f, 0.5f);
            break;
        default:  // a wall: the solid is x < position.x (normal +x)
            c.rotation = aboutAxis(0, 0, 1, -1.5707963f);
            c.position = vec3(0.12f, 0.0f, 0.5f);
            break;
    }
    return c;
}

// A bed 10 cm deep, 60 cm along the sweep, 30 cm across (2250 grains), or a pool of water 5 cm
// deep (3000 particles); the collider sweeps along +x at `speed` for `distance`, checked after
// every step of 1/240 s (1/960 s at 20 m/s, about the same distance per check).
Inside sweep(swBackend backend, swShape shape, float speed, bool water, float distance, swVec3* meanForce) {
    World w(defaultWorld(backend));
    EXPECT_EQ(swWorld_IsValid(w.id()), 1) << swGetLastError();
    swBoxDef bed = water ? boxDef(vec3(0.15f, 0.0f, 0.35f), vec3(0.35f, 0.05f, 0.65f))
                         : boxDef(vec3(0.15f, 0.0f, 0.35f), vec3(0.75f, 0.1f, 0.65f));
    uint32_t added = 0;
    EXPECT_EQ(water ? swWorld_AddWaterBox(w.id(), &bed, &added) : swWorld_AddSandBox(w.id(), &bed, &added), SW_OK)
        << swGetLastError();
    EXPECT_EQ(added, water ? 3000u : 2250u);
    EXPECT_EQ(swWorld_Step(w.id(), 0.02f, 0), SW_OK) << swGetLastError();  // settle a little
    swColliderDef c = shapeDef(shape);
    c.linearVelocity = vec3(speed, 0, 0);
    swColliderId id{};
    EXPECT_EQ(swWorld_CreateCollider(w.id(), &c, &id), SW_OK) << swGetLastError();
    const float dt = speed > 10.0f ? 1.0f / 960.0f : 1.0f / 240.0f;
    const int steps = int(std::ceil(distance / speed / dt));
    Inside tally;
    double fx = 0, fy = 0, fz = 0;
    for (int s = 0; s < steps; ++s) {
        EXPECT_EQ(swWorld_Step(w.id(), dt, 0), SW_OK) << swGetLastError();
        count(w.id(), id, tally);
        swVec3 f{};
        EXPECT_EQ(swCollider_GetForce(id, &f, nullptr), SW_OK);
        fx += f.x / steps;
        fy += f.y / steps;
        fz += f.z / steps;
    }
    if (meanForce) *meanForce = vec3(float(fx), float(fy), float(fz));
    std::printf("[ sweep    ] %s shape %d at %g m/s through %s: %d steps, at most %d centres inside after a "
                "step (%d steps with any), nearest %.2f R, mean force (%.1f, %.1f, %.1f) N\n",
                backendName(backend), int(shape), double(speed), water ? "water" : "sand", steps, tally.worst,
                tally.steps, tally.nearest / kR, fx, fy, fz);
    return tally;
}

TEST_P(Colliders, KinematicBoxSweptAt5MetresPerSecondThroughSandLeavesNoGrainInside) {
    swVec3 force{};
    const Inside t = sweep(backend(), SW_SHAPE_BOX, 5.0f, false, 0.66f, &force);
    EXPECT_EQ(t.worst, 0) << "grain centres inside the box after a step";
    EXPECT_LT(force.x, -1.0f) << "the sand pushes back against the box's motion";
}

TEST_P(Colliders, KinematicBoxSweptAt20MetresPerSecondThroughSandLeavesNoGrainInside) {
    const Inside t = sweep(backend(), SW_SHAPE_BOX, 20.0f, false, 0.66f, nullptr);
    EXPECT_EQ(t.worst, 0) << "grain centres inside the box after a step";
}

TEST_P(Colliders, EveryShapeSweptAt20MetresPerSecondLeavesNoSandOrWaterInside) {
    for (swShape shape : {SW_SHAPE_SPHERE, SW_SHAPE_CAPSULE, SW_SHAPE_PLANE}) {
        const Inside t = sweep(backend(), shape, 20.0f, false, shape == SW_SHAPE_PLANE ? 0.4f : 0.6f, nullptr);
        EXPECT_EQ(t.worst, 0) << "grain centres inside shape " << shape;
    }
    const Inside t = sweep(backend(), SW_SHAPE_BOX, 20.0f, true, 0.4f, nullptr);
    EXPECT_EQ(t.worst, 0) << "water inside the box";
}

// ---------------------------------------------------------------- thrown at static colliders

// A block of 6 x 6 x 6 grains (or 8 x 8 x 8 water particles) thrown at 20 m/s along +x at a
// static collider of each shape standing 20 cm ahead (it flies at max_speed, 5 m/s); 1/12 s, checked after every 1/240 s.
TEST_P(Colliders, SandAndWaterThrownAt20MetresPerSecondStayOutOfStaticColliders) {
    for (bool water : {false, true}) {
        for (swShape shape : {SW_SHAPE_BOX, SW_SHAPE_PLANE, SW_SHAPE_SPHERE, SW_SHAPE_CAPSULE}) {
            World w(defaultWorld(backend()));
            ASSERT_TRUE(w.valid()) << swGetLastError();
            swColliderDef c = swDefaultColliderDef();
            c.shape = shape;
            c.rotation = identity();
            c.position = vec3(0.55f, 0.25f, 0.5f);
            c.halfExtents = vec3(0.03f, 0.15f, 0.15f);
            c.radius = 0.08f;
            c.halfHeight = 0.1f;
            if (shape == SW_SHAPE_PLANE) c.rotation = aboutAxis(0, 0, 1, 1.5707963f);  // normal -x: solid x > 0.55
            swColliderId id{};
            SW_ASSERT_OK(swWorld_CreateCollider(w.id(), &c, &id));
            const swBoxDef block = water ? boxDef(vec3(0.2f, 0.21f, 0.46f), vec3(0.28f, 0.29f, 0.54f), 0.0f, vec3(20, 0, 0))
                                         : boxDef(vec3(0.2f, 0.19f, 0.44f), vec3(0.32f, 0.31f, 0.56f), 0.0f, vec3(20, 0, 0));
            SW_ASSERT_OK(water ? swWorld_AddWaterBox(w.id(), &block, nullptr) : swWorld_AddSandBox(w.id(), &block, nullptr));
            Inside tally;
            float maxX = 0;
            for (int s = 0; s < 20; ++s) {
                SW_ASSERT_OK(swWorld_Step(w.id(), 1.0f / 240.0f, 0));
                count(w.id(), id, tally);
                for (const Particle& p : readParticles(w.id())) maxX = std::max(maxX, p.x[0]);
            }
            std::printf("[ thrown   ] %s %s at shape %d: at most %d inside, nearest %.2f R, furthest x %.3f\n",
                        backendName(backend()), water ? "water" : "sand", int(shape), tally.worst, tally.nearest / kR,
                        double(maxX));
            EXPECT_EQ(tally.worst, 0) << (water ? "water" : "sand") << " inside shape " << shape;
            EXPECT_GT(maxX, 0.45f) << "the block reached the collider";
        }
    }
}

// ---------------------------------------------------------------- force and torque

// 300 grains resting on a static box, the only floor under them (the domain floor is 30 cm
// below): the box reports their weight, pointing down, and the torque of that weight about its
// centre. The block stands off the centre along x so the torque is not zero. The block is dry sand
// in the default packing, so it slumps a little: the box reaches 12 cm past its edges (with 7 cm,
// one grain of 300 rolled off once the rolling friction was 0.30). Measured
// after a second, when it has come to rest (0.4 s after it was laid, it was still slumping: the
// mean force over the last step read 1.4% above its weight and the torque 12% off).
TEST_P(Colliders, SandRestingOnABoxReportsItsWeightAndTorque) {
    World w(defaultWorld(backend()));
    ASSERT_TRUE(w.valid()) << swGetLastError();
    swColliderDef c = swDefaultColliderDef();
    c.shape = SW_SHAPE_BOX;
    c.rotation = identity();
    c.position = vec3(0.5f, 0.3f, 0.5f);
    c.halfExtents = vec3(0.25f, 0.02f, 0.25f);
    swColliderId id{};
    SW_ASSERT_OK(swWorld_CreateCollider(w.id(), &c, &id));
    swVec3 f{1, 1, 1}, t{1, 1, 1};
    SW_ASSERT_OK(swCollider_GetForce(id, &f, &t));
    EXPECT_TRUE(f.x == 0 && f.y == 0 && f.z == 0 && t.x == 0 && t.y == 0 && t.z == 0) << "zero before any step";
    const swBoxDef block = boxDef(vec3(0.43f, 0.325f, 0.4f), vec3(0.63f, 0.385f, 0.6f));
    uint32_t n = 0;
    SW_ASSERT_OK(swWorld_AddSandBox(w.id(), &block, &n));
    ASSERT_EQ(n, 300u);
    for (int s = 0; s < 60; ++s) SW_ASSERT_OK(swWorld_Step(w.id(), 1.0f / 60.0f, 0));
    SW_ASSERT_OK(swCollider_GetForce(id, &f, &t));
    const float m = info(w.id()).grainMass, g = 9.81f;
    // The grains on the box (all of them, unless some slid off), and their weight's torque about
    // the box's centre: sum of (x - c) x (0, -m g, 0).
    int onBox = 0;
    double tx = 0, tz = 0;
    for (const Particle& p : readParticles(w.id())) {
        if (p.x[1] < 0.3f) continue;
        ++onBox;
        tx += (p.x[2] - 0.5) * m * g;   // (dz W, 0, -dx W)
        tz += -(p.x[0] - 0.5) * m * g;
    }
    const double weight = onBox * m * g;
    std::printf("[ weight   ] %s: %d of %u grains on the box, weight %.4f N; force (%.4f, %.4f, %.4f) N; torque "
                "(%.5f, %.5f, %.5f) N m, expected (%.5f, 0, %.5f)\n",
                backendName(backend()), onBox, n, weight, f.x, f.y, f.z, t.x, t.y, t.z, tx, tz);
    EXPECT_EQ(onBox, int(n)) << "the block stays on the box";
    EXPECT_NEAR(f.y, -weight, 0.05 * weight) << "the box carries the sand's weight";
    EXPECT_NEAR(f.x, 0.0, 0.05 * weight);
    EXPECT_NEAR(f.z, 0.0, 0.05 * weight);
    const double lever = 0.03 * weight;  // the block's centre stands 3 cm off the box's
    EXPECT_NEAR(t.z, tz, 0.1 * lever) << "the weight's torque about the box's centre";
    EXPECT_NEAR(t.x, tx, 0.1 * lever);
    EXPECT_NEAR(t.y, 0.0, 0.1 * lever);
}

INSTANTIATE_TEST_SUITE_P(Backends, Colliders, testBackends(), ParamName());

}  // namespace
