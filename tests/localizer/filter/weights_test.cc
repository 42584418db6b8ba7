// Weights: log-space normalisation, ESS and entropy on weight sets with known values.
#include "localizer/filter/weights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace simloc {
namespace {

constexpr double kTolerance = 1e-12;

TEST(WeightsTest, UniformWeightsHaveFullEssAndLogNEntropy) {
  const std::vector<double> w(100, 0.01);
  EXPECT_NEAR(EffectiveSampleSize(w), 100.0, 1e-9);
  EXPECT_NEAR(WeightEntropy(w), std::log(100.0), 1e-9);
}

TEST(WeightsTest, SinglePeakHasEssOneAndZeroEntropy) {
  const std::vector<double> w = {0.0, 1.0, 0.0, 0.0};
  EXPECT_NEAR(EffectiveSampleSize(w), 1.0, kTolerance);
  EXPECT_NEAR(WeightEntropy(w), 0.0, kTolerance);
}

TEST(WeightsTest, KnownMixedSet) {
  const std::vector<double> w = {0.5, 0.25, 0.25};
  EXPECT_NEAR(EffectiveSampleSize(w), 1.0 / (0.25 + 0.0625 + 0.0625), kTolerance);
  EXPECT_NEAR(WeightEntropy(w), -(0.5 * std::log(0.5) + 0.5 * std::log(0.25)), kTolerance);
}

TEST(WeightsTest, NormalizesHugeNegativeLogWeightsWithoutUnderflow) {
  // exp(-5000) underflows to 0 in double; the log-sum-exp shift must keep the ratios.
  std::vector<double> log_w = {-5000.0, -5000.0 + std::log(3.0)};
  const std::vector<double> w = NormalizedWeights(log_w);
  EXPECT_NEAR(w[0], 0.25, kTolerance);
  EXPECT_NEAR(w[1], 0.75, kTolerance);
  NormalizeLogWeights(log_w);
  EXPECT_NEAR(std::exp(log_w[0]) + std::exp(log_w[1]), 1.0, kTolerance);
}

TEST(WeightsTest, AllMinusInfinityBecomesUniform) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> w = NormalizedWeights(std::vector<double>{-inf, -inf, -inf, -inf});
  for (double v : w) EXPECT_NEAR(v, 0.25, kTolerance);
  EXPECT_EQ(LogSumExp(std::vector<double>{}), -inf);
}

}  // namespace
}  // namespace simloc
