// The grains of a hosted world for SandWaterDataDraw (built-in render pipeline, any graphics API):
// one instance per grain of Graphics.DrawProcedural(material, bounds, MeshTopology.Triangles, 6,
// grains), a camera-facing quad ray-traced to its sphere: the true outline, SV_Depth of the sphere's
// surface (so grains and the scene hide each other where they are nearer), coloured on the native
// renderer's wetness ramp, lit by the main directional light and the scene's ambient (SH).
// Compiled only by Unity (the repository's build and tests cannot compile it).
Shader "SandWater/Grains"
{
    SubShader
    {
        Tags { "Queue" = "Geometry" "RenderType" = "Opaque" "IgnoreProjector" = "True" "DisableBatching" = "True" }

        Pass
        {
            Name "Grains"
            Tags { "LightMode" = "ForwardBase" }
            Cull Off
            ZWrite On
            ZTest LEqual

            CGPROGRAM
            #pragma target 4.5
            #pragma vertex vert
            #pragma fragment frag
            #include "UnityCG.cginc"
            #include "UnityLightingCommon.cginc"
            #include "SandWaterParticles.cginc"

            SandWaterSprite vert(uint vertexID : SV_VertexID, uint instanceID : SV_InstanceID)
            {
                return SandWaterSpriteVertex(vertexID, instanceID);
            }

            float4 frag(SandWaterSprite i, out float depth : SV_Depth) : SV_Target
            {
                depth = 0.0;
                float3 rd = normalize(i.ray);
                float t0, t1;
                if (!SandWaterRaySphere(rd, i.sphere, t0, t1)) discard;
                float3 hit = rd * t0;
                depth = SandWaterDepth(hit);
                float3 n = SandWaterViewToWorldDir((hit - i.sphere.xyz) / i.sphere.w);
                float3 toEye = SandWaterViewToWorldDir(-rd);
                float w = max(i.wetness, 0.0);
                float3 albedo = SandWaterAlbedo(w);
            #ifdef UNITY_COLORSPACE_GAMMA
                albedo = LinearToGammaSpace(albedo);  // the ramp is linear; a gamma project lights gamma values
            #endif
                float gloss = saturate(w / max(_WetParams.x, 1e-6));  // wet sand is glossier
                float3 l = SandWaterLightDir();
                float diffuse = saturate(dot(n, l));
                float3 h = normalize(l + toEye);
                float spec = diffuse > 0.0 ? (0.03 + 0.12 * gloss) * pow(saturate(dot(n, h)), 20.0 + 40.0 * gloss) : 0.0;
                float3 ambient = ShadeSH9(float4(n, 1.0));
                float3 colour = albedo * (ambient + _LightColor0.rgb * diffuse) + _LightColor0.rgb * spec;
                return float4(colour, 1.0);
            }
            ENDCG
        }
    }
    Fallback Off
}
