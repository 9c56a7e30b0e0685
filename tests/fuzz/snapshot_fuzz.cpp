// A libFuzzer harness over the snapshot loader (swLoadWorldFromMemory): any bytes are refused with
// SW_ERROR_INVALID_SNAPSHOT (and no world) or load a world that keeps the API's promises. Each
// input is tried twice: as it is (the header and checksum catch nearly everything), and with its
// header made to match its payload (size and checksum recomputed), which is what a hostile file
// looks like and what reaches the loader's checks of every value. A world that loads must step
// with its state finite and its water conserved, and save bytes that load again.
// The seed corpus (corpus/snapshot) holds snapshots of small worlds of both models, made by
// fuzz_main.cpp --make-snapshot-corpus.
#include <sandwater/sandwater.h>

#include "../capi/capi_check.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "snapshot_fuzz: %s (last error: %s)\n", what, swGetLastError());
    std::abort();
}

void tryLoad(const uint8_t* data, size_t size) {
    swLoadDef def = swDefaultLoadDef();
    def.backend = SW_BACKEND_CPU;
    def.threadCount = 1;
    swWorldId w{1, 1};
    const swResult r = swLoadWorldFromMemory(&def, data, size, &w);
    if (r != SW_OK) {
        if (r != SW_ERROR_INVALID_SNAPSHOT && r != SW_ERROR_OUT_OF_MEMORY) broken("refused with an unexpected code");
        if (w.index1 != 0 || w.generation != 0) broken("a refused load left a world id");
        return;
    }
    swStats s{};
    s.structSize = sizeof s;
    if (swWorld_Step(w, 1e-3f, 1) != SW_OK) broken("a loaded world does not step");
    swWorld_GetStats(w, &s);
    if (!(std::fabs(s.waterTotal - (s.waterAdded + s.waterEmitted)) <= 1e-6 * (1.0 + s.waterTotal)))
        broken("a loaded world lost or made water");
    if (!std::isfinite(s.maxSpeed)) broken("a loaded world's speed is not finite");
    swBufferView v{};
    if (swWorld_MapBuffer(w, SW_BUFFER_POSITIONS, &v) != SW_OK) broken("cannot map");
    for (uint32_t i = 0; i < v.count; ++i) {
        const float* x = reinterpret_cast<const float*>(static_cast<const uint8_t*>(v.data) + size_t(i) * v.stride);
        if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) broken("a non-finite position");
    }
    swWorld_UnmapBuffer(w, SW_BUFFER_POSITIONS);
    uint64_t bytes = 0;
    swWorld_SaveToMemory(w, nullptr, 0, &bytes);
    std::vector<uint8_t> again(bytes);
    if (swWorld_SaveToMemory(w, again.data(), bytes, &bytes) != SW_OK) broken("a loaded world does not save");
    swWorldId back{};
    if (swLoadWorldFromMemory(&def, again.data(), again.size(), &back) != SW_OK) broken("its own snapshot does not load");
    swDestroyWorld(back);
    swDestroyWorld(w);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    tryLoad(data, size);
    if (size >= 32) {  // the header made to match: payload size and checksum
        std::vector<uint8_t> sealed(data, data + size);
        // Small worlds only (a legal snapshot may ask for 2^26 particles or a 2^27-cell grid, which
        // costs seconds to allocate and tells the loader's checks nothing new): capacity at most
        // 4096, R at least 5 mm and a domain at most 1 m on a side, in the payload's first fields
        // (snapshot.h: R at byte 44, the domain's corners at 48 and 60, the capacity at 84).
        if (size >= 88) {
            float lo[3], hi[3];
            std::memcpy(lo, &sealed[48], 12);
            std::memcpy(hi, &sealed[60], 12);
            for (int a = 0; a < 3; ++a)
                if (std::isfinite(lo[a]) && std::isfinite(hi[a]) && hi[a] - lo[a] > 1.0f) hi[a] = lo[a] + 1.0f;
            std::memcpy(&sealed[60], hi, 12);
            uint32_t capacity;
            float radius;
            std::memcpy(&radius, &sealed[44], 4);
            std::memcpy(&capacity, &sealed[84], 4);
            if (capacity > 4096u) capacity = 1u + capacity % 4096u;
            if (!(radius >= 0.005f)) radius = 0.01f;
            std::memcpy(&sealed[44], &radius, 4);
            std::memcpy(&sealed[84], &capacity, 4);
        }
        swcheck::sealSnapshot(sealed);
        tryLoad(sealed.data(), sealed.size());
    }
    return 0;
}
