// Pass build_grid, part 1: the stable counting sort by cell (the cpu backend's grid.cpp).
//  uStage 0: each particle's cell, and an arrival slot in it from an atomic counter (integer
//            atomics: the counts are exact, the slots unordered);
//  (the host scans the counts into cell starts)
//  uStage 1: scatter by arrival slot into permRaw (unordered within each cell);
//  uStage 2: each particle's rank in its cell = how many of the cell's particles have a lower
//            index; perm[start + rank] = i. This puts every cell in index order: stable, and the
//            same on every run.
#include "grid.glsl"
#include "common.glsl"

layout(std430, binding = SW_BIND_POS) readonly buffer Pos { vec4 pos[]; };
layout(std430, binding = SW_BIND_CELL) buffer Cell { uint cell[]; };
layout(std430, binding = SW_BIND_CELL_LOCAL) buffer CellLocal { uint cellLocal[]; };
layout(std430, binding = SW_BIND_PERM) writeonly buffer Perm { uint perm[]; };
layout(std430, binding = SW_BIND_PERM_RAW) buffer PermRaw { uint permRaw[]; };
layout(std430, binding = SW_BIND_CELL_START) buffer CellStart { uint cellStart[]; };

uniform uint uStage;

void main() {
  uint i = globalIndex();
  if (i >= uCount) return;
  if (uStage == 0u) {
    uint c = cellIndex(cellOf(pos[i].xyz));
    cell[i] = c;
    cellLocal[i] = atomicAdd(cellStart[c], 1u);
  } else if (uStage == 1u) {
    permRaw[cellStart[cell[i]] + cellLocal[i]] = i;
  } else {
    uint c = cell[i];
    uint start = cellStart[c], end = cellStart[c + 1u];
    uint rank = 0u;
    for (uint k = start; k < end; ++k) rank += permRaw[k] < i ? 1u : 0u;
    perm[start + rank] = i;
  }
}
