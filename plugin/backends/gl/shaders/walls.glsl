// Walls as one list: the domain's six faces (0-5: -x, +x, -y, +y, -z, +z), then the colliders
// (6 on), in the cpu backend's forWalls order. Needs the colliders buffer at SW_BIND_COLLIDERS.
layout(std430, binding = SW_BIND_COLLIDERS) readonly buffer Colliders { GlCollider colliders[]; };

uint wallCount() { return 6u + C.colliderCount; }

// Distance from x to wall w (> 0 outside), its outward normal and its velocity at x.
void wallContact(uint w, vec3 x, out float dist, out vec3 n, out vec3 vs) {
  vs = vec3(0.0);
  if (w < 6u) {
    uint a = w >> 1u;
    n = vec3(0.0);
    if ((w & 1u) == 0u) {
      dist = x[a] - C.domainMin[a];
      n[a] = 1.0;
    } else {
      dist = C.domainMax[a] - x[a];
      n[a] = -1.0;
    }
    return;
  }
  GlCollider s = colliders[w - 6u];
  uint shape = uint(s.position.w);
  vec3 d = x - s.position.xyz;
  vec4 conj = vec4(-s.rotation.xyz, s.rotation.w);
  vec3 local = rotateQ(conj, d);
  vec3 nLocal = vec3(0.0, 1.0, 0.0);
  if (shape == 1u) {  // plane
    dist = local.y;
  } else if (shape == 3u) {  // sphere
    float r = length(local);
    dist = r - s.halfExtents.w;
    nLocal = r > 0.0 ? local / r : vec3(0.0, 1.0, 0.0);
  } else if (shape == 4u) {  // capsule
    float y = clamp(local.y, -s.linearVelocity.w, s.linearVelocity.w);
    vec3 q = local - vec3(0.0, y, 0.0);
    float r = length(q);
    dist = r - s.halfExtents.w;
    nLocal = r > 0.0 ? q / r : vec3(1.0, 0.0, 0.0);
  } else {  // box
    vec3 q = abs(local) - s.halfExtents.xyz;
    if (maxComponent(q) > 0.0) {
      vec3 outside = max(q, vec3(0.0));
      float r = length(outside);
      dist = r;
      nLocal = vec3(local.x < 0.0 ? -outside.x : outside.x, local.y < 0.0 ? -outside.y : outside.y,
                    local.z < 0.0 ? -outside.z : outside.z) / r;
    } else {
      int axis = 0;
      if (q.y > q[axis]) axis = 1;
      if (q.z > q[axis]) axis = 2;
      dist = q[axis];
      nLocal = vec3(0.0);
      nLocal[axis] = local[axis] < 0.0 ? -1.0 : 1.0;
    }
  }
  n = rotateQ(s.rotation, nLocal);
  vs = s.linearVelocity.xyz + cross(s.angularVelocity.xyz, d);
}
