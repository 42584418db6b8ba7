// Beam model: the shape of the mixture (hit peak, short exponential, uniform floor, max-range point mass) and
// the batched likelihood on a map (true pose beats offset poses; identical for any thread count).
#include "localizer/models/beam_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "localizer/common/pose.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc {
namespace {

using testing::SimulateScan;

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

// A cloud of particles around `truth`, offset up to 1.5 m and 0.3 rad, so that many beams predict far beyond or
// short of what the truth measured.
ParticleSet OffsetCloud(const Eigen::Isometry3d& truth, int n) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d t = truth.translation();
  const double yaw = std::atan2(truth.linear()(1, 0), truth.linear()(0, 0));
  ParticleSet s;
  s.Resize(n);
  for (int i = 0; i < n; ++i) s.Set(i, Particle{t.x() + 1.5 * u(rng), t.y() + 1.5 * u(rng), t.z(), 0, 0, yaw + 0.3 * u(rng), 0});
  return s;
}

// Rounds to single precision through memory: GCC 12 at -O3 folds an inlined double -> float -> double round trip
// of Eigen vectors into nothing.
double ToFloat(double v) {
  volatile float f = static_cast<float>(v);
  return f;
}
Eigen::Vector3d ToFloat(const Eigen::Vector3d& v) { return {ToFloat(v.x()), ToFloat(v.y()), ToFloat(v.z())}; }

// The per-beam reference: BeamLogLikelihood of every used beam against a single full-range cast.
double ReferenceLogLikelihood(const Map& map, const BeamModelParams& p, const LaserScan& scan,
                              const Eigen::Isometry3d& T_world_base) {
  const double z_max = std::min(p.max_range_m, scan.max_range_m);
  const Eigen::Isometry3d T_world_laser = T_world_base * scan.T_base_laser;
  double sum = 0.0;
  for (int b : SelectBeams(static_cast<int>(scan.ranges_m.size()), p.max_beams)) {
    const bool measured_max = scan.max_range[b] || scan.ranges_m[b] >= z_max;
    if (!measured_max && scan.ranges_m[b] < p.min_range_m) continue;
    const Eigen::Vector3d dir =
        T_world_laser.linear() * Eigen::Vector3d(std::cos(scan.angles_rad[b]), std::sin(scan.angles_rad[b]), 0);
    // Single precision like the batch's rays and ranges: the short part switches on at exactly z < z*, so a
    // reading equal to its prediction must compare equal here too.
    const auto predicted = map.Cast(ToFloat(T_world_laser.translation()), ToFloat(dir), z_max);
    const double z_star = predicted ? ToFloat(*predicted) : z_max;
    sum += BeamLogLikelihood(p, scan.ranges_m[b], measured_max, z_star, !predicted, z_max);
  }
  return p.log_likelihood_scale * sum;
}

TEST(BeamModelTest, BatchedScoreEqualsTheSumOfPerBeamLogsWithoutTruncation) {
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  const Eigen::Isometry3d T_base_laser = MakePose(0.1, 0, 0.5, 0, DegToRad(5), 0);
  const LaserScan scan = SimulateScan(*map, MakePose(9, 6, 0, 0, 0, 0.3), T_base_laser);
  const ParticleSet cloud = OffsetCloud(MakePose(9, 6, 0, 0, 0, 0.3), 64);
  // The usual mixture, the COAG preset (tiny floor, long products) and a model without a random floor, whose
  // badly predicted beams underflow in linear space and take the exact log-sum-exp path.
  BeamModelParams no_floor = FourPartParams();
  no_floor.alpha_rand = 0.0;
  no_floor.alpha_short = 0.0;
  no_floor.sigma_m = 0.05;
  for (BeamModelParams p : {FourPartParams(), CoagBeamModelParams(), no_floor}) {
    p.truncate_sigmas = 0.0;
    p.max_beams = 0;
    std::vector<double> batched(cloud.size());
    BeamModel(map, p).LogLikelihoods(scan, cloud, batched);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const double reference = ReferenceLogLikelihood(*map, p, scan, cloud.T_world_base(i));
      ASSERT_NEAR(batched[i], reference, 1e-9 * std::max(1.0, std::abs(reference))) << "particle " << i;
    }
  }
}

