// Mixture MCL: every update replaces a share phi of the particles by dual samples (pose grid scored against
// the scan), and it localizes globally in the test room, including after a kidnap, which plain MCL with few
// particles does not recover from.
#include "localizer/mcl/mixture_mcl_localizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc {
namespace {

using testing::BoxWorldMap;

MclParams Params() {
  MclParams p;
  p.filter.num_particles = 500;
  p.filter.seed = 5;
  p.filter.terrain.use_imu_attitude = false;
  p.beam.max_beams = 20;
  p.init = MclParams::InitMode::kGlobal;
  p.sensing.tilt_rad = DegToRad(-3);
  return p;
}

struct Drive {
  std::vector<UpdateDiagnostics> diagnostics;
  Eigen::Isometry3d truth;
};

// 0.05 m per scan, turning at the corners; at scan `kidnap_at` the robot jumps to `kidnap_to`.
Drive DriveRoom(Localizer& loc, const Map& map, int scans, Eigen::Isometry3d truth, int kidnap_at = -1,
                const Eigen::Isometry3d& kidnap_to = Eigen::Isometry3d::Identity()) {
  std::mt19937_64 rng(99);
  Eigen::Isometry3d odom = Eigen::Isometry3d::Identity();
  Drive out;
  for (int k = 0; k < scans; ++k) {
    const double turn = (k % 60 == 59) ? std::numbers::pi / 2 : 0.0;
    if (k == kidnap_at) truth = kidnap_to;
    truth = truth * MakePose(0.05, 0, 0, 0, 0, turn);
    odom = odom * MakePose(0.051, 0.0005, 0, 0, 0, turn * 1.02);
    Odometry o;
    o.stamp_s = 0.1 * k;
    o.T_odom_base = odom;
    loc.OnOdometry(o);
    loc.OnLaserScan(testing::SimulateScan(map, truth, MakePose(0.1, 0, 0.5, 0, 0, 0), &rng, 0.1 * k));
    auto d = loc.TakeDiagnostics();
    out.diagnostics.insert(out.diagnostics.end(), d.begin(), d.end());
  }
  out.truth = truth;
  return out;
}

TEST(MixtureMclLocalizerTest, InjectsAShareOfDualSamplesEveryUpdateAndLocalizes) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MixtureParams mp;
  MixtureMclLocalizer loc(map, Params(), mp);
  EXPECT_GT(loc.grid_size(), 1000u);
  const Drive r = DriveRoom(loc, *map, 300, MakePose(3, 2, 0, 0, 0, 0));
  ASSERT_GT(r.diagnostics.size(), 5u);
  EXPECT_FALSE(r.diagnostics[0].particles_injected.has_value());  // injected after each update, counted at the next
  for (std::size_t i = 1; i < r.diagnostics.size(); ++i) {
    ASSERT_TRUE(r.diagnostics[i].particles_injected.has_value()) << i;
    EXPECT_EQ(*r.diagnostics[i].particles_injected, 50);
  }
  EXPECT_LT((loc.Estimate().T_world_base.translation() - r.truth.translation()).norm(), 0.3);
}

TEST(MixtureMclLocalizerTest, RecoversFromAKidnap) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  MixtureMclLocalizer loc(map, Params(), MixtureParams{});
  const Drive r = DriveRoom(loc, *map, 300, MakePose(3, 2, 0, 0, 0, 0), 120, MakePose(12, 9, 0, 0, 0, 1.0));
  EXPECT_LT((loc.Estimate().T_world_base.translation() - r.truth.translation()).norm(), 0.3);
}

TEST(MixtureMclLocalizerTest, BadParams) {
  MixtureParams mp;
  mp.phi = 1.0;
  EXPECT_THROW(mp.ValidateOrThrow(), InputError);
  mp = MixtureParams{};
  mp.grid_xy_m = 0;
  EXPECT_THROW(mp.ValidateOrThrow(), InputError);
}

}  // namespace
}  // namespace simloc
