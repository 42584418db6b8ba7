// Drivable-ground parameters from the robot file and the world: the Pioneer's chassis footprint, its height up
// to the scanner head, and the terrain's extent (none without terrain).
#include "sim/scenario/drivable_ground_config.h"

#include <gtest/gtest.h>

#include "sim/robot/robot_loader.h"
#include "sim/world/world_loader.h"

namespace simloc::sim {
namespace {

constexpr double kTolerance = 1e-9;

TEST(DrivableGroundConfigTest, PioneerFootprintHeightAndTerrainExtent) {
  const RobotDescription robot = LoadRobot(std::filesystem::path(SIMLOC_DATA_DIR) / "robots" / "pioneer2at.yaml");
  const WorldDescription world = LoadWorldFromString(R"(
name: flat
materials:
  - {name: ground}
terrain:
  flat: {size: [20, 16], cell_m: 1.0}
)", "flat.yaml");
  const DrivableGroundParams p = DrivableGroundFor(world, robot);
  EXPECT_NEAR(p.footprint_length_m, 0.508, kTolerance);
  EXPECT_NEAR(p.footprint_width_m, 0.497, kTolerance);
  EXPECT_NEAR(p.height_m, 0.43 + 0.06 + 0.1, 1e-6);  // tilt axis + beam plane + scanner head
  ASSERT_TRUE(p.terrain_extent);
  EXPECT_NEAR(p.terrain_extent->min_x_m, -10.0, kTolerance);
  EXPECT_NEAR(p.terrain_extent->max_x_m, 10.0, kTolerance);
  EXPECT_NEAR(p.terrain_extent->min_y_m, -8.0, kTolerance);
  EXPECT_NEAR(p.terrain_extent->max_y_m, 8.0, kTolerance);
  EXPECT_NO_THROW(p.ValidateOrThrow());
}

}  // namespace
}  // namespace simloc::sim
