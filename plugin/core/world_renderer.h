// The renderer as the core sees it. A world makes one on its first render call, through
// createWorldRenderer (plugin/render), and destroys it before its backend, so that the renderer can
// still free its GL objects in the backend's context. The core knows no GL.
#pragma once

#include <sandwater/sandwater.h>

#include <memory>
#include <string>

namespace sw {

class World;

class WorldRenderer {
public:
    virtual ~WorldRenderer() = default;
    /// Draws the world. rgba null: into the framebuffer bound on the caller's current GL context
    /// (swWorld_Render); else headless into rgba, width * height * 4 bytes, top row first
    /// (swWorld_RenderImage). def, width and height are valid (checked by the ABI layer). On
    /// failure returns the code with `message`, and rgba is untouched.
    virtual swResult render(const swRenderDef& def, uint32_t width, uint32_t height, uint8_t* rgba,
                            std::string& message) = 0;
};

/// The renderer of `world` (which outlives it), or null with `message` where this build has none.
std::unique_ptr<WorldRenderer> createWorldRenderer(World& world, std::string& message);

}  // namespace sw
