// Exclusive prefix sum within each block of SW_SCAN_BLOCK_SIZE uints, and each block's total.
// Integer only, fixed order of additions: the same input always gives the same output. Input and
// output may be the same buffer: a group reads all of its block before it writes any of it.
// The block is read into shared memory side by side (invocation t takes values t, t + WG, ...),
// each invocation then sums and scans its SW_SCAN_PER_INVOCATION consecutive values there, and one
// Hillis-Steele scan across the group's invocations gives each its offset.
layout(local_size_x = SW_SCAN_WG_SIZE) in;

layout(std430, binding = SW_BIND_SCAN_IN) readonly buffer ScanIn { uint scanIn[]; };
layout(std430, binding = SW_BIND_SCAN_OUT) writeonly buffer ScanOut { uint scanOut[]; };
layout(std430, binding = SW_BIND_SCAN_BLOCK_SUMS) writeonly buffer ScanBlockSums { uint blockSums[]; };

uniform uint uCount;        // values in this level
uniform uint uGroupOffset;  // first block of this dispatch (dispatches are split at 65535 groups)

shared uint sValues[SW_SCAN_BLOCK_SIZE];
shared uint sScan[2 * SW_SCAN_WG_SIZE];  // two rows for the ping-pong Hillis-Steele scan

void main() {
  uint block = gl_WorkGroupID.x + uGroupOffset;
  uint t = gl_LocalInvocationID.x;
  uint base = block * uint(SW_SCAN_BLOCK_SIZE);
  for (uint k = 0u; k < uint(SW_SCAN_PER_INVOCATION); ++k) {
    uint at = k * uint(SW_SCAN_WG_SIZE) + t;
    sValues[at] = base + at < uCount ? scanIn[base + at] : 0u;
  }
  memoryBarrierShared();
  barrier();

  // This invocation's run of consecutive values, and their sum.
  uint first = t * uint(SW_SCAN_PER_INVOCATION);
  uint run = 0u;
  for (uint k = 0u; k < uint(SW_SCAN_PER_INVOCATION); ++k) run += sValues[first + k];

  // Inclusive scan of the runs' sums across the group.
  uint row = 0u;
  sScan[t] = run;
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

  // The run's exclusive sums, in place, then out side by side as read.
  uint sum = inclusive - run;
  for (uint k = 0u; k < uint(SW_SCAN_PER_INVOCATION); ++k) {
    uint v = sValues[first + k];
    sValues[first + k] = sum;
    sum += v;
  }
  memoryBarrierShared();
  barrier();
  for (uint k = 0u; k < uint(SW_SCAN_PER_INVOCATION); ++k) {
    uint at = k * uint(SW_SCAN_WG_SIZE) + t;
    if (base + at < uCount) scanOut[base + at] = sValues[at];
  }
  if (t == uint(SW_SCAN_WG_SIZE) - 1u) blockSums[block] = inclusive;
}
