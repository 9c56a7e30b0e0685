// Bad input to the render calls: each returns its code with a message naming the call, writes
// nothing into the caller's image, and leaves the world as it was. Validation comes before any GL,
// so these run with or without a GL context.
#include "render_test_util.h"

#include <cstddef>
#include <cstring>
#include <functional>

namespace {

using namespace render_test;

constexpr uint32_t kW = 32, kH = 24;

struct Snapshot {
  swStats stats{};
  World::State state;
};

Snapshot snapshot(const World& w) {
  Snapshot s;
  EXPECT_EQ(swWorld_GetStats(w.id, &s.stats), SW_OK);
  s.state = w.state();
  return s;
}

void expectUnchanged(const Snapshot& before, const World& w, const std::string& what) {
  const Snapshot after = snapshot(w);
  EXPECT_EQ(after.stats.particleCount, before.stats.particleCount) << what;
  EXPECT_EQ(after.stats.waterTotal, before.stats.waterTotal) << what;
  EXPECT_EQ(after.stats.time, before.stats.time) << what;
  EXPECT_EQ(after.state.positions, before.state.positions) << what;
  EXPECT_EQ(after.state.wetness, before.state.wetness) << what;
}

struct Case {
  const char* what;
  std::function<void(swRenderDef&, uint32_t&, uint32_t&)> change;
  swResult expected;
};

const float kNan = std::nanf("");
const float kInf = std::numeric_limits<float>::infinity();

std::vector<Case> cases() {
  auto engine = [](swRenderDef& d) {  // a valid engine camera: eye at (0.5, 0.5, 2), looking down -z
    d.engineCamera = 1;
    for (int k = 0; k < 16; ++k) d.view[k] = d.projection[k] = 0.0f;
    d.view[0] = d.view[5] = d.view[10] = d.view[15] = 1.0f;
    d.view[12] = -0.5f, d.view[13] = -0.5f, d.view[14] = -2.0f;
    const float n = 0.1f, f = 10.0f;
    d.projection[0] = 2.0f, d.projection[5] = 2.0f;
    d.projection[10] = (f + n) / (n - f), d.projection[11] = -1.0f, d.projection[14] = 2.0f * f * n / (n - f);
  };
  auto explicitCamera = [](swRenderDef& d) {
    d.autoCamera = 0;
    d.camera = camera(v3(0.5f, 0.5f, 2.0f), v3(0.5f, 0.2f, 0.5f));
  };
  return {
      {"structSize 0", [](swRenderDef& d, uint32_t&, uint32_t&) { d.structSize = 0; }, SW_ERROR_INVALID_ARGUMENT},
      {"structSize too big", [](swRenderDef& d, uint32_t&, uint32_t&) { d.structSize += 4; }, SW_ERROR_INVALID_ARGUMENT},
      {"width 0", [](swRenderDef&, uint32_t& w, uint32_t&) { w = 0; }, SW_ERROR_OUT_OF_RANGE},
      {"height 0", [](swRenderDef&, uint32_t&, uint32_t& h) { h = 0; }, SW_ERROR_OUT_OF_RANGE},
      {"width 8193", [](swRenderDef&, uint32_t& w, uint32_t&) { w = 8193; }, SW_ERROR_OUT_OF_RANGE},
      {"height 8193", [](swRenderDef&, uint32_t&, uint32_t& h) { h = 8193; }, SW_ERROR_OUT_OF_RANGE},
      {"eye NaN", [=](swRenderDef& d, uint32_t&, uint32_t&) { explicitCamera(d); d.camera.eye.x = kNan; }, SW_ERROR_NOT_FINITE},
      {"target infinite", [=](swRenderDef& d, uint32_t&, uint32_t&) { explicitCamera(d); d.camera.target.y = kInf; }, SW_ERROR_NOT_FINITE},
      {"up NaN", [=](swRenderDef& d, uint32_t&, uint32_t&) { explicitCamera(d); d.camera.up.z = kNan; }, SW_ERROR_NOT_FINITE},
      {"fov NaN", [=](swRenderDef& d, uint32_t&, uint32_t&) { explicitCamera(d); d.camera.fovYDegrees = kNan; }, SW_ERROR_NOT_FINITE},
      {"eye == target", [=](swRenderDef& d, uint32_t&, uint32_t&) { explicitCamera(d); d.camera.target = d.camera.eye; }, SW_ERROR_INVALID_ARGUMENT},
      {"up zero", [=](swRenderDef& d, uint32_t&, uint32_t&) { explicitCamera(d); d.camera.up = v3(0, 0, 0); }, SW_ERROR_INVALID_ARGUMENT},
      {"up along the view", [=](swRenderDef& d, uint32_t&, uint32_t&) {
         explicitCamera(d);
         d.camera.eye = v3(0.5f, 2.0f, 0.5f);
         d.camera.target = v3(0.5f, 0.0f, 0.5f);
       }, SW_ERROR_INVALID_ARGUMENT},
      {"fov 1", [=](swRenderDef& d, uint32_t&, uint32_t&) { explicitCamera(d); d.camera.fovYDegrees = 1.0f; }, SW_ERROR_OUT_OF_RANGE},
      {"fov 170", [=](swRenderDef& d, uint32_t&, uint32_t&) { explicitCamera(d); d.camera.fovYDegrees = 170.0f; }, SW_ERROR_OUT_OF_RANGE},
      {"fov negative", [=](swRenderDef& d, uint32_t&, uint32_t&) { explicitCamera(d); d.camera.fovYDegrees = -40.0f; }, SW_ERROR_OUT_OF_RANGE},
      {"light zero", [](swRenderDef& d, uint32_t&, uint32_t&) { d.lightDirection = v3(0, 0, 0); }, SW_ERROR_INVALID_ARGUMENT},
      {"light NaN", [](swRenderDef& d, uint32_t&, uint32_t&) { d.lightDirection.y = kNan; }, SW_ERROR_NOT_FINITE},
      {"background NaN", [](swRenderDef& d, uint32_t&, uint32_t&) { d.background[1] = kNan; }, SW_ERROR_NOT_FINITE},
      {"background below 0", [](swRenderDef& d, uint32_t&, uint32_t&) { d.background[0] = -0.1f; }, SW_ERROR_OUT_OF_RANGE},
      {"background above 1", [](swRenderDef& d, uint32_t&, uint32_t&) { d.background[3] = 1.5f; }, SW_ERROR_OUT_OF_RANGE},
      {"unknown layer bit", [](swRenderDef& d, uint32_t&, uint32_t&) { d.layers |= 1u << 5; }, SW_ERROR_INVALID_ARGUMENT},
      {"high layer bit", [](swRenderDef& d, uint32_t&, uint32_t&) { d.layers = 0x80000000u; }, SW_ERROR_INVALID_ARGUMENT},
      // The engine's camera (engineCamera): a rigid view, a perspective projection, a known convention.
      {"structSize between the 0.1.0 def and this one",
       [](swRenderDef& d, uint32_t&, uint32_t&) { d.structSize = uint32_t(offsetof(swRenderDef, engineCamera)) + 4; },
       SW_ERROR_INVALID_ARGUMENT},
      {"engine view NaN", [=](swRenderDef& d, uint32_t&, uint32_t&) { engine(d); d.view[13] = kNan; }, SW_ERROR_NOT_FINITE},
      {"engine projection infinite", [=](swRenderDef& d, uint32_t&, uint32_t&) { engine(d); d.projection[0] = kInf; },
       SW_ERROR_NOT_FINITE},
      {"engine view scaled", [=](swRenderDef& d, uint32_t&, uint32_t&) {
         engine(d);
         for (int k : {0, 1, 2, 4, 5, 6, 8, 9, 10}) d.view[k] *= 2.0f;
       }, SW_ERROR_INVALID_ARGUMENT},
      {"engine view with a projective row", [=](swRenderDef& d, uint32_t&, uint32_t&) { engine(d); d.view[3] = 0.5f; },
       SW_ERROR_INVALID_ARGUMENT},
      {"engine projection orthographic", [=](swRenderDef& d, uint32_t&, uint32_t&) {
         engine(d);
         d.projection[11] = 0.0f;
         d.projection[15] = 1.0f;
       }, SW_ERROR_INVALID_ARGUMENT},
      {"engine projection identity", [](swRenderDef& d, uint32_t&, uint32_t&) { d.engineCamera = 1; },
       SW_ERROR_INVALID_ARGUMENT},
      {"engine projection skewed", [=](swRenderDef& d, uint32_t&, uint32_t&) { engine(d); d.projection[4] = 0.3f; },
       SW_ERROR_INVALID_ARGUMENT},
      {"engine depth depending on x", [=](swRenderDef& d, uint32_t&, uint32_t&) { engine(d); d.projection[2] = 0.3f; },
       SW_ERROR_INVALID_ARGUMENT},
      {"engine near behind the eye", [=](swRenderDef& d, uint32_t&, uint32_t&) {
         engine(d);
         d.projection[14] = -d.projection[14];
       }, SW_ERROR_INVALID_ARGUMENT},
      {"engine projection in the wrong convention", [=](swRenderDef& d, uint32_t&, uint32_t&) {
         engine(d);  // an OpenGL -1..1 projection read as reversed Z: its near plane comes out negative
         d.depthConvention = SW_DEPTH_REVERSED_Z;
       }, SW_ERROR_INVALID_ARGUMENT},
      {"unknown depth convention", [=](swRenderDef& d, uint32_t&, uint32_t&) {
         engine(d);
         d.depthConvention = swDepthConvention(3);
       }, SW_ERROR_INVALID_ARGUMENT},
  };
}

class RenderValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(w_.ok()) << w_.error;
    w_.sand(v3(0.2f, 0.0f, 0.2f), v3(0.4f, 0.06f, 0.4f), 0.1f);
    w_.water(v3(0.25f, 0.1f, 0.25f), v3(0.3f, 0.15f, 0.3f));
    ASSERT_EQ(swWorld_Step(w_.id, 1.0f / 120.0f, 4), SW_OK) << swGetLastError();
  }
  World w_{SW_BACKEND_CPU, v3(1.0f, 1.0f, 1.0f)};
};

