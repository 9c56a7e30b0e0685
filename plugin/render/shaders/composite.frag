// The picture: background, the lit scene darkened by its occlusion, and the water surface over it
// (normals from the smoothed depth, a Fresnel mix of a sky reflection and the refracted scene
// tinted by the water's thickness). uMode 0 (the look-at camera) writes every pixel: sRGB-encoded
// colour and the depth. The engine's frame (swRenderDef.engineCamera) takes up to three draws,
// depth-tested against the engine's depth buffer:
//   1  the scene (sand, ground, colliders) where there is one, with its depth in the engine's
//      convention; nothing elsewhere
//   2  water: the share of the colour behind that comes through (blended as dst * src)
//   3  water: the light it adds (blended as dst + src); 2 then 3 is behind * factor + add, exactly
//   4  water refracting uEngineColour (a copy of the engine's scene colour; in an image of the frame
//      the background): opaque, in one draw
#include "common.glsl"

layout(binding = SW_RENDER_TEX_SCENE_COLOUR) uniform sampler2D uSceneColour;
layout(binding = SW_RENDER_TEX_SCENE_DEPTH) uniform sampler2D uSceneDepth;
layout(binding = SW_RENDER_TEX_AO) uniform sampler2D uAo;
layout(binding = SW_RENDER_TEX_FLUID_DEPTH) uniform sampler2D uFluidDepth;
layout(binding = SW_RENDER_TEX_THICKNESS) uniform sampler2D uThickness;
layout(binding = SW_RENDER_TEX_ENGINE_COLOUR) uniform sampler2D uEngineColour;

uniform int uMode;         // as above
uniform int uFlipY;        // the engine's clip origin is upper left: its row y is our row height-1-y
uniform int uReversed;     // the engine's depth is reversed (near at 1)
uniform int uLinear;       // write linear colour (else sRGB-encoded)
uniform int uBehindIsBackground;  // mode 4 in swWorld_RenderImage: what is behind is the background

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

// The water at pixel p, surface point P: what it makes of the colour behind it, as
// behind * factor + add, and the pixel (shifted by refraction) whose colour is behind it.
void water(ivec2 p, vec3 P, out vec3 factor, out vec3 add, out ivec2 behindPixel) {
  ivec2 last = ivec2(uViewport.xy) - 1;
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
  // Refraction: the scene behind, displaced along the normal (in pixels: view-space offsets scale
  // by proj[1][1] * height / 2 per metre at unit depth), tinted by Beer-Lambert absorption over the
  // thickness (coefficients per grain radius, so a thin sheet already shows blue).
  vec2 shift = n.xy * vec2(1.0, sign(uProj[1][1])) * min(thickness, 8.0 * uWet.z) / max(-P.z, 1e-6) *
               uClip.z * uViewport.y * 0.25;
  behindPixel = clamp(p + ivec2(shift), ivec2(0), last);
  vec3 through = exp(-thickness / uWet.z * vec3(0.9, 0.3, 0.12)) * 0.7;  // transmitted share of behind
  vec3 reflected = mat3(uInvView) * reflect(-v, n);
  vec3 sky = mix(kHorizon, kZenith, clamp(reflected.y, 0.0, 1.0));
  float fresnel = 0.02 + 0.98 * pow(1.0 - max(dot(n, v), 0.0), 5.0);
  vec3 h = normalize(uLight.xyz + v);
  float spec = pow(max(dot(n, h), 0.0), 160.0) * 1.5;
  // mix(mix(kWater, behind, through), sky, fresnel) + spec, split into its two parts.
  factor = through * (1.0 - fresnel);
  add = kWater * (1.0 - through) * (1.0 - fresnel) + sky * fresnel + vec3(spec);
}

float engineDepth(float depth) { return uReversed != 0 ? 1.0 - depth : depth; }
vec3 encoded(vec3 linear) { return uLinear != 0 ? clamp(linear, 0.0, 1.0) : linearToSrgb(linear); }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  if (uFlipY != 0) p.y = int(uViewport.y) - 1 - p.y;
  float depth = texelFetch(uSceneDepth, p, 0).r;
  if (uMode == 1) {  // the engine's frame: the opaque scene
    if (depth >= 1.0) discard;
    outColour = vec4(encoded(sceneAt(p)), 1.0);
    gl_FragDepth = engineDepth(depth);
    return;
  }
  vec3 P;
  bool wet = (uLayers.x & SW_RENDER_BIT_WATER) != 0u && fluidAt(p, P) && -P.z < eyeDepth(depth) * (1.0 + 1e-6);
  if (uMode == 0) {
    vec3 colour = sceneAt(p);
    float alpha = depth >= 1.0 ? uBackground.a : 1.0;
    if (wet) {
      vec3 factor, add;
      ivec2 behind;
      water(p, P, factor, add, behind);
      colour = sceneAt(behind) * factor + add;
      alpha = 1.0;
      depth = windowDepth(P);
    }
    outColour = vec4(linearToSrgb(colour), alpha);
    gl_FragDepth = depth;
    return;
  }
  if (!wet) discard;
  vec3 factor, add;
  ivec2 behind;
  water(p, P, factor, add, behind);
  gl_FragDepth = engineDepth(windowDepth(P));
  if (uMode == 2) {  // sRGB-encoded: a power law's factor (encoding of a product, roughly)
    outColour = vec4(uLinear != 0 ? factor : pow(factor, vec3(1.0 / 2.2)), 1.0);
  } else if (uMode == 3) {
    outColour = vec4(encoded(add), 1.0);
  } else {  // 4: the colour behind is ours where we drew, else the engine's copy
    vec3 colourBehind;
    if (texelFetch(uSceneDepth, behind, 0).r < 1.0) {
      colourBehind = sceneAt(behind);
    } else if (uBehindIsBackground != 0) {  // an image of the engine's frame: the background
      colourBehind = uBackground.rgb;
    } else {
      ivec2 q = behind;
      if (uFlipY != 0) q.y = int(uViewport.y) - 1 - q.y;
      colourBehind = texture(uEngineColour, (vec2(q) + 0.5) * uViewport.zw).rgb;
      if (uLinear == 0) colourBehind = pow(colourBehind, vec3(2.2));  // an sRGB-encoded copy, roughly
    }
    outColour = vec4(encoded(colourBehind * factor + add), 1.0);
  }
}
