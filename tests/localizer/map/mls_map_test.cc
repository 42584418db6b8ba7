// MlsMap: exact casting against an independent brute-force ray/box intersection over every patch, pyramid walk
// equal to the plain walk, multi-level GroundHeights (bridge, canopy, low ceiling, wall), patch formation.
#include "localizer/map/mls_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "localizer/common/input_error.h"
#include "tests/localizer/test_support/map_test_util.h"

namespace simloc {
namespace {

constexpr double kTolerance = 1e-9;

// Ground with random overhangs (decks, canopies), thin horizontal surfaces and walls.
MlsMap RandomMap(int cols, int rows, double cell_m, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  MapGrid grid{cell_m, 0.7, -2.2, cols, rows};
  std::vector<std::vector<MlsPatch>> cells(grid.NumCells());
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      auto& cell = cells[grid.Index(i, j)];
      const float r = u(rng);
      if (r < 0.03f) continue;  // unknown
      const float ground = 0.4f * std::sin(0.04f * i) + 0.2f * std::cos(0.09f * j);
      if (r < 0.08f) {  // wall from the ground up
        cell.push_back({ground + 1.0f + 2.0f * u(rng), 1.0f + 2.0f * u(rng), 0.0f});
        continue;
      }
      cell.push_back({ground, 0.1f, 0.001f});
      if (r > 0.75f) cell.push_back({ground + 1.0f + 0.3f * u(rng), 0.0f, 0.0f});  // thin shelf
      if (r > 0.85f) cell.push_back({ground + 3.0f + 2.0f * u(rng), 0.3f + u(rng), 0.01f});  // deck or canopy
    }
  return MlsMap::FromCells(grid, MlsMapParams{}, cells);
}

std::optional<double> BruteForce(const MlsMap& map, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                 double max_range) {
  const MapGrid& g = map.grid();
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.cols; ++i)
      for (const MlsPatch& p : map.Patches(i, j)) {
        const double lo[3] = {g.origin_x_m + i * g.cell_m, g.origin_y_m + j * g.cell_m, double(p.z_m) - p.depth_m};
        const double hi[3] = {lo[0] + g.cell_m, lo[1] + g.cell_m, p.z_m};
        if (o.x() >= lo[0] && o.x() < hi[0] && o.y() >= lo[1] && o.y() < hi[1] && o.z() > lo[2] && o.z() < hi[2])
          continue;  // starting inside is not entering
        if (const auto t = map_test::RayBoxEntry(o, d, lo, hi, max_range)) best = std::min(best, *t);
      }
  if (best == std::numeric_limits<double>::infinity()) return std::nullopt;
  return best;
}

using map_test::RandomDirection;

