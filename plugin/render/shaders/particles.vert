// One particle per instance as a camera-facing quad that covers the sphere's silhouette exactly;
// the fragment shaders ray-trace the sphere inside it (correct outline and depth). Particles of
// another phase than uDrawPhase collapse to a point and draw nothing.
#include "common.glsl"

layout(std430, binding = SW_RENDER_SSBO_POSITION) readonly buffer PositionWords { float positionWords[]; };
layout(std430, binding = SW_RENDER_SSBO_RADIUS) readonly buffer RadiusWords { float radiusWords[]; };
layout(std430, binding = SW_RENDER_SSBO_WETNESS) readonly buffer WetnessWords { float wetnessWords[]; };
layout(std430, binding = SW_RENDER_SSBO_PHASE) readonly buffer PhaseWords { uint phaseWords[]; };
layout(std430, binding = SW_RENDER_SSBO_ID) readonly buffer IdWords { uint idWords[]; };

uniform uint uDrawPhase;      // 1 fluid, 2 sand
uniform float uFixedRadius;   // > 0: every sprite has this radius (water); else the particle's own

out vec3 vRay;                // view-space point on the quad: the ray from the eye goes through it
flat out vec4 vSphere;        // view-space centre, radius
flat out float vWetness;
flat out uint vId;

const vec2 kCorners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));

void main() {
  uint i = uint(gl_InstanceID);
  vRay = vec3(0.0);
  vSphere = vec4(0.0);
  vWetness = 0.0;
  vId = 0u;
  gl_Position = vec4(0.0, 0.0, 2.0, 1.0);  // a degenerate strip: no fragments
  if ((phaseWords[uPhase.x + i * uPhase.y] & 0xFFu) != uDrawPhase) return;
  uint at = uPos.x + i * uPos.y;
  vec3 world = vec3(positionWords[at], positionWords[at + 1u], positionWords[at + 2u]);
  float r = uFixedRadius > 0.0 ? uFixedRadius : radiusWords[uRad.x + i * uRad.y];
  vec3 c = (uView * vec4(world, 1.0)).xyz;
  float d = length(c);
  if (!(r > 0.0) || d <= r * 1.001) return;  // the eye inside the sphere: skipped
  // The silhouette cone, cut by the plane through the centre facing the eye, is a circle of radius
  // r d / sqrt(d^2 - r^2): the quad is its bounding square.
  vec3 dir = c / d;
  vec3 helper = abs(dir.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = normalize(cross(helper, dir));
  vec3 v = cross(dir, u);
  float s = r * d / sqrt(d * d - r * r);
  vec2 corner = kCorners[gl_VertexID & 3];
  vec3 q = c + (u * corner.x + v * corner.y) * s;
  vRay = q;
  vSphere = vec4(c, r);
  vWetness = wetnessWords[uWetStream.x + i * uWetStream.y];
  vId = idWords[uId.x + i * uId.y];
  gl_Position = uProj * vec4(q, 1.0);
}
