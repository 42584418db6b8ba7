// Clustering: the heavier group wins even when it holds fewer particles, the cluster diameter bound holds,
// and angles average on the circle.
#include "localizer/filter/clustering.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <tuple>

#include "localizer/common/input_error.h"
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

// Every particle in exactly one cluster and no two particles of a cluster farther apart than max_diameter_m
// (3-D distance), for several diameters and candidate spacings, on uniform, clumped and multi-level sets with
// uneven weights.
void ExpectPartitionWithinDiameter(const ParticleSet& s, const std::vector<double>& w, const ClusteringParams& params) {
  const auto clusters = ClusterParticles(s, w, params);
  std::vector<int> seen(s.size(), 0);
  double weight_sum = 0.0;
  for (const auto& c : clusters) {
    weight_sum += c.weight;
    for (uint32_t a : c.indices) {
      ++seen[a];
      for (uint32_t b : c.indices) {
        const double d = std::sqrt(std::pow(s.x_m[a] - s.x_m[b], 2) + std::pow(s.y_m[a] - s.y_m[b], 2) +
                                   std::pow(s.z_m[a] - s.z_m[b], 2));
        ASSERT_LE(d, params.max_diameter_m) << "cluster of " << c.indices.size() << " particles";
      }
    }
  }
  for (std::size_t i = 0; i < s.size(); ++i) ASSERT_EQ(seen[i], 1) << "particle " << i;
  EXPECT_NEAR(weight_sum, 1.0, 1e-9);
  for (std::size_t c = 1; c < clusters.size(); ++c) EXPECT_GE(clusters[c - 1].weight, clusters[c].weight);
}

TEST(ClusteringTest, ClustersRespectTheDiameterBound) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 5.0);
  std::normal_distribution<double> n(0.0, 0.4);
  std::uniform_int_distribution<int> level(0, 2);
  for (int set = 0; set < 3; ++set) {
    ParticleSet s;
    std::vector<double> w;
    double w_sum = 0.0;
    for (int i = 0; i < 2000; ++i) {
      s.Resize(s.size() + 1);
      if (set == 0) s.Set(s.size() - 1, Particle{u(rng), u(rng), 0, 0, 0, 0, 0});                       // uniform
      if (set == 1) s.Set(s.size() - 1, Particle{2 + n(rng), 3 + n(rng), 0.2 * n(rng), 0, 0, 0, 0});  // a clump
      if (set == 2) s.Set(s.size() - 1, Particle{u(rng), 0.3 * u(rng), 0.8 * level(rng) + 0.1 * n(rng), 0, 0, 0, 0});
      w.push_back(0.5 + u(rng));
      w_sum += w.back();
    }
    for (double& x : w) x /= w_sum;
    for (const ClusteringParams& params :
         {ClusteringParams{}, ClusteringParams{1.0, 0.25}, ClusteringParams{1.0, 1.0 / std::sqrt(3.0)},
          ClusteringParams{0.3, 0.15}, ClusteringParams{2.0, 0.7},
          // the grid partition of sparse sets (forced: one cell allowed for the greedy balls)
          ClusteringParams{1.0, 0.5, 1}, ClusteringParams{0.3, 0.15, 1}}) {
      SCOPED_TRACE("set " + std::to_string(set) + " diameter " + std::to_string(params.max_diameter_m) + " cell " +
                   std::to_string(params.cell_m));
      ExpectPartitionWithinDiameter(s, w, params);
    }
  }
}

TEST(ClusteringTest, ACompactCloudIsOneCluster) {
  // A tracking cloud of sigma 0.1 m fits in one 1 m ball wherever it sits against the candidate grid.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 0.1);
  for (double offset : {0.0, 0.13, 0.25, 0.37}) {
    ParticleSet s;
    std::vector<double> w(1000, 1.0 / 1000);
    for (int i = 0; i < 1000; ++i) {
      s.Resize(s.size() + 1);
      s.Set(s.size() - 1, Particle{offset + n(rng), offset + n(rng), 0.01 * n(rng), 0, 0, 0, 0});
    }
    const auto clusters = ClusterParticles(s, w, ClusteringParams{});
    EXPECT_GT(clusters.front().weight, 0.98) << "offset " << offset;
  }
}

TEST(ClusteringTest, SparseSetsTakeTheGridPartition) {
  // 20,000 particles spread over 200 x 200 m occupy ~20,000 cells: above max_qt_cells, so the grid partition,
  // whose clusters are the occupied cubes of side 1 / sqrt(3) m. The same set with the cap lifted takes the balls,
  // which gather up to a 1 m ball's worth: at most as many clusters.
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0.0, 200.0);
  ParticleSet s;
  s.Resize(20000);
  for (int i = 0; i < 20000; ++i) s.Set(i, Particle{u(rng), u(rng), 0, 0, 0, 0, 0});
  const std::vector<double> w(20000, 1.0 / 20000);
  ClusteringParams grid;
  grid.max_qt_cells = 1000;
  const auto g = ClusterParticles(s, w, grid);
  std::set<std::tuple<int64_t, int64_t>> cubes;
  const double side = 1.0 / std::sqrt(3.0) * (1.0 - 1e-9);
  for (int i = 0; i < 20000; ++i)
    cubes.insert({static_cast<int64_t>(std::floor(s.x_m[i] / side)), static_cast<int64_t>(std::floor(s.y_m[i] / side))});
  EXPECT_EQ(g.size(), cubes.size());
  ClusteringParams balls;
  balls.max_qt_cells = 1 << 30;
  EXPECT_LE(ClusterParticles(s, w, balls).size(), g.size());
  ExpectPartitionWithinDiameter(s, w, grid);
}

