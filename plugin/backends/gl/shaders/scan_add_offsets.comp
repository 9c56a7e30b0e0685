// Second half of the multi-block prefix sum: adds each block's exclusive offset (the scanned block
// totals) to the block's values, SW_SCAN_PER_INVOCATION per invocation, side by side as
// scan_blocks.comp reads them.
layout(local_size_x = SW_SCAN_WG_SIZE) in;

layout(std430, binding = SW_BIND_SCAN_OUT) buffer ScanOut { uint scanOut[]; };
layout(std430, binding = SW_BIND_SCAN_BLOCK_SUMS) readonly buffer ScanBlockOffsets { uint blockOffsets[]; };

uniform uint uCount;
uniform uint uGroupOffset;

void main() {
  uint block = gl_WorkGroupID.x + uGroupOffset;
  uint base = block * uint(SW_SCAN_BLOCK_SIZE);
  uint offset = blockOffsets[block];
  for (uint k = 0u; k < uint(SW_SCAN_PER_INVOCATION); ++k) {
    uint i = base + k * uint(SW_SCAN_WG_SIZE) + gl_LocalInvocationID.x;
    if (i < uCount) scanOut[i] += offset;
  }
}
