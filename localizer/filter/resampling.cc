// Low-variance resampling.
#include "localizer/filter/resampling.h"

#include <cmath>
#include <cstdint>

#include "localizer/common/input_error.h"
#include "localizer/filter/key_index.h"
#include "localizer/filter/parallel_loops.h"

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
  // A gather per particle: every output is written once, so the parallel copy equals the serial one.
  ParallelFor(indices.size(), 0, [&](std::size_t m) {
    const std::size_t i = indices[m];
    out.x_m[m] = particles.x_m[i];
    out.y_m[m] = particles.y_m[i];
    out.z_m[m] = particles.z_m[i];
    out.roll_rad[m] = particles.roll_rad[i];
    out.pitch_rad[m] = particles.pitch_rad[i];
    out.yaw_rad[m] = particles.yaw_rad[i];
    out.log_weight[m] = log_w;
  });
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

namespace {

uint64_t BinKey(const ParticleSet& particles, std::size_t i, const KldParams& params) {
  const auto bx = static_cast<int64_t>(std::floor(particles.x_m[i] / params.bin_xy_m));
  const auto by = static_cast<int64_t>(std::floor(particles.y_m[i] / params.bin_xy_m));
  const auto bz = static_cast<int64_t>(std::floor(particles.z_m[i] / params.bin_z_m));
  const auto byaw = static_cast<int64_t>(std::floor(particles.yaw_rad[i] / params.bin_yaw_rad));
  return (static_cast<uint64_t>(bx & 0xFFFFF) << 44) | (static_cast<uint64_t>(by & 0xFFFFF) << 24) |
         (static_cast<uint64_t>(bz & 0xFFF) << 12) | static_cast<uint64_t>(byaw & 0xFFF);
}

// Distinct keys. KeyIndex reserves the key of all ones, which BinKey makes for bin -1 on every axis: counted apart.
std::size_t CountDistinct(const std::vector<uint64_t>& keys) {
  KeyIndex index(keys.size() / 2 + 1);
  bool reserved = false;
  for (uint64_t k : keys) {
    if (k == KeyIndex::kReserved) {
      reserved = true;
      continue;
    }
    index.Insert(k);
  }
  return index.size() + (reserved ? 1 : 0);
}

}  // namespace

std::size_t CountOccupiedBins(const ParticleSet& particles, const KldParams& params) {
  std::vector<uint64_t> keys(particles.size());
  ParallelFor(particles.size(), 0, [&](std::size_t i) { keys[i] = BinKey(particles, i, params); });
  return CountDistinct(keys);
}

std::size_t CountOccupiedBins(const ParticleSet& particles, std::span<const std::size_t> indices,
                              const KldParams& params) {
  // The resampled set's particles are copies of the chosen ones: their bins are the bins of the distinct indices.
  std::vector<uint8_t> chosen(particles.size(), 0);
  for (std::size_t i : indices) chosen[i] = 1;
  std::vector<std::size_t> distinct;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (chosen[i]) distinct.push_back(i);
  std::vector<uint64_t> keys(distinct.size());
  ParallelFor(distinct.size(), 0, [&](std::size_t m) { keys[m] = BinKey(particles, distinct[m], params); });
  return CountDistinct(keys);
}

bool ShouldResample(double effective_sample_size, std::size_t n, double threshold_fraction) {
  return effective_sample_size < threshold_fraction * static_cast<double>(n);
}

}  // namespace simloc