TEST_F(RenderValidation, EveryBadArgumentReturnsItsCodeAndChangesNothing) {
  const Snapshot before = snapshot(w_);
  for (const Case& c : cases()) {
    for (int call = 0; call < 2; ++call) {
      const char* fn = call == 0 ? "swWorld_RenderImage" : "swWorld_Render";
      swRenderDef def = swDefaultRenderDef();
      uint32_t width = kW, height = kH;
      c.change(def, width, height);
      std::vector<uint8_t> image(size_t(kW) * kH * 4, 0xAB);
      const swResult r = call == 0 ? swWorld_RenderImage(w_.id, &def, width, height, image.data())
                                   : swWorld_Render(w_.id, &def, width, height);
      EXPECT_EQ(r, c.expected) << fn << ", " << c.what << ": " << swResultName(r) << " " << swGetLastError();
      EXPECT_NE(std::string(swGetLastError()).find(fn), std::string::npos) << c.what << ": " << swGetLastError();
      EXPECT_EQ(std::count(image.begin(), image.end(), uint8_t(0xAB)), long(image.size())) << c.what << ": image untouched";
    }
  }
  expectUnchanged(before, w_, "after every bad call");
}

TEST_F(RenderValidation, NullPointersStaleWorldsAndMappedBuffersAreRefused) {
  const Snapshot before = snapshot(w_);
  const swRenderDef def = swDefaultRenderDef();
  std::vector<uint8_t> image(size_t(kW) * kH * 4, 0xAB);
  EXPECT_EQ(swWorld_RenderImage(w_.id, nullptr, kW, kH, image.data()), SW_ERROR_NULL_POINTER);
  EXPECT_EQ(swWorld_RenderImage(w_.id, &def, kW, kH, nullptr), SW_ERROR_NULL_POINTER);
  EXPECT_EQ(swWorld_Render(w_.id, nullptr, kW, kH), SW_ERROR_NULL_POINTER);
  EXPECT_EQ(swWorld_RenderImage(swWorldId{}, &def, kW, kH, image.data()), SW_ERROR_STALE_ID);
  EXPECT_EQ(swWorld_Render(swWorldId{w_.id.index1, w_.id.generation + 1}, &def, kW, kH), SW_ERROR_STALE_ID);

  swBufferView view{};
  ASSERT_EQ(swWorld_MapBuffer(w_.id, SW_BUFFER_WETNESS, &view), SW_OK);
  EXPECT_EQ(swWorld_RenderImage(w_.id, &def, kW, kH, image.data()), SW_ERROR_BUFFER_MAPPED);
  EXPECT_NE(std::string(swGetLastError()).find("mapped"), std::string::npos) << swGetLastError();
  EXPECT_EQ(swWorld_Render(w_.id, &def, kW, kH), SW_ERROR_BUFFER_MAPPED);
  ASSERT_EQ(swWorld_UnmapBuffer(w_.id, SW_BUFFER_WETNESS), SW_OK);
  EXPECT_EQ(std::count(image.begin(), image.end(), uint8_t(0xAB)), long(image.size()));

  swCamera cam{};
  EXPECT_EQ(swWorld_GetAutoCamera(w_.id, 1.5f, nullptr), SW_ERROR_NULL_POINTER);
  EXPECT_EQ(swWorld_GetAutoCamera(w_.id, 0.0f, &cam), SW_ERROR_OUT_OF_RANGE);
  EXPECT_EQ(swWorld_GetAutoCamera(w_.id, 100.0f, &cam), SW_ERROR_OUT_OF_RANGE);
  EXPECT_EQ(swWorld_GetAutoCamera(w_.id, kNan, &cam), SW_ERROR_NOT_FINITE);
  EXPECT_EQ(swWorld_GetAutoCamera(swWorldId{}, 1.5f, &cam), SW_ERROR_STALE_ID);
  expectUnchanged(before, w_, "after the refused calls");
}

