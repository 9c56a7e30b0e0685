// The gl backend: the cpu backend's passes as compute shaders (shaders/*.comp), one dispatch or a
// few per pass, with a barrier between dispatches. Particle state lives in GPU buffers; the host
// keeps only the particle count, which it reads back after compaction. Every result is computed
// without float atomics, so two runs give the same bits.
#include "backends/gl/gl_backend.h"

#include "backends/gl/gl_compute.h"
#include "platform/gl/gl_context.h"
#include "backends/gl/shaders/bindings.h"
#include "model/model.h"
#include "sandwater_gl_shaders.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <new>

namespace sw {
namespace {

using namespace gl;

// The particle state that buildGrid reorders and compact shrinks, one buffer each.
struct StateSet {
    GlBuffer pos, vel, omega, water, info;
};

constexpr GLbitfield kStorageBarrier = GL_SHADER_STORAGE_BARRIER_BIT;
constexpr GLbitfield kReadBarrier = GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT;

class GlBackend final : public Backend {
public:
    GlBackend(std::unique_ptr<GlContext> context, const BackendOptions& o)
        : ctx_(std::move(context)), gl_(ctx_->gl()), cap_(o.capacity), maxContacts_(o.maxContactsPerGrain) {}

    bool init(std::string& message);

    const char* name() const override { return "gl"; }
    std::string renderer() const override { return ctx_->info().renderer; }
    uint32_t count() const override { return n_; }
    uint32_t threadCount() const override { return 1; }
    uint64_t bytesAllocated() const override { return bytes_; }
    uint32_t bytesPerParticle() const override { return perParticle_; }

    void append(const NewParticles& particles, const SimConstants& c) override;
    void buildGrid(const SimConstants& c) override;
    void density(const SimConstants& c) override;
    void forces(const SimConstants& c) override;
    void absorb(const SimConstants& c) override;
    void spread(const SimConstants& c) override;
    void integrate(const SimConstants& c) override;
    void compact(const SimConstants& c) override;
    void reduce(const SimConstants& c, Reduction& r) override;
    void prepareStep(const SimConstants& c, uint32_t substeps) override;
    void saveState(ParticleState& out) override;
    void loadState(const ParticleState& state, const SimConstants& c) override;
    void reserveReduce(uint32_t particles, uint32_t colliders) override {
        const size_t groups = (size_t(particles) + SW_WG_SIZE - 1) / SW_WG_SIZE;
        if (reduceRows_.size() < groups * SW_REDUCE_WORDS) reduceRows_.resize(groups * SW_REDUCE_WORDS);
        if (reduceLoads_.size() < 2 * size_t(colliders) * SW_LOAD_WORDS) reduceLoads_.resize(2 * size_t(colliders) * SW_LOAD_WORDS);
    }
    swBufferView map(swBufferType type) override;
    void unmap(swBufferType) override {}
    int readbackStart(uint32_t slot, uint32_t mask) override;
    bool readbackLanded(uint32_t slot) override;
    void readbackTake(uint32_t slot, swBufferType type, std::vector<uint8_t>& out) override;
    void readbackDrop(uint32_t slot) override;
    bool glBuffer(swBufferType type, swGLBufferView& out) override;
    bool passTimes(float* ms) override;
    ~GlBackend() override;

    bool bind(std::string* error) override;
    void unbind() override;

private:
    struct Program {
        ComputeProgram program;
        GLint count = -1, stage = -1, mode = -1, contacts = -1;
    };
    bool build(Program& p, const char* name, const char* embedded, std::string& message);
    void use(const Program& p, uint32_t stage = 0, uint32_t mode = 0) const;
    void dispatch(const Program& p, uint32_t count) const;  // then a storage barrier
    void ssbo(GLuint binding, const GlBuffer& buffer) const {
        gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, buffer.id());
    }
    void uploadConstants(const SimConstants& c);
    void uploadColliders(const SimConstants& c);
    void bindState(const StateSet& s) const;
    bool allocate(GlBuffer& buffer, size_t bytes, std::string* message);
    void moveState(const Program& p, uint32_t stage, const GlBuffer& order);
    void transfer(uint32_t mode, uint32_t firstStage, uint32_t lastStage);
    void removeAbsorbed();
    void clearFlags() const {
        const uint32_t zero = 0;
        gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, flags_.id());
        gl_.ClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
        gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    }
    bool isStatic() const { return maxContacts_ > 0; }
    void stamp(uint32_t pass);  // a GPU timestamp: pass starts now (SW_PASS_COUNT: substep ends)

    std::unique_ptr<GlContext> ctx_;
    const GlFunctions& gl_;
    uint32_t cap_ = 0, n_ = 0, fluid_ = 0, maxContacts_ = 0;
    uint64_t bytes_ = 0;
    uint32_t perParticle_ = 0;

    Program grid_, lists_, move_, density_, forces_, forcesStatic_, transfer_, integrate_, reduce_;
    GlPrefixSum scan_;

    StateSet state_[2];
    uint32_t cur_ = 0;           // state_[cur_] holds the particles
    GlBuffer xi_[2], roll_[2];   // contact slots; [curC_] current, [1 - curC_] history
    uint32_t curC_ = 0;
    GlBuffer acc_, spinAcc_, densityPressure_, nbr_, cellStart_, cell_, cellLocal_, perm_, permRaw_;
    GlBuffer role_, offer_, offered_, keep_, dest_, colliders_, flags_, partials_, ubo_;
    uint32_t cells_ = 0;
    bool absorbed_ = false;  // absorb ran this substep: compact has work to check
    bool maybeOverwet_ = true;  // false once the stats saw no giver of spread and no water came in since
    // Fluid without water may exist: only particles come in so (an add, a snapshot); absorb, which
    // is the only pass that takes water from fluid, needs grains to do it.
    bool maybeDryFluid_ = true;
    uint32_t overwetUnits_ = 0; // the w_threshold (in water units) of that count
    model::Uniforms constants_{};
    // GPU timestamps: query names, and which pass each one starts, since the last passTimes().
    std::vector<GLuint> queries_;
    std::vector<uint32_t> stampPass_;

