// Expected information gain (active-MCL Eqs. 6-7): the exact mode against a brute-force computation written
// out with Map::Cast and BeamLogLikelihood on a tiny map, the fast mode equal to it when every particle is a
// cluster of its own, zero gain when all particles coincide, finite gains in log space for a large set, and the
// laser geometry's sign convention (positive tilt: beam plane down).
#include "localizer/active/expected_information_gain.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <utility>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/models/beam_model.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

LaserGeometry PioneerLaser() {
  LaserGeometry g;
  g.T_base_pantilt.translation() = Eigen::Vector3d(0.17, 0.0, 0.43);
  g.T_pantilt_laser.translation() = Eigen::Vector3d(0.0, 0.0, 0.06);
  return g;
}

std::vector<double> Tilts() { return {-20 * kDeg, -8 * kDeg, 0.0, 4 * kDeg, 10 * kDeg}; }

ParticleSet MakeSet(const std::vector<Particle>& ps) {
  ParticleSet s;
  s.Resize(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) s.Set(i, ps[i]);
  return s;
}

// -sum p log p of the normalised p.
double Entropy(std::vector<double> p) {
  double sum = 0.0;
  for (double v : p) sum += v;
  double h = 0.0;
  for (double v : p)
    if (v > 0) h -= v / sum * std::log(v / sum);
  return h;
}

// Eq. 6-7 written out directly: ranges cast with Map::Cast, scored with BeamLogLikelihood, probabilities in linear
// space (a handful of beams keeps them far from underflow).
std::vector<double> BruteForceGains(const ParticleSet& s, const std::vector<double>& w,
                                    const std::vector<ParticleCluster>& clusters, const Map& map,
                                    const BeamModelParams& bp, const LaserGeometry& laser, int beams) {
  const double z_max = std::min(bp.max_range_m, laser.max_range_m);
  auto cast = [&](const Particle& p, const BeamSet& b, int j) {
    const Eigen::Isometry3d T = MakePose(p.x_m, p.y_m, p.z_m, p.roll_rad, p.pitch_rad, p.yaw_rad) * b.T_base_laser[0];
    const auto r = map.Cast(T.translation(), T.linear() * b.direction_laser[j], z_max);
    return r ? *r : z_max;
  };
  double prior = 0.0;
  for (double v : w) prior -= v * std::log(v);
  double w_sources = 0.0;
  for (const auto& c : clusters) w_sources += c.weight;
  std::vector<double> gains;
  for (double tilt : Tilts()) {
    const BeamSet b = ActionBeams(laser, tilt, beams);
    double expected_h = 0.0;
    for (const auto& c : clusters) {
      const Particle m = ClusterCentrePose(s, w, c, map);
      std::vector<double> joint(s.size());
      for (std::size_t i = 0; i < s.size(); ++i) {
        double log_l = 0.0;
        for (int j = 0; j < static_cast<int>(b.size()); ++j) {
          const double z = cast(m, b, j), zs = cast(s.Get(i), b, j);
          log_l += BeamLogLikelihood(bp, z, z >= z_max, zs, zs >= z_max, z_max);
        }
        joint[i] = std::exp(bp.log_likelihood_scale * log_l) * w[i];
      }
      expected_h += c.weight / w_sources * Entropy(joint);
    }
    gains.push_back(prior - expected_h);
  }
  return gains;
}

// The test room and the beam model (one thread, default parameters) that most tests evaluate the gains with.
class ExpectedInformationGainTest : public ::testing::Test {
 protected:
  static BeamModelParams OneThread() {
    BeamModelParams bp;
    bp.threads = 1;
    return bp;
  }
  InformationGainResult Gains(const ParticleSet& s, const std::vector<double>& w,
                              const std::vector<ParticleCluster>& clusters, const InformationGainParams& gp) const {
    return ExpectedInformationGains(s, w, clusters, *map, model, PioneerLaser(), Tilts(), gp);
  }
  // The gains in `mode` with the default params, and with `change` applied to them.
  std::pair<InformationGainResult, InformationGainResult> DefaultAndChanged(
      const ParticleSet& s, const std::vector<double>& w, const std::vector<ParticleCluster>& clusters,
      InformationGainParams::Mode mode, const std::function<void(InformationGainParams&)>& change) const {
    InformationGainParams gp;
    gp.mode = mode;
    InformationGainParams changed = gp;
    change(changed);
    return {Gains(s, w, clusters, gp), Gains(s, w, clusters, changed)};
  }
  std::shared_ptr<testing::BoxWorldMap> map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  BeamModelParams bp = OneThread();
  BeamModel model{map, bp};
};

