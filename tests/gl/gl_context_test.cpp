// The headless context comes up, says what it is, and every failure is an error message; libEGL
// is loaded at run time.
#include <cstdlib>
#include <cstring>

#include "backends/gl/egl_loader.h"
#include "backends/gl/gl_compute.h"
#include "backends/gl/shaders/bindings.h"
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
    EXPECT_NE(std::strstr(shader.source, "#define SW_SCAN_BLOCK_SIZE 512"), nullptr) << shader.name;
    ComputeProgram program;
    std::string error;
    EXPECT_TRUE(program.build(gl(), shader.name, shader.source, &error)) << error;
    EXPECT_NE(program.id(), 0u);
  }
  static_assert(SW_SCAN_BLOCK_SIZE == 2 * SW_SCAN_WG_SIZE, "two values per invocation");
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
}

}  // namespace
}  // namespace sw::gl::test
