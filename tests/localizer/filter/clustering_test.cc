// Clustering: the heavier group wins even when it holds fewer particles, the cluster diameter bound holds,
// and angles average on the circle.
#include "localizer/filter/clustering.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "localizer/common/pose.h"

namespace simloc {
namespace {

TEST(ClusteringTest, BestClusterIsTheHeaviestNotTheLargest) {
  ParticleSet s;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01(0.0, 0.1);
  std::vector<double> w;
  for (int i = 0; i < 300; ++i) {  // 300 light particles around (0, 0)
    s.Resize(s.size() + 1);
    s.Set(s.size() - 1, Particle{n01(rng), n01(rng), 0, 0, 0, 0.1, 0});
    w.push_back(0.3 / 300);
  }
  for (int i = 0; i < 100; ++i) {  // 100 heavy particles around (10, 5)
    s.Resize(s.size() + 1);
    s.Set(s.size() - 1, Particle{10 + n01(rng), 5 + n01(rng), 0, 0, 0, -0.2, 0});
    w.push_back(0.7 / 100);
  }
  const auto clusters = ClusterParticles(s, w, ClusteringParams{});
  ASSERT_GE(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].weight, 0.7, 0.02);
  EXPECT_NEAR(clusters[0].centroid_m.x(), 10.0, 0.05);
  const PoseEstimate e = EstimateFromBestCluster(s, w, ClusteringParams{}, 3.0);
  EXPECT_TRUE(e.valid);
  EXPECT_NEAR(e.T_world_base.translation().y(), 5.0, 0.05);
  EXPECT_NEAR(RpyFromRotation(e.T_world_base.linear()).yaw_rad, -0.2, 1e-6);
}

TEST(ClusteringTest, ClustersRespectTheDiameterBound) {
  ParticleSet s;
  std::vector<double> w;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 5.0);
  for (int i = 0; i < 2000; ++i) {
    s.Resize(s.size() + 1);
    s.Set(s.size() - 1, Particle{u(rng), u(rng), 0, 0, 0, 0, 0});
    w.push_back(1.0 / 2000);
  }
  const ClusteringParams params;
  const auto clusters = ClusterParticles(s, w, params);
  std::size_t total = 0;
  const double bound = params.max_diameter_m + std::sqrt(3.0) * params.cell_m;
  for (const auto& c : clusters) {
    total += c.indices.size();
    for (uint32_t a : c.indices)
      for (uint32_t b : c.indices) ASSERT_LE(std::hypot(s.x_m[a] - s.x_m[b], s.y_m[a] - s.y_m[b]), bound);
  }
  EXPECT_EQ(total, 2000u);  // every particle in exactly one cluster
}

TEST(ClusteringTest, YawMeanWrapsAroundPi) {
  ParticleSet s;
  s.Resize(2);
  s.yaw_rad = {std::numbers::pi - 0.1, -std::numbers::pi + 0.1};
  const std::vector<double> w = {0.5, 0.5};
  const std::vector<uint32_t> idx = {0, 1};
  const PoseMoments m = ComputePoseMoments(s, w, idx);
  EXPECT_NEAR(std::abs(m.mean[5]), std::numbers::pi, 1e-9);
  EXPECT_NEAR(m.covariance(5, 5), 0.01, 1e-9);
}

TEST(ClusteringTest, SeparatesLevels) {
  // Same x, y, one particle group on a deck 3 m above the other: two clusters.
  ParticleSet s;
  s.Resize(2);
  s.z_m = {0.0, 3.0};
  const auto clusters = ClusterParticles(s, std::vector<double>{0.4, 0.6}, ClusteringParams{});
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].centroid_m.z(), 3.0, 1e-12);
}

}  // namespace
}  // namespace simloc
