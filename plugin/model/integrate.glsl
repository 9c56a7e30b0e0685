// Integration (symplectic Euler) and what a substep's end does to a particle: acceleration from
// force, the speed cap, the fluid's wall boundary, the domain clamp. Needs the substep's constants C.

vec3 grainAcceleration(vec3 force) { return force / C.grainMass + xyz(C.gravity); }
vec3 fluidAcceleration(vec3 force) { return force / C.fluidMass + xyz(C.gravity); }

// v capped at max_speed; `clamped` becomes true if the cap acted.
vec3 capSpeed(vec3 v, SW_INOUT(bool) clamped) {
  float speed = length(v);
  if (speed > C.max_speed) {
    v *= C.max_speed / speed;
    clamped = true;
  }
  return v;
}

// integrate's last guard: a particle whose new position x, velocity v or spin w is not finite is
// kept where it was (x0), at rest and without spin; true if it acted (SW_FLAG_NON_FINITE).
bool keepFinite(vec3 x0, SW_INOUT(vec3) x, SW_INOUT(vec3) v, SW_INOUT(vec3) w) {
  if (isFinite3(x) && isFinite3(v) && isFinite3(w)) return false;
  x = x0;
  v = vec3(0.0f);
  w = vec3(0.0f);
  return true;
}

// v + a dt, capped at max_speed.
vec3 stepVelocity(vec3 v, vec3 a, SW_INOUT(bool) clamped) { return capSpeed(v + a * C.dt, clamped); }

// A particle whose centre is closer to a wall than `clearance` (or inside it): moved out along the
// wall's normal to `clearance`, its velocity into the wall removed (its normal velocity becomes the
// wall's). Returns the change of velocity (the wall's impulse per unit mass).
vec3 projectOutOfWall(WallContact s, float clearance, SW_INOUT(vec3) x, SW_INOUT(vec3) v) {
  x += (clearance - s.distance) * s.normal;
  float into = dot(v - s.velocity, s.normal);
  vec3 dv = vec3(0.0f);
  if (into < 0.0f) {
    dv = into * s.normal;
    v -= dv;
  }
  return -dv;
}

// The fluid's boundary at one wall it has passed (s.distance < fluidRadius): projected out of
// the wall, its velocity into the wall removed.
void fluidWallResponse(WallContact s, SW_INOUT(vec3) x, SW_INOUT(vec3) v) { projectOutOfWall(s, C.fluidRadius, x, v); }

// How close a grain of radius r may come to a collider at the end of a substep: a tenth of its
// radius. The contact spring alone keeps it further out (a grain at max_speed meets a wall with at
// most 0.74 r of overlap at the defaults); a grain pressed harder (a collider overrunning sand, a
// grain crushed between it and others) is projected out to here by integrate, so no centre ever
// ends a substep inside a collider.
float grainClearance(float r) { return 0.1f * r; }

// The force of an impulse that changed a particle of mass m by dv over one substep.
vec3 impulseForce(vec3 dv, float mass) { return dv * (mass / C.dt); }

// Nothing leaves the domain.
vec3 clampToDomain(vec3 x) {
  x.x = clamp(x.x, C.domainMin.x, C.domainMax.x);
  x.y = clamp(x.y, C.domainMin.y, C.domainMax.y);
  x.z = clamp(x.z, C.domainMin.z, C.domainMax.z);
  return x;
}
