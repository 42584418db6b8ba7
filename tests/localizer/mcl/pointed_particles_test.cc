// Pointed particles: the 6:3:1 shares around the three poses, all inside 1.5 m, headings from the poses.
#include "localizer/mcl/pointed_particles.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localizer/common/input_error.h"

namespace simloc {
namespace {

TEST(PointedParticlesTest, SharesSixThreeOneInsideTheRadius) {
  const std::vector<PlanarPose> poses = {{1, 1, 0, 0.0}, {10, 1, 0, 1.5}, {5, 8, 0, -2.0}};
  std::mt19937_64 rng(3);
  const PointedParticleParams params;
  const int n = 1000;
  const std::vector<Particle> p = SamplePointedParticles(poses, n, -std::log(1000.0), params, rng);
  ASSERT_EQ(static_cast<int>(p.size()), n);
  std::vector<int> near(3, 0);
  for (const Particle& q : p) {
    int hits = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::hypot(q.x_m - poses[k].x_m, q.y_m - poses[k].y_m);
      if (d <= params.radius_m) {
        ++near[k];
        ++hits;
        EXPECT_LT(std::abs(std::remainder(q.yaw_rad - poses[k].yaw_rad, 2 * M_PI)), 5 * params.sigma_yaw_rad);
      }
    }
    EXPECT_EQ(hits, 1);  // inside exactly one disc (they are far apart)
    EXPECT_DOUBLE_EQ(q.log_weight, -std::log(1000.0));
  }
  EXPECT_EQ(near[0], 600);
  EXPECT_EQ(near[1], 300);
  EXPECT_EQ(near[2], 100);
}

TEST(PointedParticlesTest, FewerPosesShareTheirOwnProportion) {
  std::mt19937_64 rng(1);
  const std::vector<Particle> p = SamplePointedParticles({{0, 0, 0, 0}, {20, 0, 0, 0}}, 90, 0.0, PointedParticleParams{}, rng);
  int first = 0;
  for (const Particle& q : p) first += q.x_m < 10;
  EXPECT_EQ(first, 60);
  EXPECT_EQ(static_cast<int>(p.size()) - first, 30);
}

TEST(PointedParticlesTest, GaussianIsCutAtTheRadius) {
  PointedParticleParams params;
  params.sigma_xy_m = 5.0;  // most of the Gaussian lies outside
  std::mt19937_64 rng(2);
  for (const Particle& q : SamplePointedParticles({{0, 0, 0, 0}}, 500, 0.0, params, rng))
    EXPECT_LE(std::hypot(q.x_m, q.y_m), params.radius_m);
}

TEST(PointedParticlesTest, BadParams) {
  PointedParticleParams params;
  params.shares = {6, 0, 1};
  EXPECT_THROW(params.ValidateOrThrow(), InputError);
  params = PointedParticleParams{};
  params.radius_m = 0;
  EXPECT_THROW(params.ValidateOrThrow(), InputError);
}

}  // namespace
}  // namespace simloc