TEST(BeamModelTest, TruncatedCastsMoveTheScoreByLessThanTheirBound) {
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  const Eigen::Isometry3d T_base_laser = MakePose(0.1, 0, 0.5, 0, 0, 0);  // level: the beams reach the walls
  const LaserScan scan = SimulateScan(*map, MakePose(9, 6, 0, 0, 0, 0.3), T_base_laser);
  const ParticleSet cloud = OffsetCloud(MakePose(9, 6, 0, 0, 0, 0.3), 64);
  for (BeamModelParams p : {FourPartParams(), CoagBeamModelParams()}) {
    p.max_beams = 0;
    p.truncate_sigmas = 0.0;
    std::vector<double> full(cloud.size()), truncated(cloud.size());
    BeamModel(map, p).LogLikelihoods(scan, cloud, full);
    p.truncate_sigmas = 6.0;
    BeamModel(map, p).LogLikelihoods(scan, cloud, truncated);
    // Per beam, the Gaussian part left out is below c_hit exp(-18) against a floor of at least alpha_rand / z_max.
    const double c_hit = p.alpha_hit / (p.sigma_m * std::sqrt(2 * std::numbers::pi));
    const double per_beam_bound = c_hit * std::exp(-18.0) / (p.alpha_rand / std::min(p.max_range_m, scan.max_range_m));
    int beams_cut_short = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      EXPECT_LE(std::abs(truncated[i] - full[i]), 181 * per_beam_bound + 1e-9) << "particle " << i;
      // The test means something only if some predictions really lie beyond the truncation point.
      const Eigen::Isometry3d T_world_laser = cloud.T_world_base(i) * T_base_laser;
      for (std::size_t b = 0; b < scan.ranges_m.size(); ++b) {
        const Eigen::Vector3d dir =
            T_world_laser.linear() * Eigen::Vector3d(std::cos(scan.angles_rad[b]), std::sin(scan.angles_rad[b]), 0);
        const auto predicted = map->Cast(T_world_laser.translation(), dir, 80.0);
        if (!scan.max_range[b] && predicted.value_or(80.0) > scan.ranges_m[b] + 6.0 * p.sigma_m) ++beams_cut_short;
      }
    }
    EXPECT_GT(beams_cut_short, 20) << "sigma " << p.sigma_m;
  }
}

TEST(BeamModelTest, ScansOfOneUpdateAddUpWhenEveryBeamIsUsed) {
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  const Eigen::Isometry3d truth = MakePose(9, 6, 0, 0, 0, 0.3);
  // Two tilts of a sweep, as the localizer hands them over: each with its own laser pose in the base frame.
  const LaserScan level = SimulateScan(*map, truth, MakePose(0.1, 0, 0.5, 0, 0, 0));
  const LaserScan down = SimulateScan(*map, truth, MakePose(0.1, 0, 0.5, 0, DegToRad(8), 0));
  const ParticleSet cloud = OffsetCloud(truth, 32);
  BeamModelParams p = FourPartParams();
  p.max_beams = 0;
  const BeamModel model(map, p);
  std::vector<double> a(cloud.size()), b(cloud.size()), both(cloud.size());
  model.LogLikelihoods(level, cloud, a);
  model.LogLikelihoods(down, cloud, b);
  const std::vector<LaserScan> scans = {level, down};
  model.LogLikelihoods(scans, cloud, both);
  for (std::size_t i = 0; i < cloud.size(); ++i) EXPECT_NEAR(both[i], a[i] + b[i], 1e-9 * std::abs(a[i] + b[i]));
  // With a budget, the beams come from both scans, so the result is neither scan's alone.
  p.max_beams = 40;
  const BeamModel budget(map, p);
  budget.LogLikelihoods(scans, cloud, both);
  budget.LogLikelihoods(level, cloud, a);
  budget.LogLikelihoods(down, cloud, b);
  int differs = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) differs += both[i] != a[i] && both[i] != b[i];
  EXPECT_EQ(differs, static_cast<int>(cloud.size()));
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

