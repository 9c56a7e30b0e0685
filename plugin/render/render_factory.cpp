// Makes a world's renderer where this build has one (the GL renderer needs the EGL headers at build
// time, like the gl backend); elsewhere rendering reports why it cannot.
#include "core/world_renderer.h"

namespace sw {

#if SANDWATER_HAVE_GL
std::unique_ptr<WorldRenderer> createGlWorldRenderer(World& world);  // world_renderer.cpp
#endif

std::unique_ptr<WorldRenderer> createWorldRenderer(World& world, std::string& message) {
#if SANDWATER_HAVE_GL
    (void)message;
    return createGlWorldRenderer(world);
#else
    (void)world;
    message = "this build of sandwater has no renderer (no EGL headers at build time)";
    return nullptr;
#endif
}

}  // namespace sw
