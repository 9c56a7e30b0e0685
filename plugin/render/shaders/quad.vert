// A flat quad (the ground, a plane collider): corner + u * s + v * t for s, t in {0, 1}.
#include "common.glsl"

uniform vec3 uCorner;
uniform vec3 uEdgeU;
uniform vec3 uEdgeV;

out vec3 vWorld;

void main() {
  vec2 st = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  vWorld = uCorner + uEdgeU * st.x + uEdgeV * st.y;
  gl_Position = uProj * uView * vec4(vWorld, 1.0);
}
