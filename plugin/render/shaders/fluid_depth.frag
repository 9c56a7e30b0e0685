// Water, pass 1: the nearest fluid sphere's eye depth per pixel, where it is in front of the scene.
#include "common.glsl"

layout(binding = SW_RENDER_TEX_SCENE_DEPTH) uniform sampler2D uSceneDepth;

in vec3 vRay;
flat in vec4 vSphere;
flat in float vWetness;
flat in uint vId;

layout(location = 0) out float outEyeDepth;

void main() {
  vec3 rd = normalize(vRay);
  float t0, t1;
  if (!raySphere(rd, vSphere, t0, t1)) discard;
  vec3 hit = rd * t0;
  float depth = windowDepth(hit);
  if (depth > texelFetch(uSceneDepth, ivec2(gl_FragCoord.xy), 0).r) discard;
  gl_FragDepth = depth;
  outEyeDepth = -hit.z;
}
