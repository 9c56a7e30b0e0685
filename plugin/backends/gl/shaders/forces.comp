// Pass forces for fluid particles (SPH, paper eqs. 2-3, and the grains' push, eqs. 9-10) and for
// grains of the paper's model (eqs. 5, 11-13); grains of the static model are forces_static.comp.
// Mirrors CpuBackend::forces.
#include "common.glsl"

layout(std430, binding = SW_BIND_POS) readonly buffer Pos { vec4 pos[]; };
layout(std430, binding = SW_BIND_VEL) readonly buffer Vel { vec4 vel[]; };
layout(std430, binding = SW_BIND_INFO) readonly buffer Info { uvec2 info[]; };
layout(std430, binding = SW_BIND_ACC) writeonly buffer Acc { vec4 acc[]; };
layout(std430, binding = SW_BIND_DENSITY) readonly buffer Density { vec2 densityPressure[]; };

#include "neighbours.glsl"
#include "walls.glsl"
#include "coupling.glsl"

// Friction of eq. 12, regularised (friction() in cpu_backend.cpp).
vec3 friction(float magnitude, vec3 vt, float reducedMass) {
  if (magnitude <= 0.0) return vec3(0.0);
  float vReg = max(C.v_t_reg, magnitude * C.dt / reducedMass);
  return (-magnitude / max(length(vt), vReg)) * vt;
}

// grainPairForce: force on grain i from grain j; d = x_i - x_j, vrel = v_i - v_j.
vec3 grainPairForce(vec3 d, float r, vec3 vrel, float wi, float wj, float contact, bool iFirst) {
  vec3 n = r > 1e-9 * C.h ? d / r : (iFirst ? vec3(0.0, 1.0, 0.0) : vec3(0.0, -1.0, 0.0));
  float wetFactor = 1.0 + (wi + wj);
  float vnm = dot(vrel, n);
  vec3 vn = vnm * n;
  vec3 vt = vrel - vn;
  vec3 f = (C.k_s * (contact - r)) * n - (C.k_d * wetFactor) * vn;
  f += friction(C.k_t * wetFactor, vt, 0.5 * C.grainMass);
  if (wi > 0.0 && wj > 0.0 && dot(vrel, d) > 0.0) {
    float strength = C.k_bridge * max(0.0, C.w_f - 0.5 * (wi + wj));
    f -= strength * vrel;
  }
  return f;
}

vec3 grainWallForce(float dist, vec3 n, vec3 vrel, float ri, float wi) {
  float wetFactor = 1.0 + wi;
  float vnm = dot(vrel, n);
  vec3 vn = vnm * n;
  vec3 vt = vrel - vn;
  vec3 f = (C.k_s * (ri - dist)) * n - (C.k_d * wetFactor) * vn;
  f += friction(C.k_t * wetFactor, vt, C.grainMass);
  return f;
}

// Per-invocation state for visit().
uint gI;
bool gFluid;
vec3 gV, gF;
float gRho, gP, gVol, gW, gR;
uint gId;

void visit(uint j, vec3 d, float r2) {
  vec3 vj = vel[j].xyz;
  uint phaseJ = info[j].x;
  if (gFluid) {
    float r = sqrt(r2);
    if (phaseJ == PHASE_FLUID) {
      vec2 dp = densityPressure[j];
      float rr = gRho * dp.x;
      float m2 = C.fluidMass * C.fluidMass;
      float pressureCoef = -m2 * (gP + dp.y) / (2.0 * rr);
      gF += (pressureCoef * spikyGradScale(r)) * d;
      gF += (C.mu * m2 / rr * viscLaplacian(r)) * (vj - gV);
    } else {
      gF += couplingOnFluid(d, r, gV, vj, gP, gVol);
    }
  } else if (phaseJ == PHASE_SAND) {
    float contact = gR + pos[j].w;
    if (r2 < contact * contact)
      gF += grainPairForce(d, sqrt(r2), gV - vj, gW, vel[j].w, contact, gId < info[j].y);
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
  if (phase != PHASE_FLUID && C.model == MODEL_STATIC) return;
  vec4 xi = pos[i];
  vec4 vi = vel[i];
  gI = i;
  gFluid = phase == PHASE_FLUID;
  gV = vi.xyz;
  gF = vec3(0.0);
  gId = info[i].y;
  if (gFluid) {
    vec2 dp = densityPressure[i];
    gRho = dp.x;
    gP = dp.y;
    gVol = C.fluidMass / gRho;
    forNeighbours(i, xi.xyz);
    acc[i] = vec4(gF / C.fluidMass + C.gravity.xyz, 0.0);
    return;
  }
  gW = vi.w;
  gR = xi.w;
  forNeighbours(i, xi.xyz);
  uint walls = wallCount();
  for (uint w = 0u; w < walls; ++w) {
    float dist;
    vec3 n, vs;
    wallContact(w, xi.xyz, dist, n, vs);
    if (dist < gR) gF += grainWallForce(dist, n, gV - vs, gR, gW);
  }
  acc[i] = vec4(gF / C.grainMass + C.gravity.xyz, 0.0);
}
