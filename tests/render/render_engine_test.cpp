// The engine path: the test makes its own EGL context current, owns a framebuffer, and calls
// swWorld_Render into it; the pixels must be those of swWorld_RenderImage, and the test's GL state
// must be as it left it. For a cpu world and a gl world with its own context the particles are
// copied; a gl world made in the test's context (SW_GL_CONTEXT_CURRENT) is drawn from its own GL
// buffers.
#include <EGL/egl.h>

#include <cstring>
#include <type_traits>

#include "gl_test_util.h"
#include "render_test_util.h"

namespace {

using namespace render_test;
using namespace sw::gl;

constexpr int kW = 160, kH = 120;

constexpr GLenum kFramebuffer = 0x8D40, kRenderbuffer = 0x8D41, kRgba8 = 0x8058, kDepth24 = 0x81A6;
constexpr GLenum kColorAttachment0 = 0x8CE0, kDepthAttachment = 0x8D00, kFramebufferComplete = 0x8CD5;
constexpr GLenum kDrawFramebufferBinding = 0x8CA6, kViewport = 0x0BA2, kBlend = 0x0BE2, kScissorTest = 0x0C11;
constexpr GLenum kRgba = 0x1908, kUnsignedByte = 0x1401, kDepthComponent = 0x1902, kFloat = 0x1406;
constexpr GLenum kCurrentProgram = 0x8B8D, kDepthFunc = 0x0B74, kGreater = 0x0204;
constexpr GLenum kStorageBuffer = 0x90D2, kStorageBufferBinding = 0x90D3, kUniformBuffer = 0x8A11,
                 kUniformBufferBinding = 0x8A28;

struct TestGl {
  void (*GenFramebuffers)(GLsizei, GLuint*);
  void (*BindFramebuffer)(GLenum, GLuint);
  void (*GenRenderbuffers)(GLsizei, GLuint*);
  void (*BindRenderbuffer)(GLenum, GLuint);
  void (*RenderbufferStorage)(GLenum, GLenum, GLsizei, GLsizei);
  void (*FramebufferRenderbuffer)(GLenum, GLenum, GLenum, GLuint);
  GLenum (*CheckFramebufferStatus)(GLenum);
  void (*DeleteFramebuffers)(GLsizei, const GLuint*);
  void (*DeleteRenderbuffers)(GLsizei, const GLuint*);
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei);
  void (*Enable)(GLenum);
  void (*Disable)(GLenum);
  GLboolean (*IsEnabled)(GLenum);
  void (*DepthFunc)(GLenum);
  void (*GetIntegerv)(GLenum, GLint*);
  void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
  void (*GenBuffers)(GLsizei, GLuint*);
  void (*DeleteBuffers)(GLsizei, const GLuint*);
  void (*BindBuffer)(GLenum, GLuint);
  bool load() {
    bool ok = true;
    auto get = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(eglGetProcAddress(name));
      ok = ok && fn != nullptr;
    };
    get(GenFramebuffers, "glGenFramebuffers"); get(BindFramebuffer, "glBindFramebuffer");
    get(GenRenderbuffers, "glGenRenderbuffers"); get(BindRenderbuffer, "glBindRenderbuffer");
    get(RenderbufferStorage, "glRenderbufferStorage"); get(FramebufferRenderbuffer, "glFramebufferRenderbuffer");
    get(CheckFramebufferStatus, "glCheckFramebufferStatus"); get(DeleteFramebuffers, "glDeleteFramebuffers");
    get(DeleteRenderbuffers, "glDeleteRenderbuffers"); get(Viewport, "glViewport"); get(Enable, "glEnable");
    get(Disable, "glDisable"); get(IsEnabled, "glIsEnabled"); get(DepthFunc, "glDepthFunc");
    get(GetIntegerv, "glGetIntegerv"); get(ReadPixels, "glReadPixels"); get(GenBuffers, "glGenBuffers");
    get(DeleteBuffers, "glDeleteBuffers"); get(BindBuffer, "glBindBuffer");
    return ok;
  }
};

