// Log-space weight normalisation, ESS and entropy.
#include "localizer/filter/weights.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "localizer/filter/parallel_loops.h"

namespace simloc {

double LogSumExp(std::span<const double> log_weights) {
  // (v > max ? v : max) passes NaNs over, as std::max(max, v) does.
  const double max_log = ParallelMax(log_weights.size(), 0, -std::numeric_limits<double>::infinity(),
                                     [&](std::size_t i) { return log_weights[i]; });
  if (!std::isfinite(max_log)) return -std::numeric_limits<double>::infinity();
  const std::size_t n = log_weights.size();
  double sum = 0.0;
  if (LoopThreads(n, 0) <= 1) {
    for (double v : log_weights) sum += std::exp(v - max_log);
  } else {
    // The exps in parallel, the sum serially in index order: the same bits as the serial loop.
    std::vector<double> e(n);
    ParallelFor(n, 0, [&](std::size_t i) { e[i] = std::exp(log_weights[i] - max_log); });
    for (double v : e) sum += v;
  }
  return max_log + std::log(sum);
}

void NormalizeLogWeights(std::span<double> log_weights) {
  if (log_weights.empty()) return;
  const double lse = LogSumExp(log_weights);
  if (!std::isfinite(lse)) {
    const double uniform = -std::log(static_cast<double>(log_weights.size()));
    std::fill(log_weights.begin(), log_weights.end(), uniform);
    return;
  }
  ParallelFor(log_weights.size(), 0, [&](std::size_t i) {
    double& v = log_weights[i];
    v = std::isnan(v) ? -std::numeric_limits<double>::infinity() : v - lse;
  });
}

std::vector<double> NormalizedWeights(std::span<const double> log_weights) {
  std::vector<double> normalized(log_weights.begin(), log_weights.end());
  NormalizeLogWeights(normalized);
  ParallelFor(normalized.size(), 0, [&](std::size_t i) { normalized[i] = std::exp(normalized[i]); });
  return normalized;
}

double EffectiveSampleSize(std::span<const double> weights) {
  double sum_sq = 0.0;
  for (double w : weights) sum_sq += w * w;
  return sum_sq > 0.0 ? 1.0 / sum_sq : 0.0;
}

double WeightEntropy(std::span<const double> weights) {
  const std::size_t n = weights.size();
  double h = 0.0;
  if (LoopThreads(n, 0) <= 1) {
    for (double w : weights)
      if (w > 0.0) h -= w * std::log(w);
    return h;
  }
  // The logs in parallel, the sum serially in index order (a zero weight adds 0, as the serial loop skips it).
  std::vector<double> t(n);
  ParallelFor(n, 0, [&](std::size_t i) { t[i] = weights[i] > 0.0 ? weights[i] * std::log(weights[i]) : 0.0; });
  for (std::size_t i = 0; i < n; ++i)
    if (weights[i] > 0.0) h -= t[i];
  return h;
}

}  // namespace simloc
