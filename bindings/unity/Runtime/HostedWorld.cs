// A world hosted by the Unity plugin: made and changed from the main thread, run on the render
// thread by the plugin's events, read back from the snapshot the render thread publishes
// (sandwater_unity.h, "Threading"). Nothing here needs UnityEngine; Runtime/Unity/ issues the events.
using System;
using System.Runtime.InteropServices;

namespace SandWater
{
    public sealed class HostedWorld : IDisposable, ISnapshotSource
    {
        UnityWorldId id;
        uint readbackMask;

        /// <summary>Checks def now; the world is created on the render thread at the next plugin event.</summary>
        public HostedWorld(WorldDef def)
        {
            SandWaterException.Check(NativeUnity.swUnity_CreateWorld(ref def, out id));
            Params = def.@params;
        }

        /// <summary>Wraps a handle without creating a world (the tests: without Unity no plugin makes one).</summary>
        internal HostedWorld(UnityWorldId existing) { id = existing; }
        internal HostedWorld(UnityWorldId existing, ModelParams knownParams) { id = existing; Params = knownParams; }

        /// <summary>
        /// The model parameters given at creation or by the last SetParams (queued: one the render thread
        /// refuses is not undone here, see Status); null for a wrapped handle. The data draw reads
        /// w_threshold and w_max here.
        /// </summary>
        public ModelParams? Params { get; private set; }

        public UnityWorldId Id { get { return id; } }
        public bool IsValid { get { return NativeUnity.swUnity_IsValid(id) != 0; } }

        public static UnityPluginInfo PluginInfo
        {
            get
            {
                UnityPluginInfo info;
                SandWaterException.Check(NativeUnity.swUnity_GetPluginInfo(out info));
                return info;
            }
        }

        /// <summary>What the render thread did with this world: state, counters, the last errors.</summary>
        public UnityWorldStatus Status
        {
            get
            {
                UnityWorldStatus s;
                SandWaterException.Check(NativeUnity.swUnity_GetStatus(id, out s));
                return s;
            }
        }

        /// <summary>Throws the last error of a queued command, step or creation, if any since the last call.</summary>
        public void ThrowIfFailed()
        {
            UnityWorldStatus s = Status;
            if (s.state == UnityWorldState.Failed || s.state == UnityWorldState.Lost)
                throw new SandWaterException(Result.BackendUnavailable, s.reason);
            if (s.commandsFailed + s.stepsFailed > reportedFailures)
            {
                reportedFailures = s.commandsFailed + s.stepsFailed;
                throw new SandWaterException(s.lastError, s.lastErrorMessage);
            }
        }
        uint reportedFailures;

        // Queued commands: their form is checked now, the rest on the render thread (see Status).
        public void AddSandBox(Vec3 lo, Vec3 hi, float wetness = 0f, Vec3 velocity = default(Vec3),
                               Packing packing = Packing.Random)
        {
            BoxDef box = BoxDef.Default();
            box.lo = lo; box.hi = hi; box.velocity = velocity; box.wetness = wetness; box.packing = packing;
            SandWaterException.Check(NativeUnity.swUnity_AddSandBox(id, ref box));
        }

        public void AddWaterBox(Vec3 lo, Vec3 hi, Vec3 velocity = default(Vec3))
        {
            BoxDef box = BoxDef.Default();
            box.lo = lo; box.hi = hi; box.velocity = velocity;
            SandWaterException.Check(NativeUnity.swUnity_AddWaterBox(id, ref box));
        }

        public void AddParticles(float[] positions, float[] velocities = null, Phase phase = Phase.Sand, float[] wetness = null)
        {
            int n = positions == null ? 0 : positions.Length / 3;
            GCHandle p = positions == null ? default(GCHandle) : GCHandle.Alloc(positions, GCHandleType.Pinned);
            GCHandle v = velocities == null ? default(GCHandle) : GCHandle.Alloc(velocities, GCHandleType.Pinned);
            GCHandle w = wetness == null ? default(GCHandle) : GCHandle.Alloc(wetness, GCHandleType.Pinned);
            try
            {
                if ((positions != null && positions.Length % 3 != 0) || (velocities != null && velocities.Length != 3 * n) ||
                    (wetness != null && wetness.Length != n))
                    throw new SandWaterException(Result.InvalidArgument, "AddParticles: array lengths do not match the particle count");
                ParticlesDef def = ParticlesDef.Default();
                def.phase = phase;
                def.count = (uint)n;
                def.positions = p.IsAllocated ? p.AddrOfPinnedObject() : IntPtr.Zero;
                def.velocities = v.IsAllocated ? v.AddrOfPinnedObject() : IntPtr.Zero;
                def.wetness = w.IsAllocated ? w.AddrOfPinnedObject() : IntPtr.Zero;
                SandWaterException.Check(NativeUnity.swUnity_AddParticles(id, ref def));  // copied now
            }
            finally
            {
                if (p.IsAllocated) p.Free();
                if (v.IsAllocated) v.Free();
                if (w.IsAllocated) w.Free();
            }
        }

