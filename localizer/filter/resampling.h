// Resampling: low-variance (systematic) resampling (Probabilistic Robotics, Table 4.4), triggered when the
// effective sample size falls below a fraction of N. One uniform draw places N equally spaced pointers over
// the cumulative weights, so a particle of weight w is copied floor(N w) or ceil(N w) times: unbiased, with
// far less variance than multinomial draws, and O(N).
#pragma once

#include <cstddef>
#include <random>
#include <span>
#include <vector>

#include "localizer/common/particle.h"

namespace simloc {

// Indices (ascending) of the particles to keep; weights are normalised linear weights.
std::vector<std::size_t> LowVarianceResampleIndices(std::span<const double> weights, std::size_t count,
                                                     std::mt19937_64& rng);

// Replaces `particles` by the selected copies, all with log-weight -log(count).
void ApplyResampling(ParticleSet& particles, const std::vector<std::size_t>& indices);

// KLD-sampling (Fox 2003): the number of particles that bounds the KL divergence between the sample-based
// and the true posterior by epsilon with probability 1 - delta (z: the upper 1 - delta quantile of N(0, 1)),
// given k occupied histogram bins. Used to shrink the set once global localization has converged.
struct KldParams {
  bool enabled = false;
  double epsilon = 0.05;
  double z = 2.33;  // delta = 0.01
  double bin_xy_m = 0.5;
  double bin_z_m = 1.0;
  double bin_yaw_rad = 0.1745;  // 10 deg
  int min_particles = 500;
  void ValidateOrThrow() const;
};
std::size_t KldParticleCount(std::size_t occupied_bins, double epsilon, double z);
// Occupied (x, y, z, yaw) bins of a particle set.
std::size_t CountOccupiedBins(const ParticleSet& particles, const KldParams& params);
// Occupied bins of the set ApplyResampling(particles, indices) would make, without making it.
std::size_t CountOccupiedBins(const ParticleSet& particles, std::span<const std::size_t> indices,
                              const KldParams& params);

// True when ess < threshold_fraction * n.
bool ShouldResample(double effective_sample_size, std::size_t n, double threshold_fraction);

}  // namespace simloc