class EngineRenderTest : public sw::gl::test::GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    ASSERT_TRUE(g_.load()) << "drawing entry points missing";
    g_.GenRenderbuffers(2, rbo_);
    g_.BindRenderbuffer(kRenderbuffer, rbo_[0]);
    g_.RenderbufferStorage(kRenderbuffer, kRgba8, kW, kH);
    g_.BindRenderbuffer(kRenderbuffer, rbo_[1]);
    g_.RenderbufferStorage(kRenderbuffer, kDepth24, kW, kH);
    g_.GenFramebuffers(1, &fbo_);
    g_.BindFramebuffer(kFramebuffer, fbo_);
    g_.FramebufferRenderbuffer(kFramebuffer, kColorAttachment0, kRenderbuffer, rbo_[0]);
    g_.FramebufferRenderbuffer(kFramebuffer, kDepthAttachment, kRenderbuffer, rbo_[1]);
    ASSERT_EQ(g_.CheckFramebufferStatus(kFramebuffer), kFramebufferComplete);
    // State the engine has set and expects back.
    g_.Viewport(3, 4, 50, 60);
    g_.Enable(kBlend);
    g_.Enable(kScissorTest);
    g_.DepthFunc(kGreater);
    g_.GenBuffers(2, buffers_);
    g_.BindBuffer(kStorageBuffer, buffers_[0]);
    g_.BindBuffer(kUniformBuffer, buffers_[1]);
  }
  void TearDown() override {
    if (fbo_) {
      g_.BindFramebuffer(kFramebuffer, 0);
      g_.DeleteFramebuffers(1, &fbo_);
      g_.DeleteRenderbuffers(2, rbo_);
      g_.DeleteBuffers(2, buffers_);
    }
    GlTest::TearDown();
  }

  // Sand, a wet strip and a block of water: a picture with every kind of pixel.
  static void fill(World& w) {
    w.sand(v3(0.05f, 0.0f, 0.05f), v3(0.2f, 0.06f, 0.35f));
    w.sand(v3(0.2f, 0.0f, 0.05f), v3(0.35f, 0.06f, 0.35f), 0.6f);
    w.water(v3(0.12f, 0.1f, 0.12f), v3(0.24f, 0.16f, 0.24f));
  }
  static swRenderDef def() { return renderDef(camera(v3(0.2f, 0.4f, 0.75f), v3(0.2f, 0.05f, 0.2f))); }

  // swWorld_Render into the test's framebuffer, read back top row first; the state is checked.
  Image renderHere(const World& w) {
    const swRenderDef d = def();
    // What the gl backend, sharing this context, may have left bound is the state to keep.
    GLint programBefore = -1, storageBefore = -1, uniformBefore = -1;
    g_.GetIntegerv(kCurrentProgram, &programBefore);
    g_.GetIntegerv(kStorageBufferBinding, &storageBefore);
    g_.GetIntegerv(kUniformBufferBinding, &uniformBefore);
    EXPECT_EQ(swWorld_Render(w.id, &d, kW, kH), SW_OK) << swGetLastError();
    EXPECT_EQ(eglGetCurrentContext(), context_->eglContext()) << "the test's context stays current";
    GLint bound = 0, viewport[4] = {0, 0, 0, 0}, program = -1, depthFunc = 0;
    g_.GetIntegerv(kDrawFramebufferBinding, &bound);
    g_.GetIntegerv(kViewport, viewport);
    g_.GetIntegerv(kCurrentProgram, &program);
    g_.GetIntegerv(kDepthFunc, &depthFunc);
    EXPECT_EQ(GLuint(bound), fbo_) << "the test's framebuffer is still bound";
    EXPECT_EQ(viewport[0], 3);
    EXPECT_EQ(viewport[1], 4);
    EXPECT_EQ(viewport[2], 50);
    EXPECT_EQ(viewport[3], 60);
    EXPECT_EQ(program, programBefore);
    EXPECT_EQ(GLenum(depthFunc), kGreater);
    EXPECT_TRUE(g_.IsEnabled(kBlend));
    EXPECT_TRUE(g_.IsEnabled(kScissorTest));
    GLint storage = 0, uniform = 0;
    g_.GetIntegerv(kStorageBufferBinding, &storage);
    g_.GetIntegerv(kUniformBufferBinding, &uniform);
    EXPECT_EQ(storage, storageBefore) << "the generic storage buffer binding is kept";
    EXPECT_EQ(uniform, uniformBefore) << "the generic uniform buffer binding is kept";
    Image bottomUp(kW, kH), image(kW, kH);
    g_.Disable(kScissorTest);
    g_.ReadPixels(0, 0, kW, kH, kRgba, kUnsignedByte, bottomUp.rgba.data());
    g_.Enable(kScissorTest);
    for (int y = 0; y < kH; ++y)
      std::memcpy(&image.rgba[size_t(y) * kW * 4], &bottomUp.rgba[size_t(kH - 1 - y) * kW * 4], size_t(kW) * 4);
    return image;
  }
  float depthAt(int column, int row) {
    float d = -1.0f;
    g_.ReadPixels(column, kH - 1 - row, 1, 1, kDepthComponent, kFloat, &d);
    return d;
  }

  TestGl g_{};
  GLuint fbo_ = 0, rbo_[2] = {0, 0}, buffers_[2] = {0, 0};
};

