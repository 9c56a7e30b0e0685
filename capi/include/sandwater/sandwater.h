/* sandwater: real-time sand-water simulation (SPH water soaking into DEM sand).
 *
 * The one public header. Plain C99; also valid C++.
 *
 * Conventions
 * - Units are SI: metres, seconds, kilograms, newtons, pascals. Wetness is dimensionless water
 *   content: a grain with w = w_max holds w_max units, a fresh fluid particle carries w_fluid units.
 * - Every call returns swResult: SW_OK (0) or a negative error. On error, swGetLastError() gives
 *   a message for the calling thread, and the call has changed nothing.
 * - Handles are small structs with a generation; a destroyed or stale handle gives
 *   SW_ERROR_STALE_ID, never a crash. A zeroed handle is the null handle.
 * - Def structs start with structSize (set by the swDefault*() functions); fill one from its
 *   swDefault*() function, change what you need, pass it in.
 * - Enum value 0 means "default" where that makes sense; enum values are never renumbered.
 *
 * Threading
 * - Functions that take no world (version, defaults, parameter tables, errors) may be called from
 *   any thread at any time.
 * - Calls on one world must not overlap: one thread at a time per world. Different worlds may be used
 *   from different threads at once. swWorld_Step runs the world's own worker threads internally.
 *   An overlapping call is detected and refused with SW_ERROR_BUSY (it changes nothing); the
 *   IsValid calls of an emitter or collider say 0 while their world is busy.
 * - A world on the gl backend makes GL calls. With its own context (SW_GL_CONTEXT_OWN, the default)
 *   it makes that context current for the length of each call and restores whatever was current
 *   before, so it may be used from any one thread at a time. With the caller's context
 *   (SW_GL_CONTEXT_CURRENT), every call on that world is made on a thread where that context is
 *   current (an engine's render thread).
 */
#ifndef SANDWATER_H
#define SANDWATER_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#  if defined(SANDWATER_BUILD)
#    define SW_API __declspec(dllexport)
#  else
#    define SW_API __declspec(dllimport)
#  endif
#else
#  define SW_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- version */

#define SW_VERSION_MAJOR 0
#define SW_VERSION_MINOR 1
#define SW_VERSION_PATCH 0
/** The header's version as one number: major * 10000 + minor * 100 + patch. */
#define SW_VERSION (SW_VERSION_MAJOR * 10000 + SW_VERSION_MINOR * 100 + SW_VERSION_PATCH)

/** The library's version, in the form of SW_VERSION. Compare with SW_VERSION to detect a mismatch. */
SW_API uint32_t swGetVersion(void);
/** The library's version as text, e.g. "0.1.0". Static storage. */
SW_API const char* swGetVersionString(void);

/* ---------------------------------------------------------------- results and errors */

typedef enum swResult {
    SW_OK = 0,
    SW_ERROR_NULL_POINTER = -1,        /**< a required pointer argument is NULL */
    SW_ERROR_INVALID_ARGUMENT = -2,    /**< an argument is malformed (bad enum, bad structSize, ...) */
    SW_ERROR_NOT_FINITE = -3,          /**< a number is NaN or infinite */
    SW_ERROR_OUT_OF_RANGE = -4,        /**< a number lies outside its allowed range */
    SW_ERROR_INVALID_BOX = -5,         /**< a box is inverted, empty, or lies outside the domain */
    SW_ERROR_STALE_ID = -6,            /**< a handle is null, destroyed, or from another world */
    SW_ERROR_CAPACITY = -7,            /**< the request does not fit in the world's capacity */
    SW_ERROR_ALREADY_MAPPED = -8,      /**< the buffer is already mapped */
    SW_ERROR_NOT_MAPPED = -9,          /**< unmap of a buffer that is not mapped */
    SW_ERROR_BUFFER_MAPPED = -10,      /**< the world cannot change while a buffer is mapped */
    SW_ERROR_BACKEND_UNAVAILABLE = -11,/**< the requested backend is not built or not supported here */
    SW_ERROR_OUT_OF_MEMORY = -12,      /**< an allocation failed */
    SW_ERROR_UNKNOWN_NAME = -13,       /**< no parameter (or other named item) has that name */
    SW_ERROR_INTERNAL = -14,           /**< a bug in sandwater; please report it */
    SW_ERROR_NOT_READY = -15,          /**< not ready yet: e.g. a hosted world the render thread has not created */
    SW_ERROR_BUSY = -16,               /**< another call on the same world is running on another thread */
    SW_ERROR_INVALID_SNAPSHOT = -17,   /**< a snapshot is damaged, truncated, not a snapshot, or from a newer version */
    SW_ERROR_IO = -18,                 /**< a file could not be opened, read or written */
    SW_RESULT_FORCE_I32 = 0x7FFFFFFF
} swResult;

/** The message of the last failed call on this thread ("" if none yet). Valid until the next call
 *  on this thread. */
SW_API const char* swGetLastError(void);
/** The symbolic name of a result code, e.g. "SW_ERROR_STALE_ID". Static storage. */
SW_API const char* swResultName(swResult result);

/* ---------------------------------------------------------------- basic types */
/* Output structs (swWorldInfo, swStats, swFaucetDef and swColliderDef from the Get calls) are
 * filled whole by the library, structSize included; the caller need not set anything. */

typedef struct swVec3 { float x, y, z; } swVec3;
/** Unit quaternion (x, y, z, w); the identity is (0, 0, 0, 1). */
typedef struct swQuat { float x, y, z, w; } swQuat;

typedef struct swWorldId { uint32_t index1; uint32_t generation; } swWorldId;
typedef struct swEmitterId { uint32_t index1; uint32_t generation; swWorldId world; } swEmitterId;
typedef struct swColliderId { uint32_t index1; uint32_t generation; swWorldId world; } swColliderId;

