#include "render/renderer.h"

#include "render/camera.h"
#include "render/shaders/render_bindings.h"
#include "sandwater_render_shaders.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>

namespace sw::render {
namespace {

using namespace gl;

// The frame block of common.glsl (std140: four matrices, then vec4s and uvec4s).
struct FrameBlock {
    float view[16], projection[16], inverseView[16], inverseProjection[16];
    float eye[4], light[4], viewport[4], background[4], wet[4], domainMin[4], domainMax[4], clip[4];
    uint32_t position[4], radius[4], wetness[4], phase[4], id[4], layers[4];
};
static_assert(sizeof(FrameBlock) == 4 * 64 + 8 * 16 + 6 * 16, "std140 layout of the frame block");

constexpr float kAmbient = 0.32f;                 // share of the light that is ambient
constexpr float kFluidSpriteRadius = 0.75f;       // water sprites, in grain radii (fluid spacing is R)
constexpr float kSmoothingRadius = 2.0f;          // bilateral reach, in water sprite radii
constexpr int kSmoothingIterations = 2;
constexpr float kOcclusionRadius = 4.0f;          // SSAO reach, in grain radii
const Eigen::Vector3f kGroundAlbedo(0.30f, 0.30f, 0.31f);
const Eigen::Vector3f kColliderAlbedo(0.24f, 0.32f, 0.46f);  // blue steel, unlike sand and floor

// Every piece of GL state render() changes, recorded at construction and put back at destruction,
// so that the caller's context (an engine's, or the gl backend's) is as it was.
class StateGuard {
public:
    StateGuard(const GlFunctions& gl, const GlDrawFunctions& d, bool clipControl)
        : gl_(gl), d_(d), clipControl_(clipControl) {
        if (clipControl) {
            gl.GetIntegerv(GL_CLIP_ORIGIN, &clipOrigin_);
            gl.GetIntegerv(GL_CLIP_DEPTH_MODE, &clipDepth_);
        }
        gl.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
        gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
        gl.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer_);
        gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFbo_);
        gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFbo_);
        gl.GetIntegerv(GL_RENDERBUFFER_BINDING, &renderbuffer_);
        gl.GetIntegerv(GL_VIEWPORT, viewport_);
        for (size_t i = 0; i < kCaps; ++i) enabled_[i] = d.IsEnabled(kCapList[i]);
        gl.GetIntegerv(GL_DEPTH_FUNC, &depthFunc_);
        d.GetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
        d.GetFloatv(GL_DEPTH_RANGE, depthRange_);
        d.GetBooleanv(GL_COLOR_WRITEMASK, colourMask_);
        gl.GetIntegerv(GL_BLEND_SRC_RGB, &blend_[0]);
        gl.GetIntegerv(GL_BLEND_DST_RGB, &blend_[1]);
        gl.GetIntegerv(GL_BLEND_SRC_ALPHA, &blend_[2]);
        gl.GetIntegerv(GL_BLEND_DST_ALPHA, &blend_[3]);
        gl.GetIntegerv(GL_BLEND_EQUATION_RGB, &blendEquation_[0]);
        gl.GetIntegerv(GL_BLEND_EQUATION_ALPHA, &blendEquation_[1]);
        gl.GetIntegerv(GL_POLYGON_MODE, polygonMode_);
        gl.GetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
        for (GLuint u = 0; u < SW_RENDER_TEX_COUNT; ++u) {
            d.ActiveTexture(GL_TEXTURE0 + u);
            gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &textures_[u]);
            gl.GetIntegerv(GL_SAMPLER_BINDING, &samplers_[u]);
        }
        for (GLuint i = 0; i < kStorage; ++i) {
            gl.GetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, i, &storage_[i].name);
            d.GetInteger64i_v(GL_SHADER_STORAGE_BUFFER_START, i, &storage_[i].start);
            d.GetInteger64i_v(GL_SHADER_STORAGE_BUFFER_SIZE, i, &storage_[i].size);
        }
        gl.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, SW_RENDER_UBO_FRAME, &uniform_.name);
        d.GetInteger64i_v(GL_UNIFORM_BUFFER_START, SW_RENDER_UBO_FRAME, &uniform_.start);
        d.GetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, SW_RENDER_UBO_FRAME, &uniform_.size);
        gl.GetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &genericStorage_);
        gl.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &genericUniform_);
        gl.GetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &packBuffer_);
        gl.GetIntegerv(GL_PACK_ALIGNMENT, &pack_[0]);
        gl.GetIntegerv(GL_PACK_ROW_LENGTH, &pack_[1]);
        gl.GetIntegerv(GL_PACK_SKIP_ROWS, &pack_[2]);
        gl.GetIntegerv(GL_PACK_SKIP_PIXELS, &pack_[3]);
    }
    ~StateGuard() {
        const GlFunctions& gl = gl_;
        const GlDrawFunctions& d = d_;
        gl.UseProgram(GLuint(program_));
        d.BindVertexArray(GLuint(vao_));
        gl.BindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer_));
        d.BindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFbo_));
        d.BindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(readFbo_));
        d.BindRenderbuffer(GL_RENDERBUFFER, GLuint(renderbuffer_));
        d.Viewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
        for (size_t i = 0; i < kCaps; ++i) (enabled_[i] ? d.Enable : d.Disable)(kCapList[i]);
        d.DepthFunc(GLenum(depthFunc_));
        d.DepthMask(depthMask_);
        d.DepthRange(depthRange_[0], depthRange_[1]);
        d.ColorMask(colourMask_[0], colourMask_[1], colourMask_[2], colourMask_[3]);
        d.BlendFuncSeparate(GLenum(blend_[0]), GLenum(blend_[1]), GLenum(blend_[2]), GLenum(blend_[3]));
        d.BlendEquationSeparate(GLenum(blendEquation_[0]), GLenum(blendEquation_[1]));
        d.PolygonMode(GL_FRONT_AND_BACK, GLenum(polygonMode_[0]));
        for (GLuint u = 0; u < SW_RENDER_TEX_COUNT; ++u) {
            d.ActiveTexture(GL_TEXTURE0 + u);
            d.BindTexture(GL_TEXTURE_2D, GLuint(textures_[u]));
            d.BindSampler(u, GLuint(samplers_[u]));
        }
        d.ActiveTexture(GLenum(activeTexture_));
        for (GLuint i = 0; i < kStorage; ++i) restoreIndexed(GL_SHADER_STORAGE_BUFFER, i, storage_[i]);
        restoreIndexed(GL_UNIFORM_BUFFER, SW_RENDER_UBO_FRAME, uniform_);
        gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, GLuint(genericStorage_));  // BindBufferBase moved these
        gl.BindBuffer(GL_UNIFORM_BUFFER, GLuint(genericUniform_));
        gl.BindBuffer(GL_PIXEL_PACK_BUFFER, GLuint(packBuffer_));
        d.PixelStorei(GL_PACK_ALIGNMENT, pack_[0]);
        d.PixelStorei(GL_PACK_ROW_LENGTH, pack_[1]);
        d.PixelStorei(GL_PACK_SKIP_ROWS, pack_[2]);
        d.PixelStorei(GL_PACK_SKIP_PIXELS, pack_[3]);
        if (clipControl_) d.ClipControl(GLenum(clipOrigin_), GLenum(clipDepth_));
    }
    StateGuard(const StateGuard&) = delete;
    StateGuard& operator=(const StateGuard&) = delete;
    GLuint drawFramebuffer() const { return GLuint(drawFbo_); }
    bool upperLeftOrigin() const { return clipControl_ && GLenum(clipOrigin_) == GL_UPPER_LEFT; }
    bool srgbWrites() const { return enabled_[5] != 0; }  // GL_FRAMEBUFFER_SRGB, kCapList[5]

