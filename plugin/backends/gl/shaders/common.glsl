// Shared by the simulation passes: the work-group size, the dispatch index and the grid cells. The
// substep's constants (the block C) come first in every shader, written from the C++ declaration
// (plugin/model/uniforms.h); the physics is the model's (plugin/model/*.glsl), included before this.

layout(local_size_x = SW_WG_SIZE) in;

uniform uint uCount;  // invocations that do work in this dispatch

uint globalIndex() {
  return (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * uint(SW_WG_SIZE) + gl_LocalInvocationID.x;
}

// The grid cell of a point (model/grid.glsl).
uvec3 cellOf(vec3 x) {
  return uvec3(axisCell(x.x, C.domainMin.x, C.cellSize, C.gridDims.x),
               axisCell(x.y, C.domainMin.y, C.cellSize, C.gridDims.y),
               axisCell(x.z, C.domainMin.z, C.cellSize, C.gridDims.z));
}
uint cellIndex(uvec3 c) { return cellIndex(c.x, c.y, c.z, C.gridDims.x, C.gridDims.y); }