TEST(RenderDefaults, TheDefaultDefFramesTheDomainWithEveryLayer) {
  const swRenderDef def = swDefaultRenderDef();
  EXPECT_EQ(def.structSize, sizeof(swRenderDef));
  EXPECT_NE(def.autoCamera, 0);
  EXPECT_EQ(def.layers, uint32_t(SW_RENDER_ALL));
  EXPECT_EQ(uint32_t(SW_RENDER_ALL), uint32_t(SW_RENDER_SAND | SW_RENDER_WATER | SW_RENDER_GROUND |
                                               SW_RENDER_COLLIDERS | SW_RENDER_SSAO));
  EXPECT_FLOAT_EQ(def.camera.fovYDegrees, 40.0f);
  EXPECT_GT(def.lightDirection.y, 0.0f) << "light from above";
  for (float c : def.background) {
    EXPECT_GE(c, 0.0f);
    EXPECT_LE(c, 1.0f);
  }
  EXPECT_EQ(def.glGetProcAddress, nullptr);
  EXPECT_EQ(def.engineCamera, 0) << "the look-at camera unless an engine's is asked for";
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(def.view[k], k % 5 == 0 ? 1.0f : 0.0f) << "identity view, element " << k;
    EXPECT_EQ(def.projection[k], k % 5 == 0 ? 1.0f : 0.0f) << "identity projection, element " << k;
  }
  EXPECT_EQ(def.depthConvention, SW_DEPTH_NEGATIVE_ONE_TO_ONE);
  EXPECT_EQ(def.sceneColourTexture, 0u);
  EXPECT_EQ(def.linearOutput, 0);
}

