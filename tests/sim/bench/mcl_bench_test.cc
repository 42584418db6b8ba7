// The MCL bench engine on a tiny room: one case per cloud and particle count with its own updates (tracking
// cases first, then global ones), the first case of each cloud the scaling reference, progress per case, and bad
// params refused. Timings are not asserted.
#include "sim/bench/mcl_bench.h"

#include <gtest/gtest.h>

#include <memory>

#include "localizer/common/input_error.h"
#include "localizer/common/pose.h"
#include "localizer/map/mls_map.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc::sim {
namespace {

MclBenchParams TinyParams() {
  MclBenchParams p;
  p.particles = {20, 40};
  p.global_particles = {30};
  p.global_models = {"beam"};  // the box map is no MLS map: no distance field
  p.beams = 11;
  p.scan_beams = 31;
  p.threads = 1;
  p.T_base_laser = MakePose(0.17, 0, 0.49, 0, 0, 0);
  p.seconds_per_size = 0.0;  // exactly min_updates per case
  p.min_updates = 2;
  p.poses = 3;
  return p;
}

TEST(MclBenchTest, OneCasePerParticleCountWithItsUpdates) {
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  std::vector<int> seen;
  const MclBenchResult r = RunMclBench(map, TinyParams(), [&](const MclBenchCase& c) { seen.push_back(c.particles); });
  EXPECT_EQ(r.poses, 3);
  ASSERT_EQ(r.cases.size(), 3u);
  EXPECT_EQ(seen, (std::vector<int>{20, 40, 30}));
  for (const MclBenchCase& c : r.cases) {
    EXPECT_EQ(c.updates, 2);
    EXPECT_GT(c.mean_ms, 0.0);
    EXPECT_LE(c.median_ms, c.max_ms);
    EXPECT_GE(c.cpu_ms, 0.0);
    EXPECT_GE(c.cpu_median_ms, 0.0);
  }
  EXPECT_EQ(r.cases[0].cloud, "tracking");
  EXPECT_EQ(r.cases[2].cloud, "global");
  // The tracking budget of 11 of the 31-beam scan; the global model's 40 is more than the scan has.
  EXPECT_EQ(r.cases[0].beams, 11);
  EXPECT_EQ(r.cases[2].beams, 31);
  EXPECT_DOUBLE_EQ(r.cases[0].time_per_particle_vs_first, 1.0);
  EXPECT_DOUBLE_EQ(r.cases[2].time_per_particle_vs_first, 1.0);
  EXPECT_GE(r.load.load_average_1min, 0.0);
}

TEST(MclBenchTest, GlobalCasesPerModel) {
  // A 6 x 5 m MLS room at 0.1 m: floor, 2 m walls.
  MapGrid grid;
  grid.cell_m = 0.1;
  grid.cols = 60;
  grid.rows = 50;
  std::vector<std::vector<MlsPatch>> cells(grid.NumCells());
  for (int j = 0; j < grid.rows; ++j)
    for (int i = 0; i < grid.cols; ++i) {
      const bool wall = i < 2 || j < 2 || i >= 58 || j >= 48 || (i >= 20 && i < 24 && j < 30);
      cells[grid.Index(i, j)] = {wall ? MlsPatch{2.0f, 2.0f, 0.0f} : MlsPatch{0.0f, 0.0f, 0.0f}};
    }
  auto map = std::make_shared<const MlsMap>(MlsMap::FromCells(grid, MlsMapParams{}, cells));
  MclBenchParams p = TinyParams();
  p.particles = {20};
  p.global_models = {"beam", "likelihood_field"};
  const MclBenchResult r = RunMclBench(map, p);
  ASSERT_EQ(r.cases.size(), 3u);
  EXPECT_EQ(r.cases[1].model, "beam");
  EXPECT_EQ(r.cases[2].model, "likelihood_field");
  EXPECT_EQ(r.cases[2].cloud, "global");
  EXPECT_EQ(r.cases[2].updates, 2);
  EXPECT_GT(r.cases[2].beams, 0);
  EXPECT_GT(r.field_bytes, 0u);
}

TEST(MclBenchTest, BadParamsAreRefused) {
  auto map = std::make_shared<testing::BoxWorldMap>(testing::BoxWorldMap::Room());
  MclBenchParams p = TinyParams();
  p.particles = {10, 0};
  EXPECT_THROW(RunMclBench(map, p), InputError);
  p = TinyParams();
  p.beams = 0;
  EXPECT_THROW(RunMclBench(map, p), InputError);
  p = TinyParams();
  p.global_particles = {-1};
  EXPECT_THROW(RunMclBench(map, p), InputError);
  p = TinyParams();
  p.global_region = {5, 0, 1, 1};
  EXPECT_THROW(RunMclBench(map, p), InputError);
  p = TinyParams();
  p.global_models = {"octree"};
  EXPECT_THROW(RunMclBench(map, p), InputError);
  p = TinyParams();
  p.particles.clear();
  p.global_particles.clear();
  EXPECT_THROW(p.ValidateOrThrow(), InputError);
}

}  // namespace
}  // namespace simloc::sim
