// The test stands in for Unity. It loads libsandwater with dlopen, as Unity loads a native plugin,
// hands it an interface registry and an IUnityGraphics of its own (unity_abi.h), and drives it the
// way Unity would: device events through the callback the plugin registered, render events through
// the functions GetRenderEventFunc / GetRenderEventAndDataFunc return, on this thread with the
// test's own OpenGL context current (EGL, surfaceless: the "render thread"). At the end it unloads
// the plugin and closes the library.
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>
#include <sandwater/sandwater_unity.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "unity/unity_abi.h"

#ifndef SW_TEST_LIBRARY
#error "SW_TEST_LIBRARY must name the libsandwater.so to load"
#endif

namespace {

bool glRequired() {
    const char* v = std::getenv("SANDWATER_GL_REQUIRED");
    return v && v[0] == '1';
}

// ------------------------------------------------------------------ the library, through dlsym only

struct Sandwater {
    void* handle = nullptr;
    std::string error;
#define SW_TEST_FN(name) decltype(&::name) name = nullptr;
#define SW_TEST_FUNCTIONS(X)                                                                               \
    X(UnityPluginLoad) X(UnityPluginUnload) X(GetRenderEventFunc) X(GetRenderEventAndDataFunc)             \
    X(swGetLastError) X(swDefaultWorldDef) X(swDefaultBoxDef) X(swDefaultFaucetDef) X(swDefaultColliderDef) \
    X(swDefaultModelParams) X(swDefaultParticlesDef) X(swWorld_GetGLBuffer) X(swWorld_IsValid)             \
    X(swUnity_GetPluginInfo) X(swUnity_CreateWorld) X(swUnity_DestroyWorld) X(swUnity_IsValid)             \
    X(swUnity_GetStatus) X(swUnity_AddSandBox) X(swUnity_AddWaterBox) X(swUnity_AddParticles)              \
    X(swUnity_CreateFaucet) X(swUnity_SetFaucet) X(swUnity_DestroyFaucet) X(swUnity_CreateCollider)        \
    X(swUnity_SetColliderTransform) X(swUnity_SetColliderVelocity) X(swUnity_DestroyCollider)              \
    X(swUnity_SetParams) X(swUnity_SetReadback) X(swUnity_GetStats) X(swUnity_CopyBuffer) X(swUnity_GetWorld)
    SW_TEST_FUNCTIONS(SW_TEST_FN)
#undef SW_TEST_FN

    bool open() {
        handle = dlopen(SW_TEST_LIBRARY, RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            error = dlerror();
            return false;
        }
#define SW_TEST_SYM(name)                                                                 \
    name = reinterpret_cast<decltype(name)>(dlsym(handle, #name));                        \
    if (!name) error += std::string(error.empty() ? "" : ", ") + #name;
        SW_TEST_FUNCTIONS(SW_TEST_SYM)
#undef SW_TEST_SYM
        return error.empty();
    }
    int close() {
        const int rc = handle ? dlclose(handle) : 0;
        handle = nullptr;
        return rc;
    }
};

// ------------------------------------------------------------------ Unity, as far as the plugin sees it

struct FakeUnity {
    IUnityInterfaces interfaces{};
    IUnityGraphics graphics{};
    int renderer = kUnityGfxRendererOpenGLCore;
    IUnityGraphicsDeviceEventCallback registered = nullptr;
    IUnityGraphicsDeviceEventCallback unregistered = nullptr;
    int getRendererCalls = 0, graphicsLookups = 0, otherLookups = 0, reserveCalls = 0;

    static FakeUnity*& current() {
        static FakeUnity* p = nullptr;
        return p;
    }
    static bool isGraphics(unsigned long long high, unsigned long long low) {
        return high == SW_UNITY_GRAPHICS_GUID_HIGH && low == SW_UNITY_GRAPHICS_GUID_LOW;
    }
    static IUnityInterface* UNITY_INTERFACE_API getInterfaceSplit(unsigned long long high, unsigned long long low) {
        FakeUnity* u = current();
        if (isGraphics(high, low)) {
            u->graphicsLookups += 1;
            return &u->graphics;
        }
        u->otherLookups += 1;
        return nullptr;
    }
    static IUnityInterface* UNITY_INTERFACE_API getInterface(UnityInterfaceGUID guid) {
        return getInterfaceSplit(guid.high, guid.low);
    }
    static void UNITY_INTERFACE_API registerInterface(UnityInterfaceGUID, IUnityInterface*) {}
    static void UNITY_INTERFACE_API registerInterfaceSplit(unsigned long long, unsigned long long, IUnityInterface*) {}
    static UnityGfxRenderer UNITY_INTERFACE_API getRenderer() {
        current()->getRendererCalls += 1;
        return static_cast<UnityGfxRenderer>(current()->renderer);
    }
    static void UNITY_INTERFACE_API registerCallback(IUnityGraphicsDeviceEventCallback cb) { current()->registered = cb; }
    static void UNITY_INTERFACE_API unregisterCallback(IUnityGraphicsDeviceEventCallback cb) {
        current()->unregistered = cb;
    }
    static int UNITY_INTERFACE_API reserveEventIdRange(int) {
        current()->reserveCalls += 1;
        return 1000;
    }

    explicit FakeUnity(int rendererType) : renderer(rendererType) {
        current() = this;
        interfaces.GetInterface = &getInterface;
        interfaces.RegisterInterface = &registerInterface;
        interfaces.GetInterfaceSplit = &getInterfaceSplit;
        interfaces.RegisterInterfaceSplit = &registerInterfaceSplit;
        graphics.GetRenderer = &getRenderer;
        graphics.RegisterDeviceEventCallback = &registerCallback;
        graphics.UnregisterDeviceEventCallback = &unregisterCallback;
        graphics.ReserveEventIDRange = &reserveEventIdRange;
    }
    ~FakeUnity() { current() = nullptr; }
    void deviceEvent(UnityGfxDeviceEventType type) {
        ASSERT_NE(registered, nullptr);
        registered(type);
    }
};

// ------------------------------------------------------------------ the host's GL context and drawing

using GLuint = unsigned int;
using GLenum = unsigned int;
using GLint = int;
using GLsizei = int;
constexpr GLenum kFramebuffer = 0x8D40, kRenderbuffer = 0x8D41, kRgba8 = 0x8058, kColorAttachment0 = 0x8CE0;
constexpr GLenum kFramebufferComplete = 0x8CD5, kRgba = 0x1908, kUnsignedByte = 0x1401, kRendererString = 0x1F01;
constexpr unsigned kColorBufferBit = 0x4000, kDepthBufferBit = 0x0100;
constexpr GLenum kDepth24 = 0x81A6, kDepthAttachment = 0x8D00, kScissorTest = 0x0C11, kDepthComponent = 0x1902,
                 kFloat = 0x1406;

struct HostGl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    std::string error;
    const unsigned char* (*GetString)(GLenum) = nullptr;
    unsigned char (*IsBuffer)(GLuint) = nullptr;
    void (*GenFramebuffers)(GLsizei, GLuint*) = nullptr;
    void (*BindFramebuffer)(GLenum, GLuint) = nullptr;
    void (*GenRenderbuffers)(GLsizei, GLuint*) = nullptr;
    void (*BindRenderbuffer)(GLenum, GLuint) = nullptr;
    void (*RenderbufferStorage)(GLenum, GLenum, GLsizei, GLsizei) = nullptr;
    void (*FramebufferRenderbuffer)(GLenum, GLenum, GLenum, GLuint) = nullptr;
    GLenum (*CheckFramebufferStatus)(GLenum) = nullptr;
    void (*DeleteFramebuffers)(GLsizei, const GLuint*) = nullptr;
    void (*DeleteRenderbuffers)(GLsizei, const GLuint*) = nullptr;
    void (*Viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;
    void (*ClearColor)(float, float, float, float) = nullptr;
    void (*Clear)(unsigned) = nullptr;
    void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) = nullptr;
    void (*Finish)() = nullptr;
    void (*Scissor)(GLint, GLint, GLsizei, GLsizei) = nullptr;
    void (*Enable)(GLenum) = nullptr;
    void (*Disable)(GLenum) = nullptr;
    void (*ClearDepth)(double) = nullptr;

    // A 4.3 core context on Mesa's surfaceless platform, current on this thread.
    bool create() {
        auto getPlatformDisplay =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (!getPlatformDisplay) return fail("no eglGetPlatformDisplayEXT");
        display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr))
            return fail("no EGL surfaceless display");
        if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(EGL_OPENGL_API) failed");
        const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count < 1) config = nullptr;
        const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
        context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
        if (context == EGL_NO_CONTEXT) return fail("eglCreateContext(4.3 core) failed");
        if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) return fail("eglMakeCurrent failed");
        bool ok = true;
        auto get = [&](auto& fn, const char* name) {
            fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(eglGetProcAddress(name));
            ok = ok && fn != nullptr;
        };
        get(GetString, "glGetString"); get(IsBuffer, "glIsBuffer"); get(GenFramebuffers, "glGenFramebuffers");
        get(BindFramebuffer, "glBindFramebuffer"); get(GenRenderbuffers, "glGenRenderbuffers");
        get(BindRenderbuffer, "glBindRenderbuffer"); get(RenderbufferStorage, "glRenderbufferStorage");
        get(FramebufferRenderbuffer, "glFramebufferRenderbuffer");
        get(CheckFramebufferStatus, "glCheckFramebufferStatus"); get(DeleteFramebuffers, "glDeleteFramebuffers");
        get(DeleteRenderbuffers, "glDeleteRenderbuffers"); get(Viewport, "glViewport");
        get(ClearColor, "glClearColor"); get(Clear, "glClear"); get(ReadPixels, "glReadPixels");
        get(Finish, "glFinish"); get(Scissor, "glScissor"); get(Enable, "glEnable"); get(Disable, "glDisable");
        get(ClearDepth, "glClearDepth");
        return ok ? true : fail("GL entry points missing");
    }
    bool fail(const char* why) {
        error = why;
        return false;
    }
    std::string renderer() const {
        const unsigned char* s = GetString(kRendererString);
        return s ? reinterpret_cast<const char*>(s) : "";
    }
    ~HostGl() {
        if (context != EGL_NO_CONTEXT) {
            eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(display, context);
        }
        eglReleaseThread();
    }
};