    // Host copies for map(), one per buffer type so several can be mapped at once.
    std::vector<float> mapped4_[SW_BUFFER_COUNT_];
    // Read-backs: per slot, one staging buffer holding copies of the source buffers the mask needs
    // (positions vec4, velocities vec4, angular velocities vec4, info uvec2), back to back, and the
    // fence after the copies.
    enum Source { kPos, kVel, kOmega, kInfo, kSources };
    struct Readback {
        GlBuffer staging;
        GLsync fence = nullptr;
        uint32_t n = 0;
        size_t offset[kSources] = {};  // bytes into staging; SIZE_MAX where not copied
    };
    Readback readback_[2];
    std::vector<uint32_t> readbackWords_;
    int readbackHeld_ = -1;  // slot * kSources + source whose staged words readbackWords_ holds; -1: none
    std::vector<float> mappedF_[SW_BUFFER_COUNT_];
    std::vector<uint8_t> mappedPhase_;
    std::vector<uint32_t> mappedIds_, scratchU_;
    std::vector<uint32_t> reduceRows_, reduceLoads_;  // reduce's read-backs (reserveReduce)
};

bool GlBackend::build(Program& p, const char* name, const char* embedded, std::string& message) {
    std::string error;
    const std::string source = model::withGlslPrelude(embedded, SW_UBO_CONSTANTS);
    if (!p.program.build(gl_, name, source.c_str(), &error)) {
        message = "the gl backend's shader " + std::string(name) + " does not build on " + ctx_->info().renderer +
                  ": " + error;
        return false;
    }
    p.count = p.program.uniform("uCount");
    p.stage = p.program.uniform("uStage");
    p.mode = p.program.uniform("uMode");
    p.contacts = p.program.uniform("uContacts");
    return true;
}

bool GlBackend::allocate(GlBuffer& buffer, size_t bytes, std::string* message) {
    while (gl_.GetError() != GL_NO_ERROR) {
    }
    buffer.allocate(gl_, bytes);
    const GLenum e = gl_.GetError();
    if (e != GL_NO_ERROR) {
        if (message)
            *message = "the gl backend could not allocate " + std::to_string(bytes) + " bytes of GPU memory (GL error 0x" +
                       std::to_string(e) + ") for " + std::to_string(cap_) + " particles";
        return false;
    }
    bytes_ += bytes;
    return true;
}

bool GlBackend::init(std::string& message) {
    GlBindScope bound(*ctx_, nullptr);  // every public method binds the context for itself (nests)
    namespace s = gl::shaders;
    if (!build(grid_, "grid", s::grid, message) || !build(lists_, "neighbour_lists", s::neighbour_lists, message) ||
        !build(move_, "move", s::move, message) || !build(density_, "density", s::density, message) ||
        !build(forces_, "forces", s::forces, message) ||
        !build(forcesStatic_, "forces_static", s::forces_static, message) ||
        !build(transfer_, "transfer", s::transfer, message) || !build(integrate_, "integrate", s::integrate, message) ||
        !build(reduce_, "reduce", s::reduce, message))
        return false;
    std::string error;
    if (!scan_.init(gl_, &error)) {
        message = "the gl backend's prefix sum does not build: " + error;
        return false;
    }
    // Every per-particle buffer must fit in one shader storage block.
    GLint64 maxBlock = 0;
    gl_.GetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    const size_t n = std::max<uint32_t>(cap_, 1);
    const size_t K = std::max<uint32_t>(maxContacts_, 1);
    const size_t largest = std::max(n * SW_NBR_STRIDE * 4, isStatic() ? n * K * 16 : 0);
    if (maxBlock > 0 && largest > size_t(maxBlock)) {
        message = "maxParticles " + std::to_string(cap_) + " is too many for the gl backend on " +
                  ctx_->info().renderer + ": a buffer of " + std::to_string(largest) +
                  " bytes exceeds GL_MAX_SHADER_STORAGE_BLOCK_SIZE (" + std::to_string(maxBlock) + ")";
        return false;
    }
    size_t perParticle = 0;
    auto per = [&](GlBuffer& b, size_t bytesEach) {
        perParticle += bytesEach;
        return allocate(b, n * bytesEach, &message);
    };
    for (StateSet& set : state_)
        if (!per(set.pos, 16) || !per(set.vel, 16) || !per(set.omega, 16) || !per(set.water, 4) || !per(set.info, 8))
            return false;
    const size_t slotBytes = isStatic() ? K * 16 : 0;
    for (int k = 0; k < 2; ++k)
        if (!per(xi_[k], slotBytes) || !per(roll_[k], slotBytes)) return false;
    if (!per(acc_, 16) || !per(spinAcc_, 16) || !per(densityPressure_, 8) || !per(nbr_, SW_NBR_STRIDE * 4) ||
        !per(cell_, 4) || !per(cellLocal_, 4) || !per(perm_, 4) || !per(permRaw_, 4) || !per(role_, 4) ||
        !per(offer_, 16) || !per(offered_, 16) || !per(keep_, 4) || !per(dest_, 4))
        return false;
    perParticle_ = uint32_t(perParticle);
    const size_t groups = (n + SW_WG_SIZE - 1) / SW_WG_SIZE;
    if (!allocate(flags_, 16, &message) || !allocate(partials_, groups * SW_REDUCE_WORDS * 4, &message) ||
        !allocate(ubo_, sizeof(model::Uniforms), &message) || !allocate(colliders_, sizeof(model::Collider), &message))
        return false;
    const uint32_t zero[4] = {0, 0, 0, 0};
    flags_.upload(0, sizeof zero, zero);
    return true;
}

void GlBackend::use(const Program& p, uint32_t stage, uint32_t mode) const {
    gl_.UseProgram(p.program.id());
    if (p.stage >= 0) gl_.Uniform1ui(p.stage, stage);
    if (p.mode >= 0) gl_.Uniform1ui(p.mode, mode);
    if (p.contacts >= 0) gl_.Uniform1ui(p.contacts, isStatic() ? 1u : 0u);
}

