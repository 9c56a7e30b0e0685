// Camera math for the renderer, without GL: the automatic framing of a domain, and the view and
// projection matrices (OpenGL conventions: right-handed view space looking down -z, clip z in
// [-w, w]). Used by the renderer and by swWorld_GetAutoCamera.
#pragma once

#include <sandwater/sandwater.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace sw::render {

/// Vertical field of view of the automatic camera, degrees.
constexpr float kAutoFovDegrees = 40.0f;

/// The camera that frames the box [lo, hi] for a picture of this aspect (width / height): above and
/// in front of its centre (towards +z, 30 degrees up), looking at the centre, at the distance where
/// every corner of the box lies inside the picture with a small margin.
swCamera autoCamera(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, float aspect);

struct CameraMatrices {
    Eigen::Matrix4f view;        // world -> view
    Eigen::Matrix4f projection;  // view -> clip
    float nearZ = 0, farZ = 0;   // clip planes, m in front of the eye
};

/// The matrices of a (valid) camera for a picture of this aspect, with near and far planes that
/// enclose the box [lo, hi] (the scene's bounds).
CameraMatrices cameraMatrices(const swCamera& camera, float aspect, const Eigen::Vector3f& lo,
                              const Eigen::Vector3f& hi);

/// An engine's camera (swRenderDef.engineCamera) in the renderer's conventions: `view` as given,
/// `projection` turned into OpenGL's clip z in [-w, w] with near at -w (whatever depthConvention the
/// engine's was in), near and far read from it (far 1e30 for an infinite projection), `eye` the
/// world-space eye. False with *why (a phrase naming the field) where the view is not rigid or the
/// projection is not a perspective one the renderer can ray-trace through: last row (0, 0, -s, 0)
/// with s > 0, no skew, a depth row that depends on z alone, near > 0, far beyond near.
bool engineCameraMatrices(const float view[16], const float projection[16], swDepthConvention convention,
                          CameraMatrices* out, Eigen::Vector3f* eye, std::string* why);

}  // namespace sw::render