TEST(MlsMapTest, CastMatchesBruteForceIntervalModel) {
  const MlsMap map = RandomMap(40, 36, 0.25, 4);
  std::mt19937 rng(8);
  const MapBounds b = map.Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m - 2, b.max_x_m + 2), uy(b.min_y_m - 2, b.max_y_m + 2),
      uz(-0.5, 6.0);
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector3d o(ux(rng), uy(rng), uz(rng));
    const Eigen::Vector3d d = RandomDirection(rng, 1.5);
    const auto expected = BruteForce(map, o, d, 15.0);
    const auto got = map.Cast(o, d, 15.0);
    ASSERT_EQ(expected.has_value(), got.has_value()) << "ray " << k;
    if (expected) {
      EXPECT_NEAR(*expected, *got, kTolerance) << "ray " << k;
      ++hits;
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(MlsMapTest, PyramidWalkEqualsPlainWalkExactly) {
  const MlsMap map = RandomMap(400, 300, 0.1, 12);
  std::mt19937 rng(6);
  const MapBounds b = map.Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m, b.max_x_m), uy(b.min_y_m, b.max_y_m), uz(0.0, 6.0);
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

// Sparse scenery over flat ground (posts, boxes, canopies, a high roof) where the empty-space jumps take long
// steps: the default walk (jumps), the pyramid walk alone and the plain cell walk give the same ranges bit for
// bit, also for rays along block and slab boundaries and axis-parallel rays.
TEST(MlsMapTest, ClearanceJumpsEqualPlainWalkExactly) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const MapGrid grid{0.1, -3.0, 1.6, 320, 240};
  std::vector<std::vector<MlsPatch>> cells(grid.NumCells());
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.cols; ++i) {
      auto& cell = cells[grid.Index(i, j)];
      const float r = u(rng);
      const float ground = 0.05f * std::sin(0.01f * i);
      if (r < 0.004f) {
        cell.push_back({ground + 0.5f + 3.0f * u(rng), 0.5f + 3.0f * u(rng), 0.0f});  // post or box
      } else if (r < 0.006f) {
        cell.push_back({ground, 0.0f, 0.0f});
        cell.push_back({ground + 2.0f + 2.0f * u(rng), 0.2f, 0.0f});  // canopy
      } else if (r < 0.0065f) {
        cell.push_back({ground, 0.0f, 0.0f});
        cell.push_back({12.0f, 0.0f, 0.0f});  // a high roof: many empty slabs between
      } else {
        cell.push_back({ground, 0.0f, 0.0f});
      }
    }
  MlsMapParams on;
  on.clearance_skip = true;
  const MlsMap map = MlsMap::FromCells(grid, on, cells);
  const MlsMap pyramid_only = MlsMap::FromCells(grid, MlsMapParams{}, cells);
  ASSERT_GT(map.MemoryBytes(), pyramid_only.MemoryBytes());  // the jumps have their grid
  const MapBounds b = map.Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m, b.max_x_m), uy(b.min_y_m, b.max_y_m), uz(0.1, 4.0);
  std::uniform_int_distribution<int> ui(0, 79), uk(0, 15);
  int hits = 0, long_hits = 0;
  for (int k = 0; k < 30000; ++k) {
    Eigen::Vector3d o(ux(rng), uy(rng), uz(rng));
    Eigen::Vector3d d = RandomDirection(rng, 0.6);
    if (k % 5 == 1) o.x() = grid.origin_x_m + 0.4 * ui(rng);  // on a block boundary
    if (k % 5 == 2) o.y() = grid.origin_y_m + 0.4 * ui(rng);
    if (k % 7 == 3) d = Eigen::Vector3d(k % 2 ? 1.0 : -1.0, 0.0, 0.0);  // along x
    if (k % 7 == 4) d = Eigen::Vector3d(0.0, k % 2 ? 1.0 : -1.0, 0.0);
    if (k % 11 == 5) d = Eigen::Vector3d(0.0, 0.0, 1.0);  // straight up, into the roof or the sky
    if (k % 13 == 6) o.z() = 0.05 + 0.25 * uk(rng);       // at a slab boundary of the default 0.25 m (about)
    const auto plain = map.CastPlain(o, d, 30.0);
    const auto pyramid = pyramid_only.Cast(o, d, 30.0);
    const auto jumps = map.Cast(o, d, 30.0);
    ASSERT_EQ(plain.has_value(), jumps.has_value()) << "ray " << k;
    ASSERT_EQ(pyramid.has_value(), jumps.has_value()) << "ray " << k;
    if (plain) {
      ASSERT_EQ(*plain, *jumps) << "ray " << k;
      ASSERT_EQ(*pyramid, *jumps) << "ray " << k;
      ++hits;
      long_hits += *plain > 5.0;
    }
  }
  EXPECT_GT(hits, 5000);  // 8,641 of the 30,000
  EXPECT_GT(long_hits, 1000);
}

TEST(MlsMapTest, RayPassesUnderADeckAndHitsThePillarBeyond) {
  MapGrid grid{1.0, 0.0, 0.0, 10, 1};
  std::vector<std::vector<MlsPatch>> cells(10);
  for (int i = 0; i < 10; ++i) cells[i].push_back({0.0f, 0.05f, 0.0f});  // road
  for (int i = 2; i < 6; ++i) cells[i].push_back({5.0f, 0.5f, 0.0f});    // deck [4.5, 5]
  cells[8] = {{5.0f, 5.05f, 0.0f}};                                      // pillar from the road to the deck
  const MlsMap map = MlsMap::FromCells(grid, MlsMapParams{}, cells);
  const auto under = map.Cast({0.5, 0.5, 1.0}, {1, 0, 0}, 20);
  ASSERT_TRUE(under);
  EXPECT_NEAR(*under, 7.5, kTolerance);
  // Looking up from under the deck hits its bottom.
  const auto up = map.Cast({3.5, 0.5, 1.0}, {0, 0, 1}, 20);
  ASSERT_TRUE(up);
  EXPECT_NEAR(*up, 3.5, kTolerance);
  // From above, the deck top.
  const auto down = map.Cast({3.5, 0.5, 8.0}, {0, 0, -1}, 20);
  ASSERT_TRUE(down);
  EXPECT_NEAR(*down, 3.0, kTolerance);
}

TEST(MlsMapTest, DepthZeroPatchIsHitWhenTheRayCrossesItsHeight) {
  MapGrid grid{1.0, 0.0, 0.0, 4, 1};
  std::vector<std::vector<MlsPatch>> cells(4);
  cells[2].push_back({1.0f, 0.0f, 0.0f});
  const MlsMap map = MlsMap::FromCells(grid, MlsMapParams{}, cells);
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0, -0.5).normalized();
  // z = 2 - 0.5 (x - 0.5) crosses 1 at x = 2.5, inside cell 2.
  const auto r = map.Cast({0.5, 0.5, 2.0}, d, 20);
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, 2.0 / d.x(), kTolerance);
  // Crossing z = 1 at x = 1.5 (cell 1, empty) never meets the shelf.
  EXPECT_FALSE(map.Cast({0.5, 0.5, 1.5}, d, 20));
}

