// Draws a hosted world from its snapshot with Unity's own shaders, so under any graphics API
// (Direct3D 11/12, Vulkan, Metal; OpenGL Core too). Each frame (LateUpdate) SnapshotBuffers copies the
// snapshot's positions, radius, wetness and phase, one GraphicsBuffer of SnapshotParticle (grains,
// then water) takes them, and two Graphics.DrawProcedural calls draw them, 6 vertices (two triangles)
// per particle: SandWater/Grains, a camera-facing quad per grain ray-traced to a sphere that writes its
// depth, coloured on the native renderer's wetness ramp; SandWater/Water, the same spheres 1.5 times
// the fluid particle's radius, each darkening what is behind it by its thickness and the nearest
// reflecting the sky (Runtime/Shaders). SandWaterCameraDraw draws through the plugin instead, under
// OpenGL Core only; AttachPreferred picks the one that works.
using System;
using UnityEngine;
using UnityEngine.Rendering;

namespace SandWater.Unity
{
    [AddComponentMenu("SandWater/Data Draw")]
    public sealed class SandWaterDataDraw : MonoBehaviour
    {
        public const string GrainShaderName = "SandWater/Grains";
        public const string WaterShaderName = "SandWater/Water";

        /// <summary>The camera drawn into; null: every camera (the Scene view's too).</summary>
        public Camera targetCamera;
        /// <summary>The simulation box's corner (SandWaterEvents.SimulationToWorld); null: this transform.</summary>
        public Transform simulationOrigin;
        /// <summary>Null: Shader.Find(GrainShaderName). Filled in when the component is added in the Editor
        /// (its script's default references).</summary>
        public Shader grainShader;
        /// <summary>Null: Shader.Find(WaterShaderName).</summary>
        public Shader waterShader;
        public bool drawWater = true;
        /// <summary>w_threshold and w_max of the wetness ramp where the world does not know its parameters
        /// (the library's defaults).</summary>
        public float wetThreshold = 0.5f, wetMax = 1f;
        /// <summary>Water spheres' radius over the fluid particles' (R/2): 1.5 is the native renderer's 0.75 R.</summary>
        public float waterRadiusScale = 1.5f;
        /// <summary>How much light water absorbs per metre it is thick, red, green, blue (Beer-Lambert): the tint.</summary>
        public Vector3 waterAbsorption = new Vector3(30f, 9f, 3f);
        /// <summary>Scale of the water surface's reflection (Fresnel-weighted sky and sun highlight).</summary>
        public float waterReflection = 1f;

        /// <summary>What is drawn: a hosted world (World) or any ISnapshotSource. Null: nothing is drawn.</summary>
        public ISnapshotSource Source { get; set; }
        /// <summary>The world drawn; set by the script that made it (as SandWaterCameraDraw.World).</summary>
        public HostedWorld World { get { return Source as HostedWorld; } set { Source = value; } }

        /// <summary>The last frame's copy (null before the first LateUpdate with a source).</summary>
        public SnapshotBuffers Buffers { get { return buffers; } }
        /// <summary>The particles' buffer (Structured, stride SnapshotBuffers.Stride); null while disabled.</summary>
        public GraphicsBuffer ParticleBuffer { get { return particleBuffer; } }
        public Material GrainMaterial { get { return grainMaterial; } }
        public Material WaterMaterial { get { return waterMaterial; } }

        static readonly int ParticlesId = Shader.PropertyToID("_SandWaterParticles");
        static readonly int SimulationToWorldId = Shader.PropertyToID("_SimulationToWorld");
        static readonly int FirstParticleId = Shader.PropertyToID("_FirstParticle");
        static readonly int RadiusScaleId = Shader.PropertyToID("_RadiusScale");
        static readonly int WetParamsId = Shader.PropertyToID("_WetParams");
        static readonly int AbsorptionId = Shader.PropertyToID("_Absorption");
        static readonly int ReflectionId = Shader.PropertyToID("_Reflection");

