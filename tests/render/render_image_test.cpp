// swWorld_RenderImage looked at pixel by pixel: what is drawn where, in which shade, in front of
// what; on both backends (a gl world draws in its own context from its own buffers, a cpu world is
// copied into a headless context of the library's).
#include "render_test_util.h"

#include <EGL/egl.h>

#include <cstring>

namespace {

using namespace render_test;

constexpr int kW = 160, kH = 120;

class RenderImageTest : public ::testing::TestWithParam<swBackend> {
 protected:
  void SetUp() override { RENDER_TEST_REQUIRE_GL(); }
  // A world on this test's backend, or a skip (a failure under SANDWATER_GL_REQUIRED=1) where the
  // gl backend cannot start.
  std::unique_ptr<World> world(swVec3 domainMax = v3(0.4f, 0.3f, 0.4f)) {
    auto w = std::make_unique<World>(GetParam(), domainMax);
    if (!w->ok()) {
      if (glRequired()) ADD_FAILURE() << "SANDWATER_GL_REQUIRED=1 but: " << w->error;
      return nullptr;
    }
    return w;
  }
};

#define WORLD_OR_SKIP(name, ...)                          \
  auto name = world(__VA_ARGS__);                         \
  if (!name) GTEST_SKIP() << "no " << backendName(GetParam()) << " world here"

// Is (x, y) inside the convex polygon `corners` (in order)?
bool inside(const std::vector<std::array<double, 2>>& corners, double x, double y) {
  int sign = 0;
  for (size_t i = 0; i < corners.size(); ++i) {
    const auto& a = corners[i];
    const auto& b = corners[(i + 1) % corners.size()];
    const double c = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
    const int s = c > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    else if (s != sign) return false;
  }
  return true;
}

TEST_P(RenderImageTest, AnEmptyWorldShowsOnlyTheBackgroundAndTheGround) {
  WORLD_OR_SKIP(w);
  const swCamera cam = camera(v3(0.2f, 0.45f, 0.9f), v3(0.2f, 0.0f, 0.2f));
  const swRenderDef all = renderDef(cam);
  const Rgba background = backgroundPixel(all);

  const Image nothing = renderImage(*w, renderDef(cam, SW_RENDER_ALL & ~SW_RENDER_GROUND), kW, kH);
  int off = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) off += maxDifference(nothing.at(x, y), background) > 1 ? 1 : 0;
  EXPECT_EQ(off, 0) << "without the ground an empty world is all background";

  // With the ground: background outside the floor's outline, a grey floor inside it.
  const Image image = renderImage(*w, all, kW, kH);
  const Projector projector(cam, kW, kH);
  std::vector<std::array<double, 2>> floor;
  const double corners[4][2] = {{0, 0}, {0.4, 0}, {0.4, 0.4}, {0, 0.4}};
  for (const auto& c : corners) {
    double px, py;
    ASSERT_TRUE(projector.project(Vec{c[0], 0.0, c[1]}, &px, &py));
    floor.push_back({px, py});
  }
  int ground = 0, strayOutside = 0, notGrey = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Rgba p = image.at(x, y);
      const double cx = x + 0.5, cy = y + 0.5;
      // a pixel's width of slack around the outline, where coverage is partial
      bool nearEdge = false;
      for (int k = 0; k < 4 && !nearEdge; ++k)
        nearEdge = inside(floor, cx + (k & 1 ? 1.0 : -1.0), cy + (k & 2 ? 1.0 : -1.0)) != inside(floor, cx, cy);
      if (nearEdge) continue;
      if (inside(floor, cx, cy)) {
        ++ground;
        notGrey += (std::abs(p.r - p.g) > 6 || std::abs(p.g - p.b) > 8 || maxDifference(p, background) < 8) ? 1 : 0;
      } else {
        strayOutside += maxDifference(p, background) > 1 ? 1 : 0;
      }
    }
  EXPECT_GT(ground, kW * kH / 8) << "the floor fills a good part of the picture";
  EXPECT_EQ(strayOutside, 0) << "nothing but background outside the floor";
  EXPECT_EQ(notGrey, 0) << "the floor is grey and unlike the background";
}