namespace simloc {
namespace {

// Two scans of one update from `truth`: the laser level and tilted 8 deg down.
std::vector<LaserScan> LevelAndTiltedScans(const Map& map, const Eigen::Isometry3d& truth) {
  return {SimulateScan(map, truth, MakePose(0.1, 0, 0.5, 0, 0, 0)),
          SimulateScan(map, truth, MakePose(0.1, 0, 0.5, 0, DegToRad(8), 0))};
}

// The three steps of the seam agree with the fused hot path: the per-particle sums of ScoreBeams over
// PredictRanges equal LogLikelihoods, with truncation, a beam budget over two scans and several thread counts.
TEST(BeamModelTest, PredictAndScoreSumToTheFusedLogLikelihoods) {
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  const Eigen::Isometry3d truth = MakePose(9, 6, 0, 0, 0, 0.3);
  const std::vector<LaserScan> scans = LevelAndTiltedScans(*map, truth);
  const ParticleSet cloud = OffsetCloud(truth, 70);
  for (BeamModelParams p : {FourPartParams(), CoagBeamModelParams()}) {
    for (int threads : {1, 2}) {
      p.max_beams = 50;
      p.threads = threads;
      p.particles_per_chunk = 32;  // several chunks
      p.log_likelihood_scale = 0.7;
      const BeamModel model(map, p);
      const BeamSet beams = model.SelectBeams(scans);
      ASSERT_GT(beams.size(), 40u);
      std::vector<float> predicted(cloud.size() * beams.size());
      model.PredictRanges(beams, cloud, predicted);
      std::vector<double> scores(predicted.size());
      model.ScoreBeams(beams, predicted, scores);
      std::vector<double> fused(cloud.size());
      model.LogLikelihoods(beams, cloud, fused);
      std::vector<double> from_scans(cloud.size());
      model.LogLikelihoods(std::span<const LaserScan>(scans), cloud, from_scans);
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        double sum = 0.0;
        for (std::size_t j = 0; j < beams.size(); ++j) sum += scores[i * beams.size() + j];
        ASSERT_NEAR(sum, fused[i], 1e-9) << "particle " << i;
        ASSERT_EQ(fused[i], from_scans[i]);
      }
    }
  }
}

TEST(BeamModelTest, BeamSetCarriesTheScansBeamsInTheBaseFrame) {
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  const Eigen::Isometry3d T_base_laser = MakePose(0.1, 0.2, 0.5, 0, DegToRad(10), DegToRad(30));
  LaserScan scan = SimulateScan(*map, MakePose(9, 6, 0, 0, 0, 0.3), T_base_laser, nullptr, 4.5);
  scan.max_range[7] = 1;
  const std::vector<LaserScan> scans = {scan, scan};
  const std::vector<int> numbers = {0, 7, 181 + 90};
  const BeamSet beams = BeamSetFromScans(scans, numbers);
  ASSERT_EQ(beams.size(), 3u);
  EXPECT_EQ(beams.scan[2], 1);
  EXPECT_EQ(beams.no_return[1], 1);
  EXPECT_EQ(beams.no_return[0], 0);
  EXPECT_EQ(beams.label[0], BeamSet::kNoLabel);
  EXPECT_EQ(beams.stamp_s[2], 4.5);
  EXPECT_EQ(beams.range_m[2], scan.ranges_m[90]);
  EXPECT_EQ(beams.max_range_m, 80.0);
  const Eigen::Vector3d expected = T_base_laser.linear() * Eigen::Vector3d(std::cos(scan.angles_rad[90]), std::sin(scan.angles_rad[90]), 0);
  EXPECT_LT((beams.direction_base[2] - expected).norm(), 1e-12);
  EXPECT_NEAR(beams.direction_base[1].norm(), 1.0, 1e-6);  // cos/sin of a float angle
  EXPECT_LT((beams.origin_base_m[0] - T_base_laser.translation()).norm(), 1e-12);
  const std::vector<int> descending = {7, 0};
  EXPECT_THROW(BeamSetFromScans(scans, descending), std::out_of_range);
}

// The expectation of the per-beam log-likelihood under the model matches a Monte Carlo estimate drawn from the
// mixture read as a generative model.
TEST(BeamModelTest, ExpectedBeamLogLikelihoodMatchesSampling) {
  const BeamModelParams p = FourPartParams();
  const double z_max = 40.0, z_star = 6.0;
  std::mt19937_64 rng(3);
  const double total = p.alpha_hit + p.alpha_short + p.alpha_rand + p.alpha_max;
  std::discrete_distribution<int> part({p.alpha_hit / total, p.alpha_short / total, p.alpha_rand / total,
                                        p.alpha_max / total});
  std::normal_distribution<double> hit(z_star, p.sigma_m);
  std::exponential_distribution<double> short_part(p.lambda_short_per_m);
  std::uniform_real_distribution<double> uniform(0.0, z_max);
  double sum = 0.0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    double z = z_max;
    switch (part(rng)) {
      case 0: z = std::max(0.0, hit(rng)); break;
      case 1: do z = short_part(rng); while (z > z_star); break;
      case 2: z = uniform(rng); break;
      default: break;
    }
    const bool is_max = z >= z_max;
    sum += BeamLogLikelihood(p, z, is_max, z_star, false, z_max);
  }
  const BeamExpectation e = ExpectedBeamLogLikelihood(p, z_star, false, z_max);
  EXPECT_NEAR(e.mean_log_likelihood, sum / n, 0.02);
  EXPECT_GT(e.hit_share, 0.7);
  EXPECT_LT(e.hit_share, p.alpha_hit / total + 0.05);
}

}  // namespace
}  // namespace simloc

