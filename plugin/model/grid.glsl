// The grid that finds neighbours: cells of cellSize over the domain, numbered x fastest.

// The cell of coordinate x along an axis that starts at lo and has n cells; outside the domain a
// particle is in the nearest cell, and NaN lands in cell 0.
uint axisCell(float x, float lo, float cellSize, uint n) {
  float f = (x - lo) / cellSize;
  f = f > 0.0f ? f : 0.0f;
  f = f < float(n - 1u) ? f : float(n - 1u);
  return uint(f);
}
uint cellIndex(uint cx, uint cy, uint cz, uint nx, uint ny) { return cx + nx * (cy + ny * cz); }
