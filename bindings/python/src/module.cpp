// sandwater._core: the Python binding, written over the public C header only (so it doubles as a
// conformance test of the C API). sandwater/__init__.py re-exports it; __init__.pyi documents it.
//
// Rules it keeps:
// - Every C call's result is checked; an error becomes sandwater.Error (a ValueError) carrying the
//   symbolic code and the library's own message. Wrong Python types raise TypeError.
// - Array properties map a buffer, copy it into a fresh read-only numpy array and unmap at once, so
//   an array never points into the library and the world is never left mapped.
// - step() releases the GIL. Calls on one world are serialised by a per-world mutex (the C API
//   forbids overlapping calls on a world); a thread waiting for it does not hold the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sandwater/sandwater.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

// ------------------------------------------------------------------ errors

/// A failed C call (or an argument the binding refuses with a C API code).
struct LibraryError {
    swResult code;
    std::string message;
};

[[noreturn]] void fail(swResult code, std::string message) { throw LibraryError{code, std::move(message)}; }

void check(swResult result) {
    if (result != SW_OK) fail(result, swGetLastError());  // copied at once: valid until the next call
}

PyObject* g_error_type = nullptr;  // sandwater.Error; owned by the module (kept for the process)

// ------------------------------------------------------------------ argument conversion

float to_float(py::handle value, const char* name) {
    if (PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr()) || value.is_none())
        throw py::type_error(std::string(name) + " must be a number, not " +
                             std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    const double v = PyFloat_AsDouble(value.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        throw py::type_error(std::string(name) + " must be a number, not " +
                             std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    }
    return static_cast<float>(v);  // NaN and infinities pass through: the library reports them
}

/// An integer (anything with __index__; floats are refused) within [lo, hi].
int64_t to_int(py::handle value, const char* name, int64_t lo, int64_t hi) {
    PyObject* index = PyNumber_Index(value.ptr());
    if (!index) {
        PyErr_Clear();
        throw py::type_error(std::string(name) + " must be an integer, not " +
                             std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    }
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(index, &overflow);
    Py_DECREF(index);
    if (overflow != 0 || v < lo || v > hi)
        fail(SW_ERROR_OUT_OF_RANGE, std::string(name) + " must lie in [" + std::to_string(lo) + ", " +
                                        std::to_string(hi) + "]");
    return v;
}

bool to_bool(py::handle value) { return PyObject_IsTrue(value.ptr()) == 1; }

std::vector<float> to_floats(py::handle value, const char* name, size_t n) {
    if (PyUnicode_Check(value.ptr()) || !PySequence_Check(value.ptr()))
        throw py::type_error(std::string(name) + " must be a sequence of " + std::to_string(n) +
                             " numbers, not " +
                             std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
    if (seq.size() != n)
        fail(SW_ERROR_INVALID_ARGUMENT, std::string(name) + " must have " + std::to_string(n) +
                                            " components, got " + std::to_string(seq.size()));
    std::vector<float> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = to_float(seq[i], name);
    return out;
}

swVec3 to_vec3(py::handle value, const char* name) {
    const std::vector<float> v = to_floats(value, name, 3);
    return swVec3{v[0], v[1], v[2]};
}

swQuat to_quat(py::handle value, const char* name) {
    const std::vector<float> v = to_floats(value, name, 4);
    return swQuat{v[0], v[1], v[2], v[3]};
}

py::tuple vec3_tuple(const swVec3& v) { return py::make_tuple(v.x, v.y, v.z); }
py::tuple quat_tuple(const swQuat& q) { return py::make_tuple(q.x, q.y, q.z, q.w); }

std::string to_text(py::handle value, const char* name) {
    if (!PyUnicode_Check(value.ptr()))
        throw py::type_error(std::string(name) + " must be a str, not " +
                             std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    return py::cast<std::string>(value);
}

/// The rotation that takes +y onto the (normalised) plane normal n: the shortest arc.
swQuat quat_from_normal(swVec3 n) {
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z))
        fail(SW_ERROR_NOT_FINITE, "normal must be finite");
    const double len = std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z);
    if (!(len > 1e-12)) fail(SW_ERROR_INVALID_ARGUMENT, "normal must be a non-zero vector");
    const double x = n.x / len, y = n.y / len, z = n.z / len;
    if (y < -1.0 + 1e-9) return swQuat{1.0f, 0.0f, 0.0f, 0.0f};  // half turn about x: +y to -y
    // q = (y0 x n, 1 + y0 . n) normalised, with y0 = (0, 1, 0).
    const double qx = z, qy = 0.0, qz = -x, qw = 1.0 + y;
    const double qlen = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
    return swQuat{float(qx / qlen), float(qy / qlen), float(qz / qlen), float(qw / qlen)};
}

swVec3 rotate_y_axis(const swQuat& q0) {
    // Normalise as the library does, then rotate (0, 1, 0).
    const double len = std::sqrt(double(q0.x) * q0.x + double(q0.y) * q0.y + double(q0.z) * q0.z +
                                 double(q0.w) * q0.w);
    const double x = q0.x / len, y = q0.y / len, z = q0.z / len, w = q0.w / len;
    return swVec3{float(2.0 * (x * y - w * z)), float(1.0 - 2.0 * (x * x + z * z)),
                  float(2.0 * (y * z + w * x))};
}

// ------------------------------------------------------------------ names

struct Named {
    const char* name;
    int value;
};

const Named kBackends[] = {{"auto", SW_BACKEND_AUTO}, {"cpu", SW_BACKEND_CPU}, {"gl", SW_BACKEND_GL}};
const Named kGlContexts[] = {{"own", SW_GL_CONTEXT_OWN}, {"current", SW_GL_CONTEXT_CURRENT}};
// The names of the array properties, for gl_buffer().
const Named kBuffers[] = {{"positions", SW_BUFFER_POSITIONS},   {"velocities", SW_BUFFER_VELOCITIES},
                          {"angular_velocities", SW_BUFFER_ANGULAR_VELOCITIES},
                          {"wetness", SW_BUFFER_WETNESS},       {"radius", SW_BUFFER_RADIUS},
                          {"phase", SW_BUFFER_PHASE},           {"ids", SW_BUFFER_IDS}};
// model=None (or "default") is SW_MODEL_DEFAULT, which the library resolves; info["model"] names the
// model in force, never "default" (name_of finds "paper" and "static" first).
const Named kModels[] = {{"paper", SW_MODEL_PAPER}, {"static", SW_MODEL_STATIC}, {"default", SW_MODEL_DEFAULT}};
const Named kShapes[] = {{"plane", SW_SHAPE_PLANE},
                         {"box", SW_SHAPE_BOX},
                         {"sphere", SW_SHAPE_SPHERE},
                         {"capsule", SW_SHAPE_CAPSULE}};
const Named kFlags[] = {{"particle_capacity", SW_FLAG_PARTICLE_CAPACITY},
                        {"emitter_saturated", SW_FLAG_EMITTER_SATURATED},
                        {"speed_clamped", SW_FLAG_SPEED_CLAMPED},
                        {"contact_capacity", SW_FLAG_CONTACT_CAPACITY},
                        {"crowded_cell", SW_FLAG_CROWDED_CELL}, {"non_finite", SW_FLAG_NON_FINITE}};

template <size_t N>
int lookup(const Named (&table)[N], const std::string& text, const char* what) {
    std::string choices;
    for (const Named& entry : table) {
        if (text == entry.name) return entry.value;
        choices += choices.empty() ? "" : ", ";
        choices += std::string("'") + entry.name + "'";
    }
    fail(SW_ERROR_INVALID_ARGUMENT, std::string("unknown ") + what + " '" + text + "'; choose one of " + choices);
}

template <size_t N>
const char* name_of(const Named (&table)[N], int value) {
    for (const Named& entry : table)
        if (entry.value == value) return entry.name;
    return "unknown";
}

// ------------------------------------------------------------------ parameters

std::vector<swParamInfo> param_table() {
    std::vector<swParamInfo> table(swGetParamCount());
    for (uint32_t i = 0; i < table.size(); ++i) check(swGetParamInfo(i, &table[i]));
    return table;
}

std::string param_names_text() {
    std::string names;
    for (const swParamInfo& info : param_table()) names += (names.empty() ? "" : ", ") + std::string(info.name);
    return names;
}

/// Writes each keyword into params by name. Unknown names and non-numbers raise TypeError; ranges
/// are the library's to check when the params are used.
void apply_params(swModelParams& params, const py::dict& values, const char* caller) {
    for (auto item : values) {
        const std::string name = py::cast<std::string>(py::str(item.first));
        const float value = to_float(item.second, name.c_str());
        const swResult result = swModelParams_Set(&params, name.c_str(), value);
        if (result == SW_ERROR_UNKNOWN_NAME)
            throw py::type_error(std::string(caller) + " got an unknown parameter '" + name +
                                 "'; parameters are: " + param_names_text());
        check(result);
    }
}

py::dict params_dict(const swModelParams& params) {
    py::dict out;
    for (const swParamInfo& info : param_table()) {
        float value = 0.0f;
        check(swModelParams_Get(&params, info.name, &value));
        out[info.name] = value;
    }
    return out;
}

// ------------------------------------------------------------------ world

class World {
public:
    swWorldId id{};
    bool closed = false;
    std::mutex mutex;  // one call at a time on this world (see the header's threading rules)

    World() = default;
    World(const World&) = delete;
    World& operator=(const World&) = delete;
    ~World() {
        if (!closed) swDestroyWorld(id);
    }
};

/// Holds the world's mutex for one call. Waiting for it releases the GIL, so a thread blocked on a
/// world that is stepping does not stop other Python threads.
class WorldLock {
public:
    explicit WorldLock(World& world, bool requireOpen = true) : lock_(world.mutex, std::defer_lock) {
        if (!lock_.try_lock()) {
            py::gil_scoped_release release;
            lock_.lock();
        }
        if (requireOpen && world.closed) fail(SW_ERROR_STALE_ID, "the World is closed");
    }

private:
    std::unique_lock<std::mutex> lock_;
};

using WorldPtr = std::shared_ptr<World>;

WorldPtr make_world(py::handle backend, py::handle particleRadius, py::handle domainMin, py::handle domainMax,
                    py::handle gravity, py::handle maxParticles, py::handle threads, py::handle seed,
                    py::handle model, py::handle maxContacts, py::handle glContext, py::handle glGetProcAddress,
                    const py::kwargs& modelParams) {
    swWorldDef def = swDefaultWorldDef();
    def.backend = swBackend(lookup(kBackends, to_text(backend, "backend"), "backend"));
    def.model = model.is_none() ? SW_MODEL_DEFAULT : swModel(lookup(kModels, to_text(model, "model"), "model"));
    def.particleRadius = to_float(particleRadius, "particle_radius");
    def.domainMin = to_vec3(domainMin, "domain_min");
    def.domainMax = to_vec3(domainMax, "domain_max");
    def.gravity = to_vec3(gravity, "gravity");
    def.maxParticles = uint32_t(to_int(maxParticles, "max_particles", 0, UINT32_MAX));
    def.threadCount = threads.is_none() ? 0u : uint32_t(to_int(threads, "threads", 0, UINT32_MAX));
    def.seed = uint64_t(to_int(seed, "seed", 0, std::numeric_limits<int64_t>::max()));
    // The library checks the range (1..64); the binding only guards the uint32 conversion.
    def.maxContactsPerGrain = uint32_t(to_int(maxContacts, "max_contacts", 0, UINT32_MAX));
    def.glContext = swGLContext(lookup(kGlContexts, to_text(glContext, "gl_context"), "gl_context"));
    // The address of a C function void* (*)(const char*), e.g. ctypes.cast(f, ctypes.c_void_p).value.
    if (!glGetProcAddress.is_none()) {
        const auto address =
            uint64_t(to_int(glGetProcAddress, "gl_get_proc_address", 0, std::numeric_limits<int64_t>::max()));
        def.glGetProcAddress = reinterpret_cast<swGLGetProcAddress>(static_cast<uintptr_t>(address));
    }
    def.params = swDefaultModelParams(def.particleRadius);  // the radius-scaled defaults
    apply_params(def.params, modelParams, "World()");
    auto world = std::make_shared<World>();
    check(swCreateWorld(&def, &world->id));
    return world;
}

void close_world(World& world) {
    WorldLock lock(world, false);
    if (world.closed) return;
    check(swDestroyWorld(world.id));
    world.closed = true;
}

swWorldInfo world_info(World& world) {
    swWorldInfo info{};
    info.structSize = sizeof(info);
    check(swWorld_GetInfo(world.id, &info));
    return info;
}

py::dict info_dict(World& world) {
    WorldLock lock(world);
    const swWorldInfo info = world_info(world);
    py::dict out;
    out["backend"] = std::string(info.backendName);
    out["renderer"] = std::string(info.renderer);
    out["model"] = name_of(kModels, info.model);
    out["particle_radius"] = info.particleRadius;
    out["h"] = info.h;
    out["grain_mass"] = info.grainMass;
    out["fluid_mass"] = info.fluidMass;
    out["grain_volume"] = info.grainVolume;
    out["domain_min"] = vec3_tuple(info.domainMin);
    out["domain_max"] = vec3_tuple(info.domainMax);
    out["gravity"] = vec3_tuple(info.gravity);
    out["max_particles"] = info.maxParticles;
    out["threads"] = info.threadCount;
    out["grid_cells"] = py::make_tuple(info.gridCells[0], info.gridCells[1], info.gridCells[2]);
    out["bytes_allocated"] = info.bytesAllocated;
    out["bytes_per_particle"] = info.bytesPerParticle;
    return out;
}

swModelParams world_params(World& world) {
    swModelParams params{};
    params.structSize = sizeof(params);
    check(swWorld_GetParams(world.id, &params));
    return params;
}

py::dict params_of(World& world) {
    WorldLock lock(world);
    py::dict out = params_dict(world_params(world));
    const swWorldInfo info = world_info(world);
    out["h"] = info.h;
    out["R"] = info.particleRadius;
    out["grain_mass"] = info.grainMass;
    out["fluid_mass"] = info.fluidMass;
    out["grain_volume"] = info.grainVolume;
    return out;
}

void set_params(World& world, const py::kwargs& values) {
    WorldLock lock(world);
    swModelParams params = world_params(world);
    apply_params(params, values, "set_params()");
    check(swWorld_SetParams(world.id, &params));  // validates all first: all or nothing
}

uint32_t add_box(World& world, swPhase phase, py::handle lo, py::handle hi, py::handle velocity,
                 py::handle wetness, const std::string& packing = "random") {
    swBoxDef def = swDefaultBoxDef();
    def.lo = to_vec3(lo, "lo");
    def.hi = to_vec3(hi, "hi");
    def.velocity = to_vec3(velocity, "velocity");
    def.wetness = to_float(wetness, "wetness");
    if (packing == "random") def.packing = SW_PACKING_RANDOM;
    else if (packing == "lattice") def.packing = SW_PACKING_LATTICE;
    else throw py::value_error("add_sand_box(): packing must be \"random\" or \"lattice\", not \"" + packing + "\"");
    WorldLock lock(world);
    uint32_t added = 0;
    check(phase == SW_PHASE_SAND ? swWorld_AddSandBox(world.id, &def, &added)
                                 : swWorld_AddWaterBox(world.id, &def, &added));
    return added;
}

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

FloatArray to_float_array(py::handle value, const char* name) {
    if (PyUnicode_Check(value.ptr())) throw py::type_error(std::string(name) + " must be an array of numbers");
    FloatArray array;
    try {
        array = FloatArray::ensure(value);
    } catch (const py::error_already_set&) {
        array = FloatArray();
    }
    if (!array) {
        PyErr_Clear();
        throw py::type_error(std::string(name) + " must be an array of numbers");
    }
    return array;
}

swPhase to_phase(py::handle value) {
    if (PyUnicode_Check(value.ptr())) {
        const std::string text = py::cast<std::string>(value);
        if (text == "fluid" || text == "water") return SW_PHASE_FLUID;
        if (text == "sand") return SW_PHASE_SAND;
        fail(SW_ERROR_INVALID_ARGUMENT, "unknown phase '" + text + "'; use sandwater.FLUID or sandwater.SAND");
    }
    return swPhase(to_int(value, "phase", INT32_MIN, INT32_MAX));  // the library checks the value
}

uint32_t add_particles(World& world, py::handle positions, py::handle velocities, py::handle phase,
                       py::handle wetness) {
    swParticlesDef def = swDefaultParticlesDef();
    def.phase = to_phase(phase);
    FloatArray pos = to_float_array(positions, "positions");
    if (pos.ndim() != 2 || pos.shape(1) != 3)
        fail(SW_ERROR_INVALID_ARGUMENT, "positions must have shape (N, 3)");
    const py::ssize_t n = pos.shape(0);
    if (n > py::ssize_t(UINT32_MAX)) fail(SW_ERROR_CAPACITY, "too many particles");
    def.count = uint32_t(n);
    def.positions = pos.data();
    FloatArray vel, wet;
    if (!velocities.is_none()) {
        vel = to_float_array(velocities, "velocities");
        if (vel.ndim() != 2 || vel.shape(0) != n || vel.shape(1) != 3)
            fail(SW_ERROR_INVALID_ARGUMENT, "velocities must have the shape of positions, (N, 3)");
        def.velocities = vel.data();
    }
    if (!wetness.is_none()) {
        wet = to_float_array(wetness, "wetness");
        if (wet.ndim() == 0) {  // one value for every particle
            const float value = *wet.data();
            wet = FloatArray(n);
            std::fill(wet.mutable_data(), wet.mutable_data() + n, value);
        }
        if (wet.ndim() != 1 || wet.shape(0) != n) fail(SW_ERROR_INVALID_ARGUMENT, "wetness must have shape (N,)");
        def.wetness = wet.data();
    }
    WorldLock lock(world);
    uint32_t added = 0;
    check(swWorld_AddParticles(world.id, &def, &added));
    return added;
}

void step(World& world, py::handle dt, py::handle substeps) {
    const float seconds = to_float(dt, "dt");
    uint32_t count = 0;  // automatic
    if (!substeps.is_none()) count = uint32_t(to_int(substeps, "substeps", 1, UINT32_MAX));
    WorldLock lock(world);
    swResult result;
    {
        py::gil_scoped_release release;
        result = swWorld_Step(world.id, seconds, count);
    }
    check(result);  // swGetLastError is per thread: this is still the thread that stepped
}

/// Maps one buffer, copies it into a new read-only array and unmaps. Vector buffers (stride 16,
/// the 4th float padding) come back as (N, 3).
template <typename T>
py::array read_buffer(World& world, swBufferType type, py::ssize_t components) {
    WorldLock lock(world);
    swBufferView view{};
    check(swWorld_MapBuffer(world.id, type, &view));
    struct Unmap {
        swWorldId id;
        swBufferType type;
        bool done = false;
        ~Unmap() {
            if (!done) swWorld_UnmapBuffer(id, type);
        }
    } unmap{world.id, type};
    const size_t elementBytes = sizeof(T) * size_t(components);
    if (view.count > 0 && (!view.data || view.stride < elementBytes))
        fail(SW_ERROR_INTERNAL, "swWorld_MapBuffer returned a malformed view");
    std::vector<py::ssize_t> shape{py::ssize_t(view.count)};
    if (components > 1) shape.push_back(components);
    py::array_t<T> array(shape);
    auto* out = reinterpret_cast<char*>(array.mutable_data());
    const auto* in = static_cast<const char*>(view.data);
    if (view.stride == elementBytes) {
        if (view.count > 0) std::memcpy(out, in, elementBytes * view.count);
    } else {
        for (uint32_t i = 0; i < view.count; ++i)
            std::memcpy(out + size_t(i) * elementBytes, in + size_t(i) * view.stride, elementBytes);
    }
    unmap.done = true;
    check(swWorld_UnmapBuffer(world.id, type));
    array.attr("setflags")("write"_a = false);
    return std::move(array);
}

py::dict stats_of(World& world) {
    WorldLock lock(world);
    swStats s{};
    s.structSize = sizeof(s);
    check(swWorld_GetStats(world.id, &s));
    py::dict out;
    out["particles"] = s.particleCount;
    out["fluid"] = s.fluidCount;
    out["sand"] = s.sandCount;
    out["dry"] = s.dryCount;
    out["wet"] = s.wetCount;
    out["overwet"] = s.overwetCount;
    out["water_total"] = s.waterTotal;
    out["water_in_sand"] = s.waterInSand;
    out["water_emitted"] = s.waterEmitted;
    out["water_added"] = s.waterAdded;
    out["time"] = s.time;
    out["substeps"] = s.substepsTotal;
    out["last_substeps"] = s.lastSubsteps;
    out["substep_dt"] = s.substepDt;
    out["max_speed"] = s.maxSpeed;
    out["flags"] = s.flags;
    py::list flagNames;
    for (uint32_t bit = 0; bit < 31; ++bit) {
        const uint32_t mask = 1u << bit;
        if (!(s.flags & mask)) continue;
        const char* name = name_of(kFlags, int(mask));
        flagNames.append(std::strcmp(name, "unknown") ? std::string(name) : "flag_" + std::to_string(bit));
    }
    out["flag_names"] = flagNames;
    out["step_ms"] = s.lastStepMs;
    py::dict passMs;
    for (uint32_t pass = 0; pass < SW_PASS_COUNT; ++pass) passMs[swPassName(pass)] = s.passMs[pass];
    out["pass_ms"] = passMs;
    out["backend"] = name_of(kBackends, s.backend);
    out["renderer"] = std::string(s.renderer);
    return out;
}

py::dict gl_buffer(World& world, py::handle name) {
    const auto type = swBufferType(lookup(kBuffers, to_text(name, "name"), "buffer"));
    WorldLock lock(world);
    swGLBufferView view{};
    check(swWorld_GetGLBuffer(world.id, type, &view));
    return py::dict("name"_a = view.name, "offset"_a = view.offset, "count"_a = view.count, "stride"_a = view.stride);
}

uint32_t particle_count(World& world) {
    WorldLock lock(world);
    swStats s{};
    s.structSize = sizeof(s);
    check(swWorld_GetStats(world.id, &s));
    return s.particleCount;
}

std::string world_repr(World& world) {
    if (world.closed) return "<sandwater.World (closed)>";
    const py::dict info = info_dict(world);
    return "<sandwater.World backend=" + py::cast<std::string>(info["backend"]) +
           " particles=" + std::to_string(particle_count(world)) + ">";
}

// ------------------------------------------------------------------ emitters

struct Emitter {
    WorldPtr world;  // keeps the world alive as long as the emitter object
    swEmitterId id{};
};

std::pair<swFaucetDef, uint64_t> emitter_state(Emitter& e) {
    swFaucetDef def{};
    def.structSize = sizeof(def);
    uint64_t emitted = 0;
    check(swEmitter_GetDef(e.id, &def, &emitted));
    return {def, emitted};
}

Emitter add_faucet(const WorldPtr& world, py::handle position, py::handle direction, py::handle speed,
                   py::handle radius, py::handle rate, py::handle enabled) {
    swFaucetDef def = swDefaultFaucetDef();
    def.position = to_vec3(position, "position");
    def.direction = to_vec3(direction, "direction");
    def.speed = to_float(speed, "speed");
    def.radius = to_float(radius, "radius");
    def.rate = to_float(rate, "rate");
    def.enabled = to_bool(enabled) ? 1 : 0;
    WorldLock lock(*world);
    Emitter e{world, {}};
    check(swWorld_CreateFaucet(world->id, &def, &e.id));
    return e;
}

// Emitter and collider calls take the world's lock but leave a closed world's stale ids to the
// library to refuse (SW_ERROR_STALE_ID): that is part of the contract under test.

// ------------------------------------------------------------------ snapshots

std::string to_path(py::handle path, const char* name) {
    py::object fspath = py::module_::import("os").attr("fspath");
    py::object p;
    try {
        p = fspath(path);
    } catch (py::error_already_set&) {
        throw py::type_error(std::string(name) + " must be a str or os.PathLike, not " +
                             std::string(py::str(py::type::handle_of(path).attr("__name__"))));
    }
    if (!PyUnicode_Check(p.ptr()))
        throw py::type_error(std::string(name) + " must be a str path (bytes paths are not supported)");
    return p.cast<std::string>();
}

swLoadDef load_def(py::handle backend, py::handle threads) {
    swLoadDef def = swDefaultLoadDef();
    if (!backend.is_none()) def.backend = swBackend(lookup(kBackends, to_text(backend, "backend"), "backend"));
    if (!threads.is_none()) def.threadCount = uint32_t(to_int(threads, "threads", 0, UINT32_MAX));
    return def;
}

void save_world(World& world, py::handle path) {
    const std::string p = to_path(path, "path");
    WorldLock lock(world);
    check(swWorld_Save(world.id, p.c_str()));
}

py::bytes world_bytes(World& world) {
    WorldLock lock(world);
    uint64_t size = 0;
    check(swWorld_SaveToMemory(world.id, nullptr, 0, &size));
    std::string bytes(size_t(size), '\0');
    check(swWorld_SaveToMemory(world.id, bytes.data(), bytes.size(), &size));
    return py::bytes(bytes);
}

WorldPtr load_world(py::handle path, py::handle backend, py::handle threads) {
    const std::string p = to_path(path, "path");
    const swLoadDef def = load_def(backend, threads);
    auto world = std::make_shared<World>();
    check(swLoadWorld(&def, p.c_str(), &world->id));
    return world;
}

WorldPtr world_from_bytes(py::handle data, py::handle backend, py::handle threads) {
    if (!PyObject_CheckBuffer(data.ptr()) || PyUnicode_Check(data.ptr()))
        throw py::type_error("data must be bytes (World.to_bytes()), not " +
                             std::string(py::str(py::type::handle_of(data).attr("__name__"))));
    py::buffer_info buffer = py::reinterpret_borrow<py::buffer>(data).request();
    if (buffer.ndim > 1 && !(buffer.strides.back() == buffer.itemsize))
        throw py::type_error("data must be a contiguous buffer");
    const swLoadDef def = load_def(backend, threads);
    auto world = std::make_shared<World>();
    check(swLoadWorldFromMemory(&def, buffer.ptr, uint64_t(buffer.size * buffer.itemsize), &world->id));
    return world;
}

// ------------------------------------------------------------------ colliders

struct Collider {
    WorldPtr world;
    swColliderId id{};
};

swColliderDef collider_state(Collider& c) {
    swColliderDef def{};
    def.structSize = sizeof(def);
    check(swCollider_GetDef(c.id, &def));
    return def;
}

swQuat rotation_from(py::handle rotation, py::handle normal, bool isPlane) {
    if (!normal.is_none()) {
        if (!isPlane) fail(SW_ERROR_INVALID_ARGUMENT, "normal applies to a plane only; use rotation");
        if (!rotation.is_none()) fail(SW_ERROR_INVALID_ARGUMENT, "give a plane's normal or its rotation, not both");
        return quat_from_normal(to_vec3(normal, "normal"));
    }
    if (rotation.is_none()) return swQuat{0.0f, 0.0f, 0.0f, 1.0f};
    return to_quat(rotation, "rotation");
}

Collider add_collider(const WorldPtr& world, py::handle shapeName, py::handle position, py::handle rotation,
                      py::handle halfExtents, py::handle radius, py::handle halfHeight, py::handle normal,
                      py::handle kinematic, py::handle velocity, py::handle angularVelocity) {
    swColliderDef def = swDefaultColliderDef();
    def.shape = swShape(lookup(kShapes, to_text(shapeName, "shape"), "shape"));
    const std::string shape = name_of(kShapes, def.shape);
    // Each shape takes exactly its own sizes: a missing or misplaced one is a mistake worth reporting.
    const bool wants[3] = {def.shape == SW_SHAPE_BOX, def.shape == SW_SHAPE_SPHERE || def.shape == SW_SHAPE_CAPSULE,
                           def.shape == SW_SHAPE_CAPSULE};
    const char* names[3] = {"half_extents", "radius", "half_height"};
    const py::handle given[3] = {halfExtents, radius, halfHeight};
    for (int i = 0; i < 3; ++i) {
        if (wants[i] && given[i].is_none()) fail(SW_ERROR_INVALID_ARGUMENT, "a " + shape + " collider needs " + names[i]);
        if (!wants[i] && !given[i].is_none())
            fail(SW_ERROR_INVALID_ARGUMENT, std::string(names[i]) + " does not apply to a " + shape + " collider");
    }
    def.position = to_vec3(position, "position");
    def.rotation = rotation_from(rotation, normal, def.shape == SW_SHAPE_PLANE);
    if (wants[0]) def.halfExtents = to_vec3(halfExtents, "half_extents");
    if (wants[1]) def.radius = to_float(radius, "radius");
    if (wants[2]) def.halfHeight = to_float(halfHeight, "half_height");
    def.kinematic = to_bool(kinematic) ? 1 : 0;
    def.linearVelocity = to_vec3(velocity, "velocity");
    def.angularVelocity = to_vec3(angularVelocity, "angular_velocity");
    WorldLock lock(*world);
    Collider c{world, {}};
    check(swWorld_CreateCollider(world->id, &def, &c.id));
    return c;
}

// The world's live faucets (Emitter, swWorld_GetEmitters) or colliders, in slot order; a loaded
// world's are the saved world's.
template <class Object, class Id>
py::list live_objects(const WorldPtr& world, swResult (*list)(swWorldId, Id*, uint32_t, uint32_t*)) {
    WorldLock lock(*world);
    uint32_t count = 0;
    check(list(world->id, nullptr, 0, &count));
    std::vector<Id> ids(count);
    check(list(world->id, ids.data(), count, &count));
    py::list out;
    for (uint32_t k = 0; k < count && k < ids.size(); ++k) out.append(py::cast(Object{world, ids[k]}));
    return out;
}

py::list world_faucets(const WorldPtr& world) { return live_objects<Emitter>(world, swWorld_GetEmitters); }
py::list world_colliders(const WorldPtr& world) { return live_objects<Collider>(world, swWorld_GetColliders); }

// ------------------------------------------------------------------ rendering

const Named kLayers[] = {{"sand", SW_RENDER_SAND},           {"water", SW_RENDER_WATER},
                         {"ground", SW_RENDER_GROUND},       {"colliders", SW_RENDER_COLLIDERS},
                         {"ssao", SW_RENDER_SSAO},           {"all", SW_RENDER_ALL}};

/// layers= as an int (swRenderLayer bits, checked by the library) or an iterable of layer names.
uint32_t to_layers(py::handle value) {
    if (PyLong_Check(value.ptr())) return uint32_t(to_int(value, "layers", 0, UINT32_MAX));
    if (PyUnicode_Check(value.ptr()) || !PyIter_Check(py::iter(value).ptr()))
        throw py::type_error("layers must be an int or an iterable of names (sand, water, ground, colliders, ssao)");
    uint32_t bits = 0;
    for (py::handle name : value) bits |= uint32_t(lookup(kLayers, to_text(name, "layers"), "layer"));
    return bits;
}

swCamera to_camera(py::handle value) {
    if (!PyDict_Check(value.ptr()))
        throw py::type_error("camera must be None (frame the domain) or a dict with eye, target, up=(0, 1, 0), fov=40");
    const py::dict camera = py::reinterpret_borrow<py::dict>(value);
    for (auto item : camera) {
        const std::string key = py::cast<std::string>(py::str(item.first));
        if (key != "eye" && key != "target" && key != "up" && key != "fov")
            throw py::type_error("camera got an unknown key '" + key + "'; keys are eye, target, up, fov");
    }
    if (!camera.contains("eye") || !camera.contains("target"))
        fail(SW_ERROR_INVALID_ARGUMENT, "camera needs 'eye' and 'target'");
    swCamera c;
    c.eye = to_vec3(camera["eye"], "camera eye");
    c.target = to_vec3(camera["target"], "camera target");
    c.up = camera.contains("up") ? to_vec3(camera["up"], "camera up") : swVec3{0.0f, 1.0f, 0.0f};
    c.fovYDegrees = camera.contains("fov") ? to_float(camera["fov"], "camera fov") : 40.0f;
    return c;
}

py::dict camera_dict(const swCamera& c) {
    return py::dict("eye"_a = vec3_tuple(c.eye), "target"_a = vec3_tuple(c.target), "up"_a = vec3_tuple(c.up),
                    "fov"_a = c.fovYDegrees);
}

const Named kDepthConventions[] = {{"minus_one_to_one", SW_DEPTH_NEGATIVE_ONE_TO_ONE},
                                   {"zero_to_one", SW_DEPTH_ZERO_TO_ONE},
                                   {"reversed_z", SW_DEPTH_REVERSED_Z}};

/// A 4x4 matrix given as 4 rows of 4 numbers (as numpy prints it: m[row][column]), stored
/// column-major as the C API wants it.
void to_matrix(py::handle value, const char* name, float out[16]) {
    const std::string what = std::string(name) + " (4 rows of 4 numbers)";
    if (PyUnicode_Check(value.ptr()) || !PySequence_Check(value.ptr()))
        throw py::type_error(what + " must be a 4x4 sequence, not " +
                             std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    py::sequence rows = py::reinterpret_borrow<py::sequence>(value);
    if (rows.size() != 4) fail(SW_ERROR_INVALID_ARGUMENT, what + " has " + std::to_string(rows.size()) + " rows");
    for (size_t r = 0; r < 4; ++r) {
        const std::vector<float> row = to_floats(rows[r], name, 4);
        for (size_t c = 0; c < 4; ++c) out[r + 4 * c] = row[c];
    }
}

py::array render(const WorldPtr& world, py::handle camera, py::handle width, py::handle height,
                 const py::kwargs& options) {
    swRenderDef def = swDefaultRenderDef();
    if (!camera.is_none()) {
        def.autoCamera = 0;
        def.camera = to_camera(camera);
    }
    for (auto item : options) {
        const std::string key = py::cast<std::string>(py::str(item.first));
        if (key == "light") {
            def.lightDirection = to_vec3(item.second, "light");
        } else if (key == "background") {
            const py::ssize_t n = PySequence_Check(item.second.ptr()) ? py::len(item.second) : 0;
            const std::vector<float> c = to_floats(item.second, "background", n == 3 ? 3 : 4);
            for (size_t k = 0; k < c.size(); ++k) def.background[k] = c[k];
            if (c.size() == 3) def.background[3] = 1.0f;
        } else if (key == "layers") {
            def.layers = to_layers(item.second);
        } else if (key == "view") {
            to_matrix(item.second, "view", def.view);
            def.engineCamera = 1;
        } else if (key == "projection") {
            to_matrix(item.second, "projection", def.projection);
            def.engineCamera = 1;
        } else if (key == "depth") {
            def.depthConvention = swDepthConvention(lookup(kDepthConventions, to_text(item.second, "depth"), "depth"));
        } else {
            throw py::type_error("render() got an unknown option '" + key +
                                 "'; options are light, background, layers, view, projection, depth");
        }
    }
    if (def.engineCamera && !(options.contains("view") && options.contains("projection")))
        fail(SW_ERROR_INVALID_ARGUMENT, "render(): an engine's camera needs both view and projection");
    if (def.engineCamera && !camera.is_none())
        fail(SW_ERROR_INVALID_ARGUMENT, "render(): give camera or view and projection, not both");
    if (!def.engineCamera && options.contains("depth"))
        fail(SW_ERROR_INVALID_ARGUMENT, "render(): depth is the convention of a projection: give view and projection");
    const uint32_t w = uint32_t(to_int(width, "width", 0, UINT32_MAX));
    const uint32_t h = uint32_t(to_int(height, "height", 0, UINT32_MAX));
    // A size the library refuses gets its message without allocating first.
    const bool sized = w >= 1 && h >= 1 && w <= 8192 && h <= 8192;
    py::array_t<uint8_t> image(std::vector<py::ssize_t>{sized ? py::ssize_t(h) : 0, sized ? py::ssize_t(w) : 0, 4});
    uint8_t scratch[4];
    WorldLock lock(*world);
    swResult result;
    {
        py::gil_scoped_release release;
        result = swWorld_RenderImage(world->id, &def, w, h, sized ? image.mutable_data() : scratch);
    }
    check(result);
    return std::move(image);
}

py::dict auto_camera(const WorldPtr& world, py::handle width, py::handle height) {
    const float w = float(to_int(width, "width", 1, 8192)), h = float(to_int(height, "height", 1, 8192));
    WorldLock lock(*world);
    swCamera c{};
    check(swWorld_GetAutoCamera(world->id, w / h, &c));
    return camera_dict(c);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
    m.doc() = "sandwater's native core: real-time sand-water simulation over the C API";

    // The library must speak the header's major.minor: anything else means a mismatched install.
    const uint32_t libraryVersion = swGetVersion();
    if (libraryVersion / 100 != SW_VERSION / 100)
        throw py::import_error("sandwater: the loaded library is version " + std::string(swGetVersionString()) +
                               " but the module was built for " + std::to_string(SW_VERSION_MAJOR) + "." +
                               std::to_string(SW_VERSION_MINOR));

    py::dict errorDict;
    errorDict["code"] = py::none();
    errorDict["result"] = py::none();
    g_error_type = PyErr_NewExceptionWithDoc(
        "sandwater.Error",
        "A call that sandwater refused. A ValueError; .code is the C API's result name (e.g. "
        "'SW_ERROR_INVALID_BOX'), .result its number, and the message is the library's.",
        PyExc_ValueError, errorDict.ptr());
    if (!g_error_type) throw py::error_already_set();
    m.add_object("Error", py::handle(g_error_type));  // the module keeps a reference, as does the global

    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const LibraryError& e) {
            py::object error = py::reinterpret_borrow<py::object>(g_error_type)(e.message);
            error.attr("code") = swResultName(e.code);
            error.attr("result") = int(e.code);
            PyErr_SetObject(g_error_type, error.ptr());
        }
    });

    m.attr("version") = swGetVersionString();
    m.attr("version_info") = py::make_tuple(libraryVersion / 10000, libraryVersion / 100 % 100, libraryVersion % 100);
    m.attr("FLUID") = int(SW_PHASE_FLUID);
    m.attr("SAND") = int(SW_PHASE_SAND);
    m.attr("FLAG_PARTICLE_CAPACITY") = int(SW_FLAG_PARTICLE_CAPACITY);
    m.attr("FLAG_EMITTER_SATURATED") = int(SW_FLAG_EMITTER_SATURATED);
    m.attr("FLAG_SPEED_CLAMPED") = int(SW_FLAG_SPEED_CLAMPED);
    m.attr("FLAG_CONTACT_CAPACITY") = int(SW_FLAG_CONTACT_CAPACITY);
    m.attr("FLAG_CROWDED_CELL") = int(SW_FLAG_CROWDED_CELL);
    m.attr("FLAG_NON_FINITE") = int(SW_FLAG_NON_FINITE);
    py::list passNames;
    for (uint32_t pass = 0; pass < SW_PASS_COUNT; ++pass) passNames.append(swPassName(pass));
    m.attr("PASSES") = py::tuple(passNames);

    m.def(
        "param_info",
        []() {
            py::dict out;
            for (const swParamInfo& info : param_table())
                out[info.name] = py::dict("unit"_a = info.unit, "description"_a = info.description,
                                          "min"_a = info.minValue, "max"_a = info.maxValue);
            return out;
        },
        "Every model parameter by name: {name: {'unit', 'description', 'min', 'max'}}.");
    m.def(
        "default_params",
        [](py::handle particleRadius) {
            return params_dict(swDefaultModelParams(to_float(particleRadius, "particle_radius")));
        },
        "particle_radius"_a = 0.01, "The default model parameters for a world of this particle radius.");

    m.def(
        "_world_is_valid",
        [](const std::pair<uint32_t, uint32_t>& handle) {
            return swWorld_IsValid(swWorldId{handle.first, handle.second}) != 0;
        },
        "handle"_a);

    py::class_<World, WorldPtr>(m, "World", "A simulation world: sand grains (DEM) and water (SPH).")
        .def(py::init(&make_world), "backend"_a = "auto", "particle_radius"_a = 0.01,
             "domain_min"_a = py::make_tuple(0.0, 0.0, 0.0), "domain_max"_a = py::make_tuple(1.0, 1.0, 1.0),
             "gravity"_a = py::make_tuple(0.0, -9.81, 0.0), "max_particles"_a = 200000, "threads"_a = py::none(),
             "seed"_a = 0, "model"_a = py::none(), "max_contacts"_a = 16, "gl_context"_a = "own",
             "gl_get_proc_address"_a = py::none())
        .def("close", &close_world, "Destroys the world now; later calls on it raise sandwater.Error.")
        .def_property_readonly("closed", [](World& w) { return w.closed; })
        // For tests of the object's lifetime: the C handle, and whether the library still knows it.
        .def_property_readonly("_handle", [](World& w) { return py::make_tuple(w.id.index1, w.id.generation); })
        .def("__enter__", [](const WorldPtr& w) { return w; })
        .def("__exit__", [](World& w, py::args) { close_world(w); })
        .def("__repr__", &world_repr)
        .def_property_readonly("info", &info_dict)
        .def_property_readonly("params", &params_of)
        .def("set_params", &set_params)
        .def_property_readonly("particle_count", &particle_count)
        .def(
            "add_sand_box",
            [](World& w, py::handle lo, py::handle hi, py::handle wetness, py::handle velocity,
               const std::string& packing) { return add_box(w, SW_PHASE_SAND, lo, hi, velocity, wetness, packing); },
            "lo"_a, "hi"_a, "wetness"_a = 0.0, "velocity"_a = py::make_tuple(0.0, 0.0, 0.0), "packing"_a = "random")
        .def(
            "add_water_box",
            [](World& w, py::handle lo, py::handle hi, py::handle velocity) {
                return add_box(w, SW_PHASE_FLUID, lo, hi, velocity, py::float_(0.0));
            },
            "lo"_a, "hi"_a, "velocity"_a = py::make_tuple(0.0, 0.0, 0.0))
        .def("add_particles", &add_particles, "positions"_a, "velocities"_a = py::none(),
             "phase"_a = int(SW_PHASE_SAND), "wetness"_a = py::none())
        .def("add_faucet", &add_faucet, "position"_a, "direction"_a, "speed"_a, "radius"_a, "rate"_a,
             "enabled"_a = true)
        .def("add_collider", &add_collider, "shape"_a, "position"_a = py::make_tuple(0.0, 0.0, 0.0),
             "rotation"_a = py::none(), "half_extents"_a = py::none(), "radius"_a = py::none(),
             "half_height"_a = py::none(), "normal"_a = py::none(), "kinematic"_a = false,
             "velocity"_a = py::make_tuple(0.0, 0.0, 0.0), "angular_velocity"_a = py::make_tuple(0.0, 0.0, 0.0))
        .def("step", &step, "dt"_a, "substeps"_a = py::none())
        .def("save", &save_world, "path"_a,
             "Writes the whole world to a snapshot file (replaced whole); World.load continues it bit for bit.")
        .def("to_bytes", &world_bytes, "The whole world as a snapshot (bytes); World.from_bytes loads it.")
        .def_static("load", &load_world, "path"_a, "backend"_a = py::none(), "threads"_a = py::none(),
                    "A new world from a snapshot file. backend (cpu, gl, auto) and threads default to the saved "
                    "world's; a damaged, truncated or foreign file raises sandwater.Error.")
        .def_static("from_bytes", &world_from_bytes, "data"_a, "backend"_a = py::none(), "threads"_a = py::none(),
                    "A new world from a snapshot's bytes (World.to_bytes).")
        .def_property_readonly("faucets", &world_faucets, "The live faucets, in the order they were made.")
        .def_property_readonly("colliders", &world_colliders, "The live colliders, in the order they were made.")
        .def("stats", &stats_of)
        .def("gl_buffer", &gl_buffer, "name"_a,
             "The GL buffer holding a particle array (gl backend): {'name', 'offset', 'count', 'stride'}.")
        .def("clear_flags",
             [](World& w) {
                 WorldLock lock(w);
                 check(swWorld_ClearFlags(w.id));
             })
        .def_property_readonly("positions", [](World& w) { return read_buffer<float>(w, SW_BUFFER_POSITIONS, 3); })
        .def_property_readonly("velocities", [](World& w) { return read_buffer<float>(w, SW_BUFFER_VELOCITIES, 3); })
        .def_property_readonly("angular_velocities",
                               [](World& w) { return read_buffer<float>(w, SW_BUFFER_ANGULAR_VELOCITIES, 3); })
        .def_property_readonly("wetness", [](World& w) { return read_buffer<float>(w, SW_BUFFER_WETNESS, 1); })
        .def_property_readonly("radius", [](World& w) { return read_buffer<float>(w, SW_BUFFER_RADIUS, 1); })
        .def_property_readonly("phase", [](World& w) { return read_buffer<uint8_t>(w, SW_BUFFER_PHASE, 1); })
        .def_property_readonly("ids", [](World& w) { return read_buffer<uint32_t>(w, SW_BUFFER_IDS, 1); });

    py::class_<Emitter>(m, "Emitter", "A faucet pouring water; made by World.add_faucet.")
        .def_property_readonly("world", [](Emitter& e) { return e.world; })
        .def_property_readonly("valid",
                               [](Emitter& e) {
                                   WorldLock lock(*e.world, false);
                                   return swEmitter_IsValid(e.id) != 0;
                               })
        .def("enable",
             [](Emitter& e) {
                 WorldLock lock(*e.world, false);
                 check(swEmitter_SetEnabled(e.id, 1));
             })
        .def("disable",
             [](Emitter& e) {
                 WorldLock lock(*e.world, false);
                 check(swEmitter_SetEnabled(e.id, 0));
             })
        .def_property(
            "enabled",
            [](Emitter& e) {
                WorldLock lock(*e.world, false);
                return emitter_state(e).first.enabled != 0;
            },
            [](Emitter& e, py::handle on) {
                WorldLock lock(*e.world, false);
                check(swEmitter_SetEnabled(e.id, to_bool(on) ? 1 : 0));
            })
        .def(
            "move",
            [](Emitter& e, py::handle position, py::handle direction) {
                const swVec3 p = to_vec3(position, "position");
                const bool keep = direction.is_none();
                const swVec3 d = keep ? swVec3{} : to_vec3(direction, "direction");
                WorldLock lock(*e.world, false);
                check(swEmitter_SetPose(e.id, p, keep ? emitter_state(e).first.direction : d));
            },
            "position"_a, "direction"_a = py::none())
        .def(
            "set_rate",
            [](Emitter& e, py::handle speed, py::handle rate) {
                const float s = to_float(speed, "speed"), r = to_float(rate, "rate");
                WorldLock lock(*e.world, false);
                check(swEmitter_SetRate(e.id, s, r));
            },
            "speed"_a, "rate"_a)
        .def_property_readonly("emitted",
                               [](Emitter& e) {
                                   WorldLock lock(*e.world, false);
                                   return emitter_state(e).second;
                               })
        .def_property_readonly("position",
                               [](Emitter& e) {
                                   WorldLock lock(*e.world, false);
                                   return vec3_tuple(emitter_state(e).first.position);
                               })
        .def_property_readonly("direction",
                               [](Emitter& e) {
                                   WorldLock lock(*e.world, false);
                                   return vec3_tuple(emitter_state(e).first.direction);
                               })
        .def_property_readonly("speed",
                               [](Emitter& e) {
                                   WorldLock lock(*e.world, false);
                                   return emitter_state(e).first.speed;
                               })
        .def_property_readonly("radius",
                               [](Emitter& e) {
                                   WorldLock lock(*e.world, false);
                                   return emitter_state(e).first.radius;
                               })
        .def_property_readonly("rate",
                               [](Emitter& e) {
                                   WorldLock lock(*e.world, false);
                                   return emitter_state(e).first.rate;
                               })
        .def("destroy",
             [](Emitter& e) {
                 WorldLock lock(*e.world, false);
                 check(swDestroyEmitter(e.id));
             })
        .def("__repr__", [](Emitter& e) {
            WorldLock lock(*e.world, false);
            if (!swEmitter_IsValid(e.id)) return std::string("<sandwater.Emitter (destroyed)>");
            const auto state = emitter_state(e);
            return "<sandwater.Emitter faucet rate=" + std::to_string(state.first.rate) +
                   " emitted=" + std::to_string(state.second) + (state.first.enabled ? "" : " disabled") + ">";
        });

    py::class_<Collider>(m, "Collider", "A solid obstacle, static or kinematic; made by World.add_collider.")
        .def_property_readonly("world", [](Collider& c) { return c.world; })
        .def_property_readonly("valid",
                               [](Collider& c) {
                                   WorldLock lock(*c.world, false);
                                   return swCollider_IsValid(c.id) != 0;
                               })
        .def_property_readonly("shape",
                               [](Collider& c) {
                                   WorldLock lock(*c.world, false);
                                   return std::string(name_of(kShapes, collider_state(c).shape));
                               })
        .def_property_readonly("kinematic",
                               [](Collider& c) {
                                   WorldLock lock(*c.world, false);
                                   return collider_state(c).kinematic != 0;
                               })
        .def_property_readonly("position",
                               [](Collider& c) {
                                   WorldLock lock(*c.world, false);
                                   return vec3_tuple(collider_state(c).position);
                               })
        .def_property_readonly("rotation",
                               [](Collider& c) {
                                   WorldLock lock(*c.world, false);
                                   return quat_tuple(collider_state(c).rotation);
                               })
        .def_property_readonly("normal",
                               [](Collider& c) {
                                   WorldLock lock(*c.world, false);
                                   return vec3_tuple(rotate_y_axis(collider_state(c).rotation));
                               })
        .def_property_readonly("velocity",
                               [](Collider& c) {
                                   WorldLock lock(*c.world, false);
                                   return vec3_tuple(collider_state(c).linearVelocity);
                               })
        .def_property_readonly("angular_velocity",
                               [](Collider& c) {
                                   WorldLock lock(*c.world, false);
                                   return vec3_tuple(collider_state(c).angularVelocity);
                               })
        .def_property_readonly("force",
                               [](Collider& c) {
                                   WorldLock lock(*c.world, false);
                                   swVec3 f{};
                                   check(swCollider_GetForce(c.id, &f, nullptr));
                                   return vec3_tuple(f);
                               },
                               "The force on the collider by the particles, N, averaged over the last step.")
        .def_property_readonly("torque",
                               [](Collider& c) {
                                   WorldLock lock(*c.world, false);
                                   swVec3 f{}, t{};
                                   check(swCollider_GetForce(c.id, &f, &t));
                                   return vec3_tuple(t);
                               },
                               "The torque on the collider by the particles about its position, N m, averaged "
                               "over the last step.")
        .def(
            "force_and_torque",
            [](Collider& c) {
                WorldLock lock(*c.world, false);
                swVec3 f{}, t{};
                check(swCollider_GetForce(c.id, &f, &t));
                return py::make_tuple(vec3_tuple(f), vec3_tuple(t));
            },
            "(force, torque): both of the last step, read together.")
        .def(
            "set_transform",
            [](Collider& c, py::handle position, py::handle rotation, py::handle normal) {
                const swVec3 p = to_vec3(position, "position");
                WorldLock lock(*c.world, false);
                const swColliderDef state = collider_state(c);
                const bool keep = rotation.is_none() && normal.is_none();
                const swQuat q = keep ? state.rotation : rotation_from(rotation, normal, state.shape == SW_SHAPE_PLANE);
                check(swCollider_SetTransform(c.id, p, q));
            },
            "position"_a, "rotation"_a = py::none(), "normal"_a = py::none())
        .def(
            "set_velocity",
            [](Collider& c, py::handle velocity, py::handle angularVelocity) {
                const swVec3 v = to_vec3(velocity, "velocity");
                const swVec3 w = to_vec3(angularVelocity, "angular_velocity");
                WorldLock lock(*c.world, false);
                check(swCollider_SetVelocity(c.id, v, w));
            },
            "velocity"_a, "angular_velocity"_a = py::make_tuple(0.0, 0.0, 0.0))
        .def("destroy",
             [](Collider& c) {
                 WorldLock lock(*c.world, false);
                 check(swDestroyCollider(c.id));
             })
        .def("__repr__", [](Collider& c) {
            WorldLock lock(*c.world, false);
            if (!swCollider_IsValid(c.id)) return std::string("<sandwater.Collider (destroyed)>");
            const swColliderDef def = collider_state(c);
            return std::string("<sandwater.Collider ") + name_of(kShapes, def.shape) +
                   (def.kinematic ? " kinematic" : " static") + ">";
        });

    m.def("render", &render, "world"_a, "camera"_a = py::none(), "width"_a = 640, "height"_a = 360,
          "A picture of the world: an (height, width, 4) uint8 sRGB-encoded RGBA array, top row first.");
    m.def("auto_camera", &auto_camera, "world"_a, "width"_a = 640, "height"_a = 360,
          "The camera render() uses when camera is None: {'eye', 'target', 'up', 'fov'}.");
}
