// Tests for the wheel odometry: encoder quantisation, the systematic scale and track errors of a straight
// drive and a turn on the spot, and the drift that tick noise alone causes.
#include "sim/sensors/wheel_odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "localizer/common/pose.h"

namespace simloc::sim {
namespace {

OdometryParams Exact() {
  OdometryParams p;
  p.scale_error_left = p.scale_error_right = p.track_error = p.noise_per_tick = 0.0;
  return p;
}

// Drives the odometry with all four wheels at the same per-side angles, in 100 steps.
Odometry Drive(WheelOdometry& odo, double left_rad, double right_rad) {
  Odometry last = odo.Update(0.0, {0, 0, 0, 0});
  for (int i = 1; i <= 100; ++i) {
    const double l = left_rad * i / 100, r = right_rad * i / 100;
    last = odo.Update(i * 0.02, {l, r, l, r});
  }
  return last;
}

TEST(WheelOdometryTest, StraightDriveIsScaledByTheRadiusError) {
  OdometryParams p = Exact();
  p.scale_error_left = p.scale_error_right = 0.02;
  WheelParams wheels;
  WheelOdometry odo(p, wheels, 1);
  const double distance_m = 10.0;
  const Odometry o = Drive(odo, distance_m / wheels.radius_m, distance_m / wheels.radius_m);
  const double tick_m = 2 * std::numbers::pi * wheels.radius_m / p.encoder_ticks_per_rev;
  EXPECT_NEAR(o.T_odom_base.translation().x(), 1.02 * distance_m, 1.02 * tick_m);
  EXPECT_NEAR(o.T_odom_base.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(odo.yaw_rad(), 0.0, 1e-12);
  EXPECT_NEAR(o.v_mps, 1.02 * distance_m / 100 / 0.02, 0.05);
}

TEST(WheelOdometryTest, UnequalScaleErrorsCurveAStraightDrive) {
  OdometryParams p = Exact();
  p.scale_error_left = 0.01;
  p.scale_error_right = -0.01;
  WheelParams wheels;
  WheelOdometry odo(p, wheels, 1);
  const double angle = 10.0 / wheels.radius_m;
  Drive(odo, angle, angle);
  // Heading error (d_r - d_l) / track = 10 m * (-0.02) / 0.40 m = -0.5 rad, to a tick or two.
  EXPECT_NEAR(odo.yaw_rad(), -0.5, 0.01);
}

TEST(WheelOdometryTest, TurnOnTheSpotUsesTheEffectiveTrack) {
  OdometryParams p = Exact();
  p.track_error = 0.25;
  WheelParams wheels;
  WheelOdometry odo(p, wheels, 1);
  const double phi = 3.0;  // each wheel turns 3 rad, left backwards
  const Odometry o = Drive(odo, -phi, phi);
  const double expected = 2 * phi * wheels.radius_m / (wheels.track_m * 1.25);
  EXPECT_NEAR(odo.yaw_rad(), expected, 0.01);
  EXPECT_NEAR(o.T_odom_base.translation().norm(), 0.0, 1e-3);
  EXPECT_NEAR(RpyFromRotation(o.T_odom_base.linear()).yaw_rad, expected, 0.01);
}

TEST(WheelOdometryTest, EncoderTicksQuantiseTheTravel) {
  OdometryParams p = Exact();
  p.encoder_ticks_per_rev = 4;  // a quarter turn per tick
  WheelParams wheels;
  WheelOdometry odo(p, wheels, 1);
  odo.Update(0.0, {0, 0, 0, 0});
  const Odometry o = odo.Update(0.1, {1.5, 1.5, 1.5, 1.5});  // 1.5 rad = 0.95 ticks: no tick yet
  EXPECT_EQ(o.T_odom_base.translation().x(), 0.0);
  const Odometry o2 = odo.Update(0.2, {1.6, 1.6, 1.6, 1.6});  // 1.02 ticks
  EXPECT_NEAR(o2.T_odom_base.translation().x(), std::numbers::pi / 2 * wheels.radius_m, 1e-12);
}

TEST(WheelOdometryTest, TickNoiseMakesAStandingRobotDriftDeterministically) {
  OdometryParams p = Exact();
  p.noise_per_tick = 0.5;
  WheelParams wheels;
  WheelOdometry a(p, wheels, 4), b(p, wheels, 4);
  for (int i = 0; i < 500; ++i) {
    a.Update(i * 0.02, {0, 0, 0, 0});
    b.Update(i * 0.02, {0, 0, 0, 0});
  }
  EXPECT_NE(a.yaw_rad(), 0.0);
  EXPECT_EQ(a.yaw_rad(), b.yaw_rad());
  EXPECT_EQ(a.x_m(), b.x_m());
}

}  // namespace
}  // namespace simloc::sim
