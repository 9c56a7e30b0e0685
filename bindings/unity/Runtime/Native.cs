// P/Invoke declarations for the whole C API of sandwater.h: every struct with the C layout
// ([StructLayout(LayoutKind.Sequential)], fields in the C order and with the C names, so that
// tests/unity/csharp can compare each one with swGetStructLayout / swGetFieldOffset), every enum
// with the C values, every function with CallingConvention.Cdecl from DllImport("sandwater").
// Functions returning const char* are declared as IntPtr: the text is the library's, never freed here.
using System;
using System.Runtime.InteropServices;

namespace SandWater
{
    /// <summary>The C name of a struct mirrored here; the layout test looks each one up by it.</summary>
    [AttributeUsage(AttributeTargets.Struct)]
    public sealed class NativeStructAttribute : Attribute
    {
        public NativeStructAttribute(string name) { Name = name; }
        public string Name { get; private set; }
    }

    public enum Result : int
    {
        Ok = 0,
        NullPointer = -1,
        InvalidArgument = -2,
        NotFinite = -3,
        OutOfRange = -4,
        InvalidBox = -5,
        StaleId = -6,
        Capacity = -7,
        AlreadyMapped = -8,
        NotMapped = -9,
        BufferMapped = -10,
        BackendUnavailable = -11,
        OutOfMemory = -12,
        UnknownName = -13,
        Internal = -14,
        NotReady = -15,
        Busy = -16,
        InvalidSnapshot = -17,
        IO = -18,
    }

    public enum Backend : int { Auto = 0, Cpu = 1, Gl = 2 }
    public enum Model : int { Default = 0, Paper = 1, Static = 2 }
    public enum Phase : int { Fluid = 1, Sand = 2 }
    public enum Packing : int { Random = 0, Lattice = 1 }
    public enum GLContextMode : int { Own = 0, Current = 1 }
    public enum Shape : int { Plane = 1, Box = 2, Sphere = 3, Capsule = 4 }

    public enum BufferType : int
    {
        Positions = 1,
        Velocities = 2,
        Wetness = 3,
        Radius = 4,
        Phase = 5,
        Ids = 6,
        AngularVelocities = 7,
    }

    [Flags]
    public enum WorldFlags : uint
    {
        None = 0,
        ParticleCapacity = 1u << 0,
        EmitterSaturated = 1u << 1,
        SpeedClamped = 1u << 2,
        ContactCapacity = 1u << 3,
        CrowdedCell = 1u << 4,
        NonFinite = 1u << 5,
    }

    public enum Pass : int { Emit = 0, BuildGrid = 1, Density = 2, Forces = 3, Absorb = 4, Spread = 5, Integrate = 6, Compact = 7 }

    [NativeStruct("swVec3"), StructLayout(LayoutKind.Sequential)]
    public struct Vec3
    {
        public float x, y, z;
        public Vec3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        public override string ToString() { return "(" + x + ", " + y + ", " + z + ")"; }
    }

    [NativeStruct("swQuat"), StructLayout(LayoutKind.Sequential)]
    public struct Quat
    {
        public float x, y, z, w;
        public Quat(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        public static Quat Identity { get { return new Quat(0, 0, 0, 1); } }
    }

    [NativeStruct("swWorldId"), StructLayout(LayoutKind.Sequential)]
    public struct WorldId { public uint index1, generation; }

    [NativeStruct("swEmitterId"), StructLayout(LayoutKind.Sequential)]
    public struct EmitterId { public uint index1, generation; public WorldId world; }

    [NativeStruct("swColliderId"), StructLayout(LayoutKind.Sequential)]
    public struct ColliderId { public uint index1, generation; public WorldId world; }

    /// <summary>Every model parameter, by the paper's names (see swGetParamInfo for units and ranges).</summary>
    [NativeStruct("swModelParams"), StructLayout(LayoutKind.Sequential)]
    public struct ModelParams
    {
        public uint structSize;
        public float k_s, k_d, k_t, v_t_reg, k_bridge, grain_density;
        public float k_r, k_p, w_threshold, w_max, w_f, w_fluid;
        public float mu, rho0, k, p_g, tension;
        public float max_speed, cfl;
        public float k_st, mu_s, mu_r, k_c, w_c, d_rupture, lubrication;

        public static ModelParams Default(float particleRadius = 0.01f) { return Native.swDefaultModelParams(particleRadius); }
    }

    [NativeStruct("swParamInfo"), StructLayout(LayoutKind.Sequential)]
    public struct ParamInfo
    {
        public IntPtr name, unit, description;  // const char*, static storage
        public float minValue, maxValue;
        public string Name { get { return Marshal.PtrToStringAnsi(name); } }
        public string Unit { get { return Marshal.PtrToStringAnsi(unit); } }
        public string Description { get { return Marshal.PtrToStringAnsi(description); } }
    }

