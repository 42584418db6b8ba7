// Map builders: the geometry MLS map holds every level (road and deck under a bridge, floor and roof under an
// overhang) while the aerial elevation map of the same cells holds only the top; builds are deterministic and
// independent of the thread count; MLS ray casts agree with the exact world ray caster.
#include "sim/mapping/map_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include "localizer/common/pose.h"
#include "localizer/common/input_error.h"
#include "localizer/map/map_io.h"
#include "sim/mapping/map_cache.h"
#include "sim/world/walking_people.h"
#include "sim/world/world_loader.h"
#include "sim/world/world_raycaster.h"
#include "tests/test_support/temp_dir.h"

namespace simloc::sim {
namespace {

constexpr double kHeightTolerance = 0.02;

// Flat ground, a bridge (deck 4.0 .. 4.5 m over x in [-3, 3], y in [-2, 2]), a roof slab on nothing at
// 2.5 .. 2.7 m and a thin pole.
const char* kWorldYaml = R"(
name: builder_test
materials:
  - {name: concrete}
terrain:
  flat: {size: [20, 16], cell_m: 1.0}
objects:
  - {kind: bridge, xy: [0, 0], length_m: 6, width_m: 4, clearance_m: 4, deck_thickness_m: 0.5, material: concrete}
  - {kind: box, xyz: [6, 5, 2.6], size: [3, 3, 0.2], material: concrete}
  - {kind: pole, xy: [-6, -5], radius_m: 0.08, height_m: 4, material: concrete}
)";

class MapBuilderTest : public ::testing::Test {
 protected:
  MapBuilderTest() : world_(LoadWorldFromString(kWorldYaml, "builder_test.yaml")), caster_(world_) {}
  WorldDescription world_;
  WorldRaycaster caster_;
};

TEST_F(MapBuilderTest, VerticalIntervalsUnderTheBridgeAreRoadAndDeck) {
  const auto iv = VerticalIntervals(caster_, 0.3, 0.4, 10.0, -5.0, 0.1);
  ASSERT_EQ(iv.size(), 2u);
  EXPECT_NEAR(iv[0].top_m, 4.5, 1e-6);
  EXPECT_NEAR(iv[0].bottom_m, 4.0, 1e-6);
  EXPECT_NEAR(iv[1].top_m, 0.0, 1e-6);
  EXPECT_NEAR(iv[1].bottom_m, -0.1, 1e-6);
}

TEST_F(MapBuilderTest, GeometryMlsHoldsEveryLevelAndElevationOnlyTheTop) {
  const MlsMap mls = BuildMlsFromGeometry(caster_, GeometryMlsParams{});
  const ElevationMap elevation = BuildAerialElevationMap(caster_, AerialSurveyParams::Exact());
  // Under the deck.
  auto patches = mls.PatchesAt(0.35, 0.45);
  ASSERT_EQ(patches.size(), 2u);
  EXPECT_NEAR(patches[0].z_m, 0.0, kHeightTolerance);
  EXPECT_NEAR(patches[1].z_m, 4.5, kHeightTolerance);
  EXPECT_NEAR(patches[1].depth_m, 0.5, kHeightTolerance);
  const auto ground = mls.GroundHeights(0.35, 0.45);
  ASSERT_EQ(ground.size(), 2u);
  EXPECT_NEAR(ground[0], 0.0, kHeightTolerance);
  EXPECT_NEAR(ground[1], 4.5, kHeightTolerance);
  const auto top = elevation.GroundHeights(0.35, 0.45);
  ASSERT_EQ(top.size(), 1u);
  EXPECT_NEAR(top[0], 4.5, kHeightTolerance);
  // Under the roof slab.
  patches = mls.PatchesAt(6.05, 5.05);
  ASSERT_EQ(patches.size(), 2u);
  EXPECT_NEAR(patches[0].z_m, 0.0, kHeightTolerance);
  EXPECT_NEAR(patches[1].z_m, 2.7, kHeightTolerance);
  EXPECT_NEAR(elevation.GroundHeights(6.05, 5.05).at(0), 2.7, kHeightTolerance);
  // Open ground: one level in both.
  EXPECT_EQ(mls.PatchesAt(-5.0, 5.0).size(), 1u);
  EXPECT_NEAR(elevation.GroundHeights(-5.0, 5.0).at(0), 0.0, kHeightTolerance);
  // The pole is a wall-like patch: its cell has no ground.
  patches = mls.PatchesAt(-6.0, -5.0);
  ASSERT_EQ(patches.size(), 1u);
  EXPECT_NEAR(patches[0].z_m, 4.0, kHeightTolerance);
  EXPECT_TRUE(mls.GroundHeights(-6.0, -5.0).empty());
  EXPECT_GT(mls.MultiLevelCells(), 1500u);  // 24 m^2 of deck and 9 m^2 of roof at 0.1 m
}

TEST_F(MapBuilderTest, AerialErrorsAreSeededAndThreadIndependent) {
  AerialSurveyParams params;  // default errors
  const ElevationMap a = BuildAerialElevationMap(caster_, params, 1);
  const ElevationMap b = BuildAerialElevationMap(caster_, params, 2);
  // Bitwise, so that unknown (NaN) cells compare equal.
  auto same = [](const ElevationMap& x, const ElevationMap& y) {
    return x.heights_m().size() == y.heights_m().size() &&
           std::memcmp(x.heights_m().data(), y.heights_m().data(), x.heights_m().size() * sizeof(float)) == 0;
  };
  EXPECT_TRUE(same(a, b));
  EXPECT_TRUE(same(a, BuildAerialElevationMap(caster_, params, 2)));
  params.seed = 99;
  EXPECT_FALSE(same(a, BuildAerialElevationMap(caster_, params, 2)));
  // The noise has about the configured sigma over open ground.
  double sum_sq = 0;
  int n = 0;
  for (int j = 0; j < a.grid().rows; ++j)
    for (int i = 0; i < a.grid().cols; ++i) {
      const double x = a.grid().origin_x_m + (i + 0.5) * a.grid().cell_m, y = a.grid().origin_y_m + (j + 0.5) * a.grid().cell_m;
      if (std::abs(x) < 5 || std::abs(y) < 4 || std::hypot(x + 6, y + 5) < 1 || std::hypot(x - 6, y - 5) < 3 || std::abs(x) > 9 || std::abs(y) > 7) continue;
      sum_sq += double(a.HeightAt(i, j)) * a.HeightAt(i, j);
      ++n;
    }
  ASSERT_GT(n, 500);
  EXPECT_NEAR(std::sqrt(sum_sq / n), params.height_noise_sigma_m, 0.02);
}

TEST_F(MapBuilderTest, AerialEdgeSmoothingTurnsTheRoofEdgeIntoARamp) {
  AerialSurveyParams params = AerialSurveyParams::Exact();
  params.edge_smoothing_sigma_m = 0.35;
  const ElevationMap smooth = BuildAerialElevationMap(caster_, params);
  // The roof slab spans x in [4.5, 7.5] at 2.7 m: well inside it keeps its height, at its edge it is about
  // halfway, 0.5 m outside it is raised but below the roof, and far out the ground is untouched.
  EXPECT_NEAR(smooth.GroundHeights(6.05, 5.05).at(0), 2.7, kHeightTolerance);
  const double at_edge = smooth.GroundHeights(7.5 + 0.125, 5.05).at(0);
  EXPECT_GT(at_edge, 0.6);
  EXPECT_LT(at_edge, 2.1);
  const double outside = smooth.GroundHeights(8.0 + 0.125, 5.05).at(0);
  EXPECT_GT(outside, 0.02);
  EXPECT_LT(outside, at_edge);
  EXPECT_NEAR(smooth.GroundHeights(-5.0, 5.0).at(0), 0.0, kHeightTolerance);
  params.edge_smoothing_sigma_m = -1;
  EXPECT_THROW(BuildAerialElevationMap(caster_, params), InputError);
}

TEST_F(MapBuilderTest, AerialSurveyMissesThinObjectsWithTheGivenProbability) {
  AerialSurveyParams params = AerialSurveyParams::Exact();
  params.miss_thin_probability = 1.0;
  EXPECT_NEAR(BuildAerialElevationMap(caster_, params).GroundHeights(-6.0, -5.0).at(0), 0.0, kHeightTolerance);
  params.miss_thin_probability = 0.0;
  EXPECT_NEAR(BuildAerialElevationMap(caster_, params).GroundHeights(-6.0, -5.0).at(0), 4.0, kHeightTolerance);
  // Misregistration shifts the bridge in the map.
  params.offset_x_m = 1.0;
  const ElevationMap shifted = BuildAerialElevationMap(caster_, params);
  EXPECT_NEAR(shifted.GroundHeights(3.6, 0.0).at(0), 4.5, kHeightTolerance);
  EXPECT_NEAR(shifted.GroundHeights(-2.6, 0.0).at(0), 0.0, kHeightTolerance);
}

TEST_F(MapBuilderTest, GeometryMlsIsThreadIndependent) {
  GeometryMlsParams params;
  params.cell_m = 0.2;
  const MlsMap a = BuildMlsFromGeometry(caster_, params, 1);
  const MlsMap b = BuildMlsFromGeometry(caster_, params, 2);
  EXPECT_EQ(a.cell_offsets(), b.cell_offsets());
  const std::vector<MlsPatch> pa = a.patches(), pb = b.patches();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t k = 0; k < pa.size(); ++k) {
    EXPECT_EQ(pa[k].z_m, pb[k].z_m);
    EXPECT_EQ(pa[k].depth_m, pb[k].depth_m);
  }
}

