// Resampling: low-variance (systematic) resampling (Probabilistic Robotics, Table 4.4), triggered when the
// effective sample size falls below a fraction of N. One uniform draw places N equally spaced pointers over
// the cumulative weights, so a particle of weight w is copied floor(N w) or ceil(N w) times: unbiased, with
// far less variance than multinomial draws, and O(N).
#pragma once

#include <cstddef>
#include <random>
#include <span>
#include <vector>

#include "localizer/particle.h"

namespace simloc {

// Indices (ascending) of the particles to keep; weights are normalised linear weights.
std::vector<std::size_t> LowVarianceResampleIndices(std::span<const double> weights, std::size_t count,
                                                     std::mt19937_64& rng);

// Replaces `particles` by the selected copies, all with log-weight -log(count).
void ApplyResampling(ParticleSet& particles, const std::vector<std::size_t>& indices);

// True when ess < threshold_fraction * n.
bool ShouldResample(double effective_sample_size, std::size_t n, double threshold_fraction);

}  // namespace simloc
