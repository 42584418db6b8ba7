// Statistics of sweeps against published worked examples:
// - Student's sleep data (Cushny & Peebles 1905; R's `sleep` data set) and R's own documented results,
//   `t.test(extra ~ group, data = sleep)` (Welch: t = -1.8608, df = 17.776, p = 0.07939, R's ?t.test example),
//   `t.test(sleep$extra[1:10])` (95 % CI of the mean -0.5297804 to 2.0297804) and
//   `wilcox.test(extra ~ group, data = sleep)` (W = 25.5, p = 0.06933, normal approximation with tie and
//   continuity correction);
// - Wilson score intervals from Newcombe, "Two-sided confidence intervals for the single proportion: comparison
//   of seven methods", Statistics in Medicine 17 (1998) 857-872, Table II, method 3 (81/263, 15/148, 0/20, 1/29).
#include "sim/sweep/statistics.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace simloc::sim {
namespace {

const std::vector<double> kSleep1 = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const std::vector<double> kSleep2 = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

TEST(StatisticsTest, SummaryOfSleepGroupOneMatchesR) {
  const SampleSummary s = Summarize(kSleep1);
  EXPECT_EQ(s.n, 10);
  EXPECT_NEAR(s.mean, 0.75, 1e-12);
  EXPECT_NEAR(s.std, 1.789010, 1e-6);  // sd(sleep$extra[1:10])
  EXPECT_NEAR(s.median, 0.35, 1e-12);
  EXPECT_NEAR(s.ci95_lo, -0.5297804, 1e-7);
  EXPECT_NEAR(s.ci95_hi, 2.0297804, 1e-7);
  EXPECT_EQ(s.min, -1.6);
  EXPECT_EQ(s.max, 3.7);
}

TEST(StatisticsTest, SummaryOfOneValueHasNoSpread) {
  const SampleSummary s = Summarize({4.0});
  EXPECT_EQ(s.std, 0.0);
  EXPECT_EQ(s.ci95_lo, 4.0);
  EXPECT_EQ(s.ci95_hi, 4.0);
  EXPECT_THROW(Summarize({}), std::invalid_argument);
}

TEST(StatisticsTest, WelchOnSleepMatchesR) {
  const WelchResult w = WelchTTest(kSleep1, kSleep2);
  ASSERT_TRUE(w.valid);
  EXPECT_NEAR(w.t, -1.8608, 1e-4);
  EXPECT_NEAR(w.df, 17.776, 1e-3);
  EXPECT_NEAR(w.p_two_sided, 0.07939, 1e-5);
  EXPECT_NEAR(w.mean_difference, 0.75 - 2.33, 1e-12);
  EXPECT_LT(w.cohen_d, 0);
  // Swapping the samples flips the sign only.
  const WelchResult s = WelchTTest(kSleep2, kSleep1);
  EXPECT_NEAR(s.t, 1.8608, 1e-4);
  EXPECT_NEAR(s.p_two_sided, w.p_two_sided, 1e-12);
}

TEST(StatisticsTest, WelchNeedsTwoValuesAndSomeVariance) {
  EXPECT_FALSE(WelchTTest({1.0}, {1.0, 2.0}).valid);
  EXPECT_FALSE(WelchTTest({1.0, 1.0}, {2.0, 2.0}).valid);
}

TEST(StatisticsTest, MannWhitneyOnSleepMatchesR) {
  const MannWhitneyResult m = MannWhitneyU(kSleep1, kSleep2);
  ASSERT_TRUE(m.valid);
  EXPECT_NEAR(m.u, 25.5, 1e-12);
  EXPECT_NEAR(m.p_two_sided, 0.06933, 1e-5);
  EXPECT_NEAR(m.rank_biserial, 2 * 25.5 / 100 - 1, 1e-12);
  const MannWhitneyResult s = MannWhitneyU(kSleep2, kSleep1);
  EXPECT_NEAR(s.u, 74.5, 1e-12);
  EXPECT_NEAR(s.p_two_sided, m.p_two_sided, 1e-12);
}

TEST(StatisticsTest, MannWhitneyOfSeparatedSamples) {
  // No overlap at all: U = 0, and with 5 + 5 values the approximation's p is small but not tiny.
  const MannWhitneyResult m = MannWhitneyU({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  EXPECT_EQ(m.u, 0.0);
  EXPECT_EQ(m.rank_biserial, -1.0);
  EXPECT_LT(m.p_two_sided, 0.02);
  EXPECT_FALSE(MannWhitneyU({3, 3}, {3, 3}).valid);  // all tied
}

TEST(StatisticsTest, WilsonMatchesNewcombe1998) {
  struct Case {
    int k, n;
    double lo, hi;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611},
                        Case{1, 29, 0.0061, 0.1718}}) {
    const RateInterval w = WilsonInterval(c.k, c.n);
    EXPECT_NEAR(w.lo, c.lo, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(w.hi, c.hi, 5e-5) << c.k << "/" << c.n;
  }
  // The success-rate checks' 8 of 10 (tests/scenarios/success_rate_test.sh): [49.0 %, 94.3 %].
  const RateInterval w = WilsonInterval(8, 10);
  EXPECT_NEAR(w.lo, 0.490, 5e-4);
  EXPECT_NEAR(w.hi, 0.943, 5e-4);
  EXPECT_THROW(WilsonInterval(3, 2), std::invalid_argument);
}

}  // namespace
}  // namespace simloc::sim
