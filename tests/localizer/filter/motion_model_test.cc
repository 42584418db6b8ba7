// Motion model: sample moments against Thrun's analytic variances, odometry decomposition, and terrain
// following on multi-level and sloped maps.
#include "localizer/filter/motion_model.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <random>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/map/elevation_map.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc {
namespace {

struct Moments {
  double mean_x = 0, mean_y = 0, var_x = 0, var_y = 0, mean_yaw = 0, var_yaw = 0;
};

Moments Measure(const ParticleSet& s) {
  Moments m;
  const double n = static_cast<double>(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    m.mean_x += s.x_m[i] / n;
    m.mean_y += s.y_m[i] / n;
    m.mean_yaw += s.yaw_rad[i] / n;
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    m.var_x += std::pow(s.x_m[i] - m.mean_x, 2) / n;
    m.var_y += std::pow(s.y_m[i] - m.mean_y, 2) / n;
    m.var_yaw += std::pow(s.yaw_rad[i] - m.mean_yaw, 2) / n;
  }
  return m;
}

ParticleSet AtOrigin(std::size_t n) {
  ParticleSet s;
  s.Resize(n);
  return s;
}

TEST(MotionModelTest, DecomposesForwardTurnAndBackward) {
  const auto fwd = DecomposeOdometry(MakePose(1, 2, 0, 0, 0, 0.5), MakePose(1 + std::cos(0.5), 2 + std::sin(0.5), 0, 0, 0, 0.7));
  EXPECT_NEAR(fwd.trans_m, 1.0, 1e-12);
  EXPECT_NEAR(fwd.rot1_rad, 0.0, 1e-12);
  EXPECT_NEAR(fwd.rot2_rad, 0.2, 1e-12);
  const auto back = DecomposeOdometry(MakePose(0, 0, 0, 0, 0, 0), MakePose(-0.5, 0, 0, 0, 0, 0));
  EXPECT_NEAR(back.trans_m, -0.5, 1e-12);
  EXPECT_NEAR(back.rot1_rad, 0.0, 1e-12);
  EXPECT_NEAR(back.rot2_rad, 0.0, 1e-12);
  const auto spin = DecomposeOdometry(MakePose(0, 0, 0, 0, 0, 0), MakePose(0.001, 0, 0, 0, 0, 1.0));
  EXPECT_EQ(spin.rot1_rad, 0.0);
  EXPECT_NEAR(spin.rot2_rad, 1.0, 1e-12);
}

TEST(MotionModelTest, StraightMotionMatchesAnalyticMoments) {
  OdometryMotionParams params;
  params.alpha1 = 0.02;
  params.alpha2 = 0.01;
  params.alpha3 = 0.04;
  params.alpha4 = 0.01;
  params.jitter_xy_m = 0.0;
  params.jitter_yaw_rad = 0.0;
  ParticleSet s = AtOrigin(200000);
  std::mt19937_64 rng(7);
  const OdometryIncrement inc{0.0, 2.0, 0.0};
  SampleOdometryMotion(params, inc, s, rng);
  const Moments m = Measure(s);
  const double var_rot = params.alpha2 * 4.0;     // rot1 and rot2 each
  const double var_trans = params.alpha3 * 4.0;
  // x = trans cos(rot1): mean ~ t (1 - var_rot / 2); y = trans sin(rot1): var ~ t^2 var_rot.
  EXPECT_NEAR(m.mean_x, 2.0 * (1 - var_rot / 2), 0.005);
  EXPECT_NEAR(m.mean_y, 0.0, 0.005);
  EXPECT_NEAR(m.var_x, var_trans, 0.1 * var_trans);
  EXPECT_NEAR(m.var_y, 4.0 * var_rot, 0.1 * 4.0 * var_rot);
  EXPECT_NEAR(m.var_yaw, 2 * var_rot, 0.05 * 2 * var_rot);
}

TEST(MotionModelTest, RotationInPlaceSpreadsOnlyYaw) {
  OdometryMotionParams params;
  params.jitter_xy_m = 0.0;
  params.jitter_yaw_rad = 0.0;
  ParticleSet s = AtOrigin(100000);
  std::mt19937_64 rng(3);
  SampleOdometryMotion(params, OdometryIncrement{0.0, 0.0, 1.0}, s, rng);
  const Moments m = Measure(s);
  EXPECT_NEAR(m.mean_yaw, 1.0, 0.005);
  EXPECT_NEAR(m.var_yaw, params.alpha1, 0.05 * params.alpha1);
  // Translation noise from rotation: var(trans) = alpha4 * rot^2, pointing along the sampled heading.
  EXPECT_NEAR(m.var_x + m.var_y, params.alpha4, 0.1 * params.alpha4);
}

TEST(MotionModelTest, AppliesMotionInEachParticlesHeading) {
  OdometryMotionParams params;
  params.alpha1 = params.alpha2 = params.alpha3 = params.alpha4 = 0.0;
  params.jitter_xy_m = params.jitter_yaw_rad = 0.0;
  ParticleSet s = AtOrigin(2);
  s.yaw_rad[1] = std::numbers::pi / 2;
  std::mt19937_64 rng(1);
  SampleOdometryMotion(params, OdometryIncrement{0.0, 1.0, 0.0}, s, rng);
  EXPECT_NEAR(s.x_m[0], 1.0, 1e-12);
  EXPECT_NEAR(s.y_m[1], 1.0, 1e-12);
  EXPECT_NEAR(s.x_m[1], 0.0, 1e-12);
}

TEST(MotionModelTest, StaysOnTheLevelNearestItsPreviousHeight) {
  using testing::BoxWorldMap;
  // A deck 0.2 m thick with its top at 2.2 m over x in [5, 10]: road below, deck above.
  BoxWorldMap map(MapBounds{0, 0, 20, 10},
                  {{Eigen::AlignedBox3d(Eigen::Vector3d(5, 0, 2.0), Eigen::Vector3d(10, 10, 2.2)), true}});
  ParticleSet s;
  s.Resize(2);
  s.x_m = {7, 7};
  s.y_m = {5, 5};
  s.z_m = {2.1, 0.1};
  std::mt19937_64 rng(1);
  TerrainFollowParams params;
  params.use_imu_attitude = false;
  EXPECT_EQ(FollowTerrain(map, params, ImuAttitude{}, s, rng), 0);
  EXPECT_DOUBLE_EQ(s.z_m[0], 2.2);
  EXPECT_DOUBLE_EQ(s.z_m[1], 0.0);
}

TEST(MotionModelTest, OffMapParticlesArePenalised) {
  const auto map = testing::BoxWorldMap::Room();
  ParticleSet s;
  s.Resize(1);
  s.x_m = {-5};
  std::mt19937_64 rng(1);
  TerrainFollowParams params;
  EXPECT_EQ(FollowTerrain(map, params, ImuAttitude{}, s, rng), 1);
  EXPECT_DOUBLE_EQ(s.log_weight[0], params.off_surface_log_penalty);
}

// An aerial elevation map holds only the top surface: a particle beneath a canopy sees a "surface" far above
// it. That is an overhang the map cannot see under, not evidence against the particle; a drop far below still
// is. (Maps with every level, MLS, list the ground under a deck, so the case does not arise there.)
TEST(MotionModelTest, OnATopSurfaceMapAnOverhangIsNotPenalisedButADropIs) {
  MapGrid grid{0.5, 0.0, 0.0, 20, 20};
  std::vector<float> heights(grid.NumCells(), 0.0f);
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      if (i >= 12 && i < 18 && j >= 2 && j < 8) heights[grid.Index(i, j)] = 8.0f;    // a canopy, x 6-9, y 1-4
      if (i >= 2 && i < 8 && j >= 12 && j < 18) heights[grid.Index(i, j)] = -3.0f;   // a pit, x 1-4, y 6-9
    }
  const ElevationMap map(grid, heights);
  ASSERT_TRUE(map.TopSurfaceOnly());
  ParticleSet s;
  s.Resize(3);
  s.x_m = {7.5, 2.5, 5.0};
  s.y_m = {2.5, 7.5, 5.0};
  s.z_m = {0.0, 0.0, 0.1};
  std::mt19937_64 rng(1);
  TerrainFollowParams params;
  params.use_imu_attitude = false;
  EXPECT_EQ(FollowTerrain(map, params, ImuAttitude{}, s, rng), 1);  // only the one above the pit
  EXPECT_DOUBLE_EQ(s.log_weight[0], 0.0);                           // under the canopy: no penalty
  EXPECT_DOUBLE_EQ(s.z_m[0], 0.0);                                  // and it stays on its ground
  EXPECT_DOUBLE_EQ(s.log_weight[1], params.off_surface_log_penalty);
  EXPECT_DOUBLE_EQ(s.z_m[2], 0.0);                                  // open ground: snapped as before

}

