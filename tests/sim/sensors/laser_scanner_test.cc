// Tests for the simulated SICK LMS laser: geometry against hand-computed ranges, the tilt convention, max-range
// readings, and the noise and dropout statistics with fixed seeds.
#include "sim/sensors/laser_scanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/sensors/pan_tilt_unit.h"
#include "sim/world/world_raycaster.h"

namespace simloc::sim {
namespace {

constexpr double kTolerance = 1e-6;
constexpr double kDeg = std::numbers::pi / 180.0;

// Flat ground at z = 0 over [-50, 50]^2.
WorldDescription FlatWorld() {
  WorldDescription w;
  w.name = "test";
  w.materials.push_back(Material{});
  Heightfield& h = w.terrain;
  h.cols = h.rows = 11;
  h.cell_m = 10.0;
  h.origin_x_m = h.origin_y_m = -50.0;
  h.heights_m.assign(121, 0.0f);
  return w;
}

void AddBox(WorldDescription& w, const Eigen::Vector3d& centre, const Eigen::Vector3d& half_extents) {
  Shape s;
  s.kind = ShapeKind::kBox;
  s.T_world_shape = Eigen::Isometry3d::Identity();
  s.T_world_shape.translation() = centre;
  s.half_extents_m = half_extents;
  w.shapes.push_back(s);
}

// A wall whose face is the plane x = 5, 20 m wide, 6 m tall.
WorldDescription WallWorld() {
  WorldDescription w = FlatWorld();
  AddBox(w, {5.5, 0.0, 3.0}, {0.5, 10.0, 3.0});
  return w;
}

LaserParams NoiseFree() {
  LaserParams p;
  p.range_noise_m = 0.0;
  p.dropout_probability = 0.0;
  return p;
}

// The laser 1 m above the base origin, the base at the world origin facing +x.
PanTiltParams MountOneMetreUp() {
  PanTiltParams p;
  p.T_base_pantilt = Eigen::Isometry3d::Identity();
  p.T_base_pantilt.translation() = Eigen::Vector3d(0, 0, 1.0);
  return p;
}

LaserPoseAtScan PoseAtTilt(double tilt_rad) {
  LaserPoseAtScan pose;
  pose.T_base_laser_true = LaserPoseInBase(MountOneMetreUp(), tilt_rad, 0.0);
  pose.T_base_laser_measured = pose.T_base_laser_true;
  pose.tilt_encoder_rad = tilt_rad;
  return pose;
}

TEST(LaserScannerTest, BeamAnglesRunRightToLeft) {
  LaserScanner laser(NoiseFree(), 1);
  const auto& a = laser.beam_angles_rad();
  ASSERT_EQ(a.size(), 181u);
  EXPECT_NEAR(a.front(), -std::numbers::pi / 2, 1e-6);
  EXPECT_NEAR(a[90], 0.0, 1e-6);
  EXPECT_NEAR(a.back(), std::numbers::pi / 2, 1e-6);
  EXPECT_NEAR(a[1] - a[0], 1.0 * kDeg, 1e-6);
}

TEST(LaserScannerTest, RangesToAWallAtAKnownDistance) {
  const WorldDescription world = WallWorld();
  const WorldRaycaster caster(world);
  LaserScanner laser(NoiseFree(), 1);
  const LaserScan scan = laser.Scan(caster, 1.5, PoseAtTilt(0.0));
  EXPECT_EQ(scan.stamp_s, 1.5);
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double a = scan.angles_rad[i];
    // The wall spans y in [-10, 10] at x = 5: beams within atan(10 / 5) of straight ahead hit it.
    if (std::abs(a) < std::atan2(10.0, 5.0) - 0.01) {
      ASSERT_EQ(scan.max_range[i], 0) << "beam " << i;
      EXPECT_NEAR(scan.ranges_m[i], 5.0 / std::cos(a), 1e-4) << "beam " << i;
    } else if (std::abs(a) > std::atan2(10.0, 5.0) + 0.01) {
      // Horizontal beams 1 m above flat ground, past the wall's ends: nothing within 80 m.
      EXPECT_EQ(scan.max_range[i], 1) << "beam " << i;
      EXPECT_EQ(scan.ranges_m[i], 80.0f);
    }
  }
}

TEST(LaserScannerTest, BoxSeenAtATiltMatchesHandComputedGeometry) {
  const WorldDescription world = WallWorld();
  const WorldRaycaster caster(world);
  LaserScanner laser(NoiseFree(), 1);
  // Tilted down 5 deg: the centre beam drops 5 * tan(5 deg) = 0.437 m by the wall, hitting it at 5 / cos(5 deg).
  const LaserScan shallow = laser.Scan(caster, 0.0, PoseAtTilt(5.0 * kDeg));
  EXPECT_NEAR(shallow.ranges_m[90], 5.0 / std::cos(5.0 * kDeg), 1e-4);
  // Tilted down 20 deg: the centre beam meets the ground before the wall, at 1 / sin(20 deg) = 2.924 m.
  const LaserScan steep = laser.Scan(caster, 0.0, PoseAtTilt(20.0 * kDeg));
  EXPECT_NEAR(steep.ranges_m[90], 1.0 / std::sin(20.0 * kDeg), 1e-4);
  // Beam at +30 deg, tilted down 20 deg: direction (cos30 cos20, sin30, -cos30 sin20) hits z = 0 at
  // 1 / (cos30 sin20), i.e. at x = cos20 / tan20 = 2.747 < 5: the ground.
  EXPECT_NEAR(steep.ranges_m[120], 1.0 / (std::cos(30.0 * kDeg) * std::sin(20.0 * kDeg)), 1e-4);
  EXPECT_NEAR(steep.tilt_rad, 20.0 * kDeg, kTolerance);
}

TEST(LaserScannerTest, OverhangRoofIsSeenOnlyWhenTiltedUp) {
  WorldDescription world = FlatWorld();
  // A roof slab from z = 2.5 to 2.7 over x in [2, 8], y in [-5, 5], open at the sides.
  AddBox(world, {5.0, 0.0, 2.6}, {3.0, 5.0, 0.1});
  const WorldRaycaster caster(world);
  LaserScanner laser(NoiseFree(), 1);
  const LaserScan level = laser.Scan(caster, 0.0, PoseAtTilt(0.0));
  for (uint8_t flag : level.max_range) EXPECT_EQ(flag, 1);  // a horizontal fan passes under the roof
  // Tilted up 30 deg (negative tilt): the centre beam rises 1.5 m to the roof's underside within 3.0 m.
  const LaserScan up = laser.Scan(caster, 0.0, PoseAtTilt(-30.0 * kDeg));
  ASSERT_EQ(up.max_range[90], 0);
  EXPECT_NEAR(up.ranges_m[90], 1.5 / std::sin(30.0 * kDeg), 1e-4);
}

TEST(LaserScannerTest, OpenSkyGivesMaxRangeReadings) {
  const WorldDescription world = FlatWorld();
  const WorldRaycaster caster(world);
  LaserScanner laser(NoiseFree(), 1);
  const LaserScan scan = laser.Scan(caster, 0.0, PoseAtTilt(-30.0 * kDeg));
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    EXPECT_EQ(scan.max_range[i], 1);
    EXPECT_EQ(scan.ranges_m[i], static_cast<float>(scan.max_range_m));
  }
}

