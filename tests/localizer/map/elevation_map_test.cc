// ElevationMap: ray casting is exact under the column model (checked against an independent brute-force
// ray/box intersection over every cell), the pyramid walk equals the plain walk, and batches equal single casts.
#include "localizer/map/elevation_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "localizer/common/input_error.h"
#include "tests/localizer/test_support/map_test_util.h"

namespace simloc {
namespace {

constexpr double kTolerance = 1e-9;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Rolling terrain with random blocks and unknown holes.
ElevationMap RandomMap(int cols, int rows, double cell_m, uint32_t seed, int levels = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  MapGrid grid{cell_m, -1.3, 2.1, cols, rows};
  std::vector<float> h(grid.NumCells());
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      float z = 0.5f * std::sin(0.05f * i) + 0.3f * std::cos(0.07f * j);
      const float r = u(rng);
      if (r < 0.05f) z += 3.0f * u(rng);  // posts and walls
      if (r > 0.97f) z = kNaN;            // unknown
      h[grid.Index(i, j)] = z;
    }
  ElevationMapParams params;
  params.pyramid_levels = levels;
  return ElevationMap(grid, std::move(h), params);
}

// Independent reference: first entry into any column box [x0,x1] x [y0,y1] x (-inf, h] at or after t_free, the
// first parameter at which the ray is in free space (above the top of the cell it is in, in an unknown cell or
// outside the grid): a ray starting under an overhang passes under the columns it stays below until then.
std::optional<double> BruteForce(const ElevationMap& map, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                 double max_range) {
  const MapGrid& g = map.grid();
  double t_free = std::numeric_limits<double>::infinity();
  if (!g.CellOf(o.x(), o.y())) t_free = 0.0;
  for (int j = 0; j < g.rows && t_free > 0.0; ++j)
    for (int i = 0; i < g.cols; ++i) {
      // The ray's parameter interval over the cell's footprint.
      const double lo[3] = {g.origin_x_m + i * g.cell_m, g.origin_y_m + j * g.cell_m, -1e30};
      const double hi[3] = {lo[0] + g.cell_m, lo[1] + g.cell_m, 1e30};
      double ta = 0.0, tb = std::numeric_limits<double>::infinity();
      bool crosses = true;
      for (int a = 0; a < 2 && crosses; ++a) {
        if (d[a] == 0.0) {
          crosses = o[a] >= lo[a] && o[a] < hi[a];
          continue;
        }
        double t0 = (lo[a] - o[a]) / d[a], t1 = (hi[a] - o[a]) / d[a];
        if (t0 > t1) std::swap(t0, t1);
        ta = std::max(ta, t0);
        tb = std::min(tb, t1);
      }
      if (!crosses || ta > tb) continue;
      const double h = map.HeightAt(i, j);
      double t = std::numeric_limits<double>::infinity();
      if (std::isnan(h) || o.z() + d.z() * ta >= h) t = ta;
      else if (d.z() > 0 && o.z() + d.z() * tb >= h) t = (h - o.z()) / d.z();
      t_free = std::min(t_free, t);
    }
  // Leaving the grid box is free space too.
  double t_exit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0.0) continue;
    const double bound = d[a] > 0 ? (a == 0 ? g.max_x_m() : g.max_y_m()) : (a == 0 ? g.origin_x_m : g.origin_y_m);
    t_exit = std::min(t_exit, (bound - o[a]) / d[a]);
  }
  t_free = std::min(t_free, t_exit);
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.cols; ++i) {
      const double h = map.HeightAt(i, j);
      if (std::isnan(h)) continue;
      const double lo[3] = {g.origin_x_m + i * g.cell_m, g.origin_y_m + j * g.cell_m, -1e30};
      const double hi[3] = {lo[0] + g.cell_m, lo[1] + g.cell_m, h};
      if (o.x() >= lo[0] && o.x() < hi[0] && o.y() >= lo[1] && o.y() < hi[1] && o.z() < h) continue;
      if (const auto t = map_test::RayBoxEntry(o, d, lo, hi, max_range); t && *t >= t_free - 1e-12)
        best = std::min(best, *t);
    }
  if (best == std::numeric_limits<double>::infinity()) return std::nullopt;
  return best;
}

using map_test::RandomDirection;