    [NativeStruct("swWorldDef"), StructLayout(LayoutKind.Sequential)]
    public struct WorldDef
    {
        public uint structSize;
        public Backend backend;
        public Model model;
        public float particleRadius;
        public Vec3 domainMin, domainMax, gravity;
        public uint maxParticles, threadCount, maxContactsPerGrain;
        public ulong seed;
        public ModelParams @params;
        public GLContextMode glContext;
        public IntPtr glGetProcAddress;  // void* (*)(const char*)

        /// <summary>The library's physical defaults (R = 1 cm, a 1 m box, auto backend).</summary>
        public static WorldDef Default() { return Native.swDefaultWorldDef(); }
    }

    [NativeStruct("swLoadDef"), StructLayout(LayoutKind.Sequential)]
    public struct LoadDef
    {
        public uint structSize;
        public Backend backend;
        public uint threadCount;
        public GLContextMode glContext;
        public IntPtr glGetProcAddress;  // void* (*)(const char*)

        /// <summary>The saved world's backend and threads, the library's own GL context.</summary>
        public static LoadDef Default() { return Native.swDefaultLoadDef(); }
    }

    [NativeStruct("swWorldInfo"), StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
    public struct WorldInfo
    {
        public uint structSize;
        public Backend backend;
        public Model model;
        public float particleRadius, h, grainMass, fluidMass, grainVolume;
        public Vec3 domainMin, domainMax, gravity;
        public uint maxParticles, threadCount;
        [MarshalAs(UnmanagedType.ByValArray, SizeConst = 3)] public uint[] gridCells;
        public ulong bytesAllocated;
        public uint bytesPerParticle;
        [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 32)] public string backendName;
        [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 128)] public string renderer;
    }

    [NativeStruct("swBoxDef"), StructLayout(LayoutKind.Sequential)]
    public struct BoxDef
    {
        public uint structSize;
        public Vec3 lo, hi, velocity;
        public float wetness;
        public Packing packing;
        public static BoxDef Default() { return Native.swDefaultBoxDef(); }
    }

    [NativeStruct("swParticlesDef"), StructLayout(LayoutKind.Sequential)]
    public struct ParticlesDef
    {
        public uint structSize;
        public Phase phase;
        public uint count;
        public IntPtr positions, velocities, wetness;  // const float*
        public static ParticlesDef Default() { return Native.swDefaultParticlesDef(); }
    }

    [NativeStruct("swFaucetDef"), StructLayout(LayoutKind.Sequential)]
    public struct FaucetDef
    {
        public uint structSize;
        public Vec3 position, direction;
        public float speed, radius, rate;
        public int enabled;
        public static FaucetDef Default() { return Native.swDefaultFaucetDef(); }
    }

    [NativeStruct("swColliderDef"), StructLayout(LayoutKind.Sequential)]
    public struct ColliderDef
    {
        public uint structSize;
        public Shape shape;
        public Vec3 position;
        public Quat rotation;
        public Vec3 halfExtents;
        public float radius, halfHeight;
        public int kinematic;
        public Vec3 linearVelocity, angularVelocity;
        public static ColliderDef Default() { return Native.swDefaultColliderDef(); }
    }

    [NativeStruct("swBufferView"), StructLayout(LayoutKind.Sequential)]
    public struct BufferView { public IntPtr data; public uint count, stride; }

    [NativeStruct("swGLBufferView"), StructLayout(LayoutKind.Sequential)]
    public struct GLBufferView { public uint name, offset, count, stride; }

    /// <summary>What the current asynchronous read-back holds (swWorld_PollReadback).</summary>
    [NativeStruct("swReadbackInfo"), StructLayout(LayoutKind.Sequential)]
    public struct ReadbackInfo { public uint structSize, bufferMask, particleCount, inFlight; public double time; public ulong landed; }

    [NativeStruct("swCamera"), StructLayout(LayoutKind.Sequential)]
    public struct RenderCamera { public Vec3 eye, target, up; public float fovYDegrees; }

    [Flags]
    public enum RenderLayer : uint { Sand = 1u << 0, Water = 1u << 1, Ground = 1u << 2, Colliders = 1u << 3, Ssao = 1u << 4, All = 0x1F }

    /// <summary>How an engine's projection maps depth (swDepthConvention): clip z range and depth test.</summary>
    public enum DepthConvention : int
    {
        NegativeOneToOne = 0,  // OpenGL's default (Unity under OpenGL Core): clip z in [-w, w], test LESS
        ZeroToOne = 1,         // clip z in [0, w], near at 0, test LESS
        ReversedZ = 2,         // clip z in [0, w], near at 1 (SystemInfo.usesReversedZBuffer), test GREATER
    }

