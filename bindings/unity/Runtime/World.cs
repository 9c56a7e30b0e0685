// The high-level C# API: the Python API's operations in .NET naming. Every native result is
// checked; an error becomes a SandWaterException carrying the code and the library's message, and
// (as in the C API) a failed call has changed nothing.
using System;
using System.Runtime.InteropServices;

namespace SandWater
{
    public class SandWaterException : Exception
    {
        public SandWaterException(Result code, string nativeMessage)
            : base(ResultName(code) + ": " + nativeMessage)
        {
            Code = code;
            NativeMessage = nativeMessage;
        }

        /// <summary>The swResult of the failed call.</summary>
        public Result Code { get; private set; }
        /// <summary>swGetLastError() right after the failed call.</summary>
        public string NativeMessage { get; private set; }

        public static string ResultName(Result code) { return Marshal.PtrToStringAnsi(Native.swResultName(code)) ?? code.ToString(); }

        /// <summary>Throws for any result but Ok, with the calling thread's last error.</summary>
        public static void Check(Result result)
        {
            if (result != Result.Ok) throw new SandWaterException(result, Native.LastError);
        }
    }

    /// <summary>Version and parameter tables of the loaded library.</summary>
    public static class Library
    {
        public static uint Version { get { return Native.swGetVersion(); } }
        public static string VersionString { get { return Marshal.PtrToStringAnsi(Native.swGetVersionString()); } }

        public static ParamInfo[] Parameters()
        {
            var all = new ParamInfo[Native.swGetParamCount()];
            for (uint i = 0; i < all.Length; ++i) SandWaterException.Check(Native.swGetParamInfo(i, out all[i]));
            return all;
        }

        public static string PassName(Pass pass) { return Marshal.PtrToStringAnsi(Native.swPassName((uint)pass)); }
    }

    /// <summary>
    /// A simulation world, called directly (any one thread at a time). Dispose it: a world holds
    /// native memory, worker threads and, on gl, GL objects, which the garbage collector cannot
    /// release on the right thread. Inside Unity's render loop use HostedWorld instead.
    /// </summary>
    public sealed class World : IDisposable
    {
        WorldId id;

        public World() : this(WorldDef.Default()) { }

        public World(WorldDef def)
        {
            SandWaterException.Check(Native.swCreateWorld(ref def, out id));
        }

        /// <summary>A world of the given backend and size, every other setting the library's default.</summary>
        public World(Backend backend, float particleRadius = 0.01f, uint maxParticles = 200000, uint threads = 0)
            : this(Def(backend, particleRadius, maxParticles, threads)) { }

        static WorldDef Def(Backend backend, float particleRadius, uint maxParticles, uint threads)
        {
            WorldDef def = WorldDef.Default();
            def.backend = backend;
            def.particleRadius = particleRadius;
            def.@params = ModelParams.Default(particleRadius);
            def.maxParticles = maxParticles;
            def.threadCount = threads;
            return def;
        }

        World(WorldId loaded) { id = loaded; }

        /// <summary>A world from a snapshot file (Save): it continues as the saved world would
        /// have. A damaged or foreign file throws with Result.InvalidSnapshot.</summary>
        public static World Load(string path) { return Load(path, LoadDef.Default()); }

        public static World Load(string path, LoadDef def)
        {
            WorldId loaded;
            SandWaterException.Check(Native.swLoadWorld(ref def, path, out loaded));
            return new World(loaded);
        }

        /// <summary>A world from a snapshot in memory (SaveToBytes).</summary>
        public static World FromBytes(byte[] snapshot) { return FromBytes(snapshot, LoadDef.Default()); }

        public static World FromBytes(byte[] snapshot, LoadDef def)
        {
            WorldId loaded;
            SandWaterException.Check(Native.swLoadWorldFromMemory(ref def, snapshot, snapshot == null ? 0ul : (ulong)snapshot.Length,
                                                                  out loaded));
            return new World(loaded);
        }

        /// <summary>Writes the whole world to a snapshot file (replaced whole).</summary>
        public void Save(string path) { SandWaterException.Check(Native.swWorld_Save(id, path)); }

        /// <summary>The whole world as a snapshot's bytes.</summary>
        public byte[] SaveToBytes()
        {
            ulong size;
            SandWaterException.Check(Native.swWorld_SaveToMemory(id, null, 0, out size));
            var bytes = new byte[size];
            SandWaterException.Check(Native.swWorld_SaveToMemory(id, bytes, size, out size));
            return bytes;
        }