        /// <summary>Returns the faucet's handle in this world (1, 2, ...).</summary>
        public uint AddFaucet(Vec3 position, Vec3 direction, float speed, float radius, float rate)
        {
            FaucetDef def = FaucetDef.Default();
            def.position = position; def.direction = direction; def.speed = speed; def.radius = radius; def.rate = rate;
            uint faucet;
            SandWaterException.Check(NativeUnity.swUnity_CreateFaucet(id, ref def, out faucet));
            return faucet;
        }

        /// <summary>Applies enabled, position, direction, speed and rate of def.</summary>
        public void SetFaucet(uint faucet, FaucetDef def) { SandWaterException.Check(NativeUnity.swUnity_SetFaucet(id, faucet, ref def)); }
        public void DestroyFaucet(uint faucet) { SandWaterException.Check(NativeUnity.swUnity_DestroyFaucet(id, faucet)); }

        /// <summary>Returns the collider's handle in this world (1, 2, ...).</summary>
        public uint AddCollider(ColliderDef def)
        {
            uint collider;
            SandWaterException.Check(NativeUnity.swUnity_CreateCollider(id, ref def, out collider));
            return collider;
        }

        public void SetColliderTransform(uint collider, Vec3 position, Quat rotation)
        {
            SandWaterException.Check(NativeUnity.swUnity_SetColliderTransform(id, collider, position, rotation));
        }

        public void SetColliderVelocity(uint collider, Vec3 linear, Vec3 angular)
        {
            SandWaterException.Check(NativeUnity.swUnity_SetColliderVelocity(id, collider, linear, angular));
        }

        public void DestroyCollider(uint collider) { SandWaterException.Check(NativeUnity.swUnity_DestroyCollider(id, collider)); }
        public void SetParams(ModelParams p)
        {
            SandWaterException.Check(NativeUnity.swUnity_SetParams(id, ref p));
            Params = p;
        }

        /// <summary>The buffers the render thread copies into the snapshot after each change (replaces the mask).</summary>
        public void SetReadback(params BufferType[] types)
        {
            uint mask = 0;
            foreach (BufferType t in types) mask |= 1u << (int)t;
            SetReadbackMask(mask);
        }

        /// <summary>The mask last set through this object (bits 1u &lt;&lt; BufferType); 0 at first.</summary>
        public uint ReadbackMask { get { return readbackMask; } }

        /// <summary>swUnity_SetReadback: takes effect at the render thread's next publish.</summary>
        public void SetReadbackMask(uint mask)
        {
            SandWaterException.Check(NativeUnity.swUnity_SetReadback(id, mask));
            readbackMask = mask;
        }

        /// <summary>swUnity_CopyBuffer as it is (ISnapshotSource; SnapshotBuffers pins the arrays).</summary>
        public Result CopyBuffer(BufferType type, IntPtr destination, uint capacity, out uint count)
        {
            return NativeUnity.swUnity_CopyBuffer(id, type, destination, capacity, out count);
        }

        /// <summary>The stats of the last snapshot (Result.NotReady before the render thread ran the world).</summary>
        public Stats GetStats()
        {
            Stats s;
            SandWaterException.Check(NativeUnity.swUnity_GetStats(id, out s));
            return s;
        }

        public float[] CopyPositions() { return Copy<float>(BufferType.Positions, 3); }
        public float[] CopyVelocities() { return Copy<float>(BufferType.Velocities, 3); }
        public float[] CopyWetness() { return Copy<float>(BufferType.Wetness, 1); }
        public float[] CopyRadius() { return Copy<float>(BufferType.Radius, 1); }
        public byte[] CopyPhase() { return Copy<byte>(BufferType.Phase, 1); }
        public uint[] CopyIds() { return Copy<uint>(BufferType.Ids, 1); }

