// The ground (a subtle checker over the domain floor) or a plane collider (plain), lit.
#include "common.glsl"

uniform vec3 uNormal;    // world-space
uniform vec3 uAlbedo;    // linear
uniform float uChecker;  // cell size, m; 0 for none

in vec3 vWorld;

layout(location = 0) out vec4 outColour;
layout(location = 1) out vec4 outNormal;

void main() {
  vec3 albedo = uAlbedo;
  if (uChecker > 0.0) {
    ivec2 cell = ivec2(floor((vWorld.xz - uDomainMin.xz) / uChecker));
    albedo *= ((cell.x + cell.y) & 1) == 0 ? 1.0 : 0.86;
  }
  vec3 viewPos = (uView * vec4(vWorld, 1.0)).xyz;
  vec3 n = normalize(mat3(uView) * uNormal);
  if (dot(n, viewPos) > 0.0) n = -n;  // seen from behind
  outColour = vec4(shade(albedo, n, normalize(-viewPos), 0.02, 16.0), 1.0);
  outNormal = vec4(n, 1.0);
}