TEST_F(MapBuilderTest, MlsRayCastsAgreeWithTheExactWorld) {
  const MlsMap mls = BuildMlsFromGeometry(caster_, GeometryMlsParams{});
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ux(-8, 8), uy(-6, 6), uyaw(-M_PI, M_PI), utilt(-0.6, 0.6);
  std::vector<double> errors;
  for (int p = 0; p < 200; ++p) {
    const Eigen::Vector3d o(ux(rng), uy(rng), 0.5);
    const double yaw = uyaw(rng), tilt = utilt(rng);
    for (int b = 0; b < 36; ++b) {
      const double a = -M_PI / 2 + M_PI * b / 35;
      const Eigen::Vector3d d = RotationFromRpy({0, tilt, yaw}) * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
      const auto truth = caster_.CastFirst(o, d, 30.0);
      if (!truth) continue;
      const auto cast = mls.Cast(o, d, 30.0);
      errors.push_back(cast ? std::abs(*cast - truth->range_m) : 30.0);
    }
  }
  ASSERT_GT(errors.size(), 2000u);
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.05);
  EXPECT_GT(double(std::lower_bound(errors.begin(), errors.end(), 0.1) - errors.begin()) / errors.size(), 0.9);
}

// Walls 0.3 m thick whose near faces sit at known x, each at a different offset inside a 0.1 m cell (the grid
// starts at the terrain's x = -10). Beams cast square onto each face from 0.5 m up.
const char* kWallsYaml = R"(
name: walls_test
materials:
  - {name: concrete}
