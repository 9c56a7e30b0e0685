// A world's renderer: which context to draw in, and where the particles come from.
//
//   call                 world                         context                  particles
//   swWorld_Render       gl, SW_GL_CONTEXT_CURRENT     the caller's (the world's) its GL buffers
//   swWorld_Render       cpu, or gl with its own       the caller's             read and uploaded
//   swWorld_RenderImage  gl with its own context       the world's, bound       its GL buffers
//   swWorld_RenderImage  gl, SW_GL_CONTEXT_CURRENT     the caller's (the world's) its GL buffers
//   swWorld_RenderImage  cpu                           a headless one of ours   read and uploaded
//
// One Renderer per context it has drawn in, each freed in its own context when the world goes.
#include "core/world.h"
#include "core/world_renderer.h"

#include "platform/gl/egl_loader.h"
#include "platform/gl/gl_context.h"
#include "render/camera.h"
#include "render/renderer.h"

#include <cstring>

namespace sw {
namespace {

using render::Renderer;

void* eglProc(const char* name) { return reinterpret_cast<void*>(gl::eglLibrary().GetProcAddress(name)); }

// The EGLContext current on this thread, or null (none, another API, or no libEGL).
void* currentEglContext() { return gl::EglThreadState::capture().context(); }

class GlWorldRenderer final : public WorldRenderer {
public:
    explicit GlWorldRenderer(World& world) : world_(world) {}
    ~GlWorldRenderer() override;
    swResult render(const swRenderDef& def, uint32_t width, uint32_t height, uint8_t* rgba,
                    std::string& message) override;

private:
    render::Scene scene(const swRenderDef& def, uint32_t width, uint32_t height) const;
    // The loader for the caller's context: the render def's, else the world's, else EGL's.
    gl::GlProcLoader callerLoader(const swRenderDef& def, std::string& message) const;
    // The renderer in `slot`, made in the current context if there is none yet; null with message.
    Renderer* ready(std::unique_ptr<Renderer>& slot, gl::GlProcLoader loader, std::string& message);
    render::ParticleSource worldBuffers();
    render::ParticleSource copied(Renderer& renderer);
    void readParticles();
    swResult draw(Renderer& renderer, const render::Scene& scene, const render::ParticleSource& particles,
                  uint8_t* rgba, std::string& message);
    bool worldInCallersContext() const {
        return world_.info().backend == SW_BACKEND_GL && world_.glContextMode() == SW_GL_CONTEXT_CURRENT;
    }

