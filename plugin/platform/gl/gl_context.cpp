#include "platform/gl/gl_context.h"

#include "platform/gl/egl_loader.h"

#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace sw::gl {
namespace {

// Tokens from EGL 1.5 / EGL_KHR_create_context / EGL_EXT_platform_device /
// EGL_MESA_platform_surfaceless; the values are fixed by the registry, declared in case an old
// eglext.h lacks them.
constexpr EGLint kContextMajorVersion = 0x3098;       // EGL_CONTEXT_MAJOR_VERSION(_KHR)
constexpr EGLint kContextMinorVersion = 0x30FB;       // EGL_CONTEXT_MINOR_VERSION(_KHR)
constexpr EGLint kContextProfileMask = 0x30FD;        // EGL_CONTEXT_OPENGL_PROFILE_MASK(_KHR)
constexpr EGLint kContextCoreProfileBit = 0x00000001; // EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT(_KHR)
constexpr EGLenum kPlatformDevice = 0x313F;           // EGL_PLATFORM_DEVICE_EXT
constexpr EGLenum kPlatformSurfaceless = 0x31DD;      // EGL_PLATFORM_SURFACELESS_MESA
constexpr EGLint kDeviceExtensions = EGL_EXTENSIONS;  // for eglQueryDeviceStringEXT

using QueryDevicesFn = EGLBoolean(EGLAPIENTRY*)(EGLint, void**, EGLint*);
using QueryDeviceStringFn = const char*(EGLAPIENTRY*)(void*, EGLint);
using GetPlatformDisplayFn = EGLDisplay(EGLAPIENTRY*)(EGLenum, void*, const EGLint*);

// Whole-word search in a space-separated extension list.
bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t len = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += len) {
    const bool startOk = p == list || p[-1] == ' ';
    const bool endOk = p[len] == '\0' || p[len] == ' ';
    if (startOk && endOk) return true;
  }
  return false;
}

const char* eglErrorName(EGLint code) {
  switch (code) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "EGL error";
  }
}

std::string eglErrorText(const EglLibrary& egl, const char* what) {
  const EGLint code = egl.GetError();
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s failed (%s, 0x%04X)", what, eglErrorName(code), static_cast<unsigned>(code));
  return buf;
}

// Puts back an API that eglQueryAPI reported; EGL_NONE (no client API at all) is left alone.
void rebindApi(const EglLibrary& egl, EGLenum api) {
  if (api != EGL_NONE) egl.BindAPI(api);
}

// Only called once eglLibrary() loaded: createHeadless and adoptCurrent check first.
void* eglLoader(const char* name) { return reinterpret_cast<void*>(eglLibrary().GetProcAddress(name)); }

struct EglAttempt {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

// Initialises the display and creates a current 4.3 core context on it, or explains why not.
// The display is not terminated on failure: EGL displays are shared per process, and another
// GlContext may be using this one.
bool createOn(const EglLibrary& egl, EGLDisplay display, EglAttempt* out, std::string* why) {
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY) { *why = "no display"; return false; }
  if (!egl.Initialize(display, &major, &minor)) { *why = eglErrorText(egl, "eglInitialize"); return false; }
  const char* extensions = egl.QueryString(display, EGL_EXTENSIONS);
  const bool egl15 = major > 1 || (major == 1 && minor >= 5);
  if (!egl15 && !hasExtension(extensions, "EGL_KHR_create_context")) {
    *why = "EGL " + std::to_string(major) + "." + std::to_string(minor) + " without EGL_KHR_create_context";
    return false;
  }
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    *why = "no EGL_KHR_surfaceless_context";
    return false;
  }
  if (!egl.BindAPI(EGL_OPENGL_API)) { *why = eglErrorText(egl, "eglBindAPI(EGL_OPENGL_API)"); return false; }

  EGLConfig config = nullptr;  // EGL_NO_CONFIG_KHR where the display allows it
  if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLint count = 0;
    if (!egl.ChooseConfig(display, configAttribs, &config, 1, &count) || count < 1) {
      *why = "no EGL config for desktop OpenGL";
      return false;
    }
  }
  const EGLint contextAttribs[] = {kContextMajorVersion, 4, kContextMinorVersion, 3,
                                   kContextProfileMask, kContextCoreProfileBit, EGL_NONE};
  EGLContext context = egl.CreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
  if (context == EGL_NO_CONTEXT) { *why = eglErrorText(egl, "eglCreateContext(OpenGL 4.3 core)"); return false; }
  if (!egl.MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    *why = eglErrorText(egl, "eglMakeCurrent(no surface)");
    egl.DestroyContext(display, context);
    return false;
  }
  out->display = display;
  out->context = context;
  return true;
}

}  // namespace