typedef enum swBackend {
    SW_BACKEND_AUTO = 0,   /**< gl on a hardware GPU, cpu where the only GL is a software rasteriser
                                (llvmpipe) or none, or where gl fails to start; env
                                SANDWATER_BACKEND=cpu|gl|auto overrides; swWorldInfo.renderer says why */
    SW_BACKEND_CPU = 1,    /**< C++ on all cores; the reference */
    SW_BACKEND_GL = 2,     /**< OpenGL 4.3 compute shaders, headless through EGL or in the caller's context */
    SW_BACKEND_FORCE_U32 = 0x7FFFFFFF
} swBackend;

typedef enum swModel {
    SW_MODEL_DEFAULT = 0,  /**< the validated default granular model (currently SW_MODEL_STATIC) */
    SW_MODEL_PAPER = 1,    /**< the paper's equations exactly (SPEC section 2) */
    SW_MODEL_STATIC = 2,   /**< static strength: Cundall-Strack friction with contact history, rolling
                                resistance, capillary cohesion; sand holds a shape */
    SW_MODEL_FORCE_U32 = 0x7FFFFFFF
} swModel;

typedef enum swPhase {
    SW_PHASE_FLUID = 1,    /**< SPH water */
    SW_PHASE_SAND = 2,     /**< DEM grain */
    SW_PHASE_FORCE_U32 = 0x7FFFFFFF
} swPhase;

/* ---------------------------------------------------------------- model parameters */

/** Every model parameter, by the paper's names. Units are for the default particle radius scale;
 *  see swGetParamInfo() for each one's unit, meaning and range. */
typedef struct swModelParams {
    uint32_t structSize;
    /* DEM, granular (paper 3.2, 4.4) */
    float k_s;          /**< contact spring stiffness, N/m */
    float k_d;          /**< contact damping, N s/m; scaled by (1 + w_i + w_j) */
    float k_t;          /**< sliding friction force, N; scaled by (1 + w_i + w_j) */
    float v_t_reg;      /**< friction regularisation speed, m/s: below it friction is linear in v_t */
    float k_bridge;     /**< liquid bridge coefficient, N s/m (eq. 13) */
    float grain_density;/**< grain material density, kg/m^3; grain mass = density * 4/3 pi R^3 */
    /* wetness (paper 4.2-4.5) */
    float k_r;          /**< radius shrink per unit wetness, m (eq. 8: r = R - k_r w) */
    float k_p;          /**< overwet spreading rate, 1/s (eq. 14) */
    float w_threshold;  /**< wetness above which a grain is overwet */
    float w_max;        /**< most water a grain holds */
    float w_f;          /**< fluidisation threshold of the liquid bridge (eq. 13) */
    float w_fluid;      /**< water carried by one fluid particle */
    /* SPH, fluid (paper 3.1, 4.3) */
    float mu;           /**< viscosity, Pa s */
    float rho0;         /**< rest density of water, kg/m^3; fluid mass = rho0 R^3 */
    float k;            /**< pressure stiffness, m^2/s^2: p = k (rho - rho0) */
    float p_g;          /**< constant pressure of a grain seen by the fluid, Pa (eq. 9) */
    float tension;      /**< share of negative pressure kept, in [0, 1]: 1 is the paper's p = k (rho - rho0)
                             as written; 0 (default) clamps p >= 0, which keeps free streams from collapsing */
    /* stepping */
    float max_speed;    /**< speed cap, m/s; sets the CFL substep with the speed of sound sqrt(k) */
    float cfl;          /**< CFL number: substep <= cfl * h / (sqrt(k) + max_speed) */
    /* static model (SW_MODEL_STATIC) */
    float k_st;         /**< tangential contact spring stiffness, N/m */
    float mu_s;         /**< Coulomb friction coefficient: |F_t| <= mu_s (|F_n| + F_c) */
    float mu_r;         /**< rolling friction coefficient: |torque| <= mu_r r_eff |F_n| */
    float k_c;          /**< capillary cohesion force at its strongest, N */
    float w_c;          /**< mean wetness at which cohesion is strongest; it falls to 0 at w_f */
    float d_rupture;    /**< gap beyond contact at which a liquid bridge breaks, m (<= R) */
    float lubrication;  /**< share of Coulomb and rolling friction lost between overwet grains, reached at w_max */
} swModelParams;

/** Physical defaults for a world of the given base particle radius R (metres, > 0). Stiffness,
 *  damping, pressure and rate parameters are scaled from their values at R = 0.01 m so that a
 *  scene made of the same number of particles behaves alike at any R. Invalid R gives the
 *  R = 0.01 m defaults. */
SW_API swModelParams swDefaultModelParams(float particleRadius);

/** Describes one parameter of swModelParams (static storage). */
typedef struct swParamInfo {
    const char* name;        /**< the paper's name, e.g. "k_s" */
    const char* unit;        /**< e.g. "N/m", "1" for dimensionless */
    const char* description; /**< one line */
    float minValue;          /**< allowed range, inclusive unless noted in the description */
    float maxValue;
} swParamInfo;

/** Number of parameters in swModelParams. */
SW_API uint32_t swGetParamCount(void);
/** Info on parameter `index` (0 .. swGetParamCount()-1). */
SW_API swResult swGetParamInfo(uint32_t index, swParamInfo* outInfo);
/** Reads a parameter by name from a params struct. */
SW_API swResult swModelParams_Get(const swModelParams* params, const char* name, float* outValue);
/** Writes a parameter by name into a params struct. NaN or infinity: SW_ERROR_NOT_FINITE; the range
 *  is checked when the struct is used (swCreateWorld, swWorld_SetParams). */
SW_API swResult swModelParams_Set(swModelParams* params, const char* name, float value);

/* ---------------------------------------------------------------- world */

