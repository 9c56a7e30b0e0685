#include "core/snapshot.h"

#include "core/params.h"

#include <cstring>
#include <cstdio>

namespace sw {
namespace {

constexpr uint8_t kMagic[8] = {'S', 'W', 'S', 'N', 'A', 'P', 0x1a, '\n'};
constexpr size_t kContactBytes = 4 + 6 * 4;

class Writer {
public:
    explicit Writer(std::vector<uint8_t>& out) : out_(out) {}
    void u8(uint8_t v) { out_.push_back(v); }
    void u32(uint32_t v) {
        for (int b = 0; b < 4; ++b) out_.push_back(uint8_t(v >> (8 * b)));
    }
    void u64(uint64_t v) {
        for (int b = 0; b < 8; ++b) out_.push_back(uint8_t(v >> (8 * b)));
    }
    void f32(float v) {
        uint32_t bits;
        std::memcpy(&bits, &v, 4);
        u32(bits);
    }
    void f64(double v) {
        uint64_t bits;
        std::memcpy(&bits, &v, 8);
        u64(bits);
    }
    void vec(const swVec3& v) { f32(v.x); f32(v.y); f32(v.z); }
    void quat(const swQuat& q) { f32(q.x); f32(q.y); f32(q.z); f32(q.w); }
    void floats(const std::vector<float>& v) {
        for (float x : v) f32(x);
    }
    void words(const std::vector<uint32_t>& v) {
        for (uint32_t x : v) u32(x);
    }

private:
    std::vector<uint8_t>& out_;
};

// Reads the payload; every read is bounded, and the first that runs past the end (or a count that
// the bytes left cannot hold) fails the whole read with what was being read.
class Reader {
public:
    Reader(const uint8_t* p, size_t n) : p_(p), n_(n) {}
    bool ok() const { return ok_; }
    const char* what() const { return what_; }
    size_t left() const { return n_ - at_; }
    void section(const char* what) { section_ = what; }
    // True when `count` items of `bytes` each fit in what is left.
    bool fits(uint64_t count, size_t bytes) {
        if (!ok_) return false;
        if (bytes != 0 && count > left() / bytes) return fail();
        return true;
    }
    uint8_t u8() { return take(1) ? p_[at_ - 1] : 0; }
    uint32_t u32() {
        if (!take(4)) return 0;
        uint32_t v = 0;
        for (int b = 0; b < 4; ++b) v |= uint32_t(p_[at_ - 4 + b]) << (8 * b);
        return v;
    }
    uint64_t u64() {
        if (!take(8)) return 0;
        uint64_t v = 0;
        for (int b = 0; b < 8; ++b) v |= uint64_t(p_[at_ - 8 + b]) << (8 * b);
        return v;
    }
    float f32() {
        const uint32_t bits = u32();
        float v;
        std::memcpy(&v, &bits, 4);
        return v;
    }
    double f64() {
        const uint64_t bits = u64();
        double v;
        std::memcpy(&v, &bits, 8);
        return v;
    }
    swVec3 vec() {
        swVec3 v;
        v.x = f32(); v.y = f32(); v.z = f32();
        return v;
    }
    swQuat quat() {
        swQuat q;
        q.x = f32(); q.y = f32(); q.z = f32(); q.w = f32();
        return q;
    }
    bool floats(std::vector<float>& v, uint64_t count) {
        if (!fits(count, 4)) return false;
        v.resize(size_t(count));
        for (float& x : v) x = f32();
        return ok_;
    }
    bool words(std::vector<uint32_t>& v, uint64_t count) {
        if (!fits(count, 4)) return false;
        v.resize(size_t(count));
        for (uint32_t& x : v) x = u32();
        return ok_;
    }
    bool bytes(std::vector<uint8_t>& v, uint64_t count) {
        if (!fits(count, 1)) return false;
        v.assign(p_ + at_, p_ + at_ + size_t(count));
        at_ += size_t(count);
        return ok_;
    }
    std::string text(uint32_t length) {
        if (!fits(length, 1)) return std::string();
        std::string s(reinterpret_cast<const char*>(p_ + at_), length);
        at_ += length;
        return s;
    }
    bool fail() {
        if (ok_) what_ = section_;
        ok_ = false;
        return false;
    }

private:
    bool take(size_t k) {
        if (!ok_ || left() < k) return fail();
        at_ += k;
        return true;
    }
    const uint8_t* p_;
    size_t n_, at_ = 0;
    bool ok_ = true;
    const char* section_ = "the header";
    const char* what_ = "";
};

uint64_t readU64(const uint8_t* p) {
    uint64_t v = 0;
    for (int b = 0; b < 8; ++b) v |= uint64_t(p[b]) << (8 * b);
    return v;
}
uint32_t readU32(const uint8_t* p) {
    uint32_t v = 0;
    for (int b = 0; b < 4; ++b) v |= uint32_t(p[b]) << (8 * b);
    return v;
}

}  // namespace

uint64_t snapshotChecksum(const uint8_t* data, size_t size) {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t i = 0; i < size; ++i) {
        h ^= data[i];
        h *= 0x100000001b3ULL;
    }
    return h;
}

