#include "model/uniforms.h"

namespace sw::model {

std::string glslPrelude(unsigned uniformBinding) {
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
#undef SW_MODEL_DEFINE
    s += "layout(std140, binding = " + std::to_string(uniformBinding) + ") uniform Constants {\n";
#define SW_MODEL_GLSL_FIELD(type, name) s += "  " #type " " #name ";\n";
#define SW_MODEL_GLSL_PARAM(name) s += "  float " #name ";\n";
    SW_MODEL_UNIFORM_FIELDS(SW_MODEL_GLSL_FIELD, SW_MODEL_GLSL_PARAM)
#undef SW_MODEL_GLSL_FIELD
#undef SW_MODEL_GLSL_PARAM
    s += "} C;\n";
    return s;
}

}  // namespace sw::model