namespace simloc {
namespace {

// ScoreBeams skips the hit part's exp (and the log) where it cannot change the rounded sum: every value still
// equals the single-beam formula to the bit, for readings and predictions near and far, short and long, max
// readings and unmeasured beams, with and without the short part.
TEST(BeamModelTest, ScoreBeamsEqualsTheSingleBeamFormulaToTheBit) {
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> range(0.0, 30.0);
  for (BeamModelParams p : {FourPartParams(), CoagBeamModelParams(), BeamModelParams{}}) {
    for (double sigma : {0.05, 0.5, 3.0}) {
      p.sigma_m = sigma;
      p.max_range_m = 30.0;
      p.log_likelihood_scale = 0.3;
      const BeamModel model(map, p);
      BeamSet beams;
      beams.max_range_m = 30.0;
      beams.T_base_laser.push_back(Eigen::Isometry3d::Identity());
      const int k = 60;
      for (int j = 0; j < k; ++j) {
        const bool unmeasured = j % 17 == 3, no_return = j % 11 == 5;
        beams.origin_base_m.push_back(Eigen::Vector3d::Zero());
        beams.direction_base.push_back(Eigen::Vector3d::UnitX());
        beams.direction_laser.push_back(Eigen::Vector3d::UnitX());
        beams.range_m.push_back(unmeasured ? std::numeric_limits<float>::quiet_NaN()
                                           : no_return ? 30.0f : static_cast<float>(range(rng)));
        beams.no_return.push_back(no_return ? 1 : 0);
        beams.label.push_back(BeamSet::kNoLabel);
        beams.stamp_s.push_back(0.0);
        beams.scan.push_back(0);
      }
      const std::size_t poses = 50;
      std::vector<float> predicted(poses * k);
      for (std::size_t i = 0; i < predicted.size(); ++i) {
        const double z = beams.range_m[i % k];
        // Half near the reading (within a few sigma), half anywhere; some exactly at it, some at max range.
        const double pick = range(rng);
        predicted[i] = static_cast<float>(i % 13 == 0   ? 30.0
                                          : i % 7 == 0  ? (std::isnan(z) ? 5.0 : z)
                                          : pick < 15.0 ? std::clamp((std::isnan(z) ? 5.0 : z) + sigma * (pick - 7.5) / 2.0, 0.0, 29.99)
                                                        : range(rng));
      }
      std::vector<double> scores(predicted.size());
      model.ScoreBeams(beams, predicted, scores);
      for (std::size_t i = 0; i < predicted.size(); ++i) {
        const std::size_t j = i % k;
        if (std::isnan(beams.range_m[j])) {
          ASSERT_EQ(scores[i], 0.0);
          continue;
        }
        const bool measured_max = beams.no_return[j] || beams.range_m[j] >= 30.0f;
        const double expected = p.log_likelihood_scale * BeamLogLikelihood(p, beams.range_m[j], measured_max,
                                                                            predicted[i], false, 30.0);
        ASSERT_EQ(scores[i], expected) << "beam " << j << " reading " << beams.range_m[j] << " predicted "
                                       << predicted[i] << " sigma " << sigma;
      }
    }
  }
}

// The active decision's scoring: one log per group of beams (products in linear space) against the sums of the
// per-beam logs, which MeasurementModel's default ScoreBeamGroups gives to the bit.
TEST(BeamModelTest, ScoreBeamGroupsEqualsTheSumsOfScoreBeams) {
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  const Eigen::Isometry3d truth = MakePose(9, 6, 0, 0, 0, 0.3);
  const std::vector<LaserScan> scans = LevelAndTiltedScans(*map, truth);
  const ParticleSet cloud = OffsetCloud(truth, 40);
  constexpr double kRelativeTolerance = 1e-12;
  for (BeamModelParams p : {FourPartParams(), CoagBeamModelParams(), BeamModelParams{}}) {
    p.threads = 1;
    p.log_likelihood_scale = 0.7;
    const BeamModel model(map, p);
    const BeamSet beams = model.SelectBeams(scans);
    const std::size_t k = beams.size();
    ASSERT_GE(k, 40u);
    const std::vector<std::size_t> first = {0, 7, 30, 31, 31, k};  // uneven, one of one beam, one empty
    std::vector<float> predicted(cloud.size() * k);
    model.PredictRanges(beams, cloud, predicted);
    std::vector<double> scores(predicted.size()), fused(cloud.size() * 5), summed(fused.size());
    model.ScoreBeams(beams, predicted, scores);
    model.ScoreBeamGroups(beams, predicted, first, fused);
    model.MeasurementModel::ScoreBeamGroups(beams, predicted, first, summed);
    for (std::size_t i = 0; i < cloud.size(); ++i)
      for (std::size_t g = 0; g + 1 < first.size(); ++g) {
        double sum = 0.0;
        for (std::size_t j = first[g]; j < first[g + 1]; ++j) sum += scores[i * k + j];
        const std::size_t o = i * 5 + g;
        ASSERT_EQ(summed[o], sum) << "particle " << i << " group " << g;
        ASSERT_NEAR(fused[o], sum, kRelativeTolerance * std::max(1.0, std::abs(sum))) << "particle " << i << " group " << g;
      }
    std::vector<double> wrong(cloud.size() * 4);
    EXPECT_THROW(model.ScoreBeamGroups(beams, predicted, first, wrong), std::invalid_argument);
    const std::vector<std::size_t> short_first = {0, 7};
    EXPECT_THROW(model.ScoreBeamGroups(beams, predicted, short_first, fused), std::invalid_argument);
  }
}

}  // namespace
}  // namespace simloc
