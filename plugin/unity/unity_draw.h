// The one place where the Unity plugin's draw event reaches the renderer. It runs on the render
// thread with Unity's OpenGL Core context current and Unity's render target bound.
#pragma once

#include <sandwater/sandwater.h>
#include <sandwater/sandwater_unity.h>

#include <string>

namespace sw::unity {

/// Draws `world` into the framebuffer bound now, over a width x height viewport (d's size, resolved),
/// seen by Unity's camera (d.engineCamera: composited with Unity's depth), by d.camera, or framing
/// the whole domain (d.autoCamera). False with `why` when it cannot draw; the caller reports that as
/// SW_ERROR_BACKEND_UNAVAILABLE in swUnityWorldStatus.lastDrawMessage.
bool unityDrawWorld(swWorldId world, const swUnityDrawData& d, int width, int height, std::string& why);

}  // namespace sw::unity
