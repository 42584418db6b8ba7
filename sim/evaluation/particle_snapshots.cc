// Particle snapshots within a point budget.
#include "sim/evaluation/particle_snapshots.h"

#include <algorithm>
#include <utility>

namespace simloc::sim {

void ParticleSnapshots::Add(const UpdateDiagnostics& d, const ParticleSet& particles) {
  ParticleSnapshot s;
  s.stamp_s = d.stamp_s;
  s.update_index = d.update_index;
  s.resampled = d.resampled;
  const std::size_t n = particles.size();
  std::size_t stride = 1;
  if (stored_points_ + n > params_.budget_points && n > params_.subsampled_particles) {
    stride = (n + params_.subsampled_particles - 1) / params_.subsampled_particles;
    s.subsampled = true;
  }
  s.positions_m.reserve(n / stride + 1);
  for (std::size_t i = 0; i < n; i += stride)
    s.positions_m.emplace_back(static_cast<float>(particles.x_m[i]), static_cast<float>(particles.y_m[i]),
                               static_cast<float>(particles.z_m[i]));
  stored_points_ += s.positions_m.size();
  snapshots_.push_back(std::move(s));
}

bool ParticleSnapshots::any_subsampled() const {
  return std::any_of(snapshots_.begin(), snapshots_.end(), [](const ParticleSnapshot& s) { return s.subsampled; });
}

}  // namespace simloc::sim
