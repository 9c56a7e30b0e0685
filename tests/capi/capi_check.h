// What the plain C++ programs of tests/capi share (they are not gtest: out_of_memory_test.cpp must
// not allocate between arming a failure and the call): a CHECK that counts and prints, a vector
// maker and the stats of a world. Each program ends with "N checks, M failed", which ctest matches.
#pragma once

#include <sandwater/sandwater.h>

#include <cstdint>
#include <cstdio>
#include <vector>

namespace swcheck {

inline int gChecks = 0, gFailed = 0;

inline swVec3 v3(float x, float y, float z) { return swVec3{x, y, z}; }

inline swStats statsOf(swWorldId w) {
    swStats s{};
    s.structSize = sizeof s;
    swWorld_GetStats(w, &s);
    return s;
}

// A kinematic box collider, 2 x 10 x 10 cm, at `position` moving at `velocity`; its id in *out
// (may be NULL).
inline swResult addMovingBox(swWorldId w, swVec3 position, swVec3 velocity, swColliderId* out) {
    swColliderDef c = swDefaultColliderDef();
    c.shape = SW_SHAPE_BOX;
    c.kinematic = 1;
    c.halfExtents = v3(0.01f, 0.05f, 0.05f);
    c.position = position;
    c.linearVelocity = velocity;
    return swWorld_CreateCollider(w, &c, out);
}

// A snapshot's header made to match its payload (plugin/core/snapshot.h: the payload's size at
// byte 16, its FNV-1a checksum at byte 24), as a hostile file would be. bytes holds at least 32.
inline void sealSnapshot(std::vector<uint8_t>& bytes) {
    const uint64_t payload = bytes.size() - 32;
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t i = 32; i < bytes.size(); ++i) {
        h ^= bytes[i];
        h *= 0x100000001b3ULL;
    }
    for (int k = 0; k < 8; ++k) {
        bytes[16 + k] = uint8_t(payload >> (8 * k));
        bytes[24 + k] = uint8_t(h >> (8 * k));
    }
}

inline int report() {
    std::printf("%d checks, %d failed\n", gChecks, gFailed);
    return gFailed ? 1 : 0;
}

}  // namespace swcheck

#define CHECK(cond, ...)                                                   \
    do {                                                                   \
        ++swcheck::gChecks;                                                \
        if (!(cond)) {                                                     \
            ++swcheck::gFailed;                                            \
            std::printf("FAILED %s:%d: %s: ", __FILE__, __LINE__, #cond);  \
            std::printf(__VA_ARGS__);                                      \
            std::printf("\n");                                             \
        }                                                                  \
    } while (0)
