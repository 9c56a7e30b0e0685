// The draw hook: the Unity plugin's draw event reaches the renderer here, on the render thread with
// Unity's context current and its target bound (unity_plugin.cpp, draw()).
//
// With Unity's camera (engineCamera) the world is composited into Unity's frame: depth-tested against
// its depth buffer, sand writing depth, water blended over the scene. With the look-at camera the
// renderer writes every pixel of the viewport (its background where there are no particles), so
// Unity's scene under it is not kept. No ground layer: Unity's scene has its own floor.
#include "unity/unity_draw.h"

#include <cstring>

namespace sw::unity {

bool unityDrawWorld(swWorldId world, const swUnityDrawData& d, int width, int height, std::string& why) {
    swRenderDef def = swDefaultRenderDef();
    def.autoCamera = d.autoCamera ? 1 : 0;
    const swUnityCamera& camera = d.camera;
    def.camera = swCamera{camera.eye, camera.target, camera.up, camera.fovYDegrees};  // the same fields
    def.layers = SW_RENDER_SAND | SW_RENDER_WATER | SW_RENDER_COLLIDERS | SW_RENDER_SSAO;
    if (d.engineCamera) {
        def.engineCamera = 1;
        std::memcpy(def.view, d.view, sizeof def.view);
        std::memcpy(def.projection, d.projection, sizeof def.projection);
        def.depthConvention = swDepthConvention(d.depthConvention);
        def.sceneColourTexture = d.sceneColourTexture;
        def.linearOutput = d.linearOutput;
        def.layers = SW_RENDER_SAND | SW_RENDER_WATER | SW_RENDER_SSAO;  // Unity draws its own colliders' objects
    }
    const swResult r = swWorld_Render(world, &def, uint32_t(width), uint32_t(height));
    if (r != SW_OK) {
        why = swGetLastError();
        return false;
    }
    return true;
}

}  // namespace sw::unity