    World& world_;
    std::unique_ptr<gl::GlContext> own_;       // headless, for images of a world without a GL context
    std::unique_ptr<Renderer> ownRenderer_;    // in own_
    std::unique_ptr<Renderer> worldRenderer_;  // in the gl world's context
    void* worldEglContext_ = nullptr;          // ... which is this EGLContext (null: not EGL, or ours)
    std::unique_ptr<Renderer> hostRenderer_;   // in the caller's context, for swWorld_Render of others
    void* hostEglContext_ = nullptr;
    gl::GlProcLoader hostLoader_ = nullptr;
    std::vector<uint32_t> words_;              // particles read from the backend, kUploadWords each
};

// Frees a renderer if its context is current here, else forgets its objects (they go with the
// context). `expected` is the EGLContext it was made in; null where that is unknown (a non-EGL host:
// the caller's word that the context is current is all there is).
void release(std::unique_ptr<Renderer>& renderer, void* expected) {
    if (!renderer) return;
    const bool here = renderer->contextCurrent() && (!expected || currentEglContext() == expected);
    if (!here) renderer->abandon();
    renderer.reset();
}

GlWorldRenderer::~GlWorldRenderer() {
    if (ownRenderer_) {
        gl::GlBindScope bind(*own_, nullptr);
        if (!bind.bound()) ownRenderer_->abandon();
        ownRenderer_.reset();
    }
    if (worldRenderer_) {
        if (worldInCallersContext()) {
            release(worldRenderer_, worldEglContext_);
        } else {  // the world's own context
            Backend& backend = world_.backend();
            const bool bound = backend.bind(nullptr);
            if (!bound) worldRenderer_->abandon();
            worldRenderer_.reset();
            if (bound) backend.unbind();
        }
    }
    release(hostRenderer_, hostEglContext_);
}

render::Scene GlWorldRenderer::scene(const swRenderDef& def, uint32_t width, uint32_t height) const {
    const swWorldInfo& info = world_.info();
    render::Scene s;
    s.domainMin = Eigen::Vector3f(info.domainMin.x, info.domainMin.y, info.domainMin.z);
    s.domainMax = Eigen::Vector3f(info.domainMax.x, info.domainMax.y, info.domainMax.z);
    s.camera = def.autoCamera ? render::autoCamera(s.domainMin, s.domainMax, float(width) / float(height)) : def.camera;
    s.lightDirection = Eigen::Vector3f(def.lightDirection.x, def.lightDirection.y, def.lightDirection.z).normalized();
    std::memcpy(s.background, def.background, sizeof s.background);
    s.layers = def.layers;
    s.width = width;
    s.height = height;
    s.R = info.particleRadius;
    s.wThreshold = world_.params().w_threshold;
    s.wMax = world_.params().w_max;
    s.colliders = world_.colliderShapes();
    if (def.engineCamera) {  // checked by the C API (render::engineCameraMatrices)
        s.engine = true;
        s.engineView = Eigen::Map<const Eigen::Matrix4f>(def.view);
        s.engineProjection = Eigen::Map<const Eigen::Matrix4f>(def.projection);
        s.depthConvention = def.depthConvention;
        s.sceneColourTexture = def.sceneColourTexture;
        s.linearOutput = def.linearOutput != 0;
    }
    return s;
}

gl::GlProcLoader GlWorldRenderer::callerLoader(const swRenderDef& def, std::string& message) const {
    if (def.glGetProcAddress) return def.glGetProcAddress;
    if (worldInCallersContext() && world_.glGetProcAddress()) return world_.glGetProcAddress();
    if (!gl::eglLibrary().ok()) {
        message = "no OpenGL entry point loader: swRenderDef.glGetProcAddress is NULL and " + gl::eglLibrary().error;
        return nullptr;
    }
    return eglProc;
}

Renderer* GlWorldRenderer::ready(std::unique_ptr<Renderer>& slot, gl::GlProcLoader loader, std::string& message) {
    if (slot) {
        if (slot->contextCurrent()) return slot.get();
        message = "no OpenGL context is current on this thread";
        return nullptr;
    }
    std::string error;
    slot = Renderer::create(loader, &error);
    if (!slot) message = error;
    return slot.get();
}

render::ParticleSource GlWorldRenderer::worldBuffers() {
    Backend& backend = world_.backend();
    render::ParticleSource s;
    auto stream = [&](swBufferType type, render::ParticleStream& out) {
        swGLBufferView v{};
        backend.glBuffer(type, v);
        out = render::ParticleStream{v.name, v.offset / 4, v.stride / 4};
        s.count = v.count;
    };
    stream(SW_BUFFER_POSITIONS, s.position);
    stream(SW_BUFFER_RADIUS, s.radius);
    stream(SW_BUFFER_WETNESS, s.wetness);
    stream(SW_BUFFER_PHASE, s.phase);
    stream(SW_BUFFER_IDS, s.id);
    return s;
}

void GlWorldRenderer::readParticles() {
    Backend& backend = world_.backend();
    const uint32_t n = backend.count();
    words_.assign(size_t(n) * render::kUploadWords, 0u);
    const swBufferView pos = backend.map(SW_BUFFER_POSITIONS), rad = backend.map(SW_BUFFER_RADIUS),
                       wet = backend.map(SW_BUFFER_WETNESS), phase = backend.map(SW_BUFFER_PHASE),
                       ids = backend.map(SW_BUFFER_IDS);
    auto at = [](const swBufferView& v, uint32_t i) { return static_cast<const char*>(v.data) + size_t(i) * v.stride; };
    for (uint32_t i = 0; i < n; ++i) {
        uint32_t* w = &words_[size_t(i) * render::kUploadWords];
        std::memcpy(w, at(pos, i), 12);
        std::memcpy(w + 3, at(rad, i), 4);
        std::memcpy(w + 4, at(wet, i), 4);
        w[5] = *reinterpret_cast<const uint8_t*>(at(phase, i));
        std::memcpy(w + 6, at(ids, i), 4);
    }
    const swBufferType types[] = {SW_BUFFER_POSITIONS, SW_BUFFER_RADIUS, SW_BUFFER_WETNESS, SW_BUFFER_PHASE,
                                  SW_BUFFER_IDS};
    for (swBufferType t : types) backend.unmap(t);
}

render::ParticleSource GlWorldRenderer::copied(Renderer& renderer) {
    return renderer.upload(words_.data(), uint32_t(words_.size() / render::kUploadWords));
}

swResult GlWorldRenderer::draw(Renderer& renderer, const render::Scene& scene, const render::ParticleSource& particles,
                               uint8_t* rgba, std::string& message) {
    std::string error;
    if (renderer.render(scene, particles, rgba, &error)) return SW_OK;
    message = error;
    if (error.rfind("sceneColourTexture", 0) == 0) return SW_ERROR_INVALID_ARGUMENT;  // not a texture here
    return error.find("out of GPU memory") != std::string::npos ? SW_ERROR_OUT_OF_MEMORY : SW_ERROR_BACKEND_UNAVAILABLE;
}

swResult GlWorldRenderer::render(const swRenderDef& def, uint32_t width, uint32_t height, uint8_t* rgba,
                                 std::string& message) {
    const render::Scene s = scene(def, width, height);
    const bool glWorld = world_.info().backend == SW_BACKEND_GL;

    if (worldInCallersContext()) {  // drawn where it lives, from its own buffers
        const gl::GlProcLoader loader = callerLoader(def, message);
        if (!loader) return SW_ERROR_BACKEND_UNAVAILABLE;
        const bool first = !worldRenderer_;
        Renderer* r = ready(worldRenderer_, loader, message);
        if (!r) return SW_ERROR_BACKEND_UNAVAILABLE;
        if (first) worldEglContext_ = currentEglContext();
        return draw(*r, s, worldBuffers(), rgba, message);
    }

    if (rgba && glWorld) {  // an image of a gl world: in its own context, made current for the call
        Backend& backend = world_.backend();
        if (!backend.bind(&message)) {
            message = "the gl world's context cannot be made current: " + message;
            return SW_ERROR_BACKEND_UNAVAILABLE;
        }
        Renderer* r = ready(worldRenderer_, eglProc, message);
        const swResult result = r ? draw(*r, s, worldBuffers(), rgba, message) : SW_ERROR_BACKEND_UNAVAILABLE;
        backend.unbind();
        return result;
    }

    if (rgba) {  // an image of a cpu world: in a headless context of ours, current only for the call
        if (!own_) {
            const gl::EglThreadState before = gl::EglThreadState::capture();
            std::string error;
            own_ = gl::GlContext::createHeadless(&error);  // current on creation: put back what was
            before.restore(nullptr);
            if (!own_) {
                message = "no headless OpenGL 4.3 context to render in: " + error;
                return SW_ERROR_BACKEND_UNAVAILABLE;
            }
        }
        readParticles();
        gl::GlBindScope bind(*own_, &message);
        if (!bind.bound()) return SW_ERROR_BACKEND_UNAVAILABLE;
        Renderer* r = ready(ownRenderer_, eglProc, message);
        if (!r) return SW_ERROR_BACKEND_UNAVAILABLE;
        return draw(*r, s, copied(*r), rgba, message);
    }

    // Into the caller's framebuffer, particles copied (a cpu world, or a gl world in its own context).
    const gl::GlProcLoader loader = callerLoader(def, message);
    if (!loader) return SW_ERROR_BACKEND_UNAVAILABLE;
    void* context = currentEglContext();
    if (hostRenderer_ && (context != hostEglContext_ || loader != hostLoader_)) {
        hostRenderer_->abandon();  // another context now: the old objects stay with the old one
        hostRenderer_.reset();
    }
    Renderer* r = ready(hostRenderer_, loader, message);
    if (!r) return SW_ERROR_BACKEND_UNAVAILABLE;
    hostEglContext_ = context;
    hostLoader_ = loader;
    readParticles();  // a gl world's own context is bound for this and the caller's put back
    return draw(*r, s, copied(*r), nullptr, message);
}

}  // namespace

std::unique_ptr<WorldRenderer> createGlWorldRenderer(World& world) { return std::make_unique<GlWorldRenderer>(world); }

}  // namespace sw
