// Pass build_grid, part 3: neighbour lists, valid until integrate moves the particles. Each
// particle lists every other particle within the cell size in the 27 cells around it, in grid
// order (rows of x-adjacent cells are contiguous in the sorted order), as the cpu backend's neighbour_lists.cpp does.
// Of a cell holding more than SW_MAX_PER_CELL particles only the first SW_MAX_PER_CELL are seen,
// and SW_FLAG_CROWDED_CELL is raised; a particle whose scan met such a cell keeps the first
// SW_MAX_LISTED of its neighbours (the cpu's neighbour_lists.cpp does the same).
#include "grid.glsl"
#include "common.glsl"

layout(std430, binding = SW_BIND_POS) readonly buffer Pos { vec4 pos[]; };
layout(std430, binding = SW_BIND_NBR) writeonly buffer Neighbours { uint nbr[]; };
layout(std430, binding = SW_BIND_CELL_START) readonly buffer CellStart { uint cellStart[]; };
layout(std430, binding = SW_BIND_FLAGS) buffer Flags { uint flags[]; };

void main() {
  uint i = globalIndex();
  if (i >= uCount) return;
  vec3 xi = pos[i].xyz;
  uvec3 c = cellOf(xi);
  float reach2 = C.cellSize * C.cellSize;
  uint base = i * uint(SW_NBR_STRIDE);
  uint count = 0u;
  bool crowded = false;
  int x0 = max(int(c.x) - 1, 0), x1 = min(int(c.x) + 1, int(C.gridDims.x) - 1);
  for (int z = max(int(c.z) - 1, 0); z <= min(int(c.z) + 1, int(C.gridDims.z) - 1); ++z)
    for (int y = max(int(c.y) - 1, 0); y <= min(int(c.y) + 1, int(C.gridDims.y) - 1); ++y) {
      uint row = C.gridDims.x * (uint(y) + C.gridDims.y * uint(z));
      for (int x = x0; x <= x1; ++x) {
        uint b = cellStart[row + uint(x)], end = cellStart[row + uint(x) + 1u];
        if (end - b > SW_MAX_PER_CELL) crowded = true;
        uint e = min(end, b + SW_MAX_PER_CELL);
        for (uint j = b; j < e; ++j) {
          vec3 d = xi - pos[j].xyz;
          if (dot(d, d) >= reach2 || j == i) continue;
          if (count < uint(SW_MAX_LISTED)) nbr[base + 1u + count] = j;
          ++count;
        }
      }
    }
  // Next to a crowded cell: the first SW_MAX_LISTED only, never the scan again, and the list marked
  // partial (SW_LIST_PARTIAL), for the passes that need pairs both sides see (transfer.comp).
  nbr[base] = crowded ? (min(count, uint(SW_MAX_LISTED)) | SW_LIST_PARTIAL) : count;
  if (crowded) atomicOr(flags[0], SW_FLAG_CROWDED_CELL);
}