private:
    struct Indexed {
        GLint name = 0;
        GLint64 start = 0, size = 0;
    };
    void restoreIndexed(GLenum target, GLuint index, const Indexed& b) const {
        if (b.name != 0 && b.size > 0)
            gl_.BindBufferRange(target, index, GLuint(b.name), GLintptr(b.start), GLsizeiptr(b.size));
        else
            gl_.BindBufferBase(target, index, GLuint(b.name));
    }
    static constexpr size_t kCaps = 9;
    static constexpr GLenum kCapList[kCaps] = {GL_DEPTH_TEST,      GL_BLEND,          GL_CULL_FACE,
                                               GL_SCISSOR_TEST,    GL_STENCIL_TEST,   GL_FRAMEBUFFER_SRGB,  // [5]
                                               GL_RASTERIZER_DISCARD, GL_POLYGON_OFFSET_FILL, GL_DEPTH_CLAMP};
    static constexpr GLuint kStorage = 5;  // SW_RENDER_SSBO_POSITION .. SW_RENDER_SSBO_ID

    const GlFunctions& gl_;
    const GlDrawFunctions& d_;
    bool clipControl_ = false;
    GLint clipOrigin_ = GLint(GL_LOWER_LEFT), clipDepth_ = GLint(GL_NEGATIVE_ONE_TO_ONE);
    GLint program_ = 0, vao_ = 0, arrayBuffer_ = 0, drawFbo_ = 0, readFbo_ = 0, renderbuffer_ = 0;
    GLint viewport_[4] = {0, 0, 0, 0};
    GLboolean enabled_[kCaps] = {};
    GLint depthFunc_ = 0;
    GLboolean depthMask_ = 1;
    GLfloat depthRange_[2] = {0, 1};
    GLboolean colourMask_[4] = {1, 1, 1, 1};
    GLint blend_[4] = {1, 0, 1, 0}, blendEquation_[2] = {GLint(GL_FUNC_ADD), GLint(GL_FUNC_ADD)};
    GLint polygonMode_[2] = {GLint(GL_FILL), GLint(GL_FILL)};
    GLint activeTexture_ = GLint(GL_TEXTURE0);
    GLint textures_[SW_RENDER_TEX_COUNT] = {}, samplers_[SW_RENDER_TEX_COUNT] = {};
    Indexed storage_[kStorage], uniform_;
    GLint genericStorage_ = 0, genericUniform_ = 0, packBuffer_ = 0;
    GLint pack_[4] = {4, 0, 0, 0};
};
constexpr GLenum StateGuard::kCapList[StateGuard::kCaps];

void copyMatrix(float* out, const Eigen::Matrix4f& m) { std::memcpy(out, m.data(), 16 * sizeof(float)); }
void set4(float* out, float x, float y, float z, float w) {
    out[0] = x;
    out[1] = y;
    out[2] = z;
    out[3] = w;
}
void stream4(uint32_t* out, const ParticleStream& s, uint32_t count) {
    out[0] = s.offsetWords;
    out[1] = s.strideWords;
    out[2] = count;
    out[3] = 0;
}