terrain:
  flat: {size: [20, 24], cell_m: 1.0}
objects:
  - {kind: box, xyz: [2.146, -10.0, 0.75], size: [0.3, 1.0, 1.5], material: concrete}
  - {kind: box, xyz: [2.171, -8.0, 0.75], size: [0.3, 1.0, 1.5], material: concrete}
  - {kind: box, xyz: [2.196, -6.0, 0.75], size: [0.3, 1.0, 1.5], material: concrete}
  - {kind: box, xyz: [2.221, -4.0, 0.75], size: [0.3, 1.0, 1.5], material: concrete}
  - {kind: box, xyz: [2.246, -2.0, 0.75], size: [0.3, 1.0, 1.5], material: concrete}
  - {kind: box, xyz: [2.271, 0.0, 0.75], size: [0.3, 1.0, 1.5], material: concrete}
  - {kind: box, xyz: [2.296, 2.0, 0.75], size: [0.3, 1.0, 1.5], material: concrete}
  - {kind: box, xyz: [2.321, 4.0, 0.75], size: [0.3, 1.0, 1.5], material: concrete}
  - {kind: box, xyz: [2.154, 6.0, 0.75], size: [0.3, 1.0, 1.5], material: concrete}
  - {kind: box, xyz: [2.254, 8.0, 0.75], size: [0.3, 1.0, 1.5], material: concrete}
)";

