// Helpers of the render tests: worlds through the public API, a camera projection written from the
// header's description (right-handed look-at, vertical field of view, square pixels, rows top to
// bottom in swWorld_RenderImage), sRGB, and pixel statistics. A GL probe that skips with the
// reason when no context can be made, unless SANDWATER_GL_REQUIRED=1 makes that a failure.
#pragma once

#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "platform/gl/gl_context.h"

namespace render_test {

inline bool glRequired() {
  const char* v = std::getenv("SANDWATER_GL_REQUIRED");
  return v && v[0] == '1';
}

// Whether this machine gives a headless OpenGL 4.3 context, probed once; the probe's context is
// destroyed again, so that no test starts with a context current.
inline bool glAvailable(std::string* why) {
  static const std::string reason = [] {
    std::string error;
    auto context = sw::gl::GlContext::createHeadless(&error);
    return context ? std::string() : (error.empty() ? std::string("unknown") : error);
  }();
  *why = reason;
  return reason.empty();
}

#define RENDER_TEST_REQUIRE_GL()                                                            \
  do {                                                                                      \
    std::string why_;                                                                       \
    if (!render_test::glAvailable(&why_)) {                                                 \
      if (render_test::glRequired()) FAIL() << "SANDWATER_GL_REQUIRED=1 but: " << why_;     \
      GTEST_SKIP() << "no OpenGL 4.3 context: " << why_;                                    \
    }                                                                                       \
  } while (0)

struct Vec {
  double x = 0, y = 0, z = 0;
};
inline Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec cross(Vec a, Vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline Vec normalize(Vec a) {
  const double l = std::sqrt(dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}
inline Vec vec(swVec3 v) { return {v.x, v.y, v.z}; }

// Where a world point lands in a width x height picture of `camera`, in pixels from the top-left
// corner; false behind the eye.
class Projector {
 public:
  Projector(const swCamera& camera, int width, int height) : width_(width), height_(height) {
    eye_ = vec(camera.eye);
    back_ = normalize(eye_ - vec(camera.target));
    right_ = normalize(cross(vec(camera.up), back_));
    up_ = cross(back_, right_);
    f_ = 1.0 / std::tan(0.5 * camera.fovYDegrees * 3.14159265358979323846 / 180.0);
    aspect_ = double(width) / double(height);
  }
  bool project(Vec p, double* px, double* py) const {
    const Vec d = p - eye_;
    const double z = dot(d, back_);
    if (z >= 0) return false;
    const double nx = f_ / aspect_ * dot(d, right_) / -z, ny = f_ * dot(d, up_) / -z;
    *px = (nx * 0.5 + 0.5) * width_;
    *py = (1.0 - (ny * 0.5 + 0.5)) * height_;
    return true;
  }
  // The unit direction of the ray from the eye through a picture position (pixels from the top left).
  Vec ray(double px, double py) const {
    const double nx = px / width_ * 2.0 - 1.0, ny = 1.0 - py / height_ * 2.0;
    const double x = nx * aspect_ / f_, y = ny / f_;
    return normalize(Vec{right_.x * x + up_.x * y - back_.x, right_.y * x + up_.y * y - back_.y,
                         right_.z * x + up_.z * y - back_.z});
  }
  const Vec& eye() const { return eye_; }
  // The pixel (column, row) under a point, or false off the picture.
  bool pixel(Vec p, int* column, int* row) const {
    double x = -1, y = -1;
    *column = *row = -1;
    if (!project(p, &x, &y)) return false;
    *column = int(std::floor(x));
    *row = int(std::floor(y));
    return *column >= 0 && *column < width_ && *row >= 0 && *row < height_;
  }

 private:
  Vec eye_, right_, up_, back_;
  double f_ = 1, aspect_ = 1;
  int width_, height_;
};

// Distance along the unit ray from `origin` to a sphere's near surface, or a negative number on a miss.
inline double hitSphere(Vec origin, Vec direction, Vec centre, double radius) {
  const Vec oc = origin - centre;
  const double b = dot(oc, direction), c = dot(oc, oc) - radius * radius, disc = b * b - c;
  return disc < 0 ? -1.0 : -b - std::sqrt(disc);
}

struct Rgba {
  int r = 0, g = 0, b = 0, a = 0;
  double luma() const { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }
};
inline int maxDifference(Rgba p, Rgba q) {
  return std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)});
}

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(size_t(w) * h * 4, 0xAB) {}
  Rgba at(int column, int row) const {
    const uint8_t* p = &rgba[(size_t(row) * width + column) * 4];
    return Rgba{p[0], p[1], p[2], p[3]};
  }
  // The mean colour of the pixels within `radius` of (column, row), inside the picture.
  Rgba meanAround(int column, int row, int radius) const {
    long sum[4] = {0, 0, 0, 0}, n = 0;
    for (int y = std::max(0, row - radius); y <= std::min(height - 1, row + radius); ++y)
      for (int x = std::max(0, column - radius); x <= std::min(width - 1, column + radius); ++x) {
        const Rgba p = at(x, y);
        sum[0] += p.r, sum[1] += p.g, sum[2] += p.b, sum[3] += p.a, ++n;
      }
    return n ? Rgba{int(sum[0] / n), int(sum[1] / n), int(sum[2] / n), int(sum[3] / n)} : Rgba{};
  }
};

// 8-bit sRGB encoding of a linear value, as the renderer writes it.
inline int srgb8(float linear) {
  const double c = std::clamp(double(linear), 0.0, 1.0);
  const double e = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return int(std::lround(e * 255.0));
}
inline Rgba backgroundPixel(const swRenderDef& def) {
  return Rgba{srgb8(def.background[0]), srgb8(def.background[1]), srgb8(def.background[2]),
              int(std::lround(std::clamp(double(def.background[3]), 0.0, 1.0) * 255.0))};
}