bool compileStage(const GlFunctions& gl, GLenum stage, const char* source, GLuint* out, std::string* log) {
    const GLuint shader = gl.CreateShader(stage);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string text(size_t(std::max(length, 1)), '\0');
        gl.GetShaderInfoLog(shader, GLsizei(text.size()), nullptr, &text[0]);
        *log = text.c_str();
        gl.DeleteShader(shader);
        return false;
    }
    *out = shader;
    return true;
}

}  // namespace

std::unique_ptr<Renderer> Renderer::create(GlProcLoader getProc, std::string* error) {
    std::unique_ptr<Renderer> r(new Renderer());
    std::string missing;
    if (!loadGlTables(getProc, &r->gl_, &r->draw_, &missing)) {
        *error = "OpenGL entry points missing: " + missing;
        r->alive_ = false;
        return nullptr;
    }
    const GLubyte* version = r->gl_.GetString(GL_VERSION);
    if (!version) {
        *error = "no OpenGL context is current on this thread";
        r->alive_ = false;
        return nullptr;
    }
    GLint major = 0, minor = 0;
    r->gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
    r->gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
    const GLubyte* renderer = r->gl_.GetString(GL_RENDERER);
    r->glRenderer_ = renderer ? reinterpret_cast<const char*>(renderer) : "";
    if (major < 4 || (major == 4 && minor < 3)) {
        *error = std::string("the renderer needs OpenGL 4.3, the context gives \"") +
                 reinterpret_cast<const char*>(version) + "\" (" + r->glRenderer_ + ")";
        r->alive_ = false;
        return nullptr;
    }
    while (r->gl_.GetError() != GL_NO_ERROR) {
    }
    namespace s = shaders;
    if (!r->build(r->sand_, "sand", s::particles_vert, s::sand_frag, error) ||
        !r->build(r->waterDepth_, "fluid_depth", s::particles_vert, s::fluid_depth_frag, error) ||
        !r->build(r->waterThickness_, "fluid_thickness", s::particles_vert, s::fluid_thickness_frag, error) ||
        !r->build(r->quad_, "quad", s::quad_vert, s::quad_frag, error) ||
        !r->build(r->collider_, "collider", s::collider_vert, s::collider_frag, error) ||
        !r->build(r->ssao_, "ssao", s::fullscreen_vert, s::ssao_frag, error) ||
        !r->build(r->blur_, "ssao_blur", s::fullscreen_vert, s::ssao_blur_frag, error) ||
        !r->build(r->smooth_, "fluid_smooth", s::fullscreen_vert, s::fluid_smooth_frag, error) ||
        !r->build(r->composite_, "composite", s::fullscreen_vert, s::composite_frag, error))
        return nullptr;  // the destructor deletes what was built
    if (major > 4 || (major == 4 && minor >= 5)) {  // glClipControl is core from 4.5
        r->draw_.ClipControl =
            reinterpret_cast<void(SW_GL_APIENTRY*)(GLenum, GLenum)>(getProc("glClipControl"));
        r->clipControl_ = r->draw_.ClipControl != nullptr;
    }
    r->draw_.GenSamplers(1, &r->linearSampler_);  // for an engine's colour copy, whatever its own filters
    r->draw_.SamplerParameteri(r->linearSampler_, GL_TEXTURE_MIN_FILTER, GLint(GL_LINEAR));
    r->draw_.SamplerParameteri(r->linearSampler_, GL_TEXTURE_MAG_FILTER, GLint(GL_LINEAR));
    r->draw_.SamplerParameteri(r->linearSampler_, GL_TEXTURE_WRAP_S, GLint(GL_CLAMP_TO_EDGE));
    r->draw_.SamplerParameteri(r->linearSampler_, GL_TEXTURE_WRAP_T, GLint(GL_CLAMP_TO_EDGE));
    r->draw_.GenVertexArrays(1, &r->vao_);
    GLint previous = 0;  // the caller's binding of the generic uniform buffer target stays
    r->gl_.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &previous);
    r->gl_.GenBuffers(1, &r->frameUbo_);
    r->gl_.BindBuffer(GL_UNIFORM_BUFFER, r->frameUbo_);
    r->gl_.BufferData(GL_UNIFORM_BUFFER, sizeof(FrameBlock), nullptr, GL_DYNAMIC_DRAW);
    r->gl_.BindBuffer(GL_UNIFORM_BUFFER, GLuint(previous));
    return r;
}

bool Renderer::build(Program& program, const char* name, const char* vertex, const char* fragment,
                     std::string* error) {
    GLuint vs = 0, fs = 0;
    std::string log;
    if (!compileStage(gl_, GL_VERTEX_SHADER, vertex, &vs, &log)) {
        *error = std::string("the renderer's ") + name + " vertex shader does not compile on " + glRenderer_ + ": " + log;
        return false;
    }
    if (!compileStage(gl_, GL_FRAGMENT_SHADER, fragment, &fs, &log)) {
        gl_.DeleteShader(vs);
        *error = std::string("the renderer's ") + name + " fragment shader does not compile on " + glRenderer_ + ": " + log;
        return false;
    }
    program.id = gl_.CreateProgram();
    gl_.AttachShader(program.id, vs);
    gl_.AttachShader(program.id, fs);
    gl_.LinkProgram(program.id);
    gl_.DetachShader(program.id, vs);
    gl_.DetachShader(program.id, fs);
    gl_.DeleteShader(vs);
    gl_.DeleteShader(fs);
    GLint ok = 0;
    gl_.GetProgramiv(program.id, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        gl_.GetProgramiv(program.id, GL_INFO_LOG_LENGTH, &length);
        std::string text(size_t(std::max(length, 1)), '\0');
        gl_.GetProgramInfoLog(program.id, GLsizei(text.size()), nullptr, &text[0]);
        *error = std::string("the renderer's ") + name + " program does not link on " + glRenderer_ + ": " + text.c_str();
        return false;
    }
    return true;
}

