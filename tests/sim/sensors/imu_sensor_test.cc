// Tests for the simulated AHRS: specific force and rates in the base frame, white noise that scales with the
// rate as documented (sigma = density * sqrt(rate)), a bias that really walks over time, an attitude filter whose
// error grows while the robot accelerates or turns and settles when it is still, and seeded determinism.
#include "sim/sensors/imu_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "localizer/common/pose.h"

namespace simloc::sim {
namespace {

constexpr double kRateHz = 200.0;
constexpr double kDt = 1.0 / kRateHz;

ImuParams Quiet() {
  ImuParams p;
  p.rate_hz = kRateHz;
  p.gyro_noise_density_rps_sqrt_hz = p.gyro_bias_walk_rps_sqrt_s = p.gyro_bias_initial_rps = 0;
  p.accel_noise_density_mps2_sqrt_hz = p.accel_bias_walk_mps2_sqrt_s = p.accel_bias_initial_mps2 = 0;
  return p;
}

double Tilt(const Imu& s) { return std::hypot(s.roll_rad, s.pitch_rad); }

TEST(ImuSensorTest, AtRestLevelReadsPlusGOnZ) {
  ImuSensor imu(Quiet(), 1);
  const Imu s = imu.Sample(0.5, ImuTruth{}, 0.0);
  EXPECT_TRUE(s.linear_acceleration_mps2.isApprox(Eigen::Vector3d(0, 0, kGravityMps2)));
  EXPECT_TRUE(s.angular_velocity_rps.isZero());
  EXPECT_EQ(s.stamp_s, 0.5);
  EXPECT_EQ(s.roll_rad, 0.0);
  EXPECT_EQ(s.pitch_rad, 0.0);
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
  // A pure roll tilts gravity into +y of the body: (0, g sin(roll), g cos(roll)).
  ImuSensor still(Quiet(), 1);
  ImuTruth rolled;
  rolled.T_world_base = MakePose(0, 0, 0, roll, pitch, 0);
  const Imu r = still.Sample(0, rolled, 0);
  EXPECT_NEAR(r.linear_acceleration_mps2.y(), kGravityMps2 * std::sin(roll) * std::cos(pitch), 1e-9);
  // Levelled at power-on from the accelerometer: exact when there is no noise and no acceleration.
  EXPECT_NEAR(r.roll_rad, roll, 1e-9);
  EXPECT_NEAR(r.pitch_rad, pitch, 1e-9);
}

// sigma per sample = density * sqrt(rate): quadrupling the rate doubles the per-sample spread.
TEST(ImuSensorTest, WhiteNoiseIsADensityAndScalesWithTheSquareRootOfTheRate) {
  const double gyro_density = 1e-3, accel_density = 4e-3;
  std::vector<double> gyro_sigma, accel_sigma;
  for (const double rate_hz : {100.0, 400.0}) {
    ImuParams p = Quiet();
    p.rate_hz = rate_hz;
    p.gyro_noise_density_rps_sqrt_hz = gyro_density;
    p.accel_noise_density_mps2_sqrt_hz = accel_density;
    ImuSensor imu(p, 3);
    EXPECT_DOUBLE_EQ(imu.gyro_sigma_per_sample_rps(), gyro_density * std::sqrt(rate_hz));
    const int n = 20000;
    double g2 = 0, a2 = 0;
    for (int i = 0; i < n; ++i) {
      const Imu s = imu.Sample(i / rate_hz, ImuTruth{}, i == 0 ? 0.0 : 1.0 / rate_hz);
      g2 += s.angular_velocity_rps.squaredNorm();
      a2 += (s.linear_acceleration_mps2 - Eigen::Vector3d(0, 0, kGravityMps2)).squaredNorm();
    }
    gyro_sigma.push_back(std::sqrt(g2 / (3 * n)));
    accel_sigma.push_back(std::sqrt(a2 / (3 * n)));
    // 60,000 draws: the sample sigma is good to about 0.3 %; 2 % leaves room and still fails a wrong model.
    EXPECT_NEAR(gyro_sigma.back(), gyro_density * std::sqrt(rate_hz), 0.02 * gyro_density * std::sqrt(rate_hz));
    EXPECT_NEAR(accel_sigma.back(), accel_density * std::sqrt(rate_hz), 0.02 * accel_density * std::sqrt(rate_hz));
  }
  EXPECT_NEAR(gyro_sigma[1] / gyro_sigma[0], 2.0, 0.05);
  EXPECT_NEAR(accel_sigma[1] / accel_sigma[0], 2.0, 0.05);
}

// The bias is a random walk: its increments over a lag L have zero mean and variance walk^2 * L, independently of
// where they start, and the spread over many sensors grows as sqrt(t). A constant bias (zero increments) or a
// bias redrawn every sample (no growth with the lag) fails.
TEST(ImuSensorTest, GyroBiasWalksWithVarianceGrowingLinearlyInTime) {
  ImuParams p = Quiet();
  p.gyro_bias_walk_rps_sqrt_s = 1e-3;
  // One sensor over 2,000 s: increments over non-overlapping 1 s and 16 s windows.
  ImuSensor imu(p, 11);
  const int samples = static_cast<int>(2000 * kRateHz);
  std::vector<Eigen::Vector3d> bias;
  bias.reserve(samples + 1);
  for (int i = 0; i <= samples; ++i) {
    bias.push_back(imu.Sample(i * kDt, ImuTruth{}, i == 0 ? 0.0 : kDt).angular_velocity_rps);
    ASSERT_TRUE(bias.back().isApprox(imu.gyro_bias_rps())) << "no white noise configured";
  }
  for (const double lag_s : {1.0, 16.0}) {
    const int step = static_cast<int>(lag_s * kRateHz);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int i = 0; i + step <= samples; i += step) {
      const Eigen::Vector3d d = bias[i + step] - bias[i];
      sum += d.sum();
      sum2 += d.squaredNorm();
      n += 3;
    }
    const double expected_sigma = 1e-3 * std::sqrt(lag_s);
    // n >= 375 increments: the sigma estimate is good to ~4 % (1 sigma); 15 % bounds it.
    EXPECT_NEAR(std::sqrt(sum2 / n), expected_sigma, 0.15 * expected_sigma) << "lag " << lag_s;
    EXPECT_NEAR(sum / n, 0.0, 4 * expected_sigma / std::sqrt(n)) << "lag " << lag_s;
  }
  // Ensemble of sensors: the spread at 25 s is sqrt(25 / 1) = 5 times the spread at 1 s.
  const int sensors = 400;
  double at1 = 0, at25 = 0;
  for (int k = 0; k < sensors; ++k) {
    ImuSensor s(p, 1000 + k);
    s.Sample(0, ImuTruth{}, 0);
    for (int i = 1; i <= static_cast<int>(25 * kRateHz); ++i) {
      const Imu sample = s.Sample(i * kDt, ImuTruth{}, kDt);
      if (i == static_cast<int>(kRateHz)) at1 += sample.angular_velocity_rps.squaredNorm();
      if (i == static_cast<int>(25 * kRateHz)) at25 += sample.angular_velocity_rps.squaredNorm();
    }
  }
  const double sigma1 = std::sqrt(at1 / (3 * sensors)), sigma25 = std::sqrt(at25 / (3 * sensors));
  EXPECT_NEAR(sigma1, 1e-3, 0.12e-3);
  EXPECT_NEAR(sigma25 / sigma1, 5.0, 0.8);
}

TEST(ImuSensorTest, TurnOnBiasIsDrawnOnceAndStays) {
  ImuParams p = Quiet();
  p.gyro_bias_initial_rps = 0.01;
  p.accel_bias_initial_mps2 = 0.05;
  ImuSensor imu(p, 4);
  const Eigen::Vector3d g0 = imu.gyro_bias_rps(), a0 = imu.accel_bias_mps2();
  EXPECT_GT(g0.norm(), 0.0);
  EXPECT_GT(a0.norm(), 0.0);
  for (int i = 0; i < 1000; ++i) imu.Sample(i * kDt, ImuTruth{}, i == 0 ? 0.0 : kDt);
  EXPECT_EQ(imu.gyro_bias_rps(), g0);  // no walk configured
  EXPECT_EQ(imu.accel_bias_mps2(), a0);
}

// Drives the filter with a truth stream for `seconds`, returning the last sample.
template <typename TruthAt>
Imu Drive(ImuSensor& imu, double t0, double seconds, TruthAt truth_at) {
  Imu s;
  const int n = static_cast<int>(std::lround(seconds * kRateHz));
  for (int i = 1; i <= n; ++i) {
    const double t = t0 + i * kDt;
    s = imu.Sample(t, truth_at(t), kDt);
  }
  return s;
}

// Forward acceleration points the specific force backwards-up, which the filter takes for a pitch; the error
// grows with the time constant and decays back when the acceleration stops.
TEST(ImuSensorTest, AttitudeErrorGrowsWhileAcceleratingAndSettlesWhenStill) {
  ImuParams p = Quiet();
  p.attitude_time_constant_s = 2.0;
  ImuSensor imu(p, 1);
  imu.Sample(0, ImuTruth{}, 0);
  const Imu still = Drive(imu, 0, 5, [](double) { return ImuTruth{}; });
  EXPECT_NEAR(Tilt(still), 0.0, 1e-12);
  ImuTruth accelerating;
  accelerating.linear_acceleration_world_mps2 = Eigen::Vector3d(1.0, 0, 0);
  const double tilt_equilibrium = std::atan(1.0 / kGravityMps2);
  const Imu after1 = Drive(imu, 5, 1.0, [&](double) { return accelerating; });
  const Imu after4 = Drive(imu, 6, 3.0, [&](double) { return accelerating; });
  // First-order response: 1 - exp(-t / tau) of the equilibrium.
  EXPECT_NEAR(-after1.pitch_rad, tilt_equilibrium * (1 - std::exp(-0.5)), 0.05 * tilt_equilibrium);
  EXPECT_NEAR(-after4.pitch_rad, tilt_equilibrium * (1 - std::exp(-2.0)), 0.05 * tilt_equilibrium);
  EXPECT_GT(-after4.pitch_rad, -after1.pitch_rad);
  EXPECT_NEAR(after4.roll_rad, 0.0, 1e-9);
  const Imu settled = Drive(imu, 9, 10.0, [](double) { return ImuTruth{}; });
  EXPECT_LT(Tilt(settled), 0.01 * tilt_equilibrium);
}

// Driving a circle: the centripetal acceleration at the base points to the centre (left of a left turn), the
// filter reads it as a roll, and the error grows towards atan(v omega / g), lagging as the turn goes on.
TEST(ImuSensorTest, AttitudeErrorGrowsInATurnAndSettlesAfterIt) {
  ImuParams p = Quiet();
  p.attitude_time_constant_s = 2.0;
  ImuSensor imu(p, 1);
  const double v = 0.7, omega = 0.5;
  auto circle = [&](double t) {
    ImuTruth truth;
    const double yaw = omega * t;
    truth.T_world_base = MakePose(0, 0, 0, 0, 0, yaw);
    truth.angular_velocity_world_rps = Eigen::Vector3d(0, 0, omega);
    truth.linear_acceleration_world_mps2 = v * omega * Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0);
    return truth;
  };
  imu.Sample(0, ImuTruth{}, 0);  // levelled while parked, then it drives off into the circle
  const double roll_equilibrium = std::atan(v * omega / kGravityMps2);
  // The filter's error is a tilt fixed in the world while the target (towards the centre) turns with the robot:
  // it chases it with a lag, and settles at 1 / sqrt(1 + (omega tau)^2) of it, 45 deg behind for omega tau = 1.
  const double lag = 1.0 / std::sqrt(1.0 + std::pow(omega * p.attitude_time_constant_s, 2));
  const Imu early = Drive(imu, 0, 1.0, circle);
  const Imu late = Drive(imu, 1.0, 9.0, circle);
  EXPECT_GT(Tilt(early), 0.2 * roll_equilibrium);
  EXPECT_GT(Tilt(late), Tilt(early));
  EXPECT_NEAR(Tilt(late), lag * roll_equilibrium, 0.05 * roll_equilibrium);
  // In a left turn the specific force leans towards the centre (+y in the body), as gravity does for a positive
  // roll, so the filter reads a positive roll.
  EXPECT_GT(late.roll_rad, 0.0);
  const double yaw_end = omega * 10.0;
  auto parked = [&](double) {
    ImuTruth truth;
    truth.T_world_base = MakePose(0, 0, 0, 0, 0, yaw_end);
    return truth;
  };
  const Imu settled = Drive(imu, 10.0, 12.0, parked);
  EXPECT_LT(Tilt(settled), 0.01 * roll_equilibrium);
}

