// Every particle within the cell size of particle i, in grid order: from its neighbour list, or by
// scanning the 27 cells when the list overflowed; the same particles in the same order either way
// (forNeighbours / scanCells in the cpu backend's neighbours.h). Of a crowded cell only its first
// SW_MAX_PER_CELL particles are seen, as on the cpu. Calls visit(j, d = x_i - x_j, |d|^2), which the
// including shader defines. Needs positions at SW_BIND_POS, lists at SW_BIND_NBR and the cell
// starts at SW_BIND_CELL_START.
layout(std430, binding = SW_BIND_NBR) readonly buffer Neighbours { uint nbr[]; };
layout(std430, binding = SW_BIND_CELL_START) readonly buffer CellStart { uint cellStart[]; };

void visit(uint j, vec3 d, float r2);

// True when particle i's list may lack some of its neighbours (it met a crowded cell), so that a
// pair it holds may not be in the other's list.
bool listPartial(uint i) { return (nbr[i * uint(SW_NBR_STRIDE)] & SW_LIST_PARTIAL) != 0u; }

void forNeighbours(uint i, vec3 xi) {
  uint base = i * uint(SW_NBR_STRIDE);
  uint count = nbr[base] & ~SW_LIST_PARTIAL;
  if (count <= uint(SW_MAX_LISTED)) {
    for (uint k = 0u; k < count; ++k) {
      uint j = nbr[base + 1u + k];
      vec3 d = xi - pos[j].xyz;
      visit(j, d, dot(d, d));
    }
    return;
  }
  uvec3 c = cellOf(xi);
  float reach2 = C.cellSize * C.cellSize;
  int x0 = max(int(c.x) - 1, 0), x1 = min(int(c.x) + 1, int(C.gridDims.x) - 1);
  for (int z = max(int(c.z) - 1, 0); z <= min(int(c.z) + 1, int(C.gridDims.z) - 1); ++z)
    for (int y = max(int(c.y) - 1, 0); y <= min(int(c.y) + 1, int(C.gridDims.y) - 1); ++y) {
      uint row = C.gridDims.x * (uint(y) + C.gridDims.y * uint(z));
      for (int x = x0; x <= x1; ++x) {
        uint b = cellStart[row + uint(x)], e = min(cellStart[row + uint(x) + 1u], b + SW_MAX_PER_CELL);
        for (uint j = b; j < e; ++j) {
          vec3 d = xi - pos[j].xyz;
          float r2 = dot(d, d);
          if (r2 >= reach2 || j == i) continue;
          visit(j, d, r2);
        }
      }
    }
}