TEST(MlsMapTest, GroundHeightsAreTheTopsWithClearanceAbove) {
  MapGrid grid{1.0, 0.0, 0.0, 5, 1};
  MlsMapParams params;
  params.clearance_m = 0.6;
  params.max_ground_depth_m = 1.0;
  std::vector<std::vector<MlsPatch>> cells(5);
  cells[0] = {{0.0f, 0.05f, 0.0f}, {5.0f, 0.6f, 0.0f}};  // road under a bridge deck: both drivable
  cells[1] = {{0.0f, 0.05f, 0.0f}, {8.0f, 5.0f, 0.1f}};  // ground under a canopy: only the ground
  cells[2] = {{0.0f, 0.05f, 0.0f}, {0.9f, 0.4f, 0.0f}};  // 0.45 m under a table top: neither drivable
  cells[3] = {{3.0f, 3.05f, 0.0f}};                      // wall from the ground: no ground
  const MlsMap map = MlsMap::FromCells(grid, params, cells);
  EXPECT_EQ(map.GroundHeights(0.5, 0.5), (std::vector<double>{0.0, 5.0}));
  EXPECT_EQ(map.GroundHeights(1.5, 0.5), (std::vector<double>{0.0}));
  EXPECT_EQ(map.GroundHeights(2.5, 0.5), (std::vector<double>{0.9f}));
  EXPECT_TRUE(map.GroundHeights(3.5, 0.5).empty());
  EXPECT_TRUE(map.GroundHeights(4.5, 0.5).empty());
  EXPECT_TRUE(map.GroundHeights(9.5, 0.5).empty());
  EXPECT_EQ(map.MultiLevelCells(), 3u);
  EXPECT_EQ(map.OccupiedCells(), 4u);
}

TEST(MlsMapTest, PatchesFromIntervalsMergesGapsBelowTheThreshold) {
  const auto patches = PatchesFromIntervals({{4.5, 5.0}, {-0.1, 0.0}, {-0.08, 0.02}, {0.1, 0.2}, {4.9, 5.1}}, 0.3);
  ASSERT_EQ(patches.size(), 2u);
  EXPECT_FLOAT_EQ(patches[0].z_m, 0.2f);
  EXPECT_FLOAT_EQ(patches[0].depth_m, 0.3f);
  EXPECT_FLOAT_EQ(patches[1].z_m, 5.1f);
  EXPECT_FLOAT_EQ(patches[1].depth_m, 0.6f);
  EXPECT_NEAR(patches[1].variance_m2, 0.0025, 1e-6);
  // Zero-depth intervals and a zero threshold keep distinct heights apart.
  EXPECT_EQ(PatchesFromIntervals({{1, 1}, {1, 1}, {2, 2}}, 0.0).size(), 2u);
  EXPECT_TRUE(PatchesFromIntervals({}, 0.3).empty());
  // A smooth surface (tops within 5 cm) takes the mean top.
  const auto smooth = PatchesFromIntervals({{-0.1, 0.0}, {-0.08, 0.02}, {-0.06, 0.04}}, 0.3);
  ASSERT_EQ(smooth.size(), 1u);
  EXPECT_NEAR(smooth[0].z_m, 0.02, 1e-6);
  EXPECT_NEAR(smooth[0].depth_m, 0.12, 1e-6);
}

TEST(MlsMapTest, BatchEqualsSingleCastsForAnyThreadCount) {
  const MlsMap map = RandomMap(200, 200, 0.1, 10);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(1, 20), uy(-2, 17), uz(0.0, 4.0);
  std::vector<Ray> rays(5000);
  for (auto& ray : rays) {
    ray.origin_m = Eigen::Vector3f(ux(rng), uy(rng), uz(rng));
    ray.direction = RandomDirection(rng, 0.8).cast<float>();
  }
  // Every other ray carries its own, shorter limit; the batch must stop it there like a single cast would.
  std::uniform_real_distribution<float> ulimit(0.5f, 40.0f);
  for (std::size_t k = 0; k < rays.size(); k += 2) rays[k].max_range_m = ulimit(rng);
  std::vector<float> one(rays.size()), two(rays.size()), all(rays.size());
  map.CastBatch(rays, 30.0, one, 1);
  map.CastBatch(rays, 30.0, two, 2);
  map.CastBatch(rays, 30.0, all, 0);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    ASSERT_EQ(one[k], two[k]);
    ASSERT_EQ(one[k], all[k]);
    const double limit_m = std::min(30.0, static_cast<double>(rays[k].max_range_m));
    const auto single = map.Cast(rays[k].origin_m.cast<double>(), rays[k].direction.cast<double>(), limit_m);
    ASSERT_EQ(one[k], single ? static_cast<float>(*single) : -1.0f);
  }
}

