// Particle clustering in the spirit of QT clustering (active-MCL paper, Sec. 4: clusters of at most 1 m
// diameter, every particle in exactly one cluster) and the pose estimate taken from the best cluster.
// Exact QT clustering is O(N^2) per candidate, far too slow for 500,000 particles, so candidates are balls:
// particles are binned into cubes of cell_m, every occupied cell's centre is a candidate centre, and a
// candidate's cluster is the not-yet-clustered particles within max_diameter_m / 2 of its centre, so no two
// particles of a cluster are farther apart than max_diameter_m (the guarantee, tested). The candidate of the
// largest weight is taken first (lazy greedy: scores only fall as particles are taken, so a stale score is an
// upper bound), re-centred on its weighted mean for up to two mean-shift steps when that gathers more weight,
// and its particles leave the pool. cell_m <= max_diameter_m / sqrt(3) puts every particle within the radius of
// its own cell's centre, so every particle ends in a cluster. Cost: each candidate evaluation visits the cells
// overlapping one ball (27 at cell_m = max_diameter_m / 2), so the time is O(N) times a constant set by the
// particle density, with no N^2 term (bench: `simloc bench active`). Deterministic (ties broken by cell key).
// Sparse sets (a global set spread over a whole campus: more than max_qt_cells occupied cells) are partitioned
// by a grid instead, every occupied cube of side max_diameter_m / sqrt(3) one cluster: the same diameter
// guarantee, one hashing pass (O(N), bounded time at 500,000 particles), but more and smaller clusters than the
// greedy balls would make, which matters little while the particles are spread out.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "localizer/common/messages.h"
#include "localizer/common/particle.h"

namespace simloc {

struct ClusteringParams {
  double max_diameter_m = 1.0;
  double cell_m = 0.5;  // candidate spacing; must be in (0, max_diameter_m / sqrt(3)]
  int max_qt_cells = 16384;  // more occupied cells of cell_m than this: the grid partition; >= 1
  void ValidateOrThrow() const;
};

struct ParticleCluster {
  double weight = 0.0;                 // sum of the normalised weights of its particles
  std::vector<uint32_t> indices;       // into the particle set
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();  // weighted mean position
  double mean_yaw_rad = 0.0;  // weighted circular mean heading
};

// Clusters sorted by descending weight. weights: normalised linear weights, one per particle.
std::vector<ParticleCluster> ClusterParticles(const ParticleSet& particles, std::span<const double> weights,
                                              const ClusteringParams& params);

// Weighted mean (circular means for roll, pitch, yaw) and covariance [x y z roll pitch yaw] of the given
// particles; angle deviations are wrapped around the mean.
struct PoseMoments {
  Eigen::Matrix<double, 6, 1> mean = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();
  double weight = 0.0;
};
PoseMoments ComputePoseMoments(const ParticleSet& particles, std::span<const double> weights,
                               std::span<const uint32_t> indices);

// sqrt of the largest eigenvalue of the weighted x-y covariance of all particles [m]: how far the set is spread
// in its widest direction. Only x and y, so no circular means (cheap for 500,000 particles).
double PlanarSpread(const ParticleSet& particles, std::span<const double> weights);

// The estimate: moments of the best cluster, as a PoseEstimate.
PoseEstimate EstimateFromBestCluster(const ParticleSet& particles, std::span<const double> weights,
                                     const ClusteringParams& params, double stamp_s);

}  // namespace simloc
