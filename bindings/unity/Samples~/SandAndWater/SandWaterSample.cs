// A sample component: a sand bed under a faucet, stepped each frame on the render thread and drawn
// into the camera's target through the plugin's Draw event. Add it to an empty GameObject; the
// GameObject's transform is the simulation box's corner (domain [0, size]). Under OpenGL Core the
// world runs on the gl backend in Unity's context; under any other graphics API it runs on cpu and
// the draw reports that it is unavailable (see Status in the inspector's debug view or the log).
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
        CommandBuffer stepCommands, drawCommands;
        Camera attachedTo;
        float nextLog;

        void OnEnable()
        {
            WorldDef def = WorldDef.Default();
            def.backend = backend;
            def.particleRadius = particleRadius;
            def.@params = ModelParams.Default(particleRadius);
            def.domainMax = new Vec3(size.x, size.y, size.z);
            def.maxParticles = maxParticles;
            world = new HostedWorld(def);
            // Unity's z is mirrored into the simulation (SandWaterEvents.ToSimulation).
            world.AddSandBox(new Vec3(sandMin.x, sandMin.y, size.z - sandMax.z), new Vec3(sandMax.x, sandMax.y, size.z - sandMin.z));
            world.AddFaucet(new Vec3(faucetPosition.x, faucetPosition.y, size.z - faucetPosition.z), new Vec3(0f, -1f, 0f),
                            1f, 3f * particleRadius, faucetRate);
            world.SetReadback(BufferType.Positions);
            stepCommands = new CommandBuffer { name = "SandWater step" };
            drawCommands = new CommandBuffer { name = "SandWater draw" };
        }

        void Update()
        {
            // Step on the render thread, this frame, with this frame's time.
            stepCommands.Clear();
            SandWaterEvents.IssueStep(stepCommands, world, Mathf.Min(Time.deltaTime, 1f / 30f));
            Graphics.ExecuteCommandBuffer(stepCommands);

            Camera cam = targetCamera != null ? targetCamera : Camera.main;
            if (cam != attachedTo)
            {
                if (attachedTo != null) attachedTo.RemoveCommandBuffer(CameraEvent.AfterForwardOpaque, drawCommands);
                if (cam != null) cam.AddCommandBuffer(CameraEvent.AfterForwardOpaque, drawCommands);
                attachedTo = cam;
            }
            if (cam != null)
            {
                drawCommands.Clear();
                SandWaterEvents.IssueDraw(drawCommands, world, SandWaterEvents.CameraInSimulation(cam, transform), cam.pixelWidth,
                                 cam.pixelHeight);
            }

            if (logStats && Time.time >= nextLog)
            {
                nextLog = Time.time + 2f;
                UnityWorldStatus s = world.Status;
                if (s.state == UnityWorldState.Ready && s.steps > 0)
                {
                    Stats stats = world.GetStats();
                    Debug.Log("SandWater: " + stats.sandCount + " grains (" + stats.wetCount + " wet), " + stats.fluidCount +
                              " fluid, backend " + s.backend + " (" + s.reason + "); draw: " +
                              (s.lastDrawResult == Result.Ok ? "ok" : s.lastDrawMessage));
                }
                else
                {
                    Debug.Log("SandWater: " + s.state + ": " + s.reason);
                }
            }
        }

        void OnDisable()
        {
            if (attachedTo != null) attachedTo.RemoveCommandBuffer(CameraEvent.AfterForwardOpaque, drawCommands);
            attachedTo = null;
            if (world != null) world.Dispose();  // destroyed on the render thread at the next event
            SandWaterEvents.IssuePump();
            world = null;
            if (stepCommands != null) stepCommands.Release();
            if (drawCommands != null) drawCommands.Release();
        }
    }
}
