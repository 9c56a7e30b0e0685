/* sandwater for game engines: worlds hosted by the Unity native plugin, stepped and drawn on the
 * engine's render thread. Plain C99; also valid C++. Include after (or instead of) sandwater.h.
 *
 * The same library is a Unity native plugin: it exports UnityPluginLoad, UnityPluginUnload,
 * GetRenderEventFunc and GetRenderEventAndDataFunc (declared in plugin/unity/unity_abi.h; Unity
 * calls the first two itself). The functions below are what C# calls on top of them.
 *
 * Threading: how a world made on the main thread runs on the render thread
 * - Unity calls C# on its main thread and renders on its render thread, where its OpenGL context is
 *   current. A gl world in Unity's context (SW_GL_CONTEXT_CURRENT) must be created, used and
 *   destroyed on that thread. So a *hosted world* lives on the render thread and the main thread
 *   talks to it through a command queue:
 *   - swUnity_CreateWorld (main thread) checks the def at once and returns a handle; the world
 *     itself is created on the render thread at the first plugin event after the graphics device
 *     initialised (state PENDING until then).
 *   - swUnity_Add*, swUnity_CreateFaucet/Collider, swUnity_Set*, swUnity_Destroy* (main thread) check
 *     their arguments' form at once (NULL, structSize) and queue a copy; the render thread runs the
 *     queue, in order, at the start of every plugin event. The C API checks each command then; one
 *     that fails is dropped and counted, and its message is kept (swUnity_GetStatus).
 *   - SW_UNITY_EVENT_STEP and SW_UNITY_EVENT_DRAW run the queue, then step or draw the world.
 *   - Results go the other way as a snapshot: after the render thread changed a world (a step, or
 *     commands that ran) it takes the stats, and the buffers chosen with swUnity_SetReadback through
 *     an asynchronous read-back (swWorld_RequestReadback), into the hosted world under its lock. A
 *     cpu world's snapshot is there at once; a gl world's lands at the first event after its copies
 *     finished on the GPU (the render thread never waits for them), stats and buffers together.
 *     swUnity_GetStats and swUnity_CopyBuffer read that snapshot on any thread; they never touch
 *     the world, so they never wait for a step.
 *   - Only the render thread calls the C API on the world, so "calls on one world must not overlap"
 *     holds by construction. Each hosted world has one lock, held only to move commands in and
 *     snapshots out (never across a step); events are serialised by one plugin-wide lock.
 * - Backend: under OpenGL Core, SW_BACKEND_GL and SW_BACKEND_AUTO make a gl world in Unity's context
 *   (AUTO only on a hardware GPU, as in swCreateWorld); where that cannot be (another renderer, a
 *   context older than 4.3, a software rasteriser for AUTO, a failed start) the world runs on cpu and
 *   swUnityWorldStatus.reason says why. SW_BACKEND_CPU is always cpu. swWorldDef.glContext and
 *   glGetProcAddress are ignored (a hosted gl world always uses Unity's current context).
 * - Device events: Shutdown destroys every hosted gl world on the render thread while the context
 *   is still current, releasing all its GL objects; those worlds become LOST (make new ones).
 *   cpu worlds carry on. Events while no device is initialised (before Initialize, after Shutdown)
 *   are ignored and counted. UnityPluginUnload destroys every hosted world.
 * - Event data (swUnityStepData, swUnityDrawData) is copied at the start of the event; keep it
 *   valid and unchanged from the IssuePluginEventAndData call until the event ran (a pinned
 *   array of a few, used in turn, is the simple way).
 */
#ifndef SANDWATER_UNITY_H
#define SANDWATER_UNITY_H

#include <sandwater/sandwater.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Event ids for the render event functions (GL.IssuePluginEvent with GetRenderEventFunc(),
 *  CommandBuffer.IssuePluginEventAndData with GetRenderEventAndDataFunc()). Fixed values: our
 *  render event functions receive only the events issued to them, so no id range is reserved.
 *  Any other id is ignored and counted (swUnityPluginInfo.eventsUnknown). */
typedef enum swUnityEvent {
    SW_UNITY_EVENT_PUMP = 0x53570001, /**< no data: create pending worlds, run queued commands, publish snapshots */
    SW_UNITY_EVENT_STEP = 0x53570002, /**< data: const swUnityStepData*; pump, then step that world */
    SW_UNITY_EVENT_DRAW = 0x53570003, /**< data: const swUnityDrawData*; pump, then draw that world into the
                                           framebuffer bound now (OpenGL Core only) */
    SW_UNITY_EVENT_FORCE_I32 = 0x7FFFFFFF
} swUnityEvent;

/** A world hosted by the plugin; generation-checked like swWorldId. A zeroed handle is null. */
typedef struct swUnityWorldId { uint32_t index1; uint32_t generation; } swUnityWorldId;