TEST(MapBuilderSurfaceTest, WallFacesLieWhereTheWallsAre) {
  const WorldDescription world = LoadWorldFromString(kWallsYaml, "walls_test.yaml");
  const WorldRaycaster caster(world);
  const MlsMap mls = BuildMlsFromGeometry(caster, GeometryMlsParams{});
  ASSERT_NEAR(mls.grid().origin_x_m, -10.0, 1e-9);
  constexpr double kOnBorderTolerance = 0.01;    // a face within 4 mm of a cell border: the map has it there
  constexpr double kHalfCellTolerance = 0.0501;  // any face: at the nearest cell border
  const Eigen::Vector3d d(1, 0, 0);
  double sum_signed = 0;
  int walls = 0;
  for (int k = 0; k < 10; ++k) {
    const double y = -10.0 + 2.0 * k;
    const double face_x = world.shapes[k].T_world_shape.translation().x() - 0.15;
    const auto truth = caster.CastFirst({0.0, y, 0.5}, d, 30.0);
    ASSERT_TRUE(truth);
    ASSERT_NEAR(truth->range_m, face_x, 1e-9);
    const auto cast = mls.Cast({0.0, y, 0.5}, d, 30.0);
    ASSERT_TRUE(cast) << "wall at x " << face_x;
    const double error = *cast - truth->range_m;
    const double to_border = std::abs(face_x * 10.0 - std::round(face_x * 10.0)) / 10.0;
    EXPECT_LE(std::abs(error), to_border < 0.005 ? kOnBorderTolerance : kHalfCellTolerance) << "wall at x " << face_x;
    sum_signed += error;
    ++walls;
  }
  // Faces 0.004 .. 0.096 m into their cells: the map pushes them neither out nor in on average (the old
  // any-probe rule put each one at its cell's near border, -0.05 m on average).
  EXPECT_LT(std::abs(sum_signed / walls), 0.01);
}

// The same on oblique beams and the wall's far faces: every range within 1 cm where the face is on a border.
TEST(MapBuilderSurfaceTest, AWallOnACellBorderGivesRangesWithinOneCentimetre) {
  const WorldDescription world = LoadWorldFromString(R"(
name: wall_test
materials:
  - {name: concrete}
terrain:
  flat: {size: [20, 20], cell_m: 1.0}
objects:
  - {kind: box, xyz: [3.152, 0.0, 1.0], size: [0.3, 8.0, 2.0], material: concrete}
)", "wall_test.yaml");
  const WorldRaycaster caster(world);
  const MlsMap mls = BuildMlsFromGeometry(caster, GeometryMlsParams{});
  constexpr double kTolerance = 0.01;
  int beams = 0;
  for (int step = -12; step <= 12; ++step)
    for (const double x0 : {0.0, 6.0}) {
      const double yaw = 0.05 * step;
      const Eigen::Vector3d d = x0 == 0.0 ? Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0)
                                          : Eigen::Vector3d(-std::cos(yaw), std::sin(yaw), 0);
      const Eigen::Vector3d o(x0, 0.3, 0.5);
      const auto truth = caster.CastFirst(o, d, 30.0);
      ASSERT_TRUE(truth);
      const auto cast = mls.Cast(o, d, 30.0);
      ASSERT_TRUE(cast);
      // The near face at x = 3.002 and the far one at 3.302: both 2 mm from a border, 1 / cos(yaw) further along
      // the beam.
      EXPECT_NEAR(*cast, truth->range_m, kTolerance) << "from x " << x0 << " yaw " << yaw;
      ++beams;
    }
  EXPECT_EQ(beams, 50);
}

