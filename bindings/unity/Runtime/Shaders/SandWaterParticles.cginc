// What SandWater/Grains and SandWater/Water share (built-in render pipeline, HLSL, #pragma target 4.5):
// the particle buffer SandWaterDataDraw fills, the camera-facing quad that covers a sphere's
// silhouette, the ray-sphere test and the depth of a view-space point, the native renderer's sand
// ramp. Compiled only by Unity: the repository's build and tests do not compile these files.
#ifndef SANDWATER_PARTICLES_INCLUDED
#define SANDWATER_PARTICLES_INCLUDED

#include "UnityCG.cginc"

// SnapshotParticle (Runtime/SnapshotBuffers.cs), 24 bytes: position in the simulation's space (m),
// radius (m), wetness, phase (1 fluid, 2 sand). Grains first, then water.
struct SandWaterParticle
{
    float3 position;
    float radius;
    float wetness;
    uint phase;
};

StructuredBuffer<SandWaterParticle> _SandWaterParticles;
float4x4 _SimulationToWorld;  // SandWaterEvents.SimulationToWorld(origin): the origin's transform times a z mirror
float _FirstParticle;         // this draw's particles are [_FirstParticle, _FirstParticle + instance count)
float _RadiusScale;           // drawn radius over the particle's
float4 _WetParams;            // w_threshold, w_max

struct SandWaterSprite
{
    float4 pos : SV_POSITION;
    float3 ray : TEXCOORD0;                    // view-space point on the quad: the eye's ray goes through it
    nointerpolation float4 sphere : TEXCOORD1; // view-space centre, radius
    nointerpolation float wetness : TEXCOORD2;
};

// Two triangles: corners of the quad in its own (u, v) axes.
static const float2 kSandWaterCorners[6] =
{
    float2(-1.0, -1.0), float2(1.0, -1.0), float2(-1.0, 1.0),
    float2(-1.0, 1.0), float2(1.0, -1.0), float2(1.0, 1.0)
};

// Unity's view space is OpenGL's (the eye at the origin looking down -z), as the native renderer's:
// the same construction as plugin/render/shaders/particles.vert.
SandWaterSprite SandWaterSpriteVertex(uint vertexID, uint instanceID)
{
    SandWaterSprite o;
    o.pos = float4(2.0, 2.0, 2.0, 1.0);  // all six vertices here: no area, no fragments
    o.ray = float3(0.0, 0.0, 0.0);
    o.sphere = float4(0.0, 0.0, 0.0, 0.0);
    o.wetness = 0.0;
    SandWaterParticle p = _SandWaterParticles[(uint)_FirstParticle + instanceID];
    float scale = length(_SimulationToWorld._m00_m10_m20);  // the origin's scale (1 in the usual case)
    float r = p.radius * _RadiusScale * scale;
    float3 world = mul(_SimulationToWorld, float4(p.position, 1.0)).xyz;
    float3 c = mul(UNITY_MATRIX_V, float4(world, 1.0)).xyz;
    float d = length(c);
    if (!(r > 0.0) || d <= r * 1.001) return o;  // the eye inside the sphere: skipped
    // The silhouette cone, cut by the plane through the centre facing the eye, is a circle of radius
    // r d / sqrt(d^2 - r^2): the quad is its bounding square.
    float3 dir = c / d;
    float3 helper = abs(dir.y) < 0.99 ? float3(0.0, 1.0, 0.0) : float3(1.0, 0.0, 0.0);
    float3 u = normalize(cross(helper, dir));
    float3 v = cross(dir, u);
    float s = r * d / sqrt(d * d - r * r);
    float2 corner = kSandWaterCorners[vertexID % 6u];
    float3 q = c + (u * corner.x + v * corner.y) * s;
    o.pos = mul(UNITY_MATRIX_P, float4(q, 1.0));
    o.ray = q;
    o.sphere = float4(c, r);
    o.wetness = p.wetness;
    return o;
}

// The ray from the eye along unit rd against a sphere (centre xyz, radius w); t0 > 0: in front.
bool SandWaterRaySphere(float3 rd, float4 sphere, out float t0, out float t1)
{
    float b = dot(rd, sphere.xyz);
    float c = dot(sphere.xyz, sphere.xyz) - sphere.w * sphere.w;
    float disc = b * b - c;
    t0 = 0.0;
    t1 = 0.0;
    if (disc < 0.0) return false;
    float s = sqrt(disc);
    t0 = b - s;
    t1 = b + s;
    return t0 > 0.0;
}

// SV_Depth of a view-space point. UNITY_MATRIX_P is the GPU's projection (reversed Z on Direct3D,
// Vulkan and Metal: clip z / w is the depth); OpenGL's clip z / w is in [-1, 1], its depth in [0, 1].
float SandWaterDepth(float3 viewPos)
{
    float4 clip = mul(UNITY_MATRIX_P, float4(viewPos, 1.0));
    float z = clip.z / clip.w;
#if defined(SHADER_API_GLCORE) || defined(SHADER_API_GLES3) || defined(SHADER_API_GLES)
    z = z * 0.5 + 0.5;
#endif
    return z;
}

// plugin/render/shaders/common.glsl's sandAlbedo, in linear light: dry light brown, wet brown,
// overwet dark brown; a ramp on w / w_threshold eased up to 1, then darker towards w_max.
float3 SandWaterAlbedo(float w)
{
    const float3 dry = float3(0.70, 0.50, 0.26);
    const float3 wet = float3(0.30, 0.17, 0.075);
    const float3 overwet = float3(0.10, 0.052, 0.024);
    float threshold = max(_WetParams.x, 1e-6);
    if (w <= threshold) return lerp(dry, wet, pow(saturate(w / threshold), 0.6));
    return lerp(wet, overwet, saturate((w - threshold) / max(_WetParams.y - threshold, 1e-6)));
}

// A view-space direction in Unity's world space (the view matrix is a rotation there).
float3 SandWaterViewToWorldDir(float3 v) { return mul(v, (float3x3)UNITY_MATRIX_V); }

// Towards the main directional light (a ForwardBase pass's _WorldSpaceLightPos0); up where there is
// none (its colour is black then: no NaN from normalising zero).
float3 SandWaterLightDir()
{
    float3 l = _WorldSpaceLightPos0.xyz;
    return dot(l, l) > 0.0 ? normalize(l) : float3(0.0, 1.0, 0.0);
}

#endif // SANDWATER_PARTICLES_INCLUDED