void encodeSnapshot(const Snapshot& s, std::vector<uint8_t>& out) {
    out.assign(kSnapshotHeaderBytes, 0);
    Writer w(out);
    // The world.
    w.u32(uint32_t(s.backendRequested));
    w.u32(uint32_t(s.backendSaved));
    w.u32(uint32_t(s.model));
    w.f32(s.particleRadius);
    w.vec(s.domainMin);
    w.vec(s.domainMax);
    w.vec(s.gravity);
    w.u32(s.maxParticles);
    w.u32(s.threadCount);
    w.u32(s.maxContactsPerGrain);
    w.u64(s.seed);
    // The parameters, by name.
    w.u32(paramCount());
    for (uint32_t k = 0; k < paramCount(); ++k) {
        const ParamDesc& d = paramDesc(k);
        const uint32_t length = uint32_t(std::strlen(d.name));
        w.u32(length);
        for (uint32_t c = 0; c < length; ++c) w.u8(uint8_t(d.name[c]));
        w.f32(getParam(s.params, d));
    }
    // The counters.
    w.u32(s.nextId);
    w.u32(s.sandBoxes);
    w.u32(s.flags);
    w.u32(s.lastSubsteps);
    w.u64(s.substepsTotal);
    w.f64(s.time);
    w.f64(s.waterEmitted);
    w.f64(s.waterAdded);
    // Faucets and colliders, slot by slot.
    w.u32(uint32_t(s.faucets.size()));
    for (const SnapshotFaucet& f : s.faucets) {
        w.u32(f.generation);
        w.u8(f.live ? 1 : 0);
        if (!f.live) continue;
        w.vec(f.def.position);
        w.vec(f.def.direction);
        w.f32(f.def.speed);
        w.f32(f.def.radius);
        w.f32(f.def.rate);
        w.u32(uint32_t(f.def.enabled));
        w.f64(f.pending);
        w.u64(f.emitted);
        w.u32(f.cursor);
        w.u32(uint32_t(f.order.size()));
        w.words(f.order);
        w.u64(f.rngState);
        w.u64(f.rngInc);
    }
    w.u32(uint32_t(s.colliders.size()));
    for (const SnapshotCollider& c : s.colliders) {
        w.u32(c.generation);
        w.u8(c.live ? 1 : 0);
        if (!c.live) continue;
        w.u32(uint32_t(c.def.shape));
        w.vec(c.def.position);
        w.quat(c.def.rotation);
        w.vec(c.def.halfExtents);
        w.f32(c.def.radius);
        w.f32(c.def.halfHeight);
        w.u32(uint32_t(c.def.kinematic));
        w.vec(c.def.linearVelocity);
        w.vec(c.def.angularVelocity);
        w.vec(c.position);
        w.quat(c.rotation);
        w.vec(c.linearVelocity);
        w.vec(c.angularVelocity);
        w.vec(c.force);
        w.vec(c.torque);
    }
    // The particles.
    const ParticleState& p = s.particles;
    w.u32(p.size());
    w.floats(p.position);
    w.floats(p.velocity);
    w.floats(p.omega);
    w.floats(p.radius);
    w.words(p.water);
    w.words(p.id);
    for (uint8_t x : p.phase) w.u8(x);
    w.words(p.contactCount);
    w.u64(p.contacts.size());
    for (const ContactRecord& r : p.contacts) {
        w.u32(r.key);
        for (float x : r.spring) w.f32(x);
        for (float x : r.roll) w.f32(x);
    }
    w.u8(p.listsValid ? 1 : 0);
    w.f32(p.listReach);
    w.f32(p.listSkin);
    w.u32(p.listLife);
    w.u32(p.sinceSkinTry);
    w.u8(p.listFrom.empty() ? 0 : 1);
    w.floats(p.listFrom);
    w.u32(p.listGrid);  // version 2
    // The header.
    const uint64_t payload = out.size() - kSnapshotHeaderBytes;
    std::memcpy(out.data(), kMagic, 8);
    std::vector<uint8_t> head;
    Writer h(head);
    h.u32(kSnapshotVersion);
    h.u32(0);
    h.u64(payload);
    h.u64(snapshotChecksum(out.data() + kSnapshotHeaderBytes, size_t(payload)));
    std::memcpy(out.data() + 8, head.data(), head.size());
}