TEST(MotionModelTest, AttitudeFromTerrainNormalOrImu) {
  // Floor rising 0.1 m per m along +x: facing +x the nose is up, i.e. negative pitch (REP-103).
  testing::BoxWorldMap map(MapBounds{0, 0, 20, 20}, {}, 0.1);
  ParticleSet s;
  s.Resize(2);
  s.x_m = {10, 10};
  s.y_m = {10, 10};
  s.z_m = {1.0, 1.0};
  s.yaw_rad = {0.0, std::numbers::pi / 2};
  std::mt19937_64 rng(1);
  TerrainFollowParams params;
  params.use_imu_attitude = false;
  FollowTerrain(map, params, ImuAttitude{}, s, rng);
  EXPECT_NEAR(s.pitch_rad[0], -std::atan(0.1), 1e-9);
  EXPECT_NEAR(s.roll_rad[0], 0.0, 1e-9);
  // Facing +y the slope rises to the right: the left side is low, negative roll.
  EXPECT_NEAR(s.roll_rad[1], -std::atan(0.1), 1e-9);
  EXPECT_NEAR(s.pitch_rad[1], 0.0, 1e-9);

  params.use_imu_attitude = true;
  params.attitude_sigma_rad = 0.0;
  FollowTerrain(map, params, ImuAttitude{true, 0.05, -0.02}, s, rng);
  EXPECT_DOUBLE_EQ(s.roll_rad[0], 0.05);
  EXPECT_DOUBLE_EQ(s.pitch_rad[1], -0.02);
}