        /// <summary>The world's live faucets (after Load, the saved world's), in slot order.</summary>
        public Faucet[] Faucets()
        {
            uint count;
            SandWaterException.Check(Native.swWorld_GetEmitters(id, null, 0, out count));
            var ids = new EmitterId[count];
            SandWaterException.Check(Native.swWorld_GetEmitters(id, ids, count, out count));
            var all = new Faucet[Math.Min(count, (uint)ids.Length)];
            for (int k = 0; k < all.Length; ++k) all[k] = new Faucet(ids[k]);
            return all;
        }

        /// <summary>The world's live colliders, in slot order.</summary>
        public Collider[] Colliders()
        {
            uint count;
            SandWaterException.Check(Native.swWorld_GetColliders(id, null, 0, out count));
            var ids = new ColliderId[count];
            SandWaterException.Check(Native.swWorld_GetColliders(id, ids, count, out count));
            var all = new Collider[Math.Min(count, (uint)ids.Length)];
            for (int k = 0; k < all.Length; ++k) all[k] = new Collider(ids[k]);
            return all;
        }

        public WorldId Id { get { return id; } }
        public bool IsValid { get { return Native.swWorld_IsValid(id) != 0; } }

        public WorldInfo Info
        {
            get
            {
                WorldInfo info;
                SandWaterException.Check(Native.swWorld_GetInfo(id, out info));
                return info;
            }
        }

        public ModelParams GetParams()
        {
            ModelParams p;
            SandWaterException.Check(Native.swWorld_GetParams(id, out p));
            return p;
        }

        /// <summary>Replaces all parameters between steps; every value is checked first.</summary>
        public void SetParams(ModelParams p) { SandWaterException.Check(Native.swWorld_SetParams(id, ref p)); }

        /// <summary>One parameter by the paper's name, e.g. "k_p".</summary>
        public float GetParam(string name)
        {
            ModelParams p = GetParams();
            float value;
            SandWaterException.Check(Native.swModelParams_Get(ref p, name, out value));
            return value;
        }

        public void SetParam(string name, float value)
        {
            ModelParams p = GetParams();
            SandWaterException.Check(Native.swModelParams_Set(ref p, name, value));
            SetParams(p);
        }

        /// <summary>Grains filling [lo, hi], in a seeded random packing (or the lattice, by
        /// <paramref name="packing"/>); returns how many were added.</summary>
        public int AddSandBox(Vec3 lo, Vec3 hi, float wetness = 0f, Vec3 velocity = default(Vec3),
                              Packing packing = Packing.Random)
        {
            BoxDef box = BoxDef.Default();
            box.lo = lo;
            box.hi = hi;
            box.velocity = velocity;
            box.wetness = wetness;
            box.packing = packing;
            uint added;
            SandWaterException.Check(Native.swWorld_AddSandBox(id, ref box, out added));
            return (int)added;
        }

        /// <summary>Fluid particles filling [lo, hi]; returns how many were added.</summary>
        public int AddWaterBox(Vec3 lo, Vec3 hi, Vec3 velocity = default(Vec3))
        {
            BoxDef box = BoxDef.Default();
            box.lo = lo;
            box.hi = hi;
            box.velocity = velocity;
            uint added;
            SandWaterException.Check(Native.swWorld_AddWaterBox(id, ref box, out added));
            return (int)added;
        }

        /// <summary>Explicit particles of one phase: positions (and velocities) hold x, y, z per particle.</summary>
        public int AddParticles(float[] positions, float[] velocities = null, Phase phase = Phase.Sand, float[] wetness = null)
        {
            if (positions != null && positions.Length % 3 != 0)
                throw new SandWaterException(Result.InvalidArgument, "AddParticles: positions must hold 3 floats per particle");
            int n = positions == null ? 0 : positions.Length / 3;
            if (velocities != null && velocities.Length != 3 * n)
                throw new SandWaterException(Result.InvalidArgument, "AddParticles: velocities must hold 3 floats per particle");
            if (wetness != null && wetness.Length != n)
                throw new SandWaterException(Result.InvalidArgument, "AddParticles: wetness must hold 1 float per particle");
            using (var p = new Pin(positions))
            using (var v = new Pin(velocities))
            using (var w = new Pin(wetness))
            {
                ParticlesDef def = ParticlesDef.Default();
                def.phase = phase;
                def.count = (uint)n;
                def.positions = p.Address;
                def.velocities = v.Address;
                def.wetness = w.Address;
                uint added;
                SandWaterException.Check(Native.swWorld_AddParticles(id, ref def, out added));
                return (int)added;
            }
        }

        /// <summary>A faucet: rate in particles per second, speed in m/s, radius of the nozzle in m.</summary>
        public Faucet AddFaucet(Vec3 position, Vec3 direction, float speed, float radius, float rate)
        {
            FaucetDef def = FaucetDef.Default();
            def.position = position;
            def.direction = direction;
            def.speed = speed;
            def.radius = radius;
            def.rate = rate;
            return AddFaucet(def);
        }

