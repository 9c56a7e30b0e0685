// The C# bindings under Mono, against the built libsandwater (no Unity): every mirrored struct's
// size and field offsets against the library's own (swGetStructLayout / swGetFieldOffset), a cpu
// world with sand and a faucet stepped and read back, and errors coming back as exceptions that
// carry the library's message; the Unity components against the stand-in (the plugin's draw, the
// data draw from a fake snapshot, which draw is picked). Ends with "N passed, N failed"; exit status
// 0 only if none failed.
using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using System.Runtime.InteropServices;
using SandWater;
using SandWater.Unity;
using UnityEngine;
using UnityEngine.Rendering;

static class SandWaterTests
{
    static int passed, failed;

    static void Check(bool ok, string what)
    {
        if (ok) { ++passed; return; }
        ++failed;
        Console.WriteLine("FAILED: " + what);
    }

    static void Near(double a, double b, double tolerance, string what)
    {
        Check(Math.Abs(a - b) <= tolerance, what + ": " + a + " vs " + b);
    }

    // The call must throw a SandWaterException with this code and a message naming `mentions`.
    static void Throws(Result code, string mentions, Action call, string what)
    {
        try
        {
            call();
            Check(false, what + ": no exception");
        }
        catch (SandWaterException e)
        {
            Check(e.Code == code, what + ": code " + e.Code + ", expected " + code + " (" + e.NativeMessage + ")");
            Check(e.NativeMessage.Contains(mentions), what + ": message \"" + e.NativeMessage + "\" names " + mentions);
            Check(e.Message.Contains(e.NativeMessage), what + ": Message carries the native text");
        }
    }

    static string NativeString(IntPtr p) { return p == IntPtr.Zero ? null : Marshal.PtrToStringAnsi(p); }

