// Statistics of a sweep's runs: the summary of one sample (n, mean, std, median, 95 % confidence interval of the
// mean from Student's t), Wilson score intervals for success rates, Welch's two-sample t-test and the
// Mann-Whitney U test (normal approximation with tie and continuity correction, as R's wilcox.test does when
// ties or large samples rule out the exact distribution) with effect sizes. The t and normal distributions are
// Boost.Math's. Nothing here knows of sweeps: plain vectors in, plain structs out.
#pragma once

#include <vector>

namespace simloc::sim {

struct SampleSummary {
  int n = 0;
  double mean = 0, std = 0, median = 0, min = 0, max = 0;  // std: sample standard deviation (n - 1)
  double ci95_lo = 0, ci95_hi = 0;  // t interval of the mean; equal to the mean when n < 2
};
// Throws std::invalid_argument for an empty sample or a non-finite value.
SampleSummary Summarize(const std::vector<double>& values);

struct RateInterval {
  double rate = 0, lo = 0, hi = 0;
};
// Wilson score interval of `successes` out of `n` at `confidence` (two-sided). Requires 0 <= successes <= n, n > 0.
RateInterval WilsonInterval(int successes, int n, double confidence = 0.95);

struct WelchResult {
  bool valid = false;  // false when a sample has fewer than 2 values or both variances are 0
  double t = 0, df = 0, p_two_sided = 1;
  double mean_difference = 0;  // mean(a) - mean(b)
  double cohen_d = 0;          // mean difference over sqrt((var a + var b) / 2)
};
WelchResult WelchTTest(const std::vector<double>& a, const std::vector<double>& b);

struct MannWhitneyResult {
  bool valid = false;  // false when a sample is empty or every value is tied
  double u = 0;        // U of sample a: pairs (x in a, y in b) with x > y, ties counting 1/2 (R's W)
  double z = 0, p_two_sided = 1;
  double rank_biserial = 0;  // 2 U / (n_a n_b) - 1, in [-1, 1]; positive when a tends to be larger
};
MannWhitneyResult MannWhitneyU(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace simloc::sim
