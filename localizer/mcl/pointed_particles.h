// Pointed particles (the coarse-to-fine paper, Sec. IV): proposals around the poses place recognition returned,
// split over them in the paper's 6:3:1 proportion by rank, each an isotropic x-y Gaussian around its pose cut
// to a disc (1.5 m radius), the heading Gaussian around the pose's heading, all with the same importance
// log-weight (the paper's "average weight"). z, roll and pitch are left to the filter's terrain following.
#pragma once

#include <random>
#include <vector>

#include "localizer/common/particle.h"

namespace simloc {

struct PointedParticleParams {
  std::vector<double> shares = {6, 3, 1};  // by rank; with fewer poses the shares of the missing ones are dropped
  double sigma_xy_m = 0.5;
  double radius_m = 1.5;    // the Gaussian is cut here (rejection)
  double sigma_yaw_rad = 0.17;  // 10 deg
  void ValidateOrThrow() const;
};

struct PlanarPose {
  double x_m = 0, y_m = 0, z_m = 0, yaw_rad = 0;
};

// `count` proposals around `poses` (best first, at most shares.size() used), each with log_weight. Per pose
// round(count * share / sum of the used shares), the last one taking the remainder.
std::vector<Particle> SamplePointedParticles(const std::vector<PlanarPose>& poses, int count, double log_weight,
                                             const PointedParticleParams& params, std::mt19937_64& rng);

}  // namespace simloc