// The AVX-512 packet walk (MlsMapParams::packet_walk, where the CPU has it) against the scalar pyramid walk,
// bit for bit, through several pyramid shapes: random rays over multi-level cells, overhangs and walls; grazing
// rays at surface heights; axis-parallel and vertical rays; origins on cell and block lines, outside the map and
// at its edges; rays with their own limits; non-finite and degenerate rays. Skipped without AVX-512 (the scalar
// walk then serves CastBatch and the comparison would be with itself).
TEST(MlsMapTest, PacketWalkEqualsScalarWalkExactly) {
  struct Shape {
    int factor, levels, cols, rows;
  };
  for (const Shape shape : {Shape{4, 3, 300, 260}, Shape{2, 5, 130, 170}, Shape{4, 1, 90, 60}, Shape{4, 0, 50, 40},
                            Shape{3, 2, 7, 5}}) {
    SCOPED_TRACE("factor " + std::to_string(shape.factor) + ", levels " + std::to_string(shape.levels));
    const MlsMap random = RandomMap(shape.cols, shape.rows, 0.1, 40 + shape.levels);
    MlsMapParams on = random.params(), off = random.params();
    on.pyramid_factor = off.pyramid_factor = shape.factor;
    on.pyramid_levels = off.pyramid_levels = shape.levels;
    on.packet_walk = true;
    off.packet_walk = false;
    const MlsMap packet(random.grid(), on, random.cell_offsets(), random.patches());
    const MlsMap scalar(random.grid(), off, random.cell_offsets(), random.patches());
    ASSERT_FALSE(scalar.UsesPacketWalk());
    if (!packet.UsesPacketWalk()) GTEST_SKIP() << "this CPU has no AVX-512: CastBatch uses the scalar walk";
    const MapGrid& g = random.grid();
    std::mt19937 rng(77 + shape.levels);
    const MapBounds b = random.Bounds();
    std::uniform_real_distribution<double> ux(b.min_x_m - 2, b.max_x_m + 2), uy(b.min_y_m - 2, b.max_y_m + 2);
    std::uniform_real_distribution<double> uz(-1.0, 7.0), u01(0.0, 1.0);
    std::uniform_int_distribution<int> ui(0, g.cols), uj(0, g.rows);
    std::vector<Ray> rays;
    for (int k = 0; k < 40000; ++k) {
      Ray ray;
      Eigen::Vector3d o(ux(rng), uy(rng), uz(rng));
      Eigen::Vector3d d = RandomDirection(rng, 1.2);
      switch (k % 8) {
        case 1: {  // grazing: nearly horizontal at the height of a surface top
          const auto cell = g.CellOf(o.x(), o.y());
          const auto patches = cell ? random.Patches(cell->first, cell->second) : std::span<const MlsPatch>{};
          if (!patches.empty()) o.z() = patches[k % patches.size()].z_m + 1e-4 * (u01(rng) - 0.5);
          d.z() = 1e-3 * (u01(rng) - 0.5);
          break;
        }
        case 2: d.x() = 0.0; break;  // along y
        case 3: d.y() = 0.0; break;  // along x
        case 4: d = Eigen::Vector3d(0.0, 0.0, u01(rng) < 0.5 ? -1.0 : 1.0); break;  // vertical
        case 5:  // from a cell corner (often a block corner too)
          o.x() = g.origin_x_m + ui(rng) * g.cell_m;
          o.y() = g.origin_y_m + uj(rng) * g.cell_m;
          break;
        case 6:  // from the map's edge inwards or along it
          o.x() = u01(rng) < 0.5 ? b.min_x_m : b.max_x_m;
          break;
        default: break;
      }
      d.normalize();
      ray.origin_m = o.cast<float>();
      ray.direction = d.cast<float>();
      if (k % 3 == 0) ray.max_range_m = static_cast<float>(40.0 * u01(rng));
      rays.push_back(ray);
    }
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    rays.push_back({Eigen::Vector3f(1.0f, 0.0f, 1.0f), Eigen::Vector3f(nan, 0.0f, 0.0f), inf});
    rays.push_back({Eigen::Vector3f(nan, 0.0f, 1.0f), Eigen::Vector3f(1.0f, 0.0f, 0.0f), inf});
    rays.push_back({Eigen::Vector3f(1.0f, 0.0f, 1.0f), Eigen::Vector3f(inf, 0.0f, 0.0f), inf});
    rays.push_back({Eigen::Vector3f(1.0f, 0.0f, 1.0f), Eigen::Vector3f(1.0f, 0.0f, 0.0f), 0.0f});
    rays.push_back({Eigen::Vector3f(1.0f, 0.0f, 1.0f), Eigen::Vector3f(1.0f, 0.0f, 0.0f), nan});
    rays.push_back({Eigen::Vector3f(1.0f, 0.0f, 1.0f), Eigen::Vector3f(0.0f, 0.0f, 0.0f), inf});
    std::vector<float> expected(rays.size()), one(rays.size()), two(rays.size());
    scalar.CastBatch(rays, 30.0, expected, 1);
    packet.CastBatch(rays, 30.0, one, 1);
    packet.CastBatch(rays, 30.0, two, 2);
    int hits = 0;
    for (std::size_t k = 0; k < rays.size(); ++k) {
      ASSERT_EQ(std::bit_cast<uint32_t>(expected[k]), std::bit_cast<uint32_t>(one[k])) << "ray " << k;
      ASSERT_EQ(std::bit_cast<uint32_t>(expected[k]), std::bit_cast<uint32_t>(two[k])) << "ray " << k;
      hits += expected[k] >= 0 ? 1 : 0;
    }
    EXPECT_GT(hits, shape.cols >= 50 ? 4000 : 500);  // the 0.7 x 0.5 m map is hit by few of the rays around it
  }
}

