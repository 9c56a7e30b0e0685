// What the plain C++ programs of tests/capi share (they are not gtest: out_of_memory_test.cpp must
// not allocate between arming a failure and the call): a CHECK that counts and prints, a vector
// maker and the stats of a world. Each program ends with "N checks, M failed", which ctest matches.
#pragma once

#include <sandwater/sandwater.h>

#include <cstdio>

namespace swcheck {

inline int gChecks = 0, gFailed = 0;

inline swVec3 v3(float x, float y, float z) { return swVec3{x, y, z}; }

inline swStats statsOf(swWorldId w) {
    swStats s{};
    s.structSize = sizeof s;
    swWorld_GetStats(w, &s);
    return s;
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
