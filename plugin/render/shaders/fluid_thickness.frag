// Water, pass 2: summed chord lengths through the fluid spheres in front of the scene (additive).
#include "common.glsl"

layout(binding = SW_RENDER_TEX_SCENE_DEPTH) uniform sampler2D uSceneDepth;

in vec3 vRay;
flat in vec4 vSphere;
flat in float vWetness;
flat in uint vId;

layout(location = 0) out float outThickness;

void main() {
  vec3 rd = normalize(vRay);
  float t0, t1;
  if (!raySphere(rd, vSphere, t0, t1)) discard;
  if (windowDepth(rd * t0) > texelFetch(uSceneDepth, ivec2(gl_FragCoord.xy), 0).r) discard;
  outThickness = t1 - t0;
}
