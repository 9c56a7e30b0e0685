// libEGL, loaded at run time: the library records no NEEDED entry for it, so it loads and runs on
// the cpu backend where no EGL is installed. The EGL headers give types and constants only; every
// egl* function is reached through eglLibrary(). Platform code (plugin/platform/gl), shared by the
// gl backend, the renderer and the Unity plugin.
#pragma once

#include <EGL/egl.h>

#include <string>

namespace sw::gl {

// Every core EGL function the library calls (extensions come through GetProcAddress).
#define SW_EGL_FUNCTIONS(X) \
  X(GetError)               \
  X(GetProcAddress)         \
  X(QueryString)            \
  X(Initialize)             \
  X(BindAPI)                \
  X(QueryAPI)               \
  X(ChooseConfig)           \
  X(CreateContext)          \
  X(DestroyContext)         \
  X(MakeCurrent)            \
  X(GetCurrentContext)      \
  X(GetCurrentDisplay)      \
  X(GetCurrentSurface)

struct EglLibrary {
#define SW_EGL_DECLARE_POINTER(name) decltype(&::egl##name) name = nullptr;
  SW_EGL_FUNCTIONS(SW_EGL_DECLARE_POINTER)
#undef SW_EGL_DECLARE_POINTER
  void* handle = nullptr;  // from dlopen; kept for the life of the process
  std::string path;        // the name that was loaded
  std::string error;       // why it could not be loaded; empty when every function was found

  bool ok() const { return error.empty(); }
};

// The process's libEGL, loaded on the first call (thread-safe) and never unloaded: libEGL.so.1,
// else libEGL.so. The environment variable SANDWATER_LIBEGL names another file to load instead
// (a path or a soname). When loading fails, ok() is false and error says why and what to install;
// nothing aborts.
const EglLibrary& eglLibrary();

// Loads libEGL from `name` (nullptr: the default search above), for tests of the failure path; the
// result is not cached and its handle is never closed.
EglLibrary loadEglLibrary(const char* name);

}  // namespace sw::gl
