// Water in integer units (SW_WATER_UNITS per unit of wetness), so that every transfer conserves it
// exactly, and the unsigned 64-bit arithmetic of the transfer's shares. Needs no constants of the
// substep; shared by the cpu backend, the core and the shaders. GLSL 4.3 has no 64-bit integers, so
// u64v is uvec2 (lo, hi) there with the arithmetic written out; in C++ it is uint64_t.

// The float wetness mirror of an amount of water: exact in double, one rounding to float.
float fromWaterUnits(uint units) { return float(double(units) * (double(1) / double(SW_WATER_UNITS))); }
// Wetness (>= 0) to water units, rounded to nearest.
uint toWaterUnits(float w) { return uint(floor(double(w) * double(SW_WATER_UNITS) + double(0.5f))); }

#ifdef __cplusplus
using u64v = uint64_t;
inline u64v u64(uint v) { return v; }
inline u64v add64(u64v a, u64v b) { return a + b; }
inline bool le64(u64v a, u64v b) { return a <= b; }
inline u64v mul32(uint a, uint b) { return u64v(a) * b; }
inline uint low32(u64v a) { return uint(a); }
inline uint high32(u64v a) { return uint(a >> 32); }
// floor(n / d) for d > 0 where the quotient is known to fit in 32 bits.
inline uint div64(u64v n, u64v d) { return uint(n / d); }
#else
#define u64v uvec2
uvec2 u64(uint v) { return uvec2(v, 0u); }
uvec2 add64(uvec2 a, uvec2 b) {
  uint carry;
  uint lo = uaddCarry(a.x, b.x, carry);
  return uvec2(lo, a.y + b.y + carry);
}
uvec2 sub64(uvec2 a, uvec2 b) {
  uint borrow;
  uint lo = usubBorrow(a.x, b.x, borrow);
  return uvec2(lo, a.y - b.y - borrow);
}
bool le64(uvec2 a, uvec2 b) { return a.y < b.y || (a.y == b.y && a.x <= b.x); }
uvec2 mul32(uint a, uint b) {
  uvec2 r;
  umulExtended(a, b, r.y, r.x);
  return r;
}
uint low32(uvec2 a) { return a.x; }
uint high32(uvec2 a) { return a.y; }
// floor(n / d) for d > 0 where the quotient is known to fit in 32 bits (restoring division).
uint div64(uvec2 n, uvec2 d) {
  uint q = 0u;
  for (int bit = 31; bit >= 0; --bit) {
    // d << bit, or skip if it overflows 64 bits (then it exceeds n).
    uint b = uint(bit);
    uvec2 s;
    if (b == 0u) {
      s = d;
    } else {
      if ((d.y >> (32u - b)) != 0u) continue;
      s = uvec2(d.x << b, (d.y << b) | (d.x >> (32u - b)));
    }
    if (le64(s, n)) {
      n = sub64(n, s);
      q |= 1u << b;
    }
  }
  return q;
}
#endif

// True when every component is a finite number (false for NaN and infinities: NaN fails every
// comparison).
bool isFinite3(vec3 v) {
  return abs(v.x) <= 3.4028234e38f && abs(v.y) <= 3.4028234e38f && abs(v.z) <= 3.4028234e38f;
}

// ---- collider loads: what the particles put on each collider (force and torque), summed over a
// step in signed 64-bit fixed point, SW_LOAD_UNITS to the newton (newton metre), so that the sum is
// the same whatever the order of the adds (the gpu's atomics, the cpu's threads). A value becomes
// floor(value * SW_LOAD_UNITS), its size clamped to 1e11 (NaN counts 0), as a two's complement u64v.
double loadScaled(float value) {
  float v = abs(value) <= 1.0e11f ? value : (value > 0.0f ? 1.0e11f : (value < 0.0f ? -1.0e11f : 0.0f));
  return floor(double(v) * double(SW_LOAD_UNITS));
}
#ifdef __cplusplus
inline u64v loadUnits(float value) { return u64v(int64_t(loadScaled(value))); }
#else
uvec2 loadUnits(float value) {
  double s = loadScaled(value);
  double hi = floor(s / 4294967296.0lf);
  return uvec2(uint(s - hi * 4294967296.0lf), uint(int(hi)));
}
#endif

// ---- the transfer's shares (paper section 5), the same integers on every backend

// Roles: a receiver is a grain below the threshold; a giver is, when absorbing, fluid that still
// carries water, and when spreading, a grain above the threshold.
#define SW_ROLE_NONE 0u
#define SW_ROLE_RECEIVER 1u
#define SW_ROLE_GIVER 2u
uint waterRole(bool spreading, uint phase, uint water, uint thresholdUnits) {
  if (phase == uint(SW_PHASE_SAND) && water < thresholdUnits) return SW_ROLE_RECEIVER;
  bool gives = spreading ? (phase == uint(SW_PHASE_SAND) && water > thresholdUnits)
                         : (phase == uint(SW_PHASE_FLUID) && water > 0u);
  return gives ? SW_ROLE_GIVER : SW_ROLE_NONE;
}

// What an overwet grain gives in one substep, k_p (w - w_threshold) dt of its excess (eq. 14); an
// excess too small to split (under one unit after the rate) is given whole, so none stays stuck.
uint spreadGive(uint water, uint thresholdUnits, double rate) {
  uint excess = water - thresholdUnits;
  uint part = uint(rate * double(excess));
  return part != 0u ? part : excess;
}

// A giver splits what it gives evenly among its `count` receivers; the remainder goes to the first.
uint offerShare(uint give, uint count) { return give / count; }
uint offerRest(uint give, uint count) { return give - (give / count) * count; }
uint offerTo(uint share, uint rest, uint firstReceiver, uint receiver) {
  return share + (firstReceiver == receiver ? rest : 0u);
}

// Room left in a receiver below the most water a grain holds.
uint waterRoom(uint water, uint maxUnits) { return maxUnits - min(maxUnits, water); }

// What a receiver takes of one offer: all of it if every offer fits in its room, else the same
// fraction room / total of every offer, rounded down (so it never overfills).
uint takenShare(uint amount, u64v total, uint room) {
  return le64(total, u64(room)) ? amount : div64(mul32(amount, room), total);
}
