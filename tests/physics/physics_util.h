// Helpers shared by the physics tests: a world that destroys itself, and particle state read back
// through the C API's mapped buffers.
#pragma once

#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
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

// A cpu-backend world def with the library's defaults; tests override what they need.
inline swWorldDef cpuWorldDef() {
    swWorldDef def = swDefaultWorldDef();
    def.backend = SW_BACKEND_CPU;
    def.model = SW_MODEL_PAPER;
    def.particleRadius = kR;
    def.params = swDefaultModelParams(kR);
    def.threadCount = 2;
    def.maxParticles = 20000;
    def.seed = 1;
    return def;
}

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

inline swBoxDef boxDef(swVec3 lo, swVec3 hi, float wetness = 0.0f, swVec3 velocity = swVec3{0, 0, 0}) {
    swBoxDef b = swDefaultBoxDef();
    b.lo = lo;
    b.hi = hi;
    b.wetness = wetness;
    b.velocity = velocity;
    return b;
}

}  // namespace swtest