Renderer::~Renderer() {
    if (alive_) deleteAll();
}

void Renderer::abandon() { alive_ = false; }

bool Renderer::contextCurrent() const { return gl_.GetString && gl_.GetString(GL_VERSION) != nullptr; }

void Renderer::releaseTargets() {
    GLuint textures[] = {sceneColour_, sceneNormal_, sceneDepth_, ao_[0], ao_[1], fluidDepth_[0], fluidDepth_[1],
                         fluidZBuffer_, thicknessTex_};
    draw_.DeleteTextures(GLsizei(sizeof textures / sizeof textures[0]), textures);
    GLuint renderbuffers[] = {imageColour_, imageDepth_};
    draw_.DeleteRenderbuffers(2, renderbuffers);
    GLuint fbos[] = {sceneFbo_, aoFbo_[0], aoFbo_[1], fluidFbo_, smoothFbo_[0], smoothFbo_[1], thicknessFbo_, imageFbo_};
    draw_.DeleteFramebuffers(GLsizei(sizeof fbos / sizeof fbos[0]), fbos);
    sceneColour_ = sceneNormal_ = sceneDepth_ = ao_[0] = ao_[1] = 0;
    fluidDepth_[0] = fluidDepth_[1] = fluidZBuffer_ = thicknessTex_ = 0;
    imageColour_ = imageDepth_ = 0;
    sceneFbo_ = aoFbo_[0] = aoFbo_[1] = fluidFbo_ = smoothFbo_[0] = smoothFbo_[1] = thicknessFbo_ = imageFbo_ = 0;
    width_ = height_ = 0;
}

void Renderer::deleteAll() {
    if (!draw_.DeleteTextures) return;  // the tables never loaded
    releaseTargets();
    Program* programs[] = {&sand_, &waterDepth_, &waterThickness_, &quad_, &collider_, &ssao_, &blur_, &smooth_, &composite_};
    for (Program* p : programs)
        if (p->id) gl_.DeleteProgram(p->id);
    if (vao_) draw_.DeleteVertexArrays(1, &vao_);
    if (linearSampler_) draw_.DeleteSamplers(1, &linearSampler_);
    linearSampler_ = 0;
    GLuint buffers[] = {frameUbo_, uploadBuffer_};
    gl_.DeleteBuffers(2, buffers);
    vao_ = frameUbo_ = uploadBuffer_ = 0;
}

void Renderer::resize(uint32_t width, uint32_t height) {
    if (width == width_ && height == height_) return;
    releaseTargets();
    width_ = width;
    height_ = height;
    const GLsizei w = GLsizei(width), h = GLsizei(height);
    auto texture = [&](GLenum internal, GLenum format, GLenum type) {
        GLuint t = 0;
        draw_.GenTextures(1, &t);
        draw_.BindTexture(GL_TEXTURE_2D, t);
        draw_.TexImage2D(GL_TEXTURE_2D, 0, GLint(internal), w, h, 0, format, type, nullptr);
        draw_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(GL_NEAREST));
        draw_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(GL_NEAREST));
        draw_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(GL_CLAMP_TO_EDGE));
        draw_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(GL_CLAMP_TO_EDGE));
        draw_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
        return t;
    };
    draw_.ActiveTexture(GL_TEXTURE0);
    sceneColour_ = texture(GL_RGBA16F, GL_RGBA, GL_FLOAT);
    sceneNormal_ = texture(GL_RGBA16F, GL_RGBA, GL_FLOAT);
    sceneDepth_ = texture(GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT);
    for (GLuint& t : ao_) t = texture(GL_R8, GL_RED, GL_UNSIGNED_BYTE);
    for (GLuint& t : fluidDepth_) t = texture(GL_R32F, GL_RED, GL_FLOAT);
    fluidZBuffer_ = texture(GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT);
    thicknessTex_ = texture(GL_R16F, GL_RED, GL_FLOAT);
    draw_.BindTexture(GL_TEXTURE_2D, 0);
    draw_.GenRenderbuffers(1, &imageColour_);
    draw_.BindRenderbuffer(GL_RENDERBUFFER, imageColour_);
    draw_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    draw_.GenRenderbuffers(1, &imageDepth_);
    draw_.BindRenderbuffer(GL_RENDERBUFFER, imageDepth_);
    draw_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    draw_.BindRenderbuffer(GL_RENDERBUFFER, 0);

    auto framebuffer = [&](std::initializer_list<GLuint> colours, GLuint depth) {
        GLuint f = 0;
        draw_.GenFramebuffers(1, &f);
        draw_.BindFramebuffer(GL_FRAMEBUFFER, f);
        GLenum buffers[4];
        GLsizei n = 0;
        for (GLuint c : colours) {
            draw_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + GLenum(n), GL_TEXTURE_2D, c, 0);
            buffers[n] = GL_COLOR_ATTACHMENT0 + GLenum(n);
            ++n;
        }
        if (depth) draw_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
        draw_.DrawBuffers(n, buffers);
        return f;
    };
    sceneFbo_ = framebuffer({sceneColour_, sceneNormal_}, sceneDepth_);
    aoFbo_[0] = framebuffer({ao_[0]}, 0);
    aoFbo_[1] = framebuffer({ao_[1]}, 0);
    fluidFbo_ = framebuffer({fluidDepth_[0]}, fluidZBuffer_);
    smoothFbo_[0] = framebuffer({fluidDepth_[1]}, 0);  // writes [1], reads [0]
    smoothFbo_[1] = framebuffer({fluidDepth_[0]}, 0);  // writes [0], reads [1]
    thicknessFbo_ = framebuffer({thicknessTex_}, 0);
    draw_.GenFramebuffers(1, &imageFbo_);
    draw_.BindFramebuffer(GL_FRAMEBUFFER, imageFbo_);
    draw_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, imageColour_);
    draw_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, imageDepth_);
    const GLenum colour0 = GL_COLOR_ATTACHMENT0;
    draw_.DrawBuffers(1, &colour0);
    draw_.ReadBuffer(GL_COLOR_ATTACHMENT0);
}

