// The draw hook: the Unity plugin's draw event reaches the renderer here, on the render thread with
// Unity's context current and its target bound (unity_plugin.cpp, draw()).
//
// The renderer writes every pixel of the viewport (its background where there are no particles),
// so Unity's scene under it is not kept: draw the world into a render texture of its own and
// composite it, or draw it before the scene. No ground layer: Unity's scene has its own floor.
#include "unity/unity_draw.h"

namespace sw::unity {

bool unityDrawWorld(swWorldId world, const swUnityCamera& camera, bool autoCamera, int width, int height,
                    std::string& why) {
    swRenderDef def = swDefaultRenderDef();
    def.autoCamera = autoCamera ? 1 : 0;
    def.camera = swCamera{camera.eye, camera.target, camera.up, camera.fovYDegrees};  // the same fields
    def.layers = SW_RENDER_SAND | SW_RENDER_WATER | SW_RENDER_COLLIDERS | SW_RENDER_SSAO;
    const swResult r = swWorld_Render(world, &def, uint32_t(width), uint32_t(height));
    if (r != SW_OK) {
        why = swGetLastError();
        return false;
    }
    return true;
}

}  // namespace sw::unity
