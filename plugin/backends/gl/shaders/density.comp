// Pass density: SPH density and pressure of each fluid particle, the walls' share included (the cpu
// backend's density.cpp).
#include "types.glsl"
#include "grid.glsl"
#include "sph.glsl"
#include "walls.glsl"
#include "common.glsl"

layout(std430, binding = SW_BIND_POS) readonly buffer Pos { vec4 pos[]; };
layout(std430, binding = SW_BIND_INFO) readonly buffer Info { uvec2 info[]; };
layout(std430, binding = SW_BIND_DENSITY) writeonly buffer Density { vec2 densityPressure[]; };

#include "neighbours.glsl"
#include "wall_list.glsl"

float gSum;

void visit(uint j, vec3 d, float r2) {
  if (info[j].x == SW_PHASE_FLUID) gSum += poly6(r2);
}

void main() {
  uint i = globalIndex();
  if (i >= uCount || info[i].x != SW_PHASE_FLUID) return;
  gSum = poly6(0.0f);
  forNeighbours(i, pos[i].xyz);
  float rho = C.fluidMass * gSum;
  uint walls = wallCount();
  for (uint w = 0u; w < walls; ++w) {
    WallContact s = wallAt(w, pos[i].xyz);
    if (s.distance < C.h) rho += wallDensity(s.distance);
  }
  densityPressure[i] = vec2(rho, fluidPressure(rho));
}