void GlBackend::dispatch(const Program& p, uint32_t count) const {
    if (count == 0) return;
    if (p.count >= 0) gl_.Uniform1ui(p.count, count);
    const uint32_t groups = (count + SW_WG_SIZE - 1) / SW_WG_SIZE;
    const uint32_t x = std::min<uint32_t>(groups, 65535), y = (groups + x - 1) / x;
    gl_.DispatchCompute(x, y, 1);
    gl_.MemoryBarrier(kStorageBarrier);
}

// The context's own bind saves what the thread had current and the outermost unbind restores it.
bool GlBackend::bind(std::string* error) { return ctx_->bind(error); }

void GlBackend::unbind() { ctx_->unbind(); }

void GlBackend::bindState(const StateSet& s) const {
    ssbo(SW_BIND_POS, s.pos);
    ssbo(SW_BIND_VEL, s.vel);
    ssbo(SW_BIND_OMEGA, s.omega);
    ssbo(SW_BIND_WATER, s.water);
    ssbo(SW_BIND_INFO, s.info);
}

// The substep's constants as the core filled them (the model's block, plugin/model/uniforms.h),
// with this backend's particle count and contact slots; uploaded when they change.
void GlBackend::uploadConstants(const SimConstants& c) {
    model::Uniforms k = c.u;
    k.gridDims.w = n_;
    k.maxContacts = maxContacts_;
    if (std::memcmp(&k, &constants_, sizeof k) != 0) {
        constants_ = k;
        ubo_.upload(0, sizeof k, &k);
    }
    gl_.BindBufferBase(GL_UNIFORM_BUFFER, SW_UBO_CONSTANTS, ubo_.id());
}

// Colliders, twice a substep (kinematic ones move: forces sees them where they start, integrate
// where they end), in the model's layout as the core made them. The flags buffer holds their loads
// after the flags; it grows with them, which happens only between steps, after a reduce cleared it.
void GlBackend::uploadColliders(const SimConstants& c) {
    if (c.u.colliderCount == 0) return;
    const size_t bytes = size_t(c.u.colliderCount) * sizeof(model::Collider);
    if (colliders_.size() < bytes) {
        bytes_ -= colliders_.size();
        allocate(colliders_, bytes, nullptr);
    }
    colliders_.upload(0, bytes, c.modelColliders);
    const size_t flagBytes = (SW_FLAGS_LOAD_BASE + size_t(c.u.colliderCount) * 2 * SW_LOAD_WORDS) * 4;
    if (flags_.size() < flagBytes) {
        std::vector<uint32_t> kept(flags_.size() / 4);
        flags_.download(0, kept.size() * 4, kept.data());
        kept.resize(flagBytes / 4, 0u);
        bytes_ -= flags_.size();
        allocate(flags_, flagBytes, nullptr);
        flags_.upload(0, flagBytes, kept.data());
    }
}

GlBackend::~GlBackend() {
    GlBindScope bound(*ctx_, nullptr);
    if (bound.bound() && !queries_.empty()) gl_.DeleteQueries(GLsizei(queries_.size()), queries_.data());
    if (bound.bound())
        for (Readback& r : readback_)
            if (r.fence) gl_.DeleteSync(r.fence);
}

// The source buffer of each read-back type, and which word of its elements (x, y, z of a vec4 or
// the w alone; a uvec2's first or second word).
namespace {
struct ReadbackSource {
    int source;      // GlBackend::Source
    uint32_t first;  // the first word taken of each element
    uint32_t words;  // how many
};
ReadbackSource readbackSource(uint32_t type) {
    switch (type) {
        case SW_BUFFER_POSITIONS: return {0, 0, 3};
        case SW_BUFFER_RADIUS: return {0, 3, 1};
        case SW_BUFFER_VELOCITIES: return {1, 0, 3};
        case SW_BUFFER_WETNESS: return {1, 3, 1};
        case SW_BUFFER_ANGULAR_VELOCITIES: return {2, 0, 3};
        case SW_BUFFER_PHASE: return {3, 0, 1};
        case SW_BUFFER_IDS: return {3, 1, 1};
        default: return {-1, 0, 0};
    }
}
}  // namespace

int GlBackend::readbackStart(uint32_t slot, uint32_t mask) {
    GlBindScope bound(*ctx_, nullptr);
    if (!bound.bound()) return -1;
    if (readbackHeld_ / kSources == int(slot)) readbackHeld_ = -1;  // its staging is about to change
    Readback& r = readback_[slot];
    const StateSet& s = state_[cur_];
    const GlBuffer* sources[kSources] = {&s.pos, &s.vel, &s.omega, &s.info};
    const size_t elementBytes[kSources] = {16, 16, 16, 8};
    bool wanted[kSources] = {};
    for (uint32_t type = SW_BUFFER_POSITIONS; type < SW_BUFFER_COUNT_; ++type)
        if ((mask >> type) & 1u) wanted[readbackSource(type).source] = true;
    size_t bytes = 0;
    for (int k = 0; k < kSources; ++k) {
        r.offset[k] = wanted[k] ? bytes : SIZE_MAX;
        if (wanted[k]) bytes += size_t(n_) * elementBytes[k];
    }
    while (gl_.GetError() != GL_NO_ERROR) {
    }
    if (r.staging.size() < bytes || !r.staging.id()) {
        r.staging.allocate(gl_, std::max(bytes, r.staging.size() + r.staging.size() / 2));
        if (gl_.GetError() == GL_OUT_OF_MEMORY) {
            r.staging.reset();
            return -1;
        }
    }
    // Copies queued behind the steps so far (their shader writes made visible to buffer copies),
    // then a fence; flushed so that it signals without anyone waiting on it.
    GLint readBinding = 0, writeBinding = 0;  // the caller's context may be an engine's
    gl_.GetIntegerv(GL_COPY_READ_BUFFER, &readBinding);
    gl_.GetIntegerv(GL_COPY_WRITE_BUFFER, &writeBinding);
    gl_.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    gl_.BindBuffer(GL_COPY_WRITE_BUFFER, r.staging.id());
    for (int k = 0; k < kSources; ++k) {
        if (!wanted[k] || n_ == 0) continue;
        gl_.BindBuffer(GL_COPY_READ_BUFFER, sources[k]->id());
        gl_.CopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, GLintptr(r.offset[k]),
                              GLsizeiptr(size_t(n_) * elementBytes[k]));
    }
    gl_.BindBuffer(GL_COPY_READ_BUFFER, GLuint(readBinding));
    gl_.BindBuffer(GL_COPY_WRITE_BUFFER, GLuint(writeBinding));
    if (r.fence) gl_.DeleteSync(r.fence);
    r.fence = gl_.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl_.Flush();
    r.n = n_;
    return 1;
}

