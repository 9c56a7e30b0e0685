// Grains: the radius wetness gives them, the contact normal, and the paper's DEM (sections 3.2 and
// 4.4, eqs. 5 and 11-13) for SW_MODEL_PAPER. Needs the substep's constants C.

// A grain's radius at wetness w (eq. 8): the pores fill and the grain shrinks.
float grainRadius(float w) { return C.R - C.k_r * w; }

// What the stats count a grain of wetness w as: dry (0), wet up to w_threshold (1), overwet (2).
#define SW_GRAIN_DRY 0u
#define SW_GRAIN_WET 1u
#define SW_GRAIN_OVERWET 2u
uint grainState(float w) { return w <= 0.0f ? SW_GRAIN_DRY : (w <= C.w_threshold ? SW_GRAIN_WET : SW_GRAIN_OVERWET); }

// The share of its excess water an overwet grain passes on in one substep, k_p dt (eq. 14), at most all.
double spreadRate() { return min(double(1), double(C.k_p) * double(C.dt)); }

// The unit normal from grain j to grain i (ids idI, idJ), d = x_i - x_j at distance r. Two grains
// at one point have no direction between them: they part along coincidentDirection.
vec3 contactNormal(vec3 d, float r, uint idI, uint idJ) {
  return r > 1e-9f * C.h ? d / r : coincidentDirection(idI, idJ);
}

// Friction of eq. 12, -F v_t / |v_t|, regularised: below the speed vReg it is linear in v_t, and
// vReg is raised so that one substep's friction impulse can at most stop the sliding (never
// reverse it), which keeps resting contacts from chattering.
vec3 friction(float magnitude, vec3 vt, float reducedMass) {
  if (magnitude <= 0.0f) return vec3(0.0f);
  float vReg = max(C.v_t_reg, magnitude * C.dt / reducedMass);
  return (-magnitude / max(length(vt), vReg)) * vt;
}

// Force on grain i from grain j (eqs. 5, 11, 12, 13). d = x_i - x_j, vrel = v_i - v_j, contact =
// r_i + r_j, ids idI, idJ. Written so that swapping i and j gives exactly the negated force.
vec3 grainPairForce(vec3 d, float r, vec3 vrel, float wi, float wj, float contact, uint idI, uint idJ) {
  vec3 n = contactNormal(d, r, idI, idJ);
  float wetFactor = 1.0f + (wi + wj);
  float vnm = dot(vrel, n);
  vec3 vn = vnm * n;
  vec3 vt = vrel - vn;
  vec3 f = (C.k_s * (contact - r)) * n - (C.k_d * wetFactor) * vn;
  f += friction(C.k_t * wetFactor, vt, 0.5f * C.grainMass);
  // Liquid bridge: two wet grains moving apart, (v_j - v_i).(x_j - x_i) > 0.
  if (wi > 0.0f && wj > 0.0f && dot(vrel, d) > 0.0f) {
    float strength = C.k_bridge * max(0.0f, C.w_f - 0.5f * (wi + wj));
    f -= strength * vrel;
  }
  return f;
}

// Contact of a grain with a wall at distance dist, normal n: the same spring, damper and friction
// with an immovable dry partner. vrel = v_i - v_wall.
vec3 grainWallForce(float dist, vec3 n, vec3 vrel, float ri, float wi) {
  float wetFactor = 1.0f + wi;
  float vnm = dot(vrel, n);
  vec3 vn = vnm * n;
  vec3 vt = vrel - vn;
  vec3 f = (C.k_s * (ri - dist)) * n - (C.k_d * wetFactor) * vn;
  f += friction(C.k_t * wetFactor, vt, C.grainMass);
  return f;
}
