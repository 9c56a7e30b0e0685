// The draw hook. The renderer (swWorld_Render) is being written on another branch; until it lands
// here the draw event reports that drawing is unavailable, with this reason.
//
// TODO(renderer): replace the body with (names as the renderer's header has them)
//     swRenderDef def = swDefaultRenderDef();
//     def.autoCamera = autoCamera ? 1 : 0;
//     def.camera = swCamera{camera.eye, camera.target, camera.up, camera.fovYDegrees};  // same fields
//     // Unity's target already holds the scene: draw over it, do not clear it (background alpha 0,
//     // or whatever the renderer offers for "no clear"); leave GL state as Unity expects it.
//     const swResult r = swWorld_Render(world, &def, width, height);
//     if (r != SW_OK) { why = swGetLastError(); return false; }
//     return true;
// and flip the TODO(renderer) in tests/unity/unity_host_test.cpp to its pixel check. The call runs
// on the render thread with Unity's context current and the target bound (unity_plugin.cpp, draw()).
#include "unity/unity_draw.h"

namespace sw::unity {

bool unityDrawWorld(swWorldId world, const swUnityCamera& camera, bool autoCamera, int width, int height,
                    std::string& why) {
    (void)world;
    (void)camera;
    (void)autoCamera;
    (void)width;
    (void)height;
    why = "the renderer is not built yet";
    return false;
}

}  // namespace sw::unity