/** Which OpenGL context a gl world uses. */
typedef enum swGLContext {
    SW_GL_CONTEXT_OWN = 0,      /**< a headless context of the library's own, through EGL (default) */
    SW_GL_CONTEXT_CURRENT = 1,  /**< the caller's context, current on the calling thread at creation
                                     and at every later call on the world (an engine's) */
    SW_GL_CONTEXT_FORCE_U32 = 0x7FFFFFFF
} swGLContext;

/** Resolves an OpenGL entry point by name, e.g. eglGetProcAddress or SDL_GL_GetProcAddress. */
typedef void* (*swGLGetProcAddress)(const char* name);

typedef struct swWorldDef {
    uint32_t structSize;
    swBackend backend;        /**< default SW_BACKEND_AUTO */
    swModel model;            /**< default SW_MODEL_DEFAULT */
    float particleRadius;     /**< base grain radius R, m; h = 2R; default 0.01 */
    swVec3 domainMin;         /**< lower corner of the closed simulation box, m; default (0,0,0) */
    swVec3 domainMax;         /**< upper corner, m; default (1,1,1) */
    swVec3 gravity;           /**< m/s^2; default (0,-9.81,0) */
    uint32_t maxParticles;    /**< capacity, fluid + sand; default 200000 */
    uint32_t threadCount;     /**< worker threads for the cpu backend; 0 = all cores */
    uint32_t maxContactsPerGrain; /**< static model: contact history slots per grain on gl (the cpu keeps every
                                       contact), 1-64; more contacts raise SW_FLAG_CONTACT_CAPACITY; default 16 */
    uint64_t seed;            /**< seed for emitter jitter; same seed, same results */
    swModelParams params;     /**< default swDefaultModelParams(0.01) */
    swGLContext glContext;    /**< gl backend: whose context; default SW_GL_CONTEXT_OWN */
    swGLGetProcAddress glGetProcAddress; /**< SW_GL_CONTEXT_CURRENT: entry point loader; NULL = eglGetProcAddress */
} swWorldDef;

SW_API swWorldDef swDefaultWorldDef(void);

/** Creates a world. On failure *outWorld is the null id. An inverted domain gives
 *  SW_ERROR_INVALID_BOX, maxParticles outside [1, 2^26] SW_ERROR_OUT_OF_RANGE, a parameter set that
 *  fails validation the code of its first bad value. */
SW_API swResult swCreateWorld(const swWorldDef* def, swWorldId* outWorld);
/** Destroys a world and everything in it. Its id (and its emitters' and colliders' ids) go stale. */
SW_API swResult swDestroyWorld(swWorldId world);
/** 1 if the id names a live world, else 0. */
SW_API int swWorld_IsValid(swWorldId world);

/** Fixed facts of a world, derived from its def. */
typedef struct swWorldInfo {
    uint32_t structSize;
    swBackend backend;        /**< the backend in use (never AUTO) */
    swModel model;            /**< the model in use (never DEFAULT) */
    float particleRadius;     /**< R, m */
    float h;                  /**< SPH support radius and grid cell size, 2R, m */
    float grainMass;          /**< kg */
    float fluidMass;          /**< kg */
    float grainVolume;        /**< V_g, m^3 (eq. 9) */
    swVec3 domainMin, domainMax, gravity;
    uint32_t maxParticles;
    uint32_t threadCount;     /**< resolved worker count */
    uint32_t gridCells[3];
    uint64_t bytesAllocated;  /**< memory the backend holds for this world, bytes */
    uint32_t bytesPerParticle;/**< of which per particle of capacity, bytes */
    char backendName[32];     /**< e.g. "cpu" */
    char renderer[128];       /**< gl: the GL_RENDERER string, e.g. "NVIDIA H100/PCIe/SSE2"; cpu: "cpu, N threads",
                                   and when AUTO chose cpu, why: "cpu, 2 threads (auto: the only OpenGL is
                                   llvmpipe (...), a software rasteriser)" */
} swWorldInfo;

SW_API swResult swWorld_GetInfo(swWorldId world, swWorldInfo* outInfo);

/** The parameters in force. */
SW_API swResult swWorld_GetParams(swWorldId world, swModelParams* outParams);
/** Replaces all parameters between steps. Every value is validated first; on error nothing changes. */
SW_API swResult swWorld_SetParams(swWorldId world, const swModelParams* params);

/* ---------------------------------------------------------------- adding particles */

/** How a sand box is filled. */
typedef enum swPacking {
    /** The default: a seeded random packing (the world's seed and the box's order), as many grains as
     *  the lattice holds, none overlapping, no rows or columns: a dry block slumps to its angle of
     *  repose as sand does. A box 5 or fewer grains across on some axis has little room for
     *  disorder at that count: there the displacement shrinks until the grains settle, down to the
     *  lattice itself. */
    SW_PACKING_RANDOM = 0,
    /** The simple cubic lattice of spacing 2R: columns of grains exactly on top of each other, which
     *  nothing in the model disturbs (a dry block of it stands like a brick). For tests that need
     *  known positions. */
    SW_PACKING_LATTICE = 1,
    /** Not a packing: makes the enum 32 bits wide, so that any value a caller stores in the field is
     *  one of the type's (the library refuses it; without this a C++ reader of 7 had undefined
     *  behaviour, which UBSan reported in the packing test). */
    SW_PACKING_FORCE_U32 = 0x7FFFFFFF
} swPacking;

/** A box filled with particles: grains at spacing 2R (sand), fluid at spacing R (water). The count
 *  is the lattice's: sites start half a spacing inside lo, and a site is used if the particle's
 *  centre lies inside [lo, hi]. Water always sits on that lattice; sand by `packing`, in the
 *  lattice's extent (each centre at least R inside it). */
typedef struct swBoxDef {
    uint32_t structSize;
    swVec3 lo, hi;       /**< m; lo < hi on every axis, inside the domain */
    swVec3 velocity;     /**< initial velocity, m/s */
    float wetness;       /**< sand only: initial wetness in [0, w_max]; ignored for water */
    swPacking packing;   /**< sand only: SW_PACKING_RANDOM (default) or SW_PACKING_LATTICE; ignored for water */
} swBoxDef;