// Face boxes (builder v5): a wall whose faces lie 3.7 cm and 3.3 cm into their cells (x = 3.037 and 3.337, grid
// origin -10 m) gives every beam, square, oblique or tilted, from either side, within 1 cm; without face boxes
// (builder v4's rule) the faces sit at the nearest cell borders, 3-4 cm off.
TEST(MapBuilderSurfaceTest, AWallOffTheCellBordersGivesRangesWithinOneCentimetre) {
  const WorldDescription world = LoadWorldFromString(R"(
name: wall_test
materials:
  - {name: concrete}
terrain:
  flat: {size: [20, 20], cell_m: 1.0}
objects:
  - {kind: box, xyz: [3.187, 0.0, 1.0], size: [0.3, 8.0, 2.0], material: concrete}
)", "wall_test.yaml");
  const WorldRaycaster caster(world);
  const MlsMap mls = BuildMlsFromGeometry(caster, GeometryMlsParams{});
  GeometryMlsParams v4;
  v4.face_samples_per_axis = 0;
  const MlsMap old = BuildMlsFromGeometry(caster, v4);
  ASSERT_NEAR(mls.grid().origin_x_m, -10.0, 1e-9);
  EXPECT_GT(mls.face_boxes().size(), 100u);
  EXPECT_TRUE(old.face_boxes().empty());
  constexpr double kTolerance = 0.01;
  int beams = 0;
  double worst = 0, worst_old = 0;
  for (int step = -12; step <= 12; ++step)
    for (const double pitch : {0.0, -0.2, 0.25})
      for (const double x0 : {0.0, 6.0}) {
        const double yaw = 0.05 * step;
        const double sx = x0 == 0.0 ? 1.0 : -1.0;
        const Eigen::Vector3d d =
            Eigen::Vector3d(sx * std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), std::sin(pitch));
        const Eigen::Vector3d o(x0, 0.3 + 0.01 * step, 0.8);
        const auto truth = caster.CastFirst(o, d, 30.0);
        ASSERT_TRUE(truth);
        const auto cast = mls.Cast(o, d, 30.0);
        ASSERT_TRUE(cast);
        EXPECT_NEAR(*cast, truth->range_m, kTolerance) << "from x " << x0 << " yaw " << yaw << " pitch " << pitch;
        worst = std::max(worst, std::abs(*cast - truth->range_m));
        if (const auto o4 = old.Cast(o, d, 30.0)) worst_old = std::max(worst_old, std::abs(*o4 - truth->range_m));
        ++beams;
      }
  EXPECT_EQ(beams, 150);
  EXPECT_LT(worst, 0.006);     // half a probe spacing (5 mm) and the 0.4 mm quantization
  EXPECT_GT(worst_old, 0.03);  // the test can tell the two apart
  // The ground in front of the wall is still ground, up to the face: a beam down onto it 1 cm before the face.
  const auto ground = mls.Cast({3.027, 0.3, 1.0}, {0, 0, -1}, 5.0);
  ASSERT_TRUE(ground);
  EXPECT_NEAR(*ground, 1.0, 1e-3);
}

