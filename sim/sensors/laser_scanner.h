// LaserScanner: the simulated SICK LMS 291 on the pan/tilt unit. One scan casts every beam into the exact
// world ray caster from a single laser pose (the pose at the scan stamp; the LMS sweeps its 180 deg in about
// 13 ms, during which the robot moves under 1 cm at 0.6 m/s, so motion within a scan is neglected). Gaussian
// range noise, a max-range flag when nothing is hit within max_range_m, and random dropouts (reported as
// max-range readings, as the LMS does) come from the scanner's own seeded generator.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "localizer/common/messages.h"
#include "sim/robot/robot_description.h"
#include "sim/world/world_raycaster.h"

namespace simloc::sim {

// Where the laser is at the scan: the true pose used for casting, and what the encoders report (which goes
// into the message).
struct LaserPoseAtScan {
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();        // ground truth
  Eigen::Isometry3d T_base_laser_true = Eigen::Isometry3d::Identity();   // at the true joint angles
  Eigen::Isometry3d T_base_laser_measured = Eigen::Isometry3d::Identity();  // at the encoder readings
  double tilt_encoder_rad = 0.0;
  double pan_encoder_rad = 0.0;
  uint64_t request_id = 0;  // what the pan/tilt unit executes (PanTiltUnit::request_id), copied into the scan
  int sweep_index = -1;     // PanTiltUnit::sweep_index, copied into the scan
};

class LaserScanner {
 public:
  // threads > 1 casts beams with OpenMP; the noise is drawn sequentially first, so results do not depend on it.
  LaserScanner(const LaserParams& params, uint64_t seed, int threads = 1);

  // Beam i angle = -fov/2 + i * fov / (beams - 1): right to left.
  const std::vector<float>& beam_angles_rad() const { return angles_rad_; }

  // people: the world's walking people at the scan time (null: none), seen beside the static world.
  LaserScan Scan(const WorldRaycaster& world, double stamp_s, const LaserPoseAtScan& pose,
                 const DynamicShapes* people = nullptr);

  // Noise-free ranges [m] of every beam (max_range_m when no hit) from a world-frame laser pose.
  std::vector<double> TrueRanges(const WorldRaycaster& world, const Eigen::Isometry3d& T_world_laser,
                                 const DynamicShapes* people = nullptr) const;

  const LaserParams& params() const { return params_; }
  int64_t rays_cast() const { return rays_cast_; }

 private:
  LaserParams params_;
  int threads_;
  std::vector<float> angles_rad_;
  std::vector<Eigen::Vector3d> directions_laser_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  std::uniform_real_distribution<double> unit_uniform_{0.0, 1.0};
  std::vector<double> noise_m_;
  std::vector<uint8_t> dropout_;
  int64_t rays_cast_ = 0;
};

}  // namespace simloc::sim
