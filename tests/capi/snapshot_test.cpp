// Snapshots through the public calls (swWorld_SaveToMemory, swWorld_Save, swLoadWorld*):
// - a busy mixed scene (a faucet pouring onto damp and overwet sand, a kinematic box pushing
//   through it) saved mid-run on each backend, under the default model and the paper's, loads and
//   steps 100 more steps bit for bit as the world that was never saved (every particle array, the
//   stats, the faucet's count, the collider's load); saving twice gives the same bytes, and so does
//   saving the loaded world at once;
// - a snapshot of one backend loads into the other and carries on as that backend would (within
//   the backends' agreement, not bitwise: the order of float sums differs);
// - a file round trip, and the faucets' and colliders' ids in the loaded world;
// - every damaged snapshot of a small world is refused and creates nothing: each byte flipped,
//   each truncation, bytes appended, a newer version, a foreign file; and with the checksum made to
//   match again (a hostile file), each payload byte flipped either is refused or loads a world that
//   steps with its water conserved and its state finite.
#include "capi_check.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using swcheck::statsOf;
using swcheck::v3;

namespace {

const char* backendName(swBackend b) { return b == SW_BACKEND_GL ? "gl" : "cpu"; }

bool wantGl() {
    const char* b = std::getenv("SANDWATER_TEST_BACKENDS");
    return !b || std::strstr(b, "gl") != nullptr;
}

bool glRequired() {
    const char* r = std::getenv("SANDWATER_GL_REQUIRED");
    return r && std::strcmp(r, "1") == 0;
}

swWorldId makeWorld(swBackend backend, swModel model, uint32_t capacity, swResult* code) {
    swWorldDef def = swDefaultWorldDef();
    def.backend = backend;
    def.model = model;
    def.domainMax = v3(0.3f, 0.3f, 0.3f);
    def.maxParticles = capacity;
    def.seed = 7;
    swWorldId w{0, 0};
    *code = swCreateWorld(&def, &w);
    return w;
}

// A faucet pouring down (nozzle radius, particles per second) and a kinematic box moving along x.
void addFaucetAndBox(swWorldId w, swVec3 nozzle, float radius, float rate, swVec3 boxAt, float boxSpeed) {
    swFaucetDef f = swDefaultFaucetDef();
    f.position = nozzle;
    f.radius = radius;
    f.rate = rate;
    swEmitterId faucet;
    swColliderId box;
    CHECK(swWorld_CreateFaucet(w, &f, &faucet) == SW_OK, "the faucet: %s", swGetLastError());
    CHECK(swcheck::addMovingBox(w, boxAt, v3(boxSpeed, 0.0f, 0.0f), &box) == SW_OK, "the box: %s", swGetLastError());
}

// Damp sand beside overwet sand, a faucet over them, a kinematic box moving through; or (resting)
// the sand alone, so that the cpu's neighbour lists last many substeps across the save.
swWorldId busyScene(swBackend backend, swModel model, swResult* code, bool resting = false) {
    swWorldId w = makeWorld(backend, model, 6000, code);
    if (*code != SW_OK) return w;
    swBoxDef damp = swDefaultBoxDef();
    damp.lo = v3(0.02f, 0.0f, 0.05f);
    damp.hi = v3(0.14f, 0.08f, 0.25f);
    damp.wetness = 0.05f;
    swWorld_AddSandBox(w, &damp, nullptr);
    swBoxDef wet = damp;
    wet.lo = v3(0.16f, 0.0f, 0.05f);
    wet.hi = v3(0.28f, 0.06f, 0.25f);
    wet.wetness = 0.9f;
    swWorld_AddSandBox(w, &wet, nullptr);
    if (!resting) addFaucetAndBox(w, v3(0.1f, 0.22f, 0.15f), 0.02f, 1500.0f, v3(0.02f, 0.06f, 0.15f), 0.3f);
    return w;
}

// Steps of 1/480 s (about 7 automatic substeps at the defaults): 100 of them are 0.2 s.
constexpr float kFrame = 1.0f / 480.0f;

void run(swWorldId w, int steps) {
    for (int k = 0; k < steps; ++k) swWorld_Step(w, kFrame, 0);
}

std::vector<uint8_t> save(swWorldId w) {
    uint64_t size = 0;
    swWorld_SaveToMemory(w, nullptr, 0, &size);
    std::vector<uint8_t> bytes(size);
    const swResult r = swWorld_SaveToMemory(w, bytes.data(), bytes.size(), &size);
    CHECK(r == SW_OK, "swWorld_SaveToMemory: %s", swGetLastError());
    return bytes;
}

swWorldId load(const std::vector<uint8_t>& bytes, swBackend backend, swResult* code) {
    swLoadDef def = swDefaultLoadDef();
    def.backend = backend;
    swWorldId w{0, 0};
    *code = swLoadWorldFromMemory(&def, bytes.data(), bytes.size(), &w);
    return w;
}

// Every buffer of the world as bytes, packed (count * element size each).
std::vector<uint8_t> state(swWorldId w) {
    std::vector<uint8_t> out;
    const swBufferType types[] = {SW_BUFFER_POSITIONS, SW_BUFFER_VELOCITIES, SW_BUFFER_WETNESS, SW_BUFFER_RADIUS,
                                  SW_BUFFER_PHASE, SW_BUFFER_IDS, SW_BUFFER_ANGULAR_VELOCITIES};
    const size_t element[] = {12, 12, 4, 4, 1, 4, 12};
    for (size_t t = 0; t < sizeof types / sizeof types[0]; ++t) {
        swBufferView v{};
        if (swWorld_MapBuffer(w, types[t], &v) != SW_OK) continue;
        for (uint32_t i = 0; i < v.count; ++i) {
            const uint8_t* p = static_cast<const uint8_t*>(v.data) + size_t(i) * v.stride;
            out.insert(out.end(), p, p + element[t]);
        }
        swWorld_UnmapBuffer(w, types[t]);
    }
    return out;
}

std::vector<float> positionsById(swWorldId w) {
    swBufferView pos{}, ids{};
    std::vector<float> out;
    if (swWorld_MapBuffer(w, SW_BUFFER_POSITIONS, &pos) != SW_OK) return out;
    swWorld_MapBuffer(w, SW_BUFFER_IDS, &ids);
    uint32_t top = 0;
    for (uint32_t i = 0; i < ids.count; ++i) top = std::max(top, static_cast<const uint32_t*>(ids.data)[i]);
    out.assign(3 * (size_t(top) + 1), NAN);
    for (uint32_t i = 0; i < pos.count; ++i) {
        const uint32_t id = static_cast<const uint32_t*>(ids.data)[i];
        const float* x = reinterpret_cast<const float*>(static_cast<const uint8_t*>(pos.data) + size_t(i) * pos.stride);
        for (int a = 0; a < 3; ++a) out[3 * size_t(id) + a] = x[a];
    }
    swWorld_UnmapBuffer(w, SW_BUFFER_IDS);
    swWorld_UnmapBuffer(w, SW_BUFFER_POSITIONS);
    return out;
}

bool sameStats(const swStats& a, const swStats& b) {
    return a.particleCount == b.particleCount && a.fluidCount == b.fluidCount && a.sandCount == b.sandCount &&
           a.dryCount == b.dryCount && a.wetCount == b.wetCount && a.overwetCount == b.overwetCount &&
           a.waterTotal == b.waterTotal && a.waterInSand == b.waterInSand && a.waterEmitted == b.waterEmitted &&
           a.waterAdded == b.waterAdded && a.time == b.time && a.substepsTotal == b.substepsTotal &&
           a.lastSubsteps == b.lastSubsteps && a.maxSpeed == b.maxSpeed && a.flags == b.flags;
}

struct Extras {
    uint64_t emitted = 0;
    swVec3 force{}, torque{}, position{};
};

Extras extrasOf(swWorldId w) {
    Extras e;
    swEmitterId f[2];
    swColliderId c[2];
    uint32_t nf = 0, nc = 0;
    swWorld_GetEmitters(w, f, 2, &nf);
    swWorld_GetColliders(w, c, 2, &nc);
    CHECK(nf == 1 && nc == 1, "the world lists %u faucets and %u colliders, expected 1 and 1", nf, nc);
    if (nf == 1) {
        swFaucetDef def = swDefaultFaucetDef();
        swEmitter_GetDef(f[0], &def, &e.emitted);
    }
    if (nc == 1) {
        swCollider_GetForce(c[0], &e.force, &e.torque);
        swColliderDef def = swDefaultColliderDef();
        swCollider_GetDef(c[0], &def);
        e.position = def.position;
    }
    return e;
}

bool sameExtras(const Extras& a, const Extras& b) {
    return a.emitted == b.emitted && std::memcmp(&a.force, &b.force, sizeof a.force) == 0 &&
           std::memcmp(&a.torque, &b.torque, sizeof a.torque) == 0 &&
           std::memcmp(&a.position, &b.position, sizeof a.position) == 0;
}

void setPouring(swWorldId w, bool on) {
    swEmitterId f;
    uint32_t n = 0;
    swWorld_GetEmitters(w, &f, 1, &n);
    CHECK(n == 1 && swEmitter_SetEnabled(f, on ? 1 : 0) == SW_OK, "the world's faucet: %s", swGetLastError());
}

// Saved mid-run, loaded, 100 more steps: bit for bit the world that was never saved.
void testContinuation(swBackend backend, swModel model, bool resting) {
    const char* bn = backendName(backend);
    const char* mn = model == SW_MODEL_PAPER ? (resting ? "paper, resting sand" : "paper")
                                             : (resting ? "default, resting sand" : "default");
    swResult code;
    swWorldId original = busyScene(backend, model, &code, resting);
    if (code == SW_ERROR_BACKEND_UNAVAILABLE && !glRequired()) {
        std::printf("skipped %s: %s\n", bn, swGetLastError());
        return;
    }
    CHECK(code == SW_OK, "%s: creating the scene: %s", bn, swGetLastError());
    if (code != SW_OK) return;
    // The busy scene's faucet rests from step 30 to 20 steps after the save (each particle poured
    // in makes the cpu rebuild its lists at the next substep).
    run(original, resting ? 600 : 30);  // resting: 1.25 s, for the sand to settle
    if (!resting) setPouring(original, false);
    run(original, 10);
    const std::vector<uint8_t> snapshot = save(original);
    CHECK(save(original) == snapshot, "%s %s: saving twice gives different bytes", bn, mn);
    swWorldId loaded = load(snapshot, backend, &code);
    CHECK(code == SW_OK, "%s %s: loading: %s", bn, mn, swGetLastError());
    if (code != SW_OK) return;
    CHECK(save(loaded) == snapshot, "%s %s: the loaded world saves different bytes than it was loaded from", bn, mn);
    CHECK(state(loaded) == state(original), "%s %s: the loaded world's buffers differ from the saved one's", bn, mn);
    const swStats s0 = statsOf(original);
    CHECK(s0.overwetCount > 0 && s0.wetCount > 0 && (resting || s0.fluidCount > 0),
          "%s %s: the scene is not busy enough: %u wet, %u overwet grains, %u fluid", bn, mn, s0.wetCount,
          s0.overwetCount, s0.fluidCount);
    int firstDiff = -1;
    for (int k = 0; k < 100 && firstDiff < 0; ++k) {
        if (k == 20 && !resting) {
            setPouring(original, true);
            setPouring(loaded, true);
        }
        swWorld_Step(original, kFrame, 0);
        swWorld_Step(loaded, kFrame, 0);
        if (state(loaded) != state(original) || !sameStats(statsOf(loaded), statsOf(original)) ||
            (!resting && !sameExtras(extrasOf(loaded), extrasOf(original))))
            firstDiff = k;
    }
    CHECK(firstDiff < 0, "%s %s: the loaded world departs from the saved one at step %d after loading", bn, mn,
          firstDiff + 1);
    const swStats s1 = statsOf(loaded);
    std::printf("%s %s: %u particles (%u fluid, %u wet, %u overwet grains), %zu-byte snapshot, %llu substeps: %s\n", bn,
                mn, s1.particleCount, s1.fluidCount, s1.wetCount, s1.overwetCount, snapshot.size(),
                (unsigned long long)s1.substepsTotal, firstDiff < 0 ? "bitwise equal" : "DIFFERENT");
    swDestroyWorld(loaded);
    swDestroyWorld(original);
}

// A snapshot of one backend loads into the other and carries on as that backend would.
void testAcrossBackends() {
    swResult code;
    swWorldId cpu = busyScene(SW_BACKEND_CPU, SW_MODEL_DEFAULT, &code);
    run(cpu, 40);
    const std::vector<uint8_t> fromCpu = save(cpu);
    swWorldId gl = load(fromCpu, SW_BACKEND_GL, &code);
    if (code == SW_ERROR_BACKEND_UNAVAILABLE && !glRequired()) {
        std::printf("skipped across backends: %s\n", swGetLastError());
        swDestroyWorld(cpu);
        return;
    }
    CHECK(code == SW_OK, "a cpu snapshot into gl: %s", swGetLastError());
    if (code != SW_OK) return;
    swWorldInfo info{};
    info.structSize = sizeof info;
    swWorld_GetInfo(gl, &info);
    CHECK(info.backend == SW_BACKEND_GL, "loaded with backend gl, the world runs on %d", int(info.backend));
    const std::vector<uint8_t> fromGl = save(gl);
    swWorldId back = load(fromGl, SW_BACKEND_CPU, &code);
    CHECK(code == SW_OK, "a gl snapshot into cpu: %s", swGetLastError());
    CHECK(state(gl) == state(cpu) && state(back) == state(cpu),
          "a snapshot moved between backends does not hold the same particles");
    // Ten steps on: the backends' agreement (tests/physics/backend_agreement_test.cpp) for each.
    for (int k = 0; k < 10; ++k) {
        swWorld_Step(cpu, kFrame, 0);
        swWorld_Step(gl, kFrame, 0);
        swWorld_Step(back, kFrame, 0);
    }
    const swStats a = statsOf(cpu), b = statsOf(gl), c = statsOf(back);
    CHECK(a.particleCount == b.particleCount && a.particleCount == c.particleCount && a.time == b.time &&
              a.substepsTotal == b.substepsTotal && a.waterEmitted == b.waterEmitted,
          "across backends: counts %u, %u, %u; substeps %llu, %llu", a.particleCount, b.particleCount, c.particleCount,
          (unsigned long long)a.substepsTotal, (unsigned long long)b.substepsTotal);
    const double water = a.waterAdded + a.waterEmitted;
    CHECK(std::fabs(b.waterTotal - (b.waterAdded + b.waterEmitted)) < 1e-9 * (1 + water) &&
              std::fabs(c.waterTotal - (c.waterAdded + c.waterEmitted)) < 1e-9 * (1 + water),
          "across backends: water %.12g and %.12g against %.12g added and emitted", b.waterTotal, c.waterTotal, water);
    const std::vector<float> pa = positionsById(cpu), pb = positionsById(gl), pc = positionsById(back);
    double worst = 0, worstBack = 0;
    size_t compared = 0;
    for (size_t k = 0; k < pa.size() && k < pb.size() && k < pc.size(); ++k) {
        if (std::isnan(pa[k]) || std::isnan(pb[k])) continue;
        worst = std::max(worst, double(std::fabs(pa[k] - pb[k])));
        worstBack = std::max(worstBack, double(std::fabs(pa[k] - pc[k])));
        ++compared;
    }
    std::printf("across backends: after 10 steps the gl world lies within %.3g m of the cpu one, the cpu world loaded "
                "from gl within %.3g m (%zu coordinates)\n", worst, worstBack, compared);
    CHECK(compared > 0 && worst < 1e-4 && worstBack < 1e-4,
          "across backends: %.3g m and %.3g m apart after 10 steps, more than 0.1 mm (lost contact springs give 2 mm)", worst, worstBack);
    swDestroyWorld(back);
    swDestroyWorld(gl);
    swDestroyWorld(cpu);
}

void testFileAndIds() {
    swResult code;
    swWorldId w = busyScene(SW_BACKEND_CPU, SW_MODEL_DEFAULT, &code);
    run(w, 5);
    const std::string path = "snapshot_test.swsnap";
    CHECK(swWorld_Save(w, path.c_str()) == SW_OK, "swWorld_Save: %s", swGetLastError());
    swWorldId loaded{0, 0};
    CHECK(swLoadWorld(nullptr, path.c_str(), &loaded) == SW_OK, "swLoadWorld: %s", swGetLastError());
    CHECK(state(loaded) == state(w), "a file round trip changes the particles");
    CHECK(sameExtras(extrasOf(loaded), extrasOf(w)), "a file round trip changes the faucet or the collider");
    // The ids of the loaded world's faucet and collider work, and are its own.
    swEmitterId f[1];
    uint32_t n = 0;
    swWorld_GetEmitters(loaded, f, 1, &n);
    CHECK(n == 1 && f[0].world.index1 == loaded.index1 && swEmitter_SetEnabled(f[0], 0) == SW_OK,
          "the loaded world's faucet id does not work: %s", swGetLastError());
    uint32_t count = 99;
    CHECK(swWorld_GetColliders(loaded, nullptr, 0, &count) == SW_OK && count == 1, "swWorld_GetColliders counts %u",
          count);
    // Errors: a file that is not there, a directory to write to, a buffer too small.
    swWorldId none{1, 1};
    CHECK(swLoadWorld(nullptr, "no/such/file.swsnap", &none) == SW_ERROR_IO && none.index1 == 0,
          "loading a missing file: %s", swResultName(swLoadWorld(nullptr, "no/such/file.swsnap", &none)));
    CHECK(swWorld_Save(w, "no/such/dir/x.swsnap") == SW_ERROR_IO, "saving into a missing directory");
    uint8_t small[16];
    uint64_t size = 0;
    CHECK(swWorld_SaveToMemory(w, small, sizeof small, &size) == SW_ERROR_CAPACITY && size > sizeof small,
          "saving into 16 bytes");
    swLoadDef bad = swDefaultLoadDef();
    bad.backend = swBackend(9);
    const std::vector<uint8_t> bytes = save(w);
    CHECK(swLoadWorldFromMemory(&bad, bytes.data(), bytes.size(), &none) == SW_ERROR_INVALID_ARGUMENT,
          "a load def with backend 9");
    // Bad arguments: a stale world, NULL pointers.
    const swWorldId stale{w.index1, w.generation + 7};
    CHECK(swWorld_SaveToMemory(stale, nullptr, 0, &size) == SW_ERROR_STALE_ID, "saving a stale world");
    CHECK(swWorld_Save(stale, path.c_str()) == SW_ERROR_STALE_ID, "saving a stale world to a file");
    CHECK(swWorld_SaveToMemory(w, nullptr, 0, nullptr) == SW_ERROR_NULL_POINTER, "saving with outSize NULL");
    CHECK(swWorld_SaveToMemory(w, nullptr, 64, &size) == SW_ERROR_NULL_POINTER, "saving into NULL with capacity 64");
    CHECK(swWorld_Save(w, nullptr) == SW_ERROR_NULL_POINTER && swWorld_Save(w, "") == SW_ERROR_INVALID_ARGUMENT,
          "saving to a NULL or empty path");
    CHECK(swLoadWorldFromMemory(nullptr, nullptr, 10, &none) == SW_ERROR_NULL_POINTER, "loading from NULL");
    CHECK(swLoadWorldFromMemory(nullptr, bytes.data(), bytes.size(), nullptr) == SW_ERROR_NULL_POINTER,
          "loading with outWorld NULL");
    CHECK(swLoadWorld(nullptr, nullptr, &none) == SW_ERROR_NULL_POINTER, "loading a NULL path");
    CHECK(swWorld_GetEmitters(stale, nullptr, 0, &count) == SW_ERROR_STALE_ID &&
              swWorld_GetColliders(w, nullptr, 3, &count) == SW_ERROR_NULL_POINTER &&
              swWorld_GetEmitters(w, nullptr, 0, nullptr) == SW_ERROR_NULL_POINTER,
          "listing a stale world's faucets, into NULL, or with outCount NULL");
    std::remove(path.c_str());
    swDestroyWorld(loaded);
    swDestroyWorld(w);
}

bool refused(const std::vector<uint8_t>& bytes, const char* what, size_t at) {
    swWorldId w{1, 1};
    const swResult r = swLoadWorldFromMemory(nullptr, bytes.data(), bytes.size(), &w);
    const bool ok = r == SW_ERROR_INVALID_SNAPSHOT && w.index1 == 0 && w.generation == 0 &&
                    std::strstr(swGetLastError(), "snapshot") != nullptr;
    CHECK(ok, "%s at %zu: %s (%s)", what, at, swResultName(r), swGetLastError());
    if (r == SW_OK) swDestroyWorld(w);
    return ok;
}

// A cpu world of `capacity` with one small sand box of `wetness` (12 x 4 x 12 cm), unstepped.
swWorldId smallSandWorld(uint32_t capacity, float wetness) {
    swResult code;
    swWorldId w = makeWorld(SW_BACKEND_CPU, SW_MODEL_DEFAULT, capacity, &code);
    swBoxDef box = swDefaultBoxDef();
    box.lo = v3(0.1f, 0.0f, 0.1f);
    box.hi = v3(0.16f, 0.04f, 0.16f);
    box.wetness = wetness;
    CHECK(swWorld_AddSandBox(w, &box, nullptr) == SW_OK, "the sand box: %s", swGetLastError());
    return w;
}

// A snapshot of version 1 (before the neighbour lists' listGrid, the last 4 bytes of version 2's
// payload) still loads, and its world continues as the saved one: its lists covered every particle.
void testVersionOne() {
    swWorldId w = smallSandWorld(200, 0.0f);
    run(w, 3);
    std::vector<uint8_t> v1 = save(w);
    CHECK(v1.size() > 32 && v1[8] == 2, "this library writes version 2 (%u)", unsigned(v1.size() > 8 ? v1[8] : 0));
    const uint32_t grid = uint32_t(v1[v1.size() - 4]) | uint32_t(v1[v1.size() - 3]) << 8 |
                          uint32_t(v1[v1.size() - 2]) << 16 | uint32_t(v1[v1.size() - 1]) << 24;
    CHECK(grid == statsOf(w).particleCount, "a resting world's lists list all %u particles (%u)",
          statsOf(w).particleCount, grid);
    v1.resize(v1.size() - 4);
    v1[8] = 1;
    const uint64_t payload = v1.size() - 32;
    uint64_t sum = 0xcbf29ce484222325ULL;  // FNV-1a over the payload
    for (size_t i = 32; i < v1.size(); ++i) sum = (sum ^ v1[i]) * 0x100000001b3ULL;
    for (int k = 0; k < 8; ++k) {
        v1[16 + k] = uint8_t(payload >> (8 * k));
        v1[24 + k] = uint8_t(sum >> (8 * k));
    }
    swWorldId loaded{};
    CHECK(swLoadWorldFromMemory(nullptr, v1.data(), v1.size(), &loaded) == SW_OK, "a version 1 snapshot: %s",
          swGetLastError());
    if (swWorld_IsValid(loaded)) {
        run(w, 5);
        run(loaded, 5);
        CHECK(save(loaded) == save(w), "the world of a version 1 snapshot continues as the saved one");
        swDestroyWorld(loaded);
    }
    swDestroyWorld(w);
}

// Particle ids are given out once each and end below the walls' contact keys (0xFFFF0000): a world
// that has given out nearly all of them refuses an add that needs more (and adds nothing), adds
// what fits, stops its faucets (SW_FLAG_PARTICLE_CAPACITY) and saves a snapshot that loads again;
// a snapshot whose next id is past the last is refused. (The snapshot fuzzer found the world's
// counter wrapping to 0 past 2^32 - 1, after which its own snapshot did not load.) A world reaches
// the end only after 4.29e9 particles, so the test starts from a snapshot whose next id is set
// near it.
void testIdLimit() {
    const uint32_t limit = 0xFFFF0000u;
    swWorldId w = smallSandWorld(400, 0.0f);
    swFaucetDef f = swDefaultFaucetDef();
    f.position = v3(0.13f, 0.15f, 0.13f);
    f.radius = 0.02f;
    f.rate = 1000.0f;
    swEmitterId faucet{};
    CHECK(swWorld_CreateFaucet(w, &f, &faucet) == SW_OK, "the faucet: %s", swGetLastError());
    std::vector<uint8_t> bytes = save(w);
    const uint32_t count = statsOf(w).particleCount;  // ids 0 .. count - 1 given out
    swDestroyWorld(w);
    // The counters follow the parameters, each a length-prefixed name and a float (snapshot.cpp).
    auto u32 = [&](size_t at) {
        return uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8 | uint32_t(bytes[at + 2]) << 16 |
               uint32_t(bytes[at + 3]) << 24;
    };
    size_t at = 32 + 4 * 3 + 4 + 12 * 3 + 4 * 3 + 8;
    const uint32_t params = u32(at);
    at += 4;
    for (uint32_t k = 0; k < params; ++k) at += 4 + u32(at) + 4;
    const uint32_t given = u32(at);
    CHECK(given == count && count > 0, "the next id (%u, %u particles) sits after the parameters", given, count);
    auto withNextId = [&](uint32_t next) {
        std::vector<uint8_t> b = bytes;
        for (int k = 0; k < 4; ++k) b[at + k] = uint8_t(next >> (8 * k));
        swcheck::sealSnapshot(b);
        return b;
    };
    std::vector<uint8_t> past = withNextId(limit + 1);
    swWorldId refused{};
    CHECK(swLoadWorldFromMemory(nullptr, past.data(), past.size(), &refused) == SW_ERROR_INVALID_SNAPSHOT,
          "a next id past the last is refused (%s)", swGetLastError());
    std::vector<uint8_t> near = withNextId(limit - 3);
    swWorldId loaded{};
    CHECK(swLoadWorldFromMemory(nullptr, near.data(), near.size(), &loaded) == SW_OK, "a next id of limit - 3: %s",
          swGetLastError());
    if (!swWorld_IsValid(loaded)) return;
    const uint32_t before = statsOf(loaded).particleCount;
    float xyz[12] = {0.2f, 0.1f, 0.25f, 0.22f, 0.1f, 0.25f, 0.24f, 0.1f, 0.25f, 0.26f, 0.1f, 0.25f};
    swParticlesDef p = swDefaultParticlesDef();
    p.phase = SW_PHASE_SAND;
    p.count = 4;
    p.positions = xyz;
    uint32_t added = 7;
    CHECK(swWorld_AddParticles(loaded, &p, &added) == SW_ERROR_CAPACITY, "four ids for three left are refused");
    CHECK(statsOf(loaded).particleCount == before, "a refused add adds nothing");
    p.count = 3;
    CHECK(swWorld_AddParticles(loaded, &p, &added) == SW_OK && added == 3, "three ids for three left: %s",
          swGetLastError());
    run(loaded, 3);  // the faucet, at 1000 a second, would pour
    const swStats st = statsOf(loaded);
    CHECK(st.particleCount == before + 3, "no ids, no water poured (%u particles, %u before the adds)",
          st.particleCount, before);
    CHECK((st.flags & SW_FLAG_PARTICLE_CAPACITY) != 0, "the faucet that ran out of ids raises the capacity flag");
    std::vector<uint8_t> again = save(loaded);
    swWorldId back{};
    CHECK(swLoadWorldFromMemory(nullptr, again.data(), again.size(), &back) == SW_OK,
          "the world that gave out its last id saves a snapshot that loads: %s", swGetLastError());
    swDestroyWorld(back);
    swDestroyWorld(loaded);
}

void testDamage() {
    swWorldId w = smallSandWorld(200, 0.3f);
    addFaucetAndBox(w, v3(0.13f, 0.2f, 0.13f), 0.01f, 400.0f, v3(0.05f, 0.05f, 0.13f), 0.2f);
    run(w, 12);
    const std::vector<uint8_t> good = save(w);
    const swStats s = statsOf(w);
    std::printf("damage: a %zu-byte snapshot of %u particles\n", good.size(), s.particleCount);
    // Each byte flipped, each truncation, a byte appended.
    size_t flips = 0, cuts = 0;
    for (size_t k = 0; k < good.size(); ++k) {
        std::vector<uint8_t> bad = good;
        bad[k] ^= 0xFF;
        flips += refused(bad, "a flipped byte", k) ? 1 : 0;
    }
    for (size_t n = 0; n < good.size(); ++n)
        cuts += refused(std::vector<uint8_t>(good.begin(), good.begin() + long(n)), "truncated", n) ? 1 : 0;
    std::vector<uint8_t> longer = good;
    longer.push_back(0);
    refused(longer, "a byte appended", good.size());
    std::vector<uint8_t> newer = good;
    newer[8] = uint8_t(good[8] + 1);  // the version this library writes, plus one
    refused(newer, "a newer version", 8);
    CHECK(std::strstr(swGetLastError(), "newer") != nullptr, "a newer version's message: %s", swGetLastError());
    const std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13};
    refused(png, "a PNG file", 0);
    CHECK(std::strstr(swGetLastError(), "not a sandwater snapshot") != nullptr, "a foreign file's message: %s",
          swGetLastError());
    std::printf("damage: %zu of %zu flipped bytes and %zu of %zu truncations refused\n", flips, good.size(), cuts,
                good.size());
    // A hostile file: every third payload byte flipped with the checksum made to match (the
    // snapshot fuzzer, tests/fuzz, does this at every byte and more). Refused, or a world that
    // steps with its water conserved and its stats finite.
    size_t hostileRefused = 0, hostileLoaded = 0;
    for (size_t k = 32; k < good.size(); k += 3) {
        std::vector<uint8_t> bad = good;
        bad[k] ^= 0xFF;
        swcheck::sealSnapshot(bad);
        swWorldId h{0, 0};
        const swResult r = swLoadWorldFromMemory(nullptr, bad.data(), bad.size(), &h);
        if (r != SW_OK) {
            CHECK(r == SW_ERROR_INVALID_SNAPSHOT && h.index1 == 0, "hostile byte %zu: %s (%s)", k, swResultName(r),
                  swGetLastError());
            ++hostileRefused;
            continue;
        }
        ++hostileLoaded;
        const swResult step = swWorld_Step(h, 1e-3f, 2);
        const swStats t = statsOf(h);
        CHECK(step == SW_OK && std::isfinite(t.maxSpeed) && std::isfinite(t.time) &&
                  std::fabs(t.waterTotal - (t.waterAdded + t.waterEmitted)) <= 1e-6 * (1.0 + t.waterTotal),
              "hostile byte %zu loads a world that steps to %s, max speed %g, water %.9g of %.9g", k, swResultName(step),
              double(t.maxSpeed), t.waterTotal, t.waterAdded + t.waterEmitted);
        swDestroyWorld(h);
    }
    std::printf("hostile: of %zu payload bytes flipped with a matching checksum, %zu refused, %zu loaded and stepped\n",
                hostileRefused + hostileLoaded, hostileRefused, hostileLoaded);
    swDestroyWorld(w);
}

}  // namespace

int main() {
    for (swModel m : {SW_MODEL_DEFAULT, SW_MODEL_PAPER})
        for (bool resting : {false, true}) testContinuation(SW_BACKEND_CPU, m, resting);
    if (wantGl()) {
        for (swModel m : {SW_MODEL_DEFAULT, SW_MODEL_PAPER}) testContinuation(SW_BACKEND_GL, m, false);
        testAcrossBackends();
    }
    testFileAndIds();
    testDamage();
    testVersionOne();
    testIdLimit();
    return swcheck::report();
}
