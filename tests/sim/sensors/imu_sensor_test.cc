// Tests for the simulated IMU: specific force and rates in the base frame, white-noise spread, the bias
// random walk growing with sqrt(time), and the attitude output.
#include "sim/sensors/imu_sensor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localizer/common/pose.h"

namespace simloc::sim {
namespace {

ImuParams Quiet() {
  ImuParams p;
  p.gyro_noise_rps = p.gyro_bias_walk_rps = p.accel_noise_mps2 = p.accel_bias_walk_mps2 = p.attitude_noise_rad = 0;
  return p;
}

TEST(ImuSensorTest, AtRestLevelReadsPlusGOnZ) {
  ImuSensor imu(Quiet(), 1);
  const Imu s = imu.Sample(0.5, ImuTruth{}, 0.005);
  EXPECT_TRUE(s.linear_acceleration_mps2.isApprox(Eigen::Vector3d(0, 0, kGravityMps2)));
  EXPECT_TRUE(s.angular_velocity_rps.isZero());
  EXPECT_EQ(s.stamp_s, 0.5);
}

TEST(ImuSensorTest, RolledBodySeesGravityAndRatesInItsOwnFrame) {
  ImuSensor imu(Quiet(), 1);
  ImuTruth truth;
  const double roll = 0.2, pitch = -0.1;
  truth.T_world_base = MakePose(1, 2, 3, roll, pitch, 0.7);
  truth.angular_velocity_world_rps = Eigen::Vector3d(0, 0, 0.5);
  truth.linear_acceleration_world_mps2 = Eigen::Vector3d(1.0, 0, 0);
  const Imu s = imu.Sample(0, truth, 0);
  const Eigen::Matrix3d R = truth.T_world_base.linear();
  EXPECT_TRUE(s.angular_velocity_rps.isApprox(R.transpose() * Eigen::Vector3d(0, 0, 0.5)));
  EXPECT_TRUE(s.linear_acceleration_mps2.isApprox(R.transpose() * Eigen::Vector3d(1.0, 0, kGravityMps2)));
  EXPECT_NEAR(s.roll_rad, roll, 1e-12);
  EXPECT_NEAR(s.pitch_rad, pitch, 1e-12);
  // A pure roll tilts gravity into +y of the body: (0, g sin(roll), g cos(roll)).
  ImuTruth rolled;
  rolled.T_world_base = MakePose(0, 0, 0, roll, 0, 0);
  const Imu r = imu.Sample(0, rolled, 0);
  EXPECT_NEAR(r.linear_acceleration_mps2.y(), kGravityMps2 * std::sin(roll), 1e-9);
  EXPECT_NEAR(r.linear_acceleration_mps2.z(), kGravityMps2 * std::cos(roll), 1e-9);
}

TEST(ImuSensorTest, WhiteNoiseHasTheConfiguredSpread) {
  ImuParams p = Quiet();
  p.gyro_noise_rps = 0.01;
  p.accel_noise_mps2 = 0.05;
  p.attitude_noise_rad = 0.003;
  ImuSensor imu(p, 3);
  const int n = 20000;
  double g2 = 0, a2 = 0, r2 = 0;
  for (int i = 0; i < n; ++i) {
    const Imu s = imu.Sample(i * 0.005, ImuTruth{}, 0.005);
    g2 += s.angular_velocity_rps.squaredNorm();
    a2 += (s.linear_acceleration_mps2 - Eigen::Vector3d(0, 0, kGravityMps2)).squaredNorm();
    r2 += s.roll_rad * s.roll_rad;
  }
  EXPECT_NEAR(std::sqrt(g2 / (3 * n)), 0.01, 0.01 * 0.03);
  EXPECT_NEAR(std::sqrt(a2 / (3 * n)), 0.05, 0.05 * 0.03);
  EXPECT_NEAR(std::sqrt(r2 / n), 0.003, 0.003 * 0.03);
}

TEST(ImuSensorTest, BiasRandomWalkGrowsWithTheSquareRootOfTime) {
  ImuParams p = Quiet();
  p.gyro_bias_walk_rps = 0.001;
  const int sensors = 400;
  const double dt = 0.005, t_end = 25.0;
  double sum2 = 0;
  for (int k = 0; k < sensors; ++k) {
    ImuSensor imu(p, 1000 + k);
    Imu s;
    for (double t = dt; t <= t_end + 1e-9; t += dt) s = imu.Sample(t, ImuTruth{}, dt);
    sum2 += s.angular_velocity_rps.squaredNorm();
  }
  // Each axis: variance walk^2 * t = 1e-6 * 25; over 1200 axes the estimate is good to about 4%.
  EXPECT_NEAR(std::sqrt(sum2 / (3 * sensors)), 0.001 * std::sqrt(t_end), 0.001 * std::sqrt(t_end) * 0.12);
}

TEST(ImuSensorTest, SeedsGiveIndependentReproducibleStreams) {
  ImuParams p;
  ImuSensor a(p, 5), b(p, 5), c(p, 6);
  const Imu sa = a.Sample(0, ImuTruth{}, 0.005), sb = b.Sample(0, ImuTruth{}, 0.005), sc = c.Sample(0, ImuTruth{}, 0.005);
  EXPECT_EQ(sa.angular_velocity_rps, sb.angular_velocity_rps);
  EXPECT_NE(sa.angular_velocity_rps, sc.angular_velocity_rps);
}

}  // namespace
}  // namespace simloc::sim
