// ImuSensor: the simulated IMU, mounted at the base frame, as a MEMS AHRS reports it. Angular rate and specific
// force (acceleration minus gravity, so +9.81 m/s^2 on z at rest) in the base frame, each with white noise and a
// bias (a turn-on value plus a random walk); roll and pitch from the unit's own attitude filter, a complementary
// filter that integrates the measured rates and pulls the estimate towards the accelerometer's gravity direction
// with a time constant. So the attitude drifts with the gyro bias, tilts while the robot accelerates or turns
// (the accelerometer then does not point along gravity), and settles back when it is still, as a real AHRS does.
//
// White noise is given as a density (data-sheet units, rad/s/sqrt(Hz) and m/s^2/sqrt(Hz)): the sigma of one
// sample is density * sqrt(rate_hz), so a faster IMU has noisier samples of the same band-limited sensor. The
// bias random walk (rad/s/sqrt(s), m/s^2/sqrt(s)) grows with the time between samples. All draws come from the
// sensor's own seeded generator.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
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
  // Throws std::invalid_argument for a non-positive rate or time constant (the robot loader rejects them first).
  ImuSensor(const ImuParams& params, uint64_t seed);

  // dt_s: time since the previous sample (drives the bias walk and the attitude filter; 0 for the first sample,
  // which levels the filter from the accelerometer as an AHRS does at power-on).
  Imu Sample(double stamp_s, const ImuTruth& truth, double dt_s);

  // The robot was moved by the world rotation R_delta (R_world_base_after = R_delta * R_world_base_before) in a way
  // the samples did not see (a teleport): the attitude filter's estimate turns by the same rotation, as it would
  // have had it integrated the carrying, so its error is what it was before. No effect before the first sample.
  void Carry(const Eigen::Matrix3d& R_delta_world);

  const Eigen::Vector3d& gyro_bias_rps() const { return gyro_bias_rps_; }
  const Eigen::Vector3d& accel_bias_mps2() const { return accel_bias_mps2_; }
  // White-noise sigma of one sample: density * sqrt(rate_hz).
  double gyro_sigma_per_sample_rps() const;
  double accel_sigma_per_sample_mps2() const;

 private:
  Eigen::Vector3d Gaussian3(double sigma);
  void UpdateAttitude(const Eigen::Vector3d& gyro_rps, const Eigen::Vector3d& accel_mps2, double dt_s,
                      const Eigen::Isometry3d& T_world_base);

  ImuParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  Eigen::Vector3d gyro_bias_rps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mps2_ = Eigen::Vector3d::Zero();
  std::optional<Eigen::Quaterniond> q_world_base_est_;  // the filter's attitude; unset until the first sample
};

}  // namespace simloc::sim