TEST(ElevationMapTest, CastMatchesBruteForceColumnModel) {
  const ElevationMap map = RandomMap(48, 40, 0.25, 7);
  std::mt19937 rng(1);
  const MapBounds b = map.Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m - 2, b.max_x_m + 2), uy(b.min_y_m - 2, b.max_y_m + 2),
      uz(-0.5, 4.0);
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector3d o(ux(rng), uy(rng), uz(rng));
    const Eigen::Vector3d d = RandomDirection(rng, 1.5);
    const auto expected = BruteForce(map, o, d, 15.0);
    const auto got = map.Cast(o, d, 15.0);
    ASSERT_EQ(expected.has_value(), got.has_value())
        << "ray " << k << " o " << o.transpose() << " d " << d.transpose() << " expected " << expected.value_or(-1);
    if (expected) {
      EXPECT_NEAR(*expected, *got, kTolerance) << "ray " << k;
      ++hits;
    }
  }
  EXPECT_GT(hits, 800);  // the comparison must exercise hits, not just misses (rays from below the terrain pass under it)
}

TEST(ElevationMapTest, AxisAlignedAndVerticalRaysMatchBruteForce) {
  const ElevationMap map = RandomMap(30, 30, 0.5, 3);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> ux(0, 12), uy(3, 15), uz(-0.5, 4.0);
  const Eigen::Vector3d dirs[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -1}, {0, 0, 1},
                                  Eigen::Vector3d(1, 0, -0.3).normalized(), Eigen::Vector3d(0, -1, -0.2).normalized()};
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d o(ux(rng), uy(rng), uz(rng));
    for (const auto& d : dirs) {
      const auto expected = BruteForce(map, o, d, 20.0);
      const auto got = map.Cast(o, d, 20.0);
      ASSERT_EQ(expected.has_value(), got.has_value());
      if (expected) {
        EXPECT_NEAR(*expected, *got, kTolerance);
      }
    }
  }
}

TEST(ElevationMapTest, PyramidWalkEqualsPlainWalkExactly) {
  const ElevationMap map = RandomMap(400, 300, 0.1, 11);
  ASSERT_EQ(map.params().pyramid_levels, 3);
  std::mt19937 rng(5);
  const MapBounds b = map.Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m, b.max_x_m), uy(b.min_y_m, b.max_y_m), uz(0.0, 5.0);
  int hits = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d o(ux(rng), uy(rng), uz(rng));
    const Eigen::Vector3d d = RandomDirection(rng, 0.8);
    const auto plain = map.CastPlain(o, d, 30.0);
    const auto fast = map.Cast(o, d, 30.0);
    ASSERT_EQ(plain.has_value(), fast.has_value()) << "ray " << k;
    if (plain) {
      ASSERT_EQ(*plain, *fast) << "ray " << k;
      ++hits;
    }
  }
  EXPECT_GT(hits, 5000);
}

TEST(ElevationMapTest, HorizontalRayHitsSideFaceAndDescendingRayHitsTop) {
  MapGrid grid{1.0, 0.0, 0.0, 10, 1};
  std::vector<float> h(10, 0.0f);
  h[6] = 2.0f;
  const ElevationMap map(grid, h);
  // From x = 0.5 at z = 1, the side face of cell 6 is at x = 6.
  const auto side = map.Cast({0.5, 0.5, 1.0}, {1, 0, 0}, 20);
  ASSERT_TRUE(side);
  EXPECT_NEAR(*side, 5.5, kTolerance);
  // Straight down onto the top of cell 6.
  const auto top = map.Cast({6.5, 0.5, 5.0}, {0, 0, -1}, 20);
  ASSERT_TRUE(top);
  EXPECT_NEAR(*top, 3.0, kTolerance);
  // Over everything: no hit; short range: no hit.
  EXPECT_FALSE(map.Cast({0.5, 0.5, 2.5}, {1, 0, 0}, 20));
  EXPECT_FALSE(map.Cast({0.5, 0.5, 1.0}, {1, 0, 0}, 5.0));
}

TEST(ElevationMapTest, RayStartingInsideAColumnHitsTheNextColumnItEnters) {
  MapGrid grid{1.0, 0.0, 0.0, 6, 1};
  std::vector<float> h = {5.0f, 0.0f, 0.0f, 5.0f, 0.0f, 0.0f};
  const ElevationMap map(grid, h);
  const auto r = map.Cast({0.5, 0.5, 1.0}, {1, 0, 0}, 20);
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, 2.5, kTolerance);
}