bool GlBackend::readbackLanded(uint32_t slot) {
    Readback& r = readback_[slot];
    if (!r.fence) return true;
    GlBindScope bound(*ctx_, nullptr);
    if (!bound.bound()) return false;
    const GLenum state = gl_.ClientWaitSync(r.fence, 0, 0);  // a timeout of 0: a look, never a wait
    return state == GL_ALREADY_SIGNALED || state == GL_CONDITION_SATISFIED || state == GL_WAIT_FAILED;
}

void GlBackend::readbackTake(uint32_t slot, swBufferType type, std::vector<uint8_t>& out) {
    Readback& r = readback_[slot];
    const ReadbackSource from = readbackSource(type);
    const uint32_t size = packedBufferSize(type);
    out.resize(size_t(r.n) * size);
    if (from.source < 0 || r.offset[from.source] == SIZE_MAX || r.n == 0) return;
    GlBindScope bound(*ctx_, nullptr);
    if (!bound.bound()) return;
    const uint32_t stride = from.source == kInfo ? 2 : 4;  // words per element
    const int held = int(slot) * kSources + from.source;
    if (readbackHeld_ != held) {  // positions and radius share a source, as velocities and wetness do
        readbackWords_.resize(size_t(r.n) * stride);
        r.staging.download(r.offset[from.source], readbackWords_.size() * 4, readbackWords_.data());  // landed: no wait
        readbackHeld_ = held;
    }
    for (uint32_t i = 0; i < r.n; ++i) {
        const uint32_t* element = &readbackWords_[size_t(i) * stride + from.first];
        if (type == SW_BUFFER_PHASE) out[i] = uint8_t(element[0]);
        else std::memcpy(out.data() + size_t(i) * size, element, size_t(from.words) * 4);
    }
}

void GlBackend::readbackDrop(uint32_t slot) {
    Readback& r = readback_[slot];
    readbackHeld_ = -1;  // the slot's next read-back stages other words
    if (!r.fence) return;
    GlBindScope bound(*ctx_, nullptr);
    if (bound.bound()) gl_.DeleteSync(r.fence);
    r.fence = nullptr;
}

// Everything a step's passes allocate, made before the first of them (they then allocate nothing,
// so a step never runs out of memory part-way): the timestamps of `substeps` (one a pass and one
// at each substep's end), the grid, the prefix sum's levels for the grid and for compaction.
void GlBackend::prepareStep(const SimConstants& c, uint32_t substeps) {
    constexpr size_t kStampsPerSubstep = SW_PASS_COUNT - SW_PASS_BUILD_GRID + 1;
    const size_t stamps = std::min<size_t>(size_t(1) << 16, stampPass_.size() + kStampsPerSubstep * substeps);
    GlBindScope bound(*ctx_, nullptr);
    stampPass_.reserve(stamps);
    if (queries_.size() < stamps) {
        const size_t k = queries_.size();
        queries_.resize(stamps);
        gl_.GenQueries(GLsizei(stamps - k), &queries_[k]);
    }
    const uint32_t cells = c.u.gridDims.x * c.u.gridDims.y * c.u.gridDims.z;
    if (cells != cells_ || cellStart_.size() == 0) {
        bytes_ -= cellStart_.size();
        allocate(cellStart_, (size_t(cells) + 1) * 4, nullptr);
        cells_ = cells;
    }
    scan_.reserve(std::max(cells + 1, cap_));
}

void GlBackend::stamp(uint32_t pass) {
    const size_t k = stampPass_.size();
    if (k >= 1u << 16) return;  // a very long step: later passes are not timed
    if (k == queries_.size()) {
        const size_t grow = std::max<size_t>(64, queries_.size());
        queries_.resize(queries_.size() + grow);
        gl_.GenQueries(GLsizei(grow), &queries_[k]);
    }
    gl_.QueryCounter(queries_[k], GL_TIMESTAMP);
    stampPass_.push_back(pass);
}

bool GlBackend::passTimes(float* ms) {
    std::fill(ms, ms + SW_PASS_COUNT, 0.0f);
    GlBindScope bound(*ctx_, nullptr);
    if (!bound.bound()) return false;
    GLuint64 previous = 0;
    for (size_t k = 0; k < stampPass_.size(); ++k) {
        GLuint64 t = 0;
        gl_.GetQueryObjectui64v(queries_[k], GL_QUERY_RESULT, &t);
        if (k > 0 && stampPass_[k - 1] < SW_PASS_COUNT && t >= previous)
            ms[stampPass_[k - 1]] += float(double(t - previous) * 1e-6);
        previous = t;
    }
    stampPass_.clear();
    return true;
}

// ------------------------------------------------------------------ emit

