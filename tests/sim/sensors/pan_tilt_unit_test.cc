// Tests for the pan/tilt unit: trapezoidal rate and acceleration limits, joint limits, sweep reversal, counted
// sweeps, the encoder's quantisation and jitter, and the tilt sign convention of the laser mount.
#include "sim/sensors/pan_tilt_unit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace simloc::sim {
namespace {

constexpr double kDt = 1.0 / 240.0;
constexpr double kTolerance = 1e-9;

PanTiltParams Params() {
  PanTiltParams p;
  p.max_rate_rps = 1.0;
  p.max_accel_rps2 = 4.0;
  p.encoder_noise_rad = 0.0;
  p.encoder_resolution_rad = 0.0002;
  return p;
}

TEST(PanTiltUnitTest, MoveRespectsRateAndAccelerationLimitsAndTakesTheTrapezoidTime) {
  PanTiltUnit ptu(Params(), 1);
  ptu.CommandTilt(0.5);
  double prev_rate = 0.0;
  int steps = 0;
  while (!ptu.tilt_settled() && steps < 10000) {
    ptu.Step(kDt);
    ++steps;
    const double rate = ptu.state().tilt_rate_rps;
    EXPECT_LE(std::abs(rate), 1.0 + kTolerance);
    EXPECT_LE(std::abs(rate - prev_rate), 4.0 * kDt + kTolerance);
    EXPECT_LE(ptu.state().tilt_rad, 0.5 + kTolerance);  // no overshoot
    prev_rate = rate;
  }
  EXPECT_DOUBLE_EQ(ptu.state().tilt_rad, 0.5);
  // 0.25 s accelerating (0.125 rad), 0.25 s cruising at 1 rad/s (0.25 rad), 0.25 s braking (0.125 rad).
  EXPECT_NEAR(steps * kDt, 0.75, 3 * kDt);
}

TEST(PanTiltUnitTest, SettlesExactlyOnAnyTargetWithoutDithering) {
  PanTiltParams p = Params();
  p.max_rate_rps = 60.0 * std::numbers::pi / 180;  // the robot file's figures
  p.max_accel_rps2 = 240.0 * std::numbers::pi / 180;
  PanTiltUnit ptu(p, 1);
  for (const double target : {0.3, -0.7, 0.05, 0.0001, -0.0001, 0.7}) {
    ptu.CommandTilt(target);
    int steps = 0;
    while (!ptu.tilt_settled() && steps < 240 * 3) {
      ptu.Step(kDt);
      ++steps;
    }
    EXPECT_TRUE(ptu.tilt_settled()) << target;
    EXPECT_EQ(ptu.state().tilt_rad, target);
    for (int i = 0; i < 100; ++i) ptu.Step(kDt);
    EXPECT_EQ(ptu.state().tilt_rad, target);
    EXPECT_EQ(ptu.state().tilt_rate_rps, 0.0);
  }
}

TEST(PanTiltUnitTest, ShortMoveIsTriangular) {
  PanTiltUnit ptu(Params(), 1);
  ptu.CommandTilt(0.04);  // too short to reach 1 rad/s: peak sqrt(a d) = 0.4 rad/s
  double peak = 0.0;
  int steps = 0;
  while (!ptu.tilt_settled() && steps < 10000) {
    ptu.Step(kDt);
    peak = std::max(peak, std::abs(ptu.state().tilt_rate_rps));
    ++steps;
  }
  EXPECT_NEAR(peak, 0.4, 0.03);
  EXPECT_NEAR(steps * kDt, 2 * std::sqrt(0.04 / 4.0), 3 * kDt);
}

TEST(PanTiltUnitTest, TargetsAreClampedToJointLimits) {
  PanTiltUnit ptu(Params(), 1);
  ptu.CommandTilt(2.0);
  ptu.CommandPan(-5.0);
  for (int i = 0; i < 240 * 10; ++i) ptu.Step(kDt);
  EXPECT_DOUBLE_EQ(ptu.state().tilt_rad, Params().tilt_max_rad);
  EXPECT_DOUBLE_EQ(ptu.state().pan_rad, Params().pan_min_rad);
}

TEST(PanTiltUnitTest, SweepReversesAtBothEndsAndStaysBetweenThem) {
  PanTiltUnit ptu(Params(), 1);
  const double from = 0.0, to = -std::numbers::pi / 4;
  ptu.CommandTiltSweep(from, to, 0.5);
  double lo = 0, hi = 0;
  int reversals = 0;
  double prev_rate = 0.0;
  for (int i = 0; i < 240 * 10; ++i) {
    ptu.Step(kDt);
    const PanTiltState& s = ptu.state();
    lo = std::min(lo, s.tilt_rad);
    hi = std::max(hi, s.tilt_rad);
    EXPECT_LE(std::abs(s.tilt_rate_rps), 0.5 + kTolerance);
    if (prev_rate != 0.0 && s.tilt_rate_rps != 0.0 && (prev_rate > 0) != (s.tilt_rate_rps > 0)) ++reversals;
    if (s.tilt_rate_rps != 0.0) prev_rate = s.tilt_rate_rps;
  }
  EXPECT_NEAR(lo, to, kTolerance);
  EXPECT_NEAR(hi, from, kTolerance);
  // Each pass: 0.785 rad at 0.5 rad/s plus 0.125 s ramps, about 1.7 s: 10 s hold 5 to 6 passes.
  EXPECT_GE(reversals, 4);
  EXPECT_GE(ptu.sweep_passes_done(), 5);
  EXPECT_TRUE(ptu.sweeping());
}

TEST(PanTiltUnitTest, CountedSweepEndsBackAtTheStart) {
  PanTiltUnit ptu(Params(), 1);
  ptu.CommandTiltSweep(0.0, -0.6, 1.0, 2);
  int steps = 0;
  while (ptu.sweeping() && steps < 100000) {
    ptu.Step(kDt);
    ++steps;
  }
  EXPECT_EQ(ptu.sweep_passes_done(), 2);
  EXPECT_TRUE(ptu.tilt_settled());
  EXPECT_DOUBLE_EQ(ptu.state().tilt_rad, 0.0);
}

// Every half-sweep gets its own, increasing index, which changes exactly when the tilt reaches an end; -1
// while not sweeping. The request id follows the last command.
TEST(PanTiltUnitTest, HalfSweepsAreNumberedAndCarryTheRequestId) {
  PanTiltUnit ptu(Params(), 1);
  EXPECT_EQ(ptu.sweep_index(), -1);
  ptu.CommandTiltSweep(0.0, -0.6, 1.0, 3, 42);
  EXPECT_EQ(ptu.request_id(), 42u);
  EXPECT_EQ(ptu.sweep_index(), 0);
  std::vector<int> indices = {0};
  std::vector<double> tilt_at_change;
  while (ptu.sweeping()) {
    ptu.Step(kDt);
    if (ptu.sweep_index() != indices.back()) {
      indices.push_back(ptu.sweep_index());
      tilt_at_change.push_back(ptu.state().tilt_rad);
    }
  }
  // 0 -> -0.6 (index 0), back to 0 (1), to -0.6 again (2), then it stops (-1).
  EXPECT_EQ(indices, (std::vector<int>{0, 1, 2, -1}));
  ASSERT_EQ(tilt_at_change.size(), 3u);
  EXPECT_NEAR(tilt_at_change[0], -0.6, kTolerance);
  EXPECT_NEAR(tilt_at_change[1], 0.0, kTolerance);
  EXPECT_NEAR(tilt_at_change[2], -0.6, kTolerance);
  // A new sweep continues the numbering; a tilt command ends it and takes its own id.
  ptu.CommandTiltSweep(0.0, -0.6, 1.0, -1, 43);
  EXPECT_EQ(ptu.sweep_index(), 3);
  ptu.CommandTilt(0.1, 44);
  EXPECT_EQ(ptu.sweep_index(), -1);
  EXPECT_EQ(ptu.request_id(), 44u);
}

TEST(PanTiltUnitTest, EncoderIsQuantisedToItsResolution) {
  PanTiltParams p = Params();
  p.encoder_resolution_rad = 0.01;
  PanTiltUnit ptu(p, 1, 0.123456);
  const double reading = ptu.ReadTiltEncoder();
  EXPECT_NEAR(reading / 0.01, std::round(reading / 0.01), 1e-9);
  EXPECT_NEAR(reading, 0.12, 1e-12);
}

TEST(PanTiltUnitTest, EncoderJitterHasTheConfiguredSpread) {
  PanTiltParams p = Params();
  p.encoder_resolution_rad = 0.0002;
  p.encoder_noise_rad = 0.003;
  PanTiltUnit ptu(p, 77, 0.3);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double e = ptu.ReadTiltEncoder() - 0.3;
    sum += e;
    sum2 += e * e;
  }
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_NEAR(sum / n, 0.0, 1e-4);
  EXPECT_NEAR(sd, std::sqrt(0.003 * 0.003 + 0.0002 * 0.0002 / 12), 0.003 * 0.03);
}

TEST(PanTiltUnitTest, PositiveTiltPointsTheBeamPlaneDownAndPositivePanLeft) {
  PanTiltParams p = Params();
  p.T_base_pantilt.translation() = Eigen::Vector3d(0.1, 0.0, 0.4);
  const Eigen::Isometry3d down = LaserPoseInBase(p, 0.3, 0.0);
  EXPECT_LT(down.linear().col(0).z(), 0.0);
  EXPECT_NEAR(down.linear().col(0).z(), -std::sin(0.3), 1e-12);
  EXPECT_TRUE(down.translation().isApprox(Eigen::Vector3d(0.1, 0.0, 0.4)));
  const Eigen::Isometry3d left = LaserPoseInBase(p, 0.0, 0.3);
  EXPECT_NEAR(left.linear().col(0).y(), std::sin(0.3), 1e-12);
}

}  // namespace
}  // namespace simloc::sim