/** Data of SW_UNITY_EVENT_STEP. */
typedef struct swUnityStepData {
    uint32_t structSize;     /**< sizeof(swUnityStepData) */
    swUnityWorldId world;
    float dt;                /**< seconds, (0, 1] */
    uint32_t substeps;       /**< 0: chosen for stability (as swWorld_Step) */
} swUnityStepData;

/** A look-at camera, field for field as the renderer's swCamera. Units: metres, world space of the
 *  simulation (the C# side maps Unity's space onto it). */
typedef struct swUnityCamera {
    swVec3 eye;
    swVec3 target;
    swVec3 up;
    float fovYDegrees;       /**< vertical field of view, degrees, (0, 180) */
} swUnityCamera;

/** Data of SW_UNITY_EVENT_DRAW. */
typedef struct swUnityDrawData {
    uint32_t structSize;     /**< sizeof(swUnityDrawData) */
    swUnityWorldId world;
    int32_t autoCamera;      /**< non-zero: frame the whole domain; camera is then ignored */
    swUnityCamera camera;
    int32_t width;           /**< target size in pixels, > 0; both 0: the current GL viewport's size */
    int32_t height;
    /* Unity's camera (fields added after 0.1.0; data whose structSize ends before them draws with
     * the look-at camera as before). */
    int32_t engineCamera;    /**< non-zero: draw into Unity's frame with view and projection below, depth-
                                  tested against its depth buffer and writing depth for sand, water blended
                                  (swRenderDef.engineCamera); autoCamera and camera are then ignored */
    float view[16];          /**< world (the simulation's) -> view, column-major: Unity's
                                  camera.worldToCameraMatrix times the simulation-to-Unity transform */
    float projection[16];    /**< GL.GetGPUProjectionMatrix(camera.projectionMatrix, true), column-major */
    int32_t depthConvention; /**< swDepthConvention: SW_DEPTH_NEGATIVE_ONE_TO_ONE under OpenGL Core */
    uint32_t sceneColourTexture; /**< GL name of a copy of the scene's colour for refraction, or 0 */
    int32_t linearOutput;    /**< non-zero in Unity's linear colour space */
} swUnityDrawData;

typedef enum swUnityWorldState {
    SW_UNITY_WORLD_PENDING = 1, /**< waiting for the render thread to create it */
    SW_UNITY_WORLD_READY = 2,   /**< created; backend and reason say how */
    SW_UNITY_WORLD_FAILED = 3,  /**< creation failed on the render thread; reason says why */
    SW_UNITY_WORLD_LOST = 4,    /**< a gl world destroyed with the graphics device (Shutdown) */
    SW_UNITY_WORLD_STATE_FORCE_U32 = 0x7FFFFFFF
} swUnityWorldState;

/** What the render thread did with a hosted world, as of its last event. */
typedef struct swUnityWorldStatus {
    uint32_t structSize;
    swUnityWorldState state;
    swBackend backend;            /**< once READY: the backend in use */
    uint32_t commandsQueued;      /**< waiting for the render thread */
    uint32_t commandsRun;         /**< run, successful or not */
    uint32_t commandsFailed;
    uint64_t steps;               /**< SW_UNITY_EVENT_STEP events that stepped it */
    uint32_t stepsFailed;
    uint64_t draws;               /**< SW_UNITY_EVENT_DRAW events that drew it */
    uint32_t drawsFailed;
    swResult lastError;           /**< the last failed command or step (SW_OK if none) */
    swResult lastDrawResult;      /**< the last draw: SW_OK, or SW_ERROR_BACKEND_UNAVAILABLE with why */
    char lastErrorMessage[256];
    char lastDrawMessage[256];
    char reason[256];             /**< READY: the backend and why; FAILED, LOST: what happened */
} swUnityWorldStatus;

/** Unity's state as the plugin sees it. */
typedef enum swUnityGLStatus {
    SW_UNITY_GL_NOT_PROBED = 0,   /**< OpenGL Core, but no render-thread event has looked at the context yet */
    SW_UNITY_GL_AVAILABLE = 1,    /**< OpenGL Core with a 4.3 core context: gl worlds and drawing work */
    SW_UNITY_GL_UNAVAILABLE = 2,  /**< another renderer, or a context without what gl needs; glRenderer says why */
    SW_UNITY_GL_STATUS_FORCE_U32 = 0x7FFFFFFF
} swUnityGLStatus;

