// Particle snapshots of a run: the particle positions after every update, for the convergence metrics
// (localizer/evaluation/metrics.h) and pictures. Long runs with many particles would hold gigabytes, so
// snapshots are stored in full up to a budget of positions and subsampled after it.
#pragma once

#include <cstddef>
#include <vector>

#include "localizer/common/localizer.h"
#include "localizer/common/particle.h"
#include "localizer/evaluation/metrics.h"

namespace simloc::sim {

struct SnapshotParams {
  // Stored in full until this many positions are held in total, then subsampled to subsampled_particles per
  // update (recorded as `subsampled` in the snapshot and in metrics.json).
  std::size_t budget_points = 8'000'000;
  std::size_t subsampled_particles = 2000;
};

class ParticleSnapshots {
 public:
  explicit ParticleSnapshots(const SnapshotParams& params = {}) : params_(params) {}

  // Stores the positions of `particles` after the update `diagnostics` describes.
  void Add(const UpdateDiagnostics& diagnostics, const ParticleSet& particles);

  const std::vector<ParticleSnapshot>& snapshots() const { return snapshots_; }
  // Some snapshot holds a subsample (the convergence rate then comes from subsampled sets).
  bool any_subsampled() const;
  std::size_t stored_points() const { return stored_points_; }

 private:
  SnapshotParams params_;
  std::vector<ParticleSnapshot> snapshots_;
  std::size_t stored_points_ = 0;
};

}  // namespace simloc::sim
