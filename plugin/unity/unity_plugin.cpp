// The Unity plugin's state and its render-thread work. Hosted worlds are driven through the public
// C API only, so the checks and error texts are the library's own.
#include "unity/unity_plugin.h"

#include "unity/unity_draw.h"

#include "core/backend.h"

#if SANDWATER_HAVE_GL
#include "platform/gl/gl_context.h"
#endif

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>

namespace sw::unity {

namespace {

template <size_t N>
void copyText(char (&dst)[N], const std::string& text) {
    std::snprintf(dst, N, "%s", text.c_str());
}

constexpr uint32_t kGlViewport = 0x0BA2;  // GL_VIEWPORT

}  // namespace

const char* rendererName(int renderer) {
    switch (renderer) {
        case kUnityGfxRendererD3D11: return "Direct3D 11";
        case kUnityGfxRendererNull: return "the null device (batch mode)";
        case kUnityGfxRendererOpenGLES20: return "OpenGL ES 2.0";
        case kUnityGfxRendererOpenGLES30: return "OpenGL ES 3";
        case kUnityGfxRendererMetal: return "Metal";
        case kUnityGfxRendererOpenGLCore: return "OpenGL Core";
        case kUnityGfxRendererD3D12: return "Direct3D 12";
        case kUnityGfxRendererVulkan: return "Vulkan";
        default: return "an unknown renderer";
    }
}

// ------------------------------------------------------------------ load, unload, device events

UnityPlugin::UnityPlugin(IUnityInterfaces* interfaces, IUnityGraphicsDeviceEventCallback deviceCallback)
    : interfaces_(interfaces), deviceCallback_(deviceCallback) {
    info_.structSize = sizeof(swUnityPluginInfo);
    info_.loaded = 1;
    if (interfaces_ && interfaces_->GetInterfaceSplit)
        graphics_ = static_cast<IUnityGraphics*>(
            interfaces_->GetInterfaceSplit(SW_UNITY_GRAPHICS_GUID_HIGH, SW_UNITY_GRAPHICS_GUID_LOW));
    if (graphics_ && graphics_->RegisterDeviceEventCallback && deviceCallback_)
        graphics_->RegisterDeviceEventCallback(deviceCallback_);
    // The device may exist already: Unity sends Initialize only to plugins loaded before it.
    onDeviceEvent(kUnityGfxDeviceEventInitialize);
}

UnityPlugin::~UnityPlugin() {
    if (graphics_ && graphics_->UnregisterDeviceEventCallback && deviceCallback_)
        graphics_->UnregisterDeviceEventCallback(deviceCallback_);
    std::lock_guard<std::mutex> events(eventMutex_);
    std::vector<std::shared_ptr<HostedWorld>> all;
    {
        std::lock_guard<std::mutex> table(tableMutex_);
        worlds_.forEachLive([&](SlotId, std::shared_ptr<HostedWorld>& h) { all.push_back(std::move(h)); });
        worlds_.clear();
    }
    // In Unity the device shut down before unload, so gl worlds are gone already; whatever is left
    // is destroyed here (cpu worlds, and gl worlds of a host that never sent Shutdown).
    for (auto& h : all) destroyWorldNow(*h);
#if SANDWATER_HAVE_GL
    glHost_.reset();
#endif
}

void UnityPlugin::onDeviceEvent(int type) {
    std::lock_guard<std::mutex> events(eventMutex_);
    {
        std::lock_guard<std::mutex> lock(infoMutex_);
        info_.deviceEvents += 1;
    }
    switch (type) {
        case kUnityGfxDeviceEventInitialize: initializeDevice(); break;
        case kUnityGfxDeviceEventShutdown: shutdownDevice(); break;
        default: break;  // BeforeReset / AfterReset: OpenGL keeps its objects across a reset
    }
}

// No GL here: when UnityPluginLoad runs this itself, Unity's context need not be current on this
// thread. The context is looked at by the first render-thread event (probeGl), where it is.
void UnityPlugin::initializeDevice() {
    renderer_ = graphics_ && graphics_->GetRenderer ? int(graphics_->GetRenderer()) : int(kUnityGfxRendererNull);
    deviceReady_ = true;
#if SANDWATER_HAVE_GL
    glHost_.reset();
#endif
    if (renderer_ == kUnityGfxRendererOpenGLCore) {
        glStatus_ = SW_UNITY_GL_NOT_PROBED;
        glRenderer_.clear();
    } else {
        glStatus_ = SW_UNITY_GL_UNAVAILABLE;
        glRenderer_ = std::string("Unity renders with ") + rendererName(renderer_) + " (" + std::to_string(renderer_) +
                      "); sandwater's gl backend and drawing need OpenGL Core (17)";
    }
    std::lock_guard<std::mutex> lock(infoMutex_);
    info_.deviceReady = 1;
    info_.unityRenderer = renderer_;
    info_.glStatus = glStatus_;
    copyText(info_.glRenderer, glRenderer_);
}

// Unity's context is still current: every gl world is destroyed now, releasing its GL objects.
void UnityPlugin::shutdownDevice() {
    std::vector<std::shared_ptr<HostedWorld>> all;
    {
        std::lock_guard<std::mutex> table(tableMutex_);
        worlds_.forEachLive([&](SlotId, const std::shared_ptr<HostedWorld>& h) { all.push_back(h); });
    }
    for (auto& h : all) {
        if (!h->gl || h->world.index1 == 0) continue;
        swDestroyWorld(h->world);
        std::lock_guard<std::mutex> lock(h->mutex);  // swUnity_GetWorld reads world under it
        h->world = swWorldId{};
        h->gl = false;
        h->faucets.clear();
        h->colliders.clear();
        h->status.state = SW_UNITY_WORLD_LOST;
        copyText(h->status.reason, "the graphics device shut down: the gl world and its GL objects were released");
        h->queue.clear();
        h->status.commandsQueued = 0;
    }
#if SANDWATER_HAVE_GL
    glHost_.reset();
#endif
    deviceReady_ = false;
    glStatus_ = SW_UNITY_GL_UNAVAILABLE;
    glRenderer_ = "no graphics device (after Shutdown)";
    std::lock_guard<std::mutex> lock(infoMutex_);
    info_.deviceReady = 0;
    info_.glStatus = glStatus_;
    copyText(info_.glRenderer, glRenderer_);
}

// On the render thread, once per device: adopt Unity's current context to check it and to reach GL.
void UnityPlugin::probeGl() {
    if (glStatus_ != SW_UNITY_GL_NOT_PROBED) return;
#if SANDWATER_HAVE_GL
    std::string error;
    glHost_ = gl::GlContext::adoptCurrent(nullptr, &error);
    if (glHost_) {
        glStatus_ = SW_UNITY_GL_AVAILABLE;
        glRenderer_ = glHost_->info().renderer;
        glSoftware_ = glHost_->info().software;
    } else {
        glStatus_ = SW_UNITY_GL_UNAVAILABLE;
        glRenderer_ = "Unity's OpenGL context cannot run sandwater: " + error;
    }
#else
    glStatus_ = SW_UNITY_GL_UNAVAILABLE;
    glRenderer_ = "this build of sandwater has no gl backend (no EGL headers at build time)";
#endif
    std::lock_guard<std::mutex> lock(infoMutex_);
    info_.glStatus = glStatus_;
    copyText(info_.glRenderer, glRenderer_);
}

// ------------------------------------------------------------------ main-thread side

swUnityWorldId UnityPlugin::createWorld(const swWorldDef& def) {
    auto h = std::make_shared<HostedWorld>();
    h->def = def;
    h->status.structSize = sizeof(swUnityWorldStatus);
    h->status.state = SW_UNITY_WORLD_PENDING;
    h->status.backend = def.backend;
    h->status.lastError = SW_OK;
    h->status.lastDrawResult = SW_OK;
    copyText(h->status.reason, "waiting for the render thread");
    std::lock_guard<std::mutex> table(tableMutex_);
    const SlotId id = worlds_.acquire(std::move(h));
    return swUnityWorldId{id.index1(), id.generation};
}

std::shared_ptr<HostedWorld> UnityPlugin::find(swUnityWorldId id) {
    std::lock_guard<std::mutex> table(tableMutex_);
    std::shared_ptr<HostedWorld>* h = worlds_.find(slotOfIndex1(id.index1), id.generation);
    if (!h) return nullptr;
    std::lock_guard<std::mutex> lock((*h)->mutex);
    return (*h)->released ? nullptr : *h;
}

bool UnityPlugin::release(swUnityWorldId id) {
    std::shared_ptr<HostedWorld> h = find(id);
    if (!h) return false;
    std::lock_guard<std::mutex> lock(h->mutex);
    if (h->released) return false;
    h->released = true;  // the render thread destroys it at its next event
    h->queue.clear();
    return true;
}

swUnityPluginInfo UnityPlugin::info() {
    uint32_t alive = 0;
    {
        std::lock_guard<std::mutex> table(tableMutex_);
        worlds_.forEachLive([&](SlotId, const std::shared_ptr<HostedWorld>& h) {
            std::lock_guard<std::mutex> lock(h->mutex);
            alive += h->released ? 0 : 1;
        });
    }
    std::lock_guard<std::mutex> lock(infoMutex_);
    swUnityPluginInfo out = info_;
    out.worldCount = alive;
    return out;
}

// ------------------------------------------------------------------ render-thread side

void UnityPlugin::reject(const std::string& why) {
    std::lock_guard<std::mutex> lock(infoMutex_);
    info_.eventsRejected += 1;
    copyText(info_.lastEventError, why);
}

void UnityPlugin::onRenderEvent(int eventId, const void* data) {
    std::lock_guard<std::mutex> events(eventMutex_);
    if (eventId != SW_UNITY_EVENT_PUMP && eventId != SW_UNITY_EVENT_STEP && eventId != SW_UNITY_EVENT_DRAW) {
        std::lock_guard<std::mutex> lock(infoMutex_);
        info_.eventsUnknown += 1;
        return;
    }
    if (!deviceReady_) {
        std::lock_guard<std::mutex> lock(infoMutex_);
        info_.eventsIgnored += 1;
        return;
    }
    probeGl();
    pump();
    if (eventId == SW_UNITY_EVENT_STEP) step(data);
    else if (eventId == SW_UNITY_EVENT_DRAW) draw(data);
    std::lock_guard<std::mutex> lock(infoMutex_);
    info_.eventsHandled += 1;
}

void UnityPlugin::pump() {
    std::vector<std::pair<SlotId, std::shared_ptr<HostedWorld>>> all;
    {
        std::lock_guard<std::mutex> table(tableMutex_);
        worlds_.forEachLive([&](SlotId id, const std::shared_ptr<HostedWorld>& h) { all.emplace_back(id, h); });
    }
    for (auto& [id, h] : all) {
        bool released;
        {
            std::lock_guard<std::mutex> lock(h->mutex);
            released = h->released;
        }
        if (!released) {
            process(*h);
            continue;
        }
        destroyWorldNow(*h);
        std::lock_guard<std::mutex> table(tableMutex_);
        const std::shared_ptr<HostedWorld>* still = worlds_.find(id.slot, id.generation);
        if (still && *still == h) worlds_.release(id.slot);
    }
}

void UnityPlugin::process(HostedWorld& h) {
    swUnityWorldState state;
    {
        std::lock_guard<std::mutex> lock(h.mutex);
        state = h.status.state;
    }
    if (state == SW_UNITY_WORLD_PENDING) {
        createWorldNow(h);
        std::lock_guard<std::mutex> lock(h.mutex);
        state = h.status.state;
    }
    if (state != SW_UNITY_WORLD_READY) return;
    collect(h);  // read-backs that landed since the last event
    std::vector<Command> commands;
    {
        std::lock_guard<std::mutex> lock(h.mutex);
        commands.swap(h.queue);
        h.status.commandsQueued = 0;
    }
    if (commands.empty()) return;
    for (const Command& c : commands) {
        const bool ok = runCommand(h, c);
        std::lock_guard<std::mutex> lock(h.mutex);
        h.status.commandsRun += 1;
        if (!ok) h.status.commandsFailed += 1;
    }
    publish(h);
}

void UnityPlugin::createWorldNow(HostedWorld& h) {
    swWorldDef d = h.def;
    d.glGetProcAddress = nullptr;
    std::string reason;
    swWorldId world{};
    bool gl = false;
    if (d.backend == SW_BACKEND_GL || d.backend == SW_BACKEND_AUTO) {
        const bool autoChoice = d.backend == SW_BACKEND_AUTO;
        if (glStatus_ != SW_UNITY_GL_AVAILABLE) {
            reason = "cpu: " + glRenderer_;
        } else if (autoChoice && glSoftware_) {
            reason = "cpu (auto: Unity's OpenGL is " + glRenderer_ + ", a software rasteriser)";
        } else {
            swWorldDef g = d;
            g.backend = SW_BACKEND_GL;
            g.glContext = SW_GL_CONTEXT_CURRENT;
            if (swCreateWorld(&g, &world) == SW_OK) {
                gl = true;
                reason = "gl in Unity's OpenGL context: " + glRenderer_;
            } else {
                reason = std::string("cpu: gl in Unity's context failed: ") + swGetLastError();
            }
        }
    } else {
        reason = "cpu, as asked";
    }
    if (!gl) {
        d.backend = SW_BACKEND_CPU;
        d.glContext = SW_GL_CONTEXT_OWN;
        if (swCreateWorld(&d, &world) != SW_OK) {
            const std::string why = swGetLastError();
            std::lock_guard<std::mutex> lock(h.mutex);
            h.status.state = SW_UNITY_WORLD_FAILED;
            h.status.lastError = SW_ERROR_BACKEND_UNAVAILABLE;
            copyText(h.status.reason, why);
            copyText(h.status.lastErrorMessage, why);
            h.queue.clear();
            h.status.commandsQueued = 0;
            return;
        }
    }
    {
        std::lock_guard<std::mutex> lock(h.mutex);
        h.world = world;
        h.gl = gl;
        h.status.state = SW_UNITY_WORLD_READY;
        h.status.backend = gl ? SW_BACKEND_GL : SW_BACKEND_CPU;
        copyText(h.status.reason, reason);
    }
    publish(h);
}

bool UnityPlugin::runCommand(HostedWorld& h, const Command& c) {
    using K = Command::Kind;
    swResult r = SW_OK;
    auto missing = [&](const char* what) {
        std::lock_guard<std::mutex> lock(h.mutex);
        h.status.lastError = SW_ERROR_STALE_ID;
        std::snprintf(h.status.lastErrorMessage, sizeof h.status.lastErrorMessage,
                      "%s %u of this hosted world does not exist on the render thread (its creation failed)", what,
                      c.handle);
        return false;
    };
    auto faucet = [&](uint32_t k) { return k && k <= h.faucets.size() ? h.faucets[k - 1] : swEmitterId{}; };
    auto collider = [&](uint32_t k) { return k && k <= h.colliders.size() ? h.colliders[k - 1] : swColliderId{}; };
    switch (c.kind) {
        case K::AddSandBox: r = swWorld_AddSandBox(h.world, &c.box, nullptr); break;
        case K::AddWaterBox: r = swWorld_AddWaterBox(h.world, &c.box, nullptr); break;
        case K::AddParticles: {
            swParticlesDef def = swDefaultParticlesDef();
            def.phase = c.phase;
            def.count = uint32_t(c.positions.size() / 3);
            def.positions = c.positions.data();
            def.velocities = c.hasVelocities ? c.velocities.data() : nullptr;
            def.wetness = c.hasWetness ? c.wetness.data() : nullptr;
            r = swWorld_AddParticles(h.world, &def, nullptr);
            break;
        }
        case K::CreateFaucet: {
            swEmitterId id{};
            r = swWorld_CreateFaucet(h.world, &c.faucet, &id);
            if (h.faucets.size() < c.handle) h.faucets.resize(c.handle);
            h.faucets[c.handle - 1] = r == SW_OK ? id : swEmitterId{};
            break;
        }
        case K::SetFaucet: {
            const swEmitterId id = faucet(c.handle);
            if (id.index1 == 0) return missing("faucet");
            swFaucetDef before{};
            r = swEmitter_GetDef(id, &before, nullptr);
            if (r == SW_OK) r = swEmitter_SetPose(id, c.faucet.position, c.faucet.direction);
            if (r == SW_OK && (r = swEmitter_SetRate(id, c.faucet.speed, c.faucet.rate)) != SW_OK) {
                const std::string why = swGetLastError();
                swEmitter_SetPose(id, before.position, before.direction);  // a failed command changes nothing
                std::lock_guard<std::mutex> lock(h.mutex);
                copyText(h.status.lastErrorMessage, why);
                h.status.lastError = r;
                return false;
            }
            if (r == SW_OK) r = swEmitter_SetEnabled(id, c.faucet.enabled);
            break;
        }
        case K::DestroyFaucet:
            if (faucet(c.handle).index1 == 0) return missing("faucet");
            r = swDestroyEmitter(faucet(c.handle));
            if (c.handle && c.handle <= h.faucets.size()) h.faucets[c.handle - 1] = swEmitterId{};
            break;
        case K::CreateCollider: {
            swColliderId id{};
            r = swWorld_CreateCollider(h.world, &c.collider, &id);
            if (h.colliders.size() < c.handle) h.colliders.resize(c.handle);
            h.colliders[c.handle - 1] = r == SW_OK ? id : swColliderId{};
            break;
        }
        case K::SetColliderTransform:
            if (collider(c.handle).index1 == 0) return missing("collider");
            r = swCollider_SetTransform(collider(c.handle), c.position, c.rotation);
            break;
        case K::SetColliderVelocity:
            if (collider(c.handle).index1 == 0) return missing("collider");
            r = swCollider_SetVelocity(collider(c.handle), c.linearVelocity, c.angularVelocity);
            break;
        case K::DestroyCollider:
            if (collider(c.handle).index1 == 0) return missing("collider");
            r = swDestroyCollider(collider(c.handle));
            if (c.handle && c.handle <= h.colliders.size()) h.colliders[c.handle - 1] = swColliderId{};
            break;
        case K::SetParams: r = swWorld_SetParams(h.world, &c.params); break;
    }
    if (r == SW_OK) return true;
    const std::string why = swGetLastError();
    std::lock_guard<std::mutex> lock(h.mutex);
    copyText(h.status.lastErrorMessage, why);
    h.status.lastError = r;
    return false;
}

// A snapshot of the world as it is now: its stats and, where a readback mask is set, its buffers,
// through an asynchronous read-back (swWorld_RequestReadback). On cpu that lands at once; on gl the
// copies are queued on the GPU behind the step and land at this or a later event (collect), so the
// render thread never waits for the GPU. The stats and buffers of one snapshot are of one moment.
// With two read-backs in flight this moment is skipped: a later one brings a newer snapshot.
void UnityPlugin::publish(HostedWorld& h) {
    if (h.world.index1 == 0) return;
    swStats stats{};
    if (swWorld_GetStats(h.world, &stats) != SW_OK) return;
    uint32_t mask;
    {
        std::lock_guard<std::mutex> lock(h.mutex);
        mask = h.readbackMask;
        if (mask == 0) {  // stats alone: nothing to wait for
            h.stats = stats;
            h.snapshotCount = stats.particleCount;
            h.snapshotMask = 0;
            h.haveSnapshot = true;
            return;
        }
    }
    if (swWorld_RequestReadback(h.world, mask) == SW_OK) h.pendingStats.push_back(stats);
    collect(h);
}

// Every read-back that has landed (never waiting) becomes the snapshot, oldest first; swapped in
// under the lock.
void UnityPlugin::collect(HostedWorld& h) {
    if (h.world.index1 == 0 || h.pendingStats.empty()) return;
    swReadbackInfo info{};
    info.structSize = sizeof info;
    int landed = 0;
    while (!h.pendingStats.empty() && swWorld_PollReadback(h.world, &info, &landed) == SW_OK && landed) {
        const swStats stats = h.pendingStats.front();
        h.pendingStats.pop_front();
        std::vector<unsigned char> fresh[SW_BUFFER_COUNT_];
        for (uint32_t type = SW_BUFFER_POSITIONS; type < SW_BUFFER_COUNT_; ++type) {
            if (!(info.bufferMask & (1u << type))) continue;
            fresh[type].resize(size_t(info.particleCount) * packedBufferSize(type));
            uint32_t n = 0;
            swWorld_CopyReadback(h.world, swBufferType(type), fresh[type].data(), info.particleCount, &n);
        }
        std::lock_guard<std::mutex> lock(h.mutex);
        h.stats = stats;
        h.snapshotCount = info.particleCount;
        h.snapshotMask = info.bufferMask;
        for (uint32_t type = 0; type < SW_BUFFER_COUNT_; ++type) h.snapshot[type].swap(fresh[type]);
        h.haveSnapshot = true;
    }
}

void UnityPlugin::destroyWorldNow(HostedWorld& h) {
    if (h.world.index1 != 0) swDestroyWorld(h.world);  // drops its read-backs in flight
    h.pendingStats.clear();
    std::lock_guard<std::mutex> lock(h.mutex);
    h.world = swWorldId{};
    h.gl = false;
    h.faucets.clear();
    h.colliders.clear();
}

std::shared_ptr<HostedWorld> UnityPlugin::findForEvent(swUnityWorldId id, const char* event) {
    std::shared_ptr<HostedWorld> h = find(id);
    char text[256];
    if (!h) {
        std::snprintf(text, sizeof text, "%s: hosted world {%u, %u} is null, destroyed or stale", event, id.index1,
                      id.generation);
        reject(text);
        return nullptr;
    }
    std::string notReady;
    {
        std::lock_guard<std::mutex> lock(h->mutex);
        if (h->status.state == SW_UNITY_WORLD_READY) return h;
        notReady = h->status.reason;
    }
    std::snprintf(text, sizeof text, "%s: hosted world {%u, %u} is not ready: ", event, id.index1, id.generation);
    reject(text + notReady);
    return nullptr;
}

void UnityPlugin::step(const void* data) {
    if (!data) return reject("SW_UNITY_EVENT_STEP needs a swUnityStepData (issue it with GetRenderEventAndDataFunc())");
    uint32_t size = 0;
    std::memcpy(&size, data, sizeof size);
    if (size != sizeof(swUnityStepData))
        return reject("SW_UNITY_EVENT_STEP: swUnityStepData.structSize is " + std::to_string(size) + ", expected " +
                      std::to_string(sizeof(swUnityStepData)));
    swUnityStepData s;
    std::memcpy(&s, data, sizeof s);
    std::shared_ptr<HostedWorld> h = findForEvent(s.world, "SW_UNITY_EVENT_STEP");
    if (!h) return;
    const swResult r = swWorld_Step(h->world, s.dt, s.substeps);
    if (r != SW_OK) {
        const std::string why = swGetLastError();
        std::lock_guard<std::mutex> lock(h->mutex);
        h->status.stepsFailed += 1;
        h->status.lastError = r;
        copyText(h->status.lastErrorMessage, why);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(h->mutex);
        h->status.steps += 1;
    }
    publish(*h);
}

void UnityPlugin::draw(const void* data) {
    if (!data) return reject("SW_UNITY_EVENT_DRAW needs a swUnityDrawData (issue it with GetRenderEventAndDataFunc())");
    uint32_t size = 0;
    std::memcpy(&size, data, sizeof size);
    constexpr uint32_t kSize010 = uint32_t(offsetof(swUnityDrawData, engineCamera));  // before Unity's camera
    if (size != sizeof(swUnityDrawData) && size != kSize010)
        return reject("SW_UNITY_EVENT_DRAW: swUnityDrawData.structSize is " + std::to_string(size) + ", expected " +
                      std::to_string(sizeof(swUnityDrawData)) + " (or " + std::to_string(kSize010) + ", 0.1.0's)");
    swUnityDrawData d;
    std::memset(&d, 0, sizeof d);
    std::memcpy(&d, data, size);
    auto finite = [](const swVec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); };
    if (!d.autoCamera && !d.engineCamera) {  // Unity's matrices are checked by swWorld_Render
        const swUnityCamera& c = d.camera;
        if (!finite(c.eye) || !finite(c.target) || !finite(c.up) || !std::isfinite(c.fovYDegrees))
            return reject("SW_UNITY_EVENT_DRAW: the camera is not finite");
        if (!(c.fovYDegrees > 0.0f && c.fovYDegrees < 180.0f))
            return reject("SW_UNITY_EVENT_DRAW: fovYDegrees " + std::to_string(c.fovYDegrees) + " is outside (0, 180)");
    }
    const bool useViewport = d.width == 0 && d.height == 0;
    if (!useViewport && !(d.width > 0 && d.height > 0 && d.width <= 16384 && d.height <= 16384))
        return reject("SW_UNITY_EVENT_DRAW: size " + std::to_string(d.width) + " x " + std::to_string(d.height) +
                      " is outside [1, 16384]^2 (both 0: the current viewport)");
    std::shared_ptr<HostedWorld> h = findForEvent(d.world, "SW_UNITY_EVENT_DRAW");
    if (!h) return;
    std::string why;
    bool drawn = false;
    if (glStatus_ != SW_UNITY_GL_AVAILABLE) {
        why = "drawing is unavailable: " + glRenderer_;
    } else {
#if SANDWATER_HAVE_GL
        if (useViewport) {
            int viewport[4] = {0, 0, 0, 0};
            glHost_->gl().GetIntegerv(kGlViewport, viewport);
            d.width = viewport[2];
            d.height = viewport[3];
        }
#endif
        if (d.width <= 0 || d.height <= 0) why = "the current viewport is empty";
        else drawn = unityDrawWorld(h->world, d, d.width, d.height, why);
    }
    std::lock_guard<std::mutex> lock(h->mutex);
    if (drawn) {
        h->status.draws += 1;
        h->status.lastDrawResult = SW_OK;
        h->status.lastDrawMessage[0] = '\0';
    } else {
        h->status.drawsFailed += 1;
        h->status.lastDrawResult = SW_ERROR_BACKEND_UNAVAILABLE;
        copyText(h->status.lastDrawMessage, why);
    }
}

}  // namespace sw::unity