TEST(MotionModelTest, RejectsNegativeAlphas) {
  OdometryMotionParams params;
  params.alpha3 = -1;
  EXPECT_THROW(params.ValidateOrThrow(), InputError);
}


// A large set takes the parallel path (the normals drawn first, serially): on any thread count it moves the
// particles exactly as one serial loop drawing six normals per particle (rot1, trans, rot2, jitter x, y, yaw) and
// then two per particle (roll, pitch) for the IMU attitude.
TEST(MotionModelTest, LargeSetsMoveAsOneSerialLoopOnEveryThreadCount) {
  const std::size_t n = 20000;
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  OdometryMotionParams mp;
  TerrainFollowParams tp;
  const ImuAttitude imu{true, 0.02, -0.01};
  const OdometryIncrement inc{0.1, 0.4, -0.05};
  auto start = [&] {
    ParticleSet s;
    s.Resize(n);
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> ux(1.0, 19.0), uy(1.0, 13.0), uyaw(-3.0, 3.0);
    for (std::size_t i = 0; i < n; ++i) s.Set(i, Particle{ux(rng), uy(rng), 0.0, 0.0, 0.01, uyaw(rng), 0.0});
    return s;
  };
  // The reference: one serial loop per step, the documented draw order.
  ParticleSet ref = start();
  std::mt19937_64 ref_rng(77);
  {
    const double r1 = inc.rot1_rad, t = inc.trans_m, r2 = inc.rot2_rad;
    const double sd_rot1 = std::sqrt(mp.alpha1 * r1 * r1 + mp.alpha2 * t * t);
    const double sd_trans = std::sqrt(mp.alpha3 * t * t + mp.alpha4 * (r1 * r1 + r2 * r2));
    const double sd_rot2 = std::sqrt(mp.alpha1 * r2 * r2 + mp.alpha2 * t * t);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double rot1 = r1 - sd_rot1 * normal(ref_rng);
      const double trans = t - sd_trans * normal(ref_rng);
      const double rot2 = r2 - sd_rot2 * normal(ref_rng);
      const double jx = mp.jitter_xy_m * normal(ref_rng);
      const double jy = mp.jitter_xy_m * normal(ref_rng);
      const double jyaw = mp.jitter_yaw_rad * normal(ref_rng);
      const double heading = ref.yaw_rad[i] + rot1;
      const double planar = trans * std::cos(ref.pitch_rad[i]);
      ref.x_m[i] += planar * std::cos(heading) + jx;
      ref.y_m[i] += planar * std::sin(heading) + jy;
      ref.yaw_rad[i] = WrapAngle(ref.yaw_rad[i] + rot1 + rot2 + jyaw);
    }
    std::normal_distribution<double> att(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      const auto surface = NearestSurface(map->GroundHeights(ref.x_m[i], ref.y_m[i]), ref.z_m[i]);
      if (surface && std::abs(*surface - ref.z_m[i]) <= tp.max_step_m) ref.z_m[i] = *surface;
      else ref.log_weight[i] += tp.off_surface_log_penalty;
      ref.roll_rad[i] = imu.roll_rad + tp.attitude_sigma_rad * att(ref_rng);
      ref.pitch_rad[i] = imu.pitch_rad + tp.attitude_sigma_rad * att(ref_rng);
    }
  }
  const std::mt19937_64 ref_end = ref_rng;
  const int default_threads = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    ParticleSet s = start();
    std::mt19937_64 rng(77);
    SampleOdometryMotion(mp, inc, s, rng);
    FollowTerrain(*map, tp, imu, s, rng);
    EXPECT_EQ(s.x_m, ref.x_m) << threads << " threads";
    EXPECT_EQ(s.y_m, ref.y_m) << threads << " threads";
    EXPECT_EQ(s.z_m, ref.z_m) << threads << " threads";
    EXPECT_EQ(s.yaw_rad, ref.yaw_rad) << threads << " threads";
    EXPECT_EQ(s.roll_rad, ref.roll_rad) << threads << " threads";
    EXPECT_EQ(s.pitch_rad, ref.pitch_rad) << threads << " threads";
    EXPECT_EQ(s.log_weight, ref.log_weight) << threads << " threads";
    std::mt19937_64 end = ref_end;
    EXPECT_EQ(rng(), end()) << "the generators must end in the same state";
  }
  omp_set_num_threads(default_threads);
}

}  // namespace
}  // namespace simloc
