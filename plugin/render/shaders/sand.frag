// A grain: the ray-traced sphere, its depth, lit colour by wetness, and its normal for the SSAO.
#include "common.glsl"

in vec3 vRay;
flat in vec4 vSphere;
flat in float vWetness;
flat in uint vId;

layout(location = 0) out vec4 outColour;  // linear lit colour; a: how much ambient occlusion applies
layout(location = 1) out vec4 outNormal;  // view-space normal; w: 1 where a surface is

void main() {
  vec3 rd = normalize(vRay);
  float t0, t1;
  if (!raySphere(rd, vSphere, t0, t1)) discard;
  vec3 hit = rd * t0;
  vec3 n = (hit - vSphere.xyz) / vSphere.w;
  gl_FragDepth = windowDepth(hit);
  float w = max(vWetness, 0.0);
  vec3 albedo = sandAlbedo(w) * (0.95 + 0.1 * hash01(vId));
  float gloss = clamp(w / max(uWet.x, 1e-6), 0.0, 1.0);  // wet sand is glossier
  outColour = vec4(shade(albedo, n, -rd, 0.03 + 0.12 * gloss, 20.0 + 40.0 * gloss), 1.0);
  outNormal = vec4(n, 1.0);
}
