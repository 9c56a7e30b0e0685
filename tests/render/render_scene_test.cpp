// A small faucet-on-sand frame (paper Fig. 6, a few thousand grains on the cpu backend), stepped
// until the water has wetted some grains, then looked at: the wet patch is a darker brown than the
// dry sand around it, and the falling water is drawn where its particles are.
#include "render_test_util.h"

namespace {

using namespace render_test;

constexpr int kW = 160, kH = 120;

TEST(RenderScene, AFaucetOnSandShowsWetShadesAndWaterWhereItIs) {
  RENDER_TEST_REQUIRE_GL();
  World w(SW_BACKEND_CPU, v3(0.4f, 0.3f, 0.4f), 20000);
  ASSERT_TRUE(w.ok()) << w.error;
  const float bedTop = 0.12f, R = 0.01f;
  const uint32_t grains = w.sand(v3(0.02f, 0.0f, 0.02f), v3(0.38f, bedTop, 0.38f));
  ASSERT_GE(grains, 1500u);
  swFaucetDef faucet = swDefaultFaucetDef();
  faucet.position = v3(0.2f, 0.24f, 0.2f);
  faucet.direction = v3(0.0f, -1.0f, 0.0f);
  faucet.speed = 1.0f;
  faucet.radius = 0.02f;
  faucet.rate = 1500.0f;
  swEmitterId emitter{};
  ASSERT_EQ(swWorld_CreateFaucet(w.id, &faucet, &emitter), SW_OK) << swGetLastError();
  swStats stats{};
  for (int frame = 0; frame < 60; ++frame) {
    ASSERT_EQ(swWorld_Step(w.id, 1.0f / 60.0f, 0), SW_OK) << swGetLastError();
    ASSERT_EQ(swWorld_GetStats(w.id, &stats), SW_OK);
    if (stats.wetCount + stats.overwetCount >= 40) break;
  }
  ASSERT_GE(stats.wetCount + stats.overwetCount, 40u) << "the water soaked into some grains";

  const swCamera cam = camera(v3(0.2f, 0.5f, 0.55f), v3(0.2f, 0.1f, 0.2f));
  const Projector projector(cam, kW, kH);
  const Image full = renderImage(w, renderDef(cam), kW, kH);
  const Image dryLook = renderImage(w, renderDef(cam, SW_RENDER_ALL & ~SW_RENDER_WATER), kW, kH);
  const World::State s = w.state();
  const float threshold = w.params().w_threshold;

  // Water: the pixel under each fluid particle in the air above the bed is bluish, and is not
  // without the water layer.
  int airborne = 0, bluish = 0, bluishWithout = 0;
  float top = 0.0f;
  for (size_t i = 0; i < s.phase.size(); ++i)
    if (s.phase[i] == SW_PHASE_SAND) top = std::max(top, s.positions[i][1]);
  for (size_t i = 0; i < s.phase.size(); ++i) {
    if (s.phase[i] != SW_PHASE_FLUID || s.positions[i][1] < top + 2.0f * R) continue;
    int column, row;
    if (!projector.pixel(Vec{s.positions[i][0], s.positions[i][1], s.positions[i][2]}, &column, &row)) continue;
    ++airborne;
    const Rgba p = full.at(column, row), q = dryLook.at(column, row);
    bluish += p.b > p.r + 15 ? 1 : 0;
    bluishWithout += q.b > q.r + 15 ? 1 : 0;
  }
  ASSERT_GE(airborne, 10) << "the stream is in the air";
  EXPECT_GE(bluish, airborne * 9 / 10) << "water is drawn where its particles are";
  EXPECT_LE(bluishWithout, airborne / 10) << "and only with the water layer";

  // Sand: grains of the top layer, wet ones against dry ones well away from any wet grain.
  std::vector<size_t> wet, dry;
  for (size_t i = 0; i < s.phase.size(); ++i) {
    if (s.phase[i] != SW_PHASE_SAND || s.positions[i][1] < top - R) continue;
    if (s.wetness[i] >= 0.3f * threshold) wet.push_back(i);
  }
  for (size_t i = 0; i < s.phase.size(); ++i) {
    if (s.phase[i] != SW_PHASE_SAND || s.positions[i][1] < top - R || s.wetness[i] > 0.0f) continue;
    bool far = true;
    for (size_t j = 0; j < s.phase.size() && far; ++j) {
      if (s.phase[j] != SW_PHASE_SAND || s.wetness[j] <= 0.0f) continue;
      const float dx = s.positions[i][0] - s.positions[j][0], dz = s.positions[i][2] - s.positions[j][2];
      far = dx * dx + dz * dz > 36.0f * R * R;
    }
    if (far) dry.push_back(i);
  }
  auto meanLuma = [&](const std::vector<size_t>& which, int* counted) {
    double sum = 0.0;
    *counted = 0;
    for (size_t i : which) {
      int column, row;
      if (!projector.pixel(Vec{s.positions[i][0], s.positions[i][1] + 0.8 * R, s.positions[i][2]}, &column, &row))
        continue;
      sum += dryLook.at(column, row).luma();
      ++*counted;
    }
    return *counted ? sum / *counted : 0.0;
  };
  int wetSeen = 0, drySeen = 0;
  const double wetLuma = meanLuma(wet, &wetSeen), dryLuma = meanLuma(dry, &drySeen);
  ASSERT_GE(wetSeen, 5) << "wet grains on the surface";
  ASSERT_GE(drySeen, 20) << "dry grains on the surface";
  EXPECT_GT(dryLuma, wetLuma + 20.0) << "two distinct shades: the wet patch is darker";
}

}  // namespace
