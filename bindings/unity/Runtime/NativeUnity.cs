// P/Invoke declarations for sandwater_unity.h (worlds hosted by the Unity plugin) and the plugin's
// render event functions. Nothing here needs UnityEngine; Runtime/Unity/ holds what does.
using System;
using System.Runtime.InteropServices;

namespace SandWater
{
    /// <summary>Event ids for the plugin's render event functions (sandwater_unity.h).</summary>
    public enum UnityEvent : int
    {
        Pump = 0x53570001,  // no data: create pending worlds, run queued commands, publish snapshots
        Step = 0x53570002,  // data: UnityStepData*
        Draw = 0x53570003,  // data: UnityDrawData*
    }

    public enum UnityWorldState : int { Pending = 1, Ready = 2, Failed = 3, Lost = 4 }
    public enum UnityGLStatus : int { NotProbed = 0, Available = 1, Unavailable = 2 }

    [NativeStruct("swUnityWorldId"), StructLayout(LayoutKind.Sequential)]
    public struct UnityWorldId { public uint index1, generation; }

    [NativeStruct("swUnityStepData"), StructLayout(LayoutKind.Sequential)]
    public struct UnityStepData
    {
        public uint structSize;
        public UnityWorldId world;
        public float dt;
        public uint substeps;
    }

    [NativeStruct("swUnityCamera"), StructLayout(LayoutKind.Sequential)]
    public struct UnityCamera
    {
        public Vec3 eye, target, up;
        public float fovYDegrees;
    }

    [NativeStruct("swUnityDrawData"), StructLayout(LayoutKind.Sequential)]
    public struct UnityDrawData
    {
        public uint structSize;
        public UnityWorldId world;
        public int autoCamera;
        public UnityCamera camera;
        public int width, height;
        // Unity's camera (after 0.1.0; HostedWorld.EngineDrawData fills them): engineCamera non-zero
        // draws into Unity's frame, depth-tested against its depth buffer; autoCamera and camera are
        // then ignored. view: simulation -> view, projection: GL.GetGPUProjectionMatrix, column-major.
        public int engineCamera;
        [MarshalAs(UnmanagedType.ByValArray, SizeConst = 16)] public float[] view;
        [MarshalAs(UnmanagedType.ByValArray, SizeConst = 16)] public float[] projection;
        public DepthConvention depthConvention;
        public uint sceneColourTexture;  // GL name of a copy of the scene's colour for refraction, or 0
        public int linearOutput;         // non-zero in Unity's linear colour space
    }

    [NativeStruct("swUnityWorldStatus"), StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
    public struct UnityWorldStatus
    {
        public uint structSize;
        public UnityWorldState state;
        public Backend backend;
        public uint commandsQueued, commandsRun, commandsFailed;
        public ulong steps;
        public uint stepsFailed;
        public ulong draws;
        public uint drawsFailed;
        public Result lastError, lastDrawResult;
        [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 256)] public string lastErrorMessage;
        [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 256)] public string lastDrawMessage;
        [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 256)] public string reason;
    }

    [NativeStruct("swUnityPluginInfo"), StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
    public struct UnityPluginInfo
    {
        public uint structSize;
        public int loaded, deviceReady, unityRenderer;
        public UnityGLStatus glStatus;
        public uint deviceEvents, worldCount;
        public ulong eventsHandled, eventsUnknown, eventsRejected, eventsIgnored;
        [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 128)] public string glRenderer;
        [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 256)] public string lastEventError;
    }

    public static class NativeUnity
    {
        const string L = Native.Library;
        const CallingConvention C = CallingConvention.Cdecl;

        /// <summary>For GL.IssuePluginEvent / CommandBuffer.IssuePluginEvent (no data).</summary>
        [DllImport(L, CallingConvention = C)] public static extern IntPtr GetRenderEventFunc();
        /// <summary>For CommandBuffer.IssuePluginEventAndData.</summary>
        [DllImport(L, CallingConvention = C)] public static extern IntPtr GetRenderEventAndDataFunc();

        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_GetPluginInfo(out UnityPluginInfo outInfo);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_CreateWorld(ref WorldDef def, out UnityWorldId outWorld);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_DestroyWorld(UnityWorldId world);
        [DllImport(L, CallingConvention = C)] public static extern int swUnity_IsValid(UnityWorldId world);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_GetStatus(UnityWorldId world, out UnityWorldStatus outStatus);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_AddSandBox(UnityWorldId world, ref BoxDef def);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_AddWaterBox(UnityWorldId world, ref BoxDef def);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_AddParticles(UnityWorldId world, ref ParticlesDef def);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_CreateFaucet(UnityWorldId world, ref FaucetDef def, out uint outFaucet);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_SetFaucet(UnityWorldId world, uint faucet, ref FaucetDef def);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_DestroyFaucet(UnityWorldId world, uint faucet);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_CreateCollider(UnityWorldId world, ref ColliderDef def, out uint outCollider);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_SetColliderTransform(UnityWorldId world, uint collider, Vec3 position, Quat rotation);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_SetColliderVelocity(UnityWorldId world, uint collider, Vec3 linearVelocity, Vec3 angularVelocity);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_DestroyCollider(UnityWorldId world, uint collider);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_SetParams(UnityWorldId world, ref ModelParams p);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_SetReadback(UnityWorldId world, uint bufferMask);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_GetStats(UnityWorldId world, out Stats outStats);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_CopyBuffer(UnityWorldId world, BufferType type, IntPtr destination, uint capacity, out uint outCount);
        [DllImport(L, CallingConvention = C)] public static extern Result swUnity_GetWorld(UnityWorldId world, out WorldId outWorld);
    }
}
