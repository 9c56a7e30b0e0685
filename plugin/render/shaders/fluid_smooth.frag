// Water, pass 3: one direction of a separable bilateral filter on the fluid's eye depth. The
// spatial reach is a fixed world size projected at the pixel's depth; depth differences beyond a
// few fluid radii are not mixed, so silhouettes stay sharp. Pixels without fluid (0) stay empty.
#include "common.glsl"

layout(binding = SW_RENDER_TEX_FLUID_DEPTH) uniform sampler2D uSource;
uniform ivec2 uDirection;

layout(location = 0) out float outEyeDepth;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float z0 = texelFetch(uSource, p, 0).r;
  if (z0 <= 0.0) {
    outEyeDepth = 0.0;
    return;
  }
  const int kTaps = 8;
  float pixelsPerMetre = uClip.z * uViewport.y * 0.5 / z0;  // uClip.z = |proj[1][1]|
  float reach = clamp(uClip.w * pixelsPerMetre, 1.0, 24.0);
  float sigmaZ = 1.5 * uWet.w;
  ivec2 last = ivec2(uViewport.xy) - 1;
  float sum = 0.0, weights = 0.0;
  for (int k = -kTaps; k <= kTaps; ++k) {
    float x = float(k) / float(kTaps);
    ivec2 q = clamp(p + uDirection * int(round(x * reach)), ivec2(0), last);
    float z = texelFetch(uSource, q, 0).r;
    if (z <= 0.0) continue;
    float dz = (z - z0) / sigmaZ;
    float w = exp(-2.0 * x * x - 0.5 * dz * dz);
    sum += z * w;
    weights += w;
  }
  outEyeDepth = sum / weights;
}