// Pixels of two pictures of one scene: at most `tolerance` apart anywhere, and few apart at all.
void expectSamePicture(const Image& a, const Image& b, int tolerance = 2) {
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  int worst = 0, differing = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const int d = maxDifference(a.at(x, y), b.at(x, y));
      worst = std::max(worst, d);
      differing += d > 0 ? 1 : 0;
    }
  EXPECT_LE(worst, tolerance);
  EXPECT_LE(differing, a.width * a.height / 100);
}

TEST_F(EngineRenderTest, ACpuWorldDrawsIntoTheTestsFramebufferAsItsImage) {
  World w(SW_BACKEND_CPU);
  ASSERT_TRUE(w.ok()) << w.error;
  fill(w);
  const Image here = renderHere(w);
  const Image image = renderImage(w, def(), kW, kH);  // in the library's own headless context
  EXPECT_EQ(eglGetCurrentContext(), context_->eglContext()) << "RenderImage puts the test's context back";
  expectSamePicture(here, image);
  // Depth is written where something is drawn, 1 where nothing is.
  const Projector projector(def().camera, kW, kH);
  int column, row;
  ASSERT_TRUE(projector.pixel(Vec{0.1, 0.06, 0.3}, &column, &row));
  const float sand = depthAt(column, row);
  EXPECT_GT(sand, 0.0f);
  EXPECT_LT(sand, 1.0f);
  EXPECT_EQ(depthAt(2, 2), 1.0f) << "a corner of the picture is background";
  EXPECT_EQ(swDestroyWorld(w.id), SW_OK) << "with the test's context current: the renderer's objects are freed";
  w.id = swWorldId{};
}

TEST_F(EngineRenderTest, AGlWorldInTheTestsContextIsDrawnFromItsOwnBuffers) {
  World w(SW_BACKEND_GL, v3(0.4f, 0.3f, 0.4f), 20000, SW_GL_CONTEXT_CURRENT);
  ASSERT_TRUE(w.ok()) << w.error;
  fill(w);
  World reference(SW_BACKEND_CPU);
  ASSERT_TRUE(reference.ok()) << reference.error;
  fill(reference);
  swGLBufferView positions{};
  ASSERT_EQ(swWorld_GetGLBuffer(w.id, SW_BUFFER_POSITIONS, &positions), SW_OK) << "its buffers live in this context";
  const Image here = renderHere(w);
  expectSamePicture(here, renderImage(reference, def(), kW, kH));
  // Its image, in the same (the test's) context, puts the test's framebuffer back.
  const Image image = renderImage(w, def(), kW, kH);
  GLint bound = 0;
  g_.GetIntegerv(kDrawFramebufferBinding, &bound);
  EXPECT_EQ(GLuint(bound), fbo_);
  expectSamePicture(here, image, 0);
}

TEST_F(EngineRenderTest, AGlWorldWithItsOwnContextDrawsIntoTheTestsFramebuffer) {
  World w(SW_BACKEND_GL);
  ASSERT_TRUE(w.ok()) << w.error;
  fill(w);
  const Image here = renderHere(w);  // read through the world's own context, which is then put back
  expectSamePicture(here, renderImage(w, def(), kW, kH));
}

TEST(EngineRender, WithNoContextCurrentRenderIsRefusedWithAReason) {
  RENDER_TEST_REQUIRE_GL();
  ASSERT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
  for (swBackend backend : {SW_BACKEND_CPU, SW_BACKEND_GL}) {
    World w(backend);
    if (!w.ok()) continue;
    w.sand(v3(0.1f, 0.0f, 0.1f), v3(0.2f, 0.04f, 0.2f));
    const swRenderDef d = swDefaultRenderDef();
    EXPECT_EQ(swWorld_Render(w.id, &d, kW, kH), SW_ERROR_BACKEND_UNAVAILABLE) << backendName(backend);
    EXPECT_NE(std::string(swGetLastError()).find("context"), std::string::npos) << swGetLastError();
    Image image(kW, kH);  // the headless image still works, and leaves nothing current
    EXPECT_EQ(swWorld_RenderImage(w.id, &d, kW, kH, image.rgba.data()), SW_OK) << swGetLastError();
    EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
    EXPECT_EQ(swWorld_Render(w.id, &d, kW, kH), SW_ERROR_BACKEND_UNAVAILABLE) << "still none current";
  }
}

}  // namespace
