// Low-variance resampling.
#include "localizer/resampling.h"

#include <cmath>

namespace simloc {

std::vector<std::size_t> LowVarianceResampleIndices(std::span<const double> weights, std::size_t count,
                                                     std::mt19937_64& rng) {
  std::vector<std::size_t> indices;
  if (weights.empty() || count == 0) return indices;
  indices.reserve(count);
  double total = 0.0;
  for (double w : weights) total += w;
  const double step = total / static_cast<double>(count);
  std::uniform_real_distribution<double> uniform(0.0, step);
  const double r = uniform(rng);
  double cumulative = weights[0];
  std::size_t i = 0;
  for (std::size_t m = 0; m < count; ++m) {
    const double pointer = r + static_cast<double>(m) * step;
    while (pointer > cumulative && i + 1 < weights.size()) cumulative += weights[++i];
    indices.push_back(i);
  }
  return indices;
}

void ApplyResampling(ParticleSet& particles, const std::vector<std::size_t>& indices) {
  ParticleSet out;
  out.Resize(indices.size());
  const double log_w = -std::log(static_cast<double>(indices.size()));
  for (std::size_t m = 0; m < indices.size(); ++m) {
    Particle p = particles.Get(indices[m]);
    p.log_weight = log_w;
    out.Set(m, p);
  }
  particles = std::move(out);
}

bool ShouldResample(double effective_sample_size, std::size_t n, double threshold_fraction) {
  return effective_sample_size < threshold_fraction * static_cast<double>(n);
}

}  // namespace simloc
