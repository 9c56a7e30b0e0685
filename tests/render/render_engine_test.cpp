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
  void (*ClearBufferfv)(GLenum, GLint, const float*);
  void (*ClipControl)(GLenum, GLenum);  // OpenGL 4.5, as llvmpipe gives
  void (*GenTextures)(GLsizei, GLuint*);
  void (*DeleteTextures)(GLsizei, const GLuint*);
  void (*BindTexture)(GLenum, GLuint);
  void (*TexImage2D)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void*);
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
    get(ClearBufferfv, "glClearBufferfv"); get(ClipControl, "glClipControl");
    get(GenTextures, "glGenTextures"); get(DeleteTextures, "glDeleteTextures"); get(BindTexture, "glBindTexture");
    get(TexImage2D, "glTexImage2D");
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
    return readBack();
  }
  // The test's framebuffer, top row first (the scissor test the engine left on is lifted for it).
  Image readBack() {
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

// ------------------------------------------------------------------ the engine's frame
// The test plays the engine: it lays a scene quad into its framebuffer (a fronto-parallel plane at
// eye depth 0.5, written into colour and depth by a clear), then asks for the world in that frame
// with the engine's own view and projection in each depth convention, its context set up for that
// convention as an engine's would be (glClipControl for 0..1). Sand in front of the quad must cover
// it and write its depth; sand behind it must stay hidden; water in front must show the quad
// through it and leave the depth alone; pixels with nothing must keep the engine's colour and depth.

constexpr GLenum kColor = 0x1800, kDepth = 0x1801, kLowerLeft = 0x8CA1, kNegativeOneToOne = 0x935E,
                 kZeroToOne = 0x935F, kClipDepthMode = 0x935D, kFramebufferSrgb = 0x8DB9;

struct EngineCamera {
  float view[16], projection[16];
  double A, B;  // the projection's depth row (0, 0, A, B): clip z = A z + B, clip w = -z
  swDepthConvention convention;
  // The window depth the engine's own draw gives a view-space point at eye depth `z`.
  float windowDepth(double z) const {
    const double ndc = (A * -z + B) / z;
    return float(convention == SW_DEPTH_NEGATIVE_ONE_TO_ONE ? ndc * 0.5 + 0.5 : ndc);
  }
};

// Eye at (0.2, 0.1, 0.7) looking down -z (so eye depth = 0.7 - z), fov 40, near 0.05, far 3.
EngineCamera engineCamera(swDepthConvention convention, int width, int height) {
  EngineCamera c{};
  c.convention = convention;
  for (float& v : c.view) v = 0.0f;
  c.view[0] = c.view[5] = c.view[10] = c.view[15] = 1.0f;
  c.view[12] = -0.2f, c.view[13] = -0.1f, c.view[14] = -0.7f;
  const double n = 0.05, f = 3.0, t = 1.0 / std::tan(20.0 * 3.14159265358979323846 / 180.0);
  if (convention == SW_DEPTH_NEGATIVE_ONE_TO_ONE) c.A = (f + n) / (n - f), c.B = 2 * f * n / (n - f);
  if (convention == SW_DEPTH_ZERO_TO_ONE) c.A = f / (n - f), c.B = n * f / (n - f);
  if (convention == SW_DEPTH_REVERSED_Z) c.A = n / (f - n), c.B = n * f / (f - n);
  for (float& v : c.projection) v = 0.0f;
  c.projection[0] = float(t * height / width);
  c.projection[5] = float(t);
  c.projection[10] = float(c.A);
  c.projection[11] = -1.0f;
  c.projection[14] = float(c.B);
  return c;
}

// Where a world point lands (column, row from the top), as the engine's projection puts it.
bool enginePixel(const EngineCamera& c, Vec p, int* column, int* row) {
  const double x = p.x - 0.2, y = p.y - 0.1, z = p.z - 0.7;
  if (z >= 0) return false;
  const double nx = c.projection[0] * x / -z, ny = c.projection[5] * y / -z;
  *column = int(std::floor((nx * 0.5 + 0.5) * kW));
  *row = int(std::floor((1.0 - (ny * 0.5 + 0.5)) * kH));
  return *column >= 0 && *column < kW && *row >= 0 && *row < kH;
}

class EngineFrameTest : public EngineRenderTest,
                        public ::testing::WithParamInterface<std::tuple<swBackend, swDepthConvention>> {
 protected:
  swBackend backend() const { return std::get<0>(GetParam()); }
  swDepthConvention convention() const { return std::get<1>(GetParam()); }

  // Sand in front of the quad (eye depth 0.34-0.42), sand behind it (0.58-0.66), and a block of
  // water in front of it between the two, lifted clear of the sand.
  static void fillFrame(World& w) {
    w.sand(v3(0.05f, 0.0f, 0.28f), v3(0.13f, 0.06f, 0.36f));
    w.sand(v3(0.27f, 0.0f, 0.04f), v3(0.35f, 0.06f, 0.12f));
    w.water(v3(0.16f, 0.1f, 0.28f), v3(0.24f, 0.16f, 0.36f));
  }
  swRenderDef frameDef(const EngineCamera& c) const {
    swRenderDef d = swDefaultRenderDef();
    d.engineCamera = 1;
    std::memcpy(d.view, c.view, sizeof d.view);
    std::memcpy(d.projection, c.projection, sizeof d.projection);
    d.depthConvention = c.convention;
    d.layers = SW_RENDER_SAND | SW_RENDER_WATER | SW_RENDER_SSAO;
    return d;
  }
  // The engine's frame: the quad in `colour` at eye depth 0.5 over the whole picture, then the
  // world drawn into it. The context's clip convention is the engine's during the call, and must be
  // so after it.
  Image frame(const World& w, const EngineCamera& c, const float colour[4], float* quadDepth) {
    const GLenum clipDepth = c.convention == SW_DEPTH_NEGATIVE_ONE_TO_ONE ? kNegativeOneToOne : kZeroToOne;
    g_.ClipControl(kLowerLeft, clipDepth);
    g_.Disable(kScissorTest);
    *quadDepth = c.windowDepth(0.5);
    g_.ClearBufferfv(kColor, 0, colour);
    g_.ClearBufferfv(kDepth, 0, quadDepth);
    g_.Enable(kScissorTest);
    const swRenderDef d = frameDef(c);
    EXPECT_EQ(swWorld_Render(w.id, &d, kW, kH), SW_OK) << swGetLastError();
    GLint mode = 0, depthFunc = 0;
    g_.GetIntegerv(kClipDepthMode, &mode);
    g_.GetIntegerv(kDepthFunc, &depthFunc);
    EXPECT_EQ(GLenum(mode), clipDepth) << "the engine's clip convention is put back";
    EXPECT_EQ(GLenum(depthFunc), kGreater) << "the engine's depth function is put back";
    EXPECT_TRUE(g_.IsEnabled(kBlend));
    EXPECT_FALSE(g_.IsEnabled(kFramebufferSrgb));
    return readBack();
  }
  void TearDown() override {
    if (g_.ClipControl) g_.ClipControl(kLowerLeft, kNegativeOneToOne);
    EngineRenderTest::TearDown();
  }
};

TEST_P(EngineFrameTest, SandInFrontCoversTheScenesQuadSandBehindStaysHiddenWaterShowsItThrough) {
  World w(backend());
  if (!w.ok()) GTEST_SKIP() << "no " << backendName(backend()) << " world here: " << w.error;
  fillFrame(w);
  const EngineCamera c = engineCamera(convention(), kW, kH);
  const bool reversed = convention() == SW_DEPTH_REVERSED_Z;
  const float magenta[4] = {1, 0, 1, 1}, green[4] = {0, 1, 0, 1};
  float quad = 0, quadAgain = 0;
  const Image overMagenta = frame(w, c, magenta, &quad);
  int fc, fr, bc, br, wc, wr;
  ASSERT_TRUE(enginePixel(c, Vec{0.09, 0.03, 0.36}, &fc, &fr));  // the front sand's face
  ASSERT_TRUE(enginePixel(c, Vec{0.31, 0.03, 0.12}, &bc, &br));  // the sand behind the quad
  ASSERT_TRUE(enginePixel(c, Vec{0.20, 0.13, 0.36}, &wc, &wr));  // the water's face
  // The front sand: sand-coloured (warm: red over blue, unlike the quad's magenta) and nearer.
  const Rgba sand = overMagenta.at(fc, fr);
  EXPECT_GT(sand.r, sand.b + 20) << "sand in front of the quad covers it";
  EXPECT_LT(sand.g, 200);
  EXPECT_GT(sand.g, 20) << "not magenta: " << sand.r << " " << sand.g << " " << sand.b;
  const float sandDepth = depthAt(fc, fr);
  if (reversed) EXPECT_GT(sandDepth, quad) << "reversed Z: nearer is larger";
  else EXPECT_LT(sandDepth, quad) << "the sand writes its depth";
  // The depth the engine's own draw of that face would write: the face is at eye depth 0.34, the
  // grains' surfaces up to a radius behind it where the pixel is off a grain's centre.
  const float nearest = c.windowDepth(0.338), farthest = c.windowDepth(0.352);
  EXPECT_GE(sandDepth, std::min(nearest, farthest));
  EXPECT_LE(sandDepth, std::max(nearest, farthest));
  // The sand behind: hidden, the quad's colour and depth exactly (as the 24-bit buffer holds it:
  // read where nothing is drawn).
  const float stored = depthAt(2, 2);
  EXPECT_NEAR(stored, quad, 1e-6);
  const Rgba hidden = overMagenta.at(bc, br);
  EXPECT_EQ(hidden.r, 255);
  EXPECT_EQ(hidden.g, 0);
  EXPECT_EQ(hidden.b, 255) << "sand behind the quad is hidden";
  EXPECT_EQ(depthAt(bc, br), stored);
  // Nothing there: the engine's pixel as it was.
  EXPECT_EQ(maxDifference(overMagenta.at(2, 2), Rgba{255, 0, 255, 255}), 0);
  // The water: drawn (unlike the quad), over the quad's colour (which shows through), no depth.
  const Image overGreen = frame(w, c, green, &quadAgain);
  const Rgba waterOverMagenta = overMagenta.at(wc, wr), waterOverGreen = overGreen.at(wc, wr);
  EXPECT_NE(maxDifference(waterOverMagenta, Rgba{255, 0, 255, 255}), 0) << "water is drawn over the quad";
  EXPECT_GT(waterOverMagenta.b, waterOverGreen.b + 10) << "what is behind the water shows through it";
  EXPECT_GT(waterOverGreen.g, waterOverMagenta.g + 10) << "what is behind the water shows through it";
  EXPECT_GT(waterOverGreen.b, waterOverGreen.r) << "and it is tinted blue";
  EXPECT_GT(waterOverMagenta.b, waterOverMagenta.r) << "and it is tinted blue";
  EXPECT_EQ(depthAt(wc, wr), stored) << "water does not write depth";
  // The front sand is the same over either quad.
  EXPECT_LE(maxDifference(overGreen.at(fc, fr), sand), 1);
}

TEST_P(EngineFrameTest, RenderImageDrawsTheEngineFrameOverTheBackground) {
  World w(backend());
  if (!w.ok()) GTEST_SKIP() << "no " << backendName(backend()) << " world here: " << w.error;
  fillFrame(w);
  const EngineCamera c = engineCamera(convention(), kW, kH);
  const swRenderDef d = frameDef(c);
  Image image(kW, kH);
  ASSERT_EQ(swWorld_RenderImage(w.id, &d, kW, kH, image.rgba.data()), SW_OK) << swGetLastError();
  int fc, fr, bc, br;
  ASSERT_TRUE(enginePixel(c, Vec{0.09, 0.03, 0.36}, &fc, &fr));
  ASSERT_TRUE(enginePixel(c, Vec{0.31, 0.03, 0.12}, &bc, &br));
  EXPECT_EQ(maxDifference(image.at(2, 2), backgroundPixel(d)), 0) << "nothing there: the background";
  const Rgba behind = image.at(bc, br);
  EXPECT_GT(behind.r, behind.b + 20) << "with no scene in front, the farther sand shows";
  float quad = 0;
  const float magenta[4] = {1, 0, 1, 1};
  const Image inFrame = frame(w, c, magenta, &quad);
  EXPECT_LE(maxDifference(image.at(fc, fr), inFrame.at(fc, fr)), 2) << "the front sand as in the engine's frame";
}

// Where the engine gives a copy of its scene's colour, the water refracts that copy instead of
// blending over the framebuffer; linear output writes linear values (darker bytes in an 8-bit
// target without sRGB conversion); a name that is no texture is refused and draws nothing.
TEST_P(EngineFrameTest, WaterRefractsTheEnginesColourCopyAndLinearOutputIsLinear) {
  if (convention() != SW_DEPTH_NEGATIVE_ONE_TO_ONE) GTEST_SKIP() << "colour, not depth: one convention is enough";
  World w(backend());
  if (!w.ok()) GTEST_SKIP() << "no " << backendName(backend()) << " world here: " << w.error;
  fillFrame(w);
  const EngineCamera c = engineCamera(convention(), kW, kH);
  int fc, fr, wc, wr;
  ASSERT_TRUE(enginePixel(c, Vec{0.09, 0.03, 0.36}, &fc, &fr));
  ASSERT_TRUE(enginePixel(c, Vec{0.20, 0.13, 0.36}, &wc, &wr));
  // A blue copy of the scene: the water shows it through, whatever the framebuffer under it holds.
  GLuint copy = 0;
  std::vector<uint8_t> blue(8 * 8 * 4);
  for (size_t i = 0; i < blue.size(); i += 4) blue[i] = 0, blue[i + 1] = 0, blue[i + 2] = 255, blue[i + 3] = 255;
  g_.GenTextures(1, &copy);
  g_.BindTexture(0x0DE1, copy);
  g_.TexImage2D(0x0DE1, 0, GLint(kRgba8), 8, 8, 0, kRgba, kUnsignedByte, blue.data());  // one level: incomplete
  g_.BindTexture(0x0DE1, 0);                                                         // under the default filter
  const float black[4] = {0, 0, 0, 1}, magenta[4] = {1, 0, 1, 1};
  float quad = 0;
  const Image overBlack = frame(w, c, black, &quad);
  const Image blended = frame(w, c, magenta, &quad);
  swRenderDef d = frameDef(c);
  d.sceneColourTexture = copy;
  auto refractedOver = [&](const float colour[4]) {
    g_.Disable(kScissorTest);
    g_.ClearBufferfv(kColor, 0, colour);
    g_.ClearBufferfv(kDepth, 0, &quad);
    EXPECT_EQ(swWorld_Render(w.id, &d, kW, kH), SW_OK) << swGetLastError();
    uint8_t p[4];
    g_.ReadPixels(wc, kH - 1 - wr, 1, 1, kRgba, kUnsignedByte, p);
    g_.Enable(kScissorTest);
    return Rgba{p[0], p[1], p[2], p[3]};
  };
  const Rgba r1 = refractedOver(black), r2 = refractedOver(magenta);
  EXPECT_GT(r1.b, overBlack.at(wc, wr).b + 10) << "the blue copy shows through the water";
  EXPECT_LE(maxDifference(r1, r2), 1) << "and the framebuffer under the water does not";
  g_.Disable(kScissorTest);
  // Linear output: the same sand, written linear, is darker in the bytes.
  d.sceneColourTexture = 0;
  d.linearOutput = 1;
  g_.ClearBufferfv(kColor, 0, magenta);
  g_.ClearBufferfv(kDepth, 0, &quad);
  ASSERT_EQ(swWorld_Render(w.id, &d, kW, kH), SW_OK) << swGetLastError();
  uint8_t linear[4];
  g_.ReadPixels(fc, kH - 1 - fr, 1, 1, kRgba, kUnsignedByte, linear);
  const Rgba encoded = blended.at(fc, fr);
  EXPECT_LT(linear[0] + 20, encoded.r) << "linear values, not sRGB-encoded ones";
  EXPECT_NEAR(linear[0], 255.0 * std::pow(encoded.r / 255.0, 2.2), 6.0) << "and the linear of the same colour";
  // Not a texture here: refused with the reason, and nothing drawn.
  d.linearOutput = 0;
  d.sceneColourTexture = copy + 1000;
  g_.ClearBufferfv(kColor, 0, magenta);
  EXPECT_EQ(swWorld_Render(w.id, &d, kW, kH), SW_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(swGetLastError()).find("sceneColourTexture"), std::string::npos) << swGetLastError();
  uint8_t untouched[4];
  g_.ReadPixels(fc, kH - 1 - fr, 1, 1, kRgba, kUnsignedByte, untouched);
  EXPECT_EQ(untouched[0], 255);
  EXPECT_EQ(untouched[1], 0);
  g_.Enable(kScissorTest);
  g_.DeleteTextures(1, &copy);
}

INSTANTIATE_TEST_SUITE_P(
    BackendsAndConventions, EngineFrameTest,
    ::testing::Combine(::testing::Values(SW_BACKEND_CPU, SW_BACKEND_GL),
                       ::testing::Values(SW_DEPTH_NEGATIVE_ONE_TO_ONE, SW_DEPTH_ZERO_TO_ONE, SW_DEPTH_REVERSED_Z)),
    [](const auto& info) {
      const swDepthConvention c = std::get<1>(info.param);
      return std::string(backendName(std::get<0>(info.param))) + "_" +
             (c == SW_DEPTH_NEGATIVE_ONE_TO_ONE ? "MinusOneToOne" : c == SW_DEPTH_ZERO_TO_ONE ? "ZeroToOne" : "ReversedZ");
    });

}  // namespace