bool isSoftwareRenderer(const std::string& renderer) {
  return renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos ||
         renderer.find("SWR") != std::string::npos;
}

const char* toString(GlContextSource source) {
  switch (source) {
    case GlContextSource::EglDevice: return "EGL device platform";
    case GlContextSource::EglSurfaceless: return "EGL surfaceless platform";
    case GlContextSource::Host: return "host context";
  }
  return "?";
}

std::unique_ptr<GlContext> GlContext::createHeadless(std::string* error, HeadlessPlatform platform) {
  std::string scratch;
  if (!error) error = &scratch;
  const EglLibrary& egl = eglLibrary();
  if (!egl.ok()) {
    error->assign("no headless OpenGL context: " + egl.error);
    return nullptr;
  }
  const char* clientExtensions = egl.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!clientExtensions) {
    error->assign("EGL client extensions unavailable (EGL 1.5 or EGL_EXT_client_extensions needed)");
    return nullptr;
  }
  auto getPlatformDisplay = reinterpret_cast<GetPlatformDisplayFn>(egl.GetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay || !hasExtension(clientExtensions, "EGL_EXT_platform_base")) {
    error->assign(std::string("EGL has no EGL_EXT_platform_base (is an EGL driver such as libegl-mesa0 installed?"
                              " client extensions: \"") + clientExtensions + "\")");
    return nullptr;
  }

  std::string tried;  // every attempt's reason, for the error message
  auto note = [&](const std::string& where, const std::string& why) {
    tried += (tried.empty() ? "" : "; ") + where + ": " + why;
  };
  EglAttempt attempt;
  GlContextSource source = GlContextSource::EglDevice;
  bool created = false;

  if (platform == HeadlessPlatform::Surfaceless) {
    note("EGL device platform", "not asked for");
  } else if (hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
    auto queryDevices = reinterpret_cast<QueryDevicesFn>(egl.GetProcAddress("eglQueryDevicesEXT"));
    auto queryDeviceString = reinterpret_cast<QueryDeviceStringFn>(egl.GetProcAddress("eglQueryDeviceStringEXT"));
    EGLint count = 0;
    if (queryDevices && queryDevices(0, nullptr, &count) && count > 0) {
      std::vector<void*> devices(static_cast<size_t>(count));
      queryDevices(count, devices.data(), &count);
      devices.resize(static_cast<size_t>(count));
      // Hardware devices first: Mesa lists its software device here too, and that is what the
      // surfaceless platform gives anyway.
      std::vector<void*> ordered;
      for (int pass = 0; pass < 2; ++pass) {
        for (void* device : devices) {
          const char* ext = queryDeviceString ? queryDeviceString(device, kDeviceExtensions) : nullptr;
          const bool software = hasExtension(ext, "EGL_MESA_device_software");
          if ((pass == 0) != software) ordered.push_back(device);
        }
      }
      for (size_t i = 0; i < ordered.size() && !created; ++i) {
        std::string why;
        created = createOn(egl, getPlatformDisplay(kPlatformDevice, ordered[i], nullptr), &attempt, &why);
        if (!created) note("EGL device " + std::to_string(i), why);
      }
    } else {
      note("EGL device platform", "no devices");
    }
  } else {
    note("EGL device platform", "not supported");
  }

  if (!created) {
    source = GlContextSource::EglSurfaceless;
    if (platform == HeadlessPlatform::Device) {
      note("EGL surfaceless platform", "not asked for");
    } else if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
      std::string why;
      created = createOn(egl, getPlatformDisplay(kPlatformSurfaceless, EGL_DEFAULT_DISPLAY, nullptr), &attempt, &why);
      if (!created) note("EGL surfaceless platform", why);
    } else {
      note("EGL surfaceless platform", "not supported");
    }
  }
  if (!created) {
    error->assign("no headless OpenGL 4.3 core context (" + tried + ")");
    return nullptr;
  }

  std::unique_ptr<GlContext> context(new GlContext());
  context->display_ = attempt.display;
  context->context_ = attempt.context;
  context->info_.source = source;
  if (!context->loadAndCheck(eglLoader, error)) return nullptr;  // the destructor releases it
  return context;
}

