// Log-space weight normalisation, ESS and entropy.
#include "localizer/filter/weights.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace simloc {

double LogSumExp(std::span<const double> log_weights) {
  double max_log = -std::numeric_limits<double>::infinity();
  for (double v : log_weights)
    if (v > max_log) max_log = v;
  if (!std::isfinite(max_log)) return -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (double v : log_weights) sum += std::exp(v - max_log);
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
  for (double& v : log_weights) v = std::isnan(v) ? -std::numeric_limits<double>::infinity() : v - lse;
}

std::vector<double> NormalizedWeights(std::span<const double> log_weights) {
  std::vector<double> normalized(log_weights.begin(), log_weights.end());
  NormalizeLogWeights(normalized);
  for (double& v : normalized) v = std::exp(v);
  return normalized;
}

double EffectiveSampleSize(std::span<const double> weights) {
  double sum_sq = 0.0;
  for (double w : weights) sum_sq += w * w;
  return sum_sq > 0.0 ? 1.0 / sum_sq : 0.0;
}

double WeightEntropy(std::span<const double> weights) {
  double h = 0.0;
  for (double w : weights)
    if (w > 0.0) h -= w * std::log(w);
  return h;
}

}  // namespace simloc
