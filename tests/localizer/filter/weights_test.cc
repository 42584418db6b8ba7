// Weights: log-space normalisation, ESS and entropy on weight sets with known values.
#include "localizer/filter/weights.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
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


// Large sets take the parallel path (exps and logs in parallel, sums serially in index order): the values are
// those of the plain serial loops to the bit, on every thread count.
TEST(WeightsTest, LargeSetsGiveTheSerialLoopsValuesOnEveryThreadCount) {
  const std::size_t n = 50000;
  std::vector<double> log_w(n);
  std::mt19937_64 rng(8);
  std::normal_distribution<double> normal(0.0, 30.0);
  for (double& v : log_w) v = normal(rng);
  log_w[17] = -std::numeric_limits<double>::infinity();
  // The serial loops.
  double max_log = -std::numeric_limits<double>::infinity();
  for (double v : log_w) max_log = std::max(max_log, v);
  double sum = 0.0;
  for (double v : log_w) sum += std::exp(v - max_log);
  const double lse = max_log + std::log(sum);
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) w[i] = std::exp(log_w[i] - lse);
  double h = 0.0;
  for (double v : w)
    if (v > 0.0) h -= v * std::log(v);
  const int default_threads = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    EXPECT_EQ(LogSumExp(log_w), lse) << threads << " threads";
    std::vector<double> normalized = log_w;
    NormalizeLogWeights(normalized);
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(normalized[i], log_w[i] - lse) << i;
    EXPECT_EQ(NormalizedWeights(log_w), w);
    EXPECT_EQ(WeightEntropy(w), h);
  }
  omp_set_num_threads(default_threads);
}

}  // namespace
}  // namespace simloc
