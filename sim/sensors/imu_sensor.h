// ImuSensor: the simulated IMU, mounted at the base frame. It turns the physics ground truth into what a MEMS
// IMU with an attitude filter reports: angular rate and specific force (acceleration minus gravity, so +9.81 m/s^2
// on z at rest) in the base frame, each with white noise plus a bias that random-walks with the time between
// samples, and the absolute roll and pitch with white noise. Noise comes from the sensor's own seeded generator.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>

#include "localizer/common/messages.h"
#include "sim/robot/robot_description.h"

namespace simloc::sim {

inline constexpr double kGravityMps2 = 9.80665;

// Ground truth at the sample time, world frame.
struct ImuTruth {
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  Eigen::Vector3d angular_velocity_world_rps = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_acceleration_world_mps2 = Eigen::Vector3d::Zero();
};

class ImuSensor {
 public:
  ImuSensor(const ImuParams& params, uint64_t seed);

  // dt_s: time since the previous sample (drives the bias random walk; 0 for the first sample).
  Imu Sample(double stamp_s, const ImuTruth& truth, double dt_s);

  const Eigen::Vector3d& gyro_bias_rps() const { return gyro_bias_rps_; }
  const Eigen::Vector3d& accel_bias_mps2() const { return accel_bias_mps2_; }

 private:
  Eigen::Vector3d Gaussian3(double sigma);

  ImuParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  Eigen::Vector3d gyro_bias_rps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mps2_ = Eigen::Vector3d::Zero();
};

}  // namespace simloc::sim