SW_API swBoxDef swDefaultBoxDef(void);

/** Adds grains filling the box. The add is refused whole (SW_ERROR_CAPACITY) if it does not fit.
 *  outAdded (may be NULL) receives the count. */
SW_API swResult swWorld_AddSandBox(swWorldId world, const swBoxDef* def, uint32_t* outAdded);
/** Adds fluid particles filling the box, each carrying w_fluid water. */
SW_API swResult swWorld_AddWaterBox(swWorldId world, const swBoxDef* def, uint32_t* outAdded);

/** Explicit particles, all of one phase. */
typedef struct swParticlesDef {
    uint32_t structSize;
    swPhase phase;              /**< SW_PHASE_FLUID or SW_PHASE_SAND */
    uint32_t count;
    const float* positions;     /**< 3 * count floats, m, inside the domain; required */
    const float* velocities;    /**< 3 * count floats, m/s; NULL for zero */
    const float* wetness;       /**< count floats; sand: [0, w_max], fluid: (0, w_fluid]; NULL for 0 (sand) or w_fluid (fluid) */
} swParticlesDef;

SW_API swParticlesDef swDefaultParticlesDef(void);
SW_API swResult swWorld_AddParticles(swWorldId world, const swParticlesDef* def, uint32_t* outAdded);

/* ---------------------------------------------------------------- emitters */

/** A faucet: a disc of radius `radius` at `position`, facing `direction`, pouring water at `speed`.
 *  Particles leave the nozzle one by one at `rate` in continuous time, each put where it has flown
 *  by the end of the substep it was emitted in, so a second of pouring gives the same particles
 *  however swWorld_Step cuts it into substeps. They take the sites of a lattice of spacing R over the
 *  disc in turn, so the rate a faucet can reach is bounded by sites * speed / R (about
 *  pi radius^2 * speed / R^3); beyond that it pours at that bound and sets SW_FLAG_EMITTER_SATURATED. */
typedef struct swFaucetDef {
    uint32_t structSize;
    swVec3 position;     /**< m, inside the domain */
    swVec3 direction;    /**< pouring direction, any non-zero length */
    float speed;         /**< m/s, > 0 */
    float radius;        /**< nozzle radius, m, >= R/2 */
    float rate;          /**< fluid particles per second, >= 0 */
    int enabled;         /**< non-zero to pour; default 1 */
} swFaucetDef;

SW_API swFaucetDef swDefaultFaucetDef(void);
SW_API swResult swWorld_CreateFaucet(swWorldId world, const swFaucetDef* def, swEmitterId* outEmitter);
SW_API swResult swDestroyEmitter(swEmitterId emitter);
SW_API int swEmitter_IsValid(swEmitterId emitter);
SW_API swResult swEmitter_SetEnabled(swEmitterId emitter, int enabled);
/** Moves the nozzle and turns it. A zero direction gives SW_ERROR_INVALID_ARGUMENT. */
SW_API swResult swEmitter_SetPose(swEmitterId emitter, swVec3 position, swVec3 direction);
SW_API swResult swEmitter_SetRate(swEmitterId emitter, float speed, float rate);
/** Current settings, and the number of particles it has emitted in all. */
SW_API swResult swEmitter_GetDef(swEmitterId emitter, swFaucetDef* outDef, uint64_t* outEmitted);

/* ---------------------------------------------------------------- colliders */

typedef enum swShape {
    SW_SHAPE_PLANE = 1,   /**< half-space below the plane through position with normal rotation*(0,1,0) */
    SW_SHAPE_BOX = 2,     /**< solid box with halfExtents */
    SW_SHAPE_SPHERE = 3,  /**< solid sphere of radius */
    SW_SHAPE_CAPSULE = 4, /**< solid capsule: segment of +-halfHeight along local y, radius */
    SW_SHAPE_FORCE_U32 = 0x7FFFFFFF
} swShape;

/** A solid obstacle. Static colliders never move; kinematic ones move by their velocities every
 *  substep (like a shovel) and push sand and water. Particles are not allowed inside. */
typedef struct swColliderDef {
    uint32_t structSize;
    swShape shape;
    swVec3 position;         /**< m */
    swQuat rotation;         /**< unit quaternion (normalised on use; zero: SW_ERROR_INVALID_ARGUMENT); default identity */
    swVec3 halfExtents;      /**< box, m, > 0 */
    float radius;            /**< sphere and capsule, m, > 0 */
    float halfHeight;        /**< capsule, m, >= 0 */
    int kinematic;           /**< non-zero: moves with the velocities below */
    swVec3 linearVelocity;   /**< m/s (kinematic only) */
    swVec3 angularVelocity;  /**< rad/s about position (kinematic only) */
} swColliderDef;

SW_API swColliderDef swDefaultColliderDef(void);
SW_API swResult swWorld_CreateCollider(swWorldId world, const swColliderDef* def, swColliderId* outCollider);
SW_API swResult swDestroyCollider(swColliderId collider);
SW_API int swCollider_IsValid(swColliderId collider);
/** Teleports the collider (its velocity is unchanged). */
SW_API swResult swCollider_SetTransform(swColliderId collider, swVec3 position, swQuat rotation);
/** Sets the velocities of a kinematic collider; on a static one, SW_ERROR_INVALID_ARGUMENT. */
SW_API swResult swCollider_SetVelocity(swColliderId collider, swVec3 linearVelocity, swVec3 angularVelocity);
/** Current state (position and rotation move for kinematic colliders). */
SW_API swResult swCollider_GetDef(swColliderId collider, swColliderDef* outDef);
/** What the particles put on the collider, averaged over the last swWorld_Step (its impulse over
 *  the step divided by dt): the force ON the collider BY the particles in N (sand resting on a box
 *  gives its weight, pointing down), and the torque about the collider's position in N m. Contact
 *  forces and the impulses of pushing particles out of it both count. Zero until the collider's
 *  first step. outForce is required; outTorque may be NULL. A failed call writes nothing. */
