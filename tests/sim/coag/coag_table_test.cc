// COAG Table I engine: random poses are places the robot fits (no solid within the clearance), and on an
// exact aerial map a standing sweep's CO and PCO features against a plain box wall are predicted to within the
// cell size (the bugs of issue 11 made such beams "hit" a neighbouring column at a few decimetres).
#include "sim/coag/coag_table.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localizer/common/pose.h"
#include "sim/mapping/map_builder.h"
#include "sim/robot/robot_loader.h"
#include "sim/world/world_loader.h"

namespace simloc::sim {
namespace {

// Flat ground 30 x 30 m, one 4 x 4 x 3 m block at the centre, and a tree whose canopy (radius 2.5 m, from
// 3 m up) overhangs the ground south of the block.
const char* kWorldYaml = R"(
name: coag_table_test
materials:
  - {name: concrete}
  - {name: bark}
terrain:
  flat: {size: [30, 30], cell_m: 1.0}
objects:
  - {kind: box, xyz: [0, 0, 1.5], size: [4, 4, 3], material: concrete}
  - {kind: tree, xy: [0, -8], trunk_radius_m: 0.2, trunk_height_m: 3.0, canopy_radius_m: 2.5, canopy_spheres: 1,
     material: bark, canopy_material: bark}
)";

class CoagTableTest : public ::testing::Test {
 protected:
  CoagTableTest()
      : world_(LoadWorldFromString(kWorldYaml, "coag_table_test.yaml")),
        caster_(world_),
        ground_(BuildMlsFromGeometry(caster_, GeometryMlsParams{})),
        aerial_(BuildAerialElevationMap(caster_, AerialSurveyParams::Exact())),
        robot_(LoadRobot(std::filesystem::path(SIMLOC_DATA_DIR) / "robots" / "pioneer2at.yaml")) {}
  WorldDescription world_;
  WorldRaycaster caster_;
  MlsMap ground_;
  ElevationMap aerial_;
  RobotDescription robot_;
};

// Distance from (x, y) to the block's footprint [-2, 2]^2.
double DistanceToBlock(double x, double y) {
  const double dx = std::max(0.0, std::abs(x) - 2.0), dy = std::max(0.0, std::abs(y) - 2.0);
  return std::hypot(dx, dy);
}

TEST_F(CoagTableTest, RandomPosesLeaveTheRobotRoomToStand) {
  int close_without = 0;
  for (const auto& T : RandomTerrainPoses(caster_, ground_, 400, 3, 0.0))
    close_without += DistanceToBlock(T.translation().x(), T.translation().y()) < 0.6;
  EXPECT_GT(close_without, 0);  // without the check some poses touch the block
  for (const auto& T : RandomTerrainPoses(caster_, ground_, 400, 3, 0.6))
    EXPECT_GE(DistanceToBlock(T.translation().x(), T.translation().y()), 0.6 - 1e-6);
}

TEST_F(CoagTableTest, WallFeaturesOnTheExactAerialMapArePredictedToTheCell) {
  CoagTableParams params;
  params.poses = 1;
  // 6 m south of the block, facing it; the canopy 8 m south is behind the robot.
  const Eigen::Isometry3d at = TerrainPose(world_, ground_, 0.0, -6.0, M_PI / 2);
  int wall = 0;
  for (const CoagBeamRecord& b : DumpCoagBeams(caster_, robot_, ground_, aerial_, params, 0, 1, at)) {
    if (b.cls < 0 || b.world_kind != "box") continue;
    if (b.cls == int(CoagClass::kCO) || b.cls == int(CoagClass::kPCO)) {
      EXPECT_NEAR(b.measured_m, b.predicted_m, 0.3) << "class " << b.cls << " scan " << b.scan;
      ++wall;
    }
  }
  EXPECT_GT(wall, 5);
}

TEST_F(CoagTableTest, UnderTheCanopyTheWallIsStillSeenInTheMap) {
  // Under the canopy (1 m north of the trunk), facing the block 5 m away: the aerial map closes the canopy
  // down to the ground, yet the level beams towards the block must be predicted at the block, not at the
  // neighbouring canopy cell (the bug: ~0.2 m).
  CoagTableParams params;
  params.poses = 1;
  const Eigen::Isometry3d at = TerrainPose(world_, ground_, 0.3, -7.0, M_PI / 2);
  int level = 0;
  for (const CoagBeamRecord& b : DumpCoagBeams(caster_, robot_, ground_, aerial_, params, 0, 1, at)) {
    if (b.cls >= 0 || b.world_kind != "box") continue;
    EXPECT_NEAR(b.measured_m, b.predicted_m, 0.3);
    ++level;
  }
  EXPECT_GT(level, 5);
}

}  // namespace
}  // namespace simloc::sim