// A map with no occupied cell: every ray misses in both walks.
TEST(MlsMapTest, PacketWalkOnAnEmptyMapMissesEverything) {
  const MapGrid grid{0.1, 0.0, 0.0, 30, 20};
  MlsMapParams params;
  params.packet_walk = true;
  const MlsMap map = MlsMap::FromCells(grid, params, std::vector<std::vector<MlsPatch>>(grid.NumCells()));
  std::vector<Ray> rays(100);
  for (int k = 0; k < 100; ++k)
    rays[k] = {Eigen::Vector3f(0.05f * k, 1.0f, 0.5f), Eigen::Vector3f(0.6f, 0.0f, -0.8f), 30.0f};
  std::vector<float> ranges(rays.size(), 0.0f);
  map.CastBatch(rays, 30.0, ranges, 2);
  for (float r : ranges) EXPECT_EQ(r, -1.0f);
}

TEST(MlsMapTest, NonFiniteRaysMissInsteadOfHanging) {
  const MlsMap map = RandomMap(20, 20, 0.1, 2);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(map.Cast({1.0, 0.0, 1.0}, {nan, 0.0, 0.0}, 10.0));
  EXPECT_FALSE(map.Cast({nan, 0.0, 1.0}, {1.0, 0.0, 0.0}, 10.0));
  EXPECT_FALSE(map.Cast({1.0, 0.0, 1.0}, {inf, 0.0, 0.0}, 10.0));
  EXPECT_FALSE(map.Cast({1.0, 0.0, 1.0}, {1.0, 0.0, 0.0}, nan));
  EXPECT_FALSE(map.Cast({1.0, 0.0, 1.0}, {1.0, 0.0, 0.0}, -1.0));
}

TEST(MlsMapTest, RejectsInconsistentStorage) {
  const MapGrid grid{0.1, 0, 0, 2, 1};
  EXPECT_THROW(MlsMap(grid, {}, {0, 1}, {{0, 0, 0}}), InputError);               // too few offsets
  EXPECT_THROW(MlsMap(grid, {}, {0, 2, 1}, {{0, 0, 0}}), InputError);            // descending
  EXPECT_THROW(MlsMap(grid, {}, {0, 2, 2}, {{1, 0, 0}, {1.5, 1, 0}}), InputError);  // overlapping
  EXPECT_THROW(MlsMap(grid, {}, {0, 1, 1}, {{1, -1, 0}}), InputError);           // negative depth
  EXPECT_THROW(MlsMap(MapGrid{-0.1, 0, 0, 2, 1}, {}, {0, 0, 0}, {}), InputError);
}

// The cast record of a multi-patch cell holds its first patch and count (a NaN payload of 22 bits): a cell with
// more patches than that is refused, not silently truncated.
TEST(MlsMapTest, RejectsACellWithMorePatchesThanTheCastRecordHolds) {
  const MapGrid grid{0.1, 0, 0, 1, 1};
  std::vector<MlsPatch> patches(std::size_t{1} << 22, MlsPatch{0.0f, 0.0f, 0.0f});  // 2^22: one too many
  EXPECT_THROW(MlsMap(grid, {}, {0, static_cast<uint32_t>(patches.size())}, patches), InputError);
}

