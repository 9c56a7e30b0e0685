// The data path of a hosted world's draw under any graphics API (SandWater.Unity.SandWaterDataDraw):
// the latest snapshot's positions, radius, wetness and phase (swUnity_CopyBuffer, packed) copied into
// managed arrays, then into one array of SnapshotParticle, grains first, then water, that goes
// whole into one GraphicsBuffer. Nothing here needs UnityEngine, so the tests feed it arrays.
using System;
using System.Runtime.InteropServices;

namespace SandWater
{
    /// <summary>
    /// Where SnapshotBuffers reads from: a hosted world's snapshot (HostedWorld), or anything with
    /// swUnity_CopyBuffer's contract (the tests' arrays).
    /// </summary>
    public interface ISnapshotSource
    {
        /// <summary>The buffers in the snapshot from the next publish on (bits 1u &lt;&lt; BufferType).</summary>
        uint ReadbackMask { get; }
        /// <summary>As swUnity_SetReadback; throws SandWaterException on failure.</summary>
        void SetReadbackMask(uint mask);
        /// <summary>
        /// As swUnity_CopyBuffer: the snapshot's particle count in count; destination zero asks for the
        /// count only; capacity (particles) below the count: Result.Capacity, nothing copied.
        /// </summary>
        Result CopyBuffer(BufferType type, IntPtr destination, uint capacity, out uint count);
    }

    /// <summary>
    /// One particle as the shaders read it (StructuredBuffer&lt;SandWaterParticle&gt; in
    /// Runtime/Shaders/SandWaterParticles.cginc): the position in the simulation's space (m), the
    /// radius (m), the wetness, the phase (Phase.Sand or Phase.Fluid). 24 bytes, no padding.
    /// </summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct SnapshotParticle
    {
        public float x, y, z;
        public float radius;
        public float wetness;
        public uint phase;
    }

    /// <summary>
    /// Copies a snapshot into one interleaved array per frame. Interleaved (one buffer, one upload, one
    /// binding) and partitioned by phase (grains at [0, SandCount), water at [SandCount, Count), each in
    /// the snapshot's order) so that each draw covers its own particles only: the grains' instance
    /// count is the number of grains. Arrays grow by doubling, only when a snapshot outgrows them.
    /// </summary>
    public sealed class SnapshotBuffers
    {
        /// <summary>The buffers read: positions, wetness, radius, phase.</summary>
        public const uint ReadbackMask = (1u << (int)BufferType.Positions) | (1u << (int)BufferType.Wetness) |
                                         (1u << (int)BufferType.Radius) | (1u << (int)BufferType.Phase);
        /// <summary>Bytes per SnapshotParticle: the GraphicsBuffer's stride.</summary>
        public const int Stride = 24;
        /// <summary>The first capacity (particles); each growth doubles it.</summary>
        public const int InitialCapacity = 1024;
        // The four copies read whatever snapshot is the latest at each call; a publish in between that
        // changes the count is caught (the counts differ) and the copy is made again, this many times at most.
        const int MaxAttempts = 3;

        readonly ISnapshotSource source;
        float[] positions = new float[0], radius = new float[0], wetness = new float[0];
        byte[] phase = new byte[0];
        SnapshotParticle[] particles = new SnapshotParticle[0];
        int capacity;

        public SnapshotBuffers(ISnapshotSource source)
        {
            if (source == null) throw new ArgumentNullException("source");
            this.source = source;
            Grow(InitialCapacity);
        }

        public ISnapshotSource Source { get { return source; } }
        /// <summary>Particles the arrays hold room for (Particles.Length).</summary>
        public int Capacity { get { return capacity; } }
        /// <summary>Grains then water: the first Count are this frame's, the rest stale.</summary>
        public SnapshotParticle[] Particles { get { return particles; } }
        public int Count { get; private set; }
        public int SandCount { get; private set; }
        public int FluidCount { get; private set; }
        /// <summary>The particles' centres span [CentreMin, CentreMax] in the simulation's space (m).</summary>
        public Vec3 CentreMin { get; private set; }
        public Vec3 CentreMax { get; private set; }
        /// <summary>The largest radius copied (m).</summary>
        public float MaxRadius { get; private set; }
        /// <summary>
        /// Why the last Refresh found nothing: Result.NotReady (the world has not run yet),
        /// Result.NotMapped (the readback mask reaches the snapshot at the next publish), StaleId (a
        /// destroyed world), ...; Result.Ok after a copy (Count may still be 0).
        /// </summary>
        public Result LastResult { get; private set; }