TEST(LaserScannerTest, NoiseStandardDeviationMatchesSigma) {
  const WorldDescription world = WallWorld();
  const WorldRaycaster caster(world);
  LaserParams params = NoiseFree();
  params.range_noise_m = 0.05;
  LaserScanner laser(params, 42);
  const LaserPoseAtScan pose = PoseAtTilt(0.0);
  const std::vector<double> truth = laser.TrueRanges(caster, pose.T_world_base * pose.T_base_laser_true);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int s = 0; s < 200; ++s) {
    const LaserScan scan = laser.Scan(caster, s, pose);
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      if (truth[i] >= params.max_range_m) continue;
      const double e = scan.ranges_m[i] - truth[i];
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  ASSERT_GT(n, 20000);
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.05, 0.05 * 0.03);  // the standard error of sd here is 0.5%
}

TEST(LaserScannerTest, DropoutRateMatchesProbability) {
  const WorldDescription world = WallWorld();
  const WorldRaycaster caster(world);
  LaserParams params = NoiseFree();
  params.dropout_probability = 0.1;
  params.fov_rad = 100.0 * kDeg;  // all beams on the wall
  LaserScanner laser(params, 9);
  int dropped = 0, total = 0;
  for (int s = 0; s < 200; ++s) {
    const LaserScan scan = laser.Scan(caster, s, PoseAtTilt(0.0));
    for (uint8_t f : scan.max_range) dropped += f == LaserScan::kBeamInvalid;
    total += static_cast<int>(scan.max_range.size());
  }
  const double rate = static_cast<double>(dropped) / total;
  EXPECT_NEAR(rate, 0.1, 4 * std::sqrt(0.1 * 0.9 / total));
}

TEST(LaserScannerTest, SameSeedSameScansAndThreadCountDoesNotMatter) {
  const WorldDescription world = WallWorld();
  const WorldRaycaster caster(world);
  LaserParams params;
  params.range_noise_m = 0.02;
  params.dropout_probability = 0.05;
  LaserScanner a(params, 5, 1), b(params, 5, 2), c(params, 6, 1);
  bool differs = false;
  for (int s = 0; s < 5; ++s) {
    const LaserScan sa = a.Scan(caster, s, PoseAtTilt(0.1));
    const LaserScan sb = b.Scan(caster, s, PoseAtTilt(0.1));
    const LaserScan sc = c.Scan(caster, s, PoseAtTilt(0.1));
    EXPECT_EQ(sa.ranges_m, sb.ranges_m);
    EXPECT_EQ(sa.max_range, sb.max_range);
    differs |= sa.ranges_m != sc.ranges_m;
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.rays_cast(), 5 * 181);
}

TEST(LaserScannerTest, MessageCarriesTheMeasuredMountNotTheTrueOne) {
  const WorldDescription world = WallWorld();
  const WorldRaycaster caster(world);
  LaserScanner laser(NoiseFree(), 1);
  LaserPoseAtScan pose = PoseAtTilt(0.0);
  pose.tilt_encoder_rad = 0.001;
  pose.T_base_laser_measured = LaserPoseInBase(MountOneMetreUp(), 0.001, 0.0);
  const LaserScan scan = laser.Scan(caster, 0.0, pose);
  EXPECT_TRUE(scan.T_base_laser.isApprox(pose.T_base_laser_measured));
  EXPECT_EQ(scan.tilt_rad, 0.001);
  EXPECT_NEAR(scan.ranges_m[90], 5.0, 1e-4);  // cast at the true tilt
}

}  // namespace
}  // namespace simloc::sim
