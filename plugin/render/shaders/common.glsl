// What every render shader shares: the frame block, depth conversions, lighting and the sand ramp.
layout(std140, binding = SW_RENDER_UBO_FRAME) uniform Frame {
  mat4 uView;        // world -> view (right-handed, the eye looks down -z)
  mat4 uProj;        // view -> clip
  mat4 uInvView;
  mat4 uInvProj;
  vec4 uEye;         // world-space eye
  vec4 uLight;       // xyz: view-space unit direction towards the light; w: ambient share
  vec4 uViewport;    // width, height, 1 / width, 1 / height
  vec4 uBackground;  // linear RGBA
  vec4 uWet;         // w_threshold, w_max, grain radius R, fluid sprite radius
  vec4 uDomainMin;   // xyz; w: checker cell size of the ground
  vec4 uDomainMax;   // xyz; w: ambient occlusion radius
  vec4 uClip;        // near, far, proj[1][1], fluid smoothing radius (m)
  uvec4 uPos;        // particle streams: word offset, word stride, particle count
  uvec4 uRad;
  uvec4 uWetStream;
  uvec4 uPhase;
  uvec4 uId;
  uvec4 uLayers;     // x: swRenderLayer bits
};

// Window depth (glDepthRange 0..1) of a view-space point.
float windowDepth(vec3 viewPos) {
  vec4 clip = uProj * vec4(viewPos, 1.0);
  return clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
}

// Distance in front of the eye (-z in view space) of a window depth. The projection's depth row is
// (0, 0, A, B) and its last (0, 0, -1, 0), so ndc z = -A + B / z; an infinite far plane (A = -1)
// puts depth 1 at 1e30.
float eyeDepth(float depth) {
  float d = (2.0 * depth - 1.0) + uProj[2][2];  // < 0 in front of the far plane (B < 0 too)
  return d < 0.0 ? min(uProj[3][2] / d, 1e30) : 1e30;
}

// View-space point at pixel position `frag` (window coordinates) and eye depth `z`; the projection
// may be off-centre (an engine's) and flip y.
vec3 viewPosition(vec2 frag, float z) {
  vec2 ndc = frag * uViewport.zw * 2.0 - 1.0;
  return vec3((ndc.x + uProj[2][0]) * z / uProj[0][0], (ndc.y + uProj[2][1]) * z / uProj[1][1], -z);
}

// Ray from the eye (the view-space origin) along unit rd against a sphere (centre xyz, radius w).
bool raySphere(vec3 rd, vec4 sphere, out float t0, out float t1) {
  float b = dot(rd, sphere.xyz);
  float c = dot(sphere.xyz, sphere.xyz) - sphere.w * sphere.w;
  float disc = b * b - c;
  t0 = 0.0;
  t1 = 0.0;
  if (disc < 0.0) return false;
  float s = sqrt(disc);
  t0 = b - s;
  t1 = b + s;
  return t0 > 0.0;
}

// One directional light (warm) and a sky-like hemispheric ambient; a Blinn-Phong highlight.
vec3 shade(vec3 albedo, vec3 n, vec3 v, float specular, float shininess) {
  vec3 l = uLight.xyz;
  float diffuse = max(dot(n, l), 0.0);
  vec3 upView = normalize(mat3(uView) * vec3(0.0, 1.0, 0.0));
  float hemi = 0.5 + 0.5 * dot(n, upView);
  vec3 ambient = uLight.w * mix(vec3(0.45, 0.43, 0.42), vec3(1.0, 1.02, 1.1), hemi);
  vec3 h = normalize(l + v);
  float spec = diffuse > 0.0 ? specular * pow(max(dot(n, h), 0.0), shininess) : 0.0;
  return albedo * (ambient + (1.0 - uLight.w) * 1.25 * diffuse * vec3(1.0, 0.97, 0.9)) + vec3(spec);
}

// The paper's Fig. 7 shades, in linear light: dry light brown, wet brown, overwet dark brown. A
// continuous ramp on w / w_threshold up to 1 (eased so that slightly wet sand already shows), then
// darker towards w_max.
vec3 sandAlbedo(float w) {
  const vec3 dry = vec3(0.70, 0.50, 0.26);
  const vec3 wet = vec3(0.30, 0.17, 0.075);
  const vec3 overwet = vec3(0.10, 0.052, 0.024);
  float threshold = max(uWet.x, 1e-6);
  if (w <= threshold) return mix(dry, wet, pow(clamp(w / threshold, 0.0, 1.0), 0.6));
  return mix(wet, overwet, clamp((w - threshold) / max(uWet.y - threshold, 1e-6), 0.0, 1.0));
}

// A number in [0, 1) from an id, the same on every run (a grain's shade jitter).
float hash01(uint x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return float(x >> 8) * (1.0 / 16777216.0);
}

vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
