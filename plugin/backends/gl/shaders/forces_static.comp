// Pass forces for grains of the static model (the cpu backend's forces_static.cpp): the model's
// contact law (model/static_contact.glsl) for every touching grain and wall, liquid bridges across
// small gaps, the fluid's push; and the contact history. A grain reads its springs of the last
// substep from the history slots and writes the ones it keeps to the current slots, in the order
// it meets its contacts.
#include "types.glsl"
#include "grid.glsl"
#include "units.glsl"
#include "sph.glsl"
#include "dem.glsl"
#include "static_contact.glsl"
#include "walls.glsl"
#include "integrate.glsl"
#include "common.glsl"

layout(std430, binding = SW_BIND_POS) readonly buffer Pos { vec4 pos[]; };
layout(std430, binding = SW_BIND_VEL) readonly buffer Vel { vec4 vel[]; };
layout(std430, binding = SW_BIND_OMEGA) readonly buffer Omega { vec4 omega[]; };
layout(std430, binding = SW_BIND_INFO) readonly buffer Info { uvec2 info[]; };
layout(std430, binding = SW_BIND_ACC) writeonly buffer Acc { vec4 acc[]; };
layout(std430, binding = SW_BIND_SPIN_ACC) writeonly buffer SpinAcc { vec4 spinAcc[]; };
layout(std430, binding = SW_BIND_DENSITY) readonly buffer Density { vec2 densityPressure[]; };
layout(std430, binding = SW_BIND_FLAGS) buffer Flags { uint flags[]; };
layout(std430, binding = SW_BIND_HIST_XI) readonly buffer HistXi { uvec4 histXi[]; };
layout(std430, binding = SW_BIND_HIST_ROLL) readonly buffer HistRoll { vec4 histRoll[]; };
layout(std430, binding = SW_BIND_CUR_XI) writeonly buffer CurXi { uvec4 curXi[]; };
layout(std430, binding = SW_BIND_CUR_ROLL) writeonly buffer CurRoll { vec4 curRoll[]; };

#include "neighbours.glsl"
#include "wall_list.glsl"
#include "collider_load.glsl"

// This grain.
uint gI, gSlots, gOldCount, gKept;
bool gOverflow;
vec3 gX, gV, gW3, gF, gTorque;
float gWet, gR, gInertia;

// One contact: the springs it had (the history slots; slots hold the spring's float bits in xyz
// and the partner key in w), the law, and the springs it keeps (the current slots).
void contact(uint key, vec3 n, float overlap, vec3 vj, vec3 wj, float rj, float wetSum, float meanWet, float cohesion,
             float reducedInertia, inout vec3 f, inout vec3 torque) {
  vec3 spring = vec3(0.0f), roll = vec3(0.0f);
  for (uint k = 0u; k < gOldCount; ++k) {
    uvec4 s = histXi[gSlots + k];
    if (s.w == key) {
      spring = uintBitsToFloat(s.xyz);
      roll = histRoll[gSlots + k].xyz;
      break;
    }
  }
  staticContact(n, overlap, gV, gW3, gR, vj, wj, rj, wetSum, meanWet, cohesion, reducedInertia, spring, roll, f,
                torque);
  if (gKept == C.maxContacts) {
    gOverflow = true;
    return;
  }
  curXi[gSlots + gKept] = uvec4(floatBitsToUint(spring), key);
  curRoll[gSlots + gKept] = vec4(roll, 0.0f);
  ++gKept;
}

void visit(uint j, vec3 d, float r2) {
  vec4 vj = vel[j];
  uvec2 infoJ = info[j];
  if (infoJ.x == SW_PHASE_FLUID) {
    if (r2 < C.h2) {
      float r = sqrt(r2);
      vec2 dp = densityPressure[j];
      gF -= couplingOnFluid(-d, r, vj.xyz, gV, dp.y, C.fluidMass / dp.x);
    }
    return;
  }
  float rj = pos[j].w, touch = gR + rj;
  float wj = vj.w;
  float reach = touch + C.d_rupture;
  if (!(r2 < reach * reach)) return;
  float r = sqrt(r2);
  vec3 n = contactNormal(d, r, info[gI].y, infoJ.y);
  float strength = cohesionStrength(gWet, wj);
  if (r < touch) {
    contact(infoJ.y, n, touch - r, vj.xyz, omega[j].xyz, rj, gWet + wj, 0.5f * (gWet + wj), strength, 0.5f * gInertia,
            gF, gTorque);
  } else if (strength > 0.0f && C.d_rupture > 0.0f) {  // a liquid bridge across the gap
    gF -= bridgePull(strength, r, touch, n);
  }
}

void main() {
  uint i = globalIndex();
  if (i >= uCount || info[i].x != SW_PHASE_SAND) return;
  vec4 xi = pos[i];
  vec4 vi = vel[i];
  gI = i;
  gX = xi.xyz;
  gR = xi.w;
  gV = vi.xyz;
  gWet = vi.w;
  gW3 = omega[i].xyz;
  gInertia = grainInertia();
  gSlots = i * C.maxContacts;
  gOldCount = 0u;
  while (gOldCount < C.maxContacts && histXi[gSlots + gOldCount].w != SW_NO_CONTACT) ++gOldCount;
  gKept = 0u;
  gOverflow = false;
  gF = vec3(0.0f);
  gTorque = vec3(0.0f);
  forNeighbours(i, gX);
  uint walls = wallCount();
  for (uint w = 0u; w < walls; ++w) {
    WallContact s = wallAt(w, gX);
    if (!(s.distance < gR)) continue;
    if (w < SW_DOMAIN_WALLS) {
      contact(SW_WALL_KEY + w, s.normal, gR - s.distance, s.velocity, vec3(0.0f), 0.0f, gWet, gWet, 0.0f, gInertia, gF,
              gTorque);
      continue;
    }
    // A collider: its force and torque apart first, for the collider's load.
    vec3 fw = vec3(0.0f), tw = vec3(0.0f);
    contact(SW_WALL_KEY + w, s.normal, gR - s.distance, s.velocity, vec3(0.0f), 0.0f, gWet, gWet, 0.0f, gInertia, fw,
            tw);
    gF += fw;
    gTorque += tw;
    addLoad(w - SW_DOMAIN_WALLS, gX, fw, tw);
  }
  for (uint k = gKept; k < C.maxContacts; ++k) curXi[gSlots + k] = uvec4(0u, 0u, 0u, SW_NO_CONTACT);
  if (gOverflow) atomicOr(flags[0], SW_FLAG_CONTACT_CAPACITY);
  acc[i] = vec4(grainAcceleration(gF), 0.0f);
  spinAcc[i] = vec4(gTorque / gInertia, 0.0f);
}
