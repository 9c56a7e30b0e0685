// The picture: background, the lit scene darkened by its occlusion, and the water surface over it
// (normals from the smoothed depth, a Fresnel mix of a sky reflection and the refracted scene
// tinted by the water's thickness). Writes sRGB-encoded colour and the depth.
#include "common.glsl"

layout(binding = SW_RENDER_TEX_SCENE_COLOUR) uniform sampler2D uSceneColour;
layout(binding = SW_RENDER_TEX_SCENE_DEPTH) uniform sampler2D uSceneDepth;
layout(binding = SW_RENDER_TEX_AO) uniform sampler2D uAo;
layout(binding = SW_RENDER_TEX_FLUID_DEPTH) uniform sampler2D uFluidDepth;
layout(binding = SW_RENDER_TEX_THICKNESS) uniform sampler2D uThickness;

layout(location = 0) out vec4 outColour;

const vec3 kWater = vec3(0.03, 0.16, 0.30);     // the colour deep water scatters, linear
const vec3 kZenith = vec3(0.22, 0.42, 0.78);
const vec3 kHorizon = vec3(0.70, 0.80, 0.90);

vec3 sceneAt(ivec2 q) {
  float d = texelFetch(uSceneDepth, q, 0).r;
  if (d >= 1.0) return uBackground.rgb;
  vec4 c = texelFetch(uSceneColour, q, 0);
  float ao = (uLayers.x & SW_RENDER_BIT_SSAO) != 0u ? texelFetch(uAo, q, 0).r : 1.0;
  return c.rgb * mix(1.0, ao, 0.9 * c.a);
}

// The fluid surface point at pixel q, or false where there is no fluid.
bool fluidAt(ivec2 q, out vec3 pos) {
  float z = texelFetch(uFluidDepth, q, 0).r;
  pos = viewPosition(vec2(q) + 0.5, z);
  return z > 0.0;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = ivec2(uViewport.xy) - 1;
  float depth = texelFetch(uSceneDepth, p, 0).r;
  vec3 colour = sceneAt(p);
  float alpha = depth >= 1.0 ? uBackground.a : 1.0;
  vec3 P;
  if ((uLayers.x & SW_RENDER_BIT_WATER) != 0u && fluidAt(p, P) && -P.z < eyeDepth(depth) + 1e-6 * uClip.y) {
    // Normal from the smoothed depth: of the two neighbours on each axis, the nearer in depth.
    vec3 l, r, d, u;
    bool hl = fluidAt(max(p - ivec2(1, 0), ivec2(0)), l), hr = fluidAt(min(p + ivec2(1, 0), last), r);
    bool hd = fluidAt(max(p - ivec2(0, 1), ivec2(0)), d), hu = fluidAt(min(p + ivec2(0, 1), last), u);
    vec3 dx = (hr && (!hl || abs(r.z - P.z) < abs(P.z - l.z))) ? r - P : (hl ? P - l : vec3(1.0, 0.0, 0.0));
    vec3 dy = (hu && (!hd || abs(u.z - P.z) < abs(P.z - d.z))) ? u - P : (hd ? P - d : vec3(0.0, 1.0, 0.0));
    vec3 n = normalize(cross(dx, dy));
    if (dot(n, P) > 0.0) n = -n;
    vec3 v = normalize(-P);
    float thickness = texelFetch(uThickness, p, 0).r;
    // Refraction: the scene behind, displaced along the normal, tinted by Beer-Lambert absorption
    // over the thickness (coefficients per grain radius, so a thin sheet already shows blue).
    vec2 shift = n.xy * min(thickness, 8.0 * uWet.z) / max(-P.z, 1e-6) * uClip.z * uViewport.y * 0.25;
    vec3 behind = sceneAt(clamp(p + ivec2(shift), ivec2(0), last));
    vec3 absorbed = exp(-thickness / uWet.z * vec3(0.9, 0.3, 0.12));
    vec3 transmitted = mix(kWater, behind, absorbed * 0.7);
    vec3 reflected = mat3(uInvView) * reflect(-v, n);
    vec3 sky = mix(kHorizon, kZenith, clamp(reflected.y, 0.0, 1.0));
    float fresnel = 0.02 + 0.98 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
    vec3 h = normalize(uLight.xyz + v);
    float spec = pow(max(dot(n, h), 0.0), 160.0) * 1.5;
    colour = mix(transmitted, sky, fresnel) + vec3(spec);
    alpha = 1.0;
    depth = windowDepth(P);
  }
  outColour = vec4(linearToSrgb(colour), alpha);
  gl_FragDepth = depth;
}
