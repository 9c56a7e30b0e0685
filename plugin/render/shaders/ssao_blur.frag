// A 5 x 5 blur of the occlusion that does not mix across depth edges.
#include "common.glsl"

layout(binding = SW_RENDER_TEX_SCENE_DEPTH) uniform sampler2D uSceneDepth;
layout(binding = SW_RENDER_TEX_AO) uniform sampler2D uAo;

layout(location = 0) out float outAo;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = ivec2(uViewport.xy) - 1;
  float z0 = eyeDepth(texelFetch(uSceneDepth, p, 0).r);
  float sum = 0.0, weights = 0.0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      ivec2 q = clamp(p + ivec2(dx, dy), ivec2(0), last);
      float z = eyeDepth(texelFetch(uSceneDepth, q, 0).r);
      float w = abs(z - z0) <= uDomainMax.w ? 1.0 : 0.0;
      sum += texelFetch(uAo, q, 0).r * w;
      weights += w;
    }
  outAo = weights > 0.0 ? sum / weights : 1.0;
}