// Many patches in one cell, behind cells of one and two patches: the cast record's first patch and count
// select this cell's patches (not a neighbour's), and the ray finds the first one it enters.
// The walk reads a multi-patch cell's patches from a packed array of the multi-patch cells only (the record holds
// the index): cells of one, two and three patches interleaved over 4 x 4 tiles, each multi-patch cell with its own
// shelf height, so a record pointing at a neighbour's patches (or the single cells' ones) gives another range.
TEST(MlsMapTest, MultiPatchCellsAmongSingleOnesReadTheirOwnPatches) {
  const MapGrid grid{0.1, 0, 0, 12, 9};
  std::vector<std::vector<MlsPatch>> cells(grid.NumCells());
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.cols; ++i) {
      auto& cell = cells[grid.Index(i, j)];
      const int kind = (i * 7 + j * 3) % 4;
      if (kind == 0) continue;  // empty
      cell.push_back({-1.0f, 0.0f, 0.0f});
      // Multi-patch cells: a shelf [h - 0.01, h] with h unique per cell, and for kind 3 a roof above it.
      if (kind >= 2) cell.push_back({1.0f + 0.01f * static_cast<float>(grid.Index(i, j)), 0.01f, 0.0f});
      if (kind == 3) cell.push_back({20.0f, 1.0f, 0.0f});
    }
  for (const int levels : {0, 3}) {
    MlsMapParams params;
    params.pyramid_levels = levels;
    for (const bool packet : {false, true}) {
      params.packet_walk = packet;
      const MlsMap map = MlsMap::FromCells(grid, params, cells);
      std::vector<Ray> rays;
      std::vector<double> expected;
      for (int j = 0; j < grid.rows; ++j)
        for (int i = 0; i < grid.cols; ++i) {
          const auto& cell = cells[grid.Index(i, j)];
          const double x = (i + 0.5) * grid.cell_m, y = (j + 0.5) * grid.cell_m;
          // Straight down from 10 m, under the roof: the shelf's top where there is one, else the ground at -1 m.
          const double z0 = 10.0;
          const double want = cell.empty() ? -1.0 : z0 - double(cell.size() >= 2 ? cell[1].z_m : cell[0].z_m);
          rays.push_back({Eigen::Vector3f(float(x), float(y), float(z0)), Eigen::Vector3f(0, 0, -1)});
          expected.push_back(want);
          ASSERT_EQ(map.Cast({x, y, z0}, {0, 0, -1}, 30.0).value_or(-1.0), want) << i << " " << j;
        }
      std::vector<float> out(rays.size());
      map.CastBatch(rays, 30.0, out, 2);
      for (std::size_t k = 0; k < rays.size(); ++k)
        EXPECT_NEAR(out[k], expected[k], 1e-5) << "levels " << levels << " packet " << packet << " ray " << k;
    }
  }
}

TEST(MlsMapTest, ManyPatchCellIsCastThroughItsOwnPatches) {
  const MapGrid grid{0.1, 0, 0, 3, 1};
  std::vector<std::vector<MlsPatch>> cells(3);
  cells[0] = {{-1.0f, 0.0f, 0.0f}};
  cells[1] = {{-1.0f, 0.0f, 0.0f}, {5.0f, 0.5f, 0.0f}};
  for (int k = 0; k < 40; ++k) cells[2].push_back({0.1f * k + 0.05f, 0.01f, 0.0f});  // shelves every 0.1 m
  const MlsMap map = MlsMap::FromCells(grid, MlsMapParams{}, cells);
  // Horizontal at 1.045 m: passes over cells 0 and 1, enters cell 2 at x = 0.2 inside the shelf [1.04, 1.05].
  const auto hit = map.Cast({0.05, 0.05, 1.045}, {1, 0, 0}, 10.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(*hit, 0.15, kTolerance);
  // At 1.02 m it passes between two shelves of cell 2 and leaves the map.
  EXPECT_FALSE(map.Cast({0.05, 0.05, 1.02}, {1, 0, 0}, 10.0).has_value());
  // Straight down in cell 2 from 10 m: the top shelf at 3.95 m.
  const auto down = map.Cast({0.25, 0.05, 10.0}, {0, 0, -1}, 20.0);
  ASSERT_TRUE(down.has_value());
  EXPECT_NEAR(*down, 10.0 - 3.95, 1e-6);
}


// Face boxes (MlsFaceBox, builder v5): a random map with sub-boxes on a fifth of its occupied cells, against a
// brute force over the pieces each patch then is (the whole cell up to z_full, the sub-box above it).
struct FaceBoxMap {
  MlsMap map;
  std::vector<MlsFaceBox> boxes;
};

FaceBoxMap RandomFaceBoxMap(int cols, int rows, double cell_m, uint32_t seed, MlsMapParams params = {}) {
  const MlsMap base = RandomMap(cols, rows, cell_m, seed);
  std::mt19937 rng(seed + 100);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::uniform_int_distribution<int> q(0, 255);
  std::vector<MlsFaceBox> boxes;
  const MapGrid& g = base.grid();
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.cols; ++i) {
      const auto patches = base.Patches(i, j);
      if (patches.empty() || u(rng) > 0.2f) continue;
      MlsFaceBox box;
      box.cell = static_cast<uint32_t>(g.Index(i, j));
      int a = q(rng), b = q(rng), c = q(rng), d = q(rng);
      box.x0 = static_cast<uint8_t>(std::min(a, b)), box.x1 = static_cast<uint8_t>(std::max(a, b));
      box.y0 = static_cast<uint8_t>(std::min(c, d)), box.y1 = static_cast<uint8_t>(std::max(c, d));
      // z_full at the lowest patch's top (a wall or trunk on the ground), or below everything.
      box.z_full_m = u(rng) < 0.7f ? patches.front().z_m : patches.front().bottom_m() - 1.0f;
      // Half of them under a ceiling or canopy: whole again from z_top up.
      if (u(rng) < 0.5f) box.z_top_m = box.z_full_m + 0.2f + 3.0f * u(rng);
      boxes.push_back(box);
    }
  return {MlsMap(g, params, base.cell_offsets(), base.patches(), boxes), boxes};
}

