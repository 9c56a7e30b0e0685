// Helpers shared by the physics tests: a world that destroys itself, and particle state read back
// through the C API's mapped buffers.
#pragma once

#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

namespace swtest {

// Fails the current test with the library's message when a call does not return SW_OK.
#define SW_ASSERT_OK(call)                                                                     \
    do {                                                                                       \
        const swResult sw_result_ = (call);                                                    \
        ASSERT_EQ(sw_result_, SW_OK) << #call << ": " << swResultName(sw_result_) << ": "      \
                                     << swGetLastError();                                      \
    } while (0)

// The base radius every scene uses: the library's reference scale, h = 2R = 0.02 m.
constexpr float kR = 0.01f;

inline swVec3 vec3(float x, float y, float z) { return swVec3{x, y, z}; }

// A world def on `backend` with what a user gets: swDefaultWorldDef (the default model, automatic
// substeps when stepped with substeps = 0) and the default parameters for R = kR. Tests override
// what they need, and each override says why (SPEC: a test that needs a special setting has a
// default-settings twin). threadCount applies to the cpu backend only; the gl backend ignores it.
inline swWorldDef worldDef(swBackend backend) {
    swWorldDef def = swDefaultWorldDef();
    def.backend = backend;
    def.particleRadius = kR;
    def.params = swDefaultModelParams(kR);
    def.threadCount = 2;
    def.maxParticles = 20000;
    def.seed = 1;
    return def;
}

// ---------------------------------------------------------------------------------------------
// Backends. Every suite that steps a world runs on each backend in testBackends(), as Warp runs
// its tests over devices: a suite derives from BackendTest<swBackend> (or BackendTest<BackendModel>
// where it also runs over both models), makes its worlds from worldDef(backend()) and is
// instantiated with
//     INSTANTIATE_TEST_SUITE_P(Backends, Suite, testBackends(), ParamName());
// Test names end in /cpu, /gl (or /cpu_paper, /gl_static_model, ...); label_backends.cmake gives
// each its backend's ctest label (`ctest -L gl`). To add a backend: add it to testBackends(),
// comparedBackends() and backendName() here, and to the list in label_backends.cmake.
//
// A backend that cannot be created here (SW_ERROR_BACKEND_UNAVAILABLE: not built, no GL context)
// makes its tests skip with the library's message; SANDWATER_GL_REQUIRED=1 makes that a failure for
// gl (CI sets it: it installs llvmpipe). The cpu backend, the reference, is always required.
// SANDWATER_TEST_BACKENDS=cpu (a comma list) skips the backends it does not name.

inline auto testBackends() { return ::testing::Values(SW_BACKEND_CPU, SW_BACKEND_GL); }
// The backends that backend_agreement_test compares with cpu, the reference: all the others.
inline auto comparedBackends() { return ::testing::Values(SW_BACKEND_GL); }

inline const char* backendName(swBackend b) {
    switch (b) {
        case SW_BACKEND_CPU: return "cpu";
        case SW_BACKEND_GL: return "gl";
        default: return "unknown";
    }
}

inline const char* modelName(swModel m) { return m == SW_MODEL_PAPER ? "paper" : "static_model"; }

// A backend and a granular model, for suites that run over both.
using BackendModel = std::tuple<swBackend, swModel>;

inline auto testBackendsAndModels() {
    return ::testing::Combine(testBackends(), ::testing::Values(SW_MODEL_PAPER, SW_MODEL_STATIC));
}

inline swBackend backendOf(swBackend b) { return b; }
inline swBackend backendOf(const BackendModel& p) { return std::get<0>(p); }
inline std::string paramName(swBackend b) { return backendName(b); }
inline std::string paramName(const BackendModel& p) {
    return std::string(backendName(std::get<0>(p))) + "_" + modelName(std::get<1>(p));
}

// Test-name suffixes: "cpu", "gl", "cpu_paper", "gl_static_model".
struct ParamName {
    template <class P>
    std::string operator()(const ::testing::TestParamInfo<P>& info) const {
        return paramName(info.param);
    }
};

inline bool envIs(const char* name, const char* value) {
    const char* v = std::getenv(name);
    return v && std::strcmp(v, value) == 0;
}

// SANDWATER_TEST_BACKENDS unset or empty: every backend; else only those it names.
inline bool backendSelected(swBackend b) {
    const char* v = std::getenv("SANDWATER_TEST_BACKENDS");
    if (!v || !*v) return true;
    const std::string list = std::string(",") + v + ",", name = std::string(",") + backendName(b) + ",";
    return list.find(name) != std::string::npos;
}

// cpu always; gl where SANDWATER_GL_REQUIRED=1.
inline bool backendRequired(swBackend b) {
    return b == SW_BACKEND_CPU || (b == SW_BACKEND_GL && envIs("SANDWATER_GL_REQUIRED", "1"));
}

// Empty if a world can be made on the backend, else the library's message. Only
// SW_ERROR_BACKEND_UNAVAILABLE counts as "not here": any other error is left for the test to hit.
inline std::string backendUnavailable(swBackend b) {
    static std::string cached[8];
    static bool probed[8] = {};
    const size_t slot = size_t(b) < 8 ? size_t(b) : 7;
    if (!probed[slot]) {
        swWorldDef def = worldDef(b);
        def.maxParticles = 16;
        swWorldId id{};
        const swResult r = swCreateWorld(&def, &id);
        if (r == SW_ERROR_BACKEND_UNAVAILABLE) cached[slot] = swGetLastError();
        if (swWorld_IsValid(id)) swDestroyWorld(id);
        probed[slot] = true;
    }
    return cached[slot];
}

// Skips (or, where the backend is required, fails) the current test when `backend` cannot run.
// A macro because GTEST_SKIP and FAIL return from the function they are written in.
#define SW_REQUIRE_BACKEND(backend)                                                                  \
    do {                                                                                             \
        const swBackend sw_backend_ = (backend);                                                     \
        if (!::swtest::backendSelected(sw_backend_))                                                 \
            GTEST_SKIP() << "SANDWATER_TEST_BACKENDS leaves out " << ::swtest::backendName(sw_backend_); \
        const std::string sw_why_ = ::swtest::backendUnavailable(sw_backend_);                       \
        if (!sw_why_.empty()) {                                                                      \
            if (::swtest::backendRequired(sw_backend_))                                              \
                FAIL() << "the " << ::swtest::backendName(sw_backend_)                               \
                       << " backend is required here (cpu always, gl with SANDWATER_GL_REQUIRED=1) "  \
                          "but unavailable: "                                                        \
                       << sw_why_;                                                                   \
            GTEST_SKIP() << "the " << ::swtest::backendName(sw_backend_)                             \
                         << " backend is unavailable: " << sw_why_;                                  \
        }                                                                                            \
    } while (0)

// The fixture of a backend-parameterised suite: skips or fails in SetUp as SW_REQUIRE_BACKEND says.
template <class Param = swBackend>
class BackendTest : public ::testing::TestWithParam<Param> {
protected:
    void SetUp() override { SW_REQUIRE_BACKEND(backend()); }
    swBackend backend() const { return backendOf(this->GetParam()); }
};

// Owns a world for the duration of a test.
class World {
public:
    World() = default;
    explicit World(const swWorldDef& def) { create(def); }
    ~World() {
        if (swWorld_IsValid(id_)) swDestroyWorld(id_);
    }
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // Returns the result so that the caller can ASSERT on it.
    swResult create(const swWorldDef& def) { return swCreateWorld(&def, &id_); }
    swWorldId id() const { return id_; }
    bool valid() const { return swWorld_IsValid(id_) != 0; }

private:
    swWorldId id_{};
};

// One particle as read back from the mapped buffers.
struct Particle {
    uint32_t id = 0;
    uint8_t phase = 0;
    float x[3] = {0, 0, 0};
    float v[3] = {0, 0, 0};
    float wetness = 0;
    float radius = 0;
};

// Copies count elements of a mapped buffer (any stride) into bytes, `elementBytes` per element.
inline bool readBuffer(swWorldId world, swBufferType type, size_t elementBytes, std::vector<uint8_t>& out,
                       uint32_t& count, std::string& error) {
    swBufferView view{};
    const swResult r = swWorld_MapBuffer(world, type, &view);
    if (r != SW_OK) {
        error = std::string("map buffer ") + std::to_string(int(type)) + ": " + swResultName(r) + ": " +
                swGetLastError();
        return false;
    }
    count = view.count;
    out.resize(size_t(view.count) * elementBytes);
    const uint8_t* src = static_cast<const uint8_t*>(view.data);
    for (uint32_t i = 0; i < view.count; ++i)
        std::memcpy(out.data() + size_t(i) * elementBytes, src + size_t(i) * view.stride, elementBytes);
    swWorld_UnmapBuffer(world, type);
    return true;
}

// Every particle, in the order the world holds them (that order changes between steps).
inline std::vector<Particle> readParticles(swWorldId world) {
    std::vector<Particle> out;
    std::vector<uint8_t> pos, vel, wet, rad, phase, ids;
    uint32_t n[6] = {};
    std::string error;
    const bool ok = readBuffer(world, SW_BUFFER_POSITIONS, 12, pos, n[0], error) &&
                    readBuffer(world, SW_BUFFER_VELOCITIES, 12, vel, n[1], error) &&
                    readBuffer(world, SW_BUFFER_WETNESS, 4, wet, n[2], error) &&
                    readBuffer(world, SW_BUFFER_RADIUS, 4, rad, n[3], error) &&
                    readBuffer(world, SW_BUFFER_PHASE, 1, phase, n[4], error) &&
                    readBuffer(world, SW_BUFFER_IDS, 4, ids, n[5], error);
    EXPECT_TRUE(ok) << error;
    if (!ok) return out;
    for (int b = 1; b < 6; ++b) EXPECT_EQ(n[b], n[0]) << "buffer " << b + 1 << " has another count";
    out.resize(n[0]);
    for (uint32_t i = 0; i < n[0]; ++i) {
        Particle& p = out[i];
        std::memcpy(p.x, pos.data() + 12 * i, 12);
        std::memcpy(p.v, vel.data() + 12 * i, 12);
        std::memcpy(&p.wetness, wet.data() + 4 * i, 4);
        std::memcpy(&p.radius, rad.data() + 4 * i, 4);
        p.phase = phase[i];
        std::memcpy(&p.id, ids.data() + 4 * i, 4);
    }
    return out;
}

// The particle with a given stable id (fails the test if it is gone).
inline Particle findById(const std::vector<Particle>& ps, uint32_t id) {
    for (const Particle& p : ps)
        if (p.id == id) return p;
    ADD_FAILURE() << "no particle with id " << id;
    return Particle{};
}

// A free flight's momentum record (the momentum tests of water and of sand): steps `frames` frames
// of dt from the particles `first` (each of mass `mass`) and keeps the worst drift of the total
// momentum, as a fraction of sum m|v| at the start, and how much the velocities changed on average
// (m/s), which shows that the particles met at all.
struct MomentumRecord {
    double worstDrift = 0.0;
    double meanVelocityChange = 0.0;
    std::vector<Particle> last;
};
inline MomentumRecord recordMomentum(swWorldId world, const std::vector<Particle>& first, double mass, int frames,
                                     float dt) {
    auto total = [&](const std::vector<Particle>& ps, double out[3]) {
        out[0] = out[1] = out[2] = 0.0;
        for (const Particle& p : ps)
            for (int k = 0; k < 3; ++k) out[k] += mass * p.v[k];
    };
    double p0[3], scale = 0.0;
    total(first, p0);
    for (const Particle& p : first)
        scale += mass * std::sqrt(double(p.v[0]) * p.v[0] + double(p.v[1]) * p.v[1] + double(p.v[2]) * p.v[2]);
    MomentumRecord r;
    for (int f = 0; f < frames; ++f) {
        EXPECT_EQ(swWorld_Step(world, dt, 0), SW_OK) << swGetLastError();
        r.last = readParticles(world);
        EXPECT_EQ(r.last.size(), first.size());
        double p[3];
        total(r.last, p);
        const double dp = std::sqrt((p[0] - p0[0]) * (p[0] - p0[0]) + (p[1] - p0[1]) * (p[1] - p0[1]) +
                                    (p[2] - p0[2]) * (p[2] - p0[2]));
        r.worstDrift = std::max(r.worstDrift, dp / scale);
    }
    for (const Particle& p : r.last) {
        const Particle before = findById(first, p.id);
        const double d[3] = {p.v[0] - before.v[0], p.v[1] - before.v[1], p.v[2] - before.v[2]};
        r.meanVelocityChange += std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / double(r.last.size());
    }
    return r;
}

inline swStats stats(swWorldId world) {
    swStats s{};
    s.structSize = sizeof(swStats);
    const swResult r = swWorld_GetStats(world, &s);
    EXPECT_EQ(r, SW_OK) << swGetLastError();
    return s;
}

inline swWorldInfo info(swWorldId world) {
    swWorldInfo i{};
    i.structSize = sizeof(swWorldInfo);
    const swResult r = swWorld_GetInfo(world, &i);
    EXPECT_EQ(r, SW_OK) << swGetLastError();
    return i;
}

// A box as swDefaultBoxDef makes it: the default random packing for sand (and water) unless a test
// asks for SW_PACKING_LATTICE, saying why (a closed form that needs each grain's neighbours known).
inline swBoxDef boxDef(swVec3 lo, swVec3 hi, float wetness = 0.0f, swVec3 velocity = swVec3{0, 0, 0},
                       swPacking packing = SW_PACKING_RANDOM) {
    swBoxDef b = swDefaultBoxDef();
    b.lo = lo;
    b.hi = hi;
    b.wetness = wetness;
    b.velocity = velocity;
    b.packing = packing;
    return b;
}

}  // namespace swtest