        T[] Copy<T>(BufferType type, int perParticle) where T : struct
        {
            for (;;)
            {
                uint count;
                SandWaterException.Check(NativeUnity.swUnity_CopyBuffer(id, type, IntPtr.Zero, 0, out count));
                var result = new T[count * perParticle];
                GCHandle h = GCHandle.Alloc(result, GCHandleType.Pinned);
                try
                {
                    Result r = NativeUnity.swUnity_CopyBuffer(id, type, h.AddrOfPinnedObject(), count, out count);
                    if (r == Result.Capacity) continue;  // a newer snapshot grew in between: ask again
                    SandWaterException.Check(r);
                    if (result.Length == count * perParticle) return result;
                    var exact = new T[count * perParticle];  // it shrank: copy only what it holds
                    Array.Copy(result, exact, exact.Length);
                    return exact;
                }
                finally
                {
                    h.Free();
                }
            }
        }

        /// <summary>Data for a Step event; pass it pinned (PinnedRing) to IssuePluginEventAndData.</summary>
        public UnityStepData StepData(float dt, uint substeps = 0)
        {
            var d = new UnityStepData();
            d.structSize = (uint)Marshal.SizeOf(typeof(UnityStepData));
            d.world = id;
            d.dt = dt;
            d.substeps = substeps;
            return d;
        }

        /// <summary>Data for a Draw event with a look-at camera; width = height = 0 draws over the current viewport.</summary>
        public UnityDrawData DrawData(UnityCamera camera, int width = 0, int height = 0)
        {
            var d = new UnityDrawData();
            d.structSize = (uint)Marshal.SizeOf(typeof(UnityDrawData));
            d.world = id;
            d.camera = camera;
            d.width = width;
            d.height = height;
            d.view = RenderDef.Identity();  // the defaults of the engine-camera fields, as swDefaultRenderDef's
            d.projection = RenderDef.Identity();
            return d;
        }

        /// <summary>
        /// Data for a Draw event in Unity's frame: view (simulation -> view) and projection, 16 floats each,
        /// column-major, OpenGL's convention; drawn over the current viewport, depth-tested against the
        /// depth buffer bound. SandWater.Unity.SandWaterEvents.EngineDrawData makes them from a Camera.
        /// </summary>
        public UnityDrawData EngineDrawData(float[] view, float[] projection, DepthConvention depthConvention,
                                            bool linearOutput, uint sceneColourTexture = 0)
        {
            if (view == null || view.Length != 16 || projection == null || projection.Length != 16)
                throw new SandWaterException(Result.InvalidArgument, "EngineDrawData: view and projection need 16 floats each");
            UnityDrawData d = DrawData(default(UnityCamera));
            d.engineCamera = 1;
            d.view = (float[])view.Clone();
            d.projection = (float[])projection.Clone();
            d.depthConvention = depthConvention;
            d.sceneColourTexture = sceneColourTexture;
            d.linearOutput = linearOutput ? 1 : 0;
            return d;
        }

        /// <summary>The handle goes stale now; the render thread destroys the world at its next event.</summary>
        public void Dispose()
        {
            if (id.index1 != 0) NativeUnity.swUnity_DestroyWorld(id);
            id = default(UnityWorldId);
        }
    }

    /// <summary>
    /// A few structs used in turn, for event data: the render thread reads an event's data when it
    /// runs the event, maybe a frame later, so the main thread must not overwrite that one meanwhile.
    /// With N slots a slot is reused only after N - 1 newer events. The slots are one block of
    /// unmanaged memory (AllocHGlobal, consecutive, in the C layout), so structs with arrays
    /// (UnityDrawData's matrices) fit too; it never moves and stays until Dispose.
    /// </summary>
    public sealed class PinnedRing<T> : IDisposable where T : struct
    {
        readonly int size, stride;
        IntPtr block;
        int next;

        public PinnedRing(int size = 4)
        {
            if (size < 2) throw new ArgumentOutOfRangeException("size", "a ring needs at least 2 slots");
            this.size = size;
            stride = Marshal.SizeOf(typeof(T));
            block = Marshal.AllocHGlobal(size * stride);
            for (int i = 0; i < size * stride; ++i) Marshal.WriteByte(block, i, 0);
        }

        public int Size { get { return size; } }
        public bool IsDisposed { get { return block == IntPtr.Zero; } }

        /// <summary>Stores value in the next slot and returns its address, valid until Dispose.</summary>
        public IntPtr Push(T value)
        {
            if (block == IntPtr.Zero) throw new ObjectDisposedException("PinnedRing");
            IntPtr slot = new IntPtr(block.ToInt64() + (long)next * stride);
            next = (next + 1) % size;
            Marshal.StructureToPtr(value, slot, false);  // T holds no pointers of its own to free
            return slot;
        }

        public void Dispose()
        {
            if (block != IntPtr.Zero) Marshal.FreeHGlobal(block);
            block = IntPtr.Zero;
        }
    }
}
