// Noise, bias and attitude-filter model of the simulated IMU.
#include "sim/sensors/imu_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "localizer/common/pose.h"

namespace simloc::sim {

ImuSensor::ImuSensor(const ImuParams& params, uint64_t seed) : params_(params), rng_(seed) {
  if (!(params_.rate_hz > 0)) throw std::invalid_argument("ImuSensor: rate_hz must be positive");
  if (!(params_.attitude_time_constant_s > 0)) {
    throw std::invalid_argument("ImuSensor: attitude_time_constant_s must be positive");
  }
  gyro_bias_rps_ = Gaussian3(params_.gyro_bias_initial_rps);
  accel_bias_mps2_ = Gaussian3(params_.accel_bias_initial_mps2);
}

double ImuSensor::gyro_sigma_per_sample_rps() const {
  return params_.gyro_noise_density_rps_sqrt_hz * std::sqrt(params_.rate_hz);
}

double ImuSensor::accel_sigma_per_sample_mps2() const {
  return params_.accel_noise_density_mps2_sqrt_hz * std::sqrt(params_.rate_hz);
}

Eigen::Vector3d ImuSensor::Gaussian3(double sigma) {
  // Sequenced draws: the order of function arguments is unspecified, so never draw inside one expression.
  const double x = unit_normal_(rng_);
  const double y = unit_normal_(rng_);
  const double z = unit_normal_(rng_);
  return sigma * Eigen::Vector3d(x, y, z);
}

void ImuSensor::UpdateAttitude(const Eigen::Vector3d& gyro_rps, const Eigen::Vector3d& accel_mps2, double dt_s,
                               const Eigen::Isometry3d& T_world_base) {
  const double accel_norm = accel_mps2.norm();
  if (!q_world_base_est_) {
    // Power-on levelling from the accelerometer alone; heading is not observable, and roll and pitch of the
    // estimate do not depend on it, so it starts at the true heading.
    const double roll = std::atan2(accel_mps2.y(), accel_mps2.z());
    const double pitch = std::atan2(-accel_mps2.x(), std::hypot(accel_mps2.y(), accel_mps2.z()));
    const Rpy truth = RpyFromRotation(T_world_base.linear());
    q_world_base_est_ = Eigen::Quaterniond(MakePose(0, 0, 0, roll, pitch, truth.yaw_rad).linear());
    return;
  }
  if (!(dt_s > 0)) return;
  // Explicit complementary filter (Mahony et al. 2008): the correction rate turns the estimated up direction in
  // the body frame towards the measured one, at 1 / time constant. In free fall there is no direction to trust.
  const Eigen::Vector3d up_est_base = q_world_base_est_->conjugate() * Eigen::Vector3d::UnitZ();
  Eigen::Vector3d rate_rps = gyro_rps;
  if (accel_norm > 1e-6) {
    rate_rps += (accel_mps2 / accel_norm).cross(up_est_base) / params_.attitude_time_constant_s;
  }
  const double angle = rate_rps.norm() * dt_s;
  if (angle > 0) {
    *q_world_base_est_ = *q_world_base_est_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate_rps.normalized()));
    q_world_base_est_->normalize();
  }
}

void ImuSensor::Carry(const Eigen::Matrix3d& R_delta_world) {
  if (!q_world_base_est_) return;
  *q_world_base_est_ = Eigen::Quaterniond(R_delta_world) * *q_world_base_est_;
  q_world_base_est_->normalize();
}

Imu ImuSensor::Sample(double stamp_s, const ImuTruth& truth, double dt_s) {
  const double sqrt_dt = std::sqrt(std::max(0.0, dt_s));
  gyro_bias_rps_ += Gaussian3(params_.gyro_bias_walk_rps_sqrt_s * sqrt_dt);
  accel_bias_mps2_ += Gaussian3(params_.accel_bias_walk_mps2_sqrt_s * sqrt_dt);

  const Eigen::Matrix3d R_world_base = truth.T_world_base.linear();
  const Eigen::Vector3d gravity_world(0.0, 0.0, -kGravityMps2);
  Imu imu;
  imu.stamp_s = stamp_s;
  imu.angular_velocity_rps = R_world_base.transpose() * truth.angular_velocity_world_rps + gyro_bias_rps_ +
                             Gaussian3(gyro_sigma_per_sample_rps());
  imu.linear_acceleration_mps2 = R_world_base.transpose() * (truth.linear_acceleration_world_mps2 - gravity_world) +
                                 accel_bias_mps2_ + Gaussian3(accel_sigma_per_sample_mps2());
  // The filter sees exactly what the unit outputs, noise and biases included.
  UpdateAttitude(imu.angular_velocity_rps, imu.linear_acceleration_mps2, dt_s, truth.T_world_base);
  const Rpy rpy = RpyFromRotation(q_world_base_est_->toRotationMatrix());
  imu.roll_rad = rpy.roll_rad;
  imu.pitch_rad = rpy.pitch_rad;
  return imu;
}

}  // namespace simloc::sim
