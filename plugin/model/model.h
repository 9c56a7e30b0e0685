// The model, written once: the per-pair and per-particle physics of sandwater in the common subset
// of GLSL 4.3 and C++17 (the .glsl files of this folder), compiled here as C++ for the cpu backend
// and embedded into the gl backend's compute shaders (plugin/embed_shaders.cmake). The loops that
// visit neighbours and walls are each backend's own; the formulas they call are these.
//
//   constants.h       capacities and markers (#defines, both languages)
//   uniforms.h        the substep's constants: one declaration for the C++ struct and the GLSL block
//   shim.h            the C++ side of the GLSL types and built-ins the model uses
//   types.glsl        Collider, WallContact
//   grid.glsl         the grid's cells
//   units.glsl        water units, 64-bit shares, the transfer's roles and shares
//   sph.glsl          SPH kernels, pressure and viscosity, fluid-grain coupling (Physics)
//   dem.glsl          grain radius, contact normal, the paper's DEM             (Physics)
//   static_contact.glsl  the static model's contact law and cohesion            (Physics)
//   walls.glsl        domain faces and collider distances                       (Physics)
//   integrate.glsl    acceleration, speed cap, fluid boundary, domain clamp     (Physics)
//
// In C++ the files that read the substep's constants `C` are members of sw::model::Physics, which
// holds `C` as a reference; the others are free functions of sw::model.
#pragma once

#include <sandwater/sandwater.h>

#include "model/constants.h"
#include "model/shim.h"
#include "model/uniforms.h"

namespace sw::model {

#include "model/types.glsl"

// Free functions written in the GLSL subset (no `inline`): internal linkage, one copy per user.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
namespace {
#include "model/grid.glsl"
#include "model/units.glsl"
}  // namespace
#pragma GCC diagnostic pop

struct Physics {
    const Uniforms& C;

#include "model/sph.glsl"
#include "model/dem.glsl"
#include "model/static_contact.glsl"
#include "model/walls.glsl"
#include "model/integrate.glsl"
};

}  // namespace sw::model