bool decodeSnapshot(const uint8_t* data, size_t size, Snapshot& s, std::string& message) {
    char buf[256];
    auto refuse = [&](const char* why) {
        message = why;
        return false;
    };
    if (size < 8 || std::memcmp(data, kMagic, 8) != 0)
        return refuse("not a sandwater snapshot (its first bytes are not \"SWSNAP\\x1a\\n\")");
    if (size < kSnapshotHeaderBytes) {
        std::snprintf(buf, sizeof buf, "truncated: %zu bytes, shorter than the %zu-byte header", size, kSnapshotHeaderBytes);
        return refuse(buf);
    }
    const uint32_t version = readU32(data + 8), reserved = readU32(data + 12);
    if (version > kSnapshotVersion) {
        std::snprintf(buf, sizeof buf, "made by a newer sandwater (snapshot version %u; this library reads up to %u)",
                      version, kSnapshotVersion);
        return refuse(buf);
    }
    if (version == 0 || reserved != 0) {
        std::snprintf(buf, sizeof buf, "damaged: its header reads version %u, reserved word %u", version, reserved);
        return refuse(buf);
    }
    const uint64_t payload = readU64(data + 16), sum = readU64(data + 24);
    if (payload != size - kSnapshotHeaderBytes) {
        std::snprintf(buf, sizeof buf, "%s: its header says %llu bytes follow it, and %zu do",
                      payload > size - kSnapshotHeaderBytes ? "truncated" : "damaged", (unsigned long long)payload,
                      size - kSnapshotHeaderBytes);
        return refuse(buf);
    }
    if (snapshotChecksum(data + kSnapshotHeaderBytes, size_t(payload)) != sum)
        return refuse("damaged: its checksum does not match its contents");

    s = Snapshot{};
    Reader r(data + kSnapshotHeaderBytes, size_t(payload));
    r.section("the world");
    // Enumerations are read as integers and kept only when they name a value (a cast of any other
    // number to the enum would be undefined).
    const uint32_t backendRequested = r.u32(), backendSaved = r.u32(), model = r.u32();
    if (r.ok() && (backendRequested > SW_BACKEND_GL || backendSaved < SW_BACKEND_CPU || backendSaved > SW_BACKEND_GL ||
                   (model != SW_MODEL_PAPER && model != SW_MODEL_STATIC))) {
        std::snprintf(buf, sizeof buf, "damaged: backend %u, %u or model %u is not one", backendRequested, backendSaved,
                      model);
        return refuse(buf);
    }
    s.backendRequested = swBackend(backendRequested);
    s.backendSaved = swBackend(backendSaved);
    s.model = swModel(model);
    s.particleRadius = r.f32();
    s.domainMin = r.vec();
    s.domainMax = r.vec();
    s.gravity = r.vec();
    s.maxParticles = r.u32();
    s.threadCount = r.u32();
    s.maxContactsPerGrain = r.u32();
    s.seed = r.u64();

    r.section("the parameters");
    s.params = defaultParams(s.particleRadius > 0.0f ? s.particleRadius : 0.01f);
    const uint32_t params = r.u32();
    std::vector<bool> seen(paramCount(), false);
    if (!r.fits(params, 8)) return refuse("damaged: its parameter list runs past its end");
    for (uint32_t k = 0; k < params && r.ok(); ++k) {
        const uint32_t length = r.u32();
        const std::string name = r.text(length);
        const float value = r.f32();
        if (!r.ok()) break;
        const ParamDesc* d = findParam(name.c_str());
        if (!d || name.size() != std::strlen(d->name)) {
            std::snprintf(buf, sizeof buf, "holds a parameter this library does not know ('%.40s'): made by a newer "
                          "or another sandwater", name.c_str());
            return refuse(buf);
        }
        const uint32_t index = uint32_t(d - &paramDesc(0));
        if (seen[index]) {
            std::snprintf(buf, sizeof buf, "damaged: parameter '%s' appears twice", d->name);
            return refuse(buf);
        }
        seen[index] = true;
        setParam(s.params, *d, value);
    }
    for (bool b : seen) s.paramsMissing += b ? 0u : 1u;

    r.section("the counters");
    s.nextId = r.u32();
    s.sandBoxes = r.u32();
    s.flags = r.u32();
    s.lastSubsteps = r.u32();
    s.substepsTotal = r.u64();
    s.time = r.f64();
    s.waterEmitted = r.f64();
    s.waterAdded = r.f64();

    r.section("the faucets");
    const uint32_t faucets = r.u32();
    if (r.fits(faucets, 5)) s.faucets.resize(faucets);
    for (uint32_t k = 0; k < faucets && r.ok(); ++k) {
        SnapshotFaucet& f = s.faucets[k];
        f.generation = r.u32();
        f.live = r.u8() != 0;
        if (!f.live) continue;
        f.def.structSize = sizeof(swFaucetDef);
        f.def.position = r.vec();
        f.def.direction = r.vec();
        f.def.speed = r.f32();
        f.def.radius = r.f32();
        f.def.rate = r.f32();
        f.def.enabled = int(r.u32());
        f.pending = r.f64();
        f.emitted = r.u64();
        f.cursor = r.u32();
        r.words(f.order, r.u32());
        f.rngState = r.u64();
        f.rngInc = r.u64();
    }

    r.section("the colliders");
    const uint32_t colliders = r.u32();
    if (r.fits(colliders, 5)) s.colliders.resize(colliders);
    for (uint32_t k = 0; k < colliders && r.ok(); ++k) {
        SnapshotCollider& c = s.colliders[k];
        c.generation = r.u32();
        c.live = r.u8() != 0;
        if (!c.live) continue;
        c.def.structSize = sizeof(swColliderDef);
        const uint32_t shape = r.u32();
        if (r.ok() && (shape < SW_SHAPE_PLANE || shape > SW_SHAPE_CAPSULE)) {
            std::snprintf(buf, sizeof buf, "damaged: collider %u's shape %u is not one", k + 1, shape);
            return refuse(buf);
        }
        c.def.shape = swShape(shape);
        c.def.position = r.vec();
        c.def.rotation = r.quat();
        c.def.halfExtents = r.vec();
        c.def.radius = r.f32();
        c.def.halfHeight = r.f32();
        c.def.kinematic = int(r.u32());
        c.def.linearVelocity = r.vec();
        c.def.angularVelocity = r.vec();
        c.position = r.vec();
        c.rotation = r.quat();
        c.linearVelocity = r.vec();
        c.angularVelocity = r.vec();
        c.force = r.vec();
        c.torque = r.vec();
    }

    r.section("the particles");
    ParticleState& p = s.particles;
    const uint32_t n = r.u32();
    if (r.fits(n, 3 * 4 * 3 + 4 + 4 + 4 + 1 + 4)) {
        r.floats(p.position, 3 * uint64_t(n));
        r.floats(p.velocity, 3 * uint64_t(n));
        r.floats(p.omega, 3 * uint64_t(n));
        r.floats(p.radius, n);
        r.words(p.water, n);
        r.words(p.id, n);
        r.bytes(p.phase, n);
        r.words(p.contactCount, n);
    }
    const uint64_t contacts = r.u64();
    uint64_t counted = 0;
    for (uint32_t c : p.contactCount) counted += c;
    if (r.ok() && counted != contacts) {
        std::snprintf(buf, sizeof buf, "damaged: its grains list %llu contacts and %llu follow",
                      (unsigned long long)counted, (unsigned long long)contacts);
        return refuse(buf);
    }
    if (r.fits(contacts, kContactBytes)) {
        p.contacts.resize(size_t(contacts));
        for (ContactRecord& c : p.contacts) {
            c.key = r.u32();
            for (float& x : c.spring) x = r.f32();
            for (float& x : c.roll) x = r.f32();
        }
    }
    p.listsValid = r.u8() != 0;
    p.listReach = r.f32();
    p.listSkin = r.f32();
    p.listLife = r.u32();
    p.sinceSkinTry = r.u32();
    if (r.u8() != 0) r.floats(p.listFrom, 3 * uint64_t(n));
    p.listGrid = version >= 2 ? r.u32() : UINT32_MAX;  // version 1: lists of every particle
    if (!r.ok()) {
        std::snprintf(buf, sizeof buf, "damaged: %s end before their counts say", r.what());
        return refuse(buf);
    }
    if (r.left() != 0) {
        std::snprintf(buf, sizeof buf, "damaged: %zu bytes follow the particles", r.left());
        return refuse(buf);
    }
    return true;
}

}  // namespace sw
