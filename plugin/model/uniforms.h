// The substep's constants as the model sees them: one declaration (the X-macros below) that gives
// the C++ struct the cpu passes read, the bytes the gl backend uploads, and the shaders' uniform
// block (glslPrelude() writes it from the same list), so that a field cannot be in a different
// place on the two sides. The model parameters are copied by name from swModelParams, and the
// build fails if swModelParams gains or loses a field that this list does not.
#pragma once

#include <sandwater/sandwater.h>

#include <cstddef>
#include <string>

#include "model/constants.h"
#include "model/shim.h"

namespace sw::model {

// swModelParams' fields, every one (a parameter the model does not use still travels).
#define SW_MODEL_PARAM_FIELDS(X)                                                                        \
    X(k_s) X(k_d) X(k_t) X(v_t_reg) X(k_bridge) X(grain_density) X(k_r) X(k_p) X(w_threshold) X(w_max) \
    X(w_f) X(w_fluid) X(mu) X(rho0) X(k) X(p_g) X(tension) X(max_speed) X(cfl) X(k_st) X(mu_s) X(mu_r) \
    X(k_c) X(w_c) X(d_rupture) X(lubrication)

// The block: 16-byte vectors first, then 4-byte scalars, so that C++'s layout is std140's.
#define SW_MODEL_UNIFORM_FIELDS(X, P)                                                                    \
    X(vec4, gravity)                                                                                     \
    X(vec4, domainMin)                                                                                   \
    X(vec4, domainMax)                                                                                   \
    X(uvec4, gridDims) /* x, y, z cells; w: the particle count (gl) */                                   \
    SW_MODEL_PARAM_FIELDS(P)                                                                             \
    X(float, R)           /* base grain radius, m */                                                     \
    X(float, h)           /* SPH support radius, m */                                                    \
    X(float, h2)                                                                                         \
    X(float, dt)          /* substep, s */                                                               \
    X(float, cellSize)    /* grid cell and neighbour reach: max(h, 2R + d_rupture) */                    \
    X(float, grainMass)                                                                                  \
    X(float, fluidMass)                                                                                  \
    X(float, grainVolume)                                                                                \
    X(float, fluidRadius)                                                                                \
    X(float, poly6Coef)   /* 315 / (64 pi h^9) */                                                        \
    X(float, spikyGradCoef) /* -45 / (pi h^6) */                                                         \
    X(float, viscLapCoef) /* 45 / (pi h^6) */                                                            \
    X(uint, model)        /* swModel: PAPER or STATIC */                                                 \
    X(uint, colliderCount)                                                                               \
    X(uint, maxContacts)  /* contact slots per grain (static model), else 0 */                           \
    X(uint, pad0) X(uint, pad1) X(uint, pad2)

#define SW_MODEL_DECLARE_FIELD(type, name) type name;
#define SW_MODEL_DECLARE_PARAM(name) float name;
struct Uniforms {
    SW_MODEL_UNIFORM_FIELDS(SW_MODEL_DECLARE_FIELD, SW_MODEL_DECLARE_PARAM)
};
#undef SW_MODEL_DECLARE_FIELD
#undef SW_MODEL_DECLARE_PARAM

#define SW_MODEL_COUNT_PARAM(name) +1
static_assert(sizeof(uint32_t) + (0 SW_MODEL_PARAM_FIELDS(SW_MODEL_COUNT_PARAM)) * sizeof(float) == sizeof(swModelParams),
              "SW_MODEL_PARAM_FIELDS names every field of swModelParams");
#undef SW_MODEL_COUNT_PARAM
static_assert(sizeof(Uniforms) % 16 == 0, "std140: the block is a whole number of vec4s");
static_assert(offsetof(Uniforms, gridDims) == 48 && offsetof(Uniforms, k_s) == 64,
              "std140: four vec4s, then the scalars packed");

/// Copies the model parameters into the block, field by field by name.
inline void copyParams(Uniforms& u, const swModelParams& p) {
#define SW_MODEL_COPY_PARAM(name) u.name = p.name;
    SW_MODEL_PARAM_FIELDS(SW_MODEL_COPY_PARAM)
#undef SW_MODEL_COPY_PARAM
}

/// What every simulation shader starts with after its #version line, written from the C++
/// declarations: the values of sandwater.h that the model uses (phases, models, shapes, flags) as
/// #defines, the GLSL side of the shim (SW_OUT, SW_INOUT, xyz), and the uniform block `C`.
inline std::string glslPrelude(unsigned uniformBinding) {
    std::string s = "// Written by sw::model::glslPrelude() from sandwater.h and plugin/model/uniforms.h.\n";
    auto define = [&](const char* name, unsigned value) {
        s += "#define " + std::string(name) + " " + std::to_string(value) + "u\n";
    };
#define SW_MODEL_DEFINE(name) define(#name, unsigned(name));
    SW_MODEL_DEFINE(SW_PHASE_FLUID) SW_MODEL_DEFINE(SW_PHASE_SAND)
    SW_MODEL_DEFINE(SW_MODEL_PAPER) SW_MODEL_DEFINE(SW_MODEL_STATIC)
    SW_MODEL_DEFINE(SW_SHAPE_PLANE) SW_MODEL_DEFINE(SW_SHAPE_BOX) SW_MODEL_DEFINE(SW_SHAPE_SPHERE)
    SW_MODEL_DEFINE(SW_SHAPE_CAPSULE)
    SW_MODEL_DEFINE(SW_FLAG_SPEED_CLAMPED) SW_MODEL_DEFINE(SW_FLAG_CONTACT_CAPACITY)
    SW_MODEL_DEFINE(SW_FLAG_CROWDED_CELL) SW_MODEL_DEFINE(SW_FLAG_NON_FINITE)
#undef SW_MODEL_DEFINE
    s += "#define SW_OUT(T) out T\n#define SW_INOUT(T) inout T\n#define SW_HOT\n";
    s += "layout(std140, binding = " + std::to_string(uniformBinding) + ") uniform Constants {\n";
#define SW_MODEL_GLSL_FIELD(type, name) s += "  " #type " " #name ";\n";
#define SW_MODEL_GLSL_PARAM(name) s += "  float " #name ";\n";
    SW_MODEL_UNIFORM_FIELDS(SW_MODEL_GLSL_FIELD, SW_MODEL_GLSL_PARAM)
#undef SW_MODEL_GLSL_FIELD
#undef SW_MODEL_GLSL_PARAM
    s += "} C;\n";
    s += "vec3 xyz(vec4 v) { return v.xyz; }\n";
    return s;
}

/// A simulation shader's source as embedded (its #version line first) with the prelude put after
/// that line.
inline std::string withGlslPrelude(const char* embedded, unsigned uniformBinding) {
    std::string source = embedded;
    const size_t eol = source.find('\n');
    source.insert(eol == std::string::npos ? source.size() : eol + 1, glslPrelude(uniformBinding));
    return source;
}

}  // namespace sw::model
