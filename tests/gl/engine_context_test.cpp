// The engine path, through the public C API only: the test is the engine. It makes its own GL
// context current, hands it to a gl world (SW_GL_CONTEXT_CURRENT), steps, and draws the particles
// straight from the GL buffer the world exposes (swWorld_GetGLBuffer) into a framebuffer it owns,
// then checks the pixels against the positions read back through swWorld_MapBuffer.
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <EGL/egl.h>

#include <cstring>
#include <string>
#include <vector>

#include "gl_test_util.h"

namespace {

using namespace sw::gl;

// The few drawing entry points an engine would have; loaded by the test itself.
struct DrawGl {
  GLuint (*CreateShader)(GLenum);
  void (*ShaderSource)(GLuint, GLsizei, const GLchar* const*, const GLint*);
  void (*CompileShader)(GLuint);
  void (*GetShaderiv)(GLuint, GLenum, GLint*);
  GLuint (*CreateProgram)();
  void (*AttachShader)(GLuint, GLuint);
  void (*LinkProgram)(GLuint);
  void (*GetProgramiv)(GLuint, GLenum, GLint*);
  void (*UseProgram)(GLuint);
  void (*DeleteProgram)(GLuint);
  void (*DeleteShader)(GLuint);
  GLint (*GetUniformLocation)(GLuint, const GLchar*);
  void (*Uniform4f)(GLint, float, float, float, float);
  void (*GenFramebuffers)(GLsizei, GLuint*);
  void (*BindFramebuffer)(GLenum, GLuint);
  void (*GenRenderbuffers)(GLsizei, GLuint*);
  void (*BindRenderbuffer)(GLenum, GLuint);
  void (*RenderbufferStorage)(GLenum, GLenum, GLsizei, GLsizei);
  void (*FramebufferRenderbuffer)(GLenum, GLenum, GLenum, GLuint);
  GLenum (*CheckFramebufferStatus)(GLenum);
  void (*DeleteFramebuffers)(GLsizei, const GLuint*);
  void (*DeleteRenderbuffers)(GLsizei, const GLuint*);
  void (*GenVertexArrays)(GLsizei, GLuint*);
  void (*BindVertexArray)(GLuint);
  void (*DeleteVertexArrays)(GLsizei, const GLuint*);
  void (*BindBuffer)(GLenum, GLuint);
  void (*VertexAttribPointer)(GLuint, GLint, GLenum, GLboolean, GLsizei, const void*);
  void (*EnableVertexAttribArray)(GLuint);
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei);
  void (*ClearColor)(float, float, float, float);
  void (*Clear)(GLbitfield);
  void (*Enable)(GLenum);
  void (*DrawArrays)(GLenum, GLint, GLsizei);
  void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
  void (*GetBufferSubData)(GLenum, GLintptr, GLsizeiptr, void*);
  void (*Finish)();

  bool load() {
    bool ok = true;
    auto get = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(eglGetProcAddress(name));
      ok = ok && fn != nullptr;
    };
    get(CreateShader, "glCreateShader"); get(ShaderSource, "glShaderSource"); get(CompileShader, "glCompileShader");
    get(GetShaderiv, "glGetShaderiv"); get(CreateProgram, "glCreateProgram"); get(AttachShader, "glAttachShader");
    get(LinkProgram, "glLinkProgram"); get(GetProgramiv, "glGetProgramiv"); get(UseProgram, "glUseProgram");
    get(DeleteProgram, "glDeleteProgram"); get(DeleteShader, "glDeleteShader");
    get(GetUniformLocation, "glGetUniformLocation"); get(Uniform4f, "glUniform4f");
    get(GenFramebuffers, "glGenFramebuffers"); get(BindFramebuffer, "glBindFramebuffer");
    get(GenRenderbuffers, "glGenRenderbuffers"); get(BindRenderbuffer, "glBindRenderbuffer");
    get(RenderbufferStorage, "glRenderbufferStorage"); get(FramebufferRenderbuffer, "glFramebufferRenderbuffer");
    get(CheckFramebufferStatus, "glCheckFramebufferStatus"); get(DeleteFramebuffers, "glDeleteFramebuffers");
    get(DeleteRenderbuffers, "glDeleteRenderbuffers"); get(GenVertexArrays, "glGenVertexArrays");
    get(BindVertexArray, "glBindVertexArray"); get(DeleteVertexArrays, "glDeleteVertexArrays");
    get(BindBuffer, "glBindBuffer"); get(VertexAttribPointer, "glVertexAttribPointer");
    get(EnableVertexAttribArray, "glEnableVertexAttribArray"); get(Viewport, "glViewport");
    get(ClearColor, "glClearColor"); get(Clear, "glClear"); get(Enable, "glEnable"); get(DrawArrays, "glDrawArrays");
    get(ReadPixels, "glReadPixels"); get(GetBufferSubData, "glGetBufferSubData"); get(Finish, "glFinish");
    return ok;
  }
};