// A gyro bias is integrated by the filter until the accelerometer correction balances it: a steady tilt of
// bias * time constant (small-angle), which a white-noise-on-truth model could never show.
TEST(ImuSensorTest, GyroBiasGivesASteadyTiltOfBiasTimesTheTimeConstant) {
  ImuParams p = Quiet();
  p.attitude_time_constant_s = 5.0;
  p.gyro_bias_initial_rps = 1e-3;
  ImuSensor imu(p, 8);
  imu.Sample(0, ImuTruth{}, 0);
  const Imu s = Drive(imu, 0, 60.0, [](double) { return ImuTruth{}; });
  const Eigen::Vector3d b = imu.gyro_bias_rps();
  const double expected = std::hypot(b.x(), b.y()) * p.attitude_time_constant_s;
  EXPECT_NEAR(Tilt(s), expected, 0.03 * expected);
}

TEST(ImuSensorTest, DefaultAhrsStaysWithinItsDataSheetClassWhenStill) {
  ImuParams p;  // MTi-3 class defaults: roll/pitch about 0.2 deg static
  double worst = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    ImuSensor imu(p, seed);
    imu.Sample(0, ImuTruth{}, 0);
    const Imu s = Drive(imu, 0, 60.0, [](double) { return ImuTruth{}; });
    worst = std::max(worst, Tilt(s));
  }
  EXPECT_GT(worst, 0.0);
  EXPECT_LT(worst, DegToRad(0.3));
}

