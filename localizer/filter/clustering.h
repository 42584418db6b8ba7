// Particle clustering in the spirit of QT clustering (active-MCL paper: clusters of at most 1 m diameter) and
// the pose estimate taken from the best cluster. Exact QT clustering is O(N^2) per candidate, far too slow for
// 500,000 particles, so this is a grid approximation: particles are binned into cubes of cell_m, every
// occupied cell is a candidate centre whose score is the weight within max_diameter_m / 2 of its centre
// (cell centre to cell centre), and clusters are formed greedily in descending score order from cells not yet
// taken. Distances between cell centres of one cluster are <= max_diameter_m, so particle-to-particle
// distances are <= max_diameter_m + sqrt(3) * cell_m. Deterministic (ties broken by cell key).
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
  double cell_m = 0.25;
  void ValidateOrThrow() const;
};

struct ParticleCluster {
  double weight = 0.0;                 // sum of the normalised weights of its particles
  std::vector<uint32_t> indices;       // into the particle set
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();  // weighted mean position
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
