// Low-variance resampling.
#include "localizer/filter/resampling.h"

#include <cmath>
#include <unordered_set>

#include "localizer/common/input_error.h"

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

void KldParams::ValidateOrThrow() const {
  if (!(epsilon > 0.0)) throw InputError("", 0, "kld.epsilon", "must be > 0");
  if (!(z > 0.0)) throw InputError("", 0, "kld.z", "must be > 0");
  if (!(bin_xy_m > 0.0) || !(bin_z_m > 0.0) || !(bin_yaw_rad > 0.0)) throw InputError("", 0, "kld.bin_xy_m", "bins must be > 0");
  if (min_particles < 1) throw InputError("", 0, "kld.min_particles", "must be >= 1");
}

std::size_t KldParticleCount(std::size_t occupied_bins, double epsilon, double z) {
  if (occupied_bins <= 1) return 1;
  const double k1 = static_cast<double>(occupied_bins - 1);
  const double a = 2.0 / (9.0 * k1);
  const double cube = 1.0 - a + std::sqrt(a) * z;
  return static_cast<std::size_t>(std::ceil(k1 / (2.0 * epsilon) * cube * cube * cube));
}

std::size_t CountOccupiedBins(const ParticleSet& particles, const KldParams& params) {
  std::unordered_set<uint64_t> bins;
  bins.reserve(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto bx = static_cast<int64_t>(std::floor(particles.x_m[i] / params.bin_xy_m));
    const auto by = static_cast<int64_t>(std::floor(particles.y_m[i] / params.bin_xy_m));
    const auto bz = static_cast<int64_t>(std::floor(particles.z_m[i] / params.bin_z_m));
    const auto byaw = static_cast<int64_t>(std::floor(particles.yaw_rad[i] / params.bin_yaw_rad));
    const uint64_t key = (static_cast<uint64_t>(bx & 0xFFFFF) << 44) | (static_cast<uint64_t>(by & 0xFFFFF) << 24) |
                         (static_cast<uint64_t>(bz & 0xFFF) << 12) | static_cast<uint64_t>(byaw & 0xFFF);
    bins.insert(key);
  }
  return bins.size();
}

bool ShouldResample(double effective_sample_size, std::size_t n, double threshold_fraction) {
  return effective_sample_size < threshold_fraction * static_cast<double>(n);
}

}  // namespace simloc