SW_API swResult swCollider_GetForce(swColliderId collider, swVec3* outForce, swVec3* outTorque);

/* ---------------------------------------------------------------- stepping */

/** Advances the world by dt seconds (0 < dt <= 1). substeps = 0 chooses the count from the CFL and
 *  contact-duration rules (see swWorld_GetStats().substepDt); otherwise exactly that many (<= 100000).
 *  Out of memory at any substep: SW_ERROR_OUT_OF_MEMORY and the world exactly as before the call (a
 *  step allocates first and keeps a copy of what it changes, which it puts back). */
SW_API swResult swWorld_Step(swWorldId world, float dt, uint32_t substeps);

/* ---------------------------------------------------------------- reading state */

typedef enum swBufferType {
    SW_BUFFER_POSITIONS = 1,   /**< float x, y, z (stride 16: a 4th float is padding), m */
    SW_BUFFER_VELOCITIES = 2,  /**< float x, y, z (stride 16), m/s */
    SW_BUFFER_WETNESS = 3,     /**< float: sand wetness; fluid: water it carries */
    SW_BUFFER_RADIUS = 4,      /**< float, m: sand R - k_r w, fluid R/2 */
    SW_BUFFER_PHASE = 5,       /**< uint8 swPhase */
    SW_BUFFER_IDS = 6,         /**< uint32 stable particle id: given out once each, from 0; a world gives out
                                    0xFFFF0000 in its lifetime, after which adds fail (SW_ERROR_CAPACITY) and
                                    emitters stop (SW_FLAG_PARTICLE_CAPACITY) */
    SW_BUFFER_ANGULAR_VELOCITIES = 7, /**< float x, y, z (stride 16), rad/s; zero under SW_MODEL_PAPER */
    SW_BUFFER_COUNT_ = 8,      /**< one past the last buffer type of this version (grows; not ABI) */
    SW_BUFFER_FORCE_U32 = 0x7FFFFFFF
} swBufferType;

/** A read view. data points at count elements of `stride` bytes. */
typedef struct swBufferView {
    const void* data;
    uint32_t count;
    uint32_t stride;
} swBufferView;

/** Maps a buffer for reading. Valid until swWorld_UnmapBuffer; while any buffer is mapped the world
 *  refuses the calls that change its particle buffers: swWorld_Step and swWorld_Add*
 *  (SW_ERROR_BUFFER_MAPPED). Parameters, emitters and colliders may still be changed; they take
 *  effect at the next step. Particle order may change every step; use SW_BUFFER_IDS to follow a
 *  particle. Ids are handed out in the order particles are added, starting at 0, and never reused. */
SW_API swResult swWorld_MapBuffer(swWorldId world, swBufferType type, swBufferView* outView);
SW_API swResult swWorld_UnmapBuffer(swWorldId world, swBufferType type);

/** A particle buffer as the GPU holds it, for drawing without a copy (gl backend only). */
typedef struct swGLBufferView {
    uint32_t name;    /**< GL buffer object name, in the world's context */
    uint32_t offset;  /**< bytes to particle 0 */
    uint32_t count;   /**< particles */
    uint32_t stride;  /**< bytes between particles */
} swGLBufferView;
/* Layout on the GPU: positions are vec4 (x, y, z, radius) and velocities vec4 (vx, vy, vz, wetness),
 * so SW_BUFFER_RADIUS and SW_BUFFER_WETNESS name those buffers at offset 12, stride 16; angular
 * velocities are vec4 (w = 0); phase and ids share one buffer of uint32 pairs (phase, id): offset 0
 * and 4, stride 8 (phase is uint8 only when mapped). */

/** The GL buffer that holds a particle array now. Valid until the next swWorld_Step or swWorld_Add*
 *  (the simulation swaps buffers when it re-sorts) and only in the world's context. Read it only
 *  (e.g. as a vertex or storage buffer); finish reading before the next step. On the cpu backend:
 *  SW_ERROR_BACKEND_UNAVAILABLE. */
SW_API swResult swWorld_GetGLBuffer(swWorldId world, swBufferType type, swGLBufferView* outView);

/* ---------------------------------------------------------------- asynchronous read-back
 * Host copies of the particle buffers without waiting for the GPU, for an engine that draws from
 * them under any graphics API (Direct3D, Vulkan, Metal: a structured buffer filled each frame).
 * swWorld_MapBuffer on a gl world waits for the GPU to finish every step queued; a read-back does
 * not: swWorld_RequestReadback queues copies of the chosen buffers on the GPU, behind the steps so
 * far, and returns; swWorld_PollReadback says, never waiting, whether the oldest one has landed and
 * makes it the current one; swWorld_CopyReadback copies a buffer out of the current one, packed.
 * Two read-backs can be in flight (a double buffer), so the usual loop is, once a frame: poll, copy
 * what landed, step, request. On the cpu backend a read-back is copied at the request and lands at
 * the next poll. Requests, polls and copies change nothing in the world; destroying it drops what
 * is in flight. Thread: the world's (a gl world's context is bound for the call, as for a step). */

/** What the current read-back holds: swWorld_PollReadback's answer. */
typedef struct swReadbackInfo {
    uint32_t structSize;      /**< sizeof(swReadbackInfo) */
    uint32_t bufferMask;      /**< bits (1u << swBufferType) it holds; 0: no read-back has landed yet */
    uint32_t particleCount;   /**< particles in each of its buffers */
    uint32_t inFlight;        /**< read-backs requested and not landed yet, 0..2 */
    double time;              /**< the world's simulated time when it was requested, s */
    uint64_t landed;          /**< read-backs landed so far in this world */
} swReadbackInfo;