// A framebuffer of the host's, the "current target" the draw event draws into.
struct HostTarget {
    const HostGl& gl;
    GLuint fbo = 0, rbo = 0, depth = 0;
    int size;
    HostTarget(const HostGl& g, int s, bool withDepth = false) : gl(g), size(s) {
        gl.GenRenderbuffers(1, &rbo);
        gl.BindRenderbuffer(kRenderbuffer, rbo);
        gl.RenderbufferStorage(kRenderbuffer, kRgba8, size, size);
        gl.GenFramebuffers(1, &fbo);
        gl.BindFramebuffer(kFramebuffer, fbo);
        gl.FramebufferRenderbuffer(kFramebuffer, kColorAttachment0, kRenderbuffer, rbo);
        if (withDepth) {
            gl.GenRenderbuffers(1, &depth);
            gl.BindRenderbuffer(kRenderbuffer, depth);
            gl.RenderbufferStorage(kRenderbuffer, kDepth24, size, size);
            gl.FramebufferRenderbuffer(kFramebuffer, kDepthAttachment, kRenderbuffer, depth);
        }
        gl.Viewport(0, 0, size, size);
    }
    float depthAt(int column, int row) const {  // row 0 at the bottom
        float d = -1.0f;
        gl.ReadPixels(column, row, 1, 1, kDepthComponent, kFloat, &d);
        return d;
    }
    bool complete() const { return gl.CheckFramebufferStatus(kFramebuffer) == kFramebufferComplete; }
    void clear(float r, float g, float b) const {
        gl.ClearColor(r, g, b, 1.0f);
        gl.Clear(kColorBufferBit);
    }
    std::vector<unsigned char> read() const {
        std::vector<unsigned char> pixels(size_t(size) * size_t(size) * 4);
        gl.ReadPixels(0, 0, size, size, kRgba, kUnsignedByte, pixels.data());
        return pixels;
    }
    ~HostTarget() {
        gl.BindFramebuffer(kFramebuffer, 0);
        gl.DeleteFramebuffers(1, &fbo);
        gl.DeleteRenderbuffers(1, &rbo);
        if (depth) gl.DeleteRenderbuffers(1, &depth);
    }
};

// ------------------------------------------------------------------ helpers

swUnityPluginInfo pluginInfo(const Sandwater& sw) {
    swUnityPluginInfo info{};
    EXPECT_EQ(sw.swUnity_GetPluginInfo(&info), SW_OK) << sw.swGetLastError();
    return info;
}

swUnityWorldStatus status(const Sandwater& sw, swUnityWorldId world) {
    swUnityWorldStatus s{};
    EXPECT_EQ(sw.swUnity_GetStatus(world, &s), SW_OK) << sw.swGetLastError();
    return s;
}