void GlBackend::append(const NewParticles& in, const SimConstants& c) {
    model::Physics m{c.u};
    const uint32_t k = in.size();
    if (k == 0) return;
    GlBindScope bound(*ctx_, nullptr);
    std::vector<float> pos(4 * size_t(k)), vel(4 * size_t(k)), omega(4 * size_t(k), 0.0f);
    std::vector<uint32_t> water(k), info(2 * size_t(k));
    for (uint32_t a = 0; a < k; ++a) {
        const uint32_t units = toWaterUnits(in.wetness[a]);
        const float wet = fromWaterUnits(units);
        const bool fluid = in.phase[a] == SW_PHASE_FLUID;
        for (int d = 0; d < 3; ++d) {
            pos[4 * a + d] = in.positions[3 * a + d];
            vel[4 * a + d] = in.velocities[3 * a + d];
        }
        pos[4 * a + 3] = fluid ? c.u.fluidRadius : m.grainRadius(wet);
        vel[4 * a + 3] = wet;
        water[a] = units;
        info[2 * a] = in.phase[a];
        info[2 * a + 1] = in.ids[a];
        fluid_ += fluid ? 1u : 0u;
        if (!fluid && units > toWaterUnits(c.u.w_threshold)) maybeOverwet_ = true;
        if (fluid && units == 0) maybeDryFluid_ = true;
    }
    StateSet& s = state_[cur_];
    s.pos.upload(size_t(n_) * 16, pos.size() * 4, pos.data());
    s.vel.upload(size_t(n_) * 16, vel.size() * 4, vel.data());
    s.omega.upload(size_t(n_) * 16, omega.size() * 4, omega.data());
    s.water.upload(size_t(n_) * 4, water.size() * 4, water.data());
    s.info.upload(size_t(n_) * 8, info.size() * 4, info.data());
    if (isStatic()) {  // empty contact lists: the end marker in every slot
        std::vector<uint32_t> slots(size_t(k) * maxContacts_ * 4, 0u);
        for (size_t q = 3; q < slots.size(); q += 4) slots[q] = SW_NO_CONTACT;
        xi_[curC_].upload(size_t(n_) * maxContacts_ * 16, slots.size() * 4, slots.data());
    }
    n_ += k;
}

// ------------------------------------------------------------------ pass: build grid

void GlBackend::moveState(const Program& p, uint32_t stage, const GlBuffer& order) {
    const StateSet& from = state_[cur_];
    const StateSet& to = state_[1 - cur_];
    bindState(from);
    ssbo(SW_BIND_POS_OUT, to.pos);
    ssbo(SW_BIND_VEL_OUT, to.vel);
    ssbo(SW_BIND_OMEGA_OUT, to.omega);
    ssbo(SW_BIND_WATER_OUT, to.water);
    ssbo(SW_BIND_INFO_OUT, to.info);
    ssbo(SW_BIND_ORDER, order);
    ssbo(SW_BIND_KEEP, keep_);
    ssbo(SW_BIND_CUR_XI, xi_[curC_]);
    ssbo(SW_BIND_CUR_ROLL, roll_[curC_]);
    ssbo(SW_BIND_HIST_XI, xi_[1 - curC_]);
    ssbo(SW_BIND_HIST_ROLL, roll_[1 - curC_]);
    use(p, stage);
    dispatch(p, n_);
    cur_ = 1 - cur_;
}

void GlBackend::buildGrid(const SimConstants& c) {
    GlBindScope bound(*ctx_, nullptr);
    stamp(SW_PASS_BUILD_GRID);
    uploadConstants(c);
    uploadColliders(c);
    if (n_ == 0) return;
    const uint32_t cells = cells_;  // the grid prepareStep made for these constants
    const uint32_t zero = 0;
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, cellStart_.id());
    gl_.ClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    ssbo(SW_BIND_POS, state_[cur_].pos);
    ssbo(SW_BIND_CELL, cell_);
    ssbo(SW_BIND_CELL_LOCAL, cellLocal_);
    ssbo(SW_BIND_PERM, perm_);
    ssbo(SW_BIND_PERM_RAW, permRaw_);
    ssbo(SW_BIND_CELL_START, cellStart_);
    use(grid_, 0);
    dispatch(grid_, n_);  // cells and counts
    scan_.scan(cellStart_.id(), cellStart_.id(), cells + 1);
    ssbo(SW_BIND_CELL_START, cellStart_);  // the scan rebinds the low binding points
    ssbo(SW_BIND_POS, state_[cur_].pos);
    ssbo(SW_BIND_CELL, cell_);
    ssbo(SW_BIND_CELL_LOCAL, cellLocal_);
    use(grid_, 1);
    dispatch(grid_, n_);  // unordered scatter
    use(grid_, 2);
    dispatch(grid_, n_);  // stable ranks
    moveState(move_, 0, perm_);
    ssbo(SW_BIND_POS, state_[cur_].pos);
    ssbo(SW_BIND_NBR, nbr_);
    ssbo(SW_BIND_CELL_START, cellStart_);
    ssbo(SW_BIND_FLAGS, flags_);
    use(lists_);
    dispatch(lists_, n_);
}

// ------------------------------------------------------------------ passes: density, forces

void GlBackend::density(const SimConstants&) {
    GlBindScope bound(*ctx_, nullptr);
    stamp(SW_PASS_DENSITY);
    if (n_ == 0 || fluid_ == 0) return;
    bindState(state_[cur_]);
    ssbo(SW_BIND_DENSITY, densityPressure_);
    ssbo(SW_BIND_NBR, nbr_);
    ssbo(SW_BIND_CELL_START, cellStart_);
    ssbo(SW_BIND_COLLIDERS, colliders_);
    use(density_);
    dispatch(density_, n_);
}

void GlBackend::forces(const SimConstants& c) {
    GlBindScope bound(*ctx_, nullptr);
    stamp(SW_PASS_FORCES);
    if (n_ == 0) return;
    bindState(state_[cur_]);
    ssbo(SW_BIND_ACC, acc_);
    ssbo(SW_BIND_SPIN_ACC, spinAcc_);
    ssbo(SW_BIND_DENSITY, densityPressure_);
    ssbo(SW_BIND_NBR, nbr_);
    ssbo(SW_BIND_CELL_START, cellStart_);
    ssbo(SW_BIND_COLLIDERS, colliders_);
    ssbo(SW_BIND_FLAGS, flags_);
    ssbo(SW_BIND_HIST_XI, xi_[1 - curC_]);
    ssbo(SW_BIND_HIST_ROLL, roll_[1 - curC_]);
    ssbo(SW_BIND_CUR_XI, xi_[curC_]);
    ssbo(SW_BIND_CUR_ROLL, roll_[curC_]);
    use(forces_);
    dispatch(forces_, n_);
    if (c.model == SW_MODEL_STATIC && isStatic()) {
        use(forcesStatic_);
        dispatch(forcesStatic_, n_);
    }
}