ParticleSource Renderer::upload(const uint32_t* words, uint32_t count) {
    const size_t bytes = std::max<size_t>(size_t(count) * kUploadWords * 4, 16);
    GLint previous = 0;  // the caller's binding of the generic storage buffer target stays
    gl_.GetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &previous);
    if (!uploadBuffer_) gl_.GenBuffers(1, &uploadBuffer_);
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, uploadBuffer_);
    if (bytes > uploadBytes_) {
        uploadBytes_ = std::max(bytes, uploadBytes_ + uploadBytes_ / 2);
        gl_.BufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(uploadBytes_), nullptr, GL_DYNAMIC_DRAW);
    }
    if (count) gl_.BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(size_t(count) * kUploadWords * 4), words);
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, GLuint(previous));
    ParticleSource s;
    s.count = count;
    const ParticleStream base{uploadBuffer_, 0, kUploadWords};
    s.position = s.radius = s.wetness = s.phase = s.id = base;
    s.radius.offsetWords = 3;
    s.wetness.offsetWords = 4;
    s.phase.offsetWords = 5;
    s.id.offsetWords = 6;
    return s;
}

void Renderer::bindTexture(uint32_t unit, GLuint texture) {
    draw_.ActiveTexture(GL_TEXTURE0 + unit);
    draw_.BindTexture(GL_TEXTURE_2D, texture);
}

void Renderer::bindParticles(const ParticleSource& p) {
    gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, SW_RENDER_SSBO_POSITION, p.position.buffer);
    gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, SW_RENDER_SSBO_RADIUS, p.radius.buffer);
    gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, SW_RENDER_SSBO_WETNESS, p.wetness.buffer);
    gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, SW_RENDER_SSBO_PHASE, p.phase.buffer);
    gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, SW_RENDER_SSBO_ID, p.id.buffer);
}

void Renderer::drawScene(const Scene& scene, const ParticleSource& particles) {
    draw_.BindFramebuffer(GL_FRAMEBUFFER, sceneFbo_);
    const float zero[4] = {0, 0, 0, 0}, one = 1.0f;
    draw_.DepthMask(GL_TRUE);  // clears obey the write masks
    draw_.ClearBufferfv(GL_COLOR, 0, zero);
    draw_.ClearBufferfv(GL_COLOR, 1, zero);
    draw_.ClearBufferfv(GL_DEPTH, 0, &one);
    draw_.Enable(GL_DEPTH_TEST);
    draw_.DepthFunc(GL_LEQUAL);
    draw_.DepthMask(GL_TRUE);
    const Eigen::Vector3f lo = scene.domainMin, hi = scene.domainMax;

    auto quad = [&](const Eigen::Vector3f& corner, const Eigen::Vector3f& u, const Eigen::Vector3f& v,
                    const Eigen::Vector3f& normal, const Eigen::Vector3f& albedo, float checker) {
        gl_.UseProgram(quad_.id);
        draw_.Uniform3f(quad_.loc(gl_, "uCorner"), corner.x(), corner.y(), corner.z());
        draw_.Uniform3f(quad_.loc(gl_, "uEdgeU"), u.x(), u.y(), u.z());
        draw_.Uniform3f(quad_.loc(gl_, "uEdgeV"), v.x(), v.y(), v.z());
        draw_.Uniform3f(quad_.loc(gl_, "uNormal"), normal.x(), normal.y(), normal.z());
        draw_.Uniform3f(quad_.loc(gl_, "uAlbedo"), albedo.x(), albedo.y(), albedo.z());
        draw_.Uniform1f(quad_.loc(gl_, "uChecker"), checker);
        draw_.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    };
    if (scene.layers & SW_RENDER_GROUND) {
        const Eigen::Vector3f size = hi - lo;
        quad(Eigen::Vector3f(lo.x(), lo.y(), lo.z()), Eigen::Vector3f(size.x(), 0, 0), Eigen::Vector3f(0, 0, size.z()),
             Eigen::Vector3f::UnitY(), kGroundAlbedo, std::max(size.x(), size.z()) / 10.0f);
    }
    if (scene.layers & SW_RENDER_COLLIDERS) {
        const Eigen::Vector3f centre = 0.5f * (lo + hi);
        const float reach = 0.5f * (hi - lo).norm();
        for (const ColliderShape& c : scene.colliders) {
            if (c.shape == SW_SHAPE_PLANE) {
                // A square over the domain's footprint on the plane: the half-space's visible face.
                const Eigen::Vector3f n = c.rotation * Eigen::Vector3f::UnitY();
                const Eigen::Vector3f u = c.rotation * Eigen::Vector3f::UnitX(), v = c.rotation * Eigen::Vector3f::UnitZ();
                const Eigen::Vector3f foot = centre - n * n.dot(centre - c.position);
                quad(foot - (u + v) * reach, 2.0f * reach * u, 2.0f * reach * v, n, kColliderAlbedo, 0.0f);
                continue;
            }
            Eigen::Vector3f bounds;
            Eigen::Vector4f size(0, 0, 0, 0);
            if (c.shape == SW_SHAPE_BOX) {
                bounds = c.halfExtents;
                size << c.halfExtents, 0.0f;
            } else if (c.shape == SW_SHAPE_SPHERE) {
                bounds = Eigen::Vector3f::Constant(c.radius);
                size.x() = c.radius;
            } else {
                bounds = Eigen::Vector3f(c.radius, c.halfHeight + c.radius, c.radius);
                size.x() = c.radius;
                size.y() = c.halfHeight;
            }
            bounds *= 1.001f;  // the box's own faces lie just inside its bounds
            Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
            model.block<3, 3>(0, 0) = c.rotation.toRotationMatrix();
            model.block<3, 1>(0, 3) = c.position;
            const Eigen::Matrix4f inverse = model.inverse();
            gl_.UseProgram(collider_.id);
            draw_.UniformMatrix4fv(collider_.loc(gl_, "uModel"), 1, GL_FALSE, model.data());
            draw_.UniformMatrix4fv(collider_.loc(gl_, "uModelInverse"), 1, GL_FALSE, inverse.data());
            draw_.Uniform3f(collider_.loc(gl_, "uBounds"), bounds.x(), bounds.y(), bounds.z());
            draw_.Uniform1i(collider_.loc(gl_, "uShape"), GLint(c.shape));
            draw_.Uniform4f(collider_.loc(gl_, "uSize"), size.x(), size.y(), size.z(), size.w());
            draw_.Uniform3f(collider_.loc(gl_, "uAlbedo"), kColliderAlbedo.x(), kColliderAlbedo.y(), kColliderAlbedo.z());
            draw_.DrawArrays(GL_TRIANGLES, 0, 36);
        }
    }
    if ((scene.layers & SW_RENDER_SAND) && particles.count) {
        gl_.UseProgram(sand_.id);
        gl_.Uniform1ui(sand_.loc(gl_, "uDrawPhase"), SW_PHASE_SAND);
        draw_.Uniform1f(sand_.loc(gl_, "uFixedRadius"), 0.0f);
        draw_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(particles.count));
    }
}

