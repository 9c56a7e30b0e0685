// Pass integrate: symplectic Euler with the speed cap, the fluid's wall boundary (project out,
// remove the velocity into the wall), radius from wetness, spin (static model), grains pushed out to
// their clearance of the colliders (at the substep's end) with the impulse added to their loads,
// domain clamp; the
// cpu backend's integrate.cpp, the formulas the model's (model/integrate.glsl).
#include "types.glsl"
#include "grid.glsl"
#include "units.glsl"
#include "dem.glsl"
#include "walls.glsl"
#include "integrate.glsl"
#include "common.glsl"

layout(std430, binding = SW_BIND_POS) buffer Pos { vec4 pos[]; };
layout(std430, binding = SW_BIND_VEL) buffer Vel { vec4 vel[]; };
layout(std430, binding = SW_BIND_OMEGA) buffer Omega { vec4 omega[]; };
layout(std430, binding = SW_BIND_INFO) readonly buffer Info { uvec2 info[]; };
layout(std430, binding = SW_BIND_ACC) readonly buffer Acc { vec4 acc[]; };
layout(std430, binding = SW_BIND_SPIN_ACC) readonly buffer SpinAcc { vec4 spinAcc[]; };
layout(std430, binding = SW_BIND_FLAGS) buffer Flags { uint flags[]; };

#include "wall_list.glsl"
#include "collider_load.glsl"

void main() {
  uint i = globalIndex();
  if (i >= uCount) return;
  vec4 vi = vel[i];
  bool clamped = false;
  vec3 x0 = pos[i].xyz;
  vec3 v = stepVelocity(vi.xyz, acc[i].xyz, clamped);
  vec3 x = x0 + v * C.dt;
  bool pushed = false;  // by a collider, which may move faster than the cap
  float radius;
  if (info[i].x == SW_PHASE_FLUID) {
    uint walls = wallCount();
    for (uint w = 0u; w < walls; ++w) {
      WallContact s = wallAt(w, x);
      if (!(s.distance < C.fluidRadius)) continue;
      vec3 dv = projectOutOfWall(s, C.fluidRadius, x, v);
      if (w < SW_DOMAIN_WALLS) continue;
      addLoad(w - SW_DOMAIN_WALLS, x, impulseForce(dv, C.fluidMass), vec3(0.0f));
      pushed = true;
    }
    radius = C.fluidRadius;
  } else {
    radius = grainRadius(vi.w);
    if (C.model == SW_MODEL_STATIC) omega[i] = vec4(omega[i].xyz + spinAcc[i].xyz * C.dt, 0.0f);
    // No grain centre ends the substep within grainClearance of a collider (as it stands at the
    // substep's end).
    float clearance = grainClearance(radius);
    for (uint k = 0u; k < C.colliderCount; ++k) {
      WallContact s = colliderWall(colliders[k], x);
      if (!(s.distance < clearance)) continue;
      vec3 dv = projectOutOfWall(s, clearance, x, v);
      addLoad(k, x, impulseForce(dv, C.grainMass), vec3(0.0f));
      pushed = true;
    }
  }
  if (pushed) v = capSpeed(v, clamped);  // a collider's push may not pass the cap either
  if (clamped) atomicOr(flags[0], SW_FLAG_SPEED_CLAMPED);
  vec3 w = omega[i].xyz;
  if (keepFinite(x0, x, v, w)) {  // never into the world (SW_FLAG_NON_FINITE)
    omega[i] = vec4(w, 0.0f);
    atomicOr(flags[0], SW_FLAG_NON_FINITE);
  }
  pos[i] = vec4(clampToDomain(x), radius);
  vel[i] = vec4(v, vi.w);
}
