// Exclusive prefix sum within each block of SW_SCAN_BLOCK_SIZE uints, and each block's total.
// Integer only, fixed order of additions: the same input always gives the same output. Input and
// output may be the same buffer: a group reads all of its block before it writes any of it.
layout(local_size_x = SW_SCAN_WG_SIZE) in;

layout(std430, binding = SW_BIND_SCAN_IN) readonly buffer ScanIn { uint scanIn[]; };
layout(std430, binding = SW_BIND_SCAN_OUT) writeonly buffer ScanOut { uint scanOut[]; };
layout(std430, binding = SW_BIND_SCAN_BLOCK_SUMS) writeonly buffer ScanBlockSums { uint blockSums[]; };

uniform uint uCount;        // values in this level
uniform uint uGroupOffset;  // first block of this dispatch (dispatches are split at 65535 groups)

shared uint sScan[2 * SW_SCAN_WG_SIZE];  // two rows for the ping-pong Hillis-Steele scan

void main() {
  uint block = gl_WorkGroupID.x + uGroupOffset;
  uint t = gl_LocalInvocationID.x;
  uint i = block * uint(SW_SCAN_BLOCK_SIZE) + 2u * t;
  uint a = i < uCount ? scanIn[i] : 0u;
  uint b = i + 1u < uCount ? scanIn[i + 1u] : 0u;
  uint pair = a + b;

  // Inclusive scan of the pair sums across the group.
  uint row = 0u;
  sScan[t] = pair;
  memoryBarrierShared();
  barrier();
  for (uint offset = 1u; offset < uint(SW_SCAN_WG_SIZE); offset <<= 1u) {
    uint v = sScan[row * uint(SW_SCAN_WG_SIZE) + t];
    if (t >= offset) v += sScan[row * uint(SW_SCAN_WG_SIZE) + t - offset];
    row = 1u - row;
    sScan[row * uint(SW_SCAN_WG_SIZE) + t] = v;
    memoryBarrierShared();
    barrier();
  }
  uint inclusive = sScan[row * uint(SW_SCAN_WG_SIZE) + t];
  uint exclusive = inclusive - pair;

  if (i < uCount) scanOut[i] = exclusive;
  if (i + 1u < uCount) scanOut[i + 1u] = exclusive + a;
  if (t == uint(SW_SCAN_WG_SIZE) - 1u) blockSums[block] = inclusive;
}
