// The C# bindings under Mono, against the built libsandwater (no Unity): every mirrored struct's
// size and field offsets against the library's own (swGetStructLayout / swGetFieldOffset), a cpu
// world with sand and a faucet stepped and read back, and errors coming back as exceptions that
// carry the library's message. Ends with "N passed, N failed"; exit status 0 only if none failed.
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

    static int Main()
    {
        try
        {
            StructLayouts();
            WorldRoundTrip();
            ColliderForce();
            Snapshots();
            UnityParts();
            DrawDataLayout();
            CameraDraw();
            EventHelpers();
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