TEST_F(ExpectedInformationGainTest, ExactModeMatchesBruteForceOnATinyMap) {
  BeamModelParams wide = OneThread();
  wide.sigma_m = 0.5;
  const BeamModel wide_model(map, wide);
  // Three groups: two close particles (one cluster), one near them, two far away with other headings.
  const ParticleSet s = MakeSet({{6.0, 7.0, 0, 0, 0, 0.0, 0}, {6.2, 7.1, 0, 0, 0, 0.05, 0}, {7.5, 7.0, 0, 0, 0, 0.0, 0},
                                 {11.0, 4.0, 0, 0, 0, 1.5, 0}, {11.1, 4.2, 0, 0, 0, 1.6, 0}, {2.0, 11.0, 0, 0, 0, -2.0, 0}});
  const std::vector<double> w = {0.25, 0.15, 0.2, 0.1, 0.2, 0.1};
  const auto clusters = ClusterParticles(s, w, ClusteringParams{});
  ASSERT_EQ(clusters.size(), 4u);
  InformationGainParams gp;
  gp.mode = InformationGainParams::Mode::kExact;
  gp.beams_per_action = 7;
  const LaserGeometry laser = PioneerLaser();
  const auto result = ExpectedInformationGains(s, w, clusters, *map, wide_model, laser, Tilts(), gp);
  const auto brute = BruteForceGains(s, w, clusters, *map, wide, laser, gp.beams_per_action);
  ASSERT_EQ(result.actions.size(), brute.size());
  double prior = 0.0;
  for (double v : w) prior -= v * std::log(v);
  EXPECT_NEAR(result.entropy_nats, prior, 1e-12);
  constexpr double kTolerance = 1e-5;  // float ranges against double casts
  for (std::size_t a = 0; a < brute.size(); ++a) {
    EXPECT_NEAR(result.actions[a].expected_gain_nats, brute[a], kTolerance) << "tilt " << Tilts()[a] / kDeg;
    EXPECT_NEAR(result.actions[a].expected_entropy_nats + result.actions[a].expected_gain_nats, prior, 1e-12);
  }
  // The actions differ (the test is not trivially passed by equal gains).
  EXPECT_GT(std::abs(brute.front() - brute.back()), 1e-3);
}

TEST_F(ExpectedInformationGainTest, FastModeEqualsExactWhenEveryParticleIsItsOwnCluster) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> x(2, 18), y(2, 12), yaw(-3, 3);
  std::vector<Particle> ps;
  for (int i = 0; i < 40; ++i) ps.push_back({x(rng), y(rng), 0, 0, 0, yaw(rng), 0});
  const ParticleSet s = MakeSet(ps);
  std::vector<double> w(40);
  double sum = 0;
  for (int i = 0; i < 40; ++i) sum += (w[i] = 1.0 + i % 7);
  for (double& v : w) v /= sum;
  const auto clusters = ClusterParticles(s, w, ClusteringParams{0.02, 0.01});
  ASSERT_EQ(clusters.size(), 40u);
  InformationGainParams fast, exact;
  fast.max_source_clusters = exact.max_source_clusters = 40;
  exact.mode = InformationGainParams::Mode::kExact;
  const auto a = Gains(s, w, clusters, fast);
  const auto b = Gains(s, w, clusters, exact);
  EXPECT_NEAR(a.entropy_nats, b.entropy_nats, 1e-12);
  EXPECT_DOUBLE_EQ(a.covered_weight, 1.0);
  for (std::size_t i = 0; i < a.actions.size(); ++i)
    EXPECT_NEAR(a.actions[i].expected_gain_nats, b.actions[i].expected_gain_nats, 1e-9);
}

// A tracking cloud in the test room: 300 particles, 0.3 m and 5 deg, uneven weights.
ParticleSet TrackingCloud(std::vector<double>& w, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 0.3), nyaw(0.0, 5 * kDeg);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  std::vector<Particle> ps;
  w.clear();
  double sum = 0.0;
  for (int i = 0; i < 300; ++i) {
    ps.push_back({8.0 + n(rng), 6.0 + n(rng), 0, 0, 0, 0.4 + nyaw(rng), 0});
    sum += (w.emplace_back(u(rng)));
  }
  for (double& v : w) v /= sum;
  return MakeSet(ps);
}

double MaxAbsGainError(const InformationGainResult& a, const InformationGainResult& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.actions.size(); ++i)
    e = std::max(e, std::abs(a.actions[i].expected_gain_nats - b.actions[i].expected_gain_nats));
  return e;
}