TEST_P(RenderImageTest, PreWettedAndDrySandRenderMeasurablyDifferentBrowns) {
  WORLD_OR_SKIP(w);
  const float threshold = w->params().w_threshold, wMax = w->params().w_max;
  // Three strips of one bed, seen from straight above: dry, wet (at w_threshold), overwet (w_max).
  w->sand(v3(0.04f, 0.0f, 0.1f), v3(0.14f, 0.04f, 0.3f), 0.0f);
  w->sand(v3(0.16f, 0.0f, 0.1f), v3(0.24f, 0.04f, 0.3f), threshold);
  w->sand(v3(0.26f, 0.0f, 0.1f), v3(0.36f, 0.04f, 0.3f), wMax);
  const swCamera cam = camera(v3(0.2f, 0.6f, 0.2f), v3(0.2f, 0.0f, 0.2f), v3(0, 0, -1));
  const Image image = renderImage(*w, renderDef(cam), kW, kH);
  const Projector projector(cam, kW, kH);
  auto stripColour = [&](float x) {
    int column, row;
    EXPECT_TRUE(projector.pixel(Vec{x, 0.04, 0.2}, &column, &row));
    return image.meanAround(column, row, 4);
  };
  const Rgba dry = stripColour(0.09f), wet = stripColour(0.20f), overwet = stripColour(0.31f);
  for (const Rgba& c : {dry, wet, overwet}) {
    EXPECT_GT(c.r, c.g) << "brown: red over green";
    EXPECT_GT(c.g, c.b) << "brown: green over blue";
  }
  EXPECT_GT(dry.luma(), wet.luma() + 30.0) << "wet sand is darker than dry";
  EXPECT_GT(wet.luma(), overwet.luma() + 15.0) << "overwet sand is darker than wet";
  EXPECT_GT(dry.luma(), 120.0) << "dry sand is light";
}

TEST_P(RenderImageTest, TheNearerGrainHidesTheFartherOneWhateverTheDrawOrder) {
  // Two grains on the view axis: a dry one in front of an overwet one, added in both orders.
  const swCamera cam = camera(v3(0.2f, 0.1f, 0.39f), v3(0.2f, 0.1f, 0.0f));
  const swRenderDef def = renderDef(cam, SW_RENDER_SAND);
  const swVec3 nearAt = v3(0.2f, 0.1f, 0.25f), farAt = v3(0.2f, 0.1f, 0.15f);
  const float wMax = 1.0f;
  auto centre = [&](const std::vector<std::pair<swVec3, float>>& grains) {
    auto w = world();
    if (!w) return Rgba{-1, -1, -1, -1};
    for (const auto& g : grains) w->grain(g.first, g.second);
    return renderImage(*w, def, kW, kH).meanAround(kW / 2, kH / 2, 1);
  };
  const Rgba nearAlone = centre({{nearAt, 0.0f}});
  if (nearAlone.r < 0) GTEST_SKIP() << "no " << backendName(GetParam()) << " world here";
  const Rgba farAlone = centre({{farAt, wMax}});
  const Rgba nearFirst = centre({{nearAt, 0.0f}, {farAt, wMax}});
  const Rgba farFirst = centre({{farAt, wMax}, {nearAt, 0.0f}});
  ASSERT_GT(nearAlone.luma(), farAlone.luma() + 60.0) << "the two grains' shades must differ for this test";
  for (const Rgba& both : {nearFirst, farFirst}) {
    EXPECT_LE(maxDifference(both, nearAlone), 12) << "the nearer (dry) grain is seen";
    EXPECT_GT(maxDifference(both, farAlone), 50) << "not the farther (overwet) one";
  }
}

