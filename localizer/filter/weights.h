// Particle-weight utilities in log space: normalisation (log-sum-exp), effective sample size
// ESS = 1 / sum(w^2) and weight entropy H = -sum w log w (Eq. 7 of the coarse-to-fine paper), used to decide
// when to resample and to monitor convergence.
#pragma once

#include <span>
#include <vector>

namespace simloc {

// log(sum(exp(log_w))); -inf for an empty span or when every entry is -inf.
double LogSumExp(std::span<const double> log_weights);

// Shifts log_weights so that sum(exp(log_weights)) == 1. When every entry is -inf (or NaN) the weights become
// uniform, so a filter whose particles all disagree with a scan degrades to "no information" instead of NaN.
void NormalizeLogWeights(std::span<double> log_weights);

// Linear weights summing to 1 (same degenerate-case rule as NormalizeLogWeights).
std::vector<double> NormalizedWeights(std::span<const double> log_weights);

// Both take normalised linear weights.
double EffectiveSampleSize(std::span<const double> weights);
double WeightEntropy(std::span<const double> weights);  // natural log; 0 * log 0 = 0

}  // namespace simloc