inline swVec3 v3(float x, float y, float z) { return swVec3{x, y, z}; }

inline swCamera camera(swVec3 eye, swVec3 target, swVec3 up = v3(0, 1, 0), float fov = 40.0f) {
  swCamera c;
  c.eye = eye;
  c.target = target;
  c.up = up;
  c.fovYDegrees = fov;
  return c;
}

inline swRenderDef renderDef(const swCamera& cam, uint32_t layers = SW_RENDER_ALL) {
  swRenderDef def = swDefaultRenderDef();
  def.autoCamera = 0;
  def.camera = cam;
  def.layers = layers;
  return def;
}

// A world that destroys itself; a backend that cannot start here gives an invalid id.
struct World {
  swWorldId id{};
  std::string error;
  explicit World(swBackend backend, swVec3 domainMax = v3(0.4f, 0.3f, 0.4f), uint32_t capacity = 20000,
                 swGLContext context = SW_GL_CONTEXT_OWN) {
    swWorldDef def = swDefaultWorldDef();
    def.backend = backend;
    def.domainMax = domainMax;
    def.maxParticles = capacity;
    def.glContext = context;
    if (swCreateWorld(&def, &id) != SW_OK) error = swGetLastError();
  }
  ~World() {
    if (id.index1) swDestroyWorld(id);
  }
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  bool ok() const { return id.index1 != 0; }

  // Sand on the lattice option, not the default random packing: these tests are about drawing, and
  // their checks and references want a bed with a flat top layer (grains within R of the highest).
  uint32_t sand(swVec3 lo, swVec3 hi, float wetness = 0.0f) {
    swBoxDef box = swDefaultBoxDef();
    box.lo = lo;
    box.hi = hi;
    box.wetness = wetness;
    box.packing = SW_PACKING_LATTICE;
    uint32_t added = 0;
    EXPECT_EQ(swWorld_AddSandBox(id, &box, &added), SW_OK) << swGetLastError();
    return added;
  }
  uint32_t water(swVec3 lo, swVec3 hi) {
    swBoxDef box = swDefaultBoxDef();
    box.lo = lo;
    box.hi = hi;
    uint32_t added = 0;
    EXPECT_EQ(swWorld_AddWaterBox(id, &box, &added), SW_OK) << swGetLastError();
    return added;
  }
  void grain(swVec3 at, float wetness) {
    swParticlesDef def = swDefaultParticlesDef();
    def.phase = SW_PHASE_SAND;
    def.count = 1;
    const float p[3] = {at.x, at.y, at.z};
    def.positions = p;
    def.wetness = &wetness;
    EXPECT_EQ(swWorld_AddParticles(id, &def, nullptr), SW_OK) << swGetLastError();
  }
  swColliderId collider(swShape shape, swVec3 at, swVec3 halfExtents, float radius, float halfHeight) {
    swColliderDef def = swDefaultColliderDef();
    def.shape = shape;
    def.position = at;
    def.halfExtents = halfExtents;
    def.radius = radius;
    def.halfHeight = halfHeight;
    swColliderId c{};
    EXPECT_EQ(swWorld_CreateCollider(id, &def, &c), SW_OK) << swGetLastError();
    return c;
  }
  swModelParams params() const {
    swModelParams p{};
    EXPECT_EQ(swWorld_GetParams(id, &p), SW_OK);
    return p;
  }
  // Positions, wetness and phase, read through the mapped buffers.
  struct State {
    std::vector<std::array<float, 3>> positions;
    std::vector<float> wetness;
    std::vector<uint8_t> phase;
    std::vector<float> radius;
  };
  State state() const {
    State s;
    swBufferView pos{}, wet{}, ph{}, rad{};
    EXPECT_EQ(swWorld_MapBuffer(id, SW_BUFFER_POSITIONS, &pos), SW_OK);
    EXPECT_EQ(swWorld_MapBuffer(id, SW_BUFFER_RADIUS, &rad), SW_OK);
    EXPECT_EQ(swWorld_MapBuffer(id, SW_BUFFER_WETNESS, &wet), SW_OK);
    EXPECT_EQ(swWorld_MapBuffer(id, SW_BUFFER_PHASE, &ph), SW_OK);
    for (uint32_t i = 0; i < pos.count; ++i) {
      const float* x = reinterpret_cast<const float*>(static_cast<const char*>(pos.data) + size_t(i) * pos.stride);
      s.positions.push_back({x[0], x[1], x[2]});
      s.wetness.push_back(*reinterpret_cast<const float*>(static_cast<const char*>(wet.data) + size_t(i) * wet.stride));
      s.phase.push_back(*(static_cast<const uint8_t*>(ph.data) + size_t(i) * ph.stride));
      s.radius.push_back(*reinterpret_cast<const float*>(static_cast<const char*>(rad.data) + size_t(i) * rad.stride));
    }
    swWorld_UnmapBuffer(id, SW_BUFFER_RADIUS);
    swWorld_UnmapBuffer(id, SW_BUFFER_POSITIONS);
    swWorld_UnmapBuffer(id, SW_BUFFER_WETNESS);
    swWorld_UnmapBuffer(id, SW_BUFFER_PHASE);
    return s;
  }
};

inline Image renderImage(const World& world, const swRenderDef& def, int width, int height, swResult* result = nullptr) {
  Image image(width, height);
  const swResult r = swWorld_RenderImage(world.id, &def, uint32_t(width), uint32_t(height), image.rgba.data());
  if (result) *result = r;
  else EXPECT_EQ(r, SW_OK) << swGetLastError();
  return image;
}

inline const char* backendName(swBackend b) { return b == SW_BACKEND_GL ? "gl" : "cpu"; }

}  // namespace render_test
