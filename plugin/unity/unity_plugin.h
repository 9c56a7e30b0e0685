// The Unity native plugin's state: one UnityPlugin object, made by UnityPluginLoad and deleted by
// UnityPluginUnload (unity_entry.cpp). It holds Unity's interfaces, what the graphics device is,
// and the hosted worlds: worlds that C# makes on the main thread and the render thread runs.
// The threading design is written down in capi/include/sandwater/sandwater_unity.h.
#pragma once

#include <sandwater/sandwater.h>
#include <sandwater/sandwater_unity.h>

#include <memory>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "core/id_pool.h"
#include "unity/unity_abi.h"

#if SANDWATER_HAVE_GL
namespace sw::gl {
class GlContext;
}
#endif

namespace sw::unity {

/// A C API call on a hosted world, copied on the main thread and run on the render thread.
struct Command {
    enum class Kind {
        AddSandBox, AddWaterBox, AddParticles, CreateFaucet, SetFaucet, DestroyFaucet,
        CreateCollider, SetColliderTransform, SetColliderVelocity, DestroyCollider, SetParams,
    };
    Kind kind = Kind::AddSandBox;
    uint32_t handle = 0;  // faucet or collider, 1-based, of this hosted world
    swBoxDef box{};
    swFaucetDef faucet{};
    swColliderDef collider{};
    swModelParams params{};
    swVec3 position{}, linearVelocity{}, angularVelocity{};
    swQuat rotation{};
    swPhase phase = SW_PHASE_SAND;
    std::vector<float> positions, velocities, wetness;  // AddParticles: copies of the caller's arrays
    bool hasVelocities = false, hasWetness = false;
};

struct HostedWorld {
    swWorldDef def{};  // checked by swUnity_CreateWorld; fixed

    std::mutex mutex;  // guards the members down to the render-thread-only ones
    bool released = false;             // swUnity_DestroyWorld ran: the handle is stale
    std::vector<Command> queue;        // main thread -> render thread, in order
    uint32_t readbackMask = 0;
    swUnityWorldStatus status{};       // render thread -> main thread
    bool haveSnapshot = false;
    swStats stats{};
    uint32_t snapshotMask = 0, snapshotCount = 0;
    std::vector<unsigned char> snapshot[SW_BUFFER_COUNT_];  // packed, see swUnity_CopyBuffer
    std::vector<bool> faucetAlive, colliderAlive;           // main-side view of the handles handed out
    std::vector<bool> colliderKinematic;

    // Render thread only.
    swWorldId world{};
    std::deque<swStats> pendingStats;  // of the read-backs in flight, oldest first (publish, collect)
    bool gl = false;
    std::vector<swEmitterId> faucets;    // by handle - 1; null where creation failed or destroyed
    std::vector<swColliderId> colliders;
};

class UnityPlugin {
public:
    /// Stores the interfaces, finds IUnityGraphics, registers onDeviceEvent (the caller passes the
    /// static trampoline), and runs the Initialize event itself, as Unity's sample does: the device
    /// may already exist when the plugin loads.
    UnityPlugin(IUnityInterfaces* interfaces, IUnityGraphicsDeviceEventCallback deviceCallback);
    /// Unregisters the callback and destroys every hosted world (and so every GL object it holds).
    ~UnityPlugin();
    UnityPlugin(const UnityPlugin&) = delete;
    UnityPlugin& operator=(const UnityPlugin&) = delete;

    void onDeviceEvent(int type);
    /// Every render event, from either render event function (data is NULL from GetRenderEventFunc's).
    void onRenderEvent(int eventId, const void* data);

    // Main-thread side (the C ABI layer has checked the arguments' form).
    swUnityWorldId createWorld(const swWorldDef& def);
    std::shared_ptr<HostedWorld> find(swUnityWorldId id);
    bool release(swUnityWorldId id);
    swUnityPluginInfo info();

private:
    void initializeDevice();
    void shutdownDevice();
    void probeGl();
    void pump();
    void process(HostedWorld& h);
    void createWorldNow(HostedWorld& h);
    bool runCommand(HostedWorld& h, const Command& c);
    void publish(HostedWorld& h);
    void collect(HostedWorld& h);
    void destroyWorldNow(HostedWorld& h);
    void step(const void* data);
    void draw(const void* data);
    void reject(const std::string& why);
    std::shared_ptr<HostedWorld> findForEvent(swUnityWorldId id, const char* event);

    IUnityInterfaces* interfaces_ = nullptr;
    IUnityGraphics* graphics_ = nullptr;
    IUnityGraphicsDeviceEventCallback deviceCallback_ = nullptr;

    // Events (device and render) are serialised by this lock; it is taken before tableMutex_.
    std::mutex eventMutex_;
    bool deviceReady_ = false;
    int renderer_ = kUnityGfxRendererNull;
    swUnityGLStatus glStatus_ = SW_UNITY_GL_UNAVAILABLE;
    bool glSoftware_ = false;
    std::string glRenderer_;
#if SANDWATER_HAVE_GL
    std::unique_ptr<gl::GlContext> glHost_;  // Unity's context, adopted for its entry points; render thread only
#endif

    std::mutex tableMutex_;
    IdPool<std::shared_ptr<HostedWorld>> worlds_;  // a released world keeps its slot until pump destroys it

    std::mutex infoMutex_;  // a leaf lock: counters and texts for swUnity_GetPluginInfo
    swUnityPluginInfo info_{};
};

const char* rendererName(int renderer);

}  // namespace sw::unity
