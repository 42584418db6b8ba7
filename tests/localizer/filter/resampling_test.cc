// Low-variance resampling: unbiased copy counts over many draws, floor/ceil copies, and the ESS trigger.
#include "localizer/filter/resampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace simloc {
namespace {

TEST(ResamplingTest, UnbiasedOverManyDraws) {
  const std::vector<double> w = {0.05, 0.3, 0.01, 0.24, 0.4};
  const std::size_t n = 50;
  const int draws = 4000;
  std::mt19937_64 rng(11);
  std::vector<double> mean_copies(w.size(), 0.0);
  for (int d = 0; d < draws; ++d) {
    std::vector<int> copies(w.size(), 0);
    const auto idx = LowVarianceResampleIndices(w, n, rng);
    ASSERT_EQ(idx.size(), n);
    for (std::size_t i : idx) ++copies[i];
    for (std::size_t i = 0; i < w.size(); ++i) {
      // Systematic resampling copies a particle floor(N w) or ceil(N w) times.
      EXPECT_GE(copies[i], static_cast<int>(std::floor(n * w[i] - 1e-9)));
      EXPECT_LE(copies[i], static_cast<int>(std::ceil(n * w[i] + 1e-9)));
      mean_copies[i] += static_cast<double>(copies[i]) / draws;
    }
  }
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_NEAR(mean_copies[i], n * w[i], 0.05) << i;
}

TEST(ResamplingTest, ApplyGivesUniformWeights) {
  ParticleSet s;
  s.Resize(3);
  s.x_m = {1, 2, 3};
  ApplyResampling(s, {2, 2, 0});
  EXPECT_EQ(s.x_m, (std::vector<double>{3, 3, 1}));
  for (double lw : s.log_weight) EXPECT_NEAR(lw, -std::log(3.0), 1e-12);
}

TEST(ResamplingTest, EssThreshold) {
  EXPECT_TRUE(ShouldResample(499.0, 1000, 0.5));
  EXPECT_FALSE(ShouldResample(500.0, 1000, 0.5));
}

TEST(ResamplingTest, KldCountMatchesFoxsBound) {
  // n = (k - 1) / (2 eps) * (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) z)^3
  EXPECT_EQ(KldParticleCount(2, 0.05, 2.33), 67u);
  EXPECT_EQ(KldParticleCount(100, 0.05, 2.33), 1348u);
  EXPECT_EQ(KldParticleCount(1, 0.05, 2.33), 1u);
}

TEST(ResamplingTest, CountsOccupiedBins) {
  ParticleSet s;
  s.Resize(4);
  s.x_m = {0.1, 0.2, 0.7, 0.1};
  s.yaw_rad = {0.0, 0.05, 0.0, 1.0};
  EXPECT_EQ(CountOccupiedBins(s, KldParams{}), 3u);  // the first two share a bin
}

}  // namespace
}  // namespace simloc