std::optional<double> BruteForceWithFaceBoxes(const FaceBoxMap& m, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                              double max_range) {
  const MapGrid& g = m.map.grid();
  double best = std::numeric_limits<double>::infinity();
  auto piece = [&](const double lo[3], const double hi[3]) {
    if (lo[2] > hi[2]) return;
    if (o.x() >= lo[0] && o.x() <= hi[0] && o.y() >= lo[1] && o.y() <= hi[1] && o.z() > lo[2] && o.z() < hi[2]) return;
    if (const auto t = map_test::RayBoxEntry(o, d, lo, hi, max_range)) best = std::min(best, *t);
  };
  std::size_t next_box = 0;
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.cols; ++i) {
      const MlsFaceBox* box = nullptr;
      if (next_box < m.boxes.size() && m.boxes[next_box].cell == g.Index(i, j)) box = &m.boxes[next_box++];
      const double x0 = g.origin_x_m + i * g.cell_m, y0 = g.origin_y_m + j * g.cell_m, qm = g.cell_m / 255.0;
      for (const MlsPatch& p : m.map.Patches(i, j)) {
        const double bottom = double(p.z_m) - p.depth_m, top = p.z_m;
        const double z_full = box ? double(box->z_full_m) : std::numeric_limits<double>::infinity();
        const double z_top = box ? double(box->z_top_m) : std::numeric_limits<double>::infinity();
        if (bottom <= z_full) {
          const double lo[3] = {x0, y0, bottom}, hi[3] = {x0 + g.cell_m, y0 + g.cell_m, std::min(top, z_full)};
          piece(lo, hi);
        }
        if (box && top > z_full && bottom < z_top) {
          const double lo[3] = {x0 + box->x0 * qm, y0 + box->y0 * qm, std::max(bottom, z_full)};
          const double hi[3] = {x0 + box->x1 * qm, y0 + box->y1 * qm, std::min(top, z_top)};
          piece(lo, hi);
        }
        if (box && top > z_top) {
          const double lo[3] = {x0, y0, std::max(bottom, z_top)}, hi[3] = {x0 + g.cell_m, y0 + g.cell_m, top};
          piece(lo, hi);
        }
      }
    }
  if (best == std::numeric_limits<double>::infinity()) return std::nullopt;
  return best;
}

TEST(MlsMapFaceBoxTest, CastMatchesBruteForceOverTheSubBoxes) {
  const FaceBoxMap m = RandomFaceBoxMap(40, 36, 0.25, 4);
  ASSERT_GT(m.boxes.size(), 200u);
  std::mt19937 rng(8);
  const MapBounds b = m.map.Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m - 2, b.max_x_m + 2), uy(b.min_y_m - 2, b.max_y_m + 2),
      uz(-0.5, 6.0);
  int hits = 0, differ_from_full_cells = 0;
  const MlsMap full(m.map.grid(), m.map.params(), m.map.cell_offsets(), m.map.patches());
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector3d o(ux(rng), uy(rng), uz(rng));
    const Eigen::Vector3d d = RandomDirection(rng, 1.5);
    const auto expected = BruteForceWithFaceBoxes(m, o, d, 15.0);
    const auto got = m.map.Cast(o, d, 15.0);
    ASSERT_EQ(expected.has_value(), got.has_value()) << "ray " << k;
    if (expected) {
      EXPECT_NEAR(*expected, *got, kTolerance) << "ray " << k;
      ++hits;
    }
    if (full.Cast(o, d, 15.0) != got) ++differ_from_full_cells;
  }
  EXPECT_GT(hits, 800);
  EXPECT_GT(differ_from_full_cells, 50);  // the sub-boxes matter
}

