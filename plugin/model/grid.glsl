// The grid that finds neighbours: cells of cellSize over the domain, numbered x fastest; and the
// direction between two particles at one point, which no cell or position gives.

// The cell of coordinate x along an axis that starts at lo and has n cells; outside the domain a
// particle is in the nearest cell, and NaN lands in cell 0.
uint axisCell(float x, float lo, float cellSize, uint n) {
  float f = (x - lo) / cellSize;
  f = f > 0.0f ? f : 0.0f;
  f = f < float(n - 1u) ? f : float(n - 1u);
  return uint(f);
}
uint cellIndex(uint cx, uint cy, uint cz, uint nx, uint ny) { return cx + nx * (cy + ny * cz); }

// The direction from particle j to particle i for two particles at one point, where their
// positions give none: a unit vector from a hash of the pair's ids (the lower id first), turned
// round for the particle with the higher id, so the pair's forces stay equal and opposite and
// every pair of a heap added at one point parts along its own direction. Integer arithmetic, then
// a vector of three half-integers normalised: the same on both backends to rounding.
vec3 coincidentDirection(uint idI, uint idJ) {
  uint lo = min(idI, idJ), hi = max(idI, idJ);
  uint k = (lo * 0x9E3779B1u) ^ ((hi + 0x7F4A7C15u) * 0x85EBCA77u);
  k = k ^ (k >> 15u);
  k = k * 0x2C1B3C6Du;
  k = k ^ (k >> 12u);
  k = k * 0x297A2D39u;
  k = k ^ (k >> 15u);
  vec3 dir = vec3(float(k & 1023u), float((k >> 10u) & 1023u), float((k >> 20u) & 1023u)) - vec3(511.5f);
  dir = dir / length(dir);
  return idI < idJ ? dir : -dir;
}
