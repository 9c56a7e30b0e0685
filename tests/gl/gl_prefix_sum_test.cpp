// The compute prefix sum equals the CPU's exclusive scan, for every length the grid will meet.
#include <cstdint>
#include <random>
#include <vector>

#include "backends/gl/gl_compute.h"
#include "backends/gl/shaders/bindings.h"
#include "gl_test_util.h"

namespace sw::gl::test {
namespace {

std::vector<uint32_t> randomCounts(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<uint32_t> count(0, 40);  // particles per cell, as in a dense grid
  std::vector<uint32_t> v(n);
  for (auto& x : v) x = count(rng);
  return v;
}

std::vector<uint32_t> cpuExclusiveScan(const std::vector<uint32_t>& in, uint32_t* total) {
  std::vector<uint32_t> out(in.size());
  uint32_t sum = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    out[i] = sum;
    sum += in[i];
  }
  *total = sum;
  return out;
}

size_t firstMismatch(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return i;
  return a.size();
}

class GlPrefixSumTest : public GlTest, public ::testing::WithParamInterface<uint32_t> {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    std::string error;
    ASSERT_TRUE(scan_.init(gl(), &error)) << error;
  }
  void TearDown() override {
    scan_ = GlPrefixSum();  // its buffers go before the context
    GlTest::TearDown();
  }
  uint32_t readTotal() {
    uint32_t total = 0;
    gl().BindBuffer(GL_SHADER_STORAGE_BUFFER, scan_.totalBuffer());
    gl().GetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, 4, &total);  // the total is the buffer's first uint
    gl().BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    return total;
  }
  GlPrefixSum scan_;
};

TEST_P(GlPrefixSumTest, EqualsTheCpuExclusiveScan) {
  const uint32_t n = GetParam();
  const std::vector<uint32_t> counts = randomCounts(n, 1234u + n);
  uint32_t expectedTotal = 0;
  const std::vector<uint32_t> expected = cpuExclusiveScan(counts, &expectedTotal);

  GlBuffer in, out;
  in.allocate(gl(), n * sizeof(uint32_t), counts.data());
  const std::vector<uint32_t> poison(n, 0xDEADBEEFu);
  out.allocate(gl(), n * sizeof(uint32_t), poison.data());
  scan_.scan(in.id(), out.id(), n);
  std::vector<uint32_t> result(n);
  out.download(0, n * sizeof(uint32_t), result.data());
  ASSERT_EQ(gl().GetError(), GL_NO_ERROR);

  const size_t bad = firstMismatch(result, expected);
  ASSERT_EQ(bad, result.size()) << "first mismatch at " << bad << " of " << n << ": gl " << result[bad]
                                << ", cpu " << expected[bad];
  if (n > 0) {
    EXPECT_EQ(readTotal(), expectedTotal);
  } else {
    EXPECT_EQ(scan_.totalBuffer(), 0u);
  }
  std::vector<uint32_t> inputAfter(n);
  in.download(0, n * sizeof(uint32_t), inputAfter.data());
  EXPECT_EQ(inputAfter, counts) << "the input is left alone";
}

INSTANTIATE_TEST_SUITE_P(Lengths, GlPrefixSumTest,
                         ::testing::Values(0u, 1u, 15u, 16u, 17u, 63u, 64u, 65u, 1000u, 1023u, 1024u, 1025u, 262144u,
                                           262145u, 65536u + 3u, 1000000u),
                         [](const ::testing::TestParamInfo<uint32_t>& p) { return "n" + std::to_string(p.param); });

TEST_F(GlPrefixSumTest, WorksInPlaceAndWrapsLikeUint32) {
  const uint32_t n = 100003;
  std::vector<uint32_t> counts = randomCounts(n, 7);
  counts[10] = 0xFFFFFFF0u;  // the running sum wraps modulo 2^32, as on the CPU
  uint32_t expectedTotal = 0;
  const std::vector<uint32_t> expected = cpuExclusiveScan(counts, &expectedTotal);
  GlBuffer data;
  data.allocate(gl(), n * sizeof(uint32_t), counts.data());
  scan_.scan(data.id(), data.id(), n);
  std::vector<uint32_t> result(n);
  data.download(0, n * sizeof(uint32_t), result.data());
  const size_t bad = firstMismatch(result, expected);
  ASSERT_EQ(bad, result.size()) << "first mismatch at " << bad << ": gl " << result[bad] << ", cpu " << expected[bad];
  EXPECT_EQ(readTotal(), expectedTotal);
}

// More blocks than one dispatch may have work groups (65535), so the scan splits its dispatches.
TEST_F(GlPrefixSumTest, MoreBlocksThanOneDispatchAllows) {
  const uint32_t n = 65535u * uint32_t(SW_SCAN_BLOCK_SIZE) + 777u;
  std::vector<uint32_t> counts = randomCounts(n, 5);
  uint32_t expectedTotal = 0;
  const std::vector<uint32_t> expected = cpuExclusiveScan(counts, &expectedTotal);
  GlBuffer data;
  data.allocate(gl(), n * sizeof(uint32_t), counts.data());
  counts = {};
  scan_.scan(data.id(), data.id(), n);
  std::vector<uint32_t> result(n);
  data.download(0, n * sizeof(uint32_t), result.data());
  ASSERT_EQ(gl().GetError(), GL_NO_ERROR);
  const size_t bad = firstMismatch(result, expected);
  ASSERT_EQ(bad, result.size()) << "first mismatch at " << bad << ": gl " << result[bad] << ", cpu " << expected[bad];
  EXPECT_EQ(readTotal(), expectedTotal);
}

// Repeated scans of the same input agree bit for bit (timings belong in the benchmark program).
TEST_F(GlPrefixSumTest, OneMillionRepeatedScansAreIdentical) {
  const uint32_t n = 1000000;
  const std::vector<uint32_t> counts = randomCounts(n, 99);
  GlBuffer in, out;
  in.allocate(gl(), n * sizeof(uint32_t), counts.data());
  out.allocate(gl(), n * sizeof(uint32_t));
  scan_.scan(in.id(), out.id(), n);
  std::vector<uint32_t> first(n), again(n);
  out.download(0, n * sizeof(uint32_t), first.data());
  for (int i = 0; i < 10; ++i) scan_.scan(in.id(), out.id(), n);
  out.download(0, n * sizeof(uint32_t), again.data());
  EXPECT_EQ(first, again);
}

}  // namespace
}  // namespace sw::gl::test
