#include "platform/gl/egl_loader.h"

#include <dlfcn.h>

#include <cstdlib>

namespace sw::gl {
namespace {

const char kInstallHint[] =
    "install libegl1 (libglvnd) with a vendor driver: libegl-mesa0 and libgl1-mesa-dri for Mesa, or "
    "the GPU vendor's driver";

// dlopen, or false with `why` set from dlerror.
bool open(const char* name, EglLibrary* out, std::string* why) {
  dlerror();
  out->handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
  if (out->handle) {
    out->path = name;
    return true;
  }
  const char* reason = dlerror();
  *why += std::string(why->empty() ? "" : "; ") + (reason ? reason : name);
  return false;
}

}  // namespace

EglLibrary loadEglLibrary(const char* name) {
  EglLibrary lib;
  std::string why;
  if (name) {
    if (!open(name, &lib, &why)) {
      lib.error = std::string(name) + " not found (" + why + "): " + kInstallHint;
      return lib;
    }
  } else if (!open("libEGL.so.1", &lib, &why) && !open("libEGL.so", &lib, &why)) {
    lib.error = "libEGL.so.1 not found (" + why + "): " + kInstallHint;
    return lib;
  }
  std::string missing;
#define SW_EGL_RESOLVE(fn)                                                          \
  lib.fn = reinterpret_cast<decltype(lib.fn)>(dlsym(lib.handle, "egl" #fn));       \
  if (!lib.fn) missing += (missing.empty() ? "egl" : ", egl") + std::string(#fn);
  SW_EGL_FUNCTIONS(SW_EGL_RESOLVE)
#undef SW_EGL_RESOLVE
  if (!missing.empty()) {
    // A partial table must not be used: clear it so a mistaken call faults at once, never half-works.
    EglLibrary cleared;
    cleared.handle = lib.handle;
    cleared.path = lib.path;
    lib = cleared;
    lib.error = lib.path + " lacks " + missing + " (EGL 1.4 or later is needed): " + kInstallHint;
  }
  return lib;
}

const EglLibrary& eglLibrary() {
  // A function-local static: initialised once, thread-safe, and never unloaded (contexts and the
  // driver's threads may outlive any owner).
  static const EglLibrary library = [] {
    const char* name = std::getenv("SANDWATER_LIBEGL");
    return loadEglLibrary(name && *name ? name : nullptr);
  }();
  return library;
}

}  // namespace sw::gl
