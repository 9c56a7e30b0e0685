// Whole-world sums for the stats (the cpu backend's reduce.cpp), one row of SW_REDUCE_WORDS uints per work
// group, summed by the host: fluid, sand, dry, wet, overwet counts; water total and water in sand
// as 64-bit integers (lo, hi); the largest squared speed (float bits: max is order-free); grains
// above w_threshold in water units (the givers of spread, exactly as transfer.comp decides); the
// most water a grain holds (units); and in group 0's row, the flags the passes raised.
#include "grid.glsl"
#include "units.glsl"
#include "dem.glsl"
#include "common.glsl"

layout(std430, binding = SW_BIND_VEL) readonly buffer Vel { vec4 vel[]; };
layout(std430, binding = SW_BIND_WATER) readonly buffer Water { uint water[]; };
layout(std430, binding = SW_BIND_INFO) readonly buffer Info { uvec2 info[]; };
layout(std430, binding = SW_BIND_PARTIALS) writeonly buffer Partials { uint partials[]; };
layout(std430, binding = SW_BIND_FLAGS) readonly buffer Flags { uint flags[]; };

shared uint sCounts[6][SW_WG_SIZE];
shared uvec2 sWater[2][SW_WG_SIZE];
shared float sSpeed2[SW_WG_SIZE];
shared uint sWettest[SW_WG_SIZE];

void main() {
  uint i = globalIndex();
  uint t = gl_LocalInvocationID.x;
  uint fluid = 0u, sand = 0u, dry = 0u, wet = 0u, overwet = 0u, givers = 0u, wettest = 0u;
  uvec2 total = uvec2(0u), inSand = uvec2(0u);
  float speed2 = 0.0;
  if (i < uCount) {
    vec4 v = vel[i];
    uint units = water[i];
    total = u64(units);
    if (info[i].x == SW_PHASE_FLUID) {
      fluid = 1u;
    } else {
      sand = 1u;
      inSand = u64(units);
      uint state = grainState(v.w);
      dry = state == SW_GRAIN_DRY ? 1u : 0u;
      wet = state == SW_GRAIN_WET ? 1u : 0u;
      overwet = state == SW_GRAIN_OVERWET ? 1u : 0u;
      givers = units > toWaterUnits(C.w_threshold) ? 1u : 0u;
      wettest = units;
    }
    speed2 = dot(v.xyz, v.xyz);
  }
  sCounts[0][t] = fluid;
  sCounts[1][t] = sand;
  sCounts[2][t] = dry;
  sCounts[3][t] = wet;
  sCounts[4][t] = overwet;
  sCounts[5][t] = givers;
  sWater[0][t] = total;
  sWater[1][t] = inSand;
  sSpeed2[t] = speed2;
  sWettest[t] = wettest;
  memoryBarrierShared();
  barrier();
  for (uint s = uint(SW_WG_SIZE) / 2u; s > 0u; s >>= 1u) {
    if (t < s) {
      for (int k = 0; k < 6; ++k) sCounts[k][t] += sCounts[k][t + s];
      sWater[0][t] = add64(sWater[0][t], sWater[0][t + s]);
      sWater[1][t] = add64(sWater[1][t], sWater[1][t + s]);
      sSpeed2[t] = max(sSpeed2[t], sSpeed2[t + s]);
      sWettest[t] = max(sWettest[t], sWettest[t + s]);
    }
    memoryBarrierShared();
    barrier();
  }
  uint group = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  if (t == 0u && group * uint(SW_WG_SIZE) < uCount) {
    uint o = group * uint(SW_REDUCE_WORDS);
    for (int k = 0; k < 5; ++k) partials[o + uint(k)] = sCounts[k][0];
    partials[o + 5u] = sWater[0][0].x;
    partials[o + 6u] = sWater[0][0].y;
    partials[o + 7u] = sWater[1][0].x;
    partials[o + 8u] = sWater[1][0].y;
    partials[o + 9u] = floatBitsToUint(sSpeed2[0]);
    partials[o + 10u] = sCounts[5][0];
    partials[o + 11u] = sWettest[0];
    partials[o + 12u] = group == 0u ? flags[0] : 0u;  // the passes' swFlags, read back with the sums
  }
}
