// A sample component: a sand bed under a faucet, stepped each frame on the render thread and drawn
// in the camera's frame, depth-tested against the scene (the scene's objects hide it and it hides
// them). Add it to an empty GameObject; the GameObject's transform is the simulation box's corner
// (the box fills [0, size] of its space). The draw is picked for the graphics API
// (SandWaterDataDraw.AttachPreferred): under OpenGL Core the plugin's renderer (SandWaterCameraDraw,
// after the opaque pass) and the world on the gl backend in Unity's context; under Direct3D, Vulkan
// or Metal the world runs on cpu and SandWaterDataDraw draws its snapshot with Unity's shaders.
using UnityEngine;
using UnityEngine.Rendering;

namespace SandWater.Unity
{
    [AddComponentMenu("SandWater/Sand and Water (sample)")]
    public sealed class SandWaterSample : MonoBehaviour
    {
        public Backend backend = Backend.Auto;
        public float particleRadius = 0.01f;
        public Vector3 size = new Vector3(1f, 1f, 1f);
        public Vector3 sandMin = new Vector3(0.3f, 0f, 0.3f);
        public Vector3 sandMax = new Vector3(0.7f, 0.2f, 0.7f);
        public Vector3 faucetPosition = new Vector3(0.5f, 0.8f, 0.5f);
        public float faucetRate = 2000f;
        public uint maxParticles = 100000;
        public Camera targetCamera;
        public bool logStats = true;

        HostedWorld world;
        CommandBuffer stepCommands;
        SandWaterCameraDraw cameraDraw;  // one of the two, the other null
        SandWaterDataDraw dataDraw;
        float nextLog;

        void OnEnable()
        {
            WorldDef def = WorldDef.Default();
            def.backend = backend;
            def.particleRadius = particleRadius;
            def.@params = ModelParams.Default(particleRadius);
            // Unity's z is the simulation's -z (SandWaterEvents.ToSimulation, SimulationToWorld): the domain
            // [0, size] in this transform's space is (0, 0, -size.z) .. (size.x, size.y, 0) in the simulation's.
            def.domainMin = new Vec3(0f, 0f, -size.z);
            def.domainMax = new Vec3(size.x, size.y, 0f);
            def.maxParticles = maxParticles;
            world = new HostedWorld(def);
            world.AddSandBox(SandWaterEvents.ToSimulation(new Vector3(sandMin.x, sandMin.y, sandMax.z)),
                             SandWaterEvents.ToSimulation(new Vector3(sandMax.x, sandMax.y, sandMin.z)));
            world.AddFaucet(SandWaterEvents.ToSimulation(faucetPosition), new Vec3(0f, -1f, 0f), 1f, 3f * particleRadius, faucetRate);
            stepCommands = new CommandBuffer { name = "SandWater step" };
            // Its origin: this transform. The data draw asks for the snapshot's buffers it reads itself.
            MonoBehaviour draw = SandWaterDataDraw.AttachPreferred(gameObject, world);
            cameraDraw = draw as SandWaterCameraDraw;
            dataDraw = draw as SandWaterDataDraw;
        }

        void Update()
        {
            // Step on the render thread, this frame, with this frame's time.
            stepCommands.Clear();
            SandWaterEvents.IssueStep(stepCommands, world, Mathf.Min(Time.deltaTime, 1f / 30f));
            Graphics.ExecuteCommandBuffer(stepCommands);

            // null: the plugin's draw goes into the main camera when it renders, the data draw into every camera.
            if (cameraDraw != null) cameraDraw.targetCamera = targetCamera;
            if (dataDraw != null) dataDraw.targetCamera = targetCamera;

            if (logStats && Time.time >= nextLog)
            {
                nextLog = Time.time + 2f;
                UnityWorldStatus s = world.Status;
                if (s.state == UnityWorldState.Ready && s.steps > 0)
                {
                    Stats stats = world.GetStats();
                    string drawn = dataDraw != null ? "data draw (" + (dataDraw.Buffers == null ? "no copy yet" : dataDraw.Buffers.LastResult.ToString()) + ")"
                                 : s.lastDrawResult == Result.Ok ? "ok" : s.lastDrawMessage;
                    Debug.Log("SandWater: " + stats.sandCount + " grains (" + stats.wetCount + " wet), " + stats.fluidCount +
                              " fluid, backend " + s.backend + " (" + s.reason + "); draw: " + drawn);
                }
                else
                {
                    Debug.Log("SandWater: " + s.state + ": " + s.reason);
                }
            }
        }

        void OnDisable()
        {
            if (cameraDraw != null) cameraDraw.World = null;
            if (dataDraw != null) dataDraw.World = null;
            if (world != null) world.Dispose();  // destroyed on the render thread at the next event
            SandWaterEvents.IssuePump();
            world = null;
            if (stepCommands != null) stepCommands.Release();
        }
    }
}
