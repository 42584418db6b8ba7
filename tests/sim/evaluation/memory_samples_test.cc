// MemorySamples: the second half's RSS growth and the part of it the recording does not explain, and that
// ResidentSetBytes reads a plausible figure on Linux.
#include "sim/evaluation/memory_samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace simloc::sim {
namespace {

TEST(MemorySamplesTest, GrowthOfTheSecondHalfBeyondTheRecording) {
  MemorySamples m(60.0);
  EXPECT_TRUE(m.Due(0.0));
  // RSS 100 MB growing 2 MB per minute, of which the recording explains 1.5 MB per minute.
  for (int k = 0; k <= 60; ++k) {
    const double t = 60.0 * k;
    if (k > 0) {
      EXPECT_FALSE(m.Due(t - 1.0));
      EXPECT_TRUE(m.Due(t));
    }
    m.Add({t, static_cast<std::size_t>((100 + 2.0 * k) * 1e6), static_cast<std::size_t>(1.5 * k * 1e6)});
  }
  // Mid-run: the sample at 1800 s (k = 30); the second half grew 60 MB, 45 MB of it recording.
  EXPECT_NEAR(m.RssGrowthSecondHalfMb(), 60.0, 1e-6);
  EXPECT_NEAR(m.UnexplainedGrowthSecondHalfMb(), 15.0, 1e-6);
}

TEST(MemorySamplesTest, TooFewSamplesAreNotMeasured) {
  MemorySamples m;
  EXPECT_TRUE(std::isnan(m.UnexplainedGrowthSecondHalfMb()));
  m.Add({0.0, 1000000, 0});
  EXPECT_TRUE(std::isnan(m.RssGrowthSecondHalfMb()));
}

TEST(MemorySamplesTest, ResidentSetGrowsWhenMemoryIsTouched) {
  const std::size_t before = ResidentSetBytes();
  ASSERT_GT(before, 1000000u);  // a test binary holds more than 1 MB
  std::vector<char> block(64u << 20, 1);  // 64 MB, every page touched
  const std::size_t after = ResidentSetBytes();
  EXPECT_GT(after, before + (48u << 20)) << static_cast<int>(block[12345]);
}

}  // namespace
}  // namespace simloc::sim
