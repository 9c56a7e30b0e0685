// The headless context comes up, says what it is, and every failure is an error message; bind()
// puts back what was current; a context moves between threads; libEGL is loaded at run time.
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include <sandwater/sandwater.h>

#include "platform/gl/egl_loader.h"
#include "backends/gl/gl_compute.h"
#include "backends/gl/shaders/bindings.h"
#include "model/uniforms.h"
#include "gl_test_util.h"
#include "sandwater_gl_shaders.h"

namespace sw::gl::test {
namespace {

TEST(GlRendererNames, SoftwareRasterisersAreRecognised) {
  EXPECT_TRUE(isSoftwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(isSoftwareRenderer("softpipe"));
  EXPECT_TRUE(isSoftwareRenderer("SWR (LLVM 12.0.0, 256 bits)"));
  EXPECT_FALSE(isSoftwareRenderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_FALSE(isSoftwareRenderer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6, DRM 3.54)"));
}

using GlContextTest = GlTest;

TEST_F(GlContextTest, HeadlessContextIsOpenGL43CoreOrLater) {
  const GlInfo& info = context_->info();
  std::printf("[ gl       ] renderer: %s\n[ gl       ] version:  %s (%d.%d)\n[ gl       ] vendor:   %s\n"
              "[ gl       ] via %s, %s\n",
              info.renderer.c_str(), info.version.c_str(), info.major, info.minor, info.vendor.c_str(),
              toString(info.source), info.software ? "software rasteriser" : "hardware");
  EXPECT_TRUE(context_->owned());
  EXPECT_TRUE(info.major > 4 || (info.major == 4 && info.minor >= 3)) << info.version;
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_EQ(info.software, isSoftwareRenderer(info.renderer));
  // Mesa's llvmpipe must be told apart from a GPU: `auto` depends on it.
  if (info.renderer.find("llvmpipe") != std::string::npos) {
    EXPECT_TRUE(info.software);
  }
  GLint profile = 0;
  gl().GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT) << "profile mask " << profile;
  EXPECT_EQ(gl().GetError(), GL_NO_ERROR);
}

TEST_F(GlContextTest, BothEglPlatformsAreTriedAndEachSaysWhyItFails) {
  // Each platform on its own: on Mesa both give llvmpipe; elsewhere one may fail, with a reason.
  for (HeadlessPlatform platform : {HeadlessPlatform::Device, HeadlessPlatform::Surfaceless}) {
    std::string error;
    auto context = GlContext::createHeadless(&error, platform);
    const bool device = platform == HeadlessPlatform::Device;
    if (context) {
      EXPECT_EQ(context->info().source, device ? GlContextSource::EglDevice : GlContextSource::EglSurfaceless);
      std::printf("[ gl       ] %s: %s\n", toString(context->info().source), context->info().renderer.c_str());
    } else {
      std::printf("[ gl       ] %s only: %s\n", device ? "device" : "surfaceless", error.c_str());
      EXPECT_NE(error.find("not asked for"), std::string::npos) << error;
    }
  }
  std::string error;
  ASSERT_TRUE(context_->makeCurrent(&error)) << error;
}

TEST_F(GlContextTest, AdoptsTheCurrentContextAndRefusesWhenNoneIsCurrent) {
  std::string error;
  auto host = GlContext::adoptCurrent(nullptr, &error);
  ASSERT_TRUE(host) << error;
  EXPECT_FALSE(host->owned());
  EXPECT_EQ(host->info().source, GlContextSource::Host);
  EXPECT_EQ(host->info().renderer, context_->info().renderer);
  host.reset();  // adopting never destroys the host's context
  EXPECT_NE(gl().GetString(GL_VERSION), nullptr);

  ASSERT_TRUE(context_->release());
  auto none = GlContext::adoptCurrent(nullptr, &error);
  EXPECT_FALSE(none);
  EXPECT_NE(error.find("no OpenGL context is current"), std::string::npos) << error;
  ASSERT_TRUE(context_->makeCurrent(&error)) << error;
  EXPECT_NE(gl().GetString(GL_VERSION), nullptr);
}

TEST(GlContextFailures, AGetProcThatFindsNothingGivesAnErrorNotACrash) {
  std::string error;
  auto context = GlContext::adoptCurrent([](const char*) -> void* { return nullptr; }, &error);
  EXPECT_FALSE(context);
  EXPECT_NE(error.find("glDispatchCompute"), std::string::npos) << error;
}

TEST_F(GlContextTest, TwoContextsInOneProcessCoexist) {
  std::string error;
  auto second = GlContext::createHeadless(&error);
  ASSERT_TRUE(second) << error;  // now current instead of the first
  EXPECT_EQ(second->info().renderer, context_->info().renderer);
  second.reset();
  ASSERT_TRUE(context_->makeCurrent(&error)) << error;
  ComputeProgram program;
  EXPECT_TRUE(program.build(gl(), "scan_blocks", shaders::scan_blocks, &error)) << error;
}

TEST_F(GlContextTest, EveryEmbeddedShaderCompilesWithTheSharedBindings) {
  ASSERT_GE(std::size(shaders::all), 2u);
  for (const auto& shader : shaders::all) {
    EXPECT_EQ(std::strncmp(shader.source, "#version 430 core\n", 18), 0) << shader.name;
    EXPECT_NE(std::strstr(shader.source, "#define SW_SCAN_BLOCK_SIZE 1024"), nullptr) << shader.name;
    ComputeProgram program;
    std::string error;
    // As the backend builds them: the model's prelude (the uniform block, sandwater.h's values) after
    // the #version line.
    const std::string source = sw::model::withGlslPrelude(shader.source, SW_UBO_CONSTANTS);
    EXPECT_TRUE(program.build(gl(), shader.name, source.c_str(), &error)) << error;
    EXPECT_NE(program.id(), 0u);
  }
  static_assert(SW_SCAN_BLOCK_SIZE == SW_SCAN_PER_INVOCATION * SW_SCAN_WG_SIZE, "a block is its invocations' runs");
}

TEST_F(GlContextTest, ABrokenShaderGivesTheCompilersLog) {
  const char* broken =
      "#version 430 core\n"
      "layout(local_size_x = 64) in;\n"
      "void main() { undeclaredThing = 1u; }\n";
  ComputeProgram program;
  std::string error;
  EXPECT_FALSE(program.build(gl(), "broken", broken, &error));
  EXPECT_EQ(program.id(), 0u);
  std::printf("[ gl       ] %s\n", error.c_str());
  EXPECT_NE(error.find("compute shader broken does not compile"), std::string::npos) << error;
  EXPECT_NE(error.find("undeclaredThing"), std::string::npos) << "the driver's log names the culprit: " << error;
  EXPECT_EQ(gl().GetError(), GL_NO_ERROR);

  // A shader that compiles but cannot link (no main) reports the link log instead.
  const char* noMain = "#version 430 core\nlayout(local_size_x = 64) in;\nvoid helper() {}\n";
  EXPECT_FALSE(program.build(gl(), "no_main", noMain, &error));
  EXPECT_NE(error.find("no_main"), std::string::npos) << error;
}

// ---------------------------------------------------------------- bind / unbind

TEST_F(GlContextTest, BindMakesOursCurrentAndUnbindRestoresTheContextThatWasCurrent) {
  std::string error;
  auto other = GlContext::createHeadless(&error);  // now current instead of context_
  ASSERT_TRUE(other) << error;
  ASSERT_TRUE(other->isCurrent());
  ASSERT_FALSE(context_->isCurrent());

  ASSERT_TRUE(context_->bind(&error)) << error;
  EXPECT_EQ(context_->bindDepth(), 1);
  EXPECT_TRUE(context_->isCurrent());
  EXPECT_FALSE(other->isCurrent());
  EXPECT_EQ(eglLibrary().GetCurrentContext(), context_->eglContext());
  EXPECT_NE(gl().GetString(GL_VERSION), nullptr);

  {
    GlBindScope nested(*context_, &error);  // nothing switches
    EXPECT_TRUE(nested.bound()) << error;
    EXPECT_EQ(context_->bindDepth(), 2);
  }
  EXPECT_EQ(context_->bindDepth(), 1);
  EXPECT_TRUE(context_->isCurrent()) << "an inner unbind keeps ours current";

  context_->unbind();
  EXPECT_EQ(context_->bindDepth(), 0);
  EXPECT_TRUE(other->isCurrent()) << "the outermost unbind puts back the context that was current";
  EXPECT_FALSE(context_->isCurrent());
  EXPECT_EQ(eglLibrary().GetCurrentContext(), other->eglContext());
  EXPECT_EQ(eglLibrary().GetCurrentDisplay(), other->eglDisplay());

  context_->unbind();  // one too many: ignored
  EXPECT_EQ(context_->bindDepth(), 0);
  EXPECT_TRUE(other->isCurrent());

  // Destroyed while bound (twice): what was current before still comes back.
  auto third = GlContext::createHeadless(&error);
  ASSERT_TRUE(third) << error;
  ASSERT_TRUE(other->makeCurrent(&error)) << error;
  ASSERT_TRUE(third->bind(&error) && third->bind(&error)) << error;
  third.reset();
  EXPECT_TRUE(other->isCurrent());
  other.reset();
  ASSERT_TRUE(context_->makeCurrent(&error)) << error;
}

TEST_F(GlContextTest, UnbindReleasesWhenNothingWasCurrentAndKeepsOursWhenItWas) {
  std::string error;
  ASSERT_TRUE(context_->release());
  ASSERT_EQ(eglLibrary().GetCurrentContext(), EGL_NO_CONTEXT);
  ASSERT_TRUE(context_->bind(&error)) << error;
  EXPECT_TRUE(context_->isCurrent());
  EXPECT_NE(gl().GetString(GL_RENDERER), nullptr);
  context_->unbind();
  EXPECT_EQ(eglLibrary().GetCurrentContext(), EGL_NO_CONTEXT);
  EXPECT_FALSE(GlContext::adoptCurrent(nullptr, &error)) << "nothing is current after the unbind";

  // Ours current already: bind switches nothing and unbind leaves it current.
  ASSERT_TRUE(context_->makeCurrent(&error)) << error;
  ASSERT_TRUE(context_->bind(&error)) << error;
  EXPECT_TRUE(context_->isCurrent());
  context_->unbind();
  EXPECT_TRUE(context_->isCurrent());
  EXPECT_NE(gl().GetString(GL_VERSION), nullptr);
}

TEST_F(GlContextTest, UnbindPutsBackTheBoundClientApi) {
  const EglLibrary& egl = eglLibrary();
  std::string error;
  ASSERT_TRUE(context_->release());
  if (!egl.BindAPI(EGL_OPENGL_ES_API)) GTEST_SKIP() << "this EGL has no OpenGL ES API to bind";
  ASSERT_TRUE(context_->bind(&error)) << error;
  EXPECT_EQ(egl.QueryAPI(), static_cast<EGLenum>(EGL_OPENGL_API)) << "GL calls follow a bind";
  context_->unbind();
  EXPECT_EQ(egl.QueryAPI(), static_cast<EGLenum>(EGL_OPENGL_ES_API));
  egl.BindAPI(EGL_OPENGL_API);
  EXPECT_EQ(egl.GetCurrentContext(), EGL_NO_CONTEXT);
  ASSERT_TRUE(context_->makeCurrent(&error)) << error;
}

TEST_F(GlContextTest, AHostContextsBindAndUnbindChangeNothing) {
  std::string error;
  auto host = GlContext::adoptCurrent(nullptr, &error);
  ASSERT_TRUE(host) << error;
  ASSERT_TRUE(context_->release());  // the host's rule: it keeps its context current, not us
  EXPECT_TRUE(host->bind(&error));
  EXPECT_EQ(host->bindDepth(), 0);
  EXPECT_EQ(eglLibrary().GetCurrentContext(), EGL_NO_CONTEXT) << "a host bind makes nothing current";
  host->unbind();
  ASSERT_TRUE(context_->makeCurrent(&error)) << error;
  EXPECT_TRUE(host->bind(&error));
  host->unbind();
  EXPECT_TRUE(context_->isCurrent()) << "a host unbind releases nothing";
}

TEST_F(GlContextTest, ThreadStateCaptureAndRestoreAroundANewContext) {
  // What resolveAutoBackend does around its probe: the caller's context is current again after.
  const EglThreadState before = EglThreadState::capture();
  EXPECT_TRUE(before.hadContext());
  std::string error;
  auto probe = GlContext::createHeadless(&error);
  ASSERT_TRUE(probe) << error;
  EXPECT_FALSE(context_->isCurrent());
  probe.reset();
  ASSERT_TRUE(before.restore(&error)) << error;
  EXPECT_TRUE(context_->isCurrent());
}

TEST_F(GlContextTest, AnAutoWorldProbesWithoutDisturbingTheCallersContext) {
  // Through the library (its own copy of the loader, the same libEGL): SW_BACKEND_AUTO creates and
  // destroys a probe context the first time, then puts back what this thread had current.
  swWorldDef def = swDefaultWorldDef();
  def.maxParticles = 100;
  swWorldId world{};
  ASSERT_EQ(swCreateWorld(&def, &world), SW_OK) << swGetLastError();
  EXPECT_TRUE(context_->isCurrent()) << "the probe left another context (or none) current";
  EXPECT_NE(gl().GetString(GL_VERSION), nullptr);
  swWorldInfo info{};
  info.structSize = sizeof info;
  ASSERT_EQ(swWorld_GetInfo(world, &info), SW_OK) << swGetLastError();
  std::printf("[ gl       ] auto: %s, \"%s\"\n", info.backendName, info.renderer);
  const char* forced = std::getenv("SANDWATER_BACKEND");
  if (context_->info().software && !(forced && *forced)) {
    // The probe sees what this context sees: a software rasteriser, so cpu, and the reason.
    EXPECT_EQ(info.backend, SW_BACKEND_CPU);
    EXPECT_NE(std::strstr(info.renderer, "(auto: the only OpenGL is "), nullptr) << info.renderer;
    EXPECT_NE(std::strstr(info.renderer, "software rasteriser)"), nullptr) << info.renderer;
  }
  EXPECT_EQ(swDestroyWorld(world), SW_OK);
  EXPECT_TRUE(context_->isCurrent());
}

// Makes a context on one thread, releases it there, and returns it (or null with *error).
std::unique_ptr<GlContext> contextMadeOnAnotherThread(std::string* error) {
  std::unique_ptr<GlContext> context;
  std::thread maker([&] {
    context = GlContext::createHeadless(error);
    if (context && !context->release()) *error = "release() failed on the creating thread";
  });
  maker.join();
  return context;
}

TEST(GlContextThreads, AContextMadeOnOneThreadIsBoundAndComputesOnAnother) {
  std::string error;
  std::unique_ptr<GlContext> context = contextMadeOnAnotherThread(&error);
  if (!context) {
    if (glRequired()) FAIL() << "SANDWATER_GL_REQUIRED=1 but: " << error;
    GTEST_SKIP() << "no OpenGL 4.3 context: " << error;
  }
  EXPECT_FALSE(context->isCurrent()) << "made current only on the thread that created it";

  constexpr uint32_t n = 1500;  // three scan blocks and a second level
  std::vector<uint32_t> result(n, 0xFFFFFFFFu);
  std::string renderer, workerError;
  bool bound = false, scanned = false, currentAfter = true;
  std::thread worker([&] {
    bound = context->bind(&workerError);
    if (!bound) return;
    const GlFunctions& gl = context->gl();
    const GLubyte* text = gl.GetString(GL_RENDERER);
    renderer = text ? reinterpret_cast<const char*>(text) : "";
    {
      GlPrefixSum scan;
      if (scan.init(gl, &workerError)) {
        const std::vector<uint32_t> ones(n, 1u);
        GlBuffer buffer;
        buffer.allocate(gl, n * sizeof(uint32_t), ones.data());
        scan.scan(buffer.id(), buffer.id(), n);
        buffer.download(0, n * sizeof(uint32_t), result.data());
        scanned = gl.GetError() == GL_NO_ERROR;
      }
    }  // GL objects go while the context is current here
    context->unbind();
    currentAfter = context->isCurrent();
  });
  worker.join();

  ASSERT_TRUE(bound) << workerError;
  EXPECT_EQ(renderer, context->info().renderer);
  ASSERT_TRUE(scanned) << workerError;
  size_t wrong = 0;
  for (uint32_t i = 0; i < n; ++i) wrong += result[i] != i;
  EXPECT_EQ(wrong, 0u) << "exclusive scan of ones on the second thread; result[" << n - 1 << "] = " << result[n - 1];
  EXPECT_FALSE(currentAfter) << "the worker's unbind released it there";

  // Free again: this thread may take it in turn.
  ASSERT_TRUE(context->bind(&error)) << error;
  EXPECT_NE(context->gl().GetString(GL_VERSION), nullptr);
  context->unbind();
  EXPECT_FALSE(context->isCurrent());
}

// ---------------------------------------------------------------- libEGL at run time

TEST(EglLoader, AMissingLibraryIsAnErrorThatSaysWhatToInstall) {
  const EglLibrary lib = loadEglLibrary("libsandwater-test-no-such-egl.so.1");
  EXPECT_FALSE(lib.ok());
  EXPECT_EQ(lib.handle, nullptr);
  EXPECT_EQ(lib.MakeCurrent, nullptr);
  EXPECT_NE(lib.error.find("libsandwater-test-no-such-egl.so.1 not found"), std::string::npos) << lib.error;
  EXPECT_NE(lib.error.find("install libegl1"), std::string::npos) << lib.error;
}

TEST(EglLoader, ALibraryWithoutTheFunctionsNamesWhatIsMissing) {
  const EglLibrary lib = loadEglLibrary("libm.so.6");  // loads, has no egl* at all
  EXPECT_FALSE(lib.ok());
  EXPECT_NE(lib.error.find("lacks eglGetError"), std::string::npos) << lib.error;
  EXPECT_NE(lib.error.find("eglGetCurrentSurface"), std::string::npos) << lib.error;
  EXPECT_EQ(lib.GetError, nullptr) << "a partial table is never handed out";
}

TEST(EglLoader, TheProcessLibraryIsLoadedOnceAndComplete) {
  const EglLibrary& lib = eglLibrary();
  EXPECT_EQ(&lib, &eglLibrary());
  if (!lib.ok()) {
    if (glRequired()) FAIL() << "SANDWATER_GL_REQUIRED=1 but: " << lib.error;
    GTEST_SKIP() << lib.error;
  }
  EXPECT_NE(lib.handle, nullptr);
  EXPECT_NE(lib.GetProcAddress, nullptr);
  EXPECT_NE(lib.GetCurrentSurface, nullptr);
  EXPECT_FALSE(lib.path.empty());
}

// Run by the ctest gl_without_libegl with SANDWATER_LIBEGL naming a library that does not exist:
// the process then has no EGL, and every entry point says so instead of crashing.
TEST(GlWithoutEgl, ContextsFailWithTheLoadersMessage) {
  const char* forced = std::getenv("SANDWATER_LIBEGL");
  if (!forced || !*forced) GTEST_SKIP() << "run by the ctest gl_without_libegl (SANDWATER_LIBEGL=<missing>)";
  ASSERT_FALSE(eglLibrary().ok()) << "SANDWATER_LIBEGL=" << forced << " loaded: it must name a missing file";
  std::string error;
  EXPECT_FALSE(GlContext::createHeadless(&error));
  EXPECT_NE(error.find(std::string(forced) + " not found"), std::string::npos) << error;
  EXPECT_FALSE(GlContext::createHeadless(nullptr, HeadlessPlatform::Surfaceless));
  error.clear();
  EXPECT_FALSE(GlContext::adoptCurrent(nullptr, &error));
  EXPECT_NE(error.find("eglGetProcAddress is unavailable"), std::string::npos) << error;
  // A loader of the caller's own still works without libEGL; here nothing is current, and it says so.
  error.clear();
  EXPECT_FALSE(GlContext::adoptCurrent([](const char*) -> void* { return nullptr; }, &error));
  EXPECT_NE(error.find("entry points missing"), std::string::npos) << error;
  const EglThreadState state = EglThreadState::capture();  // no EGL: empty, and restoring is a no-op
  EXPECT_FALSE(state.hadContext());
  EXPECT_TRUE(state.restore(&error));
}

}  // namespace
}  // namespace sw::gl::test
