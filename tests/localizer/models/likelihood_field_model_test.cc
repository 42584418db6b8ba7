// Likelihood-field model: the endpoint score's shape, the likelihood peaks at the true pose on a hand-built MLS
// room, the fused path equals PredictRanges + ScoreBeams, thread counts give identical numbers, beam selection
// skips what it cannot score, and bad parameters are input errors.
#include "localizer/models/likelihood_field_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/map/mls_map.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc {
namespace {

// A 10 x 8 m room at 0.1 m: floor at z = 0, 2.5 m walls 0.2 m thick, and two blocks that break its symmetry.
std::shared_ptr<const MlsMap> Room() {
  MapGrid grid;
  grid.cell_m = 0.1;
  grid.cols = 100;
  grid.rows = 80;
  std::vector<std::vector<MlsPatch>> cells(grid.NumCells());
  auto solid = [](int i, int j) {
    if (i < 2 || j < 2 || i >= 98 || j >= 78) return 2.5f;            // walls
    if (i >= 30 && i < 40 && j >= 20 && j < 35) return 1.5f;          // block
    if (i >= 70 && i < 75 && j >= 55 && j < 70) return 2.0f;          // post row
    return 0.0f;
  };
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.cols; ++i) {
      const float top = solid(i, j);
      cells[grid.Index(i, j)] = {MlsPatch{top, top, 0.0f}};
    }
  return std::make_shared<const MlsMap>(MlsMap::FromCells(grid, MlsMapParams{}, cells));
}

LikelihoodFieldModelParams SharpParams() {
  LikelihoodFieldModelParams p;
  p.sigma_m = 0.2;
  p.log_likelihood_scale = 1.0;
  p.max_beams = 0;  // all
  p.field.resolution_m = 0.1;
  p.field.truncation_m = 1.0;
  return p;
}

Eigen::Isometry3d LaserMount() { return MakePose(0.2, 0.0, 0.5, 0, 0, 0); }

ParticleSet Poses(const std::vector<Particle>& poses) {
  ParticleSet set;
  set.Resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) set.Set(i, poses[i]);
  return set;
}

TEST(LikelihoodFieldModelTest, EndpointScorePeaksOnTheSurface) {
  const LikelihoodFieldModelParams p = SharpParams();
  const double at = EndpointLogLikelihood(p, 0.0, 40.0);
  EXPECT_NEAR(at, std::log(p.alpha_hit / (p.sigma_m * std::sqrt(2 * std::numbers::pi)) + p.alpha_rand / 40.0), 1e-12);
  EXPECT_GT(at, EndpointLogLikelihood(p, 0.1, 40.0));
  EXPECT_GT(EndpointLogLikelihood(p, 0.1, 40.0), EndpointLogLikelihood(p, 0.3, 40.0));
  EXPECT_NEAR(EndpointLogLikelihood(p, 5.0, 40.0), std::log(p.alpha_rand / 40.0), 1e-6);  // the floor
}

TEST(LikelihoodFieldModelTest, LikelihoodPeaksAtTheTruePose) {
  const auto map = Room();
  LikelihoodFieldModelParams p = SharpParams();
  p.field.resolution_m = 0.05;  // well under the offsets tried
  const LikelihoodFieldModel model(map, p);
  const Particle truth{2.2, 5.5, 0.0, 0, 0, -0.4, 0.0};  // in the open, the block ahead
  const LaserScan scan = testing::SimulateScan(*map, MakePose(truth.x_m, truth.y_m, 0.0, 0, 0, truth.yaw_rad), LaserMount());
  std::vector<Particle> poses = {truth};
  for (double dx : {-0.3, -0.1, 0.1, 0.3})
    for (double dy : {-0.3, 0.0, 0.3})
      for (double dyaw : {-0.1, 0.0, 0.1}) {
        Particle q = truth;
        q.x_m += dx;
        q.y_m += dy;
        q.yaw_rad += dyaw;
        poses.push_back(q);
      }
  for (double dyaw : {-0.05, 0.05, std::numbers::pi}) {
    Particle q = truth;
    q.yaw_rad += dyaw;
    poses.push_back(q);
  }
  const ParticleSet particles = Poses(poses);
  ASSERT_GT(model.SelectBeams(std::span<const LaserScan>(&scan, 1)).size(), 150u);
  std::vector<double> ll(particles.size());
  model.LogLikelihoods(scan, particles, ll);
  for (std::size_t i = 1; i < ll.size(); ++i) EXPECT_GT(ll[0], ll[i]) << "pose " << i;
}

TEST(LikelihoodFieldModelTest, FusedPathEqualsPredictAndScoreAndIgnoresThreads) {
  const auto map = Room();
  LikelihoodFieldModelParams p = SharpParams();
  p.max_beams = 60;
  p.log_likelihood_scale = 0.3;
  std::mt19937_64 rng(3);
  const LaserScan scan = testing::SimulateScan(*map, MakePose(6.0, 4.0, 0.0, 0, 0, 2.0), LaserMount(), &rng);
  std::uniform_real_distribution<double> ux(0.5, 9.5), uy(0.5, 7.5), uyaw(-3, 3), small(-0.05, 0.05);
  std::vector<Particle> poses;
  // 12,000 particles: above 8,192 the fused path visits them in Z-curve order, which must change no value.
  for (int i = 0; i < 12000; ++i) poses.push_back({ux(rng), uy(rng), small(rng), small(rng), small(rng), uyaw(rng), 0.0});
  const ParticleSet particles = Poses(poses);
  std::vector<std::vector<double>> by_threads;
  for (int threads : {1, 2, 3}) {
    p.threads = threads;
    const LikelihoodFieldModel model(map, p);
    by_threads.emplace_back(particles.size());
    model.LogLikelihoods(scan, particles, by_threads.back());
    if (threads == 1) {
      const BeamSet beams = model.SelectBeams(std::span<const LaserScan>(&scan, 1));
      ASSERT_GT(beams.size(), 20u);
      std::vector<float> predicted(particles.size() * beams.size());
      model.PredictRanges(beams, particles, predicted);
      std::vector<double> scores(predicted.size());
      model.ScoreBeams(beams, predicted, scores);
      for (std::size_t i = 0; i < particles.size(); ++i) {
        double sum = 0.0;
        for (std::size_t j = 0; j < beams.size(); ++j) sum += scores[i * beams.size() + j];
        ASSERT_NEAR(by_threads.back()[i], sum, 1e-4) << "particle " << i;
      }
    }
  }
  EXPECT_EQ(by_threads[0], by_threads[1]);
  EXPECT_EQ(by_threads[0], by_threads[2]);
}