swStats stats(const Sandwater& sw, swUnityWorldId world) {
    swStats s{};
    EXPECT_EQ(sw.swUnity_GetStats(world, &s), SW_OK) << sw.swGetLastError();
    return s;
}

swUnityStepData stepData(swUnityWorldId world, float dt) {
    swUnityStepData d{};
    d.structSize = sizeof d;
    d.world = world;
    d.dt = dt;
    return d;
}

// Looking straight down on the domain [0, 0.4]^3 from above its centre.
swUnityDrawData drawData(swUnityWorldId world, int width, int height) {
    swUnityDrawData d{};
    d.structSize = sizeof d;
    d.world = world;
    d.camera.eye = swVec3{0.2f, 1.2f, 0.2f};
    d.camera.target = swVec3{0.2f, 0.0f, 0.2f};
    d.camera.up = swVec3{0.0f, 0.0f, -1.0f};
    d.camera.fovYDegrees = 30.0f;
    d.width = width;
    d.height = height;
    return d;
}

swWorldDef smallWorld(const Sandwater& sw, swBackend backend) {
    swWorldDef def = sw.swDefaultWorldDef();
    def.backend = backend;
    def.domainMax = swVec3{0.4f, 0.4f, 0.4f};
    def.maxParticles = 6000;
    def.threadCount = 1;
    return def;
}

// Sand only over x, z < 0.2: the quarter of the picture where pixels should change.
swBoxDef sandQuarter(const Sandwater& sw) {
    swBoxDef box = sw.swDefaultBoxDef();
    box.lo = swVec3{0.02f, 0.0f, 0.02f};
    box.hi = swVec3{0.18f, 0.06f, 0.18f};
    return box;
}

// The fixture owns the library, the fake Unity and the host's context, and takes them down in
// Unity's order even when a test stops early: unload the plugin (while its Unity and context still
// exist), then the context, then close the library.
class UnityHostTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(sw.open()) << "dlopen " << SW_TEST_LIBRARY << ": " << sw.error; }
    void TearDown() override {
        if (sw.handle && sw.UnityPluginUnload) sw.UnityPluginUnload();  // harmless if already unloaded
        unityHost.reset();
        hostGl.reset();
        EXPECT_EQ(sw.close(), 0) << dlerror();
    }
    // The host's OpenGL context, current; where none can be made the test is skipped (failed where
    // SANDWATER_GL_REQUIRED=1), which the caller sees as IsSkipped() or HasFatalFailure().
    void startHostGl() {
        hostGl = std::make_unique<HostGl>();
        if (hostGl->create()) return;
        if (glRequired()) FAIL() << "SANDWATER_GL_REQUIRED=1 but: " << hostGl->error;
        GTEST_SKIP() << "no OpenGL 4.3 context: " << hostGl->error;
    }
    FakeUnity& makeUnity(int renderer) {
        unityHost = std::make_unique<FakeUnity>(renderer);
        return *unityHost;
    }
    Sandwater sw;
    std::unique_ptr<FakeUnity> unityHost;
    std::unique_ptr<HostGl> hostGl;
};

// ------------------------------------------------------------------ the OpenGL Core host