TEST_F(ExpectedInformationGainTest, FastModeRefiningEveryGroupIsExact) {
  std::vector<double> w;
  const ParticleSet s = TrackingCloud(w, 11);
  const auto clusters = ClusterParticles(s, w, ClusteringParams{0.5, 0.25});
  ASSERT_GT(clusters.size(), 2u);
  InformationGainParams fast, exact;
  fast.particle_casts = 16;
  fast.refine_mass = 0.0;
  fast.refine_max_particles = 1000;
  exact.mode = InformationGainParams::Mode::kExact;
  const auto a = Gains(s, w, clusters, fast);
  const auto b = Gains(s, w, clusters, exact);
  EXPECT_GT(a.refined_particles, 250);
  EXPECT_NEAR(a.entropy_nats, b.entropy_nats, 1e-9);
  EXPECT_LT(MaxAbsGainError(a, b), 1e-6);
}

TEST_F(ExpectedInformationGainTest, RefinementBringsTheFastModeCloseToExact) {
  // The sharp tracking model (sigma 0.2 m, 30 beams): sharing one likelihood among a group's particles flattens
  // the posterior; refining the groups that carry the posterior mass removes most of that error.
  for (uint64_t seed : {21, 22, 23}) {
    std::vector<double> w;
    const ParticleSet s = TrackingCloud(w, seed);
    const auto clusters = ClusterParticles(s, w, ClusteringParams{});
    InformationGainParams shared, refined, exact;
    shared.particle_casts = refined.particle_casts = 48;
    shared.refine_max_particles = 0;
    refined.refine_max_particles = 120;
    exact.mode = InformationGainParams::Mode::kExact;
    const auto rs = Gains(s, w, clusters, shared);
    const auto rr = Gains(s, w, clusters, refined);
    const auto re = Gains(s, w, clusters, exact);
    EXPECT_EQ(rs.refined_particles, 0);
    EXPECT_GT(rr.refined_particles, 0);
    EXPECT_LE(rr.refined_particles, 120);
    const double e_shared = MaxAbsGainError(rs, re), e_refined = MaxAbsGainError(rr, re);
    SCOPED_TRACE("seed " + std::to_string(seed) + ": shared " + std::to_string(e_shared) + ", refined " +
                 std::to_string(e_refined) + " nats");
    EXPECT_GT(e_shared, 0.1);  // the flattening is real here
    EXPECT_LT(e_refined, 0.5 * e_shared);
  }
}

// The sources are scored in parallel (one per thread at a time): every gain is the same to the bit on one, two
// and three threads, in both modes.
TEST_F(ExpectedInformationGainTest, GainsAreBitIdenticalForEveryThreadCount) {
  std::vector<double> w;
  const ParticleSet s = TrackingCloud(w, 31);
  const auto clusters = ClusterParticles(s, w, ClusteringParams{});
  ASSERT_GT(clusters.size(), 1u);
  const int default_threads = omp_get_max_threads();
  for (auto mode : {InformationGainParams::Mode::kFast, InformationGainParams::Mode::kExact}) {
    InformationGainParams gp;
    gp.mode = mode;
    std::vector<std::vector<double>> gains;
    for (int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
      const auto r = Gains(s, w, clusters, gp);
      gains.emplace_back();
      for (const ActionGain& a : r.actions) gains.back().push_back(a.expected_gain_nats);
    }
    EXPECT_EQ(gains[0], gains[1]);
    EXPECT_EQ(gains[0], gains[2]);
  }
  omp_set_num_threads(default_threads);
}