std::unique_ptr<GlContext> GlContext::adoptCurrent(GlGetProcAddress getProc, std::string* error) {
  std::string scratch;
  if (!error) error = &scratch;
  if (!getProc && !eglLibrary().ok()) {
    error->assign("no entry point loader given and eglGetProcAddress is unavailable: " + eglLibrary().error);
    return nullptr;
  }
  std::unique_ptr<GlContext> context(new GlContext());
  context->info_.source = GlContextSource::Host;
  if (!context->loadAndCheck(getProc ? getProc : eglLoader, error)) return nullptr;
  return context;
}

bool GlContext::loadAndCheck(GlGetProcAddress getProc, std::string* error) {
  std::string missing;
#define SW_GL_LOAD(ret, name, args)                                                   \
  gl_.name = reinterpret_cast<ret(SW_GL_APIENTRY*) args>(getProc("gl" #name));         \
  if (!gl_.name) missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
  SW_GL_FUNCTIONS(SW_GL_LOAD)
#undef SW_GL_LOAD
  if (!missing.empty()) {
    error->assign("OpenGL entry points missing: " + missing);
    return false;
  }
  const GLubyte* version = gl_.GetString(GL_VERSION);
  if (!version) {
    error->assign(owned() ? "glGetString(GL_VERSION) failed on the new context"
                          : "no OpenGL context is current on this thread");
    return false;
  }
  auto text = [&](GLenum name) {
    const GLubyte* s = gl_.GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  info_.version = text(GL_VERSION);
  info_.renderer = text(GL_RENDERER);
  info_.vendor = text(GL_VENDOR);
  info_.software = isSoftwareRenderer(info_.renderer);
  gl_.GetIntegerv(GL_MAJOR_VERSION, &info_.major);  // 3.0+; an older context leaves 0
  gl_.GetIntegerv(GL_MINOR_VERSION, &info_.minor);
  while (gl_.GetError() != GL_NO_ERROR) {
  }
  if (info_.major < 4 || (info_.major == 4 && info_.minor < 3)) {
    error->assign("OpenGL 4.3 needed for compute shaders, the context gives \"" + info_.version + "\" (" +
                  info_.renderer + ")");
    return false;
  }
  return true;
}

bool GlContext::makeCurrent(std::string* error) {
  if (!owned()) return true;
  const EglLibrary& egl = eglLibrary();  // loaded: an owned context exists
  egl.BindAPI(EGL_OPENGL_API);  // per thread: eglMakeCurrent and eglGetCurrentContext act on the bound API
  if (egl.MakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_)))
    return true;
  if (error) error->assign(eglErrorText(egl, "eglMakeCurrent"));
  return false;
}

bool GlContext::release() {
  if (!owned()) return true;
  const EglLibrary& egl = eglLibrary();
  egl.BindAPI(EGL_OPENGL_API);
  if (egl.GetCurrentContext() != static_cast<EGLContext>(context_)) return true;
  return egl.MakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

bool GlContext::isCurrent() const {
  if (!owned()) return gl_.GetString && gl_.GetString(GL_VERSION) != nullptr;
  const EglLibrary& egl = eglLibrary();
  const EGLenum api = egl.QueryAPI();
  egl.BindAPI(EGL_OPENGL_API);
  const bool current = egl.GetCurrentContext() == static_cast<EGLContext>(context_);
  rebindApi(egl, api);
  return current;
}

bool GlContext::bind(std::string* error) {
  if (!owned()) return true;
  if (bindDepth_ > 0) {
    ++bindDepth_;
    return true;
  }
  const EglThreadState before = EglThreadState::capture();
  const bool alreadyOurs = before.state_.context == context_;
  if (!alreadyOurs && !makeCurrent(error)) {
    std::string ignored;
    before.restore(&ignored);  // put the bound API (and anything else) back: nothing changed
    return false;
  }
  if (alreadyOurs) eglLibrary().BindAPI(EGL_OPENGL_API);  // GL calls follow; restored by unbind
  saved_ = before.state_;
  bindSwitched_ = !alreadyOurs;
  bindDepth_ = 1;
  return true;
}

void GlContext::unbind() {
  if (!owned() || bindDepth_ == 0) return;
  if (--bindDepth_ > 0) return;
  EglThreadState previous;
  previous.state_ = saved_;
  if (bindSwitched_) {
    previous.restore(nullptr);
  } else {
    rebindApi(eglLibrary(), static_cast<EGLenum>(saved_.boundApi));  // ours was current before: keep it
  }
  saved_ = SavedState();
  bindSwitched_ = false;
}

EglThreadState EglThreadState::capture() {
  EglThreadState s;
  const EglLibrary& egl = eglLibrary();
  if (!egl.ok()) return s;
  GlContext::SavedState& st = s.state_;
  st.valid = true;
  st.boundApi = egl.QueryAPI();
  // The context current under the bound API; failing that, a desktop GL one (the API we bind).
  st.contextApi = st.boundApi;
  EGLContext context = egl.GetCurrentContext();
  if (context == EGL_NO_CONTEXT && st.boundApi != EGL_OPENGL_API) {
    egl.BindAPI(EGL_OPENGL_API);
    context = egl.GetCurrentContext();
    if (context != EGL_NO_CONTEXT) st.contextApi = EGL_OPENGL_API;
  }
  if (context != EGL_NO_CONTEXT) {
    st.context = context;
    st.display = egl.GetCurrentDisplay();
    st.draw = egl.GetCurrentSurface(EGL_DRAW);
    st.read = egl.GetCurrentSurface(EGL_READ);
  }
  rebindApi(egl, static_cast<EGLenum>(st.boundApi));
  return s;
}

bool EglThreadState::restore(std::string* error) const {
  if (!state_.valid) return true;
  const EglLibrary& egl = eglLibrary();
  bool ok = true;
  if (state_.context) {
    rebindApi(egl, static_cast<EGLenum>(state_.contextApi));
    ok = egl.MakeCurrent(static_cast<EGLDisplay>(state_.display), static_cast<EGLSurface>(state_.draw),
                         static_cast<EGLSurface>(state_.read), static_cast<EGLContext>(state_.context));
    if (!ok && error) error->assign(eglErrorText(egl, "eglMakeCurrent(the context current before)"));
  } else {
    // Nothing was current: release whatever is now (ours, made current under the GL API).
    egl.BindAPI(EGL_OPENGL_API);
    EGLDisplay display = egl.GetCurrentDisplay();
    if (egl.GetCurrentContext() != EGL_NO_CONTEXT && display != EGL_NO_DISPLAY)
      ok = egl.MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (!ok && error) error->assign(eglErrorText(egl, "eglMakeCurrent(release)"));
  }
  rebindApi(egl, static_cast<EGLenum>(state_.boundApi));
  return ok;
}

GlContext::~GlContext() {
  if (!owned() || context_ == nullptr) return;
  if (bindDepth_ > 0) {  // destroyed inside a bind: the caller's context still comes back
    bindDepth_ = 1;
    unbind();
  }
  release();
  eglLibrary().DestroyContext(static_cast<EGLDisplay>(display_), static_cast<EGLContext>(context_));
  // No eglTerminate: the display is shared by every context of this process on that platform.
}

}  // namespace sw::gl