        public Faucet AddFaucet(FaucetDef def)
        {
            EmitterId emitter;
            SandWaterException.Check(Native.swWorld_CreateFaucet(id, ref def, out emitter));
            return new Faucet(emitter);
        }

        public Collider AddCollider(Shape shape, Vec3 position, Quat? rotation = null, Vec3 halfExtents = default(Vec3),
                                    float radius = 0f, float halfHeight = 0f, bool kinematic = false,
                                    Vec3 linearVelocity = default(Vec3), Vec3 angularVelocity = default(Vec3))
        {
            ColliderDef def = ColliderDef.Default();
            def.shape = shape;
            def.position = position;
            def.rotation = rotation ?? Quat.Identity;
            def.halfExtents = halfExtents;
            def.radius = radius;
            def.halfHeight = halfHeight;
            def.kinematic = kinematic ? 1 : 0;
            def.linearVelocity = linearVelocity;
            def.angularVelocity = angularVelocity;
            return AddCollider(def);
        }

        public Collider AddCollider(ColliderDef def)
        {
            ColliderId collider;
            SandWaterException.Check(Native.swWorld_CreateCollider(id, ref def, out collider));
            return new Collider(collider);
        }

        /// <summary>Advances dt seconds; substeps 0 chooses them for stability.</summary>
        public void Step(float dt, uint substeps = 0) { SandWaterException.Check(Native.swWorld_Step(id, dt, substeps)); }

        public Stats GetStats()
        {
            Stats s;
            SandWaterException.Check(Native.swWorld_GetStats(id, out s));
            return s;
        }

        public void ClearFlags() { SandWaterException.Check(Native.swWorld_ClearFlags(id)); }

        /// <summary>The GL buffer that holds an array now (gl backend only), in the world's context.</summary>
        public GLBufferView GetGLBuffer(BufferType type)
        {
            GLBufferView view;
            SandWaterException.Check(Native.swWorld_GetGLBuffer(id, type, out view));
            return view;
        }

        // The asynchronous read-back (swWorld_RequestReadback): copies that land later without a wait.
        /// <summary>Queues a read-back of the buffers in mask (bits 1 &lt;&lt; BufferType). False when two are in flight already.</summary>
        public bool RequestReadback(uint mask)
        {
            Result r = Native.swWorld_RequestReadback(id, mask);
            if (r == Result.NotReady) return false;
            SandWaterException.Check(r);
            return true;
        }

        /// <summary>Whether the oldest read-back in flight landed (it is then the current one); never waits.</summary>
        public bool PollReadback(out ReadbackInfo info)
        {
            info = new ReadbackInfo();
            info.structSize = (uint)Marshal.SizeOf(typeof(ReadbackInfo));
            int landed;
            SandWaterException.Check(Native.swWorld_PollReadback(id, ref info, out landed));
            return landed != 0;
        }

        /// <summary>A buffer of the current read-back, packed, into destination (elements: floats for
        /// positions (3 a particle) and the like, bytes for phase, uints for ids); returns the particle count.</summary>
        public uint CopyReadback(BufferType type, Array destination)
        {
            uint count;
            SandWaterException.Check(Native.swWorld_CopyReadback(id, type, IntPtr.Zero, 0, out count));
            if (destination == null) return count;
            uint perParticle = type == BufferType.Phase ? 1u : type == BufferType.Positions || type == BufferType.Velocities ||
                                                                 type == BufferType.AngularVelocities ? 12u : 4u;
            if ((long)Buffer.ByteLength(destination) < (long)count * perParticle)
                throw new SandWaterException(Result.Capacity, "CopyReadback: the destination holds fewer than " + count + " particles");
            GCHandle pin = GCHandle.Alloc(destination, GCHandleType.Pinned);
            try
            {
                SandWaterException.Check(Native.swWorld_CopyReadback(id, type, pin.AddrOfPinnedObject(), count, out count));
            }
            finally { pin.Free(); }
            return count;
        }

        // Copies of the particle arrays at this moment (particle order changes every step; ids follow).
        public float[] CopyPositions() { return CopyFloats(BufferType.Positions, 3); }
        public float[] CopyVelocities() { return CopyFloats(BufferType.Velocities, 3); }
        public float[] CopyAngularVelocities() { return CopyFloats(BufferType.AngularVelocities, 3); }
        public float[] CopyWetness() { return CopyFloats(BufferType.Wetness, 1); }
        public float[] CopyRadius() { return CopyFloats(BufferType.Radius, 1); }