    [NativeStruct("swRenderDef"), StructLayout(LayoutKind.Sequential)]
    public struct RenderDef
    {
        public uint structSize;
        public int autoCamera;
        public RenderCamera camera;
        public Vec3 lightDirection;
        [MarshalAs(UnmanagedType.ByValArray, SizeConst = 4)] public float[] background;
        public RenderLayer layers;
        public IntPtr glGetProcAddress;  // void* (*)(const char*)
        // The engine's camera (after 0.1.0): engineCamera non-zero draws into the engine's frame with
        // view (world -> view) and projection, both column-major, OpenGL's convention (eye down -z).
        public int engineCamera;
        [MarshalAs(UnmanagedType.ByValArray, SizeConst = 16)] public float[] view;
        [MarshalAs(UnmanagedType.ByValArray, SizeConst = 16)] public float[] projection;
        public DepthConvention depthConvention;
        public uint sceneColourTexture;  // GL_TEXTURE_2D name of a copy of the scene's colour, or 0
        public int linearOutput;

        /// <summary>The library's defaults (swDefaultRenderDef): the look-at camera, identity matrices.</summary>
        public static RenderDef Default() { return Native.swDefaultRenderDef(); }

        /// <summary>A new 4 x 4 identity, column-major: the default of view and projection.</summary>
        public static float[] Identity() { return new float[] { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 }; }
    }

    [NativeStruct("swStats"), StructLayout(LayoutKind.Sequential, CharSet = CharSet.Ansi)]
    public struct Stats
    {
        public uint structSize;
        public uint particleCount, fluidCount, sandCount, dryCount, wetCount, overwetCount;
        public double waterTotal, waterInSand, waterEmitted, waterAdded, time;
        public ulong substepsTotal;
        public uint lastSubsteps;
        public float substepDt, maxSpeed;
        public WorldFlags flags;
        public float lastStepMs;
        [MarshalAs(UnmanagedType.ByValArray, SizeConst = 8)] public float[] passMs;
        public Backend backend;
        [MarshalAs(UnmanagedType.ByValTStr, SizeConst = 128)] public string renderer;
    }

    /// <summary>The C API, one to one. Prefer World, which checks every result.</summary>
    public static class Native
    {
        public const string Library = "sandwater";
        const CallingConvention C = CallingConvention.Cdecl;

        [DllImport(Library, CallingConvention = C)] public static extern uint swGetVersion();
        [DllImport(Library, CallingConvention = C)] public static extern IntPtr swGetVersionString();
        [DllImport(Library, CallingConvention = C)] public static extern IntPtr swGetLastError();
        [DllImport(Library, CallingConvention = C)] public static extern IntPtr swResultName(Result result);

        [DllImport(Library, CallingConvention = C)] public static extern ModelParams swDefaultModelParams(float particleRadius);
        [DllImport(Library, CallingConvention = C)] public static extern uint swGetParamCount();
        [DllImport(Library, CallingConvention = C)] public static extern Result swGetParamInfo(uint index, out ParamInfo outInfo);
        [DllImport(Library, CallingConvention = C, CharSet = CharSet.Ansi)]
        public static extern Result swModelParams_Get(ref ModelParams p, string name, out float outValue);
        [DllImport(Library, CallingConvention = C, CharSet = CharSet.Ansi)]
        public static extern Result swModelParams_Set(ref ModelParams p, string name, float value);

        [DllImport(Library, CallingConvention = C)] public static extern WorldDef swDefaultWorldDef();
        [DllImport(Library, CallingConvention = C)] public static extern Result swCreateWorld(ref WorldDef def, out WorldId outWorld);
        [DllImport(Library, CallingConvention = C)] public static extern Result swDestroyWorld(WorldId world);
        [DllImport(Library, CallingConvention = C)] public static extern int swWorld_IsValid(WorldId world);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_GetInfo(WorldId world, out WorldInfo outInfo);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_GetParams(WorldId world, out ModelParams outParams);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_SetParams(WorldId world, ref ModelParams p);

        [DllImport(Library, CallingConvention = C)] public static extern BoxDef swDefaultBoxDef();
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_AddSandBox(WorldId world, ref BoxDef def, out uint outAdded);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_AddWaterBox(WorldId world, ref BoxDef def, out uint outAdded);
        [DllImport(Library, CallingConvention = C)] public static extern ParticlesDef swDefaultParticlesDef();
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_AddParticles(WorldId world, ref ParticlesDef def, out uint outAdded);

