#include "localizer/common/pose.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace simloc {
namespace {

constexpr double kTolerance = 1e-9;

TEST(PoseTest, RpyRoundTripsAwayFromGimbalLock) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> roll(-3.0, 3.0), pitch(-1.5, 1.5), yaw(-3.1, 3.1);
  for (int i = 0; i < 1000; ++i) {
    const Rpy in{roll(rng), pitch(rng), yaw(rng)};
    const Rpy out = RpyFromRotation(RotationFromRpy(in));
    EXPECT_NEAR(in.roll_rad, out.roll_rad, kTolerance);
    EXPECT_NEAR(in.pitch_rad, out.pitch_rad, kTolerance);
    EXPECT_NEAR(in.yaw_rad, out.yaw_rad, kTolerance);
  }
}

TEST(PoseTest, YawTurnsXTowardsY) {
  const Eigen::Vector3d x = RotationFromRpy({0, 0, std::numbers::pi / 2}) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x.y(), 1.0, kTolerance);
}

TEST(PoseTest, PositivePitchTiltsXDown) {
  const Eigen::Vector3d x = RotationFromRpy({0, 0.3, 0}) * Eigen::Vector3d::UnitX();
  EXPECT_LT(x.z(), 0.0);
}

TEST(PoseTest, WrapAngleStaysInRange) {
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = WrapAngle(a);
    EXPECT_GE(w, -std::numbers::pi);
    EXPECT_LT(w, std::numbers::pi);
    EXPECT_NEAR(std::remainder(a - w, 2 * std::numbers::pi), 0.0, 1e-9);
  }
}

TEST(PoseTest, TumLineIsCanonical) {
  const Isometry3 T = MakePose(1, 2, 3, 0.1, 0.2, 0.3);
  Isometry3 T2 = T;
  EXPECT_EQ(TumLine(1.5, T), TumLine(1.5, T2));
  EXPECT_EQ(TumLine(0.0, Isometry3::Identity()), "0.000000 0.000000 0.000000 0.000000 0.000000000 0.000000000 0.000000000 1.000000000\n");
}

}  // namespace
}  // namespace simloc