// Issue 11's bug: a sensor under a canopy 8 cells wide. Before, the ray "hit" the neighbouring canopy cell at
// 0.5 m; it must pass under the canopy and hit the wall beyond it, as the real beam does.
TEST(ElevationMapTest, RayFromUnderACanopyPassesUnderItAndHitsTheWallBeyond) {
  MapGrid grid{0.25, 0.0, 0.0, 40, 1};
  std::vector<float> h(40, 0.0f);
  for (int i = 0; i < 8; ++i) h[i] = 6.0f;      // canopy columns over x in [0, 2)
  for (int i = 30; i < 40; ++i) h[i] = 4.0f;    // a building from x = 7.5
  const ElevationMap map(grid, h);
  const auto level = map.Cast({0.6, 0.1, 0.5}, {1, 0, 0}, 30);
  ASSERT_TRUE(level);
  EXPECT_NEAR(*level, 7.5 - 0.6, kTolerance);
  EXPECT_EQ(map.CastPlain({0.6, 0.1, 0.5}, {1, 0, 0}, 30), level);
  // Rising out through the canopy's top (6 m at x = 1.5) it flies over the building: no hit.
  EXPECT_FALSE(map.Cast({0.6, 0.1, 0.5}, Eigen::Vector3d(0.15, 0, 1).normalized(), 30));
  // Once in free space, the canopy is solid again: a ray from x = 3 back towards it hits its side face at x = 2.
  const auto back = map.Cast({3.0, 0.1, 0.5}, {-1, 0, 0}, 30);
  ASSERT_TRUE(back);
  EXPECT_NEAR(*back, 1.0, kTolerance);
  // Leaving the cover and entering another overhang later: the second one is solid (no second cover).
  std::vector<float> h2 = h;
  for (int i = 12; i < 16; ++i) h2[i] = 6.0f;  // a second canopy over [3, 4)
  const ElevationMap map2(grid, h2);
  const auto second = map2.Cast({0.6, 0.1, 0.5}, {1, 0, 0}, 30);
  ASSERT_TRUE(second);
  EXPECT_NEAR(*second, 3.0 - 0.6, kTolerance);
}

TEST(ElevationMapTest, GroundHeightsIsTheCellHeightWhereKnown) {
  MapGrid grid{0.5, 0.0, 0.0, 2, 1};
  const ElevationMap map(grid, {1.25f, kNaN});
  EXPECT_EQ(map.GroundHeights(0.2, 0.2), std::vector<double>{1.25});
  EXPECT_TRUE(map.GroundHeights(0.7, 0.2).empty());
  EXPECT_TRUE(map.GroundHeights(-0.1, 0.2).empty());
  EXPECT_EQ(map.Kind(), "elevation");
}

TEST(ElevationMapTest, BatchEqualsSingleCastsForAnyThreadCount) {
  const ElevationMap map = RandomMap(200, 200, 0.1, 9);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-1, 19), uy(2, 22), uz(0.0, 3.0);
  std::vector<Ray> rays(5000);
  for (auto& ray : rays) {
    ray.origin_m = Eigen::Vector3f(ux(rng), uy(rng), uz(rng));
    ray.direction = RandomDirection(rng, 0.8).cast<float>();
  }
  // Every other ray carries its own, shorter limit; the batch must stop it there like a single cast would.
  std::uniform_real_distribution<float> ulimit(0.5f, 40.0f);
  for (std::size_t k = 0; k < rays.size(); k += 2) rays[k].max_range_m = ulimit(rng);
  std::vector<float> one(rays.size()), two(rays.size());
  map.CastBatch(rays, 30.0, one, 1);
  map.CastBatch(rays, 30.0, two, 2);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    ASSERT_EQ(one[k], two[k]);
    const double limit_m = std::min(30.0, static_cast<double>(rays[k].max_range_m));
    const auto single = map.Cast(rays[k].origin_m.cast<double>(), rays[k].direction.cast<double>(), limit_m);
    ASSERT_EQ(one[k], single ? static_cast<float>(*single) : -1.0f);
  }
}

TEST(ElevationMapTest, RejectsBadConstruction) {
  EXPECT_THROW(ElevationMap(MapGrid{0.0, 0, 0, 2, 2}, std::vector<float>(4, 0.f)), InputError);
  EXPECT_THROW(ElevationMap(MapGrid{0.1, 0, 0, 2, 2}, std::vector<float>(3, 0.f)), InputError);
  EXPECT_THROW(ElevationMap(MapGrid{0.1, 0, 0, 0, 2}, std::vector<float>{}), InputError);
}

}  // namespace
}  // namespace simloc
