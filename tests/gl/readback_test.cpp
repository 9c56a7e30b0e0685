// Asynchronous read-back through the public C API (swWorld_RequestReadback, swWorld_PollReadback,
// swWorld_CopyReadback): what lands is, buffer for buffer, what swWorld_MapBuffer gave at the
// request, packed; the world goes on stepping meanwhile; two are in flight at most and land in
// order; bad calls are refused and change nothing. On cpu, on gl with its own context, and on gl in
// the test's context (whose copy-buffer bindings must stay as the test left them).
#include <gtest/gtest.h>
#include <sandwater/sandwater.h>

#include <EGL/egl.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "gl_test_util.h"

namespace {

constexpr swBufferType kAll[] = {SW_BUFFER_POSITIONS, SW_BUFFER_VELOCITIES, SW_BUFFER_WETNESS, SW_BUFFER_RADIUS,
                                 SW_BUFFER_PHASE,     SW_BUFFER_IDS,        SW_BUFFER_ANGULAR_VELOCITIES};
constexpr uint32_t kAllMask = (1u << SW_BUFFER_COUNT_) - 2u;

uint32_t packedSize(swBufferType t) {
  return t == SW_BUFFER_POSITIONS || t == SW_BUFFER_VELOCITIES || t == SW_BUFFER_ANGULAR_VELOCITIES ? 12
         : t == SW_BUFFER_PHASE                                                                      ? 1
                                                                                                     : 4;
}

// Every buffer, packed, as swWorld_MapBuffer shows it now.
std::vector<std::vector<uint8_t>> mapped(swWorldId w) {
  std::vector<std::vector<uint8_t>> out(SW_BUFFER_COUNT_);
  for (swBufferType t : kAll) {
    swBufferView v{};
    EXPECT_EQ(swWorld_MapBuffer(w, t, &v), SW_OK) << swGetLastError();
    const uint32_t size = packedSize(t);
    out[t].resize(size_t(v.count) * size);
    for (uint32_t i = 0; i < v.count; ++i)
      std::memcpy(out[t].data() + size_t(i) * size, static_cast<const uint8_t*>(v.data) + size_t(i) * v.stride, size);
    EXPECT_EQ(swWorld_UnmapBuffer(w, t), SW_OK);
  }
  return out;
}

// Polls until a read-back lands (a few seconds at most: llvmpipe may be busy with other tests).
bool pollUntilLanded(swWorldId w, swReadbackInfo* info) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < until) {
    int landed = -1;
    info->structSize = sizeof *info;
    EXPECT_EQ(swWorld_PollReadback(w, info, &landed), SW_OK) << swGetLastError();
    if (landed == 1) return true;
    EXPECT_EQ(landed, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

void expectLandedIs(swWorldId w, const std::vector<std::vector<uint8_t>>& expected, uint32_t count) {
  for (swBufferType t : kAll) {
    uint32_t n = 0;
    ASSERT_EQ(swWorld_CopyReadback(w, t, nullptr, 0, &n), SW_OK) << swGetLastError();
    ASSERT_EQ(n, count);
    std::vector<uint8_t> got(size_t(n) * packedSize(t) + 1, 0xCD);
    ASSERT_EQ(swWorld_CopyReadback(w, t, got.data(), n, &n), SW_OK) << swGetLastError();
    EXPECT_EQ(got.back(), 0xCD) << "buffer " << t << ": nothing written past the count";
    got.pop_back();
    EXPECT_EQ(got, expected[t]) << "buffer " << t << " is what swWorld_MapBuffer gave at the request";
  }
}

enum class Where { Cpu, GlOwn, GlCurrent };

class ReadbackTest : public sw::gl::test::GlTest, public ::testing::WithParamInterface<Where> {
 protected:
  void SetUp() override {
    if (GetParam() != Where::Cpu) {
      GlTest::SetUp();  // the test's context, current (GlCurrent hands it to the world)
      if (IsSkipped() || HasFatalFailure()) return;
    }
    swWorldDef def = swDefaultWorldDef();
    def.backend = GetParam() == Where::Cpu ? SW_BACKEND_CPU : SW_BACKEND_GL;
    def.glContext = GetParam() == Where::GlCurrent ? SW_GL_CONTEXT_CURRENT : SW_GL_CONTEXT_OWN;
    def.domainMax = swVec3{0.3f, 0.3f, 0.3f};
    def.maxParticles = 4000;
    def.threadCount = 1;
    ASSERT_EQ(swCreateWorld(&def, &world_), SW_OK) << swGetLastError();
    swBoxDef sand = swDefaultBoxDef();
    sand.lo = swVec3{0.05f, 0.0f, 0.05f};
    sand.hi = swVec3{0.2f, 0.06f, 0.2f};
    sand.wetness = 0.1f;
    ASSERT_EQ(swWorld_AddSandBox(world_, &sand, nullptr), SW_OK) << swGetLastError();
    swBoxDef water = swDefaultBoxDef();
    water.lo = swVec3{0.08f, 0.1f, 0.08f};
    water.hi = swVec3{0.16f, 0.16f, 0.16f};
    ASSERT_EQ(swWorld_AddWaterBox(world_, &water, nullptr), SW_OK) << swGetLastError();
    ASSERT_EQ(swWorld_Step(world_, 1.0f / 60.0f, 0), SW_OK) << swGetLastError();
  }
  void TearDown() override {
    if (world_.index1) EXPECT_EQ(swDestroyWorld(world_), SW_OK);
    GlTest::TearDown();
  }
  swStats stats() const {
    swStats s{};
    EXPECT_EQ(swWorld_GetStats(world_, &s), SW_OK);
    return s;
  }
  swWorldId world_{};
};

TEST_P(ReadbackTest, WhatLandsIsTheStateAtTheRequestWhileTheWorldStepsOn) {
  swReadbackInfo info{};
  info.structSize = sizeof info;
  int landed = -1;
  ASSERT_EQ(swWorld_PollReadback(world_, &info, &landed), SW_OK);
  EXPECT_EQ(landed, 0);
  EXPECT_EQ(info.bufferMask, 0u) << "nothing has landed yet";
  EXPECT_EQ(info.landed, 0u);
  uint32_t n = 0;
  EXPECT_EQ(swWorld_CopyReadback(world_, SW_BUFFER_POSITIONS, nullptr, 0, &n), SW_ERROR_NOT_READY);

  const auto atRequest = mapped(world_);
  const swStats before = stats();
  ASSERT_EQ(swWorld_RequestReadback(world_, kAllMask), SW_OK) << swGetLastError();
  ASSERT_EQ(swWorld_Step(world_, 1.0f / 60.0f, 0), SW_OK) << "the world steps on with a read-back in flight";
  ASSERT_EQ(swWorld_Step(world_, 1.0f / 60.0f, 0), SW_OK);
  EXPECT_NE(mapped(world_)[SW_BUFFER_POSITIONS], atRequest[SW_BUFFER_POSITIONS]) << "the grains moved meanwhile";
  ASSERT_TRUE(pollUntilLanded(world_, &info));
  EXPECT_EQ(info.bufferMask, kAllMask);
  EXPECT_EQ(info.particleCount, before.particleCount);
  EXPECT_EQ(info.time, before.time) << "the time of the request";
  EXPECT_EQ(info.inFlight, 0u);
  EXPECT_EQ(info.landed, 1u);
  expectLandedIs(world_, atRequest, before.particleCount);
  // The current one stays until another lands.
  ASSERT_EQ(swWorld_PollReadback(world_, &info, &landed), SW_OK);
  EXPECT_EQ(landed, 0);
  EXPECT_EQ(info.landed, 1u);
  expectLandedIs(world_, atRequest, before.particleCount);
}

TEST_P(ReadbackTest, TwoAreInFlightAtMostAndTheyLandInOrder) {
  const auto first = mapped(world_);
  const double t1 = stats().time;
  ASSERT_EQ(swWorld_RequestReadback(world_, 1u << SW_BUFFER_POSITIONS), SW_OK) << swGetLastError();
  ASSERT_EQ(swWorld_Step(world_, 1.0f / 60.0f, 0), SW_OK);
  const auto second = mapped(world_);
  const double t2 = stats().time;
  ASSERT_EQ(swWorld_RequestReadback(world_, (1u << SW_BUFFER_POSITIONS) | (1u << SW_BUFFER_IDS)), SW_OK);
  EXPECT_EQ(swWorld_RequestReadback(world_, 1u << SW_BUFFER_POSITIONS), SW_ERROR_NOT_READY) << "a third is refused";
  EXPECT_NE(std::string(swGetLastError()).find("two read-backs"), std::string::npos) << swGetLastError();
  swReadbackInfo info{};
  ASSERT_TRUE(pollUntilLanded(world_, &info));
  EXPECT_EQ(info.time, t1);
  EXPECT_EQ(info.bufferMask, 1u << SW_BUFFER_POSITIONS);
  EXPECT_EQ(info.inFlight, 1u) << "the refused third queued nothing";
  uint32_t n = 0;
  std::vector<uint8_t> got(first[SW_BUFFER_POSITIONS].size());
  ASSERT_EQ(swWorld_CopyReadback(world_, SW_BUFFER_POSITIONS, got.data(), info.particleCount, &n), SW_OK);
  EXPECT_EQ(got, first[SW_BUFFER_POSITIONS]);
  EXPECT_EQ(swWorld_CopyReadback(world_, SW_BUFFER_IDS, nullptr, 0, &n), SW_ERROR_NOT_MAPPED) << "not in the first";
  ASSERT_TRUE(pollUntilLanded(world_, &info));
  EXPECT_EQ(info.time, t2);
  EXPECT_EQ(info.inFlight, 0u);
  EXPECT_EQ(info.landed, 2u);
  ASSERT_EQ(swWorld_CopyReadback(world_, SW_BUFFER_POSITIONS, got.data(), info.particleCount, &n), SW_OK);
  EXPECT_EQ(got, second[SW_BUFFER_POSITIONS]);
  std::vector<uint8_t> ids(second[SW_BUFFER_IDS].size());
  ASSERT_EQ(swWorld_CopyReadback(world_, SW_BUFFER_IDS, ids.data(), info.particleCount, &n), SW_OK);
  EXPECT_EQ(ids, second[SW_BUFFER_IDS]);
  // A world destroyed with a read-back in flight lets it go.
  ASSERT_EQ(swWorld_RequestReadback(world_, kAllMask), SW_OK);
}

TEST_P(ReadbackTest, BadCallsAreRefusedAndChangeNothing) {
  const auto before = mapped(world_);
  swReadbackInfo info{};
  info.structSize = sizeof info;
  EXPECT_EQ(swWorld_RequestReadback(world_, 0), SW_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(swWorld_RequestReadback(world_, 1u), SW_ERROR_INVALID_ARGUMENT) << "bit 0 is no buffer";
  EXPECT_EQ(swWorld_RequestReadback(world_, 1u << SW_BUFFER_COUNT_), SW_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(swWorld_RequestReadback(swWorldId{}, kAllMask), SW_ERROR_STALE_ID);
  swBufferView v{};
  ASSERT_EQ(swWorld_MapBuffer(world_, SW_BUFFER_WETNESS, &v), SW_OK);
  EXPECT_EQ(swWorld_RequestReadback(world_, kAllMask), SW_ERROR_BUFFER_MAPPED);
  ASSERT_EQ(swWorld_UnmapBuffer(world_, SW_BUFFER_WETNESS), SW_OK);
  EXPECT_EQ(swWorld_PollReadback(world_, nullptr, nullptr), SW_ERROR_NULL_POINTER);
  info.structSize = 3;
  EXPECT_EQ(swWorld_PollReadback(world_, &info, nullptr), SW_ERROR_INVALID_ARGUMENT);
  info.structSize = sizeof info;
  ASSERT_EQ(swWorld_PollReadback(world_, &info, nullptr), SW_OK);
  EXPECT_EQ(info.inFlight, 0u) << "nothing was queued by the refused requests";
  ASSERT_EQ(swWorld_RequestReadback(world_, 1u << SW_BUFFER_RADIUS), SW_OK);
  ASSERT_TRUE(pollUntilLanded(world_, &info));
  uint32_t n = 0;
  EXPECT_EQ(swWorld_CopyReadback(world_, SW_BUFFER_RADIUS, nullptr, 0, nullptr), SW_ERROR_NULL_POINTER);
  EXPECT_EQ(swWorld_CopyReadback(world_, swBufferType(0), nullptr, 0, &n), SW_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(swWorld_CopyReadback(world_, SW_BUFFER_COUNT_, nullptr, 0, &n), SW_ERROR_INVALID_ARGUMENT);
  std::vector<uint8_t> small(4, 0xEE);
  EXPECT_EQ(swWorld_CopyReadback(world_, SW_BUFFER_RADIUS, small.data(), 1, &n), SW_ERROR_CAPACITY);
  EXPECT_EQ(small, std::vector<uint8_t>(4, 0xEE)) << "nothing copied";
  EXPECT_EQ(mapped(world_), before) << "the world is as it was";
}

TEST_P(ReadbackTest, TheCallersCopyBufferBindingsAreKept) {
  if (GetParam() != Where::GlCurrent) GTEST_SKIP() << "only a world in the test's context touches its bindings";
  const sw::gl::GlFunctions& g = gl();
  sw::gl::GLuint buffers[2] = {0, 0};
  g.GenBuffers(2, buffers);
  g.BindBuffer(sw::gl::GL_COPY_READ_BUFFER, buffers[0]);
  g.BindBuffer(sw::gl::GL_COPY_WRITE_BUFFER, buffers[1]);
  ASSERT_EQ(swWorld_RequestReadback(world_, kAllMask), SW_OK) << swGetLastError();
  sw::gl::GLint readBinding = 0, writeBinding = 0;
  g.GetIntegerv(sw::gl::GL_COPY_READ_BUFFER, &readBinding);
  g.GetIntegerv(sw::gl::GL_COPY_WRITE_BUFFER, &writeBinding);
  EXPECT_EQ(sw::gl::GLuint(readBinding), buffers[0]);
  EXPECT_EQ(sw::gl::GLuint(writeBinding), buffers[1]);
  swReadbackInfo info{};
  ASSERT_TRUE(pollUntilLanded(world_, &info));
  g.DeleteBuffers(2, buffers);
}

INSTANTIATE_TEST_SUITE_P(Backends, ReadbackTest, ::testing::Values(Where::Cpu, Where::GlOwn, Where::GlCurrent),
                         [](const auto& info) {
                           return std::string(info.param == Where::Cpu     ? "cpu"
                                              : info.param == Where::GlOwn ? "glOwnContext"
                                                                           : "glInTheTestsContext");
                         });

}  // namespace