    static void StructLayouts()
    {
        var mirrored = typeof(World).Assembly.GetTypes()
            .Where(t => t.IsValueType && t.GetCustomAttributes(typeof(NativeStructAttribute), false).Length > 0)
            .ToDictionary(t => ((NativeStructAttribute)t.GetCustomAttributes(typeof(NativeStructAttribute), false)[0]).Name);
        var native = new List<string>();
        for (uint i = 0; ; ++i)
        {
            string name = NativeString(Native.swGetStructName(i));
            if (name == null) break;
            native.Add(name);
        }
        Check(native.Count >= 22, "the library lists its public structs (" + native.Count + ")");
        foreach (string name in native)
        {
            Type t;
            if (!mirrored.TryGetValue(name, out t))
            {
                Check(false, name + " has no C# mirror");
                continue;
            }
            uint size;
            Check(Native.swGetStructLayout(name, out size) == Result.Ok, "swGetStructLayout(" + name + ")");
            Check(Marshal.SizeOf(t) == size, name + ": Marshal.SizeOf(" + t.Name + ") = " + Marshal.SizeOf(t) + ", native " + size);
            var nativeFields = new List<string>();
            for (uint f = 0; ; ++f)
            {
                string field = NativeString(Native.swGetFieldName(name, f));
                if (field == null) break;
                nativeFields.Add(field);
            }
            var fields = t.GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic).Select(f => f.Name).ToList();
            Check(fields.SequenceEqual(nativeFields),
                  name + ": fields " + string.Join(",", fields.ToArray()) + " vs native " + string.Join(",", nativeFields.ToArray()));
            foreach (string field in nativeFields)
            {
                if (!fields.Contains(field)) continue;
                uint offset;
                Check(Native.swGetFieldOffset(name, field, out offset) == Result.Ok, "swGetFieldOffset(" + name + ", " + field + ")");
                long managed = Marshal.OffsetOf(t, field).ToInt64();
                Check(managed == offset, name + "." + field + ": Marshal.OffsetOf = " + managed + ", native " + offset);
            }
        }
        foreach (string name in mirrored.Keys) Check(native.Contains(name), "C# mirrors " + name + ", which the library does not list");
        uint ignored;
        Check(Native.swGetStructLayout("swNoSuchStruct", out ignored) == Result.UnknownName, "an unknown struct name is refused");
    }

    static WorldDef SmallWorld()
    {
        WorldDef def = WorldDef.Default();
        def.backend = Backend.Cpu;
        def.domainMax = new Vec3(0.4f, 0.4f, 0.4f);
        def.maxParticles = 6000;
        def.threadCount = 1;
        return def;
    }

    static void WorldRoundTrip()
    {
        Check(Library.Version == 100u, "version 0.1.0 is 100: " + Library.Version);
        Check(Library.VersionString == "0.1.0", "version string " + Library.VersionString);
        ParamInfo[] parameters = Library.Parameters();
        Check(parameters.Length == 26 && parameters[0].Name == "k_s", "26 parameters, the first k_s: " + parameters.Length);
        Check(Library.PassName(Pass.Forces) == "forces", "pass name " + Library.PassName(Pass.Forces));

        using (var world = new World(SmallWorld()))
        {
            WorldInfo info = world.Info;
            Check(info.backend == Backend.Cpu && info.backendName == "cpu", "cpu world: " + info.backendName);
            Near(info.particleRadius, 0.01, 1e-7, "R");
            Check(info.gridCells != null && info.gridCells.Length == 3 && info.gridCells[0] == 20, "grid cells " +
                  (info.gridCells == null ? "null" : string.Join(",", info.gridCells.Select(c => c.ToString()).ToArray())));

            int sand = world.AddSandBox(new Vec3(0.02f, 0f, 0.02f), new Vec3(0.18f, 0.06f, 0.18f));
            Check(sand == 8 * 8 * 3, "an 8 x 8 x 3 lattice of grains: " + sand);
            Faucet tap = world.AddFaucet(new Vec3(0.1f, 0.3f, 0.1f), new Vec3(0f, -1f, 0f), 1f, 0.02f, 3000f);
            Check(tap.IsValid, "the faucet is valid");
            // Structs by value (swVec3, swQuat) reach the library intact.
            tap.SetPose(new Vec3(0.12f, 0.3f, 0.11f), new Vec3(0f, -1f, 0f));
            tap.SetRate(1.5f, 2500f);
            FaucetDef fd = tap.GetDef();
            Near(fd.position.x, 0.12, 1e-6, "faucet x after SetPose");
            Near(fd.position.z, 0.11, 1e-6, "faucet z after SetPose");
            Near(fd.speed, 1.5, 1e-6, "faucet speed after SetRate");
            Near(fd.rate, 2500, 1e-3, "faucet rate after SetRate");
            Collider paddle = world.AddCollider(Shape.Box, new Vec3(0.3f, 0.1f, 0.3f), null, new Vec3(0.02f, 0.02f, 0.02f),
                                                kinematic: true);
            paddle.SetTransform(new Vec3(0.31f, 0.12f, 0.3f), new Quat(0f, 0.38268343f, 0f, 0.92387953f));
            paddle.SetVelocity(new Vec3(0f, 0f, 0f), new Vec3(0f, 0f, 0f));
            ColliderDef cd = paddle.GetDef();
            Near(cd.position.y, 0.12, 1e-6, "collider y after SetTransform");
            Near(cd.rotation.y, 0.38268343, 1e-5, "collider rotation after SetTransform");

            world.SetParam("k_p", 8f);
            Near(world.GetParam("k_p"), 8.0, 1e-6, "k_p after SetParam");

            for (int frame = 0; frame < 20; ++frame) world.Step(1f / 60f);
            Stats s = world.GetStats();
            Check(s.backend == Backend.Cpu, "stats backend");
            Check(s.sandCount == 192, "sand count kept: " + s.sandCount);
            Check(s.fluidCount + s.wetCount + s.overwetCount > 0, "the faucet poured");
            Check(tap.Emitted > 0, "faucet emitted " + tap.Emitted);
            Near(s.time, 20.0 / 60.0, 1e-5, "simulated time");
            Near(s.waterTotal, s.waterEmitted, 1e-3 * s.waterEmitted + 1e-9, "water conserved");
            Check(s.passMs != null && s.passMs.Length == 8, "eight pass times");
            Check(s.renderer.StartsWith("cpu"), "renderer text " + s.renderer);

            float[] positions = world.CopyPositions();
            float[] wetness = world.CopyWetness();
            uint[] ids = world.CopyIds();
            byte[] phase = world.CopyPhase();
            float[] radius = world.CopyRadius();
            int n = (int)s.particleCount;
            Check(positions.Length == 3 * n && wetness.Length == n && ids.Length == n && phase.Length == n && radius.Length == n,
                  "array lengths for " + n + " particles");
            Check(positions.All(x => !float.IsNaN(x) && x >= 0f && x <= 0.4f), "positions inside the domain");
            Check(wetness.All(w => w >= 0f), "wetness is never negative");
            Check(ids.Distinct().Count() == n, "ids unique");
            Check(phase.Count(p => p == (byte)Phase.Sand) == 192, "192 sand phases");
            Check(world.CopyVelocities().Length == 3 * n && world.CopyAngularVelocities().Length == 3 * n, "velocity arrays");

            int added = world.AddParticles(new float[] { 0.3f, 0.3f, 0.3f, 0.32f, 0.3f, 0.3f }, null, Phase.Sand);
            Check(added == 2, "two explicit grains: " + added);
            Check(world.GetStats().sandCount == 194, "194 grains");

            // Errors: exceptions with the code and the library's message; nothing changed.
            Stats before = world.GetStats();
            Throws(Result.InvalidBox, "swWorld_AddSandBox",
                   () => world.AddSandBox(new Vec3(0.2f, 0.2f, 0.2f), new Vec3(0.1f, 0.1f, 0.1f)), "inverted box");
            Throws(Result.NotFinite, "dt", () => world.Step(float.NaN), "NaN dt");
            Throws(Result.UnknownName, "no_such_parameter", () => world.SetParam("no_such_parameter", 1f), "unknown parameter");
            Throws(Result.OutOfRange, "speed", () => tap.SetRate(-1f, 10f), "negative faucet speed");
            Throws(Result.InvalidArgument, "static",
                   () => world.AddCollider(Shape.Sphere, new Vec3(0.3f, 0.3f, 0.3f), radius: 0.02f).SetVelocity(new Vec3(1, 0, 0), new Vec3()),
                   "velocity of a static collider");
            Throws(Result.OutOfRange, "outside the domain",
                   () => world.AddParticles(new float[] { 0.1f, 0.1f, 0.1f, 0.1f, 2f, 0.1f }), "a particle outside the domain");
            Throws(Result.InvalidArgument, "3 floats", () => world.AddParticles(new float[] { 0.1f, 0.1f }), "a short positions array");
            Stats after = world.GetStats();
            Check(after.particleCount == before.particleCount && after.time == before.time, "failed calls changed nothing");
            tap.Destroy();
            Throws(Result.StaleId, "emitter", () => tap.SetEnabled(false), "destroyed faucet");

            world.Dispose();
            Check(!world.IsValid, "disposed");
        }

        WorldDef tooBig = SmallWorld();
        tooBig.maxParticles = 0;
        Throws(Result.OutOfRange, "maxParticles", () => new World(tooBig).Dispose(), "maxParticles 0");
        var stale = new World(SmallWorld());
        stale.Dispose();
        Throws(Result.StaleId, "world id", () => stale.Step(0.01f), "a disposed world");
    }

    static void UnityParts()
    {
        Check(NativeUnity.GetRenderEventFunc() != IntPtr.Zero, "GetRenderEventFunc");
        Check(NativeUnity.GetRenderEventAndDataFunc() != IntPtr.Zero, "GetRenderEventAndDataFunc");
        // No Unity here: the plugin is not loaded and hosted worlds say so.
        Throws(Result.BackendUnavailable, "UnityPluginLoad", () => new HostedWorld(SmallWorld()), "hosted world without Unity");

        using (var ring = new PinnedRing<UnityStepData>(3))
        {
            var addresses = new List<IntPtr>();
            for (int i = 0; i < 4; ++i)
            {
                var d = new UnityStepData { structSize = (uint)Marshal.SizeOf(typeof(UnityStepData)), dt = 0.01f * (i + 1) };
                addresses.Add(ring.Push(d));
            }
            var read = (UnityStepData)Marshal.PtrToStructure(addresses[1], typeof(UnityStepData));
            Near(read.dt, 0.02, 1e-7, "a ring slot holds what was pushed");
            Check(addresses[3] == addresses[0], "the ring wraps after its size");
            Check(addresses[1].ToInt64() - addresses[0].ToInt64() == Marshal.SizeOf(typeof(UnityStepData)), "slots are consecutive");
        }
    }

    // The draw data's C layout, from sandwater_unity.h (no pointers, so the same on every platform):
    // the engine-camera fields follow height; a look-at draw carries identity matrices, as
    // swDefaultRenderDef's. The library's own defaults of swRenderDef come back through RenderDef.Default.
    static void DrawDataLayout()
    {
        Type t = typeof(UnityDrawData);
        Check(Marshal.SizeOf(t) == 208, "sizeof(swUnityDrawData) = 208: " + Marshal.SizeOf(t));
        Check(Marshal.OffsetOf(t, "engineCamera").ToInt64() == 64 && Marshal.OffsetOf(t, "view").ToInt64() == 68 &&
              Marshal.OffsetOf(t, "projection").ToInt64() == 132 && Marshal.OffsetOf(t, "depthConvention").ToInt64() == 196 &&
              Marshal.OffsetOf(t, "sceneColourTexture").ToInt64() == 200 && Marshal.OffsetOf(t, "linearOutput").ToInt64() == 204,
              "swUnityDrawData's engine-camera fields at 64, 68, 132, 196, 200, 204");
        var world = new HostedWorld(new UnityWorldId { index1 = 3, generation = 1 });
        UnityDrawData lookAt = world.DrawData(new UnityCamera { fovYDegrees = 45f }, 64, 32);
        Check(lookAt.structSize == 208 && lookAt.engineCamera == 0 && lookAt.depthConvention == DepthConvention.NegativeOneToOne &&
              lookAt.sceneColourTexture == 0 && lookAt.linearOutput == 0, "a look-at draw: engineCamera 0, the defaults");
        Check(lookAt.view.SequenceEqual(RenderDef.Identity()) && lookAt.projection.SequenceEqual(RenderDef.Identity()),
              "a look-at draw carries identity matrices");
        Throws(Result.InvalidArgument, "16 floats", () => world.EngineDrawData(new float[9], RenderDef.Identity(),
               DepthConvention.NegativeOneToOne, false), "a 3 x 3 view");

        RenderDef def = RenderDef.Default();
        Check(def.structSize == Marshal.SizeOf(typeof(RenderDef)), "swDefaultRenderDef's structSize " + def.structSize +
              " is sizeof(swRenderDef) " + Marshal.SizeOf(typeof(RenderDef)));
        Check(def.engineCamera == 0 && def.depthConvention == DepthConvention.NegativeOneToOne && def.sceneColourTexture == 0 &&
              def.linearOutput == 0, "swDefaultRenderDef: the look-at camera, OpenGL's depth, no scene texture, sRGB output");
        Check(def.view != null && def.view.SequenceEqual(RenderDef.Identity()) && def.projection != null &&
              def.projection.SequenceEqual(RenderDef.Identity()), "swDefaultRenderDef: identity view and projection");
    }

    static void Message(object component, string name)
    {
        component.GetType().GetMethod(name, BindingFlags.Instance | BindingFlags.NonPublic | BindingFlags.Public).Invoke(component, null);
    }

    static UnityDrawData Decode(IntPtr p) { return (UnityDrawData)Marshal.PtrToStructure(p, typeof(UnityDrawData)); }

    static Matrix4x4 Rigid(double yawDegrees, float tx, float ty, float tz)
    {
        double a = yawDegrees * Math.PI / 180.0;
        var m = Matrix4x4.identity;
        m[0, 0] = (float)Math.Cos(a); m[0, 2] = (float)Math.Sin(a);
        m[2, 0] = -(float)Math.Sin(a); m[2, 2] = (float)Math.Cos(a);
        m[0, 3] = tx; m[1, 3] = ty; m[2, 3] = tz;
        return m;
    }

    // p' = m p for a column-major 16-float matrix (the C API's) and a point.
    static double[] Apply(float[] m, double x, double y, double z)
    {
        var r = new double[4];
        for (int row = 0; row < 4; ++row) r[row] = m[row] * x + m[row + 4] * y + m[row + 8] * z + m[row + 12];
        return r;
    }

    static double[] Apply(Matrix4x4 m, double x, double y, double z)
    {
        var r = new double[4];
        for (int row = 0; row < 4; ++row) r[row] = m[row, 0] * x + m[row, 1] * y + m[row, 2] * z + m[row, 3];
        return r;
    }

    // SandWaterCameraDraw in the built-in pipeline, against the stand-in's recording Camera and
    // CommandBuffer: one buffer at AfterForwardOpaque holding one Draw event per render, whose data
    // decodes to the camera's view of the simulation (Unity's z mirrored), its projection, the depth
    // convention and colour space; a ring of 3 slots whose old data stays put; nothing freed while
    // a draw may be pending.
    static void CameraDraw()
    {
        var handle = new UnityWorldId { index1 = 5, generation = 9 };
        var world = new HostedWorld(handle);
        var cam = new Camera { transform = new Transform() };
        // Unity's view matrices are OpenGL's (camera space flipped: the eye looks down -z).
        cam.worldToCameraMatrix = Matrix4x4.Scale(new Vector3(1f, 1f, -1f)) * Rigid(30.0, 0.2f, -0.5f, 1.5f);
        float n = 0.1f, f = 100f, cot = 1f / (float)Math.Tan(30.0 * Math.PI / 180.0), aspect = 1.5f;
        var projection = new Matrix4x4();
        projection[0, 0] = cot / aspect; projection[1, 1] = cot; projection[2, 2] = -(f + n) / (f - n);
        projection[2, 3] = -2f * f * n / (f - n); projection[3, 2] = -1f;
        cam.projectionMatrix = projection;
        Camera.main = cam;
        Camera.onPreRender = null;
        SystemInfo.usesReversedZBuffer = false;
        QualitySettings.activeColorSpace = ColorSpace.Gamma;
        Time.frameCount = 100;

        var origin = new Transform { localToWorldMatrix = Rigid(90.0, 1f, 0.5f, 2f) };
        var draw = new SandWaterCameraDraw { transform = origin };
        draw.World = world;
        Message(draw, "OnEnable");
        CommandBuffer[] attached = cam.GetCommandBuffers(CameraEvent.AfterForwardOpaque);
        Check(attached.Length == 1 && cam.commandBufferCount == 1 && attached[0] == draw.Commands,
              "one command buffer on the main camera, at AfterForwardOpaque: " + cam.commandBufferCount);
        Check(draw.Commands.pluginEvents.Count == 0, "nothing issued before the camera renders");

        Camera.onPreRender(cam);
        List<PluginEvent> events = draw.Commands.pluginEvents;
        Check(events.Count == 1, "one plugin event per render: " + events.Count);
        PluginEvent e = events[0];
        Check(e.eventId == (int)UnityEvent.Draw && e.eventId == 0x53570003, "the Draw event id: 0x" + e.eventId.ToString("x"));
        Check(e.callback == NativeUnity.GetRenderEventAndDataFunc() && e.callback != IntPtr.Zero, "through GetRenderEventAndDataFunc");
        Check(e.data != IntPtr.Zero, "with data");
        UnityDrawData d = Decode(e.data);
        Check(d.structSize == 208 && d.world.index1 == 5 && d.world.generation == 9, "the data names the world (5, 9), structSize " +
              d.structSize);
        Check(d.engineCamera == 1 && d.width == 0 && d.height == 0 && d.sceneColourTexture == 0,
              "engineCamera 1, the viewport's size, no scene texture");
        // A simulation point lands where Unity's camera sees the point (x, y, -z) of the origin's space.
        double maxError = 0;
        foreach (var p in new[] { new[] { 0.0, 0.0, 0.0 }, new[] { 0.3, 0.1, 0.7 }, new[] { -0.2, 0.9, 0.4 } })
        {
            double[] unityWorld = Apply(origin.localToWorldMatrix, p[0], p[1], -p[2]);
            double[] expected = Apply(cam.worldToCameraMatrix, unityWorld[0], unityWorld[1], unityWorld[2]);
            double[] got = Apply(d.view, p[0], p[1], p[2]);
            for (int k = 0; k < 4; ++k) maxError = Math.Max(maxError, Math.Abs(got[k] - expected[k]));
        }
        Near(maxError, 0, 1e-5, "view = worldToCameraMatrix * the origin's space with z mirrored, column-major");
        Check(d.projection[0] == cot / aspect && d.projection[5] == cot && d.projection[11] == -1f &&
              d.projection[14] == projection[2, 3] && d.projection[15] == 0f,
              "projection column-major: [11] = P(3, 2) = -1, [14] = P(2, 3) = " + d.projection[14]);
        Check(d.depthConvention == DepthConvention.NegativeOneToOne && d.linearOutput == 0,
              "OpenGL's depth and a gamma colour space: depthConvention 0, linearOutput 0");

        // Other cameras (the Scene view's, say) are left alone.
        var other = new Camera { transform = new Transform() };
        Camera.onPreRender(other);
        Check(events.Count == 1 && events[0].data == e.data && other.commandBufferCount == 0, "another camera's render changes nothing");

        // The ring: 3 slots in turn, each frame's data left as written until its slot comes round again.
        var pointers = new List<IntPtr> { e.data };
        SystemInfo.usesReversedZBuffer = true;
        QualitySettings.activeColorSpace = ColorSpace.Linear;
        for (int frame = 1; frame <= 3; ++frame)
        {
            Time.frameCount = 100 + frame;
            cam.worldToCameraMatrix = Rigid(0.0, frame, 0f, 0f);
            Camera.onPreRender(cam);
            Check(events.Count == 1, "frame " + frame + ": the buffer holds this render's event only");
            pointers.Add(events[0].data);
        }
        Check(pointers[1] != pointers[0] && pointers[2] != pointers[1] && pointers[2] != pointers[0], "three slots in turn");
        Check(pointers[3] == pointers[0], "the fourth render reuses the first slot");
        UnityDrawData second = Decode(pointers[1]), third = Decode(pointers[2]), fourth = Decode(pointers[3]);
        // view's x translation is the camera's (the frame) plus the origin's (1).
        Check(second.view[12] == 2f && third.view[12] == 3f && fourth.view[12] == 4f,
              "each slot holds its frame's view: " + second.view[12] + ", " + third.view[12] + ", " + fourth.view[12]);
        Check(fourth.depthConvention == DepthConvention.ReversedZ && fourth.linearOutput == 1,
              "reversed Z and a linear colour space: depthConvention 2, linearOutput 1");

        // No world, or a disposed one: an empty buffer (the last event is not issued again).
        draw.World = null;
        Camera.onPreRender(cam);
        Check(events.Count == 0, "no world: nothing issued");
        draw.World = world;

        // Another camera: the buffer moves.
        var second_camera = new Camera { transform = new Transform() };
        draw.targetCamera = second_camera;
        Message(draw, "LateUpdate");
        Check(cam.commandBufferCount == 0 && second_camera.GetCommandBuffers(CameraEvent.AfterForwardOpaque).Length == 1,
              "targetCamera set: the buffer moves to it");
        draw.targetCamera = null;
        Message(draw, "LateUpdate");
        Check(cam.commandBufferCount == 1 && second_camera.commandBufferCount == 0, "targetCamera null: back on Camera.main");

        // Disabled: the buffer is removed and empty, the handler gone, the ring kept for pending draws.
        Camera.onPreRender(cam);
        IntPtr last = events[0].data;
        Message(draw, "OnDisable");
        var ring = (PinnedRing<UnityDrawData>)typeof(SandWaterCameraDraw)
            .GetField("ring", BindingFlags.Instance | BindingFlags.NonPublic).GetValue(draw);
        Check(cam.commandBufferCount == 0 && draw.AttachedTo == null, "disabled: no command buffer on the camera");
        Check(Camera.onPreRender == null && events.Count == 0, "disabled: no render callback, an empty buffer");
        Check(!ring.IsDisposed && Decode(last).world.index1 == 5, "disabled: the ring still holds the last draw's data");
        Message(draw, "OnEnable");
        Check(cam.commandBufferCount == 1, "enabled again: one buffer again");
        Message(draw, "OnDisable");

        // Destroyed: the ring is freed only once its last draw has surely run.
        int before = SandWaterCameraDraw.RetiredRings;
        Message(draw, "OnDestroy");
        Check(draw.Commands == null, "destroyed: the command buffer released");
        Check(SandWaterCameraDraw.RetiredRings == before + 1 && !ring.IsDisposed && Decode(last).world.index1 == 5,
              "destroyed: the ring waits " + SandWaterCameraDraw.FramesBeforeFree + " frames");
        var later = new SandWaterCameraDraw { transform = origin };
        later.World = world;
        Message(later, "OnEnable");
        Time.frameCount += SandWaterCameraDraw.FramesBeforeFree - 1;
        Camera.onPreRender(cam);
        Check(!ring.IsDisposed, "not freed " + (SandWaterCameraDraw.FramesBeforeFree - 1) + " frames later");
        Time.frameCount += 1;
        Camera.onPreRender(cam);
        Check(ring.IsDisposed && SandWaterCameraDraw.RetiredRings == before, "freed " + SandWaterCameraDraw.FramesBeforeFree +
              " frames later, at another component's render");
        Check(later.Commands.pluginEvents.Count == 1, "the other component draws meanwhile");
        Message(later, "OnDisable");
        Message(later, "OnDestroy");
        Camera.main = null;
    }

    // SandWaterEvents' Draw helpers: the look-at draw and the engine-camera draw for a URP pass, both
    // through the static ring (unmanaged slots, so draw data with matrices fits).
    static void EventHelpers()
    {
        var world = new HostedWorld(new UnityWorldId { index1 = 2, generation = 4 });
        var cmd = new CommandBuffer();
        SandWaterEvents.IssueDraw(cmd, world, new UnityCamera { fovYDegrees = 50f }, 64, 48);
        var cam = new Camera { transform = new Transform() };
        cam.worldToCameraMatrix = Rigid(0.0, 0f, 0f, -2f);
        SystemInfo.usesReversedZBuffer = false;
        QualitySettings.activeColorSpace = ColorSpace.Linear;
        SandWaterEvents.IssueDraw(cmd, world, cam, new Transform());
        Check(cmd.pluginEvents.Count == 2 && cmd.pluginEvents.All(p => p.eventId == (int)UnityEvent.Draw && p.data != IntPtr.Zero),
              "two Draw events with data");
        UnityDrawData lookAt = Decode(cmd.pluginEvents[0].data), engine = Decode(cmd.pluginEvents[1].data);
        Check(lookAt.engineCamera == 0 && lookAt.width == 64 && lookAt.height == 48 && lookAt.camera.fovYDegrees == 50f &&
              lookAt.view.SequenceEqual(RenderDef.Identity()), "the look-at draw as before, identity matrices");
        Check(engine.engineCamera == 1 && engine.world.index1 == 2 && engine.linearOutput == 1 && engine.view[10] == -1f &&
              engine.view[14] == -2f, "the engine-camera draw: z mirrored (view[10] = -1), translated (view[14] = -2)");
        QualitySettings.activeColorSpace = ColorSpace.Gamma;
    }

    // Collider.Force and Torque: zero before the first step; sand resting on a box (its only floor)
    // pushes it down with the sand's weight; a destroyed collider is stale.
    // The asynchronous read-back through the C# World: on cpu it lands at the first poll and holds
    // what the copies give; a third request with two in flight is refused without throwing.
    static void Readback()
    {
        using (var world = new World(SmallWorld()))
        {
            world.AddSandBox(new Vec3(0.02f, 0f, 0.02f), new Vec3(0.18f, 0.06f, 0.18f));
            ReadbackInfo info;
            Check(!world.PollReadback(out info) && info.landed == 0 && info.bufferMask == 0, "nothing in flight, nothing landed");
            Throws(Result.NotReady, "no read-back", () => world.CopyReadback(BufferType.Positions, null), "copy before any landed");
            float[] positions = world.CopyPositions();
            uint[] ids = world.CopyIds();
            uint mask = (1u << (int)BufferType.Positions) | (1u << (int)BufferType.Ids);
            Check(world.RequestReadback(mask), "a first request");
            Check(world.RequestReadback(1u << (int)BufferType.Radius), "a second request");
            Check(!world.RequestReadback(mask), "a third, with two in flight, is refused");
            Check(world.PollReadback(out info), "a cpu read-back lands at the first poll");
            Check(info.bufferMask == mask && info.particleCount == (uint)ids.Length && info.inFlight == 1 && info.landed == 1,
                  "its info: mask " + info.bufferMask + ", count " + info.particleCount + ", in flight " + info.inFlight);
            var landedPositions = new float[positions.Length];
            var landedIds = new uint[ids.Length];
            Check(world.CopyReadback(BufferType.Positions, landedPositions) == (uint)ids.Length, "positions copied");
            Check(world.CopyReadback(BufferType.Ids, landedIds) == (uint)ids.Length, "ids copied");
            Check(landedPositions.SequenceEqual(positions) && landedIds.SequenceEqual(ids), "the read-back is the state copied");
            Throws(Result.NotMapped, "not in the current read-back", () => world.CopyReadback(BufferType.Radius, null),
                   "radius is in the next one");
            Throws(Result.Capacity, "fewer than", () => world.CopyReadback(BufferType.Positions, new float[3]), "too small");
            Check(world.PollReadback(out info) && info.bufferMask == (1u << (int)BufferType.Radius) && info.landed == 2,
                  "the second lands next");
        }
    }

    static void ColliderForce()
    {
        using (var world = new World(SmallWorld()))
        {
            Collider shelf = world.AddCollider(Shape.Box, new Vec3(0.2f, 0.1f, 0.2f), null, new Vec3(0.12f, 0.02f, 0.12f));
            Vec3 f0 = shelf.Force;
            Check(f0.x == 0f && f0.y == 0f && f0.z == 0f, "no force before the first step");
            int sand = world.AddSandBox(new Vec3(0.14f, 0.125f, 0.14f), new Vec3(0.26f, 0.165f, 0.26f));
            for (int frame = 0; frame < 45; ++frame) world.Step(1f / 60f);
            Vec3 force, torque;
            shelf.GetForce(out force, out torque);
            double weight = sand * world.Info.grainMass * 9.81;
            Near(force.y, -weight, 0.05 * weight, "the shelf carries the sand's weight (" + sand + " grains)");
            Near(force.x, 0, 0.05 * weight, "no sideways force");
            Check(!float.IsNaN(torque.x) && !float.IsNaN(torque.y) && !float.IsNaN(torque.z), "torque is a number");
            Near(shelf.Torque.y, torque.y, 1e-9, "Torque reads the last step's torque");
            shelf.Destroy();
            Throws(Result.StaleId, "collider", () => shelf.GetForce(out force, out torque), "destroyed collider");
        }
    }

    // A snapshot through the bindings: bytes and a file, the faucet found again, the loaded world
    // stepping as the saved one does, a damaged snapshot refused.
    static void Snapshots()
    {
        using (var world = new World(SmallWorld()))
        {
            world.AddSandBox(new Vec3(0.1f, 0f, 0.1f), new Vec3(0.2f, 0.06f, 0.2f), 0.1f);
            world.AddFaucet(new Vec3(0.15f, 0.2f, 0.15f), new Vec3(0, -1, 0), 1f, 0.02f, 500f);
            for (int frame = 0; frame < 5; ++frame) world.Step(1f / 240f);
            byte[] snapshot = world.SaveToBytes();
            string path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "sandwater_cs_test.swsnap");
            world.Save(path);
            using (var fromBytes = World.FromBytes(snapshot))
            using (var fromFile = World.Load(path))
            {
                Check(fromBytes.Faucets().Length == 1 && fromFile.Faucets().Length == 1, "the loaded worlds have the faucet");
                Check(fromBytes.Faucets()[0].Emitted == world.Faucets()[0].Emitted, "the faucet's count is the saved one's");
                for (int frame = 0; frame < 5; ++frame)
                {
                    world.Step(1f / 240f);
                    fromBytes.Step(1f / 240f);
                    fromFile.Step(1f / 240f);
                }
                float[] a = world.CopyPositions(), b = fromBytes.CopyPositions(), c = fromFile.CopyPositions();
                bool same = a.Length == b.Length && a.Length == c.Length;
                for (int k = 0; same && k < a.Length; ++k) same = a[k] == b[k] && a[k] == c[k];
                Check(same, "the loaded worlds step as the saved one, bit for bit (" + a.Length / 3 + " particles)");
            }
            System.IO.File.Delete(path);
            snapshot[snapshot.Length / 2] ^= 0xFF;
            Throws(Result.InvalidSnapshot, "snapshot", () => World.FromBytes(snapshot), "a damaged snapshot");
            Throws(Result.IO, "cannot open", () => World.Load("no/such/file.swsnap"), "a missing file");
        }
    }

    // A snapshot as swUnity_CopyBuffer gives it, from arrays (sandwater_unity.h): NotReady until the
    // first publish; a buffer not in the mask at the last publish NotMapped; a capacity below the count
    // Capacity, nothing copied. beforeCopy runs at the start of each call: a publish by the render
    // thread between two copies.
    sealed class FakeSnapshot : ISnapshotSource
    {
        public uint mask, snapshotMask;
        public int maskSets, copies;
        public bool published;
        public float[] positions = new float[0], radius = new float[0], wetness = new float[0];
        public byte[] phase = new byte[0];
        public Action<BufferType> beforeCopy;

        public uint ReadbackMask { get { return mask; } }
        public void SetReadbackMask(uint m) { mask = m; ++maskSets; }

        // n particles: every third water, one in seven (from the fifth) of no known phase, the rest sand.
        public void Publish(int n, int seed = 0, bool water = true)
        {
            positions = new float[3 * n]; radius = new float[n]; wetness = new float[n]; phase = new byte[n];
            for (int i = 0; i < n; ++i)
            {
                int k = i + seed;
                positions[3 * i] = 0.01f * k; positions[3 * i + 1] = 0.5f + 0.002f * k; positions[3 * i + 2] = -0.003f * k;
                phase[i] = (byte)(water && i % 3 == 0 ? Phase.Fluid : i % 7 == 5 ? 0 : Phase.Sand);
                radius[i] = phase[i] == (byte)Phase.Fluid ? 0.005f : 0.01f - 0.0001f * (k % 7);
                wetness[i] = 0.1f * (k % 11);
            }
            published = true;
            snapshotMask = mask;
        }

        public Result CopyBuffer(BufferType type, IntPtr destination, uint capacity, out uint count)
        {
            count = 0;
            if (beforeCopy != null) beforeCopy(type);
            if (!published) return Result.NotReady;
            if ((snapshotMask & (1u << (int)type)) == 0) return Result.NotMapped;
            count = (uint)phase.Length;
            if (destination == IntPtr.Zero) return Result.Ok;
            if (capacity < count) return Result.Capacity;
            ++copies;
            switch (type)
            {
                case BufferType.Positions: Marshal.Copy(positions, 0, destination, positions.Length); break;
                case BufferType.Radius: Marshal.Copy(radius, 0, destination, radius.Length); break;
                case BufferType.Wetness: Marshal.Copy(wetness, 0, destination, wetness.Length); break;
                case BufferType.Phase: Marshal.Copy(phase, 0, destination, phase.Length); break;
                default: return Result.NotMapped;
            }
            return Result.Ok;
        }

        // What the draws should get: the grains in the snapshot's order, then the water in its order.
        public List<SnapshotParticle> Expected()
        {
            var sand = new List<SnapshotParticle>();
            var water = new List<SnapshotParticle>();
            for (int i = 0; i < phase.Length; ++i)
            {
                var p = new SnapshotParticle { x = positions[3 * i], y = positions[3 * i + 1], z = positions[3 * i + 2],
                                               radius = radius[i], wetness = wetness[i], phase = phase[i] };
                if (phase[i] == (byte)Phase.Sand) sand.Add(p);
                else if (phase[i] == (byte)Phase.Fluid) water.Add(p);
            }
            sand.AddRange(water);
            return sand;
        }

        public int Count(Phase ph) { return phase.Count(b => b == (byte)ph); }
    }

    static bool Same(SnapshotParticle a, SnapshotParticle b)
    {
        return a.x == b.x && a.y == b.y && a.z == b.z && a.radius == b.radius && a.wetness == b.wetness && a.phase == b.phase;
    }

    // The first n of `got` are `want`, element for element.
    static bool SameParticles(Array got, List<SnapshotParticle> want)
    {
        var g = got as SnapshotParticle[];
        if (g == null || g.Length < want.Count) return false;
        for (int i = 0; i < want.Count; ++i) if (!Same(g[i], want[i])) return false;
        return true;
    }

    // SnapshotBuffers against a fake snapshot: its readback asked for once (other bits kept), nothing
    // before a snapshot or while its buffers are not in it, the four streams interleaved and partitioned
    // (grains then water, each in the snapshot's order), arrays doubled only when outgrown, and a
    // publish between two copies caught.
    static void SnapshotUpload()
    {
        Check(Marshal.SizeOf(typeof(SnapshotParticle)) == SnapshotBuffers.Stride && SnapshotBuffers.Stride == 24,
              "SnapshotParticle is 24 bytes, the stride: " + Marshal.SizeOf(typeof(SnapshotParticle)));
        Check(Marshal.OffsetOf(typeof(SnapshotParticle), "radius").ToInt64() == 12 &&
              Marshal.OffsetOf(typeof(SnapshotParticle), "wetness").ToInt64() == 16 &&
              Marshal.OffsetOf(typeof(SnapshotParticle), "phase").ToInt64() == 20, "float3 position, radius at 12, wetness at 16, phase at 20");
        Check(SnapshotBuffers.ReadbackMask == ((1u << 1) | (1u << 3) | (1u << 4) | (1u << 5)),
              "the mask names positions (1), wetness (3), radius (4), phase (5): 0x" + SnapshotBuffers.ReadbackMask.ToString("x"));

        var src = new FakeSnapshot { mask = 1u << (int)BufferType.Ids };
        var b = new SnapshotBuffers(src);
        Check(!b.Refresh() && b.LastResult == Result.NotReady && b.Count == 0, "no snapshot yet: nothing, NotReady: " + b.LastResult);
        Check(src.mask == (SnapshotBuffers.ReadbackMask | (1u << (int)BufferType.Ids)) && src.maskSets == 1,
              "the readback asked for, the source's own bit kept: 0x" + src.mask.ToString("x"));
        b.Refresh();
        Check(src.maskSets == 1, "the readback asked for once: " + src.maskSets);

        src.mask = 1u << (int)BufferType.Ids;  // someone replaced the mask, and a snapshot was published with it
        src.Publish(10);
        Check(!b.Refresh() && b.LastResult == Result.NotMapped && b.Count == 0, "a snapshot without the buffers: nothing, NotMapped");
        Check(src.maskSets == 2 && (src.mask & SnapshotBuffers.ReadbackMask) == SnapshotBuffers.ReadbackMask,
              "a mask that lost the buffers: asked for again");

        src.Publish(10);
        Check(b.Refresh() && b.LastResult == Result.Ok, "a snapshot: something to draw");
        List<SnapshotParticle> want = src.Expected();
        Check(b.SandCount == src.Count(Phase.Sand) && b.FluidCount == src.Count(Phase.Fluid) && b.SandCount == 5 && b.FluidCount == 4 &&
              b.Count == 9, "10 particles: 5 grains, 4 water, one of no phase left out: " + b.SandCount + ", " + b.FluidCount);
        Check(SameParticles(b.Particles, want), "grains then water, each in the snapshot's order, every field the snapshot's");
        Check(b.Particles[0].x == src.positions[3] && b.Particles[0].y == src.positions[4] && b.Particles[0].z == src.positions[5] &&
              b.Particles[0].radius == src.radius[1] && b.Particles[0].wetness == src.wetness[1] && b.Particles[0].phase == 2u,
              "the first grain is particle 1: its position, radius, wetness, phase 2");
        Check(b.Particles[5].x == src.positions[0] && b.Particles[5].phase == 1u && b.Particles[6].x == src.positions[9],
              "the water follows the grains: particle 0, then 3");
        Check(b.Capacity == SnapshotBuffers.InitialCapacity && b.Particles.Length == 1024, "capacity 1024 at first: " + b.Capacity);
        Near(b.CentreMin.x, 0.0, 1e-7, "centres from x = 0");
        Near(b.CentreMax.x, 0.09, 1e-6, "to x = 0.09");
        Near(b.CentreMin.z, -0.027, 1e-6, "z down to -0.027");
        Near(b.MaxRadius, 0.01, 1e-7, "the largest radius");

        src.Publish(0);
        Check(!b.Refresh() && b.LastResult == Result.Ok && b.Count == 0 && b.SandCount == 0, "an empty snapshot: nothing to draw");

        SnapshotParticle[] first = b.Particles;
        src.Publish(1500);
        Check(b.Refresh() && b.Capacity == 2048 && b.Particles.Length == 2048 && b.Particles != first, "1500 particles: doubled to 2048");
        Check(SameParticles(b.Particles, src.Expected()), "1500 particles copied after the growth");
        SnapshotParticle[] second = b.Particles;
        src.Publish(1000, 3);
        Check(b.Refresh() && b.Capacity == 2048 && b.Particles == second, "1000 particles: the same arrays");
        Check(SameParticles(b.Particles, src.Expected()), "1000 particles copied");
        src.Publish(5000);
        Check(b.Refresh() && b.Capacity == 8192, "5000 particles: doubled twice to 8192: " + b.Capacity);
        Check(SnapshotBuffers.GrownCapacity(0, 1) == 1024 && SnapshotBuffers.GrownCapacity(1024, 1024) == 1024 &&
              SnapshotBuffers.GrownCapacity(1024, 1025) == 2048 && SnapshotBuffers.GrownCapacity(4096, 100) == 4096,
              "GrownCapacity doubles from 1024, only when needed");

        // A publish between the positions and the radius: the counts differ, the copy is made again.
        src.Publish(40);
        bool once = true;
        src.beforeCopy = t => { if (t == BufferType.Radius && once) { once = false; src.Publish(41, 7); } };
        Check(b.Refresh() && b.Count == src.Expected().Count && SameParticles(b.Particles, src.Expected()),
              "a publish between two copies: copied again, all from the newer snapshot");
        // A publish that outgrows the arrays during the copy: Capacity, then room made and copied again.
        once = true;
        src.beforeCopy = t => { if (t == BufferType.Wetness && once) { once = false; src.Publish(9000); } };
        Check(b.Refresh() && b.Capacity == 16384 && SameParticles(b.Particles, src.Expected()),
              "a snapshot outgrowing the arrays between two copies: grown to 16384 and copied: " + b.Capacity);
        src.beforeCopy = null;

        // A hosted world is a source: without Unity the plugin is not loaded (as UnityParts), so its
        // error is kept and nothing is drawn or thrown.
        var hosted = new SnapshotBuffers(new HostedWorld(new UnityWorldId { index1 = 77, generation = 3 }));
        Check(!hosted.Refresh() && hosted.LastResult == Result.BackendUnavailable && hosted.Count == 0,
              "a hosted world without the plugin: nothing, BackendUnavailable: " + hosted.LastResult);
    }

    static Matrix4x4 Recorded(ProceduralDraw d, string name) { return (Matrix4x4)d.properties[name]; }

    // SandWaterDataDraw against the fake snapshot and the stand-in's recording GraphicsBuffer, Material
    // and Graphics.DrawProcedural: nothing before a snapshot; then per frame one upload of grains then
    // water into one Structured buffer (stride 24) and two draws of 6 vertices per particle, the
    // grains' and the water's, bound to that buffer, each with its first particle, the origin's space
    // (z mirrored) and the wetness ramp's parameters; the buffer doubled only when outgrown, released
    // when outgrown, disabled or destroyed; a missing shader warned once.
    static void DataDraw()
    {
        Graphics.procedural.Clear();
        GraphicsBuffer.created.Clear();
        UnityEngine.Object.destroyed.Clear();
        Debug.warnings.Clear();
        Shader.missing.Clear();
        SystemInfo.graphicsDeviceType = GraphicsDeviceType.Direct3D11;

        var go = new GameObject { layer = 8 };
        go.transform.localToWorldMatrix = Rigid(90.0, 1f, 0.5f, 2f);
        var draw = go.AddComponent<SandWaterDataDraw>();
        Message(draw, "LateUpdate");
        Check(Graphics.procedural.Count == 0 && GraphicsBuffer.created.Count == 0, "no source: nothing drawn, no buffer");

        var src = new FakeSnapshot();
        draw.Source = src;
        Message(draw, "LateUpdate");
        Check(Graphics.procedural.Count == 0 && GraphicsBuffer.created.Count == 0 && draw.ParticleBuffer == null,
              "no snapshot yet: nothing drawn, no buffer");
        Check(draw.Buffers != null && draw.Buffers.LastResult == Result.NotReady, "the reason kept: NotReady");
        Check((src.mask & SnapshotBuffers.ReadbackMask) == SnapshotBuffers.ReadbackMask && src.maskSets == 1, "the readback asked for");

        src.Publish(10);
        Message(draw, "LateUpdate");
        List<SnapshotParticle> want = src.Expected();
        GraphicsBuffer buffer = draw.ParticleBuffer;
        Check(GraphicsBuffer.created.Count == 1 && buffer == GraphicsBuffer.created[0], "one GraphicsBuffer");
        Check(buffer.target == GraphicsBuffer.Target.Structured && buffer.stride == 24 && buffer.count == 1024,
              "Structured, stride 24, 1024 particles: " + buffer.target + ", " + buffer.stride + ", " + buffer.count);
        Check(buffer.setDataCalls == 1 && SameParticles(buffer.contents, want), "the snapshot's grains then water set into it");
        Check(Graphics.procedural.Count == 2, "two draws: " + Graphics.procedural.Count);
        if (Graphics.procedural.Count != 2) return;
        ProceduralDraw grains = Graphics.procedural[0], water = Graphics.procedural[1];
        Check(grains.shader == "SandWater/Grains" && grains.material == draw.GrainMaterial && grains.topology == MeshTopology.Triangles &&
              grains.vertexCount == 6 && grains.instanceCount == 5, "grains: SandWater/Grains, 6 vertices x 5 grains: " +
              grains.shader + ", " + grains.vertexCount + " x " + grains.instanceCount);
        Check(water.shader == "SandWater/Water" && water.material == draw.WaterMaterial && water.topology == MeshTopology.Triangles &&
              water.vertexCount == 6 && water.instanceCount == 4, "water: SandWater/Water, 6 vertices x 4 particles: " + water.instanceCount);
        Check(grains.properties["_SandWaterParticles"] == buffer && water.properties["_SandWaterParticles"] == buffer,
              "both bound to the particles' buffer");
        Check((float)grains.properties["_FirstParticle"] == 0f && (float)water.properties["_FirstParticle"] == 5f,
              "the grains from 0, the water from 5");
        Check((float)grains.properties["_RadiusScale"] == 1f && (float)water.properties["_RadiusScale"] == 1.5f,
              "grains at their radius, water at 1.5 times its");
        var wet = (Vector4)grains.properties["_WetParams"];
        Check(wet.x == 0.5f && wet.y == 1f, "no parameters known: the ramp's defaults (0.5, 1): " + wet.x + ", " + wet.y);
        var absorption = (Vector4)water.properties["_Absorption"];
        Check(absorption.x > absorption.y && absorption.y > absorption.z && absorption.z > 0f, "water absorbs red most, blue least");
        Check(grains.camera == null && grains.castShadows == ShadowCastingMode.Off && !grains.receiveShadows && grains.layer == 8 &&
              water.layer == 8, "every camera, no shadows, the GameObject's layer");

        // The simulation's space: the origin's transform with z mirrored (SandWaterEvents.SimulationToWorld).
        Matrix4x4 toWorld = Recorded(grains, "_SimulationToWorld");
        double maxError = 0;
        foreach (var p in new[] { new[] { 0.0, 0.0, 0.0 }, new[] { 0.3, 0.1, 0.7 }, new[] { -0.2, 0.9, 0.4 } })
        {
            double[] expected = Apply(go.transform.localToWorldMatrix, p[0], p[1], -p[2]);
            double[] got = Apply(toWorld, p[0], p[1], p[2]);
            for (int k = 0; k < 4; ++k) maxError = Math.Max(maxError, Math.Abs(got[k] - expected[k]));
        }
        Near(maxError, 0, 1e-6, "_SimulationToWorld is the origin's transform times the z mirror");
        Check(Recorded(water, "_SimulationToWorld").Equals(toWorld), "the water's the same");
        // The bounds hold every sphere where Unity sees it.
        bool inside = true;
        foreach (SnapshotParticle p in want)
        {
            double[] w = Apply(go.transform.localToWorldMatrix, p.x, p.y, -p.z);
            double r = p.radius * 1.5;
            Vector3 lo = grains.bounds.min, hi = grains.bounds.max;
            inside &= w[0] - r >= lo.x - 1e-5 && w[0] + r <= hi.x + 1e-5 && w[1] - r >= lo.y - 1e-5 && w[1] + r <= hi.y + 1e-5 &&
                      w[2] - r >= lo.z - 1e-5 && w[2] + r <= hi.z + 1e-5;
        }
        Check(inside && grains.bounds.size.x < 0.2f, "the bounds hold every sphere in Unity's world, and little more: " +
              grains.bounds.size.x + " x " + grains.bounds.size.y + " x " + grains.bounds.size.z);

        // Each frame: the copy and the two draws again, into the same buffer.
        Graphics.procedural.Clear();
        src.Publish(10, 4);
        Message(draw, "LateUpdate");
        Check(Graphics.procedural.Count == 2 && draw.ParticleBuffer == buffer && buffer.setDataCalls == 2 &&
              SameParticles(buffer.contents, src.Expected()), "the next frame: the new snapshot into the same buffer, drawn again");

        // Growth: a new buffer, twice as large, only when outgrown; the old one released.
        Graphics.procedural.Clear();
        src.Publish(1500);
        Message(draw, "LateUpdate");
        GraphicsBuffer grown = draw.ParticleBuffer;
        Check(grown != buffer && buffer.released && grown.count == 2048 && !grown.released && GraphicsBuffer.created.Count == 2,
              "1500 particles: a buffer of 2048, the old one released: " + grown.count);
        Check(SameParticles(grown.contents, src.Expected()) && Graphics.procedural[0].instanceCount == src.Count(Phase.Sand) &&
              Graphics.procedural[1].instanceCount == src.Count(Phase.Fluid) && (float)Graphics.procedural[1].properties["_FirstParticle"] ==
              src.Count(Phase.Sand), "1500 particles: all set, drawn as " + Graphics.procedural[0].instanceCount + " grains and " +
              Graphics.procedural[1].instanceCount + " water");
        Graphics.procedural.Clear();
        src.Publish(1900);
        Message(draw, "LateUpdate");
        Check(draw.ParticleBuffer == grown && GraphicsBuffer.created.Count == 2 && Graphics.procedural[0].properties["_SandWaterParticles"] == grown,
              "1900 particles: the same buffer");

        // Only grains, no water draw; water off; an empty snapshot; a camera.
        Graphics.procedural.Clear();
        src.Publish(12, 0, false);
        Message(draw, "LateUpdate");
        Check(Graphics.procedural.Count == 1 && Graphics.procedural[0].shader == "SandWater/Grains" &&
              Graphics.procedural[0].instanceCount == src.Count(Phase.Sand), "only grains: one draw");
        Graphics.procedural.Clear();
        src.Publish(12);
        draw.drawWater = false;
        Message(draw, "LateUpdate");
        Check(Graphics.procedural.Count == 1 && Graphics.procedural[0].shader == "SandWater/Grains", "drawWater off: the grains only");
        draw.drawWater = true;
        Graphics.procedural.Clear();
        src.Publish(0);
        Message(draw, "LateUpdate");
        Check(Graphics.procedural.Count == 0, "an empty snapshot: nothing drawn");
        var cam = new Camera { transform = new Transform() };
        draw.targetCamera = cam;
        src.Publish(12);
        Message(draw, "LateUpdate");
        Check(Graphics.procedural.Count == 2 && Graphics.procedural.All(d => d.camera == cam), "targetCamera: drawn into it only");
        draw.targetCamera = null;

        // The world's own parameters for the ramp, where it knows them.
        ModelParams mp = ModelParams.Default();
        mp.w_threshold = 0.3f;
        mp.w_max = 0.8f;
        draw.World = new HostedWorld(new UnityWorldId { index1 = 4, generation = 1 }, mp);
        Vector4 fromWorld = draw.WetParams();
        Check(fromWorld.x == 0.3f && fromWorld.y == 0.8f, "the world's w_threshold and w_max: " + fromWorld.x + ", " + fromWorld.y);
        draw.World = new HostedWorld(new UnityWorldId { index1 = 4, generation = 1 });
        draw.wetThreshold = 0.4f;
        Check(draw.WetParams().x == 0.4f && draw.WetParams().y == 1f, "a world that does not know them: the fields");
        Graphics.procedural.Clear();
        Message(draw, "LateUpdate");
        Check(Graphics.procedural.Count == 0 && draw.Buffers.Source == draw.World, "another source: copied from it (nothing, here)");
        draw.Source = src;

        // Disabled: the buffer released; enabled again: a new one at the next frame; destroyed: released, materials destroyed.
        Message(draw, "LateUpdate");
        GraphicsBuffer live = draw.ParticleBuffer;
        draw.enabled = false;
        Check(live.released && draw.ParticleBuffer == null, "disabled: the buffer released");
        draw.enabled = true;
        Graphics.procedural.Clear();
        Message(draw, "LateUpdate");
        Check(draw.ParticleBuffer != null && draw.ParticleBuffer != live && Graphics.procedural.Count == 2, "enabled again: a new buffer, drawn");
        live = draw.ParticleBuffer;
        Material grainMaterial = draw.GrainMaterial, waterMaterial = draw.WaterMaterial;
        Message(draw, "OnDestroy");
        Check(live.released && draw.ParticleBuffer == null, "destroyed: the buffer released");
        Check(UnityEngine.Object.destroyed.Contains(grainMaterial) && UnityEngine.Object.destroyed.Contains(waterMaterial),
              "destroyed: both materials destroyed");
        Check(GraphicsBuffer.created.All(g => g.released), "every buffer made was released");

        // A missing shader: warned once, nothing drawn (grains), or no water.
        Shader.missing.Add("SandWater/Grains");
        var lost = new GameObject().AddComponent<SandWaterDataDraw>();
        lost.Source = src;
        Graphics.procedural.Clear();
        Message(lost, "LateUpdate");
        Message(lost, "LateUpdate");
        Check(Graphics.procedural.Count == 0 && Debug.warnings.Count == 1 && Debug.warnings[0].Contains("SandWater/Grains"),
              "no grain shader: nothing drawn, one warning: " + string.Join(" | ", Debug.warnings.ToArray()));
        Shader.missing.Clear();
        Shader.missing.Add("SandWater/Water");
        var dry = new GameObject().AddComponent<SandWaterDataDraw>();
        dry.Source = src;
        Message(dry, "LateUpdate");
        Check(Graphics.procedural.Count == 1 && Graphics.procedural[0].shader == "SandWater/Grains" && Debug.warnings.Count == 2,
              "no water shader: the grains only, warned");
        Shader.missing.Clear();
        Message(lost, "OnDestroy");
        Message(dry, "OnDestroy");
        SystemInfo.graphicsDeviceType = GraphicsDeviceType.OpenGLCore;
    }

    // Which draw: the plugin's (SandWaterCameraDraw) under OpenGL Core only, the data draw under every
    // other API; AttachPreferred adds or enables that one, gives it the world and parks the other.
    static void DrawChoice()
    {
        foreach (GraphicsDeviceType api in new[] { GraphicsDeviceType.Direct3D11, GraphicsDeviceType.Direct3D12, GraphicsDeviceType.Vulkan,
                                                   GraphicsDeviceType.Metal, GraphicsDeviceType.OpenGLES3 })
            Check(!SandWaterDataDraw.PluginDrawWorksUnder(api), "no plugin draw under " + api);
        Check(SandWaterDataDraw.PluginDrawWorksUnder(GraphicsDeviceType.OpenGLCore), "the plugin draws under OpenGLCore");
        SystemInfo.graphicsDeviceType = GraphicsDeviceType.Vulkan;
        Check(SandWaterDataDraw.Preferred, "Vulkan: the data draw is preferred");
        SystemInfo.graphicsDeviceType = GraphicsDeviceType.OpenGLCore;
        Check(!SandWaterDataDraw.Preferred, "OpenGLCore: the plugin draw is");

        Camera.main = null;
        Camera.onPreRender = null;
        var world = new HostedWorld(new UnityWorldId { index1 = 6, generation = 2 });
        var go = new GameObject();
        MonoBehaviour chosen = SandWaterDataDraw.AttachPreferred(go, world, GraphicsDeviceType.Direct3D11);
        var data = go.GetComponent<SandWaterDataDraw>();
        Check(chosen is SandWaterDataDraw && chosen == data && data.World == world && data.enabled &&
              go.GetComponent<SandWaterCameraDraw>() == null, "Direct3D11: a data draw added, with the world");
        Check(SandWaterDataDraw.AttachPreferred(go, world, GraphicsDeviceType.Metal) == data &&
              SandWaterDataDraw.AttachPreferred(go, world, GraphicsDeviceType.Vulkan) == data, "Metal, Vulkan: the same data draw");

        chosen = SandWaterDataDraw.AttachPreferred(go, world, GraphicsDeviceType.OpenGLCore);
        var plugin = go.GetComponent<SandWaterCameraDraw>();
        Check(chosen is SandWaterCameraDraw && chosen == plugin && plugin.World == world && plugin.enabled && plugin.Commands != null,
              "OpenGLCore: a camera draw added (and enabled), with the world");
        Check(!data.enabled && data.World == null, "OpenGLCore: the data draw disabled, without the world");

        SystemInfo.graphicsDeviceType = GraphicsDeviceType.Direct3D12;
        chosen = SandWaterDataDraw.AttachPreferred(go, world);
        Check(chosen == data && data.enabled && data.World == world && !plugin.enabled && plugin.World == null,
              "the running API (Direct3D12): the data draw again, the camera draw disabled");
        Check(Camera.onPreRender == null, "the disabled camera draw left no render callback");
        SystemInfo.graphicsDeviceType = GraphicsDeviceType.OpenGLCore;
        Message(plugin, "OnDestroy");
        Message(data, "OnDestroy");
    }

    static int Main()
    {
        try
        {
            StructLayouts();
            WorldRoundTrip();
            ColliderForce();
            Readback();
            Snapshots();
            UnityParts();
            DrawDataLayout();
            CameraDraw();
            EventHelpers();
            SnapshotUpload();
            DataDraw();
            DrawChoice();
        }
        catch (Exception e)
        {
            ++failed;
            Console.WriteLine("FAILED: unexpected " + e);
        }
        Console.WriteLine(passed + " passed, " + failed + " failed");
        return failed == 0 ? 0 : 1;
    }
}