TEST_P(RenderImageTest, IntersectingGrainsMeetWhereTheirSurfacesCross) {
  // Grain B sits 0.3 radius behind grain A and one radius to the side, so the two spheres
  // intersect. Near B's centre line B's surface is nearer the eye although A's centre is nearer:
  // only a per-pixel sphere depth (not the sprite's) shows B there.
  const swCamera cam = camera(v3(0.205f, 0.1f, 0.31f), v3(0.205f, 0.1f, 0.0f));  // close: a radius is ~25 px
  const swRenderDef def = renderDef(cam, SW_RENDER_SAND);
  const float R = 0.01f;
  const swVec3 aAt = v3(0.2f, 0.1f, 0.25f), bAt = v3(0.2f + R, 0.1f, 0.25f - 0.3f * R);
  auto picture = [&](bool a, bool b, bool bFirst, std::vector<float>* radii) {
    auto w = world();
    if (!w) return Image();
    if (b && bFirst) w->grain(bAt, 1.0f);
    if (a) w->grain(aAt, 0.0f);
    if (b && !bFirst) w->grain(bAt, 1.0f);
    if (radii) *radii = w->state().radius;
    return renderImage(*w, def, kW, kH);
  };
  std::vector<float> radii;
  const Image both = picture(true, true, false, &radii);
  if (both.rgba.empty()) GTEST_SKIP() << "no " << backendName(GetParam()) << " world here";
  const Image bothSwapped = picture(true, true, true, nullptr);
  const Image aAlone = picture(true, false, false, nullptr), bAlone = picture(false, true, false, nullptr);
  ASSERT_EQ(radii.size(), 2u);
  const double ra = radii[0], rb = radii[1];  // A is added first here; wet B is a little smaller
  const Projector projector(cam, kW, kH);
  // Along the centre row: pixels where both spheres are hit, B's surface clearly nearer.
  int row = 0, column = 0, checked = 0;
  ASSERT_TRUE(projector.pixel(vec(aAt), &column, &row));
  for (int x = 0; x < kW; ++x) {
    const Vec d = projector.ray(x + 0.5, row + 0.5);
    const double ta = hitSphere(projector.eye(), d, vec(aAt), ra), tb = hitSphere(projector.eye(), d, vec(bAt), rb);
    if (ta < 0 || tb < 0 || tb > ta - 0.1 * R) continue;
    for (const Image* image : {&both, &bothSwapped}) {
      EXPECT_LE(maxDifference(image->at(x, row), bAlone.at(x, row)), 12) << "column " << x << ": B in front";
      EXPECT_GT(maxDifference(image->at(x, row), aAlone.at(x, row)), 40) << "column " << x;
    }
    ++checked;
  }
  EXPECT_GE(checked, 2) << "pixels where the nearer surface belongs to the farther grain";
}

TEST_P(RenderImageTest, CollidersAreDrawnAsShadedSolids) {
  WORLD_OR_SKIP(w);
  w->collider(SW_SHAPE_BOX, v3(0.1f, 0.08f, 0.2f), v3(0.04f, 0.03f, 0.05f), 0, 0);
  w->collider(SW_SHAPE_SPHERE, v3(0.22f, 0.06f, 0.2f), v3(0, 0, 0), 0.04f, 0);
  w->collider(SW_SHAPE_CAPSULE, v3(0.32f, 0.08f, 0.2f), v3(0, 0, 0), 0.02f, 0.04f);
  const swCamera cam = camera(v3(0.2f, 0.3f, 0.75f), v3(0.2f, 0.05f, 0.2f));
  const Projector projector(cam, kW, kH);
  const Image with = renderImage(*w, renderDef(cam), kW, kH);
  const Image without = renderImage(*w, renderDef(cam, SW_RENDER_ALL & ~SW_RENDER_COLLIDERS), kW, kH);
  const Vec centres[3] = {{0.1, 0.08, 0.25}, {0.22, 0.06, 0.24}, {0.32, 0.08, 0.22}};  // on the front faces
  for (const Vec& c : centres) {
    int column, row;
    ASSERT_TRUE(projector.pixel(c, &column, &row));
    const Rgba p = with.meanAround(column, row, 1), q = without.meanAround(column, row, 1);
    EXPECT_GT(maxDifference(p, q), 12) << "a collider is drawn at (" << c.x << ", " << c.y << ", " << c.z << ")";
    EXPECT_GE(p.b, p.r) << "colliders are a cool grey";
  }
  // The box's top (facing the light) and its front are shaded differently.
  int topColumn, topRow, frontColumn, frontRow;
  ASSERT_TRUE(projector.pixel(Vec{0.1, 0.11, 0.2}, &topColumn, &topRow));
  ASSERT_TRUE(projector.pixel(Vec{0.1, 0.07, 0.25}, &frontColumn, &frontRow));
  EXPECT_GT(std::abs(with.meanAround(topColumn, topRow - 1, 0).luma() - with.meanAround(frontColumn, frontRow, 1).luma()), 5.0);
}

