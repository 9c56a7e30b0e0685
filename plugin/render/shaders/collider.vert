// A collider's local bounding box (36 vertices of a cube), placed by its pose; collider.frag
// ray-traces the exact shape inside it.
#include "common.glsl"

uniform mat4 uModel;     // local -> world: rotation and translation only
uniform vec3 uBounds;    // half size of the local bounding box

out vec3 vWorld;

const ivec3 kFaces[6] = ivec3[6](ivec3(0, 1, 2), ivec3(0, 2, 1), ivec3(1, 0, 2), ivec3(1, 2, 0), ivec3(2, 0, 1), ivec3(2, 1, 0));
const vec2 kQuad[6] = vec2[6](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, 1.0));

void main() {
  int face = gl_VertexID / 6;               // 0..5: axis face / 2, sign face % 2
  int axis = face / 2;
  vec2 st = kQuad[gl_VertexID % 6];
  vec3 local;
  local[axis] = (face % 2 == 0) ? -1.0 : 1.0;
  local[(axis + 1) % 3] = st.x;
  local[(axis + 2) % 3] = st.y;
  vWorld = (uModel * vec4(local * uBounds, 1.0)).xyz;
  gl_Position = uProj * uView * vec4(vWorld, 1.0);
}