TEST(ImuSensorTest, SameSeedSameStreamOtherSeedOtherStream) {
  ImuParams p;
  ImuSensor a(p, 5), b(p, 5), c(p, 6);
  ImuTruth moving;
  moving.angular_velocity_world_rps = Eigen::Vector3d(0, 0, 0.3);
  moving.linear_acceleration_world_mps2 = Eigen::Vector3d(0.5, 0.1, 0);
  for (int i = 0; i < 400; ++i) {
    const double dt = i == 0 ? 0.0 : kDt;
    const Imu sa = a.Sample(i * kDt, moving, dt), sb = b.Sample(i * kDt, moving, dt), sc = c.Sample(i * kDt, moving, dt);
    ASSERT_EQ(sa.angular_velocity_rps, sb.angular_velocity_rps);
    ASSERT_EQ(sa.linear_acceleration_mps2, sb.linear_acceleration_mps2);
    ASSERT_EQ(sa.roll_rad, sb.roll_rad);
    ASSERT_EQ(sa.pitch_rad, sb.pitch_rad);
    ASSERT_NE(sa.angular_velocity_rps, sc.angular_velocity_rps);
    if (i > 0) {
      ASSERT_NE(sa.roll_rad, sc.roll_rad);
    }
  }
}

// A teleport moves the robot without a single sample seeing it. Not told, the attitude filter still holds the
// old attitude and converges to the new one at its time constant (5.8 deg of pitch error after the campus kidnap
// of docs/active.md); carried (ImuSensor::Carry with the teleport's rotation), its error is what it was.
TEST(ImuSensorTest, ACarriedFilterKeepsItsAttitudeThroughATeleportAStaleOneLags) {
  ImuParams p = Quiet();
  p.attitude_time_constant_s = 10.0;
  const Eigen::Isometry3d before = MakePose(0, 0, 0, 0.01, -0.09, 0.3);  // 5 deg nose up
  const Eigen::Isometry3d after = MakePose(18, 0, 3, 0.0, 0.015, 0.3);  // ~1 deg nose down
  ImuSensor stale(p, 1), carried(p, 1);
  ImuTruth truth;
  truth.T_world_base = before;
  for (int i = 0; i < 2000; ++i) {
    stale.Sample(i * kDt, truth, i == 0 ? 0.0 : kDt);
    carried.Sample(i * kDt, truth, i == 0 ? 0.0 : kDt);
  }
  carried.Carry(after.linear() * before.linear().transpose());
  truth.T_world_base = after;
  const Imu s = stale.Sample(2000 * kDt, truth, kDt), c = carried.Sample(2000 * kDt, truth, kDt);
  EXPECT_NEAR(c.pitch_rad, 0.015, 1e-6);
  EXPECT_NEAR(c.roll_rad, 0.0, 1e-6);
  EXPECT_GT(std::abs(s.pitch_rad - 0.015), 0.09);  // still about the old 5 deg nose up
  // Before the first sample there is nothing to carry: the filter levels from the accelerometer as always.
  ImuSensor fresh(p, 1);
  fresh.Carry(after.linear());
  truth.T_world_base = after;
  EXPECT_NEAR(fresh.Sample(0, truth, 0).pitch_rad, 0.015, 1e-9);
}

TEST(ImuSensorTest, RejectsANonPositiveTimeConstantOrRate) {
  ImuParams p;
  p.attitude_time_constant_s = 0;
  EXPECT_THROW(ImuSensor(p, 1), std::invalid_argument);
  p = ImuParams{};
  p.rate_hz = 0;
  EXPECT_THROW(ImuSensor(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace simloc::sim