// A resampled cloud is mostly copies. Each distinct casting pose is cast and scored once and its rows shared:
// every gain the same double as casting every pose, in both modes, with fewer poses cast.
TEST_F(ExpectedInformationGainTest, CopiesAreCastOnceWithBitIdenticalGains) {
  std::vector<double> w_parents;
  const ParticleSet parents = TrackingCloud(w_parents, 41);
  ParticleSet s;
  s.Resize(600);
  for (std::size_t i = 0; i < s.size(); ++i) s.Set(i, parents.Get(i % 40));  // 40 distinct, 15 copies each
  const std::vector<double> w(s.size(), 1.0 / static_cast<double>(s.size()));
  const auto clusters = ClusterParticles(s, w, ClusteringParams{0.5, 0.25});
  ASSERT_GT(clusters.size(), 1u);
  for (auto mode : {InformationGainParams::Mode::kFast, InformationGainParams::Mode::kExact}) {
    const auto [a, b] = DefaultAndChanged(s, w, clusters, mode, [](auto& gp) { gp.cast_distinct_poses_once = false; });
    EXPECT_EQ(a.entropy_nats, b.entropy_nats);
    ASSERT_EQ(a.actions.size(), b.actions.size());
    for (std::size_t i = 0; i < a.actions.size(); ++i)
      EXPECT_EQ(a.actions[i].expected_gain_nats, b.actions[i].expected_gain_nats) << "action " << i;
    EXPECT_EQ(a.casting_poses, b.casting_poses);
    EXPECT_EQ(b.distinct_casting_poses, b.casting_poses);
    EXPECT_LT(a.distinct_casting_poses, b.distinct_casting_poses);
    EXPECT_LT(a.rays, b.rays);
    if (mode == InformationGainParams::Mode::kExact) {
      EXPECT_EQ(a.distinct_casting_poses, 40);
    }
  }
}

// The beam model's ScoreBeamGroups (one log per action, linear-space products) against the per-beam logs summed
// (the scoring before it): every gain within kRelativeTolerance, the same refined groups and the same choice,
// in both modes, on three tracking clouds.
TEST_F(ExpectedInformationGainTest, FusedActionScoringKeepsTheGainsAndTheChoice) {
  constexpr double kRelativeTolerance = 1e-9;
  for (uint64_t seed : {51, 52, 53}) {
    std::vector<double> w;
    const ParticleSet s = TrackingCloud(w, seed);
    const auto clusters = ClusterParticles(s, w, ClusteringParams{});
    for (auto mode : {InformationGainParams::Mode::kFast, InformationGainParams::Mode::kExact}) {
      const auto [a, b] = DefaultAndChanged(s, w, clusters, mode, [](auto& gp) { gp.fused_action_scoring = false; });
      SCOPED_TRACE("seed " + std::to_string(seed) + (mode == InformationGainParams::Mode::kFast ? " fast" : " exact"));
      EXPECT_EQ(a.entropy_nats, b.entropy_nats);
      EXPECT_EQ(a.refined_particles, b.refined_particles);
      ASSERT_EQ(a.actions.size(), b.actions.size());
      for (std::size_t i = 0; i < a.actions.size(); ++i)
        EXPECT_NEAR(a.actions[i].expected_gain_nats, b.actions[i].expected_gain_nats,
                    kRelativeTolerance * std::abs(b.actions[i].expected_gain_nats))
            << "action " << i;
      EXPECT_EQ(ArgMaxGain(a.actions), ArgMaxGain(b.actions));
      EXPECT_GT(b.actions[ArgMaxGain(b.actions)].expected_gain_nats, 0.1);  // not a trivially equal zero
    }
  }
}

TEST_F(ExpectedInformationGainTest, GainIsZeroWhenAllParticlesCoincide) {
  const ParticleSet s = MakeSet(std::vector<Particle>(200, Particle{6.0, 7.0, 0, 0, 0, 0.3, 0}));
  const std::vector<double> w(200, 1.0 / 200);
  const auto clusters = ClusterParticles(s, w, ClusteringParams{});
  for (auto mode : {InformationGainParams::Mode::kFast, InformationGainParams::Mode::kExact}) {
    InformationGainParams gp;
    gp.mode = mode;
    const auto r = Gains(s, w, clusters, gp);
    EXPECT_NEAR(r.entropy_nats, std::log(200.0), 1e-12);
    for (const ActionGain& g : r.actions) EXPECT_NEAR(g.expected_gain_nats, 0.0, 1e-9);
  }
}

