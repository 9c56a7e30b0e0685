// Issuing the plugin's render events from Unity (needs UnityEngine; not part of the Mono test
// compile). Step and Draw carry data: each call stores it in a slot of a pinned ring, which the
// render thread reads when the event runs, up to a frame or so later. The rings live as long as the
// program (a few kilobytes), so a slot never goes away under a pending event; one slot is reused
// after 63 newer events of its kind, which allows about 30 worlds stepped and drawn per frame.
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