        SnapshotBuffers buffers;
        GraphicsBuffer particleBuffer;
        Material grainMaterial, waterMaterial;
        bool warnedGrains, warnedWater;

        /// <summary>Whether the plugin's own draw (SandWaterCameraDraw) works under this graphics API: OpenGL Core only.</summary>
        public static bool PluginDrawWorksUnder(GraphicsDeviceType api) { return api == GraphicsDeviceType.OpenGLCore; }

        /// <summary>True where this component is the one to use: the running graphics API is not OpenGL Core.</summary>
        public static bool Preferred { get { return !PluginDrawWorksUnder(SystemInfo.graphicsDeviceType); } }

        /// <summary>Gives `world` to the draw that works under the running graphics API (see the overload).</summary>
        public static MonoBehaviour AttachPreferred(GameObject target, HostedWorld world)
        {
            return AttachPreferred(target, world, SystemInfo.graphicsDeviceType);
        }

        /// <summary>
        /// Under OpenGL Core a SandWaterCameraDraw (the plugin's renderer), under any other API a
        /// SandWaterDataDraw: found on `target` or added, enabled and given `world`; the other one, if
        /// there, is disabled and given none. Returns the one drawing.
        /// </summary>
        public static MonoBehaviour AttachPreferred(GameObject target, HostedWorld world, GraphicsDeviceType api)
        {
            var plugin = target.GetComponent<SandWaterCameraDraw>();
            var data = target.GetComponent<SandWaterDataDraw>();
            if (PluginDrawWorksUnder(api))
            {
                if (data != null) { data.World = null; data.enabled = false; }
                if (plugin == null) plugin = target.AddComponent<SandWaterCameraDraw>();
                plugin.World = world;
                plugin.enabled = true;
                return plugin;
            }
            if (plugin != null) { plugin.World = null; plugin.enabled = false; }
            if (data == null) data = target.AddComponent<SandWaterDataDraw>();
            data.World = world;
            data.enabled = true;
            return data;
        }

        void LateUpdate()
        {
            ISnapshotSource source = Source;
            if (source == null) return;
            if (buffers == null || buffers.Source != source) buffers = new SnapshotBuffers(source);
            if (!buffers.Refresh()) return;  // no snapshot yet, an error (Buffers.LastResult) or no particles
            if (!MakeMaterials()) return;
            Upload();

            Matrix4x4 toWorld = SandWaterEvents.SimulationToWorld(simulationOrigin != null ? simulationOrigin : transform);
            Bounds bounds = WorldBounds(toWorld);
            int layer = gameObject != null ? gameObject.layer : 0;
            if (buffers.SandCount > 0)
            {
                SetCommon(grainMaterial, toWorld, 0, 1f);
                Graphics.DrawProcedural(grainMaterial, bounds, MeshTopology.Triangles, 6, buffers.SandCount, targetCamera, null,
                                        ShadowCastingMode.Off, false, layer);
            }
            if (drawWater && waterMaterial != null && buffers.FluidCount > 0)
            {
                SetCommon(waterMaterial, toWorld, buffers.SandCount, waterRadiusScale);
                waterMaterial.SetVector(AbsorptionId, new Vector4(waterAbsorption.x, waterAbsorption.y, waterAbsorption.z, 0f));
                waterMaterial.SetFloat(ReflectionId, waterReflection);
                Graphics.DrawProcedural(waterMaterial, bounds, MeshTopology.Triangles, 6, buffers.FluidCount, targetCamera, null,
                                        ShadowCastingMode.Off, false, layer);
            }
        }

        // The GPU buffer grows as the arrays do: only when this frame's particles outgrow it, doubling.
        void Upload()
        {
            if (particleBuffer == null || buffers.Count > particleBuffer.count)
            {
                int capacity = SnapshotBuffers.GrownCapacity(particleBuffer == null ? 0 : particleBuffer.count, buffers.Count);
                if (particleBuffer != null) particleBuffer.Release();
                particleBuffer = new GraphicsBuffer(GraphicsBuffer.Target.Structured, capacity, SnapshotBuffers.Stride);
            }
            particleBuffer.SetData(buffers.Particles, 0, 0, buffers.Count);
        }

