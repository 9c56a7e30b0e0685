// An OpenGL 4.3+ context for the gl backend: either a headless one of our own through EGL (the
// device platform first, for a real GPU without a display; Mesa's surfaceless platform second), or
// the host engine's context that is current on the calling thread.
//
// Threading rule: a GL context is current on one thread at a time. Every call that touches a
// GlContext (and anything built on it: programs, buffers, passes) is made on the thread where it
// is current. An owned context is made current on the thread that creates it; to move it, call
// release() on the old thread and makeCurrent() on the new one.
//
// libEGL is loaded at run time (egl_loader.h): without it createHeadless fails with the reason.
#pragma once

#include <memory>
#include <string>

#include "backends/gl/gl_api.h"

namespace sw::gl {

// How a GlContext came to be.
enum class GlContextSource {
  EglDevice,       // our own, EGL_EXT_platform_device (GPU machines, no display needed)
  EglSurfaceless,  // our own, EGL_MESA_platform_surfaceless (Mesa, llvmpipe included)
  Host,            // the caller's context, current on the calling thread
};

// Which EGL platforms createHeadless may try; Any tries the device platform, then surfaceless.
enum class HeadlessPlatform { Any, Device, Surfaceless };

struct GlInfo {
  int major = 0;
  int minor = 0;
  std::string version;   // GL_VERSION
  std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string vendor;    // GL_VENDOR
  bool software = false; // a software rasteriser: llvmpipe, softpipe or SWR
  GlContextSource source = GlContextSource::Host;
};

// Resolves a GL entry point by name (eglGetProcAddress, glfwGetProcAddress, SDL_GL_GetProcAddress...).
using GlGetProcAddress = void* (*)(const char* name);

class GlContext {
 public:
  // A headless context of our own, current on the calling thread. Null with *error set when EGL,
  // both platforms, or GL 4.3 core are missing; never aborts.
  static std::unique_ptr<GlContext> createHeadless(std::string* error,
                                                   HeadlessPlatform platform = HeadlessPlatform::Any);

  // The caller's context, current on the calling thread now. getProc resolves entry points; null
  // means eglGetProcAddress (with libglvnd its GL stubs dispatch to whatever context is current,
  // GLX or EGL). Null with *error set when no context is current or it is older than 4.3.
  static std::unique_ptr<GlContext> adoptCurrent(GlGetProcAddress getProc, std::string* error);

  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  const GlFunctions& gl() const { return gl_; }
  const GlInfo& info() const { return info_; }
  bool owned() const { return info_.source != GlContextSource::Host; }

  // Owned contexts only: bind to / unbind from the calling thread. For a host context these do
  // nothing and return true: the host keeps it current.
  bool makeCurrent(std::string* error);
  bool release();

 private:
  GlContext() = default;
  bool loadAndCheck(GlGetProcAddress getProc, std::string* error);

  GlFunctions gl_;
  GlInfo info_;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

// True when a renderer string names a software rasteriser (llvmpipe, softpipe, SWR).
bool isSoftwareRenderer(const std::string& renderer);

const char* toString(GlContextSource source);

}  // namespace sw::gl
