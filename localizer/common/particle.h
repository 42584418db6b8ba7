// Particle sets for 6-DOF Monte Carlo localization, stored as a structure of arrays so that motion sampling,
// ray building and weighting stream through contiguous memory. A particle is a pose of the base frame in the
// world frame (x, y, z [m]; roll, pitch, yaw [rad], fixed X-Y-Z) plus its log-weight.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

namespace simloc {

struct Particle {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
  double log_weight = 0.0;
};

struct ParticleSet {
  std::vector<double> x_m, y_m, z_m, roll_rad, pitch_rad, yaw_rad, log_weight;

  std::size_t size() const { return x_m.size(); }
  bool empty() const { return x_m.empty(); }
  void Resize(std::size_t n);
  Particle Get(std::size_t i) const;
  void Set(std::size_t i, const Particle& p);
  Eigen::Isometry3d T_world_base(std::size_t i) const;
};

}  // namespace simloc
