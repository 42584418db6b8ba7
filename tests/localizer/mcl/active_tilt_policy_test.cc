// The active tilt policy: with a wall overhead that only the most upward tilt of the action set sees (every other
// tilt sees bare floor or nothing, the same from every particle), it asks for that tilt, logs every action's
// gain and keeps the project's sign; before the first update it asks for its initial tilt; the default action
// set is the 11 tilts; bad action sets are rejected.
#include "localizer/mcl/active_tilt_policy.h"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <random>

#include "localizer/common/input_error.h"
#include "localizer/models/beam_model.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ActiveTiltPolicyTest, PicksTheOnlyTiltThatSeesTheWall) {
  // An open floor (200 x 200 m, its edge beyond the model's 40 m) and a wall hanging 1.5-3.0 m above it, 4-6 m
  // ahead of the particles (a bridge deck): at 20 deg up every forward beam hits its face, at a range that tells
  // the particles apart (z = 0.49 m + d tan 20 deg is 1.6-2.2 m there); at 8 deg up or less the beams pass under
  // it (z < 1.42 m at 6.6 m) and see nothing; downward beams see the flat floor, the same from every particle.
  using testing::BoxWorldMap;
  std::vector<BoxWorldMap::Box> boxes = {
      {Eigen::AlignedBox3d(Eigen::Vector3d(4.0, -10, 1.5), Eigen::Vector3d(6.0, 10, 3.0)), false}};
  auto map = std::make_shared<BoxWorldMap>(MapBounds{-100, -100, 100, 100}, boxes);
  const BeamModel model(map, BeamModelParams{});
  // Particles spread 1.5 m along x (the direction the bar's range tells apart), all facing +x.
  ParticleSet s;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> x(-0.75, 0.75), y(-0.3, 0.3);
  const int n = 300;
  s.Resize(n);
  for (int i = 0; i < n; ++i) s.Set(i, Particle{x(rng), y(rng), 0, 0, 0, 0, 0});
  const std::vector<double> w(n, 1.0 / n);
  const auto clusters = ClusterParticles(s, w, ClusteringParams{});
  ActiveTiltParams params;
  ASSERT_EQ(params.tilts_rad.size(), 11u);  // the default: -20 (up) .. +10 (down) in 3 deg steps
  EXPECT_NEAR(params.tilts_rad.front(), -20 * kDeg, 1e-12);
  EXPECT_NEAR(params.tilts_rad[1], -17 * kDeg, 1e-12);
  EXPECT_NEAR(params.tilts_rad.back(), 10 * kDeg, 1e-12);
  // Tilts between -20 and -8 would see the deck's underside from some particles; this set keeps one seeing it.
  params.tilts_rad = {-8 * kDeg, -4 * kDeg, -20 * kDeg, 0.0, 5 * kDeg, 10 * kDeg};
  params.laser.T_base_pantilt.translation() = Eigen::Vector3d(0.17, 0, 0.43);
  params.laser.T_pantilt_laser.translation() = Eigen::Vector3d(0, 0, 0.06);
  for (auto mode : {InformationGainParams::Mode::kFast, InformationGainParams::Mode::kExact}) {
    params.gain.mode = mode;
    ActiveTiltPolicy policy(params);
    PoseEstimate estimate;
    const SensingContext before{s, w, clusters, *map, estimate, -1, &model};
    policy.Decide(before);
    ASSERT_TRUE(policy.NextRequest().tilt_rad);
    EXPECT_EQ(*policy.NextRequest().tilt_rad, 0.0);  // initial tilt before the first update
    const SensingContext context{s, w, clusters, *map, estimate, 0, &model};
    policy.Decide(context);
    ASSERT_TRUE(policy.NextRequest().tilt_rad);
    EXPECT_NEAR(*policy.NextRequest().tilt_rad, -20 * kDeg, 1e-12);
    UpdateDiagnostics d;
    policy.AddDiagnostics(d);
    ASSERT_EQ(d.action_gains_nats.size(), 6u);
    ASSERT_TRUE(d.tilt_chosen_rad && d.expected_information_gain && d.decision_ms);
    EXPECT_NEAR(*d.tilt_chosen_rad, -20 * kDeg, 1e-12);
    EXPECT_GT(d.action_gains_nats[2], 0.5);  // the deck tells the particles apart
    for (std::size_t a : {0, 1, 3, 4, 5}) EXPECT_LT(d.action_gains_nats[a], 0.1 * d.action_gains_nats[2]) << a;
  }
}

TEST(ActiveTiltPolicyTest, RejectsBadActionSets) {
  ActiveTiltParams p;
  p.tilts_rad.clear();
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p.tilts_rad = {2.0};
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  EXPECT_THROW(ActiveTiltPolicy{p}, InputError);
}

}  // namespace
}  // namespace simloc
