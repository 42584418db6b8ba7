// Distance field: the separable transform against brute force on small hand-built occupancies, the
// voxelisation of MLS and elevation maps, truncation, and strict parameter validation.
#include "localizer/map/distance_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "localizer/common/input_error.h"
#include "localizer/map/elevation_map.h"
#include "localizer/map/mls_map.h"

namespace simloc {
namespace {

// The exact distance from voxel centre (i, j, k) to the nearest voxel centre of the other kind (occupied for a
// free voxel, free for an occupied one) [m], less half a voxel (to that voxel's face), capped at truncation.
double BruteForce(const std::vector<uint8_t>& occupied, int nx, int ny, int nz, double res, double truncation, int i,
                  int j, int k) {
  const bool inside = occupied[(static_cast<std::size_t>(k) * ny + j) * nx + i] != 0;
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < nz; ++c)
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a)
        if ((occupied[(static_cast<std::size_t>(c) * ny + b) * nx + a] != 0) != inside)
          best = std::min(best, res * std::sqrt(double((a - i) * (a - i) + (b - j) * (b - j) + (c - k) * (c - k))));
  return std::min(best - 0.5 * res, truncation);
}

TEST(DistanceFieldTest, EqualsBruteForceOnRandomOccupancy) {
  const int nx = 13, ny = 9, nz = 7;
  const double res = 0.25, truncation = 1.6;
  const Eigen::Vector3d origin(-1.0, 2.0, -0.5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (double density : {0.002, 0.02, 0.2}) {
    std::vector<uint8_t> occupied(static_cast<std::size_t>(nx) * ny * nz);
    for (auto& o : occupied) o = u(rng) < density;
    occupied[0] = 1;  // at least one
    for (int threads : {1, 2}) {
      const DistanceField field = DistanceField::FromOccupancy(origin, nx, ny, nz, res, truncation, occupied, threads);
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            const Eigen::Vector3d centre = origin + res * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
            const double expected = BruteForce(occupied, nx, ny, nz, res, truncation, i, j, k);
            // 8-bit storage: half a code step.
            EXPECT_NEAR(field.DistanceAt(centre), expected, 0.5 * truncation / 255 + 1e-9)
                << "voxel " << i << " " << j << " " << k << " density " << density;
          }
    }
  }
}

TEST(DistanceFieldTest, OutsideTheBoxReadsTheTruncation) {
  std::vector<uint8_t> occupied(4 * 4 * 4, 0);
  occupied[(1 * 4 + 1) * 4 + 1] = 1;
  const DistanceField field = DistanceField::FromOccupancy(Eigen::Vector3d::Zero(), 4, 4, 4, 0.5, 1.0, occupied);
  EXPECT_NEAR(field.DistanceAt({0.75, 0.75, 0.75}), 0.25, 0.003);  // inside: half a voxel to the free face
  EXPECT_NEAR(field.DistanceAt({1.25, 0.75, 0.75}), 0.25, 0.003);  // its free neighbour: the same
  EXPECT_EQ(field.DistanceAt({-0.1, 1.0, 1.0}), 1.0);
  EXPECT_EQ(field.DistanceAt({1.0, 2.01, 1.0}), 1.0);
  EXPECT_EQ(field.DistanceAt({1.0, 1.0, std::numeric_limits<double>::quiet_NaN()}), 1.0);
}

// A 4 x 4 m MLS map at 0.1 m: flat ground at z = 0, a 2 m high wall (one patch 0..2 m) over x in [2.0, 2.2).
MlsMap WallMap() {
  MapGrid grid;
  grid.cell_m = 0.1;
  grid.cols = 40;
  grid.rows = 40;
  std::vector<std::vector<MlsPatch>> cells(grid.NumCells());
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.cols; ++i)
      cells[grid.Index(i, j)] = {i == 20 || i == 21 ? MlsPatch{2.0f, 2.0f, 0.0f} : MlsPatch{0.0f, 0.0f, 0.0f}};
  return MlsMap::FromCells(grid, MlsMapParams{}, cells);
}