        public byte[] CopyPhase()
        {
            byte[] raw; uint count, stride;
            Map(BufferType.Phase, out raw, out count, out stride);
            var result = new byte[count];
            for (int i = 0; i < count; ++i) result[i] = raw[i * stride];
            return result;
        }

        public uint[] CopyIds()
        {
            byte[] raw; uint count, stride;
            Map(BufferType.Ids, out raw, out count, out stride);
            var result = new uint[count];
            for (int i = 0; i < count; ++i) result[i] = BitConverter.ToUInt32(raw, (int)(i * stride));
            return result;
        }

        float[] CopyFloats(BufferType type, int components)
        {
            byte[] raw; uint count, stride;
            Map(type, out raw, out count, out stride);
            var result = new float[count * components];
            for (int i = 0; i < count; ++i) Buffer.BlockCopy(raw, (int)(i * stride), result, i * components * 4, components * 4);
            return result;
        }

        // Maps, copies the raw bytes once, unmaps: the copy can never dangle, and the world may step again.
        void Map(BufferType type, out byte[] raw, out uint count, out uint stride)
        {
            BufferView view;
            SandWaterException.Check(Native.swWorld_MapBuffer(id, type, out view));
            try
            {
                count = view.count;
                stride = view.stride;
                raw = new byte[(long)count * stride];
                if (raw.Length > 0) Marshal.Copy(view.data, raw, 0, raw.Length);
            }
            finally
            {
                Native.swWorld_UnmapBuffer(id, type);
            }
        }

        public void Dispose()
        {
            if (id.index1 != 0) Native.swDestroyWorld(id);
            id = default(WorldId);
        }

        // Pins an array for the length of a native call.
        struct Pin : IDisposable
        {
            GCHandle handle;
            public Pin(Array array) { handle = array == null ? default(GCHandle) : GCHandle.Alloc(array, GCHandleType.Pinned); }
            public IntPtr Address { get { return handle.IsAllocated ? handle.AddrOfPinnedObject() : IntPtr.Zero; } }
            public void Dispose() { if (handle.IsAllocated) handle.Free(); }
        }
    }

    public sealed class Faucet
    {
        internal Faucet(EmitterId id) { Id = id; }
        public EmitterId Id { get; private set; }
        public bool IsValid { get { return Native.swEmitter_IsValid(Id) != 0; } }
        public void SetEnabled(bool enabled) { SandWaterException.Check(Native.swEmitter_SetEnabled(Id, enabled ? 1 : 0)); }
        public void SetPose(Vec3 position, Vec3 direction) { SandWaterException.Check(Native.swEmitter_SetPose(Id, position, direction)); }
        public void SetRate(float speed, float rate) { SandWaterException.Check(Native.swEmitter_SetRate(Id, speed, rate)); }
        public FaucetDef GetDef()
        {
            FaucetDef def; ulong emitted;
            SandWaterException.Check(Native.swEmitter_GetDef(Id, out def, out emitted));
            return def;
        }
        /// <summary>Particles emitted in all.</summary>
        public ulong Emitted
        {
            get
            {
                FaucetDef def; ulong emitted;
                SandWaterException.Check(Native.swEmitter_GetDef(Id, out def, out emitted));
                return emitted;
            }
        }
        public void Destroy() { SandWaterException.Check(Native.swDestroyEmitter(Id)); }
    }

    public sealed class Collider
    {
        internal Collider(ColliderId id) { Id = id; }
        public ColliderId Id { get; private set; }
        public bool IsValid { get { return Native.swCollider_IsValid(Id) != 0; } }
        public void SetTransform(Vec3 position, Quat rotation) { SandWaterException.Check(Native.swCollider_SetTransform(Id, position, rotation)); }
        public void SetVelocity(Vec3 linear, Vec3 angular) { SandWaterException.Check(Native.swCollider_SetVelocity(Id, linear, angular)); }
        public ColliderDef GetDef()
        {
            ColliderDef def;
            SandWaterException.Check(Native.swCollider_GetDef(Id, out def));
            return def;
        }
        /// <summary>The force ON the collider BY the particles (N) and their torque about its
        /// position (N m), averaged over the last step; zero before the first.</summary>
        public void GetForce(out Vec3 force, out Vec3 torque)
        {
            SandWaterException.Check(Native.swCollider_GetForce(Id, out force, out torque));
        }
        public Vec3 Force { get { Vec3 f, t; GetForce(out f, out t); return f; } }
        public Vec3 Torque { get { Vec3 f, t; GetForce(out f, out t); return t; } }
        public void Destroy() { SandWaterException.Check(Native.swDestroyCollider(Id)); }
    }
}
