#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace sw::render {
namespace {

using Vec3 = Eigen::Vector3f;

Vec3 toVec(const swVec3& v) { return Vec3(v.x, v.y, v.z); }
swVec3 toSw(const Vec3& v) { return swVec3{v.x(), v.y(), v.z()}; }
constexpr float kDegrees = 3.14159265358979323846f / 180.0f;

// The unit basis of a look-at: right, up, and back (from the target towards the eye).
void basis(const Vec3& eye, const Vec3& target, const Vec3& upHint, Vec3& right, Vec3& up, Vec3& back) {
    back = (eye - target).normalized();
    right = upHint.cross(back).normalized();
    up = back.cross(right);
}

}  // namespace

swCamera autoCamera(const Vec3& lo, const Vec3& hi, float aspect) {
    const Vec3 centre = 0.5f * (lo + hi);
    const Vec3 back = Vec3(0.0f, std::sin(30.0f * kDegrees), std::cos(30.0f * kDegrees));
    const Vec3 right = Vec3::UnitY().cross(back).normalized(), up = back.cross(right);
    const float tanY = std::tan(0.5f * kAutoFovDegrees * kDegrees), tanX = tanY * aspect;
    // The eye at centre + back * D sees a corner offset o at depth D - o.back; it is inside the
    // picture when |o.right| <= depth tanX and |o.up| <= depth tanY.
    float distance = 0.0f;
    for (int k = 0; k < 8; ++k) {
        const Vec3 corner((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
        const Vec3 o = corner - centre;
        distance = std::max(distance, o.dot(back) + std::abs(o.dot(right)) / tanX);
        distance = std::max(distance, o.dot(back) + std::abs(o.dot(up)) / tanY);
    }
    distance = std::max(distance * 1.04f, 1e-3f);  // a margin of a few per cent around the box
    swCamera camera;
    camera.eye = toSw(centre + back * distance);
    camera.target = toSw(centre);
    camera.up = swVec3{0.0f, 1.0f, 0.0f};
    camera.fovYDegrees = kAutoFovDegrees;
    return camera;
}

CameraMatrices cameraMatrices(const swCamera& camera, float aspect, const Vec3& lo, const Vec3& hi) {
    const Vec3 eye = toVec(camera.eye), target = toVec(camera.target);
    Vec3 right, up, back;
    basis(eye, target, toVec(camera.up), right, up, back);
    CameraMatrices m;
    m.view.setIdentity();
    m.view.block<1, 3>(0, 0) = right.transpose();
    m.view.block<1, 3>(1, 0) = up.transpose();
    m.view.block<1, 3>(2, 0) = back.transpose();
    m.view(0, 3) = -right.dot(eye);
    m.view(1, 3) = -up.dot(eye);
    m.view(2, 3) = -back.dot(eye);

    // Near and far from the box's corners along the view direction (with margins); an eye inside
    // the box gets a near plane a small fraction of the far one.
    float nearest = 1e30f, farthest = 0.0f;
    for (int k = 0; k < 8; ++k) {
        const Vec3 corner((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
        const float depth = -back.dot(corner - eye);
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
    }
    const float extent = (hi - lo).norm();
    m.farZ = std::max(farthest, 0.0f) + 0.05f * extent + 1e-3f;
    m.nearZ = std::max(nearest - 0.05f * extent, m.farZ * 1e-4f);
    const float f = 1.0f / std::tan(0.5f * camera.fovYDegrees * kDegrees);
    m.projection.setZero();
    m.projection(0, 0) = f / aspect;
    m.projection(1, 1) = f;
    m.projection(2, 2) = (m.farZ + m.nearZ) / (m.nearZ - m.farZ);
    m.projection(2, 3) = 2.0f * m.farZ * m.nearZ / (m.nearZ - m.farZ);
    m.projection(3, 2) = -1.0f;
    return m;
}

}  // namespace sw::render
