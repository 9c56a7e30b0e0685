// Issuing the plugin's render events from Unity (needs UnityEngine; the Mono tests compile it
// against a stand-in of UnityEngine). Step and Draw carry data: each call stores it in a slot of a
// ring, which the render thread reads when the event runs, up to a frame or so later. The rings live
// as long as the program (a few kilobytes), so a slot never goes away under a pending event; one
// slot is reused after 63 newer events of its kind, which allows about 30 worlds stepped and drawn
// per frame.
using System;
using UnityEngine;
using UnityEngine.Rendering;

namespace SandWater.Unity
{
    public static class SandWaterEvents
    {
        static readonly IntPtr RenderEvent = NativeUnity.GetRenderEventFunc();
        static readonly IntPtr RenderEventAndData = NativeUnity.GetRenderEventAndDataFunc();

        static readonly PinnedRing<UnityStepData> steps = new PinnedRing<UnityStepData>(64);
        static readonly PinnedRing<UnityDrawData> draws = new PinnedRing<UnityDrawData>(64);

        /// <summary>Runs queued commands and creates pending worlds, on the render thread.</summary>
        public static void IssuePump() { GL.IssuePluginEvent(RenderEvent, (int)UnityEvent.Pump); }

        public static void IssueStep(CommandBuffer cmd, HostedWorld world, float dt, uint substeps = 0)
        {
            cmd.IssuePluginEventAndData(RenderEventAndData, (int)UnityEvent.Step, steps.Push(world.StepData(dt, substeps)));
        }

        public static void IssueDraw(CommandBuffer cmd, HostedWorld world, UnityCamera camera, int width, int height)
        {
            cmd.IssuePluginEventAndData(RenderEventAndData, (int)UnityEvent.Draw, draws.Push(world.DrawData(camera, width, height)));
        }

        /// <summary>
        /// Draws the world into Unity's frame as `camera` sees it, depth-tested against the depth buffer
        /// bound when the event runs (e.g. a URP pass after the opaques; SandWaterCameraDraw does this in
        /// the built-in pipeline). The simulation box's corner is `origin` (see SimulationToWorld).
        /// </summary>
        public static void IssueDraw(CommandBuffer cmd, HostedWorld world, Camera camera, Transform origin)
        {
            cmd.IssuePluginEventAndData(RenderEventAndData, (int)UnityEvent.Draw, draws.Push(EngineDrawData(world, camera, origin)));
        }

        public static IntPtr RenderEventAndDataFunc { get { return RenderEventAndData; } }

        /// <summary>
        /// Draw data for Unity's camera: view = camera.worldToCameraMatrix * SimulationToWorld(origin),
        /// projection = GL.GetGPUProjectionMatrix(camera.projectionMatrix, true), the depth convention
        /// and colour space of the running player; drawn over the viewport, no refraction texture.
        /// </summary>
        public static UnityDrawData EngineDrawData(HostedWorld world, Camera camera, Transform origin)
        {
            Matrix4x4 view = camera.worldToCameraMatrix * SimulationToWorld(origin);
            Matrix4x4 projection = GL.GetGPUProjectionMatrix(camera.projectionMatrix, true);
            return world.EngineDrawData(ColumnMajor(view), ColumnMajor(projection), CurrentDepthConvention(),
                                        QualitySettings.activeColorSpace == ColorSpace.Linear);
        }

        /// <summary>
        /// The simulation's space in Unity's world: the box's corner at `origin` (its position and
        /// rotation; keep its scale 1, the draw needs a rigid view) and, since Unity is left-handed
        /// and the simulation is not, the simulation's +z along the origin's local -z (as ToSimulation).
        /// </summary>
        public static Matrix4x4 SimulationToWorld(Transform origin)
        {
            return origin.localToWorldMatrix * Matrix4x4.Scale(new Vector3(1f, 1f, -1f));
        }

        /// <summary>Reversed Z where Unity uses it (Direct3D 11/12, Metal, Vulkan), else OpenGL's [-1, 1].</summary>
        public static DepthConvention CurrentDepthConvention()
        {
            return SystemInfo.usesReversedZBuffer ? DepthConvention.ReversedZ : DepthConvention.NegativeOneToOne;
        }

        /// <summary>16 floats, element (row r, column c) at r + 4 c, as the C API's matrices.</summary>
        public static float[] ColumnMajor(Matrix4x4 m)
        {
            var a = new float[16];
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) a[r + 4 * c] = m[r, c];
            return a;
        }

        /// <summary>
        /// Unity's camera in the simulation's space. The simulation box sits at `origin` (its local
        /// position, rotation; no scale), and since Unity is left-handed and the simulation is not, the
        /// simulation's +z is the origin's local -z.
        /// </summary>
        public static UnityCamera CameraInSimulation(Camera camera, Transform origin)
        {
            var c = new UnityCamera();
            Transform t = camera.transform;
            c.eye = ToSimulation(origin.InverseTransformPoint(t.position));
            c.target = ToSimulation(origin.InverseTransformPoint(t.position + t.forward));
            c.up = ToSimulation(origin.InverseTransformDirection(t.up));
            c.fovYDegrees = camera.fieldOfView;
            return c;
        }

        public static Vec3 ToSimulation(Vector3 local) { return new Vec3(local.x, local.y, -local.z); }
        public static Vector3 FromSimulation(float x, float y, float z) { return new Vector3(x, y, -z); }
    }
}
