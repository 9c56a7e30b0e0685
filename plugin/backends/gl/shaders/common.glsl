// Shared by the simulation passes: the substep's constants, the dispatch index, water units,
// 64-bit integer helpers and the walls. Every formula mirrors the cpu backend's (cpu_backend.cpp,
// collider_geometry.h, sph_kernels.h) so the two can be read side by side.

layout(local_size_x = SW_WG_SIZE) in;

// Mirrors GlConstants in gl_backend.cpp (std140: four vec4s, then 4-byte scalars).
layout(std140, binding = SW_UBO_CONSTANTS) uniform Constants {
  vec4 gravity;
  vec4 domainMin;
  vec4 domainMax;
  uvec4 gridDims;  // x, y, z cells; w = particle count
  // swModelParams, in the header's order
  float k_s, k_d, k_t, v_t_reg, k_bridge, grain_density;
  float k_r, k_p, w_threshold, w_max, w_f, w_fluid;
  float mu, rho0, k, p_g, tension, max_speed, cfl;
  float k_st, mu_s, mu_r, k_c, w_c, d_rupture, lubrication;
  // derived
  float R, h, h2, dt, cellSize;
  float grainMass, fluidMass, grainVolume, fluidRadius;
  float poly6Coef, spikyGradCoef, viscLapCoef;
  uint model;          // 1 paper, 2 static
  uint colliderCount;
  uint maxContacts;
  uint pad0, pad1, pad2;
} C;

#define PHASE_FLUID 1u
#define PHASE_SAND 2u
#define MODEL_STATIC 2u

uniform uint uCount;  // invocations that do work in this dispatch

uint globalIndex() {
  return (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * uint(SW_WG_SIZE) + gl_LocalInvocationID.x;
}

// Water units (2^-24) to the float wetness mirror, as fromWaterUnits: exact in double, one rounding.
float fromWaterUnits(uint units) { return float(double(units) * (1.0lf / 16777216.0lf)); }
uint toWaterUnits(float w) { return uint(floor(double(w) * 16777216.0lf + 0.5lf)); }

// ---- SPH kernels (sph_kernels.h)
float poly6(float r2) {
  if (r2 >= C.h2) return 0.0;
  float d = C.h2 - r2;
  return C.poly6Coef * d * d * d;
}
float spikyGradScale(float r) {
  if (r >= C.h || r <= 0.0) return 0.0;
  float d = C.h - r;
  return C.spikyGradCoef * d * d / r;
}
float viscLaplacian(float r) {
  if (r >= C.h) return 0.0;
  return C.viscLapCoef * (C.h - r);
}

// ---- grid (axisCell in cpu_backend.cpp)
uint axisCell(float x, float lo, uint n) {
  float f = (x - lo) / C.cellSize;
  f = f > 0.0 ? f : 0.0;  // NaN lands in cell 0
  f = f < float(n - 1u) ? f : float(n - 1u);
  return uint(f);
}
uvec3 cellOf(vec3 x) {
  return uvec3(axisCell(x.x, C.domainMin.x, C.gridDims.x), axisCell(x.y, C.domainMin.y, C.gridDims.y),
               axisCell(x.z, C.domainMin.z, C.gridDims.z));
}
uint cellIndex(uvec3 c) { return c.x + C.gridDims.x * (c.y + C.gridDims.y * c.z); }

// ---- unsigned 64-bit integers as uvec2(lo, hi), for the water transfer's exact shares
uvec2 u64(uint v) { return uvec2(v, 0u); }
uvec2 add64(uvec2 a, uvec2 b) {
  uint carry;
  uint lo = uaddCarry(a.x, b.x, carry);
  return uvec2(lo, a.y + b.y + carry);
}
uvec2 sub64(uvec2 a, uvec2 b) {
  uint borrow;
  uint lo = usubBorrow(a.x, b.x, borrow);
  return uvec2(lo, a.y - b.y - borrow);
}
bool le64(uvec2 a, uvec2 b) { return a.y < b.y || (a.y == b.y && a.x <= b.x); }
uvec2 mul32(uint a, uint b) {
  uvec2 r;
  umulExtended(a, b, r.y, r.x);
  return r;
}
// floor(n / d) for d > 0 where the quotient is known to fit in 32 bits (restoring division).
uint div64(uvec2 n, uvec2 d) {
  uint q = 0u;
  for (int bit = 31; bit >= 0; --bit) {
    // d << bit, or skip if it overflows 64 bits (then it exceeds n).
    uint b = uint(bit);
    uvec2 s;
    if (b == 0u) {
      s = d;
    } else {
      if ((d.y >> (32u - b)) != 0u) continue;
      s = uvec2(d.x << b, (d.y << b) | (d.x >> (32u - b)));
    }
    if (le64(s, n)) {
      n = sub64(n, s);
      q |= 1u << b;
    }
  }
  return q;
}

// ---- colliders and walls (collider_geometry.h, forWalls in cpu_backend.cpp)
struct GlCollider {
  vec4 position;     // xyz, w: shape (swShape as float)
  vec4 rotation;     // quaternion x, y, z, w
  vec4 halfExtents;  // xyz, w: radius
  vec4 linearVelocity;   // xyz, w: halfHeight
  vec4 angularVelocity;  // xyz
};

// Eigen's quaternion * vector: uv = 2 q.v x v; v + w uv + q.v x uv.
vec3 rotateQ(vec4 q, vec3 v) {
  vec3 uv = cross(q.xyz, v);
  uv += uv;
  return v + q.w * uv + cross(q.xyz, uv);
}

float maxComponent(vec3 v) { return max(max(v.x, v.y), v.z); }
