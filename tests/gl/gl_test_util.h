// A headless GL context per test, or a skip that says why there is none.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "platform/gl/gl_context.h"

namespace sw::gl::test {

// SANDWATER_GL_REQUIRED=1 turns "no context" from a skip into a failure (for machines known to
// have GL, so that a broken EGL setup cannot pass silently).
inline bool glRequired() {
  const char* v = std::getenv("SANDWATER_GL_REQUIRED");
  return v && v[0] == '1';
}

class GlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    context_ = GlContext::createHeadless(&error);
    if (!context_) {
      if (glRequired()) FAIL() << "SANDWATER_GL_REQUIRED=1 but: " << error;
      GTEST_SKIP() << "no OpenGL 4.3 context: " << error;
    }
  }
  void TearDown() override { context_.reset(); }

  const GlFunctions& gl() const { return context_->gl(); }
  std::unique_ptr<GlContext> context_;
};

}  // namespace sw::gl::test
