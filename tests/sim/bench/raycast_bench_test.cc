// The ray-casting bench engine and its workload on a tiny room: fans of 181 beams from ground poses at the
// sensor height, one run per thread count, the same ranges for every thread count. Timings are not asserted.
#include "sim/bench/raycast_bench.h"

#include <gtest/gtest.h>

#include "localizer/common/input_error.h"
#include "sim/bench/ray_fans.h"
#include "tests/localizer/test_support/mcl_test_map.h"

namespace simloc::sim {
namespace {

TEST(RaycastBenchTest, FansFromGroundPosesAndOneRunPerThreadCount) {
  const testing::BoxWorldMap map = testing::BoxWorldMap::Room();
  const std::vector<Eigen::Isometry3d> poses = RandomGroundPoses(map, 4, 1);
  ASSERT_EQ(poses.size(), 4u);
  for (const auto& T : poses) EXPECT_NEAR(T.translation().z(), kFanSensorHeightM, 1e-9);  // flat floor at 0
  EXPECT_EQ(RandomGroundPoses(map, 4, 1)[3].translation(), poses[3].translation());  // deterministic
  std::vector<Ray> rays;
  for (const auto& T : poses) AppendFan(T, rays);
  ASSERT_EQ(rays.size(), 4u * kFanBeams);

  RaycastBenchParams p;
  p.thread_counts = {1, 2};
  p.min_seconds = 0.0;
  const RaycastBenchResult r = RunRaycastBench(map, rays, p);
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_EQ(r.runs[0].threads, 1);
  EXPECT_EQ(r.runs[1].threads, 2);
  for (const RaycastRun& run : r.runs) EXPECT_GE(run.passes, 1);
  ASSERT_EQ(r.ranges_m.size(), rays.size());
  EXPECT_TRUE(r.identical_across_threads);
  std::size_t hits = 0;
  for (float range : r.ranges_m) hits += range >= 0 ? 1 : 0;
  EXPECT_EQ(r.hits, hits);
  EXPECT_GT(r.hits, rays.size() / 2);  // a walled room: most beams hit a wall or the floor within 30 m
}

TEST(RaycastBenchTest, BadThreadCountsAreRefused) {
  const testing::BoxWorldMap map = testing::BoxWorldMap::Room();
  RaycastBenchParams p;
  p.thread_counts = {0};
  EXPECT_THROW(RunRaycastBench(map, {}, p), InputError);
}

}  // namespace
}  // namespace simloc::sim
