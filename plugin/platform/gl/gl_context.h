// An OpenGL 4.3+ context for the gl backend, the renderer and the Unity plugin: either a headless
// one of our own through EGL (the device platform first, for a real GPU without a display; Mesa's
// surfaceless platform second), or the host engine's context that is current on the calling thread.
//
// Threading rule: a GL context is current on one thread at a time. Every call that touches a
// GlContext (and anything built on it: programs, buffers, passes) is made on the thread where it
// is current. An owned context is made current on the thread that creates it; to use it on another
// thread, release() it on the old one, then bind() (or makeCurrent()) on the new one. bind() and
// unbind() bracket a run of calls and put back whatever the calling thread had current before.
//
// libEGL is loaded at run time (egl_loader.h): without it createHeadless fails with the reason.
#pragma once

#include <memory>
#include <string>

#include "platform/gl/gl_api.h"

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

  // Owned contexts: makes this context current on the calling thread for a run of calls. The
  // outermost bind() records what the thread had current (display, draw and read surfaces,
  // context, bound API) and makes ours current, skipping the switch if it already is; binds nest
  // (a depth count), and the outermost unbind() restores exactly what was recorded, or releases
  // ours if nothing was current. False with *error (and nothing changed) if eglMakeCurrent fails.
  // Host contexts: both do nothing and bind() returns true; the caller keeps its context current.
  // Bind and unbind on the same thread; an unbind() without a bind() does nothing. Destroying a
  // context that is still bound unbinds it first (on the destroying thread).
  bool bind(std::string* error);
  void unbind();
  int bindDepth() const { return bindDepth_; }

  // Owned: this context is current on the calling thread. Host: some context is current.
  bool isCurrent() const;

  // The EGL objects of an owned context (EGLDisplay, EGLContext); null for a host context.
  void* eglDisplay() const { return display_; }
  void* eglContext() const { return context_; }

 private:
  GlContext() = default;
  bool loadAndCheck(GlGetProcAddress getProc, std::string* error);

  GlFunctions gl_;
  GlInfo info_;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  int bindDepth_ = 0;
  bool bindSwitched_ = false;  // the outermost bind made ours current, so unbind restores
  struct SavedState {
    void* display = nullptr, *draw = nullptr, *read = nullptr, *context = nullptr;  // EGL handles
    unsigned contextApi = 0;  // the API the context was current under (EGLenum)
    unsigned boundApi = 0;    // eglQueryAPI at the time
    bool valid = false;       // false where libEGL is missing: nothing to restore
  };
  SavedState saved_;

  friend class EglThreadState;
};

// bind() for the length of a scope; the destructor unbinds if the bind succeeded.
class GlBindScope {
 public:
  GlBindScope(GlContext& context, std::string* error) : context_(context), bound_(context.bind(error)) {}
  ~GlBindScope() {
    if (bound_) context_.unbind();
  }
  GlBindScope(const GlBindScope&) = delete;
  GlBindScope& operator=(const GlBindScope&) = delete;
  bool bound() const { return bound_; }

 private:
  GlContext& context_;
  bool bound_;
};

// The calling thread's current EGL state (display, draw and read surfaces, context, bound API),
// recorded to be put back later: around creating a context that becomes current as a side
// effect, for instance. Where libEGL is missing both calls do nothing.
class EglThreadState {
 public:
  static EglThreadState capture();
  // Makes the recorded context current again, or releases whatever is current now if none was,
  // and rebinds the recorded API. False with *error if eglMakeCurrent fails.
  bool restore(std::string* error) const;
  bool hadContext() const { return state_.context != nullptr; }
  // The EGLContext that was current (null if none, or where libEGL is missing).
  void* context() const { return state_.context; }

 private:
  friend class GlContext;
  GlContext::SavedState state_;
};

// True when a renderer string names a software rasteriser (llvmpipe, softpipe, SWR).
bool isSoftwareRenderer(const std::string& renderer);

const char* toString(GlContextSource source);

}  // namespace sw::gl
