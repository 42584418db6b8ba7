// Particle filter: global placement on multi-level cells, injection, and a tracking filter that converges
// on a synthetic map with a simulated laser.
#include "localizer/filter/particle_filter.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>

#include "localizer/models/beam_model.h"
#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc {
namespace {

using testing::BoxWorldMap;

TEST(ParticleFilterTest, GlobalInitSamplesAmongLevels) {
  // Deck (top 2.2 m) over x in [5, 10]; elsewhere only the floor.
  auto map = std::make_shared<BoxWorldMap>(
      MapBounds{0, 0, 20, 10},
      std::vector<BoxWorldMap::Box>{{Eigen::AlignedBox3d(Eigen::Vector3d(5, 0, 2.0), Eigen::Vector3d(10, 10, 2.2)), true}});
  ParticleFilterParams params;
  params.num_particles = 20000;
  params.terrain.use_imu_attitude = false;
  ParticleFilter filter(map, params);
  filter.InitUniform(MapBounds{0, 0, 20, 10}, ImuAttitude{});
  int under = 0, on = 0, elsewhere = 0;
  const ParticleSet& s = filter.particles();
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_GE(s.x_m[i], 0.0);
    ASSERT_LE(s.x_m[i], 20.0);
    if (s.x_m[i] > 5 && s.x_m[i] < 10) {
      if (s.z_m[i] == 2.2) ++on;
      else if (s.z_m[i] == 0.0) ++under;
    } else {
      ASSERT_EQ(s.z_m[i], 0.0);
      ++elsewhere;
    }
  }
  // A quarter of the area, half of it on each level.
  EXPECT_NEAR(on / 20000.0, 0.125, 0.01);
  EXPECT_NEAR(under / 20000.0, 0.125, 0.01);
  EXPECT_NEAR(elsewhere / 20000.0, 0.75, 0.015);
}

TEST(ParticleFilterTest, GlobalInitWithDrivableGroundSkipsAWallTop) {
  // A 0.3 m wide wall (top 0.8 m) that the map calls ground; the robot cannot stand on it.
  auto map = std::make_shared<BoxWorldMap>(
      MapBounds{0, 0, 20, 10},
      std::vector<BoxWorldMap::Box>{{Eigen::AlignedBox3d(Eigen::Vector3d(9.85, 0, 0.0), Eigen::Vector3d(10.15, 10, 0.8)), true}});
  ParticleFilterParams params;
  params.num_particles = 20000;
  params.terrain.use_imu_attitude = false;
  auto on_wall = [&](const ParticleFilterParams& p) {
    ParticleFilter filter(map, p);
    filter.InitUniform(MapBounds{0, 0, 20, 10}, ImuAttitude{});
    int n = 0;
    for (std::size_t i = 0; i < filter.particles().size(); ++i) n += filter.particles().z_m[i] > 0.5 ? 1 : 0;
    return n;
  };
  EXPECT_GT(on_wall(params), 100);  // 1.5 % of the area
  params.drivable = DrivableGroundParams{};
  EXPECT_EQ(on_wall(params), 0);
}

TEST(ParticleFilterTest, GlobalInitOutsideTheMapIsBadInput) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  ParticleFilter filter(map, ParticleFilterParams{});
  EXPECT_THROW(filter.InitUniform(MapBounds{100, 100, 110, 110}, ImuAttitude{}), InputError);
}

// Log-likelihood -k * (x - 5)^2: sharp enough that gain 1 leaves a few particles, so the gain has to adapt.
class QuadraticModel : public MeasurementModel {
 public:
  explicit QuadraticModel(double k) : k_(k) {}
  using MeasurementModel::LogLikelihoods;
  // No beams: the likelihood depends on the particle alone.
  void PredictRanges(const BeamSet&, const ParticleSet&, std::span<float>) const override {}
  void ScoreBeams(const BeamSet&, std::span<const float>, std::span<double>) const override {}
  void LogLikelihoods(const BeamSet&, const ParticleSet& particles, std::span<double> out) const override {
    for (std::size_t i = 0; i < particles.size(); ++i) out[i] = -k_ * (particles.x_m[i] - 5.0) * (particles.x_m[i] - 5.0);
  }
  std::string Name() const override { return "quadratic"; }