        [DllImport(Library, CallingConvention = C)] public static extern FaucetDef swDefaultFaucetDef();
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_CreateFaucet(WorldId world, ref FaucetDef def, out EmitterId outEmitter);
        [DllImport(Library, CallingConvention = C)] public static extern Result swDestroyEmitter(EmitterId emitter);
        [DllImport(Library, CallingConvention = C)] public static extern int swEmitter_IsValid(EmitterId emitter);
        [DllImport(Library, CallingConvention = C)] public static extern Result swEmitter_SetEnabled(EmitterId emitter, int enabled);
        [DllImport(Library, CallingConvention = C)] public static extern Result swEmitter_SetPose(EmitterId emitter, Vec3 position, Vec3 direction);
        [DllImport(Library, CallingConvention = C)] public static extern Result swEmitter_SetRate(EmitterId emitter, float speed, float rate);
        [DllImport(Library, CallingConvention = C)] public static extern Result swEmitter_GetDef(EmitterId emitter, out FaucetDef outDef, out ulong outEmitted);

        [DllImport(Library, CallingConvention = C)] public static extern ColliderDef swDefaultColliderDef();
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_CreateCollider(WorldId world, ref ColliderDef def, out ColliderId outCollider);
        [DllImport(Library, CallingConvention = C)] public static extern Result swDestroyCollider(ColliderId collider);
        [DllImport(Library, CallingConvention = C)] public static extern int swCollider_IsValid(ColliderId collider);
        [DllImport(Library, CallingConvention = C)] public static extern Result swCollider_SetTransform(ColliderId collider, Vec3 position, Quat rotation);
        [DllImport(Library, CallingConvention = C)] public static extern Result swCollider_SetVelocity(ColliderId collider, Vec3 linearVelocity, Vec3 angularVelocity);
        [DllImport(Library, CallingConvention = C)] public static extern Result swCollider_GetDef(ColliderId collider, out ColliderDef outDef);
        [DllImport(Library, CallingConvention = C)] public static extern Result swCollider_GetForce(ColliderId collider, out Vec3 outForce, out Vec3 outTorque);

        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_Step(WorldId world, float dt, uint substeps);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_MapBuffer(WorldId world, BufferType type, out BufferView outView);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_UnmapBuffer(WorldId world, BufferType type);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_GetGLBuffer(WorldId world, BufferType type, out GLBufferView outView);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_RequestReadback(WorldId world, uint bufferMask);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_PollReadback(WorldId world, ref ReadbackInfo outInfo, out int outLanded);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_CopyReadback(WorldId world, BufferType type, IntPtr destination, uint capacity, out uint outCount);
        [DllImport(Library, CallingConvention = C)] public static extern RenderDef swDefaultRenderDef();
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_GetAutoCamera(WorldId world, float aspect, out RenderCamera outCamera);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_Render(WorldId world, ref RenderDef def, uint width, uint height);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_RenderImage(WorldId world, ref RenderDef def, uint width, uint height, [Out] byte[] rgba);
        [DllImport(Library, CallingConvention = C)] public static extern IntPtr swPassName(uint pass);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_GetStats(WorldId world, out Stats outStats);
        [DllImport(Library, CallingConvention = C)] public static extern Result swWorld_ClearFlags(WorldId world);
        [DllImport(Library, CallingConvention = C)]
        public static extern Result swWorld_SaveToMemory(WorldId world, [Out] byte[] buffer, ulong capacity, out ulong outSize);
        [DllImport(Library, CallingConvention = C, CharSet = CharSet.Ansi)]
        public static extern Result swWorld_Save(WorldId world, string path);
        [DllImport(Library, CallingConvention = C)] public static extern LoadDef swDefaultLoadDef();
        [DllImport(Library, CallingConvention = C)]
        public static extern Result swLoadWorldFromMemory(ref LoadDef def, byte[] data, ulong size, out WorldId outWorld);
        [DllImport(Library, CallingConvention = C, CharSet = CharSet.Ansi)]
        public static extern Result swLoadWorld(ref LoadDef def, string path, out WorldId outWorld);
        [DllImport(Library, CallingConvention = C)]
        public static extern Result swWorld_GetEmitters(WorldId world, [Out] EmitterId[] outIds, uint capacity, out uint outCount);
        [DllImport(Library, CallingConvention = C)]
        public static extern Result swWorld_GetColliders(WorldId world, [Out] ColliderId[] outIds, uint capacity, out uint outCount);

        [DllImport(Library, CallingConvention = C, CharSet = CharSet.Ansi)]
        public static extern Result swGetStructLayout(string structName, out uint outSize);
        [DllImport(Library, CallingConvention = C, CharSet = CharSet.Ansi)]
        public static extern Result swGetFieldOffset(string structName, string fieldName, out uint outOffset);
        [DllImport(Library, CallingConvention = C)] public static extern IntPtr swGetStructName(uint index);
        [DllImport(Library, CallingConvention = C, CharSet = CharSet.Ansi)]
        public static extern IntPtr swGetFieldName(string structName, uint index);

        /// <summary>The calling thread's last error text.</summary>
        public static string LastError { get { return Marshal.PtrToStringAnsi(swGetLastError()) ?? ""; } }
    }
}
