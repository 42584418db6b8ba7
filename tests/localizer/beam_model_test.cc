// Beam model: the shape of the mixture (hit peak, short exponential, uniform floor, max-range point mass) and
// the batched likelihood on a map (true pose beats offset poses; identical for any thread count).
#include "localizer/beam_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "localizer/pose.h"
#include "tests/localizer/mcl_test_map.h"

namespace simloc {
namespace {

constexpr double kZMax = 40.0;

BeamModelParams FourPartParams() {
  BeamModelParams p;
  p.sigma_m = 0.2;
  p.alpha_hit = 0.8;
  p.alpha_short = 0.1;
  p.lambda_short_per_m = 0.5;
  p.alpha_rand = 0.05;
  p.alpha_max = 0.05;
  return p;
}

TEST(BeamModelTest, HitPartPeaksAtThePredictedRange) {
  const BeamModelParams p = FourPartParams();
  const double at = BeamLogLikelihood(p, 10.0, false, 10.0, false, kZMax);
  EXPECT_GT(at, BeamLogLikelihood(p, 10.1, false, 10.0, false, kZMax));
  EXPECT_GT(at, BeamLogLikelihood(p, 9.9, false, 10.0, false, kZMax));
  // Symmetric Gaussian apart from the short part, which only exists before the prediction.
  const double expected = std::log(p.alpha_hit / (p.sigma_m * std::sqrt(2 * std::numbers::pi)) + p.alpha_rand / kZMax);
  EXPECT_NEAR(at, expected, 1e-9);
}

TEST(BeamModelTest, ShortReadingsBeatLongReadingsByTheExponential) {
  const BeamModelParams p = FourPartParams();
  // 3 m before and after a 10 m prediction: the Gaussian is negligible, so the ratio is the short part.
  const double before = BeamLogLikelihood(p, 7.0, false, 10.0, false, kZMax);
  const double after = BeamLogLikelihood(p, 13.0, false, 10.0, false, kZMax);
  const double expected_before = std::log(p.alpha_short * p.lambda_short_per_m * std::exp(-p.lambda_short_per_m * 7.0) +
                                          p.alpha_rand / kZMax);
  EXPECT_NEAR(before, expected_before, 1e-6);
  EXPECT_NEAR(after, std::log(p.alpha_rand / kZMax), 1e-6);
  EXPECT_GT(before, after);
}

TEST(BeamModelTest, UniformFloorBoundsTheLossOfAnyBeam) {
  BeamModelParams p = FourPartParams();
  p.alpha_short = 0.0;
  EXPECT_NEAR(BeamLogLikelihood(p, 30.0, false, 2.0, false, kZMax), std::log(p.alpha_rand / kZMax), 1e-9);
}

TEST(BeamModelTest, MaxRangePointMass) {
  const BeamModelParams p = FourPartParams();
  // Measured max, predicted a wall at 10 m: only the point mass remains.
  EXPECT_NEAR(BeamLogLikelihood(p, kZMax, true, 10.0, false, kZMax), std::log(p.alpha_max), 1e-9);
  // Measured max and predicted max agree: the hit peak adds to the point mass.
  EXPECT_NEAR(BeamLogLikelihood(p, kZMax, true, 0.0, true, kZMax),
              std::log(p.alpha_max + p.alpha_hit / (p.sigma_m * std::sqrt(2 * std::numbers::pi))), 1e-9);
}

TEST(BeamModelTest, CoagPresetIsThePapersValues) {
  const BeamModelParams p = CoagBeamModelParams();
  EXPECT_DOUBLE_EQ(p.alpha_hit, 0.05);
  EXPECT_DOUBLE_EQ(p.alpha_rand, 0.001);
  EXPECT_DOUBLE_EQ(p.alpha_max, 0.005);
  EXPECT_DOUBLE_EQ(p.sigma_m * p.sigma_m, 1.0);
  EXPECT_NO_THROW(p.ValidateOrThrow());
}

TEST(BeamModelTest, SelectsEvenlySpreadBeams) {
  EXPECT_EQ(SelectBeams(181, 0).size(), 181u);
  const auto five = SelectBeams(181, 5);
  EXPECT_EQ(five, (std::vector<int>{0, 45, 90, 135, 180}));
}

LaserScan SimulateScan(const Map& map, const Eigen::Isometry3d& T_world_base, const Eigen::Isometry3d& T_base_laser) {
  LaserScan scan;
  scan.max_range_m = 80.0;
  scan.T_base_laser = T_base_laser;
  const Eigen::Isometry3d T_world_laser = T_world_base * T_base_laser;
  for (int i = 0; i < 181; ++i) {
    const double a = -std::numbers::pi / 2 + i * std::numbers::pi / 180;
    scan.angles_rad.push_back(static_cast<float>(a));
    const Eigen::Vector3d dir = T_world_laser.linear() * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    const auto r = map.Cast(T_world_laser.translation(), dir, scan.max_range_m);
    scan.ranges_m.push_back(r ? static_cast<float>(*r) : static_cast<float>(scan.max_range_m));
    scan.max_range.push_back(r ? 0 : 1);
  }
  return scan;
}

TEST(BeamModelTest, TruePoseScoresHighestAndThreadsDoNotMatter) {
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  const Eigen::Isometry3d T_base_laser = MakePose(0.1, 0, 0.5, 0, DegToRad(5), 0);  // tilted down a little
  const Eigen::Isometry3d truth = MakePose(9, 6, 0, 0, 0, 0.3);
  const LaserScan scan = SimulateScan(*map, truth, T_base_laser);
  ParticleSet s;
  s.Resize(5);
  const double dx[] = {0, 0.3, 0, 0, 1.0}, dyaw[] = {0, 0, 0.1, 0, 0}, dy[] = {0, 0, 0, -0.3, 1.0};
  for (int i = 0; i < 5; ++i) s.Set(i, Particle{9 + dx[i], 6 + dy[i], 0, 0, 0, 0.3 + dyaw[i], 0});
  BeamModelParams params;
  params.threads = 1;
  std::vector<double> one(5), two(5);
  BeamModel(map, params).LogLikelihoods(scan, s, one);
  params.threads = 2;
  params.particles_per_chunk = 2;  // also exercises chunking
  BeamModel(map, params).LogLikelihoods(scan, s, two);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(one[i], two[i]);
  for (int i = 1; i < 5; ++i) EXPECT_GT(one[0], one[i] + 5.0) << "particle " << i;
}

}  // namespace
}  // namespace simloc