TEST_P(RenderImageTest, APlaneColliderIsDrawnAcrossTheDomain) {
  WORLD_OR_SKIP(w);
  swColliderDef def = swDefaultColliderDef();
  def.shape = SW_SHAPE_PLANE;
  def.position = v3(0.2f, 0.1f, 0.2f);
  const float s = std::sqrt(0.5f);
  def.rotation = swQuat{s * 0.2f, 0.0f, 0.0f, s};  // tilted a little about x (normalised on use)
  swColliderId plane{};
  ASSERT_EQ(swWorld_CreateCollider(w->id, &def, &plane), SW_OK) << swGetLastError();
  const swCamera cam = camera(v3(0.2f, 0.5f, 0.6f), v3(0.2f, 0.1f, 0.2f));
  const Image with = renderImage(*w, renderDef(cam), kW, kH);
  const Image without = renderImage(*w, renderDef(cam, SW_RENDER_ALL & ~SW_RENDER_COLLIDERS), kW, kH);
  int covered = 0;
  for (int y = kH / 4; y < 3 * kH / 4; ++y)
    for (int x = kW / 4; x < 3 * kW / 4; ++x) {
      const Rgba p = with.at(x, y);
      covered += (p.b > p.r + 10 && maxDifference(p, without.at(x, y)) > 12) ? 1 : 0;
    }
  EXPECT_EQ(covered, (kW / 2) * (kH / 2)) << "the plane's face covers the middle of the picture";
}

TEST_P(RenderImageTest, AmbientOcclusionDarkensTheFloorBesideASandBlock) {
  WORLD_OR_SKIP(w);
  w->sand(v3(0.12f, 0.0f, 0.12f), v3(0.28f, 0.08f, 0.28f));
  const swCamera cam = camera(v3(0.2f, 0.35f, 0.7f), v3(0.2f, 0.0f, 0.2f));
  const Projector projector(cam, kW, kH);
  const Image with = renderImage(*w, renderDef(cam), kW, kH);
  const Image without = renderImage(*w, renderDef(cam, SW_RENDER_ALL & ~SW_RENDER_SSAO), kW, kH);
  int column, row;
  ASSERT_TRUE(projector.pixel(Vec{0.2, 0.0, 0.29}, &column, &row));  // the floor just in front of the block
  const double darkening = without.meanAround(column, row + 1, 1).luma() - with.meanAround(column, row + 1, 1).luma();
  EXPECT_GT(darkening, 4.0) << "occlusion where the floor meets the sand";
  ASSERT_TRUE(projector.pixel(Vec{0.05, 0.0, 0.38}, &column, &row));  // open floor, far from the block
  EXPECT_LE(std::abs(without.meanAround(column, row, 1).luma() - with.meanAround(column, row, 1).luma()), 2.0)
      << "none on open floor";
}