void Renderer::drawAmbientOcclusion() {
    draw_.Disable(GL_DEPTH_TEST);
    draw_.DepthMask(GL_FALSE);
    draw_.BindFramebuffer(GL_FRAMEBUFFER, aoFbo_[0]);
    gl_.UseProgram(ssao_.id);
    bindTexture(SW_RENDER_TEX_SCENE_DEPTH, sceneDepth_);
    bindTexture(SW_RENDER_TEX_SCENE_NORMAL, sceneNormal_);
    draw_.DrawArrays(GL_TRIANGLES, 0, 3);
    draw_.BindFramebuffer(GL_FRAMEBUFFER, aoFbo_[1]);
    gl_.UseProgram(blur_.id);
    bindTexture(SW_RENDER_TEX_AO, ao_[0]);
    draw_.DrawArrays(GL_TRIANGLES, 0, 3);
    bindTexture(SW_RENDER_TEX_AO, 0);
}

void Renderer::drawWater(const Scene& scene, const ParticleSource& particles) {
    const float zero[4] = {0, 0, 0, 0}, one = 1.0f;
    bindTexture(SW_RENDER_TEX_SCENE_DEPTH, sceneDepth_);
    // Nearest depth.
    draw_.BindFramebuffer(GL_FRAMEBUFFER, fluidFbo_);
    draw_.DepthMask(GL_TRUE);  // clears obey the write masks
    draw_.ClearBufferfv(GL_COLOR, 0, zero);
    draw_.ClearBufferfv(GL_DEPTH, 0, &one);
    const bool any = (scene.layers & SW_RENDER_WATER) && particles.count;
    if (any) {
        draw_.Enable(GL_DEPTH_TEST);
        draw_.DepthFunc(GL_LESS);
        draw_.DepthMask(GL_TRUE);
        gl_.UseProgram(waterDepth_.id);
        gl_.Uniform1ui(waterDepth_.loc(gl_, "uDrawPhase"), SW_PHASE_FLUID);
        draw_.Uniform1f(waterDepth_.loc(gl_, "uFixedRadius"), fluidRadius_);
        draw_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(particles.count));
    }
    // Thickness, additive.
    draw_.BindFramebuffer(GL_FRAMEBUFFER, thicknessFbo_);
    draw_.ClearBufferfv(GL_COLOR, 0, zero);
    draw_.Disable(GL_DEPTH_TEST);
    draw_.DepthMask(GL_FALSE);
    if (!any) return;
    draw_.Enable(GL_BLEND);
    draw_.BlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    draw_.BlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
    gl_.UseProgram(waterThickness_.id);
    gl_.Uniform1ui(waterThickness_.loc(gl_, "uDrawPhase"), SW_PHASE_FLUID);
    draw_.Uniform1f(waterThickness_.loc(gl_, "uFixedRadius"), fluidRadius_);
    draw_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(particles.count));
    draw_.Disable(GL_BLEND);
    // Smoothing: [0] -> [1] across, [1] -> [0] up; the result ends in fluidDepth_[0].
    gl_.UseProgram(smooth_.id);
    const GLint direction = smooth_.loc(gl_, "uDirection");
    for (int k = 0; k < kSmoothingIterations; ++k) {
        for (int pass = 0; pass < 2; ++pass) {
            draw_.BindFramebuffer(GL_FRAMEBUFFER, smoothFbo_[pass]);
            bindTexture(SW_RENDER_TEX_FLUID_DEPTH, fluidDepth_[pass]);
            draw_.Uniform2i(direction, pass == 0 ? 1 : 0, pass == 0 ? 0 : 1);
            draw_.DrawArrays(GL_TRIANGLES, 0, 3);
        }
    }
    bindTexture(SW_RENDER_TEX_FLUID_DEPTH, 0);
}