        void SetCommon(Material material, Matrix4x4 toWorld, int first, float radiusScale)
        {
            material.SetBuffer(ParticlesId, particleBuffer);
            material.SetMatrix(SimulationToWorldId, toWorld);
            material.SetFloat(FirstParticleId, first);  // a float: exact below 2^24 particles
            material.SetFloat(RadiusScaleId, radiusScale);
            material.SetVector(WetParamsId, WetParams());
        }

        /// <summary>(w_threshold, w_max, 0, 0): the world's where it knows them, else the fields'.</summary>
        public Vector4 WetParams()
        {
            HostedWorld world = World;
            if (world != null && world.Params.HasValue && world.Params.Value.structSize != 0)
                return new Vector4(world.Params.Value.w_threshold, world.Params.Value.w_max, 0f, 0f);
            return new Vector4(wetThreshold, wetMax, 0f, 0f);
        }

        // The spheres' box in the simulation's space, its eight corners through toWorld.
        Bounds WorldBounds(Matrix4x4 toWorld)
        {
            float pad = buffers.MaxRadius * Math.Max(1f, waterRadiusScale);
            Vec3 lo = buffers.CentreMin, hi = buffers.CentreMax;
            var min = new Vector3(float.MaxValue, float.MaxValue, float.MaxValue);
            var max = new Vector3(-float.MaxValue, -float.MaxValue, -float.MaxValue);
            for (int k = 0; k < 8; ++k)
            {
                var corner = new Vector3((k & 1) != 0 ? hi.x + pad : lo.x - pad, (k & 2) != 0 ? hi.y + pad : lo.y - pad,
                                         (k & 4) != 0 ? hi.z + pad : lo.z - pad);
                Vector3 w = toWorld.MultiplyPoint3x4(corner);
                min = new Vector3(Math.Min(min.x, w.x), Math.Min(min.y, w.y), Math.Min(min.z, w.z));
                max = new Vector3(Math.Max(max.x, w.x), Math.Max(max.y, w.y), Math.Max(max.z, w.z));
            }
            return new Bounds((min + max) * 0.5f, max - min);
        }

        // False while the grains' shader is missing (warned once); the water's missing skips the water only.
        bool MakeMaterials()
        {
            if (grainMaterial == null)
            {
                Shader shader = grainShader != null ? grainShader : Shader.Find(GrainShaderName);
                if (shader == null)
                {
                    if (!warnedGrains)
                        Debug.LogWarning("SandWaterDataDraw: no shader " + GrainShaderName +
                                         " (include it in the build: Documentation~/sandwater.md); nothing is drawn");
                    warnedGrains = true;
                    return false;
                }
                grainMaterial = new Material(shader) { name = "SandWater grains", hideFlags = HideFlags.HideAndDontSave };
            }
            if (waterMaterial == null && drawWater)
            {
                Shader shader = waterShader != null ? waterShader : Shader.Find(WaterShaderName);
                if (shader != null)
                    waterMaterial = new Material(shader) { name = "SandWater water", hideFlags = HideFlags.HideAndDontSave };
                else if (!warnedWater)
                {
                    Debug.LogWarning("SandWaterDataDraw: no shader " + WaterShaderName + "; the water is not drawn");
                    warnedWater = true;
                }
            }
            return true;
        }

        void OnDisable() { ReleaseBuffer(); }

        void OnDestroy()
        {
            ReleaseBuffer();
            if (grainMaterial != null) Destroy(grainMaterial);
            if (waterMaterial != null) Destroy(waterMaterial);
            grainMaterial = waterMaterial = null;
        }

        void ReleaseBuffer()
        {
            if (particleBuffer != null) particleBuffer.Release();
            particleBuffer = null;
        }
    }
}
