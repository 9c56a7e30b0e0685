// The walls a point is near (wall_list.glsl in the gl backend): calls fn(contact, wallIndex) for
// every wall within `reach` of x, the domain's six faces (0-5) then the colliders in order (6 on),
// each from the model's wall formulas (plugin/model/walls.glsl). x is read again for each wall, so
// fn may move it (the fluid's boundary does).
#pragma once

#include "core/backend.h"

namespace sw {

template <class Fn>
inline void forWalls(model::Physics m, const SimConstants& c, const model::vec3& x, float reach, Fn&& fn) {
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC unroll 6
#endif
    for (uint32_t w = 0; w < SW_DOMAIN_WALLS; ++w) {
        const model::WallContact s = m.domainWall(w, x);
        if (s.distance < reach) fn(s, w);
    }
    for (uint32_t k = 0; k < c.u.colliderCount; ++k) {
        const model::WallContact s = m.colliderWall(c.modelColliders[k], x);
        if (s.distance < reach) fn(s, SW_DOMAIN_WALLS + k);
    }
}

}  // namespace sw