// A pole of radius 6 cm (thinner than two 0.1 m cells) at (2.013, 1.027): beams aimed along x and y at its centre
// and 2 cm beside it hit within 1 cm of the exact cylinder (its face boxes are the bounding boxes of its part in
// each cell, which for these beams differ from the circle by r - sqrt(r^2 - b^2) <= 3.4 mm, plus half a probe
// spacing); builder v4 gave it whole cells.
TEST(MapBuilderSurfaceTest, AThinPoleGetsItsTrueWidth) {
  const WorldDescription world = LoadWorldFromString(R"(
name: pole_test
materials:
  - {name: concrete}
terrain:
  flat: {size: [10, 10], cell_m: 1.0}
objects:
  - {kind: pole, xy: [2.013, 1.027], radius_m: 0.06, height_m: 3, material: concrete}
)", "pole_test.yaml");
  const WorldRaycaster caster(world);
  const MlsMap mls = BuildMlsFromGeometry(caster, GeometryMlsParams{});
  GeometryMlsParams v4;
  v4.face_samples_per_axis = 0;
  const MlsMap old = BuildMlsFromGeometry(caster, v4);
  const Eigen::Vector2d centre(2.013, 1.027);
  double worst = 0, worst_old = 0;
  int beams = 0;
  for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)})
    for (const double offset : {-0.02, 0.0, 0.02})
      for (const double z : {0.3, 1.5}) {
        const Eigen::Vector2d side(-dir.y(), dir.x());
        const Eigen::Vector2d start = centre - 2.0 * dir + offset * side;
        const Eigen::Vector3d o(start.x(), start.y(), z), d(dir.x(), dir.y(), 0.0);
        const auto truth = caster.CastFirst(o, d, 10.0);
        ASSERT_TRUE(truth);
        const auto cast = mls.Cast(o, d, 10.0);
        ASSERT_TRUE(cast);
        EXPECT_NEAR(*cast, truth->range_m, 0.01) << "dir " << dir.transpose() << " offset " << offset;
        worst = std::max(worst, std::abs(*cast - truth->range_m));
        if (const auto o4 = old.Cast(o, d, 10.0)) worst_old = std::max(worst_old, std::abs(*o4 - truth->range_m));
        ++beams;
      }
  EXPECT_EQ(beams, 24);
  EXPECT_GT(worst_old, 0.02);
  // The ground beside the pole stays ground.
  const auto ground = mls.Cast({2.013 + 0.075, 1.027, 1.0}, {0, 0, -1}, 5.0);
  ASSERT_TRUE(ground);
  EXPECT_NEAR(*ground, 1.0, 1e-3);
}

TEST(MapBuilderPointsTest, PointsClusterIntoLevelsByTheGapThreshold) {
  std::vector<Eigen::Vector3f> points;
  for (int k = 0; k < 100; ++k) {
    const float x = 0.01f * k, y = 0.005f * k;
    points.emplace_back(x, y, 0.01f * (k % 3));        // ground, 2 cm of noise
    if (x < 0.5f) points.emplace_back(x, y, 3.0f + 0.02f * (k % 2));  // a deck above half of it
  }
  PointsMlsParams params;
  params.cell_m = 0.25;
  const MlsMap map = BuildMlsFromPoints(points, params);
  const auto under = map.PatchesAt(0.1, 0.05);
  ASSERT_EQ(under.size(), 2u);
  // Smooth surfaces take the mean height of their points.
  EXPECT_NEAR(under[0].z_m, 0.01, 2e-3);
  EXPECT_NEAR(under[1].z_m, 3.01, 2e-3);
  EXPECT_EQ(map.PatchesAt(0.9, 0.45).size(), 1u);
  EXPECT_EQ(map.GroundHeights(0.1, 0.05).size(), 2u);
}