void Renderer::compositeEngine(const Scene& scene, bool refract, GLuint behindTexture) {
    // The engine's depth test: nearer than what its depth buffer holds.
    draw_.Enable(GL_DEPTH_TEST);
    draw_.DepthFunc(scene.depthConvention == SW_DEPTH_REVERSED_Z ? GL_GREATER : GL_LESS);
    const GLint mode = composite_.loc(gl_, "uMode");
    draw_.DepthMask(GL_TRUE);  // the scene writes its depth
    draw_.Uniform1i(mode, 1);
    draw_.DrawArrays(GL_TRIANGLES, 0, 3);
    if (!(scene.layers & SW_RENDER_WATER)) return;
    draw_.DepthMask(GL_FALSE);  // water is drawn over what is behind it, which keeps its depth
    if (refract) {  // the colour behind is known: sceneColourTexture, or an image's background
        bindTexture(SW_RENDER_TEX_ENGINE_COLOUR, behindTexture);
        draw_.BindSampler(SW_RENDER_TEX_ENGINE_COLOUR, linearSampler_);
        draw_.Uniform1i(mode, 4);
        draw_.DrawArrays(GL_TRIANGLES, 0, 3);
        return;
    }
    draw_.Enable(GL_BLEND);
    draw_.BlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
    draw_.BlendFuncSeparate(GL_ZERO, GL_SRC_COLOR, GL_ZERO, GL_ONE);  // behind * factor; alpha kept
    draw_.Uniform1i(mode, 2);
    draw_.DrawArrays(GL_TRIANGLES, 0, 3);
    draw_.BlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);  // + add
    draw_.Uniform1i(mode, 3);
    draw_.DrawArrays(GL_TRIANGLES, 0, 3);
}

