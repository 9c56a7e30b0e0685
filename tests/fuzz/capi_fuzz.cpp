// A libFuzzer harness over the C API: the input's bytes become a sequence of calls on one small cpu
// world (adds, faucets, colliders and their setters, parameters by name, steps, maps, snapshots,
// destroys), with numbers taken raw from the bytes (NaN, infinities and huge values included).
// After every call it checks what the API promises:
// - a call that fails changes nothing: the stats and every particle array are as before it;
// - water is never lost or made: the particles hold what was added and emitted;
// - every particle array is finite, the count within the capacity;
// - a snapshot of the world loads into a world that saves the same bytes.
// A broken promise aborts with a message (libFuzzer keeps the input). Steps take 1 to 8 substeps,
// never automatic ones, so that one input costs bounded time (extreme parameters make the automatic
// substep microseconds long). Built with libFuzzer by the fuzz preset (make fuzz); fuzz_main.cpp
// replays the committed corpus and a seeded batch of inputs in the ordinary test run.
#include <sandwater/sandwater.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

// The input, read from the front; past its end every read gives zeros.
class Bytes {
public:
    Bytes(const uint8_t* p, size_t n) : p_(p), n_(n) {}
    bool empty() const { return at_ >= n_; }
    uint8_t u8() { return at_ < n_ ? p_[at_++] : 0; }
    uint32_t u32() {
        uint32_t v = 0;
        for (int k = 0; k < 4; ++k) v |= uint32_t(u8()) << (8 * k);
        return v;
    }
    // Mostly numbers near the scene (a byte in [0, 1) of the range), sometimes any float at all.
    float number(float lo, float hi) {
        const uint8_t kind = u8();
        if (kind < 200) return lo + (hi - lo) * float(u8()) / 255.0f;
        if (kind < 230) {
            const float special[] = {0.0f, -0.0f, NAN, INFINITY, -INFINITY, 1e38f, -1e38f, 1e-38f, 3e38f, -1.0f};
            return special[u8() % 10];
        }
        const uint32_t bits = u32();
        float f;
        std::memcpy(&f, &bits, 4);
        return f;
    }
    swVec3 vec(float lo, float hi) { return swVec3{number(lo, hi), number(lo, hi), number(lo, hi)}; }

private:
    const uint8_t* p_;
    size_t n_, at_ = 0;
};

[[noreturn]] void broken(const char* what, const char* call) {
    std::fprintf(stderr, "capi_fuzz: %s after %s (last error: %s)\n", what, call, swGetLastError());
    std::abort();
}

// The stats and every particle array, as bytes: what "changed nothing" compares.
std::vector<uint8_t> state(swWorldId w) {
    std::vector<uint8_t> out;
    swStats s{};
    s.structSize = sizeof s;
    if (swWorld_GetStats(w, &s) != SW_OK) return out;
    s.lastStepMs = 0;  // timings are not state
    std::memset(s.passMs, 0, sizeof s.passMs);
    s.substepDt = 0;   // follows the colliders' speeds, which setters change
    const uint8_t* sp = reinterpret_cast<const uint8_t*>(&s);
    out.insert(out.end(), sp, sp + sizeof s);
    for (int t = SW_BUFFER_POSITIONS; t <= SW_BUFFER_ANGULAR_VELOCITIES; ++t) {
        swBufferView v{};
        if (swWorld_MapBuffer(w, swBufferType(t), &v) != SW_OK) continue;
        const size_t bytes = size_t(v.count) * v.stride;
        out.insert(out.end(), static_cast<const uint8_t*>(v.data), static_cast<const uint8_t*>(v.data) + bytes);
        swWorld_UnmapBuffer(w, swBufferType(t));
    }
    return out;
}

void checkInvariants(swWorldId w, uint32_t capacity, const char* call) {
    swStats s{};
    s.structSize = sizeof s;
    if (swWorld_GetStats(w, &s) != SW_OK) broken("no stats", call);
    if (s.particleCount > capacity) broken("more particles than the capacity", call);
    if (!(std::fabs(s.waterTotal - (s.waterAdded + s.waterEmitted)) <= 1e-6 * (1.0 + s.waterTotal)))
        broken("water lost or made", call);
    if (!std::isfinite(s.maxSpeed) || !std::isfinite(s.time)) broken("non-finite stats", call);
    const swBufferType floats[] = {SW_BUFFER_POSITIONS, SW_BUFFER_VELOCITIES, SW_BUFFER_ANGULAR_VELOCITIES,
                                   SW_BUFFER_WETNESS, SW_BUFFER_RADIUS};
    for (swBufferType t : floats) {
        swBufferView v{};
        if (swWorld_MapBuffer(w, t, &v) != SW_OK) broken("cannot map a buffer", call);
        const int components = v.stride >= 12 ? 3 : 1;
        for (uint32_t i = 0; i < v.count; ++i) {
            const float* x = reinterpret_cast<const float*>(static_cast<const uint8_t*>(v.data) + size_t(i) * v.stride);
            for (int a = 0; a < components; ++a)
                if (!std::isfinite(x[a])) broken("a non-finite particle value", call);
        }
        swWorld_UnmapBuffer(w, t);
    }
}

