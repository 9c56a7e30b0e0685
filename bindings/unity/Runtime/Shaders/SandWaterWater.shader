// The water of a hosted world for SandWaterDataDraw (built-in render pipeline, any graphics API): one
// instance per fluid particle of Graphics.DrawProcedural(material, bounds, MeshTopology.Triangles, 6,
// fluid particles), each a ray-traced sphere (_RadiusScale times the particle's radius, so that
// neighbours overlap into a body), after the opaques, depth-tested against them and the grains.
// Three passes, which together need no sorting:
// 1. Absorb: what is behind each sphere times exp(-_Absorption * chord), the chord being the
//    ray's length inside that sphere; products commute, so overlapping spheres absorb by their summed
//    thickness in any order (Beer-Lambert with per-channel absorption: the blue tint). No depth written.
// 2. Surface depth: each sphere's front depth, no colour: the depth buffer keeps the nearest water.
// 3. Reflect: only the nearest sphere per pixel (its depth pulled a little towards the eye passes
//    the test) adds a Fresnel-weighted reflection of the sky (ambient SH) and the sun's highlight.
// So water writes its surface's depth (transparent objects drawn later are hidden behind it), casts
// and receives no shadows, and does not refract. Compiled only by Unity.
Shader "SandWater/Water"
{
    SubShader
    {
        Tags { "Queue" = "Transparent" "RenderType" = "Transparent" "IgnoreProjector" = "True" "DisableBatching" = "True" }

        CGINCLUDE
        #include "UnityCG.cginc"
        #include "UnityLightingCommon.cginc"
        #include "SandWaterParticles.cginc"

        float4 _Absorption;  // per metre, red, green, blue
        float _Reflection;

        SandWaterSprite vert(uint vertexID : SV_VertexID, uint instanceID : SV_InstanceID)
        {
            return SandWaterSpriteVertex(vertexID, instanceID);
        }

        // The eye's ray through this pixel against the sphere; false: a miss (discard).
        bool WaterHit(SandWaterSprite i, out float3 rd, out float t0, out float t1)
        {
            rd = normalize(i.ray);
            return SandWaterRaySphere(rd, i.sphere, t0, t1);
        }
        ENDCG

        Pass
        {
            Name "Absorb"
            Tags { "LightMode" = "ForwardBase" }
            Blend DstColor Zero
            Cull Off
            ZWrite Off
            ZTest LEqual

            CGPROGRAM
            #pragma target 4.5
            #pragma vertex vert
            #pragma fragment frag

            float4 frag(SandWaterSprite i, out float depth : SV_Depth) : SV_Target
            {
                depth = 0.0;
                float3 rd;
                float t0, t1;
                if (!WaterHit(i, rd, t0, t1)) discard;
                depth = SandWaterDepth(rd * t0);
                float3 transmitted = exp(-_Absorption.rgb * (t1 - t0));
            #ifdef UNITY_COLORSPACE_GAMMA
                transmitted = pow(transmitted, 1.0 / 2.2);  // scales gamma-encoded values as the linear ones
            #endif
                return float4(transmitted, 1.0);
            }
            ENDCG
        }

        Pass
        {
            Name "SurfaceDepth"
            Tags { "LightMode" = "ForwardBase" }
            ColorMask 0
            Cull Off
            ZWrite On
            ZTest LEqual

            CGPROGRAM
            #pragma target 4.5
            #pragma vertex vert
            #pragma fragment frag

            float4 frag(SandWaterSprite i, out float depth : SV_Depth) : SV_Target
            {
                depth = 0.0;
                float3 rd;
                float t0, t1;
                if (!WaterHit(i, rd, t0, t1)) discard;
                depth = SandWaterDepth(rd * t0);
                return float4(0.0, 0.0, 0.0, 0.0);
            }
            ENDCG
        }

        Pass
        {
            Name "Reflect"
            Tags { "LightMode" = "ForwardBase" }
            Blend One One
            Cull Off
            ZWrite Off
            ZTest LEqual

            CGPROGRAM
            #pragma target 4.5
            #pragma vertex vert
            #pragma fragment frag

            float4 frag(SandWaterSprite i, out float depth : SV_Depth) : SV_Target
            {
                depth = 0.0;
                float3 rd;
                float t0, t1;
                if (!WaterHit(i, rd, t0, t1)) discard;
                float3 hit = rd * t0;
                depth = SandWaterDepth(rd * (t0 * (1.0 - 5e-4)));  // nearer than pass 2 wrote: only the nearest passes
                float3 n = SandWaterViewToWorldDir((hit - i.sphere.xyz) / i.sphere.w);
                float3 toEye = SandWaterViewToWorldDir(-rd);
                float cosine = saturate(dot(n, toEye));
                float fresnel = 0.02 + 0.98 * pow(1.0 - cosine, 5.0);  // Schlick, water's F0
                float3 sky = ShadeSH9(float4(reflect(-toEye, n), 1.0));
                float3 l = SandWaterLightDir();
                float3 h = normalize(l + toEye);
                float sun = saturate(dot(n, l)) > 0.0 ? pow(saturate(dot(n, h)), 200.0) : 0.0;
                float3 colour = _Reflection * (fresnel * sky + fresnel * _LightColor0.rgb * sun * 4.0);
            #ifdef UNITY_COLORSPACE_GAMMA
                colour = LinearToGammaSpace(colour);
            #endif
                return float4(colour, 1.0);
            }
            ENDCG
        }
    }
    Fallback Off
}