/** Queues a read-back of the buffers in bufferMask (bits 1u << swBufferType, non-zero): copies of
 *  the world's state as of now, landing later. Two already in flight: SW_ERROR_NOT_READY, nothing
 *  queued (poll first). A buffer mapped: SW_ERROR_BUFFER_MAPPED. Out of (GPU) memory:
 *  SW_ERROR_OUT_OF_MEMORY, nothing queued. */
SW_API swResult swWorld_RequestReadback(swWorldId world, uint32_t bufferMask);
/** If the oldest read-back in flight has landed (never waits), it becomes the current one and
 *  *outLanded is 1, else 0 (the current one stays). *outInfo (structSize set by the caller) then
 *  describes the current one. outLanded may be NULL. */
SW_API swResult swWorld_PollReadback(swWorldId world, swReadbackInfo* outInfo, int* outLanded);
/** Copies one buffer of the current read-back, packed: positions, velocities and angular velocities
 *  3 floats per particle, wetness and radius 1 float, phase 1 byte, ids 1 uint32. *outCount gets the
 *  particle count; destination NULL asks for the count alone. capacity (particles) below the count:
 *  SW_ERROR_CAPACITY, nothing copied. A buffer not in the current read-back: SW_ERROR_NOT_MAPPED;
 *  none landed yet: SW_ERROR_NOT_READY. */
SW_API swResult swWorld_CopyReadback(swWorldId world, swBufferType type, void* destination, uint32_t capacity,
                                     uint32_t* outCount);

/** Raised in swStats.flags; they stay raised until swWorld_ClearFlags. */
typedef enum swFlags {
    SW_FLAG_PARTICLE_CAPACITY = 1u << 0,  /**< an emitter stopped because the world was full (or out of ids) */
    SW_FLAG_EMITTER_SATURATED = 1u << 1,  /**< an emitter was asked for more than its nozzle can pour */
    SW_FLAG_SPEED_CLAMPED = 1u << 2,      /**< a particle hit max_speed and was slowed (added or emitted faster: it came in at max_speed) */
    SW_FLAG_CONTACT_CAPACITY = 1u << 3,   /**< a grain had more contacts than maxContactsPerGrain */
    /** a grid cell (cell size about h) held more than 64 particles (SW_MAX_PER_CELL): a neighbour
     *  search sees only the first 64 of a cell, in grid order, so the work per particle stays bounded
     *  (particles added at one point, or squeezed far past rest density); the rest still see them */
    SW_FLAG_CROWDED_CELL = 1u << 4,
    /** a particle's new position, velocity or spin was not a finite number (a force beyond float's
     *  range, from extreme parameters or colliders): it was kept where it was, at rest and without
     *  spin, with its water, instead of carrying NaN or infinity into the world */
    SW_FLAG_NON_FINITE = 1u << 5,
    SW_FLAGS_FORCE_U32 = 0x7FFFFFFF
} swFlags;

/** Pass names, in order; swStats.passMs holds each one's milliseconds over the last step. */
typedef enum swPass {
    SW_PASS_EMIT = 0,
    SW_PASS_BUILD_GRID = 1,
    SW_PASS_DENSITY = 2,
    SW_PASS_FORCES = 3,
    SW_PASS_ABSORB = 4,       /**< fluid to grains: count, gather, settle */
    SW_PASS_SPREAD = 5,       /**< overwet grains to neighbours: count, gather, settle */
    SW_PASS_INTEGRATE = 6,
    SW_PASS_COMPACT = 7,      /**< removal of absorbed fluid */
    SW_PASS_COUNT = 8
} swPass;

/** The name of a pass, e.g. "forces". */
SW_API const char* swPassName(uint32_t pass);

typedef struct swStats {
    uint32_t structSize;
    uint32_t particleCount;
    uint32_t fluidCount;
    uint32_t sandCount;
    uint32_t dryCount;        /**< grains with w = 0 */
    uint32_t wetCount;        /**< grains with 0 < w <= w_threshold */
    uint32_t overwetCount;    /**< grains with w > w_threshold */
    double waterTotal;        /**< sum of all wetness, fluid and sand: conserved */
    double waterInSand;       /**< sum of grain wetness */
    double waterEmitted;      /**< water added by emitters since creation */
    double waterAdded;        /**< water added by swWorld_Add* since creation */
    double time;              /**< simulated seconds since creation */
    uint64_t substepsTotal;   /**< substeps since creation */
    uint32_t lastSubsteps;    /**< substeps of the last step */
    float substepDt;          /**< automatic substep length in force, s */
    float maxSpeed;           /**< fastest particle now, m/s */
    uint32_t flags;           /**< swFlags */
    float lastStepMs;         /**< wall time of the last step, ms */
    float passMs[SW_PASS_COUNT];
    swBackend backend;        /**< the backend in use (never AUTO) */
    char renderer[128];       /**< as swWorldInfo.renderer */
} swStats;

SW_API swResult swWorld_GetStats(swWorldId world, swStats* outStats);
SW_API swResult swWorld_ClearFlags(swWorldId world);

/* ---------------------------------------------------------------- snapshots */
/* A snapshot is the whole world: its def and parameters, time and counters, flags, seed, every
 * faucet and collider (with their ids: slots and generations), and every particle with its water in
 * integer units, its angular velocity and its contact history. A world loaded from it continues
 * bit for bit as the saved one would have, on the same backend; it loads on the other backend too
 * (the order of float sums differs there, so it continues within the backends' agreement, not
 * bitwise). The format is versioned and checksummed: a damaged, truncated, foreign or newer file is
 * refused with SW_ERROR_INVALID_SNAPSHOT and a message, and nothing is created. Saving changes
 * nothing in the world. */

/** Writes the world's snapshot into buffer. *outSize gets the snapshot's size in bytes; a NULL
 *  buffer (capacity 0) asks for the size alone. A buffer too small: SW_ERROR_CAPACITY, nothing
 *  written. */
