// Passes absorb (uMode 0: fluid -> grains within h) and spread (uMode 1: overwet grains -> the
// grains they touch): one transfer of water in integer units as the paper's gathers (section 5),
// exactly as the cpu backend's transfer.cpp, one stage per dispatch, with the model's roles and
// shares (model/units.glsl):
//  uStage 0 roles:  receivers are grains below w_threshold; givers per uMode;
//  uStage 1 count:  each giver counts its receivers and splits what it gives (remainder to the first),
//                   and marks them (offered[j].w = 1: every giver writes the same 1);
//  uStage 2 gather: each marked receiver sums its offers and takes them, or the same fraction of
//                   each (rounded down) when they would overflow w_max (an unmarked one has none:
//                   most grains, far from any water, skip their neighbours);
//  uStage 3 settle: each giver recomputes what each receiver took and loses exactly that;
//  uStage 4 keep:   (absorb) fluid left without water is marked for removal by compact.
// No atomics: every sum is a gather in neighbour order, so results are exact and repeatable.
#include "grid.glsl"
#include "units.glsl"
#include "dem.glsl"
#include "common.glsl"

layout(std430, binding = SW_BIND_POS) readonly buffer Pos { vec4 pos[]; };
layout(std430, binding = SW_BIND_VEL) buffer Vel { vec4 vel[]; };
layout(std430, binding = SW_BIND_WATER) buffer Water { uint water[]; };
layout(std430, binding = SW_BIND_INFO) readonly buffer Info { uvec2 info[]; };
layout(std430, binding = SW_BIND_ROLE) buffer Role { uint role[]; };
layout(std430, binding = SW_BIND_OFFER) buffer Offer { uvec4 offer[]; };      // count, first, share, rest
layout(std430, binding = SW_BIND_OFFERED) buffer Offered { uvec4 offered[]; };  // total lo, hi, room, marked
layout(std430, binding = SW_BIND_KEEP_T) writeonly buffer Keep { uint keep[]; };

#include "neighbours.glsl"

uniform uint uMode;   // 0 absorb, 1 spread
uniform uint uStage;

uint gI, gStage, gCount, gFirst;
uvec2 gSum;

// A transfer pair is one both sides see: next to a crowded cell (a partial list) a particle may
// list a neighbour that does not list it, and water offered along such a pair would be given and
// never taken. Particles of partial lists exchange no water until the crowd clears (the cpu's
// transfer.cpp does the same).
bool isPair(uint i, uint j, float r2) {
  if (listPartial(i) || listPartial(j)) return false;
  if (uMode == 0u) return r2 < C.h2;
  float contact = pos[i].w + pos[j].w;
  return r2 < contact * contact;
}

uint offerTo(uint giver, uint receiver) {
  uvec4 o = offer[giver];
  return offerTo(o.z, o.w, o.y, receiver);
}

uint taken(uint amount, uint receiver) {
  uvec4 t = offered[receiver];
  return takenShare(amount, t.xy, t.z);
}

void visit(uint j, vec3 d, float r2) {
  if (gStage == 1u) {  // count: giver gI, receivers j
    if (role[j] != SW_ROLE_RECEIVER || !isPair(gI, j, r2)) return;
    if (gCount++ == 0u) gFirst = j;
    offered[j].w = 1u;
  } else if (gStage == 2u || gStage == 5u) {  // gather: receiver gI, givers j (5: what is taken)
    if (role[j] == SW_ROLE_GIVER && offer[j].x != 0u && isPair(j, gI, r2)) {
      uint amount = offerTo(j, gI);
      gSum = add64(gSum, u64(gStage == 2u ? amount : taken(amount, gI)));
    }
  } else {  // settle: giver gI, receivers j
    if (role[j] == SW_ROLE_RECEIVER && isPair(gI, j, r2)) gSum = add64(gSum, u64(taken(offerTo(gI, j), j)));
  }
}

void setWater(uint i, uint units) {
  water[i] = units;
  vel[i].w = fromWaterUnits(units);
}

void main() {
  uint i = globalIndex();
  if (i >= uCount) return;
  uint th = toWaterUnits(C.w_threshold);
  uint phase = info[i].x;
  gI = i;
  gStage = uStage;
  if (uStage == 0u) {
    role[i] = waterRole(uMode == 1u, phase, water[i], th);
    offer[i] = uvec4(0u);
    offered[i] = uvec4(0u);
  } else if (uStage == 1u) {
    if (role[i] != SW_ROLE_GIVER) return;
    gCount = 0u;
    gFirst = 0u;
    forNeighbours(i, pos[i].xyz);
    if (gCount == 0u) return;
    uint w = water[i];
    uint give = uMode == 0u ? w : spreadGive(w, th, spreadRate());
    give = min(w, give);
    offer[i] = uvec4(gCount, gFirst, offerShare(give, gCount), offerRest(give, gCount));
  } else if (uStage == 2u) {
    if (role[i] != SW_ROLE_RECEIVER || offered[i].w == 0u) return;
    uint maxUnits = toWaterUnits(C.w_max);
    gSum = uvec2(0u);
    forNeighbours(i, pos[i].xyz);
    uvec2 total = gSum;
    uint room = waterRoom(water[i], maxUnits);
    offered[i] = uvec4(total, room, 0u);
    if (total == uvec2(0u)) return;
    uvec2 gain = total;
    if (!le64(total, u64(room))) {
      // Every taken() of this receiver reads offered[i], written just above by this invocation.
      gStage = 5u;
      gSum = uvec2(0u);
      forNeighbours(i, pos[i].xyz);
      gain = gSum;
    }
    setWater(i, water[i] + low32(gain));
  } else if (uStage == 3u) {
    if (role[i] != SW_ROLE_GIVER || offer[i].x == 0u) return;
    gSum = uvec2(0u);
    forNeighbours(i, pos[i].xyz);
    setWater(i, water[i] - low32(gSum));
  } else {
    keep[i] = (phase == SW_PHASE_FLUID && water[i] == 0u) ? 0u : 1u;
  }
}
