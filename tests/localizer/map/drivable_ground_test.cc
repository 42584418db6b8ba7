// DrivableGround: the heights Map::GroundHeights accepts on an eave, a low wall's top, a canopy rim and at the
// world's edge are rejected (no footprint support, a step, or outside the terrain); open floor, a gentle ramp
// and both levels under a bridge deck are accepted; steep ground and a low table over the footprint are not.
#include "localizer/map/drivable_ground.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "localizer/common/input_error.h"
#include "localizer/map/mls_map.h"

namespace simloc {
namespace {

constexpr double kCellM = 0.1;

// A 20 m x 20 m map (origin -10, -10) whose cell (x, y) centre gets the patches of `cell`.
MlsMap MakeMap(const std::function<std::vector<MlsPatch>(double, double)>& cell) {
  MapGrid grid{kCellM, -10.0, -10.0, 200, 200};
  std::vector<std::vector<MlsPatch>> cells(grid.NumCells());
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.cols; ++i)
      cells[grid.Index(i, j)] = cell(grid.origin_x_m + (i + 0.5) * kCellM, grid.origin_y_m + (j + 0.5) * kCellM);
  return MlsMap::FromCells(grid, MlsMapParams{}, cells);
}

MlsPatch Floor(double z = 0.0) { return {static_cast<float>(z), 0.1f, 0.0f}; }

bool HasGround(const Map& map, double x, double y, double z) {
  for (double h : map.GroundHeights(x, y))
    if (std::abs(h - z) < 1e-3) return true;
  return false;
}

TEST(DrivableGroundTest, OpenFloorIsDrivable) {
  const MlsMap map = MakeMap([](double, double) { return std::vector<MlsPatch>{Floor()}; });
  EXPECT_TRUE(IsDrivable(map, 0.05, 0.05, 0.0, DrivableGroundParams{}));
  EXPECT_EQ(DrivableGroundHeights(map, 3.0, -4.0, DrivableGroundParams{}), std::vector<double>{0.0});
}

// A building 6 m x 6 m, 3 m high, under a 0.25 m roof slab that overhangs by 0.8 m (campus's eaves).
TEST(DrivableGroundTest, EaveTopIsRejectedButTheGroundUnderItIsNot) {
  const MlsMap map = MakeMap([](double x, double y) {
    const double d = std::max(std::abs(x), std::abs(y));
    if (d < 3.0) return std::vector<MlsPatch>{{3.25f, 3.35f, 0.0f}};
    if (d < 3.8) return std::vector<MlsPatch>{Floor(), {3.25f, 0.25f, 0.0f}};
    return std::vector<MlsPatch>{Floor()};
  });
  const double x = 3.45, y = 0.05;  // the middle of the 0.8 m overhang
  ASSERT_TRUE(HasGround(map, x, y, 3.25));  // shallow, sky above: GroundHeights takes it
  EXPECT_FALSE(IsDrivable(map, x, y, 3.25, DrivableGroundParams{}));
  EXPECT_EQ(DrivableGroundHeights(map, 5.0, 0.05, DrivableGroundParams{}), std::vector<double>{0.0});
  // Under the eave the 3 m of head-room is plenty, but the building wall is inside the footprint.
  EXPECT_FALSE(IsDrivable(map, x, y, 0.0, DrivableGroundParams{}));
  EXPECT_TRUE(IsDrivable(map, 3.6 + DrivableGroundParams{}.SupportRadiusM(), y, 0.0, DrivableGroundParams{}));
}

// A garden wall 0.3 m thick and 0.8 m high: shallow enough to count as ground for GroundHeights.
TEST(DrivableGroundTest, WallTopIsRejected) {
  const MlsMap map = MakeMap([](double x, double) {
    if (std::abs(x) < 0.15) return std::vector<MlsPatch>{{0.8f, 0.9f, 0.0f}};
    return std::vector<MlsPatch>{Floor()};
  });
  ASSERT_TRUE(HasGround(map, 0.05, 1.0, 0.8));
  EXPECT_FALSE(IsDrivable(map, 0.05, 1.0, 0.8, DrivableGroundParams{}));
  EXPECT_TRUE(IsDrivable(map, 1.5, 1.0, 0.0, DrivableGroundParams{}));
}

// A canopy sphere of radius 3 m centred 4.5 m up: near its rim the patch is thin and open to the sky.
TEST(DrivableGroundTest, CanopyRimIsRejected) {
  const double r = 3.0, zc = 4.5;
  const MlsMap map = MakeMap([&](double x, double y) {
    std::vector<MlsPatch> cell{Floor()};
    const double d2 = x * x + y * y;
    if (d2 < r * r) {
      const double half = std::sqrt(r * r - d2);
      cell.push_back({static_cast<float>(zc + half), static_cast<float>(2 * half), 0.0f});
    }
    return cell;
  });
  int rim_cells = 0;
  for (double x = -3.05; x < 3.1; x += kCellM)
    for (double y = -3.05; y < 3.1; y += kCellM)
      for (double h : map.GroundHeights(x, y)) {
        if (h < 1.0) continue;  // the floor under the canopy
        ++rim_cells;
        EXPECT_FALSE(IsDrivable(map, x, y, h, DrivableGroundParams{})) << "rim at " << x << ", " << y << " top " << h;
      }
  EXPECT_GT(rim_cells, 0);  // the case exists: GroundHeights does take rim cells
  EXPECT_EQ(DrivableGroundHeights(map, 0.05, 0.05, DrivableGroundParams{}), std::vector<double>{0.0});  // under it
}

TEST(DrivableGroundTest, WorldEdgeIsRejected) {
  const MlsMap map = MakeMap([](double, double) { return std::vector<MlsPatch>{Floor()}; });
  DrivableGroundParams p;
  p.terrain_extent = MapBounds{-8.0, -8.0, 8.0, 8.0};
  EXPECT_TRUE(IsDrivable(map, 7.0, 0.0, 0.0, p));
  EXPECT_FALSE(IsDrivable(map, 7.8, 0.0, 0.0, p));   // the footprint reaches past the terrain
  EXPECT_FALSE(IsDrivable(map, 9.0, 0.0, 0.0, p));   // map ground past the terrain's edge
  // Without an extent, the map's own edge: no support past the last cell.
  EXPECT_FALSE(IsDrivable(map, 9.95, 0.0, 0.0, DrivableGroundParams{}));
}

TEST(DrivableGroundTest, SlopeAboveTheLimitIsRejected) {
  for (const double deg : {10.0, 30.0}) {
    const double s = std::tan(deg * M_PI / 180.0);
    const MlsMap map = MakeMap([&](double x, double) { return std::vector<MlsPatch>{Floor(s * x)}; });
    const double z = s * 0.05;
    ASSERT_TRUE(HasGround(map, 0.05, 0.05, z));
    EXPECT_EQ(IsDrivable(map, 0.05, 0.05, z, DrivableGroundParams{}), deg < 20.0) << deg << " deg";
  }
}

TEST(DrivableGroundTest, NeedsHeadRoomOverTheWholeFootprint) {
  // A 0.45 m table top whose edge is 0.2 m from the candidate: the centre has sky above, the footprint does not.
  const MlsMap map = MakeMap([](double x, double) {
    if (x > 0.2 && x < 1.2) return std::vector<MlsPatch>{Floor(), {0.45f, 0.03f, 0.0f}};
    return std::vector<MlsPatch>{Floor()};
  });
  ASSERT_TRUE(HasGround(map, 0.05, 0.05, 0.0));
  EXPECT_FALSE(IsDrivable(map, 0.05, 0.05, 0.0, DrivableGroundParams{}));
  EXPECT_TRUE(IsDrivable(map, -1.0, 0.05, 0.0, DrivableGroundParams{}));
}

TEST(DrivableGroundTest, BothLevelsUnderABridgeDeck) {
  // A 6 m wide deck 3 m up, 0.4 m thick, over the road.
  const MlsMap map = MakeMap([](double x, double) {
    if (std::abs(x) < 3.0) return std::vector<MlsPatch>{Floor(), {3.4f, 0.4f, 0.0f}};
    return std::vector<MlsPatch>{Floor()};
  });
  const std::vector<double> expected{0.0, 3.4};
  const std::vector<double> got = DrivableGroundHeights(map, 0.05, 0.05, DrivableGroundParams{});
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], expected[k], 1e-5);
}

TEST(DrivableGroundTest, BadParamsThrow) {
  DrivableGroundParams p;
  p.footprint_length_m = -0.5;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = DrivableGroundParams{};
  p.max_slope_rad = 2.0;
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  p = DrivableGroundParams{};
  p.terrain_extent = MapBounds{1, 1, 0, 0};
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
  EXPECT_NO_THROW(DrivableGroundParams{}.ValidateOrThrow());
}

}  // namespace
}  // namespace simloc
