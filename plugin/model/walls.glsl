// Walls as one list: the domain's six faces (0-5: -x, +x, -y, +y, -z, +z), then the colliders (6
// on): each one's distance, outward normal and velocity at a point. The loops over them are the
// backends'. Needs the substep's constants C.

// Eigen's quaternion * vector: uv = 2 q.v x v; v + w uv + q.v x uv.
vec3 rotateQ(vec4 q, vec3 v) {
  vec3 qv = xyz(q);
  vec3 uv = cross(qv, v);
  uv += uv;
  return v + q.w * uv + cross(qv, uv);
}

// Face w (0-5) of the domain box: the distance of x inside it, the inward normal, at rest.
WallContact domainWall(uint w, vec3 x) {
  WallContact c;
  uint a = w >> 1u;
  bool low = (w & 1u) == 0u;
  c.distance = low ? x[a] - C.domainMin[a] : C.domainMax[a] - x[a];
  float s = low ? 1.0f : -1.0f;
  c.normal = vec3(a == 0u ? s : 0.0f, a == 1u ? s : 0.0f, a == 2u ? s : 0.0f);
  c.velocity = vec3(0.0f);
  return c;
}

// The surface of collider s as point x sees it (plane, box, sphere, capsule).
WallContact colliderWall(Collider s, vec3 x) {
  WallContact c;
  uint shape = uint(s.position.w);
  vec3 d = x - xyz(s.position);
  vec4 conj = vec4(-s.rotation.x, -s.rotation.y, -s.rotation.z, s.rotation.w);
  vec3 local = rotateQ(conj, d);
  vec3 nLocal = vec3(0.0f, 1.0f, 0.0f);
  if (shape == uint(SW_SHAPE_PLANE)) {
    c.distance = local.y;
  } else if (shape == uint(SW_SHAPE_SPHERE)) {
    float r = length(local);
    c.distance = r - s.halfExtents.w;
    nLocal = r > 0.0f ? local / r : vec3(0.0f, 1.0f, 0.0f);
  } else if (shape == uint(SW_SHAPE_CAPSULE)) {
    float y = clamp(local.y, -s.linearVelocity.w, s.linearVelocity.w);
    vec3 q = local - vec3(0.0f, y, 0.0f);
    float r = length(q);
    c.distance = r - s.halfExtents.w;
    nLocal = r > 0.0f ? q / r : vec3(1.0f, 0.0f, 0.0f);
  } else {  // box
    vec3 q = abs(local) - xyz(s.halfExtents);
    if (max(q.x, max(q.y, q.z)) > 0.0f) {
      vec3 outside = max(q, vec3(0.0f));
      float r = length(outside);
      c.distance = r;
      nLocal = vec3(local.x < 0.0f ? -outside.x : outside.x, local.y < 0.0f ? -outside.y : outside.y,
                    local.z < 0.0f ? -outside.z : outside.z) / r;
    } else {
      int axis = 0;
      if (q.y > q[axis]) axis = 1;
      if (q.z > q[axis]) axis = 2;
      c.distance = q[axis];
      nLocal = vec3(0.0f);
      nLocal[axis] = local[axis] < 0.0f ? -1.0f : 1.0f;
    }
  }
  c.normal = rotateQ(s.rotation, nLocal);
  c.velocity = xyz(s.linearVelocity) + cross(xyz(s.angularVelocity), d);
  return c;
}

// What a contact puts on collider s, given what it puts on the particle at x (force f, torque t
// about x): the opposite force, and the opposite torque about the collider's position,
// -(t + (x - position) x f). (The contact's force acts at its contact point p; the particle's
// torque about its centre is t = (p - x) x f plus any rolling moment, so this is the whole reaction.)
void colliderLoad(Collider s, vec3 x, vec3 f, vec3 t, SW_OUT(vec3) force, SW_OUT(vec3) torque) {
  force = -f;
  torque = -(t + cross(x - xyz(s.position), f));
}
