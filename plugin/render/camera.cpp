#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

bool engineCameraMatrices(const float view[16], const float projection[16], swDepthConvention convention,
                          CameraMatrices* out, Vec3* eye, std::string* why) {
    auto fail = [&](const char* what) {
        *why = what;
        return false;
    };
    for (int k = 0; k < 16; ++k)
        if (!std::isfinite(view[k]) || !std::isfinite(projection[k])) return fail("view or projection is not finite");
    if (convention != SW_DEPTH_NEGATIVE_ONE_TO_ONE && convention != SW_DEPTH_ZERO_TO_ONE && convention != SW_DEPTH_REVERSED_Z)
        return fail("depthConvention is not a swDepthConvention");
    const Eigen::Matrix4f V = Eigen::Map<const Eigen::Matrix4f>(view);  // column-major, as Eigen's default
    Eigen::Matrix4f P = Eigen::Map<const Eigen::Matrix4f>(projection);
    // A rigid view: orthonormal rows (a rotation or a reflection: Unity's worldToCameraMatrix flips z),
    // last row 0 0 0 1. Rays are traced in view space with the particles' own radii.
    const Eigen::Matrix3f R = V.block<3, 3>(0, 0);
    if ((R * R.transpose() - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff() > 1e-3f ||
        std::abs(V(3, 0)) + std::abs(V(3, 1)) + std::abs(V(3, 2)) > 1e-6f || std::abs(V(3, 3) - 1.0f) > 1e-6f)
        return fail("view is not rigid (orthonormal rotation part, last row 0 0 0 1; no scale)");
    const float s = -P(3, 2);
    if (!(s > 0.0f) || std::abs(P(3, 0)) + std::abs(P(3, 1)) + std::abs(P(3, 3)) > 1e-6f * s)
        return fail("projection is not a perspective one (its last row must be 0 0 -s 0 with s > 0)");
    P /= s;
    if (!(std::abs(P(0, 0)) > 1e-6f) || !(std::abs(P(1, 1)) > 1e-6f))
        return fail("projection has a zero scale on x or y");
    const float scale = std::max(std::abs(P(0, 0)), std::abs(P(1, 1)));
    if (std::abs(P(0, 1)) + std::abs(P(1, 0)) > 1e-6f * scale)
        return fail("projection is skewed (x depends on view y or y on view x)");
    // To OpenGL's clip z: z' = z (-1..1), 2 z - w (0..1), w - 2 z (reversed 0..1, near at 1).
    if (convention == SW_DEPTH_ZERO_TO_ONE) P.row(2) = 2.0f * P.row(2) - P.row(3);
    if (convention == SW_DEPTH_REVERSED_Z) P.row(2) = P.row(3) - 2.0f * P.row(2);
    const float A = P(2, 2), B = P(2, 3);
    if (std::abs(P(2, 0)) + std::abs(P(2, 1)) > 1e-6f * (std::abs(A) + std::abs(B)))
        return fail("projection's depth depends on view x or y (it must depend on z alone)");
    // Eye depth z (> 0) maps to ndc -A + B / z: near where that is -1, far where it is +1.
    const float nearZ = B / (A - 1.0f);
    const float farZ = A + 1.0f < -1e-7f ? B / (A + 1.0f) : 1e30f;
    // Depth grows with distance (B < 0) from a near plane in front of the eye (A < 1); far is where
    // ndc reaches 1, beyond every distance (infinite) where A >= -1.
    if (!(B < 0.0f) || !(nearZ > 0.0f) || !(farZ > nearZ * (1.0f + 1e-5f))) {
        char text[200];
        std::snprintf(text, sizeof text,
                      "projection in this depthConvention has near %g and far %g (near must be > 0 and far beyond it)",
                      double(nearZ), double(farZ));
        *why = text;
        return false;
    }
    out->view = V;
    out->projection = P;
    out->nearZ = nearZ;
    out->farZ = farZ;
    *eye = -(R.transpose() * V.block<3, 1>(0, 3));  // R is orthonormal: its inverse is its transpose
    return true;
}

}  // namespace sw::render