 private:
  double k_;
};

// Proposals replace exactly the lowest-weight particles of an unequally weighted set, keep their importance
// weights relative to the particles that stay, and are snapped to the terrain like predicted particles.
TEST(ParticleFilterTest, InjectReplacesTheLowestWeights) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  ParticleFilterParams params;
  params.num_particles = 10;
  params.resample_ess_fraction = 0.0;  // keep the unequal weights
  params.terrain.use_imu_attitude = false;  // roll/pitch from the (flat) floor
  ParticleFilter filter(map, params);
  filter.InitGaussian(MakePose(5, 5, 0, 0, 0, 0), 1.0, 0.1, ImuAttitude{});
  filter.Correct(QuadraticModel(1.0), LaserScan{});
  const ParticleSet before = filter.particles();
  const std::vector<double> w_before = filter.Weights();
  std::vector<std::size_t> order(before.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return w_before[a] < w_before[b]; });
  ASSERT_LT(w_before[order[0]], 0.5 * w_before[order[9]]);  // the weights really differ
  // z off the floor by 0.3 m, a tilted attitude: both must be replaced by the terrain's.
  const double log_w0 = std::log(0.3), log_w1 = std::log(0.02);
  const std::vector<Particle> proposals = {Particle{15, 12, 0.3, 0.2, -0.1, 1.0, log_w0},
                                           Particle{16, 12, 0.3, 0.2, -0.1, 1.0, log_w1}};
  EXPECT_EQ(filter.Inject(proposals), 2);
  const ParticleSet& after = filter.particles();
  const std::vector<double> w = filter.Weights();
  // The two lowest were replaced, in order: the lowest by the first proposal.
  for (int k = 0; k < 2; ++k) {
    const std::size_t i = order[k];
    EXPECT_EQ(after.x_m[i], proposals[k].x_m) << "slot " << i;
    EXPECT_EQ(after.y_m[i], 12.0);
    EXPECT_EQ(after.yaw_rad[i], 1.0);
    EXPECT_EQ(after.z_m[i], 0.0);
    EXPECT_NEAR(after.roll_rad[i], 0.0, 1e-12);
    EXPECT_NEAR(after.pitch_rad[i], 0.0, 1e-12);
  }
  // Everything else is untouched, and each proposal weighs exp(log_weight) against the kept weights.
  for (int k = 2; k < 10; ++k) {
    const std::size_t i = order[k];
    EXPECT_EQ(after.x_m[i], before.x_m[i]);
    EXPECT_NEAR(w[order[0]] / w[i], 0.3 / w_before[i], 1e-9);
    EXPECT_NEAR(w[order[1]] / w[i], 0.02 / w_before[i], 1e-9);
  }
  double sum = 0;
  for (double v : w) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(ParticleFilterTest, InjectedOffSurfaceProposalsArePenalisedLikePredictedOnes) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  ParticleFilterParams params;
  params.num_particles = 4;
  ParticleFilter filter(map, params);
  filter.InitGaussian(MakePose(5, 5, 0, 0, 0, 0), 0.1, 0.01, ImuAttitude{});
  const double log_w = -std::log(4.0);
  // Inside a solid block (no ground) and 2 m above the floor (beyond max_step_m): both keep their z and get the
  // off-surface penalty; the third is fine.
  const std::vector<Particle> proposals = {Particle{4.5, 4.5, 0, 0, 0, 0, log_w}, Particle{10, 7, 2.0, 0, 0, 0, log_w},
                                           Particle{10, 8, 0.1, 0, 0, 0, log_w}};
  filter.Inject(proposals);
  const ParticleSet& s = filter.particles();
  const std::vector<double> w = filter.Weights();
  std::optional<double> w_ok, w_block, w_high;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.x_m[i] == 4.5) w_block = w[i];
    if (s.x_m[i] == 10 && s.y_m[i] == 7) {
      w_high = w[i];
      EXPECT_EQ(s.z_m[i], 2.0);
    }
    if (s.x_m[i] == 10 && s.y_m[i] == 8) {
      w_ok = w[i];
      EXPECT_EQ(s.z_m[i], 0.0);
    }
  }
  ASSERT_TRUE(w_ok && w_block && w_high);
  EXPECT_NEAR(std::log(*w_block / *w_ok), params.terrain.off_surface_log_penalty, 1e-9);
  EXPECT_NEAR(std::log(*w_high / *w_ok), params.terrain.off_surface_log_penalty, 1e-9);
}

