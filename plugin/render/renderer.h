// The renderer: draws one world's particles, floor and colliders in the OpenGL 4.3 context that is
// current, either into the framebuffer bound there or into an image. Passes, in order:
//   scene     ground, colliders and grains (ray-traced sphere impostors with exact depth) into
//             colour, normal and depth textures
//   ssao      ambient occlusion from that depth and those normals, then a depth-aware blur
//   water     fluid spheres' nearest depth, their summed thickness (additive), and a separable
//             bilateral smoothing of the depth, a few iterations
//   composite background, the scene darkened by its occlusion, the water surface over it (normals
//             from the smoothed depth, Fresnel sky reflection, thickness tint), sRGB-encoded, with
//             depth, into the target
// Every GL object lives in the context current at create(); use and destroy the renderer only
// there. render() puts back every piece of GL state it changes.
#pragma once

#include "core/backend.h"
#include "platform/gl/gl_draw_api.h"

#include <sandwater/sandwater.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace sw::render {

/// One per-particle array as GL words: word k of particle i is at offsetWords + i * strideWords + k
/// in `buffer` (4-byte words). The gl backend's buffers fit in place (swGLBufferView / 4).
struct ParticleStream {
    gl::GLuint buffer = 0;
    uint32_t offsetWords = 0, strideWords = 1;
};

struct ParticleSource {
    ParticleStream position, radius, wetness, phase, id;  // float xyz, float, float, uint, uint
    uint32_t count = 0;
};

/// Words per particle in an upload: x, y, z, radius, wetness (floats), phase, id (uints).
constexpr uint32_t kUploadWords = 7;

/// What to draw besides the particles, and how.
struct Scene {
    swCamera camera{};             // resolved (never the auto flag)
    Eigen::Vector3f lightDirection = Eigen::Vector3f::UnitY();  // towards the light, unit
    float background[4] = {0, 0, 0, 1};
    uint32_t layers = SW_RENDER_ALL;
    uint32_t width = 0, height = 0;
    Eigen::Vector3f domainMin = Eigen::Vector3f::Zero(), domainMax = Eigen::Vector3f::Ones();
    float R = 0.01f, wThreshold = 0.5f, wMax = 1.0f;
    std::vector<ColliderShape> colliders;
    // An engine's frame (swRenderDef.engineCamera): its matrices instead of `camera`, composited
    // with depth into what the target holds.
    bool engine = false;
    Eigen::Matrix4f engineView = Eigen::Matrix4f::Identity(), engineProjection = Eigen::Matrix4f::Identity();
    swDepthConvention depthConvention = SW_DEPTH_NEGATIVE_ONE_TO_ONE;
    uint32_t sceneColourTexture = 0;  // GL name, 0: none
    bool linearOutput = false;
};

class Renderer {
public:
    /// Compiles the programs in the current context, resolving entry points through getProc.
    /// Null with *error on failure (entry points missing, GL older than 4.3, a shader refused).
    static std::unique_ptr<Renderer> create(gl::GlProcLoader getProc, std::string* error);
    ~Renderer();  // deletes every GL object: the renderer's context must be current
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Forgets the GL objects without deleting them (their context is gone or not current here).
    void abandon();

    /// True if a context is current on this thread (glGetString answers).
    bool contextCurrent() const;

    /// Copies `count` particles of kUploadWords words each into the renderer's own buffer.
    ParticleSource upload(const uint32_t* words, uint32_t count);

    /// Draws the scene. rgba null: into the framebuffer bound as GL_DRAW_FRAMEBUFFER, viewport
    /// (0, 0, width, height); else into an image of its own, read back into rgba (top row first).
    /// An engine scene is composited over what the target holds (an image starts as the background
    /// with an empty depth buffer), depth-tested against its depth.
    /// False with *error (nothing written to rgba) if GL reports an error.
    bool render(const Scene& scene, const ParticleSource& particles, uint8_t* rgba, std::string* error);

private:
    Renderer() = default;
    struct Program {
        gl::GLuint id = 0;
        gl::GLint loc(const gl::GlFunctions& gl, const char* name) const { return gl.GetUniformLocation(id, name); }
    };
    bool build(Program& program, const char* name, const char* vertex, const char* fragment, std::string* error);
    void resize(uint32_t width, uint32_t height);
    void releaseTargets();
    void deleteAll();
    void drawScene(const Scene& scene, const ParticleSource& particles);
    void drawAmbientOcclusion();
    void drawWater(const Scene& scene, const ParticleSource& particles);
    /// The engine's frame into the bound target; refract: water in one opaque draw over what is behind it
    /// (behindTexture, or the background where that is 0), else blended over the target.
    void compositeEngine(const Scene& scene, bool refract, gl::GLuint behindTexture);
    void bindParticles(const ParticleSource& particles);
    void bindTexture(uint32_t unit, gl::GLuint texture);

    gl::GlFunctions gl_;
    gl::GlDrawFunctions draw_;
    std::string glRenderer_;  // GL_RENDERER, for error messages
    bool alive_ = true;  // false after abandon()

    Program sand_, waterDepth_, waterThickness_, quad_, collider_, ssao_, blur_, smooth_, composite_, engine_;
    gl::GLuint vao_ = 0, frameUbo_ = 0, uploadBuffer_ = 0, linearSampler_ = 0;
    bool clipControl_ = false;  // OpenGL 4.5: glClipControl exists and its state is put back
    size_t uploadBytes_ = 0;
    uint32_t width_ = 0, height_ = 0;
    // Screen-sized targets.
    gl::GLuint sceneColour_ = 0, sceneNormal_ = 0, sceneDepth_ = 0, ao_[2] = {0, 0};
    gl::GLuint fluidDepth_[2] = {0, 0}, fluidZBuffer_ = 0, thicknessTex_ = 0;
    gl::GLuint imageColour_ = 0, imageDepth_ = 0;  // renderbuffers
    gl::GLuint sceneFbo_ = 0, aoFbo_[2] = {0, 0}, fluidFbo_ = 0, smoothFbo_[2] = {0, 0}, thicknessFbo_ = 0,
               imageFbo_ = 0;
    std::vector<uint8_t> readback_;
    float fluidRadius_ = 0;
};

}  // namespace sw::render