        /// <summary>
        /// Asks for the readback this needs (once: added to the source's mask where missing), then
        /// copies the latest snapshot. False: nothing to draw (no snapshot yet, an error, or no particles).
        /// </summary>
        public bool Refresh()
        {
            Count = SandCount = FluidCount = 0;
            int copied;
            LastResult = Copy(out copied);
            if (LastResult != Result.Ok) return false;
            Build(copied);
            return Count > 0;
        }

        /// <summary>The capacity after growing from `current` to hold `needed`: doubled from InitialCapacity.</summary>
        public static int GrownCapacity(int current, int needed)
        {
            int c = Math.Max(current, InitialCapacity);
            while (c < needed) c = c > int.MaxValue / 2 ? needed : 2 * c;
            return c;
        }

        Result Copy(out int copied)
        {
            copied = 0;
            try
            {
                uint mask = source.ReadbackMask;
                if ((mask & ReadbackMask) != ReadbackMask) source.SetReadbackMask(mask | ReadbackMask);
            }
            catch (SandWaterException e)
            {
                return e.Code;
            }
            for (int attempt = 1; ; ++attempt)
            {
                uint p = 0, r = 0, w = 0, f = 0;
                Result res = CopyStream(BufferType.Positions, positions, out p);
                if (res == Result.Ok) res = CopyStream(BufferType.Radius, radius, out r);
                if (res == Result.Ok) res = CopyStream(BufferType.Wetness, wetness, out w);
                if (res == Result.Ok) res = CopyStream(BufferType.Phase, phase, out f);
                if (res == Result.Capacity && attempt < MaxAttempts)
                {
                    uint needed;  // a newer snapshot outgrew the arrays: make room, copy again
                    res = source.CopyBuffer(BufferType.Positions, IntPtr.Zero, 0, out needed);
                    if (res != Result.Ok) return res;
                    Grow(GrownCapacity(capacity, (int)Math.Min(needed, (uint)int.MaxValue)));
                    continue;
                }
                if (res != Result.Ok) return res;
                uint least = Math.Min(Math.Min(p, r), Math.Min(w, f));
                if ((least == p && least == r && least == w && least == f) || attempt == MaxAttempts)
                {
                    copied = (int)Math.Min(least, (uint)capacity);  // still mixed at the last attempt: the common part
                    return Result.Ok;
                }
            }
        }

        Result CopyStream(BufferType type, Array destination, out uint count)
        {
            GCHandle h = GCHandle.Alloc(destination, GCHandleType.Pinned);
            try
            {
                return source.CopyBuffer(type, h.AddrOfPinnedObject(), (uint)capacity, out count);
            }
            finally
            {
                h.Free();
            }
        }

        void Grow(int newCapacity)
        {
            if (newCapacity <= capacity) return;
            capacity = newCapacity;
            positions = new float[3 * capacity];
            radius = new float[capacity];
            wetness = new float[capacity];
            phase = new byte[capacity];
            particles = new SnapshotParticle[capacity];
        }

        // One pass to count each phase, one to place each particle and measure the bounds.
        void Build(int n)
        {
            int sand = 0, fluid = 0;
            for (int i = 0; i < n; ++i)
            {
                if (phase[i] == (byte)Phase.Sand) ++sand;
                else if (phase[i] == (byte)Phase.Fluid) ++fluid;
            }
            int nextSand = 0, nextFluid = sand;
            float minX = float.MaxValue, minY = float.MaxValue, minZ = float.MaxValue;
            float maxX = -float.MaxValue, maxY = -float.MaxValue, maxZ = -float.MaxValue, maxR = 0f;
            for (int i = 0; i < n; ++i)
            {
                byte ph = phase[i];
                int at;
                if (ph == (byte)Phase.Sand) at = nextSand++;
                else if (ph == (byte)Phase.Fluid) at = nextFluid++;
                else continue;  // no phase the draws know
                float x = positions[3 * i], y = positions[3 * i + 1], z = positions[3 * i + 2], r = radius[i];
                particles[at] = new SnapshotParticle { x = x, y = y, z = z, radius = r, wetness = wetness[i], phase = ph };
                if (x < minX) minX = x;
                if (y < minY) minY = y;
                if (z < minZ) minZ = z;
                if (x > maxX) maxX = x;
                if (y > maxY) maxY = y;
                if (z > maxZ) maxZ = z;
                if (r > maxR) maxR = r;
            }
            SandCount = sand;
            FluidCount = fluid;
            Count = sand + fluid;
            CentreMin = Count > 0 ? new Vec3(minX, minY, minZ) : default(Vec3);
            CentreMax = Count > 0 ? new Vec3(maxX, maxY, maxZ) : default(Vec3);
            MaxRadius = maxR;
        }
    }
}
