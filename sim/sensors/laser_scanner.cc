// Beam geometry, casting and the noise model of the simulated SICK LMS 291.
#include "sim/sensors/laser_scanner.h"

#include <algorithm>
#include <cmath>

namespace simloc::sim {

LaserScanner::LaserScanner(const LaserParams& params, uint64_t seed, int threads)
    : params_(params), threads_(std::max(1, threads)), rng_(seed) {
  const int n = std::max(1, params_.beams);
  angles_rad_.resize(n);
  directions_laser_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double a = n == 1 ? 0.0 : -0.5 * params_.fov_rad + i * params_.fov_rad / (n - 1);
    angles_rad_[i] = static_cast<float>(a);
    directions_laser_[i] = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  }
  noise_m_.resize(n);
  dropout_.resize(n);
}

std::vector<double> LaserScanner::TrueRanges(const WorldRaycaster& world, const Eigen::Isometry3d& T_world_laser,
                                             const DynamicShapes* people) const {
  const int n = static_cast<int>(directions_laser_.size());
  std::vector<double> ranges(n);
  const Eigen::Vector3d origin = T_world_laser.translation();
  const Eigen::Matrix3d R = T_world_laser.linear();
  const double max_range = params_.max_range_m;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
  for (int i = 0; i < n; ++i) {
    const std::optional<RayHit> hit = world.CastFirst(origin, R * directions_laser_[i], max_range, people);
    ranges[i] = hit ? hit->range_m : max_range;
  }
  return ranges;
}

LaserScan LaserScanner::Scan(const WorldRaycaster& world, double stamp_s, const LaserPoseAtScan& pose,
                             const DynamicShapes* people) {
  const int n = static_cast<int>(directions_laser_.size());
  // Every beam draws the same numbers whether or not it drops out, so one beam's fate never shifts another's.
  for (int i = 0; i < n; ++i) {
    dropout_[i] = unit_uniform_(rng_) < params_.dropout_probability ? 1 : 0;
    noise_m_[i] = params_.range_noise_m * unit_normal_(rng_);
  }
  const Eigen::Isometry3d T_world_laser = pose.T_world_base * pose.T_base_laser_true;
  const std::vector<double> true_ranges = TrueRanges(world, T_world_laser, people);
  rays_cast_ += n;

  LaserScan scan;
  scan.stamp_s = stamp_s;
  scan.angles_rad = angles_rad_;
  scan.ranges_m.resize(n);
  scan.max_range.resize(n);
  scan.max_range_m = params_.max_range_m;
  scan.tilt_rad = pose.tilt_encoder_rad;
  scan.pan_rad = pose.pan_encoder_rad;
  scan.T_base_laser = pose.T_base_laser_measured;
  scan.request_id = pose.request_id;
  scan.sweep_index = pose.sweep_index;
  const double max_range = params_.max_range_m;
  for (int i = 0; i < n; ++i) {
    const bool no_hit = true_ranges[i] >= max_range;
    const double measured = true_ranges[i] + noise_m_[i];
    if (dropout_[i]) {
      // The sensor knows it has no reading (a real LMS reports an error value), so it says so.
      scan.ranges_m[i] = static_cast<float>(max_range);
      scan.max_range[i] = LaserScan::kBeamInvalid;
    } else if (no_hit || measured >= max_range) {
      scan.ranges_m[i] = static_cast<float>(max_range);
      scan.max_range[i] = LaserScan::kBeamNoReturn;
    } else {
      scan.ranges_m[i] = static_cast<float>(std::max(0.0, measured));
      scan.max_range[i] = 0;
    }
  }
  return scan;
}

}  // namespace simloc::sim
