// Integration (symplectic Euler) and what a substep's end does to a particle: acceleration from
// force, the speed cap, the fluid's wall boundary, the domain clamp. Needs the substep's constants C.

vec3 grainAcceleration(vec3 force) { return force / C.grainMass + xyz(C.gravity); }
vec3 fluidAcceleration(vec3 force) { return force / C.fluidMass + xyz(C.gravity); }

// v + a dt, capped at max_speed; `clamped` becomes true if the cap acted.
vec3 stepVelocity(vec3 v, vec3 a, SW_INOUT(bool) clamped) {
  vec3 next = v + a * C.dt;
  float speed = length(next);
  if (speed > C.max_speed) {
    next *= C.max_speed / speed;
    clamped = true;
  }
  return next;
}

// The fluid's boundary at one wall it has passed (s.distance < fluidRadius): projected out of
// the wall, its velocity into the wall removed.
void fluidWallResponse(WallContact s, SW_INOUT(vec3) x, SW_INOUT(vec3) v) {
  x += (C.fluidRadius - s.distance) * s.normal;
  float into = dot(v - s.velocity, s.normal);
  if (into < 0.0f) v -= into * s.normal;
}

// Nothing leaves the domain.
vec3 clampToDomain(vec3 x) {
  x.x = clamp(x.x, C.domainMin.x, C.domainMax.x);
  x.y = clamp(x.y, C.domainMin.y, C.domainMax.y);
  x.z = clamp(x.z, C.domainMin.z, C.domainMax.z);
  return x;
}