// ------------------------------------------------------------------ passes: absorb, spread

void GlBackend::transfer(uint32_t mode, uint32_t firstStage, uint32_t lastStage) {
    bindState(state_[cur_]);
    ssbo(SW_BIND_ROLE, role_);
    ssbo(SW_BIND_OFFER, offer_);
    ssbo(SW_BIND_OFFERED, offered_);
    ssbo(SW_BIND_NBR, nbr_);
    ssbo(SW_BIND_CELL_START, cellStart_);
    ssbo(SW_BIND_KEEP_T, keep_);
    for (uint32_t stage = firstStage; stage <= lastStage; ++stage) {
        use(transfer_, stage, mode);
        dispatch(transfer_, n_);
    }
}

void GlBackend::absorb(const SimConstants&) {
    absorbed_ = false;
    GlBindScope bound(*ctx_, nullptr);
    stamp(SW_PASS_ABSORB);
    if (n_ == 0 || fluid_ == 0) return;
    if (fluid_ == n_) {  // no grains: nothing is absorbed, so the cpu's pass marks only fluid come in dry
        if (!maybeDryFluid_) return;
        transfer(0, 4, 4);  // keep alone, once
        maybeDryFluid_ = false;
        absorbed_ = true;
        return;
    }
    transfer(0, 0, 4);  // roles, count, gather, settle, keep
    absorbed_ = true;
    maybeOverwet_ = true;
}

void GlBackend::spread(const SimConstants& c) {
    const double rate = model::Physics{c.u}.spreadRate();
    GlBindScope bound(*ctx_, nullptr);
    stamp(SW_PASS_SPREAD);
    // Only overwet grains give: none can exist unless the last stats saw one or water came in since.
    if (toWaterUnits(c.u.w_threshold) != overwetUnits_) maybeOverwet_ = true;  // the threshold moved
    if (n_ == 0 || rate <= 0.0 || fluid_ == n_ || !maybeOverwet_) return;
    transfer(1, 0, 3);
}

// ------------------------------------------------------------------ pass: integrate

void GlBackend::integrate(const SimConstants& c) {
    GlBindScope bound(*ctx_, nullptr);
    stamp(SW_PASS_INTEGRATE);
    if (n_ == 0) return;
    uploadColliders(c);  // where they stand at the substep's end
    bindState(state_[cur_]);
    ssbo(SW_BIND_ACC, acc_);
    ssbo(SW_BIND_SPIN_ACC, spinAcc_);
    ssbo(SW_BIND_COLLIDERS, colliders_);
    ssbo(SW_BIND_FLAGS, flags_);
    use(integrate_);
    dispatch(integrate_, n_);
}

// ------------------------------------------------------------------ pass: compact

void GlBackend::compact(const SimConstants&) {
    GlBindScope bound(*ctx_, nullptr);
    stamp(SW_PASS_COMPACT);
    if (absorbed_) removeAbsorbed();
    stamp(SW_PASS_COUNT);
}

void GlBackend::removeAbsorbed() {
    absorbed_ = false;
    scan_.scan(keep_.id(), dest_.id(), n_);
    uint32_t kept = n_;
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, scan_.totalBuffer());
    gl_.GetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof kept, &kept);  // the total is at offset 0
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    if (kept == n_) return;
    moveState(move_, 1, dest_);
    curC_ = 1 - curC_;  // the moved slots are in the history buffers: they become current
    fluid_ -= n_ - kept;
    n_ = kept;
}

// ------------------------------------------------------------------ snapshots

// The particles in their order now, and the contact slots of the last substep (the current ones),
// each grain's in the order it met its contacts. No lists live between substeps here.
void GlBackend::saveState(ParticleState& s) {
    s = ParticleState{};
    const uint32_t n = n_;
    GlBindScope bound(*ctx_, nullptr);
    gl_.MemoryBarrier(kReadBarrier);
    const StateSet& st = state_[cur_];
    std::vector<float> pos(4 * size_t(n) + 4), vel(4 * size_t(n) + 4), omega(4 * size_t(n) + 4);
    std::vector<uint32_t> info(2 * size_t(n) + 2);
    s.water.resize(n);
    if (n > 0) {
        st.pos.download(0, size_t(n) * 16, pos.data());
        st.vel.download(0, size_t(n) * 16, vel.data());
        st.omega.download(0, size_t(n) * 16, omega.data());
        st.water.download(0, size_t(n) * 4, s.water.data());
        st.info.download(0, size_t(n) * 8, info.data());
    }
    s.position.resize(3 * size_t(n));
    s.velocity.resize(3 * size_t(n));
    s.omega.resize(3 * size_t(n));
    s.radius.resize(n);
    s.id.resize(n);
    s.phase.resize(n);
    for (uint32_t i = 0; i < n; ++i) {
        for (int a = 0; a < 3; ++a) {
            s.position[3 * size_t(i) + a] = pos[4 * size_t(i) + a];
            s.velocity[3 * size_t(i) + a] = vel[4 * size_t(i) + a];
            s.omega[3 * size_t(i) + a] = omega[4 * size_t(i) + a];
        }
        s.radius[i] = pos[4 * size_t(i) + 3];
        s.phase[i] = uint8_t(info[2 * size_t(i)]);
        s.id[i] = info[2 * size_t(i) + 1];
    }
    s.contactCount.assign(n, 0u);
    if (!isStatic() || n == 0) return;
    const size_t slots = size_t(n) * maxContacts_;
    std::vector<uint32_t> xi(4 * slots);
    std::vector<float> roll(4 * slots);
    xi_[curC_].download(0, slots * 16, xi.data());
    roll_[curC_].download(0, slots * 16, roll.data());
    for (uint32_t i = 0; i < n; ++i) {
        if (s.phase[i] != SW_PHASE_SAND) continue;
        for (uint32_t k = 0; k < maxContacts_; ++k) {
            const size_t q = size_t(i) * maxContacts_ + k;
            if (xi[4 * q + 3] == SW_NO_CONTACT) break;
            ContactRecord r;
            r.key = xi[4 * q + 3];
            std::memcpy(r.spring, &xi[4 * q], sizeof r.spring);
            std::copy(&roll[4 * q], &roll[4 * q] + 3, r.roll);
            s.contacts.push_back(r);
            ++s.contactCount[i];
        }
    }
}