SW_API swResult swWorld_SaveToMemory(swWorldId world, void* buffer, uint64_t capacity, uint64_t* outSize);
/** Writes the world's snapshot to a file (replaced whole: written beside it, then renamed over it).
 *  A file that cannot be written: SW_ERROR_IO. */
SW_API swResult swWorld_Save(swWorldId world, const char* path);

/** How a snapshot is loaded: the machine-dependent choices a world def makes. */
typedef struct swLoadDef {
    uint32_t structSize;
    swBackend backend;        /**< default SW_BACKEND_AUTO: the backend the saved world's def asked for (AUTO
                                   resolves again here; SANDWATER_BACKEND applies as at swCreateWorld) */
    uint32_t threadCount;     /**< cpu worker threads; default 0: the saved world's (0 = all cores) */
    swGLContext glContext;    /**< gl backend: whose context; default SW_GL_CONTEXT_OWN */
    swGLGetProcAddress glGetProcAddress; /**< SW_GL_CONTEXT_CURRENT: entry point loader; NULL = eglGetProcAddress */
} swLoadDef;

SW_API swLoadDef swDefaultLoadDef(void);
/** Makes a new world from a snapshot in memory (def NULL: swDefaultLoadDef()). Its faucets and
 *  colliders keep their slots: swWorld_GetEmitters and swWorld_GetColliders give their new ids. */
SW_API swResult swLoadWorldFromMemory(const swLoadDef* def, const void* data, uint64_t size, swWorldId* outWorld);
/** Makes a new world from a snapshot file (swWorld_Save). A file that cannot be read: SW_ERROR_IO. */
SW_API swResult swLoadWorld(const swLoadDef* def, const char* path, swWorldId* outWorld);

/** The ids of the world's live faucets in slot order (the order they were made in, except that a
 *  new one takes the lowest freed slot), up to
 *  capacity of them into outIds (NULL with capacity 0 asks for the count); *outCount gets how many
 *  are live. */
SW_API swResult swWorld_GetEmitters(swWorldId world, swEmitterId* outIds, uint32_t capacity, uint32_t* outCount);
/** The ids of the world's live colliders, as swWorld_GetEmitters. */
SW_API swResult swWorld_GetColliders(swWorldId world, swColliderId* outIds, uint32_t capacity, uint32_t* outCount);

/* ---------------------------------------------------------------- rendering */
/* Sand as lit sphere impostors shaded by wetness (dry light brown, wet brown, overwet dark brown)
 * with screen-space ambient occlusion; water as a smoothed screen-space surface with a sky
 * reflection and a thickness tint; the domain floor as a checker; colliders as shaded solids.
 * Colours are computed in linear light and written sRGB-encoded (ready for display; a framebuffer's
 * GL_FRAMEBUFFER_SRGB conversion is switched off for the draw). The projection is a right-handed
 * look-at with the vertical field of view and square pixels; pixel rows run top to bottom in
 * swWorld_RenderImage's output, bottom to top in GL (swWorld_Render).
 * Rendering reads the world and changes nothing in it; the library keeps GL objects between calls
 * (per context) and frees them at swDestroyWorld. */

/** A pinhole camera. */
typedef struct swCamera {
    swVec3 eye;          /**< where the eye is, m */
    swVec3 target;       /**< the point looked at, m; not equal to eye */
    swVec3 up;           /**< which way is up in the picture; non-zero, not parallel to target - eye */
    float fovYDegrees;   /**< vertical field of view, degrees, in (1, 170) */
} swCamera;

/** How an engine's projection maps depth (swRenderDef.depthConvention), i.e. the clip-space z range
 *  its context uses and which way the depth test runs. The depth written is the window depth an
 *  engine's own draw with the same matrices would write (glDepthRange 0..1). */
typedef enum swDepthConvention {
    SW_DEPTH_NEGATIVE_ONE_TO_ONE = 0, /**< OpenGL's default: clip z in [-w, w], near at 0, depth test LESS */
    SW_DEPTH_ZERO_TO_ONE = 1,         /**< clip z in [0, w] (glClipControl GL_ZERO_TO_ONE), near at 0, test LESS */
    SW_DEPTH_REVERSED_Z = 2,          /**< clip z in [0, w] with near at 1 and far at 0 (reversed Z), test GREATER */
    SW_DEPTH_CONVENTION_FORCE_U32 = 0x7FFFFFFF
} swDepthConvention;

/** What swWorld_Render draws: bits of swRenderDef.layers. */
typedef enum swRenderLayer {
    SW_RENDER_SAND = 1u << 0,      /**< grains */
    SW_RENDER_WATER = 1u << 1,     /**< fluid particles as a surface */
    SW_RENDER_GROUND = 1u << 2,    /**< the domain floor (y = domainMin.y), a subtle checker */
    SW_RENDER_COLLIDERS = 1u << 3, /**< planes, boxes, spheres and capsules */
    SW_RENDER_SSAO = 1u << 4,      /**< screen-space ambient occlusion on sand, ground and colliders */
    SW_RENDER_ALL = 0x1F,          /**< every layer (the default) */
    SW_RENDER_LAYER_FORCE_U32 = 0x7FFFFFFF
} swRenderLayer;