TEST(LikelihoodFieldModelTest, SelectsOnlyReturnsWithinRange) {
  const auto map = Room();
  LikelihoodFieldModelParams p = SharpParams();
  p.max_beams = 10;
  const LikelihoodFieldModel model(map, p);
  LaserScan scan = testing::SimulateScan(*map, MakePose(5.0, 4.0, 0.0, 0, 0, 0.0), LaserMount());
  for (std::size_t b = 0; b < scan.ranges_m.size(); b += 2) scan.max_range[b] = LaserScan::kBeamNoReturn;
  scan.ranges_m[1] = 0.05f;  // a self-hit
  const BeamSet beams = model.SelectBeams(std::span<const LaserScan>(&scan, 1));
  EXPECT_EQ(beams.size(), 10u);
  for (std::size_t j = 0; j < beams.size(); ++j) {
    EXPECT_FALSE(beams.no_return[j]);
    EXPECT_GE(beams.range_m[j], p.min_range_m);
  }
}

TEST(LikelihoodFieldModelTest, ExpectationOfAPureHitModelIsTheGaussiansEntropy) {
  // With a negligible random part the expectation over |N(0, sigma^2)| of log(alpha_hit N(d)) is
  // log(alpha_hit / (sigma sqrt(2 pi))) - 1/2; a random part lowers it towards the uniform part's mean.
  LikelihoodFieldModelParams p = SharpParams();
  p.alpha_hit = 1.0;
  p.alpha_rand = 1e-12;
  EXPECT_NEAR(ExpectedEndpointLogLikelihood(p, 40.0, 2.0),
              std::log(1.0 / (p.sigma_m * std::sqrt(2 * std::numbers::pi))) - 0.5, 1e-3);
  const LikelihoodFieldModelParams mixed = SharpParams();
  const double e = ExpectedEndpointLogLikelihood(mixed, 40.0, 2.0);
  EXPECT_LT(e, EndpointLogLikelihood(mixed, 0.0, 40.0));
  EXPECT_GT(e, EndpointLogLikelihood(mixed, 2.0, 40.0));
}

TEST(LikelihoodFieldModelTest, FitAtTheTruePoseIsGoodAndFarOffIsBad) {
  // What EstimateHealth reads: at the true pose nearly every beam is a hit and the mean is near its
  // expectation; a pose 1.5 m and 90 deg off explains far fewer beams and its mean is far below.
  const auto map = Room();
  const LikelihoodFieldModel model(map, SharpParams());
  const LaserScan scan = testing::SimulateScan(*map, MakePose(2.2, 5.5, 0.0, 0, 0, -0.4), LaserMount());
  const BeamSet beams = model.SelectBeams(std::span<const LaserScan>(&scan, 1));
  auto fit_at = [&](const Particle& q) {
    std::vector<float> d(beams.size());
    model.PredictRanges(beams, Poses({q}), d);
    return model.Fit(beams, d);
  };
  const BeamFit good = fit_at({2.2, 5.5, 0.0, 0, 0, -0.4, 0.0});
  const BeamFit bad = fit_at({3.7, 4.0, 0.0, 0, 0, -0.4 + std::numbers::pi / 2, 0.0});
  EXPECT_EQ(good.beams, static_cast<int>(beams.size()));
  EXPECT_GT(good.hit_share, 0.95);
  EXPECT_GT(good.mean_log_likelihood, good.expected_mean_log_likelihood - 0.5);
  // A hit is any endpoint within ~0.7 m of a surface here (where the Gaussian part drops under the uniform
  // part), which a small room offers many wrong endpoints: the deficit, not the hit share, carries the verdict.
  EXPECT_LT(bad.hit_share, good.hit_share - 0.3);
  EXPECT_LT(bad.mean_log_likelihood, bad.expected_mean_log_likelihood - 1.5);
}

TEST(LikelihoodFieldModelTest, BadParamsAreInputErrors) {
  auto key_of = [](const LikelihoodFieldModelParams& p) {
    try {
      p.ValidateOrThrow();
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("none");
  };
  LikelihoodFieldModelParams p;
  EXPECT_EQ(key_of(p), "none");
  p.sigma_m = 0.0;
  EXPECT_EQ(key_of(p), "sigma_m");
  p = {};
  p.alpha_rand = 0.0;
  EXPECT_EQ(key_of(p), "alpha_rand");
  p = {};
  p.max_beams = -1;
  EXPECT_EQ(key_of(p), "max_beams");
  p = {};
  p.min_range_m = 50.0;
  EXPECT_EQ(key_of(p), "min_range_m");
  p = {};
  p.log_likelihood_scale = 0.0;
  EXPECT_EQ(key_of(p), "log_likelihood_scale");
  p = {};
  p.field.resolution_m = -1.0;
  EXPECT_EQ(key_of(p), "resolution_m");
}

}  // namespace
}  // namespace simloc