TEST_F(UnityHostTest, OpenGLCoreHostCreatesStepsAndDrawsAGlWorldInItsOwnContext) {
    startHostGl();
    if (IsSkipped() || HasFatalFailure()) return;
    HostGl& gl = *hostGl;
    UnityRenderingEvent render = sw.GetRenderEventFunc();
    UnityRenderingEventAndData renderWithData = sw.GetRenderEventAndDataFunc();
    ASSERT_NE(render, nullptr);
    ASSERT_NE(renderWithData, nullptr);

    // Events before UnityPluginLoad do nothing (there is no plugin yet) and break nothing.
    render(SW_UNITY_EVENT_PUMP);
    swUnityStepData early = stepData(swUnityWorldId{1, 1}, 0.01f);
    renderWithData(SW_UNITY_EVENT_STEP, &early);
    swUnityPluginInfo info{};
    EXPECT_EQ(sw.swUnity_GetPluginInfo(&info), SW_ERROR_BACKEND_UNAVAILABLE);

    // Load: the plugin finds IUnityGraphics, registers its device callback and runs Initialize
    // itself (it asks for the renderer; the device counts as ready) without the host sending it.
    FakeUnity& unity = makeUnity(kUnityGfxRendererOpenGLCore);
    sw.UnityPluginLoad(&unity.interfaces);
    EXPECT_EQ(unity.graphicsLookups, 1);
    EXPECT_NE(unity.registered, nullptr) << "a device-event callback is registered";
    EXPECT_GE(unity.getRendererCalls, 1) << "Initialize ran at load";
    EXPECT_EQ(unity.reserveCalls, 0) << "ReserveEventIDRange is absent in older Unity versions; never called";
    info = pluginInfo(sw);
    EXPECT_EQ(info.loaded, 1);
    EXPECT_EQ(info.deviceReady, 1);
    EXPECT_EQ(info.deviceEvents, 1u) << "the plugin called Initialize itself";
    EXPECT_EQ(info.unityRenderer, kUnityGfxRendererOpenGLCore);
    EXPECT_EQ(info.glStatus, SW_UNITY_GL_NOT_PROBED) << "no GL at load: the context is looked at on the render thread";

    // Unity sends Initialize as well: a second one is harmless.
    unity.deviceEvent(kUnityGfxDeviceEventInitialize);
    info = pluginInfo(sw);
    EXPECT_EQ(info.deviceEvents, 2u);
    EXPECT_EQ(info.deviceReady, 1);

    // Main thread: a gl world with sand and a faucet, queued. Nothing is created yet.
    swWorldDef def = smallWorld(sw, SW_BACKEND_GL);
    swUnityWorldId world{};
    ASSERT_EQ(sw.swUnity_CreateWorld(&def, &world), SW_OK) << sw.swGetLastError();
    EXPECT_EQ(sw.swUnity_IsValid(world), 1);
    EXPECT_EQ(status(sw, world).state, SW_UNITY_WORLD_PENDING);
    swBoxDef box = sandQuarter(sw);
    ASSERT_EQ(sw.swUnity_AddSandBox(world, &box), SW_OK) << sw.swGetLastError();
    swFaucetDef tap = sw.swDefaultFaucetDef();
    tap.position = swVec3{0.1f, 0.3f, 0.1f};
    tap.radius = 0.02f;
    tap.rate = 3000.0f;
    uint32_t faucet = 0;
    ASSERT_EQ(sw.swUnity_CreateFaucet(world, &tap, &faucet), SW_OK) << sw.swGetLastError();
    EXPECT_EQ(faucet, 1u);
    const uint32_t readback = (1u << SW_BUFFER_POSITIONS) | (1u << SW_BUFFER_WETNESS) | (1u << SW_BUFFER_IDS) |
                              (1u << SW_BUFFER_PHASE);
    ASSERT_EQ(sw.swUnity_SetReadback(world, readback), SW_OK);
    swStats early_stats{};
    EXPECT_EQ(sw.swUnity_GetStats(world, &early_stats), SW_ERROR_NOT_READY) << "nothing has run on the render thread";
    EXPECT_EQ(status(sw, world).commandsQueued, 2u);

    // Unknown event ids are counted and change nothing.
    render(0);
    render(12345);
    renderWithData(-1, &early);
    info = pluginInfo(sw);
    EXPECT_EQ(info.eventsUnknown, 3u);
    EXPECT_EQ(info.eventsHandled, 0u);
    EXPECT_EQ(status(sw, world).state, SW_UNITY_WORLD_PENDING);

    // Render thread: the first pump looks at the host's context, creates the world in it and runs
    // the queue.
    render(SW_UNITY_EVENT_PUMP);
    info = pluginInfo(sw);
    EXPECT_EQ(info.eventsHandled, 1u);
    EXPECT_EQ(info.glStatus, SW_UNITY_GL_AVAILABLE) << info.glRenderer;
    EXPECT_EQ(std::string(info.glRenderer), gl.renderer());
    swUnityWorldStatus st = status(sw, world);
    ASSERT_EQ(st.state, SW_UNITY_WORLD_READY) << st.reason;
    EXPECT_EQ(st.backend, SW_BACKEND_GL) << st.reason;
    EXPECT_NE(std::string(st.reason).find("Unity's OpenGL context"), std::string::npos) << st.reason;
    EXPECT_EQ(st.commandsRun, 2u);
    EXPECT_EQ(st.commandsFailed, 0u) << st.lastErrorMessage;
    EXPECT_EQ(st.commandsQueued, 0u);
    const swStats first = stats(sw, world);
    EXPECT_EQ(first.backend, SW_BACKEND_GL);
    EXPECT_EQ(first.sandCount, 8u * 8u * 3u) << "the box holds an 8 x 8 x 3 lattice of grains";
    EXPECT_EQ(first.fluidCount, 0u);

    // The world's GL objects live in the host's context.
    swWorldId inner{};
    ASSERT_EQ(sw.swUnity_GetWorld(world, &inner), SW_OK) << sw.swGetLastError();
    swGLBufferView glPositions{};
    ASSERT_EQ(sw.swWorld_GetGLBuffer(inner, SW_BUFFER_POSITIONS, &glPositions), SW_OK) << sw.swGetLastError();
    EXPECT_EQ(gl.IsBuffer(glPositions.name), 1) << "buffer " << glPositions.name << " is a name of the host's context";

    // Step through the render event, as CommandBuffer.IssuePluginEventAndData would.
    swUnityStepData step = stepData(world, 1.0f / 60.0f);
    for (int frame = 0; frame < 12; ++frame) renderWithData(SW_UNITY_EVENT_STEP, &step);
    st = status(sw, world);
    EXPECT_EQ(st.steps, 12u);
    EXPECT_EQ(st.stepsFailed, 0u) << st.lastErrorMessage;
    // A gl world's snapshot is read back without stalling the render thread: it lands at an event
    // after its copies finished on the GPU (at once on llvmpipe, most often). Events pump until then.
    for (int k = 0; k < 5000 && std::abs(stats(sw, world).time - 12.0 / 60.0) > 1e-5; ++k) {
        render(SW_UNITY_EVENT_PUMP);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const swStats after = stats(sw, world);
    EXPECT_NEAR(after.time, 12.0 / 60.0, 1e-5);
    EXPECT_EQ(after.sandCount, first.sandCount);
    EXPECT_GT(after.fluidCount + after.wetCount + after.overwetCount, 0u) << "the faucet poured";
    EXPECT_NEAR(after.waterTotal, after.waterEmitted, 1e-3 * after.waterEmitted + 1e-9) << "water is conserved";

    // The main thread reads the snapshot: positions inside the domain, ids unique, phases counted.
    uint32_t count = 0;
    ASSERT_EQ(sw.swUnity_CopyBuffer(world, SW_BUFFER_POSITIONS, nullptr, 0, &count), SW_OK);
    ASSERT_EQ(count, after.particleCount);
    std::vector<float> positions(size_t(count) * 3);
    std::vector<float> wetness(count);
    std::vector<uint32_t> ids(count);
    std::vector<uint8_t> phase(count);
    ASSERT_EQ(sw.swUnity_CopyBuffer(world, SW_BUFFER_POSITIONS, positions.data(), count, &count), SW_OK);
    ASSERT_EQ(sw.swUnity_CopyBuffer(world, SW_BUFFER_WETNESS, wetness.data(), count, &count), SW_OK);
    ASSERT_EQ(sw.swUnity_CopyBuffer(world, SW_BUFFER_IDS, ids.data(), count, &count), SW_OK);
    ASSERT_EQ(sw.swUnity_CopyBuffer(world, SW_BUFFER_PHASE, phase.data(), count, &count), SW_OK);
    uint32_t sand = 0;
    for (uint32_t i = 0; i < count; ++i) {
        for (int a = 0; a < 3; ++a) {
            ASSERT_TRUE(std::isfinite(positions[3 * i + a])) << "particle " << i;
            EXPECT_GE(positions[3 * i + a], 0.0f);
            EXPECT_LE(positions[3 * i + a], 0.4f);
        }
        EXPECT_GE(wetness[i], 0.0f);
        sand += phase[i] == SW_PHASE_SAND ? 1 : 0;
    }
    EXPECT_EQ(sand, after.sandCount);
    EXPECT_EQ(std::set<uint32_t>(ids.begin(), ids.end()).size(), size_t(count)) << "ids are unique";
    std::vector<float> small(4);
    EXPECT_EQ(sw.swUnity_CopyBuffer(world, SW_BUFFER_POSITIONS, small.data(), 1, &count), SW_ERROR_CAPACITY);
    EXPECT_EQ(sw.swUnity_CopyBuffer(world, SW_BUFFER_RADIUS, nullptr, 0, &count), SW_ERROR_NOT_MAPPED)
        << "radius was not asked for";

    // Bad step events are rejected (plugin) or fail (world) and change nothing.
    const uint64_t rejectedBefore = pluginInfo(sw).eventsRejected;
    render(SW_UNITY_EVENT_STEP);  // no data through the data-less function
    swUnityStepData badSize = step;
    badSize.structSize = 3;
    renderWithData(SW_UNITY_EVENT_STEP, &badSize);
    swUnityStepData stale = stepData(swUnityWorldId{world.index1, world.generation + 7}, 0.01f);
    renderWithData(SW_UNITY_EVENT_STEP, &stale);
    renderWithData(SW_UNITY_EVENT_STEP, nullptr);
    info = pluginInfo(sw);
    EXPECT_EQ(info.eventsRejected, rejectedBefore + 4);
    EXPECT_NE(std::string(info.lastEventError).find("needs a swUnityStepData"), std::string::npos) << info.lastEventError;
    swUnityStepData nanStep = stepData(world, std::nanf(""));
    renderWithData(SW_UNITY_EVENT_STEP, &nanStep);
    st = status(sw, world);
    EXPECT_EQ(st.steps, 12u);
    EXPECT_EQ(st.stepsFailed, 1u);
    EXPECT_EQ(st.lastError, SW_ERROR_NOT_FINITE);
    EXPECT_NE(std::string(st.lastErrorMessage).find("dt"), std::string::npos) << st.lastErrorMessage;
    EXPECT_NEAR(stats(sw, world).time, after.time, 1e-9) << "a failed step did not advance";

    // Draw into a framebuffer the host owns, with the camera C# passed.
    HostTarget target(gl, 64);
    ASSERT_TRUE(target.complete());
    target.clear(0.0f, 0.0f, 1.0f);
    swUnityDrawData draw = drawData(world, 64, 64);
    renderWithData(SW_UNITY_EVENT_DRAW, &draw);
    swUnityDrawData fromViewport = drawData(world, 0, 0);  // both 0: the viewport's size
    renderWithData(SW_UNITY_EVENT_DRAW, &fromViewport);
    st = status(sw, world);
    const std::vector<unsigned char> pixels = target.read();
    // The draw reached the renderer. pixels (64 x 64, glReadPixels order: row 0 at the bottom): the
    // camera looks straight down from 1.2 m with up = -z and a 30 deg fov, so 32 pixels span
    // 1.2 tan(15 deg) = 0.32 m and the sand quarter (x, z in [0.02, 0.18]) covers columns 14..30
    // and rows 34..50. The opposite quarter (columns >= 40, rows <= 24: x, z > 0.25, away from the
    // faucet's stream at x = z = 0.1) holds no particle: the renderer's background, one colour,
    // written over the test's blue (the renderer writes every pixel; no ground layer for Unity).
    EXPECT_EQ(st.draws, 2u);
    EXPECT_EQ(st.drawsFailed, 0u);
    EXPECT_EQ(st.lastDrawResult, SW_OK) << st.lastDrawMessage;
    auto at = [&](int col, int row) { return &pixels[(size_t(row) * 64 + size_t(col)) * 4]; };
    const uint8_t* bg = at(63, 0);
    EXPECT_FALSE(bg[0] == 0 && bg[1] == 0 && bg[2] == 255) << "the renderer wrote its background";
    int farOff = 0, sandDiffers = 0, sandTotal = 0;
    for (int row = 0; row <= 24; ++row)
        for (int col = 40; col < 64; ++col) farOff += std::memcmp(at(col, row), bg, 3) != 0 ? 1 : 0;
    for (int row = 37; row <= 47; ++row)
        for (int col = 17; col <= 27; ++col) {
            ++sandTotal;
            sandDiffers += std::memcmp(at(col, row), bg, 3) != 0 ? 1 : 0;
        }
    EXPECT_EQ(farOff, 0) << "nothing is drawn where there is no sand";
    EXPECT_GE(sandDiffers * 10, sandTotal * 8) << sandDiffers << " of " << sandTotal << " sand pixels drawn";

    // Malformed draw data is rejected before the world is touched.
    swUnityDrawData badCamera = drawData(world, 64, 64);
    badCamera.camera.fovYDegrees = 0.0f;
    swUnityDrawData badSizeDraw = drawData(world, -4, 64);
    const uint64_t rejectedBeforeDraw = pluginInfo(sw).eventsRejected;
    renderWithData(SW_UNITY_EVENT_DRAW, &badCamera);
    renderWithData(SW_UNITY_EVENT_DRAW, &badSizeDraw);
    render(SW_UNITY_EVENT_DRAW);
    EXPECT_EQ(pluginInfo(sw).eventsRejected, rejectedBeforeDraw + 3);
    EXPECT_EQ(status(sw, world).drawsFailed, 0u) << "rejected events never reach the renderer";

    // A command that the library refuses on the render thread is dropped, counted, and explained.
    swBoxDef inverted = sandQuarter(sw);
    std::swap(inverted.lo, inverted.hi);
    ASSERT_EQ(sw.swUnity_AddSandBox(world, &inverted), SW_OK) << "its form is fine; the library checks the rest";
    render(SW_UNITY_EVENT_PUMP);
    st = status(sw, world);
    EXPECT_EQ(st.commandsFailed, 1u);
    EXPECT_EQ(st.lastError, SW_ERROR_INVALID_BOX);
    EXPECT_NE(std::string(st.lastErrorMessage).find("swWorld_AddSandBox"), std::string::npos) << st.lastErrorMessage;
    EXPECT_EQ(stats(sw, world).sandCount, first.sandCount);

    // AUTO on the host's context: gl on a hardware GPU, cpu on a software rasteriser (as swCreateWorld).
    swWorldDef autoDef = smallWorld(sw, SW_BACKEND_AUTO);
    swUnityWorldId autoWorld{};
    ASSERT_EQ(sw.swUnity_CreateWorld(&autoDef, &autoWorld), SW_OK);
    render(SW_UNITY_EVENT_PUMP);
    st = status(sw, autoWorld);
    ASSERT_EQ(st.state, SW_UNITY_WORLD_READY) << st.reason;
    const bool software = gl.renderer().find("llvmpipe") != std::string::npos;
    EXPECT_EQ(st.backend, software ? SW_BACKEND_CPU : SW_BACKEND_GL) << st.reason;
    if (software) {
        EXPECT_NE(std::string(st.reason).find("software rasteriser"), std::string::npos) << st.reason;
    }
    EXPECT_EQ(sw.swUnity_DestroyWorld(autoWorld), SW_OK);

    // Shutdown: Unity's context is still current; every gl world and its GL objects go now.
    unity.deviceEvent(kUnityGfxDeviceEventShutdown);
    st = status(sw, world);
    EXPECT_EQ(st.state, SW_UNITY_WORLD_LOST);
    EXPECT_EQ(gl.IsBuffer(glPositions.name), 0) << "the world's buffers were deleted";
    EXPECT_EQ(sw.swWorld_IsValid(inner), 0);
    EXPECT_EQ(sw.swUnity_AddSandBox(world, &box), SW_ERROR_BACKEND_UNAVAILABLE) << "a lost world takes no commands";
    info = pluginInfo(sw);
    EXPECT_EQ(info.deviceReady, 0);

    // Events while there is no device are ignored and counted; a world made now waits for the next one.
    swUnityWorldId later{};
    ASSERT_EQ(sw.swUnity_CreateWorld(&def, &later), SW_OK);
    ASSERT_EQ(sw.swUnity_AddSandBox(later, &box), SW_OK);
    const uint64_t ignoredBefore = info.eventsIgnored;
    render(SW_UNITY_EVENT_PUMP);
    renderWithData(SW_UNITY_EVENT_STEP, &step);
    EXPECT_EQ(pluginInfo(sw).eventsIgnored, ignoredBefore + 2);
    EXPECT_EQ(status(sw, later).state, SW_UNITY_WORLD_PENDING);
    unity.deviceEvent(kUnityGfxDeviceEventInitialize);
    render(SW_UNITY_EVENT_PUMP);
    st = status(sw, later);
    EXPECT_EQ(st.state, SW_UNITY_WORLD_READY) << st.reason;
    EXPECT_EQ(st.backend, SW_BACKEND_GL);
    EXPECT_EQ(stats(sw, later).sandCount, first.sandCount);
    EXPECT_EQ(sw.swUnity_DestroyWorld(world), SW_OK);
    EXPECT_EQ(sw.swUnity_IsValid(world), 0);
    EXPECT_EQ(sw.swUnity_DestroyWorld(world), SW_ERROR_STALE_ID);

    // Shutdown then unload, as Unity does; the callback goes, and later events find no plugin.
    unity.deviceEvent(kUnityGfxDeviceEventShutdown);
    sw.UnityPluginUnload();
    EXPECT_EQ(unity.unregistered, unity.registered);
    EXPECT_EQ(sw.swUnity_GetPluginInfo(&info), SW_ERROR_BACKEND_UNAVAILABLE);
    render(SW_UNITY_EVENT_PUMP);
    renderWithData(SW_UNITY_EVENT_STEP, &step);
    EXPECT_EQ(sw.swUnity_IsValid(later), 0);
}

// ------------------------------------------------------------------ drawn in Unity's frame

// What SandWaterCameraDraw sends: Unity's camera as matrices, drawn into Unity's target, which holds
// the scene already. The host plays Unity: a scene quad (a plane at eye depth 0.5 over the left half
// of the picture, written into colour and depth by a scissored clear) and blue elsewhere with an
// empty depth buffer. Sand in front of the quad must cover it, sand behind it must stay hidden, and
// the same sand beside the quad must show.
TEST_F(UnityHostTest, InUnitysFrameSandInFrontOfTheScenesQuadCoversItAndSandBehindItIsHidden) {
    startHostGl();
    if (IsSkipped() || HasFatalFailure()) return;
    HostGl& gl = *hostGl;
    FakeUnity& unity = makeUnity(kUnityGfxRendererOpenGLCore);
    sw.UnityPluginLoad(&unity.interfaces);
    UnityRenderingEventAndData renderWithData = sw.GetRenderEventAndDataFunc();
    UnityRenderingEvent render = sw.GetRenderEventFunc();
    swWorldDef def = smallWorld(sw, SW_BACKEND_GL);
    swUnityWorldId world{};
    ASSERT_EQ(sw.swUnity_CreateWorld(&def, &world), SW_OK) << sw.swGetLastError();
    swBoxDef front = sw.swDefaultBoxDef(), behind = sw.swDefaultBoxDef();
    front.lo = swVec3{0.12f, 0.0f, 0.28f};  // eye depth 0.34 to 0.42, left of the centre
    front.hi = swVec3{0.18f, 0.06f, 0.36f};
    behind.lo = swVec3{0.08f, 0.1f, 0.04f};  // eye depth 0.58 to 0.66, across the centre
    behind.hi = swVec3{0.32f, 0.16f, 0.12f};
    ASSERT_EQ(sw.swUnity_AddSandBox(world, &front), SW_OK) << sw.swGetLastError();
    ASSERT_EQ(sw.swUnity_AddSandBox(world, &behind), SW_OK) << sw.swGetLastError();
    render(SW_UNITY_EVENT_PUMP);
    ASSERT_EQ(status(sw, world).state, SW_UNITY_WORLD_READY) << status(sw, world).reason;

    // Unity's camera at (0.2, 0.1, 0.7) looking down -z, fov 40, near 0.05, far 3, as
    // worldToCameraMatrix and GL.GetGPUProjectionMatrix give it under OpenGL Core (column-major).
    const int size = 64;
    swUnityDrawData draw{};
    draw.structSize = sizeof draw;
    draw.world = world;
    draw.engineCamera = 1;
    draw.view[0] = draw.view[5] = draw.view[10] = draw.view[15] = 1.0f;
    draw.view[12] = -0.2f, draw.view[13] = -0.1f, draw.view[14] = -0.7f;
    const double n = 0.05, f = 3.0, t = 1.0 / std::tan(20.0 * 3.14159265358979323846 / 180.0);
    const double A = (f + n) / (n - f), B = 2.0 * f * n / (n - f);
    draw.projection[0] = draw.projection[5] = float(t);
    draw.projection[10] = float(A);
    draw.projection[11] = -1.0f;
    draw.projection[14] = float(B);
    draw.depthConvention = SW_DEPTH_NEGATIVE_ONE_TO_ONE;
    auto windowDepth = [&](double z) { return float(((A * -z + B) / z) * 0.5 + 0.5); };
    auto pixel = [&](double x, double y, double z, int* column, int* row) {  // row 0 at the bottom
        const double d = 0.7 - z;
        *column = int(std::floor((t * (x - 0.2) / d * 0.5 + 0.5) * size));
        *row = int(std::floor((t * (y - 0.1) / d * 0.5 + 0.5) * size));
    };

    HostTarget target(gl, size, true);
    ASSERT_TRUE(target.complete());
    target.clear(0.0f, 0.0f, 1.0f);  // blue, depth 1
    gl.ClearDepth(1.0);
    gl.Clear(kDepthBufferBit);
    gl.Enable(kScissorTest);  // the quad: magenta at eye depth 0.5 over the left half
    gl.Scissor(0, 0, size / 2, size);
    gl.ClearDepth(double(windowDepth(0.5)));
    target.clear(1.0f, 0.0f, 1.0f);
    gl.Clear(kDepthBufferBit);
    gl.Disable(kScissorTest);
    const float quad = target.depthAt(2, 2);
    renderWithData(SW_UNITY_EVENT_DRAW, &draw);
    const swUnityWorldStatus st = status(sw, world);
    EXPECT_EQ(st.draws, 1u);
    EXPECT_EQ(st.lastDrawResult, SW_OK) << st.lastDrawMessage;
    const std::vector<unsigned char> pixels = target.read();
    auto at = [&](int col, int row) { return &pixels[(size_t(row) * size + size_t(col)) * 4]; };
    auto isSand = [](const unsigned char* p) { return p[0] > p[2] + 20 && p[1] > 20; };  // warm, not magenta
    int fc, fr, hc, hr, vc, vr;
    pixel(0.15, 0.03, 0.36, &fc, &fr);  // the front sand, over the quad
    pixel(0.14, 0.13, 0.12, &hc, &hr);  // the far sand, behind the quad
    pixel(0.26, 0.13, 0.12, &vc, &vr);  // the far sand, beside the quad
    ASSERT_LT(fc, size / 2);
    ASSERT_LT(hc, size / 2);
    ASSERT_GE(vc, size / 2);
    const unsigned char* p = at(fc, fr);
    EXPECT_TRUE(isSand(p)) << "sand in front covers the quad: " << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
    EXPECT_LT(target.depthAt(fc, fr), quad) << "and writes its depth";
    p = at(hc, hr);
    EXPECT_TRUE(p[0] == 255 && p[1] == 0 && p[2] == 255) << "sand behind the quad is hidden: " << int(p[0]) << " "
                                                          << int(p[1]) << " " << int(p[2]);
    EXPECT_EQ(target.depthAt(hc, hr), quad);
    p = at(vc, vr);
    EXPECT_TRUE(isSand(p)) << "the same sand beside the quad shows: " << int(p[0]) << " " << int(p[1]) << " "
                           << int(p[2]);
    p = at(size - 2, size - 2);
    EXPECT_TRUE(p[0] == 0 && p[1] == 0 && p[2] == 255) << "Unity's pixels with nothing in front are kept";
    EXPECT_EQ(target.depthAt(size - 2, size - 2), 1.0f);

    // A matrix Unity could not have given (a scaled view) is refused by the draw, with the reason.
    swUnityDrawData scaled = draw;
    scaled.view[0] = 2.0f;
    renderWithData(SW_UNITY_EVENT_DRAW, &scaled);
    const swUnityWorldStatus after = status(sw, world);
    EXPECT_EQ(after.drawsFailed, 1u);
    EXPECT_NE(std::string(after.lastDrawMessage).find("rigid"), std::string::npos) << after.lastDrawMessage;
}

// ------------------------------------------------------------------ another renderer

TEST_F(UnityHostTest, UnderDirect3D11AGlWorldRunsOnCpuAndDrawingIsUnavailable) {
    FakeUnity& unity = makeUnity(kUnityGfxRendererD3D11);
    sw.UnityPluginLoad(&unity.interfaces);
    swUnityPluginInfo info = pluginInfo(sw);
    EXPECT_EQ(info.unityRenderer, kUnityGfxRendererD3D11);
    EXPECT_EQ(info.glStatus, SW_UNITY_GL_UNAVAILABLE);
    EXPECT_NE(std::string(info.glRenderer).find("Direct3D 11"), std::string::npos) << info.glRenderer;

    swWorldDef def = smallWorld(sw, SW_BACKEND_GL);
    swUnityWorldId world{};
    ASSERT_EQ(sw.swUnity_CreateWorld(&def, &world), SW_OK) << sw.swGetLastError();
    swBoxDef box = sandQuarter(sw);
    ASSERT_EQ(sw.swUnity_AddSandBox(world, &box), SW_OK);
    ASSERT_EQ(sw.swUnity_SetReadback(world, 1u << SW_BUFFER_POSITIONS), SW_OK);
    UnityRenderingEventAndData renderWithData = sw.GetRenderEventAndDataFunc();
    swUnityStepData step = stepData(world, 1.0f / 60.0f);
    renderWithData(SW_UNITY_EVENT_STEP, &step);  // pumps first: creates, adds, then steps
    renderWithData(SW_UNITY_EVENT_STEP, &step);
    swUnityWorldStatus st = status(sw, world);
    ASSERT_EQ(st.state, SW_UNITY_WORLD_READY) << st.reason;
    EXPECT_EQ(st.backend, SW_BACKEND_CPU);
    EXPECT_NE(std::string(st.reason).find("OpenGL Core"), std::string::npos) << st.reason;
    EXPECT_EQ(st.steps, 2u);
    const swStats s = stats(sw, world);
    EXPECT_EQ(s.backend, SW_BACKEND_CPU);
    EXPECT_EQ(s.sandCount, 8u * 8u * 3u);
    EXPECT_NEAR(s.time, 2.0 / 60.0, 1e-6);

    swUnityDrawData draw = drawData(world, 32, 32);
    renderWithData(SW_UNITY_EVENT_DRAW, &draw);
    st = status(sw, world);
    EXPECT_EQ(st.draws, 0u);
    EXPECT_EQ(st.drawsFailed, 1u);
    EXPECT_EQ(st.lastDrawResult, SW_ERROR_BACKEND_UNAVAILABLE);
    EXPECT_NE(std::string(st.lastDrawMessage).find("Direct3D 11"), std::string::npos) << st.lastDrawMessage;

    // Unloading with a live world destroys it.
    sw.UnityPluginUnload();
    EXPECT_EQ(unity.unregistered, unity.registered);
    EXPECT_EQ(sw.swUnity_IsValid(world), 0);
}

// ------------------------------------------------------------------ bad input on the main thread

TEST_F(UnityHostTest, MalformedCallsFailAtOnceAndQueueNothing) {
    FakeUnity& unity = makeUnity(kUnityGfxRendererNull);
    sw.UnityPluginLoad(&unity.interfaces);
    swWorldDef def = smallWorld(sw, SW_BACKEND_CPU);
    swUnityWorldId world{};
    EXPECT_EQ(sw.swUnity_CreateWorld(nullptr, &world), SW_ERROR_NULL_POINTER);
    EXPECT_EQ(sw.swUnity_CreateWorld(&def, nullptr), SW_ERROR_NULL_POINTER);
    swWorldDef inverted = def;
    inverted.domainMax = swVec3{-1.0f, 1.0f, 1.0f};
    EXPECT_EQ(sw.swUnity_CreateWorld(&inverted, &world), SW_ERROR_INVALID_BOX)
        << "the def is checked now, as swCreateWorld checks it";
    EXPECT_NE(std::string(sw.swGetLastError()).find("swUnity_CreateWorld"), std::string::npos) << sw.swGetLastError();
    EXPECT_EQ(world.index1, 0u);
    swWorldDef badSize = def;
    badSize.structSize = 1;
    EXPECT_EQ(sw.swUnity_CreateWorld(&badSize, &world), SW_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(pluginInfo(sw).worldCount, 0u);

    ASSERT_EQ(sw.swUnity_CreateWorld(&def, &world), SW_OK);
    swBoxDef box = sandQuarter(sw);
    swBoxDef badBox = box;
    badBox.structSize = 0;
    EXPECT_EQ(sw.swUnity_AddSandBox(world, nullptr), SW_ERROR_NULL_POINTER);
    EXPECT_EQ(sw.swUnity_AddWaterBox(world, &badBox), SW_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(sw.swUnity_AddSandBox(swUnityWorldId{world.index1, world.generation + 1}, &box), SW_ERROR_STALE_ID);
    EXPECT_EQ(sw.swUnity_AddSandBox(swUnityWorldId{}, &box), SW_ERROR_STALE_ID);
    swParticlesDef particles = sw.swDefaultParticlesDef();
    particles.count = 3;  // positions NULL
    EXPECT_EQ(sw.swUnity_AddParticles(world, &particles), SW_ERROR_NULL_POINTER);
    particles.phase = static_cast<swPhase>(9);
    EXPECT_EQ(sw.swUnity_AddParticles(world, &particles), SW_ERROR_INVALID_ARGUMENT);
    uint32_t handle = 77;
    swFaucetDef tap = sw.swDefaultFaucetDef();
    tap.position = swVec3{0.2f, 0.3f, 0.2f};
    EXPECT_EQ(sw.swUnity_CreateFaucet(world, &tap, nullptr), SW_ERROR_NULL_POINTER);
    EXPECT_EQ(sw.swUnity_SetFaucet(world, 1, &tap), SW_ERROR_STALE_ID) << "no faucet 1 yet";
    EXPECT_EQ(sw.swUnity_DestroyFaucet(world, 0), SW_ERROR_STALE_ID);
    EXPECT_EQ(sw.swUnity_SetColliderTransform(world, 1, swVec3{}, swQuat{0, 0, 0, 1}), SW_ERROR_STALE_ID);
    EXPECT_EQ(sw.swUnity_SetReadback(world, 1u), SW_ERROR_INVALID_ARGUMENT) << "bit 0 names no buffer";
    EXPECT_EQ(sw.swUnity_SetReadback(world, 1u << 30), SW_ERROR_INVALID_ARGUMENT);
    swModelParams params = sw.swDefaultModelParams(0.01f);
    params.structSize = 5;
    EXPECT_EQ(sw.swUnity_SetParams(world, &params), SW_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(status(sw, world).commandsQueued, 0u) << "no failed call queued anything";
    EXPECT_EQ(handle, 77u);

    // A static collider cannot be given a velocity; a destroyed faucet's handle goes stale at once.
    swColliderDef wall = sw.swDefaultColliderDef();
    wall.position = swVec3{0.3f, 0.1f, 0.3f};
    uint32_t collider = 0;
    ASSERT_EQ(sw.swUnity_CreateCollider(world, &wall, &collider), SW_OK);
    EXPECT_EQ(sw.swUnity_SetColliderVelocity(world, collider, swVec3{1, 0, 0}, swVec3{}), SW_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(sw.swUnity_SetColliderTransform(world, collider, swVec3{std::nanf(""), 0, 0}, swQuat{0, 0, 0, 1}),
              SW_ERROR_NOT_FINITE);
    ASSERT_EQ(sw.swUnity_SetColliderTransform(world, collider, swVec3{0.3f, 0.12f, 0.3f}, swQuat{0, 0, 0, 1}), SW_OK);
    ASSERT_EQ(sw.swUnity_CreateFaucet(world, &tap, &handle), SW_OK);
    tap.speed = -1.0f;  // the library refuses it on the render thread; the faucet stays as it was
    ASSERT_EQ(sw.swUnity_SetFaucet(world, handle, &tap), SW_OK);
    ASSERT_EQ(sw.swUnity_DestroyFaucet(world, handle), SW_OK);
    EXPECT_EQ(sw.swUnity_DestroyFaucet(world, handle), SW_ERROR_STALE_ID);
    EXPECT_EQ(status(sw, world).commandsQueued, 5u);
    sw.GetRenderEventFunc()(SW_UNITY_EVENT_PUMP);
    const swUnityWorldStatus st = status(sw, world);
    EXPECT_EQ(st.state, SW_UNITY_WORLD_READY) << st.reason;
    EXPECT_EQ(st.backend, SW_BACKEND_CPU);
    EXPECT_EQ(st.commandsRun, 5u);
    EXPECT_EQ(st.commandsFailed, 1u) << "the negative speed";
    EXPECT_EQ(st.lastError, SW_ERROR_OUT_OF_RANGE);
    EXPECT_NE(std::string(st.lastErrorMessage).find("speed"), std::string::npos) << st.lastErrorMessage;

    // A faucet whose creation the library refused: later commands on it fail with that reason.
    swFaucetDef outside = sw.swDefaultFaucetDef();  // at (0.5, 0.8, 0.5), outside this 0.4 m domain
    uint32_t lost = 0;
    ASSERT_EQ(sw.swUnity_CreateFaucet(world, &outside, &lost), SW_OK);
    ASSERT_EQ(sw.swUnity_SetFaucet(world, lost, &outside), SW_OK);
    sw.GetRenderEventFunc()(SW_UNITY_EVENT_PUMP);
    const swUnityWorldStatus after = status(sw, world);
    EXPECT_EQ(after.commandsFailed, 3u);
    EXPECT_EQ(after.lastError, SW_ERROR_STALE_ID);
    EXPECT_NE(std::string(after.lastErrorMessage).find("its creation failed"), std::string::npos)
        << after.lastErrorMessage;
}

}  // namespace
