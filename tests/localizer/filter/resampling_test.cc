// Low-variance resampling: unbiased copy counts over many draws, floor/ceil copies, and the ESS trigger.
#include "localizer/filter/resampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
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


// Bin -1 on every axis makes the bin key of all ones (KeyIndex's reserved key): it still counts as a bin.
TEST(ResamplingTest, CountsTheBinOfAllOnes) {
  ParticleSet s;
  s.Resize(3);
  s.x_m = {-0.1, -0.1, 3.0};
  s.y_m = {-0.1, -0.2, 3.0};
  s.z_m = {-0.5, -0.5, 0.0};
  s.yaw_rad = {-0.05, -0.1, 0.0};
  EXPECT_EQ(CountOccupiedBins(s, KldParams{}), 2u);
}

// The bins of a resampled set, counted from the indices without making the set, as the set itself counts them.
TEST(ResamplingTest, CountsTheBinsOfAResampledSetFromItsIndices) {
  ParticleSet s;
  const std::size_t n = 40000;
  s.Resize(n);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-20.0, 20.0), uyaw(-3.1, 3.1);
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.Set(i, Particle{u(rng), u(rng), 0.1 * u(rng), 0, 0, uyaw(rng), 0});
    w[i] = std::exp(-0.01 * s.x_m[i] * s.x_m[i]);
  }
  for (std::size_t count : {std::size_t{500}, std::size_t{5000}, n}) {
    const std::vector<std::size_t> indices = LowVarianceResampleIndices(w, count, rng);
    ParticleSet trial = s;
    ApplyResampling(trial, indices);
    EXPECT_EQ(CountOccupiedBins(s, indices, KldParams{}), CountOccupiedBins(trial, KldParams{})) << count;
    EXPECT_GT(CountOccupiedBins(trial, KldParams{}), count / 4);
  }
}

}  // namespace
}  // namespace simloc