// The project's own worlds: every elevated shape of bridge.yaml and overhang.yaml (a deck, a roof) has cells
// holding the floor and that shape in MLS and only the top in the elevation map.
void CheckElevatedShapes(const std::string& name) {
  const std::filesystem::path file = std::filesystem::path(SIMLOC_DATA_DIR) / "worlds" / (name + ".yaml");
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  const WorldDescription world = LoadWorld(file);
  const WorldRaycaster caster(world);
  const MlsMap mls = BuildMlsFromGeometry(caster, GeometryMlsParams{});
  const ElevationMap elevation = BuildAerialElevationMap(caster, AerialSurveyParams::Exact(0.1));
  int checked = 0;
  for (const Shape& shape : world.shapes) {
    const Eigen::AlignedBox3d box = ShapeBounds(shape);
    const Eigen::Vector3d c = box.center();
    const double ground = world.terrain.HeightAt(c.x(), c.y());
    if (box.min().z() < ground + 1.0 || box.sizes().x() < 1.0 || box.sizes().y() < 1.0) continue;
    // The exact column at the centre: the floor and the shape, with free space between.
    const auto iv = VerticalIntervals(caster, c.x(), c.y(), box.max().z() + 5, ground - 5, 0.1);
    if (iv.size() < 2) continue;  // something stands under its centre (a pillar)
    const auto patches = mls.PatchesAt(c.x(), c.y());
    ASSERT_GE(patches.size(), 2u) << name << ": shape at " << c.transpose();
    EXPECT_NEAR(patches.front().z_m, iv.back().top_m, kHeightTolerance) << name;
    EXPECT_NEAR(patches.back().z_m, iv.front().top_m, kHeightTolerance) << name;
    const auto top = elevation.GroundHeights(c.x(), c.y());
    ASSERT_EQ(top.size(), 1u);
    EXPECT_NEAR(top[0], iv.front().top_m, kHeightTolerance) << name;
    ++checked;
  }
  EXPECT_GE(checked, 1) << name << " has no elevated shape with free space under it";
}

TEST(MapCacheTest, AWorldAndItsFileShareOneCacheEntry) {
  // simloc run keys by the loaded world, simloc map and the benchmarks by the file: the same entry.
  const std::filesystem::path file = std::filesystem::path(SIMLOC_DATA_DIR) / "worlds" / "flat_box.yaml";
  const test_support::ScopedTempDir tmp;
  const std::filesystem::path& cache = tmp.path();  // only paths are computed; nothing is written
  EXPECT_EQ(MapCachePath(LoadWorld(file), "mls", "geometry", 0.1, cache), MapCachePath(file, "mls", "geometry", 0.1, cache));
  // A world built in code has no files; its name stands in.
  const WorldDescription in_code = LoadWorldFromString("name: tiny\n", "tiny.yaml");
  EXPECT_TRUE(in_code.source_files.empty());
  EXPECT_NE(MapCachePath(in_code, "mls", "geometry", 0.1, cache), MapCachePath(file, "mls", "geometry", 0.1, cache));
}

TEST(MapCacheTest, EditingAnIncludedWorldChangesTheKey) {
  const test_support::ScopedTempDir tmp;
  const std::filesystem::path& dir = tmp.path();
  std::ofstream(dir / "base.yaml") << "terrain: {flat: {size: [10, 10], cell_m: 1}}\n";
  std::ofstream(dir / "top.yaml") << "include: base.yaml\n";
  const auto before = MapCachePath(dir / "top.yaml", "elevation", "geometry", 0.5, dir);
  std::ofstream(dir / "base.yaml") << "terrain: {flat: {size: [12, 10], cell_m: 1}}\n";
  EXPECT_NE(before, MapCachePath(dir / "top.yaml", "elevation", "geometry", 0.5, dir));
}