TEST_F(RenderValidation, ADefOfVersion010EndsBeforeTheEngineCameraAndStillDraws) {
  RENDER_TEST_REQUIRE_GL();
  // A binding written for 0.1.0 passes the shorter struct; what follows it must not be read.
  struct Padded {
    swRenderDef def;
    unsigned char poison[sizeof(swRenderDef)];
  } old;
  std::memset(&old, 0xFF, sizeof old);  // engineCamera and the rest would be garbage if read
  const swRenderDef current = swDefaultRenderDef();
  std::memcpy(&old.def, &current, offsetof(swRenderDef, engineCamera));
  old.def.structSize = uint32_t(offsetof(swRenderDef, engineCamera));
  std::vector<uint8_t> a(size_t(kW) * kH * 4, 0), b(size_t(kW) * kH * 4, 1);
  ASSERT_EQ(swWorld_RenderImage(w_.id, &old.def, kW, kH, a.data()), SW_OK) << swGetLastError();
  ASSERT_EQ(swWorld_RenderImage(w_.id, &current, kW, kH, b.data()), SW_OK) << swGetLastError();
  EXPECT_EQ(a, b) << "the short def draws as the default one";
}

TEST_F(RenderValidation, WithTheAutoCameraTheCameraFieldIsIgnored) {
  RENDER_TEST_REQUIRE_GL();
  swRenderDef def = swDefaultRenderDef();
  def.camera.eye.x = kNan;  // ignored: autoCamera is set
  def.camera.fovYDegrees = 0.0f;
  std::vector<uint8_t> image(size_t(kW) * kH * 4, 0xAB);
  EXPECT_EQ(swWorld_RenderImage(w_.id, &def, kW, kH, image.data()), SW_OK) << swGetLastError();
  EXPECT_LT(std::count(image.begin(), image.end(), uint8_t(0xAB)), long(image.size()) / 2) << "a picture was drawn";
}

}  // namespace