double EssAfterCorrect(double k, const AnnealParams& anneal, double* gain) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  ParticleFilterParams params;
  params.num_particles = 2000;
  params.resample_ess_fraction = 0.0;  // keep the weights to look at them
  params.anneal = anneal;
  ParticleFilter filter(map, params);
  filter.InitGaussian(MakePose(5, 5, 0, 0, 0, 0), 1.0, 0.1, ImuAttitude{});
  const CorrectionResult r = filter.Correct(QuadraticModel(k), LaserScan{});
  *gain = r.likelihood_gain;
  return r.effective_sample_size / 2000.0;
}

TEST(ParticleFilterTest, AnnealingHoldsTheEssAtItsTargetWithinTheGainRange) {
  AnnealParams anneal;
  anneal.enabled = true;
  anneal.min_gain = 0.01;
  anneal.max_gain = 10.0;
  anneal.ess_fraction = 0.3;
  double gain = 0;
  // Sharp model: the gain drops below 1 so that 30 % of the set survives.
  EXPECT_NEAR(EssAfterCorrect(50.0, anneal, &gain), 0.3, 1e-3);
  EXPECT_LT(gain, 1.0);
  // Flat model: even max_gain leaves ESS above the target, so the gain is max_gain.
  EXPECT_GT(EssAfterCorrect(1e-4, anneal, &gain), 0.3);
  EXPECT_EQ(gain, 10.0);
  // Off: the model as it is.
  const double ess_off = EssAfterCorrect(50.0, AnnealParams{}, &gain);
  EXPECT_EQ(gain, 1.0);
  EXPECT_LT(ess_off, 0.1);
  // A gain range that cannot reach the target stops at min_gain.
  anneal.min_gain = 1.0;
  EXPECT_LT(EssAfterCorrect(50.0, anneal, &gain), 0.3);
  EXPECT_EQ(gain, 1.0);
}

TEST(ParticleFilterTest, AnnealingRangeIsValidated) {
  ParticleFilterParams params;
  params.anneal.enabled = true;
  params.anneal.min_gain = 2.0;
  params.anneal.max_gain = 1.0;
  EXPECT_THROW(params.ValidateOrThrow(), InputError);
  params.anneal.max_gain = 3.0;
  params.anneal.ess_fraction = 0.0;
  EXPECT_THROW(params.ValidateOrThrow(), InputError);
}

TEST(ParticleFilterTest, TrackingConvergesOnASyntheticMap) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const Eigen::Isometry3d T_base_laser = MakePose(0.1, 0, 0.5, 0, 0, 0);
  ParticleFilterParams params;
  params.num_particles = 500;
  params.seed = 42;
  params.terrain.use_imu_attitude = false;
  ParticleFilter filter(map, params);
  BeamModelParams beam;
  beam.max_beams = 30;
  const BeamModel model(map, beam);
  // Truth drives a straight line along y = 7 from x = 2 to x = 17; the filter starts 0.6 m and 10 deg off.
  Eigen::Isometry3d truth = MakePose(2, 7, 0, 0, 0, 0);
  filter.InitGaussian(MakePose(2.5, 7.3, 0, 0, 0, DegToRad(10)), 0.5, DegToRad(10), ImuAttitude{});
  std::mt19937_64 sim_rng(1);
  double final_error = 1e9;
  for (int step = 0; step < 50; ++step) {
    const double step_m = 0.3;
    truth = MakePose(truth.translation().x() + step_m, 7, 0, 0, 0, 0);
    // Odometry overestimates distance by 3 %: the filter must correct it.
    filter.Predict(OdometryIncrement{0.0, step_m * 1.03, 0.0}, ImuAttitude{});
    filter.Correct(model, testing::SimulateScan(*map, truth, T_base_laser, &sim_rng));
    const PoseEstimate e = filter.Estimate(0.0);
    final_error = (e.T_world_base.translation() - truth.translation()).norm();
  }
  EXPECT_LT(final_error, 0.15);
  const PoseEstimate e = filter.Estimate(0.0);
  EXPECT_NEAR(RpyFromRotation(e.T_world_base.linear()).yaw_rad, 0.0, DegToRad(2));
}

}  // namespace
}  // namespace simloc