// Particles that differ only in their (IMU-noise) roll and pitch: a downward fan's floor returns tell them apart,
// so the gain of looking down is positive and larger than looking up; on the shared attitude every particle is
// the same pose and every gain is zero. This is the bias the active policy's `attitude: shared` removes.
TEST_F(ExpectedInformationGainTest, SharedAttitudeRemovesTheGainOfTellingAttitudeNoiseApart) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.005);  // TerrainFollowParams::attitude_sigma_rad
  std::vector<Particle> ps;
  for (int i = 0; i < 200; ++i) ps.push_back(Particle{6.0, 7.0, 0, noise(rng), noise(rng), 0.3, 0});
  const ParticleSet s = MakeSet(ps);
  const std::vector<double> w(200, 1.0 / 200);
  const auto clusters = ClusterParticles(s, w, ClusteringParams{});
  InformationGainParams gp;
  gp.mode = InformationGainParams::Mode::kExact;
  const std::vector<double> tilts = {-20 * kDeg, 10 * kDeg};
  const auto noisy = ExpectedInformationGains(s, w, clusters, *map, model, PioneerLaser(), tilts, gp);
  EXPECT_GT(noisy.actions[1].expected_gain_nats, 0.5);
  EXPECT_GT(noisy.actions[1].expected_gain_nats, noisy.actions[0].expected_gain_nats + 0.5);

  const ParticleSet shared = WithSharedAttitude(s, w);
  double mean_roll = 0.0, mean_pitch = 0.0;
  for (const Particle& p : ps) mean_roll += p.roll_rad / ps.size(), mean_pitch += p.pitch_rad / ps.size();
  for (std::size_t i = 0; i < shared.size(); ++i) {
    EXPECT_NEAR(shared.roll_rad[i], mean_roll, 1e-7);  // circular against arithmetic mean
    EXPECT_NEAR(shared.pitch_rad[i], mean_pitch, 1e-7);
    EXPECT_EQ(shared.x_m[i], s.x_m[i]);
    EXPECT_EQ(shared.yaw_rad[i], s.yaw_rad[i]);
  }
  const auto r = ExpectedInformationGains(shared, w, clusters, *map, model, PioneerLaser(), tilts, gp);
  for (const ActionGain& g : r.actions) EXPECT_NEAR(g.expected_gain_nats, 0.0, 1e-9);
  EXPECT_THROW(WithSharedAttitude(s, std::vector<double>(3, 1.0 / 3)), std::invalid_argument);
}

TEST_F(ExpectedInformationGainTest, LogSpaceKeepsGainsFiniteForManyParticlesAndBeams) {
  // 100,000 spread particles, 181 beams per action, the sharp tracking model: the likelihoods are e^-thousands.
  BeamModelParams sharp;
  sharp.sigma_m = 0.05;
  const BeamModel sharp_model(map, sharp);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> x(1, 19), y(1, 13), yaw(-3, 3);
  const int n = 100000;
  ParticleSet s;
  s.Resize(n);
  for (int i = 0; i < n; ++i) s.Set(i, Particle{x(rng), y(rng), 0, 0, 0, yaw(rng), 0});
  const std::vector<double> w(n, 1.0 / n);
  const auto clusters = ClusterParticles(s, w, ClusteringParams{});
  InformationGainParams gp;
  gp.beams_per_action = 181;
  const std::vector<double> tilts = {0.0};
  const auto r = ExpectedInformationGains(s, w, clusters, *map, sharp_model, PioneerLaser(), tilts, gp);
  ASSERT_EQ(r.actions.size(), 1u);
  EXPECT_TRUE(std::isfinite(r.actions[0].expected_gain_nats));
  EXPECT_GT(r.actions[0].expected_gain_nats, 1.0);  // a scan in a room says a lot
  EXPECT_LE(r.actions[0].expected_gain_nats, r.entropy_nats + 1e-9);
}

TEST_F(ExpectedInformationGainTest, PositiveTiltTurnsTheBeamPlaneDown) {
  const LaserGeometry g = PioneerLaser();
  const BeamSet down = ActionBeams(g, 10 * kDeg, 3), up = ActionBeams(g, -10 * kDeg, 3);
  EXPECT_LT(down.direction_base[1].z(), -0.1);  // the middle beam looks forward and down
  EXPECT_GT(up.direction_base[1].z(), 0.1);
  EXPECT_NEAR(down.direction_base[1].x(), std::cos(10 * kDeg), 1e-12);
  EXPECT_NEAR(down.origin_base_m[1].z(), 0.43 + 0.06 * std::cos(10 * kDeg), 1e-12);
}

TEST_F(ExpectedInformationGainTest, RejectsBadParams) {
  InformationGainParams gp;
  gp.beams_per_action = 0;
  EXPECT_THROW(gp.ValidateOrThrow(), InputError);
  gp = InformationGainParams{};
  gp.max_clusters = 2;
  EXPECT_THROW(gp.ValidateOrThrow(), InputError);
  gp = InformationGainParams{};
  gp.refine_mass = 1.5;
  EXPECT_THROW(gp.ValidateOrThrow(), InputError);
  gp = InformationGainParams{};
  gp.refine_max_particles = -1;
  EXPECT_THROW(gp.ValidateOrThrow(), InputError);
  LaserGeometry g;
  g.fov_rad = 0;
  EXPECT_THROW(g.ValidateOrThrow(), InputError);
}

}  // namespace
}  // namespace simloc
