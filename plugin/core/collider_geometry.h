// Signed distance and outward normal of a collider surface, shared by every pass that touches walls.
#pragma once

#include "core/backend.h"

#include <algorithm>
#include <cmath>

namespace sw {

struct SurfaceContact {
    float distance;  // signed distance of the point to the surface, > 0 outside the solid
    Vec3 normal;     // outward unit normal
    Vec3 velocity;   // velocity of the surface at the point
};

inline SurfaceContact colliderContact(const ColliderShape& s, const Vec3& x) {
    SurfaceContact c{0.0f, Vec3::UnitY(), Vec3::Zero()};
    const Vec3 d = x - s.position;
    const Vec3 local = s.rotation.conjugate() * d;
    Vec3 nLocal = Vec3::UnitY();
    switch (s.shape) {
        case SW_SHAPE_PLANE:
            c.distance = local.y();
            nLocal = Vec3::UnitY();
            break;
        case SW_SHAPE_SPHERE: {
            const float r = local.norm();
            c.distance = r - s.radius;
            nLocal = r > 0.0f ? Vec3(local / r) : Vec3::UnitY();
            break;
        }
        case SW_SHAPE_CAPSULE: {
            const float y = std::clamp(local.y(), -s.halfHeight, s.halfHeight);
            const Vec3 q = local - Vec3(0.0f, y, 0.0f);
            const float r = q.norm();
            c.distance = r - s.radius;
            nLocal = r > 0.0f ? Vec3(q / r) : Vec3::UnitX();
            break;
        }
        case SW_SHAPE_BOX:
        default: {
            const Vec3 q = local.cwiseAbs() - s.halfExtents;
            if (q.maxCoeff() > 0.0f) {
                const Vec3 outside = q.cwiseMax(0.0f);
                const float r = outside.norm();
                c.distance = r;
                nLocal = Vec3(outside.x() * (local.x() < 0 ? -1.0f : 1.0f), outside.y() * (local.y() < 0 ? -1.0f : 1.0f),
                              outside.z() * (local.z() < 0 ? -1.0f : 1.0f)) / r;
            } else {
                int axis = 0;
                if (q.y() > q[axis]) axis = 1;
                if (q.z() > q[axis]) axis = 2;
                c.distance = q[axis];
                nLocal = Vec3::Zero();
                nLocal[axis] = local[axis] < 0 ? -1.0f : 1.0f;
            }
            break;
        }
    }
    c.normal = s.rotation * nLocal;
    c.velocity = s.linearVelocity + s.angularVelocity.cross(d);
    return c;
}

}  // namespace sw
