// Binding points of the renderer, shared by the C++ (renderer.cpp) and every render shader: the
// embedding step prepends this file to each source. Only #define lines and comments, valid as C++
// and as GLSL.
#ifndef SW_RENDER_BINDINGS_H
#define SW_RENDER_BINDINGS_H

// Uniform block with the frame's camera, light and particle stream layout (common.glsl, FrameBlock
// in renderer.cpp).
#define SW_RENDER_UBO_FRAME 0

// Particle streams, read as words so that any layout works: the gl backend's vec4 and uvec2
// buffers in place, or the renderer's own packed copy. Word k of particle i is
// words[offset + i * stride + k]; offset and stride (in 4-byte words) come in the frame block.
#define SW_RENDER_SSBO_POSITION 0  // float: x, y, z
#define SW_RENDER_SSBO_RADIUS 1    // float
#define SW_RENDER_SSBO_WETNESS 2   // float
#define SW_RENDER_SSBO_PHASE 3     // uint: swPhase in the low byte
#define SW_RENDER_SSBO_ID 4        // uint: stable id (a grain's shade jitter)

// Texture units of the screen-space passes.
#define SW_RENDER_TEX_SCENE_COLOUR 0
#define SW_RENDER_TEX_SCENE_DEPTH 1
#define SW_RENDER_TEX_SCENE_NORMAL 2
#define SW_RENDER_TEX_AO 3
#define SW_RENDER_TEX_FLUID_DEPTH 4
#define SW_RENDER_TEX_THICKNESS 5
#define SW_RENDER_TEX_ENGINE_COLOUR 6  // an engine's copy of its scene colour (refraction)
#define SW_RENDER_TEX_COUNT 7

// Layer bits as in sandwater.h's swRenderLayer.
#define SW_RENDER_BIT_SAND 1u
#define SW_RENDER_BIT_WATER 2u
#define SW_RENDER_BIT_GROUND 4u
#define SW_RENDER_BIT_COLLIDERS 8u
#define SW_RENDER_BIT_SSAO 16u

#endif
