// Moves particle state from one buffer set to the other, for two passes:
//  uStage 0, build_grid's reorder: slot k takes particle order[k] (the sorted permutation);
//  uStage 1, compact: particle i goes to slot order[i] if keep[i] (order: exclusive scan of keep),
//            so survivors keep their order.
// Grains carry their contact slots (static model) from the current set to the history set: only
// the slots in use plus the end marker, as the cpu backend's move.cpp does.
#include "grid.glsl"
#include "common.glsl"

layout(std430, binding = SW_BIND_POS) readonly buffer Pos { vec4 pos[]; };
layout(std430, binding = SW_BIND_VEL) readonly buffer Vel { vec4 vel[]; };
layout(std430, binding = SW_BIND_OMEGA) readonly buffer Omega { vec4 omega[]; };
layout(std430, binding = SW_BIND_WATER) readonly buffer Water { uint water[]; };
layout(std430, binding = SW_BIND_INFO) readonly buffer Info { uvec2 info[]; };
layout(std430, binding = SW_BIND_POS_OUT) writeonly buffer PosOut { vec4 posOut[]; };
layout(std430, binding = SW_BIND_VEL_OUT) writeonly buffer VelOut { vec4 velOut[]; };
layout(std430, binding = SW_BIND_OMEGA_OUT) writeonly buffer OmegaOut { vec4 omegaOut[]; };
layout(std430, binding = SW_BIND_WATER_OUT) writeonly buffer WaterOut { uint waterOut[]; };
layout(std430, binding = SW_BIND_INFO_OUT) writeonly buffer InfoOut { uvec2 infoOut[]; };
layout(std430, binding = SW_BIND_ORDER) readonly buffer Order { uint order[]; };
layout(std430, binding = SW_BIND_KEEP) readonly buffer Keep { uint keep[]; };
layout(std430, binding = SW_BIND_HIST_XI) writeonly buffer HistXi { uvec4 histXi[]; };
layout(std430, binding = SW_BIND_HIST_ROLL) writeonly buffer HistRoll { vec4 histRoll[]; };
layout(std430, binding = SW_BIND_CUR_XI) readonly buffer CurXi { uvec4 curXi[]; };
layout(std430, binding = SW_BIND_CUR_ROLL) readonly buffer CurRoll { vec4 curRoll[]; };

uniform uint uStage;
uniform uint uContacts;  // 1 in the static model: grains carry contact slots

void main() {
  uint t = globalIndex();
  if (t >= uCount) return;
  uint from, to;
  if (uStage == 0u) {
    from = order[t];
    to = t;
  } else {
    if (keep[t] == 0u) return;
    from = t;
    to = order[t];
  }
  posOut[to] = pos[from];
  velOut[to] = vel[from];
  omegaOut[to] = omega[from];
  waterOut[to] = water[from];
  uvec2 inf = info[from];
  infoOut[to] = inf;
  if (uContacts == 0u || inf.x != SW_PHASE_SAND) return;
  uint K = C.maxContacts;
  uint src = from * K, dst = to * K;
  for (uint s = 0u; s < K; ++s) {
    uvec4 xi = curXi[src + s];
    histXi[dst + s] = xi;
    if (xi.w == SW_NO_CONTACT) break;
    histRoll[dst + s] = curRoll[src + s];
  }
}