bool Renderer::render(const Scene& scene, const ParticleSource& particles, uint8_t* rgba, std::string* error) {
    while (gl_.GetError() != GL_NO_ERROR) {
    }
    if (scene.engine && scene.sceneColourTexture && !rgba && !draw_.IsTexture(GLuint(scene.sceneColourTexture))) {
        *error = "sceneColourTexture " + std::to_string(scene.sceneColourTexture) +
                 " is not a texture of the OpenGL context current here (" + glRenderer_ + ")";
        return false;
    }
    StateGuard guard(gl_, draw_, clipControl_);  // everything below is put back when it goes
    const uint32_t width = scene.width, height = scene.height;
    const float aspect = float(width) / float(height);

    // Near and far enclose the domain and every bounded collider.
    Eigen::Vector3f lo = scene.domainMin, hi = scene.domainMax;
    for (const ColliderShape& c : scene.colliders) {
        if (c.shape == SW_SHAPE_PLANE) continue;
        const float reach = c.shape == SW_SHAPE_BOX ? c.halfExtents.norm()
                            : c.shape == SW_SHAPE_SPHERE ? c.radius : c.radius + c.halfHeight;
        lo = lo.cwiseMin(c.position - Eigen::Vector3f::Constant(reach));
        hi = hi.cwiseMax(c.position + Eigen::Vector3f::Constant(reach));
    }
    CameraMatrices camera;
    Eigen::Vector3f eye(scene.camera.eye.x, scene.camera.eye.y, scene.camera.eye.z);
    if (scene.engine) {
        std::string why;
        if (!engineCameraMatrices(scene.engineView.data(), scene.engineProjection.data(), scene.depthConvention,
                                  &camera, &eye, &why)) {
            *error = "engineCamera: " + why;  // the C API checked it: not reached from there
            return false;
        }
    } else {
        camera = cameraMatrices(scene.camera, aspect, lo, hi);
    }
    fluidRadius_ = kFluidSpriteRadius * scene.R;

    FrameBlock f{};
    copyMatrix(f.view, camera.view);
    copyMatrix(f.projection, camera.projection);
    copyMatrix(f.inverseView, camera.view.inverse());
    copyMatrix(f.inverseProjection, camera.projection.inverse());
    set4(f.eye, eye.x(), eye.y(), eye.z(), 1.0f);
    const Eigen::Vector3f light = (camera.view.block<3, 3>(0, 0) * scene.lightDirection).normalized();
    set4(f.light, light.x(), light.y(), light.z(), kAmbient);
    set4(f.viewport, float(width), float(height), 1.0f / float(width), 1.0f / float(height));
    std::memcpy(f.background, scene.background, sizeof f.background);
    set4(f.wet, scene.wThreshold, scene.wMax, scene.R, fluidRadius_);
    set4(f.domainMin, scene.domainMin.x(), scene.domainMin.y(), scene.domainMin.z(), 0.0f);
    set4(f.domainMax, scene.domainMax.x(), scene.domainMax.y(), scene.domainMax.z(), kOcclusionRadius * scene.R);
    set4(f.clip, camera.nearZ, camera.farZ, std::abs(camera.projection(1, 1)), kSmoothingRadius * fluidRadius_);
    stream4(f.position, particles.position, particles.count);
    stream4(f.radius, particles.radius, particles.count);
    stream4(f.wetness, particles.wetness, particles.count);
    stream4(f.phase, particles.phase, particles.count);
    stream4(f.id, particles.id, particles.count);
    f.layers[0] = scene.layers;
    gl_.BindBuffer(GL_UNIFORM_BUFFER, frameUbo_);
    gl_.BufferSubData(GL_UNIFORM_BUFFER, 0, sizeof f, &f);
    gl_.BindBufferBase(GL_UNIFORM_BUFFER, SW_RENDER_UBO_FRAME, frameUbo_);

    resize(width, height);
    // A known pipeline state, whatever the caller left.
    const GLenum off[] = {GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_FRAMEBUFFER_SRGB,
                          GL_RASTERIZER_DISCARD, GL_POLYGON_OFFSET_FILL, GL_DEPTH_CLAMP};
    for (GLenum cap : off) draw_.Disable(cap);
    draw_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    draw_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    draw_.DepthRange(0.0, 1.0);
    if (clipControl_) draw_.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // the projection's convention
    draw_.Viewport(0, 0, GLsizei(width), GLsizei(height));
    draw_.BindVertexArray(vao_);
    for (GLuint unit = 0; unit < SW_RENDER_TEX_COUNT; ++unit) draw_.BindSampler(unit, 0);
    bindParticles(particles);

    drawScene(scene, particles);
    if (scene.layers & SW_RENDER_SSAO) drawAmbientOcclusion();
    drawWater(scene, particles);

    // Composite into the target, with depth (written by the shader).
    draw_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, rgba ? imageFbo_ : guard.drawFramebuffer());
    bindTexture(SW_RENDER_TEX_SCENE_COLOUR, sceneColour_);
    bindTexture(SW_RENDER_TEX_SCENE_DEPTH, sceneDepth_);
    bindTexture(SW_RENDER_TEX_AO, ao_[1]);
    bindTexture(SW_RENDER_TEX_FLUID_DEPTH, fluidDepth_[0]);
    bindTexture(SW_RENDER_TEX_THICKNESS, thicknessTex_);
    gl_.UseProgram(composite_.id);
    const bool intoFrame = scene.engine && !rgba;  // an engine's own framebuffer: its origin and encoding
    draw_.Uniform1i(composite_.loc(gl_, "uFlipY"), intoFrame && guard.upperLeftOrigin() ? 1 : 0);
    draw_.Uniform1i(composite_.loc(gl_, "uReversed"), scene.depthConvention == SW_DEPTH_REVERSED_Z ? 1 : 0);
    draw_.Uniform1i(composite_.loc(gl_, "uLinear"), intoFrame && scene.linearOutput ? 1 : 0);
    draw_.Uniform1i(composite_.loc(gl_, "uBehindIsBackground"), scene.engine && rgba ? 1 : 0);
    if (scene.engine) {
        if (rgba) {  // an image of the engine's frame: the background and an empty depth buffer first
            const float far = scene.depthConvention == SW_DEPTH_REVERSED_Z ? 0.0f : 1.0f;
            float background[4];
            for (int k = 0; k < 3; ++k) {
                const float c = std::clamp(scene.background[k], 0.0f, 1.0f);  // sRGB-encoded, as the look-at writes it
                background[k] = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
            }
            background[3] = scene.background[3];
            draw_.DepthMask(GL_TRUE);
            draw_.ClearBufferfv(GL_COLOR, 0, background);
            draw_.ClearBufferfv(GL_DEPTH, 0, &far);
        } else if (scene.linearOutput && guard.srgbWrites()) {
            draw_.Enable(GL_FRAMEBUFFER_SRGB);  // the engine's own encoding
        }
        // An image is exact over its background; a frame refracts a copy of the engine's colour if given.
        compositeEngine(scene, rgba || scene.sceneColourTexture != 0, rgba ? 0 : GLuint(scene.sceneColourTexture));
    } else {
        draw_.Enable(GL_DEPTH_TEST);
        draw_.DepthFunc(GL_ALWAYS);
        draw_.DepthMask(GL_TRUE);
        draw_.Uniform1i(composite_.loc(gl_, "uMode"), 0);
        draw_.DrawArrays(GL_TRIANGLES, 0, 3);
    }

    if (rgba) {
        draw_.BindFramebuffer(GL_READ_FRAMEBUFFER, imageFbo_);
        gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        draw_.PixelStorei(GL_PACK_ALIGNMENT, 1);
        draw_.PixelStorei(GL_PACK_ROW_LENGTH, 0);
        draw_.PixelStorei(GL_PACK_SKIP_ROWS, 0);
        draw_.PixelStorei(GL_PACK_SKIP_PIXELS, 0);
        readback_.resize(size_t(width) * height * 4);
        draw_.ReadPixels(0, 0, GLsizei(width), GLsizei(height), GL_RGBA, GL_UNSIGNED_BYTE, readback_.data());
    }
    const GLenum e = gl_.GetError();
    if (e != GL_NO_ERROR) {
        char code[16];
        std::snprintf(code, sizeof code, "0x%04X", unsigned(e));
        *error = std::string("OpenGL reported error ") + code + " while rendering " + std::to_string(width) + " x " +
                 std::to_string(height) + (e == GL_OUT_OF_MEMORY ? " (out of GPU memory)" : "") + " on " + glRenderer_;
        return false;
    }
    if (rgba) {
        const size_t row = size_t(width) * 4;
        for (uint32_t y = 0; y < height; ++y)  // GL's rows run bottom to top
            std::memcpy(rgba + size_t(y) * row, readback_.data() + size_t(height - 1 - y) * row, row);
    }
    return true;
}

}  // namespace sw::render