void GlBackend::loadState(const ParticleState& s, const SimConstants&) {
    const uint32_t n = s.size();
    GlBindScope bound(*ctx_, nullptr);
    std::vector<float> pos(4 * size_t(n)), vel(4 * size_t(n)), omega(4 * size_t(n), 0.0f);
    std::vector<uint32_t> info(2 * size_t(n));
    fluid_ = 0;
    for (uint32_t i = 0; i < n; ++i) {
        for (int a = 0; a < 3; ++a) {
            pos[4 * size_t(i) + a] = s.position[3 * size_t(i) + a];
            vel[4 * size_t(i) + a] = s.velocity[3 * size_t(i) + a];
            omega[4 * size_t(i) + a] = s.omega[3 * size_t(i) + a];
        }
        pos[4 * size_t(i) + 3] = s.radius[i];
        vel[4 * size_t(i) + 3] = fromWaterUnits(s.water[i]);
        info[2 * size_t(i)] = s.phase[i];
        info[2 * size_t(i) + 1] = s.id[i];
        fluid_ += s.phase[i] == SW_PHASE_FLUID ? 1u : 0u;
    }
    StateSet& st = state_[cur_];
    if (n > 0) {
        st.pos.upload(0, pos.size() * 4, pos.data());
        st.vel.upload(0, vel.size() * 4, vel.data());
        st.omega.upload(0, omega.size() * 4, omega.data());
        st.water.upload(0, size_t(n) * 4, s.water.data());
        st.info.upload(0, info.size() * 4, info.data());
    }
    n_ = n;
    maybeOverwet_ = true;
    maybeDryFluid_ = true;
    absorbed_ = false;
    if (isStatic() && n > 0) {
        // Each grain's contacts into its slots, in the snapshot's order, as many as fit.
        const size_t slots = size_t(n) * maxContacts_;
        std::vector<uint32_t> xi(4 * slots, 0u);
        std::vector<float> roll(4 * slots, 0.0f);
        for (size_t q = 0; q < slots; ++q) xi[4 * q + 3] = SW_NO_CONTACT;
        bool cut = false;
        size_t at = 0;
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t count = s.contactCount.empty() ? 0u : s.contactCount[i];
            uint32_t kept = 0;
            for (uint32_t k = 0; k < count; ++k) {
                if (s.phase[i] != SW_PHASE_SAND) break;
                if (kept == maxContacts_) {
                    cut = true;
                    break;
                }
                const ContactRecord& r = s.contacts[at + k];
                const size_t q = size_t(i) * maxContacts_ + kept++;
                std::memcpy(&xi[4 * q], r.spring, sizeof r.spring);
                xi[4 * q + 3] = r.key;
                std::copy(r.roll, r.roll + 3, &roll[4 * q]);
            }
            at += count;
        }
        xi_[curC_].upload(0, xi.size() * 4, xi.data());
        roll_[curC_].upload(0, roll.size() * 4, roll.data());
        clearFlags();
        if (cut) {
            const uint32_t flag = SW_FLAG_CONTACT_CAPACITY;
            gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, flags_.id());
            gl_.BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, 4, &flag);
            gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
        }
    } else {
        clearFlags();
    }
}

// ------------------------------------------------------------------ reduction and views

void GlBackend::reduce(const SimConstants& c, Reduction& r) {
    r.clear();
    r.particles = n_;
    reserveReduce(n_, c.u.colliderCount);  // a no-op where the world reserved it first
    GlBindScope bound(*ctx_, nullptr);
    if (!bound.bound()) return;
    uploadConstants(c);  // w_threshold as of now (the colliders are not read here)
    // The colliders' loads since the last reduce (64-bit lo, hi words), cleared with the flags below.
    const size_t loadWords = std::min<size_t>(size_t(c.u.colliderCount) * SW_LOAD_WORDS,
                                              (flags_.size() / 4 - SW_FLAGS_LOAD_BASE) / 2);
    if (loadWords > 0) {
        gl_.MemoryBarrier(kReadBarrier);
        uint32_t* words = reduceLoads_.data();
        flags_.download(SW_FLAGS_LOAD_BASE * 4, 2 * loadWords * 4, words);
        r.colliderLoads.resize(loadWords);
        for (size_t k = 0; k < loadWords; ++k)
            r.colliderLoads[k] = int64_t(uint64_t(words[2 * k]) | (uint64_t(words[2 * k + 1]) << 32));
    }
    if (n_ == 0) {  // nothing ran, but flags from earlier steps may wait
        uint32_t flags[4] = {0, 0, 0, 0};
        flags_.download(0, sizeof flags, flags);
        clearFlags();
        r.flags = flags[0];
        return;
    }
    bindState(state_[cur_]);
    ssbo(SW_BIND_PARTIALS, partials_);
    ssbo(SW_BIND_FLAGS, flags_);  // group 0 copies the flags into its row: one read-back for both
    use(reduce_);
    gl_.Uniform1ui(reduce_.count, n_);
    const uint32_t groups = (n_ + SW_WG_SIZE - 1) / SW_WG_SIZE;
    const uint32_t x = std::min<uint32_t>(groups, 65535), y = (groups + x - 1) / x;
    gl_.DispatchCompute(x, y, 1);
    gl_.MemoryBarrier(kReadBarrier);
    const uint32_t* rows = reduceRows_.data();
    partials_.download(0, size_t(groups) * SW_REDUCE_WORDS * 4, reduceRows_.data());
    uint64_t total = 0, inSand = 0, givers = 0;
    float maxSpeed2 = 0.0f;
    for (uint32_t g = 0; g < groups; ++g) {
        const uint32_t* w = &rows[size_t(g) * SW_REDUCE_WORDS];
        r.fluid += w[0];
        r.sand += w[1];
        r.dry += w[2];
        r.wet += w[3];
        r.overwet += w[4];
        total += uint64_t(w[5]) | (uint64_t(w[6]) << 32);
        inSand += uint64_t(w[7]) | (uint64_t(w[8]) << 32);
        float s2;
        std::memcpy(&s2, &w[9], 4);
        maxSpeed2 = std::max(maxSpeed2, s2);
        givers += w[10];
        r.wettestGrain = std::max(r.wettestGrain, w[11]);
    }
    r.flags = rows[SW_REDUCE_WORDS - 1];  // group 0's last word
    clearFlags();
    fluid_ = r.fluid;
    maybeOverwet_ = givers > 0;
    overwetUnits_ = toWaterUnits(c.u.w_threshold);
    r.waterTotal = double(total) * kWaterUnit;
    r.waterInSand = double(inSand) * kWaterUnit;
    r.maxSpeed = std::sqrt(maxSpeed2);
}

