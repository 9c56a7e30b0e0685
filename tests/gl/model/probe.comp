// The model agreement test's shader: probe() (probe.glsl) on every case.
#include "types.glsl"
#include "grid.glsl"
#include "units.glsl"
#include "sph.glsl"
#include "dem.glsl"
#include "static_contact.glsl"
#include "walls.glsl"
#include "integrate.glsl"
#include "probe_types.glsl"
#include "probe.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Cases { ProbeIn cases[]; };
layout(std430, binding = 1) writeonly buffer Results { ProbeOut results[]; };
uniform uint uCount;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < uCount) results[i] = probe(cases[i]);
}