std::vector<uint8_t> snapshot(swWorldId w) {
    uint64_t size = 0;
    std::vector<uint8_t> bytes;
    if (swWorld_SaveToMemory(w, nullptr, 0, &size) != SW_OK) return bytes;
    bytes.resize(size);
    if (swWorld_SaveToMemory(w, bytes.data(), size, &size) != SW_OK) bytes.clear();
    return bytes;
}

constexpr uint32_t kCapacity = 300;

// Calls made over the whole run, printed at exit and at every millionth call
// (libFuzzer counts inputs, not calls; a long run may end by a kill, not an exit).
uint64_t g_calls = 0;
// CAPI_FUZZ_TRACE=1 prints each call, its result and the water (to read a crash input); read once.
const bool g_trace = std::getenv("CAPI_FUZZ_TRACE") != nullptr;
struct CallCount {
    ~CallCount() { std::fprintf(stderr, "capi_fuzz: %llu calls\n", (unsigned long long)g_calls); }
} g_callCount;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    Bytes in(data, size);
    swWorldDef def = swDefaultWorldDef();
    def.backend = SW_BACKEND_CPU;
    def.domainMax = swVec3{0.2f, 0.2f, 0.2f};
    def.maxParticles = kCapacity;
    def.threadCount = 1;
    def.model = (in.u8() & 1) ? SW_MODEL_PAPER : SW_MODEL_DEFAULT;
    def.seed = in.u8();
    swWorldId w{};
    if (swCreateWorld(&def, &w) != SW_OK) broken("the default world cannot be made", "swCreateWorld");
    std::vector<swEmitterId> faucets;
    std::vector<swColliderId> colliders;
    const uint32_t paramCount = swGetParamCount();
    for (int op = 0; op < 24 && !in.empty(); ++op) {
        const std::vector<uint8_t> before = state(w);
        const char* call = "";
        swResult r = SW_OK;
        const uint8_t which = in.u8() % 15;
        if (++g_calls % 1000000 == 0) std::fprintf(stderr, "capi_fuzz: %llu calls\n", (unsigned long long)g_calls);
        switch (which) {
            case 0:
            case 1: {  // a box of sand or water, perhaps inverted, outside, or too big
                swBoxDef b = swDefaultBoxDef();
                b.lo = in.vec(-0.05f, 0.2f);
                b.hi = swVec3{b.lo.x + in.number(-0.02f, 0.08f), b.lo.y + in.number(-0.02f, 0.08f),
                              b.lo.z + in.number(-0.02f, 0.08f)};
                b.wetness = in.number(0.0f, 1.2f);
                b.velocity = in.vec(-6.0f, 6.0f);
                b.packing = (in.u8() & 1) ? SW_PACKING_LATTICE : SW_PACKING_RANDOM;
                const bool sand = which == 0;
                if (g_trace)
                    std::fprintf(stderr, "box (%.9g %.9g %.9g)-(%.9g %.9g %.9g) wet %.9g vel (%.9g %.9g %.9g) packing %d\n",
                                 double(b.lo.x), double(b.lo.y), double(b.lo.z), double(b.hi.x), double(b.hi.y),
                                 double(b.hi.z), double(b.wetness), double(b.velocity.x), double(b.velocity.y),
                                 double(b.velocity.z), int(b.packing));
                call = sand ? "swWorld_AddSandBox" : "swWorld_AddWaterBox";
                r = sand ? swWorld_AddSandBox(w, &b, nullptr) : swWorld_AddWaterBox(w, &b, nullptr);
                break;
            }
            case 2: {  // particles one by one, raw numbers
                const uint32_t n = in.u8() % 12;
                std::vector<float> x(3 * n), v(3 * n), wet(n);
                for (uint32_t k = 0; k < 3 * n; ++k) {
                    x[k] = in.number(0.0f, 0.2f);
                    v[k] = in.number(-8.0f, 8.0f);
                }
                for (uint32_t k = 0; k < n; ++k) wet[k] = in.number(0.0f, 1.0f);
                swParticlesDef p = swDefaultParticlesDef();
                p.count = n;
                p.positions = x.data();
                p.velocities = (in.u8() & 1) ? v.data() : nullptr;
                p.wetness = (in.u8() & 1) ? wet.data() : nullptr;
                p.phase = (in.u8() & 1) ? SW_PHASE_FLUID : SW_PHASE_SAND;
                call = "swWorld_AddParticles";
                r = swWorld_AddParticles(w, &p, nullptr);
                break;
            }
            case 3: {
                swFaucetDef f = swDefaultFaucetDef();
                f.position = in.vec(-0.02f, 0.22f);
                f.direction = in.vec(-1.0f, 1.0f);
                f.speed = in.number(0.0f, 6.0f);
                f.radius = in.number(0.0f, 0.05f);
                f.rate = in.number(0.0f, 5000.0f);
                swEmitterId id{};
                call = "swWorld_CreateFaucet";
                if (g_trace)
                    std::fprintf(stderr, "faucet at (%.9g %.9g %.9g) dir (%.9g %.9g %.9g) speed %.9g radius %.9g rate %.9g\n",
                                 double(f.position.x), double(f.position.y), double(f.position.z), double(f.direction.x),
                                 double(f.direction.y), double(f.direction.z), double(f.speed), double(f.radius), double(f.rate));
                r = swWorld_CreateFaucet(w, &f, &id);
                if (r == SW_OK) faucets.push_back(id);
                break;
            }
            case 4: {  // a faucet's setters, or its destroy (the id may be stale)
                if (faucets.empty()) break;
                const swEmitterId id = faucets[in.u8() % faucets.size()];
                switch (in.u8() % 4) {
                    case 0: call = "swEmitter_SetPose"; r = swEmitter_SetPose(id, in.vec(-0.02f, 0.22f), in.vec(-1, 1)); break;
                    case 1: call = "swEmitter_SetRate"; r = swEmitter_SetRate(id, in.number(0, 6), in.number(0, 5000)); break;
                    case 2: call = "swEmitter_SetEnabled"; r = swEmitter_SetEnabled(id, in.u8() & 1); break;
                    default: call = "swDestroyEmitter"; r = swDestroyEmitter(id); break;
                }
                break;
            }
            case 5: {
                swColliderDef c = swDefaultColliderDef();
                c.shape = swShape(in.u8() % 6);
                c.position = in.vec(-0.05f, 0.25f);
                c.rotation = swQuat{in.number(-1, 1), in.number(-1, 1), in.number(-1, 1), in.number(-1, 1)};
                c.halfExtents = in.vec(-0.01f, 0.06f);
                c.radius = in.number(-0.01f, 0.06f);
                c.halfHeight = in.number(-0.01f, 0.06f);
                c.kinematic = in.u8() & 1;
                c.linearVelocity = in.vec(-20.0f, 20.0f);
                c.angularVelocity = in.vec(-50.0f, 50.0f);
                swColliderId id{};
                call = "swWorld_CreateCollider";
                r = swWorld_CreateCollider(w, &c, &id);
                if (r == SW_OK) colliders.push_back(id);
                break;
            }
            case 6: {
                if (colliders.empty()) break;
                const swColliderId id = colliders[in.u8() % colliders.size()];
                switch (in.u8() % 3) {
                    case 0:
                        call = "swCollider_SetTransform";
                        r = swCollider_SetTransform(id, in.vec(-0.05f, 0.25f),
                                                    swQuat{in.number(-1, 1), in.number(-1, 1), in.number(-1, 1), in.number(-1, 1)});
                        break;
                    case 1: call = "swCollider_SetVelocity"; r = swCollider_SetVelocity(id, in.vec(-20, 20), in.vec(-50, 50)); break;
                    default: call = "swDestroyCollider"; r = swDestroyCollider(id); break;
                }
                break;
            }
            case 7: {  // one parameter by name, to anything
                swModelParams p{};
                swWorld_GetParams(w, &p);
                swParamInfo info{};
                swGetParamInfo(in.u8() % paramCount, &info);
                const float span = info.maxValue - info.minValue;
                const float value = in.u8() < 128 ? info.minValue + span * float(in.u8()) / 255.0f : in.number(-1.0f, 1.0f);
                if (swModelParams_Set(&p, info.name, value) != SW_OK) break;  // refused before the world
                call = "swWorld_SetParams";
                r = swWorld_SetParams(w, &p);
                break;
            }
            case 8:
            case 9: {  // a step: 1 to 8 substeps, any dt
                const float dt = (in.u8() < 230) ? 1e-4f + 4e-3f * float(in.u8()) / 255.0f : in.number(-1.0f, 2.0f);
                call = "swWorld_Step";
                const uint32_t substeps = 1 + in.u8() % 8;
                if (g_trace) std::fprintf(stderr, "step dt %.9g substeps %u\n", double(dt), substeps);
                r = swWorld_Step(w, dt, substeps);
                break;
            }
            case 10: {  // map a buffer and try to change the world under it
                swBufferView v{};
                const swBufferType t = swBufferType(in.u8() % 9);
                call = "swWorld_MapBuffer";
                r = swWorld_MapBuffer(w, t, &v);
                if (r != SW_OK) break;
                if (swWorld_Step(w, 1e-3f, 1) != SW_ERROR_BUFFER_MAPPED) broken("a step ran while mapped", call);
                if (swWorld_UnmapBuffer(w, t) != SW_OK) broken("cannot unmap", call);
                break;
            }
            case 11: {  // a snapshot round trip: the loaded world saves the same bytes
                call = "swWorld_SaveToMemory";
                const std::vector<uint8_t> bytes = snapshot(w);
                if (bytes.empty()) broken("cannot save", call);
                swWorldId loaded{};
                if (swLoadWorldFromMemory(nullptr, bytes.data(), bytes.size(), &loaded) != SW_OK)
                    broken("a world's own snapshot does not load", call);
                const std::vector<uint8_t> again = snapshot(loaded);
                if (again != bytes) {
                    size_t at = 32;
                    while (at < again.size() && at < bytes.size() && again[at] == bytes[at]) ++at;
                    std::fprintf(stderr, "capi_fuzz: %zu and %zu bytes, the payload first differs at %zu\n", bytes.size(),
                                 again.size(), at);
                    broken("a loaded world saves other bytes", call);
                }
                swDestroyWorld(loaded);
                break;
            }
            case 12: call = "swWorld_ClearFlags"; r = swWorld_ClearFlags(w); break;
            case 13: {  // a read-back of any mask; what lands now must be what a map shows
                call = "swWorld_RequestReadback";
                uint32_t mask = uint32_t(in.u8()) | uint32_t(in.u8()) << 8;
                if (in.u8() & 1) mask |= 0x80000000u;
                r = swWorld_RequestReadback(w, mask);
                swReadbackInfo info{};
                info.structSize = sizeof info;
                int landed = 0;
                const std::vector<uint8_t> now = state(w);
                while (swWorld_PollReadback(w, &info, &landed) == SW_OK && landed) {
                    for (uint32_t t = SW_BUFFER_POSITIONS; t < SW_BUFFER_COUNT_; ++t) {
                        uint32_t n = 0;
                        const swResult c = swWorld_CopyReadback(w, swBufferType(t), nullptr, 0, &n);
                        if (c != ((info.bufferMask >> t) & 1u ? SW_OK : SW_ERROR_NOT_MAPPED))
                            broken("a read-back's buffers are not its mask", call);
                        if (c == SW_OK && n != info.particleCount) broken("a read-back's count differs", call);
                        std::vector<uint8_t> bytes(size_t(n) * 12 + 1);
                        if (c == SW_OK && swWorld_CopyReadback(w, swBufferType(t), bytes.data(), n, &n) != SW_OK)
                            broken("a read-back's buffer cannot be copied", call);
                    }
                }
                if (state(w) != now) broken("a read-back changed the world", call);
                break;
            }
            default: {  // calls with bad handles and NULLs
                call = "bad handles";
                const swWorldId stale{w.index1, w.generation + 1};
                if (swWorld_Step(stale, 0.01f, 1) != SW_ERROR_STALE_ID) broken("a stale world stepped", call);
                if (swWorld_AddSandBox(w, nullptr, nullptr) != SW_ERROR_NULL_POINTER) broken("a NULL box", call);
                r = SW_ERROR_STALE_ID;  // none of these may change the world
                break;
            }
        }
        if (g_trace) {  // to read a crash input: each call, its result, the water
            swStats t{};
            t.structSize = sizeof t;
            swWorld_GetStats(w, &t);
            std::fprintf(stderr, "%-24s %-26s particles %u fluid %u water %.9g added %.9g emitted %.9g\n", call,
                         swResultName(r), t.particleCount, t.fluidCount, t.waterTotal, t.waterAdded, t.waterEmitted);
        }
        if (r != SW_OK && state(w) != before) broken("a failed call changed the world", call);
        checkInvariants(w, kCapacity, call);
    }
    swDestroyWorld(w);
    return 0;
}
