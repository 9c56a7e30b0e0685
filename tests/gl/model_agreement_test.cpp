// The model is one source (plugin/model): the same .glsl text compiled as C++ for the cpu backend
// and as GLSL for the gl backend. This test runs every formula of it on both sides on the same
// 4096 random cases (probe.glsl, through model::Physics in C++ and probe.comp on the GPU) and
// compares: integer results (water units, the transfer's shares and their 64-bit arithmetic, roles,
// cells) must be equal; float results equal within float rounding (the GLSL compiler may fuse
// multiply-adds and add a dot product in another order). It fails if the two sides of the shim
// (shim.h and the GLSL built-ins, or units.glsl's #ifdef branches) mean different things, or if a
// formula stops being shared.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "backends/gl/gl_compute.h"
#include "backends/gl/shaders/bindings.h"
#include "core/sph_kernels.h"
#include "gl_test_util.h"
#include "model/model.h"
#include "sandwater_model_probe.h"

namespace sw::model {
#include "model/probe_types.glsl"
struct Probe : Physics {
#include "model/probe.glsl"
};
}  // namespace sw::model

namespace sw::gl::test {
namespace {

using model::ProbeIn;
using model::ProbeOut;

// The substep's constants of a default world (R = 1 cm, static model, the 1 m box): the derived
// values (masses, grain volume, grid) are the library's own, from a cpu world's swWorldInfo, not
// recomputed here; only the kernel coefficients come from the same SphKernels the core uses.
model::Uniforms defaultUniforms() {
    swWorldDef def = swDefaultWorldDef();
    def.backend = SW_BACKEND_CPU;
    def.model = SW_MODEL_STATIC;
    def.maxParticles = 16;
    swWorldId world{};
    swWorldInfo info{};
    info.structSize = sizeof info;
    if (swCreateWorld(&def, &world) != SW_OK || swWorld_GetInfo(world, &info) != SW_OK) {
        ADD_FAILURE() << "no cpu world: " << swGetLastError();
        return model::Uniforms{};
    }
    swDestroyWorld(world);
    model::Uniforms u{};
    model::copyParams(u, def.params);
    const SphKernels k(info.h);
    u.gravity = model::vec4(info.gravity.x, info.gravity.y, info.gravity.z, 0.0f);
    u.domainMin = model::vec4(info.domainMin.x, info.domainMin.y, info.domainMin.z, 0.0f);
    u.domainMax = model::vec4(info.domainMax.x, info.domainMax.y, info.domainMax.z, 0.0f);
    u.gridDims = model::uvec4(info.gridCells[0], info.gridCells[1], info.gridCells[2], 0);
    u.R = info.particleRadius;
    u.h = k.h;
    u.h2 = k.h2;
    u.dt = 1.25e-4f;
    u.cellSize = (info.domainMax.x - info.domainMin.x) / float(info.gridCells[0]);  // near enough for a probe
    u.grainVolume = info.grainVolume;
    u.grainMass = info.grainMass;
    u.fluidMass = info.fluidMass;
    u.fluidRadius = 0.5f * info.particleRadius;
    u.poly6Coef = k.poly6Coef;
    u.spikyGradCoef = k.spikyGradCoef;
    u.viscLapCoef = k.viscLapCoef;
    u.model = info.model;
    return u;
}

// Cases at the scale of a scene of R = 1 cm: distances up to 2.6 cm, speeds up to 2 m/s,
// wetness up to 1, densities near rho0, every collider shape, turned and moving.
std::vector<ProbeIn> randomCases(uint32_t count) {
    std::mt19937 rng(20261217);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), pos(0.0f, 1.0f);
    std::uniform_int_distribution<uint32_t> bits;
    auto v4 = [&](float scale, float w) { return model::vec4(scale * unit(rng), scale * unit(rng), scale * unit(rng), w); };
    std::vector<ProbeIn> cases(count);
    for (uint32_t i = 0; i < count; ++i) {
        ProbeIn& c = cases[i];
        c.v[0] = v4(0.015f, pos(rng) < 0.3f ? 0.0f : pos(rng));  // d, w_i
        c.v[1] = v4(2.0f, pos(rng) < 0.3f ? 0.0f : pos(rng));    // v_a, w_j
        c.v[2] = v4(2.0f, 0.016f + 0.006f * pos(rng));             // v_b, r_i + r_j
        c.v[3] = model::vec4(0.01f * pos(rng), 0.01f, 2000.0f * pos(rng), 1e-6f * (1.0f + pos(rng)));  // wall dist, r, p_f, V_f
        c.v[4] = model::vec4(900.0f + 200.0f * pos(rng), 3000.0f * pos(rng), 900.0f + 200.0f * pos(rng),
                             3000.0f * pos(rng));  // rho_i, p_i, rho_j, p_j
        c.v[5] = v4(0.05f, 0.002f * pos(rng));      // a force, an overlap
        c.v[6] = v4(0.001f, 0.01f * pos(rng));      // a spring, r_j (0: a wall)
        c.v[7] = v4(0.01f, 0.0f);                   // a rolling spring; a point near the collider
        c.u = model::uvec4(bits(rng) % 2, bits(rng), bits(rng) % (1u << 24), 1u + bits(rng) % (1u << 28));
        model::Collider& k = c.col;
        const float shape = float(1 + i % 4);  // plane, box, sphere, capsule
        const model::vec3 axis(unit(rng), unit(rng), unit(rng));
        const float angle = 3.0f * pos(rng), s = std::sin(0.5f * angle) / std::max(1e-6f, model::length(axis));
        k.position = model::vec4(0.5f + 0.05f * unit(rng), 0.5f + 0.05f * unit(rng), 0.5f + 0.05f * unit(rng), shape);
        k.rotation = model::vec4(axis.x * s, axis.y * s, axis.z * s, std::cos(0.5f * angle));
        k.halfExtents = model::vec4(0.02f + 0.05f * pos(rng), 0.02f + 0.05f * pos(rng), 0.02f + 0.05f * pos(rng),
                                    0.02f + 0.05f * pos(rng));
        k.linearVelocity = v4(1.0f, 0.05f * pos(rng));
        k.angularVelocity = v4(10.0f, 0.0f);
        if (i % 32 == 31) c.v[0] = model::vec4(0.0f, 0.0f, 0.0f, c.v[0].w);  // two particles at one point
    }
    return cases;
}

class ModelAgreementTest : public GlTest {};

TEST_F(ModelAgreementTest, EveryFormulaGivesTheSameOnTheCpuAndInTheShader) {
    const model::Uniforms u = defaultUniforms();
    const uint32_t n = 4096;
    const std::vector<ProbeIn> cases = randomCases(n);
    std::vector<ProbeOut> cpu(n);
    for (uint32_t i = 0; i < n; ++i) cpu[i] = model::Probe{{u}}.probe(cases[i]);

    ComputeProgram program;
    std::string error;
    const std::string source = model::withGlslPrelude(model_probe::shaders::probe, SW_UBO_CONSTANTS);
    ASSERT_TRUE(program.build(gl(), "probe", source.c_str(), &error)) << error;
    GlBuffer ubo, in, out;
    ubo.allocate(gl(), sizeof u, &u);
    in.allocate(gl(), n * sizeof(ProbeIn), cases.data());
    out.allocate(gl(), n * sizeof(ProbeOut));
    gl().BindBufferBase(GL_UNIFORM_BUFFER, SW_UBO_CONSTANTS, ubo.id());
    gl().BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in.id());
    gl().BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, out.id());
    gl().UseProgram(program.id());
    gl().Uniform1ui(program.uniform("uCount"), n);
    gl().DispatchCompute((n + 63) / 64, 1, 1);
    gl().MemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<ProbeOut> gpu(n);
    out.download(0, n * sizeof(ProbeOut), gpu.data());

    // Floats: within 1e-4 of the largest magnitude that output takes over all cases (a cancellation
    // can leave a small result carrying the rounding of large terms), and at most 1% of cases more
    // than 1e-5 apart relative to their own size, where a branch near a threshold may go the
    // other way. Integers: exactly.
    constexpr int kFloats = int(sizeof(ProbeOut::o) / sizeof(model::vec4)) * 4;
    std::vector<float> scale(kFloats, 0.0f);
    for (const ProbeOut& o : cpu)
        for (int k = 0; k < kFloats; ++k) scale[k] = std::max(scale[k], std::fabs((&o.o[0].x)[k]));
    int floatMismatches = 0, intMismatches = 0, loose = 0;
    for (uint32_t i = 0; i < n; ++i) {
        for (int k = 0; k < kFloats; ++k) {
            const float a = (&cpu[i].o[0].x)[k], b = (&gpu[i].o[0].x)[k];
            ASSERT_TRUE(std::isfinite(a) && std::isfinite(b)) << "case " << i << " output " << k;
            const float diff = std::fabs(a - b);
            if (diff > 1e-5f * std::max(std::fabs(a), 1e-30f)) ++loose;
            if (diff > 1e-4f * scale[k]) {
                if (++floatMismatches <= 10)
                    ADD_FAILURE() << "case " << i << ", float output " << k << ": cpu " << a << ", gl " << b;
            }
        }
        for (int k = 0; k < 20; ++k) {
            const uint32_t a = (&cpu[i].u[0].x)[k], b = (&gpu[i].u[0].x)[k];
            if (a != b && ++intMismatches <= 10)
                ADD_FAILURE() << "case " << i << ", integer output " << k << ": cpu " << a << ", gl " << b;
        }
    }
    EXPECT_EQ(floatMismatches, 0);
    EXPECT_EQ(intMismatches, 0);
    EXPECT_LE(loose, int(n * kFloats / 100)) << "outputs more than 1e-5 apart, relative";
    // The cases reach the branches: overflowing receivers, sliding contacts, every shape.
    int divided = 0, capped = 0, pushedOut = 0, negativeLoads = 0;
    for (uint32_t i = 0; i < n; ++i) {
        divided += cpu[i].u[0].w != cases[i].u.z;
        capped += cpu[i].o[11].w != 0.0f;
        pushedOut += cpu[i].o[15].w != 0.0f;          // the projection took velocity into the wall
        negativeLoads += cpu[i].u[4].y >= 0x80000000u;  // a negative load, two's complement
    }
    EXPECT_GT(pushedOut, int(n / 10)) << "the projection's velocity branch was hardly exercised";
    EXPECT_LT(pushedOut, int(9 * n / 10)) << "the projection's velocity branch acted almost always";
    EXPECT_GT(negativeLoads, int(n / 10)) << "negative loads were hardly exercised";
    EXPECT_GT(divided, int(n / 4)) << "takenShare's division was hardly exercised";
    EXPECT_LT(divided, int(3 * n / 4)) << "takenShare's whole branch was hardly exercised";
    EXPECT_GT(capped, int(n / 10)) << "the speed cap was hardly exercised";
    // Two particles at one point part along a unit direction of their own, opposite for the other.
    for (uint32_t i = 0; i < n; ++i) {
        const model::vec3 a = model::coincidentDirection(cases[i].u.y, cases[i].u.z);
        const model::vec3 b = model::coincidentDirection(cases[i].u.z, cases[i].u.y);
        ASSERT_NEAR(model::length(a), 1.0f, 1e-6f) << "case " << i;
        if (cases[i].u.y != cases[i].u.z) {
            ASSERT_TRUE(a.x == -b.x && a.y == -b.y && a.z == -b.z) << "case " << i;
        }
        if (cases[i].v[0].x == 0.0f && cases[i].v[0].y == 0.0f && cases[i].v[0].z == 0.0f) {
            ASSERT_GT(model::length(xyz(cpu[i].o[0])), 0.0f) << "case " << i << ": coincident grains feel no force";
        }
    }
    EXPECT_LT(capped, int(9 * n / 10)) << "the speed cap acted almost always";
    // integrate's guard: NaN and infinity are not finite, the largest float is; a NaN load is 0.
    for (uint32_t i = 0; i < n; ++i) {
        const uint32_t kind = cases[i].u.y % 4u;
        ASSERT_EQ(cpu[i].u[5].x, kind <= 1u ? 0u : 1u) << "case " << i << ": isFinite3, kind " << kind;
        ASSERT_EQ(cpu[i].u[5].z, 0u) << "case " << i << ": a NaN load";
    }
    std::printf("[ model    ] %u cases, %d outputs more than 1e-5 apart (relative), %d divided shares, %d speed caps\n",
                n, loose, divided, capped);
}

}  // namespace
}  // namespace sw::gl::test