TEST(MapCacheTest, BuildsOnceSharesAndRebuildsDamagedFiles) {
  const std::filesystem::path world = std::filesystem::path(SIMLOC_DATA_DIR) / "worlds" / "flat_box.yaml";
  const test_support::ScopedTempDir tmp;
  const std::filesystem::path cache = tmp / "cache";  // the cache creates its folder
  const auto path = MapCachePath(world, "elevation", "aerial", 0.5, cache);
  {
    const auto a = LoadOrBuildMap(world, "elevation", "aerial", 0.5, cache);
    ASSERT_TRUE(std::filesystem::exists(path));
    EXPECT_EQ(a->Kind(), "elevation");
    EXPECT_EQ(a.get(), LoadOrBuildMap(world, "elevation", "aerial", 0.5, cache).get());  // shared in-process
  }
  EXPECT_NE(path, MapCachePath(world, "elevation", "aerial", 0.5, cache, 7));  // the seed is part of the key
  EXPECT_NE(path, MapCachePath(world, "mls", "geometry", 0.5, cache));
  std::filesystem::resize_file(path, 100);  // damaged: rebuilt, not an error
  EXPECT_EQ(LoadOrBuildMap(world, "elevation", "aerial", 0.5, cache)->Kind(), "elevation");
  EXPECT_GT(std::filesystem::file_size(path), 100u);
  EXPECT_THROW(LoadOrBuildMap(world, "mls", "aerial", 0.1, cache), InputError);
  EXPECT_THROW(LoadOrBuildMap(world, "mls", "geometry", 0.0, cache), InputError);
  EXPECT_THROW(LoadOrBuildMap(world, "voxel", "geometry", 0.1, cache), InputError);
}

TEST(MapBuilderWorldsTest, BridgeCellsHoldRoadAndDeck) { CheckElevatedShapes("bridge"); }
TEST(MapBuilderWorldsTest, OverhangCellsHoldFloorAndRoof) { CheckElevatedShapes("overhang"); }

// Walking people (`people:`) are never in a map: the map files of a world with people and of the same world
// without are byte-identical, for the geometry MLS and both elevation maps.
TEST(MapBuilderPeopleTest, MapsOfAWorldWithPeopleEqualTheMapsWithout) {
  const std::string people = R"(
  - {name: a, waypoints: [[-8, 0], [8, 0]], speed_mps: 1.0, material: concrete}
  - {name: b, waypoints: [[0, -7], [0, 7], [5, 7]], speed_mps: 0.5, start_offset_m: 4, material: concrete}
)";
  const WorldDescription without = LoadWorldFromString(kWorldYaml, "builder_test.yaml");
  const WorldDescription with = LoadWorldFromString(std::string(kWorldYaml) + "people:" + people, "builder_test.yaml");
  ASSERT_EQ(with.people.size(), 2u);
  const WorldRaycaster caster_without(without), caster_with(with);
  const test_support::ScopedTempDir dir;
  auto bytes = [&](const Map& map, const std::string& name) {
    const std::filesystem::path file = dir.path() / name;
    SaveMap(map, file);
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  GeometryMlsParams mls;
  mls.cell_m = 0.2;
  EXPECT_EQ(bytes(BuildMlsFromGeometry(caster_with, mls), "with.slmap"),
            bytes(BuildMlsFromGeometry(caster_without, mls), "without.slmap"));
  EXPECT_EQ(bytes(BuildAerialElevationMap(caster_with, AerialSurveyParams{}), "with_aerial.slmap"),
            bytes(BuildAerialElevationMap(caster_without, AerialSurveyParams{}), "without_aerial.slmap"));
  // ... while the people are really there for the laser (a beam along their route meets the first one).
  std::vector<int> owner;
  const DynamicShapes walkers(PeopleShapesAt(with, 0.0, &owner), owner);
  const auto hit = caster_with.CastFirst(Eigen::Vector3d(-9.5, 0, 1.2), Eigen::Vector3d::UnitX(), 1.5, &walkers);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->dynamic_group, 0);
}

}  // namespace
}  // namespace simloc::sim
