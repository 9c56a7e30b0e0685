// Draws a hosted world in a camera's frame, in Unity's built-in render pipeline: a command buffer at
// CameraEvent.AfterForwardOpaque holds the plugin's Draw event, whose data (the camera's view and
// projection, sandwater_unity.h's swUnityDrawData) is written just before the camera renders
// (Camera.onPreRender). The world is depth-tested against the opaque scene and writes its sand's
// depth; water is blended over what is behind it. URP: Documentation~/sandwater.md.
using System.Collections.Generic;
using UnityEngine;
using UnityEngine.Rendering;

namespace SandWater.Unity
{
    [AddComponentMenu("SandWater/Camera Draw")]
    public sealed class SandWaterCameraDraw : MonoBehaviour
    {
        /// <summary>The camera drawn into; null: Camera.main.</summary>
        public Camera targetCamera;
        /// <summary>The simulation box's corner (SandWaterEvents.SimulationToWorld); null: this transform.</summary>
        public Transform simulationOrigin;

        /// <summary>The world drawn; set by the script that made it. Null or disposed: nothing is drawn.</summary>
        public HostedWorld World { get; set; }

        /// <summary>The command buffer, once enabled (for tests and the Frame Debugger).</summary>
        public CommandBuffer Commands { get { return commands; } }
        /// <summary>The camera the command buffer is attached to now, or null.</summary>
        public Camera AttachedTo { get { return attachedTo; } }

        // The render thread reads a Draw's data when the event runs, up to a frame after this camera's
        // onPreRender wrote it: with 3 slots a slot is rewritten only after 2 newer draws, so one
        // render per frame stays safe while the render thread is a frame behind.
        public const int RingSize = 3;
        // A destroyed component's ring is freed this many frames later, when its last draw has run.
        public const int FramesBeforeFree = 3;

        CommandBuffer commands;
        PinnedRing<UnityDrawData> ring;
        Camera attachedTo;

        struct Retired { public PinnedRing<UnityDrawData> ring; public int frame; }
        static readonly List<Retired> retired = new List<Retired>();

        /// <summary>Rings of destroyed components not yet freed (their last draws may be pending).</summary>
        public static int RetiredRings { get { return retired.Count; } }

        void OnEnable()
        {
            if (commands == null) commands = new CommandBuffer { name = "SandWater draw" };
            if (ring == null) ring = new PinnedRing<UnityDrawData>(RingSize);
            Camera.onPreRender += OnCameraPreRender;
            Attach(Resolve());
        }

        void LateUpdate() { Attach(Resolve()); }

        void OnDisable()
        {
            Camera.onPreRender -= OnCameraPreRender;
            Attach(null);
            if (commands != null) commands.Clear();
            // The ring stays: a draw issued last frame may not have run yet.
        }

        void OnDestroy()
        {
            if (commands != null) commands.Release();
            commands = null;
            if (ring != null) retired.Add(new Retired { ring = ring, frame = Time.frameCount });
            ring = null;
            FreeRetired();
        }

        Camera Resolve() { return targetCamera != null ? targetCamera : Camera.main; }

        void Attach(Camera cam)
        {
            if (cam == attachedTo) return;
            if (attachedTo != null) attachedTo.RemoveCommandBuffer(CameraEvent.AfterForwardOpaque, commands);
            if (cam != null) cam.AddCommandBuffer(CameraEvent.AfterForwardOpaque, commands);
            attachedTo = cam;
        }

        void OnCameraPreRender(Camera cam)
        {
            if (cam != attachedTo || commands == null) return;
            FreeRetired();
            commands.Clear();
            HostedWorld world = World;
            if (world == null || world.Id.index1 == 0) return;  // nothing to draw: an empty buffer
            Transform origin = simulationOrigin != null ? simulationOrigin : transform;
            UnityDrawData data = SandWaterEvents.EngineDrawData(world, cam, origin);
            commands.IssuePluginEventAndData(SandWaterEvents.RenderEventAndDataFunc, (int)UnityEvent.Draw, ring.Push(data));
        }

        static void FreeRetired()
        {
            for (int i = retired.Count - 1; i >= 0; --i)
            {
                if (Time.frameCount - retired[i].frame < FramesBeforeFree) continue;
                retired[i].ring.Dispose();
                retired.RemoveAt(i);
            }
        }
    }
}