TEST(MlsMapFaceBoxTest, PyramidPlainAndBatchAgreeExactlyForAnyThreadCount) {
  const FaceBoxMap m = RandomFaceBoxMap(300, 260, 0.1, 12);
  std::mt19937 rng(6);
  const MapBounds b = m.map.Bounds();
  std::uniform_real_distribution<double> ux(b.min_x_m, b.max_x_m), uy(b.min_y_m, b.max_y_m), uz(0.0, 6.0);
  std::vector<Ray> rays(20000);
  int hits = 0;
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const Eigen::Vector3d o(ux(rng), uy(rng), uz(rng));
    const Eigen::Vector3d d = RandomDirection(rng, 0.8);
    rays[k].origin_m = o.cast<float>();
    rays[k].direction = d.cast<float>();
    const auto plain = m.map.CastPlain(o, d, 30.0);
    const auto fast = m.map.Cast(o, d, 30.0);
    ASSERT_EQ(plain.has_value(), fast.has_value()) << "ray " << k;
    if (plain) {
      ASSERT_EQ(*plain, *fast) << "ray " << k;
      ++hits;
    }
  }
  EXPECT_GT(hits, 5000);
  std::vector<float> one(rays.size()), two(rays.size());
  m.map.CastBatch(rays, 30.0, one, 1);
  m.map.CastBatch(rays, 30.0, two, 2);
  EXPECT_EQ(one, two);
}

TEST(MlsMapFaceBoxTest, AHandBuiltWallFaceInsideItsCellIsHitThere) {
  // Cell (1, 0) of 0.1 m cells from x = 0: ground at 0, a wall from x = 0.137 (sub-box x0 = 0.37 * 255) up to 2 m.
  const MapGrid grid{0.1, 0.0, 0.0, 4, 1};
  std::vector<std::vector<MlsPatch>> cells(4, {{0.0f, 0.1f, 0.0f}});
  cells[1] = {{2.0f, 2.1f, 0.0f}};
  cells[2] = {{2.0f, 2.1f, 0.0f}};
  const MlsMap plain = MlsMap::FromCells(grid, {}, cells);
  MlsFaceBox box;
  box.cell = 1;
  box.x0 = static_cast<uint8_t>(std::lround(0.37 * 255));
  box.z_full_m = 0.0f;
  const MlsMap faced(grid, {}, plain.cell_offsets(), plain.patches(), {box});
  const double face_x = 0.1 + box.x0 * 0.1 / 255;
  const Eigen::Vector3d o(0.02, 0.05, 0.5), d(1, 0, 0);
  EXPECT_NEAR(*plain.Cast(o, d, 5.0), 0.1 - 0.02, 1e-9);  // without the box: at the cell border
  EXPECT_NEAR(*faced.Cast(o, d, 5.0), face_x - 0.02, 1e-9);
  // Down onto the ground in front of the face (inside the cell, outside the sub-box): the ground, not the wall.
  const Eigen::Vector3d down(0.12, 0.05, 1.0);
  EXPECT_NEAR(*faced.Cast(down, {0, 0, -1}, 5.0), 1.0, 1e-6);
  EXPECT_FALSE(plain.Cast(down, {0, 0, -1}, 5.0));  // without it the origin is inside the wall's cell
}

TEST(MlsMapFaceBoxTest, RejectsBadFaceBoxesAndThePacketWalk) {
  const MapGrid grid{0.1, 0.0, 0.0, 3, 1};
  const std::vector<uint32_t> offsets{0, 1, 1, 2};
  const std::vector<MlsPatch> patches{{1.0f, 1.0f, 0.0f}, {1.0f, 1.0f, 0.0f}};
  auto make = [&](std::vector<MlsFaceBox> boxes, MlsMapParams params = {}) {
    return MlsMap(grid, params, offsets, patches, std::move(boxes));
  };
  EXPECT_NO_THROW(make({MlsFaceBox{0, 10, 200, 0, 255, 0.0f}, MlsFaceBox{2, 0, 255, 3, 4, 0.0f}}));
  EXPECT_THROW(make({MlsFaceBox{1, 0, 255, 0, 255, 0.0f}}), InputError);  // empty cell
  EXPECT_THROW(make({MlsFaceBox{3, 0, 255, 0, 255, 0.0f}}), InputError);  // outside the grid
  EXPECT_THROW(make({MlsFaceBox{2, 0, 255, 0, 255, 0.0f}, MlsFaceBox{0, 0, 255, 0, 255, 0.0f}}), InputError);  // order
  EXPECT_THROW(make({MlsFaceBox{0, 9, 8, 0, 255, 0.0f}}), InputError);  // empty sub-box
  EXPECT_THROW(make({MlsFaceBox{0, 0, 255, 0, 255, std::numeric_limits<float>::quiet_NaN()}}), InputError);
  EXPECT_THROW(make({MlsFaceBox{0, 0, 255, 0, 255, 1.0f, 0.5f}}), InputError);  // z_full above z_top
  MlsMapParams packet;
  packet.packet_walk = true;
  try {
    make({MlsFaceBox{0, 10, 200, 0, 255, 0.0f}}, packet);
    ADD_FAILURE() << "the packet walk took a map with face boxes";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "packet_walk");
  }
  EXPECT_NO_THROW(make({}, packet));  // without face boxes it is allowed as before
}

}  // namespace
}  // namespace simloc