TEST(ClusteringTest, RejectsACellTooCoarseForTheDiameter) {
  EXPECT_THROW((ClusteringParams{1.0, 0.6}.ValidateOrThrow()), InputError);
  EXPECT_THROW((ClusteringParams{1.0, 0.5, 0}.ValidateOrThrow()), InputError);
  EXPECT_THROW((ClusteringParams{0.0, 0.1}.ValidateOrThrow()), InputError);
  EXPECT_NO_THROW((ClusteringParams{1.0, 0.5}.ValidateOrThrow()));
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


// A sparse set (more occupied cells than max_qt_cells) is partitioned by the grid. The fast path (flat key
// table, CSR members, clusters finished in parallel) gives exactly the clusters of the plain algorithm written
// out here, on one thread and on several; the estimate takes the heaviest of them.
TEST(ClusteringTest, GridPartitionOfASparseSetMatchesThePlainAlgorithm) {
  const std::size_t n = 60000;
  ParticleSet s;
  s.Resize(n);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> ux(-60.0, 60.0), uy(-40.0, 40.0), uyaw(-3.1, 3.1);
  std::vector<double> w(n);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    s.Set(i, Particle{ux(rng), uy(rng), (i % 5 == 0) ? 3.0 : 0.0, 0, 0, uyaw(rng), 0});
    w[i] = std::exp(-0.001 * (s.x_m[i] - 10) * (s.x_m[i] - 10) - 0.002 * s.y_m[i] * s.y_m[i]);
    total += w[i];
  }
  for (double& v : w) v /= total;
  const ClusteringParams params;
  // The plain algorithm: clusters in the order of first occupation, then a stable sort by weight.
  const double side_m = params.max_diameter_m / std::sqrt(3.0) * (1.0 - 1e-9);
  auto bin = [&](double v) { return static_cast<int64_t>(std::floor(v / side_m)); };
  std::map<std::tuple<int64_t, int64_t, int64_t>, std::size_t> id_of;
  std::vector<ParticleCluster> plain;
  for (std::size_t i = 0; i < n; ++i) {
    auto [it, fresh] = id_of.try_emplace({bin(s.x_m[i]), bin(s.y_m[i]), bin(s.z_m[i])}, plain.size());
    if (fresh) plain.emplace_back();
    plain[it->second].indices.push_back(static_cast<uint32_t>(i));
  }
  for (ParticleCluster& c : plain) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double ys = 0.0, yc = 0.0;
    for (uint32_t i : c.indices) {
      sum += w[i] * Eigen::Vector3d(s.x_m[i], s.y_m[i], s.z_m[i]);
      c.weight += w[i];
      ys += w[i] * std::sin(s.yaw_rad[i]);
      yc += w[i] * std::cos(s.yaw_rad[i]);
    }
    c.centroid_m = sum / c.weight;
    c.mean_yaw_rad = std::atan2(ys, yc);
  }
  std::stable_sort(plain.begin(), plain.end(),
                   [](const ParticleCluster& a, const ParticleCluster& b) { return a.weight > b.weight; });
  ASSERT_GT(plain.size(), static_cast<std::size_t>(params.max_qt_cells));
  const int default_threads = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const auto clusters = ClusterParticles(s, w, params);
    ASSERT_EQ(clusters.size(), plain.size()) << threads << " threads";
    for (std::size_t c = 0; c < plain.size(); ++c) {
      ASSERT_EQ(clusters[c].indices, plain[c].indices) << "cluster " << c;
      ASSERT_EQ(clusters[c].weight, plain[c].weight) << "cluster " << c;
      ASSERT_TRUE(clusters[c].centroid_m == plain[c].centroid_m) << "cluster " << c;
      ASSERT_EQ(clusters[c].mean_yaw_rad, plain[c].mean_yaw_rad) << "cluster " << c;
    }
    const PoseEstimate e = EstimateFromBestCluster(s, w, params, 1.0);
    const PoseMoments m = ComputePoseMoments(s, w, plain.front().indices);
    EXPECT_EQ(e.T_world_base.translation().x(), m.mean[0]);
    EXPECT_EQ(e.T_world_base.translation().y(), m.mean[1]);
    EXPECT_TRUE(e.covariance == m.covariance);
  }
  omp_set_num_threads(default_threads);
}

}  // namespace
}  // namespace simloc
