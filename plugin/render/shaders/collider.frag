// A box, sphere or capsule collider, ray-traced in its own frame from the eye: exact outline,
// depth and normal, whichever face of the bounding box the fragment came from.
#include "common.glsl"

uniform mat4 uModel;
uniform mat4 uModelInverse;
uniform int uShape;      // swShape: 2 box, 3 sphere, 4 capsule
uniform vec4 uSize;      // box: half extents; sphere: radius in x; capsule: radius x, half height y
uniform vec3 uAlbedo;

in vec3 vWorld;

layout(location = 0) out vec4 outColour;
layout(location = 1) out vec4 outNormal;

bool hitBox(vec3 ro, vec3 rd, vec3 halfSize, out float t, out vec3 n) {
  vec3 inv = 1.0 / rd;
  vec3 t0 = (-halfSize - ro) * inv, t1 = (halfSize - ro) * inv;
  vec3 tmin = min(t0, t1), tmax = max(t0, t1);
  float enter = max(max(tmin.x, tmin.y), tmin.z), leave = min(min(tmax.x, tmax.y), tmax.z);
  t = enter;
  n = vec3(0.0);
  if (enter > leave || enter <= 0.0) return false;
  if (enter == tmin.x) n.x = -sign(rd.x);
  else if (enter == tmin.y) n.y = -sign(rd.y);
  else n.z = -sign(rd.z);
  return true;
}

bool hitSphere(vec3 ro, vec3 rd, vec3 centre, float r, out float t, out vec3 n) {
  vec3 oc = ro - centre;
  float b = dot(oc, rd), c = dot(oc, oc) - r * r, disc = b * b - c;
  t = -b - sqrt(max(disc, 0.0));
  n = normalize(ro + rd * t - centre);
  return disc >= 0.0 && t > 0.0;
}

// Capsule along local y from -h to h (after Inigo Quilez's capsule intersection).
bool hitCapsule(vec3 ro, vec3 rd, float h, float r, out float t, out vec3 n) {
  vec3 a = vec3(0.0, -h, 0.0), ba = vec3(0.0, 2.0 * h, 0.0), oa = ro - a;
  float baba = dot(ba, ba), bard = dot(ba, rd), baoa = dot(ba, oa), rdoa = dot(rd, oa), oaoa = dot(oa, oa);
  float qa = baba - bard * bard, qb = baba * rdoa - baoa * bard, qc = baba * oaoa - baoa * baoa - r * r * baba;
  float disc = qb * qb - qa * qc;
  t = 0.0;
  n = vec3(0.0, 1.0, 0.0);
  if (disc >= 0.0 && qa > 1e-12) {
    t = (-qb - sqrt(disc)) / qa;
    float y = baoa + t * bard;
    if (y > 0.0 && y < baba && t > 0.0) {
      n = normalize(oa + t * rd - ba * y / baba);
      return true;
    }
  }
  // the end caps
  float ts, tc;
  vec3 ns, nc;
  bool s0 = hitSphere(ro, rd, vec3(0.0, -h, 0.0), r, ts, ns);
  bool s1 = hitSphere(ro, rd, vec3(0.0, h, 0.0), r, tc, nc);
  if (s0 && (!s1 || ts < tc)) { t = ts; n = ns; return true; }
  if (s1) { t = tc; n = nc; return true; }
  return false;
}

void main() {
  vec3 ro = (uModelInverse * vec4(uEye.xyz, 1.0)).xyz;
  vec3 rd = normalize(mat3(uModelInverse) * (vWorld - uEye.xyz));
  float t;
  vec3 n;
  bool hit;
  if (uShape == 2) hit = hitBox(ro, rd, uSize.xyz, t, n);
  else if (uShape == 3) hit = hitSphere(ro, rd, vec3(0.0), uSize.x, t, n);
  else hit = hitCapsule(ro, rd, uSize.y, uSize.x, t, n);
  if (!hit) discard;
  vec3 world = (uModel * vec4(ro + rd * t, 1.0)).xyz;
  vec3 viewPos = (uView * vec4(world, 1.0)).xyz;
  gl_FragDepth = windowDepth(viewPos);
  vec3 nView = normalize(mat3(uView) * (mat3(uModel) * n));
  outColour = vec4(shade(uAlbedo, nView, normalize(-viewPos), 0.25, 48.0), 1.0);
  outNormal = vec4(nView, 1.0);
}