TEST(DistanceFieldTest, MlsWallAndGroundAtTheirPlaces) {
  const MlsMap map = WallMap();
  DistanceFieldParams p;
  p.resolution_m = 0.1;
  p.truncation_m = 1.5;
  const DistanceField field = DistanceField::FromMap(map, p);
  // The field starts 2 voxels under the lowest top (z0 = -0.2): the ground is the voxel [0, 0.1) (centre 0.05),
  // the wall the voxels x in [2.0, 2.2), z in [0, 2.1). The points below are voxel centres, so the expected
  // distances are exact up to the 8-bit step.
  const double tol = 0.01;
  // Free voxels read the distance to the occupied voxel's face: centres' distance - 0.05 m.
  // 1 m above the ground's voxel centre (0.95 m above its top face), 1.5 m from the wall.
  EXPECT_NEAR(field.DistanceAt({0.55, 2.05, 1.05}), 0.95, tol);
  // In front of and behind the wall at 1.25 m height: the wall (x in [2.0, 2.2)) is nearer than the ground.
  EXPECT_NEAR(field.DistanceAt({1.55, 2.05, 1.25}), 0.45, tol);
  EXPECT_NEAR(field.DistanceAt({2.75, 2.05, 1.25}), 0.55, tol);
  // Inside the 2-voxel wall and in the ground's voxel: half a voxel to the nearest free face.
  EXPECT_NEAR(field.DistanceAt({2.1, 1.0, 1.0}), 0.05, tol);
  EXPECT_NEAR(field.DistanceAt({1.0, 1.0, 0.01}), 0.05, tol);
  // 1 m above the wall's top voxel; and far from everything: the truncation.
  EXPECT_NEAR(field.DistanceAt({2.15, 1.05, 3.05}), 0.95, tol);
  EXPECT_EQ(field.DistanceAt({0.35, 1.05, 3.05}), 1.5);
}

TEST(DistanceFieldTest, ElevationColumnsAreSolidBelowTheirTop) {
  MapGrid grid;
  grid.cell_m = 0.2;
  grid.cols = 10;
  grid.rows = 10;
  std::vector<float> heights(grid.NumCells(), 1.0f);
  heights[grid.Index(5, 5)] = 3.0f;  // a post
  const ElevationMap map(grid, heights);
  DistanceFieldParams p;
  p.resolution_m = 0.2;
  p.truncation_m = 2.0;
  const DistanceField field = DistanceField::FromMap(map, p);
  // The field starts 2 voxels under the lowest top (z0 = 0.6); the ground's top voxel is [1.0, 1.2).
  EXPECT_NEAR(field.DistanceAt({0.3, 0.3, 1.9}), 0.7, 0.02);
  EXPECT_NEAR(field.DistanceAt({0.3, 0.3, 0.7}), 0.5, 0.02);  // inside a column, 3 voxels under its free voxel
  EXPECT_NEAR(field.DistanceAt({1.5, 1.1, 2.5}), 0.3, 0.02);  // beside the post, 1.4 m above the ground
}

TEST(DistanceFieldTest, BadParamsAreInputErrors) {
  auto key_of = [](const DistanceFieldParams& p) {
    try {
      p.ValidateOrThrow();
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("none");
  };
  DistanceFieldParams p;
  EXPECT_EQ(key_of(p), "none");
  p.resolution_m = 0.0;
  EXPECT_EQ(key_of(p), "resolution_m");
  p = {};
  p.truncation_m = 0.1;  // below a voxel
  EXPECT_EQ(key_of(p), "truncation_m");
  p = {};
  p.truncation_m = 100.0;  // beyond 250 voxels
  EXPECT_EQ(key_of(p), "truncation_m");
  p = {};
  p.max_voxels = 1000;  // the wall map needs 20 x 20 x more
  p.resolution_m = 0.2;
  EXPECT_THROW(DistanceField::FromMap(WallMap(), p), InputError);
}

}  // namespace
}  // namespace simloc