typedef struct swRenderDef {
    uint32_t structSize;
    int autoCamera;           /**< non-zero (default): frame the whole domain (swWorld_GetAutoCamera); camera is ignored */
    swCamera camera;          /**< used when autoCamera is 0; default the auto camera of a unit domain */
    swVec3 lightDirection;    /**< towards the (directional) light, any non-zero length; default (0.4, 1, 0.6) */
    float background[4];      /**< linear RGBA where nothing is drawn, each in [0, 1]; default (0.60, 0.66, 0.72, 1) */
    uint32_t layers;          /**< swRenderLayer bits; default SW_RENDER_ALL; 0 draws the background only */
    swGLGetProcAddress glGetProcAddress; /**< swWorld_Render: entry point loader of the caller's context; NULL:
                                             the world's swWorldDef.glGetProcAddress, else eglGetProcAddress */
    /* The engine's camera (fields added after 0.1.0; a def whose structSize ends before them, as an older
     * binding passes, gets their defaults: the look-at camera, as before). */
    int engineCamera;         /**< non-zero: draw into the engine's frame with view and projection below:
                                   nothing is cleared, sand (and ground, colliders) is depth-tested against
                                   the bound depth buffer and writes depth, water is blended over what is
                                   behind it; autoCamera and camera are ignored, background
                                   too except by swWorld_RenderImage. 0 (default): the
                                   look-at camera, every pixel written */
    float view[16];           /**< world -> view, column-major (OpenGL's: the eye looks down -z), rigid
                                   (a rotation, or a reflection, and a translation); default identity */
    float projection[16];     /**< view -> clip, column-major, a perspective projection (last row 0 0 -1 0,
                                   off-centre and a flipped y allowed) in depthConvention; default identity */
    swDepthConvention depthConvention; /**< default SW_DEPTH_NEGATIVE_ONE_TO_ONE */
    uint32_t sceneColourTexture; /**< engineCamera: a GL_TEXTURE_2D name holding the scene's colour behind the
                                   world (a copy, not the texture being drawn into), sampled for the water's
                                   refraction; 0 (default): water is blended over the framebuffer instead */
    int linearOutput;         /**< engineCamera: non-zero writes linear colour (the framebuffer's own
                                   GL_FRAMEBUFFER_SRGB setting then applies, as for the engine's draws);
                                   0 (default): sRGB-encoded, as the look-at camera writes */
} swRenderDef;

SW_API swRenderDef swDefaultRenderDef(void);

/** The camera autoCamera uses for this world and a picture of the given aspect (width / height,
 *  in [1/64, 64]): above and in front of the domain's centre (towards +z), looking at it, fov 40
 *  degrees, at the distance where the whole domain box fits. */
SW_API swResult swWorld_GetAutoCamera(swWorldId world, float aspect, swCamera* outCamera);

/** Draws the world into the framebuffer bound (GL_DRAW_FRAMEBUFFER) on the caller's current OpenGL
 *  4.3 context, in the viewport (0, 0, width, height). With the look-at camera every pixel there is
 *  written: the colour (the background where nothing is drawn) and, where the framebuffer has depth,
 *  the depth (1 where nothing is). With engineCamera (an engine's frame) nothing is cleared: sand,
 *  ground and colliders are drawn where they are nearer than the depth buffer holds (the test of
 *  depthConvention: LESS, or GREATER for reversed Z) and write their depth; water is drawn where it
 *  is nearer, without writing depth, over the colour behind it (blended, or refracting
 *  sceneColourTexture); every other pixel keeps the engine's colour and depth. The caller's GL state (bindings, viewport, enables, blend, masks) is put back.
 *  A gl world in this context (SW_GL_CONTEXT_CURRENT) is drawn straight from its GL buffers; any
 *  other world is read (as swWorld_MapBuffer would) and uploaded. GL objects made in the caller's
 *  context are freed by swDestroyWorld if that context is current then, otherwise left to go with
 *  the context. width, height in [1, 8192]. No context current: SW_ERROR_BACKEND_UNAVAILABLE. A
 *  buffer mapped: SW_ERROR_BUFFER_MAPPED. Thread: one where the caller's context is current. */
SW_API swResult swWorld_Render(swWorldId world, const swRenderDef* def, uint32_t width, uint32_t height);

/** Draws the world headless into rgba: width * height * 4 bytes, 8-bit sRGB-encoded RGBA, the top
 *  row first. With engineCamera the picture starts as the background with an empty depth buffer
 *  and the world is drawn into it as into an engine's frame (linearOutput is ignored: the bytes are
 *  sRGB-encoded). A gl world draws in its own context (made current for the call) or, with
 *  SW_GL_CONTEXT_CURRENT, in the caller's (its state put back); any other world in a headless EGL
 *  context of the library's, made on the first call and current only during each call (what the
 *  thread had current is restored). On failure rgba is left as it was. No EGL / OpenGL 4.3:
 *  SW_ERROR_BACKEND_UNAVAILABLE with the reason. */
SW_API swResult swWorld_RenderImage(swWorldId world, const swRenderDef* def, uint32_t width, uint32_t height,
                                    uint8_t* rgba);

/* ---------------------------------------------------------------- struct layouts */
/* The size and field offsets of every public struct as this library was compiled, by name, so that
 * a binding (C#, Python ctypes, ...) can check its own declarations against the native ones.
 * Struct names are the C names ("swWorldDef"); field names are the C field names ("domainMin");
 * an array field ("passMs") is one field. The public structs of sandwater_unity.h are listed too. */

/** Size in bytes of the public struct `structName`. Unknown name: SW_ERROR_UNKNOWN_NAME.
 *  \threadsafety Any thread. */
SW_API swResult swGetStructLayout(const char* structName, uint32_t* outSize);
/** Offset in bytes of `fieldName` within `structName`. Unknown struct or field: SW_ERROR_UNKNOWN_NAME.
 *  \threadsafety Any thread. */
SW_API swResult swGetFieldOffset(const char* structName, const char* fieldName, uint32_t* outOffset);
/** The name of public struct `index` (0, 1, ...), NULL past the last. Static storage. */
SW_API const char* swGetStructName(uint32_t index);
/** The name of field `index` (in declaration order) of `structName`, NULL past the last or for an
 *  unknown or NULL struct name. Static storage. */
SW_API const char* swGetFieldName(const char* structName, uint32_t index);

#ifdef __cplusplus
}
#endif
#endif /* SANDWATER_H */
