// Pass forces for grains of the static model (CpuBackend::grainForcesStatic): Cundall-Strack
// tangential springs and rolling springs kept per contact, capillary cohesion and liquid bridges
// across small gaps, lubrication of overwet contacts, the fluid's push, and the walls. A grain
// reads its springs of the last substep from the history slots and writes the ones it keeps to the
// current slots, in the order it meets its contacts.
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
#include "walls.glsl"
#include "coupling.glsl"

// This grain.
uint gI, gSlots, gOldCount, gKept;
bool gOverflow;
vec3 gX, gV, gW3, gF, gTorque;
float gWet, gR, gInertia;

void history(uint key, out vec3 spring, out vec3 roll) {
  for (uint k = 0u; k < gOldCount; ++k) {
    uvec4 s = histXi[gSlots + k];
    if (s.w == key) {
      spring = uintBitsToFloat(s.xyz);
      roll = histRoll[gSlots + k].xyz;
      return;
    }
  }
  spring = vec3(0.0);
  roll = vec3(0.0);
}

void remember(uint key, vec3 spring, vec3 roll) {
  if (gKept == C.maxContacts) {
    gOverflow = true;
    return;
  }
  curXi[gSlots + gKept] = uvec4(floatBitsToUint(spring), key);
  curRoll[gSlots + gKept] = vec4(roll, 0.0);
  ++gKept;
}

// Turns a spring from the last substep onto the current contact plane, keeping its length.
vec3 ontoPlane(vec3 v, vec3 n) {
  float len = length(v);
  v -= dot(v, n) * n;
  float projected = length(v);
  if (projected > 0.0) v *= len / projected;
  return v;
}

// One contact: n from the partner to this grain, overlap > 0, the partner's velocity, spin and
// radius (rj = 0 for a wall), the cohesion force already chosen. Slots hold the spring's float
// bits in xyz and the partner key in w.
void contact(uint key, vec3 n, float overlap, vec3 vj, vec3 wj, float rj, float wetSum, float meanWet, float cohesion,
             float reducedInertia) {
  float overwetSpan = max(1e-6, C.w_max - C.w_threshold);
  float wetFactor = 1.0 + wetSum;
  float slick = 1.0 - C.lubrication * clamp((meanWet - C.w_threshold) / overwetSpan, 0.0, 1.0);
  vec3 vrel = gV - vj;
  float vnm = dot(vrel, n);
  float normal = C.k_s * overlap - C.k_d * wetFactor * vnm;
  vec3 force = (normal - cohesion) * n;
  vec3 vc = vrel - cross(gR * gW3 + rj * wj, n);
  vec3 vt = vc - dot(vc, n) * n;
  vec3 spring, roll;
  history(key, spring, roll);
  spring = ontoPlane(spring, n) + vt * C.dt;
  vec3 ft = -C.k_st * spring - (C.k_d * wetFactor) * vt;
  float limit = C.mu_s * slick * (max(0.0, normal) + cohesion);
  float ftn = length(ft);
  if (ftn > limit) {
    ft *= limit / ftn;
    spring = C.k_st > 0.0 ? -ft / C.k_st : vec3(0.0);
  }
  force += ft;
  gTorque += cross(-gR * n, ft);
  if (C.mu_r > 0.0) {
    float rEff = rj > 0.0 ? gR * rj / (gR + rj) : gR;
    vec3 spin = gW3 - wj;
    spin -= dot(spin, n) * n;
    roll = ontoPlane(roll, n) + spin * C.dt;
    float kRoll = 2.25 * C.k_s * C.mu_r * C.mu_r * rEff * rEff;
    float damping = 2.0 * 0.3 * sqrt(reducedInertia * kRoll);
    vec3 moment = -kRoll * roll - damping * spin;
    float cap = C.mu_r * slick * rEff * (max(0.0, normal) + cohesion);
    float mn = length(moment);
    if (mn > cap) {
      moment *= cap / mn;
      roll = -moment / kRoll;
    }
    gTorque += moment;
  } else {
    roll = vec3(0.0);
  }
  remember(key, spring, roll);
  gF += force;
}

// Capillary cohesion: strongest at mean wetness w_c, none for dry pairs or at w_f and above.
float cohesionStrength(float wj) {
  if (!(gWet > 0.0 && wj > 0.0) || C.k_c <= 0.0) return 0.0;
  float mean = 0.5 * (gWet + wj);
  if (mean >= C.w_f) return 0.0;
  float rise = min(1.0, mean / C.w_c);
  float fall = mean <= C.w_c ? 1.0 : (C.w_f - mean) / (C.w_f - C.w_c);
  return C.k_c * rise * fall;
}

void visit(uint j, vec3 d, float r2) {
  vec4 vj = vel[j];
  uvec2 infoJ = info[j];
  if (infoJ.x == PHASE_FLUID) {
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
  vec3 n = r > 1e-9 * C.h ? d / r : (info[gI].y < infoJ.y ? vec3(0.0, 1.0, 0.0) : vec3(0.0, -1.0, 0.0));
  float strength = cohesionStrength(wj);
  if (r < touch) {
    contact(infoJ.y, n, touch - r, vj.xyz, omega[j].xyz, rj, gWet + wj, 0.5 * (gWet + wj), strength, 0.5 * gInertia);
  } else if (strength > 0.0 && C.d_rupture > 0.0) {
    gF -= (strength * (1.0 - (r - touch) / C.d_rupture)) * n;
  }
}

void main() {
  uint i = globalIndex();
  if (i >= uCount || info[i].x != PHASE_SAND) return;
  vec4 xi = pos[i];
  vec4 vi = vel[i];
  gI = i;
  gX = xi.xyz;
  gR = xi.w;
  gV = vi.xyz;
  gWet = vi.w;
  gW3 = omega[i].xyz;
  gInertia = 0.4 * C.grainMass * C.R * C.R;
  gSlots = i * C.maxContacts;
  gOldCount = 0u;
  while (gOldCount < C.maxContacts && histXi[gSlots + gOldCount].w != SW_NO_CONTACT) ++gOldCount;
  gKept = 0u;
  gOverflow = false;
  gF = vec3(0.0);
  gTorque = vec3(0.0);
  forNeighbours(i, gX);
  uint walls = wallCount();
  for (uint w = 0u; w < walls; ++w) {
    float dist;
    vec3 n, vs;
    wallContact(w, gX, dist, n, vs);
    if (dist < gR) contact(SW_WALL_KEY + w, n, gR - dist, vs, vec3(0.0), 0.0, gWet, gWet, 0.0, gInertia);
  }
  for (uint k = gKept; k < C.maxContacts; ++k) curXi[gSlots + k] = uvec4(0u, 0u, 0u, SW_NO_CONTACT);
  if (gOverflow) atomicOr(flags[0], 8u);  // SW_FLAG_CONTACT_CAPACITY
  acc[i] = vec4(gF / C.grainMass + C.gravity.xyz, 0.0);
  spinAcc[i] = vec4(gTorque / gInertia, 0.0);
}