typedef struct swUnityPluginInfo {
    uint32_t structSize;
    int32_t loaded;               /**< UnityPluginLoad ran (and UnityPluginUnload has not) */
    int32_t deviceReady;          /**< an Initialize event came, and no Shutdown since */
    int32_t unityRenderer;        /**< UnityGfxRenderer from IUnityGraphics::GetRenderer (17 = OpenGL Core) */
    swUnityGLStatus glStatus;
    uint32_t deviceEvents;        /**< device events received (Initialize, Shutdown, resets) */
    uint32_t worldCount;          /**< hosted worlds alive */
    uint64_t eventsHandled;       /**< render events that ran */
    uint64_t eventsUnknown;       /**< render events with an id that is not a swUnityEvent */
    uint64_t eventsRejected;      /**< render events with missing or malformed data, or a stale world */
    uint64_t eventsIgnored;       /**< render events while no graphics device was initialised */
    char glRenderer[128];         /**< GL_RENDERER of Unity's context once probed, or why gl is unavailable */
    char lastEventError[256];     /**< why the last event was rejected */
} swUnityPluginInfo;

/** The plugin's state. Not loaded (no UnityPluginLoad): SW_ERROR_BACKEND_UNAVAILABLE. Any thread. */
SW_API swResult swUnity_GetPluginInfo(swUnityPluginInfo* outInfo);

/** Checks def as swCreateWorld does and queues the world's creation (see Threading above). Main
 *  thread (any thread). */
SW_API swResult swUnity_CreateWorld(const swWorldDef* def, swUnityWorldId* outWorld);
/** The handle goes stale now; the world is destroyed on the render thread at its next event. */
SW_API swResult swUnity_DestroyWorld(swUnityWorldId world);
/** 1 if the handle names a hosted world that is not destroyed, else 0. */
SW_API int swUnity_IsValid(swUnityWorldId world);
SW_API swResult swUnity_GetStatus(swUnityWorldId world, swUnityWorldStatus* outStatus);

/* Queued commands: run on the render thread, in order (see Threading). */
SW_API swResult swUnity_AddSandBox(swUnityWorldId world, const swBoxDef* def);
SW_API swResult swUnity_AddWaterBox(swUnityWorldId world, const swBoxDef* def);
/** The arrays are copied now. */
SW_API swResult swUnity_AddParticles(swUnityWorldId world, const swParticlesDef* def);
/** *outFaucet (1, 2, ...) names the faucet in this hosted world's later calls. */
SW_API swResult swUnity_CreateFaucet(swUnityWorldId world, const swFaucetDef* def, uint32_t* outFaucet);
/** Applies enabled, position, direction, speed and rate of def (the radius stays as created). */
SW_API swResult swUnity_SetFaucet(swUnityWorldId world, uint32_t faucet, const swFaucetDef* def);
SW_API swResult swUnity_DestroyFaucet(swUnityWorldId world, uint32_t faucet);
/** *outCollider (1, 2, ...) names the collider in this hosted world's later calls. */
SW_API swResult swUnity_CreateCollider(swUnityWorldId world, const swColliderDef* def, uint32_t* outCollider);
SW_API swResult swUnity_SetColliderTransform(swUnityWorldId world, uint32_t collider, swVec3 position, swQuat rotation);
SW_API swResult swUnity_SetColliderVelocity(swUnityWorldId world, uint32_t collider, swVec3 linearVelocity,
                                            swVec3 angularVelocity);
SW_API swResult swUnity_DestroyCollider(swUnityWorldId world, uint32_t collider);
SW_API swResult swUnity_SetParams(swUnityWorldId world, const swModelParams* params);

/* The snapshot (see Threading). */
/** Which buffers the render thread copies into the snapshot after it changed the world: bits
 *  (1u << swBufferType), e.g. (1u << SW_BUFFER_POSITIONS) | (1u << SW_BUFFER_WETNESS). Default 0. */
SW_API swResult swUnity_SetReadback(swUnityWorldId world, uint32_t bufferMask);
/** The stats of the last snapshot. No snapshot yet: SW_ERROR_NOT_READY. */
SW_API swResult swUnity_GetStats(swUnityWorldId world, swStats* outStats);
/** Copies a buffer of the last snapshot, packed: positions, velocities and angular velocities 3 floats
 *  per particle, wetness and radius 1 float, phase 1 byte, ids 1 uint32. *outCount gets the particle
 *  count; destination NULL asks for the count only. capacity (particles) below the count:
 *  SW_ERROR_CAPACITY, nothing copied. A buffer not in the readback mask: SW_ERROR_NOT_MAPPED; no
 *  snapshot yet: SW_ERROR_NOT_READY. */
SW_API swResult swUnity_CopyBuffer(swUnityWorldId world, swBufferType type, void* destination, uint32_t capacity,
                                   uint32_t* outCount);
/** The world itself, once READY, for direct C API calls *on the render thread* (inside an event, or
 *  where the engine's context is current), e.g. swWorld_GetGLBuffer for the engine's own shaders.
 *  Not READY: SW_ERROR_NOT_READY. */
SW_API swResult swUnity_GetWorld(swUnityWorldId world, swWorldId* outWorld);

#ifdef __cplusplus
}
#endif
#endif /* SANDWATER_UNITY_H */
