// Noise and bias model of the simulated IMU.
#include "sim/sensors/imu_sensor.h"

#include <algorithm>
#include <cmath>

#include "localizer/common/pose.h"

namespace simloc::sim {

ImuSensor::ImuSensor(const ImuParams& params, uint64_t seed) : params_(params), rng_(seed) {}

Eigen::Vector3d ImuSensor::Gaussian3(double sigma) {
  // Sequenced draws: the order of function arguments is unspecified, so never draw inside one expression.
  const double x = unit_normal_(rng_);
  const double y = unit_normal_(rng_);
  const double z = unit_normal_(rng_);
  return sigma * Eigen::Vector3d(x, y, z);
}

Imu ImuSensor::Sample(double stamp_s, const ImuTruth& truth, double dt_s) {
  const double sqrt_dt = std::sqrt(std::max(0.0, dt_s));
  gyro_bias_rps_ += Gaussian3(params_.gyro_bias_walk_rps * sqrt_dt);
  accel_bias_mps2_ += Gaussian3(params_.accel_bias_walk_mps2 * sqrt_dt);

  const Eigen::Matrix3d R_world_base = truth.T_world_base.linear();
  const Eigen::Vector3d gravity_world(0.0, 0.0, -kGravityMps2);
  Imu imu;
  imu.stamp_s = stamp_s;
  imu.angular_velocity_rps =
      R_world_base.transpose() * truth.angular_velocity_world_rps + gyro_bias_rps_ + Gaussian3(params_.gyro_noise_rps);
  imu.linear_acceleration_mps2 = R_world_base.transpose() * (truth.linear_acceleration_world_mps2 - gravity_world) +
                                 accel_bias_mps2_ + Gaussian3(params_.accel_noise_mps2);
  const Rpy rpy = RpyFromRotation(R_world_base);
  const double roll_noise = unit_normal_(rng_);
  const double pitch_noise = unit_normal_(rng_);
  imu.roll_rad = rpy.roll_rad + params_.attitude_noise_rad * roll_noise;
  imu.pitch_rad = rpy.pitch_rad + params_.attitude_noise_rad * pitch_noise;
  return imu;
}

}  // namespace simloc::sim
