// Screen-space ambient occlusion from the scene's depth and normals: 16 samples over the normal's
// hemisphere within uDomainMax.w metres (occluded samples count 1.4 times, for contrast), turned per pixel by interleaved gradient noise (the same
// pattern every frame, so a picture depends only on its scene).
#include "common.glsl"

layout(binding = SW_RENDER_TEX_SCENE_DEPTH) uniform sampler2D uSceneDepth;
layout(binding = SW_RENDER_TEX_SCENE_NORMAL) uniform sampler2D uSceneNormal;

layout(location = 0) out float outAo;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(uSceneDepth, p, 0).r;
  vec4 normal = texelFetch(uSceneNormal, p, 0);
  if (depth >= 1.0 || normal.w == 0.0) {
    outAo = 1.0;
    return;
  }
  vec3 P = viewPosition(gl_FragCoord.xy, eyeDepth(depth));
  vec3 n = normalize(normal.xyz);
  float radius = uDomainMax.w;
  float angle = 6.2831853 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  vec3 helper = abs(n.z) < 0.99 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  vec3 t = normalize(cross(n, helper));
  vec3 b = cross(n, t);
  vec3 tr = cos(angle) * t + sin(angle) * b;
  vec3 br = cross(n, tr);
  const int kSamples = 16;
  float occlusion = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    float f = (float(i) + 0.5) / float(kSamples);
    float cosTheta = sqrt(1.0 - f), sinTheta = sqrt(f);
    float phi = float(i) * 2.39996323;  // the golden angle
    float scale = mix(0.15, 1.0, f * f);
    vec3 k = vec3(cos(phi) * sinTheta, sin(phi) * sinTheta, cosTheta) * scale;
    vec3 s = P + (tr * k.x + br * k.y + n * k.z) * radius;
    vec4 clip = uProj * vec4(s, 1.0);
    vec2 frag = (clip.xy / clip.w * 0.5 + 0.5) * uViewport.xy;
    if (any(lessThan(frag, vec2(0.0))) || any(greaterThanEqual(frag, uViewport.xy))) continue;
    float sd = texelFetch(uSceneDepth, ivec2(frag), 0).r;
    if (sd >= 1.0) continue;
    float sceneZ = -eyeDepth(sd);
    float range = smoothstep(0.0, 1.0, radius / max(abs(P.z - sceneZ), 1e-6));
    occlusion += (sceneZ >= s.z + 0.03 * radius ? 1.0 : 0.0) * range;
  }
  outAo = clamp(1.0 - 1.4 * occlusion / float(kSamples), 0.0, 1.0);
}
