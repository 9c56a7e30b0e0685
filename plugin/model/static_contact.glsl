// The static model's contact law (SW_MODEL_STATIC, SPEC section 2): Cundall-Strack tangential
// springs and rolling springs kept per contact, capillary cohesion and liquid bridges across small
// gaps, lubrication of overwet contacts. The springs' storage (history slots) is the backends';
// these are the formulas. Needs the substep's constants C.

// Turns a spring from the last substep onto the current contact plane, keeping its length.
vec3 ontoPlane(vec3 v, vec3 n) {
  float len = length(v);
  v -= dot(v, n) * n;
  float projected = length(v);
  if (projected > 0.0f) v *= len / projected;
  return v;
}

// Capillary cohesion between grains of wetness wi and wj: strongest at mean wetness w_c, none for
// dry pairs or at w_f and above.
float cohesionStrength(float wi, float wj) {
  if (!(wi > 0.0f && wj > 0.0f) || C.k_c <= 0.0f) return 0.0f;
  float mean = 0.5f * (wi + wj);
  if (mean >= C.w_f) return 0.0f;
  float rise = min(1.0f, mean / C.w_c);
  float fall = mean <= C.w_c ? 1.0f : (C.w_f - mean) / (C.w_f - C.w_c);
  return C.k_c * rise * fall;
}

// The pull of a liquid bridge of cohesion `strength` across a gap: it falls linearly from contact
// (r = touch) to nothing at touch + d_rupture. n from the partner to this grain.
vec3 bridgePull(float strength, float r, float touch, vec3 n) {
  return (strength * (1.0f - (r - touch) / C.d_rupture)) * n;
}

// What one contact puts on grain i (staticContactForce): the whole force, its tangential part ft
// (whose torque on a grain of radius r is cross(-r n, ft): each side of a pair takes it with its
// own radius) and the rolling moment (zero without rolling friction).
struct ContactForce {
  vec3 force;
  vec3 ft;
  vec3 moment;
};

// One contact of grain i (velocity vi, spin wi3, radius ri): n from the partner to i, overlap > 0,
// the partner's velocity vj, spin wj and radius rj (rj = 0 for a wall), the pair's wetness sum and
// mean, the cohesion force already chosen and the reduced moment of inertia. spring and roll come
// in as the contact's springs of the last substep (zero for a new contact) and leave as this
// substep's. Swapping i and j negates the force, ft, the moment and the springs exactly (so a
// backend may evaluate a pair once and give its partner the negation).
// Overwet contacts are lubricated: friction falls by `lubrication` times how far the mean wetness
// has passed w_threshold on the way to w_max.
SW_HOT ContactForce staticContactForce(vec3 n, float overlap, vec3 vi, vec3 wi3, float ri, vec3 vj, vec3 wj, float rj,
                                float wetSum, float meanWet, float cohesion, float reducedInertia,
                                SW_INOUT(vec3) spring, SW_INOUT(vec3) roll) {
  ContactForce result;
  float overwetSpan = max(1e-6f, C.w_max - C.w_threshold);
  float wetFactor = 1.0f + wetSum;
  float slick = 1.0f - C.lubrication * clamp((meanWet - C.w_threshold) / overwetSpan, 0.0f, 1.0f);
  vec3 vrel = vi - vj;
  float vnm = dot(vrel, n);
  float normal = C.k_s * overlap - C.k_d * wetFactor * vnm;  // repulsive > 0
  vec3 force = (normal - cohesion) * n;
  // Relative velocity of the touching surface points, spin included.
  vec3 vc = vrel - cross(ri * wi3 + rj * wj, n);
  vec3 vt = vc - dot(vc, n) * n;
  spring = ontoPlane(spring, n) + vt * C.dt;
  vec3 ft = -C.k_st * spring - (C.k_d * wetFactor) * vt;
  // The limits are compared squared (a sticking contact, the common case, takes no square root).
  float limit = C.mu_s * slick * (max(0.0f, normal) + cohesion);
  float ft2 = dot(ft, ft);
  if (ft2 > limit * limit) {  // sliding: the force sits on the Coulomb limit, the spring follows it
    ft *= limit / sqrt(ft2);
    spring = C.k_st > 0.0f ? -ft / C.k_st : vec3(0.0f);
  }
  // A spring is kept no longer than the grain radius: a displacement past that is no contact's
  // (and with a tiny k_st, -ft / k_st would grow past float's range).
  float spring2 = dot(spring, spring);
  if (spring2 > C.R * C.R) spring *= C.R / sqrt(spring2);
  if (!isFinite3(spring)) spring = vec3(0.0f);  // a force past float's range: the contact starts afresh
  result.force = force + ft;
  result.ft = ft;
  result.moment = vec3(0.0f);
  // Rolling resistance (elastic-plastic spring-dashpot, Ai et al. 2011): a rolling spring on the
  // relative rolling angle, stiffness 2.25 k_s mu_r^2 r_eff^2, capped at mu_r r_eff (|F_n| + F_c).
  if (C.mu_r > 0.0f) {
    float rEff = rj > 0.0f ? ri * rj / (ri + rj) : ri;
    vec3 spin = wi3 - wj;
    spin -= dot(spin, n) * n;  // rolling only; twisting is left free
    roll = ontoPlane(roll, n) + spin * C.dt;
    float kRoll = 2.25f * C.k_s * C.mu_r * C.mu_r * rEff * rEff;
    float damping = 2.0f * 0.3f * sqrt(reducedInertia * kRoll);
    vec3 moment = -kRoll * roll - damping * spin;
    float cap = C.mu_r * slick * rEff * (max(0.0f, normal) + cohesion);
    float mn2 = dot(moment, moment);
    if (mn2 > cap * cap) {
      moment *= cap / sqrt(mn2);
      roll = kRoll > 0.0f ? -moment / kRoll : vec3(0.0f);  // kRoll underflows for a tiny mu_r
    }
    if (!isFinite3(roll)) roll = vec3(0.0f);
    result.moment = moment;
  } else {
    roll = vec3(0.0f);
  }
  return result;
}

// A contact's force and torque added to grain i's sums (radius ri, n from the partner to i; the
// sums start from zero, so adding a zero moment changes nothing).
void addContact(ContactForce k, vec3 n, float ri, SW_INOUT(vec3) f, SW_INOUT(vec3) torque) {
  torque += cross(-ri * n, k.ft);
  torque += k.moment;
  f += k.force;
}

// staticContactForce added to grain i's force f and torque.
void staticContact(vec3 n, float overlap, vec3 vi, vec3 wi3, float ri, vec3 vj, vec3 wj, float rj, float wetSum,
                   float meanWet, float cohesion, float reducedInertia, SW_INOUT(vec3) spring, SW_INOUT(vec3) roll,
                   SW_INOUT(vec3) f, SW_INOUT(vec3) torque) {
  addContact(staticContactForce(n, overlap, vi, wi3, ri, vj, wj, rj, wetSum, meanWet, cohesion, reducedInertia,
                                spring, roll),
             n, ri, f, torque);
}

// The moment of inertia of a grain: a solid sphere of the base radius.
float grainInertia() { return 0.4f * C.grainMass * C.R * C.R; }
