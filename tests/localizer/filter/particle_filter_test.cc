// Particle filter: global placement on multi-level cells, injection, and a tracking filter that converges
// on a synthetic map with a simulated laser.
#include "localizer/filter/particle_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

TEST(ParticleFilterTest, GlobalInitOutsideTheMapIsBadInput) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  ParticleFilter filter(map, ParticleFilterParams{});
  EXPECT_THROW(filter.InitUniform(MapBounds{100, 100, 110, 110}, ImuAttitude{}), InputError);
}

TEST(ParticleFilterTest, InjectReplacesTheLowestWeights) {
  auto map = std::make_shared<BoxWorldMap>(BoxWorldMap::Room());
  ParticleFilterParams params;
  params.num_particles = 10;
  ParticleFilter filter(map, params);
  filter.InitGaussian(MakePose(5, 5, 0, 0, 0, 0), 0.1, 0.01, ImuAttitude{});
  const std::vector<Particle> injected = {Particle{15, 12, 0, 0, 0, 1.0, 0}, Particle{16, 12, 0, 0, 0, 1.0, 0}};
  filter.Inject(injected);
  int found = 0;
  for (std::size_t i = 0; i < filter.particles().size(); ++i) found += filter.particles().y_m[i] == 12.0;
  EXPECT_EQ(found, 2);
  double sum = 0;
  for (double w : filter.Weights()) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

// Log-likelihood -k * (x - 5)^2: sharp enough that gain 1 leaves a few particles, so the gain has to adapt.
class QuadraticModel : public MeasurementModel {
 public:
  explicit QuadraticModel(double k) : k_(k) {}
  void LogLikelihoods(std::span<const LaserScan>, const ParticleSet& particles, std::span<double> out) const override {
    for (std::size_t i = 0; i < particles.size(); ++i) out[i] = -k_ * (particles.x_m[i] - 5.0) * (particles.x_m[i] - 5.0);
  }
  std::string Name() const override { return "quadratic"; }

 private:
  double k_;
};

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