swBufferView GlBackend::map(swBufferType type) {
    swBufferView v{nullptr, n_, 0};
    GlBindScope bound(*ctx_, nullptr);
    if (!bound.bound()) return v;
    gl_.MemoryBarrier(kReadBarrier);
    const StateSet& s = state_[cur_];
    const size_t t = size_t(type);
    auto vec4s = [&](const GlBuffer& b, bool zeroW) {
        std::vector<float>& out = mapped4_[t];
        out.resize(size_t(n_) * 4 + 4);  // never empty: data stays non-null
        b.download(0, size_t(n_) * 16, out.data());
        if (zeroW)
            for (uint32_t i = 0; i < n_; ++i) out[4 * size_t(i) + 3] = 0.0f;
        v.data = out.data();
        v.stride = 16;
    };
    auto wOf = [&](const GlBuffer& b) {  // the 4th float of each vec4
        std::vector<float>& tmp = mapped4_[t];
        tmp.resize(size_t(n_) * 4 + 4);
        b.download(0, size_t(n_) * 16, tmp.data());
        std::vector<float>& out = mappedF_[t];
        out.resize(size_t(n_) + 1);
        for (uint32_t i = 0; i < n_; ++i) out[i] = tmp[4 * size_t(i) + 3];
        v.data = out.data();
        v.stride = 4;
    };
    auto infoWord = [&](uint32_t word) {
        scratchU_.resize(size_t(n_) * 2 + 2);
        s.info.download(0, size_t(n_) * 8, scratchU_.data());
        if (word == 0) {
            mappedPhase_.resize(size_t(n_) + 1);
            for (uint32_t i = 0; i < n_; ++i) mappedPhase_[i] = uint8_t(scratchU_[2 * size_t(i)]);
            v.data = mappedPhase_.data();
            v.stride = 1;
        } else {
            mappedIds_.resize(size_t(n_) + 1);
            for (uint32_t i = 0; i < n_; ++i) mappedIds_[i] = scratchU_[2 * size_t(i) + 1];
            v.data = mappedIds_.data();
            v.stride = 4;
        }
    };
    switch (type) {
        case SW_BUFFER_POSITIONS: vec4s(s.pos, true); break;
        case SW_BUFFER_VELOCITIES: vec4s(s.vel, true); break;
        case SW_BUFFER_ANGULAR_VELOCITIES: vec4s(s.omega, true); break;
        case SW_BUFFER_WETNESS: wOf(s.vel); break;
        case SW_BUFFER_RADIUS: wOf(s.pos); break;
        case SW_BUFFER_PHASE: infoWord(0); break;
        case SW_BUFFER_IDS: infoWord(1); break;
        default: break;
    }
    return v;
}

bool GlBackend::glBuffer(swBufferType type, swGLBufferView& out) {
    const StateSet& s = state_[cur_];
    out = swGLBufferView{0, 0, n_, 16};
    switch (type) {
        case SW_BUFFER_POSITIONS: out.name = s.pos.id(); break;
        case SW_BUFFER_VELOCITIES: out.name = s.vel.id(); break;
        case SW_BUFFER_ANGULAR_VELOCITIES: out.name = s.omega.id(); break;
        case SW_BUFFER_WETNESS: out.name = s.vel.id(); out.offset = 12; break;
        case SW_BUFFER_RADIUS: out.name = s.pos.id(); out.offset = 12; break;
        case SW_BUFFER_PHASE: out.name = s.info.id(); out.stride = 8; break;
        case SW_BUFFER_IDS: out.name = s.info.id(); out.offset = 4; out.stride = 8; break;
        default: return false;
    }
    // Work still in flight finishes before anyone reads the buffer.
    GlBindScope bound(*ctx_, nullptr);
    if (bound.bound()) gl_.MemoryBarrier(GL_ALL_BARRIER_BITS);
    return true;
}

}  // namespace

std::unique_ptr<Backend> createGlBackend(const BackendOptions& options, std::string& message, bool& outOfMemory) {
    std::string error;
    std::unique_ptr<GlContext> context;
    if (options.glContext == SW_GL_CONTEXT_CURRENT) {
        context = GlContext::adoptCurrent(options.glGetProcAddress, &error);
        if (!context) {
            message = "the gl backend cannot use the caller's context: " + error;
            return nullptr;
        }
    }
    // An own context becomes current where it is made; put back what the caller had current once
    // the backend is built, so that the world can then be used from any one thread at a time.
    const EglThreadState before = EglThreadState::capture();
    if (options.glContext != SW_GL_CONTEXT_CURRENT) {
        context = GlContext::createHeadless(&error);
        if (!context) {
            message = "the gl backend has no OpenGL 4.3 context: " + error;
            return nullptr;
        }
    }
    const bool owned = context->owned();
    try {
        auto backend = std::make_unique<GlBackend>(std::move(context), options);
        const bool ok = backend->init(message);
        if (!ok) backend.reset();  // its GL objects go while its context is still current
        if (owned) before.restore(nullptr);
        return backend;
    } catch (const std::bad_alloc&) {
        message = "out of memory creating the gl backend for " + std::to_string(options.capacity) + " particles";
        outOfMemory = true;
        return nullptr;
    }
}

}  // namespace sw