constexpr GLenum kVertexShader = 0x8B31, kFragmentShader = 0x8B30, kFramebuffer = 0x8D40, kRenderbuffer = 0x8D41;
constexpr GLenum kRgba8 = 0x8058, kColorAttachment0 = 0x8CE0, kFramebufferComplete = 0x8CD5, kArrayBuffer = 0x8892;
constexpr GLenum kFloat = 0x1406, kPoints = 0x0000, kRgba = 0x1908, kUnsignedByte = 0x1401;
constexpr GLbitfield kColorBufferBit = 0x4000;
constexpr GLenum kProgramPointSize = 0x8642;

// Top view: x and z of the domain [0, 0.4]^2 onto the framebuffer; 3-pixel points.
const char* kVertex = R"(#version 430 core
layout(location = 0) in vec4 position;
void main() {
  gl_Position = vec4(position.x / 0.4 * 2.0 - 1.0, position.z / 0.4 * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = 3.0;
})";
const char* kFragment = R"(#version 430 core
out vec4 colour;
void main() { colour = vec4(1.0, 0.8, 0.5, 1.0); })";

constexpr int kSize = 64;

class EngineContextTest : public sw::gl::test::GlTest {};

TEST_F(EngineContextTest, AWorldStepsInTheHostsContextAndItsBufferDrawsWithoutACopy) {
  DrawGl g{};
  ASSERT_TRUE(g.load()) << "drawing entry points missing";

  swWorldDef def = swDefaultWorldDef();
  def.backend = SW_BACKEND_GL;
  def.glContext = SW_GL_CONTEXT_CURRENT;
  def.domainMax = swVec3{0.4f, 0.4f, 0.4f};
  def.maxParticles = 4000;
  swWorldId world{};
  ASSERT_EQ(swCreateWorld(&def, &world), SW_OK) << swGetLastError();
  swWorldInfo info{};
  ASSERT_EQ(swWorld_GetInfo(world, &info), SW_OK);
  EXPECT_STREQ(info.backendName, "gl");
  EXPECT_EQ(std::string(info.renderer), context_->info().renderer) << "the world runs in the host's context";

  // Sand only in the quarter x, z < 0.2 of the domain, so the picture has a lit and a dark half.
  swBoxDef box = swDefaultBoxDef();
  box.lo = swVec3{0.02f, 0.0f, 0.02f};
  box.hi = swVec3{0.18f, 0.06f, 0.18f};
  uint32_t added = 0;
  ASSERT_EQ(swWorld_AddSandBox(world, &box, &added), SW_OK) << swGetLastError();
  ASSERT_GT(added, 0u);
  ASSERT_EQ(swWorld_Step(world, 1.0f / 60.0f, 0), SW_OK) << swGetLastError();

  swGLBufferView view{};
  ASSERT_EQ(swWorld_GetGLBuffer(world, SW_BUFFER_POSITIONS, &view), SW_OK) << swGetLastError();
  EXPECT_NE(view.name, 0u);
  EXPECT_EQ(view.count, added);
  EXPECT_EQ(view.stride, 16u);

  // The buffer holds what MapBuffer gives (xyz; w is the radius on the GPU).
  std::vector<float> gpu(size_t(view.count) * 4);
  g.BindBuffer(kArrayBuffer, view.name);
  g.GetBufferSubData(kArrayBuffer, view.offset, GLsizeiptr(gpu.size() * 4), gpu.data());
  g.BindBuffer(kArrayBuffer, 0);
  swBufferView mapped{};
  ASSERT_EQ(swWorld_MapBuffer(world, SW_BUFFER_POSITIONS, &mapped), SW_OK);
  ASSERT_EQ(mapped.count, view.count);
  std::vector<bool> expectLit(kSize * kSize, false);
  for (uint32_t i = 0; i < mapped.count; ++i) {
    const float* x = reinterpret_cast<const float*>(static_cast<const char*>(mapped.data) + size_t(i) * mapped.stride);
    for (int a = 0; a < 3; ++a) ASSERT_EQ(gpu[4 * i + a], x[a]) << "particle " << i;
    EXPECT_NEAR(gpu[4 * i + 3], info.particleRadius, 1e-6f) << "dry grain radius in w";
    const int px = int(x[0] / 0.4f * kSize), pz = int(x[2] / 0.4f * kSize);
    if (px >= 0 && px < kSize && pz >= 0 && pz < kSize) expectLit[size_t(pz) * kSize + size_t(px)] = true;
  }
  ASSERT_EQ(swWorld_UnmapBuffer(world, SW_BUFFER_POSITIONS), SW_OK);

  // Draw the particles from the world's buffer into a framebuffer the test owns.
  GLuint fbo = 0, rbo = 0, vao = 0;
  g.GenRenderbuffers(1, &rbo);
  g.BindRenderbuffer(kRenderbuffer, rbo);
  g.RenderbufferStorage(kRenderbuffer, kRgba8, kSize, kSize);
  g.GenFramebuffers(1, &fbo);
  g.BindFramebuffer(kFramebuffer, fbo);
  g.FramebufferRenderbuffer(kFramebuffer, kColorAttachment0, kRenderbuffer, rbo);
  ASSERT_EQ(g.CheckFramebufferStatus(kFramebuffer), kFramebufferComplete);
  auto compile = [&](GLenum type, const char* src) {
    GLuint s = g.CreateShader(type);
    g.ShaderSource(s, 1, &src, nullptr);
    g.CompileShader(s);
    GLint ok = 0;
    g.GetShaderiv(s, 0x8B81, &ok);
    EXPECT_EQ(ok, 1);
    return s;
  };
  const GLuint vs = compile(kVertexShader, kVertex), fs = compile(kFragmentShader, kFragment);
  const GLuint program = g.CreateProgram();
  g.AttachShader(program, vs);
  g.AttachShader(program, fs);
  g.LinkProgram(program);
  GLint linked = 0;
  g.GetProgramiv(program, 0x8B82, &linked);
  ASSERT_EQ(linked, 1);
  g.GenVertexArrays(1, &vao);
  g.BindVertexArray(vao);
  g.BindBuffer(kArrayBuffer, view.name);
  g.VertexAttribPointer(0, 4, kFloat, 0, GLsizei(view.stride), reinterpret_cast<const void*>(size_t(view.offset)));
  g.EnableVertexAttribArray(0);
  g.Enable(kProgramPointSize);
  g.Viewport(0, 0, kSize, kSize);
  g.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  g.Clear(kColorBufferBit);
  g.UseProgram(program);
  g.DrawArrays(kPoints, 0, GLsizei(view.count));
  std::vector<uint8_t> pixels(size_t(kSize) * kSize * 4);
  g.ReadPixels(0, 0, kSize, kSize, kRgba, kUnsignedByte, pixels.data());

  int litWhereExpected = 0, expected = 0, litFarAway = 0;
  for (int z = 0; z < kSize; ++z)
    for (int x = 0; x < kSize; ++x) {
      const bool lit = pixels[(size_t(z) * kSize + size_t(x)) * 4] > 128;
      if (expectLit[size_t(z) * kSize + size_t(x)]) {
        ++expected;
        litWhereExpected += lit ? 1 : 0;
      }
      if (x > kSize / 2 + 4 || z > kSize / 2 + 4) litFarAway += lit ? 1 : 0;
    }
  EXPECT_GE(expected, 60) << "an 8 x 8 grid of grain columns, seen from above";
  EXPECT_EQ(litWhereExpected, expected) << "every pixel under a particle is drawn";
  EXPECT_EQ(litFarAway, 0) << "nothing is drawn where there is no sand";

  g.BindVertexArray(0);
  g.DeleteVertexArrays(1, &vao);
  g.BindFramebuffer(kFramebuffer, 0);
  g.DeleteFramebuffers(1, &fbo);
  g.DeleteRenderbuffers(1, &rbo);
  g.DeleteProgram(program);
  g.DeleteShader(vs);
  g.DeleteShader(fs);
  EXPECT_EQ(swDestroyWorld(world), SW_OK);
}

TEST(EngineContext, WithNoContextCurrentTheWorldIsRefusedWithAReason) {
  swWorldDef def = swDefaultWorldDef();
  def.backend = SW_BACKEND_GL;
  def.glContext = SW_GL_CONTEXT_CURRENT;
  swWorldId world{1, 1};
  EXPECT_EQ(swCreateWorld(&def, &world), SW_ERROR_BACKEND_UNAVAILABLE);
  EXPECT_EQ(world.index1, 0u) << "the null id on failure";
  EXPECT_NE(std::string(swGetLastError()).find("context"), std::string::npos) << swGetLastError();
}

}  // namespace
