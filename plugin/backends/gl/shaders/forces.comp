// Pass forces for fluid particles (SPH, paper eqs. 2-3, and the grains' push, eqs. 9-10) and for
// grains of the paper's model (eqs. 5, 11-13); grains of the static model are forces_static.comp.
// The cpu backend's forces.cpp; the formulas are the model's.
#include "types.glsl"
#include "grid.glsl"
#include "units.glsl"
#include "sph.glsl"
#include "dem.glsl"
#include "walls.glsl"
#include "integrate.glsl"
#include "common.glsl"

layout(std430, binding = SW_BIND_POS) readonly buffer Pos { vec4 pos[]; };
layout(std430, binding = SW_BIND_VEL) readonly buffer Vel { vec4 vel[]; };
layout(std430, binding = SW_BIND_INFO) readonly buffer Info { uvec2 info[]; };
layout(std430, binding = SW_BIND_ACC) writeonly buffer Acc { vec4 acc[]; };
layout(std430, binding = SW_BIND_DENSITY) readonly buffer Density { vec2 densityPressure[]; };
layout(std430, binding = SW_BIND_FLAGS) buffer Flags { uint flags[]; };

#include "neighbours.glsl"
#include "wall_list.glsl"
#include "collider_load.glsl"

// Per-invocation state for visit().
bool gFluid;
vec3 gV, gF;
float gRho, gP, gVol, gW, gR;
uint gId;

void visit(uint j, vec3 d, float r2) {
  vec3 vj = vel[j].xyz;
  uint phaseJ = info[j].x;
  if (gFluid) {
    float r = sqrt(r2);
    if (phaseJ == SW_PHASE_FLUID) {
      vec2 dp = densityPressure[j];
      addFluidPairForce(gF, d, r, gRho, gP, gV, dp.x, dp.y, vj);
      if (r <= 0.0f) gF += coincidentPressureForce(gRho, gP, dp.x, dp.y, gId, info[j].y);
    } else {
      gF += couplingOnFluid(d, r, gV, vj, gP, gVol);
    }
  } else if (phaseJ == SW_PHASE_SAND) {
    float contact = gR + pos[j].w;
    if (r2 < contact * contact)
      gF += grainPairForce(d, sqrt(r2), gV - vj, gW, vel[j].w, contact, gId, info[j].y);
  } else {
    float r = sqrt(r2);
    vec2 dp = densityPressure[j];
    gF -= couplingOnFluid(-d, r, vj, gV, dp.y, C.fluidMass / dp.x);
  }
}

void main() {
  uint i = globalIndex();
  if (i >= uCount) return;
  uint phase = info[i].x;
  if (phase != SW_PHASE_FLUID && C.model == SW_MODEL_STATIC) return;
  vec4 xi = pos[i];
  vec4 vi = vel[i];
  gFluid = phase == SW_PHASE_FLUID;
  gV = vi.xyz;
  gF = vec3(0.0f);
  gId = info[i].y;
  if (gFluid) {
    vec2 dp = densityPressure[i];
    gRho = dp.x;
    gP = dp.y;
    gVol = C.fluidMass / gRho;
    forNeighbours(i, xi.xyz);
    uint walls = wallCount();
    for (uint w = 0u; w < walls; ++w) {
      WallContact s = wallAt(w, xi.xyz);
      if (s.distance < C.h) gF += wallPressureForce(s.distance, s.normal, gRho, gP);
    }
    acc[i] = vec4(fluidAcceleration(gF), 0.0f);
    return;
  }
  gW = vi.w;
  gR = xi.w;
  forNeighbours(i, xi.xyz);
  uint walls = wallCount();
  for (uint w = 0u; w < walls; ++w) {
    WallContact s = wallAt(w, xi.xyz);
    if (s.distance < gR) {
      vec3 fw = grainWallForce(s.distance, s.normal, gV - s.velocity, gR, gW);
      gF += fw;
      if (w >= SW_DOMAIN_WALLS) addLoad(w - SW_DOMAIN_WALLS, xi.xyz, fw, vec3(0.0f));
    }
  }
  acc[i] = vec4(grainAcceleration(gF), 0.0f);
}
