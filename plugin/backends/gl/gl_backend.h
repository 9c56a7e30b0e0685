// The gl backend: every pass of the cpu backend as a GLSL 4.3 compute shader, on a headless EGL
// context of its own or on the caller's current context. Built where EGL headers are found.
#pragma once

#include "core/backend.h"

#include <memory>
#include <string>

namespace sw {

/// Creates a gl backend, or returns nullptr with `message` saying why (no EGL, no GL 4.3, a shader
/// that does not compile, out of GPU memory). Never aborts.
std::unique_ptr<Backend> createGlBackend(const BackendOptions& options, std::string& message, bool& outOfMemory);

}  // namespace sw