namespace simloc {
namespace {

using testing::BoxWorldMap;

// The filter's per-particle loops run in parallel for large sets (parallel_loops.h): a global-size update
// (uniform start, motion, terrain following with IMU noise, annealed correction, KLD resampling, estimate) gives
// the same particles, weights and estimate to the bit on one thread (the serial loops) and on two or three.
TEST(ParticleFilterTest, LargeSetUpdatesAreBitIdenticalForEveryThreadCount) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  const Eigen::Isometry3d T_base_laser = MakePose(0.1, 0, 0.5, 0, 0, 0);
  BeamModelParams beam;
  beam.max_beams = 20;
  beam.threads = 1;
  const BeamModel model(map, beam);
  const Eigen::Isometry3d truth = MakePose(6, 7, 0, 0, 0, 0.3);
  struct Outcome {
    ParticleSet particles;
    std::vector<CorrectionResult> results;
  };
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    ParticleFilterParams params;
    params.num_particles = 30000;
    params.seed = 9;
    params.anneal = {true, 0.1, 10.0, 0.3};
    params.kld.enabled = true;
    params.kld.min_particles = 2000;
    ParticleFilter filter(map, params);
    const ImuAttitude imu{true, 0.01, -0.02};
    filter.InitUniform(MapBounds{0, 0, 20, 14}, imu);
    Outcome out;
    std::mt19937_64 sim_rng(3);
    for (int step = 0; step < 3; ++step) {
      filter.Predict(OdometryIncrement{0.05, 0.2, -0.02}, imu);
      out.results.push_back(filter.Correct(model, testing::SimulateScan(*map, truth, T_base_laser, &sim_rng)));
    }
    out.particles = filter.particles();
    return out;
  };
  const int default_threads = omp_get_max_threads();
  const Outcome one = run(1);
  for (int threads : {2, 3}) {
    const Outcome many = run(threads);
    ASSERT_EQ(one.particles.size(), many.particles.size()) << threads << " threads";
    EXPECT_EQ(one.particles.x_m, many.particles.x_m);
    EXPECT_EQ(one.particles.y_m, many.particles.y_m);
    EXPECT_EQ(one.particles.z_m, many.particles.z_m);
    EXPECT_EQ(one.particles.roll_rad, many.particles.roll_rad);
    EXPECT_EQ(one.particles.pitch_rad, many.particles.pitch_rad);
    EXPECT_EQ(one.particles.yaw_rad, many.particles.yaw_rad);
    EXPECT_EQ(one.particles.log_weight, many.particles.log_weight);
    for (std::size_t u = 0; u < one.results.size(); ++u) {
      EXPECT_EQ(one.results[u].likelihood_gain, many.results[u].likelihood_gain);
      EXPECT_EQ(one.results[u].effective_sample_size, many.results[u].effective_sample_size);
      EXPECT_EQ(one.results[u].weight_entropy, many.results[u].weight_entropy);
      EXPECT_EQ(one.results[u].off_surface, many.results[u].off_surface);
      EXPECT_TRUE(one.results[u].estimate.T_world_base.matrix() == many.results[u].estimate.T_world_base.matrix());
    }
  }
  // The set was resampled and shrunk by KLD at some point, so those paths ran too.
  EXPECT_TRUE(one.results.back().resampled || one.results.front().resampled);
  omp_set_num_threads(default_threads);
}

}  // namespace
}  // namespace simloc
