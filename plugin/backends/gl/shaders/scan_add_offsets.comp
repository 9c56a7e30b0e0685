// Second half of the multi-block prefix sum: adds each block's exclusive offset (the scanned block
// totals) to the block's values.
layout(local_size_x = SW_SCAN_WG_SIZE) in;

layout(std430, binding = SW_BIND_SCAN_OUT) buffer ScanOut { uint scanOut[]; };
layout(std430, binding = SW_BIND_SCAN_BLOCK_SUMS) readonly buffer ScanBlockOffsets { uint blockOffsets[]; };

uniform uint uCount;
uniform uint uGroupOffset;

void main() {
  uint block = gl_WorkGroupID.x + uGroupOffset;
  uint i = block * uint(SW_SCAN_BLOCK_SIZE) + 2u * gl_LocalInvocationID.x;
  uint offset = blockOffsets[block];
  if (i < uCount) scanOut[i] += offset;
  if (i + 1u < uCount) scanOut[i + 1u] += offset;
}