TEST_P(RenderImageTest, WaterIsDrawnAsABluishSurfaceWhereTheFluidIs) {
  WORLD_OR_SKIP(w);
  w->sand(v3(0.02f, 0.0f, 0.02f), v3(0.38f, 0.04f, 0.38f));
  w->water(v3(0.14f, 0.1f, 0.14f), v3(0.26f, 0.18f, 0.26f));  // a block of water floating over the bed
  const swCamera cam = camera(v3(0.2f, 0.4f, 0.75f), v3(0.2f, 0.1f, 0.2f));
  const Projector projector(cam, kW, kH);
  const Image with = renderImage(*w, renderDef(cam), kW, kH);
  const Image without = renderImage(*w, renderDef(cam, SW_RENDER_ALL & ~SW_RENDER_WATER), kW, kH);
  int column, row;
  ASSERT_TRUE(projector.pixel(Vec{0.2, 0.14, 0.26}, &column, &row));
  const Rgba water = with.meanAround(column, row, 2), sand = without.meanAround(column, row, 2);
  EXPECT_GT(water.b, water.r + 20) << "water is bluish";
  EXPECT_LT(sand.b, sand.r) << "what is behind it is sand";
}

TEST_P(RenderImageTest, TheSameStateGivesTheSamePicture) {
  WORLD_OR_SKIP(w);
  w->sand(v3(0.1f, 0.0f, 0.1f), v3(0.3f, 0.06f, 0.3f), 0.2f);
  w->water(v3(0.15f, 0.1f, 0.15f), v3(0.25f, 0.15f, 0.25f));
  swRenderDef def = swDefaultRenderDef();
  const Image a = renderImage(*w, def, kW, kH), b = renderImage(*w, def, kW, kH);
  EXPECT_EQ(a.rgba, b.rgba);
  const Image wide = renderImage(*w, def, 2 * kW, kH);  // another size in between, then the first again
  const Image c = renderImage(*w, def, kW, kH);
  EXPECT_EQ(a.rgba, c.rgba);
  EXPECT_EQ(wide.rgba.size(), size_t(2 * kW * kH * 4));
}

INSTANTIATE_TEST_SUITE_P(Backends, RenderImageTest, ::testing::Values(SW_BACKEND_CPU, SW_BACKEND_GL),
                         [](const ::testing::TestParamInfo<swBackend>& info) { return backendName(info.param); });

// The auto camera frames the whole domain.
TEST(RenderCamera, TheAutoCameraFramesTheDomain) {
  World w(SW_BACKEND_CPU, v3(0.8f, 0.5f, 0.6f));
  ASSERT_TRUE(w.ok()) << w.error;
  for (float aspect : {4.0f / 3.0f, 16.0f / 9.0f, 0.5f}) {
    swCamera cam{};
    ASSERT_EQ(swWorld_GetAutoCamera(w.id, aspect, &cam), SW_OK) << swGetLastError();
    EXPECT_FLOAT_EQ(cam.fovYDegrees, 40.0f);
    EXPECT_GT(cam.eye.y, cam.target.y) << "from above";
    EXPECT_GT(cam.eye.z, cam.target.z) << "and in front (+z)";
    const int h = 300, width = int(std::lround(h * aspect));
    const Projector projector(cam, width, h);
    double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
    for (int k = 0; k < 8; ++k) {
      double x, y;
      ASSERT_TRUE(projector.project(Vec{k & 1 ? 0.8 : 0.0, k & 2 ? 0.5 : 0.0, k & 4 ? 0.6 : 0.0}, &x, &y));
      minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
    }
    EXPECT_GE(minX, 0.0);
    EXPECT_LE(maxX, width);
    EXPECT_GE(minY, 0.0);
    EXPECT_LE(maxY, h);
    EXPECT_GT(std::max((maxX - minX) / width, (maxY - minY) / h), 0.85) << "the box fills the picture on one axis";
  }
}

}  // namespace
