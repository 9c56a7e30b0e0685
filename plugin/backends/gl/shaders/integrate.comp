// Pass integrate: symplectic Euler with the speed cap, the fluid's wall boundary (project out,
// remove the velocity into the wall), radius from wetness, spin (static model), domain clamp.
// Mirrors CpuBackend::integrate.
#include "common.glsl"

layout(std430, binding = SW_BIND_POS) buffer Pos { vec4 pos[]; };
layout(std430, binding = SW_BIND_VEL) buffer Vel { vec4 vel[]; };
layout(std430, binding = SW_BIND_OMEGA) buffer Omega { vec4 omega[]; };
layout(std430, binding = SW_BIND_INFO) readonly buffer Info { uvec2 info[]; };
layout(std430, binding = SW_BIND_ACC) readonly buffer Acc { vec4 acc[]; };
layout(std430, binding = SW_BIND_SPIN_ACC) readonly buffer SpinAcc { vec4 spinAcc[]; };
layout(std430, binding = SW_BIND_FLAGS) buffer Flags { uint flags[]; };

#include "walls.glsl"

void main() {
  uint i = globalIndex();
  if (i >= uCount) return;
  vec4 vi = vel[i];
  vec3 v = vi.xyz + acc[i].xyz * C.dt;
  float speed = length(v);
  if (speed > C.max_speed) {
    v *= C.max_speed / speed;
    atomicOr(flags[0], 4u);  // SW_FLAG_SPEED_CLAMPED
  }
  vec3 x = pos[i].xyz + v * C.dt;
  float radius;
  if (info[i].x == PHASE_FLUID) {
    float rf = C.fluidRadius;
    uint walls = wallCount();
    for (uint w = 0u; w < walls; ++w) {
      float dist;
      vec3 n, vs;
      wallContact(w, x, dist, n, vs);
      if (dist < rf) {
        x += (rf - dist) * n;
        float into = dot(v - vs, n);
        if (into < 0.0) v -= into * n;
      }
    }
    radius = rf;
  } else {
    radius = C.R - C.k_r * vi.w;
    if (C.model == MODEL_STATIC) omega[i] = vec4(omega[i].xyz + spinAcc[i].xyz * C.dt, 0.0);
  }
  x = clamp(x, C.domainMin.xyz, C.domainMax.xyz);
  pos[i] = vec4(x, radius);
  vel[i] = vec4(v, vi.w);
}
